"""How long each command takes to start, in a fresh process: the ones that need no
language models must not load them.

Run with ``make bench`` (or ``python benchmarks/startup.py``). Writes
``benchmarks/results/startup.json``. Goal: ``dialoguestl --help`` under 1 s.
"""

from __future__ import annotations

import json
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results" / "startup.json"
COMMANDS = [
    ["--help"],
    ["formula", "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"],
    ["check", str(HERE / "paper" / "tasks.json")],
    ["render", "--ascii"],
    ["plan", "F[0,5](fireOff)"],
    ["parse", "Turn on the lamp before picking up the purple cube"],
]


def wall(argv: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run([str(Path(sys.executable).parent / "dialoguestl"), *argv], check=True, capture_output=True)
    return time.perf_counter() - start


def main() -> None:
    rows = []
    for argv in COMMANDS:
        wall(argv)  # warm the disk cache
        runs = [wall(argv) for _ in range(3)]
        rows.append({"command": " ".join(["dialoguestl", *argv[:1]]), "seconds_median": round(statistics.median(runs), 2),
                     "seconds_runs": [round(r, 2) for r in runs]})
        print(f"{rows[-1]['seconds_median']:6.2f} s  {rows[-1]['command']}")
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps({"benchmark": "startup", "command": "python benchmarks/startup.py",
                                   "machine": f"{platform.machine()}, 2 cores", "commands": rows}, indent=2) + "\n")


if __name__ == "__main__":
    main()
