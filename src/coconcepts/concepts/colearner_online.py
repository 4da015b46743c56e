"""A co-learner that keeps learning: :meth:`CoLearner.partial_fit`, equal to a fit on everything.

Every statistic a :class:`~coconcepts.concepts.colearner.CoLearner` is made of merges exactly:
per category counts, means and sums of squared deviations (Eqs. 1, 2), the standardisation
(their pooled mean and deviation) and the co-occurrence counts (Table I). So learning one more
chunk of objects merges the chunk's statistics into the model's, in raw feature units, then
derives everything the way ``fit`` does: the standardisation from the merged statistics, every
classifier from its merged statistics in the new standardised units, the relevance labels by the
same clusterers with the same seed streams, Table II from the merged counts. The result is
``fit`` on the old objects and the chunk together (up to rounding), which the tests check.

The vocabulary grows with the chunk: an unknown noun is a new category (appended, as ``fit``
would order it on the grown table), and an unknown axis a new one, learned from the objects whose
pole on it is known, which are all in the chunk. ``fit`` refuses an axis one of whose poles has no
example, and so does this: a new axis needs an example of each pole.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..data.vocabulary import Axis, Vocabulary
from ..errors import DataError, VocabularyError
from ..seeds import spawn_seeds
from .feature_scores import SCORES
from .inputs import check_features, check_nouns, refuse_case_variants
from .mahalanobis import refuse_online
from .statistics import CategoryStatistics

__all__ = ["grown_poles", "partial_fit"]


def _missing(value) -> bool:
    return value is None or value is pd.NA or (isinstance(value, float) and np.isnan(value))


def grown_poles(
    vocabulary: Vocabulary, adjectives, n: int, nouns: np.ndarray
) -> tuple[pd.DataFrame, Vocabulary]:
    """The chunk's poles, one column per axis of the grown vocabulary, and that vocabulary.

    Known axes keep their order; new axes follow in the chunk's column order, new nouns in order
    of first appearance, as :func:`~coconcepts.concepts.inputs.check_poles` orders a grown table.
    An axis named the other way round ("soft-hard" for "hard-soft") is refused: on one table the
    two names would be two columns.
    """
    frame = pd.DataFrame(adjectives).reset_index(drop=True) if adjectives is not None else pd.DataFrame()
    if len(frame.columns) and len(frame) != n:
        raise DataError(f"adjectives for {len(frame)} objects, features for {n}")
    axes = list(vocabulary.axes)
    columns: dict[str, list] = {}
    for column in frame.columns:
        axis = Axis.parse(str(column))
        reversed_name = f"{axis.second}-{axis.first}"
        if reversed_name in vocabulary.axis_names:
            raise VocabularyError(f"the axis {axis.name!r} is the model's {reversed_name!r}: name it {reversed_name!r}")
        values = []
        for position, value in enumerate(frame[column].tolist()):
            if _missing(value):
                values.append(None)
            elif str(value) in axis.poles:
                values.append(str(value))
            else:
                raise DataError(f"object {position}: {value!r} is not a pole of the axis {axis.name!r}")
        if axis.name not in vocabulary.axis_names:
            axes.append(axis)
        columns[axis.name] = values
    new_nouns = [noun for noun in dict.fromkeys(nouns.tolist()) if noun not in vocabulary.nouns]
    grown = Vocabulary((*vocabulary.nouns, *new_nouns), tuple(axes))
    poles = pd.DataFrame(
        {axis.name: columns.get(axis.name, [None] * n) for axis in grown.axes}, dtype=object, index=range(n)
    )
    return poles, grown


def _counts(nouns: np.ndarray, poles: pd.DataFrame, vocabulary: Vocabulary) -> pd.DataFrame:
    """Table I of the chunk: how many of its objects of each noun carry each adjective."""
    codes = np.array([vocabulary.nouns.index(noun) for noun in nouns], dtype=np.intp)
    counts = np.zeros((len(vocabulary.nouns), len(vocabulary.adjectives)), dtype=np.int64)
    for column, adjective in enumerate(vocabulary.adjectives):
        has = (poles[vocabulary.axis_of(adjective).name].to_numpy(dtype=object) == adjective).astype(bool)
        np.add.at(counts[:, column], codes[has], 1)
    return pd.DataFrame(counts, index=list(vocabulary.nouns), columns=list(vocabulary.adjectives))


def _merged(
    old: CategoryStatistics | None, old_classes, classes, X: np.ndarray, labels: np.ndarray, center, scale
) -> CategoryStatistics:
    """Old statistics (standardised by ``center``, ``scale``) in raw units, merged with ``X``'s."""
    classes = np.asarray(classes)
    chunk = CategoryStatistics.from_data(X, np.searchsorted(classes, labels), len(classes))
    if old is None:
        return chunk
    raw = old.unstandardized(center, scale).reindexed(np.searchsorted(classes, old_classes), len(classes))
    return raw.merge(chunk)


def partial_fit(model, X, nouns: Sequence[str], adjectives, *, modalities: Sequence[str] | None = None):
    """Learn one more chunk of objects into a fitted ``model`` (see the module docstring).

    Raises
    ------
    ParameterError
        With ``distance="mahalanobis"``, whose covariance needs the learning rows themselves.
    """
    refuse_online(model.distance, "partial_fit")
    X_array, _ = check_features(X, expected=model.feature_names_in_ if isinstance(X, pd.DataFrame) else None)
    if X_array.shape[1] != model.n_features_in_:
        raise DataError(f"X has {X_array.shape[1]} features, the model was learned with {model.n_features_in_}")
    if modalities is not None and tuple(modalities) != tuple(model.modalities_):
        raise DataError("the modalities differ from those the model was learned with")
    nouns = check_nouns(nouns, len(X_array))
    refuse_case_variants(nouns, model.vocabulary_.nouns)  # fit on everything would refuse them
    poles, vocabulary = grown_poles(model.vocabulary_, adjectives, len(X_array), nouns)
    center, scale = model.center_, model.scale_
    noun_classes = np.array(sorted(vocabulary.nouns))
    noun_stats = _merged(
        model.noun_classifier_.statistics_, model.noun_classifier_.classes_, noun_classes, X_array, nouns, center, scale
    )
    axis_stats = {}
    for axis in vocabulary.axes:
        known = poles[axis.name].notna().to_numpy()
        old = model.axis_classifiers_.get(axis.name)
        stats = _merged(
            None if old is None else old.statistics_,
            None if old is None else old.classes_,
            sorted(axis.poles),
            X_array[known],
            poles[axis.name][known].to_numpy(dtype=object).astype(str),
            center,
            scale,
        )
        for pole in axis.poles:
            if stats.counts[sorted(axis.poles).index(pole)] == 0:
                raise DataError(f"the pole {pole!r} of the axis {axis.name!r} has no learning example")
        axis_stats[axis.name] = stats
    # The standardisation of the grown learning set, by fit's rule.
    _, new_center, variance = noun_stats.pooled()
    new_scale = np.sqrt(variance)
    new_scale[new_scale <= 1e-12 * np.maximum(np.abs(new_center), 1.0)] = 1.0
    counts = model.cooccurrence_counts_.reindex(
        index=list(vocabulary.nouns), columns=list(vocabulary.adjectives), fill_value=0
    ) + _counts(nouns, poles, vocabulary)
    counts.index.name, counts.columns.name = "noun", "adjective"

    model.vocabulary_, model.center_, model.scale_ = vocabulary, new_center, new_scale
    groups = list(model.modalities_)
    seeds = spawn_seeds(model.random_state, 3 + len(vocabulary.axes))  # fit's streams, in fit's order
    noun_seed, adjective_seed, cooccurrence_seed, *axis_seeds = seeds
    model.noun_classifier_ = model._classifier(noun_seed).fit_statistics(
        noun_stats.standardized(new_center, new_scale), noun_classes, feature_groups=groups
    )
    model.axis_classifiers_ = {
        axis.name: model._classifier(seed).fit_statistics(
            axis_stats[axis.name].standardized(new_center, new_scale), sorted(axis.poles), feature_groups=groups
        )
        for axis, seed in zip(vocabulary.axes, axis_seeds, strict=True)
    }
    # From here on exactly as the end of CoLearner.fit: keep the two in step (a test compares them).
    if model.noun_classifier_.scope != "category" and model.relevance not in SCORES and len(vocabulary.axes) > 1:
        model._pool_adjective_relevance(adjective_seed)
    model._learn_cooccurrence(counts, cooccurrence_seed)
    return model
