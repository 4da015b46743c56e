"""A prototype classifier's state as plain data: what it writes into a model file, and how it is rebuilt.

A mixin of :class:`~coconcepts.concepts.prototype.PrototypeClassifier` and of the light
:class:`~coconcepts.concepts.fitted.FittedPrototypes` (so that the estimator and the model
file's reader check and rebuild the state with the same code), kept apart so that the
classifier's module stays about the equations (as :mod:`.colearner_state` is the co-learner's).
Every distance but ``"mahalanobis"`` needs the class statistics, the standardisation and the
relevance labels only; ``"mahalanobis"`` also needs the standardised learning rows and their
classes, from which its pooled covariance is derived on loading as ``fit`` derives it.
"""

from __future__ import annotations

from typing import Self

import numpy as np

from ..data.model_file import check_numbers, plain
from .constraints import check_parameters
from .relevance import RelevanceResult
from .state_checks import MEAN_BOUND, check_relevance_params, check_relevance_result, check_standardization
from .statistics import CategoryStatistics

__all__ = ["PrototypeState", "check_row_index"]


def check_row_index(values, n_rows: int, name: str = "learning row index", *, increasing: bool = True) -> np.ndarray:
    """``values`` as integer positions in ``range(n_rows)``: increasing (each once at most) unless not ``increasing``.

    Raises
    ------
    ValueError
        Naming ``name`` and what is wrong.

    Examples
    --------
    >>> check_row_index([0, 2], 3).tolist()
    [0, 2]
    """
    array = np.asarray(values, dtype=float).reshape(-1)
    if not np.all(np.isfinite(array)) or not np.array_equal(array, np.round(array)):
        raise ValueError(f"{name} must hold whole numbers")
    index = array.astype(np.intp)
    if not increasing:
        if index.size and (index.min() < 0 or index.max() >= n_rows):
            raise ValueError(f"{name} must be positions among {n_rows}")
        return index
    if index.size and (index[0] < 0 or index[-1] >= n_rows or np.any(np.diff(index) <= 0)):
        raise ValueError(f"{name} must be increasing positions among {n_rows} rows")
    return index


class PrototypeState:
    """``to_dict`` and ``from_dict`` of a prototype classifier (a mixin)."""

    def to_dict(self, *, learning_rows: bool = True) -> dict:
        """The fitted classifier as plain data (JSON-ready): what :meth:`from_dict` rebuilds it from.

        Its parameters, classes, class statistics (counts, raw means, sums of squared
        deviations), standardisation and relevance labels; everything else is derived from them
        as ``fit`` derives it. A ``random_state`` that is not an integer is stored as None.
        With ``distance="mahalanobis"`` also the class of every learning row and, if
        ``learning_rows``, the standardised rows themselves (a co-learner stores them once for
        all its classifiers).
        """
        self._check_fitted()
        params = self.get_params()
        if not isinstance(params["random_state"], int | None):
            params["random_state"] = None
        state = {
            "params": params,
            "classes": self.classes_.tolist(),
            "counts": self.statistics_.counts,
            "raw_means": self.statistics_.means,
            "raw_m2": self.statistics_.m2,
            "center": self.center_,
            "scale": self.scale_,
            "relevance": self.relevance_info_.to_dict() | {"labels": ["".join(r) for r in self.relevance_]},
        }
        if self.distance == "mahalanobis":
            state["learning_codes"] = self.learning_codes_
            if learning_rows:
                state["learning_rows"] = self.learning_rows_
        return plain(state)

    @classmethod
    def from_dict(cls, data: dict, *, learning_rows: np.ndarray | None = None) -> Self:
        """Inverse of :meth:`to_dict`, with no refitting; every number is checked first.

        Parameters
        ----------
        data : dict
        learning_rows : ndarray of shape (n_rows, n_features), optional
            The standardised learning rows of ``distance="mahalanobis"`` when ``data`` does not
            hold them (a co-learner's axis classifier: some rows of its noun classifier's).

        Raises
        ------
        ValueError, KeyError, TypeError
            For data that no fitted classifier could have written (the model-file reader turns
            them into one clear error).
        """
        clf = cls(**data["params"])
        check_parameters(clf)
        check_relevance_params(clf)
        clf.classes_ = np.asarray(data["classes"])
        k = len(clf.classes_)
        n = len(data["center"])
        stats = CategoryStatistics(
            check_numbers("counts", data["counts"], (k,), nonnegative=True, whole=True, bound=2.0**53),
            check_numbers("means", data["raw_means"], (k, n), bound=MEAN_BOUND),
            check_numbers("squared deviations", data["raw_m2"], (k, n), nonnegative=True),
        )
        clf.n_features_in_ = n
        clf.feature_groups_ = None
        info = RelevanceResult.from_dict(data["relevance"])
        check_relevance_result(info, k, n)
        center, scale = check_standardization(data["center"], data["scale"], n)
        clf._set_statistics(stats, center, scale)  # as fit ends, with the labels it saved
        clf.set_relevance(info.labels.reshape(clf.means_.shape), info)
        if clf.distance == "mahalanobis":
            codes = np.asarray(data["learning_codes"], dtype=float).reshape(-1)
            rows = data["learning_rows"] if learning_rows is None else learning_rows
            rows = check_numbers("learning rows", rows, (len(codes), n))
            if not np.all(np.isfinite(codes)) or not np.array_equal(codes, np.round(codes)) or np.any(
                (codes < 0) | (codes >= k)
            ):
                raise ValueError(f"learning codes must be class positions in range({k})")
            codes = codes.astype(np.intp)
            if not np.array_equal(np.bincount(codes, minlength=k), stats.counts):
                raise ValueError("the learning rows' classes do not match the class counts")
            clf._set_learning_rows(rows, codes, relabel=False)
        return clf
