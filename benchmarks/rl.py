"""Deep Q-learning on the 17 target formulas of the paper, against the exact planner.

Run with ``python benchmarks/rl.py`` (``make bench-rl``; about 10 minutes on 2 cores, so
``make bench`` leaves it out); ``python benchmarks/rl.py task_4 running`` re-runs some
formulas and keeps the other rows. For each target (with its task's initial-state
overrides) and each of three seeds: train Stable-Baselines3 DQN, evaluate the greedy
policy, and record success, episodes until the first greedy evaluation at 100%, wall
time, and the policy's length against the planner's optimum. DQN's runs differ much
from seed to seed, so the table reports every seed's verdict and the median episodes.
Then the paper's running example from 100 random start cells. Writes
``benchmarks/results/rl.json``, the table ``benchmarks/results/rl.md`` (the README's)
and pictures in ``docs/`` (seed 0's).
"""

from __future__ import annotations

import json
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
from rl_common import RUNNING, targets, train_run

ROOT = Path(__file__).resolve().parent
RESULTS = ROOT / "results" / "rl.json"
TABLE = ROOT / "results" / "rl.md"
DOCS = ROOT.parent / "docs"
STEPS = 150_000  # the budget; training stops once the greedy policy is as short as the optimum
RANDOM_START_STEPS = 80_000
SEEDS = (0, 1, 2)


def run(job: tuple[str, int]) -> dict:
    """One formula, one seed (in a worker process: two run side by side)."""
    from dialoguestl.rl.figures import learning_curve

    name, seed = job
    row, training, greedy = train_run(name, seed, STEPS)
    if name == "running example" and seed == SEEDS[0]:
        learning_curve(training.curve.points, DOCS / "running_example_curve.png", f"DQN on {RUNNING} (lamp off)")
        targets()[0].picture(greedy.trace).save(DOCS / "running_example_policy.png")
    print(f"{name:<16} seed {seed}  success {row['success']:.0%}  length {row['length']} (optimum {row['optimum']})  "
          f"first 100% after {row['first_perfect_episode']} episodes  {row['seconds']:.0f} s", flush=True)
    return row


def combine(runs: list[dict]) -> list[dict]:
    """One row per formula: every seed's run, and the medians."""
    rows = []
    for name in dict.fromkeys(r["task"] for r in runs):
        mine = [r for r in runs if r["task"] == name]
        firsts = [r["first_perfect_episode"] for r in mine if r["first_perfect_episode"] is not None]
        rows.append({
            "task": name, "formula": mine[0]["formula"], "optimum": mine[0]["optimum"],
            "successes": sum(r["success"] == 1.0 for r in mine), "optimal": sum(
                r["success"] == 1.0 and r["length"] == r["optimum"] for r in mine),
            "lengths": [r["length"] for r in mine],
            "median_first_perfect_episode": float(np.median(firsts)) if len(firsts) == len(mine) else None,
            "max_first_perfect_episode": max(firsts) if len(firsts) == len(mine) else None,
            "median_seconds": float(np.median([r["seconds"] for r in mine])),
            "runs": [{k: v for k, v in r.items() if k not in ("task", "formula", "optimum")} for r in mine],
        })
    return rows


def random_starts() -> dict:
    from dialoguestl.rl import plan
    from dialoguestl.rl.train import greedy_policy, make_env, train_dqn

    domain, found = targets()
    formula, overrides = found["running example"]
    start = time.perf_counter()
    training = train_dqn(domain, formula, overrides, steps=RANDOM_START_STEPS, seed=SEEDS[0], random_start=True,
                         eval_every=100, eval_episodes=10)
    env = make_env(domain, formula, overrides, random_start=True)
    act = greedy_policy(training.model, env)
    rng = np.random.default_rng(SEEDS[0])
    possible = successes = 0
    for _ in range(100):
        obs, _ = env.reset(seed=int(rng.integers(2**31)))
        if plan(domain, formula, overrides, start=env.unwrapped.trace[0]).actions is None:
            continue
        possible += 1
        while True:
            obs, _, terminated, truncated, info = env.step(act(obs))
            if terminated or truncated:
                successes += info["is_success"]
                break
    row = {"formula": RUNNING, "starts": 100, "possible": possible, "success_rate": successes / max(possible, 1),
           "seconds": time.perf_counter() - start}
    print(f"random starts    {successes}/{possible} possible starts satisfied ({row['seconds']:.0f} s)", flush=True)
    return row


def table(result: dict) -> str:
    seeds = len(result["seeds"])
    lines = [f"| formula | greedy success ({seeds} seeds) | lengths (optimum) | episodes to first 100%: median (worst) "
             "| training, median |", "|---|---|---|---|---|"]
    for row in result["formulas"]:
        formula = row["formula"].replace("|", "\\|")
        lengths = ", ".join(str(n) for n in row["lengths"])
        optimum = row["optimum"]
        median, worst = row["median_first_perfect_episode"], row["max_first_perfect_episode"]
        first = "not in every seed" if median is None else f"{median:,.0f} ({worst:,})"
        lines.append(f"| {row['task']}: `{formula}` | {row['successes']}/{seeds} | {lengths} ({optimum}) | {first} "
                     f"| {row['median_seconds']:.0f} s |")
    starts = result.get("random_starts")
    if starts:
        lines += ["", f"The running example from {starts['starts']} random start cells (seed {SEEDS[0]}): the greedy "
                      f"policy satisfies it from {starts['success_rate']:.0%} of the {starts['possible']} starts where "
                      f"the planner finds a plan ({starts['seconds']:.0f} s, training included)."]
    return "\n".join(lines) + "\n"


def main() -> None:
    DOCS.mkdir(exist_ok=True)
    only = set(sys.argv[1:])
    if "running" in only:
        only = (only - {"running"}) | {"running example"}
    names = [name for name in targets()[1] if not only or name in only]
    with ProcessPoolExecutor(max_workers=2) as pool:
        jobs = [(name, seed) for name in names for seed in SEEDS]
        starts = pool.submit(random_starts) if not only else None
        rows = combine(list(pool.map(run, jobs)))
        result = {"benchmark": "rl", "command": "python benchmarks/rl.py", "steps": STEPS, "seeds": list(SEEDS),
                  "formulas": rows}
        if starts is not None:
            result["random_starts"] = starts.result()
    if only and RESULTS.exists():  # re-run some formulas: keep the other rows
        earlier = json.loads(RESULTS.read_text())
        fresh = {row["task"]: row for row in rows}
        earlier["formulas"] = [fresh.pop(r["task"], r) for r in earlier["formulas"]] + list(fresh.values())
        result = earlier
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    TABLE.write_text(table(result))
    print(f"wrote {RESULTS} and {TABLE}")


if __name__ == "__main__":
    main()
