import pytest
from fastapi.testclient import TestClient

from dialoguestl.domain import load_domain
from dialoguestl.nl import language_for
from dialoguestl.web import create_app

CUBE = ["up", "up", "up", "up", "up", "right", "pick:purpleCube"]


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
    with TestClient(create_app(db, world, language)) as client:
        yield client
