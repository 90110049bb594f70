from pathlib import Path

import pytest

from dialoguestl.domain import load_domain
from dialoguestl.nl.lexicon import lexicon
from dialoguestl.nl.spelling import Speller
from dialoguestl.nl.understand import _known_phrases, _name_words


@pytest.fixture(scope="module")
def speller():
    world = load_domain("paper")
    return Speller(_known_phrases(world, world.training_phrases()), lexicon()["informal_spellings"],
                   lexicon()["sound_alikes"]["words"], _name_words(world))


@pytest.mark.parametrize(("typed", "meant"), [
    ("turn on teh lamp befor picking up the cube", "turn on the lamp before picking up the cube"),
    ("switch on the lmap", "switch on the lamp"),
    ("opne the door", "open the door"),
    ("turn of the fire", "turn off the fire"),  # a real word, out of place
    ("if the fire is on turn it of", "if the fire is on turn it off"),
    ("pls grab the purpel block", "please grab the purple block"),
    ("sit on the chiar", "sit on the chair"),
    ("if the dor is open, close it", "if the door is open, close it"),  # a rare word, out of place
    ("opne door, then get the cube", "open door, then get the cube"),  # "open the door": one word between
    ("do not plug in the charger wile the door is open", "do not plug in the charger while the door is open"),
    # a word split in two, as one
    ("um with in ten seconds", "um within ten seconds"),
    ("in what ever order you like, other wise", "in whatever order you like, otherwise"),
    # a word that sounds like the one meant, where only that one fits the words around it
    ("go too the door", "go to the door"),
    ("open the door and than plug in", "open the door and then plug in"),
    ("if your not plugged in", "if you are not plugged in"),
    ("if its of pick up the key", "if it is off pick up the key"),
    ("grab the key witch is yours", "grab the key which is yours"),  # no known phrase says "witch"
    ("switch the lamb on, then grab the purple cue", "switch the lamp on, then grab the purple cube"),  # autocorrect
])
def test_misspellings_are_mended(speller, typed, meant):
    assert speller.correct(typed)[0] == meant


@pytest.mark.parametrize("text", [
    "pick up the purple-colored cube",  # an inflection the dictionary lacks is still English
    "put it on the table",
    "go to (7,4) and wait there",
    "turn on the lamp, then pick up the purple cube",
    "whenever the lamp is on, no water",  # "no" is not a slip of "on"
    "stay off (2,3) until the key is yours",  # a common word, not a slip of "your"
    "put the key in its place",  # "its" where "it is" does not fit
    "go to your charger",
    "make sure it does not go off again",  # "off" is no slip of "of" ("let go of")
    "i would hate to see them scuffed",  # an autocorrected word stands for a thing's name only
    "the cat is behind the door, my kid wants it there",  # words the world does not have
])
def test_what_is_spelt_right_is_left_alone(speller, text):
    assert speller.correct(text) == (text, ())


def test_corrections_say_what_was_typed_and_where(speller):
    text, corrections = speller.correct("opne teh door")
    assert text == "open the door"
    assert [(c.start, c.end, c.typed, c.meant) for c in corrections] == [(0, 4, "opne", "open"), (5, 8, "teh", "the")]


@pytest.mark.parametrize("world", ["cleanup", "drone", "benchmarks/worlds/clinic.json", "benchmarks/worlds/warehouse.json",
                                   "benchmarks/worlds/office.json", "benchmarks/worlds/bakery.json"])
def test_a_word_of_the_worlds_own_names_is_never_corrected(world):
    """A room called "ward" is no slip of "warm"; "fl" is the floor, not "fly"."""
    from pathlib import Path

    from dialoguestl.domain import load_domain
    from dialoguestl.nl import language_for

    domain = load_domain(world, Path(__file__).parent.parent.parent)
    speller = language_for(domain).speller
    for word in sorted(speller.names):
        if word.isalpha():
            for frame in ("go to {} now", "{}", "please {} the"):
                text = frame.format(word)
                assert speller.correct(text)[0] == text, (world, text)


def test_a_word_between_two_of_the_worlds_names_is_meant_as_typed():
    """"the lights of meeting room" is where the lights are, not "the lights off"."""
    from pathlib import Path

    from dialoguestl.domain import load_domain
    from dialoguestl.nl import language_for

    speller = language_for(load_domain("benchmarks/worlds/office.json", Path(__file__).parent.parent.parent)).speller
    assert speller.correct("make the lights of meeting room on")[0] == "make the lights of meeting room on"
    assert speller.correct("turn the lights of")[0] == "turn the lights off"  # (at the end: the state)


@pytest.mark.parametrize(("typed", "meant"), [
    ("lanmark 1 then flor 2 then green", "landmark 1 then floor 2 then green"),  # not "for 2"
    ("get to 3rd flor", "get to 3rd floor"),
    ("go to the orange room then blew room", "go to the orange room then blue room"),  # sounds alike
    ("then a read room then landmark 1", "then a red room then landmark 1"),
    ("go to flaw too then the green room", "go to floor too then the green room"),  # as dictated
    ("then land mark one", "then landmark one"),  # a word split in two
])
def test_a_slip_of_a_word_of_the_world_is_that_word(typed, meant):
    from dialoguestl.nl import language_for

    language = language_for(load_domain("drone"))
    assert language.speller.correct(typed)[0] == meant


def test_a_common_word_is_no_slip_of_a_word_of_the_world_inside_it_only_at_its_end():
    """"had" is no "hand" with a letter dropped (a word this common is meant as typed); "light"
    is the flats' "hall lights" with its ending dropped."""
    from dialoguestl.nl import language_for

    speller = language_for(load_domain("benchmarks/worlds/flats.json", Path(__file__).parent.parent.parent)).speller
    assert speller.correct("he had a nap, go to the laundry room")[0] == "he had a nap, go to the laundry room"
    assert "lights" in speller.correct("open hall light, after that bring parcel to flat 3A")[0]


def test_an_english_word_is_no_slip_for_another_form_of_itself():
    """"bottled" is no slip for the brewery's "bottles" (of its "crate of bottles"), though one
    letter apart; a name's singular is still its plural ("hall light")."""
    from dialoguestl.nl import language_for

    speller = language_for(load_domain("benchmarks/worlds/brewery.json", Path(__file__).parent.parent.parent)).speller
    assert speller.correct("the bar has run out of bottled pale ale")[0] == "the bar has run out of bottled pale ale"
