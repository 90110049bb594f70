"""The language layer's data files: every section is read by the code (a section nothing
reads is a rule that silently does nothing), and the domain's words stay in the domain."""

import json
import re
from importlib import resources
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parent.parent.parent / "src" / "dialoguestl"
DATA = [PACKAGE / "nl" / "data" / name for name in ("lexicon.json", "operators.json", "rewrites.json")]


def _code() -> str:
    return "\n".join(path.read_text() for path in PACKAGE.rglob("*.py"))


@pytest.mark.parametrize("path", DATA, ids=lambda p: p.name)
def test_every_section_of_the_data_is_read(path):
    code = _code()
    sections = [key for key in json.loads(path.read_text()) if key != "about"]
    unread = [key for key in sections if not re.search(rf"""["']{re.escape(key)}["']""", code)]
    assert not unread, f"{path.name}: nothing reads {unread}"


def test_the_lexicon_has_one_list_per_concept():
    """A phrase in two lists of structure words would mean two things at once."""
    data = json.loads(resources.files("dialoguestl.nl").joinpath("data/lexicon.json").read_text())
    owner: dict[str, str] = {}
    clashes = []

    def walk(value, where):
        if isinstance(value, dict):
            for key, inner in value.items():
                if key != "about":
                    walk(inner, f"{where}.{key}" if where else key)
        elif isinstance(value, list):
            for phrase in value:
                if isinstance(phrase, str):
                    if phrase in owner and owner[phrase].split(".")[0] != where.split(".")[0]:
                        clashes.append((phrase, owner[phrase], where))
                    owner.setdefault(phrase, where)

    for section in ("connectives", "negating_connectives", "adverbs", "negators", "locative_negators", "fillers",
                    "any_order", "choice", "persisting", "persisting_at", "sequence_first", "beforehand", "reasons", "ignored"):
        walk(data[section], section)
    assert not clashes, clashes
