import numpy as np
from hypothesis import given, settings

from dialoguestl.stl import atoms, parse, satisfies
from dialoguestl.stl.progression import decided, progress, verdict_at_end
from tests.stl.strategies import formulas, traces


def monitor(formula, signals, n):
    residual = formula
    for t in range(n):
        residual = progress(residual, {str(a): bool(signals[str(a)][t] >= 0) for a in atoms(formula)})
    return verdict_at_end(residual)


@settings(max_examples=500, deadline=None)
@given(formulas(max_leaves=8), traces(max_length=12))
def test_progression_agrees_with_the_engine_on_every_prefix(formula, trace):
    signals, _ = trace
    n = len(signals["a"])
    for k in range(1, n + 1):
        prefix = {name: values[:k] for name, values in signals.items()}
        assert monitor(formula, prefix, k) == satisfies(formula, prefix), (str(formula), k)


def test_residuals_of_the_running_example():
    f = parse("F[0,3](lamp & F[0,2] cube)")
    r = progress(f, {"lamp": True, "cube": False})
    assert str(r) == "F[0,1](cube) | F[0,2](F[0,2](cube) & lamp)"
    assert verdict_at_end(r) is False and decided(r) is None
    r = progress(r, {"lamp": False, "cube": True})
    assert decided(r) is True


def test_bounded_residuals_are_finitely_many():
    f = parse("F[0,6](a U[0,3] b)")
    seen, frontier = {f}, [f]
    rng = np.random.default_rng(0)
    for _ in range(200):
        r = frontier[rng.integers(len(frontier))]
        nxt = progress(r, {"a": bool(rng.integers(2)), "b": bool(rng.integers(2))})
        if nxt not in seen:
            seen.add(nxt)
            frontier.append(nxt)
    assert len(seen) < 60


def test_pending_copies_that_another_covers_are_dropped():
    f = parse("F[0,30](a & F[0,10] b)")
    residual = f
    for _ in range(20):  # a holds for 20 steps: each step leaves a copy of F b, each covered by the newest
        residual = progress(residual, {"a": True, "b": False})
    assert str(residual) == "F[0,10](F[0,10](b) & a) | F[0,9](b)"
    g = progress(parse("G[0,5] a & G[2,3] a"), {"a": True})
    assert str(g) == "G[0,4](a)"
