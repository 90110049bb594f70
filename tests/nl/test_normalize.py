import json
from importlib import resources

import pytest

from dialoguestl.nl import InputError, normalize


@pytest.mark.parametrize(
    ("sentence", "expected"),
    [
        ("Always don\u2019t hit into walls", "always do not hit into walls"),
        ("You can't touch it, it's hot", "you can not touch it, it is hot"),
        ("Go to location (7, 4)", "go to location (7,4)"),
        ("go to 7,4", "go to (7,4)"),
        ("go to 7 4 take green cube", "go to (7,4) take green cube"),
        ("put it down at three one, then wait 3 5 seconds", "put it down at (3,1), then wait 3 5 seconds"),
        ("Go to location seven four", "go to location (7,4)"),
        ("move to x=7, y=4", "move to (7,4)"),
        ("reach [7 , 4]", "reach (7,4)"),
        ("go to x 7 y 4", "go to (7,4)"),
        ("the cell with x-coordinate 7 and y-coordinate 4", "the cell with (7,4)"),
        ("go to column 7, row 4", "go to (7,4)"),
        ("go to row 4, column 7", "go to (7,4)"),
        ("within fifteen seconds", "within 15 seconds"),
        # "one" that stands for a thing stays a word; a number of seconds does not
        ("grab the purple one and then sit, in one second", "grab the purple one and then sit, in 1 seconds"),
        ("one of the cubes, that one", "one of the cubes, that one"),
        ("the top-left one or whichever one applies", "the top left one or whichever one applies"),
        ("go in 12 seconds to one corner of the room", "go in 12 seconds to one corner of the room"),
        ("the green cube in one second", "the green cube in 1 seconds"),
        # words said again for emphasis, on their own, are said once
        ("It stays open, OPEN, until you have the key, ten seconds, TEN!", "it stays open, until you have the key, 10 seconds"),
        ("plug in, plug IN! go to (1,1), (1,1)", "plug in! go to (1,1)"),
        ("never, never go in the water, go to (2,5) or (3,5)", "never, never go in the water, go to (2,5) or (3,5)"),
        ("in 10 s", "in 10 seconds"),
        ("in 5secs", "in 5 seconds"),
        ("for one thousand five hundred seconds", "for 1500 seconds"),
        ("within twenty-one sec", "within 21 seconds"),
        ("in 2 minutes", "in 120 seconds"),
        ("in a minute", "in 60 seconds"),
        ("within a minute and a half", "within 90 seconds"),  # (not "60 seconds and a half")
        ("in one and half minute, any order", "in 90 seconds, any order"),  # (the article left out)
        ("a minute and half", "90 seconds"),
        ("in a quarter of a minute", "in 15 seconds"),
        ("for three quarters of a minute", "for 45 seconds"),
        ("Open the door and then charge yourself!!", "open the door and then charge yourself"),
        ("grab a cube", "grab a cube"),
        ("Choose between sitting down and opening the door", "sitting down or opening the door"),
        ("Do not open the oven without switching it off first", "do not open the oven before switching it off"),
        ("The oven, if hot, should be switched off", "if the oven is hot, the oven should be switched off"),
        ("It would be great if you could open the door", "open the door"),
        ("If possible, open the door", "open the door"),
        ("Open the door, if you don't mind", "open the door"),
        ("If you could open the door, that would be great", "open the door"),
        ("I was wondering if you could open the door", "open the door"),
        ("Why don't you open the door?", "open the door"),
        ("otherwise it should pick up the box", "otherwise should pick up the box"),
        ("if it is open, it should be shut", "if it is open, it should be shut"),
        ("If the door is open, I would appreciate it if you closed it", "if the door is open, closed it"),
        ("If you happen to see that the door is open, close it", "if you see that the door is open, close it"),
        ("Check within 10 seconds whether the door is open, and if so close it",
         "within 10 seconds if the door is open, close it"),
        # a list's steps on one line: each next number ends the step before
        ("1) open the door 2) never pick up the key", "open the door. never pick up the key"),
        ("1. go to the fire 2. switch it off 3. take the key", "go to the fire. switch it off. take the key"),
        ("step 1 go to (2,3) step 2 sit", "go to (2,3). sit"),
        ("wait 2. then sit", "wait 2. then sit"),
        ("go to the door 2) then sit", "go to the door 2) then sit"),
        ("go to one of these: 1) the chair 2) the door", "go to one of these: the chair. the door"),
    ],
)
def test_normal_forms(sentence, expected):
    assert normalize(sentence).text == expected


@pytest.mark.parametrize(("sentence", "message"), [("", "empty"), ("   ", "empty"), ("?!", "no words"), ("x" * 501, "at most 500")])
def test_unreadable_input(sentence, message):
    with pytest.raises(InputError, match=message):
        normalize(sentence)


def _rewrite_examples():
    data = json.loads(resources.files("dialoguestl.nl").joinpath("data/rewrites.json").read_text())
    for section in ("contractions", "phrasings"):
        for number, entry in enumerate(data[section]):
            for typed, expected in entry["examples"]:
                yield pytest.param(typed, expected, id=f"{section}[{number}]: {typed}")
    for typed, expected in data["numbers"]["examples"]:
        yield pytest.param(typed, expected, id=f"numbers: {typed}")


@pytest.mark.parametrize(("typed", "expected"), list(_rewrite_examples()))
def test_every_rewrite_does_what_its_examples_say(typed, expected):
    assert normalize(typed).text == expected


def test_coordinates_are_read_only_where_the_world_names_cells():
    assert normalize("visit landmarks 1, 2 and 3", cells=False).text == "visit landmarks 1, 2 and 3"
    assert normalize("visit landmarks 1, 2 and 3").text == "visit landmarks (1,2) and 3"  # (the paper's world)


@pytest.mark.parametrize(("message", "task"), [
    ("Dear Robbie,\nPlease take the agendas to the chamber.\nKind regards,\nMargaret Hollis\nTown Clerk",
     "please take the agendas to the chamber"),
    ("Good morning Robbie,\nThe Mayor would like you in her office.\nWith thanks,\nM. Hollis, Town Clerk",
     "the mayor would like you in her office"),
    ("Dear Robbie, please go to the cafe. Many thanks, Margaret Hollis", "please go to the cafe"),
    # a greeting's line is one with a comma or names in capitals after it; a sign-off in one
    # line has its name in capitals: else what is said is the task
    ("hey go to the kitchen\nthen the lobby", "hey go to the kitchen then the lobby"),
    ("Go to the lobby. Thanks, go to the kitchen", "go to the lobby. thanks, go to the kitchen"),
])
def test_a_letters_greeting_and_sign_off_are_no_part_of_the_task(message, task):
    assert normalize(message).text == task


@pytest.mark.parametrize(("said", "seconds"), [
    ("two and a half minutes", "150 seconds"), ("2 minutes and a half", "150 seconds"),
    ("two minute and half", "150 seconds"), ("a minute and a half", "90 seconds"),
])
def test_minutes_and_a_half_either_way_round(said, seconds):
    assert normalize(f"bring it within {said}").text == f"bring it within {seconds}"
