"""Long tasks end to end: sentences of 4 to 8 literals (sequences, a choice, constraints
beside them) in the drone, CleanUp and timed bakery worlds, each with the planner's
demonstration and the oracle user, in-process after warm-up; and, from the stored results
of every development bench file (``benchmarks/results/*.json``), the session time of a
sentence: median and 99th percentile.

The readings of what a sentence names are composed directly from its mentions, so a long
chain costs what a short one does, not an enumeration of every tree (the rules' candidates
go 5 -> 45 -> 602 from 2 to 4 goals). Goals (issue 24): median at most 50 ms a sentence,
99th percentile at most 1 s, a 6- to 8-literal task at most 1 s.

    python benchmarks/long_tasks.py   # -> benchmarks/results/long_tasks.json
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import time
from pathlib import Path

from dialoguestl.dialogue import OracleUser, Session
from dialoguestl.domain import load_domain
from dialoguestl.nl import language_for
from dialoguestl.rl.planner import plan
from dialoguestl.stl import Atom, canonical, parse
from dialoguestl.stl.ast import preorder

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results" / "long_tasks.json"
RUNS = 3
TASKS = [
    ("drone", "go to landmark 1, then the blue room, then the red or green room, then landmark 3, never enter "
              "the purple room and stay out of orange",
     "F[0,inf](robotAtLandmark(1) & F[0,inf](robotIn(blue) & F[0,inf]((robotIn(red) | robotIn(green)) & "
     "F[0,inf](robotAtLandmark(3))))) & G[0,inf](!robotIn(purple) & !robotIn(orange))"),
    ("drone", "visit red, green, blue, purple, orange and yellow in that order",
     "F[0,inf](robotIn(red) & F[0,inf](robotIn(green) & F[0,inf](robotIn(blue) & F[0,inf](robotIn(purple) & "
     "F[0,inf](robotIn(orange) & F[0,inf](robotIn(yellow)))))))"),
    ("drone", "go to landmark 1 then landmark 2 then landmark 3 then the red room then the blue room, avoid green",
     "F[0,inf](robotAtLandmark(1) & F[0,inf](robotAtLandmark(2) & F[0,inf](robotAtLandmark(3) & "
     "F[0,inf](robotIn(red) & F[0,inf](robotIn(blue)))))) & G[0,inf](!robotIn(green))"),
    ("cleanup", "blue then red then blue then green then yellow",
     "F[0,inf](robotIn(blue) & F[0,inf](robotIn(red) & F[0,inf](robotIn(blue) & F[0,inf](robotIn(green) & "
     "F[0,inf](robotIn(yellow))))))"),
    ("benchmarks/worlds/bakery.json", "turn on the oven within 15 seconds, then get the tray within 20 seconds, "
                                      "then go to the shop within 20 seconds and open the shutter within 10 seconds",
     "F[0,15](ovenOn & F[0,20](holding(tray) & F[0,20](robotIn(shop) & F[0,10](shutterOpen))))"),
]


def main() -> None:
    rows = []
    for world_name, sentence, target_text in TASKS:
        world = load_domain(world_name, HERE.parent)
        language = language_for(world)
        target = parse(target_text)
        walk = list(plan(world, target).actions)
        seconds, result = [], None
        for run in range(RUNS + 1):  # the first run warms up
            began = time.perf_counter()
            result = Session(world, sentence, [walk], OracleUser(target, world), language=language).run()
            if run:
                seconds.append(time.perf_counter() - began)
        rows.append({"world": world_name, "sentence": sentence, "literals": len(_literals(target)),
                     "correct": canonical(result.formula, world.complement) == canonical(target, world.complement),
                     "questions": len(result.exchanges), "seconds_median": round(statistics.median(seconds), 3)})
        print(f"{rows[-1]['literals']} literals, {rows[-1]['seconds_median'] * 1000:.0f} ms, "
              f"{'right' if rows[-1]['correct'] else 'WRONG'}: {sentence}")
    stored = _stored_session_seconds()
    report = {
        "benchmark": "long_tasks", "command": "python benchmarks/long_tasks.py",
        "machine": f"{platform.machine()}, {os.cpu_count()} cores",
        "tasks": rows,
        "development_sessions": stored,
    }
    RESULTS.write_text(json.dumps(report, indent=1) + "\n")
    print(f"development sessions: {stored['sentences']} sentences, median {stored['ms_median']:.1f} ms, "
          f"p99 {stored['ms_p99']:.0f} ms -> {RESULTS}")


def _literals(formula) -> list:
    """The atoms of a formula, each as often as it stands in it."""
    return [node for node in preorder(formula) if isinstance(node, Atom)]


def _stored_session_seconds() -> dict:
    """Each development sentence's session seconds, as its bench file's last run stored them."""
    seconds = []
    for path in sorted((HERE / "results").glob("*.json")):
        if "heldout" in path.name or path.stem.endswith("_first") or path.stem.endswith("_before"):
            continue
        rows = json.loads(path.read_text()).get("sentences")
        if isinstance(rows, list):
            seconds += [row["seconds"] for row in rows if "seconds" in row]
    seconds.sort()
    return {"sentences": len(seconds), "ms_median": round(1000 * statistics.median(seconds), 1),
            "ms_p99": round(1000 * seconds[int(0.99 * (len(seconds) - 1))], 1),
            "ms_max": round(1000 * seconds[-1], 1)}


if __name__ == "__main__":
    main()
