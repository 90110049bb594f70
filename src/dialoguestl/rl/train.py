"""Training with Stable-Baselines3's DQN (configured, not forked), greedy evaluation,
and a tiny tabular Q-learning baseline on the same environment."""

from __future__ import annotations

import copy
import time
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
from stable_baselines3 import DQN
from stable_baselines3.common.callbacks import BaseCallback, CallbackList

from dialoguestl.domain import Domain
from dialoguestl.rl.env import STLEnv, horizon
from dialoguestl.rl.planner import Plan, plan
from dialoguestl.rl.rewards import REWARDS
from dialoguestl.stl import INF, Formula
from dialoguestl.stl.progression import verdict_at_end
from dialoguestl.threads import use_torch_threads

STABLE = 4  # without a known optimum, training stops after this many satisfying evaluations in a row
EXPLORATION_STEPS = 10_000  # epsilon falls from 1 to its floor over this many steps, whatever the budget
MAX_STEPS_BETWEEN_EVALS = 2_000  # long episodes (invariants) are evaluated at least this often


class ExploringDQN(DQN):
    """Stable-Baselines3's DQN, except that its random actions (the warm-up and each
    epsilon-greedy step) are drawn from the actions worth trying in the current state
    (the environment's ``action_masks``) instead of from all of them: in the paper world
    only 5 or 6 of the 21 actions do anything in most cells. Greedy actions, the targets
    and the evaluation are DQN's own."""

    def _sample_action(self, learning_starts, action_noise=None, n_envs=1):
        # np.random is what SB3 seeds and what its own epsilon-greedy step draws from.
        if self.num_timesteps < learning_starts or np.random.rand() < self.exploration_rate:
            masks = self.env.env_method("action_masks")
            action = np.array([self.action_space.np_random.choice(np.flatnonzero(mask)) for mask in masks])
        else:
            action, _ = self.predict(self._last_obs, deterministic=True)
        return action, action


def gamma_for(horizon: int) -> float:
    """A steep discount for short tasks, so that a shorter way to satisfy the formula is
    worth clearly more than a longer one (0.98 left DQN on 14-step routes where 12 do)."""
    return 0.9 if horizon < 200 else 0.995


def discount(reward: str, horizon: int) -> float:
    """The learner's discount: none where each action costs (``steps``: the return counts
    them), else ``gamma_for`` the horizon (the discount is what makes shorter better)."""
    return 1.0 if reward == "steps" else gamma_for(horizon)


def default_reward(formula: Formula) -> str:
    """``steps`` for a task with no deadline, ``shaped`` for a timed one, as measured
    (README, "Why two rewards"): an untimed task's optimum is the fewest actions, and its
    episodes are as long as the world is wide, where a discounted +1 at the end is too
    faint to tell a shortest way from a longer one; within a deadline the shaped flag
    reward finds the optimum sooner and from more random starts."""
    return "steps" if horizon(formula) == INF else "shaped"


def make_env(domain: Domain, formula: Formula, overrides=None, reward: str | None = None, random_start: float = 0.0,
             render_mode=None, gamma: float | None = None):
    """The environment with its reward (by default ``default_reward(formula)``); the
    shaping potential is discounted with the learner's ``gamma`` (by default ``discount``)."""
    env = STLEnv(domain, formula, overrides, random_start=random_start, render_mode=render_mode)
    reward = reward or default_reward(formula)
    if reward in ("shaped", "steps"):
        return REWARDS[reward](env, gamma=gamma or discount(reward, env.horizon))
    return REWARDS[reward](env)


@dataclass
class Evaluation:
    success_rate: float
    mean_robustness: float
    mean_length: float
    episodes: int
    trace: list = field(default_factory=list, repr=False)  # the last rollout's states
    actions: list = field(default_factory=list)
    # The last rollout's task was done after this many actions: from then on the trace may
    # end at any step and satisfy the formula (an invariant's episode runs to its horizon,
    # "fetch the key, never touch the stove" past the key). None if it never was.
    done_at: int | None = None


def greedy_policy(model: DQN, env):
    """DQN's greedy action among the actions worth trying in ``env``'s current state (its
    ``action_masks``): an action the world refuses, or one that changes nothing, is never
    chosen; the idle action always may be. Without this an invariant's policy may be
    "switch on the lamp" a thousand times where there is no lamp: satisfying, but not a
    policy anyone would run."""
    import torch

    def act(obs) -> int:
        with torch.no_grad():
            values = model.q_net(torch.as_tensor(np.asarray(obs, dtype=np.float32)[None]))[0].numpy().copy()
        values[~env.unwrapped.action_masks()] = -np.inf
        return int(np.argmax(values))

    return act


def rollout(policy, env, seed: int) -> tuple[dict, list, list, int | None]:
    """One episode: its last info, trace and actions, and when the task was done."""
    obs, _ = env.reset(seed=seed)
    actions = []
    may_end = [verdict_at_end(env.unwrapped.residual)]  # after each number of actions
    while True:
        action = policy(obs)
        obs, _, terminated, truncated, info = env.step(action)
        actions.append(env.unwrapped.domain.actions[int(action)])
        may_end.append(verdict_at_end(env.unwrapped.residual))
        if terminated or truncated:
            done_at = None
            for t in range(len(may_end) - 1, -1, -1):
                if not may_end[t]:
                    break
                done_at = t
            return info, list(env.unwrapped.trace), actions, done_at


def evaluate(policy, env, episodes: int = 1, seed: int = 0) -> Evaluation:
    """Greedy rollouts; each episode starts from ``seed + i`` (a random start if the env has them)."""
    infos, trace, actions, done_at = [], [], [], None
    for i in range(episodes):
        info, trace, actions, done_at = rollout(policy, env, seed + i)
        infos.append(info)
    return Evaluation(
        float(np.mean([i["is_success"] for i in infos])),
        float(np.mean([np.clip(i["robustness"], -1e6, 1e6) for i in infos])),
        float(np.mean([len(t) - 1 for t in [trace]])) if episodes == 1 else float("nan"),
        episodes, trace, actions, done_at,
    )


class LearningCurve(BaseCallback):
    """Every ``every`` episodes, a greedy evaluation: (episodes, success rate, robustness).
    Keeps the network of the best evaluation (all successful, then shortest), as
    Stable-Baselines3's EvalCallback keeps a best model: DQN's greedy policy can drift."""

    def __init__(self, eval_env, every: int = 25, episodes: int = 1, stable: int | None = None,
                 stop_length: int | None = None) -> None:
        super().__init__()
        self.eval_env = eval_env
        self.every = every
        self.episodes = episodes
        self.stable = stable
        self.stop_length = stop_length
        self.successes_in_a_row = 0
        self.points: list[tuple[int, float, float]] = []
        self.done_episodes = 0
        self.first_perfect: int | None = None
        self.best: tuple[float, float] | None = None  # (success rate, -length)
        self.best_weights = None
        self.last_eval_step = 0

    def _on_step(self) -> bool:
        self.done_episodes += int(np.sum(self.locals["dones"]))
        long_episodes = self.num_timesteps - self.last_eval_step >= MAX_STEPS_BETWEEN_EVALS
        if self.locals["dones"].any() and (self.done_episodes % self.every == 0 or long_episodes):
            self.last_eval_step = self.num_timesteps
            result = evaluate(greedy_policy(self.model, self.eval_env), self.eval_env, self.episodes)
            self.points.append((self.done_episodes, result.success_rate, result.mean_robustness))
            done = result.done_at if result.done_at is not None else len(result.actions)
            score = (result.success_rate, -done)
            if self.best is None or score > self.best:
                self.best = score
                self.best_weights = copy.deepcopy(self.model.policy.state_dict())
            if result.success_rate == 1.0 and self.first_perfect is None:
                self.first_perfect = self.done_episodes
            self.successes_in_a_row = self.successes_in_a_row + 1 if result.success_rate == 1.0 else 0
            if self.stop_length is not None and result.success_rate == 1.0 and done <= self.stop_length:
                return False
            if self.stable is not None and self.successes_in_a_row >= self.stable:
                return False
        return True


@dataclass
class Training:
    model: DQN
    curve: LearningCurve
    seconds: float
    steps: int


def train_dqn(domain: Domain, formula: Formula, overrides=None, steps: int = 30_000, seed: int = 0,
              reward: str | None = None, random_start: float = 0.0, progress_bar: bool = False,
              stable: int | None = None, eval_every: int = 25, eval_episodes: int = 1,
              stop_length: int | None = None, callback: BaseCallback | None = None,
              exploring_starts: float = 0.5, explore_all_actions: bool = False,
              gamma: float | None = None) -> Training:
    """Train DQN for at most ``steps``; stop early once the greedy policy succeeds and has
    done the task within ``stop_length`` steps (the planner's optimum), or has succeeded in ``stable``
    evaluations in a row (when no optimum is known), or when ``callback`` (say, a
    progress bar with a cancel button) says stop.

    ``exploring_starts`` of the training episodes begin from a random variant of the
    start state (``Domain.randomize``: another start cell), as in Monte Carlo exploring
    starts: the learner then sees the states near every obligation early, not only those
    its current route passes; it is evaluated from the real start (or from random starts
    when ``random_start`` is 1, what it is then trained for). ``explore_all_actions``
    explores as plain DQN does; ``reward`` is by default ``default_reward(formula)``,
    ``gamma`` by default its ``discount``."""
    use_torch_threads()
    reward = reward or default_reward(formula)
    env = make_env(domain, formula, overrides, reward, max(random_start, exploring_starts), gamma=gamma)
    eval_env = make_env(domain, formula, overrides, reward, random_start, gamma=gamma)
    gamma = gamma or discount(reward, env.unwrapped.horizon)
    model = (DQN if explore_all_actions else ExploringDQN)(
        "MlpPolicy", env, seed=seed, learning_rate=1e-3, buffer_size=50_000, learning_starts=500, batch_size=64,
        gamma=gamma, train_freq=1, target_update_interval=250, exploration_fraction=min(0.4, EXPLORATION_STEPS / steps),
        exploration_final_eps=0.05, policy_kwargs={"net_arch": [128, 128]}, verbose=0, device="cpu",
    )
    curve = LearningCurve(eval_env, every=eval_every, episodes=eval_episodes, stable=stable, stop_length=stop_length)
    start = time.perf_counter()
    model.learn(total_timesteps=steps, callback=CallbackList([curve, callback]) if callback else curve,
                progress_bar=progress_bar)
    if curve.best_weights is not None:
        model.policy.load_state_dict(curve.best_weights)
    return Training(model, curve, time.perf_counter() - start, model.num_timesteps)


def train_tabular(domain: Domain, formula: Formula, overrides=None, episodes: int = 2_000, seed: int = 0,
                  alpha: float = 0.5, gamma: float = 0.98, epsilon: float = 0.2):
    """Q-learning over (world state, monitor state) keys: the baseline. Returns a policy."""
    env = make_env(domain, formula, overrides)
    rng = np.random.default_rng(seed)
    q: dict = defaultdict(lambda: np.zeros(env.action_space.n))

    def key() -> tuple:
        return env.unwrapped.trace[-1], env.unwrapped.residual

    for episode in range(episodes):
        env.reset(seed=seed + episode)
        while True:
            state = key()
            action = int(rng.integers(env.action_space.n)) if rng.random() < epsilon else int(np.argmax(q[state]))
            _, reward, terminated, truncated, _ = env.step(action)
            target = reward if terminated or truncated else reward + gamma * q[key()].max()
            q[state][action] += alpha * (target - q[state][action])
            if terminated or truncated:
                break

    def policy(_obs):
        return int(np.argmax(q[key()]))

    return policy, env


class NoBehaviour(ValueError):
    """The planner searched every behaviour within the formula's horizon: none satisfies it."""


@dataclass
class Learned:
    optimum: Plan  # the planner's shortest behaviour (or why it has none)
    training: Training
    greedy: Evaluation  # the greedy policy's rollout from the task's start


def learn_policy(domain: Domain, formula: Formula, overrides=None, steps: int = 30_000, seed: int = 0,
                 reward: str | None = None, plan_seconds: float | None = None, early: bool = True,
                 plan_progress: Callable[[int, int], None] | None = None, planned: Callable[[Plan], None] | None = None,
                 progress_bar: bool = False, callback: BaseCallback | None = None) -> Learned:
    """A policy as ``dialoguestl policy``, a sweep's run and the web page's training learn it:
    the planner's optimum first (for at most ``plan_seconds``, reporting to ``plan_progress``;
    ``planned`` is told it), DQN until its greedy policy is as short (``early``; if the
    planner gave up, until it has satisfied the formula in STABLE evaluations in a row),
    then the greedy rollout. Raises :class:`NoBehaviour` when the planner proves there is none."""
    optimum = plan(domain, formula, overrides, seconds=plan_seconds, progress_report=plan_progress)
    if optimum.actions is None and optimum.complete:
        raise NoBehaviour(f"no behaviour satisfies {formula} within its horizon ({optimum.horizon} steps): "
                          f"the planner searched them all")
    if planned is not None:
        planned(optimum)
    target = None if optimum.actions is None else len(optimum.actions)  # when the task is done, not the episode
    training = train_dqn(domain, formula, overrides, steps=steps, seed=seed, reward=reward, progress_bar=progress_bar,
                         stop_length=target if early else None, stable=STABLE if early and target is None else None,
                         callback=callback)
    env = make_env(domain, formula, overrides, reward)
    return Learned(optimum, training, evaluate(greedy_policy(training.model, env), env))
