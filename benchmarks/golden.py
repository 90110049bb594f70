"""Every development sentence's formula and questions, frozen, and checked against the code
as it is (issue 24's guard for the language layer's migration: no step lands that changes
a formula on a development sentence unless the change is a fix one can name).

``python benchmarks/golden.py`` runs every development set (``benchmarks/*.json`` but the
held-out ones) with the oracle on two workers, as ``dialoguestl bench`` does, and compares
each sentence with ``benchmarks/golden/development.json``: its formula, whether it is the
task's, its questions and the oracle's answers, its error. It prints each sentence that
changed, writes ``benchmarks/results/golden.json`` and exits 1 if any did (about 4 minutes
on 2 cores). ``python benchmarks/golden.py --freeze`` runs them the same way and writes the
golden file, after a change is named and taken. (Frozen here, not from the reports ``make
bench`` wrote on another machine: at the same commit, 10 of library_dev's 84 sentences
came out otherwise there.)
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from dialoguestl.dialogue.benchmark import run_benchmarks
from dialoguestl.domain import load_benchmark

ROOT = Path(__file__).resolve().parent
GOLDEN = ROOT / "golden" / "development.json"
RESULTS = ROOT / "results" / "golden.json"
KEPT = ("predicted", "correct", "exchanges", "error")  # what a sentence's outcome is (its seconds aside)
JOBS = 2


def development_sets() -> list[Path]:
    return sorted(path for path in ROOT.glob("*.json") if "heldout" not in path.stem)


def outcome(row: dict) -> dict:
    return {"task": row["task"], "sentence": row["sentence"], **{key: row[key] for key in KEPT}}


def run() -> tuple[list[Path], list[dict], float]:
    """Every development set run afresh on two workers: the sets, their reports, the seconds."""
    paths = development_sets()
    start = time.perf_counter()
    reports = run_benchmarks([load_benchmark(path) for path in paths], JOBS)
    return paths, reports, time.perf_counter() - start


def freeze() -> None:
    paths, reports, _ = run()
    sets = {path.name: [outcome(row) for row in report["sentences"]] for path, report in zip(paths, reports)}
    GOLDEN.parent.mkdir(exist_ok=True)
    # one sentence a line: a change shows in a diff as that sentence's line
    lines = ['{"format": "dialoguestl-golden/1", "sets": {']
    for n, (name, rows) in enumerate(sets.items()):
        lines.append(f" {json.dumps(name)}: [")
        lines += [f"  {json.dumps(row)}" + ("," if i < len(rows) - 1 else "") for i, row in enumerate(rows)]
        lines.append(" ]" + ("," if n < len(sets) - 1 else ""))
    GOLDEN.write_text("\n".join(lines) + "\n}}\n")
    print(f"froze {sum(map(len, sets.values())):,} sentences of {len(sets)} sets in {GOLDEN}")


def check() -> int:
    golden = json.loads(GOLDEN.read_text())["sets"]
    paths, reports, seconds = run()
    changed, missing = [], []
    for path, report in zip(paths, reports):
        frozen = {(row["task"], row["sentence"]): row for row in golden.get(path.name, [])}
        for row in map(outcome, report["sentences"]):
            before = frozen.get((row["task"], row["sentence"]))
            if before is None:
                missing.append({"set": path.name, **row})
            elif before != row:
                changed.append({"set": path.name, "task": row["task"], "sentence": row["sentence"],
                                "before": {k: before[k] for k in KEPT}, "now": {k: row[k] for k in KEPT}})
    sentences = sum(len(report["sentences"]) for report in reports)
    result = {"benchmark": "golden", "command": "python benchmarks/golden.py", "sets": len(paths),
              "sentences": sentences, "changed": changed, "not_frozen": missing,
              "seconds": round(seconds, 1)}
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    for change in changed:
        before, now = change["before"], change["now"]
        print(f"{change['set']} {change['task']}: {change['sentence']!r}\n    was {before['predicted']} "
              f"({'right' if before['correct'] else 'wrong'}), now {now['predicted']} "
              f"({'right' if now['correct'] else 'wrong'})")
    print(f"{sentences:,} development sentences: {len(changed)} changed, {len(missing)} not in the golden file "
          f"({result['seconds']:.0f} s); wrote {RESULTS}")
    return 1 if changed or missing else 0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--freeze", action="store_true", help="run the sets and write the golden file")
    if parser.parse_args().freeze:
        freeze()
        return
    sys.exit(check())


if __name__ == "__main__":
    main()
