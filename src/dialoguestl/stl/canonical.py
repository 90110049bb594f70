"""Canonical form, the one notion of formula equality used across the project."""

from __future__ import annotations

from dialoguestl.stl.ast import Always, And, Eventually, Formula, Not, Or, map_children


def canonical(formula: Formula) -> Formula:
    """Flatten and sort n-ary ``&``/``|``, drop double negation, push ``!`` through ``F``/``G``."""
    match formula:
        case Not(Not(arg)):
            return canonical(arg)
        case Not(Eventually(interval, arg)):
            return Always(interval, canonical(Not(arg)))
        case Not(Always(interval, arg)):
            return Eventually(interval, canonical(Not(arg)))
        case And(args):
            return And(_flatten(And, args))
        case Or(args):
            return Or(_flatten(Or, args))
    return map_children(formula, canonical)


def _flatten(kind: type[And] | type[Or], args: tuple[Formula, ...]) -> tuple[Formula, ...]:
    flat: list[Formula] = []
    for arg in map(canonical, args):
        flat.extend(arg.args if isinstance(arg, kind) else (arg,))
    return tuple(sorted(flat, key=str))


def equivalent_syntax(first: Formula, second: Formula) -> bool:
    """True when two formulas have the same canonical form."""
    return canonical(first) == canonical(second)
