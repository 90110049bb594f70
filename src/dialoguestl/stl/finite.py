"""The finite-trace reading used to learn from demonstrations.

RTAMT's semantics (this package's :func:`~dialoguestl.stl.robustness`) clips every
window at the end of the trace, so ``G[0,10] x`` holds at the last step whatever comes
after. For an invariant over the whole task that is right: a demonstration is a sample,
"never touch the water" cannot wait 1,000 seconds to be shown. For a bounded ``G`` that
starts later ("sit down and stay seated for 10 seconds": ``F(G[0,10] sitting)``) it is
wrong: the demonstration that sits and stops at once would satisfy it, and "no excessive
effort" would then count the positive demonstration's own prefix as enough.

So, for learning, a bounded ``G`` below another temporal operator must see its whole
window inside the trace: ``G[a,b] x`` reads as ``G[a,b] x & F[b,b] true`` (and ``F``
over an empty window fails). A ``G`` at the top (under no temporal operator) keeps the
clipped reading, as does an unbounded one. Only ``G`` read positively is strengthened
(under an even number of negations, not left of ``->``). The selection of candidates,
the prefix negatives, ``dialoguestl check``, the planner and the RL environment read
formulas this way; ``robustness`` and ``satisfies`` themselves stay equal to RTAMT's.
"""

from __future__ import annotations

from dialoguestl.stl.ast import TRUE, Always, And, Eventually, Formula, Implies, Interval, Not, Until, map_children


def finite_reading(formula: Formula) -> Formula:
    """The formula with each later bounded ``G`` made to last its whole window."""
    return _read(formula, inside=False, positive=True)


def _read(formula: Formula, inside: bool, positive: bool) -> Formula:
    match formula:
        case Always(interval, arg):
            body = Always(interval, _read(arg, True, positive))
            if inside and positive and interval.bounded:
                return And((body, Eventually(Interval(interval.hi, interval.hi), TRUE)))
            return body
        case Eventually(interval, arg):
            return Eventually(interval, _read(arg, True, positive))
        case Until(interval, left, right):
            return Until(interval, _read(left, True, positive), _read(right, True, positive))
        case Not(arg):
            return Not(_read(arg, inside, not positive))
        case Implies(left, right):
            return Implies(_read(left, inside, not positive), _read(right, inside, positive))
    return map_children(formula, lambda child: _read(child, inside, positive))
