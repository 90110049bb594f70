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
