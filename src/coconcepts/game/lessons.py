"""Lessons: what a person taught the robot about one object, and lessons as a feature table.

A lesson is one object's features with the noun and the poles a person gave for it, who gave it,
when and from where. The lessons are kept in a database (:mod:`coconcepts.game.lessons_db`);
as a feature table (``coconcepts lessons MODEL export``, which ``coconcepts fit`` reads as it is)
they are one row per lesson: ``object`` and ``trial`` (the object's lesson number, so that an
object taught twice is two trials of one object, never split across folds), ``noun``,
``axis:<pole>-<pole>``, the features as ``<modality>:<name>`` with every digit kept, then
``meta:source`` (the table row or recordings folder the features came from), ``meta:game``,
``meta:time`` (UTC, ISO 8601), ``meta:teacher``, ``meta:origin`` and ``meta:lesson`` (its number
in the database). Earlier releases kept that table itself as ``MODEL.lessons.csv``; such a file
is read once into the database (:mod:`coconcepts.game.lessons_csv`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from datetime import UTC, datetime

import numpy as np
import pandas as pd

from ..data.table import FeatureTable
from ..data.vocabulary import Axis, check_word
from ..errors import DataError, VocabularyError

__all__ = ["ORIGINS", "Lesson", "lessons_frame", "lessons_table", "now"]

SOURCE, GAME, TIME = "meta:source", "meta:game", "meta:time"
TEACHER, ORIGIN, NUMBER = "meta:teacher", "meta:origin", "meta:lesson"
#: Where a lesson can come from.
ORIGINS = ("page", "play", "ask", "csv", "")
#: The longest teacher's name kept.
MAX_TEACHER = 60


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
    teacher : str
        Who gave it (a name, one printable word; empty if unknown).
    origin : str
        Where it came from: ``"page"``, ``"play"``, ``"ask"``, ``"csv"`` (an old lessons file).
    """

    object: str
    features: pd.Series
    noun: str
    poles: Mapping[str, str] = field(default_factory=dict)
    source: str = ""
    game: str = ""
    time: str = field(default_factory=now)
    teacher: str = ""
    origin: str = ""

    def __post_init__(self) -> None:
        noun = check_word(self.noun, "noun")
        if self.teacher:
            check_word(self.teacher, "teacher's name")
            if len(self.teacher) > MAX_TEACHER:
                raise VocabularyError(f"a teacher's name is at most {MAX_TEACHER} characters")
        if self.origin not in ORIGINS:
            raise DataError(f"a lesson comes from one of {', '.join(o for o in ORIGINS if o)}, not {self.origin!r}")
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


def lessons_frame(lessons: list[Lesson], names, modalities, numbers=None) -> pd.DataFrame:
    """The lessons as feature-table columns (see the module docstring), trials numbered from 1.

    ``numbers`` are the lessons' numbers in the database (``meta:lesson``), if they have any.
    """
    axes = list(dict.fromkeys(name for lesson in lessons for name in lesson.poles))
    rows = []
    seen: dict[str, int] = {}
    for position, lesson in enumerate(lessons):
        seen[lesson.object] = seen.get(lesson.object, 0) + 1
        row = {"object": lesson.object, "trial": str(seen[lesson.object]), "noun": lesson.noun}
        row |= {f"axis:{axis}": lesson.poles.get(axis, "") for axis in axes}
        values = lesson.features.reindex([str(n) for n in names]).to_numpy(dtype=float)
        if np.isnan(values).any():
            raise DataError(f"the features of {lesson.object!r} are not the model's")
        row |= {f"{m}:{n}": repr(float(v)) for n, m, v in zip(names, modalities, values, strict=True)}
        row |= {SOURCE: lesson.source, GAME: lesson.game, TIME: lesson.time, TEACHER: lesson.teacher,
                ORIGIN: lesson.origin}
        if numbers is not None:
            row[NUMBER] = str(numbers[position])
        rows.append(row)
    return pd.DataFrame(rows, dtype=object)


def lessons_table(lessons: list[Lesson], names, modalities, numbers=None) -> FeatureTable:
    """The lessons as a :class:`FeatureTable` (what ``fit`` would read from their export)."""
    from ..data.table_io import table_from_frame

    return table_from_frame(lessons_frame(lessons, names, modalities, numbers), source="<lessons>")
