"""Demonstrations: demo files, and more examples from few demonstrations.

- Negatives by "no excessive effort": a strict prefix of a positive demonstration (the
  initial state plus at least one action, but not all) is not yet enough.
- Delayed variants: the same actions with idle steps inserted, for a user to label.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from pathlib import Path

from dialoguestl.domain.base import DemoError
from dialoguestl.domain.files import read_json

MAX_STEPS = 500


def load_demo(path: str | Path) -> list[str]:
    """A demo file: a JSON list of action tokens."""
    demo = read_json(path, "demo", DemoError)
    if not isinstance(demo, list):
        raise DemoError(f"demo file {str(path)!r} must hold a JSON list of action tokens")
    for number, action in enumerate(demo, start=1):
        if not isinstance(action, str):
            raise DemoError(f"demo file {str(path)!r}, step {number}: {action!r} is not an action token", number)
    if len(demo) > MAX_STEPS:
        raise DemoError(f"demo file {str(path)!r} has {len(demo)} steps; at most {MAX_STEPS}")
    return demo


def delayed_variants(demo: Sequence[str], idle: str, delays: Sequence[int] = (1,)) -> Iterator[tuple[int, int, list[str]]]:
    """``(gap, delay, demo)`` with ``delay`` idle steps inserted before action ``gap``.

    Gaps run from 0 (before the first action) to ``len(demo)`` (after the last); a
    delay at the end only lengthens the trace.
    """
    for gap in range(len(demo) + 1):
        for delay in delays:
            yield gap, delay, list(demo[:gap]) + [idle] * delay + list(demo[gap:])
