"""Worlds read from files: the format's checks, the two built-in worlds, their physics and
signals, and a copy edited by hand (a room added) that the whole pipeline picks up."""

import json
from importlib import resources

import numpy as np
import pytest

from dialoguestl.cli import main
from dialoguestl.dialogue import OracleUser, Session
from dialoguestl.domain import load_domain
from dialoguestl.domain.world import WorldError, read_world
from dialoguestl.rl.planner import plan
from dialoguestl.stl import Atom, canonical, parse, satisfies


def shipped(name: str) -> dict:
    return json.loads(resources.files("dialoguestl.domain.world").joinpath(f"{name}.json").read_text())


@pytest.fixture(scope="module")
def cleanup():
    return load_domain("cleanup")


@pytest.fixture(scope="module")
def drone():
    return load_domain("drone")


def test_the_built_in_worlds_have_the_atoms_the_published_work_names(cleanup, drone):
    colours = ["blue", "green", "red", "yellow"]
    assert list(cleanup.atom_specs) == ["robotIn"]
    assert [v.symbol for v in cleanup.values["room"]] == colours
    assert list(drone.atom_specs) == ["robotIn", "robotOnFloor", "robotAtLandmark"]
    assert [v.symbol for v in drone.values["room"]] == ["blue", "green", "orange", "purple", "red", "yellow"]
    assert [v.symbol for v in drone.values["level"]] == [1, 2, 3]
    assert [v.symbol for v in drone.values["landmark"]] == [1, 2, 3]
    assert cleanup.untimed and drone.untimed
    assert "ascend" in drone.actions and "ascend" not in cleanup.actions


def test_the_robot_starts_in_no_room_and_a_setting_puts_it_in_one(cleanup, drone):
    for world in (cleanup, drone):
        start = world.initial_state()
        assert all(world.signal(Atom("robotIn", (c,)), start) < 0 for c in world.settings["room"])
    assert drone.settings_of(drone.initial_state()) == {"floor": "1"}
    inside = cleanup.initial_state({"room": "red"})
    assert cleanup.signal(Atom("robotIn", ("red",)), inside) == 1.0
    upstairs = drone.initial_state({"floor": "3", "room": "purple"})
    assert drone.settings_of(upstairs) == {"room": "purple", "floor": "3"}
    with pytest.raises(ValueError, match="setting 'floor' takes 1, 2, 3, not '4'"):
        drone.initial_state({"floor": "4"})
    with pytest.raises(ValueError, match="unknown setting 'floor'; the cleanup world's settings are room"):
        cleanup.initial_state({"floor": "2"})


def test_the_red_room_is_reached_only_through_the_blue_room(cleanup):
    walk = plan(cleanup, parse("F[0,inf](robotIn(red))")).actions
    trace = cleanup.replay(list(walk))
    rooms = [next((c for c in ("blue", "green", "red", "yellow") if cleanup.signal(Atom("robotIn", (c,)), s) > 0), None)
             for s in trace]
    assert rooms[0] is None and rooms[-1] == "red" and "blue" in rooms
    assert plan(cleanup, parse("F[0,inf](robotIn(red)) & G[0,inf](!robotIn(blue))")).actions is None


def test_walls_block_and_floors_are_climbed(drone):
    start = drone.initial_state()
    assert drone.step(start, "ascend").robot == (1, *start.robot[1:])
    assert drone.step(start, "descend") == start  # no floor below the first
    corner = drone.replay(["up", "up", "up", "left", "left"])  # into the green room, then its west wall
    assert corner[-1].robot == corner[-2].robot


def test_each_signal_is_minus_the_actions_still_needed(drone):
    """No action changes a signal by more than one, and the planner's count of actions
    to make an atom hold is its signal: the lower bound the planner relies on is exact."""
    rng = np.random.default_rng(0)
    atoms = [Atom(spec, (v.symbol,)) for spec, type_ in (("robotIn", "room"), ("robotOnFloor", "level"),
                                                          ("robotAtLandmark", "landmark"))
             for v in drone.values[type_]]
    state = drone.initial_state()
    for _ in range(300):
        after = drone.step(state, drone.actions[int(rng.integers(len(drone.actions)))])
        for atom in atoms:
            before_value, after_value = drone.signal(atom, state), drone.signal(atom, after)
            if before_value < 0 and after_value < 0:
                assert abs(before_value - after_value) <= 1
        state = after
    for atom in atoms[::3]:
        walk = plan(drone, parse(f"F[0,inf]({atom})")).actions
        assert len(walk) == drone.steps_to_hold(atom, drone.initial_state())


def test_every_landmark_lies_inside_a_room(drone):
    for mark in drone.layout.landmarks:
        cell = next(iter(mark.cells))
        assert any(cell in room.cells for room in drone.layout.rooms)


@pytest.mark.parametrize("edit, message", [
    (lambda d: d.pop("map"), "has no field 'map'"),
    (lambda d: d.update(colour="red"), "colour: is not a field of a world file"),
    (lambda d: d["map"].__setitem__(1, "#RRR#BBBBX#"), "map[1]: column 9: 'X' is neither '#', '.' nor a room's mark"),
    (lambda d: d["map"].__setitem__(2, "#RRRBBBBB#"), "map[2]: has 10 cells; the first row has 11"),
    (lambda d: d["rooms"][0].update(mark="."), "rooms[0].mark: must be one character other than '#' and '.'"),
    (lambda d: d["rooms"].append({"name": "pink", "mark": "K"}), "rooms[4].mark: 'K' is on no cell of the map"),
    (lambda d: d["start"].update(at=[0, 0]), "start.at: [0, 0] is a wall or off the map"),
    (lambda d: d["atoms"]["robotIn"].update(kind="inside"), "atoms.robotIn.kind: 'inside' is not one of in_room"),
    (lambda d: d["atoms"]["robotIn"].update(holds="in {place}"), "atoms.robotIn.holds: {place} is not a placeholder"),
    (lambda d: d["atoms"].update(robotAtLandmark={"kind": "at_landmark", "holds": "a", "fails": "b"}),
     "atoms.robotAtLandmark.kind: at_landmark needs landmarks, and the world has none"),
    (lambda d: d.update(untimed="yes"), "untimed: must be true or false, not \"yes\""),
    (lambda d: d["rooms"][1].update(color="green"), "rooms[1].color: is not a field here; the fields are name, mark"),
    (lambda d: d["atoms"]["robotIn"].update(phrase=["go to {room}"]), "atoms.robotIn.phrase: is not a field here"),
    (lambda d: d["map"].__setitem__(6, "#YYY#GGGGG#"),
     "rooms[3].mark: the robot can never reach the yellow room from the start"),
    (lambda d: d["language"].update(words={"hover": 3}), "language.words.hover: must map a word to the words"),
    (lambda d: d["language"].update(verbs={}), "language.verbs: is not a field here"),
])
def test_a_malformed_world_names_the_field(tmp_path, capsys, edit, message):
    description = shipped("cleanup")
    edit(description)
    with pytest.raises(WorldError, match=None) as error:
        read_world(description, "mine")
    assert message in str(error.value) and "\n" not in str(error.value)
    path = tmp_path / "mine.json"
    path.write_text(json.dumps(description))
    assert main(["plan", "F[0,inf](robotIn(red))", "--world", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err and "world file 'mine.json'" in err


def test_a_copy_with_a_room_added_runs_through_the_whole_pipeline(tmp_path):
    """A user copies the CleanUp world, cuts a door in the green room's south wall and
    adds a purple room behind it; the language, the planner, the dialogue and the
    pictures all know the new room."""
    description = shipped("cleanup")
    description["map"][-1] = "########G##"
    description["map"] += ["#######PPP#", "###########"]
    description["rooms"].append({"name": "purple", "mark": "P", "english": "purple room", "colour": "#9b59b6",
                                 "words": ["violet"]})
    path = tmp_path / "bigger.json"
    path.write_text(json.dumps(description))
    world = load_domain(str(path))
    target = parse("F[0,inf](robotIn(green) & F[0,inf](robotIn(purple)))")
    walk = list(plan(world, target).actions)
    trace = world.replay(walk)
    assert satisfies(target, world.signals(trace, target))
    result = Session(world, "go to the violet room through the green room", [walk], OracleUser(target, world)).run()
    assert canonical(result.formula) == canonical(target)
    assert all(e.question.kind != "time" for e in result.exchanges)
    assert world.picture(trace).size[1] > load_domain("cleanup").picture([world.initial_state()]).size[1]


def test_an_edited_copy_is_read_by_every_command(tmp_path, capsys):
    description = shipped("drone")
    description["levels"] = 4
    path = tmp_path / "tower.json"
    path.write_text(json.dumps(description))
    assert main(["plan", "F[0,inf](robotOnFloor(4))", "--world", str(path)]) == 0
    assert "3 actions: ascend ascend ascend" in capsys.readouterr().out
    demo = tmp_path / "demo.json"
    demo.write_text(json.dumps(["ascend", "ascend", "ascend"]))
    assert main(["render", "--world", str(path), "--demo", str(demo), "--output", str(tmp_path / "t.png")]) == 0
    assert (tmp_path / "t.png").stat().st_size > 0



def test_a_landmark_numbered_past_nine_is_named_planned_learned_and_drawn(tmp_path, capsys):
    """There are ordinals to "ninth"; "landmark 12" is said with its number."""
    description = shipped("drone")
    description["landmarks"][0]["name"] = 12
    path = tmp_path / "twelve.json"
    path.write_text(json.dumps(description))
    world = load_domain(str(path))
    target = parse("F[0,inf](robotAtLandmark(12))")
    walk = list(plan(world, target).actions)
    result = Session(world, "fly to landmark 12", [walk], OracleUser(target, world)).run()
    assert result.formula == target
    assert main(["render", "--world", str(path), "-o", str(tmp_path / "t.png")]) == 0


WORKSHOP = {
    "name": "workshop", "untimed": True,
    "map": ["#######", "#.....#", "#######"],
    "nouns": {"item": ["thing", "object"]},
    "items": [{"name": "key", "at": [1, 1], "english": "key", "words": ["key"]}],
    "devices": [{"name": "lamp", "at": [5, 1], "english": "lamp", "words": ["lamp", "light"],
                 "states": ["off", "on"], "actions": {"lampOn": "on", "lampOff": "off"}}],
    "start": {"at": [3, 1]},
    "atoms": {
        "itemOnRobot": {"kind": "holding", "holds": "the robot holds the {item}", "fails": "the robot does not hold the {item}"},
        "lampOn": {"kind": "device", "device": "lamp", "state": "on", "holds": "the lamp is on", "fails": "the lamp is off",
                   "phrases": ["turn on the {device}", "switch the {device} on", "light the {device}"]},
    },
}


def test_a_device_of_two_states_has_each_as_the_others_opposite():
    from pathlib import Path

    bakery = load_domain("benchmarks/worlds/bakery.json", Path(__file__).parent.parent.parent)
    assert bakery.complement(Atom("ovenOff", ())) == Atom("ovenOn", ())
    assert bakery.complement(Atom("robotIn", ("shop",))) == parse("!robotIn(shop)")
    assert canonical(parse("!ovenOn U[0,20] holding(tray)"), bakery.complement) == canonical(
        parse("ovenOff U[0,20] holding(tray)"), bakery.complement)
    # a word of every state's actions ("oven" of "oven_on" and "oven_off") is no word of a state
    oven = next(s for s in bakery.switches() if s.english == "oven")
    assert all("oven" not in words for _, words in oven.states.values())


def test_items_and_devices_from_a_file():
    world = read_world(WORKSHOP, "workshop")
    assert world.actions == ["up", "down", "left", "right", "wait", "pick:key", "drop:key", "lampOn", "lampOff"]
    assert world.settings == {"lamp": ("off", "on")}
    with pytest.raises(ValueError, match="'lampOn' at \\(3, 1\\): the lamp is at \\(5, 1\\)"):
        world.replay(["lampOn"])
    target = parse("F[0,inf](itemOnRobot(key) & F[0,inf](lampOn))")
    walk = list(plan(world, target).actions)
    assert walk == ["left", "left", "pick:key", "right", "right", "right", "right", "lampOn"]
    assert world.signal(Atom("lampOn", ()), world.initial_state({"lamp": "on"})) == 1.0
    result = Session(world, "take the key, then turn on the light", [walk], OracleUser(target, world)).run()
    assert canonical(result.formula) == canonical(target) and not result.exchanges


DEPOT = {
    "name": "depot", "untimed": True,
    "map": ["#########", "#AAA.BBB#", "#########"],
    "rooms": [{"name": "store", "mark": "A", "english": "store room"},
              {"name": "office", "mark": "B", "english": "office"}],
    "items": [{"name": "mug", "at": [1, 1], "english": "mug"}],
    "start": {"at": [4, 1]},
    "atoms": {
        "robotIn": {"kind": "in_room", "holds": "the robot is in the {room}", "fails": "the robot is not in the {room}"},
        "holding": {"kind": "holding", "holds": "the robot holds the {item}", "fails": "the robot does not hold the {item}"},
        "itemIn": {"kind": "item_in_room", "holds": "the {item} is in the {room}", "fails": "the {item} is not in the {room}"},
    },
}


def test_where_an_item_lies_is_an_atom_of_the_item_and_the_room():
    world = read_world(DEPOT, "depot")
    delivered = Atom("itemIn", ("mug", "office"))
    assert [p.type for p in world.atom_specs["itemIn"].params] == ["item", "room"]
    assert str(world.phrase(delivered).holds) == "the mug is in the office"
    # minus the actions to make it hold: to the mug (3) and pick it up, to the office (4), drop it
    assert world.signal(delivered, world.initial_state()) == -(3 + 1 + 4 + 1)
    assert world.signal(Atom("itemIn", ("mug", "store")), world.initial_state()) == 1.0  # it lies there
    walk = list(plan(world, parse("F[0,inf](itemIn(mug, office))")).actions)
    assert walk == ["left", "left", "left", "pick:mug", "right", "right", "right", "right", "drop:mug"]
    trace = world.replay(walk)
    signal = [world.signal(delivered, state) for state in trace]
    assert signal == [-9, -8, -7, -6, -5, -4, -3, -2, -1, 1]  # carried, it is not yet "in" the office
    # the planner merges states by the items the atoms name, where they lie too
    assert world.relevant_part(trace[4], [delivered]) != world.relevant_part(trace[0], [delivered])


def test_an_item_atom_needs_its_things_and_names_its_placeholders():
    for edit, message in [
        (lambda d: d.pop("items"), "atoms.holding.kind: holding needs items, and the world has none"),
        (lambda d: d["atoms"]["itemIn"].update(kind="item_at_landmark"),
         "atoms.itemIn.kind: item_at_landmark needs landmarks, and the world has none"),
        (lambda d: d["atoms"]["itemIn"].update(holds="the {thing} is in the {room}"),
         "atoms.itemIn.holds: {thing} is not a placeholder here (use {item} or {room})"),
    ]:
        description = json.loads(json.dumps(DEPOT))
        edit(description)
        with pytest.raises(WorldError) as error:
            read_world(description, "depot")
        assert message in str(error.value), str(error.value)


def test_a_delivery_is_read_learned_and_planned_in_a_file_world():
    world = read_world(DEPOT, "depot")
    target = parse("F[0,inf](itemIn(mug, office))")
    walk = list(plan(world, target).actions)
    for sentence in ("bring the mug to the office", "pick up the mug and take it to the office",
                     "mug to office pls"):
        result = Session(world, sentence, [walk], OracleUser(target, world)).run()
        assert canonical(result.formula) == canonical(target) and not result.exchanges, sentence


def test_two_devices_sharing_an_action_is_an_error_naming_the_field():
    description = json.loads(json.dumps(WORKSHOP))
    description["map"] = ["#######", "#.....#", "#.....#", "#######"]
    description["devices"].append({"name": "fan", "at": [5, 2], "english": "fan", "states": ["off", "on"],
                                   "actions": {"lampOn": "on", "fanOff": "off"}})
    with pytest.raises(WorldError, match=r"devices\[1\]\.actions\.lampOn: is also an action of the device 'lamp'"):
        read_world(description, "workshop")


def test_the_format_documents_worlds_that_load():
    """Each whole world in docs/world-format.md reads, and the office example is the shipped
    file's own plan, lift and door."""
    import re
    from pathlib import Path

    root = Path(__file__).parents[2]
    blocks = [json.loads(b) for b in re.findall(r"```json\n(.*?)```", (root / "docs" / "world-format.md").read_text(),
                                                re.S) if b.lstrip().startswith("{\n")]
    worlds = {block["name"]: read_world(block, block["name"]) for block in blocks}
    assert set(worlds) == {"small_office", "cleanup"}
    shipped_office = read_world(json.loads((root / "examples" / "small_office.json").read_text()), "small_office")
    documented = worlds["small_office"].layout
    assert (documented.open, documented.lifts, documented.start) == (
        shipped_office.layout.open, shipped_office.layout.lifts, shipped_office.layout.start)
    assert worlds["small_office"].doors.keys() == shipped_office.doors.keys()
