"""Answers sent at once, against a real server: one answer per question is kept, the
others are refused with the open question; an acknowledged answer is never lost."""

import threading

import httpx
import pytest

from tests.web.conftest import Server

SENTENCE = "Turn on the lamp, then pick up the purple cube"
DEMO = ["up"] * 5 + ["left"] * 3 + ["lampOn"] + ["right"] * 4 + ["pick:purpleCube"]


@pytest.fixture
def server(db, world, language):
    running = Server(db, world, language).start()
    yield running.url.rstrip("/")
    running.stop()


def test_parallel_answers_to_one_question_keep_exactly_one(server):
    with httpx.Client(base_url=server) as client:
        view = client.post("/api/sessions", json={"sentence": SENTENCE, "demos": [{"actions": DEMO}],
                                                  "settings": {"lamp": "off"}}).json()
        number, question = view["id"], view["question"]
    go = threading.Barrier(20)
    replies = [None] * 20

    def send(i):
        with httpx.Client(base_url=server, timeout=60) as own:
            go.wait()
            replies[i] = own.post(f"/api/sessions/{number}/answers",
                                  json={"answer": str(15 + i), "question": question["number"]})

    threads = [threading.Thread(target=send, args=(i,)) for i in range(20)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    codes = sorted(reply.status_code for reply in replies)
    assert codes == [200] + [409] * 19, codes
    kept = next(reply for reply in replies if reply.status_code == 200).json()
    with httpx.Client(base_url=server) as client:
        stored = client.get(f"/api/sessions/{number}").json()
    assert stored["exchanges"] == kept["exchanges"] and len(stored["exchanges"]) == 1  # the acknowledged one
    for reply in replies:
        if reply.status_code == 409:
            refusal = reply.json()
            assert refusal["error"].startswith(("question 1 was answered meanwhile", "question 1 is not the open one"))
            assert refusal["question"]["number"] == 2


def test_a_stale_tab_cannot_answer_the_next_question(server):
    with httpx.Client(base_url=server) as client:
        view = client.post("/api/sessions", json={"sentence": SENTENCE, "demos": [{"actions": DEMO}],
                                                  "settings": {"lamp": "off"}}).json()
        number = view["id"]
        first = client.post(f"/api/sessions/{number}/answers", json={"answer": "15", "question": 1})
        assert first.status_code == 200
        second_question = first.json()["question"]
        stale = client.post(f"/api/sessions/{number}/answers", json={"answer": "12", "question": 1})  # tab 2
        assert stale.status_code == 409
        assert stale.json()["error"] == (f"question 1 is not the open one: the dialogue now asks question 2, "
                                         f"{second_question['text']!r}")
        assert stale.json()["question"] == second_question
        assert client.get(f"/api/sessions/{number}").json()["exchanges"] == first.json()["exchanges"]
        done = client.post(f"/api/sessions/{number}/answers", json={"answer": "10", "question": 2}).json()
        assert done["result"]["formula"] == "F[0,15](lampOn & F[0,10](itemOnRobot(purpleCube)))"
        # taking back an answer that is no longer the last is refused too
        refused = client.delete(f"/api/sessions/{number}/answers/1")
        assert refused.status_code == 409 and "answer 1 is not the last one" in refused.json()["error"]
        assert client.delete(f"/api/sessions/{number}/answers/2").json()["status"] == "asking"
