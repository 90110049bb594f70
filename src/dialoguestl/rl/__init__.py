"""From formula to behaviour: a Gymnasium environment, DQN training, the exact planner."""

from dialoguestl.rl.env import STLEnv, horizon
from dialoguestl.rl.planner import Plan, plan
from dialoguestl.rl.rewards import REWARDS
from dialoguestl.rl.train import DEFAULT_REWARD, Evaluation, evaluate, make_env, train_dqn, train_tabular

__all__ = ["DEFAULT_REWARD", "Evaluation", "Plan", "REWARDS", "STLEnv", "evaluate", "horizon", "make_env", "plan",
           "train_dqn", "train_tabular"]
