"""Accuracy counted once per object: an object's trials vote with their averaged confidences.

With one row per object this is plain accuracy. With several trials per object, the
confidences of the object's rows are averaged and the object is right or wrong once, so that
an object with many trials does not weigh more than one with few; each (object, axis) pair
with a known pole counts once, and unknown poles do not count.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..data.vocabulary import Axis, Vocabulary

__all__ = [
    "Ballot",
    "Count",
    "HeldOutVotes",
    "accuracies",
    "axis_counts",
    "noun_count",
    "prediction_counts",
    "scored_predictions",
]


@dataclass(frozen=True)
class Count:
    """How many objects were scored and how many of them were right."""

    correct: int
    total: int

    def __add__(self, other: Count) -> Count:
        return Count(self.correct + other.correct, self.total + other.total)

    @property
    def accuracy(self) -> float:
        """``correct / total``, NaN when nothing was scored."""
        return self.correct / self.total if self.total else float("nan")


def _known(values) -> np.ndarray:
    return np.array([v is not None and not (isinstance(v, float) and np.isnan(v)) for v in values], dtype=bool)


@dataclass(frozen=True, eq=False)
class Ballot:
    """How a set of rows votes on one target: which rows count, and the object each belongs to.

    Counted once for a test part and reused for every set of scores of it (a sweep of the
    weights scores the same rows eleven times).

    Attributes
    ----------
    known : ndarray of bool of shape (n_rows,)
        The rows whose label is known (only they vote).
    codes : ndarray of int
        The object of each known row, numbered in order of first appearance.
    sizes : ndarray of int
        The known rows of each object.
    labels : ndarray of object
        Each object's label: that of its first known row.
    """

    known: np.ndarray
    codes: np.ndarray
    sizes: np.ndarray
    labels: np.ndarray

    @classmethod
    def of(cls, truth: Sequence, objects: Sequence) -> Ballot:
        """The ballot of rows labelled ``truth`` (``None`` or NaN: unknown), of ``objects``."""
        known = _known(truth)
        codes, _ = pd.factorize(np.asarray(objects, dtype=object)[known])
        _, first = np.unique(codes, return_index=True)
        return cls(known, codes, np.bincount(codes), np.asarray(truth, dtype=object)[known][first])

    def mean(self, scores) -> np.ndarray:
        """Per object (in order of first appearance), the mean of its known rows' scores."""
        scores = np.asarray(scores, dtype=float)[self.known]
        sums = np.zeros((len(self.sizes), scores.shape[1]))
        np.add.at(sums, self.codes, scores)
        return sums / self.sizes[:, None]

    def noun_count(self, scores, classes: Sequence[str]) -> Count:
        """Objects whose label is the argmax of their mean confidence (first class on a tie)."""
        if not len(self.labels):
            return Count(0, 0)
        predicted = np.asarray(classes, dtype=object)[np.argmax(self.mean(scores), axis=1)]
        return Count(int(np.sum(predicted == self.labels)), len(self.labels))

    def axis_count(self, axis: Axis, first, second) -> Count:
        """Objects whose pole is the one of larger mean confidence (the first on a tie)."""
        if not len(self.labels):
            return Count(0, 0)
        mean = self.mean(np.column_stack([first, second]))
        predicted = axis.pick(mean[:, 0], mean[:, 1])
        return Count(int(np.sum(predicted == self.labels)), len(self.labels))


class HeldOutVotes:
    """The ballots of one held-out part, nouns and every axis, for counting many sets of scores of it.

    Parameters
    ----------
    nouns : sequence of shape (n_rows,)
        The true noun of each row, ``None`` where unknown.
    poles : DataFrame of shape (n_rows, ...)
        The true pole of each row per axis, ``None`` where unknown.
    axes : sequence of Axis
        The axes to score; one the table lacks scores nothing.
    objects : sequence of shape (n_rows,)

    Examples
    --------
    >>> votes = HeldOutVotes(["box", "box"], pd.DataFrame({"hard-soft": ["hard", None]}),
    ...                   [Axis.parse("hard-soft")], ["a", "b"])
    >>> votes.noun_count(np.array([[0.9, 0.1], [0.2, 0.8]]), ["box", "ball"])
    Count(correct=1, total=2)
    >>> votes.axis_counts(np.array([[0.6, 0.4], [0.2, 0.8]]), ["hard", "soft"])
    {'hard-soft': Count(correct=1, total=1)}
    """


    def __init__(self, nouns: Sequence, poles: pd.DataFrame, axes: Sequence[Axis], objects: Sequence) -> None:
        self._objects = objects
        self._nouns = nouns
        self.axes = list(axes)
        self._axis_ballots = {
            axis.name: Ballot.of(poles[axis.name].tolist(), objects) for axis in self.axes if axis.name in poles
        }

    def noun_count(self, scores, classes: Sequence[str]) -> Count:
        """:meth:`Ballot.noun_count` of the nouns."""
        if not hasattr(self, "_noun_ballot"):  # made when first asked: a search may score no noun
            self._noun_ballot = Ballot.of(self._nouns, self._objects)
        return self._noun_ballot.noun_count(scores, classes)

    def axis_counts(self, scores, columns: Sequence[str]) -> dict[str, Count]:
        """Per axis, :meth:`Ballot.axis_count` of ``scores``, whose columns are the poles ``columns``.

        An axis of which ``columns`` lacks a pole, or the table any label, scores nothing.
        """
        scores = np.asarray(scores, dtype=float)
        place = {str(name): k for k, name in enumerate(columns)}
        counts = {}
        for axis in self.axes:
            ballot = self._axis_ballots.get(axis.name)
            if ballot is None or not set(axis.poles) <= set(place):
                counts[axis.name] = Count(0, 0)
                continue
            counts[axis.name] = ballot.axis_count(axis, scores[:, place[axis.first]], scores[:, place[axis.second]])
        return counts


def noun_count(scores: np.ndarray, classes: Sequence[str], truth: Sequence, objects: Sequence) -> Count:
    """Objects whose noun is the argmax of their mean confidence (first class on a tie).

    Parameters
    ----------
    scores : ndarray of shape (n_rows, n_classes)
    classes : sequence of str
        The noun of each column.
    truth : sequence of str or None, of shape (n_rows,)
        The true noun of each row; ``None`` rows are not scored.
    objects : sequence of shape (n_rows,)
        The object of each row.

    Examples
    --------
    >>> scores = np.array([[0.9, 0.1], [0.2, 0.8], [0.6, 0.4]])
    >>> noun_count(scores, ["box", "ball"], ["box", "box", "ball"], ["a", "a", "b"])
    Count(correct=1, total=2)
    """
    return Ballot.of(truth, objects).noun_count(scores, classes)


def axis_counts(scores: pd.DataFrame, axes: Sequence[Axis], poles: pd.DataFrame, objects: Sequence) -> dict[str, Count]:
    """Per axis, the objects whose pole is the one of larger mean confidence (the first on a tie).

    Parameters
    ----------
    scores : DataFrame of shape (n_rows, n_adjectives)
        One column per pole.
    axes : sequence of Axis
        The axes to score; an axis missing from ``scores`` or ``poles`` scores nothing.
    poles : DataFrame
        The true pole of each row per axis, ``None`` where unknown.
    objects : sequence of shape (n_rows,)
    """
    return HeldOutVotes([], poles, axes, objects).axis_counts(scores.to_numpy(dtype=float), list(scores.columns))


def accuracies(
    noun_scores: np.ndarray, adjective_scores: np.ndarray, vocabulary: Vocabulary, nouns, poles: pd.DataFrame, objects
) -> dict:
    """Noun accuracy, each axis's, and the adjectives' over every (object, axis) pair with a known pole.

    Parameters
    ----------
    noun_scores : ndarray of shape (n_rows, n_nouns)
        In ``vocabulary.nouns`` order.
    adjective_scores : ndarray of shape (n_rows, n_adjectives)
        In ``vocabulary.adjectives`` order.
    vocabulary : Vocabulary
    nouns : sequence of shape (n_rows,)
        The true noun of each row (``None`` is not scored).
    poles : DataFrame
        The true pole of each row per axis, ``None`` where unknown.
    objects : sequence of shape (n_rows,)

    Returns
    -------
    dict
        ``{"nouns": ..., "adjectives": {"<axis>": ..., "overall": ...}}``; an axis with no known
        pole is NaN and does not count in ``"overall"``.

    Examples
    --------
    >>> vocabulary = Vocabulary.create(["box", "ball"], ["hard-soft"])
    >>> poles = pd.DataFrame({"hard-soft": ["hard", None]})
    >>> accuracies(np.array([[0.9, 0.1], [0.3, 0.7]]), np.array([[0.6, 0.4], [0.2, 0.8]]), vocabulary,
    ...            ["box", "box"], poles, ["a", "b"])
    {'nouns': 0.5, 'adjectives': {'hard-soft': 1.0, 'overall': 1.0}}
    """
    counts = axis_counts(
        pd.DataFrame(np.asarray(adjective_scores, dtype=float), columns=list(vocabulary.adjectives)),
        vocabulary.axes,
        poles.reset_index(drop=True),
        objects,
    )
    adjectives = {name: count.accuracy for name, count in counts.items()}
    adjectives["overall"] = sum(counts.values(), Count(0, 0)).accuracy
    nouns_count = noun_count(np.asarray(noun_scores, dtype=float), list(vocabulary.nouns), list(nouns), objects)
    return {"nouns": nouns_count.accuracy, "adjectives": adjectives}


def prediction_counts(predictions: pd.DataFrame, axes: Sequence[Axis], nouns, poles: pd.DataFrame, objects) -> dict:
    """How many objects a :func:`~coconcepts.concepts.predictions.prediction_frame` names right.

    Per target (``"noun"``, then each axis, then ``"adjectives"``: every (object, axis) pair of
    known pole), counted once per object as :func:`noun_count` and :func:`axis_counts` do, from
    the frame's confidence columns (``noun:<noun>``, ``adjective:<pole>``).

    Parameters
    ----------
    predictions : DataFrame of shape (n_rows, ...)
        As ``prediction_frame`` returns it, row for row with the other arguments.
    axes : sequence of Axis
        The model's axes.
    nouns : sequence of shape (n_rows,)
        The true noun of each row, ``None`` where unknown.
    poles : DataFrame of shape (n_rows, ...)
        The true pole of each row per axis, ``None`` where unknown; an axis the table lacks
        scores nothing.
    objects : sequence of shape (n_rows,)

    Returns
    -------
    dict of str to Count

    Examples
    --------
    >>> frame = pd.DataFrame({"noun:box": [0.9, 0.4], "noun:ball": [0.1, 0.6],
    ...                       "adjective:hard": [0.7, 0.2], "adjective:soft": [0.3, 0.8]})
    >>> counts = prediction_counts(frame, [Axis.parse("hard-soft")], ["box", "box"],
    ...                            pd.DataFrame({"hard-soft": ["hard", None]}), ["a", "b"])
    >>> counts["noun"], counts["hard-soft"]
    (Count(correct=1, total=2), Count(correct=1, total=1))
    """
    known = [column.removeprefix("noun:") for column in predictions.columns if column.startswith("noun:")]
    scores = predictions[[f"noun:{noun}" for noun in known]].to_numpy(dtype=float)
    counts = {"noun": noun_count(scores, known, list(nouns), objects)}
    adjectives = predictions[[column for column in predictions.columns if column.startswith("adjective:")]]
    adjectives = adjectives.rename(columns=lambda column: column.removeprefix("adjective:"))
    per_axis = axis_counts(adjectives, axes, poles.reset_index(drop=True), objects)
    counts |= per_axis
    counts["adjectives"] = sum(per_axis.values(), Count(0, 0))
    return counts


def scored_predictions(model, X, **predict_params) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The scores an accuracy is counted from: a baseline's own decisions, else its confidences.

    A model with ``decision_scores`` (every baseline: an SVM's one-vs-one vote, one-hot) is
    scored by what its classifier predicts; a co-learner by the argmax of its confidences
    (``predict_params``: ``combined=False`` for s_perc), which is what it predicts. Everything
    that reports an accuracy (``evaluate``, ``reproduce``, the ablation) goes through here, so
    that the same model on the same features gives the same number everywhere.

    Returns
    -------
    nouns, adjectives : DataFrame
        One column per noun, one per pole.
    """
    if hasattr(model, "decision_scores"):
        return model.decision_scores(X)
    return model.predict_nouns(X, **predict_params), model.predict_adjectives(X, **predict_params)
