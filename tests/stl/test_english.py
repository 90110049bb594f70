"""Golden-file test of the English rendering; UPDATE_GOLDEN=1 rewrites the file."""

import os
from pathlib import Path

import pytest

from dialoguestl.stl import Phrase, parse, to_english

GOLDEN = Path(__file__).parent / "golden" / "english.txt"

PHRASES = {
    "lampOn": Phrase("the lamp is on", "the lamp is not on"),
    "fireOn": Phrase("the fire is burning", "the fire is not burning"),
    "fireOff": "the fire is out",
    "doorOpen": "the door is open",
    "doorClosed": "the door is closed",
    "chargerPlugged": "the robot is charging",
    "robotAtWall": Phrase("the robot is on a wall", "the robot is off the walls"),
    "robotAtWater": "the robot is in water",
    "robotSittingOnChair": "the robot sits on the chair",
    "robotAt(7,4)": "the robot is at (7, 4)",
    "itemOnRobot(purpleCube)": "the robot holds the purple cube",
    "itemOnRobot(greenCube)": "the robot holds the green cube",
    "itemOnRobot(key)": "the robot holds the key",
}


def _cases() -> list[tuple[str, str]]:
    blocks = GOLDEN.read_text().strip().split("\n\n")
    return [tuple(block.split("\n=> ")) for block in blocks]


def test_golden_file_is_current():
    rendered = [(text, to_english(parse(text), PHRASES)) for text, _ in _cases()]
    if os.environ.get("UPDATE_GOLDEN"):
        GOLDEN.write_text("\n\n".join(f"{text}\n=> {english}" for text, english in rendered) + "\n")
    assert rendered == _cases()


@pytest.mark.parametrize("text", [text for text, _ in _cases()])
def test_every_atom_phrase_appears(text):
    english = to_english(parse(text), PHRASES)
    assert english[0].isupper() and english.endswith(".")
    for name, phrase in PHRASES.items():
        if name in text and "!" not in text:
            holds = phrase.holds if isinstance(phrase, Phrase) else phrase
            assert holds in english.lower()


def test_unknown_atom_falls_back_to_its_text():
    assert to_english(parse("F[0,3] robotAt(1,2)"), {}) == "Within 3 seconds robotAt(1,2) holds."
