import numpy as np
from hypothesis import given, settings

from dialoguestl.stl import canonical, equivalent_syntax, flattened, parse, robustness
from tests.stl.strategies import formulas, traces


def test_flatten_and_sort():
    assert canonical(parse("c & (b & a)")) == parse("a & b & c")
    assert canonical(parse("(b | a) | (c & (e & d))")) == parse("a | b | c & d & e")
    assert canonical(parse("b | a | (a | b)")) == canonical(parse("a | b"))  # a part said twice is one


def test_negations():
    assert canonical(parse("!!a")) == parse("a")
    assert canonical(parse("!F[0,5] a")) == parse("G[0,5] !a")
    assert canonical(parse("!G[1,5] !a")) == parse("F[1,5] a")
    assert canonical(parse("!F[0,5] G b")) == parse("G[0,5] F !b")
    assert canonical(parse("!(F[0,5] a & F[0,5] a)")) == parse("G[0,5] !a")  # its part first


def test_paper_equivalences():
    assert equivalent_syntax(parse("F[0,12](fireOn | lampOn)"), parse("F[0,12](lampOn | fireOn)"))
    assert not equivalent_syntax(parse("F[0,8](a U[0,5] b)"), parse("F[0,8](a & F[0,5] b)"))


@settings(max_examples=300, deadline=None)
@given(formulas())
def test_canonical_is_idempotent(formula):
    once = canonical(formula)
    assert canonical(once) == once


@settings(max_examples=300, deadline=None)
@given(formulas(max_leaves=8), traces(max_length=20))
def test_canonical_keeps_meaning(formula, trace):
    signals, _ = trace
    np.testing.assert_array_equal(robustness(canonical(formula), signals), robustness(formula, signals))


def test_declared_opposites():
    opposites = {"on": "off", "off": "on"}

    def complement(atom):
        name = opposites.get(atom.name)
        return type(atom)(name, atom.args) if name else parse(f"!{atom}")

    assert canonical(parse("!on U[0,5] b"), complement) == canonical(parse("off U[0,5] b"), complement)
    assert canonical(parse("G[0,5](!!off & !b)"), complement) == parse("G[0,5](!b & off)")
    assert canonical(parse("F[0,5](!on)")) != canonical(parse("F[0,5](off)"))  # without the world, not the same


def test_flattened_keeps_the_order():
    assert flattened(parse("c & (b & a)")) == parse("c & b & a")
    assert flattened(parse("F[0,5](a | (b | c)) & d")) == parse("F[0,5](a | b | c) & d")
    assert flattened(parse("a | (b | a) | c")) == parse("a | b | c")  # a part said twice is one
    assert flattened(parse("F[0,5](a & a)")) == parse("F[0,5](a)")

