"""Atom classifier accuracy on held-out phrases, and its training time.

Run with ``make bench`` (or ``python benchmarks/nl_accuracy.py``). The test phrases in
``benchmarks/data/paper_phrases_test.json`` were written apart from the training phrases
and are never trained on. Writes ``benchmarks/results/nl_accuracy.json``. Goals: top-1 at
least 95% (the paper's DIET: 93%), training at most 5 s on 2 cores.
"""

from __future__ import annotations

import json
import time
from pathlib import Path

from dialoguestl.domain import load_domain
from dialoguestl.nl import language_for
from dialoguestl.nl.atoms import AtomPredictor

DATA = Path(__file__).parent / "data" / "paper_phrases_test.json"
RESULTS = Path(__file__).parent / "results" / "nl_accuracy.json"


def main() -> None:
    language = language_for(load_domain("paper"))
    examples = {
        label: [language._prepare(text) for text in texts] for label, texts in language.domain.training_phrases().items()
    }
    language.model.embedder.memory.clear()
    start = time.perf_counter()
    AtomPredictor.fit(examples, language.model.embedder)  # from scratch: embeddings included
    train_seconds = time.perf_counter() - start

    phrases = json.loads(DATA.read_text())["phrases"]
    cases = [(label, text) for label, texts in phrases.items() for text in texts]
    prepared = [language._prepare(text) for _, text in cases]
    rankings = language.predictor.rank(prepared, language.model.embedder.embed(prepared))
    misses = [
        {"phrase": text, "expected": label, "predicted": ranking[0].label, "confidence": round(ranking[0].probability, 3)}
        for (label, text), ranking in zip(cases, rankings)
        if ranking[0].label != label
    ]
    top3 = sum(label in [r.label for r in ranking[:3]] for (label, _), ranking in zip(cases, rankings))
    result = {
        "benchmark": "nl_accuracy",
        "command": "make bench (python benchmarks/nl_accuracy.py)",
        "training_phrases": sum(map(len, examples.values())),
        "training_seconds": train_seconds,
        "test_phrases": len(cases),
        "top1_accuracy": 1 - len(misses) / len(cases),
        "top3_accuracy": top3 / len(cases),
        "misses": misses,
    }
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.write_text(json.dumps(result, indent=2) + "\n")
    print(f"training       {result['training_phrases']} phrases in {train_seconds:.2f} s")
    print(f"held-out top-1 {result['top1_accuracy']:.1%} of {len(cases)} phrases (top-3 {result['top3_accuracy']:.1%})")
    for miss in misses:
        print(f"  miss: {miss['phrase']!r}: {miss['predicted']} ({miss['confidence']}), expected {miss['expected']}")
    print(f"wrote {RESULTS}")


if __name__ == "__main__":
    main()
