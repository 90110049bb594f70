"""Sessions in SQLite: the sentence, the demonstrations, every answer, the result, and
the policy learned for it. Each answer is written before the reply goes out, so a
restart of the server loses nothing that was answered; answers are written by compare
and set on the answers before them, so concurrent answers to one question keep exactly
one and refuse the rest, and nothing acknowledged is overwritten."""

from __future__ import annotations

import json
import sqlite3
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import datetime, timezone
from pathlib import Path

from dialoguestl.domain.files import short

SCHEMA = """
CREATE TABLE IF NOT EXISTS sessions (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    created TEXT NOT NULL,
    domain TEXT NOT NULL,
    sentence TEXT NOT NULL,
    settings TEXT NOT NULL,          -- JSON object: the start state's settings
    demos TEXT NOT NULL,             -- JSON list of {"actions": [...], "positive": bool}
    answers TEXT NOT NULL,           -- JSON list of {"kind", "question", "answer"}
    status TEXT NOT NULL,            -- asking, done or failed
    result TEXT,                     -- JSON: the formula, its English, what was ruled out
    error TEXT
);
CREATE TABLE IF NOT EXISTS policies (
    session_id INTEGER PRIMARY KEY REFERENCES sessions(id),
    status TEXT NOT NULL,            -- running, done, cancelled, failed, interrupted
    steps INTEGER NOT NULL,
    done_steps INTEGER NOT NULL,
    result TEXT,                     -- JSON: success, length, actions, optimum
    error TEXT,
    updated TEXT NOT NULL,
    phase TEXT                       -- what a running job is doing now ("planning: 1,000 states")
);
"""
POLICY_FIELDS = {"status", "done_steps", "result", "error", "phase"}  # what update_policy may change
# Columns added since the first schema, with their definitions: a file made before gets them.
ADDED = {"policies": {"phase": "TEXT"}}


def _now() -> str:
    return datetime.now(timezone.utc).isoformat(timespec="seconds")


@dataclass
class StoredSession:
    id: int
    created: str
    domain: str
    sentence: str
    settings: dict
    demos: list[dict]
    answers: list[dict] = field(default_factory=list)
    status: str = "asking"
    result: dict | None = None
    error: str | None = None


@dataclass
class StoredPolicy:
    session_id: int
    status: str
    steps: int
    done_steps: int
    result: dict | None = None
    error: str | None = None
    phase: str | None = None


class StoreError(ValueError):
    """A sessions file that cannot be used; names the file and why."""


class Store:
    """One SQLite file; one connection per call, writes serialised by a lock."""

    def __init__(self, path: str | Path) -> None:
        self.path = str(path)
        self.lock = threading.Lock()
        shown = short(path)
        if Path(self.path).is_dir():
            raise StoreError(f"sessions file {shown!r} is a folder; give a file name (e.g. sessions.sqlite3)")
        try:
            Path(self.path).parent.mkdir(parents=True, exist_ok=True)
            self._open()
        except sqlite3.DatabaseError as error:  # not SQLite, unreadable, locked
            reason = "is not an SQLite file" if "not a database" in str(error) else f"cannot be opened: {error}"
            raise StoreError(f"sessions file {shown!r} {reason}") from None
        except OSError as error:
            raise StoreError(f"sessions file {shown!r} cannot be made: {error.strerror or error}") from None

    def _open(self) -> None:
        """The schema, brought up to date; a policy that was training when the server stopped is marked so."""
        with self._connect() as db:
            db.executescript(SCHEMA)
            for table, columns in ADDED.items():
                present = {row["name"] for row in db.execute(f"PRAGMA table_info({table})")}
                for name, kind in columns.items():
                    if name not in present:
                        db.execute(f"ALTER TABLE {table} ADD COLUMN {name} {kind}")
            # Training runs in the server's process: one that was running is gone.
            db.execute("UPDATE policies SET status = 'interrupted', phase = NULL, updated = ? WHERE status = 'running'",
                       (_now(),))

    @contextmanager
    def _connect(self) -> Iterator[sqlite3.Connection]:
        db = sqlite3.connect(self.path, timeout=10)
        db.row_factory = sqlite3.Row
        try:
            with db:  # one transaction: committed, or rolled back on an error
                yield db
        finally:
            db.close()

    # --- sessions ---------------------------------------------------------------------

    def create(self, domain: str, sentence: str, settings: dict, demos: list[dict]) -> StoredSession:
        with self.lock, self._connect() as db:
            cursor = db.execute(
                "INSERT INTO sessions (created, domain, sentence, settings, demos, answers, status) "
                "VALUES (?, ?, ?, ?, ?, '[]', 'asking')",
                (_now(), domain, sentence, json.dumps(settings), json.dumps(demos)),
            )
            number = cursor.lastrowid
        return self.get(number)

    def get(self, number: int) -> StoredSession | None:
        with self._connect() as db:
            row = db.execute("SELECT * FROM sessions WHERE id = ?", (number,)).fetchone()
        if row is None:
            return None
        return StoredSession(
            row["id"], row["created"], row["domain"], row["sentence"], json.loads(row["settings"]),
            json.loads(row["demos"]), json.loads(row["answers"]), row["status"],
            json.loads(row["result"]) if row["result"] else None, row["error"],
        )

    def list(self, limit: int = 50, before: int | None = None) -> list[dict]:
        """The newest ``limit`` sessions, of those numbered below ``before`` if given."""
        with self._connect() as db:
            rows = db.execute(
                "SELECT id, created, sentence, status, result FROM sessions WHERE ? IS NULL OR id < ? "
                "ORDER BY id DESC LIMIT ?", (before, before, limit),
            ).fetchall()
        return [{"id": r["id"], "created": r["created"], "sentence": r["sentence"], "status": r["status"],
                 "formula": json.loads(r["result"])["formula"] if r["result"] else None} for r in rows]

    def add_answer(self, session: StoredSession, answer: dict) -> bool:
        """Append ``answer`` to the session if its answers are still those of ``session``
        (compare and set, so of concurrent answers to one question exactly one is kept);
        False if another answer came first. The outcome is cleared: it is replayed anew."""
        return self._change_answers(session, [*session.answers, answer])

    def take_back(self, session: StoredSession) -> bool:
        """Drop the last answer, if the answers are still those of ``session``."""
        return self._change_answers(session, session.answers[:-1])

    def _change_answers(self, session: StoredSession, answers: list[dict]) -> bool:
        with self.lock, self._connect() as db:
            cursor = db.execute(
                "UPDATE sessions SET answers = ?, status = 'asking', result = NULL, error = NULL "
                "WHERE id = ? AND answers = ?", (json.dumps(answers), session.id, json.dumps(session.answers)),
            )
        if cursor.rowcount == 1:
            session.answers = answers
        return cursor.rowcount == 1

    def save_outcome(self, session: StoredSession) -> None:
        """Store the status, result and error that ``session``'s answers lead to, unless
        the answers changed meanwhile (then the outcome belongs to other answers)."""
        with self.lock, self._connect() as db:
            db.execute(
                "UPDATE sessions SET status = ?, result = ?, error = ? WHERE id = ? AND answers = ?",
                (session.status, json.dumps(session.result) if session.result is not None else None, session.error,
                 session.id, json.dumps(session.answers)),
            )

    # --- policies ---------------------------------------------------------------------

    def start_policy(self, session_id: int, steps: int) -> None:
        with self.lock, self._connect() as db:
            db.execute(
                "INSERT OR REPLACE INTO policies (session_id, status, steps, done_steps, result, error, updated, phase) "
                "VALUES (?, 'running', ?, 0, NULL, NULL, ?, NULL)", (session_id, steps, _now()),
            )

    def update_policy(self, session_id: int, **fields) -> None:
        unknown = set(fields) - POLICY_FIELDS
        if unknown:
            raise ValueError(f"policies have no field {', '.join(sorted(unknown))}")
        if "result" in fields:
            fields["result"] = json.dumps(fields["result"]) if fields["result"] is not None else None
        names = ", ".join(f"{name} = ?" for name in fields)
        with self.lock, self._connect() as db:
            db.execute(f"UPDATE policies SET {names}, updated = ? WHERE session_id = ?",
                       (*fields.values(), _now(), session_id))

    def policy(self, session_id: int) -> StoredPolicy | None:
        with self._connect() as db:
            row = db.execute("SELECT * FROM policies WHERE session_id = ?", (session_id,)).fetchone()
        if row is None:
            return None
        return StoredPolicy(row["session_id"], row["status"], row["steps"], row["done_steps"],
                            json.loads(row["result"]) if row["result"] else None, row["error"], row["phase"])
