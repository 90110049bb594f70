from dataclasses import replace

import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

from dialoguestl.domain import load_domain
from dialoguestl.rl import REWARDS, STLEnv, horizon, make_env
from dialoguestl.rl.rewards import distance_to_satisfaction
from dialoguestl.stl import parse, robustness, satisfies

RUNNING = parse("F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))")


@pytest.fixture(scope="module")
def world():
    return load_domain("paper")


def test_check_env_passes(world):
    check_env(STLEnv(world, RUNNING, {"lamp": "off"}), skip_render_check=True)
    check_env(make_env(world, RUNNING, {"lamp": "off"}, "shaped").unwrapped, skip_render_check=True)


def test_horizon():
    assert horizon(RUNNING) == 25
    assert horizon(parse("G[0,1000](!robotAtWall)")) == 1000
    assert horizon(parse("F[0,8](doorOpen U[0,5] itemOnRobot(greenCube))")) == 13


def test_an_episode_ends_when_the_formula_is_decided(world):
    env = STLEnv(world, parse("F[0,5](fireOff)"))
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    for token in ["left", "left"]:
        obs, reward, terminated, truncated, info = env.step(world.actions.index(token))
        assert not terminated and reward == 0.0
    obs, _, terminated, truncated, info = env.step(world.actions.index("fireOff"))
    assert terminated and not truncated
    signals = world.signals(env.trace, env.formula)
    assert info["is_success"] is True and info["robustness"] == float(robustness(env.formula, signals)[0])


def test_the_horizon_ends_an_episode_and_the_verdict_is_the_engines(world):
    env = STLEnv(world, parse("F[0,3](itemOnRobot(purpleCube))"))
    env.reset(seed=0)
    steps = 0
    while True:
        _, _, terminated, truncated, info = env.step(world.actions.index("wait"))
        steps += 1
        if terminated or truncated:
            break
    assert steps == 3 and terminated
    assert info["is_success"] is False and info["is_success"] == satisfies(env.formula, world.signals(env.trace, env.formula))


def test_invalid_actions_change_nothing(world):
    env = STLEnv(world, RUNNING, {"lamp": "off"})
    env.reset(seed=0)
    _, _, _, _, info = env.step(world.actions.index("lampOn"))
    assert info["invalid"] and env.trace[-1] == env.trace[0]


def test_action_masks_allow_only_what_changes_the_world(world):
    env = STLEnv(world, RUNNING, {"lamp": "off"})
    env.reset(seed=0)
    allowed = {token for token, ok in zip(world.actions, env.action_masks()) if ok}
    assert allowed == {"up", "down", "left", "right", "wait"}
    cube = dict(env.trace[0].items)["purpleCube"]
    env.reset(options={"state": replace(env.trace[0], robot=cube)})
    assert "pick:purpleCube" in {token for token, ok in zip(world.actions, env.action_masks()) if ok}


def test_random_starts_are_seeded(world):
    env = STLEnv(world, RUNNING, {"lamp": "off"}, random_start=True)
    starts = [env.reset(seed=s)[0].tolist() for s in (1, 2, 1)]
    assert starts[0] == starts[2] and starts[0] != starts[1]
    assert env.trace[0].robot not in world.layout.walls


def test_random_starts_can_be_a_share_of_the_episodes(world):
    env = STLEnv(world, RUNNING, {"lamp": "off"}, random_start=0.5)
    start = world.initial_state({"lamp": "off"}).robot
    moved = 0
    for seed in range(200):
        env.reset(seed=seed)
        moved += env.trace[0].robot != start
    assert 60 < moved < 100  # half of the episodes, less the draws that land on the start cell


def test_monitor_features_follow_the_residual(world):
    env = STLEnv(world, RUNNING, {"lamp": "off"})
    obs, _ = env.reset(seed=0)
    flags = obs[-len(env.nodes):]
    assert flags[0] == pytest.approx(15 / 16) and flags[1] == 0  # outer F pending, inner not yet
    lamp = ["up", "up", "left", "up", "up", "left", "up", "left", "lampOn"]
    for token in lamp:
        obs, *_ = env.step(world.actions.index(token))
    flags = obs[-len(env.nodes):]
    assert flags[1] == pytest.approx(10 / 11)  # the lamp is on: the cube's 10 seconds run
    assert env.observation_space.contains(obs)


def test_render_modes(world):
    env = STLEnv(world, RUNNING, {"lamp": "off"}, render_mode="rgb_array")
    env.reset(seed=0)
    assert env.render().shape == (472, 600, 3)
    env.render_mode = "ansi"
    assert "R robot" in env.render()


def test_the_rewards_names_are_the_rewards():
    from dialoguestl.rl import REWARD_NAMES

    assert sorted(REWARD_NAMES) == sorted(REWARDS)


@pytest.mark.parametrize("name", sorted(REWARDS))
def test_every_reward_runs_an_episode(world, name):
    env = make_env(world, parse("F[0,5](fireOff)"), reward=name)
    env.reset(seed=0)
    total = 0.0
    for token in ["left", "left", "fireOff"]:
        _, reward, terminated, _, _ = env.step(world.actions.index(token))
        total += reward
    assert terminated and np.isfinite(total)
    if name in ("flag", "shaped"):
        assert total > 0.9


def test_the_step_reward_costs_only_what_a_shortest_way_would_not(world):
    """Each action costs 1 until the task may end, shaped by the planner's bound: on a
    shortest way (the bound tight) every reward is 0; a wasted action costs 1; a failure
    costs the rest of the horizon and one more, so it is never cheaper than being slow."""
    task = parse("F[0,5](fireOff)")
    env = make_env(world, task, reward="steps")
    env.reset(seed=0)
    rewards = [env.step(world.actions.index(token))[1] for token in ["left", "left", "fireOff"]]
    assert rewards == [0.0, 0.0, 0.0]
    env.reset(seed=0)
    assert env.step(world.actions.index("wait"))[1] == -1.0
    env.reset(seed=0)
    failed, terminated = 0.0, False
    while not terminated:
        _, reward, terminated, _, info = env.step(world.actions.index("wait"))
        failed += reward
    # the shaping telescopes to minus the start's potential (the bound, 3): a failure's
    # return is that of taking one action more than the whole horizon, whenever it fails
    assert not info["is_success"] and failed == -(env.unwrapped.horizon + 1) + 3


def test_potential_points_at_the_next_obligation(world):
    start = world.initial_state()
    signal = lambda atom: world.signal(atom, start)  # noqa: E731
    assert distance_to_satisfaction(parse("F[0,5](fireOff)"), signal) == -3.0
    near = world.step(start, "left")
    assert distance_to_satisfaction(parse("F[0,5](fireOff)"), lambda a: world.signal(a, near)) == -2.0


def test_a_world_files_observation_does_not_grow_with_the_map():
    """Coordinates, each atom's nearness and compass, items and devices: as many numbers on
    the drone world stretched to 60x60 cells on 5 floors as on 20x20 on 5 (a one-hot cell
    was 14,900 numbers there)."""
    import sys
    from pathlib import Path

    from dialoguestl.domain.world import read_world

    sys.path.insert(0, str(Path(__file__).parents[2] / "benchmarks" / "worlds"))
    from scaled import scaled_drone

    task = parse("F[0,inf](robotAtLandmark(1) & F[0,inf](robotAtLandmark(2)))")
    small, big = (STLEnv(read_world(scaled_drone(side, 5), "big"), task) for side in (20, 60))
    assert small.observation_space.shape == big.observation_space.shape
    assert big.observation_space.shape[0] < 40
    observation, _ = big.reset(seed=0)
    assert big.observation_space.contains(observation)
    # the compass to landmark 1 (in the red room, off the corridor): the moves that bring it nearer
    world = big.domain
    moves = ["up", "down", "left", "right", "ascend", "descend"]
    compass = observation[3 + 2: 3 + 2 + len(moves)]
    start = world.initial_state()
    nearer = [world.steps_to_hold(parse("robotAtLandmark(1)"), world.step(start, m)) <
              world.steps_to_hold(parse("robotAtLandmark(1)"), start) for m in moves]
    assert list(compass) == [float(n) for n in nearer] and sum(compass) == 1.0
