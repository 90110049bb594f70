"""Deep Q-learning on the 17 target formulas of the paper, against the exact planner.

Run with ``python benchmarks/rl.py`` (``make bench-rl``; it takes about 20 minutes on 2
cores, so ``make bench`` leaves it out); ``python benchmarks/rl.py task_4 running`` re-runs
some formulas and keeps the other rows. For each target (with its task's initial-state
overrides): train Stable-Baselines3 DQN, evaluate the greedy policy, and report success,
episodes until the first greedy evaluation at 100%, wall time, and the policy's length
against the planner's optimum. Then the paper's running example from 100 random start
cells. Writes ``benchmarks/results/rl.json`` and pictures in ``docs/``.
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np

from dialoguestl.domain import load_benchmark, load_domain
from dialoguestl.rl import evaluate, make_env, plan, train_dqn
from dialoguestl.rl.figures import learning_curve
from dialoguestl.stl import parse

ROOT = Path(__file__).resolve().parent
TASKS = ROOT.parent.parent / "shared" / "paper" / "tasks.json"
RESULTS = ROOT / "results" / "rl.json"
DOCS = ROOT.parent / "docs"
RUNNING = "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"
STEPS = 75_000  # the budget; training stops once the greedy policy is as short as the optimum
RANDOM_START_STEPS = 80_000
SEED = 0


def one(domain, formula, overrides, name: str) -> dict:
    optimum = plan(domain, formula, overrides)
    env = make_env(domain, formula, overrides)
    # An invariant's episodes last its whole horizon, however short its optimum.
    target = env.unwrapped.horizon if optimum.actions == () else len(optimum.actions or ())
    training = train_dqn(domain, formula, overrides, steps=STEPS, seed=SEED, stop_length=target)
    greedy = evaluate(lambda obs: training.model.predict(obs, deterministic=True)[0], env)
    row = {
        "task": name, "formula": str(formula), "success": greedy.success_rate, "robustness": greedy.mean_robustness,
        "length": len(greedy.actions), "optimum": None if optimum.actions is None else len(optimum.actions),
        "first_perfect_episode": training.curve.first_perfect, "episodes": training.curve.done_episodes,
        "seconds": training.seconds, "actions": greedy.actions,
    }
    if name == "running example":
        learning_curve(training.curve.points, DOCS / "running_example_curve.png", f"DQN on {formula} (lamp off)")
        domain.picture(greedy.trace).save(DOCS / "running_example_policy.png")
    print(f"{name:<16} success {row['success']:.0%}  length {row['length']} (optimum {row['optimum']})  "
          f"first 100% after {row['first_perfect_episode']} episodes  {row['seconds']:.0f} s", flush=True)
    return row


def random_starts(domain) -> dict:
    formula = parse(RUNNING)
    overrides = {"lamp": "off"}
    start = time.perf_counter()
    training = train_dqn(domain, formula, overrides, steps=RANDOM_START_STEPS, seed=SEED, random_start=True,
                         eval_every=100, eval_episodes=10)
    env = make_env(domain, formula, overrides, random_start=True)
    rng = np.random.default_rng(SEED)
    possible = successes = 0
    for episode in range(100):
        obs, _ = env.reset(seed=int(rng.integers(2**31)))
        if plan(domain, formula, overrides, start=env.unwrapped.trace[0]).actions is None:
            continue
        possible += 1
        while True:
            obs, _, terminated, truncated, info = env.step(training.model.predict(obs, deterministic=True)[0])
            if terminated or truncated:
                successes += info["is_success"]
                break
    row = {"formula": RUNNING, "starts": 100, "possible": possible, "success_rate": successes / max(possible, 1),
           "seconds": time.perf_counter() - start}
    print(f"random starts    {successes}/{possible} possible starts satisfied ({row['seconds']:.0f} s)", flush=True)
    return row


def main() -> None:
    DOCS.mkdir(exist_ok=True)
    benchmark = load_benchmark(TASKS)
    only = set(sys.argv[1:])
    rows = []
    if not only or "running" in only:
        rows.append(one(benchmark.domain, parse(RUNNING), {"lamp": "off"}, "running example"))
    for task in benchmark.tasks:
        if not only or task.id in only:
            rows.append(one(benchmark.domain, task.target, task.overrides, task.id))
    result = {"benchmark": "rl", "command": "python benchmarks/rl.py", "steps": STEPS, "seed": SEED, "formulas": rows}
    if only and RESULTS.exists():  # re-run some tasks: keep the other rows
        earlier = json.loads(RESULTS.read_text())
        fresh = {row["task"] for row in rows}
        earlier["formulas"] = [r if r["task"] not in fresh else next(x for x in rows if x["task"] == r["task"])
                               for r in earlier["formulas"]]
        result = earlier
    else:
        result["random_starts"] = random_starts(load_domain("paper"))
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
