"""Selection: candidates against examples (positive and negative traces) in batches."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from dialoguestl.domain import Domain
from dialoguestl.domain.benchmark import is_invariant
from dialoguestl.stl import (
    Always,
    Eventually,
    Formula,
    atoms,
    bind,
    finite_reading,
    flattened,
    parameters,
    satisfies,
    satisfies_each,
)
from dialoguestl.stl.ast import Param, Until, children, map_children


@dataclass(frozen=True)
class Example:
    demo: tuple[str, ...]
    accept: bool
    description: str  # "positive demo 1", "prefix of positive demo 1 (3 actions)", ...
    prefix: bool = False  # a "no excessive effort" negative: not used against invariants
    of: int | None = None  # a prefix's positive demonstration (its index among the examples)


@dataclass
class Examples:
    """Demonstrations replayed once; signals computed once per atom. A prefix of a
    demonstration is a row over the demonstration's own trace, not a trace of its own."""

    domain: Domain
    overrides: dict
    items: list[Example] = field(default_factory=list)
    sources: list[list] = field(default_factory=list)  # the whole traces the examples are rows of
    rows: list[tuple[int, int]] = field(default_factory=list)  # each example's (source, length in states)
    _signals: dict = field(default_factory=dict)
    _loosest: dict = field(default_factory=dict)

    @classmethod
    def from_demos(cls, domain: Domain, overrides: dict, positives: Sequence[Sequence[str]],
                   negatives: Sequence[Sequence[str]] = ()) -> Examples:
        examples = cls(domain, dict(overrides))
        for number, demo in enumerate(positives, start=1):
            whole = len(examples.items)
            examples.add(Example(tuple(demo), True, f"positive demo {number}"))
            source = len(examples.sources) - 1
            for k in range(1, len(demo)):  # its strict prefixes: k actions, k + 1 states
                examples.add(Example(tuple(demo[:k]), False, f"the first {k} action(s) of positive demo {number}",
                                     True, whole), source=(source, k + 1))
        for number, demo in enumerate(negatives, start=1):
            examples.add(Example(tuple(demo), False, f"negative demo {number}"))
        return examples

    def add(self, example: Example, trace=None, source: tuple[int, int] | None = None) -> None:
        """An example with its trace (replayed if not given), or as the first states of a
        trace added before (``source``: its number and the states taken)."""
        self.items.append(example)
        if source is None:
            self.sources.append(trace if trace is not None else self.domain.replay(list(example.demo), self.overrides))
            source = (len(self.sources) - 1, len(self.sources[-1]))
        self.rows.append(source)
        self._signals.clear()
        self._loosest.clear()

    @property
    def traces(self) -> list[list]:
        """Each example's trace."""
        return [self.sources[trace][:length] for trace, length in self.rows]

    def loosest(self, formula: Formula, horizon: int | None = None) -> Formula:
        """The parametric formula at its most permissive bounds for these examples: every
        ``F`` and ``U`` bound, and a ``G`` over the whole task, at the horizon; a ``G`` kept
        after something is reached ("... and stay seated for k seconds") at the longest
        ``k`` every accepted example still satisfies (a longer one would rule out the
        demonstrations, a shorter one lets their prefixes through)."""
        horizon = self.horizon if horizon is None else horizon
        key = (formula, horizon)
        if key not in self._loosest:
            kept = _kept_parameters(formula)
            bounds = {p.name: horizon for p in parameters(formula) if p.name not in kept}
            accepted = np.array([example.accept for example in self.items])
            for name in kept:
                low, high = 0, horizon  # the positives hold at `low`; find the largest such
                while low < high:
                    middle = (low + high + 1) // 2
                    trial = bind(formula, {**bounds, **dict.fromkeys(kept, 0), name: middle})
                    if self.verdicts(trial)[accepted].all():
                        low = middle
                    else:
                        high = middle - 1
                bounds[name] = low
            self._loosest[key] = bind(formula, bounds)
        return self._loosest[key]

    def signals(self, formula: Formula | Sequence[Formula]):
        """The batch signals of the formulas' atoms (each computed once) and the lengths."""
        every = atoms(formula) if isinstance(formula, Formula) else [a for f in formula for a in atoms(f)]
        wanted = list(dict.fromkeys(a for a in every if str(a) not in self._signals))
        if wanted:
            batch, _ = self.domain.batch_signals(self.sources, wanted, self.rows)
            self._signals.update(batch)
        return self._signals, np.array([length for _, length in self.rows])

    @property
    def horizon(self) -> int:
        return max(length for _, length in self.rows)

    def verdicts(self, formula: Formula) -> np.ndarray:
        """The formula on every example, in the finite-trace reading."""
        signals, lengths = self.signals(formula)
        return np.asarray(satisfies(finite_reading(formula), signals, lengths))

    def verdicts_each(self, formulas: Sequence[Formula]) -> np.ndarray:
        """Every formula on every example in one pass (shared sub-formulas evaluated
        once): shape ``(len(formulas), len(examples))``."""
        if not formulas:
            return np.zeros((0, len(self.items)), dtype=bool)
        signals, lengths = self.signals(formulas)
        read = [finite_reading(f) for f in formulas]
        return np.asarray(satisfies_each(read, signals, lengths)).reshape(len(formulas), len(self.items))

    def ruling_out(self, formula: Formula) -> int | None:
        """The first example the formula gets wrong, or None."""
        return self._first_wrong(formula, self.verdicts(formula))

    def ruling_out_each(self, formulas: Sequence[Formula]) -> list[int | None]:
        """:meth:`ruling_out` of each formula, all evaluated in one pass."""
        return [self._first_wrong(f, row) for f, row in zip(formulas, self.verdicts_each(formulas))]

    def _first_wrong(self, formula: Formula, verdicts) -> int | None:
        invariant = is_invariant(formula)
        for index, (example, verdict) in enumerate(zip(self.items, verdicts)):
            if example.prefix and invariant:
                continue
            if bool(verdict) != example.accept:
                return index
        return None


    def steps_past_done(self, formula: Formula, most: int) -> dict[int, int] | None:
        """A demonstration may go on a few steps after the task is done ("pick up the cube",
        then one more move): then its last prefixes satisfy the formula too, which the
        strict reading counts against it. The steps each positive demonstration goes on
        past the point from which the formula holds on every longer prefix (the examples'
        index -> steps, those with any), if that is at most ``most`` for each and the
        formula gets every other example right; else None."""
        verdicts = self.verdicts(formula)
        accepted_from: dict[int, int] = {}  # positive -> the shortest prefix length of its accepted tail
        for index, (example, verdict) in enumerate(zip(self.items, verdicts)):
            if not example.prefix:
                if bool(verdict) != example.accept:
                    return None
                if example.accept:
                    accepted_from.setdefault(index, len(example.demo))
        for example, verdict in sorted(((e, v) for e, v in zip(self.items, verdicts) if e.prefix),
                                       key=lambda pair: -len(pair[0].demo)):  # longest prefix first
            if bool(verdict) and accepted_from.get(example.of) == len(example.demo) + 1:
                accepted_from[example.of] = len(example.demo)
        past = {}
        for index, start in accepted_from.items():
            shorter = [e for e, v in zip(self.items, verdicts) if e.prefix and e.of == index and len(e.demo) < start
                       and bool(v)]
            steps = len(self.items[index].demo) - start
            if shorter or steps > most:
                return None
            if steps:
                past[index] = steps
        return past


def _kept_parameters(formula: Formula, inside: bool = False) -> list[str]:
    """The parameters of the upper bounds of ``G`` below another temporal operator."""
    found = []
    if isinstance(formula, Always) and inside and isinstance(formula.interval.hi, Param):
        found.append(formula.interval.hi.name)
    temporal = isinstance(formula, (Always, Eventually, Until))
    for child in children(formula):
        found += [name for name in _kept_parameters(child, inside or temporal) if name not in found]
    return found


def simplify(formula: Formula) -> Formula:
    """``F[0,0] x`` and ``G[0,0] x`` are ``x``: an answer of 0 seconds means "at once"; and
    ``a & (b & c)`` is ``a & b & c``."""
    if isinstance(formula, (Eventually, Always)) and formula.interval.lo == 0 and formula.interval.hi == 0:
        return simplify(formula.arg)
    return flattened(map_children(formula, simplify))


__all__ = ["Example", "Examples", "simplify"]
