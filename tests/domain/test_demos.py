import json

import numpy as np
import pytest

from dialoguestl.domain import DemoError, delayed_variants, load_demo, load_domain
from dialoguestl.stl import parse, satisfies


def test_delayed_variants_insert_idle_steps_in_every_gap():
    variants = list(delayed_variants(["a", "b"], "wait", delays=(1, 2)))
    assert variants[0] == (0, 1, ["wait", "a", "b"])
    assert (1, 2, ["a", "wait", "wait", "b"]) in variants
    assert variants[-1] == (2, 2, ["a", "b", "wait", "wait"])
    assert len(variants) == 6


def test_a_delay_can_break_a_deadline():
    world = load_domain("paper")
    demo = ["left", "left", "fireOff"]
    target = parse("F[0,3](fireOff)")
    verdicts = []
    for _, _, variant in delayed_variants(demo, world.idle_action, delays=(1,)):
        verdicts.append(satisfies(target, world.signals(world.replay(variant), target)))
    assert verdicts == [False, False, False, True]  # only waiting after the last action is fine


def test_batch_signals_pad_to_the_longest_trace():
    world = load_domain("paper")
    traces = [world.replay(["up"]), world.replay(["up", "up", "up"])]
    signals, lengths = world.batch_signals(traces, parse("F(robotAt(3,2))"))
    assert lengths.tolist() == [2, 4]
    assert signals["robotAt(3,2)"].shape == (2, 4)
    np.testing.assert_array_equal(signals["robotAt(3,2)"][1], [-3, -2, -1, 0])
    assert satisfies(parse("F(robotAt(3,2))"), signals, lengths).tolist() == [False, True]


def test_load_demo(tmp_path):
    path = tmp_path / "demo.json"
    path.write_text(json.dumps(["up", "left"]))
    assert load_demo(path) == ["up", "left"]
    path.write_text(json.dumps(["up", 7]))
    with pytest.raises(DemoError, match="step 2: 7 is not an action token"):
        load_demo(path)
    path.write_text(json.dumps({"up": 1}))
    with pytest.raises(DemoError, match="must hold a JSON list"):
        load_demo(path)
    path.write_text("[")
    with pytest.raises(DemoError, match="is not valid JSON"):
        load_demo(path)
    with pytest.raises(DemoError, match="does not exist"):
        load_demo(tmp_path / "nope.json")
    path.write_text(json.dumps(["wait"] * 501))
    with pytest.raises(DemoError, match="at most 500"):
        load_demo(path)
