"""Every task shape beyond the paper's, end to end through ``dialoguestl learn`` with the
oracle: a sequence of three, "do A but never B", "never A and never B", "do A and keep it
so", "keep A until B", "don't A until B", "one of three", "both in any order", a
conditional on another device, "never A while B", "go to a place, then ...", "bring X to
P", "keep A and B until C", "any of the places a word names". The sentences and demonstrations are in ``tests/data/shapes.json`` (ours)."""

import json
from pathlib import Path

import pytest

from dialoguestl.cli import main
from dialoguestl.stl import canonical, parse

SHAPES = json.loads((Path(__file__).parent.parent / "data" / "shapes.json").read_text())["tasks"]


CASES = [(task, sentence) for task in SHAPES for sentence in task["sentences"]]


@pytest.mark.parametrize(("task", "sentence"), CASES, ids=[f"{t['id']}: {s}" for t, s in CASES])
def test_each_shape_is_learned_end_to_end(task, sentence, tmp_path, capsys):
    argv = ["learn", sentence, "--user", f"oracle:{task['target']}", "--json"]
    for kind, flag in (("positive", "--demo"), ("negative", "--negative")):
        for number, demo in enumerate(task["demos"][kind]):
            path = tmp_path / f"{kind}{number}.json"
            path.write_text(json.dumps(demo))
            argv += [flag, str(path)]
    for setting, value in task["world"].items():
        argv += ["--state", f"{setting}={value}"]
    assert main(argv) == 0, capsys.readouterr().err
    learned = json.loads(capsys.readouterr().out)
    assert canonical(parse(learned["formula"])) == canonical(parse(task["target"])), learned
    if task["id"] == "but_never":  # a constraint holds throughout: no order to ask about
        assert all(q["kind"] != "order" for q in learned["questions"]), learned["questions"]
