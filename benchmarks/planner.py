"""The exact planner: time, states and memory, on the formulas of the paper's tasks and on
harder ones, and how it scales with the horizon and the number of goals in a sequence.

Run with ``make bench`` (or ``python benchmarks/planner.py``). Writes
``benchmarks/results/planner.json`` and ``planner.md``. Goal: the hardest case below,
which took 283 s and 498 MB with breadth-first search, in under 5 s and 200 MB, measured
as the ``dialoguestl plan`` command (imports included) in a fresh process.
"""

from __future__ import annotations

import json
import platform
import resource
import subprocess
import sys
import time
import tracemalloc
from pathlib import Path

from dialoguestl.domain import load_benchmark, load_domain
from dialoguestl.domain.world import read_world
from dialoguestl.rl.planner import plan
from dialoguestl.stl import parse

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "worlds"))
from scaled import scaled_drone  # noqa: E402  (the benchmark's own world maker)
RESULTS = HERE / "results"
HARDEST = "F[0,30](itemOnRobot(greenCube) & F[0,10](robotAt(0,0)))"
GOALS = ["itemOnRobot(greenCube)", "robotSittingOnChair", "fireOff", "chargerPlugged", "lampOn", "doorOpen",
         "itemOnRobot(key)", "itemOnRobot(purpleCube)"]
GOAL_SETTINGS = {"lamp": "off", "fire": "on", "door": "closed"}  # (so that each step has something to do)
# a step, then a state kept for a time after it (the hotel a helper wrote): the bound counts the
# samples the keeping needs, or the search tries every time of arrival (past 100,000 nodes before)
KEPT_AFTER = ["F[0,40](robotIn(r12) & G[0,30](lightOn))", "F[0,40](itemIn(towels, r12) & G[0,30](lightOn))",
              "F[0,25](dishwasherOn & G[0,60](dishwasherOn))"]


# three things fetched, or delivered, in a given order in the two-floor clinic a helper wrote
FETCHES = ["F[0,inf](itemOnRobot(meds) & F[0,inf](itemOnRobot(linen) & F[0,inf](itemOnRobot(files))))",
           "F[0,inf](itemIn(meds, ward) & F[0,inf](itemIn(linen, ward) & F[0,inf](itemIn(files, ward))))"]
LANDMARKS = [f"robotAtLandmark({n})" for n in range(1, 6)]
# the drone world stretched (benchmarks/worlds/scaled.py): a 3-step and a 6-goal sequence
BIG = [(40, 5, "F[0,inf](robotAtLandmark(1) & F[0,inf](robotAtLandmark(2) & F[0,inf](robotAtLandmark(3))))"),
       (60, 5, "F[0,inf](" + " & F[0,inf](".join(LANDMARKS + ["robotOnFloor(1)"]) + ")" * 6)]


def sequence(goals: list[str], bound: int) -> str:
    """'F[0,b](g1 & F[0,b](g2 & ...))'."""
    text = goals[-1]
    for goal in reversed(goals[:-1]):
        text = f"{goal} & F[0,{bound}]({text})"
    return f"F[0,{bound}]({text})"


def measure(world, text: str, settings: dict, memory: bool = True) -> dict:
    """One plan's time, and (``memory``) its search's peak memory in a second run."""
    formula = parse(text)
    start = time.perf_counter()
    result = plan(world, formula, settings)
    seconds = time.perf_counter() - start
    row = {"formula": text, "settings": settings, "seconds": round(seconds, 3), "explored": result.explored,
           "length": None if result.actions is None else len(result.actions), "complete": result.complete}
    if memory:
        tracemalloc.start()
        plan(world, formula, settings)
        row["search_mb"] = round(tracemalloc.get_traced_memory()[1] / 1e6, 1)
        tracemalloc.stop()
    return row


def command(text: str) -> dict:
    """``dialoguestl plan`` in a fresh process: wall time and its peak resident memory."""
    start = time.perf_counter()
    done = subprocess.run([str(Path(sys.executable).parent / "dialoguestl"), "plan", text], capture_output=True,
                          text=True, check=False)
    seconds = time.perf_counter() - start
    rss_kb = resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss
    return {"formula": text, "seconds": round(seconds, 2), "max_rss_mb": round(rss_kb / 1e3, 1),
            "output": done.stdout.strip().splitlines()[0] if done.stdout else done.stderr.strip()}


def main() -> None:
    world = load_domain("paper")
    cli = command(HARDEST)  # first, so that the children's peak memory is its own
    tasks = load_benchmark(HERE / "paper" / "tasks.json")
    rows = [dict(measure(world, str(task.target), dict(task.overrides)), task=task.id) for task in tasks.tasks]
    rows.append(dict(measure(world, HARDEST, {}), task="hardest"))
    horizon = [dict(measure(world, f"F[0,{b}](itemOnRobot(greenCube) & F[0,{b}](robotAt(0,0)))", {}), bound=b)
               for b in (10, 20, 30, 40, 60)]
    goals = [dict(measure(world, sequence(GOALS[:k], 40), GOAL_SETTINGS if k > 4 else {}), goals=k)
             for k in range(1, len(GOALS) + 1)]
    hotel = load_domain("worlds/hotel.json", HERE)
    kept = [dict(measure(hotel, text, {}), world="hotel") for text in KEPT_AFTER]
    clinic = load_domain("worlds/clinic.json", HERE)
    fetches = [dict(measure(clinic, text, {}), world="clinic") for text in FETCHES]
    big = [dict(measure(read_world(scaled_drone(side, floors), "big"), text, {}, memory=False),
                world=f"drone {side}x{side}x{floors}") for side, floors, text in BIG]
    report = {
        "benchmark": "planner", "command": "python benchmarks/planner.py", "machine": f"{platform.machine()}, 2 cores",
        "hardest_command": cli, "paper_tasks_and_hardest": rows, "by_bound": horizon, "by_goals": goals,
        "kept_after_a_step": kept, "ordered_fetches": fetches, "big_worlds": big,
    }
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / "planner.json").write_text(json.dumps(report, indent=2) + "\n")
    lines = ["| formula | plan length | states explored | seconds | search memory (MB) |", "|---|---|---|---|---|"]
    for row in rows + horizon + goals + kept + fetches + big:
        where = f" ({row['world']})" if "world" in row else ""
        lines.append(f"| `{row['formula']}`{where} | {row['length']} | {row['explored']:,} | {row['seconds']} | "
                     f"{row.get('search_mb', '')} |")
    lines.append(f"\n`dialoguestl plan \"{HARDEST}\"`: {cli['seconds']} s, {cli['max_rss_mb']} MB resident "
                 f"(fresh process, imports included)")
    (RESULTS / "planner.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
