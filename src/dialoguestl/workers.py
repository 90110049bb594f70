"""Work spread over worker processes, on this machine or on a Ray cluster, that survives a
worker's death.

``spread(job, units, jobs)`` runs ``job(shared, unit)`` for every unit and returns the
outcomes in the units' order. ``shared`` is what every unit's job needs (a benchmark's
tasks, a sweep's worlds): it is sent to each worker once, not with every unit, so a worker
on another machine needs none of this machine's files. What a job raises is that unit's
outcome, as a :class:`Failed` line, and the others go on.

On this machine the workers are a pool of spawned processes (the standard library's: nothing
forked under PyTorch's threads). When a worker process dies (a crash, the kernel's
out-of-memory killer) the pool breaks and every unit not finished is lost with it: the units
the workers were on are then run again one at a time, the one that stops its worker on its
own is a :class:`Failed` of that, and the rest go on in a new pool.

With ``cluster`` (``"auto"``, a cluster's address, or ``"local"`` for a new one on this
machine) the units are Ray tasks, ``chunk`` units to a task, as many at once as the cluster
has cores (or ``jobs``, if given). A task whose worker dies is run again one unit at a time,
as on the pool. Every node needs DialogueSTL installed, as here: the tasks import it.

Ctrl-C cancels what has not begun (on a cluster, what is running too); the outcomes that
arrived have been handed to ``finished``.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import socket
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass

STOPPED = "the worker process running it stopped abruptly"


@dataclass(frozen=True)
class Failed:
    """A unit's job raised (the error, one line), or its worker process died."""

    error: str


CONNECT_SECONDS = 5  # how long a cluster's address may take to answer


class ClusterError(RuntimeError):
    """No Ray to send the work to: not installed, or no cluster at the address given."""


def spread(job: Callable, units: Sequence, jobs: int | None, chunk: int = 1,
           finished: Callable[[int, object], None] | None = None, shared: object = None,
           cluster: str | None = None) -> list:
    """``job(shared, unit)`` for each unit on ``jobs`` workers (on a cluster, None: as many as
    it has cores), sent ``chunk`` units at a time; ``finished(i, outcome)`` is called in this
    process as each unit's outcome arrives."""
    if cluster is not None:
        return _on_ray(job, units, jobs, chunk, finished, shared, cluster)
    return _on_pool(job, units, jobs or 1, chunk, finished, shared)


def _on_pool(job, units, jobs, chunk, finished, shared) -> list:
    outcomes: dict[int, object] = {}
    suspects: set[int] = set()  # on a worker when a pool broke: each is then run alone
    context = multiprocessing.get_context("spawn")
    while len(outcomes) < len(units):
        alone = bool(suspects)
        batch = [i for i in range(len(units)) if i not in outcomes and (i in suspects or not alone)]
        begun = context.RawArray("b", len(units))  # 1 while a worker is on the unit, 2 once done: whom a crash hit
        broken: list[int] = []
        pool = ProcessPoolExecutor(1 if alone else min(jobs, len(batch)), mp_context=context,
                                   initializer=_start_worker, initargs=(begun, shared))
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
                    _arrive(outcomes, finished, i, outcome)
        finally:  # (on Ctrl-C too: nothing not yet begun is begun)
            pool.shutdown(wait=True, cancel_futures=True)
        # those on a worker when the pool broke (all, if it broke before any began: a worker
        # that cannot start is not started again and again)
        blamed = {i for i in broken if begun[i] == 1} or set(broken)
        if alone:  # it stopped its worker with nothing else running
            for i in blamed:
                _arrive(outcomes, finished, i, Failed(STOPPED))
        else:
            suspects |= blamed
        suspects -= set(outcomes)
    return [outcomes[i] for i in range(len(units))]


def _arrive(outcomes: dict, finished, i: int, outcome) -> None:
    outcomes[i] = outcome
    if finished is not None:
        finished(i, outcome)


def _each(job: Callable, shared, units: list[tuple[int, object]], mark: Callable[[int, int], None]) -> list:
    """A worker runs ``job`` on some units, ``mark(i, 1)`` before each and ``mark(i, 2)``
    after; what one raises is its outcome, and the others go on."""
    outcomes = []
    for i, unit in units:
        mark(i, 1)
        try:
            outcomes.append(job(shared, unit))
        except Exception as error:
            outcomes.append(Failed(f"{type(error).__name__}: {error}"))
        mark(i, 2)
    return outcomes


_begun = None  # in a pool's worker process: the shared table of units begun
_shared = None  # in a pool's worker process: what every unit's job needs


def _start_worker(begun, shared) -> None:
    global _begun, _shared
    _begun, _shared = begun, shared


def _tracked(job: Callable, units: list[tuple[int, object]]) -> list:
    """A pool's worker runs ``job`` on some units, each marked as begun in the shared table
    while it runs (whom a crash hit)."""
    return _each(job, _shared, units, _begun.__setitem__)


def connect(address: str):
    """Ray, connected to the cluster at ``address`` (once per process); :class:`ClusterError`
    if Ray is not installed or no cluster answers there."""
    os.environ.setdefault("RAY_USAGE_STATS_ENABLED", "0")  # (this machine sends nothing out)
    try:
        import ray
    except ImportError:
        raise ClusterError("Ray is not installed: it is an optional extra, pip install -e '.[ray]'") from None
    if not ray.is_initialized():
        _check_answers(address)
        try:
            ray.init(address=address, logging_level=logging.WARNING, include_dashboard=False)
        except ConnectionError as error:
            raise ClusterError(f"no Ray cluster at {address!r}: {str(error).splitlines()[0]}") from None
    return ray


def _check_answers(address: str) -> None:
    """:class:`ClusterError` at once if nothing listens at a cluster's ``HOST:PORT`` (Ray itself
    retries for minutes); ``auto`` and ``local`` are Ray's to find or start."""
    host, colon, port = address.removeprefix("ray://").rpartition(":")
    if not colon or not port.isdigit():
        return
    try:
        socket.create_connection((host, int(port)), timeout=CONNECT_SECONDS).close()
    except OSError as error:
        raise ClusterError(f"no Ray cluster at {address!r}: nothing answers there ({error.strerror or error})") from None


def _on_ray(job, units, jobs, chunk, finished, shared, cluster) -> list:
    ray = connect(cluster)
    task = ray.remote(max_retries=0)(_ray_task)  # (a lost worker's units are run again here, alone)
    held = [ray.put(shared)]  # (in a list: handed to the task as a reference, fetched once per worker)
    waiting = [list(range(k, min(k + chunk, len(units)))) for k in range(0, len(units), chunk)]
    running: dict = {}
    outcomes: dict[int, object] = {}
    try:
        while waiting or running:
            while waiting and (jobs is None or len(running) < jobs):
                batch = waiting.pop(0)
                running[task.remote(job, held, [(i, units[i]) for i in batch])] = batch
            [ready], _ = ray.wait(list(running), num_returns=1)
            batch = running.pop(ready)
            try:
                done = ray.get(ready)
            except ray.exceptions.RayTaskError as error:  # (the task itself could not run: every unit's error)
                done = [Failed(str(error.cause).splitlines()[0] if error.cause else type(error).__name__)] * len(batch)
            except ray.exceptions.RayError:  # its worker (or node) was lost
                if len(batch) > 1:
                    waiting[:0] = [[i] for i in batch]
                    continue
                done = [Failed(STOPPED)]
            for i, outcome in zip(batch, done):
                _arrive(outcomes, finished, i, outcome)
    finally:  # (on Ctrl-C: what is running is stopped)
        for ref in running:
            ray.cancel(ref, force=True)
    return [outcomes[i] for i in range(len(units))]


_held: dict[str, object] = {}  # in a Ray worker: the shared value of the spread it works for, by its object's id


def _ray_task(job: Callable, held: list, units: list[tuple[int, object]]) -> list:
    """A Ray task: ``job`` on some units, the shared value fetched the first time this worker
    meets it."""
    import ray

    key = held[0].hex()
    if key not in _held:
        _held.clear()
        _held[key] = ray.get(held[0])
    return _each(job, _held[key], units, lambda i, state: None)


__all__ = ["ClusterError", "Failed", "STOPPED", "connect", "spread"]
