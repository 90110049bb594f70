"""The synthesis and the dialogue, unchanged, on a small domain defined only here: a
kitchen with a kettle and two cups, no grid at all."""

from dataclasses import dataclass, replace

import pytest

from dialoguestl.dialogue import OracleUser, Session
from dialoguestl.domain import AtomSpec, DemoError, Domain, ParamSpec, Value
from dialoguestl.nl import language_for
from dialoguestl.stl import canonical, parse


@dataclass(frozen=True)
class Kitchen:
    kettle_on: bool = False
    heat: int = 0  # degrees above room temperature, in tens
    full: tuple[str, ...] = ()


class KitchenDomain(Domain):
    name = "kitchen"
    idle_action = "idle"

    @property
    def atom_specs(self):
        def full(state, cup):
            return 1.0 if cup in state.full else -1.0

        return {
            "kettleOn": AtomSpec("kettleOn", (), "the kettle is on", "the kettle is off",
                                 lambda s: 1.0 if s.kettle_on else -1.0),
            "waterHot": AtomSpec("waterHot", (), "the water is hot", "the water is not hot", lambda s: s.heat - 3.0),
            "cupFull": AtomSpec("cupFull", (ParamSpec("cup", "cup"),), "the {cup} is full", "the {cup} is empty", full),
        }

    @property
    def actions(self):
        return ["idle", "switchOn", "switchOff", "pour:redCup", "pour:blueCup"]

    @property
    def values(self):
        return {"cup": (Value("redCup", "red cup", ("red", "cup", "mug")), Value("blueCup", "blue cup", ("blue", "cup", "mug")))}

    def initial_state(self, overrides=None):
        return Kitchen()

    def step(self, state, action):
        heat = min(state.heat + 1, 5) if state.kettle_on else max(state.heat - 1, 0)
        if action == "idle":
            return replace(state, heat=heat)
        if action in ("switchOn", "switchOff"):
            return replace(state, kettle_on=action == "switchOn", heat=heat)
        verb, _, cup = action.partition(":")
        if verb == "pour" and cup in ("redCup", "blueCup"):
            if state.heat < 3:
                raise DemoError(f"'{action}': the water is still cold")
            return replace(state, heat=heat, full=tuple(sorted(set(state.full) | {cup})))
        raise DemoError(f"unknown action {action!r}")

    def training_phrases(self):
        return {
            "kettleOn": ["switch on the kettle", "turn the kettle on", "start the kettle", "the kettle is on",
                         "put the kettle on", "boil water", "heat the water", "get the kettle going"],
            "waterHot": ["the water is hot", "wait until the water is hot", "the water boils", "hot water",
                         "let the water heat up", "the water is warm enough"],
            "cupFull": ["fill the red cup", "pour water into the blue cup", "pour the red mug full", "the cup is full",
                        "fill up the cup", "pour a cup", "serve water in the blue mug", "top up the red cup"],
            "none": ["please", "thanks", "okay", "now", "quickly"],
        }


@pytest.fixture(scope="module")
def kitchen():
    return KitchenDomain()


def test_learns_a_sequence_in_the_kitchen(kitchen):
    target = parse("F[0,6](kettleOn & F[0,5](cupFull(redCup)))")
    demo = ["switchOn", "idle", "idle", "idle", "pour:redCup"]
    result = Session(kitchen, "Switch on the kettle, then fill the red mug", [demo], OracleUser(target, kitchen)).run()
    assert canonical(result.formula) == canonical(target)
    assert result.english == "Within 6 seconds the kettle is on, and within 5 seconds after that the red cup is full."
    assert [e.question.kind for e in result.exchanges] == ["time", "time"]


def test_asks_which_cup(kitchen):
    target = parse("F[0,6](cupFull(blueCup))")
    demo = ["switchOn", "idle", "idle", "idle", "pour:blueCup"]
    result = Session(kitchen, "fill the cup", [demo], OracleUser(target, kitchen)).run()
    assert result.exchanges[0].question.text == "Which cup do you mean: red cup or blue cup?"
    assert str(result.formula) == "F[0,6](cupFull(blueCup))"


def test_a_cup_is_any_cup(kitchen):
    target = parse("F[0,6](cupFull(redCup) | cupFull(blueCup))")
    demo = ["switchOn", "idle", "idle", "idle", "pour:blueCup"]
    result = Session(kitchen, "fill a cup", [demo], OracleUser(target, kitchen)).run()
    assert all(e.question.kind != "argument" for e in result.exchanges)
    assert canonical(result.formula) == canonical(target)


def test_language_layer_reads_the_kitchen(kitchen):
    result = language_for(kitchen).understand("If the water is hot, pour the blue cup")
    assert [c.top.text for c in result.clauses] == ["waterHot", "cupFull(blueCup)"]
    assert [k.operator for k in result.connectives] == ["->"]
