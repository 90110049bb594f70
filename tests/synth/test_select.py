from dialoguestl.domain import load_domain
from dialoguestl.stl import parse
from dialoguestl.synth import Examples, simplify

DEMO = ["up", "up", "right", "right", "openDoor", "right", "right", "right", "down", "down", "plugCharger"]


def test_examples_hold_positives_prefixes_and_negatives():
    examples = Examples.from_demos(load_domain("paper"), {"door": "closed"}, [DEMO], [["up"]])
    kinds = [(e.accept, e.prefix) for e in examples.items]
    assert kinds[0] == (True, False) and kinds[-1] == (False, False)
    assert sum(prefix for _, prefix in kinds) == len(DEMO) - 1
    assert examples.horizon == len(DEMO) + 1


def test_ruling_out_names_the_first_wrong_example():
    examples = Examples.from_demos(load_domain("paper"), {"door": "closed"}, [DEMO])
    assert examples.ruling_out(parse("F[0,20](doorOpen & F[0,20](chargerPlugged))")) is None
    index = examples.ruling_out(parse("F[0,20](doorOpen)"))
    assert examples.items[index].description == "the first 5 action(s) of positive demo 1"
    index = examples.ruling_out(parse("F[0,3](doorOpen)"))
    assert examples.items[index].description == "positive demo 1"
    # Prefixes are not negatives for an invariant.
    assert examples.ruling_out(parse("G[0,20](!robotAtWater)")) is None


def test_loosest_and_simplify():
    examples = Examples.from_demos(load_domain("paper"), {"door": "closed"}, [DEMO])
    assert str(examples.loosest(parse("F[0,a](doorOpen & F[0,b] chargerPlugged)"), 9)) == \
        "F[0,9](doorOpen & F[0,9](chargerPlugged))"
    assert str(simplify(parse("F[0,5](x & F[0,0](y))"))) == "F[0,5](x & y)"
    assert str(simplify(parse("F[0,5](x U[0,0] y)"))) == "F[0,5](x U[0,0] y)"
