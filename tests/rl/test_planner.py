from dialoguestl.domain import load_domain
from dialoguestl.rl import plan
from dialoguestl.stl import parse, satisfies


def test_optimum_on_small_formulas():
    world = load_domain("paper")
    assert plan(world, parse("F[0,5](fireOff)")).actions == ("left", "left", "fireOff")
    assert plan(world, parse("G[0,1000](!robotAtWall)")).actions == ()  # the start already satisfies it
    door = plan(world, parse("F[0,8](doorOpen & F[0,6](chargerPlugged))"), {"door": "closed"})
    assert len(door.actions) == 11 and door.actions[4] == "openDoor" and door.actions[-1] == "plugCharger"
    trace = world.replay(list(door.actions), {"door": "closed"})
    assert satisfies(parse("F[0,8](doorOpen & F[0,6](chargerPlugged))"), world.signals(trace, parse("doorOpen & chargerPlugged")))


def test_no_plan_is_a_proof():
    world = load_domain("paper")
    result = plan(world, parse("F[0,3](itemOnRobot(purpleCube))"))  # the cube is 6 steps away
    assert result.actions is None and result.complete
