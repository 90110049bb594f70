import pytest

from dialoguestl.stl import Atom, Not, Until, bind, canonical, parameters, parse
from dialoguestl.stl.ast import children
from dialoguestl.synth import Problem, Relation, enumerate_candidates, fill, precedes, respects

A, B = parse("doorOpen"), parse("chargerPlugged")


def _filled(problem):
    return [fill(c.formula, problem.literals) for c in enumerate_candidates(problem)]


def _shapes(formulas):
    """Each candidate with its bounds erased, for comparing against targets."""
    return {str(canonical(bind(f, {p.name: 1 for p in parameters(f)}))) for f in formulas}


@pytest.mark.parametrize(
    ("literals", "operators", "relations", "allow_always", "target"),
    [
        (["!robotAtWall"], [], [], True, "G[0,1](!robotAtWall)"),
        (["fireOff"], [], [], False, "F[0,1](fireOff)"),
        (["doorOpen", "chargerPlugged"], ["&"], [("then", 0, 1)], False, "F[0,1](doorOpen & F[0,1](chargerPlugged))"),
        (["lampOn", "itemOnRobot(purpleCube)"], ["U"], [("before", 0, 1)], False, "F[0,1](lampOn U[0,1] itemOnRobot(purpleCube))"),
        (["lampOn", "fireOn"], ["|"], [("or", 0, 1)], False, "F[0,1](fireOn | lampOn)"),
        (["fireOn", "fireOff"], ["->"], [("if", 0, 1)], False, "F[0,1](fireOn -> F[0,1](fireOff))"),
        (["fireOff", "itemOnRobot(key)"], ["&"], [("then", 0, 1)], False, "F[0,1](fireOff & itemOnRobot(key))"),
    ],
)
def test_targets_are_enumerated(literals, operators, relations, allow_always, target):
    problem = Problem(tuple(map(parse, literals)), tuple(operators), tuple(Relation(*r) for r in relations), allow_always,
                      negations=sum(l.startswith("!") for l in literals), adverbs=int(allow_always),
                      conditions=frozenset(r[1] for r in relations if r[0] == "if"))
    assert str(canonical(parse(target))) in _shapes(_filled(problem))


def test_if_else_shares_the_complement_literal():
    literals = tuple(map(parse, ["fireOn", "fireOff", "fireOff", "itemOnRobot(key)"]))
    problem = Problem(literals, ("->", "->", "&"), (Relation("if", 0, 1), Relation("else", 2, 3)), False,
                      conditions=frozenset({0, 2}))
    candidates = enumerate_candidates(problem)
    best = fill(candidates[0].formula, literals)
    assert str(best) == "F[0,tau1]((fireOn -> F[0,tau2](fireOff)) & (fireOff -> F[0,tau3](itemOnRobot(key))))"
    assert len({canonical(c.formula) for c in candidates}) == len(candidates)  # no duplicates


def test_candidates_are_unique_within_the_size_bounds_and_ranked():
    problem = Problem((A, B), ("&",), (Relation("then", 0, 1),), False)
    candidates = enumerate_candidates(problem)
    low, high = problem.size_bounds
    assert all(low <= c.size <= high for c in candidates)
    assert [c.prior for c in candidates] == sorted((c.prior for c in candidates), reverse=True)
    assert str(fill(candidates[0].formula, (A, B))) == "F[0,tau1](doorOpen & F[0,tau2](chargerPlugged))"


def test_order_pruning_keeps_only_what_forces_the_order():
    problem = Problem((A, B), ("&",), (Relation("and", 0, 1),), False)
    kept = [str(f) for f in _filled(problem) if respects(f, [(A, B)])]
    assert kept == ["F[0,tau1](doorOpen & F[0,tau2](chargerPlugged))"]
    # dropped: F(A) & F(B) shapes, B & F(A), F(A & B)
    assert precedes(parse("F(F a & F b)"), parse("a"), parse("b")) is None
    assert precedes(parse("F(b & F a)"), parse("a"), parse("b")) is False
    assert precedes(parse("F(a & b)"), parse("a"), parse("b")) is None
    assert precedes(parse("F(a U b)"), parse("a"), parse("b")) is True
    assert precedes(parse("F(a -> F b)"), parse("a"), parse("b")) is True


def test_an_order_says_nothing_about_a_constraint():
    a, b = parse("lampOn"), parse("robotAtWater")
    assert respects(parse("F[0,5](lampOn) & G[0,5](!robotAtWater)"), [(a, Not(b))])  # held throughout
    assert not respects(parse("F[0,5](F[0,5](lampOn) & !robotAtWater)"), [(a, Not(b))])
    assert not respects(parse("F[0,5](lampOn) & G[0,5](!robotAtWater) & F[0,5](robotAtWater)"), [(a, b)])


def test_a_literal_said_twice_precedes_where_any_of_it_does():
    # "if not on, take the cube; if on, switch it off": the order (on, off) is the second's
    formula = parse("F((off -> F cube) & (on -> F off))")
    assert precedes(formula, parse("on"), parse("off")) is True
    assert respects(formula, [(parse("off"), parse("cube")), (parse("on"), parse("off"))])


def test_before_is_also_read_as_only_first():
    problem = Problem((A, B), ("U",), (Relation("before", 0, 1),), False)
    shapes = [str(f) for f in _filled(problem)]
    assert shapes[0] == "F[0,tau1](doorOpen U[0,tau2] chargerPlugged)"  # the paper's reading first
    assert "F[0,tau1](doorOpen & F[0,tau2](chargerPlugged))" in shapes


def test_two_conditionals_joined_by_and_stay_side_by_side():
    # "turn off the fire when it is on, and take the key when it is off": 'and' joins the
    # first condition and the second consequent, each inside its own conditional
    literals = tuple(map(parse, ["fireOff", "fireOn", "itemOnRobot(key)", "fireOff"]))
    problem = Problem(literals, ("->", "&", "->"), (Relation("if", 1, 0), Relation("and", 1, 2), Relation("if", 3, 2)),
                      False, conditions=frozenset({1, 3}))
    best = fill(enumerate_candidates(problem)[0].formula, literals)
    assert str(best) == "F[0,tau1]((fireOn -> F[0,tau2](fireOff)) & (fireOff -> F[0,tau3](itemOnRobot(key))))"


def test_three_in_any_order_are_three_parts_side_by_side():
    literals = tuple(map(parse, ["a", "b", "c"]))
    problem = Problem(literals, ("&", "&"), (Relation("and", 0, 1), Relation("and", 1, 2)), False, any_order=True)
    best = max(c.prior for c in enumerate_candidates(problem))
    wanted = _shapes([parse("F[0,1] a & F[0,1] b & F[0,1] c")])
    flat = [c for c in enumerate_candidates(problem) if _shapes([fill(c.formula, literals)]) == wanted]
    assert flat and flat[0].prior == best


def test_one_guard_for_constraints_said_together():
    # "while you hold the key never step on walls or in water"
    literals = tuple(map(parse, ["itemOnRobot(key)", "!robotAtWall", "!robotAtWater"]))
    problem = Problem(literals, ("&", "|"), (Relation("while", 1, 0), Relation("or", 1, 2)), True,
                      negations=2, adverbs=1, constraints=frozenset({1, 2}))
    best = fill(enumerate_candidates(problem)[0].formula, literals)
    assert str(best) == "G[0,tau1](itemOnRobot(key) -> !robotAtWall & !robotAtWater)"


def test_in_any_order_no_two_are_put_in_an_order():
    # relations only between neighbours (0-1, 1-2); "in any order" still leaves 0 and 2 free
    literals = tuple(map(parse, ["a", "b", "c"]))
    problem = Problem(literals, ("&", "&"), (Relation("and", 0, 1), Relation("and", 1, 2)), False, any_order=True)
    ordered = [c for c in enumerate_candidates(problem)
               if precedes(fill(c.formula, literals), parse("a"), parse("c")) is not None]
    flat = next(c for c in enumerate_candidates(problem)
                if _shapes([fill(c.formula, literals)]) == _shapes([parse("F[0,1] a & F[0,1] b & F[0,1] c")]))
    assert ordered and all(c.prior < flat.prior for c in ordered)


def test_what_is_kept_until_may_be_a_conjunction():
    problem = Problem(tuple(map(parse, ["doorClosed", "lampOff", "itemOnRobot(key)"])), ("&", "U"),
                      (Relation("and", 0, 1), Relation("until", 1, 2)), False)
    candidates = enumerate_candidates(problem)
    shapes = _shapes(fill(c.formula, problem.literals) for c in candidates)
    assert str(canonical(parse("(doorClosed & lampOff) U[0,1] itemOnRobot(key)"))) in shapes
    untils = [node for c in candidates for node in _nodes(c.formula) if isinstance(node, Until)]
    assert untils and all(isinstance(u.right, Atom) for u in untils)  # what it waits for stays one literal


def _nodes(formula):
    yield formula
    for child in children(formula):
        yield from _nodes(child)
