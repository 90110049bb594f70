"""The web app on a world read from a file: the drone world's floors, drawn side by side,
its settings, and a dialogue that asks no time question."""

import io

import pytest
from PIL import Image
from fastapi.testclient import TestClient

from dialoguestl.domain import load_domain
from dialoguestl.nl import language_for
from dialoguestl.rl.planner import plan
from dialoguestl.stl import parse
from dialoguestl.web import create_app
from tests.web.conftest import LOCAL


@pytest.fixture(scope="module")
def drone():
    return load_domain("drone")


@pytest.fixture
def client(tmp_path, drone):
    with TestClient(create_app(tmp_path / "sessions.sqlite3", drone, language_for(drone)), base_url=LOCAL) as client:
        yield client


def test_the_world_its_settings_and_its_floors_side_by_side(client, drone):
    world = client.get("/api/world").json()
    assert world["name"] == "drone"
    assert world["settings"]["floor"] == ["1", "2", "3"] and "purple" in world["settings"]["room"]
    assert world["start"] == {"floor": "1"} and world["keys"]["PageUp"] == ["ascend"]
    picture = client.post("/api/world/picture", json={"settings": {"floor": "2"}, "actions": ["ascend"]})
    image = Image.open(io.BytesIO(picture.content))
    assert image.size[0] > 2.5 * image.size[1]  # three floor plans in a row


def test_a_dialogue_in_an_untimed_world_asks_no_time_question(client, drone):
    target = parse("F[0,inf](robotOnFloor(2) & F[0,inf](robotAtLandmark(2)))")
    body = {"sentence": "fly up to the second floor, then go to landmark 2",
            "demos": [{"actions": list(plan(drone, target).actions), "positive": True}], "settings": {}}
    view = client.post("/api/sessions", json=body).json()
    assert view["status"] == "done", view
    assert view["result"]["formula"] == str(target)
    assert view["exchanges"] == []


def test_a_reading_question_is_answered_with_the_choice_buttons(client, drone, monkeypatch):
    """Two readings the scorer cannot tell apart: the page offers each in English, and
    "none of these"; the button's value is the answer."""
    from dialoguestl.nl.reading import Role
    from dialoguestl.nl.scorer import Reading

    both = parse("F[0,inf](robotIn(orange)) & F[0,inf](robotAtLandmark(2))")
    ordered = parse("F[0,inf](robotIn(orange) & F[0,inf](robotAtLandmark(2)))")

    class Even:
        def readings(self, lifted, domain, embedder, most=8):
            return [Reading(f, 0.5, tuple(Role.STEP for _ in lifted.mentions), ()) for f in (both, ordered)]

    monkeypatch.setattr(client.app.state.language.model, "scorer", Even())
    body = {"sentence": "go through the orange room to landmark 2",
            "demos": [{"actions": list(plan(drone, ordered).actions), "positive": True}], "settings": {}}
    view = client.post("/api/sessions", json=body).json()
    question = view["question"]
    assert (question["kind"], question["widget"]) == ("reading", "choice")
    assert [c["label"] for c in question["choices"]][-1] == "none of these"
    chosen = next(c for c in question["choices"] if c["value"] == str(ordered))
    done = client.post(f"/api/sessions/{view['id']}/answers", json={"answer": chosen["value"], "question": 1}).json()
    assert done["result"]["formula"] == str(ordered)


def test_a_delivery_through_a_lift_and_a_door_in_the_example_office(tmp_path):
    """The README's example world on the page: its door's actions have a key, a delivery's
    dialogue ends with where the item lies, and the picture shows the door opened."""
    from pathlib import Path

    office = load_domain(str(Path(__file__).parents[2] / "examples" / "small_office.json"), Path.cwd())
    with TestClient(create_app(tmp_path / "s.sqlite3", office, language_for(office)), base_url=LOCAL) as client:
        world = client.get("/api/world").json()
        assert ["openDoor", "closeDoor"] in world["keys"].values()
        target = parse("F[0,inf](itemIn(laptop, meeting))")
        walk = list(plan(office, target).actions)
        body = {"sentence": "take the laptop to the meeting room", "demos": [{"actions": walk, "positive": True}],
                "settings": {}}
        view = client.post("/api/sessions", json=body).json()
        assert view["status"] == "done" and view["result"]["formula"] == str(target), view
        # just before and just after opening: the robot stands still, only the door changes
        pictures = [client.post("/api/world/picture", json={"settings": {}, "actions": walk[:n]}).content
                    for n in (walk.index("openDoor"), walk.index("openDoor") + 1)]
        assert pictures[0] != pictures[1]
