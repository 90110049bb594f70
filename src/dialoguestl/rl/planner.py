"""The exact planner: the shortest action sequence whose trace satisfies the formula, or
a proof that none does within the horizon.

A* over (world state, monitor state), where the monitor state is the progression
residual (it also carries the time: its bounds shrink each step), and world states that
differ only where the formula's atoms cannot see (:meth:`Domain.relevant_part`: a lamp
toggled on the way to a cube) are one node. The heuristic is a
lower bound on the actions still needed, from the residual's pending obligations and
the domain's lower bound on how many actions each atom needs before it can hold
(:meth:`Domain.steps_to_hold`); with no such bound from the domain it is 0 and the
search is breadth-first. The bound is admissible, so the first plan taken from the
queue is a shortest one; a node whose bound exceeds the horizon is pruned, which is
also what makes most "no plan" answers quick.
"""

from __future__ import annotations

import heapq
import itertools
import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

from dialoguestl.domain import DemoError, Domain
from dialoguestl.rl.env import horizon
from dialoguestl.stl import Formula, atoms, finite_reading
from dialoguestl.stl.ast import Always, And, Atom, Bottom, Eventually, Implies, Not, Or, Top, Until
from dialoguestl.stl.progression import progress, verdict_at_end

MAX_NODES = 500_000  # states kept in memory, each a few hundred bytes
PROGRESS_EVERY = 5_000  # expansions between progress reports


@dataclass(frozen=True)
class Plan:
    actions: tuple[str, ...] | None  # None: no plan exists within the horizon (or none was found)
    explored: int
    horizon: int
    complete: bool  # the search covered everything it had to (a "no" is a proof)
    stopped: str | None = None  # why an incomplete search stopped: "node limit" or "time limit"


def plan(domain: Domain, formula: Formula, overrides: dict | None = None, start=None, max_nodes: int = MAX_NODES,
         seconds: float | None = None, progress_report: Callable[[int, int], None] | None = None) -> Plan:
    """The shortest plan; ``seconds`` bounds the search's time, ``progress_report(explored,
    depth bound)`` is called now and then while it runs."""
    formula = finite_reading(formula)
    wanted = atoms(formula)
    limit = int(min(horizon(formula), 1_000))
    deadline = None if seconds is None else time.monotonic() + seconds

    names = [str(a) for a in wanted]
    progressed: dict = {}  # (residual, which atoms hold) -> the next residual: few of each, met again and again

    def step_monitor(residual: Formula, state) -> Formula:
        valuation = tuple(domain.signal(a, state) >= 0 for a in wanted)
        key = (residual, valuation)
        if key not in progressed:
            progressed[key] = progress(residual, dict(zip(names, valuation)))
        return progressed[key]

    estimate = Bound(domain, wanted)

    def key(state, residual) -> tuple:  # states the atoms cannot tell apart are one node
        return domain.relevant_part(state, wanted), residual

    # Dominance: of two nodes at the same world part whose residuals differ only in their
    # time windows, the one reached no later with windows no harder needs no more actions
    # to finish, so the other is dropped (the residual's windows shrink each step, so
    # without this every arrival time at a cell is a node of its own).
    frontier: dict[tuple, list[_Entry]] = {}  # (world part, residual's shape) -> the nodes kept
    entries: dict[tuple, _Entry] = {}

    def admit(node_key: tuple, depth: int) -> bool:
        part, residual = node_key
        shape, windows = _shape(residual)
        kept = frontier.setdefault((part, shape), [])
        if any(e.depth <= depth and _no_harder(e.windows, windows) for e in kept if e.alive):
            return False
        for e in kept:
            if e.alive and depth <= e.depth and _no_harder(windows, e.windows):
                e.alive = False
        kept[:] = [e for e in kept if e.alive]
        entries[node_key] = entry = _Entry(depth, windows)
        kept.append(entry)
        return True

    state = start if start is not None else domain.initial_state(overrides)
    root = (state, step_monitor(formula, state))
    admit(key(*root), 0)
    parents = {key(*root): None}
    order = itertools.count()  # ties: deeper first (closer to a goal), then first come
    queue = [(estimate(*root), 0, next(order), root)]
    expanded = 0
    while queue:
        bound, negative_depth, _, node = heapq.heappop(queue)
        depth = -negative_depth
        node_key = key(*node)
        if not entries[node_key].alive or entries[node_key].depth < depth:
            continue  # dominated, or reached again by a shorter way, since it was queued
        if verdict_at_end(node[1]):
            return Plan(_path(parents, node_key), len(parents), limit, True)
        expanded += 1
        if expanded % PROGRESS_EVERY == 0:
            if progress_report is not None:
                progress_report(len(parents), int(bound))
            if deadline is not None and time.monotonic() > deadline:
                return Plan(None, len(parents), limit, False, "time limit")
        if depth >= limit:
            continue
        state, residual = node
        for action in domain.actions:
            try:
                after = domain.step(state, action)
            except DemoError:
                continue
            child = (after, step_monitor(residual, after))
            if isinstance(child[1], Bottom):
                continue
            total = depth + 1 + estimate(*child)
            if total > limit:
                continue  # cannot be done within the horizon from there
            child_key = key(*child)
            if len(entries) >= max_nodes and child_key not in entries:
                return Plan(None, len(parents), limit, False, "node limit")
            if not admit(child_key, depth + 1):
                continue
            parents[child_key] = (node_key, action)
            heapq.heappush(queue, (total, -(depth + 1), next(order), child))
    return Plan(None, len(parents), limit, True)


class Bound:
    """The planner's lower bound on the actions still needed before a trace may end with a
    residual met, from a state: each pending obligation's atoms' deficits
    (:meth:`Domain.steps_to_hold`), the way between the steps of a sequence of places
    (:meth:`Domain.steps_between`), and between two things still to be made to hold, in
    whichever order (:meth:`Domain.steps_apart`). Admissible: no plan is shorter."""

    def __init__(self, domain: Domain, wanted) -> None:
        self.domain = domain
        self.wanted = tuple(wanted)
        self._between: dict = {}
        self._lasting: dict = {}
        self._needed: dict = {}

    def _gap(self, first: Atom, then: Atom) -> int:  # (the same few pairs, asked again and again)
        if (first, then) not in self._between:
            self._between[first, then] = self.domain.steps_between(first, then)
        return self._between[first, then]

    def _lasts(self, formula: Formula) -> float:  # (a residual's, the same at every state)
        if formula not in self._lasting:
            self._lasting[formula] = _lasts(formula, self._gap)
        return self._lasting[formula]

    def __call__(self, state, residual: Formula) -> float:
        domain = self.domain
        deficits = {a: domain.steps_to_hold(a, state) for a in self.wanted}
        key = (residual, *deficits.values())  # (states at the same distances from every atom: one bound)
        if key not in self._needed:
            self._needed[key] = _actions_needed(residual, deficits, self._lasts)
        # two things still to be made to hold, in whichever order: the way to one, then to the other
        pending = [a for a in _must(residual) if deficits[a] > 0]
        both = max((min(deficits[a] + domain.steps_apart(a, b, state), deficits[b] + domain.steps_apart(b, a, state))
                    for a, b in itertools.combinations(pending, 2)), default=0)
        return max(self._needed[key], both)


@dataclass
class _Entry:
    depth: int
    windows: tuple
    alive: bool = True


def _no_harder(first: tuple, second: tuple) -> bool:
    """Whether windows ``first`` make the residual no harder than ``second`` (same shape):
    each eventually/until window contains the other's, each always window lies inside
    it (the other way round under a negation)."""
    for (wider_is_easier, lo1, hi1), (_, lo2, hi2) in zip(first, second):
        if wider_is_easier:
            if lo1 > lo2 or hi1 < hi2:
                return False
        elif lo1 < lo2 or hi1 > hi2:
            return False
    return True


@lru_cache(maxsize=200_000)
def _shape(residual: Formula, positive: bool = True) -> tuple[tuple, tuple]:
    """The residual with its windows taken out, and the windows in a fixed order, each
    with whether a wider one makes the residual easier."""
    match residual:
        case Eventually(interval, arg) | Always(interval, arg):
            shape, windows = _shape(arg, positive)
            easier_wider = positive == isinstance(residual, Eventually)
            return (type(residual).__name__, shape), ((easier_wider, interval.lo, interval.hi), *windows)
        case Until(interval, left, right):
            (left_shape, left_windows), (right_shape, right_windows) = _shape(left, positive), _shape(right, positive)
            return ("U", left_shape, right_shape), ((positive, interval.lo, interval.hi), *left_windows, *right_windows)
        case And(args) | Or(args):
            parts = sorted((_shape(a, positive) for a in args), key=lambda part: (repr(part[0]), part[1]))
            return (type(residual).__name__, tuple(p[0] for p in parts)), tuple(w for p in parts for w in p[1])
        case Not(arg):
            shape, windows = _shape(arg, not positive)
            return ("!", shape), windows
        case Implies(left, right):
            (left_shape, left_windows), (right_shape, right_windows) = _shape(left, not positive), _shape(right, positive)
            return ("->", left_shape, right_shape), (*left_windows, *right_windows)
    return (str(residual),), ()


def _actions_needed(residual: Formula, deficits: dict[Atom, int], lasts: Callable[[Formula], float]) -> float:
    """A lower bound on the actions before the trace may end with the residual met. The
    residual is about the samples from the next one on (one action away); an atom can
    hold no earlier than its deficit (actions) from now."""
    match residual:
        case Top() | Always():
            return 0
        case Bottom():
            return math.inf
        case Eventually(interval, arg) | Until(interval, _, arg):
            earliest = max(1 + interval.lo, _earliest(arg, deficits))
            if earliest > 1 + interval.hi:
                return math.inf
            # each atom that must hold at some later sample, whatever the order (a later step's
            # deficit, which the earliest sample of the first step does not see)
            return max(earliest + lasts(arg), max((deficits[a] for a in _must(arg)), default=0))
        case And(args):
            return max(_actions_needed(a, deficits, lasts) for a in args)
        case Or(args):
            return min(_actions_needed(a, deficits, lasts) for a in args)
    return 0  # negations and implications: no bound


@lru_cache(maxsize=100_000)
def _must(formula: Formula) -> frozenset[Atom]:
    """The atoms that hold at some sample from now on in every trace that satisfies the
    formula (each step of a sequence, each part of a conjunction, what every choice has)."""
    match formula:
        case Atom():
            return frozenset({formula})
        case And(args):
            return frozenset().union(*map(_must, args))
        case Or(args):
            return frozenset.intersection(*map(_must, args))
        case Eventually(_, arg) | Until(_, _, arg):
            return _must(arg)
    return frozenset()  # an always holds from now (its atoms' deficits are 0), negations: nothing


def _earliest(formula: Formula, deficits: dict[Atom, int]) -> float:
    """A lower bound on the first sample (0 is now) at which ``formula`` can hold."""
    match formula:
        case Atom():
            return deficits[formula]
        case Bottom():
            return math.inf
        case And(args):
            return max(_earliest(a, deficits) for a in args)
        case Or(args):
            return min(_earliest(a, deficits) for a in args)
        case Eventually(interval, arg) | Until(interval, _, arg):
            return max(0, _earliest(arg, deficits) - interval.hi)
        case Always(interval, arg):
            return max(0, _earliest(arg, deficits) - interval.lo)
        case Not() | Implies() | Top():
            return 0
    return 0


def _lasts(formula: Formula, gap: Callable[[Atom, Atom], int], now: tuple[Atom, ...] = ()) -> float:
    """A lower bound on the samples a trace needs after one at which ``formula`` holds:
    what it brings about later must be seen ("deliver it, then keep the light on for 30
    seconds": 30 more samples, by the finite reading's ``F[30,30](true)``), and no sooner
    than the way from where the robot is then (``now``: the atoms holding with it) to where
    the next step holds ("landmark 1, then landmark 2": the way between them)."""
    match formula:
        case Eventually(interval, arg) | Until(interval, _, arg):
            return max(interval.lo, _wait(now, arg, gap)) + _lasts(arg, gap)
        case And(args):
            here = (*now, *(a for a in args if isinstance(a, Atom)))
            return max(_lasts(a, gap, here) for a in args)
        case Or(args):
            return min(_lasts(a, gap, now) for a in args)
    return 0  # an atom, an always (met by a trace that ends), negations and implications


def _wait(now: tuple[Atom, ...], formula: Formula, gap: Callable[[Atom, Atom], int]) -> float:
    """A lower bound on the actions from a state where the atoms ``now`` hold to one where
    ``formula`` does."""
    match formula:
        case Atom():
            return max((gap(a, formula) for a in now), default=0)
        case And(args):
            return max(_wait(now, a, gap) for a in args)
        case Or(args):
            return min(_wait(now, a, gap) for a in args)
    return 0


def _path(parents: dict, node) -> tuple[str, ...]:
    actions = []
    while parents[node] is not None:
        node, action = parents[node]
        actions.append(action)
    return tuple(reversed(actions))
