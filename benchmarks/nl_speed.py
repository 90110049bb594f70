"""Language-layer speed: model loading in a fresh process, then each sentence after warm-up.

Run with ``make bench`` (or ``python benchmarks/nl_speed.py``). Writes
``benchmarks/results/nl_speed.json``. Goals: loading at most 5 s, each sentence at most
20 ms median.
"""

from __future__ import annotations

import json
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

RESULTS = Path(__file__).parent / "results" / "nl_speed.json"
PAPER_TASKS = Path(__file__).resolve().parent / "paper" / "tasks.json"
EXTRA = [
    "Before picking up the purple cube, turn on the lamp",
    "If the gate is open, close it",
    "Never walk into water",
    "You can either sit on the chair or grab the violet block",
    "go to 7 4 take green cube",
    "Remember to switch the light on first, then fetch the purple box within 12 seconds",
]

LOAD = """
import time
start = time.perf_counter()
from dialoguestl.domain import load_domain
from dialoguestl.nl import language_for
language = language_for(load_domain("paper"))
print(time.perf_counter() - start)
"""
# The same, stage by stage in a fresh process: each library's import (in the order the
# language layer needs them), then each model's loading. What dominates is what to cut.
STAGES = """
import importlib, json, time
stages = {}
def stage(name, work):
    start = time.perf_counter()
    work()
    stages[name] = round(time.perf_counter() - start, 3)
for module in ("torch", "transformers", "sentence_transformers", "spacy", "sklearn.linear_model"):
    stage(f"import {module}", lambda: importlib.import_module(module))
stage("import dialoguestl.nl", lambda: importlib.import_module("dialoguestl.nl.understand"))
embedding = importlib.import_module("dialoguestl.nl.embedding")
understand = importlib.import_module("dialoguestl.nl.understand")  # the module, not the function of that name
from dialoguestl.domain import load_domain
stage("load all-MiniLM-L6-v2", embedding.shared_embedder)
stage("load en_core_web_sm and the lexicon, embed the prototypes", understand.shared_model)
stage("the paper world's atom classifier (from its disk cache)",
      lambda: understand.DomainLanguage(understand.shared_model(), load_domain("paper")))
print(json.dumps(stages))
"""


def main() -> None:
    # Loading: a fresh interpreter each time (imports included), once to fill the disk
    # cache, then three timed runs.
    subprocess.run([sys.executable, "-c", LOAD], check=True, capture_output=True)
    loads = [float(subprocess.run([sys.executable, "-c", LOAD], check=True, capture_output=True, text=True).stdout)
             for _ in range(3)]

    stages = [json.loads(subprocess.run([sys.executable, "-c", STAGES], check=True, capture_output=True,
                                        text=True).stdout) for _ in range(3)]
    breakdown = {name: statistics.median(run[name] for run in stages) for name in stages[0]}

    from dialoguestl.domain import load_domain
    from dialoguestl.nl import language_for

    language = language_for(load_domain("paper"))
    sentences = EXTRA[:]
    if PAPER_TASKS.exists():
        for task in json.loads(PAPER_TASKS.read_text())["tasks"]:
            sentences.extend(task["sentences"])
    for sentence in sentences:  # warm-up
        language.understand(sentence)
    times = []
    for _ in range(5):
        for sentence in sentences:
            language.model.embedder.memory.clear()  # no help from embeddings seen before
            start = time.perf_counter()
            language.understand(sentence)
            times.append(time.perf_counter() - start)
    result = {
        "benchmark": "nl_speed",
        "command": "make bench (python benchmarks/nl_speed.py)",
        "machine": f"{platform.machine()}, {__import__('os').cpu_count()} cores",
        "load_seconds_median": statistics.median(loads),
        "load_seconds_runs": loads,
        "load_breakdown_seconds": breakdown,
        "sentences": len(sentences),
        "sentence_ms_median": statistics.median(times) * 1e3,
        "sentence_ms_p90": statistics.quantiles(times, n=10)[-1] * 1e3,
    }
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(f"model loading  {result['load_seconds_median']:.2f} s (median of 3 fresh processes; goal <= 5 s)")
    for name, seconds in breakdown.items():
        print(f"  {seconds:5.2f} s  {name}")
    print(f"per sentence   {result['sentence_ms_median']:.1f} ms median, {result['sentence_ms_p90']:.1f} ms p90 "
          f"over {len(sentences)} sentences x 5 (goal <= 20 ms median)")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
