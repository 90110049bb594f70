"""Built-in domains by name, or a world file by path."""

from __future__ import annotations

from pathlib import Path

from dialoguestl.domain.base import Domain, DomainError
from dialoguestl.domain.paper import GridWorld

BUILT_IN = {"paper": GridWorld.default}


def load_domain(name_or_path: str, base: Path | None = None) -> Domain:
    """A built-in domain (``paper``), or the paper's world read from a file in its format.

    A relative path is taken relative to ``base`` (the folder of the file naming it).
    """
    if name_or_path in BUILT_IN:
        return BUILT_IN[name_or_path]()
    path = Path(name_or_path)
    if not path.is_absolute() and base is not None:
        path = base / path
    if not path.exists():
        raise DomainError(f"world {name_or_path!r} is neither a built-in domain ({', '.join(BUILT_IN)}) nor a file")
    return GridWorld.from_file(path)
