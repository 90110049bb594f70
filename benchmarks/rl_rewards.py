"""How to train: each reward wrapper, same DQN, same budget, on several formulas of
different shapes and several seeds; then the default training without one of its
exploration choices at a time, on the formulas where they matter.

Run with ``python benchmarks/rl_rewards.py [CONFIG ...] [SEED ...]`` (every configuration
and seeds 0 1 2 by default; about 30 minutes on 2 cores; with configurations named, only
those are run again and the other rows kept). Each run stops once the greedy policy is as short as the
planner's optimum. Writes ``benchmarks/results/rl_rewards.json``: every run, and per
configuration the share of runs whose greedy policy succeeds, the share that reach the
optimum, and the median episodes until the first greedy success; and the two tables of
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
FORMULAS = ["running example", "task_4", "task_8", "task_16"]  # ordered goals, an until, a tight conjunction
STEPS = 20_000
# The default (the shaped reward, exploring starts, exploration among the actions that do
# something, discount 0.9) without one of its choices, on the formulas where order and
# slack make DQN's exploration hard.
ABLATIONS = {
    "shaped, no exploring starts": {"exploring_starts": 0.0},
    "shaped, exploring all actions": {"explore_all_actions": True},
    "shaped, discount 0.98": {"gamma": 0.98},
}
ABLATION_FORMULAS = ["running example", "task_7", "task_16"]
CONFIGS = {reward: {"reward": reward} for reward in ("dense", "flag", "shaped", "sparse", "steps")} | ABLATIONS


def run(job: tuple[str, str, int]) -> dict:
    from rl_common import train_run

    config, name, seed = job
    row, _, _ = train_run(name, seed, STEPS, **CONFIGS[config])
    row = {"training": config, **{k: row[k] for k in ("task", "seed", "success", "length", "optimum",
                                                     "first_perfect_episode", "episodes", "seconds")}}
    print(json.dumps(row), flush=True)
    return row


def formulas_for(config: str) -> list[str]:
    if config in ABLATIONS:
        return ABLATION_FORMULAS
    return list(dict.fromkeys(FORMULAS + ABLATION_FORMULAS)) if config == "shaped" else FORMULAS


def totals(runs: list[dict]) -> dict:
    """Of some runs: the share whose greedy policy succeeds, the share as short as the
    optimum, and the median episode of the first greedy success."""
    firsts = [r["first_perfect_episode"] for r in runs if r["first_perfect_episode"] is not None]
    return {
        "runs": len(runs),
        "success": sum(r["success"] == 1.0 for r in runs) / len(runs),
        "optimal": sum(r["success"] == 1.0 and r["length"] == r["optimum"] for r in runs) / len(runs),
        "median_first_perfect_episode": float(np.median(firsts)) if firsts else None,
    }


def table(rows: list[dict], configs: list[str], formulas: list[str]) -> str:
    """Per configuration and formula: satisfying runs, optimal runs, episodes to the first success."""
    lines = ["| training | " + " | ".join(formulas) + " | all: satisfying, optimal, median episodes |",
             "|---|" + "---|" * (len(formulas) + 1)]
    for config in configs:
        cells = []
        for name in formulas:
            runs = [r for r in rows if r["training"] == config and r["task"] == name]
            total = totals(runs)
            first = total["median_first_perfect_episode"]
            cells.append(f"{round(total['success'] * len(runs))}/{len(runs)} "
                         f"({round(total['optimal'] * len(runs))} optimal)" + (f", {first:,.0f}" if first else ""))
        total = totals([r for r in rows if r["training"] == config and r["task"] in formulas])
        median = total["median_first_perfect_episode"]
        episodes = "never" if median is None else f"{median:,.0f}"
        lines.append(f"| `{config}` | " + " | ".join(cells) +
                     f" | {total['success']:.0%}, {total['optimal']:.0%}, {episodes} |")
    return "\n".join(lines) + "\n"


def main() -> None:
    unknown = [a for a in sys.argv[1:] if not a.isdigit() and a not in CONFIGS]
    if unknown:
        raise SystemExit(f"rl_rewards.py: unknown configuration {unknown[0]!r} "
                         f"(expected a seed or one of {', '.join(CONFIGS)})")
    seeds = [int(a) for a in sys.argv[1:] if a.isdigit()] or [0, 1, 2]
    chosen = [a for a in sys.argv[1:] if a in CONFIGS] or list(CONFIGS)
    jobs = [(config, name, seed) for config in chosen for name in formulas_for(config) for seed in seeds]
    kept = []
    if chosen != list(CONFIGS) and RESULTS.exists():
        kept = [r for r in json.loads(RESULTS.read_text())["runs"] if r["training"] not in chosen]
    with ProcessPoolExecutor(max_workers=2) as pool:
        rows = kept + list(pool.map(run, jobs))
    summary = {config: totals([r for r in rows if r["training"] == config]) for config in CONFIGS}
    for config, line in summary.items():
        print(f"{config:<30} success {line['success']:.0%}  optimal {line['optimal']:.0%}  "
              f"median first success after {line['median_first_perfect_episode']} episodes")
    RESULTS.write_text(json.dumps({"command": "python benchmarks/rl_rewards.py", "steps": STEPS, "seeds": seeds,
                                   "formulas": FORMULAS, "ablation_formulas": ABLATION_FORMULAS,
                                   "summary": summary, "runs": rows}, indent=2) + "\n")
    rewards = [c for c in CONFIGS if c not in ABLATIONS]
    TABLE.write_text("Rewards:\n\n" + table(rows, rewards, FORMULAS) + "\nThe default without one of its choices:\n\n"
                     + table(rows, ["shaped", *ABLATIONS], ABLATION_FORMULAS))
    print(f"wrote {RESULTS} and {TABLE}")


if __name__ == "__main__":
    main()
