"""``dialoguestl sweep``: targets x worlds x seeds on worker processes, one row per run,
the same as the run trained in this process, resumable, a failing run recorded as its
error while the rest go on."""

import json
import os

import pytest

from dialoguestl.cli import main
from dialoguestl.rl.sweep import SweepError, read_spec, sweep, train_run

SPEC = {"format": "dialoguestl-sweep/1",
        "targets": [{"formula": "F[0,inf](robotIn(yellow))", "world": "cleanup"},
                    {"formula": "F[0,5](fireOff)", "world": "paper"},
                    {"formula": "F[0,inf](robotOnFloor(2))"}],
        "worlds": ["drone"], "seeds": [0, 1], "steps": 4000}


def _spec(folder, spec=SPEC):
    path = folder / "spec.json"
    path.write_text(json.dumps(spec))
    return path


def test_a_sweep_on_two_workers_gives_each_run_as_trained_here_and_resumes(tmp_path, capsys):
    runs = read_spec(_spec(tmp_path))
    assert [(r.world, r.seed) for r in runs] == [("cleanup", 0), ("cleanup", 1), ("paper", 0), ("paper", 1),
                                                  ("drone", 0), ("drone", 1)]
    results = tmp_path / "results.json"
    assert main(["sweep", str(_spec(tmp_path)), "-o", str(results), "--jobs", "2"]) == 0
    assert "6 runs, 6 satisfied, 6 as short as the planner's optimum" in capsys.readouterr().out
    rows = json.loads(results.read_text())["rows"]
    assert [row["run"] for row in rows] == [run.key() for run in runs]
    here = train_run(runs[2])  # the paper world's seed 0, in this process
    assert {k: rows[2][k] for k in ("done_after", "optimum", "episodes", "steps_trained")} == \
        {k: here[k] for k in ("done_after", "optimum", "episodes", "steps_trained")}
    assert results.with_suffix(".md").read_text().count("\n") == 2 + 6
    # started again: nothing is run again (a job that would fail shows it)
    assert sweep(runs, results, 2, job=_never) == rows


def _never(run):
    raise AssertionError("a finished run was run again")


def crash_on_paper(run):
    """A run that kills its worker process (the paper world's), and the others as they are."""
    if run.world == "paper":
        os._exit(3)
    if run.world == "drone":
        raise ValueError("no drone today")
    return train_run(run)


def test_a_run_that_raises_or_kills_its_worker_is_its_rows_error_and_the_rest_go_on(tmp_path):
    runs = read_spec(_spec(tmp_path))
    rows = sweep(runs, tmp_path / "results.json", 2, job=crash_on_paper)
    errors = [row["error"] for row in rows]
    assert errors[:2] == [None, None] and all(row["satisfied"] for row in rows[:2])
    assert errors[2:4] == ["the worker process running it stopped abruptly"] * 2
    assert errors[4:] == ["ValueError: no drone today"] * 2
    # a run with an error is run again the next time
    again = sweep(runs, tmp_path / "results.json", 2, job=train_run)
    assert all(row["error"] is None and row["satisfied"] for row in again)


@pytest.mark.parametrize("change, message", [
    ({"format": "x"}, 'expected an object with "format": "dialoguestl-sweep/1"'),
    ({"steps": 0}, "steps must be a whole number of at least 1, not 0"),
    ({"reward": "best"}, "reward must be null or one of steps, shaped, flag, sparse, dense, not 'best'"),
    ({"seeds": [-1]}, "seeds must be a list of whole numbers"),
    ({"targets": [{"formula": "F[0,5](fireOff"}]}, "targets[0].formula: formula ends early"),
    ({"targets": [{"formula": "F[0,5](lampOn)", "world": "cleanup"}]}, "targets[0]: F[0,5](lampOn) in cleanup: unknown atom"),
    ({"targets": [{"formula": "F[0,5](fireOff)"}], "worlds": []}, "targets[0]: no world"),
    ({"targets": [{"formula": "F[0,5](fireOff)", "world": "nowhere.json"}]}, "targets[0]: world 'nowhere.json'"),
    ({"colour": 1}, "unknown field 'colour'"),
])
def test_a_spec_that_cannot_be_swept_says_which_field(tmp_path, capsys, change, message):
    path = _spec(tmp_path, {**SPEC, **change})
    with pytest.raises(SweepError) as raised:
        read_spec(path)
    assert message in str(raised.value) and str(raised.value).startswith("spec.json: ")
    assert main(["sweep", str(path), "-o", str(tmp_path / "r.json")]) == 2
    assert capsys.readouterr().err.count("\n") == 1
