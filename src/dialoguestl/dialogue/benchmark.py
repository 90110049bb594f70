"""``dialoguestl bench``: every sentence of every task with the oracle user, and a table
like the paper's Table 1 (#EFs enumerated formulas, #UIs user interactions, SR success
rate, RT run time). Time per sentence excludes the one-time model loading, as the
paper's did."""

from __future__ import annotations

import statistics
import time

from dialoguestl.dialogue.session import Session
from dialoguestl.dialogue.users import OracleUser
from dialoguestl.domain import Benchmark, BenchmarkError
from dialoguestl.nl import language_for
from dialoguestl.stl import canonical


def run_benchmark(benchmark: Benchmark) -> dict:
    """Tasks without sentences (a file of demonstrations only) are left out of the table."""
    if not any(task.sentences for task in benchmark.tasks):
        raise BenchmarkError("the benchmark has no sentences to run")
    start = time.perf_counter()
    language = language_for(benchmark.domain)
    load_seconds = time.perf_counter() - start
    rows = []
    for task in benchmark.tasks:
        for sentence in task.sentences:
            user = OracleUser(task.target, benchmark.domain, task.overrides)
            began = time.perf_counter()
            row = {"task": task.id, "type": task.type, "sentence": sentence, "predicted": None, "correct": False,
                   "enumerated": 0, "interactions": 0, "questions": [], "exchanges": [], "error": None}
            session = None
            try:
                session = Session(benchmark.domain, sentence, task.positives, user, task.negatives, task.overrides, language)
                result = session.run()
                row.update(predicted=str(result.formula), correct=_same(result.formula, task.target, benchmark.domain),
                           enumerated=result.enumerated, interactions=result.interactions,
                           questions=[e.question.text for e in result.exchanges],
                           exchanges=[e.to_json() for e in result.exchanges])
            except Exception as error:  # a sentence that makes the system fail is recorded, and the run goes on
                row["error"] = f"{type(error).__name__}: {error}"
                if session is not None:
                    row["interactions"] = len(session.exchanges)
                    row["questions"] = [e.question.text for e in session.exchanges]
                    row["exchanges"] = [e.to_json() for e in session.exchanges]  # what led to the error
            row["seconds"] = time.perf_counter() - began
            rows.append(row)
    tasks = []
    for task in benchmark.tasks:
        if task.sentences:
            tasks.append({"task": task.id, "type": task.type, **_summary([r for r in rows if r["task"] == task.id])})
    return {"load_seconds": load_seconds, "overall": _summary(rows), "tasks": tasks, "sentences": rows}


def _summary(rows: list[dict]) -> dict:
    seconds = [r["seconds"] for r in rows]
    return {
        "sentences": len(rows),
        "success_rate": sum(r["correct"] for r in rows) / len(rows),
        "mean_enumerated": statistics.mean(r["enumerated"] for r in rows),
        "mean_interactions": statistics.mean(r["interactions"] for r in rows),
        "median_seconds": statistics.median(seconds),
        "mean_seconds": statistics.mean(seconds),
    }


def _lines(report: dict) -> list[tuple[str, ...]]:
    lines = [("task", "type", "sentences", "#EFs", "#UIs", "SR", "RT median", "RT mean")]
    for t in report["tasks"] + [{"task": "overall", "type": "", **report["overall"]}]:
        lines.append((
            t["task"], t["type"], str(t["sentences"]), f"{t['mean_enumerated']:.1f}", f"{t['mean_interactions']:.2f}",
            f"{t['success_rate']:.1%}", f"{t['median_seconds'] * 1e3:.1f} ms", f"{t['mean_seconds'] * 1e3:.1f} ms",
        ))
    return lines


def text_table(report: dict) -> str:
    lines = _lines(report)
    widths = [max(len(line[i]) for line in lines) for i in range(len(lines[0]))]
    out = ["  ".join(cell.ljust(w) for cell, w in zip(line, widths)) for line in lines]
    failures = [r for r in report["sentences"] if not r["correct"]]
    for r in failures:
        out.append(f"miss {r['task']}: {r['sentence']!r} -> {r['predicted'] or r['error']}")
    out.append(f"model loading {report['load_seconds']:.2f} s (not in RT)")
    return "\n".join(out)


def markdown_table(report: dict) -> str:
    lines = _lines(report)
    out = ["| " + " | ".join(lines[0]) + " |", "|" + "---|" * len(lines[0])]
    out += ["| " + " | ".join(line) + " |" for line in lines[1:]]
    return "\n".join(out) + "\n"


def _same(found, target, domain) -> bool:
    """Exact up to the canonical form and the world's declared opposites (``lampOff`` for
    ``!lampOn``): the two hold in the same states of that world."""
    return canonical(found, domain.complement) == canonical(target, domain.complement)
