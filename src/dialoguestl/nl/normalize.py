"""Stage 1: normalise a sentence so the later stages see one spelling of each thing.

Curly quotes, contractions, casing, numbers in words, coordinates in every common form
and durations with units all come out in one form: coordinates as ``(7,4)``, durations
as ``15 seconds``.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from dialoguestl.nl.lexicon import lexicon

MAX_LENGTH = 500

_QUOTES = str.maketrans({"\u2019": "'", "\u2018": "'", "\u201c": '"', "\u201d": '"', "\u00b4": "'", "`": "'"})
_CONTRACTIONS = [
    (r"\bwon't\b", "will not"),
    (r"\bcan't\b", "can not"),
    (r"\bcannot\b", "can not"),
    (r"\bshan't\b", "shall not"),
    (r"\b(\w+)n't\b", r"\1 not"),
    (r"\b(i|you|we|they)'re\b", r"\1 are"),
    (r"\b(it|that|there|what|he|she)'s\b", r"\1 is"),
    (r"\b(i|you|we|they)'ll\b", r"\1 will"),
    (r"\b(i|you|we|they)'ve\b", r"\1 have"),
    (r"\b(i|you|we|they)'d\b", r"\1 would"),
    (r"\bi'm\b", "i am"),
    (r"\blet's\b", "let us"),
]
_UNITS = {
    "ones": {"zero": 0, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8,
             "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "thirteen": 13, "fourteen": 14, "fifteen": 15,
             "sixteen": 16, "seventeen": 17, "eighteen": 18, "nineteen": 19},
    "tens": {"twenty": 20, "thirty": 30, "forty": 40, "fifty": 50, "sixty": 60, "seventy": 70, "eighty": 80,
             "ninety": 90},
    "scales": {"hundred": 100, "thousand": 1000},
}
_NUMBER_WORD = "|".join(sorted((*_UNITS["ones"], *_UNITS["tens"], *_UNITS["scales"], "a", "an", "and"), key=len, reverse=True))
_NUMBER_RUN = re.compile(rf"\b(?:{_NUMBER_WORD})(?:[\s-]+(?:{_NUMBER_WORD}))*\b")
_SECONDS = r"(?:seconds?|secs?|s|sec\.?|timesteps?|time steps?|steps?)"
_MINUTES = r"(?:minutes?|mins?|m)"
_DURATION = re.compile(rf"\b(\d+)\s*(?:({_MINUTES})|{_SECONDS})(?![a-z])")
_COORDINATE_WORDS = "(?:" + "|".join(sorted(lexicon()["coordinate_words"], key=len, reverse=True)) + ")"
# Each pattern captures (prefix, x, y); the match becomes "prefix(x,y)".
_COORDINATES = [
    re.compile(r"()[(\[]\s*(?:x\s*=\s*)?(\d+)\s*[,;]?\s*(?:y\s*=\s*)?(\d+)\s*[)\]]"),  # (7, 4)  [7,4]  (x=7, y=4)
    re.compile(r"()\bx\s*=\s*(\d+)\s*,?\s*(?:and\s+)?y\s*=\s*(\d+)\b"),  # x=7, y=4
    # x 7 y 4, x-coordinate 7 and y-coordinate 4, column 7, row 4
    re.compile(r"()\bx(?:[- ]coordinate)?\s+(?:of\s+)?(\d+)\s*,?\s*(?:and\s+)?(?:an?\s+)?y(?:[- ]coordinate)?\s+(?:of\s+)?(\d+)\b"),
    re.compile(r"()\bcolumn\s+(\d+)\s*,?\s*(?:and\s+)?row\s+(\d+)\b"),
    re.compile(rf"(\b{_COORDINATE_WORDS}\s+)(\d+)\s*(?:,\s*|\s+and\s+|\s+)(\d+)\b"),  # location 7 4
    re.compile(r"()(?<![(\d])\b(\d+)\s*,\s*(\d+)\b(?![)\d]|\s*seconds)"),  # 7,4
    # a bare "7 4" after a motion verb
    re.compile(r"(\b(?:go|move|walk|head|travel|navigate|drive|run|get|come|proceed|reach)(?: to| towards| over to)? )(\d) (\d)\b"),
]

_ROW_COLUMN = re.compile(r"\brow\s+(\d+)\s*,?\s*(?:and\s+)?column\s+(\d+)\b")

_CHECK = r"^(?:check|look at|inspect|have a look at) ([^:;,]+)[:;,]\s*(if|when|whenever|in case)\b"
_PLEASED = r"(?:great|nice|good|best|ideal|wonderful|helpful|lovely|perfect|awesome)"
# Ways of saying a thing that later stages read in one form, in the order they apply.
_PHRASINGS = [(re.compile(pattern), replacement) for pattern, replacement in (
    (r"\b([a-z]+)[- ]colou?red\b", r"\1"),  # "the blue-colored block"
    # "Choose between A and B": a choice.
    (r"\b(?:choose|pick|decide|select) (?:between|one of) (.+?) and ", r"\1 or "),
    # "Oven on? Turn it off": a question followed by an order is a condition, unless the
    # question is itself the request ("could you shut the window? thanks").
    (r"^(?!(?:can|could|would|will|shall|may|do|did|what|where|when|which|who|how|why|is there)\b)"
     r"([^?]*[a-z][^?]*)\?\s*(?=[a-z(])", r"if \1, "),
    # "Check the oven: if it is hot, ...": the check is the condition itself.
    (_CHECK + r" (?:it|they)\b", r"\2 \1"),
    (_CHECK, r"\2"),
    # "It would be great if you could ...", "I would appreciate it if you ...", "I was
    # wondering if you could ...", "if you could ..., that would be great": a polite
    # request, not a condition.
    (rf"\b(?:it would be (?:really |very )?{_PLEASED}|i would (?:really )?(?:appreciate it|be grateful|love it"
     r"|like it|be happy|prefer it)|it would help(?: me)?)(?: a lot)? if you(?: could| would| can| were to)?\b", ""),
    (r"\bi (?:was wondering|wonder|am wondering) (?:if|whether) you (?:could|would|can)\b", ""),
    (rf"^if you (?:could|would|can) (.+?),? (?:that|it) would be (?:really |very )?(?:{_PLEASED}|appreciated)$", r"\1"),
    # "If possible, ...", "..., if you do not mind": permission, not a condition.
    (r"(?:^|(?<=[,;] ))(?:if (?:at all )?possible|if you can|if you could|if you do not mind|if you would"
     r"|if you please|if that is (?:ok|okay|alright|all right|fine)|if it is not too much trouble)(?:,\s*|$)", ""),
    (r"\b(if|when|whenever) you happen to\b", r"\1 you"),
    (r"\b(?:why do not you|why not|how about you|how about)\b", ""),  # a suggestion
    # "..., otherwise it should pick up the box": "it" is the one who acts, not a thing
    # (unlike "it should be shut").
    (r"\bit (should|must|will|can|could|would|needs to|has to|ought to) (?!be\b|get\b|stay\b|remain\b)", r"\1 "),
    # "Check whether the oven is hot, and if so turn it off": "if so" points back to the check.
    (r"^(?:check|see|find out|look)((?: within \d+ seconds)?) (?:whether|if) ([^,;]+?),? (?:and |but )?if so\b,?",
     r"\1 if \2,"),
    # "Do not open the oven without turning it off first": turning it off comes before.
    (r"^((?:do not|never|you must not|you should not|you can not)\b[^,;]*?) without (\w+ing\b[^,;]*?)(?: first)?$",
     r"\1 before \2"),
    # "The oven, if hot, should be turned off": the condition's subject is the thing named.
    (r"^((?:the|a|an) [a-z]+(?: [a-z]+)?), (if|when|once) ([a-z]+), ", r"\2 \1 is \3, \1 "),
    # "Should the oven be hot, turn it off": a condition by inversion, as "if".
    (r"^(?:and |but )?should (?=(?:the|a|an|there|it|you|your)\b[^,;]*[,;])", "if "),
)]


@dataclass(frozen=True)
class Normalized:
    original: str
    text: str
    corrections: tuple = ()  # spelling.Correction: what was misspelt, in the lower-cased text


Corrector = Callable[[str], tuple[str, tuple]]


class InputError(ValueError):
    """A sentence that cannot be read at all (empty, too long, not text)."""


def normalize(sentence: str, correct: Corrector | None = None) -> Normalized:
    """The sentence in one spelling of each thing; ``correct`` (a domain's
    :class:`~dialoguestl.nl.spelling.Speller`) mends misspelt words first."""
    if not isinstance(sentence, str):
        raise InputError(f"the task must be text, not {type(sentence).__name__}")
    if not sentence.strip():
        raise InputError("the task is empty")
    if len(sentence) > MAX_LENGTH:
        raise InputError(f"the task is {len(sentence)} characters long; at most {MAX_LENGTH}")
    text = sentence.translate(_QUOTES).lower()
    for pattern, replacement in _CONTRACTIONS:
        text = re.sub(pattern, replacement, text)
    corrections: tuple = ()
    if correct is not None:
        text, corrections = correct(text)
    text = _NUMBER_RUN.sub(_number_words, text)
    text = re.sub(r"\b(?:a|one) minute\b", "1 minute", text)
    text = re.sub(r"\b(?:half a minute|half minute)\b", "30 seconds", text)
    text = _DURATION.sub(_duration, text)
    text = _coordinates(text)
    for pattern, replacement in _PHRASINGS:
        text = pattern.sub(replacement, text).strip()
    text = re.sub(r"\s+([,;.!?])", r"\1", text)
    text = re.sub(r"([!?.;,])\1+", r"\1", text)
    text = re.sub(r"\s+", " ", text).strip(" .!?,;")
    if not re.search(r"[a-z]", text):
        raise InputError("the task has no words in it")
    return Normalized(sentence, text, corrections)


_PRONOUN_ONE = re.compile(r"(?:\b(?:that|this|any|each|every|the|which|no|only|just|another|other|either|either) )$")


def _number_words(match: re.Match) -> str:
    """Number words as digits; "seven four" is two numbers, "twenty one" one. A lone "one"
    that stands for a thing ("one of these", "that one") stays a word."""
    if match.group(0) == "one" and (match.string.startswith(" of", match.end()) or
                                    _PRONOUN_ONE.search(match.string, 0, match.start())):
        return "one"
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


def _duration(match: re.Match) -> str:
    amount = int(match.group(1))
    seconds = amount * 60 if match.group(2) else amount
    return f"{seconds} seconds"


def _coordinates(text: str) -> str:
    text = _ROW_COLUMN.sub(lambda m: f"({int(m.group(2))},{int(m.group(1))})", text)  # row 4, column 7: (7,4)
    for pattern in _COORDINATES:
        text = pattern.sub(lambda m: f"{m.group(1)}({int(m.group(2))},{int(m.group(3))})", text)
    return text
