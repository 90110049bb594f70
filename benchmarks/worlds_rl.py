"""Deep Q-learning on the two worlds read from files: one untimed target of each shape
(go to, a sequence, a goal and a constraint, a choice then a goal, keep off until), and a
three-landmark sequence on the drone world stretched to 40x40 and 60x60 cells on 5 floors
(``benchmarks/worlds/scaled.py``), with ``dialoguestl policy`` as a user runs it (the
planner's optimum first, training that stops once the greedy policy is as short as it),
seed 0; each run's peak memory (the process's maximum resident set).

Run with ``python benchmarks/worlds_rl.py`` (a few minutes; ``make bench`` leaves it out).
Writes ``benchmarks/results/worlds_rl.json``.
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "worlds"))
from scaled import scaled_drone  # noqa: E402

RESULTS = Path(__file__).resolve().parent / "results" / "worlds_rl.json"
SPEC = Path(__file__).resolve().parent / "sweeps" / "worlds_rl.json"  # the targets, as dialoguestl sweep takes them
TARGETS = [(target["world"], target["formula"]) for target in json.loads(SPEC.read_text())["targets"]]
THREE_LANDMARKS = "F[0,inf](robotAtLandmark(1) & F[0,inf](robotAtLandmark(2) & F[0,inf](robotAtLandmark(3))))"
# the drone world stretched (cells a side, floors), with the default reward (untimed: steps)
# and, on 40x40x5, the shaped flag reward with the default budget, the reward that was
# everyone's default before
BIG = [(40, 5, None), (60, 5, None), (40, 5, "shaped")]


def policy(world: str, target: str, folder: Path, reward: str | None = None) -> tuple[dict, int]:
    """``dialoguestl policy``'s report, and the process's peak memory in MB."""
    command = [str(Path(sys.executable).parent / "dialoguestl"), "policy", target, "--world", world, "--seed", "0",
               "-o", str(folder / "policy.zip"), "--json", *(["--reward", reward] if reward else [])]
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        process = subprocess.Popen(command, stdout=out, stderr=err, text=True)
        _, status, usage = os.wait4(process.pid, 0)  # (what subprocess's wait does, with the child's resource use)
        process.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0), err.seek(0)
        if process.returncode:
            raise SystemExit(f"{' '.join(command)} failed: {err.read().strip()}")
        return json.loads(out.read()), usage.ru_maxrss // 1024


def row_of(world: str, target: str, report: dict, megabytes: int, reward: str | None = None) -> dict:
    row = {"world": world, "formula": target, "reward": reward or "default", "satisfied": report["satisfied"],
           "done_after": report["done_after"], "optimum": report["optimum_length"],
           "optimal": report["satisfied"] and report["done_after"] == report["optimum_length"],
           "episodes": report["episodes"], "steps": report["steps"],
           "training_seconds": round(report["seconds"], 1), "peak_memory_mb": megabytes}
    verdict = "optimal" if row["optimal"] else "satisfied" if row["satisfied"] else "FAILS"
    print(f"{world:15} {target:75} {row['reward']:8} {verdict}"
          f" ({row['done_after']} / {row['optimum']} steps, {row['episodes']} episodes, {row['training_seconds']} s,"
          f" {megabytes} MB)", flush=True)
    return row


def main() -> None:
    rows = []
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        for world, target in TARGETS:
            rows.append(row_of(world, target, *policy(world, target, folder)))
        for side, floors, reward in BIG:
            world = folder / f"drone_{side}x{side}x{floors}.json"
            world.write_text(json.dumps(scaled_drone(side, floors)))
            report, megabytes = policy(str(world), THREE_LANDMARKS, folder, reward)
            rows.append(row_of(world.stem, THREE_LANDMARKS, report, megabytes, reward))
    result = {"benchmark": "worlds_rl", "command": "python benchmarks/worlds_rl.py",
              "machine": f"{platform.machine()}, 2 cores", "targets": rows,
              "optimal": sum(r["optimal"] for r in rows), "satisfied": sum(r["satisfied"] for r in rows)}
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(f"{result['optimal']} of {len(rows)} optimal, {result['satisfied']} satisfied")


if __name__ == "__main__":
    main()
