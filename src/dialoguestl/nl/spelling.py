"""Spelling: misspelt words corrected against what the language layer knows.

The known words are the domain's (its training phrases and the names of its things) and
the lexicon's; English is symspellpy's frequency dictionary of 82,765 words. A word is
corrected when it is neither known nor English ("teh", "lmap", "opne", "kye"): to the
known word nearest in edit distance (symspellpy's SymSpell; at most 1 edit for words of
3 to 5 letters, 2 for longer ones, none for shorter), the tie broken by the words around
it (how often each reading stands next to them, or one word from them, in the known
phrases) and then by how common the word is in English; an English word a thousand times
rarer than a known word one edit away is taken for a slip of it ("wile"), or, if it is
uncommon, twenty times rarer where the known word fits the words around it ("the dor is
open"; not "yours"). Any other real English word is corrected only where its pair with
the word before is unknown and a known word one slip away makes a known pair with one of
the two words before: a dropped double letter or two letters swapped in a word of three
or more ("turn of the fire", "turn it of" -> "off"; not "no" -> "on"). An English word
the known phrases never use, beside neither of its neighbours and not among the commonest
words, is taken for the one word of a thing's name an edit away that stands beside one of
them (an autocorrected "switch the lamb on"; not "i would hate to"). A word split in two
is joined where the known phrases have it as one ("with in"); a word that sounds like
another (the lexicon's ``sound_alikes``: "go too the door") is read as the one that
stands beside more of its neighbours in the known phrases. Informal spellings ("pls",
"u") come from the lexicon's table, not from edit distance.
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass
from functools import cache
from importlib import resources

WORD = re.compile(r"[a-z][a-z0-9]*")  # "b4" is a word (an informal one), "x3" is left alone
# Inflections a dictionary may leave out: (suffix, a letter the stem may have lost with it).
SUFFIXES = (("ing", "e"), ("ed", "e"), ("es", ""), ("s", ""), ("ly", ""))
RARE = 1000  # an English word this many times rarer than a known word one edit away is taken for a slip
RARE_IN_CONTEXT = 20  # ... or this many times, where the known word fits the words around it,
UNCOMMON = 5_000_000  # for a word counted fewer times than this in the frequency list ("dor", not "yours")
IN_PLACE_COMMON = 25_000_000  # an English word this common is meant as typed, whatever its neighbours ("five")


@dataclass(frozen=True)
class Correction:
    start: int  # character offsets in the text that was corrected
    end: int
    typed: str
    meant: str


def _stems(word: str) -> set[str]:
    """The word and what it is with an inflection's suffix taken off ("bottled": "bottl", "bottle")."""
    stems = {word}
    for suffix, restore in SUFFIXES:
        if word.endswith(suffix) and len(word) - len(suffix) >= 3:
            stems |= {word[: -len(suffix)], word[: -len(suffix)] + restore}
    return stems


def _forms_of_one(a: str, b: str) -> bool:
    """Whether two words are forms of one word ("your", "yours"; "bottled", "bottles"): an
    English word typed is no slip for another form of itself (but for its plural, a name's:
    "hall light")."""
    return bool(_stems(a) & _stems(b))


def _plural(a: str, b: str) -> bool:
    """Whether one word is the other with an "s" ("light", the hall "lights")."""
    return a + "s" == b or b + "s" == a


def _slip_kind(typed: str, meant: str) -> int:
    """2 if two letters of ``meant`` were swapped, 1 if one was dropped, else 0."""
    if sorted(typed) == sorted(meant):
        return 2
    letters = iter(meant)
    return int(len(meant) == len(typed) + 1 and all(letter in letters for letter in typed))


@cache
def english() -> dict[str, int]:
    """symspellpy's English word frequencies."""
    counts = {}
    with resources.files("symspellpy").joinpath("frequency_dictionary_en_82_765.txt").open() as lines:
        for line in lines:
            word, count = line.split()
            counts[word] = int(count)
    return counts


class Speller:
    def __init__(self, phrases: Iterable[str], informal: dict[str, str],
                 sound_alikes: dict[str, list[str]] | None = None, names: Iterable[str] = (),
                 nouns: Iterable[str] = ()) -> None:
        from symspellpy import SymSpell

        self.informal = informal
        self.sound_alikes = sound_alikes or {}
        self.names = frozenset(names)  # the words naming the domain's things (an autocorrected word stood for one)
        self.world = self.names | frozenset(nouns)  # and the nouns it is spoken of by ("floor", "landmark")
        self.english = english()
        self.pairs: Counter[tuple[str, str]] = Counter()
        self.skips: Counter[tuple[str, str]] = Counter()  # a word and the one after the next
        self.known: Counter[str] = Counter()
        for phrase in phrases:
            words = WORD.findall(phrase.lower())
            self.known.update(words)
            self.pairs.update(zip(words, words[1:]))
            self.skips.update(zip(words, words[2:]))
        self.symspell = SymSpell(max_dictionary_edit_distance=2, prefix_length=7)
        for word in self.known:
            if len(word) >= 3:
                self.symspell.create_dictionary_entry(word, self.english.get(word, 1))

    def correct(self, text: str) -> tuple[str, tuple[Correction, ...]]:
        """The text with its misspellings corrected, and what was corrected where."""
        words = list(WORD.finditer(text))
        meant: list[str | None] = [m.group(0) for m in words]
        joined = self._joined(text, words)
        for i in joined:
            meant[i], meant[i + 1] = words[i].group(0) + words[i + 1].group(0), None
        for _ in range(2):  # the second time, each choice sees its neighbours mended ("opne teh box")
            for i, match in enumerate(words):
                word = match.group(0)
                if i in joined or meant[i] is None or word in self.names:
                    continue  # (the name of one of the world's things is meant as typed: "ward" is no slip)
                before = next((w.split()[-1] for w in reversed(meant[:i]) if w is not None), None)
                after = meant[i + 1] if i + 1 < len(meant) else None
                if word in self.sound_alikes and before in self.names and after in self.names:
                    continue  # between two of the world's names ("the lights of meeting room"): as typed
                if word in self.sound_alikes and (alike := self._sound_alike(word, before, after)):
                    meant[i] = alike
                elif word in self.informal:
                    meant[i] = self.informal[word]
                elif not word.isalpha():
                    continue
                elif word not in self.known and not self._english(word):
                    meant[i] = self._nearest(word, before, after) or word
                elif word not in self.known and word in self.english:
                    meant[i] = (self._nearest(word, before, after, rarer_than=self.english[word])
                                or self._in_place_of(word, before, after) or word)
                elif before is not None and self.pairs and (before, word) not in self.pairs:
                    meant[i] = self._slip(word, [w for w in meant[max(0, i - 2): i]]) or word
        corrections = tuple(
            Correction(m.start(), words[i + 1].end(), text[m.start() : words[i + 1].end()], w) if i in joined
            else Correction(m.start(), m.end(), m.group(0), w)
            for i, (m, w) in enumerate(zip(words, meant)) if w is not None and w != m.group(0))
        for c in reversed(corrections):
            text = text[: c.start] + c.meant + text[c.end:]
        return text, corrections

    def _joined(self, text: str, words: list[re.Match]) -> set[int]:
        """Where a word is split in two ("with in", "other wise"): two words a space apart
        that the known phrases never have side by side, but do have as one word."""
        joined: set[int] = set()
        for i, (a, b) in enumerate(zip(words, words[1:])):
            first, second = a.group(0), b.group(0)
            if (i - 1 not in joined and text[a.end() : b.start()] == " " and first.isalpha() and second.isalpha()
                    and len(first) >= 2 and len(second) >= 2 and self.known[first + second]
                    and not self.pairs[(first, second)] and not {first, second} & self.names):  # ("to ward")
                joined.add(i)
        return joined

    def _in_place_of(self, word: str, before: str | None, after: str | None) -> str | None:
        """An English word the known phrases never use, beside neither of its neighbours,
        typed (or autocorrected) for a word of a thing's name one edit away that the known
        phrases have beside one of them ("switch the lamb on", "plug into the charter"):
        that word, if only one fits."""
        from symspellpy import Verbosity

        if len(word) < 3 or self.english[word] >= IN_PLACE_COMMON or self.pairs[(before, word)] \
                or self.pairs[(word, after)]:
            return None
        found = {c.term for c in self.symspell.lookup(word, Verbosity.ALL, max_edit_distance=1) if c.distance == 1
                 and not _forms_of_one(c.term, word)}  # not another form of it ("yours", "your"; "bottled", "bottles")
        fitting = [w for w in found if w in self.names and (self.pairs[(before, w)] or self.pairs[(w, after)])]
        return fitting[0] if len(fitting) == 1 else None

    def _sound_alike(self, word: str, before: str | None, after: str | None) -> str | None:
        """A word that sounds like ``word`` (the lexicon's table: "too" and "to", "witch" and
        "which") where it stands next to more of the words around it in the known phrases
        than ``word`` does ("its of": "it is off"); for a word the known phrases never use,
        a one-word sound-alike they do."""

        def sides(alike: str) -> int:  # how many of its neighbours it is known beside
            parts = alike.split()
            first, last = parts[0], parts[-1]
            nexts = [after, *self.sound_alikes.get(after, [])] if len(parts) > 1 else [after]  # "its of": "it is off"
            return (self.pairs[(before, first)] > 0) + any(self.pairs[(last, n)] > 0 for n in nexts)

        own = sides(word)
        best = max(self.sound_alikes[word], key=sides)
        if sides(best) > own and (" " not in best or sides(best) == 2 or after is None):
            return best
        if not self.known[word]:
            return next((w for w in self.sound_alikes[word] if " " not in w and self.known[w]), None)
        return None

    def _english(self, word: str) -> bool:
        """An English word, or an inflection of one the dictionary lacks ("colored")."""
        return any(stem in self.english for stem in _stems(word))

    def _nearest(self, word: str, before: str | None, after: str | None, rarer_than: int | None = None) -> str | None:
        """The known word nearest to ``word``; for an English word as common as ``rarer_than``,
        one edit away and RARE times commoner in English ("wile" for "while"), or
        RARE_IN_CONTEXT times where it fits the words around ("the dor is open": "door")."""
        from symspellpy import Verbosity

        if len(word) < 3:
            return None
        distance = 1 if len(word) <= 5 or rarer_than is not None else 2
        found = self.symspell.lookup(word, Verbosity.CLOSEST, max_edit_distance=distance)
        if rarer_than is not None:  # an English word: only for a much commoner one, more so out of context,
            found = [c for c in found if c.distance > 0 and (not _forms_of_one(c.term, word) or _plural(c.term, word)) and (  # or the world's ("light": the hall lights), not
                     self._world_slip(word, c.term) and (rarer_than < IN_PLACE_COMMON or c.term.startswith(word)) or
                     # inside a word this common ("had": no hand)
                     self.english.get(c.term, 0) >= rarer_than * (
                         RARE_IN_CONTEXT if rarer_than < UNCOMMON and self._context(before, c.term, after) else RARE))]
        if not found:
            return None

        def fit(candidate) -> tuple:  # a slip of one of the world's words first ("flor 2": "floor", not "for"),
            # then next to the words around, then one word from them, then the likelier slip: two letters
            # swapped, a letter dropped ("wile": "while", not "will")
            beside = self.pairs[(before, candidate.term)] + self.pairs[(candidate.term, after)]
            near = self._context(before, candidate.term, after)
            return (self._world_slip(word, candidate.term), beside > 0, near > 0, _slip_kind(word, candidate.term),
                    beside, near, candidate.count)

        return max(found, key=fit).term

    def _world_slip(self, typed: str, meant: str) -> bool:
        """Whether ``typed`` is one of the world's words with a letter dropped or two swapped:
        people say what the world has ("flor", "lanmark", "rom")."""
        return meant in self.world and _slip_kind(typed, meant) > 0

    def _context(self, before: str | None, word: str, after: str | None) -> int:
        """How often ``word`` follows ``before`` and precedes ``after`` in the known phrases,
        next to each other or with one word between ("opne door": "open the door")."""
        return self.pairs[(before, word)] + self.pairs[(word, after)] + self.skips[(before, word)] + self.skips[(word, after)]

    def _slip(self, word: str, before: list[str]) -> str | None:
        """The one known word a slip from ``word`` that makes a known pair with one of the
        (up to two) words ``before`` it ("turn it of": "turn ... off")."""
        slips = {word[:i] + word[i] + word[i:] for i in range(len(word))}  # a letter doubled
        if len(word) > 2:  # two swapped (of two letters, both readings are words: "no", "on")
            slips |= {word[:i] + word[i + 1] + word[i] + word[i + 2:] for i in range(len(word) - 1)}
        fitting = [w for w in slips if w != word and w in self.known and any(self.pairs[(b, w)] for b in before)]
        return fitting[0] if len(fitting) == 1 else None
