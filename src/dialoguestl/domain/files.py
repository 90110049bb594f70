"""Reading the JSON files users hand in (demos, worlds, benchmarks), with one-line errors."""

from __future__ import annotations

import json
from pathlib import Path


MAX_BYTES = 20_000_000  # what a file read may hold: 200 times the largest benchmark file


def read_json(path: str | Path, what: str, error: type[Exception] = ValueError):
    """The parsed content of a JSON file of at most MAX_BYTES; ``error`` names the
    ``what`` file and the fault."""
    data = _read(path, what, error)
    if len(data) > MAX_BYTES:
        raise error(f"{what} file {short(path)!r} is larger than {MAX_BYTES // 1_000_000} MB")
    try:
        return json.loads(data.decode())
    except UnicodeDecodeError:
        raise error(f"{what} file {short(path)!r} is not text") from None
    except json.JSONDecodeError as fault:
        raise error(f"{what} file {short(path)!r} is not valid JSON: {fault.msg} at line {fault.lineno}") from None
    except RecursionError:
        raise error(f"{what} file {short(path)!r} nests too deeply to read") from None
    except ValueError:  # past the JSON grammar: a number of more than 4,300 digits
        raise error(f"{what} file {short(path)!r} holds a number too long to read") from None


def _read(path: str | Path, what: str, error: type[Exception]) -> bytes:
    """At most one byte more than MAX_BYTES of the file (a device such as /dev/zero never ends)."""
    try:
        with open(path, "rb") as file:
            return file.read(MAX_BYTES + 1)
    except FileNotFoundError:
        raise error(f"{what} file {short(path)!r} does not exist") from None
    except IsADirectoryError:
        raise error(f"{what} file {short(path)!r} is a folder") from None
    except OSError as fault:  # a file inside a file, a name too long, no permission
        raise error(f"{what} file {short(path)!r} cannot be read: {fault.strerror or fault}") from None


def short(path: str | Path, width: int = 80) -> str:
    """A path for a message: a long one is cut in the middle."""
    text = str(path)
    return text if len(text) <= width else f"{text[: width // 2 - 2]}...{text[-(width // 2 - 2):]}"
