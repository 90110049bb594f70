"""Training smoke runs of a few seconds; heavy training lives in benchmarks/rl.py."""

from stable_baselines3.common.callbacks import BaseCallback

from dialoguestl.domain import load_domain
from dialoguestl.rl import evaluate, make_env, train_dqn, train_tabular
from dialoguestl.rl.train import greedy_policy
from dialoguestl.stl import parse

FIRE = parse("F[0,5](fireOff)")


def test_dqn_trains_and_records_a_curve():
    world = load_domain("paper")
    training = train_dqn(world, FIRE, steps=1_200, seed=0, eval_every=20)
    assert training.steps >= 1_200 and training.curve.done_episodes > 20
    assert training.curve.points and all(0 <= s <= 1 for _, s, _ in training.curve.points)
    env = make_env(world, FIRE)
    result = evaluate(greedy_policy(training.model, env), env)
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


def test_an_invariants_greedy_policy_takes_no_useless_action():
    """Nothing needs doing for G(!robotAtWall) from the start: every action of the greedy
    policy either changes the world or is the idle one, never one the world refuses or
    that leaves it as it is (say, switching on a lamp that is not there)."""
    world = load_domain("paper")
    invariant = parse("G[0,200](!robotAtWall)")
    training = train_dqn(world, invariant, steps=1_500, seed=0)
    env = make_env(world, invariant)
    result = evaluate(greedy_policy(training.model, env), env)
    assert result.success_rate == 1.0
    for action, before, after in zip(result.actions, result.trace, result.trace[1:]):
        assert action == world.idle_action or after != before, action


def test_dqn_learns_an_untimed_task_in_a_world_file():
    """An untimed task's episode is as long as the world is wide, not the safety cap, so
    a few thousand steps teach the way to the red room through the blue one."""
    world = load_domain("cleanup")
    task = parse("F[0,inf](robotIn(blue) & F[0,inf](robotIn(red)))")
    env = make_env(world, task)
    assert env.unwrapped.horizon == world.reach_steps() * 3
    training = train_dqn(world, task, steps=4_000, seed=0, stop_length=4)
    result = evaluate(greedy_policy(training.model, env), env)
    assert result.success_rate == 1.0 and len(result.actions) == 4


def test_a_no_limit_task_in_the_paper_world_trains_to_the_planners_optimum():
    """"No limit" gives F[0,inf] in a timed world: its episode is as long as the grid is
    wide (not the 2,000-step safety cap), so DQN finds the planner's 7 steps at once."""
    from dialoguestl.rl.planner import plan

    world = load_domain("paper")
    task = parse("F[0,inf](itemOnRobot(purpleCube))")
    env = make_env(world, task)
    assert env.unwrapped.horizon == world.reach_steps() * 2 < 100
    optimum = plan(world, task)
    training = train_dqn(world, task, steps=5_000, seed=0, stop_length=len(optimum.actions))
    result = evaluate(greedy_policy(training.model, env), env)
    assert result.success_rate == 1.0 and result.done_at == len(optimum.actions) == 7


def test_dqn_learns_to_carry_an_item_to_a_room():
    """Where an item lies is a signal like the others (minus the actions to carry it there),
    so DQN learns the planner's fetch-and-deliver: to the mug, pick it up, to the office, drop."""
    from dialoguestl.domain.world.world import read_world
    from dialoguestl.rl.planner import plan
    from tests.domain.test_world_files import DEPOT

    world = read_world(DEPOT, "depot")
    task = parse("F[0,inf](itemIn(mug, office))")
    optimum = plan(world, task).actions
    training = train_dqn(world, task, steps=6_000, seed=0, stop_length=len(optimum))
    env = make_env(world, task)
    result = evaluate(greedy_policy(training.model, env), env)
    assert result.success_rate == 1.0 and tuple(result.actions) == optimum


def test_an_untimed_sequence_as_long_as_the_drone_world_is_wide_trains_to_the_optimum():
    """Three landmarks on three floors, 29 actions: the untimed task's default reward counts
    the actions (``steps``), shaped by the planner's bound, so DQN learns the planner's 29;
    with the discounted +1 of the shaped flag reward it found no satisfying policy at all."""
    from dialoguestl.rl import default_reward
    from dialoguestl.rl.planner import plan

    world = load_domain("drone")
    task = parse("F[0,inf](robotAtLandmark(1) & F[0,inf](robotAtLandmark(2) & F[0,inf](robotAtLandmark(3))))")
    assert default_reward(task) == "steps" and default_reward(parse("F[0,40](robotAtLandmark(1))")) == "shaped"
    optimum = plan(world, task).actions
    training = train_dqn(world, task, steps=12_000, seed=0, stop_length=len(optimum))
    env = make_env(world, task)
    result = evaluate(greedy_policy(training.model, env), env)
    assert result.success_rate == 1.0 and result.done_at == len(optimum) == 29
