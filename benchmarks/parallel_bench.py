"""``dialoguestl bench --jobs N`` against one process: the largest development set
(``benchmarks/dev.json``, 1,519 sentences) with ``--jobs 1`` and ``--jobs 2``, each in a
fresh process as a user runs it, and the fixed cost of each (starting, loading the models
in the process or in its two workers) from a set of two sentences, so that the speed-up
past loading is ``(T1 - fixed1) / (T2 - fixed2)``. Also checks that the reports are the
same, sentence by sentence (the seconds aside).

Run with ``python benchmarks/parallel_bench.py`` (about 4 minutes on 2 cores). Writes
``benchmarks/results/parallel_bench.json``.
"""

from __future__ import annotations

import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent
RESULTS = ROOT / "results" / "parallel_bench.json"
LARGEST = ROOT / "dev.json"


def bench(path: Path, jobs: int, out: Path) -> float:
    """Wall seconds of one ``dialoguestl bench`` in a fresh process."""
    command = [str(Path(sys.executable).parent / "dialoguestl"), "bench", str(path), "--jobs", str(jobs), "--json", str(out)]
    start = time.perf_counter()
    subprocess.run(command, check=True, capture_output=True, env={**os.environ, "DIALOGUESTL_THREADS": "1"})
    return time.perf_counter() - start


def main() -> None:
    data = json.loads(LARGEST.read_text())
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        tiny = folder / "two.json"  # the first task's first two sentences: the fixed cost
        first = data["tasks"][0]
        tiny.write_text(json.dumps({**data, "tasks": [{**first, "sentences": first["sentences"][:2]}]}))
        fixed = {jobs: bench(tiny, jobs, folder / f"tiny{jobs}.json") for jobs in (1, 2)}
        wall = {jobs: bench(LARGEST, jobs, folder / f"dev{jobs}.json") for jobs in (1, 2)}
        reports = {jobs: json.loads((folder / f"dev{jobs}.json").read_text()) for jobs in (1, 2)}
    same = [{k: v for k, v in row.items() if k != "seconds"} for row in reports[1]["sentences"]] == \
        [{k: v for k, v in row.items() if k != "seconds"} for row in reports[2]["sentences"]]
    result = {
        "benchmark": "parallel_bench", "command": "python benchmarks/parallel_bench.py",
        "machine": f"{platform.machine()}, {os.cpu_count()} cores", "set": "benchmarks/dev.json",
        "sentences": len(reports[1]["sentences"]), "identical_reports": same,
        "seconds": {f"jobs_{j}": round(wall[j], 1) for j in wall},
        "fixed_seconds": {f"jobs_{j}": round(fixed[j], 1) for j in fixed},
        "speed_up": round(wall[1] / wall[2], 2),
        "speed_up_past_loading": round((wall[1] - fixed[1]) / (wall[2] - fixed[2]), 2),
    }
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
