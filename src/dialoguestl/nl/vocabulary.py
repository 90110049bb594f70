"""A world's words as the language layer reads them: built once per world, from its names
and its phrases, and handed to the passes as one record (not three word lists threaded
through every signature)."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Vocabulary:
    # the verbs that open the world's imperative phrases: where a new task can start
    verbs: frozenset[str] = frozenset()
    # the nouns that name its things: the last word of each name ("box" of "red box")
    things: frozenset[str] = frozenset()
    # those and every other noun its phrases use (a rug: no thing, but a word of the world)
    nouns: frozenset[str] = frozenset()
    # the names of two words or more, as their words ("cold", "store"): no clause begins inside one
    names: frozenset[tuple[str, ...]] = frozenset()

    def inside_names(self, words) -> frozenset[int]:
        """The positions of ``words`` (lower case) that continue a name begun before them:
        "store" of "from the cold store"."""
        words = tuple(words)
        return frozenset(at + k for name in self.names for at in range(len(words) - len(name) + 1)
                         if words[at : at + len(name)] == name for k in range(1, len(name)))


__all__ = ["Vocabulary"]
