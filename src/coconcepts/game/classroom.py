"""The robot at school: lessons in, the model learned anew, the lessons file and the model saved.

A :class:`Classroom` holds the model a game started with and every lesson given since. Each lesson
is checked, written to the lessons file at once (:class:`~coconcepts.game.lessons.LessonsFile`),
and learned: the model becomes the starting model's
:meth:`~coconcepts.concepts.colearner.CoLearner.partial_fit` on all lessons so far, which is a
fresh ``fit`` on the starting model's objects and the lessons together; then it is saved
atomically (when a save path is given). Learning from the starting model rather than from the
previous one lets an axis wait for its second pole: a new adjective pair ("light/heavy") is
learned once some lesson has given each of its poles, from every lesson that gave one.

One lock serialises teaching, so that any number of players (threads of a web server) can teach
at once without corrupting the model or the lessons file; readers take :attr:`Classroom.model`,
which is only ever replaced whole.
"""

from __future__ import annotations

import copy
import threading
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
from sklearn.utils.validation import check_is_fitted

from ..concepts.mahalanobis import refuse_online
from ..data.vocabulary import Axis, Vocabulary, check_word, suggest
from ..errors import VocabularyError
from .guess import parse_words
from .lessons import Lesson, LessonsFile

__all__ = ["Classroom", "Taught"]


@dataclass(frozen=True)
class Taught:
    """What one lesson did.

    Attributes
    ----------
    lesson : Lesson
    trial : int
        The lesson's trial number for its object in the lessons file (1 for the first).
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


class Classroom:
    """A fitted model that learns from lessons (see the module docstring).

    Parameters
    ----------
    model : CoLearner
        Fitted; the starting model (copied, never changed). Not of ``distance="mahalanobis"``,
        which cannot learn online (a :class:`~coconcepts.errors.ParameterError`).
    lessons : path-like or None
        The lessons file (None: lessons are kept in memory only).
    save : path-like or None
        Where to save the model after each lesson (None: not saved).
    """

    def __init__(self, model, *, lessons=None, save=None) -> None:
        check_is_fitted(model, "noun_classifier_")
        # Before the first lesson rather than at it: every lesson is learned by partial_fit.
        refuse_online(model.distance, "partial_fit, which a classroom learns each lesson with")
        self.base = copy.deepcopy(model)
        self.model = model
        self.lessons: list[Lesson] = []
        self.lessons_file = (
            LessonsFile(lessons, model.feature_names_in_, model.modalities_) if lessons is not None else None
        )
        self.save_path = Path(save) if save is not None else None
        self._lock = threading.Lock()

    def lesson(self, object_id: str, features: pd.Series, noun: str, poles: Mapping[str, str] | None = None,
               *, source: str = "", game: str = "") -> Lesson:
        """A checked lesson: a noun that is no adjective, poles that fit the vocabulary, the model's features."""
        noun = check_word(str(noun).strip(), "noun")
        vocabulary = self.vocabulary
        same = {known.casefold(): known for known in vocabulary.nouns}.get(noun.casefold(), noun)
        if same != noun:
            raise VocabularyError(f"the noun {noun!r} differs from the known {same!r} in case only; write {same!r}")
        if noun in vocabulary.adjectives:
            raise VocabularyError(f"{noun!r} is an adjective, not a noun (nouns: {', '.join(vocabulary.nouns)})")
        poles = dict(poles or {})
        axes = [vocabulary.axis(name) if name in vocabulary.axis_names else Axis.parse(name) for name in poles]
        # The grown vocabulary must hold together: a pole on one axis only, no noun as a pole.
        Vocabulary((*vocabulary.nouns, noun) if noun not in vocabulary.nouns else vocabulary.nouns,
                   tuple(dict.fromkeys([*vocabulary.axes, *axes])))
        names = [str(n) for n in self.model.feature_names_in_]
        features = pd.Series(features).copy()
        if list(map(str, features.index)) != names:
            features.index = [str(i).split(":", 1)[1] if ":" in str(i) else str(i) for i in features.index]
            if sorted(features.index) != sorted(names):
                raise VocabularyError(f"the features of {object_id!r} are not those the model was learned with")
            features = features.reindex(names)
        return Lesson(str(object_id), features.astype(float), noun, poles, source=source, game=game)

    @property
    def busy(self) -> bool:
        """Whether a lesson is being learned right now."""
        return self._lock.locked()

    def poles_from_words(self, words) -> dict[str, str]:
        """Axis name to pole for words such as ``"soft tall"``; ``"light/heavy"`` is a new pole and its opposite.

        Raises
        ------
        VocabularyError
            An unknown word (naming the nearest, and how to give a new adjective), or two poles
            of one axis.
        """
        vocabulary = self.vocabulary
        lower = {pole.lower(): pole for pole in vocabulary.adjectives}
        poles: dict[str, str] = {}
        for word in parse_words(words) if isinstance(words, str) else list(words):
            if "/" in word:
                pole, _, opposite = (part.strip() for part in word.partition("/"))
                axis = next((a for a in vocabulary.axes if set(a.poles) == {pole, opposite}), None)
                axis = axis or Axis(pole, opposite)
            else:
                pole = word if word in vocabulary.adjectives else lower.get(word.lower(), "")
                if not pole:
                    close = suggest(word, vocabulary.adjectives)
                    hint = f"did you mean {' or '.join(repr(c) for c in close)}? " if close else ""
                    raise VocabularyError(
                        f"I don't know the adjective {word!r}; {hint}"
                        f"a new one goes with its opposite, as {word}/<opposite>"
                    )
                axis = vocabulary.axis_of(pole)
            if axis.name in poles and poles[axis.name] != pole:
                raise VocabularyError(f"{poles[axis.name]!r} and {pole!r} are both poles of {axis.name!r}: give one")
            poles[axis.name] = pole
        return poles

    @property
    def vocabulary(self) -> Vocabulary:
        """The vocabulary of the starting model grown by every lesson's noun and axes (learned or waiting)."""
        vocabulary = self.model.vocabulary_
        nouns = tuple(dict.fromkeys([*vocabulary.nouns, *(lesson.noun for lesson in self.lessons)]))
        axes = list(vocabulary.axes)
        for lesson in self.lessons:
            for name in lesson.poles:
                if name not in {axis.name for axis in axes}:
                    axes.append(Axis.parse(name))
        return Vocabulary(nouns, tuple(axes))

    def waiting(self, lessons: list[Lesson] | None = None) -> tuple[tuple[str, str], ...]:
        """(axis, pole) of new axes without an example of that pole among the lessons."""
        lessons = self.lessons if lessons is None else lessons
        known = set(self.base.vocabulary_.axis_names)
        given: dict[str, set[str]] = {}
        for lesson in lessons:
            for name, pole in lesson.poles.items():
                if name not in known:
                    given.setdefault(name, set()).add(pole)
        return tuple((name, pole) for name, poles in given.items() for pole in Axis.parse(name).poles
                     if pole not in poles)

    def teach(self, lesson: Lesson) -> Taught:
        """Write ``lesson`` to the lessons file, learn it, save the model; see :class:`Taught`."""
        with self._lock:
            before_model = self.model
            row = lesson.features.to_frame().T
            before = str(before_model.predict_nouns(row).iloc[0].idxmax())
            trial = self.lessons_file.append(lesson) if self.lessons_file is not None else sum(
                1 for old in self.lessons if old.object == lesson.object) + 1
            lessons = [*self.lessons, lesson]
            waiting = self.waiting(lessons)
            incomplete = {name for name, _ in waiting}
            axes = [n for n in dict.fromkeys(n for ls in lessons for n in ls.poles) if n not in incomplete]
            X = pd.DataFrame([ls.features.to_numpy() for ls in lessons], columns=lesson.features.index)
            poles = pd.DataFrame({axis: [ls.poles.get(axis) for ls in lessons] for axis in axes}, dtype=object)
            model = copy.deepcopy(self.base).partial_fit(X, [ls.noun for ls in lessons], poles)
            self.lessons = lessons
            self.model = model
            if self.save_path is not None:
                model.save(self.save_path)
            scores = model.predict_nouns(row).iloc[0]
            return Taught(
                lesson,
                trial,
                lesson.noun not in before_model.vocabulary_.nouns,
                tuple(a for a in model.vocabulary_.axis_names if a not in before_model.vocabulary_.axis_names),
                waiting,
                before,
                str(scores.idxmax()),
                float(scores.max()),
                self.save_path,
            )
