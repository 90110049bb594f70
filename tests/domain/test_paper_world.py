import copy
import json
from importlib import resources

import pytest

from dialoguestl.domain import DemoError, DomainError, load_domain
from dialoguestl.domain.paper import GridWorld, WorldError
from dialoguestl.stl import Atom, parse


@pytest.fixture(scope="module")
def world():
    return load_domain("paper")


def signal(world, state, text):
    return world.signal(parse(text), state)


def test_initial_state_matches_the_paper(world):
    state = world.initial_state()
    assert state.robot == (3, 5)
    assert dict(state.items) == {"key": (0, 5), "purpleCube": (4, 0), "greenCube": (7, 4)}
    assert (state.lamp_on, state.fire_on, state.door_open, state.charger_plugged) == (False, True, False, False)
    assert world.layout.objects == {"lamp": (0, 0), "chair": (0, 1), "door": (5, 3), "fire": (1, 5), "charger": (8, 5)}
    assert world.layout.water == {(5, 1), (1, 3)}
    assert {(0, 4), (1, 4), (5, 2), (8, 2), (5, 4), (5, 5)} <= world.layout.walls
    assert all((x, 6) in world.layout.walls for x in range(9))


def test_hand_checked_signals(world):
    start = world.initial_state()
    assert signal(world, start, "robotAt(7,4)") == -5  # |3-7| + |5-4|
    assert signal(world, start, "itemOnRobot(purpleCube)") == -(1 + 5) - 1
    assert signal(world, start, "itemAt(greenCube,7,4)") == 0
    assert signal(world, start, "itemAt(key,2,5)") == -2
    assert signal(world, start, "robotAtWall") == -1  # (3,6) is a wall
    assert signal(world, start, "robotAtWater") == -4  # (1,3): 2 + 2
    assert signal(world, start, "lampOn") == -(3 + 5) - 1
    assert signal(world, start, "lampOff") == 1
    assert signal(world, start, "fireOn") == 1
    assert signal(world, start, "fireOff") == -2 - 1
    assert signal(world, start, "doorClosed") == 1
    assert signal(world, start, "chargerUnplugged") == 1
    assert signal(world, start, "robotStandingUp") == 1
    assert signal(world, start, "robotSittingOnChair") == -(3 + 4) - 1


def test_carrying_and_dropping(world):
    trace = world.replay(["up", "up", "right", "right", "right", "right", "down", "pick:greenCube", "left"])
    held = trace[-1]
    assert held.robot == (6, 4)
    assert signal(world, held, "itemOnRobot(greenCube)") == 1
    assert signal(world, held, "itemAt(greenCube,7,4)") == -1 - 1  # carried: robot distance + 1
    dropped = world.step(held, "drop:greenCube")
    assert dict(dropped.items)["greenCube"] == (6, 4)
    assert signal(world, dropped, "itemAt(greenCube,6,4)") == 0


def test_walls_and_water_can_be_entered_and_the_grid_edge_stops(world):
    trace = world.replay(["down", "right", "right", "right", "right", "right", "right"])
    assert trace[1].robot == (3, 6)
    assert signal(world, trace[1], "robotAtWall") == 0
    assert trace[-1].robot == (8, 6)
    assert world.step(trace[-1], "right").robot == (8, 6)


def test_object_actions_and_overrides(world):
    state = world.initial_state({"door": "open", "fire": "off", "lamp": "on", "charger": "plugged"})
    assert (state.door_open, state.fire_on, state.lamp_on, state.charger_plugged) == (True, False, True, True)
    trace = world.replay(["left", "left", "fireOff", "fireOn"], {"fire": "on"})
    assert [s.fire_on for s in trace] == [True, True, True, False, True]
    chair = world.replay(["up", "up", "up", "up", "left", "left", "left", "sit"])[-1]
    assert chair.sitting and signal(world, chair, "robotSittingOnChair") == 1
    assert not world.step(chair, "standUp").sitting


@pytest.mark.parametrize(
    ("demo", "overrides", "message"),
    [
        (["up", "pick:key"], {}, "step 2: 'pick:key' at (3, 4): the key is at (0, 5)"),
        (["lampOn"], {}, "step 1: 'lampOn' at (3, 5): the lamp is at (0, 0)"),
        (["up", "jump"], {}, "step 2: unknown action 'jump' at (3, 4)"),
        (["pick:banana"], {}, "step 1: 'pick:banana' at (3, 5): there is no item 'banana'"),
        (["drop:key"], {}, "step 1: 'drop:key' at (3, 5): the robot does not hold the key"),
        (["standUp"], {}, "step 1: 'standUp' at (3, 5): the robot is not sitting"),
        (["up", "up", "up", "up", "left", "left", "left", "sit"], {"chair": "occupied"}, "step 8: 'sit' at (0, 1): the chair is occupied"),
        (["up", "up", "up", "up", "left", "left", "left", "sit", "up"], {}, "step 9: 'up' while sitting"),
        ([3], {}, "step 1: action 3 is not a token"),
    ],
)
def test_bad_demonstrations_name_their_step(world, demo, overrides, message):
    with pytest.raises(DemoError) as caught:
        world.replay(demo, overrides)
    assert str(caught.value).startswith(message)


def test_bad_settings_and_atoms(world):
    with pytest.raises(DomainError, match="setting 'fire' takes on or off"):
        world.initial_state({"fire": "maybe"})
    with pytest.raises(DomainError, match="unknown setting 'weather'"):
        world.initial_state({"weather": "rain"})
    with pytest.raises(DomainError, match="unknown atom 'flying'"):
        world.signal(Atom("flying"), world.initial_state())
    with pytest.raises(DomainError, match="'banana' is not an item"):
        world.signal(Atom("itemOnRobot", ("banana",)), world.initial_state())
    with pytest.raises(DomainError, match="takes 2 argument"):
        world.signal(Atom("robotAt", (1,)), world.initial_state())
    with pytest.raises(DomainError, match="9 is not a column"):
        world.signal(Atom("robotAt", (9, 0)), world.initial_state())


def test_replaying_leaves_the_world_description_unchanged():
    description = json.loads(resources.files("dialoguestl.domain.paper").joinpath("world.json").read_text())
    before = copy.deepcopy(description)
    world = GridWorld.from_description(description)
    start = world.initial_state()
    world.replay(["up", "up", "right", "right", "openDoor", "right"], {"door": "closed"})
    assert description == before
    assert world.initial_state() == start


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d.pop("width"), "has no field 'width'"),
        (lambda d: d["objects_on_floor"].append({"type": "tree", "x": 1, "y": 1}), "objects_on_floor[27] has unknown type 'tree'"),
        (lambda d: d["objects_on_floor"][0].update(x=20), "objects_on_floor[0] at (20, 0) is outside the 9x7 grid"),
        (lambda d: d["objects_on_floor"][0].update(x="a"), "objects_on_floor[0].x must be int"),
        (lambda d: d.update(objects_on_robot=[1]), "objects_on_robot[0] must be an object, not 1"),
        (lambda d: d["objects_on_floor"].insert(0, "wall"), "objects_on_floor[0] must be an object, not 'wall'"),
        (lambda d: d.update(width=0), "width must be between 1 and 100, not 0"),
        (lambda d: d["robot"].update(y=7), "robot at (3, 7) is outside the 9x7 grid"),
    ],
)
def test_malformed_world_descriptions(change, message):
    description = json.loads(resources.files("dialoguestl.domain.paper").joinpath("world.json").read_text())
    change(description)
    with pytest.raises(WorldError, match=message.replace("[", r"\[").replace("(", r"\(").replace(")", r"\)")):
        GridWorld.from_description(description)


def test_phrases_name_things_in_english(world):
    phrase = world.phrase(Atom("itemOnRobot", ("purpleCube",)))
    assert (phrase.holds, phrase.fails) == ("the robot holds the purple cube", "the robot does not hold the purple cube")
    assert world.phrase(Atom("robotAt", (7, 4))).holds == "the robot is at (7, 4)"
    assert [v.symbol for v in world.values["item"]] == ["key", "purpleCube", "greenCube"]
    assert "block" in next(v for v in world.values["item"] if v.symbol == "greenCube").words


def test_action_vocabulary(world):
    actions = world.actions
    assert actions[:5] == ["up", "down", "left", "right", "wait"]
    for token in ("pick:purpleCube", "drop:key", "lampOn", "fireOff", "openDoor", "closeDoor", "plugCharger",
                  "unplugCharger", "sit", "standUp"):
        assert token in actions
    assert len(actions) == len(set(actions))


def test_features_mark_the_robots_cell_and_stay_in_the_unit_box(world):
    start = world.initial_state()
    moved = world.replay(["up", "right"])[-1]
    cells = world.layout.width * world.layout.height
    for state in (start, moved):
        features = world.features(state)
        assert ((0 <= features) & (features <= 1)).all()
        assert features[:cells].sum() == 1
        x, y = state.robot
        assert features[y * world.layout.width + x] == 1
    assert (world.features(start)[:cells] != world.features(moved)[:cells]).any()


def test_keys_take_the_action_that_does_something(world):
    at_lamp = world.replay(["up"] * 5 + ["left"] * 3, {"lamp": "off"})[-1]
    assert world.resolve_key(at_lamp, "l") == "lampOn"
    assert world.resolve_key(world.step(at_lamp, "lampOn"), "l") == "lampOff"
    at_cube = world.replay(["up"] * 5 + ["right"])[-1]
    assert world.resolve_key(at_cube, "p") == "pick:purpleCube"
    assert world.resolve_key(at_cube, "ArrowUp") == "up"
    with pytest.raises(DemoError, match="the key is at"):
        world.resolve_key(world.initial_state(), "p")
    with pytest.raises(DemoError, match="no action is bound to the key 'q'"):
        world.resolve_key(world.initial_state(), "q")
    assert set(world.settings["lamp"]) == {"on", "off"}


def test_no_action_brings_an_atom_more_than_one_step_closer_to_holding(world):
    """What makes ``steps_to_hold`` a lower bound for the planner."""
    import numpy as np

    every_atom = [parse(text) for text in (
        "robotAt(7,4)", "robotAt(0,0)", "itemAt(greenCube,0,0)", "itemAt(key,4,3)", "itemOnRobot(purpleCube)",
        "itemOnRobot(key)", "robotAtWall", "robotAtWater", "lampOn", "lampOff", "fireOn", "fireOff", "doorOpen",
        "doorClosed", "chargerPlugged", "chargerUnplugged", "robotSittingOnChair", "robotStandingUp")]
    rng = np.random.default_rng(0)
    for walk in range(40):
        state = world.randomize(world.initial_state(), rng)
        for _ in range(60):
            moves = []
            for action in world.actions:
                try:
                    moves.append(world.step(state, action))
                except DemoError:
                    pass
            for after in moves:
                for atom in every_atom:
                    assert world.steps_to_hold(atom, after) >= world.steps_to_hold(atom, state) - 1, (atom, state, after)
            state = moves[rng.integers(len(moves))]
