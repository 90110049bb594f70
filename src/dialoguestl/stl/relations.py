"""How two parts of a task are related, as one vocabulary for the language layer, synthesis
and the dialogue: the kind of relation a connective says between two clauses, and the
shape in which a formula joins two parts.

The language layer reads a connective's kind (``nl/data/operators.json`` has a prototype
for each); synthesis scores each candidate formula by how well the shape that joins two
parts fits the kind said between them (:func:`dialoguestl.synth.candidates.prior`).
"""

from __future__ import annotations

from enum import StrEnum


class RelationKind(StrEnum):
    """What a connective says about two clauses, in the relation's own roles: condition ->
    consequence, main U subordinate, earlier then later."""

    AND = "and"
    THEN = "then"
    BEFORE = "before"
    AFTER = "after"
    ONCE = "once"
    IF = "if"
    ELSE = "else"  # the other consequence of a condition ("..., otherwise B")
    OR = "or"
    UNTIL = "until"
    UNLESS = "unless"
    WHILE = "while"
    ANY_ORDER = "any order"  # an "and" the sentence says may go in either order
    CONSEQUENCE = "consequence"  # "unless A, then B": what follows a condition, until it is read as one


# "and" and "then" say least: one after the other, or both (another kind between the same
# two clauses says more)
PLAIN = frozenset({RelationKind.AND, RelationKind.THEN})
LASTING = frozenset({RelationKind.UNTIL, RelationKind.WHILE})  # the first kept until, or while, the second


class Shape(StrEnum):
    """How a formula joins two parts ``a`` and ``b`` where they meet."""

    A_THEN_B = "a&Fb"  # a, and later b
    A_THEN_KEEP_B = "a&Gb"  # a, and from then on b
    AT_ONCE = "a&b"  # both at one moment
    B_THEN_A = "b&Fa"  # b, and later a
    BOTH = "Fa&Fb"  # each at some moment, in either order
    A_UNTIL_B = "aUb"  # a kept until b
    A_UNTIL_B_FROM_START = "aUb@top"  # a kept from the start until b
    NOT_B_UNTIL_A = "!bUa"  # b kept off until a
    IF_A_THEN_LATER_B = "a->Fb"
    IF_A_THEN_B = "a->b"
    EITHER = "a|b"


__all__ = ["LASTING", "PLAIN", "RelationKind", "Shape"]
