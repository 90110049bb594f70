"""The benchmark file format that every tool reads.

    { "world": "paper",
      "tasks": [ { "id": "task_4", "type": "sequence",
                   "world": {"door": "closed"},
                   "target": "F[0,8](doorOpen & F[0,6](chargerPlugged))",
                   "demos": {"positive": [["up", ...]], "negative": []},
                   "sentences": ["Open the door and then charge yourself"] } ] }

``type`` is any label, for reports only: nothing that solves a task may read it.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dialoguestl.domain.base import DemoError, Domain, DomainError
from dialoguestl.domain.demos import MAX_STEPS
from dialoguestl.domain.files import read_json, short
from dialoguestl.domain.registry import load_domain
from dialoguestl.stl import Always, And, Formula, ParseError, finite_reading, parse, robustness, satisfies


class BenchmarkError(ValueError):
    """A malformed benchmark file; names the task and the field."""


@dataclass(frozen=True)
class Task:
    id: str
    type: str
    overrides: Mapping[str, str]
    target: Formula
    positives: tuple[tuple[str, ...], ...]
    negatives: tuple[tuple[str, ...], ...]
    sentences: tuple[str, ...]


@dataclass(frozen=True)
class Benchmark:
    domain: Domain
    tasks: tuple[Task, ...]
    path: Path | None = None


def load_benchmark(path: str | Path) -> Benchmark:
    path = Path(path)
    data = read_json(path, "benchmark", BenchmarkError)
    return read_benchmark(data, path.parent, path)


def read_benchmark(data: object, base: Path | None = None, path: Path | None = None) -> Benchmark:
    if not isinstance(data, Mapping):
        raise BenchmarkError("benchmark: the top level must be an object")
    world = data.get("world")
    if not isinstance(world, str):
        raise BenchmarkError("benchmark: field 'world' must be a domain name or a world file path")
    try:
        domain = load_domain(world, base)
    except (DomainError, ValueError) as error:
        raise BenchmarkError(f"benchmark: field 'world': {error}") from None
    tasks = data.get("tasks")
    if not isinstance(tasks, list) or not tasks:
        raise BenchmarkError("benchmark: field 'tasks' must be a non-empty list")
    read = [_read_task(entry, index, domain) for index, entry in enumerate(tasks)]
    ids = [task.id for task in read]
    duplicate = next((i for i in ids if ids.count(i) > 1), None)
    if duplicate:
        raise BenchmarkError(f"task {duplicate!r}: the id is used twice")
    return Benchmark(domain, tuple(read), path)


def _read_task(entry: object, index: int, domain: Domain) -> Task:
    name = f"task #{index}"
    if not isinstance(entry, Mapping):
        raise BenchmarkError(f"{name}: must be an object")
    task_id = entry.get("id")
    if not isinstance(task_id, str) or not task_id:
        raise BenchmarkError(f"{name}: field 'id' must be a non-empty string")
    name = f"task {task_id!r}"

    def field(key, kind, default=None):
        value = entry.get(key, default)
        if not isinstance(value, kind):
            raise BenchmarkError(f"{name}: field {key!r} must be {kind.__name__}")
        return value

    task_type = field("type", str, "task")  # any label: for reports only
    if not task_type.strip() or len(task_type) > 60:
        raise BenchmarkError(f"{name}: field 'type' must be a label of 1 to 60 characters")
    overrides = field("world", dict, {})
    for key, value in overrides.items():
        if not isinstance(value, str):
            raise BenchmarkError(f"{name}: field 'world': setting {short(key)!r} must be text, such as \"off\", "
                                 f"not {short(json.dumps(value))}")
    try:
        domain.initial_state(overrides)
    except DomainError as error:
        raise BenchmarkError(f"{name}: field 'world': {error}") from None
    try:
        target = parse(field("target", str))
    except ParseError as error:
        raise BenchmarkError(f"{name}: field 'target': {error}") from None
    demos = field("demos", dict)
    lists = {}
    for kind in ("positive", "negative"):
        value = demos.get(kind, [])
        if not isinstance(value, list) or not all(
            isinstance(demo, list) and all(isinstance(a, str) for a in demo) for demo in value
        ):
            raise BenchmarkError(f"{name}: field 'demos.{kind}' must be a list of lists of action tokens")
        for number, demo in enumerate(value):
            if len(demo) > MAX_STEPS:
                raise BenchmarkError(f"{name}: field 'demos.{kind}[{number}]' has {len(demo):,} steps; at most "
                                     f"{MAX_STEPS}")
        lists[kind] = tuple(tuple(demo) for demo in value)
    sentences = field("sentences", list)
    if not all(isinstance(s, str) and s.strip() for s in sentences):
        raise BenchmarkError(f"{name}: field 'sentences' must be a list of non-empty strings")
    return Task(task_id, task_type, dict(overrides), target, lists["positive"], lists["negative"], tuple(sentences))


@dataclass(frozen=True)
class TaskCheck:
    task: Task
    problems: tuple[str, ...]

    @property
    def ok(self) -> bool:
        return not self.problems


def is_invariant(formula: Formula) -> bool:
    """A ``G``-only formula (a constraint): its prefixes may satisfy it too."""
    if isinstance(formula, And):
        return all(map(is_invariant, formula.args))
    return isinstance(formula, Always)


def check_task(domain: Domain, task: Task) -> TaskCheck:
    """Replay every demonstration: positives satisfy the target, given negatives and
    (unless the target is an invariant) every strict prefix of a positive violate it,
    all in the finite-trace reading (:mod:`dialoguestl.stl.finite`)."""
    problems: list[str] = []
    target = finite_reading(task.target)
    try:
        domain.signals([domain.initial_state(task.overrides)], task.target)
    except DomainError as error:
        return TaskCheck(task, (f"target: {error}",))
    for kind, demos, wanted in (("positive", task.positives, True), ("negative", task.negatives, False)):
        for number, demo in enumerate(demos, start=1):
            try:
                trace = domain.replay(demo, task.overrides)
            except DemoError as error:
                problems.append(f"{kind} demo {number}: {error}")
                continue
            signals = domain.signals(trace, task.target)
            if satisfies(target, signals) != wanted:
                rho = robustness(target, signals)[0]
                verb = "violates" if wanted else "satisfies"
                problems.append(f"{kind} demo {number} {verb} the target (robustness {rho:g} at t=0)")
            if wanted and not is_invariant(task.target) and len(demo) > 1:
                prefixes = [(0, k + 1) for k in range(1, len(demo))]  # k actions, k < len(demo)
                batch, lengths = domain.batch_signals([trace], task.target, prefixes)
                accepted = np.flatnonzero(satisfies(target, batch, lengths))
                if accepted.size:
                    k = int(accepted[0]) + 1
                    problems.append(f"positive demo {number}: its first {k} action(s) already satisfy the target")
    return TaskCheck(task, tuple(problems))
