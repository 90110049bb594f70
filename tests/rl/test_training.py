"""Training smoke runs of a few seconds; heavy training lives in benchmarks/rl.py."""

from stable_baselines3.common.callbacks import BaseCallback

from dialoguestl.domain import load_domain
from dialoguestl.rl import evaluate, make_env, train_dqn, train_tabular
from dialoguestl.stl import parse

FIRE = parse("F[0,5](fireOff)")


def test_dqn_trains_and_records_a_curve():
    world = load_domain("paper")
    training = train_dqn(world, FIRE, steps=1_200, seed=0, eval_every=20)
    assert training.steps >= 1_200 and training.curve.done_episodes > 20
    assert training.curve.points and all(0 <= s <= 1 for _, s, _ in training.curve.points)
    env = make_env(world, FIRE)
    result = evaluate(lambda obs: training.model.predict(obs, deterministic=True)[0], env)
    assert result.episodes == 1 and len(result.actions) <= 5


def test_exploration_tries_only_actions_that_do_something():
    world = load_domain("paper")
    tried = []

    class Record(BaseCallback):
        def _on_step(self) -> bool:
            tried.append(self.locals["infos"][0]["invalid"])
            return True

    train_dqn(world, FIRE, steps=400, seed=0, callback=Record())  # all 400 in the random warm-up
    assert len(tried) == 400 and not any(tried)


def test_tabular_baseline_learns_a_tiny_formula():
    world = load_domain("paper")
    policy, env = train_tabular(world, FIRE, episodes=400, seed=0)
    result = evaluate(policy, env)
    assert result.success_rate == 1.0 and result.actions[-1] == "fireOff" and len(result.actions) <= 5
