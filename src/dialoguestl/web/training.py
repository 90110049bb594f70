"""Policies learned in the background: one thread per session, its progress in the store,
a cancel button that stops it at the next step (keeping the best network so far)."""

from __future__ import annotations

import ctypes
import gc
import logging
import threading
import time

from stable_baselines3.common.callbacks import BaseCallback

from dialoguestl.domain import Domain
from dialoguestl.rl.train import NoBehaviour, learn_policy
from dialoguestl.stl import Formula
from dialoguestl.threads import parallel_jobs
from dialoguestl.web.store import Store

PLAN_SECONDS = 60  # the planner's time; past it, training goes on without the optimum
REPORT_EVERY = 0.5  # seconds between progress writes

log = logging.getLogger("dialoguestl.web")


def _return_freed_memory() -> None:
    """Give the pages freed by a training back to the system (glibc keeps them in the
    training thread's arena otherwise, and the next training may land in another)."""
    try:
        ctypes.CDLL("libc.so.6").malloc_trim(0)
    except (OSError, AttributeError):  # not glibc: nothing to do
        pass


class Busy(RuntimeError):
    """Too many policies are training at once."""


class _Progress(BaseCallback):
    def __init__(self, store: Store, session_id: int, cancelled: threading.Event) -> None:
        super().__init__()
        self.store = store
        self.session_id = session_id
        self.cancelled = cancelled
        self.last = 0.0

    def _on_step(self) -> bool:
        now = time.monotonic()
        if now - self.last >= REPORT_EVERY:
            self.last = now
            self.store.update_policy(self.session_id, done_steps=self.num_timesteps)
        return not self.cancelled.is_set()


class Trainer:
    def __init__(self, store: Store, domain: Domain) -> None:
        self.store = store
        self.domain = domain
        self.jobs: dict[int, tuple[threading.Thread, threading.Event]] = {}
        self.lock = threading.Lock()

    def running(self, session_id: int) -> bool:
        job = self.jobs.get(session_id)
        return job is not None and job[0].is_alive()

    def start(self, session_id: int, formula: Formula, settings: dict, steps: int, seed: int) -> None:
        with self.lock:
            if self.running(session_id):
                raise Busy("a policy for this session is training already")
            running = parallel_jobs()  # one per share of the cores
            if sum(thread.is_alive() for thread, _ in self.jobs.values()) >= running:
                raise Busy(f"{running} policies are training already; wait for one or cancel it")
            cancelled = threading.Event()
            self.store.start_policy(session_id, steps)
            thread = threading.Thread(target=self._job, args=(session_id, formula, settings, steps, seed, cancelled),
                                      name=f"policy-{session_id}", daemon=True)
            self.jobs[session_id] = (thread, cancelled)
            thread.start()

    def cancel(self, session_id: int) -> bool:
        job = self.jobs.get(session_id)
        if job is None or not job[0].is_alive():
            return False
        job[1].set()
        return True

    def wait(self, session_id: int, timeout: float | None = None) -> None:
        job = self.jobs.get(session_id)
        if job is not None:
            job[0].join(timeout)

    def _job(self, session_id: int, *args) -> None:
        verdict = self._run(session_id, *args)
        # DQN, its replay buffer and its environments refer to each other, so only the cycle
        # collector frees them; with the language models loaded a full collection may not
        # come for many trainings, and the server grew by a replay buffer each time. The
        # verdict is written after it: a job that says it is done holds no memory.
        gc.collect()
        _return_freed_memory()
        self.store.update_policy(session_id, phase=None, **verdict)

    def _run(self, session_id: int, formula: Formula, settings: dict, steps: int, seed: int,
             cancelled: threading.Event) -> dict:
        """Plans, then trains; the policy's final fields (status, result or error)."""
        try:
            def searching(explored: int, bound: int) -> None:
                self.store.update_policy(session_id, phase=f"finding the shortest behaviour: {explored:,} states "
                                                            f"searched, at least {bound} steps")

            self.store.update_policy(session_id, phase="finding the shortest behaviour")
            try:
                learned = learn_policy(self.domain, formula, settings, steps=steps, seed=seed, plan_seconds=PLAN_SECONDS,
                                       plan_progress=searching,
                                       planned=lambda _: self.store.update_policy(session_id, phase="training"),
                                       callback=_Progress(self.store, session_id, cancelled))
            except NoBehaviour:
                return {"status": "failed", "error": "no behaviour satisfies the formula within its horizon (the "
                                                     "planner searched them all)"}
            optimum, training, greedy = learned.optimum, learned.training, learned.greedy
            result = {
                "success": bool(greedy.success_rate == 1.0), "robustness": greedy.mean_robustness,
                "length": len(greedy.actions), "done_after": greedy.done_at, "actions": greedy.actions,
                "optimum": None if optimum.actions is None else list(optimum.actions),
                "episodes": training.curve.done_episodes,
                "first_success_episode": training.curve.first_perfect, "seconds": round(training.seconds, 1),
                "curve": [list(point) for point in training.curve.points],
            }
            return {"status": "cancelled" if cancelled.is_set() else "done", "done_steps": training.steps,
                    "result": result}
        except Exception as error:  # the thread must leave a verdict; the log keeps the traceback
            log.exception("policy training for session %s failed", session_id)
            return {"status": "failed", "error": f"training failed: {error}"}
