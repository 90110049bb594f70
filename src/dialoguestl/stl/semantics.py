"""Quantitative robustness and exact Boolean satisfaction on discrete-time traces.

Both are one evaluator over a lattice: robustness uses (R ∪ {±inf}, max, min, -x) and
satisfaction ({False, True}, or, and, not) with an atom true iff its signal is >= 0, so
a robustness of exactly 0 is never misread. Matches RTAMT's discrete-time offline
semantics, including its conventions at the end of a trace.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from dialoguestl.stl import windows
from dialoguestl.stl.ast import (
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
    Param,
    Top,
    Until,
    atoms,
)


class SignalError(ValueError):
    """Signals that do not fit the formula: a missing atom, a bad shape, a NaN."""


@dataclass(frozen=True)
class Lattice:
    bottom: object
    top: object
    dtype: type
    lift: Callable[[np.ndarray], np.ndarray]
    negate: Callable[[np.ndarray], np.ndarray]
    join: Callable = np.maximum
    meet: Callable = np.minimum


ROBUSTNESS = Lattice(-np.inf, np.inf, np.float64, lambda signal: signal, np.negative)
BOOLEAN = Lattice(False, True, np.bool_, lambda signal: signal >= 0, np.logical_not)


def robustness(formula: Formula, signals: Mapping[str, object], lengths=None) -> np.ndarray:
    """Robustness at every step: shape ``(T,)`` for 1-D signals, ``(N, T)`` for a batch.

    ``signals`` maps each atom's printed text to its samples; for a batch, ``lengths``
    gives each trace's true length and values past it are ignored (and undefined in the
    result).
    """
    batch, valid, single = _prepare(formula, signals, lengths)
    values = _Evaluator(ROBUSTNESS, batch, valid).value(formula)
    return values[:, 0].copy() if single else np.ascontiguousarray(values.T)


def satisfies(formula: Formula, signals: Mapping[str, object], lengths=None):
    """Boolean satisfaction at ``t = 0``: a bool, or one bool per trace of a batch."""
    batch, valid, single = _prepare(formula, signals, lengths)
    values = _Evaluator(BOOLEAN, batch, valid).value(formula)[0]
    return bool(values[0]) if single else values


def satisfies_each(formulas: Sequence[Formula], signals: Mapping[str, object], lengths=None) -> np.ndarray:
    """Boolean satisfaction at ``t = 0`` of many formulas on the same signals, in one pass
    that evaluates each sub-formula they share once: shape ``(len(formulas),)`` for 1-D
    signals, ``(len(formulas), N)`` for a batch."""
    batch, valid, single = _prepare(And(tuple(formulas)) if len(formulas) > 1 else formulas[0], signals, lengths) \
        if formulas else _prepare(Top(), signals, lengths)
    evaluator = _Evaluator(BOOLEAN, batch, valid)
    values = np.array([evaluator.value(formula)[0] for formula in formulas], dtype=bool).reshape(len(formulas), -1)
    return values[:, 0].copy() if single else values


def _prepare(formula: Formula, signals: Mapping[str, object], lengths):
    needed = sorted({str(atom) for atom in _atoms(formula)})
    arrays: dict[str, np.ndarray] = {}
    shape = None
    for name in needed:
        if name not in signals:
            raise SignalError(f"no signal for atom {name!r}")
        array = _samples(name, signals[name])
        if array.ndim not in (1, 2) or array.shape[-1] == 0:
            raise SignalError(f"signal {name!r} must have shape (T,) or (N, T) with T >= 1, not {array.shape}")
        if shape is not None and array.shape != shape:
            raise SignalError(f"signal {name!r} has shape {array.shape}, the others {shape}")
        shape = array.shape
        arrays[name] = array
    if shape is None:  # no atoms at all: the lengths alone fix the shape
        shape = _shape_without_atoms(signals, lengths)
    single = len(shape) == 1
    n_traces, n_steps = (1, shape[0]) if single else shape
    if single and lengths is not None:
        raise SignalError("lengths go with a batch of signals of shape (N, T)")
    lengths = np.full(n_traces, n_steps) if lengths is None else np.asarray(lengths)
    if lengths.shape != (n_traces,) or not np.issubdtype(lengths.dtype, np.integer):
        raise SignalError(f"lengths must be {n_traces} whole numbers, got shape {lengths.shape}")
    if lengths.size and (lengths.min() < 1 or lengths.max() > n_steps):
        raise SignalError(f"every length must be between 1 and {n_steps}")
    valid = np.arange(n_steps)[:, None] < lengths[None, :]  # time-major, as the kernels
    batch = {}
    for name, array in arrays.items():
        array = array.reshape(n_traces, n_steps).T  # a view: numpy keeps the layout through every kernel
        bad = np.isnan(array) & valid
        if bad.any():
            step, trace = map(int, np.argwhere(bad)[0])
            where = f"step {step}" if single else f"trace {trace}, step {step}"
            raise SignalError(f"signal {name!r} is NaN at {where}")
        batch[name] = array
    return batch, valid, single


def _samples(name: str, values: object) -> np.ndarray:
    """A signal as floats. A Boolean signal means what it says: ``True`` holds (+1) and
    ``False`` does not (-1), where a plain 0 would count as holding. A sample that is not
    a number, or Booleans mixed with numbers, is named by its place."""
    if isinstance(values, (list, tuple)):
        kinds = set()
        for place, sample in _places(values):
            if isinstance(sample, (bool, np.bool_)):
                kinds.add("Boolean")
            elif isinstance(sample, (int, float, np.integer, np.floating)):
                kinds.add("number")
            else:
                raise SignalError(f"signal {name!r} at {place}: {sample!r} is not a number")
            if len(kinds) == 2:
                raise SignalError(f"signal {name!r} at {place}: Booleans and numbers are mixed")
    try:
        array = np.asarray(values)
    except ValueError:
        raise SignalError(f"signal {name!r}: the traces of a batch must all have the same number of steps") from None
    if array.dtype == np.bool_:
        return np.where(array, 1.0, -1.0)
    if array.dtype.kind not in "iuf":
        raise SignalError(f"signal {name!r} must hold numbers or Booleans, not {array.dtype}")
    return array.astype(np.float64)


def _places(values: list | tuple, trace: int | None = None):
    """(where, sample) for the samples of a signal, or of a batch of them."""
    for index, sample in enumerate(values):
        if isinstance(sample, (list, tuple)) and trace is None:
            for place, inner in _places(sample, index):
                yield place, inner
        else:
            yield (f"step {index}" if trace is None else f"trace {trace}, step {index}"), sample


def _shape_without_atoms(signals: Mapping[str, object], lengths) -> tuple[int, ...]:
    for array in signals.values():
        return np.shape(array)
    if lengths is not None:
        lengths = np.asarray(lengths)
        return (len(lengths), int(lengths.max()))
    return (1,)


def _atoms(formula: Formula):
    for atom in atoms(formula):
        if any(isinstance(arg, Param) for arg in atom.args):
            raise SignalError(f"atom {atom} has an unbound parameter")
        yield atom


class _Evaluator:
    """One bottom-up pass; shared sub-formulas are evaluated once."""

    def __init__(self, lattice: Lattice, signals: dict[str, np.ndarray], valid: np.ndarray) -> None:
        self.lattice = lattice
        self.signals = signals
        self.valid = valid
        self.complete = bool(valid.all())  # no trace ends early: nothing to pad
        self.memo: dict[Formula, np.ndarray] = {}

    def value(self, formula: Formula) -> np.ndarray:
        if formula not in self.memo:
            self.memo[formula] = self._compute(formula)
        return self.memo[formula]

    def _padded(self, formula: Formula, pad) -> np.ndarray:
        values = self.value(formula)
        return values if self.complete else np.where(self.valid, values, pad)

    def _compute(self, formula: Formula) -> np.ndarray:
        lat = self.lattice
        match formula:
            case Top():
                return np.full(self.valid.shape, lat.top, dtype=lat.dtype)
            case Bottom():
                return np.full(self.valid.shape, lat.bottom, dtype=lat.dtype)
            case Atom():
                return lat.lift(self.signals[str(formula)])
            case Not(arg):
                return lat.negate(self.value(arg))
            case And(args):
                return functools.reduce(lat.meet, [self.value(arg) for arg in args])
            case Or(args):
                return functools.reduce(lat.join, [self.value(arg) for arg in args])
            case Implies(left, right):
                return lat.join(lat.negate(self.value(left)), self.value(right))
            case Eventually(interval, arg):
                lo, hi = _numeric(interval)
                return windows.window(lat.join, self._padded(arg, lat.bottom), lo, hi, lat.bottom)
            case Always(interval, arg):
                lo, hi = _numeric(interval)
                return windows.window(lat.meet, self._padded(arg, lat.top), lo, hi, lat.top)
            case Until(interval, left, right):
                lo, hi = _numeric(interval)
                return windows.until(
                    lat.join,
                    lat.meet,
                    self._padded(left, lat.top),
                    self._padded(right, lat.bottom),
                    lo,
                    hi,
                    lat.bottom,
                    lat.top,
                )
        raise TypeError(f"not a formula: {formula!r}")


def _numeric(interval: Interval) -> tuple[int, float]:
    if isinstance(interval.lo, Param) or isinstance(interval.hi, Param):
        raise SignalError(f"interval of a formula has an unbound parameter: [{interval.lo},{interval.hi}]")
    return int(interval.lo), interval.hi
