"""What a classroom's model is: its base model plus the lessons in force, the mark saying so, and
what one lesson did (:class:`Taught`).

The classroom's model is always :func:`learn` of its base (the model before any lesson of its
database) and the lessons in force, :meth:`~coconcepts.concepts.colearner.CoLearner.partial_fit`
on a copy of the base, which equals a fresh ``fit`` on the base's learning table plus the
lessons. So a model can be rebuilt from its database alone at any time: after an undo, or when
the model file is behind (or, after a process was killed between saving and committing, ahead
of) the lessons.

The model file says which lessons it has learned: a ``"lessons"`` entry beside the model's own
state (the model's ``from_dict`` never reads it), its :func:`mark`: the database's id, the
database's revision, a digest of the base, and the last lesson learned.
"""

from __future__ import annotations

import copy
import hashlib
import json
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from ..data.bounded_load import load_json
from ..data.model_file import MAX_DEPTH, read_model_file, write_model_file
from ..data.vocabulary import Axis
from .disagreement import resolve
from .lessons import Lesson

__all__ = ["Taught", "base_from_text", "digest", "learn", "mark", "model_text", "read_mark", "save_marked", "waiting"]


@dataclass(frozen=True)
class Taught:
    """What one lesson did.

    Attributes
    ----------
    lesson : Lesson
    trial : int
        How many lessons in force its object has now, this one included (1 for the first).
    new_noun : bool
        The lesson's noun was new to the robot.
    new_axes : tuple of str
        Axes learned for the first time with this lesson.
    waiting : tuple of (str, str)
        (axis, pole) pairs of new axes that still lack an example of that pole: not learned yet.
    before, after : str
        The noun the robot predicted for the object before and after the lesson.
    confidence : float
        Its confidence (s_comb, Eq. 4) in ``after``.
    saved : Path or None
        Where the model was saved.
    number : int or None
        The lesson's number in the database (None without one).
    disagrees : tuple of str
        What the lesson contradicts (the table's label, another teacher's lesson), in words.
    """

    lesson: Lesson
    trial: int
    new_noun: bool
    new_axes: tuple[str, ...]
    waiting: tuple[tuple[str, str], ...]
    before: str
    after: str
    confidence: float
    saved: Path | None
    number: int | None = None
    disagrees: tuple[str, ...] = ()


def waiting(base, lessons: list[Lesson]) -> tuple[tuple[str, str], ...]:
    """(axis, pole) of axes new to ``base`` that lack an example of that pole among the lessons."""
    known = set(base.vocabulary_.axis_names)
    given: dict[str, set[str]] = {}
    for lesson in lessons:
        for name, pole in lesson.poles.items():
            if name not in known:
                given.setdefault(name, set()).add(pole)
    return tuple((name, pole) for name, poles in given.items() for pole in Axis.parse(name).poles
                 if pole not in poles)


def learn(base, lessons: list[Lesson]):
    """``base`` having learned ``lessons`` (disagreements resolved, axes still waiting left out).

    A new axis is learned once some lesson has given each of its poles, from every lesson that
    gave one; until then it waits.
    """
    if not lessons:
        return copy.deepcopy(base)
    lessons = resolve(lessons)
    incomplete = {name for name, _ in waiting(base, lessons)}
    axes = [n for n in dict.fromkeys(n for ls in lessons for n in ls.poles) if n not in incomplete]
    names = [str(n) for n in base.feature_names_in_]
    X = pd.DataFrame([ls.features.reindex(names).to_numpy() for ls in lessons], columns=names)
    poles = pd.DataFrame({axis: [ls.poles.get(axis) for ls in lessons] for axis in axes}, dtype=object)
    # A model read to answer only (FittedCoLearner) becomes the estimator on its first lesson.
    learner = copy.deepcopy(base) if hasattr(base, "partial_fit") else base.learner()
    return learner.partial_fit(X, [ls.noun for ls in lessons], poles)


def model_text(model) -> str:
    """The model as the text of a model file (what a database keeps as its base)."""
    from ..data.model_file import FORMAT, VERSION

    return json.dumps({"format": FORMAT, "version": VERSION, **model.to_dict()}, allow_nan=False)


def base_from_text(text: str):
    """The model :func:`model_text` wrote, to answer with (:func:`learn` makes it the estimator)."""
    from ..concepts.fitted import FittedCoLearner

    return FittedCoLearner.from_dict(load_json(text, max_depth=MAX_DEPTH))


def digest(text: str) -> str:
    """A short digest of a model's text (SHA-256, hex)."""
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def mark(database_id: str, revision: int, base_digest: str, last_lesson: int | None = None) -> dict:
    """What a model file records of the lessons it has learned.

    The database's id, its revision (every lesson and undo counts one), the digest of the base
    model, and the number of the last lesson in force it has learned (for a person reading it).
    """
    return {"database": database_id, "revision": int(revision), "base": base_digest,
            "last_lesson": None if last_lesson is None else int(last_lesson)}


def save_marked(model, path, lessons_mark: dict) -> None:
    """Save ``model`` to ``path`` atomically, with its :func:`mark`."""
    write_model_file(path, {**model.to_dict(), "lessons": lessons_mark})


def read_mark(path) -> dict | None:
    """The mark of the model file at ``path`` (None for a model no classroom saved)."""
    found = read_model_file(Path(path)).get("lessons")
    if not isinstance(found, dict) or not {"database", "revision", "base"} <= set(found):
        return None
    return found
