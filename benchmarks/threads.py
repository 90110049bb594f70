"""PyTorch's thread count, measured: one sentence batch and one short DQN training with 1
and with 2 threads, alone and with a second process competing for the cores.

Run with ``python benchmarks/threads.py`` (about 4 minutes). Writes
``benchmarks/results/threads.json`` and ``threads.md``; ``dialoguestl.threads.DEFAULT``
is chosen from it.
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"

SENTENCES = """
import json, statistics, time
from dialoguestl.domain import load_benchmark
from dialoguestl.nl import language_for
benchmark = load_benchmark({tasks!r})
language = language_for(benchmark.domain)
sentences = [s for task in benchmark.tasks for s in task.sentences]
for sentence in sentences:
    language.understand(sentence)
times = []
for _ in range(3):
    for sentence in sentences:
        language.model.embedder.memory.clear()
        start = time.perf_counter()
        language.understand(sentence)
        times.append(time.perf_counter() - start)
print(json.dumps({{"ms_median": statistics.median(times) * 1e3}}))
"""

TRAINING = """
import json, time
from dialoguestl.domain import load_domain
from dialoguestl.rl.train import train_dqn
from dialoguestl.stl import parse
formula = parse("F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))")
start = time.perf_counter()
training = train_dqn(load_domain("paper"), formula, {"lamp": "off"}, steps=4000, seed=1)
print(json.dumps({"seconds": time.perf_counter() - start}))
"""

# A second process that keeps one core busy, as another job on the machine would.
COMPETITOR = "import numpy as np\nx = np.random.default_rng(0).random((300, 300))\nwhile True:\n    x = x @ x / 300\n"


def run(script: str, threads: int, competing: bool) -> dict:
    env = {**os.environ, "DIALOGUESTL_THREADS": str(threads), "OMP_NUM_THREADS": "1"}
    competitor = subprocess.Popen([sys.executable, "-c", COMPETITOR], env={**os.environ, "OMP_NUM_THREADS": "1"}) \
        if competing else None
    try:
        done = subprocess.run([sys.executable, "-c", script], env=env, check=True, capture_output=True, text=True)
    finally:
        if competitor is not None:
            competitor.kill()
            competitor.wait()
    return json.loads(done.stdout.strip().splitlines()[-1])


def main() -> None:
    sentences = SENTENCES.format(tasks=str(HERE / "paper" / "tasks.json"))
    rows = []
    for competing in (False, True):
        for threads in (1, 2):
            sentence = statistics.median(run(sentences, threads, competing)["ms_median"] for _ in range(2))
            training = run(TRAINING, threads, competing)["seconds"]
            rows.append({"threads": threads, "competing": competing, "sentence_ms_median": round(sentence, 1),
                         "training_seconds": round(training, 1)})
            print(rows[-1])
    by = {(r["threads"], r["competing"]): r for r in rows}
    ratios = {
        f"{'competing' if competing else 'alone'}": {
            "sentence_2_over_1": round(by[2, competing]["sentence_ms_median"] / by[1, competing]["sentence_ms_median"], 2),
            "training_2_over_1": round(by[2, competing]["training_seconds"] / by[1, competing]["training_seconds"], 2),
        } for competing in (False, True)
    }
    report = {"benchmark": "threads", "command": "python benchmarks/threads.py",
              "machine": f"{platform.machine()}, {os.cpu_count()} cores", "rows": rows, "ratios": ratios}
    RESULTS.mkdir(exist_ok=True)
    (RESULTS / "threads.json").write_text(json.dumps(report, indent=2) + "\n")
    lines = ["| PyTorch threads | another process busy | one sentence (median) | 4,000 DQN steps |", "|---|---|---|---|"]
    lines += [f"| {r['threads']} | {'yes' if r['competing'] else 'no'} | {r['sentence_ms_median']} ms | "
              f"{r['training_seconds']} s |" for r in rows]
    lines.append("")
    lines += [f"{where}: 2 threads take {v['sentence_2_over_1']}x the time of 1 per sentence, "
              f"{v['training_2_over_1']}x for training" for where, v in ratios.items()]
    (RESULTS / "threads.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
