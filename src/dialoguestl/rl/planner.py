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

    def estimate(state, residual) -> float:
        deficits = {name: domain.steps_to_hold(a, state) for name, a in zip(names, wanted)}
        return _actions_needed(residual, deficits)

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


def _actions_needed(residual: Formula, deficits: dict[str, int]) -> float:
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
            return earliest + _lasts(arg) if earliest <= 1 + interval.hi else math.inf
        case And(args):
            return max(_actions_needed(a, deficits) for a in args)
        case Or(args):
            return min(_actions_needed(a, deficits) for a in args)
    return 0  # negations and implications: no bound


def _earliest(formula: Formula, deficits: dict[str, int]) -> float:
    """A lower bound on the first sample (0 is now) at which ``formula`` can hold."""
    match formula:
        case Atom():
            return deficits[str(formula)]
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


def _lasts(formula: Formula) -> int:
    """A lower bound on the samples a trace needs after one at which ``formula`` holds:
    what it brings about later must be seen ("deliver it, then keep the light on for 30
    seconds": 30 more samples, by the finite reading's ``F[30,30](true)``)."""
    match formula:
        case Eventually(interval, arg) | Until(interval, _, arg):
            return interval.lo + _lasts(arg)
        case And(args):
            return max(_lasts(a) for a in args)
        case Or(args):
            return min(_lasts(a) for a in args)
    return 0  # an atom, an always (met by a trace that ends), negations and implications


def _path(parents: dict, node) -> tuple[str, ...]:
    actions = []
    while parents[node] is not None:
        node, action = parents[node]
        actions.append(action)
    return tuple(reversed(actions))
