"""English renderings of formulas, from an English phrase for each atom.

Time bounds are relative: a temporal operator nested inside another reads "after that".
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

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
    Top,
    Until,
)


@dataclass(frozen=True)
class Phrase:
    """How an atom reads when it holds, and (optionally) when it does not."""

    holds: str
    fails: str | None = None


def to_english(
    formula: Formula,
    phrases: Mapping[str, str | Phrase],
    unit: tuple[str, str] = ("second", "seconds"),
) -> str:
    """A sentence for ``formula``; ``phrases`` maps an atom's printed text to its phrase."""
    text = _English({k: v if isinstance(v, Phrase) else Phrase(v) for k, v in phrases.items()}, unit).render(
        formula, nested=False
    )
    return text[0].upper() + text[1:] + "."


@dataclass(frozen=True)
class _English:
    phrases: Mapping[str, Phrase]
    unit: tuple[str, str]

    def phrase(self, atom: Atom) -> Phrase:
        return self.phrases.get(str(atom), Phrase(f"{atom} holds", f"{atom} does not hold"))

    def span(self, amount) -> str:
        return f"{amount} {self.unit[0] if amount == 1 else self.unit[1]}"

    def when(self, interval: Interval, nested: bool) -> str:
        """'within 5 seconds', 'between 2 and 5 seconds from now', '... after that'."""
        lo, hi = interval.lo, interval.hi
        anchor = "after that" if nested else "from now"
        if hi == INF:
            return ("eventually after that" if nested else "eventually") if lo == 0 else (
                f"at some point at least {self.span(lo)} {anchor}")
        if lo == 0:
            return f"within {self.span(hi)}" + (" after that" if nested else "")
        if lo == hi:
            return f"exactly {self.span(lo)} {anchor}"
        return f"between {lo} and {self.span(hi)} {anchor}"

    def throughout(self, interval: Interval, nested: bool) -> str:
        lo, hi = interval.lo, interval.hi
        anchor = "after that" if nested else "from now"
        if hi == INF:
            return "from then on" if nested and lo == 0 else ("at all times" if lo == 0 else f"from {self.span(lo)} {anchor} on")
        if lo == 0:
            return f"for the next {self.span(hi)}" if nested else f"throughout the first {self.span(hi)}"
        return f"at all times from {lo} to {self.span(hi)} {anchor}"

    def render(self, formula: Formula, nested: bool) -> str:
        match formula:
            case Top():
                return "anything goes"
            case Bottom():
                return "the impossible happens"
            case Atom():
                return self.phrase(formula).holds
            case Not(Atom() as atom):
                phrase = self.phrase(atom)
                return phrase.fails or f"it is not the case that {phrase.holds}"
            case Not(And(args)):
                return "it is not true that both " + " and ".join(self.render(arg, nested) for arg in args)
            case Not(Or(args)):
                return "neither " + " nor ".join(self.render(arg, nested) for arg in args)
            case Not(arg):
                return f"it is not the case that {self.render(arg, nested)}"
            case And(args) if all(map(_is_state, args)):
                return _series([self.render(arg, nested) for arg in args], "and", comma=False)
            case And(args):
                # What holds now reads before what happens later; the order of '&' is free.
                ordered = sorted(args, key=lambda arg: not _is_state(arg))
                return _series([self.render(arg, nested) for arg in ordered], "and")
            case Or(args):
                parts = [self.render(arg, nested) for arg in args]
                return "either " + " or ".join(parts) if len(parts) == 2 else _series(parts, "or")
            case Implies(left, right):
                return f"if {self.render(left, nested)}, then {self.render(right, nested)}"
            case Eventually(interval, arg):
                return _after(self.when(interval, nested), self.render(arg, True))
            case Always(interval, Not(Atom() as atom)) if self.phrase(atom).fails is None:
                return f"{self.throughout(interval, nested)} it is never the case that {self.phrase(atom).holds}"
            case Always(interval, arg):
                return _after(self.throughout(interval, nested), self.render(arg, True))
            case Until(interval, left, right):
                deadline = "" if interval == Interval() else f", which happens {self.when(interval, True)}"
                return f"{self.render(left, nested)} until {self.render(right, True)}{deadline}"
        raise TypeError(f"not a formula: {formula!r}")


def _is_state(formula: Formula) -> bool:
    """Atoms under and/or/not: something that holds at one moment, read without commas."""
    match formula:
        case Atom() | Top() | Bottom():
            return True
        case Not(arg):
            return _is_state(arg)
        case And(args) | Or(args):
            return all(map(_is_state, args))
    return False


def _after(time_phrase: str, body: str) -> str:
    """A time phrase before its body, with a comma when the body opens with 'if'."""
    return f"{time_phrase}{',' if body.startswith('if ') else ''} {body}"


def _series(parts: list[str], word: str, comma: bool = True) -> str:
    if len(parts) == 2:
        return f"{parts[0]}{',' if comma else ''} {word} {parts[1]}"
    return ", ".join(parts[:-1]) + f", {word} {parts[-1]}"
