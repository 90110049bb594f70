"""``dialoguestl bench``: every sentence of every task with the oracle user, and a table
like the paper's Table 1 (#EFs enumerated formulas, #UIs user interactions, SR success
rate, RT run time). Time per sentence excludes the one-time model loading, as the
paper's did."""

from __future__ import annotations

import multiprocessing
import statistics
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path

from dialoguestl.dialogue.session import Session
from dialoguestl.dialogue.users import OracleUser
from dialoguestl.domain import Benchmark, BenchmarkError, load_benchmark
from dialoguestl.nl import language_for
from dialoguestl.stl import canonical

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


def run_benchmarks(paths: Sequence[str | Path], jobs: int, progress: Callable[[int, int], None] | None = None,
                   job: Callable | None = None) -> list[dict]:
    """The reports of several benchmark files, their sentences spread over ``jobs`` worker
    processes that each load the models once and the files as they need them; each report
    is the one :func:`run_benchmark` gives (the seconds aside), sentence by sentence and in
    order. ``progress(done, total)`` is called as sentences finish. A sentence that raises
    is recorded as its error (as one after another); when a worker process dies, the
    sentences the workers were on are run again one at a time, the one that stops its
    worker on its own is recorded as that, and the rest go on in new workers. ``job`` is what a worker runs for a
    sentence (by default :func:`sentence_job`; a test's may crash it)."""
    benchmarks = [load_benchmark(path) for path in paths]
    for benchmark in benchmarks:
        _check(benchmark)
    work = [(str(path), t, s) for path, benchmark in zip(paths, benchmarks)
            for t, task in enumerate(benchmark.tasks) for s in range(len(task.sentences))]
    index = {unit: i for i, unit in enumerate(work)}
    tasks = {str(path): benchmark.tasks for path, benchmark in zip(paths, benchmarks)}

    def failed(unit: tuple, error: str) -> dict:
        task = tasks[unit[0]][unit[1]]
        return _blank(task, task.sentences[unit[2]]) | {"error": error, "seconds": 0.0}

    rows: dict[tuple, dict] = {}
    loads: dict[str, float] = {}
    suspects: set[tuple] = set()  # on a worker when a pool broke: each is then run alone
    context = multiprocessing.get_context("spawn")  # (a worker imports PyTorch itself; nothing forked under its threads)
    while len(rows) < len(work):
        alone = bool(suspects)
        batch = [unit for unit in work if unit not in rows and (unit in suspects or not alone)]
        begun = context.RawArray("b", len(work))  # 1 while a worker is on the sentence, 2 once done: whom a crash hit
        broken = []
        pool = ProcessPoolExecutor(1 if alone else min(jobs, len(batch)), mp_context=context,
                                   initializer=_start_worker, initargs=(begun,))
        try:
            chunks = [batch[i:i + CHUNK] for i in range(0, len(batch), CHUNK)]
            futures = {pool.submit(_tracked, job or sentence_job, [(index[u], u) for u in chunk]): chunk
                       for chunk in chunks}
            for future in as_completed(futures):
                try:
                    done = future.result()
                except BrokenProcessPool:
                    broken += futures[future]
                    continue
                for unit, outcome in zip(futures[future], done):
                    if isinstance(outcome, str):  # (what the sentence's own dialogue does not catch)
                        rows[unit] = failed(unit, outcome)
                    else:
                        rows[unit], seconds = outcome
                        loads[unit[0]] = max(loads.get(unit[0], 0.0), seconds)
                if progress is not None:
                    progress(len(rows), len(work))
        finally:  # (on Ctrl-C too: no sentence not yet begun is begun)
            pool.shutdown(wait=True, cancel_futures=True)
        # those on a worker when the pool broke (all, if it broke before any began: a worker
        # that cannot start is not started again and again)
        blamed = {unit for unit in broken if begun[index[unit]] == 1} or set(broken)
        if alone:  # it stopped its worker with nothing else running
            for unit in blamed:
                rows[unit] = failed(unit, "the worker process running this sentence stopped abruptly")
        else:
            suspects |= blamed
        suspects -= set(rows)
    reports = []
    for path, benchmark in zip(map(str, paths), benchmarks):
        mine = [rows[unit] for unit in work if unit[0] == path]
        reports.append(report_of(benchmark, mine, loads.get(path, 0.0)))
    return reports


_WORKER: dict = {}  # in a worker process: the shared table of sentences begun, the files loaded


def _start_worker(begun) -> None:
    _WORKER["begun"] = begun


def _tracked(job: Callable, units: list[tuple[int, tuple]]) -> list:
    """A worker runs ``job`` on some sentences, each marked as begun in the shared table
    while it runs; what one raises is its outcome (a line), and the others go on."""
    outcomes = []
    for index, unit in units:
        _WORKER["begun"][index] = 1
        try:
            outcomes.append(job(*unit))
        except Exception as error:
            outcomes.append(f"{type(error).__name__}: {error}")
        _WORKER["begun"][index] = 2
    return outcomes


def sentence_job(path: str, task: int, sentence: int) -> tuple[dict, float]:
    """One sentence in a worker: its row, and how long loading its file's models took there."""
    if path not in _WORKER:  # (the first sentence of that file on this worker)
        benchmark = load_benchmark(path)
        start = time.perf_counter()
        _WORKER[path] = benchmark, language_for(benchmark.domain), time.perf_counter() - start
    benchmark, language, seconds = _WORKER[path]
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
