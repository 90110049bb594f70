"""Reward wrappers: the same environment, three ways to reward it.

- ``flag``: +1 when the monitor decides the formula holds, -1 when it decides it fails
  (or the horizon ends unsatisfied); 0 otherwise. With a discount, shorter is better.
- ``sparse``: the robustness of the whole trajectory, once, at the end (the paper's).
- ``dense``: each step, the change in robustness of the partial trajectory.
Robustness is clipped to ``[-CLIP, CLIP]`` (an empty window is infinite).
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from dialoguestl.rl.planner import Bound
from dialoguestl.stl.progression import verdict_at_end

CLIP = 10.0


def _clip(value: float) -> float:
    return float(np.clip(value, -CLIP, CLIP))


class FlagReward(gym.Wrapper):
    def step(self, action):
        obs, _, terminated, truncated, info = self.env.step(action)
        reward = 0.0
        if terminated or truncated:
            reward = 1.0 if info["is_success"] else -1.0
        return obs, reward, terminated, truncated, info


class SparseRobustnessReward(gym.Wrapper):
    def step(self, action):
        obs, _, terminated, truncated, info = self.env.step(action)
        reward = _clip(info["robustness"]) if terminated or truncated else 0.0
        return obs, reward, terminated, truncated, info


class DenseRobustnessReward(gym.Wrapper):
    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self.last = _clip(self.env.unwrapped.partial_robustness())
        return obs, info

    def step(self, action):
        obs, _, terminated, truncated, info = self.env.step(action)
        now = _clip(self.env.unwrapped.partial_robustness())
        reward, self.last = now - self.last, now
        return obs, reward, terminated, truncated, info


REWARDS = {"flag": FlagReward, "sparse": SparseRobustnessReward, "dense": DenseRobustnessReward}


def distance_to_satisfaction(residual, signal) -> float:
    """A heuristic robustness of a monitor residual in the current state (<= 0, 0 when
    done): how far each pending obligation's atoms are from holding, summed over what
    must all happen, the best of what may happen instead. ``signal(atom)`` is the atom's
    signal now."""
    from dialoguestl.stl import Always, And, Atom, Bottom, Eventually, Implies, Not, Or, Top, Until

    def h(f) -> float:
        match f:
            case Top():
                return 0.0
            case Bottom():
                return -CLIP
            case Atom():
                return min(signal(f), 0.0)
            case Not(Atom() as atom):
                return min(-signal(atom), 0.0) if signal(atom) >= 0 else 0.0
            case Not(_):
                return 0.0
            case And(args):
                # Every obligation counts, what is due now and what comes after it alike:
                # the order in which to meet them is the learner's to find.
                return max(sum(h(a) for a in args), -CLIP)
            case Or(args):
                return max(h(a) for a in args)
            case Implies(left, right):
                return max(0.0 if isinstance(left, Atom) and signal(left) < 0 else -CLIP, h(right))
            case Eventually(_, arg) | Always(_, arg):
                return h(arg)
            case Until(_, _, right):
                return h(right)
        return 0.0

    return h(residual)


class ShapedFlagReward(gym.Wrapper):
    """The flag reward plus potential-based shaping (Ng et al. 1999) with the potential
    ``distance_to_satisfaction(residual, state)``: it keeps the optimal policies of the
    flag reward while pointing the way to the next obligation. An impossible action
    (a no-op no optimal policy needs) costs a little."""

    def __init__(self, env, gamma: float = 0.98, scale: float = 0.1, invalid: float = 0.02) -> None:
        super().__init__(env)
        self.gamma = gamma
        self.scale = scale
        self.invalid = invalid

    def _potential(self) -> float:
        env = self.env.unwrapped
        state = env.trace[-1]
        return self.scale * distance_to_satisfaction(env.residual, lambda atom: env.domain.signal(atom, state))

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self.last = self._potential()
        return obs, info

    def step(self, action):
        obs, _, terminated, truncated, info = self.env.step(action)
        reward = 0.0
        now = 0.0 if terminated or truncated else self._potential()
        if terminated or truncated:
            reward = 1.0 if info["is_success"] else -1.0
        reward += self.gamma * now - self.last - (self.invalid if info["invalid"] else 0.0)
        self.last = now
        return obs, reward, terminated, truncated, info


REWARDS["shaped"] = ShapedFlagReward


class ShapedStepReward(gym.Wrapper):
    """A cost of 1 for each action taken while the task may not yet end, potential-based
    shaping with the planner's lower bound on the actions still needed (:class:`Bound`) as
    the potential, and a failure that costs what the rest of the horizon would have.
    The return is then minus the actions the task took: the optimum is the planner's, and
    where the bound is tight the shaped reward of a step on a shortest way is 0, so what
    DQN must learn is only where the bound is not."""

    def __init__(self, env, gamma: float = 1.0) -> None:
        super().__init__(env)
        self.gamma = gamma
        self.bound = Bound(env.unwrapped.domain, env.unwrapped.atoms)
        self.cap = float(env.unwrapped.horizon + 1)

    def _potential(self) -> float:
        env = self.env.unwrapped
        return -min(self.bound(env.trace[-1], env.residual), self.cap)

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self.last = self._potential()
        return obs, info

    def step(self, action):
        may_end = verdict_at_end(self.env.unwrapped.residual)
        obs, _, terminated, truncated, info = self.env.step(action)
        reward = 0.0 if may_end else -1.0
        if terminated or truncated:
            now = 0.0
            if not info["is_success"]:
                reward -= self.env.unwrapped.horizon - (len(self.env.unwrapped.trace) - 1) + 1
        else:
            now = self._potential()
        reward += self.gamma * now - self.last
        self.last = now
        return obs, reward, terminated, truncated, info


REWARDS["steps"] = ShapedStepReward
