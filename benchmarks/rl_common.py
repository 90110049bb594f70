"""What the two reinforcement-learning benchmarks share: the target formulas (the 17
tasks', the paper's running example and one of each new task shape, with their
initial-state overrides) and one training run measured against the exact planner."""

from __future__ import annotations

from pathlib import Path

TASKS = Path(__file__).resolve().parent / "paper" / "tasks.json"
RUNNING = "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"
# One target of each task shape beyond the paper's 17 (README, "Say any task"), with its start.
SHAPES = {
    "sequence of three": ("F[0,40](lampOn & F[0,40](doorOpen & F[0,40](chargerPlugged)))", {"lamp": "off"}),
    "do A but never B": ("F[0,20](itemOnRobot(purpleCube)) & G[0,20](!robotAtWater)", {}),
    "never A and never B": ("G[0,30](!robotAtWater & !robotAtWall)", {}),
    "do A and keep it so": ("F[0,20](G[0,4](robotSittingOnChair))", {}),
    "keep A until B": ("doorClosed U[0,15] itemOnRobot(key)", {}),
    "don't A until B": ("!robotAtWater U[0,10] fireOff", {}),
    "one of three": ("F[0,15](lampOn | fireOff | doorOpen)", {"lamp": "off"}),
    "both in any order": ("F[0,20](itemOnRobot(key)) & F[0,20](doorOpen)", {}),
    "never A while B": ("G[0,30](fireOn -> !itemOnRobot(key))", {}),
    "go to a place, then": ("F[0,25](robotAt(0,1) & F[0,25](itemOnRobot(purpleCube)))", {}),
    "bring X to P": ("F[0,20](itemAt(key,0,1))", {}),
}


def targets():
    """The paper world and ``{name: (formula, overrides)}``, the running example first."""
    from dialoguestl.domain import load_benchmark
    from dialoguestl.stl import parse

    benchmark = load_benchmark(TASKS)
    found = {"running example": (parse(RUNNING), {"lamp": "off"})}
    found.update({task.id: (task.target, task.overrides) for task in benchmark.tasks})
    found.update({name: (parse(text), overrides) for name, (text, overrides) in SHAPES.items()})
    return benchmark.domain, found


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
