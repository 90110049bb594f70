"""Questions: structured objects (kind, what they are about, the slot they fill) with an
English rendering. Every answer is one interaction."""

from __future__ import annotations

from dataclasses import dataclass, field

from dialoguestl.stl import Formula


@dataclass(frozen=True)
class Question:
    kind: str  # order, argument, time, paraphrase, label, reading
    text: str
    slot: str | None = None  # the parameter it fills: "tau2", "atomName.param"
    about: tuple[str, ...] = ()  # the phrases it concerns
    choices: tuple = ()  # argument: the symbols; reading: the formulas; their English in choice_names
    choice_names: tuple[str, ...] = ()
    # What an oracle needs to answer from a formula alone:
    first: Formula | None = None  # order: should `first` happen before `second`?
    second: Formula | None = None
    operand: Formula | None = None  # time: the operand of the temporal operator asked about
    operator: str | None = None  # time: F, G or U
    role: str | None = None  # time: "task" for the outermost operator
    atom: str | None = None  # argument: atom name and parameter position
    position: int | None = None
    taken: tuple = ()  # argument: values other clauses already use
    grounded: tuple[Formula, ...] = ()  # paraphrase: atoms other phrases already ground
    demo: tuple[str, ...] = field(default=())  # label: the behaviour to judge
    picture: str | None = None  # label: the behaviour drawn as text


@dataclass(frozen=True)
class Exchange:
    question: Question
    answer: object

    def to_json(self) -> dict:
        return {"kind": self.question.kind, "question": self.question.text, "answer": _plain(self.answer)}


def _plain(value):
    return value if isinstance(value, (bool, int, str, type(None))) else str(value)
