"""The English structure words of ``data/lexicon.json``, matched with spaCy's PhraseMatcher."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from functools import cache
from importlib import resources

from spacy.matcher import PhraseMatcher
from spacy.tokens import Doc

NEGATING = "!"  # a connective's label ends so when it negates the clause it opens ("without")
LOCATIVE = "!at"  # the label of a negator that keeps away from a place
# When two matches overlap, the longer wins; on equal length, the earlier kind here.
PRIORITY = ("time", "not_required", "remark", "any_order", "together", "choice", "connective", "adverb", "negator",
            "persist", "first", "beforehand", "reason", "ignored", "filler")


@dataclass(frozen=True)
class Piece:
    """A labelled run of tokens ``[start, end)``: kind from PRIORITY, label within it."""

    kind: str
    label: str
    start: int
    end: int


@cache
def lexicon() -> dict:
    return json.loads(resources.files("dialoguestl.nl").joinpath("data/lexicon.json").read_text())


@dataclass(frozen=True)
class TimePhrase:
    """A number of seconds said (``text[start:end]``): "within 10 seconds", "for 5 seconds"."""

    start: int
    end: int
    kind: str  # "within" (a deadline), "for" (a duration), "window" (the next N seconds: either) or "bare"
    seconds: int


def alternatives(phrases) -> str:
    return "|".join(re.escape(p) for p in sorted(phrases, key=len, reverse=True))


@cache
def _time_pattern() -> re.Pattern:
    words = lexicon()["time"]
    lead = alternatives(words["within"] + words["for"] + words["window"])
    return re.compile(
        rf"\b(?P<lead>{lead})?\s*(?P<n>\d+)(?: (?:{alternatives(words['more'])}))? seconds"
        rf"(?P<tail> (?:{alternatives(words['tails'])}))?\b|\b(?P<now>{alternatives(words['now'])})\b")


def time_phrases(text: str) -> list[TimePhrase]:
    """The numbers of seconds a normalised text says, with what each is: "immediately" is
    within 1 second; "wait there 4 seconds", with no word before, is "bare" (the clause says
    which); "4 seconds tops" is a deadline."""
    words = lexicon()["time"]
    found = []
    for match in _time_pattern().finditer(text):
        if match.group("now"):
            found.append(TimePhrase(match.start(), match.end(), "within", 1))
            continue
        lead = match.group("lead") or ""
        kind = ("for" if lead in words["for"] else "window" if lead in words["window"] else
                "within" if lead or match.group("tail") else "bare")
        start = match.start("lead") if lead else match.start("n")  # (not the space before the number)
        found.append(TimePhrase(start, match.end(), kind, int(match.group("n"))))
    return found


def no_time_limit(text: str) -> bool:
    """Whether a normalised text says the task has no deadline ("no rush", "take your time")."""
    return bool(re.search(rf"\b(?:{alternatives(lexicon()['time']['open'])})\b", text))


class Lexicon:
    def __init__(self, nlp) -> None:
        data = lexicon()
        self.data = data
        self.subordinators = frozenset(data["subordinators"])
        self.matcher = PhraseMatcher(nlp.vocab, attr="LOWER")
        self.labels: dict[str, tuple[str, str]] = {}

        def add(kind: str, label: str, phrases: list[str]) -> None:
            key = f"{kind}:{label}"
            self.labels[key] = (kind, label)
            self.matcher.add(key, list(nlp.tokenizer.pipe(phrases)))

        for kind_name, phrases in data["connectives"].items():
            add("connective", kind_name, phrases)
        for kind_name, phrases in data["negating_connectives"].items():  # "A without B": "A while not B"
            add("connective", kind_name + NEGATING, phrases)
        for operator, phrases in data["adverbs"].items():
            add("adverb", operator, phrases)
        add("connective", "consequence", data["consequence_markers"]["phrases"])  # see understand._unless
        add("negator", "!", data["negators"])
        add("negator", LOCATIVE, data["locative_negators"])  # "stay away from the desk": not be at it
        # their verbs in any form ("if you stayed clear of the stove"): matched by lemma too
        self.lemma_matcher = PhraseMatcher(nlp.vocab, attr="LEMMA")
        self.lemma_matcher.add(f"negator:{LOCATIVE}", list(nlp.pipe(data["locative_negators"])))
        add("first", "first", data["sequence_first"])
        add("beforehand", "beforehand", data["beforehand"])
        add("reason", "reason", data["reasons"])
        add("filler", "filler", data["fillers"])
        add("not_required", "not_required", data["not_required"]["phrases"])  # "you do not need to pick it up"
        add("remark", "remark", data["remarks"]["phrases"])  # "..., because it is dark": no task
        add("any_order", "any_order", data["any_order"])
        add("together", "together", data["together"]["phrases"])  # "... at the same time": one moment
        add("choice", "choice", data["choice"])
        add("persist", "persist", data["persisting"])
        add("persist", "at", data["persisting_at"]["at"])  # "do not leave the desk": stay at it
        add("ignored", "ignored", data["ignored"])

    def pieces(self, doc: Doc) -> list[Piece]:
        """Non-overlapping matches, longest first."""
        found = []
        for match_id, start, end in [*self.matcher(doc), *self.lemma_matcher(doc)]:
            kind, label = self.labels[doc.vocab.strings[match_id]]
            found.append(Piece(kind, label, start, end))
        found.sort(key=lambda p: (-(p.end - p.start), PRIORITY.index(p.kind), p.start))
        taken = [False] * len(doc)
        chosen = []
        for piece in found:
            if not any(taken[piece.start : piece.end]):
                chosen.append(piece)
                for i in range(piece.start, piece.end):
                    taken[i] = True
        return sorted(chosen, key=lambda p: p.start)
