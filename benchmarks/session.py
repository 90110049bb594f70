"""One dialogue session end to end, in-process after warm-up: a four-clause sequence
("Turn on the lamp, then open the door, then plug in the charger, and then pick up the
green cube") with one demonstration in that order and the oracle user.

Run with ``make bench`` (or ``python benchmarks/session.py``). Writes
``benchmarks/results/session.json``.
"""

from __future__ import annotations

import json
import platform
import statistics
import time
from pathlib import Path

from dialoguestl.dialogue import OracleUser, Session
from dialoguestl.domain import load_domain
from dialoguestl.nl import language_for
from dialoguestl.stl import parse

RESULTS = Path(__file__).resolve().parent / "results" / "session.json"
SENTENCE = "Turn on the lamp, then open the door, then plug in the charger, and then pick up the green cube"
TARGET = "F[0,40](lampOn & F[0,40](doorOpen & F[0,40](chargerPlugged & F[0,40](itemOnRobot(greenCube)))))"
SETTINGS = {"lamp": "off"}
DEMO = (["up"] * 5 + ["left"] * 3 + ["lampOn"] + ["right"] * 5 + ["down"] * 3 + ["openDoor"] + ["right"] * 3
        + ["down"] * 2 + ["plugCharger", "up", "left", "pick:greenCube"])


def main() -> None:
    world = load_domain("paper")
    target = parse(TARGET)
    language = language_for(world)

    def session():
        return Session(world, SENTENCE, [DEMO], OracleUser(target, world, SETTINGS), overrides=SETTINGS,
                       language=language).run()

    result = session()
    runs = []
    for _ in range(7):
        start = time.perf_counter()
        session()
        runs.append(time.perf_counter() - start)
    report = {"benchmark": "session", "command": "python benchmarks/session.py",
              "machine": f"{platform.machine()}, 2 cores", "sentence": SENTENCE, "formula": str(result.formula),
              "correct": str(result.formula) == TARGET, "enumerated": result.enumerated,
              "interactions": result.interactions, "ms_median": round(statistics.median(runs) * 1e3, 1)}
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(report, indent=2) + "\n")
    print(f"{report['ms_median']} ms median of 7; {report['enumerated']} candidates, "
          f"{report['interactions']} questions, {'exact' if report['correct'] else 'NOT the target'}")


if __name__ == "__main__":
    main()
