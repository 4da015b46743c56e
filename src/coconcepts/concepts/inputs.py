"""Checking what a learner is given: features, nouns and axis poles, with clear errors.

Shared by :class:`~coconcepts.concepts.colearner.CoLearner` and the baselines, so that every model
refuses the same bad input with the same message.
"""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd

from ..data.table import FeatureTable
from ..data.table_io import MAX_FEATURE_MAGNITUDE
from ..data.vocabulary import Axis, Vocabulary, check_word
from ..errors import CoconceptsWarning, DataError, VocabularyError

__all__ = ["check_features", "check_learning_table", "check_nouns", "check_poles", "refuse_case_variants"]


def check_features(X, expected=None) -> tuple[np.ndarray, np.ndarray]:
    if isinstance(X, pd.DataFrame):
        # Column names that are all strings already are taken as they are: str() of each of
        # CY101's 4,318 names, in every fit of a weight search, was a tenth of its time.
        names = (
            np.asarray(X.columns, dtype=object)
            if pd.api.types.infer_dtype(X.columns, skipna=False) == "string"
            else np.asarray([str(c) for c in X.columns], dtype=object)
        )
        if expected is not None and list(names) != list(expected):
            missing = [n for n in expected if n not in set(names)]
            extra = [n for n in names if n not in set(expected)]
            raise DataError(
                f"the features differ from those the model was learned with "
                f"(missing: {missing[:5]}, unknown: {extra[:5]})"
                if missing or extra else "the features are in another order than when learned"
            )
        try:
            array = X.to_numpy(dtype=float)
        except (TypeError, ValueError):
            raise DataError("features must be numeric") from None
    else:
        try:
            array = np.asarray(X, dtype=float)
        except (TypeError, ValueError):
            raise DataError("features must be numeric") from None
        if array.ndim != 2:
            raise DataError(f"features must be a 2-D array (objects x features), not {array.ndim}-D")
        names = np.asarray([f"x{i}" for i in range(array.shape[1])], dtype=object) if expected is None else expected
    if array.ndim == 2 and array.shape[0] == 0:
        raise DataError("there are no objects (the features have 0 rows)")
    # Finite but huge values (1e308) pass isfinite and make every statistic overflow.
    with np.errstate(invalid="ignore"):
        bad = np.argwhere(~(np.abs(array) <= MAX_FEATURE_MAGNITUDE))
    if len(bad):
        row, column = bad[0]
        value = array[row, column]
        problem = "is not finite" if not np.isfinite(value) else f"is beyond ±{MAX_FEATURE_MAGNITUDE:g}"
        raise DataError(f"feature {names[column]!r} of object {row} {problem} ({value})")
    return array, names


def check_nouns(nouns, n: int, *, two_at_least: bool = False) -> np.ndarray:
    values = np.asarray(pd.Series(list(nouns), dtype=object))
    if len(values) != n:
        raise DataError(f"{len(values)} nouns for {n} objects")
    for position, value in enumerate(values):
        if value is None or (isinstance(value, float) and np.isnan(value)) or str(value) == "":
            raise DataError(f"object {position} has no noun; every learning object needs one")
    nouns = values.astype(str)
    _check_noun_spellings(nouns, two_at_least)
    return nouns


def _check_noun_spellings(nouns: np.ndarray, two_at_least: bool) -> None:
    """No two nouns told apart by case only (as the table reader checks); two at least if asked."""
    spellings, first = np.unique(nouns, return_index=True)
    if two_at_least and len(spellings) == 1:
        raise DataError(_ONE_NOUN.format(noun=str(spellings[0])))
    seen: dict[str, int] = {}
    for position in np.sort(first):
        noun = str(nouns[position])
        try:
            check_word(noun, "noun")
        except VocabularyError as exc:
            raise DataError(f"object {position}: {exc}") from None
        if noun.casefold() in seen:
            other = seen[noun.casefold()]
            raise DataError(
                f"the nouns {str(nouns[other])!r} (object {other}) and {noun!r} (object {position}) "
                "differ in case only; write them alike"
            )
        seen[noun.casefold()] = int(position)


def refuse_case_variants(nouns: np.ndarray, known) -> None:
    """No new noun that differs from a ``known`` one in case only (``BALL`` beside ``ball``), as fit refuses."""
    known = {str(noun).casefold(): str(noun) for noun in known}
    for position, noun in enumerate(nouns):
        other = known.get(str(noun).casefold())
        if other is not None and other != noun:
            raise DataError(f"object {position}: the noun {str(noun)!r} differs from the model's {other!r} in case "
                            "only; write them alike")


_ONE_NOUN = "holds one noun only ({noun!r}); co-learning tells nouns apart and needs two at least"


def check_poles(adjectives, n: int, nouns: np.ndarray) -> tuple[pd.DataFrame, Vocabulary]:
    frame = pd.DataFrame(adjectives).reset_index(drop=True)
    if len(frame) != n:
        raise DataError(f"adjectives for {len(frame)} objects, features for {n}")
    axes, columns = [], {}
    for column in frame.columns:
        axis = Axis.parse(str(column))
        values = []
        for position, value in enumerate(frame[column].tolist()):
            if value is None or (isinstance(value, float) and np.isnan(value)) or value is pd.NA:
                values.append(None)
            elif str(value) in axis.poles:
                values.append(str(value))
            else:
                raise DataError(f"object {position}: {value!r} is not a pole of the axis {axis.name!r}")
        for pole in axis.poles:
            if pole not in values:
                raise DataError(f"the pole {pole!r} of the axis {axis.name!r} has no learning example")
        axes.append(axis)
        columns[axis.name] = values
    nouns_in_order = tuple(dict.fromkeys(nouns.tolist()))
    return pd.DataFrame(columns, dtype=object, index=range(n)), Vocabulary(nouns_in_order, tuple(axes))


def check_learning_table(table: FeatureTable, *, folds: bool = False) -> None:
    """Refuse a learning table of one noun; warn of categories that give no spread to learn.

    The one check that ``fit`` and ``evaluate`` share, so that they judge a table alike: a
    single noun is an error; a noun with one object only, and a noun or pole whose rows are
    all equal (duplicated rows), get a :class:`~coconcepts.errors.CoconceptsWarning` each.

    Parameters
    ----------
    table : FeatureTable
        The rows learned from (every row with a noun).
    folds : bool
        The table is cut into grouped folds (``evaluate``) rather than learned whole (``fit``),
        which changes what a noun of one object means.

    Raises
    ------
    DataError
        If the table holds one noun only.
    """
    where = f"{table.source}: " if table.source else ""
    nouns = table.nouns.dropna()
    spellings = pd.unique(nouns.to_numpy())
    if len(spellings) == 1:
        raise DataError(_ONE_NOUN.format(noun=str(spellings[0])), file=table.source, column="noun")
    objects = table.objects[nouns.index].groupby(nouns.to_numpy()).nunique()
    lonely = [str(noun) for noun in spellings if objects[noun] == 1]
    if lonely:
        named = ", ".join(repr(noun) for noun in lonely[:5])
        named += f" and {len(lonely) - 5} more" if len(lonely) > 5 else ""
        which = "the noun " + named + " has" if len(lonely) == 1 else "the nouns " + named + " have"
        consequence = (
            "the fold that tests such an object learns without its noun, which is then always named wrongly"
            if folds
            else "a prototype of one object has no spread to learn (the variance floor stands in for it)"
        )
        warnings.warn(f"{where}{which} one object only: {consequence}", CoconceptsWarning, stacklevel=2)
    values = table.features.to_numpy()
    row_of = {key: position for position, key in enumerate(table.features.index)}
    categories = [("noun", nouns)] + [(f"pole of {axis}", table.poles[axis].dropna()) for axis in table.poles.columns]
    for kind, labels in categories:
        positions = np.array([row_of[key] for key in labels.index], dtype=int)
        for label in pd.unique(labels.to_numpy()):
            rows = values[positions[labels.to_numpy() == label]]
            if len(rows) > 1 and not np.ptp(rows, axis=0).any():
                warnings.warn(
                    f"{where}every feature is the same in the {len(rows)} rows of the {kind} {str(label)!r} "
                    "(duplicated rows?): its prototype has no spread to learn",
                    CoconceptsWarning,
                    stacklevel=2,
                )
