import json

import pytest
from fastapi.testclient import TestClient

from dialoguestl.web import create_app
from tests.web.conftest import CUBE, LOCAL

FIRE = ["left", "left", "fireOff"]


def start(client, sentence="Pick up the purple cube", demos=None, settings=None):
    body = {"sentence": sentence, "demos": demos or [{"actions": CUBE, "positive": True}], "settings": settings or {}}
    return client.post("/api/sessions", json=body)


def answer(client, number, text, question=None):
    """Answer the open question (the one the session shows now, unless ``question`` says)."""
    if question is None:
        shown = client.get(f"/api/sessions/{number}").json().get("question")
        question = shown["number"] if shown else 1
    return client.post(f"/api/sessions/{number}/answers", json={"answer": text, "question": question})


def take_back(client, number):
    view = client.get(f"/api/sessions/{number}").json()
    return client.delete(f"/api/sessions/{number}/answers/{max(len(view['exchanges']), 1)}")


def test_the_page_and_its_files_are_served(client):
    page = client.get("/")
    assert page.status_code == 200 and 'id="sentence"' in page.text
    assert client.get("/static/app.js").status_code == 200
    world = client.get("/api/world").json()
    assert world["keys"]["ArrowUp"] == ["up"]
    assert world["settings"]["lamp"] == ["on", "off"]
    assert world["limits"] == {"sentence": 500, "steps": 500, "demos": 20}


def test_keys_become_the_action_that_does_something(client):
    at_cube = client.post("/api/world/step", json={"settings": {}, "actions": CUBE[:-1], "key": "p"})
    assert at_cube.json()["actions"] == CUBE
    lamp = client.post("/api/world/step", json={"settings": {"lamp": "off"}, "actions": ["up"] * 5 + ["left"] * 3,
                                                "key": "l"})
    assert lamp.json()["actions"][-1] == "lampOn"
    nothing_here = client.post("/api/world/step", json={"settings": {}, "actions": ["up"], "key": "p"})
    assert nothing_here.status_code == 422
    assert nothing_here.json() == {"error": "step 2: 'pick:key' at (3, 4): the key is at (0, 5)"}


def test_pictures_are_the_worlds_pngs(client):
    response = client.post("/api/world/picture", json={"settings": {"lamp": "off"}, "actions": ["up", "up"]})
    assert response.headers["content-type"] == "image/png"
    assert response.content.startswith(b"\x89PNG")
    assert response.content != client.post("/api/world/picture", json={"settings": {}, "actions": []}).content


@pytest.mark.parametrize("body, message", [
    ({"sentence": "x" * 501, "demos": [{"actions": CUBE}]}, "sentence: at most 500 characters, not 501"),
    ({"sentence": "   ", "demos": [{"actions": CUBE}]}, "sentence: string should have at least 1 character"),
    ({"sentence": "Pick it up", "demos": [{"actions": ["wait"] * 501}]}, "demos.0.actions: at most 500 steps, not 501"),
    ({"sentence": "Pick it up", "demos": []}, "demos: list should have at least 1 item after validation, not 0"),
    ({"sentence": "Pick it up", "demos": [{"actions": CUBE}], "colour": "red"}, "colour: extra inputs are not permitted"),
    ({"sentence": "Pick it up", "demos": [{"actions": CUBE, "positive": "maybe"}]},
     "demos.0.positive: input should be a valid boolean, unable to interpret input"),
    ({"sentence": "Pick it up", "demos": [{"actions": CUBE}, {"actions": ["up", "fly"], "positive": False}]},
     "negative demo 1: step 2: unknown action 'fly' at (3, 4)"),
    ({"sentence": "Pick it up", "demos": [{"actions": CUBE, "positive": False}]},
     "mark at least one demonstration as positive"),
    ({"sentence": "Pick it up", "demos": [{"actions": CUBE}], "settings": {"lamp": "dim"}},
     "start state: setting 'lamp' takes on or off, not 'dim'"),
])
def test_bad_sessions_get_one_line_saying_what_and_where(client, body, message):
    response = client.post("/api/sessions", json=body)
    assert response.status_code == 422
    assert response.json()["error"].startswith(message)
    assert client.get("/api/sessions").json() == []  # nothing half-made is stored


def test_a_body_that_is_not_json_is_named(client):
    response = client.post("/api/sessions", content=b"{bad", headers={"Content-Type": "application/json"})
    assert response.status_code == 422
    assert response.json()["error"].startswith("the request body is not valid JSON")


def test_the_dialogue_asks_keeps_a_bad_answer_out_and_finds_the_formula(client):
    view = start(client).json()
    assert view["status"] == "asking" and view["exchanges"] == []
    question = view["question"]
    assert (question["kind"], question["widget"]) == ("time", "number")

    bad = answer(client, view["id"], "soon")
    assert bad.status_code == 422
    assert bad.json()["error"] == (f"{question['text']} — please give a whole number of seconds, e.g. 10 (or "
                                   "'no limit', or 'does not apply')")
    assert client.get(f"/api/sessions/{view['id']}").json()["question"] == question  # still open, nothing lost

    done = answer(client, view["id"], "12").json()
    assert done["status"] == "done" and done["question"] is None
    assert done["exchanges"] == [{"kind": "time", "question": question["text"], "answer": "12"}]
    result = done["result"]
    assert result["formula"] == "F[0,12](itemOnRobot(purpleCube))"
    assert result["english"] == "Within 12 seconds the robot holds the purple cube."
    assert result["atoms"] == [{"atom": "itemOnRobot(purpleCube)", "english": "the robot holds the purple cube"}]
    demo = result["demos"][0]
    assert demo["positive"] and demo["satisfied"] and demo["robustness"] == 1.0
    assert demo["series"]["itemOnRobot(purpleCube)"] == [-7.0, -6.0, -5.0, -4.0, -3.0, -2.0, -1.0, 1.0]
    assert answer(client, view["id"], "3").status_code == 409
    assert client.get("/api/sessions").json()[0]["formula"] == result["formula"]


def test_an_answer_can_be_taken_back(client):
    view = start(client).json()
    answer(client, view["id"], "12")
    back = take_back(client, view["id"]).json()
    assert back["status"] == "asking" and back["exchanges"] == [] and back["result"] is None
    assert answer(client, view["id"], "20").json()["result"]["formula"] == "F[0,20](itemOnRobot(purpleCube))"
    empty = start(client).json()
    assert take_back(client, empty["id"]).status_code == 409


def test_a_restarted_server_continues_where_the_person_left_off(db, world, language):
    with TestClient(create_app(db, world, language), base_url=LOCAL) as first:
        number = start(first, "Turn on the lamp, then pick up the purple cube", settings={"lamp": "off"},
                       demos=[{"actions": ["up"] * 5 + ["left"] * 3 + ["lampOn"] + ["right"] * 4 + ["pick:purpleCube"]}]
                       ).json()["id"]
        asked = answer(first, number, "15").json()
    with TestClient(create_app(db, world, language), base_url=LOCAL) as second:
        again = second.get(f"/api/sessions/{number}").json()
        assert again["exchanges"] == asked["exchanges"] and again["question"] == asked["question"]
        while again["status"] == "asking":
            again = answer(second, number, "10").json()
        assert again["result"]["formula"] == "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"
        assert again["settings"] == {"lamp": "off"}


def test_two_sessions_do_not_see_each_others_answers(client):
    one = start(client).json()["id"]
    two = start(client, "Turn off the fire", [{"actions": FIRE}]).json()["id"]
    answer(client, one, "12")
    assert client.get(f"/api/sessions/{two}").json()["exchanges"] == []
    assert answer(client, two, "5").json()["result"]["formula"] == "F[0,5](fireOff)"
    assert client.get(f"/api/sessions/{one}").json()["result"]["formula"] == "F[0,12](itemOnRobot(purpleCube))"


def test_a_session_exports_as_json(client):
    number = start(client).json()["id"]
    answer(client, number, "12")
    response = client.get(f"/api/sessions/{number}/export")
    assert 'attachment; filename="dialoguestl-' in response.headers["content-disposition"]
    data = json.loads(response.content)
    assert data["sentence"] == "Pick up the purple cube"
    assert data["demos"] == [{"actions": CUBE, "positive": True}]
    assert data["answers"][0]["answer"] == 12
    assert data["result"]["formula"] == "F[0,12](itemOnRobot(purpleCube))"
    assert client.get("/api/sessions/404/export").json() == {"error": "there is no session 404"}


def test_a_policy_is_learned_in_the_background(client):
    number = start(client, "Turn off the fire", [{"actions": FIRE}]).json()["id"]
    assert client.post(f"/api/sessions/{number}/policy", json={}).status_code == 409  # no formula yet
    answer(client, number, "5")
    assert client.post(f"/api/sessions/{number}/policy", json={"steps": 10}).json()["error"].startswith(
        "steps: input should be greater than or equal to 1000")
    started = client.post(f"/api/sessions/{number}/policy", json={"steps": 20_000})
    assert started.status_code == 202 and started.json()["status"] == "running"
    client.app.state.trainer.wait(number, timeout=120)
    policy = client.get(f"/api/sessions/{number}/policy").json()
    assert policy["status"] == "done", policy
    assert policy["result"]["success"] is True
    assert policy["result"]["actions"] == FIRE == policy["result"]["optimum"]


def test_training_can_be_cancelled(client):
    number = start(client).json()["id"]
    answer(client, number, "12")
    client.post(f"/api/sessions/{number}/policy", json={"steps": 200_000})
    assert client.post(f"/api/sessions/{number}/policy", json={}).json()["error"] == (
        "a policy for this session is training already")
    assert client.delete(f"/api/sessions/{number}/policy").status_code == 200
    client.app.state.trainer.wait(number, timeout=60)
    policy = client.get(f"/api/sessions/{number}/policy").json()
    assert policy["status"] == "cancelled" and policy["done_steps"] < 200_000
    assert client.delete(f"/api/sessions/{number}/policy").status_code == 409


def test_each_question_comes_with_its_widget(client):
    which = start(client, "Pick up the cube").json()
    assert which["question"]["widget"] == "choice"
    assert which["question"]["choices"] == [{"value": "purpleCube", "label": "purple cube"},
                                            {"value": "greenCube", "label": "green cube"}]
    assert answer(client, which["id"], "red").json()["error"].endswith("please choose one of: purple cube, green cube")
    assert answer(client, which["id"], "purpleCube").json()["question"]["widget"] == "number"

    unclear = start(client, "Zorble the frobnicator").json()
    assert (unclear["question"]["kind"], unclear["question"]["widget"]) == ("paraphrase", "text")
    assert answer(client, unclear["id"], "  ").json()["error"].endswith("please type a phrase")
    reread = answer(client, unclear["id"], "pick up the purple cube").json()
    assert reread["exchanges"][0]["answer"] == "pick up the purple cube"
    assert reread["question"]["kind"] == "time"


def test_a_behaviour_to_label_is_sent_for_animation():
    from dialoguestl.dialogue import Question
    from dialoguestl.web.app import _question

    view = _question(Question("label", "Is this acceptable?", demo=("left", "fireOff")), 3)
    assert view == {"number": 3, "kind": "label", "text": "Is this acceptable?", "widget": "yesno", "choices": [],
                    "demo": ["left", "fireOff"]}


def test_a_session_of_another_world_is_named_not_replayed(client, db):
    from dialoguestl.web.store import Store

    number = Store(db).create("kitchen", "Make tea", {}, [{"actions": ["boil"], "positive": True}]).id
    response = client.get(f"/api/sessions/{number}")
    assert response.status_code == 409
    assert response.json()["error"] == (f"session {number} was made in the 'kitchen' world; this server runs 'paper' "
                                        "(dialoguestl serve --world kitchen)")


def test_a_task_the_demonstration_contradicts_fails_with_the_reason_and_keeps_the_input(client):
    view = start(client, "Turn off the fire").json()  # but the demonstration fetches the purple cube
    assert view["status"] == "failed" and view["question"] is None and view["result"] is None
    assert view["error"] == ("no formula fits both the sentence and the demonstrations: the closest, "
                             "F[0,tau1](fireOff), is ruled out by positive demo 1")
    assert view["sentence"] == "Turn off the fire" and view["demos"] == [{"actions": CUBE, "positive": True}]
    assert client.get("/api/sessions").json()[0]["status"] == "failed"


def test_taking_back_one_of_several_answers_is_stored(client, db, world, language):
    number = start(client, "Turn on the lamp, then pick up the purple cube", settings={"lamp": "off"},
                   demos=[{"actions": ["up"] * 5 + ["left"] * 3 + ["lampOn"] + ["right"] * 4 + ["pick:purpleCube"]}]
                   ).json()["id"]
    answer(client, number, "15")
    assert take_back(client, number).json()["status"] == "asking"
    with TestClient(create_app(db, world, language), base_url=LOCAL) as again:
        assert again.get(f"/api/sessions/{number}").json()["exchanges"] == []


def test_a_paraphrase_not_understood_is_asked_again_then_the_session_fails_and_stays_open(client):
    """The answer is stored before anything else: a session it cannot be replayed with
    must still open (as failed, saying why), so that the answer can be taken back."""
    number = start(client, "bop the flurble").json()["id"]
    again = answer(client, number, "blah blah").json()
    assert again["question"]["kind"] == "paraphrase"
    assert again["question"]["text"].startswith("I don't understand 'blah blah' either.")
    failed = answer(client, number, "12").json()
    assert failed["status"] == "failed" and failed["error"] == (
        "I could not understand 'bop the flurble' (nor 'blah blah', '12'); say the task in other words")
    assert client.get(f"/api/sessions/{number}").status_code == 200
    assert take_back(client, number).json()["question"]["text"].startswith("I don't understand 'blah blah'")
    assert answer(client, number, "pick up the purple cube").json()["question"]["kind"] == "time"


def test_a_defect_while_replaying_fails_the_session_instead_of_every_view(client, monkeypatch):
    from dialoguestl.dialogue import Session

    number = start(client).json()["id"]
    answer(client, number, "12")

    def broken(self):
        raise TypeError("not a formula: None")

    monkeypatch.setattr(Session, "run", broken)
    client.app.state.outcomes.clear()  # (as after a restart)
    view = client.get(f"/api/sessions/{number}")
    assert view.status_code == 200 and view.json()["status"] == "failed"
    assert view.json()["error"].startswith("internal error (TypeError) while replaying the answers")
    assert take_back(client, number).status_code == 200


def test_a_view_replays_the_dialogue_once_for_each_list_of_answers(client, monkeypatch):
    from dialoguestl.dialogue import Session

    runs = []
    run = Session.run
    monkeypatch.setattr(Session, "run", lambda self: runs.append(self.sentence) or run(self))
    number = start(client).json()["id"]
    for _ in range(3):
        assert client.get(f"/api/sessions/{number}").json()["question"]["kind"] == "time"
    assert len(runs) == 1
    answer(client, number, "12")
    assert client.get(f"/api/sessions/{number}").json()["status"] == "done"
    assert len(runs) == 2


def test_the_policy_of_a_session_that_never_trained_is_not_found(client):
    number = start(client).json()["id"]
    response = client.get(f"/api/sessions/{number}/policy")
    assert response.status_code == 404
    assert response.json() == {"error": f"session {number} has no policy yet (POST /api/sessions/{number}/policy "
                                        "trains one)"}


def test_a_failed_session_is_not_told_to_answer_its_questions(client):
    number = start(client, "Turn off the fire").json()["id"]  # the demonstration fetches the cube
    response = client.post(f"/api/sessions/{number}/policy", json={})
    assert response.status_code == 409
    assert response.json()["error"].startswith("this session found no formula (no formula fits both the sentence")
    assert response.json()["error"].endswith("take back an answer, or edit the task and start again")


def test_an_answer_from_a_tab_left_behind_is_shown_how_the_session_ended(client):
    number = start(client).json()["id"]
    answer(client, number, "12", question=1)  # the other tab
    stale = answer(client, number, "20", question=1)
    assert stale.status_code == 409
    assert stale.json()["error"] == ("this session has no open question; it is done: "
                                     "F[0,12](itemOnRobot(purpleCube))")
    assert stale.json()["session"]["result"]["formula"] == "F[0,12](itemOnRobot(purpleCube))"


def test_head_is_answered_as_get_without_a_body(client):
    for path in ("/", "/api/world", "/api/sessions", "/static/app.js"):
        head, get = client.head(path), client.get(path)
        assert head.status_code == 200 == get.status_code, path
        assert head.content == b"" and head.headers["content-type"] == get.headers["content-type"]


def test_the_sessions_come_a_page_at_a_time_newest_first(client):
    numbers = [start(client).json()["id"] for _ in range(5)]
    first = client.get("/api/sessions?limit=2").json()
    assert [s["id"] for s in first] == numbers[:-3:-1]
    older = client.get(f"/api/sessions?limit=2&before={first[-1]['id']}").json()
    assert [s["id"] for s in older] == numbers[-3:-5:-1]
    assert client.get("/api/sessions?limit=101").json()["error"] == "query.limit: input should be less than or equal to 100"


def test_requests_for_another_host_name_are_refused(db, world, language):
    """A page on another site that points its own name at this machine (DNS rebinding)
    must not read or make sessions: only the names the server was started for answer."""
    with TestClient(create_app(db, world, language), base_url="http://attacker.example") as client:
        assert client.get("/api/sessions").status_code == 400
        assert client.post("/api/sessions", json={"sentence": "x", "demos": [{"actions": CUBE}]}).status_code == 400
    for host in ("http://localhost:8000", "http://127.0.0.1:8000", "http://[::1]:8000"):
        with TestClient(create_app(db, world, language), base_url=host) as client:
            assert client.get("/api/sessions").status_code == 200, host
    with TestClient(create_app(db, world, language, hosts=["robot.lab"]), base_url="http://robot.lab") as client:
        assert client.get("/api/world").status_code == 200


def test_a_finished_training_frees_its_learner_without_waiting_for_the_cycle_collector(client, monkeypatch):
    """DQN, its replay buffer and its environments form reference cycles; the server grew
    by a replay buffer per training until a full collection came (which, with the language
    models loaded, may take many trainings)."""
    import gc
    import weakref

    from dialoguestl.rl import train as learning

    learners = []
    train = learning.train_dqn

    def recording(*args, **kwargs):
        trained = train(*args, **kwargs)
        learners.append(weakref.ref(trained.model))
        return trained

    monkeypatch.setattr(learning, "train_dqn", recording)
    number = start(client, "Turn off the fire", [{"actions": FIRE}]).json()["id"]
    answer(client, number, "5")
    gc.disable()
    try:
        client.post(f"/api/sessions/{number}/policy", json={})
        client.app.state.trainer.wait(number, timeout=120)
        assert client.get(f"/api/sessions/{number}/policy").json()["status"] == "done"
        assert learners and learners[0]() is None
    finally:
        gc.enable()
