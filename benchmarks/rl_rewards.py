"""Which reward to train with: each reward wrapper on the paper's running example, same
DQN, same budget, same seed. Run with ``python benchmarks/rl_rewards.py`` (about 4
minutes). Writes ``benchmarks/results/rl_rewards.json``."""

from __future__ import annotations

import json
from pathlib import Path

from dialoguestl.domain import load_domain
from dialoguestl.rl import REWARDS, evaluate, make_env, train_dqn
from dialoguestl.stl import parse

RESULTS = Path(__file__).parent / "results" / "rl_rewards.json"
FORMULA = "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"
STEPS = 20_000


def main() -> None:
    domain, formula, overrides = load_domain("paper"), parse(FORMULA), {"lamp": "off"}
    rows = []
    for reward in sorted(REWARDS):
        training = train_dqn(domain, formula, overrides, steps=STEPS, seed=0, reward=reward)
        greedy = evaluate(lambda obs: training.model.predict(obs, deterministic=True)[0], make_env(domain, formula, overrides))
        rows.append({"reward": reward, "success": greedy.success_rate, "length": len(greedy.actions),
                     "first_perfect_episode": training.curve.first_perfect, "episodes": training.curve.done_episodes})
        print(f"{reward:<7} greedy success {greedy.success_rate:.0%}, first 100% after "
              f"{training.curve.first_perfect} of {training.curve.done_episodes} episodes", flush=True)
    RESULTS.write_text(json.dumps({"formula": FORMULA, "steps": STEPS, "rewards": rows}, indent=2) + "\n")


if __name__ == "__main__":
    main()
