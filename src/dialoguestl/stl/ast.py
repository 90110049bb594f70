"""The STL abstract syntax tree: one frozen dataclass per operator, nothing but data.

Interval bounds are integers (steps), ``math.inf`` for an open upper end, or a
:class:`Param` in a parametric formula. Atom arguments are integers, symbol names
(``purpleCube``) or parameters.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from typing import Union

INF = math.inf
RESERVED = frozenset({"F", "G", "U", "true", "false", "inf"})
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def check_name(name: object, what: str) -> None:
    """Raise ValueError unless ``name`` can be printed and parsed back as a name."""
    if not isinstance(name, str) or not _NAME.match(name):
        raise ValueError(f"{what} {name!r} is not a name (letters, digits, '_')")
    if name in RESERVED:
        raise ValueError(f"{what} {name!r} is a reserved word")


@dataclass(frozen=True, order=True)
class Param:
    """A named hole in a parametric formula, filled by :func:`bind`."""

    name: str

    def __post_init__(self) -> None:
        check_name(self.name, "parameter")

    def __str__(self) -> str:
        return self.name


Bound = Union[int, float, Param]  # float only for INF
Arg = Union[int, str, Param]


@dataclass(frozen=True)
class Interval:
    lo: Bound = 0
    hi: Bound = INF

    def __post_init__(self) -> None:
        for bound in (self.lo, self.hi):
            if isinstance(bound, bool) or not isinstance(bound, (int, float, Param)):
                raise TypeError(f"interval bound must be an int, inf or a Param, not {bound!r}")
        if self.lo == INF:
            raise ValueError("an interval's lower bound cannot be inf")
        if isinstance(self.lo, float) or (isinstance(self.hi, float) and self.hi != INF):
            raise ValueError(f"interval bounds must be whole numbers, not [{self.lo},{self.hi}]")
        numeric = not isinstance(self.lo, Param) and not isinstance(self.hi, Param)
        if numeric and not 0 <= self.lo <= self.hi:
            raise ValueError(f"interval [{self.lo},{self.hi}] needs 0 <= lower <= upper")
        if not isinstance(self.lo, Param) and self.lo < 0:
            raise ValueError(f"interval lower bound {self.lo} is negative")

    @property
    def bounded(self) -> bool:
        return self.hi != INF


UNBOUNDED = Interval(0, INF)


class Formula:
    """Base class of every node. Printing lives in :mod:`dialoguestl.stl.syntax`."""

    __slots__ = ()

    def __str__(self) -> str:
        from dialoguestl.stl.syntax import format_formula

        return format_formula(self)

    def __repr__(self) -> str:
        return f"{type(self).__name__}({str(self)!r})"

    def __getstate__(self) -> dict:  # (a pickled node's hash is not kept: strings hash anew in each process)
        return {key: value for key, value in self.__dict__.items() if key != "_hash"}

    def __setstate__(self, state: dict) -> None:
        for key, value in state.items():
            object.__setattr__(self, key, value)


def _hashed_once(cls):
    """A node class whose hash is computed once per node: formulas are dict keys again and
    again (the planner's residuals, the monitor's cache), and hashing a tree walks all of it."""
    computed = cls.__hash__

    def __hash__(self) -> int:
        try:
            return self.__dict__["_hash"]
        except KeyError:
            value = computed(self)
            object.__setattr__(self, "_hash", value)  # (not a field: equality and printing ignore it)
            return value

    cls.__hash__ = __hash__
    return cls


@_hashed_once
@dataclass(frozen=True, repr=False)
class Top(Formula):
    pass


@_hashed_once
@dataclass(frozen=True, repr=False)
class Bottom(Formula):
    pass


TRUE = Top()
FALSE = Bottom()


@_hashed_once
@dataclass(frozen=True, repr=False)
class Atom(Formula):
    name: str
    args: tuple[Arg, ...] = ()

    def __post_init__(self) -> None:
        check_name(self.name, "atom")
        for arg in self.args:
            if isinstance(arg, str):
                check_name(arg, "atom argument")
            elif isinstance(arg, bool) or not isinstance(arg, (int, Param)) or (isinstance(arg, int) and arg < 0):
                raise ValueError(f"atom argument {arg!r} must be a name, a whole number >= 0 or a Param")


@_hashed_once
@dataclass(frozen=True, repr=False)
class Not(Formula):
    arg: Formula


@_hashed_once
@dataclass(frozen=True, repr=False)
class And(Formula):
    args: tuple[Formula, ...]

    def __post_init__(self) -> None:
        if len(self.args) < 2:
            raise ValueError("'&' needs at least two operands")


@_hashed_once
@dataclass(frozen=True, repr=False)
class Or(Formula):
    args: tuple[Formula, ...]

    def __post_init__(self) -> None:
        if len(self.args) < 2:
            raise ValueError("'|' needs at least two operands")


@_hashed_once
@dataclass(frozen=True, repr=False)
class Implies(Formula):
    left: Formula
    right: Formula


@_hashed_once
@dataclass(frozen=True, repr=False)
class Eventually(Formula):
    interval: Interval
    arg: Formula


@_hashed_once
@dataclass(frozen=True, repr=False)
class Always(Formula):
    interval: Interval
    arg: Formula


@_hashed_once
@dataclass(frozen=True, repr=False)
class Until(Formula):
    interval: Interval
    left: Formula
    right: Formula


def children(formula: Formula) -> tuple[Formula, ...]:
    """The direct sub-formulas of a node, left to right."""
    match formula:
        case Not(arg) | Eventually(_, arg) | Always(_, arg):
            return (arg,)
        case And(args) | Or(args):
            return args
        case Implies(left, right) | Until(_, left, right):
            return (left, right)
    return ()


def map_children(formula: Formula, function) -> Formula:
    """The same node with ``function`` applied to each direct sub-formula."""
    match formula:
        case Not(arg):
            return Not(function(arg))
        case And(args):
            return And(tuple(map(function, args)))
        case Or(args):
            return Or(tuple(map(function, args)))
        case Implies(left, right):
            return Implies(function(left), function(right))
        case Eventually(interval, arg):
            return Eventually(interval, function(arg))
        case Always(interval, arg):
            return Always(interval, function(arg))
        case Until(interval, left, right):
            return Until(interval, function(left), function(right))
    return formula


def preorder(formula: Formula):
    """Every node of a formula, each before its sub-formulas, left to right."""
    yield formula
    for child in children(formula):
        yield from preorder(child)


def atoms(formula: Formula) -> list[Atom]:
    """Every distinct atom of a formula, in order of first appearance."""
    seen: dict[Atom, None] = {}
    stack = [formula]
    while stack:
        node = stack.pop()
        if isinstance(node, Atom):
            seen.setdefault(node)
        stack.extend(reversed(children(node)))
    return list(seen)


def depth(formula: Formula) -> int:
    """Nesting depth: 1 for a leaf."""
    return 1 + max((depth(child) for child in children(formula)), default=0)
