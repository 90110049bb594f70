"""What each pass of the language layer still earns (issue 24: the rules a general
mechanism made redundant should go).

For each pass of ``split``, ``ground`` and ``relate``, and each phrasing rewrite of
``normalize``: the development sentences it changes the reading of (as
``benchmarks/passes.py`` finds them, under :func:`dialoguestl.nl.trace.tracing`) are run
again through the whole benchmark (the dialogue with the oracle, the demonstrations, the
synthesis) with that pass switched off, and compared with the golden file
(``benchmarks/golden/development.json``): how many sentences the pass makes right that would
be wrong without it, how many it makes wrong, and how many would ask more or fewer questions. A pass
whose sentences all come out the same without it is one the rest of the layer (the scorer's
readings, the other passes) now covers.

``python benchmarks/ablation.py`` (every pass that changes at most ``--most`` sentences;
about 10 minutes) or ``python benchmarks/ablation.py NAME...`` (those passes). Writes
``benchmarks/results/ablation.json`` and the table ``benchmarks/results/ablation.md``. A
pass is switched off in this process only, by standing a do-nothing function in for it
(one that hands back what it was given); nothing in the product changes.
"""

from __future__ import annotations

import argparse
import importlib
import json
import re
import time
from collections import defaultdict
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import replace
from pathlib import Path

from dialoguestl.dialogue.benchmark import run_benchmark
from dialoguestl.domain import load_benchmark
from dialoguestl.nl.normalize import PHRASING_NAMES
from dialoguestl.nl.trace import tracing
from golden import GOLDEN, KEPT, development_sets, outcome

# (the modules, not the functions of the same names the package exports)
normalize, split, understand = (importlib.import_module(f"dialoguestl.nl.{name}")
                                for name in ("normalize", "split", "understand"))
ROOT = Path(__file__).resolve().parent
RESULTS = ROOT / "results" / "ablation.json"
TABLE = ROOT / "results" / "ablation.md"

# What a pass hands back when it is switched off, by its arguments: most change the clauses
# in place and return nothing; these return some of what they were given.
_SPLIT_RETURNS = {"_about_the_clause_before": lambda doc, clauses, times, adverbs, vocabulary: (times, adverbs),
                  "_set_aside_checks": lambda doc, clauses, times: times,
                  "_for_each_consequence": lambda doc, clauses, times, vocabulary: times,
                  "_always_of_the_order": lambda clauses, adverbs: adverbs}
_RELATE = {"not_until": lambda kept, connectives, before, opposite=None: (kept, connectives, set()),
           "only_after": lambda kept, connectives, before: connectives,
           "unless": lambda kept, connectives, condition: (kept, connectives),
           "parallel_conditions": lambda kept, connectives, opposite: kept,
           "either_way": lambda kept, connectives, opposite, conjunction: connectives}
_GROUND_METHODS = ("settle_pronouns", "places_said_alone", "locate", "there_a_thing", "mark_approaches",
                   "mark_headers")
_NEVER = re.compile(r"(?!)")


@contextmanager
def switched_off(stage: str, name: str) -> Iterator[None]:
    """The pass ``name`` of ``stage`` (as the trace names it) does nothing while the block runs."""
    if stage == "normalize":
        index = PHRASING_NAMES.index(name)
        target, attribute = normalize, "_PHRASINGS"
        old = normalize._PHRASINGS
        stand_in = [*old[:index], (_NEVER, ""), *old[index + 1 :]]
    elif stage == "split":
        target, attribute = split, f"_{name}"
        stand_in = _SPLIT_RETURNS.get(attribute, lambda *args, **kwargs: None)
    elif stage == "ground" and name in _GROUND_METHODS:
        target, attribute = understand.DomainLanguage, f"_{name}"
        stand_in = lambda *args, **kwargs: None  # noqa: E731 (a method: its self among the args)
    elif stage == "ground" and name == "restated_tasks":
        target, attribute = understand, "_restated_tasks"
        stand_in = lambda doc, raw, rankings, vocabulary: raw  # noqa: E731
    elif stage == "ground" and name == "which_one":
        target, attribute = understand.DomainLanguage, "_which_one"
        stand_in = lambda self, text, locator: text  # noqa: E731
    elif stage == "relate" and name in _RELATE:
        target, attribute = understand, f"_{name}"
        stand_in = _RELATE[name]
    else:
        raise SystemExit(f"ablation: no way to switch off the {stage} pass {name!r}")
    old = getattr(target, attribute)
    setattr(target, attribute, stand_in)
    try:
        yield
    finally:
        setattr(target, attribute, old)


def can_switch_off(stage: str, name: str) -> bool:
    return (stage == "normalize" and name in PHRASING_NAMES
            or stage == "split" and name != "assemble" and hasattr(split, f"_{name}")
            or stage == "ground" and name in (*_GROUND_METHODS, "restated_tasks", "which_one")
            or stage == "relate" and name in _RELATE)


def firing(frozen) -> dict[tuple[str, str], list[tuple[Path, str, str]]]:
    """For each pass, the development sentences it changes the reading of: (set, task, sentence)."""
    fired: dict[tuple[str, str], list[tuple[Path, str, str]]] = defaultdict(list)
    for path in development_sets():
        if path.name not in frozen:  # (a set the golden file does not hold yet: nothing to compare with)
            continue
        benchmark = load_benchmark(path)
        language = understand.language_for(benchmark.domain)
        for task in benchmark.tasks:
            for sentence in task.sentences:
                with tracing() as steps:
                    language.understand(sentence)
                for key in dict.fromkeys((step.stage, step.name) for step in steps):
                    fired[key].append((path, task.id, sentence))
    return fired


def rerun(sentences: list[tuple[Path, str, str]]) -> list[tuple[str, dict]]:
    """The sentences through the whole benchmark, in this process: (set name, outcome)."""
    by_set: dict[Path, dict[str, list[str]]] = defaultdict(lambda: defaultdict(list))
    for path, task, sentence in sentences:
        by_set[path][task].append(sentence)
    rows = []
    for path, tasks in by_set.items():
        benchmark = load_benchmark(path)
        chosen = tuple(replace(task, sentences=tuple(tasks[task.id])) for task in benchmark.tasks if task.id in tasks)
        report = run_benchmark(replace(benchmark, tasks=chosen))
        rows += [(path.name, outcome(row)) for row in report["sentences"]]
    return rows


def compare(rows: list[tuple[str, dict]], golden: dict) -> dict:
    counts = {"sentences": len(rows), "lost": 0, "gained": 0, "asks_more": 0, "asks_fewer": 0, "other_formula": 0}
    lost = []
    for name, row in rows:
        before = golden[name][(row["task"], row["sentence"])]
        if before["correct"] and not row["correct"]:
            counts["lost"] += 1
            lost.append(f"{name} {row['task']}: {row['sentence']}")
        elif row["correct"] and not before["correct"]:
            counts["gained"] += 1
        elif row["predicted"] != before["predicted"]:
            counts["other_formula"] += 1
        asked, asked_before = len(row["exchanges"] or []), len(before["exchanges"] or [])
        if row["correct"] == before["correct"] and asked != asked_before:
            counts["asks_more" if asked > asked_before else "asks_fewer"] += 1
    return {**counts, "lost_examples": lost[:5]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("names", nargs="*", help="passes to switch off, as the trace names them (default: all)")
    parser.add_argument("--most", type=int, default=150,
                        help="without names: only passes that change at most this many sentences")
    args = parser.parse_args()
    start = time.perf_counter()
    golden = {name: {(row["task"], row["sentence"]): {key: row[key] for key in KEPT} for row in rows}
              for name, rows in json.loads(GOLDEN.read_text())["sets"].items()}
    fired = firing(golden)
    chosen = [key for key in fired if can_switch_off(*key)
              and (key[1] in args.names if args.names else len(fired[key]) <= args.most)]
    passes = []
    for stage, name in sorted(chosen, key=lambda key: len(fired[key])):
        with switched_off(stage, name):
            result = compare(rerun(fired[(stage, name)]), golden)
        passes.append({"stage": stage, "pass": name, **result})
        print(f"{stage:<10} {name[:60]:<60} {result['sentences']:>4} sentences: {result['lost']} lost, "
              f"{result['gained']} gained, {result['asks_more']} ask more, {result['asks_fewer']} fewer", flush=True)
    result = {"benchmark": "ablation", "command": "python benchmarks/ablation.py", "passes": passes,
              "seconds": round(time.perf_counter() - start, 1)}
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    lines = ["Each pass switched off alone, on the development sentences it changes the reading of "
             "(`python benchmarks/ablation.py`); lost: right with it, wrong without.", "",
             "| stage | pass | sentences | lost | gained | ask more | ask fewer |", "|---|---|---|---|---|---|---|"]
    lines += [f"| {p['stage']} | `{p['pass']}` | {p['sentences']} | {p['lost']} | {p['gained']} | {p['asks_more']} | {p['asks_fewer']} |"
              for p in passes]
    TABLE.write_text("\n".join(lines) + "\n")
    print(f"{len(passes)} passes in {result['seconds']:.0f} s; wrote {RESULTS} and {TABLE}")


if __name__ == "__main__":
    main()
