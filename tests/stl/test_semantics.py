import math

import numpy as np
import pytest
from hypothesis import given, settings

from dialoguestl.stl import SignalError, parse, robustness, satisfies
from tests.stl.reference import holds_at, robustness_at
from tests.stl.strategies import formulas, traces


@settings(max_examples=400, deadline=None)
@given(formulas(max_leaves=8), traces(max_length=30))
def test_robustness_matches_reference_at_every_step(formula, trace):
    signals, _ = trace
    n = len(signals["a"])
    got = robustness(formula, signals)
    assert got.shape == (n,)
    expected = [robustness_at(formula, signals, t, n) for t in range(n)]
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-9)


@settings(max_examples=400, deadline=None)
@given(formulas(), traces(max_length=6))
def test_satisfaction_matches_reference_on_short_traces(formula, trace):
    signals, _ = trace
    n = len(signals["a"])
    assert satisfies(formula, signals) == holds_at(formula, signals, 0, n)


@settings(max_examples=200, deadline=None)
@given(formulas(), traces(max_length=25, batch=4))
def test_batch_of_different_lengths_matches_each_trace_alone(formula, trace):
    signals, lengths = trace
    got = robustness(formula, signals, lengths)
    sat = satisfies(formula, signals, lengths)
    for i, n in enumerate(lengths):
        alone = {k: v[i, :n] for k, v in signals.items()}
        np.testing.assert_allclose(got[i, :n], robustness(formula, alone), rtol=0, atol=0)
        assert sat[i] == holds_at(formula, alone, 0, n)


def test_one_sample_trace():
    signals = {"a": [2.0], "b": [-1.0]}
    assert robustness(parse("F[0,5] a"), signals).tolist() == [2.0]
    assert robustness(parse("F[1,5] a"), signals).tolist() == [-math.inf]
    assert robustness(parse("G[1,5] a"), signals).tolist() == [math.inf]
    assert robustness(parse("a U b"), signals).tolist() == [-1.0]
    assert satisfies(parse("b U a"), signals)


def test_zero_robustness_is_satisfied_exactly():
    # a holds (signal 0 >= 0), so !a fails; both robustness values are 0.
    signals = {"a": [0.0, -1.0]}
    assert robustness(parse("a"), signals)[0] == 0
    assert satisfies(parse("a"), signals) is True
    assert satisfies(parse("!a"), signals) is False
    assert satisfies(parse("G[0,0] a & F[0,1] !a"), signals) is True


def test_paper_running_example():
    formula = parse("F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))")
    lamp = [-3, -2, -1, 1, 1, 1, 1, 1]
    cube = [-6, -5, -4, -3, -2, -1, 1, 1]
    assert satisfies(formula, {"lampOn": lamp, "itemOnRobot(purpleCube)": cube})
    assert not satisfies(formula, {"lampOn": lamp, "itemOnRobot(purpleCube)": cube[:6] + [-1, -1]})


@pytest.mark.parametrize(
    ("signals", "lengths", "message"),
    [
        ({}, None, "no signal for atom 'a'"),
        ({"a": [1.0, float("nan")]}, None, "NaN at step 1"),
        ({"a": [[1.0, 2.0]]}, [3], "between 1 and 2"),
        ({"a": [1.0, 2.0]}, [2], "lengths go with a batch"),
        ({"a": []}, None, "T >= 1"),
        ({"a": ["x", 1.0]}, None, "signal 'a' at step 0: 'x' is not a number"),
        ({"a": [[1.0, 2.0], [3.0, None]]}, None, "signal 'a' at trace 1, step 1: None is not a number"),
        ({"a": [True, 0.5]}, None, "signal 'a' at step 1: Booleans and numbers are mixed"),
        ({"a": [[1.0], [2.0, 3.0]]}, None, "the traces of a batch must all have the same number of steps"),
    ],
)
def test_bad_signals_are_named(signals, lengths, message):
    with pytest.raises(SignalError, match=message):
        robustness(parse("a"), signals, lengths)


def test_unbound_parameter_is_an_error():
    with pytest.raises(SignalError, match="unbound parameter"):
        robustness(parse("F[0,tau] a"), {"a": [1.0]})


def test_a_boolean_signal_means_what_it_says():
    # a plain 0 holds (>= 0); False must not
    assert not satisfies(parse("a"), {"a": [False, True]})
    assert satisfies(parse("F[0,1] a"), {"a": [False, True]})
    assert list(robustness(parse("a"), {"a": [True, False]})) == [1.0, -1.0]
    assert list(satisfies(parse("a"), {"a": np.array([[False], [True]])}, lengths=[1, 1])) == [False, True]
