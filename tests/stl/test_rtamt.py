"""Differential test against RTAMT, the reference STL monitor (discrete time, offline)."""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from dialoguestl.stl import robustness, satisfies
from dialoguestl.stl.ast import Always, And, Atom, Bottom, Eventually, Implies, Not, Or, Top, Until
from tests.stl.strategies import formulas, traces

rtamt = pytest.importorskip("rtamt")

FINITE_INF = 80  # reaches past the end of every test trace (at most 60 steps), so [a,80] means [a,inf]


def to_rtamt(formula, occurrences: list[str]) -> str:
    """RTAMT's spec text; ``occurrences[i]`` is what variable ``p{i}`` stands for.

    Every occurrence of an atom gets its own variable, because RTAMT's bounded ``F``/``G``
    pad their operand's sample list in place: two operators over one shared variable
    list would see each other's padding. Its reserved short names (s, F, G, U) are
    avoided, and true/false, which it lacks, become constant signals.
    """
    match formula:
        case Top() | Bottom() | Atom():
            occurrences.append(str(formula))
            return f"p{len(occurrences) - 1}"
        case Not(arg):
            return f"(not {to_rtamt(arg, occurrences)})"
        case And(args):
            return "(" + " and ".join((to_rtamt(a, occurrences) for a in args)) + ")"
        case Or(args):
            return "(" + " or ".join((to_rtamt(a, occurrences) for a in args)) + ")"
        case Implies(left, right):
            return f"({to_rtamt(left, occurrences)} implies {to_rtamt(right, occurrences)})"
        case Eventually(interval, arg):
            return f"(eventually{_interval(interval)}({to_rtamt(arg, occurrences)}))"
        case Always(interval, arg):
            return f"(always{_interval(interval)}({to_rtamt(arg, occurrences)}))"
        case Until(interval, left, right):
            return f"({to_rtamt(left, occurrences)} until{_interval(interval)} {to_rtamt(right, occurrences)})"
    raise TypeError(formula)


def _interval(interval) -> str:
    if interval.hi == math.inf:
        return "" if interval.lo == 0 else f"[{interval.lo},{FINITE_INF}]"
    return f"[{interval.lo},{interval.hi}]"


def rtamt_robustness(formula, signals: dict[str, np.ndarray]) -> np.ndarray:
    occurrences: list[str] = []
    spec = rtamt.StlDiscreteTimeSpecification()
    spec.spec = to_rtamt(formula, occurrences)
    n = len(signals["a"])
    constants = {"true": [math.inf] * n, "false": [-math.inf] * n}
    dataset = {"time": list(range(n))}
    for i, name in enumerate(occurrences):
        spec.declare_var(f"p{i}", "float")
        dataset[f"p{i}"] = list(constants[name]) if name in constants else [float(v) for v in signals[name]]
    spec.parse()
    return np.array([value for _, value in spec.evaluate(dataset)])


@settings(max_examples=2000, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow])
@given(formulas(max_leaves=10), traces(min_length=2))
def test_robustness_equals_rtamt(formula, trace):
    signals, _ = trace
    ours = robustness(formula, signals)
    theirs = rtamt_robustness(formula, signals)
    np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-9, err_msg=str(formula))
    if theirs[0] != 0:
        assert satisfies(formula, signals) == (theirs[0] > 0), str(formula)
