"""Bad input to every command: one line on stderr naming what is wrong and where, exit
status 2, no traceback, nothing written."""

import json
from pathlib import Path

import pytest

from dialoguestl.cli import main
from dialoguestl.domain import load_domain
from tests.web.conftest import free_port

DEMO = Path(__file__).parent.parent / "examples" / "running_example_demo.json"
LONG_NAME = "a" * 300
CUBE = ["up", "up", "up", "up", "up", "right", "pick:purpleCube"]


def world_file(tmp_path, change) -> str:
    """The drone world's file, changed by ``change`` (a function of its description)."""
    description = load_domain("drone").description
    description = json.loads(json.dumps(description))
    change(description)
    return write(tmp_path, "w.json", description)


def write(tmp_path, name, content):
    path = tmp_path / name
    path.write_text(content if isinstance(content, str) else json.dumps(content))
    return str(path)


CASES = [
    # formula --signals: samples that are not numbers, phrases that are not text
    (lambda t: ["formula", "F[0,1](a)", "--signals", write(t, "s.json", {"signals": {"a": ["x", 1]}})],
     "signal 'a' at step 0: 'x' is not a number"),
    (lambda t: ["formula", "F[0,1](a)", "--signals", write(t, "s.json", {"signals": {"a": [1]}, "phrases": [1]})],
     "field 'phrases' must be an object of atom -> English text"),
    (lambda t: ["formula", "F[0,1](a)", "--signals", write(t, "s.json", {"signals": {"a": [1]}, "phrases": {"a": 5}})],
     "field 'phrases' must be an object of atom -> English text"),
    (lambda t: ["formula", f"robotAt({'1' * 5000},1)"], "a number has at most 12 digits, not 5000 at position 9"),
    # files to read that are not files
    (lambda t: ["render", "--demo", write(t, "x.json", ["up"]) + "/y", "--ascii"], "cannot be read: Not a directory"),
    (lambda t: ["render", "--demo", str(t / (LONG_NAME + ".json")), "--ascii"], "cannot be read: File name too long"),
    (lambda t: ["render", "--demo", write(t, "deep.json", "[" * 100_000 + "]" * 100_000), "--ascii"],
     "nests too deeply to read"),
    # files to write, checked before the work
    (lambda t: ["render", "-o", "/missing/x.png"], "render -o '/missing/x.png': the folder '/missing' does not exist"),
    (lambda t: ["render", "-o", str(t / "out.txt")], "give a file name ending in .png"),
    (lambda t: ["render", "-o", str(t / (LONG_NAME + ".png"))], "the file name is too long"),
    (lambda t: ["render", "-o", str(t)], "give a file name ending in .png"),
    (lambda t: ["bench", "benchmarks/paper/tasks.json", "--json", "/missing/o.json"],
     "bench --json '/missing/o.json': the folder '/missing' does not exist"),
    (lambda t: ["bench", "benchmarks/paper/tasks.json", "--markdown", str(t / "o.txt")], "ending in .md"),
    (lambda t: ["policy", "F[0,5](fireOff)", "-o", "/nonexistent/dir/m.zip"],
     "policy -o '/nonexistent/dir/m.zip': the folder '/nonexistent/dir' does not exist"),
    (lambda t: ["policy", "F[0,5](fireOff)", "-o", str(t / ("a" * 250 + ".zip"))], "the file name is too long"),
    # numbers out of range
    (lambda t: ["policy", "F[0,5](fireOff)", "--steps", "0", "-o", str(t / "m.zip")],
     "argument --steps: must be between 1 and 10,000,000, not 0"),
    (lambda t: ["policy", "F[0,5](fireOff)", "--steps", "-5", "-o", str(t / "m.zip")],
     "argument --steps: must be between 1 and 10,000,000, not -5"),
    (lambda t: ["policy", "F[0,5](fireOff)", "--steps", "²", "-o", str(t / "m.zip")],
     "argument --steps: expected a whole number, not '²'"),
    (lambda t: ["serve", "--port", "70000"], "argument --port: must be between 1 and 65,535, not 70,000"),
    # answers: a time answer that is not a number of seconds
    (lambda t: ["learn", "Turn on the lamp and then pick up the purple cube", "--state", "lamp=off", "--demo", str(DEMO),
                "--user", "scripted:" + write(t, "a.json", ["²"])],
     "answer 1 ('²') to: Within how many seconds should the task be done? — please give a whole number"),
    (lambda t: ["learn", "Turn on the lamp and then pick up the purple cube", "--state", "lamp=off", "--demo", str(DEMO),
                "--user", "scripted:" + write(t, "a.json", ["9" * 500])],
     "please give at most 100,000 seconds"),
    (lambda t: ["learn", "Pick up the purple cube", "--demo", write(t, "d.json", CUBE),
                "--user", "scripted:" + write(t, "a.json", ["1234567890123"])],
     "please give at most 100,000 seconds"),  # not "a whole number": it is one
    # a phrase not understood, and its paraphrases not either: the dialogue says so and stops
    (lambda t: ["learn", "bop the flurble", "--demo", write(t, "d.json", CUBE),
                "--user", "scripted:" + write(t, "a.json", ["blah blah", "12"])],
     "I could not understand 'bop the flurble' (nor 'blah blah', '12'); say the task in other words"),
    (lambda t: ["learn", "Pick up the purple cube", "--demo", write(t, "d.json", CUBE),
                "--user", "oracle:F[0,12](itemOnRobot(redCube))"],
     "--user oracle: atom itemOnRobot(redCube): 'redCube' is not an item of the paper domain"),
    # world files that load must not crash later: each fault named at load
    (lambda t: ["render", "--world", world_file(t, lambda d: d["rooms"][0].update(colour="not a colour")),
                "-o", str(t / "o.png")], "rooms[0].colour: 'not a colour' is not a colour"),
    (lambda t: ["world", world_file(t, lambda d: d["level_words"].update({"²": ["x"]}))],
     "level_words: '²' is not a level (1 to 3)"),
    (lambda t: ["world", world_file(t, lambda d: d["landmarks"][0].update(name="²"))],
     "landmarks[0].name: must be a letter then letters, digits or '_' (or a number from 1 to 99), not '²'"),
    (lambda t: ["world", world_file(t, lambda d: d["landmarks"][0].update(name=100))],
     "landmarks[0].name: a number names a landmark from 1 to 99, not 100"),
    (lambda t: ["formula", "F(robotIn(red))", "--world", world_file(
        t, lambda d: d["atoms"]["robotIn"].update(holds="the robot is in the {room} }"))],
     "atoms.robotIn.holds: Single '}' encountered in format string"),
    (lambda t: ["world", world_file(t, lambda d: d["rooms"][0].update(name="F"))],
     "rooms[0].name: 'F' is a word formulas reserve (F, G, U, false, inf, true)"),
    (lambda t: ["world", world_file(t, lambda d: d["rooms"][0].update(name="12"))],
     "rooms[0].name: must be a letter then letters, digits or '_', not '12'"),
    (lambda t: ["world", world_file(t, lambda d: d["atoms"].update(inf=d["atoms"].pop("robotIn")))],
     "atoms: 'inf' cannot name an atom (formulas reserve F, G, U, false, inf, true)"),
    (lambda t: ["world", world_file(t, lambda d: d.update({"x" * 500_000: 1}))],
     "world file 'w.json': xxxxxxxx"),  # cut: the whole line is checked to be short below
    (lambda t: ["world", write(t, "big.json", "[" + "9" * 5000 + "]")], "holds a number too long to read"),
    (lambda t: ["world", "/dev/zero"], "world file '/dev/zero' is larger than 20 MB"),
    (lambda t: ["world", LONG_NAME + ".json"], "cannot be a file: File name too long"),
    (lambda t: ["world", ""], "world '' is neither a built-in domain"),
    (lambda t: ["render", "--ascii", "--world", ""], "argument --world: expected a file or a name, not an empty text"),
    (lambda t: ["formula", "F[0,1](a)", "--signals", ""], "argument --signals: expected a file or a name"),
    # benchmark files: a setting that is no word, a demonstration past the cap
    (lambda t: ["check", write(t, "b.json", {"world": "paper", "tasks": [
        {"id": "t", "world": {"lamp": ["off"]}, "target": "F[0,12](itemOnRobot(purpleCube))",
         "demos": {"positive": [CUBE]}, "sentences": ["x"]}]})],
     "task 't': field 'world': setting 'lamp' must be text, such as \"off\", not [\"off\"]"),
    (lambda t: ["bench", write(t, "b.json", {"world": "paper", "tasks": [
        {"id": "t", "world": {"lamp": {"on": 1}}, "target": "F[0,12](itemOnRobot(purpleCube))",
         "demos": {"positive": [CUBE]}, "sentences": ["x"]}]})], "setting 'lamp' must be text"),
    (lambda t: ["check", write(t, "b.json", {"world": "paper", "tasks": [
        {"id": "t", "target": "F[0,12](itemOnRobot(purpleCube))",
         "demos": {"positive": [["wait"] * 10_000 + CUBE]}, "sentences": ["x"]}]})],
     "task 't': field 'demos.positive[0]' has 10,007 steps; at most 500"),
    # formulas that cannot be planned, signals that are not one trace, a folder that takes no file
    (lambda t: ["plan", "F[0,tau](lampOn)"], "plan: the formula has parameters (tau); give a number for each"),
    (lambda t: ["policy", "F[0,tau](lampOn)", "-o", str(t / "m.zip")], "policy: the formula has parameters (tau)"),
    (lambda t: ["formula", "F[0,2](a)", "--signals", write(t, "s.json", {"signals": {"a": [[1, 2], [3, 4]]}})],
     "signal 'a' must be a list of samples, one per step"),
    (lambda t: ["render", "-o", "/proc/out.png"], "render -o '/proc/out.png' cannot be written"),
    # the sessions file and the port, before the models load
    (lambda t: ["serve", "--db", str(t), "--port", str(free_port())], "is a folder; give a file name"),
    (lambda t: ["serve", "--db", write(t, "notes.json", "not a database " * 100), "--port", str(free_port())],
     "notes.json' is not an SQLite file"),
    (lambda t: ["serve", "--db", "/proc/version/s.sqlite3", "--port", str(free_port())],
     "sessions file '/proc/version/s.sqlite3' cannot be made"),
    # a world file whose item is not an object
    (lambda t: ["render", "--ascii", "--world", write(t, "w.json", {
        "width": 3, "height": 3, "robot": {"x": 0, "y": 0}, "objects_on_floor": [], "objects_on_robot": [1]})],
     "objects_on_robot[0] must be an object, not 1"),
    (lambda t: ["frobnicate"], "invalid choice: 'frobnicate'"),
]


@pytest.mark.parametrize(("argv", "message"), CASES)
def test_bad_input_is_one_line(argv, message, tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(Path(__file__).parent.parent)
    before = set(tmp_path.iterdir())
    assert main(argv(tmp_path)) == 2
    captured = capsys.readouterr()
    lines = [line for line in captured.err.splitlines() if not line.startswith("  ")]  # a formula's caret lines
    assert len(lines) == 1 and message in lines[0], captured.err
    assert len(lines[0]) <= 1_100, lines[0][:200]  # whatever it quotes
    assert "Traceback" not in captured.err
    assert {p for p in tmp_path.iterdir()} - before <= {p for p in tmp_path.iterdir() if p.suffix == ".json"}


def test_a_busy_port_is_said_before_the_models_load(capsys):
    import socket

    with socket.create_server(("127.0.0.1", 0)) as taken:
        port = taken.getsockname()[1]
        assert main(["serve", "--port", str(port), "--db", "/tmp/unused.sqlite3"]) == 2
    assert capsys.readouterr().err == (f"dialoguestl: serve: port {port} on 127.0.0.1 is in use (another server?); "
                                       "give another with --port\n")
