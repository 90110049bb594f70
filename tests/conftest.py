from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def paper_tasks_file() -> Path:
    """The paper's 17 tasks, as the project carries them (benchmarks/paper/)."""
    return ROOT / "benchmarks" / "paper" / "tasks.json"
