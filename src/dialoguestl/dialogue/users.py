"""Users answer questions: a person at a terminal, a script, or the paper's oracle.

The oracle is the paper's simulated user. It is built from the target formula and the
world only, never from the sentence, and answers every question truthfully from the
formula:

- order ("should A happen before B?"): yes iff the target nests B deeper in time than A
  below where they meet (``A & F B``, ``A U B``, ``A -> F B``);
- time: the upper bound of the target's temporal operator the question is about: the one
  of the same kind over the same operand (bounds aside), else over the same atoms, else,
  for the whole task, the target's outermost one if it is of that kind; "no limit" where
  that bound is open; 0 for an "eventually" over something the target has without it
  (B happens with A, at once); else "does not apply" (the question fits another task);
- argument: the value of that parameter in the target's atom of that name (the one no
  other clause uses, when there are several); "does not apply" if it has none;
- paraphrase: the domain's standard phrase for the target atom that the unclear phrase
  stands for: the first target atom no confident phrase grounds yet, else one the target
  has more often than the phrases ground it; "does not apply" when the confident phrases
  ground all of the target (the unclear one is not part of the task: "yeah", "whatever
  you end up doing");
- label: whether the target holds on the demonstration;
- reading ("which of these do you mean?"): the reading shown that is the target, in
  canonical form; "does not apply" (none of these) if none is.
"""

from __future__ import annotations

import json
import re
from collections import Counter
from abc import ABC, abstractmethod
from collections.abc import Callable, Sequence
from pathlib import Path

from dialoguestl.dialogue.questions import Question
from dialoguestl.domain import Domain
from dialoguestl.stl import (Atom, Always, Eventually, Formula, Until, atoms, canonical, finite_reading, parse, satisfies,
                             unbounded)
from dialoguestl.stl.ast import preorder
from dialoguestl.synth.candidates import precedes


MAX_SECONDS = 100_000  # a time answer above this is a typo, not a task
# Time answers that are not a number of seconds: the two words the dialogue understands.
NO_LIMIT = "no limit"  # "any time", "whenever": the bound is open (inf)
NOT_APPLICABLE = "does not apply"  # the question does not fit the task: another reading is tried
_NO_LIMIT = {"no limit", "no time limit", "unlimited", "any time", "anytime", "whenever", "no deadline", "inf",
             "infinity", "forever", "as long as it takes", "no rush", "take your time", "never mind the time"}
_NOT_APPLICABLE = {"does not apply", "doesn't apply", "not applicable", "n/a", "na", "does not fit",
                   "doesn't fit", "that does not apply", "that doesn't apply", "no such thing", "irrelevant"}
_NOT_PART = {"not part of the task", "not part of it", "ignore that", "ignore it", "ignore", "skip it",
             "nothing", "never mind", "that is nothing", "that's nothing", "just talk"}
_SECONDS = re.compile(r"([0-9]+)\s*(?:s|secs?|seconds?)?\.?", re.ASCII)


def _words(text: str) -> str:
    """An answer's words as the answer sets spell them: lower case, one space, no end stop."""
    return " ".join(text.lower().replace("’", "'").strip(" .!").split())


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
        words = _words(text)
        if words in _NO_LIMIT:
            return NO_LIMIT
        if words in _NOT_APPLICABLE:
            return NOT_APPLICABLE
        seconds = _SECONDS.fullmatch(text.lower())
        if seconds is None:
            raise AnswerError("please give a whole number of seconds, e.g. 10 (or 'no limit', or 'does not apply')")
        digits = seconds.group(1).lstrip("0") or "0"
        value = int(digits) if len(digits) <= len(str(MAX_SECONDS)) else MAX_SECONDS + 1
        if value > MAX_SECONDS:
            raise AnswerError(f"please give at most {MAX_SECONDS:,} seconds")
        return value
    if question.kind == "reading":  # one of the readings shown, by its number, its words or its formula
        lowered = text.lower().strip(" .")
        if _words(text) in _NOT_APPLICABLE | {"none", "none of these", "neither", "no"}:
            return NOT_APPLICABLE
        for number, (symbol, name) in enumerate(zip(question.choices, question.choice_names), start=1):
            if lowered in (str(number), str(symbol).lower(), name.lower().strip(" .")):
                return symbol
        raise AnswerError(f"please choose one of 1 to {len(question.choices)}: "
                          + "; ".join(f"{n}. {name}" for n, name in enumerate(question.choice_names, start=1)))
    if question.kind == "argument":
        lowered = text.lower()
        if _words(text) in _NOT_APPLICABLE:
            return NOT_APPLICABLE
        for symbol, name in zip(question.choices, question.choice_names):
            if lowered in (str(symbol).lower(), name.lower()) or (lowered and lowered in name.lower().split()):
                return symbol
        raise AnswerError(f"please choose one of: {', '.join(question.choice_names)}")
    if _words(text) in _NOT_APPLICABLE | _NOT_PART:
        return NOT_APPLICABLE  # paraphrase: the phrase is not part of the task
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
        self._world_target = self._same(target)
        self.overrides = dict(overrides or {})

    def ask(self, question: Question) -> object:
        return getattr(self, f"_{question.kind}")(question)

    def _same(self, formula: Formula) -> Formula:
        """In the world's terms: a negated atom is its declared opposite ("not open" is "closed")."""
        return canonical(formula, self.domain.complement)

    def _order(self, question: Question) -> bool:
        return precedes(self._world_target, self._same(question.first), self._same(question.second)) is True

    def _time(self, question: Question) -> int | str:
        target = self._world_target
        temporal = [node for node in preorder(target) if isinstance(node, (Eventually, Always, Until))]
        kind = {"F": Eventually, "G": Always, "U": Until}[question.operator]
        same_kind = [node for node in temporal if isinstance(node, kind)]
        asked = self._same(question.operand)  # the whole task's operator, or the operand of an inner one
        wanted = _unbounded(_operand(asked) if question.role == "task" and isinstance(asked, kind) else asked)
        found = next((node for node in same_kind if _unbounded(_operand(node)) == wanted), None)
        if found is None:
            wanted_atoms = set(atoms(asked))
            found = next((node for node in same_kind if set(atoms(_operand(node))) == wanted_atoms), None)
        if found is None and question.role == "task" and temporal and isinstance(temporal[0], kind):
            found = temporal[0]
        if found is not None:
            return _bound(found)
        if kind is Eventually and wanted in set(preorder(_unbounded(target))):
            return 0  # the target has it, but not later: at the same time
        return NOT_APPLICABLE

    def _argument(self, question: Question) -> object:
        values = [a.args[question.position] for a in atoms(self.target) if a.name == question.atom]
        free = [v for v in values if v not in question.taken]
        pick = free or values
        return pick[0] if pick else NOT_APPLICABLE  # the target has no such atom: another reading

    def _paraphrase(self, question: Question) -> str:
        grounded = Counter(question.grounded)
        for atom in atoms(self.target):
            if atom not in grounded:
                return self.domain.phrase(atom).holds
        uses = Counter(node for node in preorder(self.target) if isinstance(node, Atom))
        for atom, count in uses.items():
            if count > grounded[atom]:
                return self.domain.phrase(atom).holds
        return NOT_APPLICABLE

    def _reading(self, question: Question) -> str:
        """The reading shown that is the target (in canonical form), else none of them. A
        reading with every bound open is a shape (in a timed world its times come after):
        it is the target's when the target's shape is the same."""
        shape = self._same(unbounded(self.target))
        for choice in question.choices:
            if choice == NOT_APPLICABLE:
                continue
            shown = parse(choice)
            if self._same(shown) == self._world_target or (shown == unbounded(shown) and self._same(shown) == shape):
                return choice
        return NOT_APPLICABLE

    def _label(self, question: Question) -> bool:
        trace = self.domain.replay(list(question.demo), self.overrides)
        return bool(satisfies(finite_reading(self.target), self.domain.signals(trace, self.target)))


def _operand(node: Formula) -> Formula:
    return node if isinstance(node, Until) else node.arg


def _bound(node: Formula) -> int | str:
    hi = node.interval.hi
    return NO_LIMIT if hi == float("inf") else int(hi)


def _unbounded(formula: Formula) -> Formula:
    """The formula with every interval open, in canonical form: what two temporal
    operators share when only their bounds differ."""
    return canonical(unbounded(formula))


__all__ = ["NOT_APPLICABLE", "NO_LIMIT", "AnswerError", "OracleUser", "ScriptedUser", "TerminalUser", "User",
           "parse_answer"]
