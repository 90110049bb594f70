"""From formula to behaviour: a Gymnasium environment, DQN training, the exact planner.

The names are loaded on first use, so that planning does not import PyTorch."""

from importlib import import_module

# The rewards' names (``REWARDS`` in rewards.py; here, so that naming them imports no Gymnasium).
REWARD_NAMES = ("steps", "shaped", "flag", "sparse", "dense")

_WHERE = {
    "STLEnv": "env", "horizon": "env", "Plan": "planner", "plan": "planner", "REWARDS": "rewards",
    "default_reward": "train", "Evaluation": "train", "evaluate": "train", "make_env": "train",
    "train_dqn": "train", "train_tabular": "train",
}


def __getattr__(name: str):
    if name not in _WHERE:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(import_module(f"{__name__}.{_WHERE[name]}"), name)


__all__ = sorted([*_WHERE, "REWARD_NAMES"])
