"""Work on a Ray cluster (``--ray``): the outcomes the local pool gives, unit by unit and in
order, for the worker pool itself, a sweep and a benchmark; a unit that raises or kills its
worker is that unit's error and the rest go on. The cluster is a local Ray instance the
tests start (``ray.init(num_cpus=2)``); the extra is installed by ``make test``."""

import json
import os

import pytest

from dialoguestl.cli import main
from dialoguestl.dialogue.benchmark import run_benchmark, run_benchmarks
from dialoguestl.domain import load_benchmark
from dialoguestl.rl.sweep import read_spec, sweep
from dialoguestl.workers import STOPPED, ClusterError, Failed, connect, spread
from tests.worker_jobs import scaled

ray = pytest.importorskip("ray")


@pytest.fixture(scope="module")
def cluster():
    """A Ray instance on this machine, two cores, for this module's tests."""
    os.environ["RAY_USAGE_STATS_ENABLED"] = "0"
    ray.init(num_cpus=2, include_dashboard=False, object_store_memory=256 * 2**20, log_to_driver=False)
    yield "auto"  # (connect() uses the instance this process is connected to)
    ray.shutdown()


def test_the_cluster_gives_the_pools_outcomes_a_raise_and_a_crash_among_them(cluster):
    arrived = []
    on_ray = spread(scaled, list(range(8)), None, chunk=3, shared=10, cluster=cluster,
                    finished=lambda i, outcome: arrived.append(i))
    on_pool = spread(scaled, list(range(8)), 2, chunk=3, shared=10)
    assert on_ray == on_pool == [0, 10, 20, Failed("ValueError: three is not allowed"), 40, Failed(STOPPED), 60, 70]
    assert sorted(arrived) == list(range(8))
    # at most --jobs tasks at once on the cluster: the same outcomes
    assert spread(scaled, list(range(8)), 1, chunk=2, shared=10, cluster=cluster) == on_ray


SPEC = {"format": "dialoguestl-sweep/1",
        "targets": [{"formula": "F[0,inf](robotIn(yellow))", "world": "cleanup"},
                    {"formula": "F[0,5](fireOff)", "world": "paper"},
                    {"formula": "F[0,inf](robotOnFloor(2))", "world": "drone"}],
        "seeds": [0, 1], "steps": 4000}


def _measured(rows):
    return [{k: v for k, v in row.items() if k not in ("seconds", "training_seconds")} for row in rows]


def test_a_sweep_on_the_cluster_gives_the_rows_of_the_pool(cluster, tmp_path, capsys):
    spec = tmp_path / "spec.json"
    spec.write_text(json.dumps(SPEC))
    runs = read_spec(spec)
    on_pool = sweep(runs, tmp_path / "pool.json", 2)
    assert main(["sweep", str(spec), "-o", str(tmp_path / "ray.json"), "--ray", cluster]) == 0
    assert "6 runs, 6 satisfied" in capsys.readouterr().out
    on_ray = json.loads((tmp_path / "ray.json").read_text())["rows"]
    assert _measured(on_ray) == _measured(on_pool)
    assert all(row["episodes"] > 0 for row in on_ray)


def test_a_benchmark_on_the_cluster_gives_the_report_of_one_process(cluster, tmp_path, paper_tasks_file):
    tasks = json.loads(paper_tasks_file.read_text())["tasks"]
    small = tmp_path / "small.json"
    small.write_text(json.dumps({"world": "paper", "tasks": [tasks[2], tasks[6]]}))
    benchmark = load_benchmark(small)
    alone = run_benchmark(benchmark)
    [on_ray] = run_benchmarks([benchmark], None, cluster=cluster)
    assert [{k: v for k, v in r.items() if k != "seconds"} for r in on_ray["sentences"]] == \
        [{k: v for k, v in r.items() if k != "seconds"} for r in alone["sentences"]]
    assert on_ray["load_seconds"] > 0


def test_without_ray_or_a_cluster_the_error_says_so(monkeypatch, capsys, paper_tasks_file):
    monkeypatch.setitem(__import__("sys").modules, "ray", None)  # (as if the extra were not installed)
    with pytest.raises(ClusterError, match=r"pip install -e '.\[ray\]'"):
        connect("auto")
    assert main(["bench", str(paper_tasks_file), "--ray", "auto"]) == 2
    assert capsys.readouterr().err.strip() == \
        "dialoguestl: Ray is not installed: it is an optional extra, pip install -e '.[ray]'"


def test_an_address_where_nothing_answers_is_one_line_at_once(monkeypatch, capsys, paper_tasks_file):
    import socket

    with socket.socket() as free:  # a port nothing listens on
        free.bind(("127.0.0.1", 0))
        port = free.getsockname()[1]
    monkeypatch.setattr(ray, "is_initialized", lambda: False)  # (as in a command's own process)
    assert main(["bench", str(paper_tasks_file), "--ray", f"127.0.0.1:{port}"]) == 2
    assert capsys.readouterr().err.strip() == \
        f"dialoguestl: no Ray cluster at '127.0.0.1:{port}': nothing answers there (Connection refused)"
