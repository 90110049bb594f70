"""``dialoguestl bench``: every sentence of every task with the oracle user, and a table
like the paper's Table 1 (#EFs enumerated formulas, #UIs user interactions, SR success
rate, RT run time). Time per sentence excludes the one-time model loading, as the
paper's did."""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable, Sequence

from dialoguestl.dialogue.session import Session
from dialoguestl.dialogue.users import OracleUser
from dialoguestl.domain import Benchmark, BenchmarkError
from dialoguestl.nl import language_for
from dialoguestl.stl import canonical
from dialoguestl.workers import Failed, spread

CHUNK = 8  # sentences a worker is sent at a time (fewer round trips; a crash costs the chunk a rerun)


def run_benchmark(benchmark: Benchmark) -> dict:
    """Every sentence in this process, one after another. Tasks without sentences (a file
    of demonstrations only) are left out of the table."""
    _check(benchmark)
    start = time.perf_counter()
    language = language_for(benchmark.domain)
    load_seconds = time.perf_counter() - start
    rows = [run_sentence(benchmark, language, task, sentence) for task in benchmark.tasks for sentence in task.sentences]
    return report_of(benchmark, rows, load_seconds)


def run_benchmarks(benchmarks: Sequence[Benchmark], jobs: int | None, progress: Callable[[int, int], None] | None = None,
                   job: Callable | None = None, cluster: str | None = None) -> list[dict]:
    """The reports of several benchmarks, their sentences spread over ``jobs`` worker
    processes (:func:`dialoguestl.workers.spread`; on a Ray ``cluster`` if one is named) that
    each load the models once and each benchmark's world as they first meet it; each report
    is the one :func:`run_benchmark` gives (the seconds aside), sentence by sentence and in
    order. ``progress(done, total)`` is called as sentences finish. A sentence that raises,
    or stops its worker process, is recorded as that error and the rest go on. ``job`` is
    what a worker runs for a sentence (by default :func:`sentence_job`; a test's may crash it)."""
    for benchmark in benchmarks:
        _check(benchmark)
    work = [(b, t, s) for b, benchmark in enumerate(benchmarks)
            for t, task in enumerate(benchmark.tasks) for s in range(len(task.sentences))]
    finished = 0

    def tell(_i: int, _outcome) -> None:
        nonlocal finished
        finished += 1
        if progress is not None:
            progress(finished, len(work))

    outcomes = spread(job or sentence_job, work, jobs, CHUNK, tell, shared=list(benchmarks), cluster=cluster)
    rows, loads = [], {}
    for (b, t, s), outcome in zip(work, outcomes):
        if isinstance(outcome, Failed):
            task = benchmarks[b].tasks[t]
            rows.append(_blank(task, task.sentences[s]) | {"error": outcome.error, "seconds": 0.0})
        else:
            rows.append(outcome[0])
            loads[b] = max(loads.get(b, 0.0), outcome[1])
    return [report_of(benchmark, [row for row, unit in zip(rows, work) if unit[0] == b], loads.get(b, 0.0))
            for b, benchmark in enumerate(benchmarks)]


_LOADED: dict = {}  # in a worker process: each benchmark's language and its loading time, by its place in the run


def sentence_job(benchmarks: list[Benchmark], unit: tuple[int, int, int]) -> tuple[dict, float]:
    """One sentence in a worker: its row, and how long loading its benchmark's models took there."""
    b, task, sentence = unit
    benchmark = benchmarks[b]
    if _LOADED.get(b, (None,))[0] is not benchmark:  # (the first sentence of that benchmark on this worker)
        start = time.perf_counter()
        _LOADED[b] = benchmark, language_for(benchmark.domain), time.perf_counter() - start
    _, language, seconds = _LOADED[b]
    found = benchmark.tasks[task]
    return run_sentence(benchmark, language, found, found.sentences[sentence]), seconds


def _check(benchmark: Benchmark) -> None:
    if not any(task.sentences for task in benchmark.tasks):
        where = f"{benchmark.path}: " if benchmark.path else ""
        raise BenchmarkError(f"{where}the benchmark has no sentences to run")


def _blank(task, sentence: str) -> dict:
    """A sentence's row before its dialogue: nothing predicted, nothing asked."""
    return {"task": task.id, "type": task.type, "sentence": sentence, "predicted": None, "correct": False,
            "enumerated": 0, "interactions": 0, "questions": [], "exchanges": [], "error": None}


def run_sentence(benchmark: Benchmark, language, task, sentence: str) -> dict:
    """One sentence's dialogue with the oracle user: its row of the report."""
    user = OracleUser(task.target, benchmark.domain, task.overrides)
    began = time.perf_counter()
    row = _blank(task, sentence)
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
    return row


def report_of(benchmark: Benchmark, rows: list[dict], load_seconds: float) -> dict:
    """The report of a benchmark's sentence rows (in the file's order)."""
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
