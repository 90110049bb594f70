"""What the two reinforcement-learning benchmarks share: the target formulas (the 17
tasks', the paper's running example and one of each new task shape, with their
initial-state overrides: ``sweeps/rl.json``, the sweep spec ``rl.py`` runs) and one
training run measured against the exact planner."""

from __future__ import annotations

from pathlib import Path

SPEC = Path(__file__).resolve().parent / "sweeps" / "rl.json"  # the targets, as dialoguestl sweep takes them
RUNNING = "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"


def targets():
    """The paper world and ``{name: (formula, overrides)}`` of the sweep spec's targets, the
    running example first."""
    import json

    from dialoguestl.domain import load_domain
    from dialoguestl.stl import parse

    spec = json.loads(SPEC.read_text())
    return load_domain("paper"), {target["name"]: (parse(target["formula"]), target.get("state", {}))
                                  for target in spec["targets"]}


def train_run(name: str, seed: int, steps: int, **options):
    """Train DQN on one target with one seed (one torch thread, the default, so that two
    runs share the two cores and a seed repeats), stopping once the greedy policy is as short as
    the planner's optimum; then roll the greedy policy out. ``options`` go to
    ``train_dqn`` (the reward, the exploration). Returns the row, the training and the
    greedy evaluation."""
    from dialoguestl.rl import plan
    from dialoguestl.rl.train import evaluate, greedy_policy, make_env, train_dqn
    domain, found = targets()
    formula, overrides = found[name]
    optimum = plan(domain, formula, overrides).actions
    env = make_env(domain, formula, overrides)
    stop = len(optimum or ())  # the task done as soon as the optimum does it
    training = train_dqn(domain, formula, overrides, steps=steps, seed=seed, stop_length=stop, **options)
    greedy = evaluate(greedy_policy(training.model, env), env)
    row = {
        "task": name, "formula": str(formula), "optimum": None if optimum is None else len(optimum),
        "seed": seed, "success": greedy.success_rate, "robustness": greedy.mean_robustness,
        "length": greedy.done_at, "episode": len(greedy.actions), "first_perfect_episode": training.curve.first_perfect,
        "episodes": training.curve.done_episodes, "seconds": round(training.seconds, 1), "actions": greedy.actions,
    }
    return row, training, greedy
