"""The DialogueSTL paper's grid world, the built-in domain ``paper``."""

from dialoguestl.domain.paper.world import GridState, GridWorld, Layout, WorldError

__all__ = ["GridState", "GridWorld", "Layout", "WorldError"]
