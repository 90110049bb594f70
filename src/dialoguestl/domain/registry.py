"""Built-in domains by name, or a world file by path."""

from __future__ import annotations

from pathlib import Path

from dialoguestl.domain.base import Domain, DomainError
from dialoguestl.domain.files import read_json, short
from dialoguestl.domain.paper import GridWorld
from dialoguestl.domain.paper.world import WorldError as PaperWorldError
from dialoguestl.domain.world import FileWorld, WorldError, read_world

BUILT_IN = {"paper": GridWorld.default, "cleanup": lambda: FileWorld.built_in("cleanup"),
            "drone": lambda: FileWorld.built_in("drone")}


def load_domain(name_or_path: str, base: Path | None = None) -> Domain:
    """A built-in domain (``paper``, ``cleanup``, ``drone``), or a world file: one in the
    world format (``docs/world-format.md``), or one in the paper authors' format (it has a ``width``).

    A relative path is taken relative to ``base`` (the folder of the file naming it).
    """
    if name_or_path in BUILT_IN:
        return BUILT_IN[name_or_path]()
    path = Path(name_or_path)
    if not path.is_absolute() and base is not None:
        path = base / path
    try:
        found = bool(name_or_path.strip()) and path.exists()
    except OSError as fault:  # a name too long for the file system
        raise DomainError(f"world {short(name_or_path)!r} cannot be a file: {fault.strerror}") from None
    if not found:
        raise DomainError(f"world {short(name_or_path)!r} is neither a built-in domain ({', '.join(BUILT_IN)}) "
                          "nor a file")
    description = read_json(path, "world", WorldError)
    if not isinstance(description, dict) or not {"width", "objects_on_floor"} & set(description):
        return read_world(description, path.stem, where=f"world file {path.name!r}")
    try:
        return GridWorld.from_description(description, path.stem)
    except PaperWorldError as error:
        raise PaperWorldError(f"{error} (the paper authors' format; DialogueSTL's own is in docs/world-format.md)") from None
