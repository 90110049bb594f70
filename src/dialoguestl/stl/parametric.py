"""Parametric STL: list the named holes of a formula and fill them."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace

from dialoguestl.stl.ast import INF, Always, Atom, Eventually, Formula, Interval, Param, Until, children, map_children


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

    def fill(value):
        return values.get(value.name, value) if isinstance(value, Param) else value

    def walk(node: Formula) -> Formula:
        match node:
            case Atom(name, args):
                return Atom(name, tuple(fill(a) for a in args))
            case Eventually() | Always() | Until():
                node = replace(node, interval=Interval(fill(node.interval.lo), fill(node.interval.hi)))
        return map_children(node, walk)

    return walk(formula)


def unbounded(formula: Formula) -> Formula:
    """The formula with every bound open, ``[0,inf]``: its shape, whatever its times."""
    if isinstance(formula, (Eventually, Always, Until)):
        formula = replace(formula, interval=Interval(0, INF))
    return map_children(formula, unbounded)


def parametrised(formula: Formula, prefix: str = "t") -> Formula:
    """The formula with every upper bound a parameter of its own (``t1``, ``t2``, ... in
    pre-order), its lower bounds 0: a shape whose times are still to be said."""
    count = 0

    def walk(node: Formula) -> Formula:
        nonlocal count
        if isinstance(node, (Eventually, Always, Until)):
            count += 1
            node = replace(node, interval=Interval(0, Param(f"{prefix}{count}")))
        return map_children(node, walk)

    return walk(formula)
