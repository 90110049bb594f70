"""Crowd-written commands (``{"sentence", "target"}`` rows, as in ``shared/crowd/``) -> a
sentence file of tasks, one per distinct target, in the shape the helpers' files have, for
``benchmarks/worlds/demos.py`` to add the planner's demonstrations:

    python benchmarks/crowd/group.py ../shared/crowd/cleanup_dev.json cleanup benchmarks/crowd/cleanup_dev_sentences.json
    python benchmarks/worlds/demos.py benchmarks/crowd/cleanup_dev_sentences.json benchmarks/cleanup_crowd_dev.json

Every sentence is kept as typed, duplicates too (several people typed the same words).
"""

from __future__ import annotations

import json
import sys

from dialoguestl.stl import And, Always, Eventually, Or, parse


def shape(target) -> str:
    """A label for reports only (nothing that solves a task reads it)."""
    if isinstance(target, And):
        return "goal and constraint" if any(isinstance(part, Always) for part in target.args) else "any order"
    if isinstance(target, Eventually) and isinstance(target.arg, And):
        first = target.arg.args[0]
        return "choice then goal" if isinstance(first, Or) else "sequence"
    return "go to"


def main(source: str, world: str, destination: str) -> None:
    rows = json.load(open(source))
    tasks: dict[str, dict] = {}
    for row in rows:
        target = parse(row["target"])
        key = str(target)
        if key not in tasks:
            tasks[key] = {"id": f"crowd_{len(tasks) + 1}", "type": shape(target), "world": {}, "target": key,
                          "sentences": []}
        tasks[key]["sentences"].append(row["sentence"])
    with open(destination, "w") as file:
        json.dump({"world": world, "source": "Lang2LTL's cleaned release of Gopalan et al. (RSS 2018), MIT License "
                                             "(LICENSE-Lang2LTL.txt beside this file); the development half",
                   "tasks": list(tasks.values())}, file, indent=1, ensure_ascii=False)
    print(f"{len(tasks)} tasks, {len(rows)} sentences -> {destination}")


if __name__ == "__main__":
    main(*sys.argv[1:4])
