"""The robot at school: lessons in, kept in the lessons database, the model learned anew and saved.

A :class:`Classroom` holds a model, its base (the model before any lesson of its database) and
the lessons database (:class:`~coconcepts.game.lessons_db.LessonsDB`). Each lesson is checked,
then, in one transaction of the database: added, learned (the model becomes the base's
``partial_fit`` on every lesson in force, :func:`~coconcepts.game.learned.learn`, which equals
a fresh ``fit`` on the base's learning table and the lessons together) and the model saved
atomically with its mark (the database's revision it has learned); then committed. If learning
or saving fails the lesson is rolled back, and the error says why: a lesson is kept in both the
database and the model, or in neither. Undoing a lesson is the same transaction: the lesson is
marked undone and the model rebuilt from the base without it.

Several processes may teach one model at once: the database's own lock orders their
transactions, each learns every lesson in force (its own and the others'), and a classroom
whose database has moved on (another process taught) rebuilds its model before answering.
On start, a model behind its database (or ahead of it: saved by a process killed before it
committed) is rebuilt from the base and the lessons in force; a model that was never learned
from the database's lessons is refused with one line saying how to go on. An old lessons CSV
(``MODEL.lessons.csv``) is read into a new database once, and never written again.

Within one process a lock serialises teaching, so that the threads of a web server never learn
two lessons at once; readers take :attr:`Classroom.model`, which is only ever replaced whole.
"""

from __future__ import annotations

import contextlib
import copy
import threading
from collections.abc import Iterator, Mapping
from pathlib import Path

import pandas as pd

from ..concepts.colearner_answers import check_fitted
from ..data.vocabulary import Axis, Vocabulary, check_word
from ..errors import CoconceptsError, DataError
from .disagreement import contradictions, disputed_objects
from .learned import Taught, base_from_text, digest, learn, mark, model_text, save_marked, waiting
from .lesson_words import checked_lesson, poles_from_words
from .lessons import Lesson
from .lessons_csv import read_lessons_csv
from .lessons_db import KeptLesson, LessonsDB

__all__ = ["Classroom", "Taught"]


class Classroom:
    """A fitted model that learns from lessons (see the module docstring).

    Parameters
    ----------
    model : CoLearner
        Fitted; the starting model (never changed).
    lessons : path-like or None
        The lessons database (None: lessons are kept in memory only).
    save : path-like or None
        Where to save the model after each lesson (None: not saved).
    mark : dict or None
        The model file's record of the lessons it has learned
        (:func:`~coconcepts.game.learned.read_mark`); None for a model no classroom saved.
    teacher : str
        Who teaches, by default (a lesson may name another).
    old_csv : path-like or None
        An old lessons CSV to read into a new database once.

    Attributes
    ----------
    notes : list of str
        What the classroom did on start that a person should hear (a migration, a model
        brought up to date).
    """

    def __init__(self, model, *, lessons=None, save=None, mark=None, teacher: str = "", old_csv=None) -> None:
        check_fitted(model)
        if teacher:
            check_word(teacher, "teacher's name")
        self.teacher = teacher
        self.save_path = Path(save) if save is not None else None
        self.notes: list[str] = []
        self._lock = threading.RLock()
        self._working = 0
        self._memory: list[KeptLesson] = []
        self._kept_cache: tuple[int, list[KeptLesson]] = (-1, [])
        self.db = None if lessons is None else LessonsDB(lessons, model.feature_names_in_, model.modalities_)
        if self.db is None:
            self.base, self._model, self._revision = copy.deepcopy(model), model, 0
        else:
            self._start(model, mark, None if old_csv is None else Path(old_csv))

    # -- start: the model and its database brought together ------------------------------

    def _start(self, model, model_mark, old_csv: Path | None) -> None:
        text = model_text(model)
        self._base_text = text  # the base of a database still to be made (by the first lesson)
        if not self.db.exists and not (old_csv is not None and old_csv.exists()):
            self.base, self._model, self._revision, self._base_digest = copy.deepcopy(model), model, 0, digest(text)
            return
        with self.db.writing() as connection:
            meta = self.db.meta(connection)
            kept = self.db.lessons(connection, in_force=True)
            if "base_digest" not in meta:  # a new database
                self.db.set_base(connection, text, digest(text))
                if old_csv is not None and old_csv.exists() and not kept:
                    old = read_lessons_csv(old_csv, self.db.names, self.db.modalities)
                    for lesson in old:  # the model learned them already: they are part of its base
                        self.db.add(connection, lesson, in_base=True)
                    self.notes.append(f"read the {len(old)} lessons of {old_csv} into {self.db.path} (once; "
                                      f"{old_csv.name} is not written again)")
                self.base, self._model = copy.deepcopy(model), model
                self._revision, self._base_digest = self.db.revision(connection), digest(text)
                return
            base_digest = meta["base_digest"]
            ours = (model_mark is not None and model_mark.get("database") == meta["id"]
                    and model_mark.get("base") == base_digest)
            revision = int(meta["revision"])
            if ours or digest(text) == base_digest:
                self.base, self._base_digest = base_from_text(self.db.base_text(connection)), base_digest
                learned = [k for k in kept if not k.in_base]
                if (ours and int(model_mark["revision"]) == revision) or (not ours and not learned):
                    self._model = model  # in step: its mark says so, or it is the base and nothing was taught
                else:
                    self._model = learn(self.base, [k.lesson for k in learned])
                    state = "ahead of" if ours and int(model_mark["revision"]) > revision else "behind"
                    self._save(self._model, meta["id"], revision, connection)
                    self.notes.append(f"the model was {state} its lessons in {self.db.path}: rebuilt from "
                                      f"{len(learned)} lessons in force" + (", and saved" if self.save_path else ""))
            elif not kept:  # nothing in force to lose: this model is the base from now on
                self.db.set_base(connection, text, digest(text))
                self.base, self._model, self._base_digest = copy.deepcopy(model), model, digest(text)
            else:
                where = f"{self.save_path}: " if self.save_path else ""
                raise DataError(
                    f"{where}this model has not learned the {len(kept)} lessons in force in {self.db.path} "
                    "(it was fitted anew, or is another model): 'coconcepts lessons MODEL refit TABLE -o MODEL' "
                    "learns them onto a fit of its learning table, or give another --lessons file"
                )
            self._revision = revision

    def _save(self, model, database_id: str, revision: int, connection) -> None:
        """Save ``model`` with its mark (inside the transaction: an error rolls the change back)."""
        if self.save_path is None:
            return
        last = connection.execute("SELECT MAX(id) FROM lessons WHERE undone IS NULL").fetchone()[0]
        try:
            save_marked(model, self.save_path, mark(database_id, revision, self._base_digest, last))
        except OSError as exc:
            reason = (exc.strerror or str(exc)).lower()
            raise DataError(f"cannot save the model ({reason}); nothing of the change was kept",
                            file=str(self.save_path)) from None
        except CoconceptsError as exc:
            raise DataError(f"{exc}; nothing of the change was kept") from None

    def _ensure_base(self, connection) -> None:
        """The first change of a database this classroom makes: its base is the starting model."""
        if "base_digest" not in self.db.meta(connection):
            self.db.set_base(connection, self._base_text, digest(self._base_text))

    def _refresh(self, connection=None) -> None:
        """Rebuild the model if the database has moved on (another process taught or undid)."""
        if connection is None:
            with self.db.reading() as snapshot:
                return self._refresh(snapshot) if self.db.made(snapshot) else None
        meta = self.db.meta(connection)
        if meta["base_digest"] != self._base_digest:
            self.base, self._base_digest = base_from_text(self.db.base_text(connection)), meta["base_digest"]
        if int(meta["revision"]) != self._revision:
            kept = self.db.lessons(connection, in_force=True)
            self._model = learn(self.base, [k.lesson for k in kept if not k.in_base])
            self._revision = int(meta["revision"])

    # -- what it knows ------------------------------------------------------------------------

    @property
    def model(self):
        """The model as it is now: the base having learned every lesson in force."""
        if self.db is not None and self.db.revision() != self._revision:
            with self._lock:
                self._refresh()
        return self._model

    def kept(self, *, in_force: bool = False) -> list[KeptLesson]:
        """The lessons with their numbers and fate (only those not undone with ``in_force``)."""
        if self.db is None:
            return [k for k in self._memory if k.undone is None or not in_force]
        # Read once per revision: the page asks for them on every request.
        with self.db.reading() as connection:
            if not self.db.made(connection):
                return []
            revision = self.db.revision(connection)
            if self._kept_cache[0] != revision:
                self._kept_cache = (revision, self.db.lessons(connection))
        return [k for k in self._kept_cache[1] if k.undone is None or not in_force]

    @property
    def lessons(self) -> list[Lesson]:
        """Every lesson in force."""
        return [k.lesson for k in self.kept(in_force=True)]

    def contradictions(self) -> dict[int, list[str]]:
        """Per lesson number, what it contradicts (:func:`~coconcepts.game.disagreement.contradictions`)."""
        return contradictions(self.kept())

    def disputed(self) -> set[str]:
        """Objects whose lessons in force disagree with the table or with each other: ask a third person."""
        return disputed_objects(self.kept())

    def lesson(self, object_id: str, features: pd.Series, noun: str, poles: Mapping[str, str] | None = None,
               *, source: str = "", game: str = "", teacher: str | None = None, origin: str = "") -> Lesson:
        """A checked lesson: a noun that is no adjective, poles that fit the vocabulary, the model's features."""
        return checked_lesson(self.vocabulary, self.base.feature_names_in_, object_id, features, noun, poles,
                              source=source, game=game, teacher=self.teacher if teacher is None else teacher,
                              origin=origin)

    @property
    def busy(self) -> bool:
        """Whether a lesson is being learned right now."""
        return self._working > 0

    def poles_from_words(self, words) -> dict[str, str]:
        """Axis name to pole for words such as ``"soft tall"`` (:func:`~.lesson_words.poles_from_words`)."""
        return poles_from_words(self.vocabulary, words)

    @property
    def vocabulary(self) -> Vocabulary:
        """The vocabulary of the model grown by every lesson's noun and axes (learned or waiting)."""
        vocabulary = self.model.vocabulary_
        lessons = self.lessons
        nouns = tuple(dict.fromkeys([*vocabulary.nouns, *(lesson.noun for lesson in lessons)]))
        axes = list(vocabulary.axes)
        for lesson in lessons:
            for name in lesson.poles:
                if name not in {axis.name for axis in axes}:
                    axes.append(Axis.parse(name))
        return Vocabulary(nouns, tuple(axes))

    def waiting(self, lessons: list[Lesson] | None = None) -> tuple[tuple[str, str], ...]:
        """(axis, pole) of new axes without an example of that pole among the lessons."""
        return waiting(self.base, self.lessons if lessons is None else lessons)

    # -- changing it ----------------------------------------------------------------------------

    def teach(self, lesson: Lesson, *, label: dict | None = None) -> Taught:
        """Keep ``lesson``, learn it, save the model, all or nothing; see :class:`Taught`.

        ``label`` is the object's noun and poles in its own table (:meth:`Shelf.label`), kept to
        tell a lesson that contradicts it.
        """
        with self._changing():
            row = lesson.features.to_frame().T
            if self.db is None:
                number = len(self._memory) + 1
                kept = [*self.kept(in_force=True), KeptLesson(number, lesson, label or {})]
                before_model = self._model
                model = learn(self.base, [k.lesson for k in kept])
                self._memory.append(kept[-1])
            else:
                with self.db.writing() as connection:
                    self._ensure_base(connection)
                    self._refresh(connection)
                    before_model = self._model
                    number = self.db.add(connection, lesson, label=label)
                    kept = self.db.lessons(connection, in_force=True)
                    model = learn(self.base, [k.lesson for k in kept if not k.in_base])
                    revision = self.db.revision(connection)
                    self._save(model, self.db.meta(connection)["id"], revision, connection)
                self._revision = revision
            self._model = model
            before = str(before_model.predict_nouns(row).iloc[0].idxmax())
            scores = model.predict_nouns(row).iloc[0]
            said = contradictions(kept).get(number, [])
            return Taught(
                lesson,
                sum(1 for k in kept if k.lesson.object == lesson.object),
                lesson.noun not in before_model.vocabulary_.nouns,
                tuple(a for a in model.vocabulary_.axis_names if a not in before_model.vocabulary_.axis_names),
                self.waiting([k.lesson for k in kept]),
                before,
                str(scores.idxmax()),
                float(scores.max()),
                self.save_path,
                number,
                tuple(said),
            )

    def undo(self, number: int, *, table=None) -> KeptLesson:
        """Undo lesson ``number``: it stays in the list, marked undone, and the model is rebuilt without it.

        Parameters
        ----------
        number : int
        table : FeatureTable, optional
            The model's learning table: needed to undo a lesson read from an old lessons CSV
            (the base learned those); the base becomes a fit of it, and every lesson is learned
            onto it.
        """
        with self._changing():
            if self.db is None:
                found = next((k for k in self._memory if k.id == number and k.undone is None), None)
                if found is None:
                    raise DataError(f"there is no lesson {number} in force")
                from .lessons import now

                self._memory = [KeptLesson(k.id, k.lesson, k.label, now()) if k is found else k for k in self._memory]
                self._model = learn(self.base, self.lessons)
                return found
            with self.db.writing() as connection:
                self._ensure_base(connection)
                self._refresh(connection)
                undone = self.db.undo(connection, number)
                if table is not None:
                    self._rebase(connection, table)
                elif undone.in_base:
                    raise DataError(
                        f"lesson {number} was read from an old lessons CSV, and the model learned it before the "
                        "database: undo it with its learning table, 'coconcepts lessons MODEL undo "
                        f"{number} --table TABLE'"
                    )
                kept = self.db.lessons(connection, in_force=True)
                model = learn(self.base, [k.lesson for k in kept if not k.in_base])
                revision = self.db.revision(connection)
                self._save(model, self.db.meta(connection)["id"], revision, connection)
            self._model, self._revision = model, revision
            return undone

    def refit(self, table):
        """The model fitted anew on its learning ``table``, the lessons in force learned onto it, saved.

        The fit of ``table`` becomes the base of every lesson (an old CSV's lessons included).
        """
        with self._changing():
            if self.db is None:
                self.base = self._fit(table)
                self._model = learn(self.base, self.lessons)
                return self._model
            with self.db.writing() as connection:
                self._ensure_base(connection)
                self._rebase(connection, table)
                kept = self.db.lessons(connection, in_force=True)
                model = learn(self.base, [k.lesson for k in kept])
                revision = self.db.revision(connection)
                self._save(model, self.db.meta(connection)["id"], revision, connection)
            self._model, self._revision = model, revision
            return model

    @contextlib.contextmanager
    def _changing(self) -> Iterator[None]:
        """The in-process lock, counted (:attr:`busy`)."""
        with self._lock:
            self._working += 1
            try:
                yield
            finally:
                self._working -= 1

    def _fit(self, table):
        from ..concepts.colearner import fit_table
        from ..data.table import check_same_features

        check_same_features(self.base.feature_names_in_, table)
        return fit_table(table, **self.base.get_params())

    def _rebase(self, connection, table) -> None:
        base = self._fit(table)
        text = model_text(base)
        self.db.set_base(connection, text, digest(text))
        self.db.clear_in_base(connection)
        self.base, self._base_digest = base, digest(text)
