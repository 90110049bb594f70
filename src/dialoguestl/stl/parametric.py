"""Parametric STL: list the named holes of a formula and fill them."""

from __future__ import annotations

from collections.abc import Mapping

from dialoguestl.stl.ast import (
    Always,
    And,
    Arg,
    Atom,
    Bound,
    Eventually,
    Formula,
    Implies,
    Interval,
    Not,
    Or,
    Param,
    Until,
    children,
)


def parameters(formula: Formula) -> list[Param]:
    """Every distinct parameter, in order of first appearance (bounds before operands)."""
    found: dict[Param, None] = {}
    stack = [formula]
    while stack:
        node = stack.pop()
        interval = getattr(node, "interval", None)
        if interval is not None:
            for bound in (interval.lo, interval.hi):
                if isinstance(bound, Param):
                    found.setdefault(bound)
        if isinstance(node, Atom):
            for arg in node.args:
                if isinstance(arg, Param):
                    found.setdefault(arg)
        stack.extend(reversed(children(node)))
    return list(found)


def bind(formula: Formula, values: Mapping[str, int | float | str]) -> Formula:
    """Replace each parameter named in ``values``; parameters not named stay parameters."""

    def bound(value: Bound) -> Bound:
        return values.get(value.name, value) if isinstance(value, Param) else value  # type: ignore[return-value]

    def arg(value: Arg) -> Arg:
        return values.get(value.name, value) if isinstance(value, Param) else value  # type: ignore[return-value]

    def interval(value: Interval) -> Interval:
        return Interval(bound(value.lo), bound(value.hi))

    def walk(node: Formula) -> Formula:
        match node:
            case Atom(name, args):
                return Atom(name, tuple(arg(a) for a in args))
            case Not(inner):
                return Not(walk(inner))
            case And(args):
                return And(tuple(map(walk, args)))
            case Or(args):
                return Or(tuple(map(walk, args)))
            case Implies(left, right):
                return Implies(walk(left), walk(right))
            case Eventually(window, inner):
                return Eventually(interval(window), walk(inner))
            case Always(window, inner):
                return Always(interval(window), walk(inner))
            case Until(window, left, right):
                return Until(interval(window), walk(left), walk(right))
        return node

    return walk(formula)
