"""Deep Q-learning on the two worlds read from files: one untimed target of each shape
(go to, a sequence, a goal and a constraint, a choice then a goal, keep off until), with
``dialoguestl policy`` as a user runs it (the planner's optimum first, training that stops
once the greedy policy is as short as it), seed 0.

Run with ``python benchmarks/worlds_rl.py`` (a few minutes; ``make bench`` leaves it out).
Writes ``benchmarks/results/worlds_rl.json``.
"""

from __future__ import annotations

import json
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results" / "worlds_rl.json"
TARGETS = [
    ("cleanup", "F[0,inf](robotIn(yellow))"),
    ("cleanup", "F[0,inf](robotIn(blue) & F[0,inf](robotIn(red)))"),
    ("cleanup", "F[0,inf](robotIn(yellow)) & G[0,inf](!robotIn(blue))"),
    ("cleanup", "F[0,inf]((robotIn(red) | robotIn(yellow)) & F[0,inf](robotIn(green)))"),
    ("cleanup", "!robotIn(green) U[0,inf] robotIn(red)"),
    ("drone", "F[0,inf](robotAtLandmark(3))"),
    ("drone", "F[0,inf](robotOnFloor(2) & F[0,inf](robotAtLandmark(2)))"),
    ("drone", "F[0,inf](robotAtLandmark(1)) & G[0,inf](!robotOnFloor(2))"),
    ("drone", "F[0,inf]((robotAtLandmark(1) | robotAtLandmark(2)) & F[0,inf](robotOnFloor(3)))"),
    ("drone", "!robotOnFloor(2) U[0,inf] robotAtLandmark(1)"),
]


def main() -> None:
    rows = []
    with tempfile.TemporaryDirectory() as folder:
        for world, target in TARGETS:
            done = subprocess.run([str(Path(sys.executable).parent / "dialoguestl"), "policy", target, "--world", world,
                                   "--seed", "0", "-o", str(Path(folder) / "policy.zip"), "--json"],
                                  check=True, capture_output=True, text=True)
            report = json.loads(done.stdout)
            row = {"world": world, "formula": target, "satisfied": report["satisfied"],
                   "done_after": report["done_after"], "optimum": report["optimum_length"],
                   "optimal": report["satisfied"] and report["done_after"] == report["optimum_length"],
                   "episodes": report["episodes"], "steps": report["steps"],
                   "training_seconds": round(report["seconds"], 1)}
            rows.append(row)
            print(f"{world:8} {target:75} {'optimal' if row['optimal'] else 'satisfied' if row['satisfied'] else 'FAILS'}"
                  f" ({row['done_after']} / {row['optimum']} steps, {row['episodes']} episodes, {row['training_seconds']} s)")
    result = {"benchmark": "worlds_rl", "command": "python benchmarks/worlds_rl.py",
              "machine": f"{platform.machine()}, 2 cores", "targets": rows,
              "optimal": sum(r["optimal"] for r in rows), "satisfied": sum(r["satisfied"] for r in rows)}
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(f"{result['optimal']} of {len(rows)} optimal, {result['satisfied']} satisfied")


if __name__ == "__main__":
    main()
