"""``dialoguestl policy`` on the paper's running example, as a user runs it: a fresh
process, the planner's optimum first, training that stops once the greedy policy is as
short as it.

Run with ``make bench`` (or ``python benchmarks/policy.py``). Writes
``benchmarks/results/policy.json``. Goals: under 30 s of wall time, at most 400 episodes.
"""

from __future__ import annotations

import json
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results" / "policy.json"
RUNNING = "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"


def main() -> None:
    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        done = subprocess.run([str(Path(sys.executable).parent / "dialoguestl"), "policy", RUNNING, "--state",
                               "lamp=off", "--seed", "0", "-o", str(Path(folder) / "running.zip"), "--json"],
                              check=True, capture_output=True, text=True)
        wall = time.perf_counter() - start
    report = json.loads(done.stdout)
    result = {"benchmark": "policy", "command": "python benchmarks/policy.py",
              "machine": f"{platform.machine()}, 2 cores", "formula": RUNNING, "wall_seconds": round(wall, 1),
              "training_seconds": round(report["seconds"], 1), "episodes": report["episodes"],
              "steps": report["steps"], "length": report["episode_length"], "optimum": report["optimum_length"],
              "satisfied": report["satisfied"]}
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(f"dialoguestl policy: {result['wall_seconds']} s wall ({result['training_seconds']} s training), "
          f"{result['episodes']} episodes, {result['length']} steps (optimum {result['optimum']})")


if __name__ == "__main__":
    main()
