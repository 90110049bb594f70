"""``dialoguestl bench --jobs N``: sentences spread over worker processes give the reports
one process gives, sentence by sentence and in order; a sentence whose worker dies is
recorded as that, and the others go on."""

import json
import os

import pytest

from dialoguestl.cli import main
from dialoguestl.dialogue.benchmark import run_benchmark, run_benchmarks, sentence_job
from dialoguestl.domain import load_benchmark


@pytest.fixture(scope="module")
def two_files(tmp_path_factory, paper_tasks_file):
    """Two small benchmarks of the paper's tasks (a miss and a question among them) and a
    file world's, so that a worker loads two different domains."""
    folder = tmp_path_factory.mktemp("bench")
    tasks = json.loads(paper_tasks_file.read_text())["tasks"]
    first = {"world": "paper", "tasks": [tasks[2], tasks[6]]}
    first["tasks"][0]["sentences"] = ["Grab the purple block", "Zzzz the qqqq", "pick up the purple cube"]
    first["tasks"][1]["sentences"] = first["tasks"][1]["sentences"][:3]
    cleanup = json.loads((paper_tasks_file.parents[1] / "cleanup_dev.json").read_text())
    second = {"world": "cleanup", "tasks": cleanup["tasks"][:2]}
    paths = [folder / "paper_small.json", folder / "cleanup_small.json"]
    for path, data in zip(paths, (first, second)):
        path.write_text(json.dumps(data))
    return paths


def _without_seconds(report: dict) -> list[dict]:
    return [{k: v for k, v in row.items() if k != "seconds"} for row in report["sentences"]]


def test_two_workers_give_the_reports_one_process_gives(two_files):
    benchmarks = [load_benchmark(path) for path in two_files]
    alone = [run_benchmark(benchmark) for benchmark in benchmarks]
    shared = run_benchmarks(benchmarks, jobs=2)
    assert [_without_seconds(r) for r in shared] == [_without_seconds(r) for r in alone]
    assert [r["overall"]["success_rate"] for r in shared] == [r["overall"]["success_rate"] for r in alone]
    assert all(r["load_seconds"] > 0 for r in shared)
    assert any(row["exchanges"] for row in alone[0]["sentences"])  # (questions and answers among them)


def crash_on_the_second(benchmarks, unit: tuple[int, int, int]):
    """A worker's job that kills its process on the second sentence of the first file."""
    if unit == (0, 0, 1):
        os._exit(3)
    return sentence_job(benchmarks, unit)


def test_a_sentence_whose_worker_dies_is_recorded_and_the_rest_go_on(two_files):
    reports = run_benchmarks([load_benchmark(path) for path in two_files], jobs=2, job=crash_on_the_second)
    rows = reports[0]["sentences"]
    assert "stopped abruptly" in rows[1]["error"] and rows[1]["predicted"] is None
    assert [r["error"] for i, r in enumerate(rows) if i != 1] == [None] * (len(rows) - 1)
    assert rows[0]["correct"] and rows[2]["correct"]
    said = sum(len(task["sentences"]) for task in json.loads(two_files[1].read_text())["tasks"])
    assert reports[1]["overall"]["sentences"] == said and all(r["error"] is None for r in reports[1]["sentences"])


def test_several_files_in_one_call_write_a_report_each_into_a_folder(two_files, tmp_path, capsys):
    assert main(["bench", *map(str, two_files), "--jobs", "2", "--json", str(tmp_path),
                 "--markdown", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert out.count("== ") == 2 and out.count("overall") == 2
    for path in two_files:
        report = json.loads((tmp_path / path.name).read_text())
        assert report["sentences"] and (tmp_path / f"{path.stem}.md").read_text().startswith("| task |")
    # with several files --json names a folder; two files of one name would overwrite each other
    assert main(["bench", *map(str, two_files), "--json", str(tmp_path / "report.json")]) == 2
    assert "give a folder that exists" in capsys.readouterr().err
    assert main(["bench", str(two_files[0]), str(two_files[0]), "--json", str(tmp_path)]) == 2
    assert "two benchmark files are named 'paper_small'" in capsys.readouterr().err
