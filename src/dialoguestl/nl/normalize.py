"""Stage 1: normalise a sentence so the later stages see one spelling of each thing.

Curly quotes, contractions, casing, numbers in words, coordinates in every common form
and durations with units all come out in one form: coordinates as ``(7,4)``, durations
as ``15 seconds``.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable
from dataclasses import dataclass
from importlib import resources

from dialoguestl.nl.lexicon import alternatives, lexicon
from dialoguestl.nl.trace import watcher

MAX_LENGTH = 500

_QUOTES = str.maketrans({"\u2019": "'", "\u2018": "'", "\u201c": '"', "\u201d": '"', "\u00b4": "'", "`": "'"})
_REWRITES = json.loads(resources.files("dialoguestl.nl").joinpath("data/rewrites.json").read_text())
_CONTRACTIONS = [(re.compile(entry["pattern"]), entry["replacement"]) for entry in _REWRITES["contractions"]]
_UNITS = {kind: _REWRITES["numbers"][kind] for kind in ("ones", "tens", "scales")}
_NUMBER_WORD = "|".join(sorted((*_UNITS["ones"], *_UNITS["tens"], *_UNITS["scales"], "a", "an", "and"), key=len, reverse=True))
_NUMBER_RUN = re.compile(rf"\b(?:{_NUMBER_WORD})(?:[\s-]+(?:{_NUMBER_WORD}))*\b")
_SECONDS = rf"(?:{alternatives(lexicon()['time']['units']['seconds'])})"
_MINUTES = rf"(?:{alternatives(lexicon()['time']['units']['minutes'])})"
_DURATION = re.compile(rf"\b(\d+)\s*(?:({_MINUTES})|{_SECONDS})(?![a-z])")
_COORDINATE_WORDS = "(?:" + "|".join(sorted(lexicon()["coordinate_words"], key=len, reverse=True)) + ")"
_CELL_PREPOSITIONS = "|".join(re.escape(w) for w in lexicon()["cell_prepositions"]["words"])
_MOTION = "|".join(re.escape(v) for v in sorted(lexicon()["motion_verbs"], key=len, reverse=True))
# Each pattern captures (prefix, x, y); the match becomes "prefix(x,y)".
_COORDINATES = [
    re.compile(r"()[(\[]\s*(?:x\s*=\s*)?(\d+)\s*[,;]?\s*(?:y\s*=\s*)?(\d+)\s*[)\]]"),  # (7, 4)  [7,4]  (x=7, y=4)
    re.compile(r"()\bx\s*=\s*(\d+)\s*,?\s*(?:and\s+)?y\s*=\s*(\d+)\b"),  # x=7, y=4
    # x 7 y 4, x-coordinate 7 and y-coordinate 4, column 7, row 4
    re.compile(r"()\bx(?:[- ]coordinate)?\s+(?:of\s+)?(\d+)\s*,?\s*(?:and\s+)?(?:an?\s+)?y(?:[- ]coordinate)?\s+(?:of\s+)?(\d+)\b"),
    re.compile(r"()\bcolumn\s+(\d+)\s*,?\s*(?:and\s+)?row\s+(\d+)\b"),
    re.compile(rf"(\b{_COORDINATE_WORDS}\s+)(\d+)\s*(?:,\s*|\s+and\s+|\s+)(\d+)\b"),  # location 7 4
    re.compile(r"()(?<![(\d])\b(\d+)\s*,\s*(\d+)\b(?![)\d]|\s*seconds)"),  # 7,4
    # a bare "7 4" after a motion verb, or a preposition of place ("at 3 1")
    re.compile(rf"(\b(?:{_MOTION})(?: to| towards| over to)? )(\d) (\d)\b"),
    re.compile(rf"(\b(?:{_CELL_PREPOSITIONS}) )(\d) (\d)\b(?! seconds)"),
]

_ROW_COLUMN = re.compile(r"\brow\s+(\d+)\s*,?\s*(?:and\s+)?column\s+(\d+)\b")

_LETTER = lexicon()["letter"]
# a line of its own that greets: the greeting and at most three words ("Good morning Robbie,")
# (ended by a comma or the like, or with names in capitals alone after it: "hey go to the hall" is a task)
_GREETING_LINE = re.compile(rf"(?i:{alternatives(_LETTER['salutations'])})(?:(?:[ \t]+[\w.'-]+){{0,3}}[ \t]*[,:!]"
                            rf"|(?:[ \t]+[A-Z][\w.'-]*){{0,3}}[ \t]*[.]?)")
# a line of its own that signs off ("Kind regards,"): it and every line after it
_SIGN_OFF_LINE = re.compile(rf"(?i:{alternatives(_LETTER['valedictions'])})[ \t]*[,:!.]?")
# a sign-off after the last sentence, with the name after it in capitals ("... Many thanks, Margaret")
_SIGN_OFF = re.compile(rf"(?<=[.!?])\s+(?i:{alternatives(_LETTER['valedictions'])})[,:!.]?(?:\s+[A-Z][\w.'-]*,?){{1,5}}\s*$")
_DEAR = re.compile(r"^\s*(?i:dear)(?:\s+[A-Z][\w.'-]*){1,3}\s*[,:!]")  # "Dear Robbie, please ..."


def _without_letter(sentence: str) -> str:
    """The sentence without a letter's greeting and sign-off (see the lexicon's ``letter``):
    a line of its own that greets or signs off, and what follows the sign-off; in one line,
    "Dear Robbie," before the task and a sign-off with a name after the last sentence."""
    lines = [line.strip() for line in sentence.split("\n")]
    if len(lines) > 1:
        if _GREETING_LINE.fullmatch(lines[0]):
            lines = lines[1:]
        end = next((n for n, line in enumerate(lines) if n and _SIGN_OFF_LINE.fullmatch(line)), len(lines))
        sentence = "\n".join(lines[:end])
    return _SIGN_OFF.sub("", _DEAR.sub("", sentence))



def _pattern(text: str) -> re.Pattern:
    """A rewrite's pattern with its <<NAME>> fragments filled in."""
    for name, fragment in _REWRITES["fragments"].items():
        text = text.replace(f"<<{name}>>", fragment)
    return re.compile(text)


# Ways of saying a thing that later stages read in one form, in the order they apply
# (each entry of data/rewrites.json says why, with examples).
_PHRASINGS = [(_pattern(entry["pattern"]), entry["replacement"]) for entry in _REWRITES["phrasings"]]
# each as a trace names it: its place in the file and the first thing it rewrites
PHRASING_NAMES = [f"phrasing {n} ({entry['examples'][0][0]!r})" for n, entry in enumerate(_REWRITES["phrasings"])]


@dataclass(frozen=True)
class Normalized:
    original: str
    text: str
    corrections: tuple = ()  # spelling.Correction: what was misspelt, in the lower-cased text


Corrector = Callable[[str], tuple[str, tuple]]


class InputError(ValueError):
    """A sentence that cannot be read at all (empty, too long, not text)."""


def normalize(sentence: str, correct: Corrector | None = None, cells: bool = True) -> Normalized:
    """The sentence in one spelling of each thing; ``correct`` (a domain's
    :class:`~dialoguestl.nl.spelling.Speller`) mends misspelt words first. Coordinates are
    read only where the world names ``cells`` by them (elsewhere "landmarks 1, 2 and 3" is a
    list)."""
    if not isinstance(sentence, str):
        raise InputError(f"the task must be text, not {type(sentence).__name__}")
    if not sentence.strip():
        raise InputError("the task is empty")
    if len(sentence) > MAX_LENGTH:
        raise InputError(f"the task is {len(sentence)} characters long; at most {MAX_LENGTH}")
    text = _without_letter(sentence.translate(_QUOTES)).lower()
    watch = watcher("normalize", lambda: {"text": text})
    for pattern, replacement in _CONTRACTIONS:
        text = pattern.sub(replacement, text)
    watch("contractions")
    corrections: tuple = ()
    if correct is not None:
        text, corrections = correct(text)
    watch("spelling")
    for pattern, seconds in _FRACTIONS_OF_A_MINUTE:
        text = pattern.sub(f"{seconds} seconds", text)
    text = _NUMBER_RUN.sub(_number_words, text)
    text = re.sub(r"\b(?:a|one) (minute|min)\b", r"1 \1", text)  # ("in a min")
    text = re.sub(r"\b(next|following|coming) (minute|min)\b", r"\1 1 \2", text)  # ("within the next minute")
    text = _HALVES.sub(lambda m: f"{int(m[1] or m[2]) * 60 + 30} seconds", text)
    text = _DURATION.sub(_duration, text)
    watch("numbers and durations")
    if cells:
        text = _coordinates(text)
    watch("coordinates")
    text = _numbered_steps(text)
    watch("numbered_steps")
    for (pattern, replacement), name in zip(_PHRASINGS, PHRASING_NAMES):
        text = pattern.sub(replacement, text).strip().lstrip(",;: ")  # (nothing before a comma left: ", should ...")
        watch(name)
    text = re.sub(r"\s+([,;.!?])", r"\1", text)
    text = re.sub(r"([!?.;,])\1+", r"\1", text)
    text = re.sub(r"\s+", " ", text).strip(" .!?,;")
    text = _without_echoes(text)
    watch("spacing and echoes")
    if not re.search(r"[a-z]", text):
        raise InputError("the task has no words in it")
    return Normalized(sentence, text, corrections)


# (before "a minute" is read as 1 minute: "a minute and a half" is not "1 minute and a half")
_FRACTIONS_OF_A_MINUTE = [(re.compile(rf"\b(?:{pattern})\b"), seconds) for pattern, seconds in (
    (r"1\.5 minutes?", 90),  # (whole minutes and a half: _HALVES)
    (r"(?<!and )(?<!and a )(?:a |one )?half (?:of )?(?:a |one )?min(?:ute)?", 30),  # (not "one and a half minutes")
    (r"three quarters of a min(?:ute)?", 45),
    (r"(?:a |one )?quarter (?:of )?(?:a |one )?min(?:ute)?", 15),
)]


# minutes and a half, said either way round ("two and a half minutes", "2 minutes and a half",
# "two minute and half"), once the numbers are digits
_HALVES = re.compile(rf"\b(?:(\d+) and (?:a )?half (?:of )?(?:a |1 )?{_MINUTES}|(\d+) {_MINUTES} and (?:a )?half)\b")

_DETERMINER = r"\b(?:that|this|any|each|every|the|which|whichever|whatever|no|only|just|another|other|either)"
_PRONOUN_ONE = re.compile(rf"{_DETERMINER} $")
# "the purple one", "that big green one": a determiner and a word or two that are not numbers
_DESCRIBED_ONE = re.compile(rf"{_DETERMINER} (?:[a-z]+(?:-[a-z]+)? ){{1,2}}$")
_A_UNIT_NEXT = re.compile(rf"\s*(?:\d|{_SECONDS}\b|{_MINUTES}\b|more\b|(?:or|to) (?:\d|[a-z]+ (?:{_SECONDS}|{_MINUTES})\b))")


# "go to one corner": a word after it that no number or unit begins: one of those things (a determiner;
# not a word for anything at all: "one thing of these", "at least one thing": how many)
_A_THING_NEXT = re.compile(r" (?!(?:and|or|to|by|more|less|at|in|for|then|after|before|sec|things?|objects?)\b)[a-z]{3,}")


_FIRST_STEP = re.compile(r"(?:^|(?<=: ))(?:step 1[.):]?|1(?:[.):]| -))\s+")


def _numbered_steps(text: str) -> str:
    """"1) open the box 2) take the key": a list's steps typed on one line. When the sentence
    (or what follows a colon) opens with step 1, its number goes, and each next number in
    turn (2, then 3, ...) ends the step before."""
    first = _FIRST_STEP.search(text)
    if first is None:
        return text
    text, number = text[: first.start()] + text[first.end():], 2
    while match := re.search(rf"(?<=[^\s.;,])(?<!\bstep) (?:step {number}[.):]?|{number}(?:[.):]| -))\s+", text):
        text = f"{text[:match.start()]}. {text[match.end():]}"
        number += 1
    return text


def _number_words(match: re.Match) -> str:
    """Number words as digits; "seven four" is two numbers, "twenty one" one. A lone "one"
    that stands for a thing ("one of these", "that one") stays a word."""
    first, *rest = re.split(r"[\s-]+", match.group(0))
    lone = first == "one" and all(word in ("a", "an", "and") for word in rest)  # "the red one and ..."
    one_end = match.start() + 3
    if lone and (match.string.startswith(" of", one_end) or _PRONOUN_ONE.search(match.string, 0, match.start())
                 or (_DESCRIBED_ONE.search(match.string, 0, match.start()) or _A_THING_NEXT.match(match.string, one_end))
                 and not _A_UNIT_NEXT.match(match.string, one_end)):
        return match.group(0)
    out: list[str] = []
    total = current = None
    last = None  # kind of the last number word: ones, tens, scales

    def flush() -> None:
        nonlocal total, current
        if current is not None or total is not None:
            out.append(str((total or 0) + (current or 0)))
        total = current = None

    for word in re.split(r"[\s-]+", match.group(0)):
        if word in ("a", "an"):
            flush()
            out.append(word)
            last = None
        elif word == "and":
            if last == "scales":
                continue  # "one hundred and five"
            flush()
            out.append(word)
            last = None
        elif word in _UNITS["ones"]:
            if last == "ones" or (last == "tens" and current % 10):
                flush()
            current = (current or 0) + _UNITS["ones"][word]
            last = "ones" if last != "tens" else "ones"
        elif word in _UNITS["tens"]:
            if last in ("ones", "tens") and current is not None and current % 100:
                flush()
            current = (current or 0) + _UNITS["tens"][word]
            last = "tens"
        else:  # a scale
            if out and out[-1] in ("a", "an") and current is None and total is None:
                out.pop()
            scale = _UNITS["scales"][word]
            current = (current or 1) * scale
            if scale == 1000:
                total, current = (total or 0) + current, None
            last = "scales"
    flush()
    return " ".join(out)


ECHO_WORDS = 3  # the most words a speaker says again for emphasis


def _without_echoes(text: str) -> str:
    """Words said again for emphasis, set off on their own: "it stays open, open, until
    ...", "plug in, plug in!", "10 seconds, 10!" (at most ECHO_WORDS, all of them in the
    part just before)."""
    parts = re.split(r"([,!?.;])(?![^(]*\))", text)  # (not the comma of a cell, "(7,4)")
    kept = [parts[0]]
    for mark, part in zip(parts[1::2], parts[2::2]):
        words, before = part.split(), kept[-1].split()
        if mark in ",!" and 0 < len(words) <= ECHO_WORDS and set(words) <= set(before):
            continue
        kept += [mark, part]
    return "".join(kept).strip(" .!?,;")


def _duration(match: re.Match) -> str:
    amount = int(match.group(1))
    seconds = amount * 60 if match.group(2) else amount
    return f"{seconds} seconds"


def _coordinates(text: str) -> str:
    text = _ROW_COLUMN.sub(lambda m: f"({int(m.group(2))},{int(m.group(1))})", text)  # row 4, column 7: (7,4)
    for pattern in _COORDINATES:
        text = pattern.sub(lambda m: f"{m.group(1)}({int(m.group(2))},{int(m.group(3))})", text)
    return text
