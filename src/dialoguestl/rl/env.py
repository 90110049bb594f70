"""A Gymnasium environment for any domain and formula.

The environment owns the world's physics and the formula's monitor (which decides when
the task is over); rewards are wrappers (:mod:`dialoguestl.rl.rewards`). The observation
is the world's features, the normalised time, and the monitor state as one number per
temporal sub-formula (F-MDP style: how much of its time budget the most permissive
pending copy has left), so that a reward from the monitor is Markov.
"""

from __future__ import annotations

from dataclasses import replace

import gymnasium as gym
import numpy as np

from dialoguestl.domain import DemoError, Domain
from dialoguestl.stl import (
    INF,
    Always,
    Eventually,
    Formula,
    Interval,
    Until,
    atoms,
    canonical,
    finite_reading,
    robustness,
    satisfies,
)
from dialoguestl.stl.ast import children, map_children
from dialoguestl.stl.progression import decided, progress, verdict_at_end

SAFETY_CAP = 2_000


def horizon(formula: Formula) -> float:
    """How many steps after the start the formula's value can still depend on."""
    match formula:
        case Eventually(interval, arg) | Always(interval, arg):
            return interval.hi + horizon(arg)
        case Until(interval, left, right):
            return interval.hi + max(horizon(left), horizon(right))
    return max((horizon(c) for c in children(formula)), default=0)


def _skeleton(formula: Formula) -> Formula:
    """The formula with every interval erased: what a residual copy shares with its origin."""
    if isinstance(formula, (Eventually, Always, Until)):
        formula = replace(formula, interval=Interval())
    return map_children(formula, _skeleton)


def _temporal(formula: Formula):
    if isinstance(formula, (Eventually, Always, Until)):
        yield formula
    for child in children(formula):
        yield from _temporal(child)


def _active(residual: Formula):
    """The obligations pending now: temporal nodes not inside another temporal node."""
    if isinstance(residual, (Eventually, Always, Until)):
        yield residual
        return
    for child in children(residual):
        yield from _active(child)


class STLEnv(gym.Env):
    """One episode: the robot acts from the start state until the formula is decided or
    its horizon is over. ``terminated`` marks the task's end; ``truncated`` only the
    safety cap. Impossible actions leave the world as it is (``info["invalid"]``)."""

    metadata = {"render_modes": ["rgb_array", "ansi"], "render_fps": 4}

    def __init__(self, domain: Domain, formula: Formula, overrides: dict | None = None, random_start: float = 0.0,
                 render_mode: str | None = None, max_steps: int = SAFETY_CAP) -> None:
        self.domain = domain
        self.stated = formula
        self.formula = finite_reading(formula)  # what is monitored: a later "stay for k s" lasts its k s
        formula = self.formula
        self.overrides = dict(overrides or {})
        self.random_start = random_start
        self.render_mode = render_mode
        self.atoms = atoms(formula)
        limit, reach = horizon(formula), domain.reach_steps()
        if limit == INF and reach is not None:
            # untimed: an episode as long as reaching every goal in turn can take, from anywhere
            limit = reach * (1 + sum(isinstance(n, (Eventually, Until)) for n in _temporal(formula)))
        self.horizon = int(min(limit, max_steps))
        self.max_steps = max_steps
        self.nodes = list(_temporal(formula))
        self.skeletons = [canonical(_skeleton(node)) for node in self.nodes]
        self.budgets = [node.interval.hi if node.interval.hi != INF else self.horizon for node in self.nodes]
        start = domain.initial_state(self.overrides)
        size = len(domain.features(start, self.atoms)) + 1 + len(self.nodes)
        self.observation_space = gym.spaces.Box(0.0, 1.0, shape=(size,), dtype=np.float32)
        self.action_space = gym.spaces.Discrete(len(domain.actions))
        self.trace: list = []
        self.residual: Formula = formula

    # --- Gymnasium API -----------------------------------------------------------------

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        state = self.domain.initial_state(self.overrides)
        if self.random_start and self.np_random.random() < self.random_start:
            state = self.domain.randomize(state, self.np_random)
        if options and "state" in options:
            state = options["state"]
        self.trace = [state]
        self.residual = progress(self.formula, self._holds(state))
        return self._observation(), {"residual": str(self.residual)}

    def step(self, action):
        token = self.domain.actions[int(action)]
        invalid = False
        try:
            state = self.domain.step(self.trace[-1], token)
        except DemoError:
            state, invalid = self.trace[-1], True
        self.trace.append(state)
        self.residual = progress(self.residual, self._holds(state))
        t = len(self.trace) - 1
        terminated = decided(self.residual) is not None or t >= self.horizon
        truncated = not terminated and t >= self.max_steps
        info = {"invalid": invalid, "residual": str(self.residual), "action": token}
        if terminated or truncated:
            info.update(self.outcome())
        return self._observation(), 0.0, terminated, truncated, info

    def action_masks(self) -> np.ndarray:
        """The actions worth trying now (sb3-contrib's name for the mask): those the world
        allows and that change it, and the idle action. The others leave the world as it is."""
        state = self.trace[-1]
        mask = np.zeros(len(self.domain.actions), dtype=bool)
        for i, token in enumerate(self.domain.actions):
            try:
                mask[i] = token == self.domain.idle_action or self.domain.step(state, token) != state
            except DemoError:
                pass
        return mask

    def render(self):
        if self.render_mode == "rgb_array":
            return np.asarray(self.domain.picture(self.trace))
        if self.render_mode == "ansi":
            return self.domain.ascii_art(self.trace)
        return None

    # --- the formula --------------------------------------------------------------------

    def outcome(self) -> dict:
        """The ground truth on the whole trace so far, from the STL engine."""
        signals = self.domain.signals(self.trace, self.formula)
        rho = float(robustness(self.formula, signals)[0])
        return {"robustness": rho, "is_success": bool(satisfies(self.formula, signals)),
                "monitor_verdict": verdict_at_end(self.residual)}

    def partial_robustness(self) -> float:
        signals = self.domain.signals(self.trace, self.formula)
        return float(robustness(self.formula, signals)[0])

    def _holds(self, state) -> dict[str, bool]:
        return {str(atom): self.domain.signal(atom, state) >= 0 for atom in self.atoms}

    def _observation(self) -> np.ndarray:
        world = self.domain.features(self.trace[-1], self.atoms)
        t = (len(self.trace) - 1) / max(self.horizon, 1)
        flags = np.zeros(len(self.nodes), dtype=np.float32)
        for node in _active(self.residual):
            skeleton = canonical(_skeleton(node))
            for i, original in enumerate(self.skeletons):
                if skeleton == original:
                    hi = node.interval.hi if node.interval.hi != INF else self.budgets[i]
                    flags[i] = max(flags[i], (hi + 1) / (self.budgets[i] + 1))
        return np.concatenate([world, [min(t, 1.0)], np.clip(flags, 0, 1)]).astype(np.float32)


__all__ = ["STLEnv", "horizon"]
