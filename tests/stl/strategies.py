"""Hypothesis strategies for formulas, intervals and traces."""

from __future__ import annotations

import numpy as np
from hypothesis import strategies as st

from dialoguestl.stl.ast import (
    FALSE,
    INF,
    TRUE,
    Always,
    And,
    Atom,
    Eventually,
    Implies,
    Interval,
    Not,
    Or,
    Param,
    Until,
)

ATOMS = (Atom("a"), Atom("b"), Atom("c"), Atom("robotAt", (7, 4)), Atom("itemOnRobot", ("purpleCube",)))
ATOM_NAMES = tuple(str(atom) for atom in ATOMS)


@st.composite
def intervals(draw, max_bound: int = 70):
    lo = draw(st.integers(0, 8))
    hi = draw(st.one_of(st.just(INF), st.integers(lo, max(lo, max_bound))))
    return Interval(lo, hi)


def formulas(max_leaves: int = 12, with_constants: bool = True, parametric: bool = False):
    leaves = st.sampled_from(ATOMS + ((TRUE, FALSE) if with_constants else ()))
    windows = intervals()
    if parametric:
        param = st.sampled_from([Param("tau1"), Param("tau2")])
        windows = st.one_of(windows, st.builds(Interval, st.just(0), param))
        leaves = st.one_of(leaves, st.builds(lambda x: Atom("robotAt", (x, 4)), param))

    def extend(children):
        many = st.lists(children, min_size=2, max_size=3).map(tuple)
        return st.one_of(
            st.builds(Not, children),
            st.builds(And, many),
            st.builds(Or, many),
            st.builds(Implies, children, children),
            st.builds(Eventually, windows, children),
            st.builds(Always, windows, children),
            st.builds(Until, windows, children, children),
        )

    return st.recursive(leaves, extend, max_leaves=max_leaves)


@st.composite
def traces(draw, min_length: int = 1, max_length: int = 60, batch: int | None = None):
    """Signals for every test atom; small integers make ties and exact zeros common."""
    n_traces = batch or 1
    lengths = draw(st.lists(st.integers(min_length, max_length), min_size=n_traces, max_size=n_traces))
    n_steps = max(lengths)
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    as_integers = draw(st.booleans())
    signals = {}
    for name in ATOM_NAMES:
        values = rng.integers(-3, 4, size=(n_traces, n_steps)) if as_integers else rng.normal(0, 2, (n_traces, n_steps))
        signals[name] = values.astype(float)
    if batch is None:
        return {k: v[0] for k, v in signals.items()}, None
    return signals, np.array(lengths)
