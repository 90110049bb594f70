"""Which reward to train with: each reward wrapper, same DQN, same budget, on several
formulas of different shapes and several seeds.

Run with ``python benchmarks/rl_rewards.py [SEED ...]`` (seeds 0 1 2 by default; about
25 minutes on 2 cores). Each run stops once the greedy policy is as short as the
planner's optimum. Writes ``benchmarks/results/rl_rewards.json``: every run, and per
reward the share of runs whose greedy policy succeeds, the share that reach the
optimum, and the median episodes until the first greedy success; and the table
``benchmarks/results/rl_rewards.md`` (the README's).
"""

from __future__ import annotations

import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent
RESULTS = ROOT / "results" / "rl_rewards.json"
TABLE = ROOT / "results" / "rl_rewards.md"
TASKS = ROOT.parent.parent / "shared" / "paper" / "tasks.json"
RUNNING = "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"
FORMULAS = ["running", "task_4", "task_8", "task_16"]  # ordered goals, an until, a tight conjunction
STEPS = 20_000


def _targets():
    from dialoguestl.domain import load_benchmark
    from dialoguestl.stl import parse

    benchmark = load_benchmark(TASKS)
    targets = {"running": (parse(RUNNING), {"lamp": "off"})}
    targets.update({task.id: (task.target, task.overrides) for task in benchmark.tasks})
    return benchmark.domain, targets


def run(job: tuple[str, str, int]) -> dict:
    import torch

    from dialoguestl.rl import evaluate, make_env, plan, train_dqn

    torch.set_num_threads(1)
    reward, name, seed = job
    domain, targets = _targets()
    formula, overrides = targets[name]
    optimum = len(plan(domain, formula, overrides).actions)
    training = train_dqn(domain, formula, overrides, steps=STEPS, seed=seed, reward=reward, stop_length=optimum)
    greedy = evaluate(lambda obs: training.model.predict(obs, deterministic=True)[0], make_env(domain, formula, overrides))
    row = {"reward": reward, "formula": name, "seed": seed, "success": greedy.success_rate,
           "length": len(greedy.actions), "optimum": optimum, "first_perfect_episode": training.curve.first_perfect,
           "episodes": training.curve.done_episodes, "seconds": round(training.seconds, 1)}
    print(json.dumps(row), flush=True)
    return row


def summary(rows: list[dict]) -> list[dict]:
    out = []
    for reward in sorted({r["reward"] for r in rows}):
        mine = [r for r in rows if r["reward"] == reward]
        firsts = [r["first_perfect_episode"] for r in mine if r["first_perfect_episode"] is not None]
        out.append({
            "reward": reward, "runs": len(mine),
            "success": sum(r["success"] == 1.0 for r in mine) / len(mine),
            "optimal": sum(r["success"] == 1.0 and r["length"] == r["optimum"] for r in mine) / len(mine),
            "median_first_perfect_episode": float(np.median(firsts)) if firsts else None,
        })
    return out


def table(rows: list[dict], totals: list[dict]) -> str:
    """Per reward and formula: satisfying runs, optimal runs, episodes to the first success."""
    lines = ["| reward | " + " | ".join(FORMULAS) + " | all: satisfying, optimal, median episodes |",
             "|---|" + "---|" * (len(FORMULAS) + 1)]
    for total in totals:
        cells = []
        for name in FORMULAS:
            runs = [r for r in rows if r["reward"] == total["reward"] and r["formula"] == name]
            good = sum(r["success"] == 1.0 for r in runs)
            best = sum(r["success"] == 1.0 and r["length"] == r["optimum"] for r in runs)
            firsts = sorted(r["first_perfect_episode"] for r in runs if r["first_perfect_episode"] is not None)
            cells.append(f"{good}/{len(runs)} ({best} optimal)" + (f", {firsts[len(firsts) // 2]:,}" if firsts else ""))
        median = total["median_first_perfect_episode"]
        episodes = "never" if median is None else f"{median:,.0f}"
        overall = f"{total['success']:.0%}, {total['optimal']:.0%}, {episodes}"
        lines.append(f"| `{total['reward']}` | " + " | ".join(cells) + f" | {overall} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    from dialoguestl.rl import REWARDS

    seeds = [int(s) for s in sys.argv[1:]] or [0, 1, 2]
    jobs = [(reward, name, seed) for reward in sorted(REWARDS) for name in FORMULAS for seed in seeds]
    with ProcessPoolExecutor(max_workers=2) as pool:
        rows = list(pool.map(run, jobs))
    totals = summary(rows)
    for line in totals:
        print(f"{line['reward']:<7} success {line['success']:.0%}  optimal {line['optimal']:.0%}  "
              f"median first success after {line['median_first_perfect_episode']} episodes")
    RESULTS.write_text(json.dumps({"command": "python benchmarks/rl_rewards.py", "steps": STEPS, "seeds": seeds,
                                   "formulas": FORMULAS, "summary": totals, "runs": rows}, indent=2) + "\n")
    TABLE.write_text(table(rows, totals))
    print(f"wrote {RESULTS} and {TABLE}")


if __name__ == "__main__":
    main()
