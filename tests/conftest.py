from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def paper_dir() -> Path:
    """The paper's facts (../shared/paper beside the checkout)."""
    path = ROOT.parent / "shared" / "paper"
    if not path.exists():
        pytest.fail(f"the paper's files are missing: expected {path}")
    return path
