"""Canonical form, the one notion of formula equality used across the project."""

from __future__ import annotations

from collections.abc import Callable

from dialoguestl.stl.ast import Always, And, Atom, Eventually, Formula, Not, Or, map_children


def canonical(formula: Formula, complement: Callable[[Atom], Formula] | None = None) -> Formula:
    """Flatten and sort n-ary ``&``/``|``, drop double negation, push ``!`` through ``F``/``G``.
    With a domain's ``complement``, a negated atom is its declared opposite (``!on`` is ``off``
    where the world says one holds exactly when the other does not)."""
    if complement is not None:
        formula = _opposites(canonical(formula), complement)
    match formula:
        case Not(arg):
            return _negated(canonical(arg))
        case And(args) | Or(args):
            parts = _flatten(type(formula), args)
            return parts[0] if len(parts) == 1 else type(formula)(parts)
    return map_children(formula, canonical)


def _negated(arg: Formula) -> Formula:
    """The canonical negation of a canonical formula: no double negation, ``!`` pushed
    through ``F``/``G`` (the argument first, so "!(F a & F a)", whose part is "F a", is "G !a")."""
    match arg:
        case Not(inner):
            return inner
        case Eventually(interval, inner):
            return Always(interval, _negated(inner))
        case Always(interval, inner):
            return Eventually(interval, _negated(inner))
    return Not(arg)


def flattened(formula: Formula) -> Formula:
    """Nested conjunctions and disjunctions as one, in their order, each part once (``a &
    (b & c)`` is ``a & b & c``, ``a | (b | a)`` is ``a | b``)."""
    formula = map_children(formula, flattened)
    for kind in (And, Or):
        if isinstance(formula, kind):
            args = tuple(dict.fromkeys(x for arg in formula.args for x in (arg.args if isinstance(arg, kind) else (arg,))))
            if args != formula.args:
                return args[0] if len(args) == 1 else kind(args)
    return formula


def _opposites(formula: Formula, complement: Callable[[Atom], Formula]) -> Formula:
    if isinstance(formula, Not) and isinstance(formula.arg, Atom):
        opposite = complement(formula.arg)
        return opposite if isinstance(opposite, Atom) else formula
    return map_children(formula, lambda child: _opposites(child, complement))


def _flatten(kind: type[And] | type[Or], args: tuple[Formula, ...]) -> tuple[Formula, ...]:
    flat: list[Formula] = []
    for arg in map(canonical, args):
        flat.extend(arg.args if isinstance(arg, kind) else (arg,))
    return tuple(sorted(dict.fromkeys(flat), key=str))


def equivalent_syntax(first: Formula, second: Formula) -> bool:
    """True when two formulas have the same canonical form."""
    return canonical(first) == canonical(second)
