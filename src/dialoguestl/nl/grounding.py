"""Stage 3: ground a clause's words in the domain: which values it mentions (items by
colour and shape words, cells by coordinates), which of the domain's places it names
("the chair": where the chair stands), and the text with the value mentions masked by
their type, which is what the atom classifier reads."""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from functools import cached_property

from spacy.lang.en.stop_words import STOP_WORDS

from dialoguestl.domain import Domain
from dialoguestl.nl.lexicon import lexicon

_WORDS = "|".join(sorted(lexicon()["coordinate_words"], key=len, reverse=True))
_CELL = re.compile(rf"(?:\b(?:the |a )?(?:{_WORDS}) )?\(\s*(\d+)\s*,\s*(\d+)\s*\)")
_DETERMINERS = lexicon()["determiners"]
_ORDINALS = lexicon()["ordinals"]["words"]
_NUMBER_WORDS = frozenset(lexicon()["ordinals"]["number_words"])
_NUMBER_SOUNDS = lexicon()["ordinals"]["sound_alikes"]  # "floor too": floor 2, as dictated
_LEADING_SOUNDS = lexicon()["ordinals"]["sound_alikes_leading"]  # ("floor to": floor 2 only at a phrase's end)
_QUALIFYING = frozenset(lexicon()["qualifying_prepositions"]["words"])
_EVERY = frozenset(lexicon()["ordinals"]["every"])
_ON_THE_WAY = frozenset(lexicon()["qualifying_prepositions"]["on_the_way"])
_BETWEEN = _QUALIFYING | _ON_THE_WAY
# a number right after a word of a deadline ("in 30 and ..."), and the word after it, if any
_BARE_DEADLINE = re.compile(r"\b(within|in under|in|under|inside) (\d+)\b(?![.,:]\d)(?= ?([a-z]*))")
_ON_THE_CLOCK = re.compile(r"\b(\d+) on the clock\b")  # ("forty-five on the clock": a deadline)
_AFTER_A_COUNT = frozenset({*lexicon()["time"]["units"]["seconds"], *lexicon()["time"]["units"]["minutes"],
                            *lexicon()["time"]["more"], "hours", "hour", "h", "x", "times", "of", "percent"})
_POSSESSIVE_PRONOUNS = frozenset({"her", "his", "their"})
_PRONOUN_REACH = 8  # tokens back a possessive pronoun's owner may be named
_SPLIT = re.compile(r"(?<=\w)-(?=\w)|(?<=\w)(?='s\b)")


def as_read(name: str) -> str:
    """A name's words as a sentence's are read: "x-ray room" as "x ray room" (the
    normaliser's), "manager's office" as "manager 's office" (the parser's)."""
    return _SPLIT.sub(" ", name)
_GLUED = re.compile(r"^([a-z]+)#?(\d+)$")  # "lm2", "floor#3"
_LISTING = frozenset({"", "and", "or", "then", "them", "to", "and then", "or else"})  # words between listed things
# words a noun phrase begins after ("either the second or third floor": the ordinal begins one)
_OPENING = frozenset({*_DETERMINERS["definite"], "either", "both", "to", "on", "onto", "at", "of", "from", "in", "into"})
_STOP_WORDS = STOP_WORDS  # spaCy's: words that name nothing alone ("it" of "IT room", "the")
_ARTICLES = {*_DETERMINERS["definite"], *_DETERMINERS["indefinite"],
             *(d for kind in ("any", "every") for d in _DETERMINERS[kind] if " " not in d)}


@dataclass(frozen=True)
class Mention:
    """Words naming a value of one parameter type; ``candidates`` fit all of them."""

    type: str
    words: str
    candidates: tuple
    reference: str = "definite"  # "the box"; "indefinite": "a box"; "other": "the other box"; "any": "any box";
    # "every": "both boxes"


@dataclass(frozen=True)
class PlaceMention:
    """Words naming one of the domain's places, at tokens ``[start, end)`` of the clause."""

    words: str
    values: Mapping[str, object]  # parameter type -> value: where the place is
    start: int
    end: int
    names: tuple[str, ...] = ()  # every word the place goes by
    alternatives: tuple[Mapping[str, object], ...] = ()  # "any corner": where each place it may be is


@dataclass(frozen=True)
class Grounded:
    masked: str
    mentions: tuple[Mention, ...]
    cells: tuple[tuple[int, int], ...]
    places: tuple[PlaceMention, ...] = ()
    value_spans: tuple[tuple[int, int], ...] = ()  # tokens of each mention, as ``places``

class Grounder:
    """Finds mentions of a domain's nominal values (those with English words)."""

    def __init__(self, domain: Domain) -> None:
        self.word_values: dict[str, dict[str, set]] = {}  # type -> word -> symbols
        # type -> each name of several words ("cold room", "IT room") -> symbols, the longest first
        self.phrase_values: dict[str, list[tuple[tuple[str, ...], set]]] = {}
        # the one-word names of every thing and every switch: never a part of another's name alone
        whole = {name.lower() for values in domain.values.values() for value in values
                 for name in (value.english, *value.words) if len(as_read(name).split()) == 1}
        whole |= {name.lower() for switch in domain.switches() for name in (switch.english, *switch.words)
                  if len(name.split()) == 1}
        # an acronym that is a stop word ("OR", the operating theatre) names its thing only in
        # capitals, which the language reads before casing is lost (each with the thing's
        # English); in lower case it is the word ("or")
        self.acronyms = {name: english for name, english in domain.capitalised().items()
                         if name.lower() in _STOP_WORDS}
        # a word that only comes before another in the names it is in ("day" of "day room"):
        # alone, it names its thing only where it modifies no word after it (see mention_at)
        self.modifiers: set[str] = set()
        # the words of whose a name is ("mrs patel" of "Mrs Patel's room"): they name the thing
        # only with a word of its names after them ("mrs patel room", "childrens section")
        self.owners: set[str] = set()
        # type -> each name of whose it is: its owner's words, its own ("office"), its things
        self.possessed: dict[str, list[tuple[tuple[str, ...], tuple[str, ...], set]]] = {}
        acronyms = {name.lower() for name in self.acronyms}
        # the one-word names a world file writes for a thing itself (not a word of its English the
        # reader adds, nor a noun all things of its type share): "tape", the tape cartridge's
        alone: dict[str, set] = {}
        for values in domain.values.values():
            for value in values:
                for name in value.written:
                    if len(words := as_read(name).split()) == 1:
                        alone.setdefault(words[0].lower(), set()).add(value.symbol)
        for type_name, values in domain.values.items():
            index: dict[str, set] = {}
            phrases: dict[tuple[str, ...], set] = {}
            parts: dict[str, set] = {}  # the words of names of several words
            heads: set[str] = set()  # the last words of those names
            joined: dict[str, set] = {}  # those names written as one word
            for value in values:
                # the world's reader gives each word of a name of several words as a word of the
                # thing too ("of" of "tray of glasses"): a stop word among them names nothing alone
                # (one the file writes alone does: "the front", the foyer)
                spelt = as_read(value.english).split()
                # (nor one another thing's file writes as its name: "tape" of "tape library", the
                # tape cartridge's)
                derived = {w for w in spelt if w in _STOP_WORDS or alone.get(w.lower(), set()) - {value.symbol}} \
                    if len(spelt) > 1 else set()
                for written in (value.english, *value.words):
                    words = as_read(written).split()
                    if len(words) == 1 and words[0] in derived:
                        continue
                    while len(words) > 1 and words[0] in _ARTICLES:  # "the crate": the crate
                        words = words[1:]
                    name = " ".join(words)
                    if len(words) > 1:
                        phrases.setdefault(tuple(words), set()).add(value.symbol)
                        if "'s" not in words and all(word.isalpha() for word in words):
                            joined.setdefault("".join(words), set()).add(value.symbol)  # "dayroom", as typed
                        hyphened = {piece for word in written.split() if "-" in word for piece in word.split("-")}
                        heads.add(words[-1])
                        if "'s" in words:  # "patel" of "Mrs Patel's room": she is not the room
                            self.owners.update(words[:words.index("'s")])
                        for word in words:
                            if word not in hyphened and word != "'s":  # ("walk" of "walk-in cold room"
                                parts.setdefault(word, set()).add(value.symbol)  # names nothing alone)
                    elif not name.isdigit() and name not in acronyms:
                        index.setdefault(name, set()).add(value.symbol)
            for phrase, symbols in [*phrases.items()]:  # "office of the mayor", "office of records"
                for variant in _of_phrasings(phrase):
                    phrases.setdefault(variant, set(symbols))
                if len(phrase) > 2 and phrase[-2] == "'s":  # "the mayor ... her office"
                    self.possessed.setdefault(type_name, []).append((phrase[:-2], phrase[-1:], symbols))
            # each word of a longer name alone too ("rma" of "rma area"), unless it is another's whole
            # name ("box", the crate, of "parcel box"; "printer", the device, of "printer room") or
            # names nothing alone ("it" of "IT room")
            for word, symbols in parts.items():
                if word not in index and word not in whole and word not in _STOP_WORDS and not word.isdigit():
                    index[word] = symbols
                    if word not in heads:
                        self.modifiers.add(word)
            for word, symbols in joined.items():
                index.setdefault(word, symbols)
            if index:
                self.word_values[type_name] = index
            self.phrase_values[type_name] = sorted(phrases.items(), key=lambda item: -len(item[0]))
        self.order = {type_name: [v.symbol for v in values] for type_name, values in domain.values.items()}
        self.own_names = {" ".join(phrase) for phrases in self.phrase_values.values() for phrase, _ in phrases}
        # numbered values ("floor 2"): the nouns all of a type's values share, and each number's value
        self.numbered: dict[str, dict[int, object]] = {}
        self.number_nouns: dict[str, str] = {}  # noun -> its type
        self.number_noun: dict[str, str] = {}  # type -> the noun its English names use
        for type_name, values in domain.values.items():
            numbers = {v.number: v.symbol for v in values if v.number is not None}
            if not numbers:
                continue
            self.numbered[type_name] = numbers
            shared = set.intersection(*(set(v.words) for v in values))
            for noun in shared:
                self.number_nouns[noun] = type_name
            # "floor" of "floor 1", "charging station" of "charging station 1"
            self.number_noun[type_name] = " ".join(w for w in values[0].english.split() if not w.isdigit())
        self.english = {type_name: {v.symbol: v.english for v in values} for type_name, values in domain.values.items()}
        if self.numbered:  # "the third floor", "floor number 3", "lm3": see name_numbers
            nouns = "|".join(sorted(map(re.escape, self.number_nouns), key=len, reverse=True))
            ordinals = "|".join(sorted(map(re.escape, _ORDINALS), key=len, reverse=True))
            numbers = "|".join(sorted(map(re.escape, _NUMBER_WORDS), key=len, reverse=True))
            leading = "|".join(sorted(map(re.escape, _LEADING_SOUNDS), key=len, reverse=True))
            alikes = "|".join(sorted(map(re.escape, set(_NUMBER_SOUNDS) - set(_LEADING_SOUNDS)), key=len, reverse=True))
            self.number_sounded = re.compile(rf"\b(?P<noun>{nouns}) (?:(?P<alike>{alikes})\b|(?P<leading>{leading})"
                                             rf"(?=$|[,.;:!?]| (?:and|then|or|but)\b))")
            self.numbered_name = re.compile(rf"\b(?:(?:the )?(?P<ordinal>{ordinals}) (?P<noun>{nouns}|one|1)s?\b"
                                            rf"|(?P<named>{nouns})s?(?: (?:{numbers}))? ?#? ?(?P<number>\d+|one)\b)")
        self.untimed = domain.untimed
        # the numbers in things' names ("room 12"): a bare one after "in" is the thing, not seconds
        self.named_numbers = {int(word) for values in domain.values.values() for value in values
                              for name in (value.english, *value.words) for word in name.split() if word.isdigit()}
        self.places = list(domain.places())
        self.place_words: dict[str, set[int]] = {}  # word -> the places it may name
        for number, place in enumerate(self.places):
            for word in {w for phrase in place.words for w in phrase.split()}:
                self.place_words.setdefault(word, set()).add(number)

    def ground(self, text: str) -> Grounded:
        cells = tuple((int(m.group(1)), int(m.group(2))) for m in _CELL.finditer(text))
        text = _CELL.sub(" location ", text)
        tokens = text.split()
        mentions: list[Mention] = []
        spans: list[tuple[int, int]] = []
        out: list[str] = []
        i = 0
        while i < len(tokens):
            found = self.mention_at(tokens, i)
            if found is None:
                out.append(tokens[i])
                i += 1
                continue
            end, mention = found
            before = out[-1] if out else None
            reference = next((kind for kind in ("indefinite", "other") if before in _DETERMINERS[kind]), "definite")
            counted = out[:-1] if out and out[-1].isdigit() else out  # "all 3 landmarks"
            for kind in ("any", "every"):  # "any box", "one of the boxes": whichever; "both boxes": each
                if _said_last(counted, _DETERMINERS[kind]):
                    reference = kind
            mention = replace(mention, reference=reference)
            mentions.append(mention)
            spans.append((i, end))
            if out and out[-1] in _ARTICLES:
                out.pop()
            out.extend(["the", mention.type])
            i = end
        return Grounded(" ".join(out), tuple(mentions), cells, self._places(tokens), tuple(spans))

    def _places(self, tokens: Sequence[str]) -> tuple[PlaceMention, ...]:
        """The runs of words that name exactly one place ("the door", "the green cube"; not
        "the cube": which one?)."""
        found, i = [], 0
        while i < len(tokens):
            end, candidates = i, None
            while end < len(tokens) and _stem(tokens[end], self.place_words) is not None:
                named = self.place_words[_stem(tokens[end], self.place_words)]
                if candidates is not None and not candidates & named:
                    break
                candidates = set(named) if candidates is None else candidates & named
                end += 1
            if candidates and len(candidates) == 1:
                place = self.places[next(iter(candidates))]
                names = tuple(w for phrase in place.words for w in phrase.split())
                found.append(PlaceMention(" ".join(tokens[i:end]), place.values, i, end, names))
            elif candidates and _whichever(tokens[:i]):  # "any corner", "one of the 4 corners", "a corner"
                places = [self.places[n] for n in sorted(candidates)]
                found.append(PlaceMention(" ".join(tokens[i:end]), places[0].values, i, end,
                                          alternatives=tuple(place.values for place in places)))
            i = max(end, i + 1)
        return tuple(found)

    def name_numbers(self, text: str) -> str:
        """Numbered things in one spelling, "the floor 3": "the third floor", "the 3rd floor",
        "floor number 3", "floor #3", "lm3" (a type's other nouns become the one its names
        use), and "the second one" after a numbered thing. So no ordinal reads as an order
        ("first") or a unit ("second")."""
        if not self.numbered:
            return text
        last: list[str] = []

        def spelled(match: re.Match) -> str:
            noun = match["noun"] or match["named"]
            if match["ordinal"] and match[0].removeprefix("the ") in self.own_names:
                last.append(self.number_nouns.get(noun, last[-1] if last else None))
                return match[0]  # the world's own words first ("the first floor", where it is level 2)
            if noun in ("one", "1"):  # ("the 3rd one": its "one" a digit by now)
                if not last:
                    return match[0]
                type_name = last[-1]
            else:
                type_name = self.number_nouns[noun]
            last.append(type_name)
            number = _ORDINALS[match["ordinal"]] if match["ordinal"] else 1 if match["number"] == "one" else int(match["number"])
            before = match.string[: match.start()].split()
            article = "" if before and before[-1] in _ARTICLES else "the "  # (a noun then: "go to the landmark 1")
            return f"{article}{self.number_noun[type_name]} {number}"

        def sounded(match: re.Match) -> str:  # ("on floor to": the floor 2, if there is one)
            number = _NUMBER_SOUNDS[match["alike"] or match["leading"]]
            return f"{match['noun']} {number}" if number in self.numbered[self.number_nouns[match['noun']]] else match[0]

        text = self.number_sounded.sub(sounded, text)
        return self._numbers_listed(self.numbered_name.sub(spelled, text))

    def seconds_said(self, text: str) -> str:
        """In a timed world, a bare number after a word of a deadline, where no thing of the
        world has that number, as seconds: "turn it off in 30 and come to the box office"."""
        if self.untimed:
            return text
        numbers, named = self._counted

        def counted(match: re.Match) -> bool:  # ("in 3 rooms", "in 30 more seconds", "in 12": room 12)
            return int(match[2]) in numbers or match[3] in _AFTER_A_COUNT or bool(match[3]) and \
                _stem(match[3], named) is not None

        text = _ON_THE_CLOCK.sub(lambda m: m[0] if int(m[1]) in numbers else f"within {m[1]} seconds", text)
        return _BARE_DEADLINE.sub(lambda m: m[0] if counted(m) else f"{m[1]} {m[2]} seconds", text)

    @cached_property
    def _counted(self) -> tuple[set[int], dict[str, tuple]]:
        """The numbers things of the world have, and the words that name its things (an index
        for ``_stem``): after "in", a number of either is no time."""
        numbers = {number for values in self.numbered.values() for number in values} | self.named_numbers
        named = {word for index in self.word_values.values() for word in index} | set(self.number_nouns)
        return numbers, dict.fromkeys(named, ())

    def _numbers_listed(self, text: str) -> str:
        """"Landmark 1, 2 and 3", "floor 2 or 3", "landmark 1 then 2": a bare number listed right
        after a numbered thing is another of its kind, if that kind has the number; and "the
        second or third floor", "2nd and 3rd floors": an ordinal that begins a noun phrase,
        listed right before one, is another of its kind too."""
        tokens = self._ordinals_listed(text.split(" "))
        last: tuple[str, int] | None = None  # (the kind of the last numbered thing, the token after it)
        for at, token in enumerate(tokens):
            word = token.strip(",.;:!?")
            for type_name, noun in self.number_noun.items():
                size = len(noun.split())
                if at >= size and " ".join(tokens[at - size:at]) == noun and word.isdigit():
                    last = (type_name, at + 1)
            if last is None or not word.isdigit() or at < last[1]:
                continue
            between = [t.strip(",.;:!?/") for t in tokens[last[1]:at]]
            listed = all(t in _LISTING for t in between) and (between or tokens[at - 1].endswith((",", "/")))
            if listed and int(word) in self.numbered[last[0]]:
                tokens[at] = f"the {self.number_noun[last[0]]} {token}"
                last = (last[0], at + 1)
        return " ".join(tokens)

    def _ordinals_listed(self, tokens: list[str]) -> list[str]:
        for at in range(len(tokens) - 3, -1, -1):
            word = tokens[at].strip(",/")
            if word not in _ORDINALS or at and tokens[at - 1] not in _OPENING and \
                    tokens[at - 1].strip(",/") not in _ORDINALS:  # (listed after another: "first, second")
                continue
            after = at + 1
            while after < len(tokens) and tokens[after].strip(",/") in {"", "and", "or"}:
                after += 1
            if after < len(tokens) and tokens[after] == "the":
                after += 1
            if after == at + 1 and not tokens[at].endswith((",", "/")) or after + 1 >= len(tokens):
                continue  # (nothing listing them: "the first floor 2")
            type_name = self.number_nouns.get(tokens[after])
            if type_name is not None and tokens[after + 1].strip(",.;:!?").isdigit() \
                    and _ORDINALS[word] in self.numbered[type_name]:  # (right to left: "the first, second and")
                tokens[at:at + 1] = [self.number_noun[type_name], f"{_ORDINALS[word]}{tokens[at][len(word):]}"]
        return tokens

    def list_every(self, text: str) -> str:
        """"Visit all 3 landmarks", "every room": each of them, named in a list ("the
        landmark 1, the landmark 2 and the landmark 3"), so each is a task of its own; not
        when a number said is not theirs ("both things", of three)."""
        tokens = text.split(" ")
        clean = [t.strip(",.;:!?") for t in tokens]
        out, i = [], 0
        while i < len(tokens):
            word = clean[i]
            if word not in _EVERY:
                out.append(tokens[i])
                i += 1
                continue
            at = i + 1
            while at < len(tokens) and (tokens[at] in ("the", "of") or tokens[at].isdigit()):
                at += 1
            found = self.mention_at(clean, at) if at < len(tokens) and tokens[i] == word else None
            if found is None or len(found[1].candidates) < 2:
                out.append(tokens[i])
                i += 1
                continue
            end, mention = found
            counted = [int(t) for t in tokens[i + 1: at] if t.isdigit()] or ([2] if word == "both" else [])
            if counted and counted[0] != len(mention.candidates):  # "both things" of three: not these
                out.append(tokens[i])
                i += 1
                continue
            names = [f"the {self.english[mention.type][c]}" for c in mention.candidates]
            listed = ", ".join(names[:-1]) + " and " + names[-1]
            out.append(listed + tokens[end - 1][len(clean[end - 1]):])  # (the punctuation after it)
            i = end
        return " ".join(out)

    def qualify(self, text: str) -> str:
        """"The green room on floor 3": a thing named beside another of another type by a
        preposition of place is where both hold at once, "the green room while on floor 3";
        "the orange room thru the red room": the other is passed on the way, before."""
        tokens = text.split(" ")
        clean = [t.strip(",.;:!?") for t in tokens]
        i = 0
        while i < len(tokens):
            first = self.mention_at(clean, i) if clean[i] else None
            if first is None:
                i += 1
                continue
            end, mention = first
            i = end
            if end + 1 >= len(tokens) or tokens[end - 1] != clean[end - 1] or clean[end] not in _BETWEEN:
                continue  # (nor punctuation between them)
            at = end + 1 + (clean[end + 1] in _ARTICLES)
            second = self.mention_at(clean, at) if at < len(clean) else None
            if second is None:
                continue
            if clean[end] in _ON_THE_WAY:  # "landmark 2 thru the green room"
                tokens[end] = "after going " + tokens[end]
            elif (clean[end] in _QUALIFYING and second[1].type != mention.type and len(mention.candidates) == 1
                  and len(second[1].candidates) == 1):
                tokens[end] = "while " + ("on" if clean[end] == "@" else tokens[end])
        return " ".join(tokens)

    def _numbered(self, tokens: Sequence[str], start: int) -> tuple[int, Mention] | None:
        """A numbered value by its noun and number: "floor 3", "the third floor", "landmark
        number 2", "lm2" (a number no value has is left to the plain words: which one?)."""
        def noun(word: str) -> str | None:
            found = _stem(word, self.number_nouns)
            return self.number_nouns[found] if found is not None else None

        for size in (3, 2):  # a noun of several words: "the charging station 2"
            if start + size < len(tokens) and noun(" ".join(tokens[start:start + size])):
                tokens = [*tokens[:start], " ".join(tokens[start:start + size]), *tokens[start + size:]]
                numbered = self._numbered(tokens, start)
                return None if numbered is None else (numbered[0] + size - 1, numbered[1])

        def found(type_name: str | None, number: int | None, end: int) -> tuple[int, Mention] | None:
            symbol = self.numbered.get(type_name, {}).get(number)
            if symbol is None:
                return None
            return end, Mention(type_name, " ".join(tokens[start:end]), (symbol,))

        word = tokens[start]
        if (glued := _GLUED.match(word)) and noun(glued[1]):
            return found(noun(glued[1]), int(glued[2]), start + 1)
        after = tokens[start + 1] if start + 1 < len(tokens) else ""
        if word in _ORDINALS and noun(after):  # ("3 landmarks" counts them: no number of one)
            return found(noun(after), _ORDINALS[word], start + 2)
        if noun(word):
            end = start + 1
            if end < len(tokens) and tokens[end] in _NUMBER_WORDS:
                end += 1
            if end < len(tokens) and tokens[end].lstrip("#").isdigit():
                return found(noun(word), int(tokens[end].lstrip("#")), end + 1)
            if end < len(tokens) and tokens[end] == "one":  # "floor one" (the other number words are digits by now)
                return found(noun(word), 1, end + 1)
        return None

    def mention_at(self, tokens: Sequence[str], start: int) -> tuple[int, Mention] | None:
        """The mention that starts at token ``start``, if one does, and the token after it: of
        the things of every kind named there, the longest name ("the mail tray", an item,
        not "mail" of the mail room)."""
        numbered = self._numbered(tokens, start) if self.numbered else None
        found, phrased = None, False
        for type_name, index in self.word_values.items():
            end = start
            candidates: set | None = None
            for phrase, symbols in self.phrase_values[type_name]:  # a name of several words, as written
                size = len(phrase)
                if tuple(tokens[start:start + size - 1]) == phrase[:-1] and start + size <= len(tokens) and (
                        tokens[start + size - 1] == phrase[-1] or _stem(tokens[start + size - 1], {phrase[-1]: ()})):
                    candidates, end = set(symbols), start + size
                    break
            if candidates is None and tokens[start] in _POSSESSIVE_PRONOUNS:  # "attend the mayor in her office"
                for owner, head, symbols in self.possessed.get(type_name, ()):
                    if tuple(tokens[start + 1:start + 1 + len(head)]) == head and _said_before(tokens[:start], owner):
                        candidates, end = set(symbols), start + 1 + len(head)
                        break
            while end < len(tokens) and (word := _stem(tokens[end], index)) is not None:
                if candidates is None and (word in self.modifiers or word in self.owners) and \
                        not _continues(tokens, end, index, self.owners) and \
                        (word in self.owners or word != tokens[end] or _modifies(tokens, end, index)):
                    break  # "the day staff", "the mornings", "Mrs Patel had a settled night": no day room,
                    # no newspaper, no room of hers
                symbols = index[word]
                narrowed = set(symbols) if candidates is None else candidates & symbols
                if not narrowed:  # "the green room yellow room": the next one's words begin
                    break
                candidates = narrowed
                end += 1
            if end > start and candidates and (found is None or end > found[0]):
                ordered = tuple(s for s in self.order[type_name] if s in candidates)
                found = end, Mention(type_name, " ".join(tokens[start:end]), ordered)
                phrased = any(tuple(tokens[start:end]) == phrase for phrase, _ in self.phrase_values[type_name])
        if numbered is not None and not (phrased and found[0] >= numbered[0]):
            return numbered  # ("the first floor" as a world names it, where it is level 2: its own words)
        return found


def _of_phrasings(words: tuple[str, ...]) -> tuple[tuple[str, ...], ...]:
    """A name of two words ("records office", "mayor 's office") as people put it with "of",
    as formal and non-native speakers do: "the office of the mayor", "office of records"."""
    if len(words) == 3 and words[1] == "'s":
        owner, head = words[:1], words[2:]
    elif len(words) == 2 and all(w.isalpha() and w not in _STOP_WORDS for w in words):
        owner, head = words[:1], words[1:]
    else:
        return ()
    return (*head, "of", "the", *owner), (*head, "of", *owner)


def _said_before(tokens: Sequence[str], words: tuple[str, ...]) -> bool:
    """Whether ``words`` come, in order, among the last few tokens (the owner a pronoun stands for)."""
    recent = tuple(tokens[-_PRONOUN_REACH:])
    return any(recent[i:i + len(words)] == words for i in range(len(recent) - len(words) + 1))


def _continues(tokens: Sequence[str], at: int, index: Mapping[str, set], owners: frozenset | set = frozenset()) -> bool:
    """Whether a word of a name of the thing the word at ``at`` names comes after it, past the
    words of whose it is (``owners``: "mrs patel room", "childrens section")."""
    symbols = index[_stem(tokens[at], index)]
    for after in tokens[at + 1:]:
        following = _stem(after, index)
        if following is None or not index[following] & symbols:
            return False
        if following not in owners:
            return True
        symbols = symbols & index[following]
    return False


def _modifies(tokens: Sequence[str], at: int, index: Mapping[str, set]) -> bool:
    """Whether the word at ``at`` comes before a word it may be modifying that names nothing
    with it: a word that is no stop word, number or mark ("the day staff arrive"), and no word
    of the same thing's names ("kids area", "area" a word of every room)."""
    after = tokens[at + 1] if at + 1 < len(tokens) else ""
    if after in ("one", "ones"):
        return True  # "the backup one": the thing named before it
    return after.isalpha() and after not in _STOP_WORDS and not _continues(tokens, at, index)


def _whichever(before: Sequence[str]) -> bool:
    """The words before a place's name say any of those it may be will do: "any", "one of the
    (four)", or "a" (a place, unlike a thing to pick up, is anywhere that fits)."""
    words = [w for w in before if not w.isdigit()]
    return bool(words) and (words[-1] in _DETERMINERS["indefinite"] or _said_last(words, _DETERMINERS["any"]))


def _said_last(words: Sequence[str], phrases: Sequence[str]) -> bool:
    """The words end with one of the phrases."""
    return any(list(words[len(words) - len(p.split()):]) == p.split() for p in phrases if len(words) >= len(p.split()))


def _stem(word: str, index: Mapping[str, set]) -> str | None:
    """The index word for ``word``, allowing a plural ("cubes")."""
    if word in index:
        return word
    if word.endswith("s") and word[:-1] in index:
        return word[:-1]
    if word.endswith("es") and word[:-2] in index:
        return word[:-2]
    return None
