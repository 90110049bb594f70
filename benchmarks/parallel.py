"""The work spread over this machine's cores, against one process at a time.

``dialoguestl bench --jobs N``: the largest development set (``benchmarks/dev.json``,
1,519 sentences) with ``--jobs 1``, ``--jobs 2`` and ``--ray local`` (a Ray instance
started for the command on this machine, its two cores), each in a fresh process as a user
runs it, and the fixed cost of each (starting, loading the models in the process or in
its two workers) from a set of two sentences, so that the speed-up past loading is
``(T1 - fixed1) / (T2 - fixed2)``; the reports compared sentence by sentence (the seconds
aside). ``dialoguestl sweep --jobs N``: the 10 untimed world targets of
``benchmarks/sweeps/worlds_rl.json`` on one worker, on two and on local Ray, against the longest run
and the sum of the runs, and the rows compared.

Each time is the best of two. Run with ``python benchmarks/parallel.py`` (about 14 minutes
on 2 cores; Ray installed: ``pip install -e '.[ray]'``). Writes
``benchmarks/results/parallel.json``.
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
RESULTS = ROOT / "results" / "parallel.json"
LARGEST = ROOT / "dev.json"
SWEEP = ROOT / "sweeps" / "worlds_rl.json"


REPEATS = 2  # each command's best wall time of this many (a fresh process's time varies by a few seconds)


def wall(*arguments: str, fresh: Path | None = None) -> float:
    """The best wall seconds of a ``dialoguestl`` command, each time in a fresh process
    (and without the results file ``fresh``: a sweep resumes from it)."""
    command = [str(Path(sys.executable).parent / "dialoguestl"), *arguments]
    times = []
    for _ in range(REPEATS):
        if fresh is not None:
            fresh.unlink(missing_ok=True)
        start = time.perf_counter()
        subprocess.run(command, check=True, capture_output=True, env={**os.environ, "DIALOGUESTL_THREADS": "1"})
        times.append(time.perf_counter() - start)
    return min(times)


WAYS = {"jobs_1": ("--jobs", "1"), "jobs_2": ("--jobs", "2"), "ray_local": ("--ray", "local")}


def main() -> None:
    data = json.loads(LARGEST.read_text())
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        tiny = folder / "two.json"  # the first task's first two sentences: the fixed cost
        first = data["tasks"][0]
        tiny.write_text(json.dumps({**data, "tasks": [{**first, "sentences": first["sentences"][:2]}]}))
        fixed = {way: wall("bench", str(tiny), *WAYS[way], "--json", str(folder / f"tiny_{way}.json")) for way in WAYS}
        bench = {way: wall("bench", str(LARGEST), *WAYS[way], "--json", str(folder / f"dev_{way}.json")) for way in WAYS}
        reports = {way: json.loads((folder / f"dev_{way}.json").read_text())["sentences"] for way in WAYS}
        out = {way: folder / f"sweep_{way}.json" for way in WAYS}
        sweep = {way: wall("sweep", str(SWEEP), "-o", str(out[way]), *WAYS[way], fresh=out[way]) for way in WAYS}
        swept = {way: json.loads(out[way].read_text())["rows"] for way in WAYS}
    kept = ("run", "satisfied", "done_after", "optimum", "episodes", "steps_trained", "error")
    runs = [row["seconds"] for row in swept["jobs_1"]]

    def sentences(way: str) -> list[dict]:
        return [{k: v for k, v in row.items() if k != "seconds"} for row in reports[way]]

    result = {
        "benchmark": "parallel", "command": "python benchmarks/parallel.py",
        "machine": f"{platform.machine()}, {os.cpu_count()} cores",
        "bench": {
            "set": "benchmarks/dev.json", "sentences": len(reports["jobs_1"]),
            "identical_reports": {way: sentences(way) == sentences("jobs_1") for way in WAYS if way != "jobs_1"},
            "seconds": {way: round(bench[way], 1) for way in WAYS},
            "fixed_seconds": {way: round(fixed[way], 1) for way in WAYS},
            "speed_up": {way: round(bench["jobs_1"] / bench[way], 2) for way in WAYS if way != "jobs_1"},
            "speed_up_past_loading": {way: round((bench["jobs_1"] - fixed["jobs_1"]) / (bench[way] - fixed[way]), 2)
                                      for way in WAYS if way != "jobs_1"},
        },
        "sweep": {
            "spec": "benchmarks/sweeps/worlds_rl.json", "runs": len(runs),
            "identical_rows": {way: [[r[k] for k in kept] for r in swept[way]] ==
                               [[r[k] for k in kept] for r in swept["jobs_1"]] for way in WAYS if way != "jobs_1"},
            "seconds": {way: round(sweep[way], 1) for way in WAYS},
            "longest_run_seconds": max(runs), "sum_of_runs_seconds": round(sum(runs), 1),
            "speed_up": {way: round(sweep["jobs_1"] / sweep[way], 2) for way in WAYS if way != "jobs_1"},
        },
    }
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
