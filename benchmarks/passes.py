"""How often each pass of the language layer changes the reading, over every development
sentence (issue 24: the passes a general mechanism should replace, and the ones that fire
so rarely that they fix a sentence and nothing like it).

Every sentence of every development set (``benchmarks/*.json`` but the held-out ones, which
are not for reading) is understood in its world under :func:`dialoguestl.nl.trace.tracing`
(``dialoguestl parse --trace`` shows the same for one sentence); a pass counts for a
sentence when it changed the reading there. Run with ``python benchmarks/passes.py``
(about 2 minutes). Writes ``benchmarks/results/passes.json`` (each pass's count and up to
three sentences it changed) and the table ``benchmarks/results/passes.md``.
"""

from __future__ import annotations

import json
import time
from collections import Counter
from pathlib import Path

from dialoguestl.domain import load_benchmark
from dialoguestl.nl import language_for
from dialoguestl.nl.normalize import PHRASING_NAMES
from dialoguestl.nl.trace import tracing
from golden import development_sets  # (the sets the golden file freezes: every one but the held-out)

ROOT = Path(__file__).resolve().parent
RESULTS = ROOT / "results" / "passes.json"
TABLE = ROOT / "results" / "passes.md"
EXAMPLES = 3
STAGES = ("normalize", "split", "ground", "relate")  # (the order they run in)


def main() -> None:
    start = time.perf_counter()
    counts: Counter = Counter()
    examples: dict[tuple[str, str], list[str]] = {}
    sentences = 0
    for path in development_sets():
        benchmark = load_benchmark(path)
        language = language_for(benchmark.domain)
        for task in benchmark.tasks:
            for sentence in task.sentences:
                sentences += 1
                with tracing() as steps:
                    language.understand(sentence)
                for step in steps:
                    key = (step.stage, step.name)
                    if key not in examples or len(examples[key]) < EXAMPLES and sentence not in examples[key]:
                        examples.setdefault(key, []).append(sentence)
                for key in {(step.stage, step.name) for step in steps}:
                    counts[key] += 1
        print(f"{path.name}: {sentences} sentences so far", flush=True)
    for name in PHRASING_NAMES:  # (the rewrites are data: those that never fire are listed too)
        counts.setdefault(("normalize", name), 0)
        examples.setdefault(("normalize", name), [])
    passes = sorted(counts, key=lambda key: (STAGES.index(key[0]), -counts[key]))
    result = {
        "benchmark": "passes", "command": "python benchmarks/passes.py",
        "sets": [path.name for path in development_sets()], "sentences": sentences,
        "seconds": round(time.perf_counter() - start, 1),
        "passes": [{"stage": stage, "pass": name, "sentences": counts[stage, name],
                    "share": round(counts[stage, name] / sentences, 4), "examples": examples[stage, name]}
                   for stage, name in passes],
    }
    RESULTS.parent.mkdir(exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    lines = [f"{sentences:,} development sentences ({len(result['sets'])} sets); a pass counts where it changed "
             "the reading.", "", "| stage | pass | sentences changed | share |", "|---|---|---|---|"]
    for row in result["passes"]:
        name = row["pass"] if len(row["pass"]) <= 60 else row["pass"][:57] + "..."
        name = name.replace("|", "\\|")
        lines.append(f"| {row['stage']} | `{name}` | {row['sentences']:,} | {row['share']:.1%} |")
    TABLE.write_text("\n".join(lines) + "\n")
    print(f"wrote {RESULTS} and {TABLE} ({result['seconds']:.0f} s)")


if __name__ == "__main__":
    main()
