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

``distance="mahalanobis"`` learns online too (an online Ledoit-Wolf): its pooled covariance is
a diagonal plus a low-rank factor made of each class's centred rows, and every class's
shrinkage weight comes from its rows' Gram matrix, so the mergeable statistics are the rows
themselves. The model keeps them (standardised, once for the noun classifier, by position for
each axis); a chunk's rows are appended in raw units and restandardised with the merged
standardisation, and each classifier's covariance is derived from them as ``fit`` derives it.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pandas as pd

from ..data.vocabulary import Axis, Vocabulary
from ..errors import DataError, VocabularyError
from ..seeds import spawn_seeds
from .inputs import check_features, check_nouns, refuse_case_variants
from .statistics import CategoryStatistics
from .targets import NOUNS, pool_adjective_relevance, pools_adjectives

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


def _grown_rows(model, X: np.ndarray, nouns: np.ndarray, poles: pd.DataFrame, vocabulary: Vocabulary,
                center: np.ndarray, scale: np.ndarray) -> dict[str, dict]:
    """The learning rows after the chunk, for the classifiers that measure the Mahalanobis distance.

    Empty when none does. Otherwise ``"all"``: every object's standardised row and noun code
    (the model's ``learning_rows_``, ``learning_nouns_``), and per such target ("nouns" or an
    axis's name) its ``learning_rows`` and ``learning_codes`` for
    :meth:`~coconcepts.concepts.prototype.PrototypeClassifier.fit_statistics`, with an axis's
    ``index`` among all rows. The rows are the kept ones in raw units followed by the chunk's,
    all standardised by ``center`` and ``scale``: the rows fit would standardise on the old
    objects and the chunk together.
    """
    if not hasattr(model, "learning_rows_"):
        return {}
    n_old = len(model.learning_rows_)
    raw = np.vstack([model.learning_rows_ * model.scale_ + model.center_, X])
    standardized = (raw - center) / scale
    every_noun = np.concatenate([model.noun_classifier_.classes_[model.learning_nouns_], nouns])
    noun_codes = np.searchsorted(np.array(sorted(vocabulary.nouns)), every_noun)
    grown = {"all": {"learning_rows": standardized, "learning_codes": noun_codes}}
    if model._classifier(None, NOUNS).distance == "mahalanobis":
        grown[NOUNS] = grown["all"]
    for axis in vocabulary.axes:
        if model._classifier(None, axis.name).distance != "mahalanobis":
            continue
        known = poles[axis.name].notna().to_numpy()
        old = model.axis_classifiers_.get(axis.name)
        old_index = getattr(model, "axis_learning_rows_", {}).get(axis.name, np.zeros(0, dtype=np.intp))
        old_poles = old.classes_[old.learning_codes_] if old is not None else np.zeros(0, dtype=str)
        index = np.concatenate([old_index, n_old + np.flatnonzero(known)]).astype(np.intp)
        labels = np.concatenate([old_poles, poles[axis.name][known].to_numpy(dtype=object).astype(str)])
        grown[axis.name] = {"learning_rows": standardized[index], "index": index,
                            "learning_codes": np.searchsorted(np.array(sorted(axis.poles)), labels)}
    return grown


def partial_fit(model, X, nouns: Sequence[str], adjectives, *, modalities: Sequence[str] | None = None):
    """Learn one more chunk of objects into a fitted ``model`` (see the module docstring).
    """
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

    rows = _grown_rows(model, X_array, nouns, poles, vocabulary, new_center, new_scale)
    # Each classifier's rows are given it; the axes' positions among all rows are the model's.
    indexes = {name: grown.pop("index") for name, grown in rows.items() if "index" in grown}
    if rows:
        every = rows.pop("all")
        model.learning_rows_, model.learning_nouns_ = every["learning_rows"], every["learning_codes"]

    model.vocabulary_, model.center_, model.scale_ = vocabulary, new_center, new_scale
    groups = list(model.modalities_)
    seeds = spawn_seeds(model.random_state, 3 + len(vocabulary.axes))  # fit's streams, in fit's order
    noun_seed, adjective_seed, cooccurrence_seed, *axis_seeds = seeds
    model.noun_classifier_ = model._classifier(noun_seed, "nouns").fit_statistics(
        noun_stats.standardized(new_center, new_scale), noun_classes, feature_groups=groups, **rows.get(NOUNS, {})
    )
    model.axis_classifiers_ = {
        axis.name: model._classifier(seed, axis.name).fit_statistics(
            axis_stats[axis.name].standardized(new_center, new_scale),
            sorted(axis.poles),
            feature_groups=groups,
            **rows.get(axis.name, {}),
        )
        for axis, seed in zip(vocabulary.axes, axis_seeds, strict=True)
    }
    if rows:
        model.axis_learning_rows_ = indexes
    # From here on exactly as the end of CoLearner.fit: keep the two in step (a test compares them).
    if pools_adjectives(model):
        pool_adjective_relevance(model, adjective_seed)
    model._learn_cooccurrence(counts, cooccurrence_seed)
    return model
