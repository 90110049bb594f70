"""The paper's grid world: cells ``(x, y)``, ``x`` to the right, ``y`` downward.

Loaded from a world description in the authors' JSON format. The robot may step onto
wall and water cells (that is what ``robotAtWall`` / ``robotAtWater`` detect); moving
off the grid leaves it in place. Object actions work only on the object's cell; an item
is picked up only on its cell and dropped on the robot's cell.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from functools import cached_property
from importlib import resources
from pathlib import Path

import numpy as np

from dialoguestl.domain.base import AtomSpec, DemoError, Domain, DomainError, ParamSpec, Place, Value, carry
from dialoguestl.domain.files import read_json

Cell = tuple[int, int]
MOVES = {"up": (0, -1), "down": (0, 1), "left": (-1, 0), "right": (1, 0)}
# object action -> (object, state field, new value)
OBJECT_ACTIONS = {
    "lampOn": ("lamp", "lamp_on", True),
    "lampOff": ("lamp", "lamp_on", False),
    "fireOn": ("fire", "fire_on", True),
    "fireOff": ("fire", "fire_on", False),
    "openDoor": ("door", "door_open", True),
    "closeDoor": ("door", "door_open", False),
    "plugCharger": ("charger", "charger_plugged", True),
    "unplugCharger": ("charger", "charger_plugged", False),
}
# the atoms that show each object's state field, by their names' beginning
OBJECT_FIELDS = {"lamp": "lamp_on", "fire": "fire_on", "door": "door_open", "charger": "charger_plugged"}
# initial-state override -> (state field, {word: value})
OVERRIDES = {
    "fire": ("fire_on", {"on": True, "off": False}),
    "lamp": ("lamp_on", {"on": True, "off": False}),
    "door": ("door_open", {"open": True, "closed": False}),
    "chair": ("chair_occupied", {"occupied": True, "empty": False}),
    "charger": ("charger_plugged", {"plugged": True, "unplugged": False}),
}
MAX_SIDE = 100  # cells along a side
ITEM_NAMES = {("purple", "cube"): "purpleCube", ("green", "cube"): "greenCube", ("null", "key"): "key"}


class WorldError(ValueError):
    """A world description that cannot be read; names the object and field."""


@dataclass(frozen=True)
class GridState:
    robot: Cell
    items: tuple[tuple[str, Cell | None], ...]  # None: carried by the robot
    lamp_on: bool
    fire_on: bool
    door_open: bool
    charger_plugged: bool
    chair_occupied: bool  # by someone else: the robot cannot sit
    sitting: bool

    def item_cell(self, item: str) -> Cell | None:
        return dict(self.items)[item]

    def carried(self, item: str) -> bool:
        return dict(self.items)[item] is None


@dataclass(frozen=True)
class Layout:
    """The fixed part of a world: size, walls, water and where each object stands."""

    width: int
    height: int
    start: Cell
    objects: Mapping[str, Cell]  # lamp, chair, door, fire, charger
    walls: frozenset[Cell]
    water: frozenset[Cell]


def _distance(a: Cell, b: Cell) -> int:
    return abs(a[0] - b[0]) + abs(a[1] - b[1])


def _nearest(cell: Cell, cells: frozenset[Cell]) -> float:
    return min((_distance(cell, other) for other in cells), default=float("inf"))


class GridWorld(Domain):
    """The DialogueSTL paper's world as a domain."""

    idle_action = "wait"

    def __init__(self, layout: Layout, initial: GridState, name: str = "paper") -> None:
        self.name = name
        self.layout = layout
        self._initial = initial

    @classmethod
    def from_file(cls, path: str | Path, name: str | None = None) -> GridWorld:
        description = read_json(path, "world", WorldError)
        return cls.from_description(description, name or Path(path).stem)

    @classmethod
    def default(cls) -> GridWorld:
        text = resources.files("dialoguestl.domain.paper").joinpath("world.json").read_text()
        return cls.from_description(json.loads(text), "paper")

    @classmethod
    def from_description(cls, description: Mapping, name: str = "paper") -> GridWorld:
        return cls(*_read_world(description), name=name)

    # Vocabulary ----------------------------------------------------------------------

    @cached_property
    def _vocabulary(self) -> dict:
        return json.loads(resources.files("dialoguestl.domain.paper").joinpath("vocabulary.json").read_text())

    @cached_property
    def atom_specs(self) -> Mapping[str, AtomSpec]:
        signals = _signal_functions(self.layout)
        specs = {}
        for name, entry in self._vocabulary["atoms"].items():
            params = tuple(ParamSpec(p, t) for p, t in entry["params"])
            specs[name] = AtomSpec(name, params, entry["holds"], entry["fails"], signals[name])
        return specs

    @cached_property
    def values(self) -> Mapping[str, Sequence[Value]]:
        items = self._vocabulary["items"]
        return {
            "item": tuple(Value(item, items[item]["english"], tuple(items[item]["words"])) for item, _ in self._initial.items),
            "column": tuple(Value(x, str(x)) for x in range(self.layout.width)),
            "row": tuple(Value(y, str(y)) for y in range(self.layout.height)),
        }

    @cached_property
    def actions(self) -> Sequence[str]:
        items = [item for item, _ in self._initial.items]
        return (
            list(MOVES)
            + [self.idle_action]
            + [f"pick:{item}" for item in items]
            + [f"drop:{item}" for item in items]
            + list(OBJECT_ACTIONS)
            + ["sit", "standUp"]
        )

    # Physics ---------------------------------------------------------------------------

    def initial_state(self, overrides: Mapping[str, str] | None = None) -> GridState:
        state = self._initial
        for key, word in (overrides or {}).items():
            if key not in OVERRIDES:
                raise DomainError(f"unknown setting {key!r}; settings are {', '.join(OVERRIDES)}")
            field, words = OVERRIDES[key]
            if not isinstance(word, str) or word not in words:
                raise DomainError(f"setting {key!r} takes {' or '.join(words)}, not {word!r}")
            state = replace(state, **{field: words[word]})
        return state

    def step(self, state: GridState, action: str) -> GridState:
        where = f"at {state.robot}"
        if action in MOVES:
            if state.sitting:
                raise DemoError(f"'{action}' while sitting on the chair {where}; stand up first")
            dx, dy = MOVES[action]
            x, y = state.robot[0] + dx, state.robot[1] + dy
            inside = 0 <= x < self.layout.width and 0 <= y < self.layout.height
            return replace(state, robot=(x, y)) if inside else state
        if action == self.idle_action:
            return state
        if action in OBJECT_ACTIONS:
            thing, field, value = OBJECT_ACTIONS[action]
            self._require_on(state, thing, action)
            return replace(state, **{field: value})
        verb, _, item = action.partition(":")
        if verb in ("pick", "drop") and item:
            return replace(state, items=tuple(carry(dict(state.items), state.robot, action, where).items()))
        if action == "sit":
            self._require_on(state, "chair", action)
            if state.chair_occupied:
                raise DemoError(f"'sit' {where}: the chair is occupied")
            return replace(state, sitting=True)
        if action == "standUp":
            if not state.sitting:
                raise DemoError(f"'standUp' {where}: the robot is not sitting")
            return replace(state, sitting=False)
        raise DemoError(f"unknown action {action!r} {where}; actions are {', '.join(self.actions)}")

    def _require_on(self, state: GridState, thing: str, action: str) -> None:
        cell = self.layout.objects.get(thing)
        if cell is None:
            raise DemoError(f"'{action}' at {state.robot}: this world has no {thing}")
        if state.robot != cell:
            raise DemoError(f"'{action}' at {state.robot}: the {thing} is at {cell}")

    @property
    def settings(self) -> Mapping[str, Sequence[str]]:
        return {name: tuple(words) for name, (_, words) in OVERRIDES.items()}

    def relevant_part(self, state: GridState, atoms) -> tuple:
        """The robot's cell and whether it sits or may sit (they decide where it can go), the cells of
        the items the atoms name and the states of the objects they name. Nothing else
        bears on those: an object's state changes only by its own actions and shows only
        in its own atoms, and an item moves only when it is picked up or dropped."""
        names = {atom.name for atom in atoms}
        items = {atom.args[0] for atom in atoms if atom.name in ("itemOnRobot", "itemAt")}
        fields = {field for prefix, field in OBJECT_FIELDS.items() if any(n.startswith(prefix) for n in names)}
        return (state.robot, state.sitting, state.chair_occupied, tuple((i, c) for i, c in state.items if i in items),
                tuple(getattr(state, f) for f in sorted(fields)))

    def steps_to_hold(self, atom, state: GridState) -> int:
        """Every signal is minus a distance in steps, and no action brings an atom more
        than one step closer to holding (``tests/domain`` checks it on random walks), so
        the shortfall below 0 is a lower bound on the actions still needed."""
        return max(0, math.ceil(-self.signal(atom, state)))

    def steps_apart(self, first, then, state: GridState) -> int:
        """From the cell where ``first`` is made to hold to where ``then`` is, and the action
        that makes ``then`` hold (none to be at a cell)."""
        here, there = _made_at(first, state, self.layout), _made_at(then, state, self.layout)
        if here is None or there is None:
            return 0
        return _distance(here, there) + (then.name != "robotAt")

    def reach_steps(self) -> int:
        """Twice the farthest cell is from the start (the robot may step onto any cell of the
        grid), and one more to stand up: an unbounded task's episode ("no limit")."""
        x, y = self.layout.start
        farthest = max(x, self.layout.width - 1 - x) + max(y, self.layout.height - 1 - y)
        return 2 * farthest + 1

    @cached_property
    def _places(self) -> tuple[Place, ...]:
        """The objects on their cells, the grid's corners, and each item on the cell it starts on."""
        found = []
        for thing, entry in self._vocabulary["places"]["objects"].items():
            if thing in self.layout.objects:
                x, y = self.layout.objects[thing]
                found.append(Place(entry["english"], tuple(entry["words"]), {"column": x, "row": y}))
        sides = {"left": ("column", 0), "right": ("column", self.layout.width - 1),
                 "top": ("row", 0), "bottom": ("row", self.layout.height - 1)}
        for name, entry in self._vocabulary["places"]["corners"].items():
            if name != "about":
                found.append(Place(entry["english"], tuple(entry["words"]), dict(sides[s] for s in entry["sides"])))
        items = self._vocabulary["items"]
        for item, cell in self._initial.items:
            if cell is not None:
                found.append(Place(f"the {items[item]['english']}", (*items[item]["english"].split(),),
                                   {"column": cell[0], "row": cell[1]}))
        return tuple(found)

    def places(self) -> Sequence[Place]:
        return self._places

    def settings_of(self, state: GridState) -> dict[str, str]:
        return {name: next(word for word, value in words.items() if value == getattr(state, field))
                for name, (field, words) in OVERRIDES.items()}

    @property
    def keys(self) -> Mapping[str, Sequence[str]]:
        items = [symbol for symbol, _ in self._initial.items]
        return {
            "ArrowUp": ("up",), "ArrowDown": ("down",), "ArrowLeft": ("left",), "ArrowRight": ("right",),
            "p": tuple(f"pick:{item}" for item in items), "d": tuple(f"drop:{item}" for item in items),
            "l": ("lampOn", "lampOff"), "f": ("fireOff", "fireOn"), "o": ("openDoor", "closeDoor"),
            "c": ("plugCharger", "unplugCharger"), "s": ("sit",), "u": ("standUp",), "w": (self.idle_action,),
        }

    def features(self, state: GridState, atoms=()) -> np.ndarray:
        """The robot's cell one-hot (a network tells neighbouring cells apart far more easily
        than from two coordinates) and as coordinates, each item's cell and whether it is
        carried, each object's state."""
        w, h = self.layout.width - 1, self.layout.height - 1
        cell = np.zeros(self.layout.width * self.layout.height)
        cell[state.robot[1] * self.layout.width + state.robot[0]] = 1.0
        values = [*cell, state.robot[0] / w, state.robot[1] / h]
        for _, cell in state.items:
            x, y = cell if cell is not None else state.robot
            values += [x / w, y / h, float(cell is None)]
        values += [float(state.lamp_on), float(state.fire_on), float(state.door_open), float(state.charger_plugged),
                   float(state.sitting)]
        return np.array(values, dtype=np.float32)

    def randomize(self, state: GridState, rng: np.random.Generator) -> GridState:
        """The robot on a random floor cell (neither wall nor water)."""
        free = [(x, y) for x in range(self.layout.width) for y in range(self.layout.height)
                if (x, y) not in self.layout.walls and (x, y) not in self.layout.water]
        return replace(state, robot=free[int(rng.integers(len(free)))], sitting=False)

    def complement(self, atom):
        opposite = self._vocabulary["complements"].get(atom.name)
        return type(atom)(opposite, atom.args) if opposite else super().complement(atom)

    def training_phrases(self) -> Mapping[str, Sequence[str]]:
        data = json.loads(resources.files("dialoguestl.domain.paper").joinpath("phrases.json").read_text())
        return {**data["atoms"], "none": data["none"]}

    def describe(self, state: GridState) -> str:
        return f"robot at {state.robot}"

    def picture(self, trace: Sequence[GridState], current: bool = False):
        from dialoguestl.domain.paper.render import draw

        return draw(self, trace, current)

    def ascii_art(self, trace: Sequence[GridState]) -> str:
        from dialoguestl.domain.paper.render import ascii_art

        return ascii_art(self, trace)


def _made_at(atom, state: GridState, layout: Layout) -> tuple[int, int] | None:
    """The cell where the robot stands when its action (or its arrival) makes the atom hold:
    a cell, where an item lies (to pick it up) or is dropped, an object's; None for others."""
    if atom.name in ("robotAt", "itemAt"):
        return tuple(atom.args[-2:])
    if atom.name == "itemOnRobot":
        return state.item_cell(atom.args[0])
    if atom.name in ("robotSittingOnChair", "robotStandingUp"):
        return layout.objects.get("chair")
    thing = next((name for name in OBJECT_FIELDS if atom.name.startswith(name)), None)  # ("lampOn": the lamp)
    return layout.objects.get(thing)


def _signal_functions(layout: Layout) -> dict:
    """Each atom's signal (the authors' convention): holds iff >= 0."""
    objects = layout.objects

    def object_state(thing: str, holds):
        def signal(state: GridState) -> float:
            if holds(state):
                return 1.0
            return -_distance(state.robot, objects[thing]) - 1.0

        return signal

    def item_on_robot(state: GridState, item: str) -> float:
        cell = state.item_cell(item)
        return 1.0 if cell is None else -_distance(state.robot, cell) - 1.0

    def item_at(state: GridState, item: str, x: int, y: int) -> float:
        cell = state.item_cell(item)
        return -_distance(state.robot, (x, y)) - 1.0 if cell is None else -float(_distance(cell, (x, y)))

    return {
        "robotAt": lambda state, x, y: -float(_distance(state.robot, (x, y))),
        "itemAt": item_at,
        "itemOnRobot": item_on_robot,
        "robotAtWall": lambda state: -float(_nearest(state.robot, layout.walls)),
        "robotAtWater": lambda state: -float(_nearest(state.robot, layout.water)),
        "lampOn": object_state("lamp", lambda s: s.lamp_on),
        "lampOff": object_state("lamp", lambda s: not s.lamp_on),
        "fireOn": object_state("fire", lambda s: s.fire_on),
        "fireOff": object_state("fire", lambda s: not s.fire_on),
        "doorOpen": object_state("door", lambda s: s.door_open),
        "doorClosed": object_state("door", lambda s: not s.door_open),
        "chargerPlugged": object_state("charger", lambda s: s.charger_plugged),
        "chargerUnplugged": object_state("charger", lambda s: not s.charger_plugged),
        "robotSittingOnChair": object_state("chair", lambda s: s.sitting),
        "robotStandingUp": object_state("chair", lambda s: not s.sitting),
    }


def _read_world(description: Mapping) -> tuple[Layout, GridState]:
    """Layout and initial state from the authors' world format."""

    def need(mapping, key, where, kind=None):
        if not isinstance(mapping, Mapping) or key not in mapping:
            raise WorldError(f"world description: {where} has no field {key!r}")
        value = mapping[key]
        if kind is not None and (not isinstance(value, kind) or isinstance(value, bool)):
            raise WorldError(f"world description: {where}.{key} must be {kind.__name__}, not {value!r}")
        return value

    width = need(description, "width", "the top level", int)
    height = need(description, "height", "the top level", int)
    robot = need(description, "robot", "the top level")
    for key, size in (("width", width), ("height", height)):
        if not 1 <= size <= MAX_SIDE:
            raise WorldError(f"world description: {key} must be between 1 and {MAX_SIDE}, not {size}")
    start = (need(robot, "x", "robot", int), need(robot, "y", "robot", int))
    if not (0 <= start[0] < width and 0 <= start[1] < height):
        raise WorldError(f"world description: robot at {start} is outside the {width}x{height} grid")
    objects: dict[str, Cell] = {}
    walls, water, items = set(), set(), []
    state = {"lamp_on": False, "fire_on": False, "door_open": False, "charger_plugged": False, "chair_occupied": False}
    floor = need(description, "objects_on_floor", "the top level", list)
    for index, entry in enumerate(floor):
        where = f"objects_on_floor[{index}]"
        if not isinstance(entry, Mapping):
            raise WorldError(f"world description: {where} must be an object, not {entry!r}")
        kind = need(entry, "type", where, str)
        cell = (need(entry, "x", where, int), need(entry, "y", where, int))
        if not (0 <= cell[0] < width and 0 <= cell[1] < height):
            raise WorldError(f"world description: {where} at {cell} is outside the {width}x{height} grid")
        shape = str(entry.get("shape"))
        if kind == "wall":
            walls.add(cell)
        elif kind == "water":
            water.add(cell)
        elif kind == "item":
            name = ITEM_NAMES.get((str(entry.get("color")), shape))
            if name is None:
                raise WorldError(f"world description: {where} is an unknown item ({entry.get('color')} {shape})")
            items.append((name, cell))
        elif kind in ("lamp", "fire", "door", "charger", "chair"):
            objects[kind] = cell
            field = {"lamp": "lamp_on", "fire": "fire_on", "door": "door_open", "charger": "charger_plugged"}.get(kind)
            if field:
                state[field] = shape in ("on", "open", "in_use", "plugged")
            else:
                state["chair_occupied"] = shape not in ("no_one_sitted_on_chair", "empty")
        else:
            raise WorldError(f"world description: {where} has unknown type {kind!r}")
    for index, entry in enumerate(need(description, "objects_on_robot", "the top level", list)):
        if not isinstance(entry, Mapping):
            raise WorldError(f"world description: objects_on_robot[{index}] must be an object, not {entry!r}")
        name = ITEM_NAMES.get((str(entry.get("color")), str(entry.get("shape"))))
        if name is None:
            raise WorldError(f"world description: objects_on_robot[{index}] is an unknown item")
        items.append((name, None))
    layout = Layout(width, height, start, objects, frozenset(walls), frozenset(water))
    initial = GridState(robot=start, items=tuple(items), sitting=False, **state)
    return layout, initial
