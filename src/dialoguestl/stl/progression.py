"""Formula progression: an exact online Boolean monitor for discrete-time STL.

``progress(formula, valuation)`` consumes one sample (which atoms hold now) and returns
the residual formula the rest of the trace must satisfy; ``verdict_at_end(residual)``
says whether the trace may end here. Over any finite trace this agrees with
:func:`dialoguestl.stl.satisfies` (windows clipped at the trace's end: ``F`` and ``U``
over an empty window fail, ``G`` holds). For bounded formulas the residuals form a
finite set, which makes them a monitor state for planning and learning.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from functools import lru_cache

from dialoguestl.stl.ast import (
    FALSE,
    TRUE,
    Always,
    And,
    Atom,
    Bottom,
    Eventually,
    Formula,
    Implies,
    Interval,
    Not,
    Or,
    Top,
    Until,
)
from dialoguestl.stl.canonical import canonical


def progress(formula: Formula, holds: Mapping[str, bool]) -> Formula:
    """The residual after one sample; ``holds`` maps each atom's printed text to its truth."""
    return _simplify(_progress(formula, holds))


def _progress(f: Formula, holds: Mapping[str, bool]) -> Formula:
    match f:
        case Top() | Bottom():
            return f
        case Atom():
            return TRUE if holds[str(f)] else FALSE
        case Not(arg):
            return _not(_progress(arg, holds))
        case And(args):
            return _and([_progress(a, holds) for a in args])
        case Or(args):
            return _or([_progress(a, holds) for a in args])
        case Implies(left, right):
            return _or([_not(_progress(left, holds)), _progress(right, holds)])
        case Eventually(Interval(lo, hi), arg):
            if lo > 0:
                return Eventually(Interval(lo - 1, _dec(hi)), arg)
            later = [Eventually(Interval(0, _dec(hi)), arg)] if hi > 0 else []
            return _or([_progress(arg, holds), *later])
        case Always(Interval(lo, hi), arg):
            if lo > 0:
                return Always(Interval(lo - 1, _dec(hi)), arg)
            later = [Always(Interval(0, _dec(hi)), arg)] if hi > 0 else []
            return _and([_progress(arg, holds), *later])
        case Until(Interval(lo, hi), left, right):
            if lo > 0:
                return _and([_progress(left, holds), Until(Interval(lo - 1, _dec(hi)), left, right)])
            now = _progress(right, holds)
            if hi == 0:
                return now
            return _or([now, _and([_progress(left, holds), Until(Interval(0, _dec(hi)), left, right)])])
    raise TypeError(f"not a formula: {f!r}")


def verdict_at_end(residual: Formula) -> bool:
    """Whether the trace may end now: pending ``F``/``U`` fail, pending ``G`` holds."""
    match residual:
        case Top():
            return True
        case Bottom() | Eventually() | Until():
            return False
        case Always():
            return True
        case Not(arg):
            return not verdict_at_end(arg)
        case And(args):
            return all(map(verdict_at_end, args))
        case Or(args):
            return any(map(verdict_at_end, args))
        case Implies(left, right):
            return not verdict_at_end(left) or verdict_at_end(right)
    raise TypeError(f"not a residual: {residual!r}")


def decided(residual: Formula) -> bool | None:
    """True or False once no continuation can change the verdict, else None."""
    if isinstance(residual, Top):
        return True
    if isinstance(residual, Bottom):
        return False
    return None


def _dec(hi):
    return hi if hi == math.inf else hi - 1


def _not(f: Formula) -> Formula:
    if isinstance(f, Top):
        return FALSE
    if isinstance(f, Bottom):
        return TRUE
    if isinstance(f, Not):
        return f.arg
    return Not(f)


def _and(parts: list[Formula]) -> Formula:
    return _combine(And, parts, unit=TRUE, zero=FALSE)


def _or(parts: list[Formula]) -> Formula:
    return _combine(Or, parts, unit=FALSE, zero=TRUE)


def _combine(kind: type[And] | type[Or], parts: list[Formula], unit: Formula, zero: Formula) -> Formula:
    """An n-ary ``&`` or ``|``, flattened, without duplicates, its unit or a part another
    part implies (in ``|``) or is implied by (in ``&``); ``zero`` absorbs."""
    flat: list[Formula] = []
    for part in parts:
        if part == zero:
            return zero
        if part != unit:
            flat.extend(part.args if isinstance(part, kind) else (part,))
    flat = _without_subsumed(kind, list(dict.fromkeys(flat)))
    if not flat:
        return unit
    return flat[0] if len(flat) == 1 else kind(tuple(flat))


def _without_subsumed(kind: type[And] | type[Or], parts: list[Formula]) -> list[Formula]:
    """Of ``F[I]x`` and ``F[J]x`` with ``I`` inside ``J``, the first implies the second (and
    ``G[J]x`` implies ``G[I]x``), also at a trace's end: ``&`` keeps the stronger, ``|`` the
    weaker. Progression makes such pairs every step ("a, then b within 10 s" leaves one
    pending copy of ``F b`` per step ``a`` held), and without this they pile up."""
    if len(parts) < 2:
        return parts

    def implies(a: Formula, b: Formula) -> bool:
        if type(a) is not type(b) or not isinstance(a, (Eventually, Always)) or a.arg != b.arg:
            return False
        inner, outer = (a.interval, b.interval) if isinstance(a, Eventually) else (b.interval, a.interval)
        return outer.lo <= inner.lo and inner.hi <= outer.hi

    keep = []
    for i, part in enumerate(parts):
        # drop `part` if another one makes it redundant (of two equal ones the first stays: they are deduplicated)
        redundant = any(implies(part, other) if kind is Or else implies(other, part)
                        for j, other in enumerate(parts) if j != i and other != part)
        if not redundant:
            keep.append(part)
    return keep


@lru_cache(maxsize=100_000)
def _simplify(f: Formula) -> Formula:
    """One spelling per residual, so that equal monitor states compare equal."""
    return canonical(f)


__all__ = ["decided", "progress", "verdict_at_end"]
