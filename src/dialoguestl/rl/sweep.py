"""A sweep of policies (``dialoguestl sweep SPEC.json``): targets x worlds x seeds, each
trained as ``dialoguestl policy`` trains it (the planner's optimum first, DQN until its
greedy policy is as short), on the worker processes of :mod:`dialoguestl.workers`.

A spec file::

    {"format": "dialoguestl-sweep/1",
     "targets": [{"formula": "F[0,inf](robotIn(yellow))", "world": "cleanup"},
                 {"formula": "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))",
                  "world": "paper", "state": {"lamp": "off"}},
                 {"formula": "F[0,inf](robotAtLandmark(1))"}],
     "worlds": ["drone", "big.json"],
     "seeds": [0, 1, 2],
     "steps": 30000, "reward": null, "plan_seconds": 60}

A target without a world is trained in each of ``worlds`` (a built-in name or a world
file, relative to the spec's folder); a target may have a ``"name"`` for the tables;
``steps``, ``reward`` (null: the default for the
task) and ``plan_seconds`` are ``policy``'s options. Every run's row (satisfied, done
after how many actions, the planner's optimum, episodes, seconds, or its error) is written
to the results file as it arrives, so a sweep stopped (Ctrl-C, a crash) and started again
runs only what is not yet done.
"""

from __future__ import annotations

import json
import os
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

from dialoguestl.domain import Domain, load_domain
from dialoguestl.domain.files import read_json
from dialoguestl.domain.registry import BUILT_IN
from dialoguestl.rl import REWARD_NAMES
from dialoguestl.stl import ParseError, parse
from dialoguestl.workers import Failed, spread

FORMAT = "dialoguestl-sweep/1"
OPTIONS = {"steps": 30_000, "reward": None, "plan_seconds": 60}
TARGET_FIELDS = {"formula", "world", "state", "name"}


class SweepError(ValueError):
    """A spec file that cannot be swept, with the field that is wrong."""


@dataclass(frozen=True)
class Run:
    """One training run of a sweep: what identifies it in the results."""

    world: str
    formula: str
    state: tuple[tuple[str, str], ...]
    name: str | None
    seed: int
    steps: int
    reward: str | None
    plan_seconds: int

    def key(self) -> dict:
        return {**asdict(self), "state": dict(self.state)}

    def identity(self) -> str:
        return _identity(self.key())


def _identity(key: dict) -> str:
    """A run's key as text: how a row in the results is matched to its run."""
    return json.dumps(key, sort_keys=True)


def read_spec(path: str | Path) -> list[Run]:
    """The runs of a spec file, every target checked against its world first."""
    path = Path(path)
    spec = read_json(path, "sweep spec", SweepError)
    where = path.name
    if not isinstance(spec, dict) or spec.get("format") != FORMAT:
        raise SweepError(f"{where}: expected an object with \"format\": \"{FORMAT}\"")
    unknown = sorted(set(spec) - {"format", "targets", "worlds", "seeds", *OPTIONS})
    if unknown:
        raise SweepError(f"{where}: unknown field {unknown[0]!r} (expected targets, worlds, seeds, {', '.join(OPTIONS)})")
    options = {**OPTIONS, **{k: spec[k] for k in OPTIONS if k in spec}}
    for name in ("steps", "plan_seconds"):
        if not isinstance(options[name], int) or isinstance(options[name], bool) or options[name] < 1:
            raise SweepError(f"{where}: {name} must be a whole number of at least 1, not {options[name]!r}")
    if options["reward"] is not None and options["reward"] not in REWARD_NAMES:
        raise SweepError(f"{where}: reward must be null or one of {', '.join(REWARD_NAMES)}, not {options['reward']!r}")
    seeds = spec.get("seeds", [0])
    if not isinstance(seeds, list) or not seeds or not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0
                                                          for s in seeds):
        raise SweepError(f"{where}: seeds must be a list of whole numbers, e.g. [0, 1, 2]")
    worlds = spec.get("worlds", [])
    if not isinstance(worlds, list) or not all(isinstance(w, str) for w in worlds):
        raise SweepError(f"{where}: worlds must be a list of built-in world names or world files")
    targets = spec.get("targets")
    if not isinstance(targets, list) or not targets:
        raise SweepError(f"{where}: targets must be a non-empty list of {{\"formula\": ..., \"world\": ...}}")
    runs = []
    domains: dict[str, object] = {}
    for n, target in enumerate(targets):
        at = f"{where}: targets[{n}]"
        if not isinstance(target, dict) or not isinstance(target.get("formula"), str):
            raise SweepError(f"{at}: expected an object with a \"formula\"")
        if set(target) - TARGET_FIELDS:
            raise SweepError(f"{at}: unknown field {sorted(set(target) - TARGET_FIELDS)[0]!r}")
        name = target.get("name")
        if name is not None and not (isinstance(name, str) and name.strip()):
            raise SweepError(f"{at}.name: expected a non-empty string")
        state = target.get("state", {})
        if not isinstance(state, dict) or not all(isinstance(v, str) for v in state.values()):
            raise SweepError(f"{at}.state: expected an object of initial-state settings to values")
        try:
            formula = parse(target["formula"])
        except ParseError as error:
            raise SweepError(f"{at}.formula: {error}") from None
        for world in [target["world"]] if "world" in target else worlds:
            if not isinstance(world, str):
                raise SweepError(f"{at}.world: expected a built-in world name or a world file")
            if world not in domains:
                try:
                    domains[world] = load_domain(world, path.parent)
                except Exception as error:  # (a world file's own error, one line, with the target it came from)
                    raise SweepError(f"{at}: world {world!r}: {error}") from None
            try:
                domains[world].signals([domains[world].initial_state(state)], formula)
            except Exception as error:
                raise SweepError(f"{at}: {target['formula']} in {world}: {error}") from None
            located = world if world in BUILT_IN else str((path.parent / world).resolve())
            runs += [Run(located, str(formula), tuple(sorted(state.items())), name, seed, options["steps"], options["reward"],
                         options["plan_seconds"]) for seed in seeds]
        if "world" not in target and not worlds:
            raise SweepError(f"{at}: no world (give the target a \"world\" or the spec \"worlds\")")
    return runs


def train_run(worlds: dict[str, Domain], run: Run) -> dict:
    """One run, as ``dialoguestl policy`` trains it, in its world (of ``worlds``, by its
    name): its row of the results."""
    from dialoguestl.rl.train import learn_policy

    start = time.perf_counter()
    learned = learn_policy(worlds[run.world], parse(run.formula), dict(run.state), steps=run.steps, seed=run.seed,
                           reward=run.reward, plan_seconds=run.plan_seconds)
    greedy, actions = learned.greedy, learned.optimum.actions
    optimum = None if actions is None else len(actions)
    satisfied = greedy.success_rate == 1.0
    return {"satisfied": satisfied, "done_after": greedy.done_at, "optimum": optimum,
            "optimal": satisfied and optimum is not None and greedy.done_at == optimum,
            "episodes": learned.training.curve.done_episodes,
            "first_perfect_episode": learned.training.curve.first_perfect, "steps_trained": learned.training.steps,
            "training_seconds": round(learned.training.seconds, 1), "seconds": round(time.perf_counter() - start, 1),
            "error": None}


def sweep(runs: list[Run], results: Path, jobs: int | None, progress: Callable[[int, int], None] | None = None,
          job: Callable = train_run, cluster: str | None = None) -> list[dict]:
    """Every run not yet in ``results`` (a run whose row has an error is run again), on
    ``jobs`` workers (on a Ray ``cluster`` if one is named; each is sent the worlds it
    trains in, so the cluster needs none of this machine's files); each row is written to ``results`` (JSON) and beside it as a Markdown
    table (``.md``) as it arrives. Returns the rows of all the runs, in the spec's order."""
    kept = {}
    if results.exists():
        try:
            earlier = json.loads(results.read_text())["rows"]
            kept = {_identity(r["run"]): r for r in earlier if r.get("error") is None}
        except (ValueError, KeyError, TypeError):
            raise SweepError(f"{results}: not the results of a sweep (move it away to start afresh)") from None
    rows = {run.identity(): kept.get(run.identity()) for run in runs}
    todo = [run for run in runs if rows[run.identity()] is None]

    def arrived(i: int, outcome) -> None:
        run = todo[i]
        row = {"error": outcome.error} if isinstance(outcome, Failed) else outcome
        rows[run.identity()] = {"run": run.key(), **row}
        _write(results, [r for r in rows.values() if r is not None])
        if progress is not None:
            progress(sum(r is not None for r in rows.values()), len(rows))

    if todo:
        worlds = {run.world: load_domain(run.world) for run in todo}
        spread(job, todo, jobs, finished=arrived, shared=worlds, cluster=cluster)
    done = [r for r in rows.values() if r is not None]
    _write(results, done)
    return done


def _write(results: Path, rows: list[dict]) -> None:
    """The results file and its table, each replaced whole (never half written)."""
    for target, text in ((results, json.dumps({"format": FORMAT, "rows": rows}, indent=2) + "\n"),
                         (results.with_suffix(".md"), markdown(rows))):
        partial = target.with_name(target.name + ".part")
        partial.write_text(text)
        os.replace(partial, target)


def markdown(rows: list[dict]) -> str:
    """One line per run: the world, the formula, the seed, and what came of it."""
    lines = ["| world | formula | seed | satisfied | done after (optimum) | episodes | seconds |",
             "|---|---|---|---|---|---|---|"]
    for row in rows:
        run = row["run"]
        world = run["world"] if run["world"] in BUILT_IN else Path(run["world"]).stem
        formula = "`" + run["formula"].replace("|", "\\|") + "`"
        if run.get("name"):
            formula = f"{run['name']}: {formula}"
        if row.get("error"):
            lines.append(f"| {world} | {formula} | {run['seed']} | error: {row['error']} | | | |")
            continue
        optimum = "unknown" if row["optimum"] is None else row["optimum"]
        lines.append(f"| {world} | {formula} | {run['seed']} | {'yes' if row['satisfied'] else 'no'} | "
                     f"{row['done_after']} ({optimum}) | {row['episodes']:,} | {row['seconds']} |")
    return "\n".join(lines) + "\n"


__all__ = ["FORMAT", "Run", "SweepError", "markdown", "read_spec", "sweep", "train_run"]
