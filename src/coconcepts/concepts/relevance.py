"""Relevance labels '+', '-', '*' from clustering (mean, spread) points (Algorithm 1).

Each (category, feature) pair is a point (mu, spread) in standardised units. The points are
clustered into three groups, and the groups are named by the rule of RGNG.md (the paper named
them by hand): the group of lowest consistency |mu| / spread is '*' (inconsistent); of the other
two the one with the higher mean is '+' (consistently positive), the other '-'; a sign guard
turns a '+' group whose mean is not positive (or a '-' group whose mean is not negative) into '*'.

Clusterers are plug-ins named by string in :data:`CLUSTERERS`; ``"threshold"`` needs no
clustering at all. Beyond the paper, ``"tscore"`` and ``"fisher"`` judge every (category,
feature) by a statistic against the other categories (:mod:`.feature_scores`), and
``feature_groups`` clusters each block of features (a modality) on its own.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ..errors import ClusteringError
from ..seeds import spawn_seeds
from .feature_scores import SCORES, score_labels

__all__ = [
    "CLUSTERERS",
    "METHODS",
    "N_GROUPS",
    "RelevanceResult",
    "label_relevance",
    "name_clusters",
    "relabel_pooled",
    "threshold_labels",
]

#: '+', '-' and '*': the three groups of Algorithm 1.
N_GROUPS = 3
PLUS, MINUS, STAR = "+", "-", "*"
_EPS = 1e-12


@dataclass(frozen=True)
class RelevanceResult:
    """Relevance labels and how they were made (so that every prototype is auditable).

    Attributes
    ----------
    labels : ndarray of shape (n_categories, n_features)
        '+', '-' or '*' for every (category, feature).
    method : str
        The clusterer used (``"threshold"`` when the points could not be clustered).
    centres : list of ndarray of shape (n_groups, 2)
        The (mean, spread) centres of each clustering (one, or one per category).
    centre_labels : list of list of str
        The name of each centre.
    fallback : str or None
        Why the method asked for was not used, if it was not.
    """

    labels: np.ndarray
    method: str
    centres: list = field(default_factory=list)
    centre_labels: list = field(default_factory=list)
    fallback: str | None = None

    def to_dict(self) -> dict:
        """Plain data for JSON."""
        return {
            "labels": ["".join(row) for row in self.labels],
            "method": self.method,
            "centres": [np.asarray(c, dtype=float).tolist() for c in self.centres],
            "centre_labels": [list(names) for names in self.centre_labels],
            "fallback": self.fallback,
        }

    @classmethod
    def from_dict(cls, data: dict) -> RelevanceResult:
        """Inverse of :meth:`to_dict`."""
        labels = np.array([list(row) for row in data["labels"]], dtype="<U1")
        return cls(
            labels.reshape(len(data["labels"]), -1),
            data["method"],
            [np.asarray(c, dtype=float) for c in data["centres"]],
            [list(names) for names in data["centre_labels"]],
            data.get("fallback"),
        )


def name_clusters(centres: np.ndarray, *, sign_guard: bool = True) -> np.ndarray:
    """Name three (mean, spread) centres '+', '-', '*' by the rule of RGNG.md.

    Parameters
    ----------
    centres : ndarray of shape (n_centres, 2)
        Cluster centres (mean, spread).
    sign_guard : bool
        Turn a '+' centre with mean <= 0, or a '-' centre with mean >= 0, into '*'.

    Returns
    -------
    ndarray of shape (n_centres,)
        The name of each centre. With more than three centres, every centre other than the
        '+' and '-' ones is '*'.

    Examples
    --------
    >>> name_clusters(np.array([[1.2, 0.3], [0.0, 1.0], [-1.1, 0.4]])).tolist()
    ['+', '*', '-']
    """
    centres = np.asarray(centres, dtype=float)
    mean, spread = centres[:, 0], centres[:, 1]
    consistency = np.abs(mean) / (spread + _EPS)
    # Lowest consistency first; ties go to the larger spread, then the smaller |mean|.
    order = np.lexsort((np.arange(len(centres)), np.abs(mean), -spread, consistency))
    names = np.full(len(centres), STAR, dtype="<U1")
    rest = order[1:]
    if len(rest) >= 1:
        by_mean = rest[np.argsort(-mean[rest], kind="stable")]
        names[by_mean[0]] = PLUS
        if len(rest) >= 2:
            names[by_mean[-1]] = MINUS
    if sign_guard:
        names[(names == PLUS) & (mean <= 0)] = STAR
        names[(names == MINUS) & (mean >= 0)] = STAR
    return names


def threshold_labels(
    means: np.ndarray, spreads: np.ndarray, *, threshold: float = 1.0
) -> np.ndarray:
    """'+' where mean / spread > ``threshold``, '-' where < -``threshold``, else '*'.

    Examples
    --------
    >>> threshold_labels(np.array([2.0, 0.1, -3.0]), np.array([1.0, 1.0, 1.0])).tolist()
    ['+', '*', '-']
    """
    ratio = np.asarray(means, dtype=float) / (np.asarray(spreads, dtype=float) + _EPS)
    labels = np.full(ratio.shape, STAR, dtype="<U1")
    labels[ratio > threshold] = PLUS
    labels[ratio < -threshold] = MINUS
    return labels


def _kmeans(points: np.ndarray, random_state, **params) -> tuple[np.ndarray, np.ndarray]:
    from sklearn.cluster import KMeans

    from ..parallel import one_thread

    model = KMeans(N_GROUPS, n_init=params.pop("n_init", 10), random_state=random_state, **params)
    # A few thousand 2-D points: starting BLAS/OpenMP threads costs more than the work.
    with one_thread():
        assignment = model.fit_predict(points)
    return assignment, model.cluster_centers_


def _gmm(points: np.ndarray, random_state, **params) -> tuple[np.ndarray, np.ndarray]:
    from sklearn.mixture import GaussianMixture

    params.setdefault("covariance_type", "full")
    params.setdefault("reg_covar", 1e-6)
    from ..parallel import one_thread

    model = GaussianMixture(N_GROUPS, random_state=random_state, **params)
    with one_thread():
        assignment = model.fit(points).predict(points)
    return assignment, model.means_


def _rgng(points: np.ndarray, random_state, **params) -> tuple[np.ndarray, np.ndarray]:
    from .rgng import RobustGrowingNeuralGas

    params.setdefault("max_nodes", N_GROUPS)
    model = RobustGrowingNeuralGas(n_clusters=N_GROUPS, random_state=random_state, **params)
    model.fit(points)
    centres = model.cluster_centers_
    # Points go to the nearest centre (RGNG.md, step 5), outliers included.
    distances = ((points[:, None, :] - centres[None, :, :]) ** 2).sum(axis=2)
    return np.argmin(distances, axis=1), centres


#: Clusterers by name: ``f(points, random_state, **params) -> (assignment, centres)``.
CLUSTERERS: dict[str, Callable[..., tuple[np.ndarray, np.ndarray]]] = {
    "rgng": _rgng,
    "kmeans": _kmeans,
    "gmm": _gmm,
}
#: Every relevance rule: the clusterers of Algorithm 1, the threshold rule, and the
#: per-feature statistics against the rest (which need the categories' counts and variances).
METHODS = (*CLUSTERERS, "threshold", *SCORES)


def label_relevance(
    means: np.ndarray,
    spreads: np.ndarray,
    *,
    method: str = "rgng",
    pooled: bool = True,
    random_state=None,
    sign_guard: bool = True,
    point_guard: bool = False,
    params: dict | None = None,
    counts: np.ndarray | None = None,
    variances: np.ndarray | None = None,
    feature_groups: np.ndarray | None = None,
) -> RelevanceResult:
    """Label every (category, feature) '+', '-' or '*' (Algorithm 1 of the paper).

    Parameters
    ----------
    means : ndarray of shape (n_categories, n_features)
        Standardised category means (Eq. 1).
    spreads : ndarray of shape (n_categories, n_features)
        Standardised spreads (standard deviation, or Eq. 2's variance).
    method : {"rgng", "kmeans", "gmm", "threshold", "tscore", "fisher"}
        The clusterer, or ``"threshold"`` (mean / spread beyond ``params["threshold"]``,
        default 1), or a statistic against the rest (``params["threshold"]`` or
        ``params["top_k"]``; see :func:`.feature_scores.score_labels`).
    pooled : bool
        Cluster the points of all categories together (Algorithm 1), or each category's
        points on their own. The statistics judge every point on its own anyway.
    random_state : int, Generator or None
        Seed of the clusterer.
    sign_guard : bool
        See :func:`name_clusters`.
    point_guard : bool
        Also turn a single point whose mean's sign disagrees with its label into '*'.
    params : dict, optional
        Extra parameters of the clusterer.
    counts : ndarray of shape (n_categories,), optional
        Examples per category; needed by ``"tscore"`` and ``"fisher"``.
    variances : ndarray of shape (n_categories, n_features), optional
        Population variances (Eq. 2); needed by ``"tscore"`` and ``"fisher"``.
    feature_groups : array-like of shape (n_features,), optional
        A block label per feature (e.g. its modality): each block is clustered on its own, so
        that the thousands of points of a large block do not decide the clusters of a small
        one. By default all features are one block.

    Returns
    -------
    RelevanceResult

    Notes
    -----
    Fallback (documented, tested): a group of points with fewer than three distinct
    (mean, spread) values cannot be split into three clusters; its labels then come from the
    threshold rule, and :attr:`RelevanceResult.fallback` says so.

    Examples
    --------
    >>> means = np.array([[2.0, 0.0, -2.0, 1.9, 0.1, -2.1]])
    >>> spreads = np.array([[0.3, 1.0, 0.3, 0.2, 1.1, 0.3]])
    >>> label_relevance(means, spreads, method="kmeans", random_state=0).labels.tolist()
    [['+', '*', '-', '+', '*', '-']]
    """
    if method not in METHODS:
        raise ValueError(f"relevance method must be one of {METHODS}, not {method!r}")
    means = np.asarray(means, dtype=float)
    spreads = np.asarray(spreads, dtype=float)
    if means.shape != spreads.shape or means.ndim != 2:
        raise ValueError("means and spreads must be 2-D arrays of the same shape")
    if not (np.all(np.isfinite(means)) and np.all(np.isfinite(spreads))):
        raise ClusteringError("category means and spreads must be finite to label relevance")
    params = dict(params or {})
    if method in SCORES:
        if counts is None or variances is None:
            raise ValueError(f"relevance {method!r} needs the categories' counts and variances")
        labels = score_labels(means, np.asarray(variances, dtype=float), np.asarray(counts, dtype=float),
                              method=method, **params)
        return RelevanceResult(labels, method)
    threshold = float(params.pop("threshold", 1.0))
    groups = [np.arange(means.shape[0])] if pooled else [np.array([k]) for k in range(len(means))]
    blocks = [np.arange(means.shape[1])] if feature_groups is None else _blocks(feature_groups, means.shape[1])
    labels = np.full(means.shape, STAR, dtype="<U1")
    centres, centre_labels, fallbacks = [], [], []
    # One stream per clustering (per category and block), as integers every clusterer takes.
    seeds = iter(spawn_seeds(random_state, len(groups) * len(blocks)))
    for rows in groups:
        for columns in blocks:
            seed = next(seeds)
            mu, sd = means[np.ix_(rows, columns)].ravel(), spreads[np.ix_(rows, columns)].ravel()
            points = np.column_stack([mu, sd])
            n_distinct = _distinct_rows(points, up_to=N_GROUPS)
            if method == "threshold" or n_distinct < N_GROUPS:
                if method != "threshold":
                    fallbacks.append(f"{n_distinct} distinct (mean, spread) point(s) cannot form 3 clusters")
                group_labels = threshold_labels(mu, sd, threshold=threshold)
            else:
                assignment, group_centres = CLUSTERERS[method](points, seed, **params)
                names = name_clusters(group_centres, sign_guard=sign_guard)
                group_labels = names[assignment]
                centres.append(np.asarray(group_centres, dtype=float))
                centre_labels.append(names.tolist())
            labels[np.ix_(rows, columns)] = group_labels.reshape(len(rows), len(columns))
    if point_guard:
        labels[(labels == PLUS) & (means <= 0)] = STAR
        labels[(labels == MINUS) & (means >= 0)] = STAR
    used = "threshold" if method == "threshold" or (fallbacks and not centres) else method
    return RelevanceResult(
        labels, used, centres, centre_labels, "; ".join(fallbacks) if fallbacks else None
    )


def relabel_pooled(classifiers, *, method: str, spread: str, random_state, params=None, feature_groups=None) -> None:
    """Relabel fitted classifiers from one clustering of all their categories' points.

    How a co-learner pools all adjectives, every axis's poles, as Algorithm 1 pools categories:
    the (mean, spread) points of every classifier's classes are clustered together
    (:func:`label_relevance`, ``pooled=True``), and each classifier gets its own rows back.
    """
    classifiers = list(classifiers)
    means = np.vstack([clf.means_ for clf in classifiers])
    variances = np.vstack([clf.variances_ for clf in classifiers])
    spreads = np.sqrt(variances) if spread == "std" else variances
    result = label_relevance(
        means, spreads, method=method, pooled=True, random_state=random_state, params=params,
        feature_groups=feature_groups,
    )
    start = 0
    for clf in classifiers:
        stop = start + len(clf.classes_)
        clf.set_relevance(result.labels[start:stop], result)
        start = stop


def _distinct_rows(points: np.ndarray, *, up_to: int) -> int:
    """How many distinct rows ``points`` has, counted up to ``up_to`` (as ``np.unique(axis=0)``
    tells them apart: 0.0 and -0.0 alike).

    Only whether there are enough for the clusters matters: sorting the 69,088 points of
    CY101's pooled adjectives to count them all took 0.4 s of a ``paper`` fit.

    Examples
    --------
    >>> _distinct_rows(np.array([[0.0, 1.0], [-0.0, 1.0], [2.0, 1.0]]), up_to=3)
    2
    """
    remaining, count = points, 0
    while len(remaining) and count < up_to:
        remaining = remaining[(remaining != remaining[0]).any(axis=1)]
        count += 1
    return count


def _blocks(feature_groups, n_features: int) -> list[np.ndarray]:
    """The column indices of each block, in order of first appearance."""
    groups = np.asarray(feature_groups, dtype=object)
    if groups.shape != (n_features,):
        raise ValueError(f"{len(groups)} feature groups for {n_features} features")
    _, first, codes = np.unique(groups.astype(str), return_index=True, return_inverse=True)
    return [np.flatnonzero(codes == code) for code in np.argsort(first)]
