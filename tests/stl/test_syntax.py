import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dialoguestl.stl import Atom, Eventually, Interval, Not, ParseError, Until, parse
from dialoguestl.stl.ast import And, Implies, Or, Param
from dialoguestl.stl.syntax import MAX_LENGTH, MAX_TEXT
from tests.stl.strategies import formulas


@settings(max_examples=500, deadline=None)
@given(formulas(parametric=True))
def test_print_then_parse_is_identity(formula):
    names = {arg.name for atom in _atoms(formula) for arg in atom.args if isinstance(arg, Param)}
    assert parse(str(formula), parameters=names) == formula


def _atoms(formula):
    from dialoguestl.stl import atoms

    return atoms(formula)


@settings(max_examples=1000, deadline=None)
@given(st.text(alphabet="FGU!&|->()[],0123456789 abinfrtuesl\n", max_size=40) | st.text(max_size=30))
def test_arbitrary_text_raises_only_parse_error(text):
    try:
        formula = parse(text)
    except ParseError as error:
        assert 0 <= error.position <= len(text)
        assert "^" in error.caret()
    else:
        assert parse(str(formula)) == formula


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))", "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"),
        ("G[0,1000](!(robotAtWall))", "G[0,1000](!robotAtWall)"),
        ("F a", "F[0,inf](a)"),
        ("a U b", "a U[0,inf] b"),
        ("a -> b -> c", "a -> b -> c"),
        ("(a -> b) -> c", "(a -> b) -> c"),
        ("a & b | c", "a & b | c"),
        ("a & (b | c)", "a & (b | c)"),
        ("a & (b & c)", "a & (b & c)"),
        ("!(a U[0,3] b)", "!(a U[0,3] b)"),
        ("F[0,5] a U[0,3] b", "F[0,5](a) U[0,3] b"),
        ("robotAt( 7 , 4 )", "robotAt(7,4)"),
    ],
)
def test_printing(text, expected):
    assert str(parse(text)) == expected


def test_precedence_and_associativity():
    assert parse("a -> b -> c") == Implies(Atom("a"), Implies(Atom("b"), Atom("c")))
    assert parse("a | b & c") == Or((Atom("a"), And((Atom("b"), Atom("c")))))
    assert parse("!a U b") == Until(Interval(), Not(Atom("a")), Atom("b"))
    assert parse("F[2,3] a") == Eventually(Interval(2, 3), Atom("a"))


def test_parameters_in_bounds_and_arguments():
    formula = parse("F[0,tau1](robotAt(x,y))", parameters={"x", "y"})
    assert formula == Eventually(Interval(0, Param("tau1")), Atom("robotAt", (Param("x"), Param("y"))))
    assert parse("robotAt(x,y)").args == ("x", "y")  # undeclared names are symbols


@pytest.mark.parametrize(
    ("text", "message", "position"),
    [
        ("a &", "formula ends early; expected", 3),
        ("F[0,(a)", "unexpected '('", 4),
        ("a $ b", "unexpected character '$'", 2),
        ("F[5,2] a", "needs 0 <= lower <= upper", 2),
        ("F a)", "unexpected ')'", 3),
        ("G", "formula ends early", 1),
        ("U & a", "reserved word", 0),
        ("", "empty formula", 0),
        ("a" * (MAX_TEXT + 1), "longer than", MAX_TEXT),
        ("a" * (MAX_LENGTH + 1), f"formula is {MAX_LENGTH + 1:,} characters long as printed; at most", 0),
        ("F a & " * 12_000 + "a", "characters long as printed; at most", 0),  # 72,001 typed, 144,001 printed
        ("!" * 300 + "a", "nests deeper than", 0),
        ("!" * 9000 + "a", "nests deeper than", 0),
        ("robotAt(" + "1" * 5000 + ",1)", "a number has at most 12 digits, not 5000", 8),
        ("F[0," + "9" * 13 + "] a", "a number has at most 12 digits, not 13", 4),
    ],
)
def test_errors_name_the_position(text, message, position):
    with pytest.raises(ParseError, match=re.escape(message)) as caught:
        parse(text)
    assert caught.value.position == position
    assert str(caught.value).endswith(f"at position {position + 1}")


def test_caret_points_at_the_fault():
    with pytest.raises(ParseError) as caught:
        parse("F[0,10](a & )")
    assert caught.value.caret() == "F[0,10](a & )\n            ^"


def test_caret_of_a_long_line_is_a_window_around_the_fault():
    with pytest.raises(ParseError) as caught:
        parse("a & " * 100 + ")" + " & a" * 100)
    line, caret = caught.value.caret().split("\n")
    assert len(line) <= 80 and line.startswith("...")
    assert line[caret.index("^")] == ")" and line.endswith("...")


def test_parse_rejects_non_text():
    with pytest.raises(TypeError):
        parse(42)


@pytest.mark.parametrize("text", ["a&" * 4999 + "a", "Fa&" * 9000 + "a", "a" * MAX_LENGTH, "G[0,5](!" * 90 + "a" + ")" * 90])
def test_the_printed_form_of_every_formula_parsed_parses_back_at_any_size(text):
    """Printing lengthens a formula (spaces, intervals, parentheses), so the limit is on
    the printed form: whatever is read, its printed form is read back to the same tree."""
    formula = parse(text)
    assert parse(str(formula)) == formula
