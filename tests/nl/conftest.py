import pytest

from dialoguestl.domain import load_domain
from dialoguestl.nl import language_for


@pytest.fixture(scope="session")
def paper():
    return load_domain("paper")


@pytest.fixture(scope="session")
def read(paper):
    """Understand a sentence in the paper domain (models load once per test session)."""
    language = language_for(paper)
    return language.understand


@pytest.fixture(scope="session")
def language_of():
    """The language of a world file of the repository (loaded once for the whole session)."""
    from functools import cache
    from pathlib import Path

    root = Path(__file__).parent.parent.parent

    @cache
    def load(path: str):
        return language_for(load_domain(path, root))

    return load
