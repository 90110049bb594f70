"""Bad input to every command: one line on stderr naming what is wrong and where, exit
status 2, no traceback, nothing written."""

import json
from pathlib import Path

import pytest

from dialoguestl.cli import main

DEMO = Path(__file__).parent.parent / "examples" / "running_example_demo.json"
LONG_NAME = "a" * 300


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
     "please give a whole number of seconds"),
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
    assert "Traceback" not in captured.err
    assert {p for p in tmp_path.iterdir()} - before <= {p for p in tmp_path.iterdir() if p.suffix == ".json"}
