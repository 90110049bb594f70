from __future__ import annotations

import socket
import threading
from pathlib import Path

import pytest
import uvicorn
from fastapi.testclient import TestClient

from dialoguestl.domain import load_domain
from dialoguestl.nl import language_for
from dialoguestl.web import create_app

CUBE = ["up", "up", "up", "up", "up", "right", "pick:purpleCube"]
LOCAL = "http://127.0.0.1"  # a host name the app answers to (not TestClient's "testserver")


@pytest.fixture(scope="session")
def world():
    return load_domain("paper")


@pytest.fixture(scope="session")
def language(world):
    return language_for(world)


@pytest.fixture
def db(tmp_path):
    return tmp_path / "sessions.sqlite3"


@pytest.fixture
def client(db, world, language):
    with TestClient(create_app(db, world, language), base_url=LOCAL) as client:
        yield client


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


class Server:
    """The app on a port of this machine, in a thread; it can be stopped and started
    again on the same port and file, as a server restart."""

    def __init__(self, db: Path, world, language) -> None:
        self.db, self.world, self.language = db, world, language
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}/"

    def start(self) -> Server:
        app = create_app(self.db, self.world, self.language)
        self.server = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=self.port, log_level="warning"))
        self.thread = threading.Thread(target=self.server.run, daemon=True)
        self.thread.start()
        while not self.server.started:
            if not self.thread.is_alive():
                pytest.fail("the web server did not start")
            self.thread.join(0.05)
        return self

    def stop(self) -> None:
        self.server.should_exit = True
        self.thread.join(10)
