"""The baselines' grid search: ``GridSearchCV``'s choice, with one scaling per inner fold.

A baseline is ``Pipeline([("scale", StandardScaler()), ("model", estimator)])`` searched over
its estimator's parameters only, so the scaler of an inner fold is the same for every point
of the grid: :func:`scaled_grid_search` fits it once per fold, not once per point, fits and
scores the bare estimator on the scaled rows, and reads the best point as ``GridSearchCV``
does (the highest mean balanced accuracy over the folds, the first in the grid's order among
equals). On a 20-object table most of ``GridSearchCV``'s time is its own bookkeeping per fit
(cloning, checking the same arrays again, the scorer's checks), which this skips; the fits,
the scores and the choice are the same, to the bit (tests/evaluation/test_grid_search.py).
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence

import numpy as np
from sklearn.base import clone
from sklearn.model_selection import ParameterGrid
from sklearn.pipeline import Pipeline

#: The prefix of the estimator's parameters in the pipeline's grid.
MODEL = "model__"


def balanced_accuracy(y_true: np.ndarray, y_pred: np.ndarray) -> float:
    """``sklearn.metrics.balanced_accuracy_score`` of integer codes, by the same arithmetic.

    The mean recall over the classes of ``y_true``; a predicted class absent from ``y_true``,
    or one class alone in both, gives scikit-learn's warning, worded as it words it
    (``warnings_`` counts it alike).

    Examples
    --------
    >>> balanced_accuracy(np.array([0, 1, 0, 0, 1, 0]), np.array([0, 1, 0, 0, 0, 1]))
    0.625
    """
    labels, codes = np.unique(np.concatenate([y_true, y_pred]), return_inverse=True)
    n = len(labels)
    if n == 1:  # confusion_matrix's own warning, which balanced_accuracy_score passes on
        warnings.warn(
            "A single label was found in 'y_true' and 'y_pred'. For the confusion matrix to have the correct "
            "shape, use the 'labels' parameter to pass all known labels.",
            UserWarning,
            stacklevel=2,
        )
    counts = np.bincount(codes[: len(y_true)] * n + codes[len(y_true) :], minlength=n * n).reshape(n, n)
    with np.errstate(divide="ignore", invalid="ignore"):
        per_class = np.diagonal(counts) / np.sum(counts, axis=1)
    if np.any(np.isnan(per_class)):
        warnings.warn("y_pred contains classes not in y_true", stacklevel=2)
        per_class = per_class[~np.isnan(per_class)]
    return float(np.mean(per_class))


def scaled_grid_search(
    pipeline: Pipeline,
    grid: Mapping[str, Sequence],
    folds: Sequence[tuple[np.ndarray, np.ndarray]],
    X: np.ndarray,
    y: np.ndarray,
) -> tuple[dict, Pipeline] | None:
    """The best point of ``grid`` over ``folds`` and the pipeline refitted with it on all rows.

    Parameters
    ----------
    pipeline : Pipeline
        ``("scale", transformer), ("model", estimator)``, not fitted.
    grid : mapping of str to sequence
        ``model__<parameter>`` to its values (``GridSearchCV``'s ``param_grid``).
    folds : sequence of (learn, test) index arrays
    X : ndarray of shape (n_rows, n_features)
    y : ndarray of int
        Class codes.

    Returns
    -------
    (best_params, fitted pipeline), or None
        None where the shortcut does not apply (a parameter of another step than the model's)
        or a fit fails: the caller then runs ``GridSearchCV``, which says how it failed.
    """
    if not all(name.startswith(MODEL) for name in grid):
        return None
    (_, scaler), (_, estimator) = pipeline.steps
    candidates = list(ParameterGrid(dict(grid)))
    scores = np.empty((len(candidates), len(folds)))
    # The fits' warnings wait until the search succeeds: after a failure GridSearchCV fits
    # again, and each warning must be counted once (TunedBaseline.warnings_).
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            for f, (learn, test) in enumerate(folds):
                fold_scaler = clone(scaler)
                X_learn = fold_scaler.fit_transform(X[learn])
                X_test = fold_scaler.transform(X[test])
                for c, params in enumerate(candidates):
                    model = clone(estimator).set_params(**{k.removeprefix(MODEL): v for k, v in params.items()})
                    scores[c, f] = balanced_accuracy(y[test], model.fit(X_learn, y[learn]).predict(X_test))
        except (ValueError, ArithmeticError, np.linalg.LinAlgError):
            return None
    means = np.average(scores, axis=1)
    if not np.all(np.isfinite(means)):
        return None
    for warning in caught:
        warnings.warn_explicit(warning.message, warning.category, warning.filename, warning.lineno)
    best = candidates[int(np.argmax(means))]  # the first of the highest, as GridSearchCV's rank 1
    return best, clone(pipeline).set_params(**best).fit(X, y)
