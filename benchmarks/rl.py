"""Deep Q-learning on the 17 target formulas of the paper, the running example and one of
each new task shape, against the exact planner: the sweep spec ``sweeps/rl.json``.

Run with ``python benchmarks/rl.py`` (``make bench-rl``; about 15 minutes on 2 cores, so
``make bench`` leaves it out). It is ``dialoguestl sweep benchmarks/sweeps/rl.json`` on two
workers (``--ray ADDRESS``: on a Ray cluster), every target trained with seeds 0, 1 and 2
as ``dialoguestl policy`` trains it (the planner's optimum, DQN until its greedy policy is
as short, the greedy rollout), one row per run in ``benchmarks/results/rl_runs.json`` as it
arrives: ``--resume`` goes on with a sweep that was stopped, ``python benchmarks/rl.py
task_4 "running example"`` runs those targets again and keeps the other rows. DQN's runs
differ much from seed to seed, so the table reports every seed's verdict and the median
episodes. Then the paper's running example from 100 random start cells. Writes
``benchmarks/results/rl.json``, the table ``benchmarks/results/rl.md`` (the README's) and
pictures in ``docs/`` (seed 0's).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
from rl_common import RUNNING, SPEC, targets

ROOT = Path(__file__).resolve().parent
RUNS = ROOT / "results" / "rl_runs.json"  # the sweep's rows, one per run
RESULTS = ROOT / "results" / "rl.json"
TABLE = ROOT / "results" / "rl.md"
DOCS = ROOT.parent / "docs"
STEPS = json.loads(SPEC.read_text())["steps"]  # the budget; training stops once the greedy policy is as short as the optimum
RANDOM_START_STEPS = 80_000
JOBS = 2  # two runs side by side on the two cores, one torch thread each


def combine(rows: list[dict]) -> list[dict]:
    """One row per target: every seed's run, and the medians."""
    combined = []
    for name in dict.fromkeys(r["run"]["name"] for r in rows):
        mine = [r for r in rows if r["run"]["name"] == name]
        failed = [r for r in mine if r.get("error")]
        if failed:
            raise SystemExit(f"{name}, seed {failed[0]['run']['seed']}: {failed[0]['error']}")
        firsts = [r["first_perfect_episode"] for r in mine if r["first_perfect_episode"] is not None]
        every = len(firsts) == len(mine)
        combined.append({
            "task": name, "formula": mine[0]["run"]["formula"], "optimum": mine[0]["optimum"],
            "successes": sum(r["satisfied"] for r in mine), "optimal": sum(r["optimal"] for r in mine),
            "lengths": [r["done_after"] for r in mine],
            "median_first_perfect_episode": float(np.median(firsts)) if every else None,
            "max_first_perfect_episode": max(firsts) if every else None,
            "median_seconds": float(np.median([r["training_seconds"] for r in mine])),
            "runs": [{"seed": r["run"]["seed"], **{k: v for k, v in r.items() if k not in ("run", "optimum", "error")}}
                     for r in mine],
        })
    return combined


def pictures() -> None:
    """The running example's learning curve and greedy policy, seed 0, in ``docs/``."""
    from dialoguestl.rl.figures import learning_curve
    from dialoguestl.rl.train import learn_policy

    domain, found = targets()
    formula, overrides = found["running example"]
    learned = learn_policy(domain, formula, overrides, steps=STEPS, seed=0)
    learning_curve(learned.training.curve.points, DOCS / "running_example_curve.png", f"DQN on {RUNNING} (lamp off)")
    domain.picture(learned.greedy.trace).save(DOCS / "running_example_policy.png")


def random_starts() -> dict:
    from dialoguestl.rl import plan
    from dialoguestl.rl.train import greedy_policy, make_env, train_dqn

    domain, found = targets()
    formula, overrides = found["running example"]
    start = time.perf_counter()
    training = train_dqn(domain, formula, overrides, steps=RANDOM_START_STEPS, seed=0, random_start=True,
                         eval_every=100, eval_episodes=10)
    env = make_env(domain, formula, overrides, random_start=True)
    act = greedy_policy(training.model, env)
    rng = np.random.default_rng(0)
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
        median, worst = row["median_first_perfect_episode"], row["max_first_perfect_episode"]
        first = "not in every seed" if median is None else f"{median:,.0f} ({worst:,})"
        lines.append(f"| {row['task']}: `{formula}` | {row['successes']}/{seeds} | {lengths} ({row['optimum']}) | {first} "
                     f"| {row['median_seconds']:.0f} s |")
    starts = result.get("random_starts")
    if starts:
        lines += ["", f"The running example from {starts['starts']} random start cells (seed 0): the greedy "
                      f"policy satisfies it from {starts['success_rate']:.0%} of the {starts['possible']} starts where "
                      f"the planner finds a plan ({starts['seconds']:.0f} s, training included)."]
    return "\n".join(lines) + "\n"


def forget(names: set[str]) -> None:
    """Drop the rows of the targets named (all, if none is) from the sweep's results, so that
    they are run again."""
    if not RUNS.exists():
        return
    results = json.loads(RUNS.read_text())
    kept = [r for r in results["rows"] if names and r["run"]["name"] not in names]
    RUNS.write_text(json.dumps({**results, "rows": kept}, indent=2) + "\n")


def main() -> None:
    from dialoguestl.rl.sweep import read_spec, sweep

    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("names", nargs="*", help="targets to run again (by their name in the spec), keeping the rest")
    parser.add_argument("--resume", action="store_true", help="go on with the runs not yet in rl_runs.json")
    parser.add_argument("--ray", metavar="ADDRESS", help="run on the Ray cluster at ADDRESS (auto, HOST:PORT, local)")
    args = parser.parse_args()
    runs = read_spec(SPEC)
    unknown = set(args.names) - {run.name for run in runs}
    if unknown:
        parser.error(f"no target named {sorted(unknown)[0]!r} in {SPEC.name}")
    if not args.resume:
        forget(set(args.names))
    RUNS.parent.mkdir(parents=True, exist_ok=True)
    DOCS.mkdir(exist_ok=True)

    def progress(done: int, total: int) -> None:
        print(f"{done}/{total} runs", flush=True)

    start = time.perf_counter()
    rows = sweep(runs, RUNS, None if args.ray else JOBS, progress, cluster=args.ray)
    result = {"benchmark": "rl", "command": "python benchmarks/rl.py", "spec": f"benchmarks/sweeps/{SPEC.name}",
              "steps": STEPS, "seeds": sorted({run.seed for run in runs}), "formulas": combine(rows),
              "sweep": {"seconds": round(time.perf_counter() - start, 1), "resumed": args.resume or bool(args.names),
                        "training_seconds": round(sum(r["training_seconds"] for r in rows), 1)}}
    if args.names and RESULTS.exists():  # some targets run again: the rest of the results stand
        result["random_starts"] = json.loads(RESULTS.read_text()).get("random_starts")
    else:
        pictures()
        result["random_starts"] = random_starts()
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    TABLE.write_text(table(result))
    print(f"wrote {RESULTS} and {TABLE}")


if __name__ == "__main__":
    main()
