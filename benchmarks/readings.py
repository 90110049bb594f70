"""The reading scorer's data and its measure.

1. Every development sentence whose world can be lifted (each thing it names stands for
   one atom: the world files' rooms, floors, landmarks, items and devices) is lifted, and the roles and
   links that compose into its task's target are found (``nl.reading.labels``). They are
   written, with where each comes from, to ``src/dialoguestl/nl/data/readings.json``:
   what the shipped scorer trains on. Held-out sets are never read here.
2. The scorer is measured by 5-fold cross-validation (folds by sentence, so that a
   sentence typed twice is never on both sides; and, harder, folds by task): how often
   its best reading is the target, how often the target is among its best three, and how
   well its probabilities are calibrated. Results: ``benchmarks/results/readings.json``.

    python benchmarks/readings.py
"""

from __future__ import annotations

import json
import platform
import time
from collections import defaultdict
from pathlib import Path

from dialoguestl.domain import load_benchmark
from dialoguestl.nl import language_for
from dialoguestl.nl.reading import labels
from dialoguestl.nl.scorer import ReadingScorer, examples
from dialoguestl.stl import canonical, unbounded

HERE = Path(__file__).resolve().parent
DATA = HERE.parent / "src" / "dialoguestl" / "nl" / "data" / "readings.json"
RESULTS = HERE / "results" / "readings.json"
DEVELOPMENT = ["cleanup_dev.json", "drone_dev.json", "cleanup_crowd_dev.json", "cleanup_dev_2.json", "drone_dev_2.json",
               "office_dev.json", "warehouse_dev.json", "bakery_dev.json", "lab_dev.json", "postoffice_dev.json",
               "hotel_dev.json", "small_office_dev.json", "library_dev.json", "drone_dev_3.json",
               "hospital_dev.json", "drone_dev_4.json", "ferry_dev.json", "flats_dev.json", "carehome_dev.json",
               "townhall_dev.json", "theatre_dev.json", "brewery_dev.json", "supermarket_dev.json",
               "datacentre_dev.json"]  # never a held-out set
FOLDS = 5


def labelled():
    """(file, task, sentence, lifted, roles, links, target, domain) of every sentence that can be labelled."""
    rows, skipped = [], defaultdict(int)
    for name in DEVELOPMENT:
        benchmark = load_benchmark(HERE / name)
        language = language_for(benchmark.domain)
        for task in benchmark.tasks:
            for sentence in task.sentences:
                lifted = language.lift(sentence)
                # (a timed target's shape: its times are given to its bounds after the reading)
                found = labels(lifted, unbounded(task.target), benchmark.domain) if lifted is not None else None
                if found is None:
                    skipped[name] += 1
                    continue
                rows.append((name, task.id, sentence, lifted, *found, unbounded(task.target), benchmark.domain))
    return rows, dict(skipped)


def write_data(rows) -> None:
    roles, links = [], []
    for name, task, sentence, lifted, role_labels, link_labels, _, _ in rows:
        source = f"benchmarks/{name}#{task}"
        made_roles, made_links = examples(lifted, role_labels, link_labels)
        roles += [{"text": e.text, "near": e.near, "label": e.label, "source": source} for e in made_roles]
        links += [{"text": e.text, "near": e.near, "label": e.label, "source": source} for e in made_links]
    DATA.write_text(json.dumps({
        "about": "Roles and links of the development sentences, lifted (mentions as X, Y, Z), with their "
                 "sources; written by benchmarks/readings.py, the reading scorer's training data",
        "sources": [f"benchmarks/{name}" for name in DEVELOPMENT],
        "roles": roles, "links": links}, indent=0, ensure_ascii=False) + "\n")


def cross_validate(rows, embedder, fold_of) -> dict:
    top1 = top3 = 0
    calibration = defaultdict(lambda: [0, 0])  # probability decile -> [right, all]
    for fold in range(FOLDS):
        train = [r for r in rows if fold_of(r) != fold]
        test = [r for r in rows if fold_of(r) == fold]
        role_examples, link_examples = [], []
        for _, _, _, lifted, role_labels, link_labels, _, _ in train:
            made_roles, made_links = examples(lifted, role_labels, link_labels)
            role_examples += made_roles
            link_examples += made_links
        scorer = ReadingScorer.fit(role_examples, link_examples, embedder)
        for _, _, _, lifted, _, _, target, domain in test:
            readings = scorer.readings(lifted, domain, embedder)
            right = [canonical(r.formula) == canonical(target) for r in readings]
            top1 += bool(right and right[0])
            top3 += any(right[:3])
            if readings:
                bin_ = min(int(readings[0].probability * 10), 9)
                calibration[bin_][0] += right[0]
                calibration[bin_][1] += 1
    return {"sentences": len(rows), "top1": round(top1 / len(rows), 4), "top3": round(top3 / len(rows), 4),
            "calibration": {f"{b / 10:.1f}-{(b + 1) / 10:.1f}": {"right": r, "of": n, "rate": round(r / n, 3)}
                            for b, (r, n) in sorted(calibration.items())}}


def main() -> None:
    start = time.perf_counter()
    rows, skipped = labelled()
    write_data(rows)
    embedder = language_for(rows[0][-1]).model.embedder
    sentences = sorted({r[2] for r in rows})
    by_sentence = {s: n % FOLDS for n, s in enumerate(sentences)}
    tasks = sorted({(r[0], r[1]) for r in rows})
    by_task = {t: n % FOLDS for n, t in enumerate(tasks)}
    report = {
        "benchmark": "readings", "command": "python benchmarks/readings.py",
        "machine": f"{platform.machine()}, 2 cores", "development_sets": DEVELOPMENT,
        "labelled": len(rows), "not_labelled": skipped,
        "folds_by_sentence": cross_validate(rows, embedder, lambda r: by_sentence[r[2]]),
        "folds_by_task": cross_validate(rows, embedder, lambda r: by_task[(r[0], r[1])]),
    }
    report["seconds"] = round(time.perf_counter() - start, 1)
    RESULTS.write_text(json.dumps(report, indent=2) + "\n")
    for key in ("folds_by_sentence", "folds_by_task"):
        print(f"{key}: top-1 {report[key]['top1']:.1%}, top-3 {report[key]['top3']:.1%} of {report[key]['sentences']}")
    print(f"{len(rows)} labelled, not labelled {skipped}; {report['seconds']} s")


if __name__ == "__main__":
    main()
