"""Readings of a sentence built from what it names: each mention of a thing of the world
(a room, a floor, a landmark, an item) gets a role (a step to reach, a place to avoid,
where the robot starts, ...), each two steps said one after the other a link (then, after,
or, at once, in any order), and roles and links compose into a formula. Every mention
ends up in the formula or is set aside with its role saying why (where the robot starts,
not part of the task), so no reading drops a thing silently.

The stages, each a function from one immutable record to the next:

    lift:     sentence -> Lifted (its words, the mentions in them with their atoms, the times said)
    score:    Lifted -> each mention's role and each link's probabilities (:mod:`nl.scorer`)
    compose:  Lifted + roles + links -> Formula (a shape: every bound open)
    time:     Formula + Lifted -> the seconds said for each bound (:func:`said_times`; timed worlds)

A sentence is read this way where every thing it names stands for one atom (a room for
"the robot is in it"; a device's state, by the words beside it), as in the world files'
rooms, floors, landmarks, items and devices. The reverse,
:func:`labels`, finds the roles and links of a sentence whose formula is known: what the
scorer is trained on.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import cached_property
from enum import Enum

from spacy.lang.en.stop_words import STOP_WORDS

from dialoguestl.domain import Domain, Switch
from dialoguestl.nl.grounding import Grounder, as_read
from dialoguestl.nl.lexicon import lexicon, no_time_limit, time_phrases
from dialoguestl.stl import INF, Always, And, Atom, Eventually, Formula, Not, Or, Param, Until, canonical
from dialoguestl.stl.ast import UNBOUNDED, children, map_children, preorder


class Role(str, Enum):
    """What a mention is to the task."""

    STEP = "step"  # to be reached, in its place among the steps
    STAY = "stay"  # reached, then kept ("go to yellow and stay there")
    EXCEPT = "except"  # any other thing of its kind is a step ("any room except green")
    AVOID = "avoid"  # never ("without going through blue")
    KEEP = "keep"  # kept throughout ("stay on floor 2 the whole time")
    OFF_UNTIL = "off until"  # kept away from until the next step ("avoid red until blue")
    IN_UNTIL = "in until"  # kept in until the next step ("stay in blue until red")
    START = "start"  # where the robot starts ("from the blue room"): set aside
    PLACE = "place"  # where the thing named before it is ("the blinds in the office"): set aside
    NONE = "none"  # not part of the task: set aside


STEPS = (Role.STEP, Role.STAY, Role.EXCEPT)  # the roles linked to the step said before
_WORDS = lexicon()["reading"]  # (each list's use: the lexicon's "reading" entry)
START_WORDS = frozenset(_WORDS["start"])
RETURN_WORDS = frozenset(_WORDS["return"])
PLACE_WORDS = frozenset(_WORDS["place"])
AGAIN = frozenset(_WORDS["again"])
CLAUSE_ENDS = frozenset(_WORDS["clause_ends"])
LISTING = frozenset(_WORDS["listing"])
PRONOUNS = frozenset(_WORDS["pronouns"])
_DENIED = frozenset({"not", "the", "a", "an", ","})  # the words before a thing taken back, said again: "no, not the deli"
_ENTERING = {key: frozenset(words) for key, words in _WORDS["entering"].items() if key != "about"}
_DELIVERY = {key: frozenset(words) for key, words in _WORDS["delivery"].items() if key != "about"}
_WAY = {key: frozenset(words) if key != "starting" else words for key, words in _WORDS["way"].items() if key != "about"}
_NEEDING = tuple(tuple(phrase.split()) for phrase in _DELIVERY["needing"])
_ORDERING = tuple(tuple(phrase.split()) for phrase in (*lexicon()["connectives"]["then"], *lexicon()["sequence_first"],
                                                        *lexicon()["beforehand"], *_WAY["ordering"]))
_NEGATING = tuple(tuple(phrase.split()) for phrase in (*lexicon()["negators"], *lexicon()["locative_negators"]))
_STAYING = tuple(tuple(phrase.split()) for phrase in (*lexicon()["persisting"], *lexicon()["persisting_at"]["at"]))
_STARTING = tuple(tuple(phrase.split()) for phrase in _WAY["starting"])
SENTENCE_ENDS = frozenset({".", "?", "!", ";"})
SET_ASIDE = {Role.START: "where the robot starts", Role.PLACE: "where the thing named before it is",
             Role.NONE: "not part of the task"}


class Link(str, Enum):
    """How a step relates to the step said just before it."""

    THEN = "then"  # it comes after the one before
    AFTER = "after"  # it comes before the one before ("go to green through blue": blue, then green)
    OR = "or"  # either of the two
    WITH = "with"  # both at once ("the green room on floor 2")
    ANY = "any order"  # both, in any order
    SAME = "same"  # the same thing named again ("... to the red room, then from the red room ...")
    TAKEN = "taken to"  # the thing before is taken to this place, one step ("take the key, go to the roof": itemIn)


@dataclass(frozen=True)
class Mention:
    start: int  # its words are tokens [start, end) of the lifted sentence
    end: int
    type: str
    value: object
    atom: Atom  # (a switch named with no state of its own: None, while it is lifted)
    covers: tuple[Atom, ...] = ()  # the atoms of what else it names: an item taken to a place, held and reached


@dataclass(frozen=True)
class Duration:
    """A number of seconds said, tokens [start, end) of the lifted sentence."""

    start: int
    end: int
    kind: str  # "within" (a deadline), "for" (how long), "window" (the next N seconds: either), "bare"
    seconds: int


@dataclass(frozen=True)
class Lifted:
    """A sentence's words and the mentions among them that stand for one atom each; the
    numbers of seconds it says (their digits written N in the words: what matters to a
    role is that a time is said, not which), and whether it says there is no deadline."""

    tokens: tuple[str, ...]
    mentions: tuple[Mention, ...]
    times: tuple[Duration, ...] = ()
    open_time: bool = False
    plain: Lifted | None = None  # the same words with no thing taken anywhere (held there, if the
    # demonstrations never put it down): the next lifting to try
    taken_back: tuple[Mention, ...] = ()  # things the speaker took back ("go to the deli, no wait, the bakery")
    carried: tuple[tuple[int, int], ...] = ()  # (a plain lifting's) each thing and the place it is
    # taken to, as their mentions' numbers in the order said: held there, both at once

    def focused(self, focus: int) -> str:
        """The sentence with mention ``focus`` as X and the others as Y: what a role is read from."""
        return self._marked({focus: "X"}, "Y")

    def linked(self, first: int, second: int) -> str:
        """The sentence with two mentions as X and Y, the others as Z: what a link is read from."""
        return self._marked({first: "X", second: "Y"}, "Z")

    def window(self, focus: int, width: int = 4) -> str:
        """The words around mention ``focus`` (it as X, the others as Y)."""
        words = self._marked({focus: "X"}, "Y").split()
        at = words.index("X")
        return " ".join(words[max(0, at - width): at + width + 1])

    def between(self, first: int, second: int) -> str:
        """The words from one mention to the next, both marked: "X to get to Y"."""
        a, b = self.mentions[first], self.mentions[second]
        return " ".join(("X", *self.tokens[a.end:b.start], "Y"))

    def _marked(self, marks: dict[int, str], other: str) -> str:
        out, at = [], 0
        for number, mention in enumerate(self.mentions):
            out.extend(self.tokens[at:mention.start])
            out.append(marks.get(number, other))
            at = mention.end
        out.extend(self.tokens[at:])
        return " ".join(out)


class Lifter:
    """Finds the mentions of a sentence's words, for a domain whose every parameter type
    stands for one atom (a room: "the robot is in it"); None for a sentence it cannot
    lift: one that names something else of the world (a device), or a thing it cannot
    tell apart ("the room", "the floor": which?), if it names nothing at all."""

    def __init__(self, domain: Domain, grounder: Grounder,
                 markers: Callable[[Sequence[str]], list[tuple[int, int]]] = lambda words: []) -> None:
        self.domain = domain
        self.grounder = grounder
        self.markers = markers  # each repair's marker and what is meant after it (nl/repair.py)
        self.switches = tuple(domain.switches())
        switched = {atom for switch in self.switches for atom, _ in switch.states.values()}
        by_type: dict[str, list[str]] = {}
        self.liftable = True
        self.placed: dict[tuple[str, str], str] = {}  # (a thing's type, a place's type) -> where it lies
        for name, spec in domain.atom_specs.items():
            types = tuple(param.type for param in spec.params)
            if len(types) == 1:
                by_type.setdefault(types[0], []).append(name)
            elif len(types) == 2 and types[0] != types[1] and set(types) <= set(grounder.word_values) \
                    and types not in self.placed:
                self.placed[types] = name  # "bring the mug to the office": itemIn(mug, office)
            elif spec.params or name not in switched:
                # a cell (two numbers) is not one thing said; an atom of no thing the domain
                # names as a switch ("the kettle is on") is said in words it has not named
                self.liftable = False
        self.atom_of = {type_name: names[0] for type_name, names in by_type.items() if len(names) == 1}
        self.liftable &= len(self.atom_of) == len(by_type)  # (an item may be held or somewhere: which?)
        names = {}
        things = {value.english.lower() for values in domain.values.values() for value in values}
        for switch in self.switches:
            for name in (switch.english, *switch.words):
                words = tuple(w for w in as_read(name.lower()).split() if w not in ("the", "a", "an"))
                # (one word names no switch if it is a stop word, "not" of "do not disturb sign",
                # or another thing's name, "archive" of "archive lights")
                if len(words) > 1 or words and words[0] not in STOP_WORDS and words[0] not in things:
                    for said in (words, *self._named_after(words)):
                        names.setdefault(said, {})[switch.english] = switch
        # a name of several switches ("the lights", of two rooms' lights) is the one the sentence
        # names a thing of before it ("the staff room ... the lights"), else none: which, is not guessed
        self.switch_names = sorted(((words, tuple(found.values())) for words, found in names.items()),
                                   key=lambda item: -len(item[0]))  # the longest first
        self.way_words = domain.way_words()

    def lift(self, tokens: Sequence[str]) -> Lifted | None:
        if not self.liftable:
            return None
        times = _durations(tokens)
        timed = {at for duration in times for at in range(duration.start, duration.end)}
        tokens = ["N" if at in timed and token.isdigit() else token for at, token in enumerate(tokens)]
        marks = self.markers(tokens)
        meant = {start for _, start in marks}
        mentions, at = [], 0
        while at < len(tokens):
            if at in timed:
                at += 1
                continue
            before = next((m.value for m in reversed(mentions) if m.type == "switch"), None)
            if before is not None and at in meant and (
                    atom := next((Atom(a) for a, words in before.states.values() if tokens[at] in words), None)):
                mentions.append(Mention(at, at + 1, "switch", before, atom))  # "turn the lights off, no, on"
                at += 1
                continue
            if tokens[at] in PRONOUNS and before is not None:  # "turn the oven on, then off again": the oven
                if (atom := self._state(tokens, at, at + 1, before, width=3, alone=False)) is not None:
                    mentions.append(Mention(at, at + 1, "switch", before, atom))
                    at += 1
                    continue
            if before is not None and at - mentions[-1].end >= 2 and (atom := _state_again(tokens, at, before)) is not None:
                mentions.append(Mention(at, at + 1, "switch", before, atom))  # "... on, then back off"
                at += 1
                continue
            if (anaphor := self._place_said_before(tokens, mentions, at)) is not None:
                mentions.append(anaphor)  # "the tray to room 14, then the kettle there too"
                at += 1
                continue
            if (entered := self._entered(tokens, mentions, at)) is not None:
                mentions.append(entered)  # "unlock the archive's way in, go in": the archive
                at += 1
                continue
            found = self.grounder.mention_at(tokens, at)
            switch = self._switch_at(tokens, at)
            if switch is not None and switch[1] is None and (found is None or switch[0] > found[0]):
                return None  # a name several switches share, none said before it: which? (the rules read it)
            atom = None if switch is None or switch[1] is None else self._state(tokens, at, switch[0], switch[1])
            # a switch's name, if longer than a thing's there ("the kitchen light", not "the
            # kitchen"), or as long and said with one of its states ("turn the printer off")
            listed = before is not None and mentions[-1].type == "switch" and set(tokens[mentions[-1].end:at]) <= LISTING
            if switch is not None and switch[1] is not None and (
                    found is None or switch[0] > found[0] or switch[0] == found[0] and (atom or listed)):
                end, thing = switch
                mentions.append(Mention(at, end, "switch", thing, atom))
                at = end
                continue
            if found is None:
                at += 1
                continue
            end, mention = found
            if len(mention.candidates) == 1:  # ("the room that is not blue": "room" names no one room)
                value = mention.candidates[0]
                mentions.append(Mention(at, end, mention.type, value, Atom(self.atom_of[mention.type], (value,))))
            at = end
        mentions, taken_back = self._taken_back(tokens, mentions, marks)
        mentions = _named_once(tokens, _states_shared(tokens, mentions))
        if not mentions or any(m.atom is None for m in mentions):
            return None  # a switch named, but not which state: the rules read it
        mentions = self._on_the_way(tokens, mentions)
        lifted = Lifted(tuple(tokens), tuple(mentions), times, no_time_limit(" ".join(tokens)), taken_back=taken_back)
        delivered = self._on_the_way(tokens, self._deliveries(tokens, mentions, timed), delivered=True)  # ("go up to floor 2
        # and leave the parcel in the office": the floor is on the way to where the parcel goes)
        if delivered == mentions:
            return lifted
        return replace(lifted, mentions=tuple(delivered), plain=replace(lifted, carried=self._carried(tokens, mentions, delivered)))

    def _named_after(self, words: tuple[str, ...]) -> list[tuple[str, ...]]:
        """A switch's name that begins with a thing's ("meeting room lights") said with the
        thing's other names ("conference room lights") and after it ("lights of the meeting
        room", "the lights in the conference room")."""
        out = []
        for values in self.domain.values.values():
            nouns = set.intersection(*({w.lower() for w in (v.english, *v.words)} for v in values))  # ("room")
            for value in values:
                own = tuple(as_read(value.english.lower()).split())
                if len(own) >= len(words) or words[:len(own)] != own:
                    continue
                rest = words[len(own):]
                others = {tuple(as_read(name.lower()).split()) for name in (value.english, *value.words)
                          if name.lower() not in nouns}
                for other in sorted(o for o in others if o and not (len(o) == 1 and o[0] in STOP_WORDS | set(rest))):
                    out.append((*other, *rest))
                    out += [(*rest, joint, *determiner, *other) for joint in _WAY["naming"] for determiner in ((), ("the",))]
        return out

    def names(self, thing, lifted: Lifted) -> bool:
        """Whether the words outside the lifting's mentions name the thing: a value with its
        type, ``("room", "staff")``, as the grounder finds it, or a switch's state atom, by the
        switch's name ("the lights of the meeting room" names the lights, not the room)."""
        tokens = lifted.tokens
        taken = {at for m in (*lifted.mentions, *lifted.taken_back) for at in range(m.start, m.end)}
        for at in range(len(tokens)):
            if isinstance(thing, tuple):
                found = self.grounder.mention_at(tokens, at)
                ok = found is not None and found[1].type == thing[0] and thing[1] in found[1].candidates
            else:
                found = self._switch_at(tokens, at)
                ok = found is not None and found[1] is not None and thing in (atom for atom, _ in found[1].states.values())
            if ok and not taken & set(range(at, found[0])):
                return True
        return False

    def names_unlifted(self, lifted: Lifted) -> bool:
        """Whether the words outside the lifting's mentions name a thing none of its mentions
        is about (nor what a mention covers): "landmark second", which the lifting did not
        take, where the grounder finds a landmark."""
        atoms_said = {atom for m in lifted.mentions for atom in (m.atom, *m.covers) if atom is not None}
        things = {(param.type, arg) for atom in atoms_said
                  for param, arg in zip(self.domain.atom_specs[atom.name].params, atom.args)}
        taken = {at for m in (*lifted.mentions, *lifted.taken_back) for at in range(m.start, m.end)}
        for at in range(len(lifted.tokens)):
            if at in taken:
                continue
            if (found := self.grounder.mention_at(lifted.tokens, at)) is not None:
                if not taken & set(range(at, found[0])) and not {(found[1].type, c) for c in found[1].candidates} & things:
                    return True
            elif (switch := self._switch_at(lifted.tokens, at)) is not None and switch[1] is not None:
                if not taken & set(range(at, switch[0])) and \
                        not {atom for atom, _ in switch[1].states.values()} & atoms_said:
                    return True
        return False

    def _place_said_before(self, tokens: Sequence[str], mentions: list[Mention], at: int) -> Mention | None:
        """A place anaphor ("there") right after a thing that may be taken somewhere, as a
        mention of the place named last before that thing, where such things are taken."""
        if tokens[at] not in _DELIVERY["anaphors"] or not mentions or mentions[-1].end != at:
            return None
        thing = mentions[-1]
        place = next((m for m in reversed(mentions[:-1]) if (thing.type, m.type) in self.placed
                      and m.atom is not None and m.atom.name == self.atom_of.get(m.type)), None)
        return None if place is None else replace(place, start=at, end=at + 1, covers=())

    def _taken_back(self, tokens: Sequence[str], mentions: list[Mention],
                    marks: list[tuple[int, int]]) -> tuple[list[Mention], tuple[Mention, ...]]:
        """The mentions left, and those the speaker takes back: each said before a repair's
        marker (since the one before) where what is meant, up to the next marker, names a thing
        of its kind ("go to the deli, no wait, the bakery"; the same thing again too: "the
        bakery, no wait, the deli first, then the bakery" says it anew), and one said right
        after the marker as what is not meant ("no, not the deli, the checkouts")."""
        back: set[int] = set()
        since = 0
        for (start, meant), (following, _) in zip(marks, [*marks[1:], (len(tokens), len(tokens))]):
            before = [n for n, m in enumerate(mentions) if since <= m.start and m.end <= start]
            after = [n for n, m in enumerate(mentions) if meant <= m.start and m.end <= following]
            kinds = {mentions[n].type for n in after}
            taken = {n for n in before if mentions[n].type in kinds}
            for n in after:
                said = tokens[meant:mentions[n].start]
                if "not" in said and set(said) <= _DENIED and any(mentions[n].value == mentions[t].value for t in taken):
                    taken.add(n)
            back |= taken
            since = meant
        return [m for n, m in enumerate(mentions) if n not in back], tuple(mentions[n] for n in sorted(back))

    def _entered(self, tokens: Sequence[str], mentions: list[Mention], at: int) -> Mention | None:
        """A word of going in with no place after it ("go in", "inside you do not go"), after
        a way in is named (a switch the robot passes through), as a mention of the room it leads
        into (the lexicon's "entering")."""
        if tokens[at] not in _ENTERING["words"]:
            return None
        way = next((m for m in reversed(mentions) if m.type == "switch"), None)
        room = None if way is None else self.domain.entered_through(way.value)
        if room is None:
            return None
        after = tokens[at + 1] if at + 1 < len(tokens) else ""
        placed_after = after in STOP_WORDS or self.grounder.mention_at(tokens, at + 1) is not None \
            or self._switch_at(tokens, at + 1) is not None  # ("go in the cold store": that, said)
        went = bool(set(tokens[max(0, at - 2):at]) & _ENTERING["verbs"]) and (
            not after.isalpha() or after in _ENTERING["ends"] or not placed_after)
        if not went and after not in _ENTERING["inverted"]:
            return None
        type_name = next(t for t, values in self.domain.values.items() if any(v.symbol == room for v in values))
        return Mention(at, at + 1, type_name, room, Atom(self.atom_of[type_name], (room,)))

    def _on_the_way(self, tokens: Sequence[str], mentions: list[Mention], delivered: bool = False) -> list[Mention]:
        """Each level said of the thing named next to it ("the 2nd floor office", "the staff
        room on floor 2": the two one mention), or on the way to the thing named next, where the
        robot is on that level whenever it does it ("go up to floor 3 and leave it in the
        archive"), as part of that thing's mention (see the lexicon's "way"); a place gone to
        next is on the way only by the world's lifts or stairs ("go up to floor 2, go to
        landmark 2" are two steps; "take the lift to floor 2 and go to the office", one). Before the
        deliveries are read (not ``delivered``) a level is not yet on the way to a place a thing
        may be taken to: it may be the way to where the thing goes."""
        mentions = list(mentions)
        number = 0
        while number < len(mentions):
            level = mentions[number]
            said_before = tokens[mentions[number - 1].end if number else 0:level.start]
            if level.type != "level" or _says(said_before, (*_NEGATING, *_STAYING, *_STARTING)):
                number += 1  # ("stay on floor 1 and ...", "you are on floor 2 now")
                continue
            before = mentions[number - 1] if number else None
            after = mentions[number + 1] if number + 1 < len(mentions) else None
            between = tokens[level.end:after.start] if after is not None else ()
            merged = None
            if after is not None and self._lies_on(after, level) and set(between) <= _WAY["describing"] - {","}:
                on, merged = number + 1, (level.start, after.end)  # "the 2nd floor office"
            elif before is not None and self._lies_on(before, level) and \
                    set(tokens[before.end:level.start]) <= _WAY["describing"]:
                on, merged = number - 1, (before.start, level.end)  # "the staff room on floor 2"
            # a thing done there ("take the lift up to floor 3 and leave it in the archive"), or a place
            # gone to by the world's lift or stairs; another place gone to is a step of its own
            # ("go up to floor 2, go to landmark 2")
            elif after is not None and self._lies_on(after, level) and (delivered or after.type not in self._places) \
                    and not (self.domain.is_whereabouts(after.atom) and not self.way_words & set(said_before)) \
                    and not _says(between, (*_ORDERING, *_NEGATING, *_STARTING)) and not set(between) & SENTENCE_ENDS:
                on = number + 1  # "take the lift up to floor 3 and leave it in the archive"
            else:
                number += 1
                continue
            span = {} if merged is None else {"start": merged[0], "end": merged[1]}
            mentions[on] = replace(mentions[on], covers=tuple(dict.fromkeys((*mentions[on].covers, level.atom))), **span)
            del mentions[number]
        return mentions

    @cached_property
    def _places(self) -> frozenset[str]:
        """The types of the places things are taken to."""
        return frozenset(where for _, where in self.placed)

    def _lies_on(self, mention: Mention, level: Mention) -> bool:
        return mention.atom is not None and mention.type != "level" and \
            self.domain.level_of(mention.atom) == level.value

    def _deliveries(self, tokens: Sequence[str], mentions: list[Mention], timed: set[int]) -> list[Mention]:
        """Each thing taken to a place ("bring the mug to the office", "pick up the mug and
        take it to the office", "the mug and the bowl go to the dining room", "take the pan
        to the sink or the counter") as the atom of where it lies, on the place's mention
        (on the things', for several things taken to one place); the thing's mention, or
        the place's, is then part of that one and goes (see the lexicon's "delivery")."""
        if not self.placed:
            return mentions
        mentions = list(mentions)
        number = 0
        while number < len(mentions):
            found = self._delivery(tokens, mentions, number, timed) or self._needed(tokens, mentions, number)
            if found is None:
                number += 1
                continue
            things, places, atom_name = found
            held = [Atom(self.atom_of[mentions[t].type], (mentions[t].value,)) for t in things
                    if mentions[t].type in self.atom_of]
            reached = [Atom(self.atom_of[mentions[p].type], (mentions[p].value,)) for p in places
                       if mentions[p].type in self.atom_of]
            carriers, gone = (things, places) if len(things) > 1 else (places, things)
            if len(things) > 1 and len(places) > 1:
                number = places[-1] + 1  # (several things to several places: which to which?)
                continue
            covered = [atom for at in (*things, *places) for atom in mentions[at].covers]  # (a level on the way)
            for carrier in carriers:
                thing = mentions[things[0] if carrier in places else carrier].value
                place = mentions[places[0] if carrier in things else carrier].value
                mentions[carrier] = replace(mentions[carrier], atom=Atom(atom_name, (thing, place)),
                                            covers=tuple(dict.fromkeys((*held, *reached, *covered))))
            for at in sorted(gone, reverse=True):
                del mentions[at]
            number = max(carriers) + 1 - sum(1 for at in gone if at < max(carriers))
        return mentions

    def _carried(self, tokens: Sequence[str], mentions: Sequence[Mention],
                 delivered: Sequence[Mention]) -> tuple[tuple[int, int], ...]:
        """Each delivery's thing and place among the mentions before the deliveries were
        found (the nearest of each to the delivery's words), their numbers in the order said,
        where no word of order comes between them."""
        pairs = []
        for delivery in delivered:
            types = next((types for types, name in self.placed.items() if name == delivery.atom.name), None)
            if types is None or delivery.atom.args == (delivery.value,):
                continue
            ends = []
            for type_name, value in zip(types, delivery.atom.args):
                said = [n for n, m in enumerate(mentions) if m.type == type_name and m.value == value]
                ends.append(min(said, key=lambda n: abs(mentions[n].start - delivery.start), default=None))
            if None in ends or ends[0] == ends[1]:
                continue
            first, second = sorted(ends)
            between = tokens[mentions[first].end:mentions[second].start]
            if not _says(between, _ORDERING) and not set(between) & SENTENCE_ENDS:  # ("grab the mug, then get
                pairs.append((first, second))  # to the office": two steps, whatever was taken where)
        return tuple(pairs)

    def _taken_to(self, place: Mention) -> dict[str, str]:
        """The kinds of things that may be taken to a mention's place, each to the atom of where
        it lies; none if it is no place, or a thing is taken there already."""
        if place.atom is None or place.atom.name != self.atom_of.get(place.type):
            return {}
        return {thing: name for (thing, where), name in self.placed.items() if where == place.type}

    def _needed(self, tokens: Sequence[str], mentions: list[Mention], number: int):
        """A place said to need a thing ("the office needs that parcel", "room 12 wants the
        towels"): the thing taken there, as :meth:`_delivery` gives it."""
        kinds = self._taken_to(mentions[number])
        if not kinds or number + 1 == len(mentions) or mentions[number + 1].type not in kinds:
            return None
        place = mentions[number]
        between = tuple(tokens[place.end:mentions[number + 1].start])
        for phrase in _NEEDING:
            if between[:len(phrase)] == phrase and set(between[len(phrase):]) <= _DELIVERY["determiners"] | {"that", "this"}:
                return [number + 1], [number], kinds[mentions[number + 1].type]
        return None

    def _delivery(self, tokens: Sequence[str], mentions: list[Mention], number: int, timed: set[int]):
        """The things taken to the place of mention ``number`` and the places listed with it
        (mention numbers), with the atom of where a thing lies; None if it is no such place."""
        place = mentions[number]
        kinds = self._taken_to(place)
        if not kinds:
            return None
        if place.end - place.start == 1 and tokens[place.start] in _DELIVERY["anaphors"] and number \
                and mentions[number - 1].type in kinds and mentions[number - 1].end == place.start:  # (see
            # _place_said_before: "the kettle there")
            return [number - 1], [number], kinds[mentions[number - 1].type]
        start = mentions[number - 1].end if number else 0
        at = place.start
        while at > start and tokens[at - 1] in _DELIVERY["determiners"] or at > start + 1 and tokens[at - 1] == "'s":
            at -= 2 if tokens[at - 1] == "'s" else 1  # "the boss 's office"
        if at == start or not (tokens[at - 1] in _DELIVERY["to"] or tokens[at - 1] in _DELIVERY["at"]):
            return None
        towards = tokens[at - 1] in _DELIVERY["to"]
        at -= 1
        while at > start and tokens[at - 1] in _DELIVERY["along"]:
            at -= 1
        if place.type != "level":  # "take the laptop up in the lift to the office"
            back = at
            while back > start and (tokens[back - 1] in self.way_words or tokens[back - 1] in _WAY["along"]
                                    or tokens[back - 1] in _DELIVERY["along"]):
                back -= 1
            if self.way_words & set(tokens[back:at]):
                at = back
        pronoun = at > start + 1 and tokens[at - 1] in PRONOUNS and tokens[at - 2] in _DELIVERY["verbs"]
        if pronoun or at > start and tokens[at - 1] in _DELIVERY["verbs"]:
            # "... and bring it (or bring) to the office": the thing named last, and those listed
            # with it right before the verb ("script and costume rail, both bring to ...")
            things = [next((t for t in range(number - 1, -1, -1) if mentions[t].type in kinds), None)]
            if things[0] is None:
                return None
            if set(tokens[mentions[things[0]].end:at - (2 if pronoun else 1)]) <= _DELIVERY["listed"]:
                while things[0] > 0 and mentions[things[0] - 1].type == mentions[things[-1]].type and \
                        set(tokens[mentions[things[0] - 1].end:mentions[things[0]].start]) <= LISTING:
                    things.insert(0, things[0] - 1)
        else:
            said_from = at
            while at > start and tokens[at - 1] in _DELIVERY["goes"]:
                at -= 1  # "the mug goes to the office", "the files need to be in the lab"
            after_list = at
            while at > start and tokens[at - 1] in _DELIVERY["listed"]:
                at -= 1  # ("costume rail and the script, both into the dressing rooms": several things)
            goes = bool(set(tokens[at:said_from]) - _DELIVERY["goes_alone"])
            earlier = number - 1
            if at != start and earlier >= 0:
                return None
            if earlier >= 1 and mentions[earlier].type not in kinds:  # "from the kitchen to the office"
                before = tokens[mentions[earlier - 1].end:mentions[earlier].start]
                if before and before[0] in _DELIVERY["from"] and \
                        set(before) <= _DELIVERY["from"] | _DELIVERY["determiners"]:
                    earlier -= 1
            if earlier < 0 or mentions[earlier].type not in kinds:
                return None
            things = [earlier]
            while things[0] > 0 and mentions[things[0] - 1].type == mentions[earlier].type and \
                    set(tokens[mentions[things[0] - 1].end:mentions[things[0]].start]) <= LISTING:
                things.insert(0, things[0] - 1)  # "the mug and the bowl"
            if at != after_list and len(things) < 2:
                return None
            first = mentions[things[0]].start
            clause = next((t + 1 for t in range(first - 1, -1, -1) if tokens[t] in CLAUSE_ENDS - {"and"}), 0)
            near = max(clause, mentions[things[0] - 1].end) if things[0] > 0 else clause  # ("tray to room 12,
            # towels to room 14": what is said since the thing named before, less the times said)
            if not (set(tokens[clause:first]) & _DELIVERY["verbs"] or goes
                    or {t for at, t in enumerate(tokens[near:first], near) if at not in timed}
                    <= _DELIVERY["fillers"] | LISTING):
                return None  # a thing named with another verb ("pick up the mug in the kitchen")
        kind = mentions[things[0]].type
        if not towards and any(self._lies_at_start(Atom(kinds[kind], (mentions[t].value, place.value)))
                               for t in things):
            return None  # "take the mug in the kitchen", where it is: which mug, not where to
        places = [number]
        joining = LISTING | _DELIVERY["to"] | _DELIVERY["at"] | _DELIVERY["determiners"]
        while places[-1] + 1 < len(mentions) and mentions[places[-1] + 1].type == place.type and \
                "or" in (between := tokens[mentions[places[-1]].end:mentions[places[-1] + 1].start]) and \
                set(between) <= joining:
            places.append(places[-1] + 1)  # "to the sink or the counter", "in the dock or in the mail room"
        return things, places, kinds[kind]

    @cached_property
    def _start(self):
        return self.domain.initial_state()

    def _lies_at_start(self, atom: Atom) -> bool:
        """Whether the thing already lies at the place where the world starts."""
        return self.domain.signal(atom, self._start) >= 0

    def _switch_at(self, tokens: Sequence[str], at: int) -> tuple[int, Switch | None] | None:
        """The switch named at ``at`` and the token after its name; a name several switches
        share is the one whose own words were said last before it (None if none was)."""
        for words, switches in self.switch_names:
            said = tuple(tokens[at:at + len(words)])
            if said == words or said[:-1] == words[:-1] and said[-1:] == (words[-1] + "s",):  # ("the kettles on")
                if len(switches) == 1:
                    return at + len(words), switches[0]
                own = {switch.english: self._name_words[switch.english] - set(words) for switch in switches}
                shared = set.intersection(*own.values())
                for before in range(at - 1, -1, -1):
                    said = [switch for switch in switches if tokens[before] in own[switch.english] - shared]
                    if len(said) == 1:
                        return at + len(words), said[0]
                return at + len(words), None
        return None

    @cached_property
    def _name_words(self) -> dict[str, set[str]]:
        """Each switch's words of its names (by its English name)."""
        return {switch.english: {w for name in (switch.english, *switch.words) for w in as_read(name.lower()).split()
                                 if w not in STOP_WORDS} for switch in self.switches}

    def _state(self, tokens: Sequence[str], start: int, end: int, switch: Switch, width: int = 4,
               alone: bool = True) -> Atom | None:
        """The state the words nearest a switch's name say ("turn the lights off", "close the
        blinds"): within ``width`` words, else within its clause ("the lights of the meeting
        room are on"), else, ``alone``, the name itself where it is a state's word ("lock it")."""
        left = next((at for at in range(start - 1, -1, -1) if tokens[at] in CLAUSE_ENDS), -1)
        right = next((at for at in range(end, len(tokens)) if tokens[at] in CLAUSE_ENDS), len(tokens))
        for low, high in ((max(0, start - width), min(len(tokens), end + width)), (left + 1, right)):
            said = [(start - at if at < start else at - end + 1, atom) for atom, words in switch.states.values()
                    for at in (*range(low, start), *range(end, high)) if tokens[at] in words]
            if said:
                return Atom(min(said, key=lambda pair: pair[0])[1])
        if alone:
            named = set(tokens[start:end])
            return next((Atom(atom) for atom, words in switch.states.values() if named & set(words)), None)
        return None


def _state_again(tokens: Sequence[str], at: int, switch: Switch) -> Atom | None:
    """A state of ``switch`` said alone at ``at`` right after or before a word of AGAIN."""
    beside = {tokens[at - 1] if at else "", tokens[at + 1] if at + 1 < len(tokens) else ""}
    if not beside & AGAIN:
        return None
    return next((Atom(atom) for atom, words in switch.states.values() if tokens[at] in words), None)


def _states_shared(tokens: Sequence[str], mentions: list[Mention]) -> list[Mention]:
    """Switches listed with one state said for all ("turn off the stove, the oven and the
    fan", "switch the lights or the printer off"): each named with no state of its own
    takes the state of the switch next to it in the list. A switch's mention carries its
    ``Switch`` until here, then its name."""
    mentions = list(mentions)
    for _ in range(len(mentions)):
        for number, mention in enumerate(mentions):
            if mention.type != "switch" or mention.atom is not None:
                continue
            for other in (number - 1, number + 1):
                if not 0 <= other < len(mentions) or mentions[other].type != "switch" or mentions[other].atom is None:
                    continue
                first, second = sorted((mention, mentions[other]), key=lambda m: m.start)
                if not set(tokens[first.end:second.start]) <= LISTING:
                    continue
                state = next(name for name, (atom, _) in mentions[other].value.states.items()
                             if atom == mentions[other].atom.name)
                if state in mention.value.states:
                    mentions[number] = replace(mention, atom=Atom(mention.value.states[state][0]))
                    break
    return [replace(m, value=m.value.english) if m.type == "switch" else m for m in mentions]


def _named_once(tokens: Sequence[str], mentions: list[Mention]) -> list[Mention]:
    """A thing named twice in a row, joined by "of" or nothing ("the tray of breakfast",
    "the medicine box meds"), as one mention of it."""
    out: list[Mention] = []
    for mention in mentions:
        last = out[-1] if out else None
        if last is not None and last.type == mention.type == "item" and last.value == mention.value and \
                set(tokens[last.end:mention.start]) <= {"of", "for"}:
            out[-1] = replace(last, end=mention.end)
            continue
        out.append(mention)
    return out


def _says(words: Sequence[str], phrases: Sequence[tuple[str, ...]]) -> bool:
    """Whether one of the phrases (each as its words) stands among the words."""
    words = tuple(words)
    return any(words[at:at + len(phrase)] == phrase for phrase in phrases for at in range(len(words) - len(phrase) + 1))


def _durations(tokens: Sequence[str]) -> tuple[Duration, ...]:
    """The numbers of seconds the words say, by the lexicon's time words (see
    :func:`nl.lexicon.time_phrases`), as token spans."""
    starts, at = [], 0
    for token in tokens:
        starts.append(at)
        at += len(token) + 1
    token_at = {start: number for number, start in enumerate(starts)}
    found = []
    for phrase in time_phrases(" ".join(tokens)):
        first = max(number for start, number in token_at.items() if start <= phrase.start)
        last = max(number for start, number in token_at.items() if start < phrase.end)
        found.append(Duration(first, last + 1, phrase.kind, phrase.seconds))
    return tuple(found)


def _naming(mention: Mention, value: object) -> Atom:
    """The mention's atom said of another thing of its kind ("any room but the office":
    itemIn(mug, office) of each other room)."""
    return Atom(mention.atom.name, tuple(value if arg == mention.value else arg for arg in mention.atom.args))


def taken_to(thing: Mention, place: Mention, domain: Domain) -> Atom | None:
    """The atom of ``thing`` lying at ``place`` (``itemIn(key, roof)``), if the domain has one."""
    name = next((name for name, spec in domain.atom_specs.items()
                 if tuple(param.type for param in spec.params) == (thing.type, place.type) and thing.type != place.type),
                None)
    return None if name is None else Atom(name, (thing.value, place.value))


def step_mentions(roles: Sequence[Role]) -> list[int]:
    """The mentions that are steps, in the order they are said: a link joins each to the one before."""
    return [number for number, role in enumerate(roles) if role in STEPS]


def compose(lifted: Lifted, roles: Sequence[Role], links: Sequence[Link], domain: Domain) -> Formula | None:
    """The formula of one reading: the steps in their order (chains of eventually), each
    constraint beside them, what is kept until a step before that step; None if the
    roles and links do not make a task (nothing to reach and nothing to keep)."""
    mentions = lifted.mentions
    steps = step_mentions(roles)
    if len(links) != max(len(steps) - 1, 0):
        raise ValueError(f"{len(steps)} steps take {max(len(steps) - 1, 0)} links, not {len(links)}")
    # groups of steps that are one step ("red or blue", "green on floor 2", a thing said
    # twice), and the groups in chains, each chain in its order
    groups: list[list[int]] = []
    kinds: list = []  # Or, And or Link.TAKEN (a thing and the place it is taken to): how a group's mentions join
    group_of: dict[int, int] = {}
    chains: list[list[int]] = []
    for position, number in enumerate(steps):
        link = links[position - 1] if position else None
        before = steps[position - 1] if position else None
        again = next((earlier for earlier in steps[:position] if mentions[earlier].atom == mentions[number].atom
                      and roles[earlier] == roles[number] == Role.STEP
                      and not RETURN_WORDS & set(lifted.tokens[mentions[earlier].end:mentions[number].start])), None)
        if again is not None:  # the same thing named again ("red via green ... (green first)"), not a return to it
            group_of[number] = group_of[again]
            continue
        if link == Link.TAKEN:
            group = group_of[before]
            if len(groups[group]) > 1 or taken_to(mentions[before], mentions[number], domain) is None:
                return None  # (one thing taken to one place)
            groups[group].append(number)
            kinds[group] = Link.TAKEN
            group_of[number] = group
            continue
        if link in (Link.OR, Link.WITH, Link.SAME):
            group = group_of[before]
            if kinds[group] is Link.TAKEN:
                return None
            groups[group].append(number)
            wanted = Or if link == Link.OR else And
            if link != Link.SAME and len(groups[group]) > 2 and kinds[group] is not wanted:
                return None  # "a or b and c": no one reading of it here
            if link != Link.SAME:
                kinds[group] = wanted
            group_of[number] = group
            continue
        groups.append([number])
        kinds.append(And)
        group = group_of[number] = len(groups) - 1
        if link is None or link == Link.ANY:
            chains.append([group])
            continue
        chain = next(c for c in chains if group_of[before] in c)
        at = chain.index(group_of[before])
        chain.insert(at + 1 if link == Link.THEN else at, group)

    if any(roles[n] == Role.EXCEPT and mentions[n].type not in domain.values for n in steps):
        return None  # ("any switch but the lights": no kind of thing to choose from)

    def literal(number: int) -> list[Formula]:
        mention = mentions[number]
        if roles[number] != Role.EXCEPT:
            return [mention.atom]
        others = [value.symbol for value in domain.values[mention.type] if value.symbol != mention.value]
        return [Or(tuple(_naming(mention, value) for value in others))] if len(others) > 1 else \
            [_naming(mention, value) for value in others]

    def group_formula(group: int) -> Formula:
        if kinds[group] is Link.TAKEN:
            formula = taken_to(*(mentions[number] for number in groups[group]), domain)
            return Always(UNBOUNDED, formula) if any(roles[n] == Role.STAY for n in groups[group]) else formula
        parts = list(dict.fromkeys(part for number in groups[group] for part in literal(number)))
        formula = parts[0] if len(parts) == 1 else kinds[group](tuple(parts))
        if any(roles[number] == Role.STAY for number in groups[group]):
            formula = Always(UNBOUNDED, formula)
        return formula

    def chain_body(chain: list[int]) -> Formula:
        body = group_formula(chain[-1])
        for group in reversed(chain[:-1]):
            head = group_formula(group)
            body = And((*(head.args if isinstance(head, And) else (head,)), Eventually(UNBOUNDED, body)))
        return body

    held_until: dict[int, list[tuple[int, Role]]] = {}  # chain -> what is kept (off) until its first step
    for number, role in enumerate(roles):
        if role in (Role.OFF_UNTIL, Role.IN_UNTIL):
            later = [s for s in steps if s > number] or [s for s in steps if s < number]
            if not later:
                return None
            chain = next(c for c, groups_in in enumerate(chains) if group_of[later[0]] in groups_in)
            held_until.setdefault(chain, []).append((number, role))
    parts: list[Formula] = []
    for number, chain in enumerate(chains):
        body = chain_body(chain)
        if number in held_until:
            kept = list(dict.fromkeys(Not(mentions[m].atom) if role == Role.OFF_UNTIL else mentions[m].atom
                                      for m, role in held_until[number]))
            parts.append(Until(UNBOUNDED, kept[0] if len(kept) == 1 else And(tuple(kept)), body))
        else:
            parts.append(Eventually(UNBOUNDED, body))
    avoided = list(dict.fromkeys(mentions[n].atom for n, role in enumerate(roles) if role == Role.AVOID))
    if avoided:
        negated = [Not(atom) for atom in avoided]
        parts.append(Always(UNBOUNDED, negated[0] if len(negated) == 1 else And(tuple(negated))))
    kept = list(dict.fromkeys(mentions[n].atom for n, role in enumerate(roles) if role == Role.KEEP))
    if kept:
        parts.append(Always(UNBOUNDED, kept[0] if len(kept) == 1 else And(tuple(kept))))
    if not parts:
        return None
    return parts[0] if len(parts) == 1 else And(tuple(parts))


# --- the times a sentence says, given to a reading's bounds ------------------------------

# The kinds of time said (see Duration) that can be each operator's bound.
FITTING = {Eventually: ("within", "window", "bare"), Until: ("within", "window", "bare"),
           Always: ("for", "window", "bare")}


def said_times(formula: Formula, lifted: Lifted, roles: Sequence[Role]) -> tuple[dict[str, int | float], tuple[Duration, ...]]:
    """The seconds the sentence says for each bound of a reading whose bounds are
    parameters (``stl.parametrised``), by name, and the times said that no bound takes.

    Each time said goes to the bound nearest it that its kind fits (a deadline, "within",
    an eventually's or an until's; how long, "for", an always's), the nearest pairs first,
    an operator's bound being where the things it brings about first are named. A bound
    the sentence gives no time of: a constraint beside the task ("get to the dining room in
    20 seconds and keep out of the kitchen") lasts as long as the task; parts in any order
    share the one deadline said for them ("within 15 seconds turn off the stove and the
    oven"); otherwise it is open if the sentence says there is no deadline ("no rush"), else
    it is not in the result, to be asked."""
    nodes = list(_bounded(formula))
    pairs = []
    for number, (node, _) in enumerate(nodes):
        near = [span for atom in _anchors(node) for span in _named_at(atom, lifted, roles)]
        for said, duration in enumerate(lifted.times):
            if near and duration.kind in FITTING[type(node)]:
                pairs.append((min(_gap(duration, span) for span in near), number, said))
    values: dict[str, int | float] = {}
    bound, used = set(), set()
    for _, number, said in sorted(pairs):
        if number not in bound and said not in used:
            values[nodes[number][0].interval.hi.name] = lifted.times[said].seconds
            bound.add(number)
            used.add(said)
    top = [node for node, on_top in nodes if on_top]
    deadlines = {values[node.interval.hi.name] for node in top
                 if not isinstance(node, Always) and node.interval.hi.name in values}
    for node in top:
        name = node.interval.hi.name
        if name in values:
            continue
        if isinstance(node, Always) and deadlines:
            values[name] = max(deadlines)  # kept while the task is done
        elif not isinstance(node, Always) and len(deadlines) == 1:
            values[name] = next(iter(deadlines))  # the one deadline said for all
    if lifted.open_time:
        for node, _ in nodes:
            values.setdefault(node.interval.hi.name, INF)
    return values, tuple(t for said, t in enumerate(lifted.times) if said not in used)


def _bounded(formula: Formula):
    """The temporal operators whose bound is a parameter, in pre-order, each with whether
    it is the task or one of the task's parts joined by "and" (not inside another)."""
    parts = formula.args if isinstance(formula, And) else (formula,)
    stack = [(formula, True)]
    while stack:
        node, on_top = stack.pop(0)
        on_top = on_top and (node is formula or node in parts)
        if isinstance(node, (Eventually, Always, Until)) and isinstance(node.interval.hi, Param):
            yield node, on_top
        stack[0:0] = [(child, on_top and node is formula) for child in children(node)]


def _anchors(node: Formula) -> list[Atom]:
    """What an operator brings about first: the atoms of its operand that are under no
    operator of their own (an until's: what it waits for, else what it keeps), else those
    of the first operator inside it."""
    operands = (node.right, node.left) if isinstance(node, Until) else (node.arg,)
    for operand in operands:
        if found := _at_once(operand):
            return found
    for operand in operands:
        inner = next((c for c in preorder(operand) if isinstance(c, (Eventually, Always, Until))), None)
        if inner is not None:
            return _anchors(inner)
    return []


def _at_once(formula: Formula) -> list[Atom]:
    if isinstance(formula, (Eventually, Always, Until)):
        return []
    if isinstance(formula, Atom):
        return [formula]
    return [atom for child in children(formula) for atom in _at_once(child)]


def _named_at(atom: Atom, lifted: Lifted, roles: Sequence[Role]) -> list[tuple[int, int]]:
    """Where an atom is named: its mentions' words; for "any room except green" (each
    other room), the words of the room excepted."""
    mentions = list(zip(lifted.mentions, roles))
    named = [(m.start, m.end) for m, role in mentions if m.atom == atom and role != Role.EXCEPT]
    if not named and len(atom.args) == 2:  # a thing taken to a place (Link.TAKEN): both named
        named = [(m.start, m.end) for m, role in mentions if role in STEPS and m.value in atom.args]
    return named or [(m.start, m.end) for m, role in mentions if role == Role.EXCEPT and m.atom.name == atom.name]


def _gap(duration: Duration, span: tuple[int, int]) -> int:
    """How many words stand between a time said and a thing named (0: side by side)."""
    start, end = span
    return max(duration.start - end, start - duration.end, 0)


# --- what a known formula says each mention is (the scorer's training labels) ----------

@dataclass(frozen=True)
class _Place:
    role: Role
    chain: int = -1
    position: int = -1  # in its chain
    group: int = -1  # the disjunction or conjunction it is in, if any
    joined: type | None = None  # Or or And


def labels(lifted: Lifted, target: Formula, domain: Domain) -> tuple[tuple[Role, ...], tuple[Link, ...]] | None:
    """The roles and links that compose into ``target`` (canonically), or None if no
    reading of these mentions does (the target names a thing the sentence does not, or
    has a shape compose does not build). A state the target names by its opposite is
    taken as the sentence says it ("keep the oven off" for ``!ovenOn``). A thing the
    target has in two places ("turn the printer off, but not before the storage room":
    ``!printerOff U robotIn(storage) & F printerOff``) may be either where the sentence
    names it more than once: each way is tried, the first place first."""
    target = _as_said(target, {m.atom for m in lifted.mentions}, domain)
    found = _places(canonical(target))
    if found is None:
        return None
    places, also = found
    taken = _taken(lifted, places, domain)
    ways = [(places.get(m.atom), *also.get(m.atom, ())) if number not in taken else (places[taken[number]],)
            for number, m in enumerate(lifted.mentions)]
    for assigned in itertools.islice(itertools.product(*ways), MAX_WAYS):
        labelled = _labelled(lifted, target, domain, places, assigned, taken)
        if labelled is not None:
            return labelled
    return None


MAX_WAYS = 16  # ways of placing things named more than once, tried in labels


def _taken(lifted: Lifted, places: dict, domain: Domain) -> dict[int, Atom]:
    """The mentions of a thing and of the place it is taken to, each the target's atom of the
    thing lying there, where the target has that atom and the sentence names the two apart
    ("take the key, go to the roof garden": ``itemIn(key, roof)``; see Link.TAKEN)."""
    taken: dict[int, Atom] = {}
    mentions = lifted.mentions
    for first, thing in enumerate(mentions):
        if thing.atom in places or first in taken:
            continue
        place = next((later for later in range(first + 1, len(mentions)) if later not in taken
                      and mentions[later].atom not in places
                      and taken_to(thing, mentions[later], domain) in places), None)
        if place is not None:
            taken[first] = taken[place] = taken_to(thing, mentions[place], domain)
    return taken


def _labelled(lifted: Lifted, target: Formula, domain: Domain, places: dict, assigned: Sequence,
              taken: dict[int, Atom]) -> tuple[tuple[Role, ...], tuple[Link, ...]] | None:
    """The roles and links of one way of placing each mention (``assigned``: its place in the
    target, or None; ``taken``: the mentions of a thing and the place it is taken to, as
    ``_taken`` gives them), if they compose into the target."""
    roles: list[Role] = []
    for number, mention in enumerate(lifted.mentions):
        place = assigned[number]
        before = set(lifted.tokens[max(0, mention.start - 3):mention.start])
        earlier = lifted.mentions[number - 1] if number else None
        locates = earlier is not None and set(lifted.tokens[earlier.end:mention.start]) <= PLACE_WORDS and \
            bool(set(lifted.tokens[earlier.end:mention.start]) - {"the"})
        if place is not None:
            roles.append(place.role)
        else:
            roles.append(Role.PLACE if locates else Role.START if before & START_WORDS else Role.NONE)
    # "any room except green": a disjunction of every other room, the one said left out
    for number, mention in enumerate(lifted.mentions):
        if roles[number] != Role.NONE or mention.type not in domain.values:
            continue
        others = {_naming(mention, v.symbol) for v in domain.values[mention.type] if v.symbol != mention.value}
        if others and all(atom in places and places[atom].role == Role.STEP for atom in others) and len(
                {places[atom].group for atom in others}) == 1:
            roles[number] = Role.EXCEPT
    said = {m.atom for m in lifted.mentions} | set(taken.values())
    excepted = {_naming(m, v.symbol) for m, r in zip(lifted.mentions, roles) if r == Role.EXCEPT
                for v in domain.values.get(m.type, ()) if v.symbol != m.value}
    if any(atom not in said and atom not in excepted for atom in places):
        return None  # the formula names a thing the sentence does not
    steps = step_mentions(roles)
    links: list[Link] = []
    for before, after in zip(steps, steps[1:]):
        a, b = lifted.mentions[before], lifted.mentions[after]
        if before in taken and taken.get(after) == taken[before]:
            links.append(Link.TAKEN)
            continue
        if a.atom == b.atom:
            links.append(Link.SAME)
            continue
        pa = assigned[before] if roles[before] != Role.EXCEPT else _step_place(places, a, domain)
        pb = assigned[after] if roles[after] != Role.EXCEPT else _step_place(places, b, domain)
        if pa is None or pb is None:
            return None
        if pa.chain != pb.chain:
            links.append(Link.ANY)
        elif pa.position == pb.position and pa.group == pb.group and pa.group >= 0:
            links.append(Link.OR if pa.joined is Or else Link.WITH)
        elif pa.position < pb.position:
            links.append(Link.THEN)
        elif pa.position > pb.position:
            links.append(Link.AFTER)
        else:
            return None
    composed = compose(lifted, roles, links, domain)
    if composed is None or canonical(composed) != canonical(target):
        return None
    return tuple(roles), tuple(links)


def _as_said(formula: Formula, said: set[Atom], domain: Domain) -> Formula:
    """The formula with each atom the sentence does not name, but whose opposite it names,
    written as that opposite (``!ovenOn`` as ``ovenOff``, ``lightsOn`` as ``!lightsOff``)."""
    def opposite(atom: Atom) -> Atom | None:
        other = domain.complement(atom)
        return other if isinstance(other, Atom) and atom not in said and other in said else None

    def walk(node: Formula) -> Formula:
        if isinstance(node, Not) and isinstance(node.arg, Atom) and (other := opposite(node.arg)) is not None:
            return other
        if isinstance(node, Atom) and (other := opposite(node)) is not None:
            return Not(other)
        return map_children(node, walk)

    return walk(formula)


def _step_place(places: dict, mention: Mention, domain: Domain) -> _Place | None:
    """Where a thing said as excepted is in the target: where any other of its kind is."""
    other = next((v.symbol for v in domain.values[mention.type] if v.symbol != mention.value), None)
    return places.get(_naming(mention, other))


def _places(target: Formula) -> tuple[dict[Atom, _Place], dict[Atom, list[_Place]]] | None:
    """Each atom of a target in the shapes compose builds, with its role and its place (the
    first, in pre-order), and the other places of an atom the target has in more than one."""
    places: dict[Atom, _Place] = {}
    also: dict[Atom, list[_Place]] = {}

    def put(atom: Atom, place: _Place) -> None:
        if atom not in places:
            places[atom] = place
        elif place not in (places[atom], *also.get(atom, ())):
            also.setdefault(atom, []).append(place)

    parts = target.args if isinstance(target, And) else (target,)
    chain = 0
    groups = 0

    def step_group(formula: Formula, chain: int, position: int, stay: bool = False) -> bool:
        nonlocal groups
        role = Role.STAY if stay else Role.STEP
        if isinstance(formula, Always) and not stay:
            return step_group(formula.arg, chain, position, stay=True)
        if isinstance(formula, Atom):
            put(formula, _Place(role, chain, position))
            return True
        if isinstance(formula, (Or, And)) and all(isinstance(a, Atom) for a in formula.args):
            groups += 1
            for atom in formula.args:
                put(atom, _Place(role, chain, position, groups, type(formula)))
            return True
        return False

    def walk_chain(body: Formula, chain: int) -> bool:
        position = 0
        while True:
            if isinstance(body, And):
                later = [a for a in body.args if isinstance(a, Eventually)]
                now = [a for a in body.args if not isinstance(a, Eventually)]
                if len(later) != 1 or not now:
                    return step_group(body, chain, position)
                head = now[0] if len(now) == 1 else And(tuple(now))
                if not step_group(head, chain, position):
                    return False
                body, position = later[0].arg, position + 1
                continue
            return step_group(body, chain, position)

    for part in parts:
        if isinstance(part, Eventually):
            if not walk_chain(part.arg, chain):
                return None
            chain += 1
        elif isinstance(part, Always):
            inner = part.arg.args if isinstance(part.arg, And) else (part.arg,)
            for literal in inner:
                if isinstance(literal, Not) and isinstance(literal.arg, Atom):
                    put(literal.arg, _Place(Role.AVOID))
                elif isinstance(literal, Atom):
                    put(literal, _Place(Role.KEEP))
                else:
                    return None
        elif isinstance(part, Until):
            left = part.left.args if isinstance(part.left, And) else (part.left,)
            for literal in left:
                if isinstance(literal, Not) and isinstance(literal.arg, Atom):
                    put(literal.arg, _Place(Role.OFF_UNTIL))
                elif isinstance(literal, Atom):
                    put(literal, _Place(Role.IN_UNTIL))
                else:
                    return None
            if not walk_chain(part.right, chain):
                return None
            chain += 1
        else:
            return None
    return places, also


def _conjuncts(formula: Formula) -> list[Formula]:
    """The parts of a conjunction; a formula that is none, alone."""
    return list(formula.args) if isinstance(formula, And) else [formula]


def _conjunction(parts: Sequence[Formula]) -> Formula:
    """The parts joined by "and"; one part, itself."""
    return parts[0] if len(parts) == 1 else And(tuple(parts))


def _now_and_later(step: Eventually) -> tuple[list[Formula], list[Formula]]:
    """A chain's step: what holds at once, and the steps after it."""
    parts = _conjuncts(step.arg)
    return [a for a in parts if not isinstance(a, Eventually)], [a for a in parts if isinstance(a, Eventually)]


def without_start(formula: Formula, holds_at_start) -> Formula:
    """The formula without the steps it begins with that already hold where the robot
    starts (``holds_at_start`` of a step): "you are in the red room, go to the blue room"
    is to reach the blue room. A chain that is nothing else is kept (it is the task)."""
    kept = []
    for part in _conjuncts(formula):
        while isinstance(part, Eventually) and isinstance(part.arg, And):
            now, later = _now_and_later(part)
            if len(later) != 1 or not now or not holds_at_start(_conjunction(now)):
                break
            part = later[0]
        kept.append(part)
    alone = [p for p in kept if not (isinstance(p, Eventually) and not isinstance(p.arg, And) and holds_at_start(p.arg))]
    return _conjunction(alone or kept)


def without_fetched(formula: Formula, things, kept=None) -> Formula:
    """The formula without where the robot is that fetching a thing takes it to anyway:
    "the ballot box in records, pick it up", "the laptop from the Jubilee Room to the
    Victoria Room" are the holding and the delivery alone. ``things`` says, of a literal,
    the place it has the robot in (``place``), the place the robot is in when it comes to hold
    (``beside``: where the thing lies at the start, for holding it; where it is left, for
    leaving it there) and the place the thing is fetched from (``source``), each None where
    there is none. A step of being in a place before the step that fetches a thing from there
    goes, and so does one of being in the place the step before left the robot in, unless
    ``kept(step, other)`` of it and the step it would go into (by default: where their bounds
    differ, a time said for it alone)."""
    kept = kept or (lambda step, other: step.interval != other.interval)

    def step(part: Formula) -> Formula:
        if isinstance(part, And):  # ("in any order": being there beside a delivery from there)
            parts = [step(p) for p in part.args]
            left = [p for p in parts if not (isinstance(p, Eventually) and (place := things.place(p.arg)) is not None
                                             and any(o is not p and isinstance(o, Eventually) and not kept(p, o)
                                                     and place in _sources(o, things) for o in parts))]
            return _conjunction(left)
        if not isinstance(part, Eventually):
            return part
        literals = [step(a) for a in _conjuncts(part.arg)]
        beside = {things.beside(a) for a in literals if not isinstance(a, Eventually)} - {None}
        literals = [a for a in (_past(a, part, beside, things, kept) if isinstance(a, Eventually) else a
                                for a in literals) if a is not None]
        later = [a for a in literals if isinstance(a, Eventually)]
        left = [a for a in literals if isinstance(a, Eventually) or things.place(a) is None or things.place(a) not in beside]
        now = [a for a in left if not isinstance(a, Eventually)]
        if len(now) == 1 and len(later) == 1 and not kept(part, later[0]) and \
                (place := things.place(now[0])) is not None and place in _sources(later[0], things):
            return later[0]
        return replace(part, arg=_conjunction(left))

    return step(formula)


def without_implied(formula: Formula, things, kept=None) -> Formula:
    """The formula without the literals another step of it brings about anyway:
    "bring it to the staff lounge on the second floor" is the delivery (being there is
    being on its floor); "take the hop box and bring it to the hall" is the delivery
    (delivering it is holding it first). ``things.implied(literal)`` are the literals that
    hold whenever the robot makes ``literal`` hold (the floor of the room it is in), and
    ``things.needed(literal)`` those that must have held before (holding a thing it leaves
    somewhere). A literal goes from a step where another literal of the step implies it; a
    step goes where all its literals are implied by the step before it or needed or implied
    by the step after it, and an "in any order" part goes where another part's first step
    needs or implies it; unless ``kept(step, other)`` of it and the step it goes into (by
    default: where their bounds differ), or ``things.own_step`` of it: a level, which people
    say as a step of its own ("go up to floor 2, then the meeting room"), goes only from a step
    whose other literal implies it ("the staff lounge on the second floor"). "Never A" goes
    beside "always B" where ``things.excludes(B, A)`` (two levels: "stay upstairs and never
    go down")."""
    kept = kept or (lambda step, other: step.interval != other.interval)

    def now_of(part: Formula) -> list[Formula]:
        return _now_and_later(part)[0]

    def brought(literals: Sequence[Formula], needed: bool) -> set:  # (by another step: not a level said as a step)
        return {b for a in literals for b in (a, *things.implied(a), *(things.needed(a) if needed else ()))
                if not things.own_step(b)}

    def kept_out(part: Formula, parts) -> bool:  # (G !A beside G B, where B excludes A: "stay upstairs, never go down")
        return isinstance(part, Always) and isinstance(part.arg, Not) and any(
            o is not part and isinstance(o, Always) and o.interval == part.interval
            and things.excludes(o.arg, part.arg.arg) for o in parts)

    def unbrought(parts: list[Formula]) -> list[Formula]:
        """The parts (in any order) but each "eventually A" that another part left needs or implies."""
        left = list(parts)
        for p in parts:
            if isinstance(p, Eventually) and not isinstance(p.arg, And) and any(
                    o is not p and isinstance(o, Eventually) and not kept(p, o) and p.arg in brought(now_of(o), True)
                    for o in left):
                left.remove(p)
        return left

    def step(part: Formula) -> Formula:
        if isinstance(part, And):
            parts = [step(p) for p in part.args]
            left = [p for p in unbrought(parts) if not kept_out(p, parts)]
            return _conjunction(left)
        if not isinstance(part, Eventually):
            return part
        part = replace(part, arg=_conjunction([step(a) for a in _conjuncts(part.arg)]))
        now, later = _now_and_later(part)
        now = [a for a in now if not any(b is not a and a in things.implied(b) for b in now)] or now
        later = unbrought(later)  # (after this step, in any order: one the other needs)
        if len(later) == 1 and not kept(later[0], part):  # (the step after, brought about by this one)
            after, rest = _now_and_later(later[0])
            if after and set(after) <= brought(now, False):
                later = rest
        if len(later) == 1 and now and not kept(part, later[0]) and set(now) <= brought(now_of(later[0]), True):
            return later[0]
        return replace(part, arg=_conjunction([*now, *later]))

    return step(formula)


def _past(later: Eventually, before: Eventually, beside: set, things, kept) -> Formula | None:
    """A step after one that has the robot in a place, without being in that place again:
    "take the sword (in the wings), then be in the wings" is taking it."""
    now, after = _now_and_later(later)
    if kept(later, before) or len(now) != 1 or things.place(now[0]) not in beside or len(after) > 1:
        return later
    return after[0] if after else None


def _sources(step: Formula, things) -> set:
    """The places the first step of a chain fetches a thing from."""
    return {things.source(a) for a in _now_and_later(step)[0]} - {None}
