"""The language layer's trace (``dialoguestl parse --trace``): which pass changed what, for
one sentence, and nothing else changed by tracing."""

import json

import pytest

from dialoguestl.cli import main
from dialoguestl.nl.trace import Step, tracing, watcher

SENTENCES = [
    "never touch the water until you have put out the fire",
    "pick up the cube, then go to the chair and stay there for 5 seconds",
    "Turn on the lamp before picking up the purple cube",
    "if the door is open, close it, otherwise pick up the key",
    "grab the green cube, hold it for 3 seconds, then sit on the chair",
]


@pytest.mark.parametrize("sentence", SENTENCES)
def test_a_traced_reading_is_the_reading(read, sentence):
    plain = read(sentence).to_json()
    with tracing() as steps:
        traced = read(sentence).to_json()
    assert traced == plain and steps and all(isinstance(step, Step) for step in steps)


def _found(steps, stage, name):
    return [step for step in steps if (step.stage, step.name) == (stage, name)]


def test_the_trace_names_the_pass_and_what_it_changed(read):
    with tracing() as steps:
        read("never touch the water until you have put out the fire")
    [assembled] = _found(steps, "split", "assemble")
    assert "clauses: 0 -> 2: {text='touch the water', negated=True" in assembled.changes[0]
    [until] = _found(steps, "relate", "not_until")  # "not A until B" is "B before A"
    assert "connective 0 kind: 'until' -> 'before'" in until.changes
    assert "clause 0 negated: True -> False" in until.changes
    with tracing() as steps:
        read("pick up the cube, then go to the chair and stay there for 5 seconds")
    [shared] = _found(steps, "split", "share_verbs")
    assert shared.changes == ("clause 2 text: 'there' -> 'be there'",)
    [merged] = _found(steps, "relate", "merge_repeats")  # staying at the chair is going there, kept
    assert merged.changes[0].startswith("clauses: 3 -> 2: ")


def test_a_pass_that_changes_nothing_is_not_in_the_trace(read):
    with tracing() as steps:
        read("Turn on the lamp before picking up the purple cube")
    assert [(step.stage, step.name) for step in steps] == [("split", "assemble"), ("ground", "rank")]


def test_untraced_a_watcher_looks_at_nothing():
    def state():
        raise AssertionError("the state was looked at")

    watcher("split", state)("a pass")  # (no tracing: nothing is read)
    with tracing() as steps:
        value = {"text": "a"}
        watch = watcher("normalize", lambda: value)
        value = {"text": "b"}
        watch("rewrite")
        watch("unchanged")
    assert steps == [Step("normalize", "rewrite", ("text: 'a' -> 'b'",))]


def test_parse_trace_prints_each_pass(capsys):
    assert main(["parse", "never touch the water until you have put out the fire", "--trace"]) == 0
    out = capsys.readouterr().out
    assert "pass        relate      not_until: " in out and out.index("pass ") < out.index("clause 0")
    assert main(["parse", "never touch the water until you have put out the fire", "--trace", "--json"]) == 0
    trace = json.loads(capsys.readouterr().out)["trace"]
    assert {"stage": "relate", "name": "not_until"}.items() <= trace[-1].items()
    assert main(["parse", "never touch the water until you have put out the fire", "--json"]) == 0
    assert "trace" not in json.loads(capsys.readouterr().out)
