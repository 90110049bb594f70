"""Readings from what a sentence names: lifting, composing roles and links into formulas,
and finding the roles and links of a sentence whose formula is known."""

import pytest

from dialoguestl.domain import load_domain
from dialoguestl.nl import language_for
from dialoguestl.nl.reading import Link, Role, compose, labels
from dialoguestl.stl import Atom, canonical, parse


@pytest.fixture(scope="module")
def cleanup():
    return load_domain("cleanup")


@pytest.fixture(scope="module")
def lift(cleanup):
    return language_for(cleanup).lift


def test_a_sentence_is_lifted_to_its_words_and_the_things_it_names(lift):
    lifted = lift("go thru the blue room to get to the green one")
    assert [str(m.atom) for m in lifted.mentions] == ["robotIn(blue)", "robotIn(green)"]
    assert lifted.focused(0) == "go thru the X to get to the Y one"
    assert lifted.window(1, width=2) == "to the X one"  # (the one in focus is X)
    assert lifted.between(0, 1) == "X to get to the Y"
    assert lifted.linked(0, 1) == "go thru the X to get to the Y one"


def test_a_list_without_commas_names_each_thing(lift):
    lifted = lift("visit green room yellow room and blue room")
    assert [str(m.atom) for m in lifted.mentions] == ["robotIn(green)", "robotIn(yellow)", "robotIn(blue)"]


def test_a_noun_that_names_no_one_thing_is_no_mention(lift):
    lifted = lift("go through the room that is not blue")
    assert [str(m.atom) for m in lifted.mentions] == ["robotIn(blue)"]


def test_what_cannot_be_lifted_is_left_to_the_rules():
    assert language_for(load_domain("paper")).lift("go to the lamp") is None  # an item may be held or at a cell
    assert language_for(load_domain("drone")).lift("hover for a while") is None  # it names nothing


S, A, X, U, K = Role.STEP, Role.AVOID, Role.EXCEPT, Role.OFF_UNTIL, Role.STAY


@pytest.mark.parametrize("sentence, roles, links, target", [
    ("go through the blue room to the green room", [S, S], [Link.THEN],
     "F[0,inf](robotIn(blue) & F[0,inf](robotIn(green)))"),
    ("go to the green room through the blue room", [S, S], [Link.AFTER],
     "F[0,inf](robotIn(blue) & F[0,inf](robotIn(green)))"),
    ("go through the red or blue room to the green room", [S, S, S], [Link.OR, Link.THEN],
     "F[0,inf]((robotIn(red) | robotIn(blue)) & F[0,inf](robotIn(green)))"),
    ("avoid yellow to get to green", [A, S], [], "F[0,inf](robotIn(green)) & G[0,inf](!robotIn(yellow))"),
    ("from the blue room go to red", [Role.START, S], [], "F[0,inf](robotIn(red))"),
    ("go to any room except green", [X], [], "F[0,inf](robotIn(blue) | robotIn(red) | robotIn(yellow))"),
    ("stay out of red until blue", [U, S], [], "!robotIn(red) U[0,inf] robotIn(blue)"),
    ("go to yellow and stay", [K], [], "F[0,inf](G[0,inf](robotIn(yellow)))"),
    ("red and green in any order", [S, S], [Link.ANY], "F[0,inf](robotIn(red)) & F[0,inf](robotIn(green))"),
    ("to red then from red to blue", [S, S, S], [Link.SAME, Link.THEN],
     "F[0,inf](robotIn(red) & F[0,inf](robotIn(blue)))"),
])
def test_roles_and_links_compose_into_the_formula_and_back(lift, cleanup, sentence, roles, links, target):
    lifted = lift(sentence)
    assert canonical(compose(lifted, roles, links, cleanup)) == canonical(parse(target))
    found = labels(lifted, parse(target), cleanup)  # what the scorer is trained on
    assert found is not None
    assert canonical(compose(lifted, *found, cleanup)) == canonical(parse(target))


def test_a_target_that_names_a_thing_the_sentence_does_not_has_no_labels(lift, cleanup):
    lifted = lift("go to the blue room")
    assert labels(lifted, parse("F[0,inf](robotIn(blue) & F[0,inf](robotIn(red)))"), cleanup) is None


def test_a_thing_named_again_is_one_step_unless_the_sentence_returns_to_it(lift, cleanup):
    once = lift("red via green, then yellow (green first)")
    steps = [Role.STEP] * 4
    assert canonical(compose(once, steps, [Link.AFTER, Link.THEN, Link.THEN], cleanup)) == canonical(
        parse("F[0,inf](robotIn(green) & F[0,inf](robotIn(yellow) & F[0,inf](robotIn(red))))"))
    back = lift("go to red then blue then back to red")
    assert canonical(compose(back, [Role.STEP] * 3, [Link.THEN, Link.THEN], cleanup)) == canonical(
        parse("F[0,inf](robotIn(red) & F[0,inf](robotIn(blue) & F[0,inf](robotIn(red))))"))


def test_the_steps_a_formula_begins_with_that_hold_at_the_start_are_set_aside():
    from dialoguestl.nl.reading import without_start

    red = parse("robotIn(red)")
    at_red = lambda formula: formula == red  # noqa: E731 (the robot starts in the red room)
    assert without_start(parse("F[0,inf](robotIn(red) & F[0,inf](robotIn(blue)))"), at_red) == parse(
        "F[0,inf](robotIn(blue))")
    assert without_start(parse("F[0,inf](robotIn(red)) & F[0,inf](robotIn(blue))"), at_red) == parse(
        "F[0,inf](robotIn(blue))")
    assert without_start(parse("F[0,inf](robotIn(red))"), at_red) == parse("F[0,inf](robotIn(red))")  # the task itself
    assert without_start(parse("F[0,inf](robotIn(blue) & F[0,inf](robotIn(red)))"), at_red) == parse(
        "F[0,inf](robotIn(blue) & F[0,inf](robotIn(red)))")  # (back to where it started: a step)


class _Office:
    """Where things lie at the start, for without_fetched: the laptop in the kitchen."""

    def place(self, literal):
        return literal.args[0] if isinstance(literal, Atom) and literal.name == "robotIn" else None

    def beside(self, literal):
        if isinstance(literal, Atom) and literal.name == "holding":
            return "kitchen"
        return literal.args[1] if isinstance(literal, Atom) and literal.name == "itemIn" else None

    def source(self, literal):
        return "kitchen" if isinstance(literal, Atom) and literal.name in ("holding", "itemIn") else None


@pytest.mark.parametrize("said, concise", [
    # "the laptop in the kitchen, pick it up"; "go to the kitchen and get the laptop"
    ("F[0,inf](holding(laptop) & robotIn(kitchen))", "F[0,inf](holding(laptop))"),
    ("F[0,inf](robotIn(kitchen) & F[0,inf](holding(laptop)))", "F[0,inf](holding(laptop))"),
    # "the laptop from the kitchen to the office", said as a step and beside the delivery
    ("F[0,inf](robotIn(kitchen) & F[0,inf](itemIn(laptop, office)))", "F[0,inf](itemIn(laptop, office))"),
    ("F[0,inf](robotIn(kitchen)) & F[0,inf](itemIn(laptop, office))", "F[0,inf](itemIn(laptop, office))"),
    ("F[0,inf](itemIn(laptop, office) & robotIn(office))", "F[0,inf](itemIn(laptop, office))"),  # left there
    # what fetching does not bring about stays: being elsewhere, a time said for the step alone,
    # being where the thing lay while it lies elsewhere
    ("F[0,inf](robotIn(lobby) & F[0,inf](holding(laptop)))", "F[0,inf](robotIn(lobby) & F[0,inf](holding(laptop)))"),
    ("F[0,20](robotIn(kitchen) & F[0,30](holding(laptop)))", "F[0,20](robotIn(kitchen) & F[0,30](holding(laptop)))"),
    ("F[0,inf](itemIn(laptop, office) & robotIn(kitchen))", "F[0,inf](itemIn(laptop, office) & robotIn(kitchen))"),
    ("F[0,inf](holding(laptop) & F[0,inf](robotIn(lobby)))", "F[0,inf](holding(laptop) & F[0,inf](robotIn(lobby)))"),
    # nor is being again where the step before left the robot ("take it, it is in the kitchen")
    ("F[0,inf](holding(laptop) & F[0,inf](robotIn(kitchen)))", "F[0,inf](holding(laptop))"),
])
def test_where_fetching_a_thing_takes_the_robot_anyway_is_no_step(said, concise):
    from dialoguestl.nl.reading import without_fetched

    assert without_fetched(parse(said), _Office()) == parse(concise)


class _Cellar:
    """What steps bring about, for without_implied: the kitchen and the cellar are on floor 1,
    the office on floor 2; the keg lies in the office."""

    LEVELS = {"kitchen": 1, "cellar": 1, "office": 2}

    def implied(self, literal):
        if not isinstance(literal, Atom):
            return ()
        if literal.name == "robotIn":
            return (Atom("onFloor", (self.LEVELS[literal.args[0]],)),)
        if literal.name == "itemIn":
            return (Atom("robotIn", (literal.args[1],)), Atom("onFloor", (self.LEVELS[literal.args[1]],)))
        return ()

    def needed(self, literal):
        return (Atom("holding", (literal.args[0],)),) if isinstance(literal, Atom) and literal.name == "itemIn" else ()

    def excludes(self, literal, other):
        return isinstance(literal, Atom) and isinstance(other, Atom) and literal.name == other.name == "onFloor" \
            and literal.args != other.args

    def own_step(self, literal):
        return isinstance(literal, Atom) and literal.name == "onFloor"


@pytest.mark.parametrize("said, concise", [
    # "the kitchen on the first floor": being in it is being on its floor; a floor said as a
    # step of its own stays one ("go down to floor 1, then the kitchen")
    ("F[0,inf](robotIn(kitchen) & onFloor(1))", "F[0,inf](robotIn(kitchen))"),
    ("F[0,inf](onFloor(1) & F[0,inf](robotIn(kitchen)))", "F[0,inf](onFloor(1) & F[0,inf](robotIn(kitchen)))"),
    ("F[0,inf](robotIn(kitchen) & F[0,inf](onFloor(1)))", "F[0,inf](robotIn(kitchen) & F[0,inf](onFloor(1)))"),
    # the same step said twice is one, in a chain or in any order
    ("F[0,inf](robotIn(kitchen) & F[0,inf](robotIn(kitchen)))", "F[0,inf](robotIn(kitchen))"),
    ("F[0,inf](robotIn(kitchen)) & F[0,inf](robotIn(kitchen))", "F[0,inf](robotIn(kitchen))"),
    # "take the keg and bring it to the cellar": delivering it is holding it first, and being there
    ("F[0,inf](holding(keg) & F[0,inf](itemIn(keg, cellar)))", "F[0,inf](itemIn(keg, cellar))"),
    ("F[0,inf](holding(keg)) & F[0,inf](itemIn(keg, cellar))", "F[0,inf](itemIn(keg, cellar))"),
    ("F[0,inf](holding(keg) & robotIn(cellar) & F[0,inf](itemIn(keg, cellar)))", "F[0,inf](itemIn(keg, cellar))"),
    ("F[0,inf](robotIn(office) & F[0,inf](holding(keg)) & F[0,inf](itemIn(keg, cellar)))",
     "F[0,inf](robotIn(office) & F[0,inf](itemIn(keg, cellar)))"),
    # "stay upstairs and never go down"
    ("G[0,inf](onFloor(2)) & G[0,inf](!(onFloor(1)))", "G[0,inf](onFloor(2))"),
    # what no other step brings about stays: the other floor, holding it after leaving it, a
    # bound of its own
    ("F[0,inf](robotIn(kitchen) & F[0,inf](onFloor(2)))", "F[0,inf](robotIn(kitchen) & F[0,inf](onFloor(2)))"),
    ("F[0,inf](itemIn(keg, cellar) & F[0,inf](holding(keg)))", "F[0,inf](itemIn(keg, cellar) & F[0,inf](holding(keg)))"),
    ("F[0,20](holding(keg) & F[0,30](itemIn(keg, cellar)))", "F[0,20](holding(keg) & F[0,30](itemIn(keg, cellar)))"),
    ("G[0,inf](onFloor(2)) & G[0,inf](!(robotIn(office)))", "G[0,inf](onFloor(2)) & G[0,inf](!(robotIn(office)))"),
])
def test_what_another_step_brings_about_is_no_step(said, concise):
    from dialoguestl.nl.reading import without_implied

    assert without_implied(parse(said), _Cellar()) == parse(concise)


def test_a_worlds_names_of_several_words_are_read_as_written(tmp_path):
    import json

    description = load_domain("cleanup").description
    description = json.loads(json.dumps(description))
    description["rooms"][0]["words"] = ["it room", "the server closet"]  # blue: "it" and "the" name nothing alone
    description["rooms"][1]["words"] = ["box"]
    description["rooms"][2]["words"] = ["parcel box"]  # red: "box" alone is the green room's
    path = tmp_path / "mine.json"
    path.write_text(json.dumps(description))
    lifted = language_for(load_domain(str(path))).lift("go to the it room, then the server closet, then the box")
    assert [str(m.atom) for m in lifted.mentions] == ["robotIn(blue)", "robotIn(blue)", "robotIn(green)"]
    assert [str(m.atom) for m in language_for(load_domain(str(path))).lift("the parcel box").mentions] == [
        "robotIn(red)"]


def test_a_stop_word_of_a_things_name_names_nothing_alone(language_of):
    """The world's reader makes each word of a name a word of the thing ("of" of "box of
    leaflets"): a stop word among them names nothing alone."""
    town = language_of("benchmarks/worlds/townhall.json")
    assert [str(m.atom) for m in town.lift("go to the cafe, one of the tables by the window").mentions] == [
        "robotIn(cafe)"]
    assert [str(m.atom) for m in town.lift("bring the box of leaflets to the cafe").mentions] == [
        "itemIn(leaflets,cafe)"]


def test_things_listed_before_what_is_said_of_them_are_all_taken_to_the_place(language_of):
    """A list of things, then only words that say "all of them" ("both", "one of them you"),
    then the verb or the place: each is taken there, and "or" between them is a choice."""
    theatre = language_of("benchmarks/worlds/theatre.json")
    assert [str(m.atom) for m in theatre.lift("script and costume rail, both bring to dressing room").mentions] == [
        "itemIn(script,dressing)", "itemIn(rail,dressing)"]
    assert [str(m.atom) for m in theatre.lift("crown or sword, one of them you put on stage").mentions] == [
        "itemIn(crown,stage)", "itemIn(sword,stage)"]
    assert [str(m.atom) for m in theatre.lift("costume rail and the script, both into the dressing rooms").mentions] == [
        "itemIn(rail,dressing)", "itemIn(script,dressing)"]
    # a thing picked up before another is taken is not taken along
    assert [str(m.atom) for m in theatre.lift("pick up the crown and then bring the sword to the stage").mentions] == [
        "holding(crown)", "itemIn(sword,stage)"]


def test_abbreviations_and_numbers_listed_after_a_numbered_thing():
    drone = language_for(load_domain("drone"))
    lifted = drone.lift("fl2. lm1 them 2 then 3, avoid green rm")
    assert [str(m.atom) for m in lifted.mentions] == [
        "robotOnFloor(2)", "robotAtLandmark(1)", "robotAtLandmark(2)", "robotAtLandmark(3)", "robotIn(green)"]
    assert [str(m.atom) for m in drone.lift("stay on floor one until level 2/3").mentions] == [
        "robotOnFloor(1)", "robotOnFloor(2)", "robotOnFloor(3)"]


def test_a_switch_is_lifted_with_the_state_its_words_say(language_of):
    clinic = language_of("benchmarks/worlds/clinic.json")
    assert [str(m.atom) for m in clinic.lift("unlock the lab door then go to the lab").mentions] == [
        "labDoorUnlocked", "robotIn(lab)"]
    assert [str(m.atom) for m in clinic.lift("turn the scanner off and go to the ward").mentions] == [
        "scannerOff", "robotIn(ward)"]
    assert clinic.lift("the scanner, whatever") is None  # a switch named, not which state: left to the rules


@pytest.fixture(scope="module")
def bakery():
    from pathlib import Path

    return load_domain("benchmarks/worlds/bakery.json", Path(__file__).parent.parent.parent)


def test_switches_listed_with_one_state_said_for_all_take_it(bakery):
    language = language_for(bakery)
    lifted = language.lift("turn off the oven, the mixer and the dishwasher")
    assert [str(m.atom) for m in lifted.mentions] == ["ovenOff", "mixerOff", "dishwasherOff"]
    assert [str(m.atom) for m in language.lift("switch the oven or the mixer on").mentions] == ["ovenOn", "mixerOn"]


def test_the_times_a_sentence_says_are_lifted_with_their_kind(bakery):
    lifted = language_for(bakery).lift("turn the oven on within 15 secs and keep it on for half a minute")
    assert [(t.kind, t.seconds) for t in lifted.times] == [("within", 15), ("for", 30)]
    assert "N" in lifted.tokens and "15" not in lifted.tokens  # (which number is said is no cue to a role)
    assert language_for(bakery).lift("go to the cold room, no rush").open_time


@pytest.mark.parametrize("sentence, roles, shape, timed", [
    ("turn the oven on within 15 secs and keep it on for 30 seconds", [K], "F[0,inf](G[0,inf](ovenOn))",
     "F[0,15](G[0,30](ovenOn))"),
    ("get the tray in 20 seconds then go to the shop within 10 seconds", [S, S],
     "F[0,inf](holding(tray) & F[0,inf](robotIn(shop)))", "F[0,20](holding(tray) & F[0,10](robotIn(shop)))"),
    # a constraint beside the task lasts as long as the task
    ("go to the shop within 20 seconds and keep out of the bakehouse", [S, A],
     "F[0,inf](robotIn(shop)) & G[0,inf](!robotIn(bakehouse))", "F[0,20](robotIn(shop)) & G[0,20](!robotIn(bakehouse))"),
    # one deadline for things in any order
    ("within 30 seconds turn on the oven and the lights", [S, S], "F[0,inf](ovenOn) & F[0,inf](lightsOn)",
     "F[0,30](ovenOn) & F[0,30](lightsOn)"),
    ("go to the cold room, no rush", [S], "F[0,inf](robotIn(coldroom))", "F[0,inf](robotIn(coldroom))"),
])
def test_the_times_said_go_to_the_bounds_nearest_them_that_they_fit(bakery, sentence, roles, shape, timed):
    from dialoguestl.nl.reading import said_times
    from dialoguestl.stl import bind, parametrised

    lifted = language_for(bakery).lift(sentence)
    formula = parametrised(parse(shape))
    values, unused = said_times(formula, lifted, roles)
    assert canonical(bind(formula, values)) == canonical(parse(timed)) and not unused


def test_a_bound_no_time_is_said_for_is_left_to_ask_and_a_time_no_bound_fits_is_unused(bakery):
    from dialoguestl.nl.reading import said_times
    from dialoguestl.stl import parametrised

    lifted = language_for(bakery).lift("turn the oven on within 15 seconds then go to the shop")
    values, unused = said_times(parametrised(parse("F[0,inf](ovenOn & F[0,inf](robotIn(shop)))")), lifted, [S, S])
    assert values == {"t1": 15} and not unused  # the shop's: asked
    lifted = language_for(bakery).lift("keep the oven on for 30 seconds")
    _, unused = said_times(parametrised(parse("F[0,inf](ovenOn)")), lifted, [S])
    assert [t.seconds for t in unused] == [30]  # "for 30 seconds" is no deadline: this reading drops it


def test_a_switch_named_again_by_a_pronoun_or_by_its_state_alone_is_a_mention(language_of):
    office = language_of("benchmarks/worlds/office.json")
    said = [str(m.atom) for m in office.lift("The meeting room lights are on. Turn them off, then close the blinds").mentions]
    assert said == ["lightsOn", "lightsOff", "blindsClosed"]  # (a state described, then the step)
    assert [str(m.atom) for m in office.lift("switch the lights on then back off").mentions] == ["lightsOn", "lightsOff"]
    assert [str(m.atom) for m in office.lift("turn the printer off and then on again").mentions] == [
        "printerOff", "printerOn"]
    # a state said beside another switch is that switch's
    assert [str(m.atom) for m in office.lift("switch the lights off, then turn on the printer").mentions] == [
        "lightsOff", "printerOn"]


def test_a_device_states_words_come_from_its_actions_and_its_phrases(bakery):
    words = {s.english: {state: said for state, (_, said) in s.states.items()} for s in bakery.switches()}
    assert {"kill", "stop"} <= set(words["mixer"]["off"]) and "start" in words["mixer"]["on"]  # "kill the {device}"
    assert "the" not in words["oven"]["on"] and "cold" not in words["oven"]["off"]
    assert [str(m.atom) for m in language_for(bakery).lift("kill the mixer then preheat the oven").mentions] == [
        "mixerOff", "ovenOn"]


def test_a_word_every_action_of_a_device_has_names_the_device_not_a_state():
    """The brewery's kettle is worked by "heatKettle" and "stopKettle" and only "on" is an
    atom: "kettle" names it and says no state, so "beside the kettle" turns nothing on."""
    brewery = load_domain("benchmarks/worlds/brewery.json")
    words = {s.english: {state: said for state, (_, said) in s.states.items()} for s in brewery.switches()}
    assert "kettle" not in words["brew kettle"]["on"] and "heat" in words["brew kettle"]["on"]
    assert "lights" not in words["taproom lights"]["on"]
    assert [str(m.atom) for m in language_for(brewery).lift("heat the kettle").mentions] == ["kettleOn"]


def test_a_state_the_target_names_by_its_opposite_is_labelled_as_the_sentence_says_it(bakery):
    lifted = language_for(bakery).lift("keep the oven off until you have the tray")
    roles, links = labels(lifted, parse("!ovenOn U[0,inf] holding(tray)"), bakery)
    assert roles == (Role.IN_UNTIL, Role.STEP)


def test_a_word_of_a_rooms_name_is_no_mention_alone_where_it_is_a_devices_whole_name(language_of):
    office = language_of("benchmarks/worlds/office.json")
    assert [str(m.atom) for m in office.lift("restart the printer: switch it off, then back on").mentions][-1] == \
        "printerOn"
    assert all(m.type == "switch" for m in office.lift("restart the printer: switch it off, then back on").mentions)
    assert [str(m.atom) for m in office.lift("go to the printer room").mentions] == ["robotIn(copy)"]


def test_a_devices_state_is_read_within_its_clause_past_where_it_is(language_of):
    office = language_of("benchmarks/worlds/office.json")
    lifted = office.lift("the lights near the meeting room are on. switch them off")
    assert [str(m.atom) for m in lifted.mentions] == ["lightsOn", "robotIn(meeting)", "lightsOff"]
    # a device named after a thing, said with the thing after it, is one mention
    lifted = office.lift("the lights of the meeting room are on. switch them off")
    assert [str(m.atom) for m in lifted.mentions] == ["lightsOn", "lightsOff"]


@pytest.fixture(scope="module")
def hotel(language_of):
    return language_of("benchmarks/worlds/hotel.json")


@pytest.mark.parametrize("sentence, atoms", [
    ("bring the kettle to room 12", ["itemIn(kettle,r12)"]),
    ("grab the towels and take them over to room 16", ["itemIn(towels,r16)"]),
    ("the suitcase needs to go to room 14 asap", ["itemIn(suitcase,r14)"]),
    ("kettle 2 rm 16 pls", ["itemIn(kettle,r16)"]),
    ("you put suitcase in room 12", ["itemIn(suitcase,r12)"]),
    ("take the tray from the kitchen to room 14", ["robotIn(kitchen)", "itemIn(tray,r14)"]),
    ("take the tray to room 12 or room 14", ["itemIn(tray,r12)", "itemIn(tray,r14)"]),
    ("bring the kettle and the towels to room 16", ["itemIn(kettle,r16)", "itemIn(towels,r16)"]),
    ("drop the towels off in the laundry, then go to the lobby", ["itemIn(towels,laundry)", "robotIn(lobby)"]),
    ("need the tray in room 12 within 60 secs", ["itemIn(tray,r12)"]),
    ("bring the suitcase to room 12 or to room 14", ["itemIn(suitcase,r12)", "itemIn(suitcase,r14)"]),
    ("tray to room 12 towels to room 14", ["itemIn(tray,r12)", "itemIn(towels,r14)"]),
    ("take the kettle to room 12, and room 14 never go in", ["itemIn(kettle,r12)", "robotIn(r14)"]),
    ("towels in rm 12 within 30 secs from now and tray in rm 16", ["itemIn(towels,r12)", "itemIn(tray,r16)"]),
    ("could you put the kettle either in room 12 or in room 14", ["itemIn(kettle,r12)", "itemIn(kettle,r14)"]),
    ("keep out of room 14 until the towels have been delivered to room 16", ["robotIn(r14)", "itemIn(towels,r16)"]),
    ("bring the tray of breakfast to room 12", ["itemIn(tray,r12)"]),
    ("switch on the do not disturb sign", ["signOn"]),  # ("not" alone names no switch)
    # where the thing lies says which one, not where it goes; other verbs take nothing anywhere
    ("take the kettle in the kitchen", ["holding(kettle)", "robotIn(kitchen)"]),
    ("pick up the towels and go to room 12", ["holding(towels)", "robotIn(r12)"]),
])
def test_a_thing_taken_to_a_place_is_one_mention_of_where_it_lies(hotel, sentence, atoms):
    lifted = hotel.lift(sentence)
    assert [str(m.atom) for m in lifted.mentions] == atoms
    delivered = [m for m in lifted.mentions if m.atom.name == "itemIn"]
    # what it also names (the thing held, the place reached) is covered, not dropped
    assert all({a.name for a in m.covers} == {"holding", "robotIn"} for m in delivered)


def test_a_delivery_composes_with_the_roles_of_its_place(hotel):
    lifted = hotel.lift("bring the kettle to room 12")  # (read as "... to any room but room 12")
    formula = compose(lifted, [Role.EXCEPT], [], hotel.domain)
    others = [v.symbol for v in hotel.domain.values["room"] if v.symbol != "r12"]
    assert canonical(formula) == canonical(parse(
        "F[0,inf](" + " | ".join(f"itemIn(kettle, {room})" for room in others) + ")"))
    assert labels(lifted, formula, hotel.domain) == ((Role.EXCEPT,), ())


def test_a_name_with_a_possessive_or_a_hyphen_is_read_as_a_sentence_is():
    from pathlib import Path

    root = Path(__file__).parent.parent.parent
    post = language_for(load_domain("benchmarks/worlds/postoffice.json", root))
    lifted = post.lift("bring the parcel to the manager's office")
    assert [str(m.atom) for m in lifted.mentions] == ["itemIn(parcel,office)"]
    assert " ".join(lifted.tokens[lifted.mentions[0].start:lifted.mentions[0].end]) == "manager 's office"
    clinic = language_for(load_domain("benchmarks/worlds/clinic.json", root))
    assert [str(m.atom) for m in clinic.lift("go to the x-ray room").mentions] == ["robotIn(xray)"]
    bakery = language_for(load_domain("benchmarks/worlds/bakery.json", root))  # its "walk-in cold room"
    assert bakery.grounder.mention_at("it will walk off".split(), 2) is None


def test_a_thing_the_target_has_in_two_places_is_labelled_where_the_sentence_names_it_twice():
    """"Turn the printer off, but not before the storage room": the printer's state is a step
    and, until the storage room, kept away from; its two mentions take one place each."""
    from pathlib import Path

    office = load_domain("benchmarks/worlds/office.json", Path(__file__).parent.parent.parent)
    lifted = language_for(office).lift("switch the printer off, but do not switch it off until you have been in "
                                       "the storage room")
    assert [str(m.atom) for m in lifted.mentions] == ["printerOff", "printerOff", "robotIn(storage)"]
    target = parse("!printerOff U[0,inf] robotIn(storage) & F[0,inf](printerOff)")
    roles, links = labels(lifted, target, office)
    assert roles == (Role.STEP, Role.OFF_UNTIL, Role.STEP) and links == (Link.ANY,)
    assert canonical(compose(lifted, roles, links, office)) == canonical(target)


@pytest.fixture(scope="module")
def office(language_of):
    return language_of("examples/small_office.json")


@pytest.mark.parametrize("sentence, atoms, covered", [
    # a floor said on the way to a thing on it is part of that thing's mention
    ("go up to floor 2 and leave the parcel in the office", ["itemIn(parcel,office)"], "onFloor(2)"),
    ("pick up the parcel, take the lift upstairs and leave it in the office", ["itemIn(parcel,office)"], "onFloor(2)"),
    ("go up to the second floor and open the meeting room door", ["doorOpen"], "onFloor(2)"),
    ("bring the laptop to the meeting room on floor 2", ["itemIn(laptop,meeting)"], "onFloor(2)"),
    ("go downstairs for the parcel", ["holding(parcel)"], "onFloor(1)"),  # (where it lies at the start)
    # a lift's words between a thing taken and where to
    ("take the laptop up in the lift to the office", ["itemIn(laptop,office)"], None),
    # a step of its own: an order said between, a floor the thing is not on, a stay, a negation
    ("go to floor 2 then the meeting room", ["onFloor(2)", "robotIn(meeting)"], None),
    ("put the laptop in the lobby and head up to floor 2", ["itemIn(laptop,lobby)", "onFloor(2)"], None),
    ("stay on floor 1 and go to the kitchen", ["onFloor(1)", "robotIn(kitchen)"], None),
    ("go up to floor 2 but do not enter the office", ["onFloor(2)", "robotIn(office)"], None),
    # a place gone to next is a step of its own, unless by the lift or the stairs
    ("go up to floor 2, go to the office", ["onFloor(2)", "robotIn(office)"], None),
    ("take the lift up to floor 2 and go to the office", ["robotIn(office)"], "onFloor(2)"),
])
def test_a_floor_said_on_the_way_to_a_thing_on_it_is_part_of_its_mention(office, sentence, atoms, covered):
    lifted = office.lift(sentence)
    assert [str(m.atom) for m in lifted.mentions] == atoms
    if covered is not None:
        assert any(covered in map(str, m.covers) for m in lifted.mentions)


def test_a_rooms_name_alone_is_no_switch_where_a_door_is_named_after_it(language_of):
    library = language_of("benchmarks/worlds/library_dev.json")
    lifted = library.lift("take the atlas to the archive, then close the archive door")
    assert [str(m.atom) for m in lifted.mentions] == ["itemIn(atlas,archive)", "archiveClosed"]


def test_a_name_two_devices_share_is_the_one_whose_thing_was_named_before_it(language_of):
    """"The door" of a library with two: the staff room's after the staff room is named;
    with nothing said before it, which one is not guessed (the lifting leaves it)."""
    library = language_of("benchmarks/worlds/library_dev.json")
    lifted = library.lift("box of returns to staff room close door after")
    assert [str(m.atom) for m in lifted.mentions] == ["itemIn(box,staff)", "staffClosed"]
    assert library.lift("open the door") is None


def test_a_floor_before_a_landmark_on_it_is_a_step_where_the_drone_flies_anywhere(language_of):
    # the drone world has no lifts: going up to floor 2 is a step, not the way to landmark 2
    drone = language_for(load_domain("drone"))
    lifted = drone.lift("go up to floor 2, go to landmark 2, then come back down to floor 1")
    assert [str(m.atom) for m in lifted.mentions] == ["robotOnFloor(2)", "robotAtLandmark(2)", "robotOnFloor(1)"]


def test_an_acronym_that_is_a_stop_word_names_its_thing_only_in_capitals(language_of):
    """The hospital's operating theatre is also "OR": "to the OR" is the theatre, and "the
    wheelchair or the tablet" names no theatre."""
    hospital = language_of("benchmarks/worlds/hospital.json")
    assert [str(m.atom) for m in hospital.lift("go to the OR within 30 seconds").mentions] == ["robotIn(theatre)"]
    lifted = hospital.lift("pick up the wheelchair or the tablet in 40 seconds")
    assert [str(m.atom) for m in lifted.mentions] == ["holding(wheelchair)", "holding(tablet)"]


def test_a_thing_said_right_before_there_is_taken_to_the_place_said_last(language_of):
    hotel = language_of("benchmarks/worlds/hotel.json")
    lifted = hotel.lift("tray to room 14 no later than 40 secs then kettle there too 45 secs after")
    assert [str(m.atom) for m in lifted.mentions] == ["itemIn(tray,r14)", "itemIn(kettle,r14)"]
    # "there" after no thing is no place said again ("go to room 12 and stay there")
    assert [str(m.atom) for m in hotel.lift("go to room 12 and stay there").mentions] == ["robotIn(r12)"]


def test_a_thing_and_the_place_it_is_taken_to_named_apart_join_in_one_step(language_of):
    """"Take the key, go to the roof garden": a link says the thing is taken there
    (``Link.TAKEN``), one step of where it lies; the same mentions linked ``THEN`` are
    holding it, then being there. A known formula is labelled either way, as it says."""
    flats = language_of("benchmarks/worlds/flats.json")
    lifted = flats.lift("please pick up the spare key, take it go roof garden, then go to the laundry room")
    assert [str(m.atom) for m in lifted.mentions] == ["holding(key)", "robotIn(roof)", "robotIn(laundry)"]
    steps = [Role.STEP] * 3
    delivered = compose(lifted, steps, [Link.TAKEN, Link.THEN], flats.domain)
    assert canonical(delivered) == canonical(parse("F[0,inf](itemIn(key, roof) & F[0,inf](robotIn(laundry)))"))
    held = compose(lifted, steps, [Link.THEN, Link.THEN], flats.domain)
    assert canonical(held) == canonical(parse(
        "F[0,inf](holding(key) & F[0,inf](robotIn(roof) & F[0,inf](robotIn(laundry))))"))
    assert labels(lifted, delivered, flats.domain) == (tuple(steps), (Link.TAKEN, Link.THEN))
    assert labels(lifted, held, flats.domain) == (tuple(steps), (Link.THEN, Link.THEN))
    # only a thing is taken, and only to a place
    assert compose(lifted, steps, [Link.THEN, Link.TAKEN], flats.domain) is None


def test_a_word_before_another_in_a_things_names_names_it_alone_only_where_it_modifies_nothing(language_of):
    """"day" of "day room", "morning" of "morning paper": alone they name the thing only
    where no other word follows that they may be modifying; the words of whose a name is
    ("Mrs Patel" of "Mrs Patel's room") name it only with a word of its names after them."""
    care = language_of("benchmarks/worlds/carehome.json")

    def atoms(sentence):
        return [str(m.atom) for m in care.lift(sentence).mentions]

    assert atoms("the day staff arrive soon, switch the kettle on") == ["kettleOn"]
    assert atoms("nan says the mornings r lonely, go to the lounge") == ["robotIn(lounge)"]
    assert atoms("Mrs Patel had a settled night, go to the lounge") == ["robotIn(lounge)"]
    assert atoms("go to mrs byrne room") == ["robotIn(room15)"]  # (the possessive typed without its 's)
    assert atoms("go to Mrs Patel's room") == ["robotIn(room12)"]
    assert atoms("bring the medication to the lounge") == ["itemIn(meds,lounge)"]
    library = language_of("benchmarks/worlds/library_dev.json")
    assert [str(m.atom) for m in library.lift("go up to level 3, then kids area").mentions] == [
        "onFloor(3)", "robotIn(kids)"]  # ("area": a word of every room's, so of this one's too)


def test_a_name_of_two_words_typed_as_one_and_a_switch_typed_plural_are_read():
    from pathlib import Path

    care = language_for(load_domain("benchmarks/worlds/carehome.json", Path(__file__).parent.parent.parent))
    assert [str(m.atom) for m in care.lift("go to the dayroom or the dining room").mentions] == [
        "robotIn(lounge)", "robotIn(dining)"]
    assert [str(m.atom) for m in care.lift("stay in the kitchen til the kettles on").mentions] == [
        "robotIn(kitchen)", "kettleOn"]


def test_an_ordinal_floor_a_world_names_in_its_own_words_is_the_level_it_says(language_of):
    """The care home's "first floor" is its level 2 (its `level_words`), not floor 1."""
    care = language_of("benchmarks/worlds/carehome.json")
    assert [str(m.atom) for m in care.lift("don't go up to the first floor until you've got the tea tray").mentions] \
        == ["onFloor(2)", "holding(teatray)"]
    assert [str(m.atom) for m in care.lift("go to the ground floor").mentions] == ["onFloor(1)"]


def test_a_name_of_two_words_is_read_put_with_of_and_after_its_owner_as_her_or_his(language_of):
    townhall = language_of("benchmarks/worlds/townhall.json")
    lifted = townhall.lift("Go first to records office, and then to office of the mayor.")
    assert [str(m.atom) for m in lifted.mentions] == ["robotIn(records)", "robotIn(mayor)"]
    lifted = townhall.lift("go see the mayor in her office")
    assert [str(m.atom) for m in lifted.mentions] == ["robotIn(mayor)"]
    # "her" with no owner named before it is nobody's office
    assert townhall.lift("go to her office") is None or not townhall.lift("go to her office").mentions


def test_a_word_of_a_things_english_names_it_alone_only_where_no_other_things_file_writes_it(language_of):
    """The data centre's file writes "tape" for the tape cartridge; "tape" of "tape library"
    is a word the reader takes from the room's English, so "the tape" is the cartridge."""
    datacentre = language_of("benchmarks/worlds/datacentre.json")
    lifted = datacentre.lift("Bring the Tape to the Loading Dock and leave it there")
    assert [str(m.atom) for m in lifted.mentions] == ["itemIn(tape,dock)"]
    # a word only of longer names, before "one", names the thing before it, not its own
    lifted = datacentre.lift("the tape cartridge, the backup one, can you pick that up")
    assert [str(m.atom) for m in lifted.mentions] == ["holding(tape)"]


@pytest.mark.parametrize("world, sentence, atoms", [
    ("townhall", "open archive door go in then close it again", ["archiveOpen", "robotIn(archive)", "archiveClosed"]),
    ("brewery", "Open door of cold store, but inside you don't go.", ["doorOpen", "robotIn(coldstore)"]),
    # a place named after "in" is where to go, not the door's room
    ("brewery", "open the cold store door and go in the taproom", ["doorOpen", "robotIn(taproom)"]),
    # no door named: "in" is no room
    ("brewery", "go to the taproom and wait in there", ["robotIn(taproom)"]),
])
def test_going_in_after_a_door_is_named_goes_into_the_room_it_leads_into(language_of, world, sentence, atoms):
    lifted = language_of(f"benchmarks/worlds/{world}.json").lift(sentence)
    assert [str(m.atom) for m in lifted.mentions] == atoms


def test_a_door_leads_into_the_room_beside_it_that_shares_its_name():
    from pathlib import Path

    root = Path(__file__).parent.parent.parent
    townhall = load_domain("benchmarks/worlds/townhall.json", root)
    assert {s.english: townhall.entered_through(s) for s in townhall.switches()}["archive door"] == "archive"
    assert all(townhall.entered_through(s) is None for s in townhall.switches() if s.english != "archive door")


def test_a_thing_taken_to_a_place_and_not_put_down_is_held_there(language_of):
    """The plain lifting (no thing taken anywhere) keeps each thing and the place it was taken
    to as a pair held at once, unless a word of order stands between them."""
    brewery = language_of("benchmarks/worlds/brewery.json")
    lifted = brewery.lift("Take keg to loading bay and stay holding it, driver takes from you.")
    assert [str(m.atom) for m in lifted.mentions] == ["itemIn(keg,loading)"]
    assert lifted.plain.carried == ((0, 1),)
    best = brewery.readings(lifted.plain)[0]
    assert canonical(best.formula) == canonical(parse("F[0,inf](holding(keg) & robotIn(loading))"))
    carehome = language_of("benchmarks/worlds/carehome.json")
    lifted = carehome.lift("grab the paper in 30 secs then get 2 the lounge in another 30")
    assert lifted.plain is None or lifted.plain.carried == ()


@pytest.mark.parametrize("sentence, atoms, taken_back", [
    ("go to the bakery, no wait, the deli first, then the bakery, and then come to the tills",
     ["robotIn(deli)", "robotIn(bakery)", "robotIn(checkouts)"], ["robotIn(bakery)"]),
    ("go to the deli or the, no, not the deli, the checkouts or customer service, either one",
     ["robotIn(checkouts)", "robotIn(custservice)"], ["robotIn(deli)", "robotIn(deli)"]),
    ("switch the coffee machine off, no, what am I saying, the freezer alarm, silence the freezer alarm",
     ["alarmOff", "alarmOff"], ["coffeeOff"]),
    ("turn the lights off, no, on", ["lightsOn"], ["lightsOff"]),
    # a thing of another kind than what is meant stays: the first aid kit is still taken
    ("go to the bakery with the first aid kit, no, the deli", ["holding(firstaidkit)", "robotIn(deli)"],
     ["robotIn(bakery)"]),
    # no marker, nothing taken back ("no rush" says no time limit)
    ("take the mop to the deli, no rush", ["itemIn(mop,deli)"], []),
])
def test_what_a_speaker_takes_back_is_no_mention(language_of, sentence, atoms, taken_back):
    lifted = language_of("benchmarks/worlds/supermarket.json").lift(sentence)
    assert [str(m.atom) for m in lifted.mentions] == atoms
    assert [str(m.atom) for m in lifted.taken_back] == taken_back


def test_a_bare_number_after_a_word_of_a_deadline_is_seconds_in_a_timed_world(language_of):
    theatre = language_of("benchmarks/worlds/theatre.json")
    lifted = theatre.lift("turn them on in 30 n also bring the glasses tray to the foyer in 90 dont care which first")
    assert [(t.seconds, t.kind) for t in lifted.times] == [(30, "within"), (90, "within")]
    assert [t.seconds for t in theatre.lift("Robot, you're on a thirty count. Go to the foyer.").times] == [30]
    assert [(t.seconds, t.kind) for t in theatre.lift("go to the green room. Forty-five on the clock.").times] == [
        (45, "within")]
    # a number a thing of the world has, or one that counts something, is no time
    hotel = language_of("benchmarks/worlds/hotel.json")
    assert hotel.lift("take the towels and leave them in 12, thanks").times == ()
    assert [t.seconds for t in hotel.lift("bring the kettle to room 14 in 30 more seconds").times] == [30]
    # an untimed world says no times
    assert language_of("benchmarks/worlds/brewery.json").lift("go to the taproom in 5 and wait").times == ()


def test_a_devices_state_words_include_its_files_holds_text_and_each_verbs_participle():
    from pathlib import Path

    root = Path(__file__).parent.parent.parent

    def words(world: str, device: str) -> dict:
        switch = next(s for s in load_domain(f"benchmarks/worlds/{world}.json", root).switches() if s.english == device)
        return {state: set(said) for state, (_, said) in switch.states.items()}

    shutter = words("supermarket", "roller shutter")  # holds: "the roller shutter is up" / "... is down"
    assert {"up", "raise", "raised"} <= shutter["open"] and {"down", "lower", "lowered"} <= shutter["closed"]
    assert "kill" in words("theatre", "smoke machine")["off"]  # (its phrase: "the smoke is killed")
    assert "opened" in words("datacentre", "hall a door")["open"]  # ("the door being opened")
    assert not words("theatre", "smoke machine")["off"] & {"switched", "turned"}  # (said of either state)
