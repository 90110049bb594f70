"""`dialoguestl learn --world cleanup|drone`: the untimed shapes of the published
natural-language-to-LTL work, end to end from the command line, with the planner's
demonstration and the oracle user; no time question is asked."""

import json

import pytest

from dialoguestl.cli import main
from dialoguestl.domain import load_domain
from dialoguestl.rl.planner import plan
from dialoguestl.stl import canonical, parse

CASES = [
    ("cleanup", "go to the red room", "F[0,inf](robotIn(red))"),
    ("cleanup", "go to the red room via the blue room", "F[0,inf](robotIn(blue) & F[0,inf](robotIn(red)))"),
    ("cleanup", "visit the green room, then the yellow room",
     "F[0,inf](robotIn(green) & F[0,inf](robotIn(yellow)))"),
    ("cleanup", "go to the yellow room but never enter the blue room",
     "F[0,inf](robotIn(yellow)) & G[0,inf](!robotIn(blue))"),
    ("cleanup", "go to the blue room or the green room, then the yellow room",
     "F[0,inf]((robotIn(blue) | robotIn(green)) & F[0,inf](robotIn(yellow)))"),
    ("cleanup", "stay out of the red room until you reach the blue room", "!robotIn(red) U[0,inf] robotIn(blue)"),
    ("cleanup", "go to red and blue", "F[0,inf](robotIn(red)) & F[0,inf](robotIn(blue))"),  # neither first, says the oracle
    ("cleanup", "end up in yellow and stay, never go blue", "F[0,inf](G[0,inf](robotIn(yellow))) & G[0,inf](!robotIn(blue))"),
    ("drone", "fly to the third floor", "F[0,inf](robotOnFloor(3))"),
    ("drone", "visit landmark 1, then landmark 2", "F[0,inf](robotAtLandmark(1) & F[0,inf](robotAtLandmark(2)))"),
    ("drone", "reach landmark two without ever entering a red room",
     "F[0,inf](robotAtLandmark(2)) & G[0,inf](!robotIn(red))"),
    ("drone", "go to landmark one or landmark two, then the top floor",
     "F[0,inf]((robotAtLandmark(1) | robotAtLandmark(2)) & F[0,inf](robotOnFloor(3)))"),
    ("drone", "don't go up to the second floor until you've been to landmark 1",
     "!robotOnFloor(2) U[0,inf] robotAtLandmark(1)"),
]


@pytest.mark.parametrize("world, sentence, target", CASES, ids=[c[1] for c in CASES])
def test_learn_in_an_untimed_world(world, sentence, target, tmp_path, capsys):
    walk = list(plan(load_domain(world), parse(target)).actions)
    demo = tmp_path / "demo.json"
    demo.write_text(json.dumps(walk))
    assert main(["learn", sentence, "--world", world, "--demo", str(demo), "--user", f"oracle:{target}", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert canonical(parse(result["formula"])) == canonical(parse(target))
    assert all(exchange["kind"] != "time" for exchange in result["questions"])
    # no bound is ever asked in an untimed world, so none is shown as a name either
    assert not any("tau" in ruled["candidate"] for ruled in result["ruled_out"]), result["ruled_out"]


def test_a_choice_with_a_demonstration_of_each_alternative(tmp_path, capsys):
    world, target = load_domain("cleanup"), "F[0,inf]((robotIn(red) | robotIn(yellow)) & F[0,inf](robotIn(green)))"
    demos = []
    for first in ("red", "yellow"):
        path = tmp_path / f"{first}.json"
        path.write_text(json.dumps(list(plan(world, parse(f"F[0,inf](robotIn({first}) & F[0,inf](robotIn(green)))")).actions)))
        demos += ["--demo", str(path)]
    assert main(["learn", "red or yellow, then green", "--world", "cleanup", *demos, "--user", f"oracle:{target}"]) == 0
    assert "formula       F[0,inf]((robotIn(red) | robotIn(yellow)) & F[0,inf](robotIn(green)))" in capsys.readouterr().out


def test_a_timed_world_can_be_told_its_task_is_untimed(tmp_path, capsys):
    demo = tmp_path / "demo.json"
    demo.write_text(json.dumps(["left", "left", "fireOff"]))
    assert main(["learn", "put out the fire", "--demo", str(demo), "--untimed", "--user", "oracle:F[0,inf](fireOff)"]) == 0
    out = capsys.readouterr().out
    assert "formula       F[0,inf](fireOff)" in out and "interactions  0" in out


def test_world_says_what_a_world_holds_and_prints_its_file(capsys):
    assert main(["world", "drone"]) == 0
    out = capsys.readouterr().out
    assert "atoms       robotIn, robotOnFloor, robotAtLandmark" in out
    assert "settings    room=blue|green|orange|purple|red|yellow; floor=1|2|3" in out
    assert out.startswith("world       drone (untimed: no time limits)\n")
    assert main(["world", "paper"]) == 0  # whether a world is timed, and what a second is
    assert capsys.readouterr().out.startswith("world       paper (timed: one action is one second of a time limit)\n")
    assert main(["world", "cleanup", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["atoms"]["robotIn"]["kind"] == "in_room"
    assert main(["world", "paper", "--json"]) == 2
    assert "not in the world-file format" in capsys.readouterr().err


def test_a_reader_that_stops_early_is_no_error():
    import os
    import subprocess
    import sys

    read, write = os.pipe()
    os.close(read)  # the reader is gone before anything is written
    done = subprocess.run([sys.executable, "-m", "dialoguestl", "world", "drone"], stdout=write, capture_output=False,
                          stderr=subprocess.PIPE, text=True)
    os.close(write)
    assert done.returncode == 0 and done.stderr == ""
