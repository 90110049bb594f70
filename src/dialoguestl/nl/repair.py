"""Taking back what was just said: "the red box, no wait, the blue one".

A speaker who corrects themself says a repair marker (lexicon ``repairs``) and then what
they meant. What they meant decides what it replaces: a number replaces the last number
said ("within ten, no, six seconds"), a place the last place ("(4,7), sorry, (7,4)"), a
bare name the last name ("turn the lamp off, no, sorry, the fire"), and anything else the
whole clause before the marker ("keep it shut, no, keep it open"), or only the connective
before it when the speaker had said nothing since ("otherwise - no wait, if ...").
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from spacy.tokens import Doc, Token

from dialoguestl.nl.lexicon import Lexicon, lexicon

# where a clause ends: what a taken-back clause reaches back to
_BOUNDARIES = frozenset({",", ";", ".", "!", "?", ":", "-", "\u2014", "\u2013", "..."})
_SET_OFF = frozenset({",", "-", "\u2014", "\u2013"})  # what sets a marker off from the words around it
_SENTENCE_ENDS = frozenset({".", "!", "?", "..."})
_NAME_PARTS = ("DET", "ADJ", "NOUN", "PROPN", "NUM")


@dataclass(frozen=True)
class Repair:
    """What the speaker took back and what they said instead."""

    taken_back: str
    meant: str


class Repairer:
    def __init__(self, nlp, lexicon_: Lexicon) -> None:
        data = lexicon()["repairs"]
        tokens = lambda phrases: sorted((tuple(t.lower_ for t in nlp.tokenizer(p)) for p in phrases),
                                        key=len, reverse=True)
        self.phrases = tokens(data["phrases"])  # say "I take that back" by themselves
        self.set_off = tokens(data["set_off"])  # only between commas ("..., no, ...")
        self.lead_ins = tokens(data["lead_ins"])  # after a comma, straight into what is meant
        self.lexicon = lexicon_
        self.not_meant = frozenset(data["not_meant"])  # "i mean it": emphasis, nothing taken back
        self.speaker = frozenset(data["speaker"])  # "... sorry, i am mumbling": an apology
        self.pronouns = frozenset(p for p in lexicon()["pronouns"] if " " not in p)
        self.connective_words = frozenset(w for kind in lexicon()["connectives"].values() for w in kind if " " not in w)

    def repair(self, doc: Doc) -> tuple[str, Repair] | None:
        """The sentence with its first repair made, and what it took back; None if it has none.
        The lexicon's pieces are matched only once a marker is found (most sentences have none)."""
        pieces: list | None = None
        for start, meant, units, last_word in self._chains([t.lower_ for t in doc]):
            if pieces is None:
                pieces = self.lexicon.pieces(doc)
                connectives = {p.end: p.start for p in pieces if p.kind == "connective"}
            if last_word in connectives and "phrase" not in units:
                continue  # right after a connective only a phrase takes it back ("or, actually, ...": a hedge)
            return self._made(doc, start, meant, pieces, connectives)
        return None

    def _chains(self, words: list[str]):
        """Chains of markers: (where one starts, where what is meant starts, the kinds of its
        units, where the words before it end). A lone marker set off by commas must be
        followed by one ("..., no, the blue one", not "no water"); a lone lead-in must not
        ("i mean the desk", not the hedge "..., i mean, go")."""
        for i in range(1, len(words)):
            after_boundary = words[i - 1] in _BOUNDARIES
            j, units = i, []
            while j < len(words):
                unit = self._unit(words, j, after_boundary or j > i)
                if unit is None:
                    break
                units.append(unit[0])
                j += len(unit[1])
                while j < len(words) and words[j] in _SET_OFF:
                    j += 1
            if not units or j >= len(words):
                continue
            comma_after = words[j - 1] in _SET_OFF
            if units == ["set_off"] and not comma_after or units == ["lead_in"] and comma_after:
                continue
            if words[j] in self.not_meant and (j + 1 == len(words) or not words[j + 1].isalpha()):
                continue  # "i mean it!"
            if words[j] in self.speaker and words[i - 1] in _SENTENCE_ENDS and "lead_in" not in units:
                continue  # "... . sorry, i am mumbling": a new sentence about the speaker
            start = i - 1 if after_boundary else i
            last_word = start
            while last_word > 0 and not words[last_word - 1].isalpha():
                last_word -= 1
            if any(w.isalpha() for w in words[:start]):
                yield start, j, units, last_word

    def markers(self, words: Sequence[str]) -> list[tuple[int, int]]:
        """Each repair in a sentence's words (lower case, as the lifting reads them): where its
        marker starts and where what is meant starts. Right after a connective only a phrase
        is one ("or, actually, ...": a hedge)."""
        words = list(words)
        found, reached = [], 0
        for start, meant, units, last_word in self._chains(words):
            if start < reached:
                continue  # (a marker inside a chain already found)
            if last_word > 0 and words[last_word - 1] in self.connective_words and "phrase" not in units:
                continue
            found.append((start, meant))
            reached = meant
        return found

    def _unit(self, words: list[str], j: int, set_off: bool) -> tuple[str, tuple[str, ...]] | None:
        for kind, units in (("phrase", self.phrases), ("lead_in", self.lead_ins), ("set_off", self.set_off)):
            if kind != "phrase" and not set_off:
                continue
            for unit in units:
                if tuple(words[j : j + len(unit)]) == unit:
                    return kind, unit
        return None

    def _made(self, doc: Doc, start: int, meant: int, pieces: list, connectives: dict[int, int]) -> tuple[str, Repair]:
        said = [t.text_with_ws for t in doc]
        first = doc[meant]
        # a number or place, or one with its preposition ("at (1,3), wait, no, at (3,1)")
        number = meant + 1 if first.pos_ == "ADP" and meant + 1 < len(doc) and _a_number(doc[meant + 1]) else meant
        if _a_number(doc[number]):
            end = _number_end(doc, number)
            old = next((i for i in range(start - 1, max(start - 9, -1), -1) if doc[i].like_num), None)
            if old is not None:
                old_start = old - 1 if old > 0 and doc[old - 1].text == "(" else old
                old_end = _number_end(doc, old_start)
                if number > meant and old_start > 0 and doc[old_start - 1].pos_ == "ADP":
                    old_start -= 1
                return self._replaced(said, old_start, old_end, start, meant, end, doc)
        elif not self._opens_clause(first, pieces):
            end = meant
            while end < len(doc) and doc[end].pos_ in _NAME_PARTS:
                end += 1
            if end > meant and (end == len(doc) or doc[end].is_punct or doc[end].pos_ in ("ADP", "CCONJ", "SCONJ")):
                name = self._last_name(doc, start)
                if name is not None:
                    return self._replaced(said, name[0], name[1], start, meant, end, doc)
        # the whole clause before the marker (or its connective, if nothing was said since)
        begin = start
        while begin > 0 and doc[begin - 1].text not in _BOUNDARIES and begin not in connectives:
            begin -= 1
        if begin in connectives and (not any(t.is_alpha for t in doc[begin:start]) or any(
                p.start == meant and p.kind == "connective" for p in pieces)):
            begin = connectives[begin]  # "otherwise - no wait, ...", "if A, i mean if B"
        taken = doc[begin:start].text
        meant_words = said[meant:]
        # "if the stove is off, i mean if it is on": "it" is what the clause taken back named
        name = next((c for c in reversed(list(doc.noun_chunks)) if begin <= c.start and c.end <= start
                     and c.root.pos_ in ("NOUN", "PROPN")), None)
        pronoun = next((t.i for t in doc[meant:] if t.text in _BOUNDARIES or t.lower_ in self.pronouns), None)
        if name is not None and pronoun is not None and doc[pronoun].lower_ in self.pronouns:
            meant_words[pronoun - meant] = name.text + doc[pronoun].whitespace_
        return "".join(said[:begin]) + "".join(meant_words), Repair(taken, "".join(meant_words).strip())

    def _opens_clause(self, token: Token, pieces: list) -> bool:
        return (token.pos_ in ("VERB", "AUX") or token.tag_ == "VB" or token.lower_ in self.lexicon.subordinators
                or any(p.start == token.i and p.kind in ("negator", "connective") for p in pieces))

    @staticmethod
    def _last_name(doc: Doc, before: int) -> tuple[int, int] | None:
        """The last run of a name's words ("the red box", "the blue") before a marker,
        within its clause."""
        end = before
        while end > 0 and doc[end - 1].pos_ not in ("NOUN", "PROPN", "ADJ"):
            if doc[end - 1].text in _BOUNDARIES and end < before or doc[end - 1].pos_ in ("VERB", "AUX"):
                return None
            end -= 1
        begin = end
        while begin > 0 and doc[begin - 1].pos_ in _NAME_PARTS:
            begin -= 1
        return (begin, end) if begin < end else None

    @staticmethod
    def _replaced(said: list[str], old_start: int, old_end: int, start: int, meant: int, end: int,
                  doc: Doc) -> tuple[str, Repair]:
        """``doc[old_start:old_end]`` replaced by ``doc[meant:end]`` and the marker dropped; a
        meant "one" ("the purple one") is the noun it replaces."""
        new = said[meant:end]
        if doc[end - 1].lower_ in ("one", "1") and doc[old_end - 1].pos_ in ("NOUN", "PROPN"):
            new[-1] = doc[old_end - 1].text + doc[end - 1].whitespace_
        meant_text = "".join(new).strip()
        text = ("".join(said[:old_start]) + meant_text + doc[old_end - 1].whitespace_
                + "".join(said[old_end:start]).rstrip()
                + (" " if end < len(doc) and not doc[end].is_punct else "") + "".join(said[end:]))
        return text.strip(), Repair(doc[old_start:old_end].text, meant_text)


def _a_number(token: Token) -> bool:
    return token.like_num or (token.text == "(" and token.i + 1 < len(token.doc) and token.doc[token.i + 1].like_num)


def _number_end(doc: Doc, i: int) -> int:
    """Where a number, or a place "(7,4)", that starts at ``i`` ends."""
    if doc[i].text == "(":
        j = i + 1
        while j < len(doc) and doc[j].text != ")":
            j += 1
        return min(j + 1, len(doc))
    return i + 1
