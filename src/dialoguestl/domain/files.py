"""Reading the JSON files users hand in (demos, worlds, benchmarks), with one-line errors."""

from __future__ import annotations

import json
from pathlib import Path


def read_json(path: str | Path, what: str, error: type[Exception] = ValueError):
    """The parsed content of a JSON file; ``error`` names the ``what`` file and the fault."""
    try:
        return json.loads(Path(path).read_text())
    except FileNotFoundError:
        raise error(f"{what} file {str(path)!r} does not exist") from None
    except IsADirectoryError:
        raise error(f"{what} file {str(path)!r} is a folder") from None
    except UnicodeDecodeError:
        raise error(f"{what} file {str(path)!r} is not text") from None
    except json.JSONDecodeError as fault:
        raise error(f"{what} file {str(path)!r} is not valid JSON: {fault.msg} at line {fault.lineno}") from None
    except RecursionError:
        raise error(f"{what} file {str(path)!r} nests too deeply to read") from None
    except OSError as fault:  # a file inside a file, a name too long, no permission
        raise error(f"{what} file {short(path)!r} cannot be read: {fault.strerror or fault}") from None


def short(path: str | Path, width: int = 80) -> str:
    """A path for a message: a long one is cut in the middle."""
    text = str(path)
    return text if len(text) <= width else f"{text[: width // 2 - 2]}...{text[-(width // 2 - 2):]}"
