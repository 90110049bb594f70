"""Worlds written as files: a grid on one or more levels, with rooms, landmarks, items and
devices, and the atoms that talk about them. The format is documented in
``docs/world-format.md``; :func:`read_world` checks a description and names the field at
fault. A robot moves between open cells (a wall or the grid's edge leaves it where it is),
and between levels with ``ascend`` / ``descend`` onto the same cell of the next level.

Every signal is minus the number of actions still needed before the atom holds (found by
breadth-first search over the cells), and 1 while it holds, so ``!a`` is false exactly
where ``a`` holds and the planner's lower bound is the signal itself.
"""

from __future__ import annotations

import heapq
import json
import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from functools import cached_property
from importlib import resources
from string import Formatter

import numpy as np
from PIL import ImageColor

from dialoguestl.domain.base import AtomSpec, DemoError, Domain, DomainError, ParamSpec, Switch, Value, carry
from dialoguestl.domain.files import short
from dialoguestl.stl.ast import RESERVED

Position = tuple[int, int, int]  # (level, x, y); levels count from 0 here, from 1 in names
MOVES = {"up": (0, -1), "down": (0, 1), "left": (-1, 0), "right": (1, 0)}
CLIMBS = {"ascend": 1, "descend": -1}
WALL, OPEN = "#", "."
MAX_SIDE = 60
MAX_LEVELS = 9
# atom kind -> the parameter types it takes, each naming a part of the world (a device's atoms: none)
KINDS = {"in_room": ("room",), "on_level": ("level",), "at_landmark": ("landmark",), "holding": ("item",),
         "device": (), "item_in_room": ("item", "room"), "item_at_landmark": ("item", "landmark"),
         "item_on_level": ("item", "level")}
PLACED = frozenset({"item_in_room", "item_at_landmark", "item_on_level"})  # where an item lies
WHEREABOUTS = frozenset({"in_room", "at_landmark", "on_level"})  # where the robot is
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
_NUMBER = re.compile(r"^[0-9]{1,12}$")  # ASCII digits only: "²".isdigit() is true, and int("²") fails
MAX_NUMBER = 99  # the largest number a numbered thing may have


class WorldError(ValueError):
    """A world file that cannot be read; names the field at fault."""


@dataclass(frozen=True)
class Thing:
    """A named part of a world: a room, level, landmark, item or device."""

    name: str  # its symbol in formulas
    english: str
    words: tuple[str, ...]
    colour: str | None = None
    cells: frozenset[Position] = frozenset()
    number: int | None = None  # a numbered thing ("floor 2", "landmark 1")
    states: tuple[str, ...] = ()  # a device's states
    actions: Mapping[str, str] | None = None  # a device's action -> the state it sets
    start: str | None = None  # a device's state at the start
    passable: tuple[str, ...] = ()  # a door's states that let the robot onto its cell
    mark: str | None = None  # a room's character in the map
    capitals: tuple[str, ...] = ()  # its words the file writes in capitals (an acronym: "OR", "IT")
    written: tuple[str, ...] = ()  # its other names as the file writes them (not the words read from its English)

    @property
    def symbol(self) -> str | int:
        """Its argument in formulas: the number of a numbered thing, else its name."""
        return self.number if self.number is not None else self.name


@dataclass(frozen=True)
class Layout:
    width: int
    height: int
    levels: int
    open: frozenset[Position]
    rooms: tuple[Thing, ...]
    level_things: tuple[Thing, ...]
    landmarks: tuple[Thing, ...]
    items: tuple[Thing, ...]
    devices: tuple[Thing, ...]
    start: Position
    lifts: tuple[Thing, ...] | None = None  # where the robot may climb (each a cell on its levels); None: anywhere


# Words of a device's actions and phrases that say no state of their own ("turn_on", "keep the
# door locked").
_ANY_STATE = frozenset({"turn", "turned", "switch", "switched", "set", "make", "put", "to", "the", "a", "an", "keep", "leave", "get", "have", "be",
                        "is", "are", "please", "of", "in", "at", "for", "with", "by", "from", "it", "them", "that",
                        "this", "you", "your", "and", "or"})


@dataclass(frozen=True)
class AtomKind:
    name: str
    kind: str
    holds: str
    fails: str
    device: str | None = None
    state: str | None = None
    phrases: tuple[str, ...] = ()


@dataclass(frozen=True)
class WorldState:
    robot: Position
    items: tuple[tuple[str, Position | None], ...]  # None: carried
    devices: tuple[tuple[str, str], ...]


class FileWorld(Domain):
    """A domain read from a world file."""

    idle_action = "wait"

    def __init__(self, layout: Layout, atoms: Sequence[AtomKind], name: str, untimed: bool,
                 description: Mapping, nouns: Mapping[str, tuple[str, ...]]) -> None:
        self.name = name
        self.layout = layout
        self.atom_kinds = tuple(atoms)
        self.untimed = untimed
        self.description = description  # as read: what `dialoguestl world` prints
        self.nouns = nouns  # parameter type -> the nouns every one of its things answers to
        self._distances: dict[tuple[frozenset[Position], frozenset[Position]], dict[Position, int]] = {}
        self.short_words: Mapping[str, str] = {}  # the file's abbreviations ("fl": "floor")
        self.warnings: tuple[str, ...] = ()  # what the file may not mean, each naming its field
        self._apart: dict = {}  # (cells, cells) -> the fewest actions from the first to the second

    @classmethod
    def built_in(cls, name: str) -> FileWorld:
        text = resources.files("dialoguestl.domain.world").joinpath(f"{name}.json").read_text()
        return read_world(json.loads(text), name, where=f"built-in world {name!r}")

    # Vocabulary ----------------------------------------------------------------------

    @cached_property
    def _types(self) -> dict[str, tuple[Thing, ...]]:
        layout = self.layout
        return {"room": layout.rooms, "level": layout.level_things, "landmark": layout.landmarks,
                "item": layout.items}

    @cached_property
    def values(self) -> Mapping[str, Sequence[Value]]:
        used = {type_name for kind in self.atom_kinds for type_name in KINDS[kind.kind]}
        return {type_name: tuple(Value(t.symbol, t.english, t.words, t.number, t.written) for t in things)
                for type_name, things in self._types.items() if type_name in used and things}

    @cached_property
    def atom_specs(self) -> Mapping[str, AtomSpec]:
        specs = {}
        for kind in self.atom_kinds:
            params = tuple(ParamSpec(type_name, type_name) for type_name in KINDS[kind.kind])
            specs[kind.name] = AtomSpec(kind.name, params, kind.holds, kind.fails, self._signal(kind))
        return specs

    @cached_property
    def actions(self) -> Sequence[str]:
        climbs = list(CLIMBS) if self.layout.levels > 1 else []
        items = [item.name for item in self.layout.items]
        devices = [action for device in self.layout.devices for action in device.actions]
        return [*MOVES, *climbs, self.idle_action, *(f"pick:{i}" for i in items), *(f"drop:{i}" for i in items),
                *devices]

    @cached_property
    def settings(self) -> Mapping[str, Sequence[str]]:
        out: dict[str, tuple[str, ...]] = {}
        if self.layout.rooms:
            out["room"] = tuple(room.name for room in self.layout.rooms)
        if self.layout.levels > 1:
            out["floor"] = tuple(str(n) for n in range(1, self.layout.levels + 1))
        for device in self.layout.devices:
            out[device.name] = device.states
        return out

    # Physics ---------------------------------------------------------------------------

    def initial_state(self, overrides: Mapping[str, str] | None = None) -> WorldState:
        layout = self.layout
        robot = layout.start
        devices = {device.name: device.start for device in layout.devices}
        overrides = dict(overrides or {})
        for key, word in overrides.items():
            if key not in self.settings:
                known = ", ".join(self.settings) or "none"
                raise DomainError(f"unknown setting {key!r}; the {self.name} world's settings are {known}")
            if str(word) not in self.settings[key]:
                raise DomainError(f"setting {key!r} takes {', '.join(self.settings[key])}, not {word!r}")
        if "floor" in overrides:
            level = int(overrides["floor"]) - 1
            robot = (level, robot[1], robot[2])
            if robot not in layout.open:
                robot = min((p for p in layout.open if p[0] == level), key=lambda p: _plane(p, layout.start))
        if "room" in overrides:
            room = next(r for r in layout.rooms if r.name == overrides["room"])
            robot = self._entrance(room.cells, robot[0])
        for device in layout.devices:
            if device.name in overrides:
                devices[device.name] = overrides[device.name]
        items = tuple((item.name, next(iter(item.cells))) for item in layout.items)
        return WorldState(robot, items, tuple(devices.items()))

    def _entrance(self, cells: frozenset[Position], level: int) -> Position:
        """Where a robot set inside a room stands: the room's cell (on ``level`` if the room is
        there) nearest the start, the way it would have come in."""
        here = [c for c in cells if c[0] == level] or sorted(cells)
        start = (level, *self.layout.start[1:])
        return min(here, key=lambda c: (self.distance(c, frozenset({start})), c))

    def step(self, state: WorldState, action: str) -> WorldState:
        where = f"at {self.describe_position(state.robot)}"
        if action in MOVES or (action in CLIMBS and self.layout.levels > 1):
            target = self._moved(state.robot, action)
            return replace(state, robot=target) if target is not None and target not in self._closed(state) else state
        if action == self.idle_action:
            return state
        verb, _, name = action.partition(":")
        if verb in ("pick", "drop") and name:
            items = carry(dict(state.items), state.robot, action, where, self.describe_position)
            return replace(state, items=tuple(items.items()))
        for device in self.layout.devices:
            if action in device.actions:
                if state.robot not in self.controls[device.name]:
                    cell = self.describe_position(next(iter(device.cells)))
                    beside = " or beside it" if device.passable else ""
                    raise DemoError(f"'{action}' {where}: the {device.english} is at {cell}; act on its cell{beside}")
                devices = dict(state.devices)
                devices[device.name] = device.actions[action]
                return replace(state, devices=tuple(devices.items()))
        raise DemoError(f"unknown action {action!r} {where}; actions are {', '.join(self.actions)}")

    def _moved(self, cell: Position, action: str) -> Position | None:
        """Where a move or a climb from ``cell`` leads, doors aside: None into a wall, off the
        grid, or up or down where there is no lift."""
        level, x, y = cell
        if action in MOVES:
            dx, dy = MOVES[action]
            target = (level, x + dx, y + dy)
        else:
            target = (level + CLIMBS[action], x, y)
            if self._lift_cells is not None and not (cell in self._lift_cells and target in self._lift_cells):
                return None
        return target if target in self.layout.open else None

    @cached_property
    def _lift_cells(self) -> frozenset[Position] | None:
        """The cells a climb may start and end on (one lift to a cell, so two cells above one
        another in this set are of the same lift); None: every open cell."""
        lifts = self.layout.lifts
        return None if lifts is None else frozenset(cell for lift in lifts for cell in lift.cells)

    @cached_property
    def doors(self) -> dict[Position, Thing]:
        """Each door's cell, to the door."""
        return {next(iter(device.cells)): device for device in self.layout.devices if device.passable}

    @cached_property
    def controls(self) -> dict[str, frozenset[Position]]:
        """Each device's cells its actions work on: its own, and a door's open neighbours too
        (it is opened from either side)."""
        out = {}
        for device in self.layout.devices:
            cells = set(device.cells)
            if device.passable:
                cells |= {near for cell in device.cells for move in MOVES if (near := self._moved(cell, move))}
            out[device.name] = frozenset(cells)
        return out

    def _closed(self, state: WorldState) -> frozenset[Position]:
        """The cells of the doors closed in ``state``."""
        if not self.doors:
            return frozenset()
        devices = dict(state.devices)
        return frozenset(cell for cell, door in self.doors.items() if devices[door.name] not in door.passable)

    @cached_property
    def _openable(self) -> frozenset[Position]:
        """The cells of the doors some action opens."""
        return frozenset(cell for cell, door in self.doors.items() if set(door.actions.values()) & set(door.passable))

    @cached_property
    def _start(self) -> WorldState:
        return self.initial_state()

    @cached_property
    def sealed(self) -> frozenset[Position]:
        """The cells of the doors closed at the start that no action opens: walls for good."""
        return self._closed(self._start) - self._openable

    # Signals ---------------------------------------------------------------------------

    def distance(self, position: Position, targets: frozenset[Position], state: WorldState | None = None) -> float:
        """The fewest actions from ``position`` to any of ``targets`` (inf if none is reachable),
        with the doors as they are in ``state``; without one, every door that can be opened
        counts as open."""
        closed = self.sealed if state is None else self._closed(state)
        return self._search(targets, closed).get(position, math.inf)

    def _search(self, targets: frozenset[Position], closed: frozenset[Position] = frozenset()) -> dict[Position, int]:
        """Each cell's fewest actions to the targets, searched backwards from them (every move
        can be undone): a step onto a ``closed`` door's cell costs one action more, the one
        that opens it from beside it, or cannot be taken if no action opens it or the robot
        climbs onto it. Kept for the next call."""
        key = (targets, closed)
        if key in self._distances:
            return self._distances[key]
        found = {cell: 0 for cell in targets if cell in self.layout.open}
        queue = [(0, cell) for cell in sorted(found)]
        while queue:
            steps, cell = heapq.heappop(queue)
            if steps > found[cell]:
                continue
            cost = 1
            if cell in closed:
                if cell not in self._openable:
                    continue
                cost = 2
            for action in (*MOVES, *(CLIMBS if self.layout.levels > 1 else ())):
                near = self._moved(cell, action)
                if near is None or (cost == 2 and action in CLIMBS):
                    continue
                if steps + cost < found.get(near, math.inf):
                    found[near] = steps + cost
                    heapq.heappush(queue, (steps + cost, near))
        self._distances[key] = found
        return found

    def _signal(self, kind: AtomKind):
        layout = self.layout

        def reach(state: WorldState, cells: frozenset[Position]) -> float:
            return 1.0 if state.robot in cells else -self.distance(state.robot, cells, state)

        if kind.kind == "in_room":
            cells = {room.name: room.cells for room in layout.rooms}
            return lambda state, room: reach(state, cells[room])
        if kind.kind == "on_level":
            cells = {thing.number: thing.cells for thing in layout.level_things}
            return lambda state, level: reach(state, cells[level])
        if kind.kind == "at_landmark":
            cells = {mark.symbol: mark.cells for mark in layout.landmarks}
            return lambda state, mark: reach(state, cells[mark])

        if kind.kind == "holding":
            def holding(state: WorldState, item: str) -> float:
                cell = dict(state.items)[item]
                return 1.0 if cell is None else -self.distance(state.robot, frozenset({cell}), state) - 1.0

            return holding
        if kind.kind in PLACED:
            place_type = KINDS[kind.kind][1]
            places = {thing.symbol: thing.cells for thing in self._types[place_type]}

            def lies_in(state: WorldState, item: str, place) -> float:
                """1 where the item lies in the place; else the actions to carry it there and drop
                it: to the item and pick it up (unless carried), to the place, and drop it."""
                cells = places[place]
                cell = dict(state.items)[item]
                if cell is None:
                    return -self.distance(state.robot, cells, state) - 1.0
                if cell in cells:
                    return 1.0
                return -self.distance(state.robot, frozenset({cell}), state) - self.distance(cell, cells) - 2.0

            return lies_in
        device = next(d for d in layout.devices if d.name == kind.device)
        controls = self.controls[device.name]

        def in_state(state: WorldState) -> float:
            if dict(state.devices)[device.name] == kind.state:
                return 1.0
            return -self.distance(state.robot, controls, state) - 1.0

        return in_state

    def abbreviations(self) -> Mapping[str, str]:
        return self.short_words

    def other_words(self) -> frozenset[str]:
        """The devices' names and words: things atoms talk about without naming them."""
        return frozenset(word for device in self.layout.devices for word in (*device.english.split(), *device.words))

    def way_words(self) -> frozenset[str]:
        """The lifts' and stairs' words."""
        return frozenset(word for lift in self.layout.lifts or () for name in (lift.english, *lift.words)
                         for word in name.lower().split())

    def level_of(self, atom) -> int | None:
        """The level of the cells where the robot makes the atom hold (:meth:`_made_at`, items
        where they lie at the start), if they are on one."""
        cells = self._made_at(atom, self._start) if self.layout.levels > 1 else None
        levels = {cell[0] + 1 for cell in cells or ()}
        return levels.pop() if len(levels) == 1 else None

    @cached_property
    def _switches(self) -> tuple[Switch, ...]:
        """Each device with the words of each state: its name, its actions' words ("unlockDoor",
        "turn_on": "unlock", "turn on") and its atom's phrases' words less the names of the
        world's things in them ("kill the {device}", "light up the shop"), less any word every
        state or every action has."""
        def words_of(*names: str) -> set[str]:
            return {w for name in names for w in re.findall(r"[a-z]+", name.lower())}

        names = sorted({n.lower() for values in self.values.values() for v in values for n in (v.english, *v.words)}
                       | {n.lower() for device in self.layout.devices for n in (device.english, *device.words)},
                       key=len, reverse=True)
        named = re.compile(r"\b(?:" + "|".join(map(re.escape, names)) + r")\b") if names else None

        def unnamed(phrase: str) -> str:  # the phrase without the names of things in it
            phrase = re.sub(r"\{\w+\}", " ", phrase.lower())
            return named.sub(" ", phrase) if named else phrase

        found = []
        for device in self.layout.devices:
            states = {}
            # a word of every action names the device, not a state ("kettle" of "heatKettle",
            # "stopKettle"), though only one state be an atom
            action_words = {action: {w.lower() for w in re.findall(r"[A-Z]?[a-z]+", action)} for action in device.actions}
            naming = set.intersection(*action_words.values()) if len(action_words) > 1 else set()
            for kind in self.atom_kinds:
                if kind.kind == "device" and kind.device == device.name:
                    said = {kind.state.lower()}
                    for action, state in device.actions.items():
                        if state == kind.state:
                            said |= action_words[action] - naming
                    # and the file's own words for how it holds ("the roller shutter is up")
                    for phrase in (*kind.phrases, kind.holds):
                        said |= words_of(unnamed(phrase)) - _ANY_STATE
                    said -= _ANY_STATE
                    # a participle's verb too ("killed": "kill it"; "raised": "raise"), and a
                    # verb's participle ("the door being opened")
                    said |= {verb for word in said if len(word) > 4 and word.endswith("ed")
                             for verb in (word[:-2], word[:-1])}
                    said |= {word + ("d" if word.endswith("e") else "ed") for word in said
                             if len(word) > 2 and word.isalpha() and not word.endswith("ed")}
                    states[kind.state] = (kind.name, said)
            if len(states) > 1:  # a word of every state's actions says none ("oven" of "oven_on", "oven_off")
                common = set.intersection(*(said for _, said in states.values()))
                states = {state: (atom, said - common) for state, (atom, said) in states.items()}
            states = {state: (atom, tuple(sorted(said))) for state, (atom, said) in states.items()}
            if states:
                found.append(Switch(device.english, device.words, states))
        return tuple(found)

    def switches(self) -> Sequence[Switch]:
        return self._switches

    def entered_through(self, switch: Switch) -> str | None:
        """The room beside a door's cell; of several, the one whose name the door's shares a
        word with ("archive door": the archive, not the corridor's other room)."""
        door = next((d for d in self.layout.devices if d.passable and d.english == switch.english), None)
        if door is None:
            return None
        near = {moved for cell in door.cells for move in MOVES if (moved := self._moved(cell, move))}
        rooms = [room for room in self.layout.rooms if room.cells & near]
        if len(rooms) > 1:
            door_words = {w for name in (door.english, *door.words) for w in re.findall(r"[a-z]+", name.lower())}
            rooms = [room for room in rooms if door_words & {w for name in (room.english, *room.words)
                                                             for w in re.findall(r"[a-z]+", name.lower())}]
        return rooms[0].name if len(rooms) == 1 else None

    def switched_in(self, atom: str) -> str | None:
        device = next((d for kind in self.atom_kinds if kind.kind == "device" and kind.name == atom
                       for d in self.layout.devices if d.name == kind.device), None)
        if device is None or device.passable:
            return None
        return next((room.name for room in self.layout.rooms if device.cells <= room.cells), None)

    @cached_property
    def _opposites(self) -> dict[str, str]:
        """Each state's atom of a device with two, to the other's: "the oven is off" holds
        exactly when "the oven is on" does not."""
        found = {}
        for switch in self._switches:
            if len(switch.states) == 2:
                first, second = (atom for atom, _ in switch.states.values())
                found |= {first: second, second: first}
        return found

    def complement(self, atom):
        opposite = self._opposites.get(atom.name)
        return type(atom)(opposite, atom.args) if opposite else super().complement(atom)

    def relevant_part(self, state: WorldState, atoms) -> tuple:
        """The robot's cell, the items the atoms name (held, or where they lie), the devices
        they name and the doors: an item moves only when picked up or dropped, a device
        changes only by its own actions, and a door says where the robot can go."""
        items = {atom.args[0] for atom in atoms if self._kinds[atom.name].kind in ("holding", *PLACED)}
        devices = {self._kinds[atom.name].device for atom in atoms} | {door.name for door in self.doors.values()}
        return (state.robot, tuple(p for p in state.items if p[0] in items),
                tuple(p for p in state.devices if p[0] in devices))

    def reach_steps(self) -> int:
        """Twice the farthest any open cell is from the start (every move can be undone)."""
        return 2 * max(d for d in self._search(frozenset({self.layout.start}), self.sealed).values())

    @cached_property
    def _kinds(self) -> dict[str, AtomKind]:
        return {kind.name: kind for kind in self.atom_kinds}

    def steps_apart(self, first, then, state: WorldState) -> int:
        """From where ``first`` is made to hold to where ``then`` is (closed doors as open), and
        the action that makes ``then`` hold: a pick, a drop, a device's (none to arrive)."""
        here, there = self._made_at(first, state), self._made_at(then, state)
        if here is None or there is None:
            return 0
        return self._cells_apart(here, there) + (self._robot_cells(then) is None)

    def steps_between(self, first, then) -> int:
        """Between two atoms of where the robot is (a room, a landmark, a level): the fewest
        actions from a cell of the first to one of the second (closed doors as open); 0 for
        the others, which may hold anywhere."""
        here, there = self._robot_cells(first), self._robot_cells(then)
        return 0 if here is None or there is None else self._cells_apart(here, there)

    def _cells_apart(self, here: frozenset[Position], there: frozenset[Position]) -> float:
        """The fewest actions from a cell of ``here`` to one of ``there``, every door that can
        be opened open; kept for the next call."""
        if (here, there) not in self._apart:
            found = self._search(there, self.sealed)
            self._apart[here, there] = min((found.get(cell, math.inf) for cell in here), default=0)
        return self._apart[here, there]

    def _made_at(self, atom, state: WorldState) -> frozenset[Position] | None:
        """The cells the robot stands on when it makes the atom hold: the place it arrives
        at, where the item lies (to pick it up), where it is dropped, where a device is worked."""
        kind = self._kinds.get(atom.name)
        if kind is None:
            return None
        if kind.kind == "holding":
            cell = dict(state.items)[atom.args[0]]
            return None if cell is None else frozenset({cell})
        if kind.kind == "device":
            return self.controls[kind.device]
        if kind.kind in PLACED:
            return self._place_cells(KINDS[kind.kind][1], atom.args[1])
        return self._robot_cells(atom)

    def names_cells(self) -> bool:
        return False  # (no kind of a world file's atoms names a cell)

    def capitalised(self) -> Mapping[str, str]:
        layout = self.layout
        return {word: thing.english for thing in (*layout.rooms, *layout.landmarks, *layout.items)
                for word in thing.capitals}

    def is_whereabouts(self, atom) -> bool:
        kind = self._kinds.get(atom.name)
        return kind is not None and kind.kind in WHEREABOUTS

    def _robot_cells(self, atom) -> frozenset[Position] | None:
        """The cells the robot is on while a position atom holds; None for other atoms."""
        if not self.is_whereabouts(atom):
            return None
        kind = self._kinds[atom.name]
        return self._place_cells(KINDS[kind.kind][0], atom.args[0])

    def _place_cells(self, type_name: str, symbol) -> frozenset[Position]:
        return next(thing.cells for thing in self._types[type_name] if thing.symbol == symbol)

    def steps_to_hold(self, atom, state: WorldState) -> int:
        """The signal below 0 is the actions still needed (see the module's docstring)."""
        value = self.signal(atom, state)
        return 0 if value >= 0 else (10**6 if math.isinf(value) else math.ceil(-value))

    # Settings, keys, learning --------------------------------------------------------

    def settings_of(self, state: WorldState) -> dict[str, str]:
        out = {}
        room = next((r.name for r in self.layout.rooms if state.robot in r.cells), None)
        if room is not None:
            out["room"] = room
        if self.layout.levels > 1:
            out["floor"] = str(state.robot[0] + 1)
        out.update(dict(state.devices))
        return out

    @property
    def keys(self) -> Mapping[str, Sequence[str]]:
        items = [item.name for item in self.layout.items]
        keys: dict[str, tuple[str, ...]] = {
            "ArrowUp": ("up",), "ArrowDown": ("down",), "ArrowLeft": ("left",), "ArrowRight": ("right",),
            "w": (self.idle_action,)}
        if self.layout.levels > 1:
            keys |= {"PageUp": ("ascend",), "PageDown": ("descend",), "+": ("ascend",), "-": ("descend",)}
        if items:
            keys |= {"p": tuple(f"pick:{i}" for i in items), "d": tuple(f"drop:{i}" for i in items)}
        for device in self.layout.devices:
            key = next((c for c in device.name.lower() if c.isalpha() and c not in keys and c not in "pdw"), None)
            if key is not None:
                keys[key] = tuple(device.actions)
        return keys

    @cached_property
    def _cells(self) -> list[Position]:
        return sorted(self.layout.open)

    def features(self, state: WorldState, atoms=()) -> np.ndarray:
        """As many numbers whatever the map's size: the robot's cell as coordinates; for each
        of the task's atoms, whether it holds, how near it is (1 / (1 + the actions still
        needed)) and which moves bring it nearer (a compass to each); each item's cell and
        whether it is carried; each device's state one-hot."""
        layout = self.layout
        scale = (max(layout.levels - 1, 1), max(layout.width - 1, 1), max(layout.height - 1, 1))
        values = [c / s for c, s in zip(state.robot, scale)]
        moved = [self.step(state, move) for move in (*MOVES, *(CLIMBS if layout.levels > 1 else ()))]
        for atom in atoms:
            steps = self.steps_to_hold(atom, state)
            values += [float(steps == 0), 1.0 / (1.0 + steps)]
            values += [float(after != state and self.steps_to_hold(atom, after) < steps) for after in moved]
        for _, cell in state.items:
            here = cell if cell is not None else state.robot
            values += [*(c / s for c, s in zip(here, scale)), float(cell is None)]
        devices = dict(state.devices)
        for device in layout.devices:
            values += [float(devices[device.name] == s) for s in device.states]
        return np.array(values, dtype=np.float32)

    def randomize(self, state: WorldState, rng: np.random.Generator) -> WorldState:
        """The robot on a random open cell (not in a closed doorway)."""
        closed = self._closed(state)
        cells = [cell for cell in self._cells if cell not in closed] if closed else self._cells
        return replace(state, robot=cells[int(rng.integers(len(cells)))])

    def training_phrases(self) -> Mapping[str, Sequence[str]]:
        """Each atom's phrases: the file's own, and the templates of its kind
        (``phrases.json``), each said of every thing it can name."""
        templates = json.loads(resources.files("dialoguestl.domain.world").joinpath("phrases.json").read_text())
        out: dict[str, list[str]] = {}
        for kind in self.atom_kinds:
            if kind.kind == "device":
                device = next(d for d in self.layout.devices if d.name == kind.device)
                said = [t.format(device=device.english, state=kind.state) for t in templates["device"]]
                said += [p.format(device=device.english) for p in kind.phrases]
            else:
                said = [template.format(**self._said_of(kind, n, templates["ordinals"]))
                        for n, template in enumerate([*templates[kind.kind], *kind.phrases])]
            out[kind.name] = list(dict.fromkeys(said))
        out["none"] = list(templates["none"])
        return out

    def _said_of(self, kind: AtomKind, number: int, ordinals: Sequence[str]) -> dict[str, str]:
        """The things the ``number``-th phrase of an atom kind names, one per parameter, in
        turn: each thing of the first type, then of the second for each of those."""
        out, turn = {}, number
        for type_name in KINDS[kind.kind]:
            things = self._types[type_name]
            out[type_name] = _name_of(things[turn % len(things)], number, self.nouns[type_name], ordinals)
            turn = number + turn // len(things)
        return out

    # Messages and pictures -------------------------------------------------------------

    def physics(self) -> list[str]:
        """What `dialoguestl world` says of where the robot may climb and which doors block it."""
        lines = []
        layout = self.layout
        if layout.levels > 1 and layout.lifts is None:
            lines.append("climbs      anywhere: up or down onto the same cell, where it is open (the file names no lifts)")
        for lift in layout.lifts or ():
            served = sorted(cell[0] + 1 for cell in lift.cells)
            _, x, y = next(iter(lift.cells))
            lines.append(f"climbs      at the {lift.english} ({x}, {y}), floors {served[0]} to {served[-1]}")
        devices = dict(self.initial_state().devices)
        for door in self.doors.values():
            lines.append(f"door        the {door.english} at {self.describe_position(next(iter(door.cells)))}: passable "
                         f"when {' or '.join(door.passable)} ({devices[door.name]} at the start)")
        return lines

    def describe_position(self, position: Position) -> str:
        level, x, y = position
        cell = f"({x}, {y})"
        return f"{cell} on {self.layout.level_things[level].english}" if self.layout.levels > 1 else cell

    def describe(self, state: WorldState) -> str:
        where = self.describe_position(state.robot)
        room = next((r.english for r in self.layout.rooms if state.robot in r.cells), None)
        return f"robot at {where}" + (f", in the {room}" if room else "")

    def picture(self, trace: Sequence[WorldState], current: bool = False):
        from dialoguestl.domain.world.render import draw

        return draw(self, trace, current)

    def ascii_art(self, trace: Sequence[WorldState]) -> str:
        from dialoguestl.domain.world.render import ascii_art

        return ascii_art(self, trace)


def _plane(a: Position, b: Position) -> int:
    return abs(a[1] - b[1]) + abs(a[2] - b[2])


def _name_of(thing: Thing, number: int, nouns: Sequence[str], ordinals: Sequence[str]) -> str:
    """One of the ways to name a thing, varied with ``number``: "the red room", "the red
    area"; "floor 2", "the second floor", "level 2"."""
    noun = nouns[number % len(nouns)] if nouns else None
    if thing.number is not None:
        noun = noun or thing.english.split()[0]
        if number % 2 == 0 or thing.number > len(ordinals):  # ("the eleventh floor": past the ordinals known)
            return f"{noun} {thing.number}"
        return f"the {ordinals[thing.number - 1]} {noun}"
    words = thing.english.split()
    if noun and number % 3 == 2 and len(words) > 1 and words[-1] in nouns:
        words[-1] = noun
    return "the " + " ".join(words)


# Reading a world description ---------------------------------------------------------

def read_world(description: object, name: str, where: str = "world") -> FileWorld:
    """The domain a world description gives, or a :class:`WorldError` naming the field."""
    return _Reader(where).world(description, name)


class _Reader:
    def __init__(self, where: str) -> None:
        self.where = where

    def fail(self, path: str, message: str):
        raise WorldError(f"{self.where}: {path}: {message}")

    def need(self, mapping: Mapping, key: str, path: str, kind: type | tuple, default=...):
        if key not in mapping:
            if default is not ...:
                return default
            self.fail(path or "the top level", f"has no field {key!r}")
        value = mapping[key]
        kinds = kind if isinstance(kind, tuple) else (kind,)
        if not isinstance(value, kinds) or (isinstance(value, bool) and bool not in kinds):
            names = " or ".join({int: "a number", str: "text", list: "a list", dict: "an object",
                                 bool: "true or false"}[k] for k in kinds)
            self.fail(f"{path}.{key}" if path else key, f"must be {names}, not {json.dumps(value)}")
        return value

    def known(self, entry: Mapping, path: str, fields: tuple[str, ...]) -> None:
        """No field but these (a misspelt one would be silently ignored)."""
        for key in entry:
            if key not in fields:
                self.fail(f"{path}.{key}", f"is not a field here; the fields are {', '.join(fields)}")

    def english(self, entry: Mapping, path: str, default: str) -> str:
        """A thing's name in English: some words, not blank."""
        english = self.need(entry, "english", path, str, default)
        if not english.strip():
            self.fail(f"{path}.english", "must name it in words, not be blank")
        return english

    def words(self, entry: Mapping, path: str, key: str = "words") -> tuple[str, ...]:
        words = self.need(entry, key, path, list, [])
        for number, word in enumerate(words):
            if not isinstance(word, str) or not word.strip():
                self.fail(f"{path}.{key}[{number}]", f"must be a word, not {short(json.dumps(word))}")
        return tuple(w.lower().strip() for w in words)

    def capitals(self, entry: Mapping) -> tuple[str, ...]:
        """The thing's words (checked by :meth:`words`) written in capitals."""
        return tuple(w.strip() for w in entry.get("words", ()) if w.strip().isupper() and len(w.strip()) > 1)

    def world(self, description: object, name: str) -> FileWorld:
        if not isinstance(description, Mapping):
            self.fail("the top level", "must be an object")
        for key in description:
            if key not in ("format", "name", "about", "untimed", "levels", "map", "nouns", "rooms", "landmarks",
                           "items", "devices", "lifts", "start", "atoms", "level_words", "language"):
                self.fail(key, "is not a field of a world file (see docs/world-format.md)")
        untimed = self.need(description, "untimed", "", bool, False)
        maps = self.need(description, "map", "", list)
        levels = self.need(description, "levels", "", int, 1)
        if not 1 <= levels <= MAX_LEVELS:
            self.fail("levels", f"must be between 1 and {MAX_LEVELS}, not {levels}")
        if maps and all(isinstance(row, str) for row in maps):
            maps = [maps] * levels  # one plan for every level
        elif len(maps) != levels:
            self.fail("map", f"must be one list of rows, or {levels} of them (one per level)")
        marks: dict[str, str] = {}
        rooms_in = self.need(description, "rooms", "", list, [])
        for number, entry in enumerate(rooms_in):
            path = f"rooms[{number}]"
            if not isinstance(entry, Mapping):
                self.fail(path, "must be an object")
            self.known(entry, path, ("name", "mark", "english", "words", "colour"))
            mark = self.need(entry, "mark", path, str)
            if len(mark) != 1 or mark in (WALL, OPEN):
                self.fail(f"{path}.mark", f"must be one character other than {WALL!r} and {OPEN!r}, not {mark!r}")
            if mark in marks:
                self.fail(f"{path}.mark", f"{mark!r} already marks room {marks[mark]!r}")
            marks[mark] = self.need(entry, "name", path, str)
        width, height, open_cells, room_cells = self.plan(maps, marks)
        nouns_in = self.need(description, "nouns", "", dict, {})
        self.known(nouns_in, "nouns", ("room", "level", "landmark", "item"))
        nouns = {}
        for type_name in ("room", "level", "landmark", "item"):
            nouns[type_name] = self.words(nouns_in, "nouns", key=type_name)
        rooms = []
        for number, entry in enumerate(rooms_in):
            path = f"rooms[{number}]"
            room = self.name(entry, path)
            cells = room_cells.get(entry["mark"], set())
            if not cells:
                self.fail(f"{path}.mark", f"{entry['mark']!r} is on no cell of the map")
            english = self.english(entry, path, f"{room} room")
            colour = self.need(entry, "colour", path, str, None)
            if colour is not None:
                try:
                    ImageColor.getrgb(colour)
                except ValueError:
                    self.fail(f"{path}.colour", f"{short(colour)!r} is not a colour (a name such as 'red', or "
                                                "'#rrggbb')")
            words = (*self.words(entry, path), *english.lower().split(), *nouns["room"])
            rooms.append(Thing(room, english.lower(), tuple(dict.fromkeys(words)), colour, frozenset(cells),
                               mark=entry["mark"], capitals=self.capitals(entry), written=self.words(entry, path)))
        level_noun = (nouns["level"] or ("level",))[0]
        named = self.need(description, "level_words", "", dict, {})
        for key in named:
            if not (_NUMBER.match(key) and 1 <= int(key) <= levels):
                self.fail("level_words", f"{short(key)!r} is not a level (1 to {levels})")
        level_things = tuple(
            Thing(str(n + 1), f"{level_noun} {n + 1}",
                  (*self.words({"words": named.get(str(n + 1), [])}, f"level_words.{n + 1}"), *nouns["level"]),
                  cells=frozenset(c for c in open_cells if c[0] == n), number=n + 1)
            for n in range(levels))
        landmarks = tuple(self.point(entry, f"landmarks[{number}]", open_cells, levels, nouns["landmark"], numbered=True)
                          for number, entry in enumerate(self.need(description, "landmarks", "", list, [])))
        items = tuple(self.point(entry, f"items[{number}]", open_cells, levels, nouns["item"])
                      for number, entry in enumerate(self.need(description, "items", "", list, [])))
        devices = tuple(self.device(entry, f"devices[{number}]", open_cells, levels)
                        for number, entry in enumerate(self.need(description, "devices", "", list, [])))
        self.unique([*rooms], "rooms")
        self.unique([*landmarks], "landmarks")
        self.unique([*items, *devices], "items and devices")
        self.actions_unique(devices)
        lifts_in = self.need(description, "lifts", "", list, None)
        lifts = None
        if lifts_in is not None:
            if levels == 1:
                self.fail("lifts", "a world of one level has nothing to climb to")
            lifts = tuple(self.lift(entry, number, open_cells, levels) for number, entry in enumerate(lifts_in))
            self.lifts_apart(lifts)
        start_in = self.need(description, "start", "", dict)
        self.known(start_in, "start", ("at",))
        start = self.cell(start_in, "start", open_cells, levels)
        layout = Layout(width, height, levels, frozenset(open_cells), tuple(rooms), level_things, landmarks, items,
                        devices, start, lifts)
        atoms = self.atoms(self.need(description, "atoms", "", dict), layout)
        world_name = self.need(description, "name", "", str, name)
        world = FileWorld(layout, atoms, world_name, untimed, description, nouns)
        self.reachable(world, [("rooms", rooms), ("landmarks", landmarks), ("items", items), ("devices", devices)])
        world.warnings = self.warnings(world)
        world.short_words = self.language(self.need(description, "language", "", dict, {}))
        return world

    def language(self, entry: Mapping) -> dict[str, str]:
        """The world's own words: ``abbreviations``, each short word and the word it stands
        for ("fl": "floor"), and ``words``, each other word its people use and the words of
        the language it is read as ("hover": "stay", "hovering": "staying"), as written."""
        self.known(entry, "language", ("abbreviations", "words"))
        out = {}
        for key in ("abbreviations", "words"):
            for word, meant in self.need(entry, key, "language", dict, {}).items():
                if not _NAME.match(word) or not isinstance(meant, str) or not meant.strip():
                    self.fail(f"language.{key}.{short(word)}", "must map a word to the words it stands for, "
                                                                f"not {short(json.dumps(meant))}")
                out[word.lower()] = meant.lower().strip()
        return out

    def plan(self, maps: list, marks: Mapping[str, str]):
        width = height = None
        open_cells: set[Position] = set()
        room_cells: dict[str, set[Position]] = {}
        for level, rows in enumerate(maps):
            path = f"map[{level}]" if len(maps) > 1 else "map"
            if not isinstance(rows, list) or not rows or not all(isinstance(r, str) for r in rows):
                self.fail(path, "must be a list of rows of text, one character per cell")
            if height is None:
                height, width = len(rows), len(rows[0])
            if not (1 <= width <= MAX_SIDE and 1 <= height <= MAX_SIDE):
                self.fail(path, f"must be between 1 and {MAX_SIDE} cells on each side")
            if len(rows) != height:
                self.fail(path, f"has {len(rows)} rows; the first level has {height}")
            for y, row in enumerate(rows):
                if len(row) != width:
                    self.fail(f"{path}[{y}]", f"has {len(row)} cells; the first row has {width}")
                for x, mark in enumerate(row):
                    if mark == WALL:
                        continue
                    if mark != OPEN and mark not in marks:
                        self.fail(f"{path}[{y}]", f"column {x}: {mark!r} is neither {WALL!r}, {OPEN!r} nor a room's mark")
                    open_cells.add((level, x, y))
                    if mark != OPEN:
                        room_cells.setdefault(mark, set()).add((level, x, y))
        return width, height, open_cells, room_cells

    def name(self, entry: Mapping, path: str, numbered: bool = False) -> str:
        """A thing's symbol in formulas: a name, or for a numbered kind (landmarks) a number
        from 1 to MAX_NUMBER."""
        symbol = self.need(entry, "name", path, (str, int) if numbered else str)
        text = str(symbol)
        if numbered and _NUMBER.match(text):
            if not 1 <= int(text) <= MAX_NUMBER:
                self.fail(f"{path}.name", f"a number names a {path.split('[')[0].rstrip('s')} from 1 to {MAX_NUMBER}, "
                                          f"not {text}")
            return str(int(text))
        if not _NAME.match(text):
            numbers = " (or a number from 1 to {MAX_NUMBER})".format(MAX_NUMBER=MAX_NUMBER) if numbered else ""
            self.fail(f"{path}.name", f"must be a letter then letters, digits or '_'{numbers}, not {short(text)!r}")
        if text in RESERVED:
            self.fail(f"{path}.name", f"{text!r} is a word formulas reserve ({', '.join(sorted(RESERVED))})")
        return text

    def cell(self, entry: Mapping, path: str, open_cells: set[Position], levels: int) -> Position:
        at = self.need(entry, "at", path, list)
        if len(at) not in (2, 3) or not all(isinstance(v, int) and not isinstance(v, bool) for v in at):
            self.fail(f"{path}.at", f"must be [x, y] or [x, y, level], not {json.dumps(at)}")
        level = at[2] if len(at) == 3 else 1
        if not 1 <= level <= levels:
            self.fail(f"{path}.at", f"level {level} is not one of 1 to {levels}")
        position = (level - 1, at[0], at[1])
        if position not in open_cells:
            self.fail(f"{path}.at", f"{json.dumps(at)} is a wall or off the map")
        return position

    def point(self, entry: object, path: str, open_cells, levels: int, nouns: tuple, numbered: bool = False) -> Thing:
        if not isinstance(entry, Mapping):
            self.fail(path, "must be an object")
        device = path.startswith("devices")
        self.known(entry, path, ("name", "at", "english", "words",
                                 *(("states", "state", "actions", "passable") if device else ())))
        symbol = self.name(entry, path, numbered)
        number = int(symbol) if numbered and _NUMBER.match(symbol) else None
        noun = nouns[0] if nouns else path.split("[")[0].rstrip("s")
        english = self.english(entry, path, f"{noun} {symbol}" if number is not None else symbol)
        words = (*self.words(entry, path), *english.lower().split(), *nouns)
        if number is not None:
            words = tuple(w for w in words if not w.isdigit())
        return Thing(symbol, english.lower(), tuple(dict.fromkeys(words)),
                     cells=frozenset({self.cell(entry, path, open_cells, levels)}), number=number,
                     capitals=self.capitals(entry), written=self.words(entry, path))

    def device(self, entry: object, path: str, open_cells, levels: int) -> Thing:
        point = self.point(entry, path, open_cells, levels, ())
        states = self.need(entry, "states", path, list)
        if len(states) < 2 or not all(isinstance(s, str) and _NAME.match(s) for s in states):
            self.fail(f"{path}.states", "must list at least two states, each a word")
        actions = self.need(entry, "actions", path, dict)
        for action, state in actions.items():
            if not _NAME.match(action) or action in (*MOVES, *CLIMBS, "wait"):
                self.fail(f"{path}.actions", f"{action!r} cannot name an action")
            if state not in states:
                self.fail(f"{path}.actions.{action}", f"{state!r} is not one of the states {', '.join(states)}")
        start = self.need(entry, "state", path, str, states[0])
        if start not in states:
            self.fail(f"{path}.state", f"{start!r} is not one of the states {', '.join(states)}")
        passable = self.need(entry, "passable", path, list, [])
        for state in passable:
            if state not in states:
                self.fail(f"{path}.passable", f"{short(json.dumps(state))} is not one of the states {', '.join(states)}")
        if passable and set(passable) == set(states):
            self.fail(f"{path}.passable", "lists every state, so the door never blocks; list the states it lets "
                                          "the robot through in (\"open\")")
        return replace(point, states=tuple(states), actions=dict(actions), start=start,
                       passable=tuple(dict.fromkeys(passable)))

    def lift(self, entry: object, number: int, open_cells, levels: int) -> Thing:
        """A lift or stairs (``lifts[number]``): a cell of the plan and the levels it joins, in a
        run (default: all); the robot climbs only between two of them."""
        path = f"lifts[{number}]"
        if not isinstance(entry, Mapping):
            self.fail(path, "must be an object")
        self.known(entry, path, ("at", "levels", "english", "words"))
        at = self.need(entry, "at", path, list)
        if len(at) != 2 or not all(isinstance(v, int) and not isinstance(v, bool) for v in at):
            self.fail(f"{path}.at", f"must be [x, y] (its levels are in \"levels\"), not {short(json.dumps(at))}")
        served = self.need(entry, "levels", path, list, list(range(1, levels + 1)))
        if (len(served) < 2 or not all(isinstance(v, int) and not isinstance(v, bool) for v in served)
                or sorted(served) != list(range(min(served), min(served) + len(served)))):
            self.fail(f"{path}.levels", f"must be two or more levels in a run, such as [1, 2, 3], not "
                                        f"{short(json.dumps(served))}")
        if not (1 <= min(served) and max(served) <= levels):
            self.fail(f"{path}.levels", f"are levels 1 to {levels}, not {short(json.dumps(served))}")
        cells = frozenset((level - 1, at[0], at[1]) for level in served)
        for level in sorted(served):
            if (level - 1, at[0], at[1]) not in open_cells:
                self.fail(f"{path}.at", f"{json.dumps(at)} is a wall or off the map on level {level}")
        english = self.english(entry, path, "lift")
        words = (*self.words(entry, path), *english.lower().split())
        return Thing(f"lift{number}", english.lower(), tuple(dict.fromkeys(words)), cells=cells)

    def lifts_apart(self, lifts: Sequence[Thing]) -> None:
        """No two lifts on one cell (their levels would merge into one lift)."""
        seen: dict[tuple[int, int], int] = {}
        for number, lift in enumerate(lifts):
            _, x, y = next(iter(lift.cells))
            if (x, y) in seen:
                self.fail(f"lifts[{number}].at", f"[{x}, {y}] is also where lifts[{seen[x, y]}] is; give one lift "
                                                 "all its levels")
            seen[x, y] = number

    def warnings(self, world: FileWorld) -> tuple[str, ...]:
        """What a file may mean but likely does not: a door closed at the start that no
        action opens (the robot can never pass it)."""
        out = []
        for number, device in enumerate(world.layout.devices):
            if next(iter(device.cells)) in world.sealed:
                out.append(f"devices[{number}].passable: the {device.english} is closed at the start and no action "
                           "opens it, so the robot can never pass it")
        return tuple(out)

    def actions_unique(self, devices: Sequence[Thing]) -> None:
        """No two devices share an action (one of them could never be used)."""
        owner: dict[str, str] = {}
        for number, device in enumerate(devices):
            for action in device.actions:
                if action in owner:
                    self.fail(f"devices[{number}].actions.{action}", f"is also an action of the device {owner[action]!r}; "
                                                                     "each device needs actions of its own")
                owner[action] = device.name

    def reachable(self, world: FileWorld, kinds) -> None:
        """Every room, landmark, item and device has a cell the robot can reach from the start
        (the world's own search: between open cells, up or down where it may climb, and
        through every door some action opens)."""
        found = world._search(frozenset({world.layout.start}), world.sealed)  # (every move can be undone)
        for path, things in kinds:
            for number, thing in enumerate(things):
                cells = world.controls[thing.name] if path == "devices" else thing.cells
                if not any(cell in found for cell in cells):
                    field = "mark" if path == "rooms" else "at"
                    ways = "open cells" + (", lifts" if world.layout.lifts is not None else "") + (
                        " and doors it can open" if world.doors else "")
                    self.fail(f"{path}[{number}].{field}", f"the robot can never reach the {thing.english} from the "
                                                           f"start (no way through {ways})")

    def unique(self, things: Sequence[Thing], path: str) -> None:
        seen = set()
        for thing in things:
            if thing.name in seen:
                self.fail(path, f"two are named {thing.name!r}")
            seen.add(thing.name)

    def atoms(self, entries: Mapping, layout: Layout) -> list[AtomKind]:
        if not entries:
            self.fail("atoms", "must name at least one atom")
        parts = {"room": layout.rooms, "level": layout.level_things if layout.levels > 1 else (),
                 "landmark": layout.landmarks, "item": layout.items}
        out = []
        for atom, entry in entries.items():
            path = f"atoms.{atom}"
            if not _NAME.match(atom) or atom in RESERVED:
                reserved = f" (formulas reserve {', '.join(sorted(RESERVED))})" if atom in RESERVED else ""
                self.fail("atoms", f"{short(atom)!r} cannot name an atom{reserved}")
            if not isinstance(entry, Mapping):
                self.fail(path, "must be an object")
            self.known(entry, path, ("kind", "holds", "fails", "phrases", "device", "state"))
            kind = self.need(entry, "kind", path, str)
            if kind not in KINDS:
                self.fail(f"{path}.kind", f"{kind!r} is not one of {', '.join(KINDS)}")
            holds = self.need(entry, "holds", path, str)
            fails = self.need(entry, "fails", path, str)
            phrases = tuple(self.need(entry, "phrases", path, list, []))
            device = state = None
            if kind == "device":
                device = self.need(entry, "device", path, str)
                found = next((d for d in layout.devices if d.name == device), None)
                if found is None:
                    self.fail(f"{path}.device", f"there is no device {device!r}")
                state = self.need(entry, "state", path, str)
                if state not in found.states:
                    self.fail(f"{path}.state", f"{state!r} is not one of {device}'s states {', '.join(found.states)}")
            for type_name in KINDS[kind]:
                if not parts[type_name]:
                    self.fail(f"{path}.kind", f"{kind} needs {type_name}s, and the world has none")
            for text, key in ((holds, "holds"), (fails, "fails"), *((p, "phrases") for p in phrases)):
                if not isinstance(text, str):
                    self.fail(f"{path}.{key}", f"must be text, not {json.dumps(text)}")
                placeholders = ("device",) if kind == "device" else KINDS[kind]
                allowed = set(placeholders) if key == "phrases" or kind != "device" else set()
                try:
                    fields = [field for _, field, _, _ in Formatter().parse(text) if field is not None]
                except ValueError as error:  # a lone brace
                    self.fail(f"{path}.{key}", f"{error} (write {{{{ or }}}} for a brace itself)")
                for field in fields:
                    if field not in allowed:
                        self.fail(f"{path}.{key}", f"{{{short(field)}}} is not a placeholder here"
                                  + (f" (use {' or '.join(f'{{{p}}}' for p in placeholders)})" if allowed else ""))
            out.append(AtomKind(atom, kind, holds, fails, device, state, phrases))
        return out
