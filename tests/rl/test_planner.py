import pytest

from dialoguestl.domain import DemoError, load_domain
from dialoguestl.rl import horizon, plan
from dialoguestl.stl import atoms, finite_reading, parse, satisfies
from dialoguestl.stl.progression import progress, verdict_at_end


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


class Blind:
    """The same world without a bound on steps to hold: the planner searches breadth-first."""

    def __init__(self, world):
        self.world = world

    def __getattr__(self, name):
        return getattr(self.world, name)

    def steps_to_hold(self, atom, state):
        return 0

    def steps_between(self, first, then):
        return 0

    def steps_apart(self, first, then, state):
        return 0


def naive_shortest(world, formula, settings):
    """The oracle: breadth-first search over whole (world state, residual) pairs, no
    heuristic, no merging, no dominance; the length of a shortest plan, or None. In the
    finite-trace reading, as the planner plans."""
    formula = finite_reading(formula)
    wanted = atoms(formula)

    def monitor(residual, state):
        return progress(residual, {str(a): world.signal(a, state) >= 0 for a in wanted})

    start = world.initial_state(settings)
    layer = {(start, monitor(formula, start))}
    seen = set(layer)
    for depth in range(int(horizon(formula)) + 1):
        if any(verdict_at_end(residual) for _, residual in layer):
            return depth
        following = set()
        for state, residual in layer:
            for action in world.actions:
                try:
                    after = world.step(state, action)
                except DemoError:
                    continue
                node = (after, monitor(residual, after))
                if node not in seen:
                    seen.add(node)
                    following.add(node)
        layer = following
    return None


@pytest.mark.parametrize(("text", "settings"), [
    ("F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))", {"lamp": "off"}),
    ("F[0,12](F[0,8](itemOnRobot(purpleCube)) & lampOn)", {"lamp": "off"}),
    ("F[0,8](doorOpen U[0,5] itemOnRobot(greenCube))", {}),
    ("F[0,10]((fireOn -> F[0,5](fireOff)) & (fireOff -> F[0,5](itemOnRobot(key))))", {}),
    ("G[0,12](!robotAtWater) & F[0,12](robotSittingOnChair)", {}),
    ("F[0,9](itemAt(key,2,5))", {}),
    ("F[0,4](itemOnRobot(purpleCube))", {}),  # impossible: a proof either way
    ("F[0,6](lampOn U[0,6] robotAt(1,2)) & G[0,6](!fireOff)", {"lamp": "on"}),
    ("!F[0,3](robotAt(3,4)) & F[0,6](robotAt(4,4))", {}),
    ("F[0,8](G[0,3](robotSittingOnChair))", {}),
    # two things to do in whichever order the bound lets it (the lamp, then the fire, or the other way)
    ("F[0,14](fireOff & F[0,14](lampOn))", {"lamp": "off"}),
    ("F[0,16](lampOn) & F[0,16](itemOnRobot(key)) & F[0,16](robotSittingOnChair)", {"lamp": "off"}),
    ("F[0,12](robotAt(1,1) & F[0,12](robotAt(5,1)))", {}),
])
def test_the_search_finds_what_naive_breadth_first_search_finds(text, settings):
    world = load_domain("paper")
    formula = parse(text)
    informed, blind = plan(world, formula, settings), plan(Blind(world), formula, settings)
    assert informed.complete and blind.complete
    shortest = naive_shortest(world, formula, settings)
    assert (informed.actions is None) == (blind.actions is None) == (shortest is None)
    if informed.actions is not None:
        assert len(informed.actions) == len(blind.actions) == shortest
        trace = world.replay(list(informed.actions), settings)
        assert satisfies(finite_reading(formula), world.signals(trace, formula))
    assert informed.explored <= blind.explored


@pytest.mark.parametrize(("world_name", "text"), [
    ("drone", "F[0,inf](robotAtLandmark(1) & F[0,inf](robotAtLandmark(2) & F[0,inf](robotAtLandmark(3))))"),
    ("drone", "F[0,inf](robotAtLandmark(3)) & F[0,inf](robotIn(purple))"),
    ("cleanup", "F[0,inf](robotIn(red) & F[0,inf](robotIn(yellow) & F[0,inf](robotIn(blue))))"),
])
def test_a_sequences_bound_sees_the_way_between_its_steps(world_name, text):
    """Where the robot is at one step bounds how far the next one is: as short a plan as blind
    search finds, with far fewer states."""
    world = load_domain(world_name)
    formula = parse(text)
    informed, blind = plan(world, formula), plan(Blind(world), formula)
    assert informed.actions is not None and len(informed.actions) == len(blind.actions)
    assert satisfies(finite_reading(formula), world.signals(world.replay(list(informed.actions)), formula))
    assert informed.explored * 2 < blind.explored


def test_an_ordered_fetch_is_bounded_by_every_thing_still_to_fetch():
    from pathlib import Path

    clinic = load_domain("benchmarks/worlds/clinic.json", Path(__file__).parent.parent.parent)
    ordered = parse("F[0,inf](itemOnRobot(meds) & F[0,inf](itemOnRobot(linen) & F[0,inf](itemOnRobot(files))))")
    found = plan(clinic, ordered, max_nodes=5_000)  # (past 120,000 states with only the next step's bound)
    unordered = plan(clinic, parse("F[0,inf](itemOnRobot(meds)) & F[0,inf](itemOnRobot(linen)) & "
                                   "F[0,inf](itemOnRobot(files))"))
    assert found.actions is not None and len(found.actions) >= len(unordered.actions)
    assert satisfies(finite_reading(ordered), clinic.signals(clinic.replay(list(found.actions)), ordered))


def test_the_search_stops_at_its_limits():
    world = load_domain("paper")
    hard = parse("F[0,30](itemOnRobot(greenCube) & F[0,10](robotAt(0,0)))")
    stopped = plan(Blind(world), hard, max_nodes=200)
    assert stopped.actions is None and not stopped.complete and stopped.stopped == "node limit"
    longer = parse("F[0,40](itemOnRobot(greenCube) & F[0,40](robotSittingOnChair & F[0,40](fireOff & "
                   "F[0,40](chargerPlugged))))")
    reports = []
    timed = plan(Blind(world), longer, seconds=0.001, progress_report=lambda n, bound: reports.append((n, bound)))
    assert timed.stopped == "time limit" and reports and reports[-1][0] > 0


def test_what_a_step_brings_about_later_counts_in_the_bound():
    """"Be in room 12 within 40 s, and from then keep the light on for 30 s": the 30 samples the
    keeping needs after the step are counted, so the search goes straight to the plan
    instead of trying every time of arrival (which took it past 100,000 nodes)."""
    from pathlib import Path

    hotel = load_domain("benchmarks/worlds/hotel.json", Path(__file__).parent.parent.parent)
    formula = parse("F[0,40](robotIn(r12) & G[0,30](lightOn))")
    found = plan(hotel, formula, max_nodes=5_000)
    walk = plan(hotel, parse("F[0,40](robotIn(r12))")).actions
    assert found.actions is not None and len(found.actions) == len(walk) + 30
    assert satisfies(finite_reading(formula), hotel.signals(hotel.replay(list(found.actions)), formula))
