"""Users answer questions: a person at a terminal, a script, or the paper's oracle.

The oracle is the paper's simulated user. It is built from the target formula and the
world only, never from the sentence, and answers every question truthfully from the
formula:

- order ("should A happen before B?"): yes iff the target nests B deeper in time than A
  below where they meet (``A & F B``, ``A U B``, ``A -> F B``);
- time: the upper bound of the target's temporal operator the question is about: the
  outermost one for the whole task, else the one of the same kind over the same operand
  (or the same atoms); 0 when the target has no such operator (B happens with A, at once);
- argument: the value of that parameter in the target's atom of that name (the one no
  other clause uses, when there are several);
- paraphrase: the domain's standard phrase for the target atom that the unclear phrase
  stands for: the first target atom no confident phrase grounds yet;
- label: whether the target holds on the demonstration.
"""

from __future__ import annotations

import json
import re
from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from pathlib import Path

from dialoguestl.dialogue.questions import Question
from dialoguestl.domain import Domain
from dialoguestl.stl import Always, Eventually, Formula, Until, atoms, canonical, finite_reading, satisfies
from dialoguestl.stl.ast import children
from dialoguestl.synth.candidates import precedes


MAX_SECONDS = 100_000  # a time answer above this is a typo, not a task
_SECONDS = re.compile(r"([0-9]{1,12})\s*(?:s|secs?|seconds?)?\.?", re.ASCII)


class AnswerError(ValueError):
    """An answer that does not fit its question; says what would."""


class User(ABC):
    @abstractmethod
    def ask(self, question: Question) -> object:
        """The answer: bool (order, label), int (time), a symbol (argument), text (paraphrase)."""


def parse_answer(question: Question, text: str) -> object:
    """A typed answer from free text, or AnswerError with a hint."""
    text = text.strip()
    if question.kind in ("order", "label"):
        word = text.lower()
        if word in ("y", "yes", "true", "ok", "sure", "correct", "acceptable"):
            return True
        if word in ("n", "no", "false", "nope", "wrong", "not acceptable"):
            return False
        raise AnswerError("please answer yes or no")
    if question.kind == "time":
        seconds = _SECONDS.fullmatch(text.lower())
        if seconds is None:
            raise AnswerError("please give a whole number of seconds, e.g. 10")
        value = int(seconds.group(1))
        if value > MAX_SECONDS:
            raise AnswerError(f"please give at most {MAX_SECONDS:,} seconds")
        return value
    if question.kind == "argument":
        lowered = text.lower()
        for symbol, name in zip(question.choices, question.choice_names):
            if lowered in (str(symbol).lower(), name.lower()) or (lowered and lowered in name.lower().split()):
                return symbol
        raise AnswerError(f"please choose one of: {', '.join(question.choice_names)}")
    if not text:
        raise AnswerError("please type a phrase")
    return text


class TerminalUser(User):
    """Asks at the terminal; a bad answer is asked again with a hint."""

    def __init__(self, read: Callable[[str], str] = input, write: Callable[[str], None] = print) -> None:
        self.read = read
        self.write = write

    def ask(self, question: Question) -> object:
        if question.picture:
            self.write(question.picture)
        while True:
            try:
                text = self.read(f"{question.text} ")
            except EOFError:
                raise AnswerError(f"no answer to: {question.text}") from None
            try:
                return parse_answer(question, text)
            except AnswerError as error:
                self.write(f"  ({error})")


class ScriptedUser(User):
    """Answers from a JSON file: a list of answers, used in order. An answer that does
    not fit its question is an error naming the answer and the question, never skipped."""

    def __init__(self, answers: list, source: str = "the answers") -> None:
        self.answers = list(answers)
        self.source = source
        self.used = 0

    @classmethod
    def from_file(cls, path: str | Path) -> ScriptedUser:
        from dialoguestl.domain.files import read_json

        answers = read_json(path, "answers", AnswerError)
        if not isinstance(answers, list):
            raise AnswerError(f"answers file {str(path)!r} must hold a JSON list of answers")
        return cls(answers, f"answers file {str(path)!r}")

    def ask(self, question: Question) -> object:
        if self.used == len(self.answers):
            raise AnswerError(f"{self.source} has no answer left for: {question.text} "
                              f"(all {len(self.answers)} were used)")
        answer = self.answers[self.used]
        self.used += 1
        try:
            return parse_answer(question, answer if isinstance(answer, str) else json.dumps(answer).lower())
        except AnswerError as error:
            raise AnswerError(f"{self.source}, answer {self.used} ({answer!r}) to: {question.text} — {error}") from None


class Unanswered(Exception):
    """The dialogue reached a question nobody has answered yet."""

    def __init__(self, question: Question) -> None:
        super().__init__(question.text)
        self.question = question


class ReplayUser(User):
    """A person in a browser, one answer per request: replays the answers given so far
    (each to the question it was given for) and raises :class:`Unanswered` at the first
    new question. The session is deterministic, so replaying rebuilds it exactly."""

    def __init__(self, answered: Sequence[tuple[str, object]]) -> None:
        self.answered = list(answered)  # (question text, typed answer)
        self.position = 0

    def ask(self, question: Question) -> object:
        if self.position == len(self.answered):
            raise Unanswered(question)
        text, answer = self.answered[self.position]
        if text != question.text:
            raise AnswerError(f"answer {self.position + 1} was given to {text!r}, but the dialogue now asks "
                              f"{question.text!r}")
        self.position += 1
        return answer


class OracleUser(User):
    """The paper's simulated user, answering from the target formula (rules above)."""

    def __init__(self, target: Formula, domain: Domain, overrides: dict | None = None) -> None:
        self.target = target
        self.domain = domain
        self.overrides = dict(overrides or {})

    def ask(self, question: Question) -> object:
        return getattr(self, f"_{question.kind}")(question)

    def _order(self, question: Question) -> bool:
        return precedes(self.target, question.first, question.second) is True

    def _time(self, question: Question) -> int:
        temporal = [node for node in _preorder(self.target) if isinstance(node, (Eventually, Always, Until))]
        if not temporal:
            return 0
        if question.role == "task":
            return _bound(temporal[0])
        kind = {"F": Eventually, "G": Always, "U": Until}[question.operator]
        wanted = canonical(question.operand)
        same_kind = [node for node in temporal[1:] if isinstance(node, kind)]
        for node in same_kind:
            if canonical(_operand(node)) == wanted:
                return _bound(node)
        wanted_atoms = set(atoms(question.operand))
        for node in same_kind:
            if set(atoms(_operand(node))) == wanted_atoms:
                return _bound(node)
        return 0

    def _argument(self, question: Question) -> object:
        values = [a.args[question.position] for a in atoms(self.target) if a.name == question.atom]
        free = [v for v in values if v not in question.taken]
        pick = free or values
        if not pick:
            raise AnswerError(f"the target has no atom {question.atom}")
        return pick[0]

    def _paraphrase(self, question: Question) -> str:
        grounded = set(question.grounded)
        for atom in atoms(self.target):
            if atom not in grounded:
                return self.domain.phrase(atom).holds
        return self.domain.phrase(atoms(self.target)[0]).holds

    def _label(self, question: Question) -> bool:
        trace = self.domain.replay(list(question.demo), self.overrides)
        return bool(satisfies(finite_reading(self.target), self.domain.signals(trace, self.target)))


def _preorder(formula: Formula):
    yield formula
    for child in children(formula):
        yield from _preorder(child)


def _operand(node: Formula) -> Formula:
    return node if isinstance(node, Until) else node.arg


def _bound(node: Formula) -> int:
    hi = node.interval.hi
    return int(hi) if hi != float("inf") else 0


__all__ = ["AnswerError", "OracleUser", "ScriptedUser", "TerminalUser", "User", "parse_answer"]
