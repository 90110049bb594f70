"""Sliding-window kernels over the time axis of a batch of traces.

Arrays are time-major, shape ``(T, N)``: a shift in time is a contiguous block of rows.
Every kernel is a fixed number of whole-array numpy passes: no Python loop over traces
or time steps. Positions past the end of the array read as ``pad``.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

Reducer = Callable[..., np.ndarray]  # np.maximum or np.minimum (any dtype they take)


def shift(values: np.ndarray, offset: int, pad) -> np.ndarray:
    """``out[t] = values[t + offset]``, or ``pad`` past the end."""
    n_steps = values.shape[0]
    if offset == 0:
        return values
    out = np.full_like(values, pad)
    if offset < n_steps:
        out[: n_steps - offset] = values[offset:]
    return out


DOUBLING_MAX_WIDTH = 32


def sliding(reduce: Reducer, values: np.ndarray, width: int, pad) -> np.ndarray:
    """``out[t] = reduce(values[t : t + width])``, with ``pad`` past the end; O(T).

    Narrow windows double up (at most five whole-array passes, as ``reduce`` is
    idempotent); wider ones use van Herk/Gil-Werman, whose cost does not grow with the
    window.
    """
    n_steps = values.shape[0]
    width = min(width, n_steps)
    if width == 1:
        return values
    if width == n_steps:
        return reduce.accumulate(values[::-1], axis=0)[::-1]
    if width <= DOUBLING_MAX_WIDTH:
        return _doubling(reduce, values, width)
    return _van_herk(reduce, values, width, pad)


def _doubling(reduce: Reducer, values: np.ndarray, width: int) -> np.ndarray:
    out, span = values, 1
    while span * 2 <= width:
        out, span = _reduce_ahead(reduce, out, span), span * 2
    return out if span == width else _reduce_ahead(reduce, out, width - span)


def _reduce_ahead(reduce: Reducer, values: np.ndarray, offset: int) -> np.ndarray:
    """``reduce(values[t], values[t + offset])``; past the end only ``values[t]`` counts."""
    out = np.empty_like(values)
    out[-offset:] = values[-offset:]
    reduce(values[:-offset], values[offset:], out=out[:-offset])
    return out


def _van_herk(reduce: Reducer, values: np.ndarray, width: int, pad) -> np.ndarray:
    """The time axis is cut into blocks of ``width``; a window is the suffix of one block
    and the prefix of the next, both read off per-block running reductions. Position in
    the block is the middle axis, so each accumulation step is one pass over all blocks."""
    n_steps, n_traces = values.shape
    n_blocks = -(-(n_steps + width - 1) // width)
    padded = np.full((n_blocks * width, n_traces), pad, dtype=values.dtype)
    padded[:n_steps] = values
    blocks = padded.reshape(n_blocks, width, n_traces)
    prefix = reduce.accumulate(blocks, axis=1).reshape(-1, n_traces)
    suffix = reduce.accumulate(blocks[:, ::-1], axis=1)[:, ::-1].reshape(-1, n_traces)
    return reduce(suffix[:n_steps], prefix[width - 1 : width - 1 + n_steps])


def window(reduce: Reducer, values: np.ndarray, lo: int, hi: float, pad) -> np.ndarray:
    """``out[t] = reduce(values[t+lo : t+hi+1])``; ``pad`` where that is empty."""
    n_steps = values.shape[0]
    if lo >= n_steps:
        return np.full_like(values, pad)
    width = n_steps if hi == math.inf else int(hi) - lo + 1
    return shift(sliding(reduce, values, width, pad), lo, pad)


def until(
    join: Reducer, meet: Reducer, left: np.ndarray, right: np.ndarray, lo: int, hi: float, bottom, top
) -> np.ndarray:
    """Discrete-time ``left U[lo,hi] right``, the max over ``t'`` in ``[t+lo, t+hi]`` of
    ``min(right[t'], min(left[t : t']))``, in O(T log(hi - lo)).

    ``left`` past a trace's end must read ``top`` and ``right`` ``bottom``. Writing
    ``f_j(v) = join(right[j], meet(left[j], v))``, the value at ``s`` of ``U[0,W]`` is
    ``f_s(f_{s+1}(... f_{s+W-1}(right[s+W])))``. Such clamp maps compose into clamp maps,
    so windows of ``2**k`` maps are built by doubling and ``W`` is assembled from its bits.
    The ``lo`` prefix, where only ``left`` is required, factors out as ``G[0,lo-1] left``.
    """
    n_steps = left.shape[0]
    if lo >= n_steps:
        return np.full_like(right, bottom)
    span = n_steps - 1 if hi == math.inf else min(int(hi) - lo, n_steps - 1)

    # (p, q) stands for v -> join(p, meet(q, v)); identity is (bottom, top).
    def compose(first: tuple, second: tuple) -> tuple:
        p1, q1 = first
        p2, q2 = second
        return join(p1, meet(q1, p2)), meet(q1, q2)

    def shifted(pair: tuple, offset: int) -> tuple:
        return shift(pair[0], offset, bottom), shift(pair[1], offset, top)

    level = (right, left)  # the single maps f_s
    acc = (np.full_like(right, bottom), np.full_like(left, top))
    offset = 0
    levels = []
    for k in range(max(span.bit_length(), 1)):
        levels.append(level)
        level = compose(level, shifted(level, 1 << k))
    for k in reversed(range(span.bit_length())):
        if span >> k & 1:
            acc = compose(acc, shifted(levels[k], offset))
            offset += 1 << k
    p, q = acc
    inner = join(p, meet(q, shift(right, span, bottom)))
    result = shift(inner, lo, bottom)
    if lo > 0:
        result = meet(result, window(meet, left, 0, lo - 1, top))
    return result
