"""Lessons: what a person taught the robot about one object, and the lessons file that keeps them.

A lesson is one object's features with the noun and the poles a person gave for it. The lessons
file is a feature table (``coconcepts fit lessons.csv`` reads it as it is): one row per lesson,
``object`` and ``trial`` (the object's lesson number, so that an object taught twice is two
trials of one object, never split across folds), ``noun``, ``axis:<pole>-<pole>``, the features
as ``<modality>:<name>`` with every digit kept, then ``meta:source`` (the table row or recordings
folder the features came from), ``meta:game`` and ``meta:time`` (UTC, ISO 8601).

Each lesson is written the moment it is given: under a lock file (so that two games teaching at
once, in threads or in processes, never lose each other's rows) the file is read, the row added
and the whole file written anew atomically (:func:`coconcepts.data.atomic.atomic_write`), so a
game killed at any moment leaves the file as it was before the lesson or after it, never half.
"""

from __future__ import annotations

import contextlib
import fcntl
import threading
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pandas as pd

from ..data.atomic import atomic_write
from ..data.table import FeatureTable
from ..data.vocabulary import Axis, check_word
from ..errors import DataError, VocabularyError

__all__ = ["Lesson", "LessonsFile", "lessons_frame", "lessons_table", "now"]

SOURCE, GAME, TIME = "meta:source", "meta:game", "meta:time"


def now() -> str:
    """The time of a lesson: UTC, ISO 8601, to the second."""
    return datetime.now(UTC).isoformat(timespec="seconds")


@dataclass(frozen=True)
class Lesson:
    """One object, taught.

    Attributes
    ----------
    object : str
        The object's id.
    features : Series of shape (n_features,)
        Its features, named as the model's.
    noun : str
        The noun the person gave (or confirmed).
    poles : mapping of str to str
        Axis name (``"hard-soft"``) to the pole the person gave; axes not given are unknown.
    source : str
        Where the features came from (``"objects.csv#box_01"``, a recordings folder).
    game : str
        Which game taught it (``"describe"``, ``"questions"``, ``"ask"``, ...).
    time : str
        When, UTC ISO 8601.
    """

    object: str
    features: pd.Series
    noun: str
    poles: Mapping[str, str] = field(default_factory=dict)
    source: str = ""
    game: str = ""
    time: str = field(default_factory=now)

    def __post_init__(self) -> None:
        noun = check_word(self.noun, "noun")
        if not str(self.object).strip():
            raise DataError("a lesson needs the object's id")
        for axis_name, pole in self.poles.items():
            axis = Axis.parse(axis_name)
            if pole not in axis.poles:
                raise VocabularyError(f"{pole!r} is not a pole of the axis {axis.name!r}")
            if pole == noun:
                raise VocabularyError(f"{noun!r} cannot be both the noun and an adjective")
        values = np.asarray(self.features, dtype=float)
        if not np.isfinite(values).all():
            raise DataError(f"the features of {self.object!r} are not all finite")


def lessons_frame(lessons: list[Lesson], names, modalities) -> pd.DataFrame:
    """The lessons as feature-table columns (see the module docstring), trials numbered from 1.

    The trial numbers here count within ``lessons``; :class:`LessonsFile` numbers them within
    the whole file.
    """
    axes = list(dict.fromkeys(name for lesson in lessons for name in lesson.poles))
    rows = []
    seen: dict[str, int] = {}
    for lesson in lessons:
        seen[lesson.object] = seen.get(lesson.object, 0) + 1
        row = {"object": lesson.object, "trial": str(seen[lesson.object]), "noun": lesson.noun}
        row |= {f"axis:{axis}": lesson.poles.get(axis, "") for axis in axes}
        values = lesson.features.reindex([str(n) for n in names]).to_numpy(dtype=float)
        if np.isnan(values).any():
            raise DataError(f"the features of {lesson.object!r} are not the model's")
        row |= {f"{m}:{n}": repr(float(v)) for n, m, v in zip(names, modalities, values, strict=True)}
        row |= {SOURCE: lesson.source, GAME: lesson.game, TIME: lesson.time}
        rows.append(row)
    return pd.DataFrame(rows, dtype=object)


def lessons_table(lessons: list[Lesson], names, modalities) -> FeatureTable:
    """The lessons as a :class:`FeatureTable` (what ``fit`` would read from their file)."""
    from ..data.table_io import table_from_frame

    return table_from_frame(lessons_frame(lessons, names, modalities), source="<lessons>")


class LessonsFile:
    """The lessons file at ``path`` (created with the first lesson).

    Parameters
    ----------
    path : path-like
    names, modalities : sequence of str
        The model's feature names and their modality groups: the file's feature columns.
    """

    def __init__(self, path, names, modalities) -> None:
        self.path = Path(path)
        self.names = [str(n) for n in names]
        self.modalities = [str(m) for m in modalities]
        self._lock = threading.Lock()
        if self.path.exists():
            self._check(self._read())

    @contextlib.contextmanager
    def _locked(self) -> Iterator[None]:
        lock_path = self.path.with_name(self.path.name + ".lock")
        lock_path.parent.mkdir(parents=True, exist_ok=True)
        with self._lock, open(lock_path, "a") as handle:
            fcntl.flock(handle, fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(handle, fcntl.LOCK_UN)

    def _read(self) -> pd.DataFrame:
        try:
            return pd.read_csv(self.path, dtype=str, keep_default_na=False)
        except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
            raise DataError(f"not a lessons file ({exc})", file=str(self.path)) from None

    def _check(self, frame: pd.DataFrame) -> None:
        expected = [f"{m}:{n}" for n, m in zip(self.names, self.modalities, strict=True)]
        features = [c for c in frame.columns if ":" in c and not c.startswith(("axis:", "meta:"))]
        if features != expected or not {"object", "trial", "noun"} <= set(frame.columns):
            raise DataError(
                "holds lessons of other features than the model's (or is no lessons file); "
                "give another --lessons file",
                file=str(self.path),
            )

    def append(self, lesson: Lesson) -> int:
        """Add ``lesson`` to the file (atomically, under the lock); returns its trial number."""
        with self._locked():
            old = self._read() if self.path.exists() else None
            if old is not None:
                self._check(old)
            row = lessons_frame([lesson], self.names, self.modalities)
            trial = 1 if old is None else int((old["object"] == lesson.object).sum()) + 1
            row["trial"] = str(trial)
            frame = row if old is None else pd.concat([old, row], ignore_index=True)
            frame = frame[_column_order(frame.columns)].fillna("")
            with atomic_write(self.path, newline="") as handle:
                frame.to_csv(handle, index=False)
            return trial

    def read(self) -> pd.DataFrame:
        """Every lesson in the file, as text cells (empty when there is no file yet)."""
        with self._locked():
            return self._read() if self.path.exists() else pd.DataFrame()


def _column_order(columns) -> list[str]:
    columns = list(columns)
    first = [c for c in ("object", "trial", "noun") if c in columns]
    axes = [c for c in columns if c.startswith("axis:")]
    meta = [c for c in columns if c.startswith("meta:")]
    features = [c for c in columns if c not in set(first) | set(axes) | set(meta)]
    return first + axes + features + meta
