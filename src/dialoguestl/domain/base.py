"""What every domain declares, and the machinery that turns demonstrations into signals.

A domain is data plus small functions: its atoms (typed parameters, an English phrase,
a signal ``state -> float`` that holds iff ``>= 0``), its action tokens, how one action
changes a state, and the parameter values that exist with their English names. The
language, synthesis, dialogue and RL layers talk only to this interface.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any, Hashable

import numpy as np

from dialoguestl.stl import Atom, Formula, Phrase, atoms

State = Hashable  # a domain's own immutable state type


class DomainError(ValueError):
    """Something a domain cannot ground: an unknown atom, argument or setting."""


class DemoError(ValueError):
    """An action a demonstration cannot take; names the step, the action and where."""

    def __init__(self, message: str, step: int | None = None, action: str | None = None) -> None:
        super().__init__(message)
        self.step = step
        self.action = action


@dataclass(frozen=True)
class Value:
    """One value of a parameter type: its symbol in formulas, English name, other words."""

    symbol: str | int
    english: str
    words: tuple[str, ...] = ()
    number: int | None = None  # a numbered value ("floor 2"): named by its number beside one of its words
    written: tuple[str, ...] = ()  # (a world file's) the names its file writes, not the words of its English


@dataclass(frozen=True)
class Place:
    """A thing that stands somewhere, named in English: the values it gives the parameter
    types of a location ("the chair": ``{"column": 0, "row": 1}``), for atoms such as
    "the robot is at (x, y)"."""

    english: str
    words: tuple[str, ...]
    values: Mapping[str, object] = field(compare=False)


@dataclass(frozen=True)
class Switch:
    """A thing the robot switches between states, each state an atom of its own ("the
    lights are on": ``lightsOn``): its names, and each state's atom with the words that
    say it (the state's name, the verbs of the actions that set it)."""

    english: str
    words: tuple[str, ...]
    states: Mapping[str, tuple[str, tuple[str, ...]]] = field(compare=False)  # state -> (atom, its words)


@dataclass(frozen=True)
class ParamSpec:
    name: str  # as in the phrase template: "item", "x"
    type: str  # a key of Domain.values: "item", "column"


@dataclass(frozen=True)
class AtomSpec:
    """An atom the domain can ground: ``holds`` / ``fails`` are English templates."""

    name: str
    params: tuple[ParamSpec, ...]
    holds: str
    fails: str
    signal: Callable[..., float] = field(compare=False, repr=False)


def carry(items: Mapping[str, Hashable | None], robot: Hashable, action: str, where: str,
          place: Callable[[Hashable], str] = str) -> dict[str, Hashable | None]:
    """The items' places after ``pick:NAME`` (on the item's place) or ``drop:NAME`` (where the
    robot stands); ``None`` is carried. Raises :class:`DemoError` saying why it cannot."""
    verb, _, item = action.partition(":")
    items = dict(items)
    if item not in items:
        raise DemoError(f"'{action}' {where}: there is no item {item!r}; items are {', '.join(items) or 'none'}")
    if verb == "pick":
        if items[item] is None:
            raise DemoError(f"'{action}' {where}: the robot already holds the {item}")
        if items[item] != robot:
            raise DemoError(f"'{action}' {where}: the {item} is at {place(items[item])}")
        items[item] = None
    else:
        if items[item] is not None:
            raise DemoError(f"'{action}' {where}: the robot does not hold the {item}")
        items[item] = robot
    return items


class Domain(ABC):
    """A world the robot acts in. Subclasses fill in the abstract parts."""

    name: str
    idle_action: str  # the action that only lets a step pass
    untimed: bool = False  # its tasks say no time limits: every bound is [0,inf], and none is asked

    @property
    @abstractmethod
    def atom_specs(self) -> Mapping[str, AtomSpec]: ...

    @property
    @abstractmethod
    def actions(self) -> Sequence[str]:
        """Every action token, in a fixed order (the RL action space)."""

    @property
    @abstractmethod
    def values(self) -> Mapping[str, Sequence[Value]]:
        """Parameter type -> the values that exist."""

    @abstractmethod
    def initial_state(self, overrides: Mapping[str, str] | None = None) -> State: ...

    @abstractmethod
    def step(self, state: State, action: str) -> State:
        """The next state; raise :class:`DemoError` (without step number) if impossible."""

    def __getstate__(self) -> dict:
        """What a worker process is sent: the world as read, not what was derived from it
        (cached properties, closures among them, which the worker derives again)."""
        derived = {name for kind in type(self).__mro__ for name, value in vars(kind).items()
                   if isinstance(value, cached_property)}
        return {name: value for name, value in self.__dict__.items() if name not in derived}

    # Generic machinery -------------------------------------------------------------

    def replay(self, demo: Sequence[str], overrides: Mapping[str, str] | None = None) -> list[State]:
        """The trace of a demonstration: the initial state, then one state per action."""
        if isinstance(demo, str) or not isinstance(demo, Sequence):
            raise DemoError(f"a demonstration is a list of action tokens, not {type(demo).__name__}")
        states = [self.initial_state(overrides)]
        for number, action in enumerate(demo, start=1):
            if not isinstance(action, str):
                raise DemoError(f"step {number}: action {action!r} is not a token", number, str(action))
            try:
                states.append(self.step(states[-1], action))
            except DemoError as error:
                raise DemoError(f"step {number}: {error}", number, action) from None
        return states

    @cached_property
    def _checked_specs(self) -> dict[Atom, AtomSpec]:
        return {}

    def spec(self, atom: Atom) -> AtomSpec:
        """The atom's declaration, its arguments checked against the parameter values (once
        for each atom: the planner asks for the same few signals again and again)."""
        checked = self._checked_specs
        if atom in checked:
            return checked[atom]
        checked[atom] = self._checked_spec(atom)
        return checked[atom]

    def _checked_spec(self, atom: Atom) -> AtomSpec:
        spec = self.atom_specs.get(atom.name)
        if spec is None:
            raise DomainError(f"unknown atom {atom.name!r}; the {self.name} domain has {', '.join(self.atom_specs)}")
        if len(atom.args) != len(spec.params):
            raise DomainError(f"atom {atom} takes {len(spec.params)} argument(s): {_signature(spec)}")
        for arg, param in zip(atom.args, spec.params):
            if arg not in {value.symbol for value in self.values[param.type]}:
                article = "an" if param.type[:1] in "aeiou" else "a"
                raise DomainError(f"atom {atom}: {arg!r} is not {article} {param.type} of the {self.name} domain")
        return spec

    def signal(self, atom: Atom, state: State) -> float:
        return float(self.spec(atom).signal(state, *atom.args))

    def relevant_part(self, state: State, atoms: Sequence[Atom]) -> Hashable:
        """The part of ``state`` that the future values of ``atoms`` depend on: two states
        with equal parts lead, under the same actions, to the same values of the atoms.
        The planner merges such states. The default, the whole state, is always safe."""
        return state

    def reach_steps(self) -> int | None:
        """At most how many actions it takes to get from anywhere to anywhere that can be
        reached (an episode's length for an untimed task), if the domain knows."""
        return None

    def steps_to_hold(self, atom: Atom, state: State) -> int:
        """A lower bound on the actions after which ``atom`` can hold, from ``state`` (0 if
        it holds). The planner's heuristic; 0, the default, is always safe."""
        return 0

    def steps_apart(self, first: Atom, then: Atom, state: State) -> int:
        """A lower bound on the actions from the moment ``first`` comes to hold to the moment
        ``then`` does, where neither holds in ``state``: how far apart the cells are where the
        robot makes each hold (the lamp's, the cube's). The planner's bound on doing several
        things in whatever order; 0, the default, is always safe."""
        return 0

    def steps_between(self, first: Atom, then: Atom) -> int:
        """A lower bound on the actions from any state where ``first`` holds to one where
        ``then`` does: how far apart two places are. The planner's bound on a sequence; 0,
        the default, is always safe."""
        return 0

    def signals(self, states: Sequence[State], formula_or_atoms: Formula | Sequence[Atom]) -> dict[str, np.ndarray]:
        """Each atom's signal over one trace, keyed by the atom's printed text."""
        wanted = atoms(formula_or_atoms) if isinstance(formula_or_atoms, Formula) else formula_or_atoms
        out = {}
        for atom in wanted:
            spec = self.spec(atom)
            out[str(atom)] = np.array([spec.signal(state, *atom.args) for state in states], dtype=float)
        return out

    def batch_signals(
        self, traces: Sequence[Sequence[State]], formula_or_atoms: Formula | Sequence[Atom],
        rows: Sequence[tuple[int, int]] | None = None,
    ) -> tuple[dict[str, np.ndarray], np.ndarray]:
        """Signals of many traces as ``(N, T)`` arrays and their lengths, for the batch engine;
        each row is padded with its last sample. ``rows`` lists ``(trace, length)``: the
        first ``length`` states of ``traces[trace]`` (a demonstration and its prefixes are
        computed once, not once per prefix); by default each trace whole."""
        if rows is None:
            rows = [(number, len(trace)) for number, trace in enumerate(traces)]
        source = np.array([trace for trace, _ in rows], dtype=int)
        lengths = np.array([length for _, length in rows], dtype=int)
        n_steps = int(lengths.max()) if len(rows) else 0
        per_trace = [self.signals(trace, formula_or_atoms) for trace in traces]
        longest = max((len(trace) for trace in traces), default=0)
        step = np.minimum(np.arange(n_steps)[None, :], lengths[:, None] - 1)  # past its end: its last sample
        out = {}
        for name in per_trace[0] if per_trace else ():
            whole = np.array([np.pad(signals[name], (0, longest - len(signals[name])), mode="edge")
                              for signals in per_trace])
            out[name] = whole[source[:, None], step]
        return out, lengths

    def phrase(self, atom: Atom) -> Phrase:
        """The atom in English, its arguments named the domain's way."""
        spec = self.spec(atom)
        names = {param.name: self.english(param.type, arg) for param, arg in zip(spec.params, atom.args)}
        return Phrase(spec.holds.format(**names), spec.fails.format(**names))

    def phrases(self, formula: Formula) -> dict[str, Phrase]:
        return {str(atom): self.phrase(atom) for atom in atoms(formula)}

    def english(self, type_name: str, symbol: Any) -> str:
        for value in self.values[type_name]:
            if value.symbol == symbol:
                return value.english
        raise DomainError(f"{symbol!r} is not a {type_name} of the {self.name} domain")

    def describe(self, state: State) -> str:
        """A one-line description of a state, for messages."""
        return repr(state)

    def complement(self, atom: Atom) -> Formula:
        """What holds exactly when ``atom`` does not: a declared opposite atom, else ``!atom``."""
        from dialoguestl.stl import Not

        return Not(atom)

    @property
    def settings(self) -> Mapping[str, Sequence[str]]:
        """The start-state settings ``initial_state`` takes, each with its words."""
        return {}

    def places(self) -> Sequence[Place]:
        """The named things that stand on a location, for "go to the chair"."""
        return ()

    def abbreviations(self) -> Mapping[str, str]:
        """Short words the world's people use and the words they stand for ("fl": "floor",
        "rm": "room"), read as those words; glued to a number too ("fl2")."""
        return {}

    def switches(self) -> Sequence[Switch]:
        """The things whose states are atoms of no parameter (a device), so that what a
        sentence names can be read with them."""
        return ()

    def switched_in(self, atom: str) -> Hashable | None:
        """The room the robot is in whenever it sets the state ``atom`` says (a device's,
        switched on its cell: "turn on the microphones in the council chamber"), else None (a
        door, worked from beside it too; no such room)."""
        return None

    def entered_through(self, switch: Switch) -> Hashable | None:
        """The room a door leads into ("the archive door": the archive), what "go in" means
        after it is named; None where the switch is no door or leads into no one room."""
        return None

    def other_words(self) -> frozenset[str]:
        """Words that name things of the world that are no parameter's value (a device: "the
        stove"), so that a reading of what a sentence names knows what it does not cover."""
        return frozenset()

    def way_words(self) -> frozenset[str]:
        """Words of the ways the robot goes by and that are no goal of their own (a lift, the
        stairs): "take the lift up to the office" goes to the office."""
        return frozenset()

    def level_of(self, atom: Atom) -> int | None:
        """The level (its number) the robot stands on whenever ``atom`` comes to hold by its
        doing: "go up to floor 2 and drop it in the office" is the way to the office, if the
        office is on floor 2. None where the domain has no levels, or there are several."""
        return None

    def names_cells(self) -> bool:
        """Whether atoms name cells by coordinates ("go to (7, 4)"): where none do, "1, 2"
        said is no cell."""
        return True

    def capitalised(self) -> Mapping[str, str]:
        """The things' one-word names written in capitals (an acronym: "OR" of the operating
        theatre), each with the thing's English."""
        return {}

    def is_whereabouts(self, atom: Atom) -> bool:
        """Whether ``atom`` says only where the robot is (in a room, at a landmark, on a
        level): a place gone to, not a thing done there ("go up to floor 2, then landmark 2"
        goes to both; "go up to floor 2 and open the door" opens the door)."""
        return False

    def settings_of(self, state: State) -> dict[str, str]:
        """Each setting's word for ``state`` (what the start state is, shown beside what
        it may be set to)."""
        return {}

    @property
    def keys(self) -> Mapping[str, Sequence[str]]:
        """Keyboard bindings for recording demonstrations: a key, as browsers name it, and
        the actions it stands for; :meth:`resolve_key` takes the first that does something."""
        return {}

    def resolve_key(self, state: State, key: str) -> str:
        """The first of ``key``'s actions that changes ``state``, else the first possible
        one; if none is possible here, the first one's DemoError."""
        if key not in self.keys:
            raise DemoError(f"no action is bound to the key {key!r}")
        possible, errors = [], []
        for action in self.keys[key]:
            try:
                after = self.step(state, action)
            except DemoError as error:
                errors.append(error)
                continue
            if after != state:
                return action
            possible.append(action)
        if possible:
            return possible[0]
        raise errors[0]

    def features(self, state: State, atoms: Sequence[Atom] = ()) -> np.ndarray:
        """The state as numbers in [0, 1], for learning a task over ``atoms`` (as many numbers
        for every state of one task)."""
        raise NotImplementedError(f"the {self.name} domain has no numeric features")

    def randomize(self, state: State, rng: np.random.Generator) -> State:
        """A random variant of ``state`` (e.g. another start cell), drawn from ``rng``."""
        return state

    def training_phrases(self) -> Mapping[str, Sequence[str]]:
        """Example phrases for each atom name, and for ``none`` (filler): the language
        layer's training data for this domain."""
        raise NotImplementedError(f"the {self.name} domain has no training phrases")

    def picture(self, trace: Sequence[State], current: bool = False):
        """A PIL image of the world in the trace's first state (``current``: its last) with
        the trace drawn over it."""
        raise NotImplementedError(f"the {self.name} domain has no pictures")

    def ascii_art(self, trace: Sequence[State]) -> str:
        """The same picture as text, for a terminal."""
        raise NotImplementedError(f"the {self.name} domain has no text rendering")


def _signature(spec: AtomSpec) -> str:
    return f"{spec.name}({', '.join(param.name for param in spec.params)})"
