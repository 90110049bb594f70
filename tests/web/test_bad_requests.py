"""Requests a person (or a script) can send that the app must refuse in the API's own
words: ``{"error": "..."}`` with a 4xx status, never a 500 or a trace."""

import pytest

from tests.web.conftest import CUBE
from tests.web.test_api import answer, start

JSON = {"Content-Type": "application/json"}


@pytest.mark.parametrize("route", ["", "/export", "/policy"])
def test_ids_past_sqlites_range_are_no_session(client, route):
    for number in (2**63, 2**63 - 1, 10**30, 0, -1):
        response = client.get(f"/api/sessions/{number}{route}")
        assert response.status_code == 404, (number, response.text)
        assert response.json() == {"error": f"there is no session {number}"}
    too_big = client.post(f"/api/sessions/{2**63}/answers", json={"answer": "12", "question": 1})
    assert too_big.status_code == 404


def test_an_answer_that_only_looks_like_digits_keeps_the_question(client):
    view = start(client).json()
    for text, hint in (("²", "please give a whole number of seconds"), ("١٢", "please give a whole number of seconds"),
                       ("9" * 500, "please give at most 100,000 seconds")):
        response = answer(client, view["id"], text)
        assert response.status_code == 422, response.text
        assert hint in response.json()["error"]
    assert client.get(f"/api/sessions/{view['id']}").json()["exchanges"] == []


@pytest.mark.parametrize(("method", "path", "status", "message"), [
    ("get", "/api/nothing", 404, "there is nothing at GET /api/nothing"),
    ("put", "/api/sessions", 405, "PUT is not allowed on /api/sessions (allowed: GET, POST)"),
    ("delete", "/api/world", 405, "DELETE is not allowed on /api/world"),
])
def test_routes_that_do_not_exist_answer_in_the_apis_words(client, method, path, status, message):
    response = getattr(client, method)(path)
    assert response.status_code == status
    assert response.json()["error"].startswith(message)


@pytest.mark.parametrize(("body", "message"), [
    (b'{"sentence": "\xff\xfe"}', "the request body is not UTF-8 text (byte 14)"),
    (b"[" * 100_000 + b"]" * 100_000, "the request body nests too deeply to read"),
])
def test_bodies_that_cannot_be_read(client, body, message):
    response = client.post("/api/sessions", content=body, headers=JSON)
    assert response.status_code == 400
    assert response.json() == {"error": message}


def test_a_body_past_the_limit_is_refused_before_it_is_parsed(client):
    huge = b'{"sentence": "' + b"x" * 5_000_000 + b'"}'
    response = client.post("/api/sessions", content=huge, headers=JSON)
    assert response.status_code == 413
    assert response.json() == {"error": "the request body is larger than 1,000,000 bytes"}

    def chunks():  # no Content-Length: counted as it arrives
        yield b'{"sentence": "'
        for _ in range(50):
            yield b"x" * 100_000
        yield b'"}'

    streamed = client.post("/api/sessions", content=chunks(), headers=JSON)
    assert streamed.status_code == 413
    assert client.get("/api/sessions").json() == []


def test_an_ordinary_large_session_fits(client):
    demos = [{"actions": ["wait"] * 493 + CUBE, "positive": True}] * 20  # the most a session holds
    response = client.post("/api/sessions", json={"sentence": "Pick up the purple cube", "demos": demos})
    assert response.status_code == 201, response.text
