import pytest


@pytest.mark.parametrize(("sentence", "normalized", "taken_back"), [
    # a name replaces the last name ("one" is the noun it replaces)
    ("Grab the green cube, no wait, the purple one, in under twelve seconds",
     "grab the purple cube, in under 12 seconds", "the green cube"),
    ("lift the purple, no, the green cube", "lift the green cube", "the purple"),
    ("Turn the lamp off, no, sorry, the fire, within five seconds", "turn the fire off, within 5 seconds", "the lamp"),
    ("grab the purple cube no wait the green one", "grab the green cube", "the purple cube"),
    # a number the last number, a place the last place
    ("plug in within, um, ten, no, six seconds", "plug in within, um, 6 seconds", "10"),
    ("Get to square 4,7, sorry, 7,4, in ten seconds", "get to square (7,4), in 10 seconds", "(4,7)"),
    ("Put the green cube down at (1,3), wait, no, at (3,1), within 35 seconds",
     "put the green cube down at (3,1), within 35 seconds", "at (1,3)"),
    # anything else the clause before it, or the connective if nothing was said since
    ("Stay off the water, sorry, I mean stay off the walls, the whole time", "stay off the walls, the whole time",
     "stay off the water"),
    ("open the door and keep it shut, no, keep it open", "open the door and keep it open", "keep it shut"),
    # a pronoun in what is meant names what the clause taken back named
    ("If the fire's off, wait, I mean if it's on, douse it", "if the fire is on, douse it", "if the fire is off"),
    ("put out the fire. Otherwise - no wait, let me say it right - if it is out, grab the key",
     "put out the fire. if it is out, grab the key", "otherwise"),
])
def test_a_repair_replaces_what_it_takes_back(read, sentence, normalized, taken_back):
    understanding = read(sentence)
    assert understanding.normalized == normalized
    assert [r.taken_back for r in understanding.repairs] == [taken_back]


@pytest.mark.parametrize("sentence", [
    "pick up the key, no water though",  # "no" not set off by commas
    "Never touch the walls. NEVER, I mean it!",  # emphasis
    "flip the lamp on, or, I mean, you could light the fire instead",  # a hedge after a connective
    "If it's burning, I mean, put it out",  # "i mean" set off on both sides: a hedge
    "No, wait for the door to open",  # nothing said before it to take back
])
def test_words_of_a_repair_that_take_nothing_back(read, sentence):
    assert read(sentence).repairs == ()


def test_an_apology_about_the_speaker_takes_nothing_back(read):
    result = read("fetch the green cube. Sorry, I'm mumbling, it's late.")
    assert [c.top.text for c in result.clauses] == ["itemOnRobot(greenCube)"] and not result.repairs


@pytest.mark.parametrize(("words", "markers"), [
    ("go to the bakery , no wait , the deli first", [(4, 8)]),
    ("go to the deli , no , hang on , the checkouts , sorry , get to the checkouts", [(4, 10), (12, 15)]),
    # after a connective only a phrase is a repair ("or, actually, ..." widens); "no" alone needs commas
    ("get the price gun , or actually the delivery note", []),
    ("take the mop to the deli , no rush", []),
    ("hello , sorry , could you take the mop", [(1, 4)]),
])
def test_a_sentences_words_give_each_repairs_marker_and_what_is_meant(words, markers):
    from dialoguestl.nl.understand import shared_model

    assert shared_model().repairer.markers(words.split()) == markers
