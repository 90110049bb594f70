"""The exact planner: breadth-first search over (world state, monitor state) for the
shortest action sequence whose trace satisfies the formula, or a proof that none does
within the horizon. The monitor state is the progression residual, which also carries
the time (its bounds shrink each step)."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

from dialoguestl.domain import DemoError, Domain
from dialoguestl.rl.env import horizon
from dialoguestl.stl import Formula, atoms
from dialoguestl.stl.progression import progress, verdict_at_end

MAX_NODES = 2_000_000


@dataclass(frozen=True)
class Plan:
    actions: tuple[str, ...] | None  # None: no plan exists within the horizon
    explored: int
    horizon: int
    complete: bool  # the search covered everything (a "no" is a proof)


def plan(domain: Domain, formula: Formula, overrides: dict | None = None, start=None, max_nodes: int = MAX_NODES) -> Plan:
    wanted = atoms(formula)
    limit = int(min(horizon(formula), 1_000))

    def holds(state):
        return {str(a): domain.signal(a, state) >= 0 for a in wanted}

    state = start if start is not None else domain.initial_state(overrides)
    root = (state, progress(formula, holds(state)))
    if verdict_at_end(root[1]):
        return Plan((), 1, limit, True)
    parents = {root: None}
    frontier = deque([(root, 0)])
    while frontier:
        node, depth = frontier.popleft()
        if depth >= limit:
            continue
        state, residual = node
        for action in domain.actions:
            try:
                after = domain.step(state, action)
            except DemoError:
                continue
            child = (after, progress(residual, holds(after)))
            if child in parents or str(child[1]) == "false":
                continue
            parents[child] = (node, action)
            if verdict_at_end(child[1]):
                return Plan(_path(parents, child), len(parents), limit, True)
            if len(parents) >= max_nodes:
                return Plan(None, len(parents), limit, False)
            frontier.append((child, depth + 1))
    return Plan(None, len(parents), limit, True)


def _path(parents: dict, node) -> tuple[str, ...]:
    actions = []
    while parents[node] is not None:
        node, action = parents[node]
        actions.append(action)
    return tuple(reversed(actions))
