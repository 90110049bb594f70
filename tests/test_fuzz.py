"""Mutated world files and benchmark files through the commands that read them: a file
either works or gets one line naming the fault (exit status 2), never a traceback. Seeded
and bounded: the same few hundred mutants on every run, in a few seconds."""

from __future__ import annotations

import json
import random
from pathlib import Path

import pytest

from dialoguestl.cli import main
from dialoguestl.domain import load_domain

ROOT = Path(__file__).parent.parent
ODD_VALUES = [None, True, 0, -1, 1.5, 10**15, 99, "", " ", "²", "F", "inf", "}", "{x}", "x" * 300, "#", ".", "{room}",
              [], [[]], {}, {"x": 1}, ["up"], "red", "12"]


def mutants(original: object, count: int, seed: int):
    """``count`` copies of ``original``, each with one to three random edits somewhere in
    its tree: a value replaced by an odd one, a key dropped or added, a list cut or grown."""
    rng = random.Random(seed)
    for _ in range(count):
        copy = json.loads(json.dumps(original))
        for _ in range(rng.randint(1, 3)):
            copy = _edit(copy, rng)
        yield copy


def _edit(tree: object, rng: random.Random) -> object:
    places = list(_places(tree))
    parent, key = rng.choice(places) if places else (None, None)
    if parent is None:
        return rng.choice(ODD_VALUES)
    action = rng.random()
    if isinstance(parent, dict):
        if action < 0.15:
            del parent[key]
        elif action < 0.25:
            parent[rng.choice(["extra", "name", "x" * 50, "²"])] = rng.choice(ODD_VALUES)
        else:
            parent[key] = rng.choice(ODD_VALUES)
    else:
        if action < 0.15:
            del parent[key]
        elif action < 0.3:
            parent.append(json.loads(json.dumps(parent[key])))
        elif action < 0.4 and isinstance(parent[key], str):
            parent[key] = parent[key][: rng.randint(0, len(parent[key]))]
        else:
            parent[key] = rng.choice(ODD_VALUES)
    return tree


def _places(tree: object):
    """Every (container, key) of the tree."""
    if isinstance(tree, dict):
        for key, value in tree.items():
            yield tree, key
            yield from _places(value)
    elif isinstance(tree, list):
        for index, value in enumerate(tree):
            yield tree, index
            yield from _places(value)


def run(argv: list[str], capsys) -> None:
    """The command ends well, or in one line and exit status 2; anything else fails the test."""
    code = main(argv)
    err = capsys.readouterr().err
    assert code in (0, 1, 2), (argv, code, err)
    if code == 2:
        lines = [line for line in err.splitlines() if not line.startswith("  ")]  # a formula's caret lines
        assert len(lines) == 1 and lines[0].startswith("dialoguestl"), (argv, err)


@pytest.mark.parametrize("world, goal", [("cleanup", "F[0,inf](robotIn(red))"),
                                         ("drone", "F[0,inf](robotAtLandmark(2))")])
def test_mutated_world_files_load_draw_and_plan_or_say_why(world, goal, tmp_path, capsys):
    for number, description in enumerate(mutants(load_domain(world).description, 40, seed=len(world))):
        path = tmp_path / f"{world}_{number}.json"
        path.write_text(json.dumps(description))
        run(["world", str(path)], capsys)
        run(["render", "--world", str(path), "--ascii"], capsys)
        run(["render", "--world", str(path), "-o", str(tmp_path / "w.png")], capsys)
        run(["plan", goal, "--world", str(path), "--seconds", "2", "--json"], capsys)


def test_mutated_benchmark_files_are_checked_or_refused_in_one_line(tmp_path, capsys):
    original = json.loads((ROOT / "benchmarks" / "paper" / "tasks.json").read_text())
    original["tasks"] = original["tasks"][:4]
    original["world"] = "paper"
    for number, benchmark in enumerate(mutants(original, 60, seed=1)):
        path = tmp_path / f"bench_{number}.json"
        path.write_text(json.dumps(benchmark))
        run(["check", str(path)], capsys)
