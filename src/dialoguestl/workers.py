"""Work spread over worker processes on this machine, that survives a worker's death.

``spread(job, units, jobs)`` runs ``job(unit)`` for every unit in a pool of spawned
processes (a process pool of the standard library: nothing forked under PyTorch's
threads) and returns the outcomes in the units' order. What a job raises is that unit's
outcome, as a :class:`Failed` line, and the others go on. When a worker process dies (a
crash, the kernel's out-of-memory killer), the pool breaks and every unit not finished
is lost with it: the units the workers were on are then run again one at a time, the one
that stops its worker on its own is a :class:`Failed` of that, and the rest go on in a new
pool. Ctrl-C cancels what has not begun and waits for what has.
"""

from __future__ import annotations

import multiprocessing
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass

STOPPED = "the worker process running it stopped abruptly"


@dataclass(frozen=True)
class Failed:
    """A unit's job raised (the error, one line), or its worker process died."""

    error: str


def spread(job: Callable, units: Sequence, jobs: int, chunk: int = 1,
           finished: Callable[[int, object], None] | None = None) -> list:
    """``job(unit)`` for each unit on ``jobs`` workers, sent ``chunk`` units at a time;
    ``finished(i, outcome)`` is called in this process as each unit's outcome arrives."""
    outcomes: dict[int, object] = {}
    suspects: set[int] = set()  # on a worker when a pool broke: each is then run alone
    context = multiprocessing.get_context("spawn")
    while len(outcomes) < len(units):
        alone = bool(suspects)
        batch = [i for i in range(len(units)) if i not in outcomes and (i in suspects or not alone)]
        begun = context.RawArray("b", len(units))  # 1 while a worker is on the unit, 2 once done: whom a crash hit
        broken: list[int] = []
        pool = ProcessPoolExecutor(1 if alone else min(jobs, len(batch)), mp_context=context,
                                   initializer=_start_worker, initargs=(begun,))
        try:
            size = 1 if alone else chunk
            futures = {pool.submit(_tracked, job, [(i, units[i]) for i in batch[k:k + size]]): batch[k:k + size]
                       for k in range(0, len(batch), size)}
            for future in as_completed(futures):
                try:
                    done = future.result()
                except BrokenProcessPool:
                    broken += futures[future]
                    continue
                for i, outcome in zip(futures[future], done):
                    outcomes[i] = outcome
                    if finished is not None:
                        finished(i, outcome)
        finally:  # (on Ctrl-C too: nothing not yet begun is begun)
            pool.shutdown(wait=True, cancel_futures=True)
        # those on a worker when the pool broke (all, if it broke before any began: a worker
        # that cannot start is not started again and again)
        blamed = {i for i in broken if begun[i] == 1} or set(broken)
        if alone:  # it stopped its worker with nothing else running
            for i in blamed:
                outcomes[i] = Failed(STOPPED)
                if finished is not None:
                    finished(i, outcomes[i])
        else:
            suspects |= blamed
        suspects -= set(outcomes)
    return [outcomes[i] for i in range(len(units))]


_begun = None  # in a worker process: the shared table of units begun


def _start_worker(begun) -> None:
    global _begun
    _begun = begun


def _tracked(job: Callable, units: list[tuple[int, object]]) -> list:
    """A worker runs ``job`` on some units, each marked as begun in the shared table while
    it runs; what one raises is its outcome, and the others go on."""
    outcomes = []
    for i, unit in units:
        _begun[i] = 1
        try:
            outcomes.append(job(unit))
        except Exception as error:
            outcomes.append(Failed(f"{type(error).__name__}: {error}"))
        _begun[i] = 2
    return outcomes


__all__ = ["Failed", "STOPPED", "spread"]
