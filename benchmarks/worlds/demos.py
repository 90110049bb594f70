"""A world's sentence file (as the helpers wrote it) -> a bench file with the planner's
demonstrations:

- the shortest plan for the target;
- for a choice ("A or B, then C"), one plan through each alternative;
- for "in any order", the other order too;
- for a constraint alone, a walk to some room that keeps it (a wait where none does) and,
  as a negative, a walk that breaks it;
- each positive cut to where it first satisfies the target (a prefix is a negative).

    python benchmarks/worlds/demos.py benchmarks/worlds/cleanup_dev_sentences.json benchmarks/cleanup_dev.json
"""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

from dialoguestl.domain import load_domain
from dialoguestl.domain.benchmark import is_invariant
from dialoguestl.rl.planner import plan
from dialoguestl.stl import atoms, finite_reading, parse, satisfies

ATOM = r"\w+\([^()]*\)"  # an atom with its arguments: robotIn(blue), itemIn(meds, ward)
CHOICE = re.compile(rf"\(({ATOM}) \| ({ATOM})\)")
EVENTUALLY = re.compile(rf"F\[0,inf\]\(({ATOM})\)")


def demonstrations(world, target: str, settings: dict, kind: str) -> tuple[list, list]:
    def walk(text: str) -> list[str]:
        return list(plan(world, parse(text), settings).actions)

    positives, negatives = [], []
    if not world.untimed and "F[" not in target and "U[" not in target:  # a timed constraint alone:
        kept = plan(world, parse(target), settings).actions  # kept for its time (waiting it out, if it holds:
        positives.append(list(kept) or [world.idle_action] * _longest_bound(target))  # as a person shows it)
        negatives.append(walk(f"!({target})"))  # and the shortest way to break it
        return positives, negatives
    if "F[" not in target and "U[" not in target:  # a constraint alone
        for room in world.settings["room"]:
            if room != settings.get("room") and (kept := plan(world, parse(f"F[0,inf](robotIn({room})) & {target}"),
                                                              settings).actions):
                positives.append(list(kept))
                break
        positives = positives or [[world.idle_action]]
        negatives.append(walk(f"!({target})"))  # (the shortest way to break it: "never A" by reaching A)
        return positives, negatives
    positives.append(walk(target))
    for choice in CHOICE.finditer(target):
        for side in choice.groups():
            positives.append(walk(target.replace(choice.group(0), side)))
    goals = EVENTUALLY.findall(target)
    if kind == "any order" and len(goals) >= 2:
        positives.append(walk(f"F[0,inf]({goals[1]} & F[0,inf]({goals[0]})) & {target}"))
    formula = parse(target)

    reading = finite_reading(formula)  # (as `dialoguestl check` reads a demonstration: a later "for k s" lasts)

    def shortest(demo: list[str]) -> list[str]:
        for k in range(1, len(demo) + 1):
            if satisfies(reading, world.signals(world.replay(demo[:k], settings), formula)):
                return demo[:k]
        return demo

    if not is_invariant(formula):
        positives = [shortest(demo) for demo in positives]
    return [demo for n, demo in enumerate(positives) if demo and demo not in positives[:n]], negatives


def _longest_bound(target: str) -> int:
    return max((int(hi) for hi in re.findall(r"\[0,(\d+)\]", target)), default=1)


def main(source: str, destination: str) -> None:
    data = json.load(open(source))
    world = load_domain(data["world"], Path(destination).resolve().parent)  # (a world file: beside the bench file)
    tasks = []
    for task in data["tasks"]:
        positives, negatives = demonstrations(world, task["target"], task["world"], task["type"])
        tasks.append({"id": task["id"], "type": task["type"], "world": task["world"], "target": task["target"],
                      "demos": {"positive": positives, "negative": negatives}, "sentences": task["sentences"]})
    with open(destination, "w") as file:
        json.dump({"world": data["world"], "tasks": tasks}, file, indent=1, ensure_ascii=False)
    print(f"{len(tasks)} tasks, {sum(len(t['sentences']) for t in tasks)} sentences -> {destination}")


if __name__ == "__main__":
    main(*sys.argv[1:3])
