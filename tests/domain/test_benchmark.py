import json
from importlib import resources

import pytest

from dialoguestl.domain import BenchmarkError, check_task, load_benchmark, read_benchmark
from dialoguestl.stl import parse


def test_all_paper_tasks_check(paper_tasks_file):
    benchmark = load_benchmark(paper_tasks_file)
    assert len(benchmark.tasks) == 17
    checks = [check_task(benchmark.domain, task) for task in benchmark.tasks]
    assert [c.problems for c in checks if not c.ok] == []


def _task(**changes):
    task = {
        "id": "t",
        "type": "sequence",
        "world": {"door": "closed"},
        "target": "F[0,8](doorOpen & F[0,6](chargerPlugged))",
        "demos": {"positive": [["up", "up", "right", "right", "openDoor", "right", "right", "right", "down", "down", "plugCharger"]], "negative": []},
        "sentences": ["Open the door and then charge yourself"],
    }
    task.update(changes)
    return {"world": "paper", "tasks": [task]}


def _problems(data):
    benchmark = read_benchmark(data)
    return check_task(benchmark.domain, benchmark.tasks[0]).problems


def test_check_reports_each_kind_of_failure():
    assert _problems(_task()) == ()
    slow = _problems(_task(target="F[0,8](doorOpen & F[0,2](chargerPlugged))"))
    assert slow == ("positive demo 1 violates the target (robustness -1 at t=0)",)
    loose = _problems(_task(target="F[0,8](doorOpen)"))
    assert loose == ("positive demo 1: its first 5 action(s) already satisfy the target",)
    negative = _problems(_task(demos={"positive": [], "negative": [["up", "up", "right", "right", "openDoor", "right", "right", "right", "down", "down", "plugCharger"]]}))
    assert negative == ("negative demo 1 satisfies the target (robustness 1 at t=0)",)
    broken = _problems(_task(demos={"positive": [["up", "openDoor"]]}))
    assert broken == ("positive demo 1: step 2: 'openDoor' at (3, 4): the door is at (5, 3)",)
    unknown = _problems(_task(target="F[0,3](flying)"))
    assert unknown[0].startswith("target: unknown atom 'flying'")


def test_invariant_prefixes_are_not_negatives():
    assert _problems(_task(target="G[0,100](!robotAtWater)", demos={"positive": [["up", "up"]]})) == ()


@pytest.mark.parametrize(
    ("data", "message"),
    [
        ([], "the top level must be an object"),
        ({"world": "moon", "tasks": []}, "field 'world': world 'moon' is neither a built-in domain"),
        ({"world": "paper", "tasks": []}, "field 'tasks' must be a non-empty list"),
        (_task(target="F[0,8](doorOpen &"), "task 't': field 'target': formula ends early"),
        (_task(type=""), "task 't': field 'type' must be a label of 1 to 60 characters"),
        (_task(type=7), "task 't': field 'type' must be str"),
        (_task(world={"door": "ajar"}), "task 't': field 'world': setting 'door' takes open or closed"),
        (_task(demos={"positive": ["up"]}), "task 't': field 'demos.positive' must be a list of lists"),
        (_task(sentences=[""]), "task 't': field 'sentences' must be a list of non-empty strings"),
        (_task(id=""), "task #0: field 'id' must be a non-empty string"),
    ],
)
def test_malformed_benchmarks_name_task_and_field(data, message):
    with pytest.raises(BenchmarkError) as caught:
        read_benchmark(data)
    assert message in str(caught.value)


def test_world_file_relative_to_the_benchmark(tmp_path):
    (tmp_path / "worlds").mkdir()
    (tmp_path / "worlds" / "mine.json").write_text(resources.files("dialoguestl.domain.paper").joinpath("world.json").read_text())
    data = _task()
    data["world"] = "worlds/mine.json"
    (tmp_path / "bench.json").write_text(json.dumps(data))
    benchmark = load_benchmark(tmp_path / "bench.json")
    assert benchmark.domain.name == "mine"
    assert benchmark.tasks[0].target == parse("F[0,8](doorOpen & F[0,6](chargerPlugged))")
    assert check_task(benchmark.domain, benchmark.tasks[0]).ok
