"""Relevance judged where the Mahalanobis distance lives: by each feature's share of the decision.

``relevance="decision"`` of :class:`~coconcepts.concepts.prototype.PrototypeClassifier`, for
``distance="mahalanobis"`` (issue 26). The t score judges each feature alone, in its own units;
but the Mahalanobis distance decides in whitened units, where a feature that separates little
by itself can carry much of the decision once its near-copies are accounted for (and the
reverse). So the features of category l are read off the decision itself: with
``Delta_l = mu_l - mu_rest`` (the category's standardised mean less the mean of all other
categories' examples) and ``w_l = Sigma^-1 Delta_l`` (the one-against-the-rest LDA direction
under the pooled covariance Sigma), the squared separation ``Delta_l^T Sigma^-1 Delta_l`` is
the sum over features of ``c_li = Delta_li w_li``. The fewest features whose ``|c_li|`` add up
to ``coverage`` of their sum are relevant, '+' where the category's mean is above the rest's
and '-' below, so that the prototype strings of Tables III and IV read as before. With
``coverage=1`` every feature that takes part in any category's decision is relevant for every
category, and the distance is shrinkage LDA's (with equal class shares).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..errors import ParameterError
from .relevance import RelevanceResult

if TYPE_CHECKING:  # the covariance (scipy.linalg) is imported where a decision is computed
    from .shrunk_covariance import DiagonalPlusLowRank

__all__ = [
    "DECISION",
    "DEFAULT_COVERAGE",
    "check_decision",
    "decision_contributions",
    "decision_labels",
    "decision_relevance",
]

#: The name ``relevance=`` takes.
DECISION = "decision"
#: The share of the decision's |contributions| the relevant features carry.
DEFAULT_COVERAGE = 0.9


def decision_contributions(
    means: np.ndarray, counts: np.ndarray, covariance: DiagonalPlusLowRank
) -> tuple[np.ndarray, np.ndarray]:
    """``Delta_l`` and ``c_l = Delta_l * Sigma^-1 Delta_l`` of every category (see the module).

    Parameters
    ----------
    means : ndarray of shape (n_categories, n_features)
        Standardised category means.
    counts : ndarray of shape (n_categories,)
        Examples per category (the rest's mean weighs the other categories by them).
    covariance : DiagonalPlusLowRank
        The pooled covariance Sigma.

    Returns
    -------
    differences, contributions : ndarray of shape (n_categories, n_features)
        0 for a category with no rest (a single category).

    Examples
    --------
    Worked by hand: Sigma = I, categories at (2, 0) and (0, 1), one example each: Delta of the
    first is (2, -1), so c = (4, 1).

    >>> from coconcepts.concepts.shrunk_covariance import DiagonalPlusLowRank
    >>> identity = DiagonalPlusLowRank(np.ones(2), np.zeros((2, 1)))
    >>> decision_contributions(np.array([[2.0, 0.0], [0.0, 1.0]]), np.array([1, 1]), identity)[1][0].tolist()
    [4.0, 1.0]
    """
    means = np.asarray(means, dtype=float)
    counts = np.asarray(counts, dtype=float)
    total = (counts[:, None] * means).sum(axis=0)
    rest = counts.sum() - counts
    rest_mean = (total - counts[:, None] * means) / np.where(rest > 0, rest, 1.0)[:, None]
    differences = np.where(rest[:, None] > 0, means - rest_mean, 0.0)
    weights = covariance.solve(differences.T).T
    return differences, differences * weights


def decision_labels(
    means: np.ndarray, counts: np.ndarray, covariance: DiagonalPlusLowRank, *, coverage: float = DEFAULT_COVERAGE
) -> np.ndarray:
    """'+', '-' or '*' of every (category, feature) by its share of the decision (see the module).

    Parameters
    ----------
    means, counts, covariance
        As for :func:`decision_contributions`.
    coverage : float in (0, 1]
        The share of the sum of ``|c_li|`` the relevant features of each category carry; 1:
        every feature with a contribution in any category, for every category.

    Returns
    -------
    ndarray of str of shape (n_categories, n_features)

    Raises
    ------
    ValueError
        For a coverage outside (0, 1].

    Examples
    --------
    With c = (4, 1) as in :func:`decision_contributions`: 0.8 of 5 is carried by the first
    feature alone, 0.9 needs both (the second mean is below the rest's: '-').

    >>> from coconcepts.concepts.shrunk_covariance import DiagonalPlusLowRank
    >>> identity = DiagonalPlusLowRank(np.ones(2), np.zeros((2, 1)))
    >>> means, counts = np.array([[2.0, 0.0], [0.0, 1.0]]), np.array([1, 1])
    >>> ["".join(r) for r in decision_labels(means, counts, identity, coverage=0.8)]
    ['+*', '-*']
    >>> ["".join(r) for r in decision_labels(means, counts, identity, coverage=0.9)]
    ['+-', '-+']
    """
    coverage = float(coverage)
    if not 0.0 < coverage <= 1.0:
        raise ValueError(f"coverage must be in (0, 1], not {coverage!r}")
    differences, contributions = decision_contributions(means, counts, covariance)
    size = np.abs(contributions)
    labels = np.full(size.shape, "*", dtype="<U1")
    if coverage == 1.0:
        # Every feature that takes part in any category's decision, for every category: one set
        # for all, so that the distance is shrinkage LDA's decision (equal class shares). Cut by
        # each category's own |c|, a feature on which one category sits exactly at the rest's mean
        # (c = 0 for it alone) would leave that category's distance without a term every other
        # category pays, and an object far out on that feature would fall to it (CY101, 10 folds:
        # a bottle named tin). Such a feature is '+' (at or above the rest's mean).
        chosen = np.broadcast_to((size > 0).any(axis=0), size.shape)
        labels[chosen & (differences >= 0)] = "+"
        labels[chosen & (differences < 0)] = "-"
        return labels
    # Stable order, so that ties go to the earlier feature whatever the platform.
    order = np.argsort(-size, axis=1, kind="stable")
    carried = np.cumsum(np.take_along_axis(size, order, axis=1), axis=1)
    needed = coverage * carried[:, -1:]
    # The first feature whose running sum reaches the share, and every feature before it.
    n_chosen = np.argmax(carried >= needed * (1 - 1e-12), axis=1) + 1
    rank = np.empty_like(order)
    np.put_along_axis(rank, order, np.arange(size.shape[1])[None, :].repeat(size.shape[0], axis=0), axis=1)
    chosen = (rank < n_chosen[:, None]) & (size > 0)
    labels[chosen & (differences > 0)] = "+"
    labels[chosen & (differences < 0)] = "-"
    return labels


def check_decision(relevance: str, distance: str) -> bool:
    """Whether ``relevance`` is ``"decision"``, which needs ``distance="mahalanobis"``.

    Raises
    ------
    ParameterError
        For ``"decision"`` with another distance.

    Examples
    --------
    >>> check_decision("tscore", "diagonal")
    False
    """
    if relevance == DECISION and distance != "mahalanobis":
        raise ParameterError(
            "relevance='decision' reads the relevant features off the Mahalanobis distance's own "
            f"decision: it needs distance='mahalanobis', not {distance!r}"
        )
    return relevance == DECISION


def decision_relevance(
    means: np.ndarray, counts: np.ndarray, covariance: DiagonalPlusLowRank | None, params: dict | None = None
) -> tuple[np.ndarray, RelevanceResult]:
    """A classifier's labels and their :class:`RelevanceResult` (categories without examples all '*').

    ``covariance`` None gives every label '*': the placeholder until the covariance is known.
    ``params`` holds the ``coverage`` (:data:`DEFAULT_COVERAGE` when not given).

    Raises
    ------
    ParameterError
        For a bad coverage, or another parameter.
    """
    labels = np.full(np.shape(means), "*", dtype="<U1")
    if covariance is not None:
        params = dict(params or {})
        coverage = params.pop("coverage", DEFAULT_COVERAGE)
        if params:
            raise ParameterError(f"relevance='decision' takes relevance_params 'coverage' only, not {sorted(params)}")
        seen = np.asarray(counts) > 0
        try:
            labels[seen] = decision_labels(np.asarray(means)[seen], np.asarray(counts)[seen], covariance,
                                           coverage=coverage)
        except (TypeError, ValueError) as exc:
            raise ParameterError(f"relevance_params: {exc}") from None
    return labels, RelevanceResult(labels, DECISION)
