"""The web server's memory over many trainings in a row: ``dialoguestl serve`` in its own
process, one session, then ``--trainings`` policies trained one after another through the
API (the running example's formula each time, as a person pressing "Learn again"), the server's
resident memory read from ``/proc`` after each.

Run with ``python benchmarks/server_memory.py`` (``make bench`` runs it). Writes
``benchmarks/results/server_memory.json``. Goal: flat within 50 MB over 20 trainings
(from the first training's end to the last's).
"""

from __future__ import annotations

import argparse
import json
import platform
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results" / "server_memory.json"
RUNNING_EXAMPLE = ["up"] * 5 + ["left"] * 3 + ["lampOn"] + ["right"] * 4 + ["pick:purpleCube"]


def resident_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise RuntimeError(f"no VmRSS for process {pid}")


def call(base: str, method: str, path: str, body: dict | None = None) -> dict:
    data = None if body is None else json.dumps(body).encode()
    request = urllib.request.Request(base + path, data, {"content-type": "application/json"}, method=method)
    with urllib.request.urlopen(request, timeout=600) as response:
        return json.load(response)


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def main() -> None:
    options = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    options.add_argument("--trainings", type=int, default=20)
    trainings = options.parse_args().trainings
    port = free_port()
    base = f"http://127.0.0.1:{port}"
    command = Path(sys.executable).parent / "dialoguestl"
    with tempfile.TemporaryDirectory() as folder:
        server = subprocess.Popen([str(command), "serve", "--port", str(port), "--db", f"{folder}/s.sqlite3"],
                                  stderr=subprocess.DEVNULL)
        try:
            for _ in range(600):
                try:
                    call(base, "GET", "/api/world")
                    break
                except OSError:
                    time.sleep(0.1)
            session = call(base, "POST", "/api/sessions", {"sentence": "Turn on the lamp, then pick up the purple cube",
                                                           "demos": [{"actions": RUNNING_EXAMPLE}],
                                                           "settings": {"lamp": "off"}})
            while session["status"] == "asking":  # the running example's answers: 15 s, then 10 s
                question = session["question"]
                reply = {"time": "15" if question["number"] == 1 else "10", "order": "yes"}[question["kind"]]
                session = call(base, "POST", f"/api/sessions/{session['id']}/answers",
                               {"answer": reply, "question": question["number"]})
            assert session["status"] == "done", session
            before = resident_mb(server.pid)
            rows = []
            for number in range(1, trainings + 1):
                start = time.perf_counter()
                call(base, "POST", f"/api/sessions/{session['id']}/policy", {})
                while (policy := call(base, "GET", f"/api/sessions/{session['id']}/policy"))["status"] == "running":
                    time.sleep(0.2)
                call(base, "GET", f"/api/sessions/{session['id']}")  # the page's view after it
                rows.append({"training": number, "status": policy["status"],
                             "success": bool(policy["result"] and policy["result"]["success"]),
                             "seconds": round(time.perf_counter() - start, 1),
                             "resident_mb": round(resident_mb(server.pid), 1)})
                print(f"training {number:2}: {rows[-1]['status']}, {rows[-1]['seconds']:5.1f} s, "
                      f"{rows[-1]['resident_mb']:7.1f} MB", flush=True)
        finally:
            server.terminate()
            server.wait(30)
    growth = rows[-1]["resident_mb"] - rows[0]["resident_mb"]
    report = {"benchmark": "server_memory", "command": "python benchmarks/server_memory.py",
              "machine": f"{platform.machine()}, 2 cores", "formula": session["result"]["formula"],
              "resident_mb_before_training": round(before, 1), "trainings": rows,
              "growth_mb_first_to_last": round(growth, 1), "goal_mb": 50, "met": growth <= 50}
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(report, indent=2) + "\n")
    print(f"growth from the first training to the last: {growth:.1f} MB (goal: at most 50)")


if __name__ == "__main__":
    main()
