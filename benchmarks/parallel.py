"""The work spread over this machine's cores, against one process at a time.

``dialoguestl bench --jobs N``: the largest development set (``benchmarks/dev.json``,
1,519 sentences) with ``--jobs 1`` and ``--jobs 2``, each in a fresh process as a user
runs it, and the fixed cost of each (starting, loading the models in the process or in
its two workers) from a set of two sentences, so that the speed-up past loading is
``(T1 - fixed1) / (T2 - fixed2)``; the reports compared sentence by sentence (the seconds
aside). ``dialoguestl sweep --jobs N``: the 10 untimed world targets of
``benchmarks/sweeps/worlds_rl.json`` on one worker and on two, against the longest run
and the sum of the runs, and the rows compared.

Each time is the best of two. Run with ``python benchmarks/parallel.py`` (about 9 minutes
on 2 cores). Writes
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


def main() -> None:
    data = json.loads(LARGEST.read_text())
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        tiny = folder / "two.json"  # the first task's first two sentences: the fixed cost
        first = data["tasks"][0]
        tiny.write_text(json.dumps({**data, "tasks": [{**first, "sentences": first["sentences"][:2]}]}))
        fixed = {j: wall("bench", str(tiny), "--jobs", str(j), "--json", str(folder / f"tiny{j}.json")) for j in (1, 2)}
        bench = {j: wall("bench", str(LARGEST), "--jobs", str(j), "--json", str(folder / f"dev{j}.json"))
                 for j in (1, 2)}
        reports = {j: json.loads((folder / f"dev{j}.json").read_text()) for j in (1, 2)}
        out = {j: folder / f"sweep{j}.json" for j in (1, 2)}
        sweep = {j: wall("sweep", str(SWEEP), "-o", str(out[j]), "--jobs", str(j), fresh=out[j]) for j in (1, 2)}
        swept = {j: json.loads((folder / f"sweep{j}.json").read_text())["rows"] for j in (1, 2)}
    same = [{k: v for k, v in row.items() if k != "seconds"} for row in reports[1]["sentences"]] == \
        [{k: v for k, v in row.items() if k != "seconds"} for row in reports[2]["sentences"]]
    kept = ("run", "satisfied", "done_after", "optimum", "episodes", "steps_trained", "error")
    runs = [row["seconds"] for row in swept[1]]
    result = {
        "benchmark": "parallel", "command": "python benchmarks/parallel.py",
        "machine": f"{platform.machine()}, {os.cpu_count()} cores",
        "bench": {
            "set": "benchmarks/dev.json", "sentences": len(reports[1]["sentences"]), "identical_reports": same,
            "seconds": {f"jobs_{j}": round(bench[j], 1) for j in bench},
            "fixed_seconds": {f"jobs_{j}": round(fixed[j], 1) for j in fixed},
            "speed_up": round(bench[1] / bench[2], 2),
            "speed_up_past_loading": round((bench[1] - fixed[1]) / (bench[2] - fixed[2]), 2),
        },
        "sweep": {
            "spec": "benchmarks/sweeps/worlds_rl.json", "runs": len(runs),
            "identical_rows": [[r[k] for k in kept] for r in swept[1]] == [[r[k] for k in kept] for r in swept[2]],
            "seconds": {f"jobs_{j}": round(sweep[j], 1) for j in sweep},
            "longest_run_seconds": max(runs), "sum_of_runs_seconds": round(sum(runs), 1),
            "speed_up": round(sweep[1] / sweep[2], 2),
        },
    }
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
