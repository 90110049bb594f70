"""``dialoguestl sweep``: targets x worlds x seeds on worker processes, one row per run,
the same as the run trained in this process, resumable, a failing run recorded as its
error while the rest go on."""

import json
import os

import pytest

from dialoguestl.cli import main
from dialoguestl.domain import load_domain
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
    here = train_run({"paper": load_domain("paper")}, runs[2])  # the paper world's seed 0, in this process
    assert {k: rows[2][k] for k in ("done_after", "optimum", "episodes", "steps_trained")} == \
        {k: here[k] for k in ("done_after", "optimum", "episodes", "steps_trained")}
    assert results.with_suffix(".md").read_text().count("\n") == 2 + 6
    # started again: nothing is run again (a job that would fail shows it)
    assert sweep(runs, results, 2, job=_never) == rows


def _never(worlds, run):
    raise AssertionError("a finished run was run again")


def crash_on_paper(worlds, run):
    """A run that kills its worker process (the paper world's), and the others as they are."""
    if run.world == "paper":
        os._exit(3)
    if run.world == "drone":
        raise ValueError("no drone today")
    return train_run(worlds, run)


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
    ({"targets": [{"formula": "F[0,5](fireOff)", "world": "paper", "name": ""}]}, "targets[0].name: expected a non-empty"),
    ({"targets": [{"formula": "F[0,5](fireOff)", "world": "paper", "goal": 1}]}, "targets[0]: unknown field 'goal'"),
    ({"colour": 1}, "unknown field 'colour'"),
])
def test_a_spec_that_cannot_be_swept_says_which_field(tmp_path, capsys, change, message):
    path = _spec(tmp_path, {**SPEC, **change})
    with pytest.raises(SweepError) as raised:
        read_spec(path)
    assert message in str(raised.value) and str(raised.value).startswith("spec.json: ")
    assert main(["sweep", str(path), "-o", str(tmp_path / "r.json")]) == 2
    assert capsys.readouterr().err.count("\n") == 1


def test_a_named_target_is_named_in_the_table_and_is_another_run_than_unnamed(tmp_path):
    named = {**SPEC, "targets": [{"formula": "F[0,5](fireOff)", "world": "paper", "name": "put the fire out"}],
             "seeds": [0]}
    [run] = read_spec(_spec(tmp_path, named))
    [unnamed] = read_spec(_spec(tmp_path, {**named, "targets": [{"formula": "F[0,5](fireOff)", "world": "paper"}]}))
    assert run.name == "put the fire out" and run.identity() != unnamed.identity()
    rows = sweep([run], tmp_path / "results.json", 1)
    assert "| paper | put the fire out: `F[0,5](fireOff)` | 0 | yes |" in (tmp_path / "results.md").read_text()
    assert rows[0]["run"]["name"] == "put the fire out"


@pytest.mark.parametrize("workers", [["--jobs", "2"], ["--ray", "local"]], ids=["pool", "ray"])
def test_ctrl_c_stops_the_workers_and_keeps_the_finished_rows(tmp_path, workers):
    """Ctrl-C at a terminal (SIGINT to the command's process group, its workers too, and a
    Ray instance it started): the command stops at once with its one line, no worker is
    left, the rows that arrived are kept and the next start runs only the rest."""
    if workers[0] == "--ray":
        pytest.importorskip("ray")
    import signal
    import subprocess
    import sys
    import time
    from pathlib import Path

    quick = [{"formula": "F[0,5](fireOff)", "world": "paper"}]
    slow = [{"formula": "F[0,40](lampOn & F[0,40](doorOpen & F[0,40](chargerPlugged)))", "world": "paper",
             "state": {"lamp": "off"}}]
    spec = _spec(tmp_path, {**SPEC, "targets": quick + slow, "seeds": [0, 1], "steps": 150_000})
    results = tmp_path / "results.json"
    command = [str(Path(sys.executable).parent / "dialoguestl"), "sweep", str(spec), "-o", str(results), *workers]
    # (a token of the test's own for the Ray instance the command starts: on a machine where Ray
    # never ran, Ray would otherwise make one in ~/.ray and say so on stderr)
    env = {**os.environ, "RAY_AUTH_TOKEN": "0123456789abcdef" * 4}
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               start_new_session=True, env=env)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and (not results.exists() or len(json.loads(results.read_text())["rows"]) < 2):
        time.sleep(0.2)
    os.killpg(process.pid, signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 130 and err.strip().splitlines() == ["dialoguestl: interrupted"]
    rows = json.loads(results.read_text())["rows"]
    assert [row["run"]["formula"] for row in rows] == ["F[0,5](fireOff)"] * 2 and all(r["satisfied"] for r in rows)
    deadline = time.monotonic() + 10  # (the pool's resource tracker goes when it sees its parent gone)
    while subprocess.run(["pgrep", "-g", str(process.pid)]).returncode == 0 and time.monotonic() < deadline:
        time.sleep(0.2)
    assert subprocess.run(["pgrep", "-g", str(process.pid)]).returncode == 1  # no process of the group left
    assert sweep(read_spec(spec)[:2], results, 1, job=_never) == rows  # (kept: not run again)
