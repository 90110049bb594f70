"""Lifts, stairs and doors in world files: where the robot may climb, a door that blocks
while it is closed, the format's checks by field, and the example office (two floors, a
lift, a door, two items) through the whole pipeline."""

import json
from pathlib import Path

import numpy as np
import pytest

from dialoguestl.cli import main
from dialoguestl.dialogue import OracleUser, Session
from dialoguestl.domain import DemoError, load_domain
from dialoguestl.domain.world import WorldError, read_world
from dialoguestl.rl import STLEnv
from dialoguestl.rl.planner import plan
from dialoguestl.stl import Atom, canonical, parse, satisfies

OFFICE = Path(__file__).parents[2] / "examples" / "small_office.json"

TOWER = {  # two floors, open everywhere, one lift at (3, 1)
    "name": "tower", "untimed": True, "levels": 2,
    "map": ["#####", "#...#", "#####"],
    "lifts": [{"at": [3, 1], "english": "stairs"}],
    "start": {"at": [1, 1]},
    "atoms": {"onFloor": {"kind": "on_level", "holds": "on {level}", "fails": "not on {level}"}},
}

HALL = {  # a corridor with a door at (3, 1) between two rooms
    "name": "hall", "untimed": True,
    "map": ["#######", "#AA.BB#", "#######"],
    "rooms": [{"name": "west", "mark": "A"}, {"name": "east", "mark": "B"}],
    "devices": [{"name": "door", "at": [3, 1], "states": ["closed", "open"], "passable": ["open"],
                 "actions": {"openDoor": "open", "closeDoor": "closed"}}],
    "start": {"at": [1, 1]},
    "atoms": {"robotIn": {"kind": "in_room", "holds": "in the {room}", "fails": "not in the {room}"},
              "doorOpen": {"kind": "device", "device": "door", "state": "open", "holds": "open", "fails": "shut"}},
}


def copy(description: dict) -> dict:
    return json.loads(json.dumps(description))


def test_a_building_with_lifts_climbs_only_at_them():
    tower = read_world(TOWER, "tower")
    start = tower.initial_state()
    assert tower.step(start, "ascend") == start  # no lift at (1, 1)
    at_lift = tower.replay(["right", "right", "ascend"])[-1]
    assert at_lift.robot == (1, 3, 1)
    assert tower.signal(Atom("onFloor", (2,)), start) == -3.0  # the way to the lift, and up
    assert plan(tower, parse("F[0,inf](onFloor(2))")).actions == ("right", "right", "ascend")
    # where a file names no lifts the robot climbs anywhere, as before
    anywhere = copy(TOWER)
    del anywhere["lifts"]
    assert plan(read_world(anywhere, "tower"), parse("F[0,inf](onFloor(2))")).actions == ("ascend",)


def test_a_lift_joins_only_its_own_levels():
    three = copy(TOWER) | {"levels": 3, "lifts": [{"at": [3, 1], "levels": [1, 2]}, {"at": [1, 1], "levels": [2, 3]}],
                           "atoms": {"onFloor": TOWER["atoms"]["onFloor"]}}
    world = read_world(three, "three")
    assert plan(world, parse("F[0,inf](onFloor(3))")).actions == (
        "right", "right", "ascend", "left", "left", "ascend")
    assert world.step(world.replay(["right", "right", "ascend"])[-1], "ascend").robot == (1, 3, 1)


def test_a_closed_door_blocks_until_it_is_opened_from_beside_it():
    hall = read_world(HALL, "hall")
    start = hall.initial_state()
    beside = hall.replay(["right"])[-1]
    assert hall.step(beside, "right") == beside  # closed: the robot stays
    opened = hall.step(beside, "openDoor")
    assert hall.step(opened, "right").robot == (0, 3, 1)
    with pytest.raises(DemoError, match="the door is at \\(3, 1\\); act on its cell or beside it"):
        hall.step(start, "openDoor")  # two cells away
    east = Atom("robotIn", ("east",))
    assert hall.signal(east, start) == -4.0  # right, open, right, right
    assert hall.signal(east, hall.initial_state({"door": "open"})) == -3.0
    walk = plan(hall, parse(f"F[0,inf]({east})")).actions
    assert walk == ("right", "openDoor", "right", "right")
    # the planner tells states apart by the door, which no atom of the formula names
    assert hall.relevant_part(opened, [east]) != hall.relevant_part(beside, [east])
    # a door opened from the far side too
    far = hall.replay(["openDoor", "left", "left", "closeDoor"], {"room": "east"})
    assert far[0].robot == (0, 4, 1) and far[-1].robot == (0, 2, 1) and dict(far[-1].devices)["door"] == "closed"


def test_a_closed_door_blocks_in_the_learning_environment():
    hall = read_world(HALL, "hall")
    env = STLEnv(hall, parse("F[0,inf](robotIn(east))"))
    env.reset(seed=0)
    env.step(hall.actions.index("right"))
    allowed = {token for token, ok in zip(hall.actions, env.action_masks()) if ok}
    assert "right" not in allowed and "openDoor" in allowed
    before = env.trace[-1]
    env.step(hall.actions.index("right"))  # into the door, as into a wall: the robot stays
    assert env.trace[-1] == before
    for token in ("openDoor", "right", "right"):
        env.step(hall.actions.index(token))
    assert satisfies(parse("F[0,inf](robotIn(east))"), hall.signals(env.trace, parse("F[0,inf](robotIn(east))")))


def test_a_room_behind_a_door_that_never_opens_is_an_error_and_one_that_opens_is_fine(tmp_path, capsys):
    sealed = copy(HALL)
    sealed["devices"][0]["actions"] = {"closeDoor": "closed"}
    with pytest.raises(WorldError, match=r"rooms\[1\]\.mark: the robot can never reach the east room from the start "
                                         r"\(no way through open cells and doors it can open\)"):
        read_world(sealed, "hall")
    assert read_world(HALL, "hall").warnings == ()
    # closed for good but cutting nothing off: a warning, not an error
    side = copy(HALL) | {"map": ["#######", "#AA.BB#", "#.....#", "#######"]}
    side["devices"][0]["actions"] = {"closeDoor": "closed"}
    assert read_world(side, "hall").warnings == (
        "devices[0].passable: the door is closed at the start and no action opens it, so the robot can never pass it",)
    path = tmp_path / "side.json"
    path.write_text(json.dumps(side))
    assert main(["world", str(path)]) == 0  # (a warning is said, and the world loads)
    assert "warning     devices[0].passable: the door is closed at the start" in capsys.readouterr().out


@pytest.mark.parametrize("world, edit, message", [
    (TOWER, lambda d: d["lifts"][0].update(at=[3, 1, 2]), "lifts[0].at: must be [x, y] (its levels are in \"levels\")"),
    (TOWER, lambda d: d["lifts"][0].update(at=[0, 0]), "lifts[0].at: [0, 0] is a wall or off the map on level 1"),
    (TOWER, lambda d: d["lifts"][0].update(levels=[2]), "lifts[0].levels: must be two or more levels in a run"),
    (TOWER, lambda d: d["lifts"][0].update(levels=[1, 3]), "lifts[0].levels: must be two or more levels in a run"),
    (TOWER, lambda d: d["lifts"][0].update(levels=[2, 3]), "lifts[0].levels: are levels 1 to 2, not [2, 3]"),
    (TOWER, lambda d: d["lifts"].append({"at": [3, 1]}), "lifts[1].at: [3, 1] is also where lifts[0] is"),
    (TOWER, lambda d: d["lifts"][0].update(floor=2), "lifts[0].floor: is not a field here"),
    (TOWER, lambda d: d.update(lifts=[], landmarks=[{"name": 1, "at": [2, 1, 2]}]),
     "landmarks[0].at: the robot can never reach the landmark 1 from the start (no way through open cells, lifts)"),
    (TOWER, lambda d: d.update(levels=1), "lifts: a world of one level has nothing to climb to"),
    (HALL, lambda d: d["devices"][0].update(passable=["ajar"]),
     "devices[0].passable: \"ajar\" is not one of the states closed, open"),
    (HALL, lambda d: d["devices"][0].update(passable=["open", "closed"]),
     "devices[0].passable: lists every state, so the door never blocks"),
    (HALL, lambda d: d["devices"][0].update(passable="open"), "devices[0].passable: must be a list, not \"open\""),
])
def test_a_malformed_lift_or_door_names_the_field(tmp_path, capsys, world, edit, message):
    description = copy(world)
    edit(description)
    path = tmp_path / "mine.json"
    path.write_text(json.dumps(description))
    assert main(["world", str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and message in err and "world file 'mine.json'" in err, err


def test_world_says_where_the_robot_climbs_and_which_doors_block(capsys):
    assert main(["world", str(OFFICE)]) == 0
    out = capsys.readouterr().out
    assert "climbs      at the lift (1, 1), floors 1 to 2" in out
    assert "door        the meeting room door at (5, 2) on floor 2: passable when open (closed at the start)" in out
    # the picture draws rooms by their own marks and things by symbols no mark has, with a legend
    assert "#=LLL#KKK#   #=OOO#MMM#" in out and "#LL@L.KlK#   #OOOOdMMM#" in out
    assert "L lobby, K kitchen" in out and "l laptop" in out and "d meeting room door (closed)" in out
    assert main(["world", "drone"]) == 0
    assert "climbs      anywhere" in capsys.readouterr().out


def test_the_example_office_delivers_through_the_lift_and_the_door(tmp_path, capsys):
    office = load_domain(str(OFFICE), Path.cwd())
    target = parse("F[0,inf](itemIn(laptop, meeting))")
    walk = plan(office, target).actions
    assert walk.index("ascend") < walk.index("openDoor") < walk.index("drop:laptop")
    assert len(walk) == 21
    result = Session(office, "bring the laptop up to the meeting room", [list(walk)], OracleUser(target, office)).run()
    assert canonical(result.formula) == canonical(target) and not result.exchanges
    # the CLI: parse, learn with the oracle, plan, render
    demo = tmp_path / "demo.json"
    demo.write_text(json.dumps(list(walk)))
    assert main(["parse", "bring the laptop up to the meeting room", "--world", str(OFFICE)]) == 0
    assert "itemIn" in capsys.readouterr().out
    assert main(["learn", "bring the laptop up to the meeting room", "--world", str(OFFICE), "--demo", str(demo),
                 "--user", f"oracle:{target}"]) == 0
    assert "itemIn(laptop,meeting)" in capsys.readouterr().out
    assert main(["plan", str(target), "--world", str(OFFICE)]) == 0
    assert "21 actions" in capsys.readouterr().out
    assert main(["render", "--world", str(OFFICE), "--demo", str(demo), "-o", str(tmp_path / "o.png")]) == 0
    closed = np.asarray(office.picture(office.replay([])))
    opened = np.asarray(office.picture(office.replay([], {"door": "open"})))
    assert (closed != opened).any()  # a closed door is drawn so


def test_a_policy_delivers_the_parcel_in_the_example_office(tmp_path, capsys):
    target = "F[0,inf](itemIn(parcel, kitchen))"
    out = tmp_path / "parcel.zip"
    assert main(["policy", target, "--world", str(OFFICE), "--steps", "8000", "--seed", "0", "-o", str(out),
                 "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["satisfied"] and report["done_after"] == report["optimum_length"], report
