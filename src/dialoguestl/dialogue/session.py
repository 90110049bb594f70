"""The DialogueSTL session: a sentence and demonstrations in, a short dialogue, the
formula out, with its English rendering and what each demonstration ruled out.

1. Understand the sentence; ask for a paraphrase of what is unclear and for parameters
   the sentence leaves open ("Which cube do you mean?").
2. Enumerate parametric candidates over the literals and operators; prune them with the
   task order the sentence gives (or the user confirms).
3. Keep the candidates that, at their loosest bounds, accept every positive and reject
   every negative (given, and the strict prefixes of the positives); where the best
   survivors disagree, ask the user to label a behaviour that tells them apart.
4. Fill the time bounds from the sentence or by asking; check the result on the examples.
If nothing survives, widen the search with the runner-up atoms and operators.
"""

from __future__ import annotations

import itertools
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from functools import cached_property

from dialoguestl.dialogue.questions import Exchange, Question
from dialoguestl.dialogue.users import NO_LIMIT, NOT_APPLICABLE, User
from dialoguestl.domain import DemoError, Domain
from dialoguestl.nl import Understanding, language_for
from dialoguestl.nl.normalize import InputError
from dialoguestl.nl.reading import SET_ASIDE, Lifted, Role, said_times, without_fetched, without_implied, without_start
from dialoguestl.nl.scorer import Reading
from dialoguestl.nl.understand import AtomChoice, Clause, DomainLanguage
from dialoguestl.stl import (
    INF,
    Always,
    And,
    Atom,
    Eventually,
    Formula,
    Implies,
    Not,
    Or,
    Param,
    Until,
    atoms,
    bind,
    canonical,
    parameters,
    parametrised,
    satisfies,
    to_english,
    unbounded,
)
from dialoguestl.stl.ast import children, map_children
from dialoguestl.stl.relations import LASTING, RelationKind
from dialoguestl.synth.candidates import (
    Candidate, Problem, Relation, enumerate_candidates, fill, precedes, respects, unrespected,
)
from dialoguestl.synth.select import Example, Examples, simplify

MAX_LABELS = 3
SHOWN = 6  # candidates named in "ruled out"
MAX_STEPS_PAST_DONE = 3  # a demonstration may go on this many steps after the task is done
MAX_TIME_ASKS = 3  # a bound the demonstrations contradict is asked again, at most this often
MAX_READINGS = 3  # readings the answers may rule out before the session gives up
# The scorer's reading (see run): taken at once when at least CONFIDENT and MARGIN ahead of
# the next, else asked about among the best MAX_CHOICES. Against a rules' result that uses
# every thing said: taken when at least SURE likely, or at least OVERRIDE likely with the
# rules' formula less than KEEP_RULES; else the person is asked, the rules' formula first.
CONFIDENT = 0.6
MARGIN = 0.25
MAX_CHOICES = 3
OVERRIDE = 0.75
KEEP_RULES = 0.05
SURE = 0.9
LIKELY = 0.6  # the scorer's best reading on the words alone, to be taken before the rules ask anything
UNLIKELY = 0.05  # readings the demonstrations allow that together are less likely than this are not taken unasked
ASIDE_SURE = 0.5  # a thing said is set aside as no part of the task unasked only where its role is this likely
MAX_ASIDE = 2  # things set aside at once that are asked about (each of their roles tried)
MAX_PARAPHRASES = 2  # a phrase not understood is asked again once, in other words, then the session stops
BEAM = 12
MAX_PROBE_PLACES = 120  # where a behaviour to label may differ from the demonstrations, at most
_TIMING = frozenset({RelationKind.BEFORE, RelationKind.AFTER, RelationKind.UNTIL, RelationKind.ONCE})  # timed against


class SessionError(ValueError):
    """The dialogue could not find a formula; says why."""


def _repeats(understanding: Understanding, settled: list[AtomChoice | None], dropped: list[int]) -> list[int]:
    """Clauses that say again what the clause they are joined to says: "the top right
    corner, (8,0)", "take the key to (3,0) and put it down there", "grab one of the items:
    the key, ...": the same atom, with the same sign, joined by 'and', 'or' or 'then' (a
    state said twice in a row holds once; later, after another, it is a task again). Of a
    state reached and one kept ("sit down and stay seated"), the one kept stays."""
    repeated: list[int] = []
    for connective in understanding.connectives:
        pair = (connective.first, connective.second)
        if connective.operator not in ("&", "|") or any(i in dropped or i in repeated for i in pair):
            continue
        (a, b), (first, second) = (settled[i] for i in pair), (understanding.clauses[i] for i in pair)
        if a.atom is not None and a.atom == b.atom and first.negated == second.negated:
            if first.persists != second.persists:  # "fetch the box and hold onto it": the one kept
                repeated.append(first.index if second.persists else second.index)
                continue
            # the one that said less (its parameters came from the other, or an answer), else the later
            said_less = [c.index for c in (first, second) if c.top.atom is None]
            repeated.append(said_less[0] if len(said_less) == 1 else max(pair))
    return repeated


def _steps_towards(understanding: Understanding, settled: list[AtomChoice | None], dropped: list[int]) -> list[int]:
    """Clauses that are a step of the act they are joined to by 'and': "take the key and
    drop it at (2,5)", "go to (2,5) and put the key down there": the later atom says all the
    earlier one does (its parameters) and more, so the earlier is how it is done. Steps
    told one after another ("pick up the key, then drop it at (2,5)") stay steps."""
    steps: list[int] = []
    for connective in understanding.connectives:
        earlier, later = connective.first, connective.second
        if connective.kind != RelationKind.AND or earlier > later or {earlier, later} & {*dropped, *steps}:
            continue
        a, b = settled[earlier], settled[later]
        first, second = understanding.clauses[earlier], understanding.clauses[later]
        if a.atom is None or b.atom is None or first.negated or second.negated or first.persists:
            continue
        if a.args and a.name != b.name and set(a.args) < set(b.args):
            steps.append(earlier)
    return steps


class _Rejected(Exception):
    """The answers rule out the candidate being filled in; another is tried."""

    def __init__(self, reason: str, question: str | None = None) -> None:
        super().__init__(reason)
        self.reason = reason
        self.question = question  # a question answered "does not apply": any candidate asking it is not the task


@dataclass
class Result:
    formula: Formula
    english: str
    enumerated: int
    exchanges: list[Exchange]
    ruled_out: list[tuple[str, str]]  # (candidate, the example that rules it out)
    seconds: float = 0.0
    understanding: Understanding | None = None
    notes: list[str] = field(default_factory=list)  # what the person should know about how it was read

    @property
    def interactions(self) -> int:
        return len(self.exchanges)

    def to_json(self) -> dict:
        return {
            "formula": str(self.formula),
            "english": self.english,
            "enumerated": self.enumerated,
            "interactions": self.interactions,
            "questions": [e.to_json() for e in self.exchanges],
            "ruled_out": [{"candidate": c, "by": why} for c, why in self.ruled_out],
            "notes": self.notes,
            "seconds": self.seconds,
        }


@dataclass
class _Task:
    """The literals and relations read from the sentence, after the first questions."""

    literals: list[Formula]
    clauses: list[int | None]  # the clause of each literal (None: the else condition)
    relations: list[Relation]
    operators: list[str]
    conditions: set[int] = field(default_factory=set)
    allow_always: bool = False
    adverbs: int = 0
    negations: int = 0
    constraints: set[int] = field(default_factory=set)  # to hold throughout: "never ...", "always ..."
    optional_constraints: set[int] = field(default_factory=set)  # may be either a constraint or a goal
    stays: set[int] = field(default_factory=set)  # goals kept a while once reached ("for 5 seconds")
    any_order: bool = False


def check_demos(domain: Domain, positives: Sequence[Sequence[str]], negatives: Sequence[Sequence[str]],
                overrides: dict | None = None) -> None:
    """Replay every demonstration; a DemoError names the one that fails ("positive demo 2:
    step 3: ...")."""
    for kind, demos in (("positive", positives), ("negative", negatives)):
        for number, demo in enumerate(demos, start=1):
            try:
                domain.replay(list(demo), overrides)
            except DemoError as error:
                raise DemoError(f"{kind} demo {number}: {error}") from None


def _words_of(question: Question) -> tuple:
    """What the person sees of a question."""
    return question.kind, question.text, question.choice_names


class Session:
    def __init__(
        self,
        domain: Domain,
        sentence: str,
        positives: Sequence[Sequence[str]],
        user: User,
        negatives: Sequence[Sequence[str]] = (),
        overrides: dict | None = None,
        language: DomainLanguage | None = None,
        untimed: bool | None = None,
    ) -> None:
        if not positives:
            raise SessionError("give at least one demonstration of the task")
        self.domain = domain
        self.sentence = sentence
        self.user = user
        self.overrides = dict(overrides or {})
        self.language = language or language_for(domain)
        self.untimed = domain.untimed if untimed is None else untimed  # no time limits: every bound is inf
        self.exchanges: list[Exchange] = []
        self.rejected: list[str] = []  # why each candidate the answers ruled out was
        self.inapplicable: set[str] = set()  # the questions answered "does not apply"
        self.answered: dict[str, int | float] = {}  # time question -> the answer, for the next reading
        self.unordered: list[tuple] = []  # literal pairs the person said neither comes before the other
        self.answers: dict[Question, object] = {}  # every question asked, with its answer
        self.worded: dict[tuple, Question] = {}  # each question asked, by what the person saw of it
        check_demos(domain, positives, negatives, self.overrides)
        self.examples = Examples.from_demos(domain, self.overrides, positives, negatives)
        self.positives = [tuple(d) for d in positives]

    def ask(self, question: Question) -> object:
        """The person's answer; a question asked before (the same words, about the same
        things: another reading may come to it again) is answered as it was, not asked twice."""
        if question in self.answers:
            return self.answers[question]
        answer = self.user.ask(question)
        self.exchanges.append(Exchange(question, answer))
        self.answers[question] = answer
        self.worded.setdefault(_words_of(question), question)
        return answer

    def _unlike_before(self, question: Question, reworded: Callable[[], Question]) -> Question:
        """The question, or, where the person was asked the same words about other things
        (another reading grounds the same phrases otherwise), ``reworded()``: never the same
        words twice for two questions."""
        earlier = self.worded.get(_words_of(question))
        return question if earlier is None or earlier == question else reworded()

    # --- the dialogue ---------------------------------------------------------------

    def run(self) -> Result:
        """The rules' reading, weighed against the readings of what the sentence names
        where it can be lifted (a world whose things each stand for one atom): a reading
        that leaves a thing said unused, or that the demonstrations rule out, gives way to
        the scorer's best reading that the demonstrations allow, asked about when it is not
        clearly ahead. (A reading is a shape; in a timed world its bounds are the times the
        sentence says, else asked.)"""
        start = time.perf_counter()
        lifted = self.language.lift(self.sentence)
        if lifted is not None and (sure := self._read_when_sure(lifted, start)) is not None:
            return sure
        try:
            result, failure = self._read_by_rules(start), None
        except SessionError as error:
            if lifted is None:
                raise
            result, failure = None, error
        if lifted is None:
            return self._concise(result)
        taken = self._read_by_mentions(lifted, result, start)
        if taken is not None:
            return taken
        if failure is not None:
            raise failure
        return self._concise(result)

    def _read_when_sure(self, lifted: Lifted, start: float) -> Result | None:
        """The scorer's best reading before the rules ask anything, where it is sure: likely
        on the words alone, sure among those the demonstrations allow, and setting nothing
        said aside that it is unsure of; else None (the rules' reading, weighed against it)."""
        if self.language.lifter.names_unlifted(lifted):
            return None  # (the rules may read what the lifting did not)
        readings = self._placing(self._started(self.language.readings(lifted), lifted), lifted)
        allowed, ruled_out = self._allowed(readings, lifted)
        mass = sum(r.probability for r in allowed)
        if not allowed or allowed[0].probability < LIKELY or allowed[0].probability < SURE * mass:
            return None
        best = allowed[0]
        if any(role == Role.NONE and odds < ASIDE_SURE for role, odds in zip(best.roles, best.odds)):
            return None
        return self._reading_result(lifted, best, readings, ruled_out, start)

    def _read_by_mentions(self, lifted: Lifted, ruled: Result | None, start: float) -> Result | None:
        """The scorer's reading if the rules' result leaves a thing said unused, is
        ruled out, or is far less likely; None to keep the rules' result."""
        readings = self._started(self.language.readings(lifted), lifted)
        readings = self._placing(readings, lifted) or readings
        if not readings:
            return self._read_next(lifted, ruled, start)
        allowed, ruled_out = self._allowed(readings, lifted)
        if not allowed:
            return self._read_next(lifted, ruled, start)
        mass = sum(r.probability for r in allowed)
        allowed = [replace(r, probability=r.probability / mass) for r in allowed]
        best = allowed[0]
        if mass < UNLIKELY:  # what the demonstrations leave, the scorer found unlikely: asked, not taken
            best = replace(best, probability=min(best.probability, mass))
        if ruled is not None:
            shape = unbounded(ruled.formula)  # (a reading's bounds are filled in last)
            rules = canonical(shape)
            used = set(atoms(ruled.formula))
            said = {m.atom for m in lifted.mentions} | {atom for m in lifted.mentions for atom in m.covers} | {
                other for m in lifted.mentions if isinstance(other := self.domain.complement(m.atom), Atom)}
            missed = {t for atom in used for t in self._things(atom)} - {t for atom in said for t in self._things(atom)}
            if any(self.language.lifter.names(thing, lifted) for thing in missed):
                return None  # (the rules read a thing said that the lifting did not: theirs is the fuller reading)
            if rules == canonical(best.formula) or canonical(self._concise_formula(shape)[1]) == canonical(
                    best.formula):  # the same shape (or the same less where it starts and what fetching brings)
                given = self._given_a_part(lifted, best)
                if given is not None:
                    return self._reading_result(lifted, given, readings, ruled_out, start)
                if rules == canonical(best.formula) and self.untimed:
                    return None
                # (in a timed world, each time said goes to the bound nearest it, the reading's, not its clause's)
                return self._reading_result(lifted, best, readings, ruled_out, start)
            unused = [m for m, role in zip(lifted.mentions, best.roles)
                      if m.atom not in used and role not in SET_ASIDE and role != Role.EXCEPT]
            likely = next((r.probability for r in allowed if canonical(r.formula) == rules), 0.0)
            if not unused and best.probability < SURE and (likely >= KEEP_RULES or best.probability < OVERRIDE):
                # the rules' reading and the scorer's disagree, neither clearly ahead: ask, the rules' first
                rules_reading = Reading(shape, 0.0, tuple(Role.STEP for _ in lifted.mentions), ())
                allowed = [rules_reading, *(r for r in allowed if canonical(r.formula) != rules)]
                best = replace(best, probability=0.0)  # (so that the question is asked)
        chosen = best
        if best.probability < CONFIDENT or (len(allowed) > 1 and best.probability - allowed[1].probability < MARGIN):
            shown = _distinct(allowed)[:MAX_CHOICES]
            texts = [to_english(r.formula, self.domain.phrases(r.formula)) for r in shown]
            answer = self.ask(Question(
                "reading", "Which of these do you mean?", about=(self.sentence,),
                choices=(*(str(r.formula) for r in shown), NOT_APPLICABLE),
                choice_names=(*texts, "none of these"),
            ))
            if answer == NOT_APPLICABLE:
                return None
            chosen = next(r for r in shown if str(r.formula) == answer)
            if ruled is not None and chosen.formula == unbounded(ruled.formula):
                return ruled
        else:
            chosen = self._given_a_part(lifted, chosen) or chosen
        return self._reading_result(lifted, chosen, readings, ruled_out, start)

    def _given_a_part(self, lifted: Lifted, reading: Reading) -> Reading | None:
        """Where ``reading`` sets a thing said aside as no part of the task though the scorer
        is not sure of that, the readings that give it a part, each role tried, that the
        demonstrations allow, put beside it as a choice: the one chosen if it is another,
        else None (a thing said is not dropped unasked)."""
        unsure = [m for m, (role, odds) in enumerate(zip(reading.roles, reading.odds))
                  if role == Role.NONE and odds < ASIDE_SURE]
        if not unsure or len(unsure) > MAX_ASIDE:
            return None
        others = [r for r in self._started(self.language.alternatives(lifted, reading, unsure), lifted)
                  if canonical(r.formula) != canonical(reading.formula)]
        others = _distinct(self._allowed(self._placing(others, lifted), lifted)[0])[:MAX_CHOICES - 1]
        if not others:
            return None
        shown = [reading, *others]
        said = "', '".join(" ".join(lifted.tokens[lifted.mentions[m].start:lifted.mentions[m].end]) for m in unsure)
        answer = self.ask(Question(
            "reading", f"Is '{said}' part of the task? Which of these do you mean?", about=(self.sentence,),
            choices=(*(str(r.formula) for r in shown), NOT_APPLICABLE),
            choice_names=(*(to_english(r.formula, self.domain.phrases(r.formula)) for r in shown), "none of these"),
        ))
        return next((r for r in others if str(r.formula) == answer), None)

    def _placing(self, readings: list[Reading], lifted: Lifted) -> list[Reading]:
        """The readings that give each time said a bound (in an untimed world, all): one that
        leaves a time said to no bound leaves a thing said unused."""
        if self.untimed:
            return readings
        return [r for r in readings if not said_times(parametrised(r.formula), lifted, r.roles)[1]]

    def _allowed(self, readings: list[Reading], lifted: Lifted) -> tuple[list[Reading], list[tuple[str, str]]]:
        """The readings the demonstrations allow, and the first of those they rule out, each
        with the demonstration that does."""
        verdicts = self.examples.ruling_out_each([self._as_checked(r, lifted) for r in readings])
        allowed = [r for r, wrong in zip(readings, verdicts) if wrong is None]
        ruled_out = [(str(r.formula), self.examples.items[wrong].description)
                     for r, wrong in zip(readings, verdicts) if wrong is not None][:SHOWN]
        return allowed, ruled_out

    def _read_next(self, lifted: Lifted, ruled: Result | None, start: float) -> Result | None:
        """The next lifting's reading, if there is one (a thing carried there, not put down)."""
        return None if lifted.plain is None else self._read_by_mentions(lifted.plain, ruled, start)

    def _things(self, atom: Atom) -> tuple:
        """What an atom names: each argument with its type (itemIn(mug, office): the mug, an
        item, and the office, a room), or the atom itself where it has none (a device's state)."""
        params = self.domain.atom_specs[atom.name].params
        return tuple((param.type, arg) for param, arg in zip(params, atom.args)) or (atom.name,)

    def _as_checked(self, reading: Reading, lifted: Lifted) -> Formula:
        """A reading as the demonstrations judge it: in a timed world, with the times the
        sentence says and the others at their loosest."""
        if self.untimed:
            return reading.formula
        formula = parametrised(reading.formula)
        return self.examples.loosest(bind(formula, said_times(formula, lifted, reading.roles)[0]))

    def _reading_result(self, lifted: Lifted, chosen: Reading, readings: list, ruled_out: list,
                        start: float) -> Result | None:
        kept = set(atoms(chosen.formula))
        notes = [f"'{' '.join(lifted.tokens[m.start:m.end])}' was read as {SET_ASIDE[role]}"
                 for m, role in zip(lifted.mentions, chosen.roles) if role in SET_ASIDE and m.atom not in kept]
        formula = chosen.formula
        if not self.untimed:  # its bounds: the times the sentence says, else asked
            formula = parametrised(formula)
            said, _ = said_times(formula, lifted, chosen.roles)
            # (a step fetching a thing takes the robot to goes where no time was said for it alone)
            concise = self._brought_anyway(formula, lambda step, other: step.interval.hi.name in said)
            notes += self._notes(formula, formula, concise)
            formula = concise
            try:
                formula = self._fill_bounds(formula, lambda node, role: said.get(node.interval.hi.name))
            except _Rejected as rejected:
                self.rejected.append(rejected.reason)
                return None
        formula = _states_first(formula)
        english = to_english(formula, self.domain.phrases(formula))
        return Result(formula, english, len(readings), self.exchanges, ruled_out, time.perf_counter() - start,
                      None, notes)

    def _holds_at_start(self, formula: Formula) -> bool:
        """Whether ``formula`` holds where every positive demonstration starts."""
        firsts = [trace[0] for example, trace in zip(self.examples.items, self.examples.traces)
                  if example.accept and not example.prefix]
        return bool(firsts) and all(satisfies(formula, self.domain.signals([state], formula)) for state in firsts)

    @cached_property
    def _fetching(self) -> _Fetching:
        return _Fetching(self.domain, self.language.lifter, self._holds_at_start, self.untimed)

    def _concise_formula(self, formula: Formula) -> tuple[Formula, Formula]:
        """The formula without the steps it begins with that hold where the robot starts, and
        that without what fetching a thing or another step brings about anyway (in a timed
        world, where the bounds are not known yet, only beside the thing's step): both."""
        started = without_start(formula, self._holds_at_start)
        return started, self._brought_anyway(started, None if self.untimed else _keep_every_step)

    def _brought_anyway(self, formula: Formula, kept) -> Formula:
        """The formula without the steps fetching a thing or another step brings about anyway
        (:func:`nl.reading.without_fetched`, :func:`nl.reading.without_implied`), but those
        ``kept`` keeps."""
        return without_implied(without_fetched(formula, self._fetching, kept), self._fetching, kept)

    def _concise(self, result: Result) -> Result:
        """The rules' result as concise as the scorer's readings are (see _concise_formula),
        each thing set aside said in a note."""
        started, formula = self._concise_formula(result.formula)
        if formula == result.formula:
            return result
        return replace(result, formula=formula, english=to_english(formula, self.domain.phrases(formula)),
                       notes=[*result.notes, *self._notes(result.formula, started, formula)])

    def _notes(self, said: Formula, started: Formula, concise: Formula) -> list[str]:
        """What the notes say of the atoms set aside from ``said``: those gone by ``started``
        as where the robot starts, those gone after by ``concise`` as where a thing is or as
        what another step brings about."""
        def english(atom: Atom) -> str:
            return to_english(atom, self.domain.phrases(atom))

        def gone(before: Formula, after: Formula) -> list[Atom]:
            return sorted(set(atoms(before)) - set(atoms(after)), key=str)

        return [*(f"'{english(a)}' holds where the task starts, so it was read as where the robot starts"
                  for a in gone(said, started)),
                *(f"'{english(a)}' is where fetching the thing takes the robot, so it was read as where the thing is"
                  if self._fetching.place(a) is not None else
                  f"'{english(a)}' comes with another step of the task, so it is no step of its own"
                  for a in gone(started, concise))]

    def _started(self, readings: list[Reading], lifted: Lifted) -> list[Reading]:
        """The readings with the steps they begin with that hold at the start set aside as
        where the robot starts (see :func:`nl.reading.without_start`), and the places fetching
        a thing takes the robot anyway as where the thing is (:func:`nl.reading.without_fetched`);
        readings that become one are one."""
        merged: dict[Formula, Reading] = {}
        for reading in readings:
            started, formula = self._concise_formula(reading.formula)
            gone = set(atoms(reading.formula)) - set(atoms(started))
            fetched = {a for a in set(atoms(started)) - set(atoms(formula))
                       if a.name != self._fetching.holding}  # (a thing held before it is left: still said)
            sources = {self._fetching.source(a) for a in atoms(formula)} - {None}
            roles = tuple(Role.START if m.atom in gone else Role.PLACE if m.atom in fetched or (
                role == Role.START and self._fetching.place(m.atom) in sources and not self._holds_at_start(m.atom))
                else role for m, role in zip(lifted.mentions, reading.roles))  # ("the laptop from the office":
            if formula != reading.formula or roles != reading.roles:  # where it lies, not where the robot starts)
                reading = replace(reading, formula=formula, roles=roles)
            # (a reading that says where it starts is the same task: its odds add; one that says
            # where a thing is fetched from stays a reading of its own, as sure as before)
            key = canonical(formula) if formula == started else (canonical(formula), len(merged))
            if key in merged:
                merged[key] = replace(merged[key], probability=merged[key].probability + reading.probability)
            else:
                merged[key] = reading
        return sorted(merged.values(), key=lambda r: -r.probability)

    def _read_by_rules(self, start: float) -> Result:
        understanding = self.understanding = self.language.understand(self.sentence)
        if not understanding.clauses:
            raise SessionError("the sentence names no task")
        settled = [self._settle_atom(clause, understanding) for clause in understanding.clauses]
        # "the stove first - put it out, then ...": what a bare name stands for, before repeats are found
        settled = [choice if choice is None else self._brought_about(clause, choice)
                   for clause, choice in zip(understanding.clauses, settled)]
        dropped = [clause.index for clause, choice in zip(understanding.clauses, settled) if choice is None]
        dropped += _repeats(understanding, settled, dropped)
        dropped += _steps_towards(understanding, settled, dropped)
        if dropped:  # the user said these are not part of the task, or they say again what another says
            dropped.sort()
            understanding = self.understanding = understanding.without(dropped)
            settled = [choice for index, choice in enumerate(settled) if index not in dropped]
            if not understanding.clauses:
                raise SessionError("the sentence names no task")
        enumerated = 0
        tried = []
        for choice in self._beam(understanding, settled):
            task = self._task(understanding, choice)
            candidates = self._candidates(task)
            enumerated += len(candidates)
            order = self._order(understanding, task, candidates)
            ordered = [c for c in candidates if respects(c.formula, order)] or candidates
            # neither first, the person said: not one that puts either first (if any does not)
            ordered = [c for c in ordered if not any(precedes(c.formula, a, b) is not None
                                                     for a, b in self.unordered)] or ordered
            survivors, notes = self._survivors(ordered), []
            if not survivors:
                survivors, notes = self._survivors_past_done(ordered)
            tried.append((task, ordered))
            if self.inapplicable:
                survivors = [c for c in survivors if not self._asks_inapplicable(c)]
            while survivors:
                chosen = self._disambiguate(survivors)
                try:
                    formula = self._bounds_of(chosen, task, understanding)
                except _Rejected as rejected:  # the answers say it is another task: the next reading
                    self.rejected.append(rejected.reason)
                    if len(self.rejected) == MAX_READINGS:  # enough asking: say what went wrong
                        raise SessionError("; and before that, ".join(reversed(self.rejected))) from None
                    if rejected.question is not None:
                        self.inapplicable.add(rejected.question)
                    survivors = [c for c in survivors if c is not chosen and not self._asks_inapplicable(c)]
                    continue
                ruled_out = self._ruled_out(candidates, chosen, order)
                english = to_english(formula, self.domain.phrases(formula))
                return Result(formula, english, enumerated, self.exchanges, ruled_out,
                              time.perf_counter() - start, understanding, notes)
        if self.rejected:  # readings the answers ruled out, the last one tried first
            raise SessionError("; and before that, ".join(reversed(self.rejected)))
        raise SessionError(self._why_not(tried))

    def _settle_atom(self, clause: Clause, understanding: Understanding) -> AtomChoice | None:
        """The clause's atom, after a paraphrase question if unclear and argument questions;
        None if the user answers that the clause is not part of the task."""
        choice = clause.top
        slots = clause.slots
        if clause.unclear:
            reread = self._paraphrased(clause, understanding)
            if reread is None:
                return None
            choice, slots = reread.top, reread.slots
        if choice.atom is None and slots:
            beside = self._said_beside(clause, understanding, choice, slots)
            if beside is not None:
                return beside
            args = list(choice.args)
            taken = tuple(c.top.args for c in understanding.clauses if c.top.name == choice.name and c is not clause)
            whichever = None  # "pick up any box": the position of the parameter any value of which will do
            for position, slot in enumerate(slots):
                if slot.value is not None:
                    continue
                if slot.source == "any" and whichever is None:
                    whichever, args[position] = position, slot.choices[0]
                    continue
                names = tuple(self.domain.english(slot.type, v) for v in slot.choices)
                question = Question(
                    "argument", slot.question or f"Which {slot.param} do you mean?", slot=f"{choice.name}.{slot.param}",
                    about=(clause.text,), choices=slot.choices, choice_names=names, atom=choice.name,
                    position=position, taken=tuple(a[position] for a in taken if a[position] is not None),
                )
                # (asked in those words for another clause: which one this is about, said)
                answer = self.ask(self._unlike_before(question, lambda: replace(
                    question, text=f"In '{clause.text}', {question.text[:1].lower()}{question.text[1:]}")))
                if answer == NOT_APPLICABLE:  # not this atom at all: the likeliest one that is complete, if any
                    return next((a for a in clause.atoms[1:] if a.atom is not None), None)
                args[position] = answer
            alternatives = () if whichever is None else tuple(
                (*args[:whichever], value, *args[whichever + 1:]) for value in slots[whichever].choices)
            choice = AtomChoice(choice.name, choice.probability, tuple(args), alternatives)
        return choice

    def _paraphrased(self, clause: Clause, understanding: Understanding) -> Clause | None:
        """The clause as the person says it again, asked until it is understood (at most
        MAX_PARAPHRASES times); None if they answer that it is not part of the task."""
        grounded = tuple(c.top.atom for c in understanding.clauses if not c.unclear and c.top.atom is not None)
        said = [clause.text]
        for _ in range(MAX_PARAPHRASES):
            if len(said) == 1:
                text = f"I don't understand '{clause.text}'. Could you say it another way? (or 'not part of the task')"
            else:
                text = (f"I don't understand '{said[-1]}' either. Could you say '{clause.text}' in other words? "
                        "(or 'not part of the task')")
            answer = self.ask(Question("paraphrase", text, about=(clause.text,), grounded=grounded))
            if answer == NOT_APPLICABLE:
                return None
            said.append(str(answer))
            try:
                reread = self.language.understand(said[-1])
            except InputError:  # no words in it ("12", "!!")
                continue
            first = next(iter(reread.clauses), None)
            if first is not None and (first.top.atom is not None or first.slots):
                return first
        tried = ", ".join(f"'{text}'" for text in said[1:])
        raise SessionError(f"I could not understand '{clause.text}' (nor {tried}); say the task in other words")

    def _said_beside(self, clause: Clause, understanding: Understanding, choice: AtomChoice,
                     slots) -> AtomChoice | None:
        """The same act said beside it with what it leaves open: "carry the key to (3,0)
        and set it down", "head to the far corner, (8,0)": a clause joined by 'and', 'or'
        or 'then' with the same atom, complete, agreeing on every parameter this clause
        says, where this one leaves a parameter open that nothing in its words narrows."""
        for connective in understanding.connectives:
            if connective.operator not in ("&", "|") or clause.index not in (connective.first, connective.second):
                continue
            other = understanding.clauses[connective.first + connective.second - clause.index]
            top = other.top
            if top.name != choice.name or top.atom is None or other.negated != clause.negated:
                continue
            fits = all(
                value == slot.value if slot.value is not None
                else len(slot.choices) == len(self.domain.values[slot.type]) and value in slot.choices
                for slot, value in zip(slots, top.args)
            )
            if fits:
                return AtomChoice(choice.name, choice.probability, top.args)
        return None

    def _brought_about(self, clause: Clause, choice: AtomChoice) -> AtomChoice:
        """"The door first, then the charger" names the door, not what to do with it: if
        the chosen state already holds at the start of every positive demonstration and
        its opposite does not, but every one brings the opposite about, the task is the
        opposite. A clause that says what to do, or a condition, keeps its atom."""
        atom = choice.atom
        if not clause.bare or clause.negated or atom is None or clause.index in _conditions(self.understanding):
            return choice
        other = self.domain.complement(atom)
        if not isinstance(other, Atom):
            return choice

        def holds(a: Atom, state) -> bool:
            return self.domain.signal(a, state) >= 0

        # the positive demonstrations, as the examples replayed them (no label is asked yet)
        traces = [t for example, t in zip(self.examples.items, self.examples.traces) if example.accept]
        if all(holds(atom, t[0]) and not holds(other, t[0]) and any(holds(other, s) for s in t) for t in traces):
            return AtomChoice(other.name, choice.probability, other.args)
        if traces and all(all(holds(atom, s) for s in t) for t in traces):
            # "the desk, then (8,1)": nothing changes the desk, so its name means something the
            # demonstrations do bring about (going to it), the likeliest other reading that does
            for alternative in clause.atoms[1:]:
                if alternative.atom is not None and all(
                        not holds(alternative.atom, t[0]) and any(holds(alternative.atom, s) for s in t) for t in traces):
                    return alternative
        return choice

    def _beam(self, understanding: Understanding, settled: list[AtomChoice]):
        """Atom choices per clause: the settled ones, then runner-ups by probability."""
        yield settled
        alternatives = []
        for index, clause in enumerate(understanding.clauses):
            for other in clause.atoms[1:3]:
                if other.atom is not None:
                    alternatives.append((settled[index].probability - other.probability, index, other))
        alternatives.sort(key=lambda item: item[0])
        for count, (_, index, other) in enumerate(alternatives):
            if count >= BEAM:
                return
            choice = list(settled)
            choice[index] = other
            yield choice

    def _task(self, understanding: Understanding, choice: list[AtomChoice]) -> _Task:
        """The literals, relations and operators of one choice of atoms."""
        literals, owners = [], []
        negated = [c.negated for c in understanding.clauses]
        conditions = _conditions(understanding)
        for index, (clause, atom_choice) in enumerate(zip(understanding.clauses, choice)):
            atom = atom_choice.atom
            opposite = self.domain.complement(atom) if negated[index] and index in conditions else None
            if isinstance(opposite, Atom):
                atom, negated[index] = opposite, False  # "if the oven is not off": it is on
            if len(atom_choice.alternatives) > 1:  # "any box": whichever of them
                atom = Or(tuple(Atom(atom_choice.name, args) for args in atom_choice.alternatives))
            literals.append(Not(atom) if negated[index] else atom)
            owners.append(clause.index)
        task = _Task(literals, owners, [], [])
        for k in understanding.connectives:
            if k.kind == RelationKind.ELSE:
                condition = literals[k.first]
                base = condition.arg if isinstance(condition, Not) else condition
                opposite = base if isinstance(condition, Not) else self.domain.complement(base)
                task.literals.append(opposite)
                task.clauses.append(None)
                extra = len(task.literals) - 1
                task.relations.append(Relation(RelationKind.ELSE, extra, k.second))
                task.conditions |= {k.first, extra}
                task.operators += ["->", "&"]
                continue
            task.relations.append(Relation(k.kind, k.first, k.second, k.denied))
            task.operators.append(k.operator)
            if k.kind == RelationKind.IF:
                task.conditions.add(k.first)
        while len(task.operators) < len(task.literals) - 1:
            task.operators.append("&")
        task.operators = task.operators[: max(len(task.literals) - 1, 0)]
        task.negations = sum(negated)
        task.adverbs = len(understanding.adverbs)
        task.allow_always = any(a.operator == "G" for a in understanding.adverbs) or (
            len(literals) == 1 and negated[0]
        )
        self._roles(understanding, task, negated)
        return task

    def _roles(self, understanding: Understanding, task: _Task, negated: list[bool]) -> None:
        """Which literals are constraints (to hold throughout), which goals are to be kept a
        while once reached, and whether the order is free."""
        clauses = understanding.clauses
        free = [i for i, c in enumerate(clauses) if i not in task.conditions]
        # "eventually A, and from then on always A": reached, then kept (not a constraint)
        # (untimed, "get there and stay forever" too: kept, the "forever" says for how long;
        # with time bounds, what the time questions answer tells the two apart)
        reached_kept = {i for i in free if not negated[i] and (
            {"F", "G"} <= set(clauses[i].adverbs) or (
                self.untimed and "G" in clauses[i].adverbs and clauses[i].persists and not clauses[i].held_on))}
        always = {i for i in free if "G" in clauses[i].adverbs} - reached_kept
        task.constraints = {i for i in always if negated[i]}  # "never A": throughout, whatever else
        task.optional_constraints = always - task.constraints  # "always A": a constraint, or a response
        if self.untimed:  # "stay on floor 2 and reach landmark 2": kept from the start, if it holds there
            until = {r.first for r in task.relations if r.kind in LASTING}  # (kept until: the until says)
            task.optional_constraints |= {i for i in free if clauses[i].held_on and not negated[i]} - reached_kept - until
        # "stay out of the rug until you sit": what is kept off until something is no constraint
        kept_off = {r.first for r in task.relations if r.kind == RelationKind.UNTIL}
        others = [i for i in free if i not in always and i not in kept_off]
        if any(not negated[i] for i in others) or kept_off & set(free):
            # "get the key without touching the stove": a negated task beside a goal is most
            # likely a constraint; the demonstrations and the answers may still say otherwise
            beside = {i for i in others if negated[i]}
            if self.untimed:  # no time question can tell it apart from a later "not A": a constraint,
                # unless the sentence times it against another task ("not A before B")
                timed = {i for r in task.relations if r.kind in _TIMING for i in (r.first, r.second)}
                task.constraints |= beside - timed
            else:
                task.optional_constraints |= beside
        else:
            task.constraints |= {i for i in others if negated[i]}  # only negated tasks: all constraints
        held = {t.clause for t in understanding.times if t.kind == "for" and t.clause is not None}
        lasting = {r.first for r in task.relations if r.kind in LASTING}  # kept until: the until says
        held |= {c.index for c in clauses if c.persists and c.index not in lasting}
        task.stays = {i for i in free if i in held and i not in always and not negated[i]} | reached_kept
        task.any_order = understanding.any_order

    def _candidates(self, task: _Task) -> list[Candidate]:
        problem = Problem(
            tuple(task.literals), tuple(task.operators), tuple(task.relations), task.allow_always,
            task.adverbs, task.negations, frozenset(task.conditions), frozenset(task.constraints),
            frozenset(task.optional_constraints), frozenset(task.stays), task.any_order,
        )
        return [
            Candidate(fill(c.formula, task.literals), c.size, c.prior) for c in enumerate_candidates(problem)
            if not (self.untimed and _eventual_until(c.formula))
        ]

    def _order(self, understanding: Understanding, task: _Task, candidates: list[Candidate]) -> list[tuple]:
        """(earlier, later) literal pairs: from the sentence, else asked where it matters."""
        index_of = {clause: i for i, clause in enumerate(task.clauses) if clause is not None}
        pairs = [(task.literals[index_of[a]], task.literals[index_of[b]]) for a, b in understanding.order
                 if a in index_of and b in index_of]
        held = task.constraints | task.optional_constraints  # a constraint holds throughout: no order
        for relation in task.relations:
            if relation.kind != RelationKind.AND or task.any_order or {relation.first, relation.second} & held:
                continue  # ("in any order": nothing to ask)
            a, b = task.literals[relation.first], task.literals[relation.second]
            if a == b:  # two clauses that say one thing: neither comes first (never "should A happen before A?")
                self.unordered.append((a, b))
                continue
            if any({x, y} == {a, b} for x, y in pairs):
                continue
            views = {precedes(c.formula, a, b) for c in candidates[:BEAM]}
            if len(views) < 2:
                continue
            phrases = {a: self._phrase(task, relation.first), b: self._phrase(task, relation.second)}
            if self.ask(self._order_question(a, b, phrases)):
                pairs.append((a, b))
            elif self.ask(self._order_question(b, a, phrases)):
                pairs.append((b, a))
            else:
                self.unordered.append((a, b))
        return pairs

    def _order_question(self, first, second, phrases: dict) -> Question:
        """Should ``first`` happen before ``second``? In the sentence's words, or, where those
        words were asked about other things, in the world's words for the two."""
        def worded(a: str, b: str) -> Question:
            return Question("order", f"Should '{a}' happen before '{b}'?", about=(a, b), first=first, second=second)

        def in_the_worlds_words() -> Question:
            a, b = (to_english(x, self.domain.phrases(x)).rstrip(".").lower() for x in (first, second))
            return worded(a, b)

        return self._unlike_before(worded(phrases[first], phrases[second]), in_the_worlds_words)

    def _phrase(self, task: _Task, literal: int) -> str:
        clause = task.clauses[literal]
        return str(task.literals[literal]) if clause is None else self.understanding.clauses[clause].text

    def _survivors(self, candidates: list[Candidate]) -> list[Candidate]:
        wrong = self.examples.ruling_out_each([self.examples.loosest(c.formula) for c in candidates])
        return [c for c, index in zip(candidates, wrong) if index is None]

    def _survivors_past_done(self, candidates: list[Candidate]) -> tuple[list[Candidate], list[str]]:
        """If nothing fits strictly: the candidates that fit when each positive
        demonstration may go on a few steps after the task is done (the fewest such steps
        first), and a note for each demonstration that does."""
        fits = []
        for candidate in candidates:
            past = self.examples.steps_past_done(self.examples.loosest(candidate.formula), MAX_STEPS_PAST_DONE)
            if past is not None:
                fits.append((sum(past.values()), candidate, past))
        if not fits:
            return [], []
        fewest = min(total for total, _, _ in fits)
        best = [(candidate, past) for total, candidate, past in fits if total == fewest]
        notes = []
        for index, steps in sorted(best[0][1].items()):
            example = self.examples.items[index]
            tail = " ".join(example.demo[-steps:])
            notes.append(f"{example.description} goes on {steps} step(s) after the task is done ({tail}); "
                         f"those steps were not counted against the task")
        return [candidate for candidate, _ in best], notes

    def _disambiguate(self, survivors: list[Candidate]) -> Candidate:
        """The best survivor; where the best tie and disagree, ask to label a behaviour."""
        best = [c for c in survivors if c.prior == survivors[0].prior]
        horizon = self.examples.horizon
        for _ in range(MAX_LABELS):
            if len(best) < 2:
                break
            found = self._distinguishing(best, horizon)
            if found is None:
                break
            demo, verdicts = found
            trace = self.domain.replay(list(demo), self.overrides)
            accept = bool(self.ask(Question(
                "label", "Is this behaviour acceptable?", demo=tuple(demo),
                picture=self._picture(trace, demo),
            )))
            self.examples.add(Example(tuple(demo), accept, "your label of a behaviour I showed"), trace)
            best = [c for c, v in zip(best, verdicts) if v == accept] or best
        return best[0]

    def _picture(self, trace, demo) -> str | None:
        try:
            return self.domain.ascii_art(trace) + "\nactions: " + " ".join(demo)
        except NotImplementedError:
            return "actions: " + " ".join(demo)

    def _distinguishing(self, candidates: list[Candidate], horizon: int):
        """A behaviour near a demonstration (one action inserted) on which the candidates
        disagree most evenly, with each candidate's verdict."""
        pool = []
        places = [(number, position) for number, demo in enumerate(self.positives) for position in range(1, len(demo))]
        if len(places) > MAX_PROBE_PLACES:  # long demonstrations: places spread evenly over them
            places = [places[round(i * (len(places) - 1) / (MAX_PROBE_PLACES - 1))] for i in range(MAX_PROBE_PLACES)]
        for (number, position), action in itertools.product(places, self.domain.actions):
            demo = self.positives[number]
            variant = demo[:position] + (action,) + demo[position:]
            try:
                trace = self.domain.replay(list(variant), self.overrides)
            except DemoError:
                continue
            pool.append((variant, trace))
        if not pool:
            return None
        probe = Examples(self.domain, self.overrides)
        for variant, trace in pool:
            probe.add(Example(variant, True, ""), trace)
        table = [probe.verdicts(self.examples.loosest(c.formula, horizon + 1)) for c in candidates]
        best, best_split = None, 0
        for column in range(len(pool)):
            votes = [bool(row[column]) for row in table]
            split = min(votes.count(True), votes.count(False))
            if split > best_split:
                best, best_split = column, split
        if best is None:
            return None
        return pool[best][0], [bool(row[best]) for row in table]

    def _bounds_of(self, chosen: Candidate, task: _Task, understanding: Understanding) -> Formula:
        """A candidate of the rules' reading with its bounds filled: the times its clauses say, else asked."""
        if self.untimed:
            return _states_first(simplify(_strip_params(chosen.formula)))
        times = list(understanding.times)
        return self._fill_bounds(chosen.formula, lambda node, role: self._time_from_sentence(node, role, times, task))

    def _fill_bounds(self, formula: Formula, from_sentence) -> Formula:
        """The formula with each parametric bound filled: what ``from_sentence(node, role)`` says
        the sentence gives it, else the person's answer, checked against the
        demonstrations: asked again when they disagree, at most MAX_TIME_ASKS times; an
        answer kept after it was contradicted rules the candidate out at once."""
        values: dict[str, int] = {}
        for node, role, context in _temporal_nodes(formula):
            name = node.interval.hi.name if isinstance(node.interval.hi, Param) else None
            if name is None:
                continue
            question = self._time_question(node, role, context)
            value = from_sentence(node, role)
            said, answers = "The sentence says", []
            if value is None and question.text in self.answered:  # asked for a reading tried before
                value, said = self.answered[question.text], "You said"
            while value is None or (unfit := self._unfit(formula, values, name, value)) is not None:
                needs = ""
                if value is not None and value != INF:
                    # a longer "always" only asks more, so only F and U can name a least bound that fits
                    least = None if isinstance(node, Always) else next(
                        (v for v in range(value + 1, self.examples.horizon + 1)
                         if self._unfit(formula, values, name, v) is None), None)
                    needs = f" (it needs at least {least})" if least is not None else ""
                if len(answers) == MAX_TIME_ASKS:
                    raise _Rejected(f"after {len(answers)} answers ({_listed(answers)}) to '{question.text}', "
                                    f"{unfit} still does not fit the time bound{needs}: the bound and the "
                                    f"demonstrations disagree")
                text = question.text if value is None else (
                    f"{said} {_seconds(value)}, but {unfit} does not fit that{needs}. {question.text}")
                contradicted = [] if value is None else [value, *answers]
                answer = self._ask_time(replace(question, text=text))
                if answer == NOT_APPLICABLE:
                    raise _Rejected(f"'{question.text}' does not apply, you said, so the task is not "
                                    f"{_strip_params(formula)}", question.text)
                value = INF if answer == NO_LIMIT else int(answer)
                if value in contradicted:  # kept, though told it does not fit: this is another task
                    raise _Rejected(f"you kept {_seconds(value)} for '{question.text}', but {unfit} does not "
                                    f"fit that{needs}: the bound and the demonstrations disagree")
                said = "You said"
                answers.append(value)
                self.answered[question.text] = value
            values[name] = value
        return simplify(bind(formula, values))

    def _ask_time(self, question: Question) -> object:
        """A time question's answer: where its very words were put before (about another
        reading's bound), the answer given then; the same words are not put twice."""
        earlier = self.worded.get(_words_of(question))
        return self.ask(question) if earlier is None else self.answers[earlier]

    def _asks_inapplicable(self, candidate: Candidate) -> bool:
        """Whether filling the candidate in would ask a question already answered "does not apply"."""
        return any(self._time_question(node, role, context).text in self.inapplicable
                   for node, role, context in _temporal_nodes(candidate.formula)
                   if isinstance(node.interval.hi, Param))

    def _unfit(self, formula: Formula, values: dict[str, int], name: str, value: int) -> str | None:
        """The first positive demonstration the bound rules out (the bounds not yet filled
        at their loosest), or None when every one fits it."""
        trial = self.examples.loosest(bind(formula, {**values, name: value}))
        verdicts = self.examples.verdicts(trial)
        for example, verdict in zip(self.examples.items, verdicts):
            if example.accept and not verdict:
                return example.description
        return None

    def _time_from_sentence(self, node, role: str, times: list, task: _Task) -> int | None:
        """A bound the sentence states: the task's, or the one of this operator's clause."""
        single = len({c for c in task.clauses if c is not None}) == 1
        operand = node.right if isinstance(node, Until) else node.arg
        # a bound is said at the clause its operator reaches first: an until's at what it waits
        # for, an eventually's at what it brings about first (an until's left: when it starts)
        now, later = _reached(operand)
        own = {task.clauses[i] for i, literal in enumerate(task.literals) if literal in now - later}
        for bound in times:
            if bound.kind != "window" and (bound.kind == "for") != isinstance(node, Always):
                continue  # "for 5 seconds" is how long something holds; "within 5 seconds", how soon
            if role == "task":
                fits = single or (bound.edge and bound.clause in (0, None)) or bound.clause in own
            else:
                fits = not single and bound.clause in own
            if fits:
                times.remove(bound)
                return bound.seconds
        return None

    def _time_question(self, node, role: str, context: Formula | None) -> Question:
        phrases = self.domain.phrases(_strip_params(And((node, context)) if context is not None else node))
        if role == "task" and not isinstance(node, Until):  # (a top-level until is asked as one: what it keeps)
            if isinstance(node, Always):
                text = "For how many seconds must the constraint hold?"
            else:
                text = "Within how many seconds should the task be done?"
            operator = "G" if isinstance(node, Always) else "U" if isinstance(node, Until) else "F"
            return Question("time", text, slot=str(node.interval.hi), operand=node, operator=operator, role="task")
        if isinstance(node, Until):
            left = to_english(_strip_params(node.left), phrases).rstrip(".")
            right = to_english(_strip_params(node.right), phrases).rstrip(".").lower()
            text = f"How many seconds at most may pass, with '{left.lower()}' holding, until '{right}'?"
            return Question("time", text, slot=str(node.interval.hi), operand=node, operator="U", role=role)
        operand = to_english(_strip_params(node.arg), phrases).rstrip(".").lower()
        if isinstance(node, Always):
            text = f"For how many seconds must '{operand}' hold?"
            return Question("time", text, slot=str(node.interval.hi), operand=node.arg, operator="G")
        if context is not None:
            since = to_english(_strip_params(context), phrases).rstrip(".").lower()
            text = f"How many seconds after '{since}' may it take until '{operand}'? (0 if at the same time)"
        else:
            text = f"Within how many seconds must '{operand}'?"
        return Question("time", text, slot=str(node.interval.hi), operand=node.arg, operator="F")

    def _ruled_out(self, candidates, chosen, order) -> list[tuple[str, str]]:
        """The closest candidates (in the order of their prior, at most SHOWN) that were
        ruled out, each with what rules it out: an example, else the order of the tasks.
        Only as many are judged as it takes, a batch at a time in one pass each."""
        others = [c for c in candidates if c.formula != chosen.formula]
        shown: list[tuple[str, str]] = []
        start, batch = 0, SHOWN * 2
        while start < len(others) and len(shown) < SHOWN:
            judged = others[start: start + batch]
            for candidate, index in zip(judged, self.examples.ruling_out_each(
                    [self.examples.loosest(c.formula) for c in judged])):
                if len(shown) == SHOWN:
                    break
                if index is not None:
                    shown.append((self._shown(candidate.formula), self.examples.items[index].description))
                elif (pair := unrespected(candidate.formula, order)) is not None:
                    shown.append((self._shown(candidate.formula), f"the order: {pair[0]} before {pair[1]}"))
            start, batch = start + batch, batch * 2
        return shown

    def _why_not(self, tried) -> str:
        task, candidates = tried[0]
        if not candidates:
            return "no candidate formula fits the words of the sentence"
        closest = candidates[0]
        index = self.examples.ruling_out(self.examples.loosest(closest.formula))
        example = self.examples.items[index] if index is not None else None
        why = example.description if example is not None else "the examples"
        hint = (f": it already does the task there, so the demonstration should end at that step (it may go on at "
                f"most {MAX_STEPS_PAST_DONE} more)" if example is not None and example.prefix else "")
        return (f"no formula fits both the sentence and the demonstrations: the closest, "
                f"{self._shown(closest.formula)}, is ruled out by {why}{hint}")

    def _shown(self, candidate: Formula) -> str:
        """A candidate as the person is shown it: its bounds open in an untimed session
        (no bound there is ever asked), else with the names of the bounds not chosen."""
        if not self.untimed:
            return str(candidate)
        return str(bind(candidate, {p.name: INF for p in parameters(candidate)}))


def _distinct(readings: list[Reading]) -> list[Reading]:
    """The readings, each formula once (its likeliest), to be shown as choices."""
    seen: set = set()
    return [r for r in readings if not (canonical(r.formula) in seen or seen.add(canonical(r.formula)))]


def _keep_every_step(step: Formula, other: Formula) -> bool:
    """A step is kept where its bound is not yet known (a timed world's reading, whose times
    are given later): whether a time is said for it alone decides (see _reading_result)."""
    return True


class _Fetching:
    """Where each thing lies where the task starts and each device is, for
    :func:`nl.reading.without_fetched`: of a literal, the place it has the robot in, the place
    the robot is in when it comes to hold (where the thing lay, where it was left, where the
    device is switched) and the place it fetches a thing from or switches a device in."""

    def __init__(self, domain: Domain, lifter, holds_at_start: Callable[[Formula], bool], untimed: bool) -> None:
        self.in_room = lifter.atom_of.get("room")  # (the lifting's atoms of a room, of an item, of where one lies)
        self.holding = lifter.atom_of.get("item")
        self.lying = lifter.placed.get(("item", "room"))
        self.on_level = lifter.atom_of.get("level")
        self.rooms = [value.symbol for value in domain.values.get("room", ())]
        self.levels = [value.symbol for value in domain.values.get("level", ())]
        self.holds_at_start = holds_at_start
        self.domain = domain
        self.untimed = untimed
        self.lying_in: dict = {}

    def _lies(self, item) -> object:
        """The room the item lies in where the task starts (None if carried, or no such atom)."""
        if item not in self.lying_in:
            self.lying_in[item] = None if self.lying is None else next(
                (room for room in self.rooms if self.holds_at_start(Atom(self.lying, (item, room)))), None)
        return self.lying_in[item]

    def place(self, literal: Formula) -> object:
        return literal.args[0] if isinstance(literal, Atom) and literal.name == self.in_room else None

    def beside(self, literal: Formula) -> object:
        if isinstance(literal, Atom) and literal.name == self.holding:
            return self._lies(literal.args[0])
        if isinstance(literal, Atom) and literal.name == self.lying:
            return literal.args[1]
        return self._switched_in(literal)

    def source(self, literal: Formula) -> object:
        fetches = isinstance(literal, Atom) and literal.name in (self.holding, self.lying)
        if fetches:
            return self._lies(literal.args[0])
        # (in a timed world, "get to the lounge in 30, then put the tv on in 15" is two steps,
        # each with its time, even where no time was read for the first)
        return self._switched_in(literal) if self.untimed else None

    def implied(self, literal: Formula) -> tuple[Atom, ...]:
        """What holds whenever the robot makes ``literal`` hold, where it does not hold at the
        start: being on its level (the floor of a room; of where a thing lies, for holding
        it) and, for a thing left in a room, being in that room."""
        if not isinstance(literal, Atom) or self.holds_at_start(literal):
            return ()
        room = (Atom(self.in_room, (literal.args[1],)),) if literal.name == self.lying and self.in_room else ()
        level = None if self.on_level is None or literal.name == self.on_level else self.domain.level_of(literal)
        return room + ((Atom(self.on_level, (level,)),) if level in self.levels else ())

    def own_step(self, literal: Formula) -> bool:
        """A level: said as a step, it is one, though the next step's room be on it."""
        return isinstance(literal, Atom) and literal.name == self.on_level

    def excludes(self, literal: Formula, other: Formula) -> bool:
        """Whether the two never hold at once: being in two rooms, on two levels."""
        return isinstance(literal, Atom) and isinstance(other, Atom) and literal.name == other.name \
            and literal.name in (self.in_room, self.on_level) and literal.args != other.args

    def needed(self, literal: Formula) -> tuple[Atom, ...]:
        """Holding the thing a literal has lie somewhere it does not lie at the start."""
        if isinstance(literal, Atom) and literal.name == self.lying and self.holding is not None \
                and not self.holds_at_start(literal):
            return (Atom(self.holding, (literal.args[0],)),)
        return ()

    def _switched_in(self, literal: Formula) -> object:
        """The room of the device whose state ``literal`` is, where it does not hold at the
        start (the robot goes there to set it)."""
        if not isinstance(literal, Atom) or literal.args:
            return None
        room = self.domain.switched_in(literal.name)
        return None if room is None or self.holds_at_start(literal) else room


def _states_first(formula: Formula) -> Formula:
    """The formula with each conjunction's states before its temporal parts, as it is said:
    "F(blue & F(red))", the blue room and eventually after that the red room."""
    formula = map_children(formula, _states_first)
    if isinstance(formula, And):
        timed = (Eventually, Always, Until)
        return And(tuple(sorted(formula.args, key=lambda part: isinstance(part, timed))))
    return formula


def _eventual_until(formula: Formula) -> bool:
    """Whether an until stands right under an eventually: without time bounds "eventually
    (A until B)" is only "eventually B", and the until says nothing."""
    if isinstance(formula, Eventually) and any(isinstance(part, Until) for part in (
            formula.arg.args if isinstance(formula.arg, And) else (formula.arg,))):
        return True  # (or beside other parts: the until may be met the moment B holds)
    return any(_eventual_until(child) for child in children(formula))


def _conditions(understanding: Understanding) -> set[int]:
    """The clauses that are conditions ("if A, ...", and A again for its "else")."""
    return {k.first for k in understanding.connectives if k.kind in (RelationKind.IF, RelationKind.ELSE)}


def _seconds(value: int | float) -> str:
    return "no time limit" if value == INF else ("1 second" if value == 1 else f"{value} seconds")


def _listed(values: list[int]) -> str:
    """'4, 5 and 3 seconds'."""
    words = ["no limit" if v == INF else str(v) for v in values]
    return (", ".join(words[:-1]) + " and " + words[-1] if len(words) > 1 else words[0]) + (
        " second" if values == [1] else " seconds")


def _temporal_nodes(formula: Formula):
    """Temporal operators in pre-order: (node, role, context), role 'task' for the
    outermost, context what the operator's time counts from (its sibling, or the
    condition of an implication), if anything."""
    first = True
    stack: list[tuple[Formula, Formula | None]] = [(formula, None)]
    while stack:
        node, context = stack.pop(0)
        if isinstance(node, (Eventually, Always, Until)):
            yield node, "task" if first else "inner", context
            first = False
        match node:
            case And(args):
                below = [(arg, _siblings(args, i)) for i, arg in enumerate(args)]
            case Implies(left, right):
                below = [(left, None), (right, left)]
            case _:
                below = [(child, None) for child in children(node)]
        stack[0:0] = below


def _siblings(args: tuple, index: int) -> Formula | None:
    others = [a for i, a in enumerate(args) if i != index and not isinstance(a, (Eventually, Always, Until))]
    if not others:
        return None
    return others[0] if len(others) == 1 else And(tuple(others))


def _reached(formula: Formula, first: bool = True) -> tuple[set[Formula], set[Formula]]:
    """The parts of a formula at its first moment (not under another operator's time,
    except an until's left, which holds from when the until starts) and those later."""
    now: set[Formula] = set()
    later: set[Formula] = set()
    (now if first else later).add(formula)
    match formula:
        case Eventually() | Always():
            parts = [(child, False) for child in children(formula)]
        case Until(_, left, right):
            parts = [(left, first), (right, False)]
        case _:
            parts = [(child, first) for child in children(formula)]
    for child, at_first in parts:
        a, b = _reached(child, at_first)
        now |= a
        later |= b
    return now, later


def _strip_params(formula: Formula) -> Formula:
    """The formula with each parametric bound read as unbounded (for English phrases)."""
    return bind(formula, {p.name: INF for p in parameters(formula)})


__all__ = ["Result", "Session", "SessionError"]
