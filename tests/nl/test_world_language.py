"""The language layer on worlds read from files: their things by name, colour and number,
and the commands of the published natural-language-to-LTL work ("via", "through", "stay
there", "the green room on the top floor"), learned from the files alone."""

import pytest

from dialoguestl.domain import load_domain
from dialoguestl.nl import language_for
from dialoguestl.nl.grounding import Grounder


@pytest.fixture(scope="module")
def drone():
    return load_domain("drone")


@pytest.fixture(scope="module")
def cleanup_read():
    return language_for(load_domain("cleanup")).understand


@pytest.fixture(scope="module")
def drone_read(drone):
    return language_for(drone).understand


def atoms(result):
    return [clause.top.text for clause in result.clauses]


@pytest.mark.parametrize("said, spelled", [
    ("go to the third floor", "go to the floor 3"),
    ("fly up to the 2nd level", "fly up to the floor 2"),
    ("reach landmark number 3", "reach the landmark 3"),
    ("visit landmark #2", "visit the landmark 2"),
    ("lm1 then lm3", "the landmark 1 then the landmark 3"),
    ("go to the first landmark, then the second one", "go to the landmark 1, then the landmark 2"),
    ("visit 3 landmarks", "visit 3 landmarks"),  # counted, not numbered
    ("first go to the red room", "first go to the red room"),  # an order word, not a floor
    # ordinals listed before a numbered thing, a plural noun before numbers: each of its kind
    ("visit either the second or third floor", "visit either the floor 2 or the floor 3"),
    ("the first, second and third floors", "the floor 1, floor 2 and the floor 3"),
    ("hit both landmarks 1 and 3", "hit both landmark 1 and the landmark 3"),
    ("landmark 1 then the 3rd 1", "the landmark 1 then the landmark 3"),  # ("the 3rd one", normalised)
    # a number's sound-alike after the noun, at the end of a phrase, as a dictation app writes it
    ("the orange room on floor to", "the orange room on the floor 2"),
    ("landmark won then floor too", "the landmark 1 then the floor 2"),
    ("go up to floor to the red room", "go up to floor to the red room"),  # (a preposition)
    # one that leads no phrase of its own is that number anywhere after the noun
    ("keep away from floor too until you reach landmark won", "keep away from the floor 2 until you reach the landmark 1"),
    ("go to the red room on floor too like", "go to the red room on the floor 2 like"),
    ("go to floor for", "go to floor for"),  # (no floor 4)
    ("go to the red room first, then the third floor", "go to the red room first, then the floor 3"),
])
def test_numbered_things_have_one_spelling(drone, said, spelled):
    assert Grounder(drone).name_numbers(said) == spelled


@pytest.mark.parametrize("sentence, expected", [
    ("fly to the top floor", ["robotOnFloor(3)"]),
    ("go to the ground floor", ["robotOnFloor(1)"]),
    ("head to landmark two", ["robotAtLandmark(2)"]),
    ("lm3", ["robotAtLandmark(3)"]),
    ("Please fly into a purple area", ["robotIn(purple)"]),
])
def test_the_worlds_things_by_name_colour_and_number(drone_read, sentence, expected):
    assert atoms(drone_read(sentence)) == expected


def test_a_thing_on_a_floor_is_both_at_once(drone_read):
    result = drone_read("go to the green room on the third floor")
    assert atoms(result) == ["robotIn(green)", "robotOnFloor(3)"]
    assert [(k.kind, k.first, k.second) for k in result.connectives] == [("while", 0, 1)]


@pytest.mark.parametrize("sentence", [
    "go to the red room via the blue room",
    "red via blue",
    "go to the red room through the blue room",
    "go to red room thru blue room",
])
def test_a_place_on_the_way_comes_first(cleanup_read, sentence):
    result = cleanup_read(sentence)
    assert atoms(result) == ["robotIn(red)", "robotIn(blue)"]
    assert result.order == ((1, 0),)


@pytest.mark.parametrize("sentence, atom", [
    ("go to the red room and stay there", "robotIn(red)"),
    ("green, stay there", "robotIn(green)"),
])
def test_stay_there_keeps_the_room_named(cleanup_read, sentence, atom):
    result = cleanup_read(sentence)
    assert atoms(result) == [atom] and result.clauses[0].persists


def test_going_to_one_room_then_another_is_two_trips(cleanup_read):
    result = cleanup_read("go to the green room then go to the blue room")
    assert atoms(result) == ["robotIn(green)", "robotIn(blue)"]
    assert result.order == ((0, 1),)


@pytest.mark.parametrize("sentence, target", [
    ("!blue until green", "!robotIn(blue) U[0,inf] robotIn(green)"),  # a bang denies
    ("blue / never yellow", "F[0,inf](robotIn(blue)) & G[0,inf](!robotIn(yellow))"),
    ("red > green > blue", "F[0,inf](robotIn(red) & F[0,inf](robotIn(green) & F[0,inf](robotIn(blue))))"),
    ("the robot makes it to the yellow room", "F[0,inf](robotIn(yellow))"),
    ("keep out of red until you have made it to the yellow room", "!robotIn(red) U[0,inf] robotIn(yellow)"),
    # a place passed on the way comes first
    ("go to the red room, passing through the blue room on the way",
     "F[0,inf](robotIn(blue) & F[0,inf](robotIn(red)))"),
    ("reach the red room by going through the blue room", "F[0,inf](robotIn(blue) & F[0,inf](robotIn(red)))"),
    # "avoid" typed after a name without a comma starts an order of its own
    ("go to landmark 3 avoid red rooms", "F[0,inf](robotAtLandmark(3)) & G[0,inf](!robotIn(red))"),
])
def test_typed_shorthand_and_idioms_are_read_by_the_beam_without_a_rewrite(sentence, target):
    """Once rewrites of their own ("!" as "not", "/" before a denial as a comma, ">" as an
    arrow, "make it to" as "reach", ", passing through" as "after passing through", a comma
    before "avoid"), now read from the sentence as typed."""
    from dialoguestl.dialogue import OracleUser, Session
    from dialoguestl.rl.planner import plan
    from dialoguestl.stl import canonical, parse

    world = load_domain("drone" if "landmark" in sentence else "cleanup")
    walk = list(plan(world, parse(target)).actions)
    result = Session(world, sentence, [walk], OracleUser(parse(target), world)).run()
    assert canonical(result.formula) == canonical(parse(target)) and not result.exchanges


@pytest.mark.parametrize("sentence, negated", [
    ("blue/green then yellow", [False, False, False]),
])
def test_typed_shorthand(cleanup_read, sentence, negated):
    assert [c.negated for c in cleanup_read(sentence).clauses] == negated


def test_every_thing_of_a_kind_is_each_of_them(drone_read):
    result = drone_read("visit all three landmarks in any order")
    assert atoms(result) == ["robotAtLandmark(1)", "robotAtLandmark(2)", "robotAtLandmark(3)"] and result.any_order


def test_every_thing_denied_is_each_denied(drone_read):
    result = drone_read("never enter all the rooms")
    assert atoms(result) == [f"robotIn({c})" for c in ("blue", "green", "orange", "purple", "red", "yellow")]
    assert all(c.negated for c in result.clauses)


def test_a_count_that_is_not_theirs_lists_nothing(read):
    assert read("Both things: lamp on, fire out").normalized.startswith("both things")


def test_wanting_someone_to_act_is_an_order(drone_read):
    result = drone_read("so I need you to get to an orange room and a purple room, doesn't matter which first")
    assert atoms(result) == ["robotIn(orange)", "robotIn(purple)"] and result.any_order


def test_a_worlds_own_words_are_read_as_the_words_they_stand_for(tmp_path):
    """A world file's ``language.words``: its people's verbs read as the language's ("loiter"
    is "stay"), in the forms the file lists; unlisted, the word is not understood so."""
    import json
    from importlib import resources

    from dialoguestl.dialogue import OracleUser, Session
    from dialoguestl.rl.planner import plan
    from dialoguestl.stl import canonical, parse

    text = json.loads(resources.files("dialoguestl.domain.world").joinpath("cleanup.json").read_text())
    text["language"] = {"abbreviations": {"rm": "room"}, "words": {"loiter": "stay", "loitering": "staying"}}
    path = tmp_path / "loitering.json"
    path.write_text(json.dumps(text))
    domain = load_domain(str(path))
    language = language_for(domain)
    lifted = language.lift("go to the green room and loiter there")
    assert " ".join(lifted.tokens) == "go to the green room and stay there"
    target = parse("F[0,inf](G[0,inf](robotIn(green)))")
    demo = list(plan(domain, target, {}).actions)
    result = Session(domain, "go to the green rm and loiter there", [demo], OracleUser(target, domain, {}), []).run()
    assert canonical(result.formula) == canonical(target)


def test_no_clause_begins_inside_a_name_of_the_world(language_of):
    """"from the cold store": the tagger takes "store" for a verb, but it is the second word of
    the brewery's "cold store"; the clause goes on (one task, not "store" on its own)."""
    brewery = language_of("benchmarks/worlds/brewery.json")
    assert brewery.vocabulary.inside_names(["from", "the", "cold", "store", "and", "go"]) == {3}
    result = brewery.understand("please fetch the hop box from the cold store and put it down in the brewhouse")
    assert [c.text for c in result.clauses][0].endswith("cold store")
