"""Which pass of the language layer changed what, for one sentence (``dialoguestl parse
--trace``; ``benchmarks/passes.py`` counts them over the development sets).

The layer runs its passes in a fixed order over a shared state (the text being normalised,
the clauses, their times and adverbs, the atoms ranked for each clause, the relations
between them). Under :func:`tracing`, each stage's :func:`watcher` looks at that state after
every pass and records a :class:`Step` for each pass that changed it: the stage, the pass's
name and what changed, field by field. Outside :func:`tracing` a watcher does nothing, so
the layer's reading of a sentence is the same traced or not (a test checks it).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass, fields, is_dataclass
from enum import Enum

_STEPS: ContextVar[list | None] = ContextVar("dialoguestl_trace", default=None)
# (fields that repeat another's information in another form: token indices beside the text)
_UNSHOWN = frozenset({"tokens", "span"})


@dataclass(frozen=True)
class Step:
    """A pass that changed the state: ``changes`` are lines such as
    ``clause 1 text: 'go to the desk' -> 'approach the desk'``."""

    stage: str
    name: str
    changes: tuple[str, ...]

    def __str__(self) -> str:
        return f"{self.stage:<11} {self.name}: " + "; ".join(self.changes)


@contextmanager
def tracing() -> Iterator[list[Step]]:
    """The steps of the passes that change something while the block runs, in order."""
    steps: list[Step] = []
    token = _STEPS.set(steps)
    try:
        yield steps
    finally:
        _STEPS.reset(token)


def watcher(stage: str, state: Callable[[], Mapping[str, object]]) -> Callable[[str], None]:
    """``watch(name)`` after each pass of ``stage``: records what ``state()`` (a mapping of
    names to values, collections of records or plain values) shows changed since the last
    look. A no-op when nothing is being traced."""
    steps = _STEPS.get()
    if steps is None:
        return _nothing
    seen = _view(state())

    def watch(name: str) -> None:
        nonlocal seen
        now = _view(state())
        changes = tuple(_changes(seen, now))
        if changes:
            steps.append(Step(stage, name.lstrip("_"), changes))
        seen = now

    return watch


def _nothing(name: str) -> None:
    pass


def _view(state: Mapping[str, object]) -> dict[str, object]:
    """The state as plain values to compare, a record as a dict of its fields."""
    return {name: [_plain(item) for item in value] if isinstance(value, (list, tuple)) else _plain(value)
            for name, value in state.items()}


def _plain(value) -> object:
    if is_dataclass(value):
        return {f.name: _plain(getattr(value, f.name)) for f in fields(value) if f.name not in _UNSHOWN}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, (set, frozenset)):
        return sorted(map(repr, value))
    if isinstance(value, Enum):  # (a relation's kind, a role: shown as the word it is)
        return value.value
    return value


def _changes(before: dict, after: dict) -> Iterator[str]:
    for name in after:
        old, new = before.get(name), after[name]
        if old == new:
            continue
        if not (isinstance(old, list) and isinstance(new, list)):
            yield f"{name}: {_short(old)} -> {_short(new)}"
            continue
        if len(old) != len(new):  # clauses dropped, merged or added: the whole list
            yield f"{name}s: {len(old)} -> {len(new)}: " + " | ".join(map(_short, new))
            continue
        for i, (a, b) in enumerate(zip(old, new)):
            if a == b:
                continue
            if isinstance(a, dict) and isinstance(b, dict):
                for key in dict.fromkeys([*a, *b]):
                    if a.get(key) != b.get(key):
                        yield f"{name} {i} {key}: {_short(a.get(key))} -> {_short(b.get(key))}"
            else:
                yield f"{name} {i}: {_short(a)} -> {_short(b)}"


def _unset(value) -> bool:
    return value is None or value is False or value == [] or value == ""


def _short(value, limit: int = 80) -> str:
    if isinstance(value, dict):  # (a record shown whole: the fields it sets)
        text = "{" + ", ".join(f"{k}={v!r}" for k, v in value.items() if not _unset(v)) + "}"
    else:
        text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


__all__ = ["Step", "tracing", "watcher"]
