"""Signal Temporal Logic: syntax, canonical form, parameters, semantics and English."""

from dialoguestl.stl.ast import (
    FALSE,
    INF,
    TRUE,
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
    atoms,
)
from dialoguestl.stl.canonical import canonical, equivalent_syntax, flattened
from dialoguestl.stl.english import Phrase, to_english
from dialoguestl.stl.finite import finite_reading
from dialoguestl.stl.parametric import bind, parameters, parametrised, unbounded
from dialoguestl.stl.semantics import SignalError, robustness, satisfies, satisfies_each
from dialoguestl.stl.syntax import ParseError, format_formula, parse

__all__ = [
    "FALSE", "INF", "TRUE", "Always", "And", "Atom", "Bottom", "Eventually", "Formula",
    "Implies", "Interval", "Not", "Or", "Param", "Phrase", "ParseError", "SignalError",
    "Top", "Until", "atoms", "bind", "canonical", "equivalent_syntax", "flattened", "finite_reading", "format_formula",
    "parameters", "parametrised", "parse", "robustness", "satisfies", "satisfies_each", "to_english", "unbounded",
]
