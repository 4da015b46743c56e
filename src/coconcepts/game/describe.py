"""Describe an object: its noun and every axis's pole with confidences, and the telling adjectives.

The confidences are those of Tables VI and VII: s_perc (Eqs. 5 and 8, perception alone) and
s_comb (Eqs. 4 and 7, perception and co-occurrence). The predicted noun and poles are those of
s_comb.

The *distinctive* adjectives are the few a speaker would pick to set the object apart from the
other objects of its table, by an incremental rule (after Dale and Reiter's algorithm for
referring expressions):

1. each predicted pole's *contrast* is its s_comb for this object minus its mean s_comb over the
   table's objects (against 0.5, the undecided point, when there is no table); only poles with a
   positive contrast are candidates, largest contrast first;
2. the other objects of the table (rows of other objects) are the *distractors*; a candidate is
   kept if it rules out at least one distractor left, i.e. that object's predicted pole on the
   axis is another. The noun rules out nobody here: the adjectives alone should point to the
   object, as the adjectives of Table VIII point to a noun;
3. it stops when no distractor is left or ``max_adjectives`` are kept. With no distractors at
   all, the ``max_adjectives`` candidates of largest contrast are kept.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..concepts.colearner_answers import check_fitted
from ..data.table import FeatureTable
from ..data.vocabulary import suggest
from ..errors import CoconceptsError, DataError, VocabularyError

__all__ = ["Description", "PoleConfidence", "describe", "describe_object", "features_from_folder"]


@dataclass(frozen=True)
class PoleConfidence:
    """One axis of an object, as a row of Table VI.

    Attributes
    ----------
    axis : str
    perceptual_pole : str
        The pole of larger s_perc (Eq. 8).
    s_perc : float
        Its s_perc.
    pole : str
        The pole of larger s_comb (Eq. 7): the prediction.
    s_comb : float
        Its s_comb.
    contrast : float
        ``pole``'s s_comb minus its mean over the table (or minus 0.5 without a table).
    """

    axis: str
    perceptual_pole: str
    s_perc: float
    pole: str
    s_comb: float
    contrast: float


@dataclass(frozen=True)
class Description:
    """What the robot says about one object.

    Attributes
    ----------
    object : str
        The object's id (a table row, or a recording's object).
    noun : str
        The noun of largest s_comb.
    nouns : DataFrame of shape (n_nouns, 2)
        Columns ``s_perc`` and ``s_comb`` of every noun, as Table VII.
    poles : tuple of PoleConfidence
        One per axis, in vocabulary order.
    distinctive : tuple of str
        The adjectives picked to set the object apart (module docstring), best first.
    distractors_left : tuple of str
        Row ids of other objects that ``distinctive`` does not rule out.
    """

    object: str
    noun: str
    nouns: pd.DataFrame
    poles: tuple[PoleConfidence, ...]
    distinctive: tuple[str, ...]
    distractors_left: tuple[str, ...]

    @property
    def phrase(self) -> str:
        """The distinctive adjectives and the noun, e.g. ``"a soft, silent ball"``."""
        words = ", ".join(self.distinctive)
        text = f"{words} {self.noun}" if words else self.noun
        return ("an " if text[0] in "aeiou" else "a ") + text


def _as_frame(model, features) -> pd.DataFrame:
    """Features as a frame with the model's feature columns (modality prefixes dropped if needed)."""
    expected = [str(name) for name in model.feature_names_in_]
    if isinstance(features, pd.Series):
        frame = features.to_frame().T
    elif isinstance(features, pd.DataFrame):
        frame = features
    else:
        values = np.atleast_2d(np.asarray(features, dtype=float))
        if values.ndim != 2 or values.shape[1] != len(expected):
            raise DataError(f"features of shape {values.shape}, the model was learned with {len(expected)}")
        frame = pd.DataFrame(values, columns=expected)
    columns = [str(column) for column in frame.columns]
    if columns != expected and all(":" in column for column in columns):
        frame = frame.set_axis([column.split(":", 1)[1] for column in columns], axis=1)
    if set(frame.columns) == set(expected):
        frame = frame[expected]
    return frame.astype(float)


def describe(model, features, *, others=None, max_adjectives: int = 3) -> Description:
    """Describe one object from its features.

    Parameters
    ----------
    model : CoLearner
        Fitted.
    features : Series of shape (n_features,) or DataFrame of shape (1, n_features)
        The object's features, named as the model's (``"<modality>:<name>"`` names, as
        :func:`coconcepts.perception.features_from_recording` gives, are also accepted).
    others : DataFrame of shape (n_objects, n_features), optional
        The features of the table the object is to be told apart from; rows whose index equals
        the object's id are not distractors.
    max_adjectives : int, default=3
        At most this many distinctive adjectives.

    Returns
    -------
    Description

    Examples
    --------
    >>> from coconcepts.data.paper import table_i_labels
    >>> from coconcepts.data.synthetic import make_feature_table
    >>> from coconcepts.concepts.colearner import CoLearner
    >>> t = make_feature_table(table_i_labels(), seed=0)
    >>> model = CoLearner(random_state=0).fit(t.features, t.nouns, t.poles, modalities=t.modalities)
    >>> description = describe(model, t.features.loc["box_01"], others=t.features)
    >>> description.noun, len(description.poles)
    ('box', 5)
    """
    check_fitted(model)
    if int(max_adjectives) < 1:
        raise DataError(f"max_adjectives must be at least 1, not {max_adjectives!r}")
    row = _as_frame(model, features)
    if len(row) != 1:
        raise DataError(f"describe one object at a time, not {len(row)}")
    name = features.name if isinstance(features, pd.Series) else row.index[0]
    object_id = "object" if name is None else str(name)
    vocabulary = model.vocabulary_
    noun_perc = model.predict_nouns(row, combined=False).iloc[0]
    noun_comb = model.predict_nouns(row, combined=True).iloc[0]
    pole_perc = model.predict_adjectives(row, combined=False).iloc[0]
    pole_comb = model.predict_adjectives(row, combined=True).iloc[0]
    if others is not None:
        table = _as_frame(model, others)
        table_comb = model.predict_adjectives(table, combined=True)
        baseline = table_comb.mean(axis=0)
        distractors = table_comb.loc[[str(index) != object_id for index in table_comb.index]]
    else:
        baseline = pd.Series(0.5, index=list(vocabulary.adjectives))
        distractors = pd.DataFrame(columns=list(vocabulary.adjectives))
    poles = []
    for axis in vocabulary.axes:
        perceptual = axis.pick(pole_perc[axis.first], pole_perc[axis.second])
        combined = axis.pick(pole_comb[axis.first], pole_comb[axis.second])
        poles.append(
            PoleConfidence(
                axis.name,
                perceptual,
                float(pole_perc[perceptual]),
                combined,
                float(pole_comb[combined]),
                float(pole_comb[combined] - baseline[combined]),
            )
        )
    distinctive, left = _distinctive(vocabulary, poles, distractors, int(max_adjectives))
    nouns = pd.DataFrame({"s_perc": noun_perc, "s_comb": noun_comb})
    return Description(object_id, str(noun_comb.idxmax()), nouns, tuple(poles), distinctive, left)


def _distinctive(vocabulary, poles, distractors: pd.DataFrame, limit: int) -> tuple[tuple[str, ...], tuple[str, ...]]:
    candidates = sorted((p for p in poles if p.contrast > 0), key=lambda p: -p.contrast)
    left = [str(index) for index in distractors.index]
    if not left:
        return tuple(p.pole for p in candidates[:limit]), ()
    kept: list[str] = []
    for candidate in candidates:
        if not left or len(kept) == limit:
            break
        antonym = vocabulary.axis(candidate.axis).other(candidate.pole)
        has_pole = distractors.loc[left, candidate.pole] >= distractors.loc[left, antonym]
        ruled_out = [index for index, same in zip(left, has_pole.to_numpy(), strict=True) if not same]
        if ruled_out:
            kept.append(candidate.pole)
            left = [index for index in left if index not in set(ruled_out)]
    return tuple(kept), tuple(left)


def describe_object(model, table: FeatureTable, row: str, *, max_adjectives: int = 3) -> Description:
    """Describe the object of ``table`` at row id ``row`` (or with object id ``row``), against the table.

    Raises
    ------
    VocabularyError
        No such row (naming the nearest ids), or an object id with several rows (trials).
    """
    index = [str(i) for i in table.features.index]
    if row not in index:
        rows = [i for i, obj in zip(index, table.objects.astype(str), strict=True) if obj == row]
        if len(rows) > 1:
            raise VocabularyError(f"the object {row!r} has {len(rows)} rows; name one: {', '.join(rows[:5])}")
        if not rows:
            close = suggest(row, index)
            hint = f"; did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
            raise VocabularyError(f"no object {row!r} in the table{hint}")
        row = rows[0]
    features = table.features.loc[row]
    features.name = row
    return describe(model, features, others=table.features, max_adjectives=max_adjectives)


def features_from_folder(folder: str | Path) -> pd.Series:
    """The features of one recordings folder (needs :mod:`coconcepts.perception`).

    Raises
    ------
    DataError
        When perception is not available in this installation.
    """
    try:
        from ..data.recordings import read_recording
        from ..perception import features_from_recording
    except ImportError as exc:
        raise DataError(f"describing a recordings folder needs coconcepts.perception ({exc})") from None
    try:
        return features_from_recording(read_recording(folder))
    except CoconceptsError:
        raise
    except ValueError as exc:
        raise DataError(f"{folder}: {exc}") from None
