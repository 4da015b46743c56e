"""The lessons database: every lesson kept, with who gave it, when, from where, and whether it is undone.

One SQLite file beside the model (``MODEL.lessons.sqlite``; the standard library's
:mod:`sqlite3`, in WAL mode so that readers never wait for a writer). Its tables:

- ``lessons``: one row per lesson, never deleted: ``id`` (its number, 1, 2, ...), ``object``,
  ``noun``, ``poles`` (JSON: axis to pole), ``features`` (JSON: the model's features in its
  order, every digit kept), ``teacher``, ``time`` (UTC, ISO 8601), ``origin`` (``page``,
  ``play`` or ``ask``), ``game``, ``source`` (the table row or recordings folder), ``label``
  (JSON: the noun and poles the object's own table gave, if any, to tell a lesson that
  contradicts it), ``undone`` (the time it was undone, or NULL) and ``in_base`` (1 for lessons
  the starting model had learned already: those read from an old lessons CSV).
- ``meta``: the database's ``id`` (a random name the model file records), its ``revision``
  (one more with every lesson and every undo), the model's ``features`` and ``modalities``,
  and ``base``: the model file every lesson is learned onto (the model before the first lesson).

Writers take SQLite's own lock (``BEGIN IMMEDIATE``; other processes wait up to
``timeout`` seconds), so several processes teaching one model at once need no lock file. What
a writer does inside the transaction (learning, saving the model) happens before the commit:
an error rolls the lesson back, and a process killed at any point leaves the lesson whole or
not there at all.
"""

from __future__ import annotations

import contextlib
import json
import sqlite3
import time
import uuid
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

from ..errors import DataError
from .lessons import Lesson, now

__all__ = ["KeptLesson", "LessonsDB"]

# Statements run one by one inside the first write transaction (executescript would commit).
SCHEMA = """
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS lessons (
    id INTEGER PRIMARY KEY AUTOINCREMENT,
    object TEXT NOT NULL,
    noun TEXT NOT NULL,
    poles TEXT NOT NULL,
    features TEXT NOT NULL,
    teacher TEXT NOT NULL,
    time TEXT NOT NULL,
    origin TEXT NOT NULL,
    game TEXT NOT NULL,
    source TEXT NOT NULL,
    label TEXT NOT NULL DEFAULT '{}',
    undone TEXT,
    in_base INTEGER NOT NULL DEFAULT 0
);
"""
COLUMNS = ("id", "object", "noun", "poles", "features", "teacher", "time", "origin", "game", "source", "label",
           "undone", "in_base")
#: The database format this release writes and reads.
FORMAT = "coconcepts.lessons/1"


@dataclass(frozen=True)
class KeptLesson:
    """A lesson as the database keeps it: the lesson, its number, and its fate.

    Attributes
    ----------
    id : int
        Its number in the database (1 for the first).
    lesson : Lesson
    label : dict
        The object's noun and poles in its own table (``{"noun": ..., "poles": {...}}``), if any.
    undone : str or None
        When it was undone.
    in_base : bool
        Learned by the starting model already (read from an old lessons CSV).
    """

    id: int
    lesson: Lesson
    label: dict = field(default_factory=dict)
    undone: str | None = None
    in_base: bool = False


class LessonsDB:
    """The lessons database at ``path`` (see the module docstring), made by its first change.

    Parameters
    ----------
    path : path-like
    names, modalities : sequence of str
        The model's feature names and their modalities; a database of other features is refused.
    timeout : float
        Seconds a writer waits for another process's transaction.

    Raises
    ------
    DataError
        The path is a folder, not a database, of another format, or of other features.
    """

    def __init__(self, path, names, modalities, *, timeout: float = 30.0) -> None:
        self.path = Path(path)
        self.names = [str(n) for n in names]
        self.modalities = [str(m) for m in modalities]
        if self.path.is_dir():
            raise DataError("is a folder, not a lessons database; give a file with --lessons", file=str(self.path))
        if self.path.suffix.lower() == ".csv":
            raise DataError("a lessons database is an SQLite file (MODEL.lessons.sqlite); an old lessons CSV is "
                            "read into one once (Classroom's old_csv, or --lessons X.csv at the command line)",
                            file=str(self.path))
        self.timeout = timeout
        if self.exists:  # else it is made with the first change: a game that taught nothing writes nothing
            with self.reading() as connection:
                if self.made(connection):
                    self._check(connection)
                elif connection.execute("SELECT 1 FROM sqlite_master").fetchone() is not None:
                    # Tables, none ours: another SQLite file. One with no tables at all is being
                    # made by another process (in WAL already, its first transaction not committed).
                    raise DataError("not a lessons database (it has no 'meta' table)", file=str(self.path))

    @property
    def exists(self) -> bool:
        """Whether the database has been made (by a first lesson, or an old CSV read into it)."""
        return self.path.exists()

    # -- connections and transactions ------------------------------------------------------

    @contextlib.contextmanager
    def connect(self) -> Iterator[sqlite3.Connection]:
        """A connection to the database (WAL, full sync), closed at the end; SQLite's errors as one line."""
        try:
            connection = sqlite3.connect(self.path, timeout=self.timeout, isolation_level=None)
        except sqlite3.Error as exc:
            raise DataError(f"cannot open the lessons database ({exc})", file=str(self.path)) from None
        try:
            self._write_ahead(connection)
            connection.execute("PRAGMA synchronous=FULL")  # a lesson said "learned" survives a power cut
            yield connection
        except sqlite3.DatabaseError as exc:
            # Not a database, damaged, locked past the timeout, a full disk: said, never a traceback.
            raise DataError(f"not a lessons database, or it cannot be written ({exc})", file=str(self.path)) from None
        finally:
            connection.close()

    def _write_ahead(self, connection: sqlite3.Connection) -> None:
        """Put the database in WAL mode, waiting up to ``timeout`` for other connections.

        Turning a new file to WAL takes a lock that SQLite does not wait for (its busy timeout
        covers transactions, not this): two processes opening a new database at once would
        otherwise see "database is locked" at once. Once in WAL the mode is kept in the file and
        the pragma takes no lock.
        """
        deadline = time.monotonic() + self.timeout
        while True:
            try:
                connection.execute("PRAGMA journal_mode=WAL")
                return
            except sqlite3.OperationalError as exc:
                if "locked" not in str(exc) or time.monotonic() >= deadline:
                    raise
                time.sleep(0.01)

    @contextlib.contextmanager
    def writing(self) -> Iterator[sqlite3.Connection]:
        """A write transaction (SQLite's lock, across processes): committed at the end, rolled back on error.

        The first one makes the database (its tables and ``meta``), in the same transaction.
        """
        with self.connect() as connection:
            connection.execute("BEGIN IMMEDIATE")
            try:
                for statement in SCHEMA.split(";"):
                    if statement.strip():
                        connection.execute(statement)
                self._check(connection, new=True)
                yield connection
            except BaseException:
                connection.execute("ROLLBACK")
                raise
            connection.execute("COMMIT")

    def made(self, connection: sqlite3.Connection) -> bool:
        """Whether the database's tables are there (another process may be making it right now)."""
        return connection.execute("SELECT 1 FROM sqlite_master WHERE name = 'meta'").fetchone() is not None

    @contextlib.contextmanager
    def reading(self) -> Iterator[sqlite3.Connection]:
        """A read transaction: one snapshot of the database, never waiting for a writer (WAL).

        Before the database is made there is nothing to read: no file is made for a read.
        """
        if not self.exists:
            # Reading an absent file would make an empty one; an in-memory database reads as empty.
            connection = sqlite3.connect(":memory:")
            try:
                yield connection
            finally:
                connection.close()
            return
        with self.connect() as connection:
            connection.execute("BEGIN DEFERRED")
            try:
                yield connection
            finally:
                connection.execute("ROLLBACK")

    def _check(self, connection: sqlite3.Connection, *, new: bool = False) -> None:
        """A database of our format and the model's features; with ``new``, its ``meta`` written if empty."""
        if connection.execute("SELECT name FROM sqlite_master WHERE name = 'meta'").fetchone() is None:
            raise DataError("not a lessons database (it has no 'meta' table)", file=str(self.path))
        meta = self.meta(connection)
        if not meta:
            if not new:
                raise DataError("not a lessons database (its 'meta' table is empty)", file=str(self.path))
            connection.executemany("INSERT OR IGNORE INTO meta VALUES (?, ?)", [
                ("format", FORMAT), ("id", uuid.uuid4().hex), ("revision", "0"),
                ("features", json.dumps(self.names)), ("modalities", json.dumps(self.modalities)),
            ])
            return
        if meta.get("format") != FORMAT:
            raise DataError(f"a lessons database of format {meta.get('format')!r}; this coconcepts reads {FORMAT}",
                            file=str(self.path))
        if json.loads(meta["features"]) != self.names or json.loads(meta["modalities"]) != self.modalities:
            raise DataError("holds lessons of other features than the model's; give another --lessons file",
                            file=str(self.path))

    # -- reading ---------------------------------------------------------------------------

    def meta(self, connection: sqlite3.Connection | None = None) -> dict[str, str]:
        """The ``meta`` table but the base's text: ``id``, ``revision``, ``base_digest`` (once set), ..."""
        if connection is None:
            with self.reading() as fresh:
                return self.meta(fresh) if self.made(fresh) else {}
        return dict(connection.execute("SELECT key, value FROM meta WHERE key != 'base'").fetchall())

    def base_text(self, connection: sqlite3.Connection) -> str | None:
        """The base model's text (None before the first start)."""
        row = connection.execute("SELECT value FROM meta WHERE key = 'base'").fetchone()
        return None if row is None else row[0]

    def revision(self, connection: sqlite3.Connection | None = None) -> int:
        """How many changes (lessons and undos) the database has seen."""
        if connection is None:
            with self.reading() as fresh:
                return self.revision(fresh) if self.made(fresh) else 0
        return int(connection.execute("SELECT value FROM meta WHERE key = 'revision'").fetchone()[0])

    def lessons(self, connection: sqlite3.Connection | None = None, *, in_force: bool = False) -> list[KeptLesson]:
        """Every lesson in order (only those not undone with ``in_force``)."""
        if connection is None:
            with self.reading() as fresh:
                return self.lessons(fresh, in_force=in_force) if self.made(fresh) else []
        query = f"SELECT {', '.join(COLUMNS)} FROM lessons" + (" WHERE undone IS NULL" if in_force else "")
        return [self._kept(row) for row in connection.execute(query + " ORDER BY id")]

    def _kept(self, row) -> KeptLesson:
        import pandas as pd

        values = dict(zip(COLUMNS, row, strict=True))
        features = pd.Series(json.loads(values["features"]), index=self.names, dtype=float)
        lesson = Lesson(values["object"], features, values["noun"], json.loads(values["poles"]),
                        source=values["source"], game=values["game"], time=values["time"],
                        teacher=values["teacher"], origin=values["origin"])
        return KeptLesson(int(values["id"]), lesson, json.loads(values["label"]), values["undone"],
                          bool(values["in_base"]))

    # -- writing (inside :meth:`writing`) --------------------------------------------------

    def add(self, connection: sqlite3.Connection, lesson: Lesson, *, label: dict | None = None,
            in_base: bool = False) -> int:
        """Insert ``lesson``; returns its number. The revision goes up by one."""
        values = lesson.features.reindex(self.names).to_numpy(dtype=float)
        cursor = connection.execute(
            "INSERT INTO lessons (object, noun, poles, features, teacher, time, origin, game, source, label, in_base)"
            " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
            (lesson.object, lesson.noun, json.dumps(dict(lesson.poles)), json.dumps([float(v) for v in values]),
             lesson.teacher, lesson.time, lesson.origin, lesson.game, lesson.source, json.dumps(label or {}),
             int(in_base)),
        )
        self._bump(connection)
        return int(cursor.lastrowid)

    def undo(self, connection: sqlite3.Connection, number: int) -> KeptLesson:
        """Mark lesson ``number`` undone (it stays in the list); the revision goes up by one."""
        row = connection.execute(f"SELECT {', '.join(COLUMNS)} FROM lessons WHERE id = ?", (number,)).fetchone()
        if row is None:
            raise DataError(f"there is no lesson {number}", file=str(self.path))
        kept = self._kept(row)
        if kept.undone is not None:
            raise DataError(f"lesson {number} was undone already ({kept.undone})", file=str(self.path))
        connection.execute("UPDATE lessons SET undone = ? WHERE id = ?", (now(), number))
        self._bump(connection)
        return kept

    def set_base(self, connection: sqlite3.Connection, model_text: str, model_digest: str) -> None:
        """The model every lesson not ``in_base`` is learned onto (its text and digest)."""
        connection.executemany("INSERT OR REPLACE INTO meta VALUES (?, ?)",
                               [("base", model_text), ("base_digest", model_digest)])

    def clear_in_base(self, connection: sqlite3.Connection) -> None:
        """Every lesson is learned onto the base from now on (the base was fitted on the table alone)."""
        connection.execute("UPDATE lessons SET in_base = 0")
        self._bump(connection)

    def _bump(self, connection: sqlite3.Connection) -> None:
        connection.execute("UPDATE meta SET value = CAST(value AS INTEGER) + 1 WHERE key = 'revision'")
