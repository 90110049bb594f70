"""Concrete syntax: a Lark grammar with a tree builder, and the printer that inverts it.

    formula  := disj ( '->' formula )?          (right associative)
    disj     := conj ( '|' conj )*
    conj     := until ( '&' until )*
    until    := unary ( 'U' interval? unary )?
    unary    := '!' unary | 'F' interval? unary | 'G' interval? unary | primary
    primary  := 'true' | 'false' | atom | '(' formula ')'
    atom     := NAME ( '(' arg ( ',' arg )* ')' )?
    interval := '[' INT ',' ( INT | 'inf' ) ']'

Interval bounds may also be parameter names (``F[0,tau1] a``). An atom argument that is
a name is a symbol (``purpleCube``) unless it is listed in ``parameters``.
"""

from __future__ import annotations

from collections.abc import Collection
from functools import cache

from lark import Lark, Token, Transformer, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from dialoguestl.stl.ast import (
    INF,
    Always,
    And,
    Atom,
    Bottom,
    Eventually,
    Formula,
    Implies,
    Interval,
    Not,
    Or,
    Param,
    Top,
    Until,
    depth,
)

# A formula is at most MAX_LENGTH characters as printed, so that the printed form of every
# formula parsed is parsed again (printing adds intervals, spaces and parentheses: the
# 9,999 characters of "a&a&...&a" print as 19,997); text past MAX_TEXT is not read at all.
MAX_LENGTH = 100_000
MAX_TEXT = 2 * MAX_LENGTH
MAX_DEPTH = 200

GRAMMAR = r"""
?start: formula
?formula: disj
        | disj "->" formula               -> implies
?disj: conj
     | conj ("|" conj)+                   -> disjunction
?conj: until
     | until ("&" until)+                 -> conjunction
?until: unary
      | unary "U" interval? unary         -> until
?unary: "!" unary                         -> negation
      | "F" interval? unary               -> eventually
      | "G" interval? unary               -> always
      | primary
?primary: "true"                          -> true
        | "false"                         -> false
        | atom
        | "(" formula ")"
atom: NAME ("(" arg ("," arg)* ")")?
arg: INT | NAME
interval: "[" bound "," upper "]"
?bound: INT | NAME
?upper: INT | NAME | INFINITY
INFINITY: "inf"
NAME: /[A-Za-z_][A-Za-z0-9_]*/
INT: /[0-9]+/
%import common.WS
%ignore WS
"""

MAX_DIGITS = 12
CARET_WIDTH = 72

_READABLE = {
    "NAME": "a name",
    "INT": "a whole number",
    "INFINITY": "'inf'",
    "$END": "the end of the formula",
}


class ParseError(ValueError):
    """Malformed formula text; says what was expected and at which character."""

    def __init__(self, message: str, text: str, position: int) -> None:
        super().__init__(message)
        self.message = message
        self.text = text
        self.position = position

    def __str__(self) -> str:
        return f"{self.message} at position {self.position + 1}"

    def caret(self) -> str:
        """The offending line with a caret under the position."""
        line_start = self.text.rfind("\n", 0, self.position) + 1
        line_end = self.text.find("\n", self.position)
        line = self.text[line_start : None if line_end < 0 else line_end]
        column = self.position - line_start
        if len(line) > CARET_WIDTH:  # a window around the position, marked where cut
            left = max(0, min(column - CARET_WIDTH // 2, len(line) - CARET_WIDTH))
            shown = line[left : left + CARET_WIDTH]
            prefix = "..." if left else ""
            line, column = prefix + shown + ("..." if left + CARET_WIDTH < len(line) else ""), column - left + len(prefix)
        return f"{line}\n{' ' * column}^"


class _Build(Transformer):
    """Builds AST nodes bottom-up while the LALR parser reduces (no recursion)."""

    def __init__(self, parameters: Collection[str]) -> None:
        super().__init__()
        self.parameters = frozenset(parameters)

    def true(self, _):
        return Top()

    def false(self, _):
        return Bottom()

    def atom(self, items):
        name, *args = items
        try:
            return Atom(str(name), tuple(args))
        except ValueError as error:
            raise _BuildError(str(error), name.start_pos) from None

    def arg(self, items):
        (token,) = items
        if token.type == "INT":
            return _number(token)
        return Param(str(token)) if str(token) in self.parameters else str(token)

    def interval(self, items):
        try:
            lo, hi = (_bound(token) for token in items)
            return Interval(lo, hi)
        except ValueError as error:
            raise _BuildError(str(error), items[0].start_pos) from None

    @v_args(inline=True)
    def negation(self, arg):
        return Not(arg)

    def eventually(self, items):
        return Eventually(*_interval_and(items))

    def always(self, items):
        return Always(*_interval_and(items))

    def until(self, items):
        left, *rest = items
        interval, right = (rest[0], rest[1]) if len(rest) == 2 else (Interval(), rest[0])
        return Until(interval, left, right)

    def conjunction(self, items):
        return And(tuple(items))

    def disjunction(self, items):
        return Or(tuple(items))

    @v_args(inline=True)
    def implies(self, left, right):
        return Implies(left, right)


class _BuildError(Exception):
    def __init__(self, message: str, position: int) -> None:
        self.message = message
        self.position = position


def _number(token: Token) -> int:
    """A whole number of at most MAX_DIGITS digits (time steps and grid cells, not
    arbitrary precision)."""
    if len(token) > MAX_DIGITS:
        raise _BuildError(f"a number has at most {MAX_DIGITS} digits, not {len(token)}", token.start_pos)
    return int(token)


def _bound(token: Token) -> int | float | Param:
    if token.type == "INT":
        return _number(token)
    if token.type == "INFINITY":
        return INF
    return Param(str(token))


def _interval_and(items: list) -> tuple[Interval, Formula]:
    return (items[0], items[1]) if len(items) == 2 else (Interval(), items[0])


@cache
def _parser(parameters: frozenset[str]) -> Lark:
    return Lark(GRAMMAR, parser="lalr", transformer=_Build(parameters), maybe_placeholders=False)


def parse(text: str, parameters: Collection[str] = ()) -> Formula:
    """Parse formula text; raise :class:`ParseError` naming the position of any fault."""
    if not isinstance(text, str):
        raise TypeError(f"formula text must be a str, not {type(text).__name__}")
    if len(text) > MAX_TEXT:
        raise ParseError(f"formula is longer than {MAX_TEXT:,} characters", text, MAX_TEXT)
    if not text.strip():
        raise ParseError("empty formula", text, 0)
    parser = _parser(frozenset(parameters))
    try:
        formula = parser.parse(text)
    except UnexpectedInput as error:
        raise _syntax_error(error, text, parser) from None
    except _BuildError as error:
        raise ParseError(error.message, text, error.position) from None
    except RecursionError:
        raise ParseError(f"formula nests deeper than {MAX_DEPTH} levels", text, 0) from None
    if _too_deep(formula):
        raise ParseError(f"formula nests deeper than {MAX_DEPTH} levels", text, 0)
    printed = len(format_formula(formula))
    if printed > MAX_LENGTH:
        raise ParseError(f"formula is {printed:,} characters long as printed; at most {MAX_LENGTH:,}", text, 0)
    return formula


def _too_deep(formula: Formula) -> bool:
    try:
        return depth(formula) > MAX_DEPTH
    except RecursionError:
        return True


def _syntax_error(error: UnexpectedInput, text: str, parser: Lark) -> ParseError:
    position = getattr(error, "pos_in_stream", None) or 0
    if isinstance(error, UnexpectedCharacters):
        return ParseError(f"unexpected character {text[position]!r}", text, position)
    if isinstance(error, UnexpectedEOF):
        expected = _expected(error.expected, parser)
        return ParseError(f"formula ends early; expected {expected}", text, len(text))
    assert isinstance(error, UnexpectedToken)
    token = error.token
    expected = _expected(error.expected, parser)
    if token.type == "$END":
        return ParseError(f"formula ends early; expected {expected}", text, len(text))
    return ParseError(f"unexpected {str(token)!r}; expected {expected}", text, token.start_pos)


def _expected(names: Collection[str], parser: Lark) -> str:
    words = set()
    for name in names:
        if name in _READABLE:
            words.add(_READABLE[name])
            continue
        try:
            words.add(repr(parser.get_terminal(name).pattern.value))
        except KeyError:
            words.add(name)
    ordered = sorted(words)
    return ordered[0] if len(ordered) == 1 else ", ".join(ordered[:-1]) + " or " + ordered[-1]


# Printing. Each node has a precedence; a child is parenthesised when its precedence is
# lower than its position requires.
_IMPLIES, _OR, _AND, _UNTIL, _UNARY, _PRIMARY = range(6)


def _precedence(formula: Formula) -> int:
    match formula:
        case Implies():
            return _IMPLIES
        case Or():
            return _OR
        case And():
            return _AND
        case Until():
            return _UNTIL
        case Not() | Eventually() | Always():
            return _UNARY
    return _PRIMARY


def _wrap(formula: Formula, minimum: int) -> str:
    text = format_formula(formula)
    return text if _precedence(formula) >= minimum else f"({text})"


def format_bound(bound: int | float | Param) -> str:
    return "inf" if bound == INF else str(bound)


def format_interval(interval: Interval) -> str:
    return f"[{format_bound(interval.lo)},{format_bound(interval.hi)}]"


def format_formula(formula: Formula) -> str:
    """Print a formula so that :func:`parse` reads back the same tree."""
    match formula:
        case Top():
            return "true"
        case Bottom():
            return "false"
        case Atom(name, ()):
            return name
        case Atom(name, args):
            return f"{name}({','.join(str(arg) for arg in args)})"
        case Not(arg):
            return "!" + _wrap(arg, _UNARY)
        case Eventually(interval, arg):
            return f"F{format_interval(interval)}({format_formula(arg)})"
        case Always(interval, arg):
            return f"G{format_interval(interval)}({format_formula(arg)})"
        case Until(interval, left, right):
            return f"{_wrap(left, _UNARY)} U{format_interval(interval)} {_wrap(right, _UNARY)}"
        case And(args):
            return " & ".join(_wrap(arg, _UNTIL) for arg in args)
        case Or(args):
            return " | ".join(_wrap(arg, _AND) for arg in args)
        case Implies(left, right):
            return f"{_wrap(left, _OR)} -> {_wrap(right, _IMPLIES)}"
    raise TypeError(f"not a formula: {formula!r}")
