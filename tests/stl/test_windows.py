import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from dialoguestl.stl import windows


@st.composite
def arrays(draw):
    n_traces = draw(st.integers(1, 3))
    n_steps = draw(st.integers(1, 40))
    seed = draw(st.integers(0, 2**32 - 1))
    return np.random.default_rng(seed).integers(-5, 6, size=(n_traces, n_steps)).astype(float)


@settings(max_examples=300, deadline=None)
@given(arrays(), st.integers(1, 50), st.sampled_from(["max", "min"]))
def test_sliding_matches_brute_force(values, width, kind):
    reduce, pad = (np.maximum, -math.inf) if kind == "max" else (np.minimum, math.inf)
    got = windows.sliding(reduce, values.T, width, pad).T
    n_steps = values.shape[1]
    for t in range(n_steps):
        chunk = values[:, t : t + width]
        expected = chunk.max(axis=1) if kind == "max" else chunk.min(axis=1)
        np.testing.assert_array_equal(got[:, t], expected)


@settings(max_examples=300, deadline=None)
@given(arrays(), st.integers(0, 45), st.one_of(st.just(math.inf), st.integers(0, 50)))
def test_window_matches_brute_force(values, lo, hi):
    hi = max(hi, lo)
    got = windows.window(np.maximum, values.T, lo, hi, -math.inf).T
    n_steps = values.shape[1]
    for t in range(n_steps):
        end = n_steps if hi == math.inf else min(t + hi + 1, n_steps)
        chunk = values[:, t + lo : end]
        expected = chunk.max(axis=1) if chunk.shape[1] else np.full(values.shape[0], -math.inf)
        np.testing.assert_array_equal(got[:, t], expected)


@settings(max_examples=300, deadline=None)
@given(arrays(), st.integers(0, 45), st.one_of(st.just(math.inf), st.integers(0, 50)), st.integers(0, 2**32 - 1))
def test_until_matches_brute_force(left, lo, hi, seed):
    hi = max(hi, lo)
    right = np.random.default_rng(seed).integers(-5, 6, size=left.shape).astype(float)
    got = windows.until(np.maximum, np.minimum, left.T, right.T, lo, hi, -math.inf, math.inf).T
    n_traces, n_steps = left.shape
    for i in range(n_traces):
        for t in range(n_steps):
            end = n_steps - 1 if hi == math.inf else min(t + hi, n_steps - 1)
            best = -math.inf
            for s in range(t + lo, end + 1):
                best = max(best, min(right[i, s], left[i, t:s].min(initial=math.inf)))
            assert got[i, t] == best


def test_sliding_on_booleans():
    values = np.array([[False, True, False, False, True]]).T
    got = windows.sliding(np.maximum, values, 2, False)
    assert got.T.tolist() == [[True, True, False, True, True]]
