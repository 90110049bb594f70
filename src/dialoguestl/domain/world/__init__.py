"""Worlds written as files (``docs/world-format.md``), and the two built in: ``cleanup`` and ``drone``."""

from dialoguestl.domain.world.world import FileWorld, WorldError, read_world

__all__ = ["FileWorld", "WorldError", "read_world"]
