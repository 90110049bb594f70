"""Relation kinds and formula shapes are one vocabulary for the language layer, synthesis and
the dialogue."""

import json
from importlib import resources

from dialoguestl.stl import parse
from dialoguestl.stl.relations import RelationKind, Shape
from dialoguestl.synth.candidates import _PRIORS, _shape, placeholder


def test_every_connective_kind_the_language_knows_is_a_relation_kind():
    kinds = json.loads(resources.files("dialoguestl.nl").joinpath("data/operators.json").read_text())["kinds"]
    assert {RelationKind(kind) for kind in kinds} == set(RelationKind) - {RelationKind.ANY_ORDER,
                                                                          RelationKind.CONSEQUENCE}


def test_the_priors_score_each_kind_by_the_shapes_it_means():
    assert set(_PRIORS) == set(RelationKind) - {RelationKind.CONSEQUENCE}
    assert all(isinstance(shape, Shape) for shapes in _PRIORS.values() for shape in shapes)


def test_a_formula_joins_two_parts_in_a_named_shape():
    a, b = placeholder(0), placeholder(1)

    def shape(text):
        return _shape(parse(text.format(a=a, b=b)), a, b)

    assert shape("F[0,inf]({a} & F[0,inf]({b}))") == Shape.A_THEN_B
    assert shape("{a} U[0,inf] {b}") == Shape.A_UNTIL_B_FROM_START
    assert shape("F[0,inf]({a}) & F[0,inf]({b})") == Shape.BOTH
    assert shape("F[0,inf]({a} | {b})") == Shape.EITHER


def test_the_trace_shows_a_kind_as_its_word():
    from dialoguestl.domain import load_domain
    from dialoguestl.nl import understand
    from dialoguestl.nl.trace import tracing

    with tracing() as steps:
        understand("do not pick up the key until the fire is out", load_domain("paper"))
    changed = [change for step in steps for change in step.changes]
    assert "connective 0 kind: 'until' -> 'before'" in "; ".join(changed)
