"""The prototype classifier of the paper: Eq. 3 and Eqs. 5 / 8, as a scikit-learn classifier."""

from __future__ import annotations

from typing import ClassVar

import numpy as np
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.utils.multiclass import check_classification_targets
from sklearn.utils.validation import check_is_fitted, validate_data

from .constraints import ValidatedParams
from .decision_relevance import check_decision, decision_relevance
from .mahalanobis import refuse_online
from .parameters import fit_context
from .prototype_answers import PrototypeAnswers
from .prototype_params import PROTOTYPE_CONSTRAINTS, check_feature_groups
from .prototype_state import PrototypeState
from .relevance import RelevanceResult, label_relevance
from .state_checks import check_relevance_params
from .statistics import CategoryStatistics

__all__ = ["PrototypeClassifier"]


class PrototypeClassifier(PrototypeState, PrototypeAnswers, ValidatedParams, ClassifierMixin, BaseEstimator):
    """Prototype concepts with relevant features, as in Algorithm 1 and Eqs. 3, 5, 8.

    Each category's prototype is the mean (Eq. 1) and variance (Eq. 2) of its examples in
    standardised features. Clustering the pooled (mean, spread) points into three groups labels
    every (category, feature) consistently positive '+', consistently negative '-' or
    inconsistent '*'. An object's distance to a category is Euclidean over the category's
    relevant ('+' and '-') features only (Eq. 3), and the similarities are the normalised
    inverse distances of Eq. 5 (Eq. 8 for two categories).

    The defaults are exactly the paper's rule. ``distance``, ``relevance_scope``,
    ``relevance="tscore"``/``"fisher"``, ``shrink_threshold`` and ``priors`` are the variants
    of ``docs/beyond_the_paper.md``; each says below what it changes in the equations.

    Parameters
    ----------
    relevance : {"rgng", "kmeans", "gmm", "threshold", "tscore", "fisher", "decision"}, default="rgng"
        How the (mean, spread) points are grouped; see
        :func:`coconcepts.concepts.relevance.label_relevance`. ``"decision"`` (with
        ``distance="mahalanobis"`` only): the features that carry ``relevance_params["coverage"]``
        (0.9) of the Mahalanobis decision (:mod:`coconcepts.concepts.decision_relevance`).
    spread : {"std", "variance"}, default="std"
        The second coordinate of the points: the standard deviation (the square root of
        Eq. 2, in feature units) or Eq. 2's variance itself.
        ``"tscore"`` and ``"fisher"`` replace the clustering of Algorithm 1 by a statistic of
        each (category, feature) against all other categories' examples: relevant when its
        size passes ``relevance_params["threshold"]`` (3 for t, 1 for Fisher) or is among the
        ``relevance_params["top_k"]`` largest of the category, '+' or '-' by the sign of the
        difference of means (:mod:`coconcepts.concepts.feature_scores`).
    pooled : bool, default=True
        Cluster the points of all categories together (Algorithm 1), or each category alone.
        Ignored when ``relevance_scope`` is given.
    relevance_scope : {"pooled", "category", "modality"} or None, default=None
        Which points Algorithm 1 clusters together: all of them (``"pooled"``), each
        category's alone (``"category"``), or all categories' points of one block of features
        at a time (``"modality"``; the blocks are ``fit``'s ``feature_groups``, one block when
        not given). None: ``"pooled"`` if ``pooled`` else ``"category"``.
    distance : {"paper", "rms", "diagonal", "mahalanobis"}, default="paper"
        Eq. 3 as it is; or divided by sqrt(|R_l|), the root mean square over the category's
        relevant features R_l, so that a category with more relevant features does not look
        farther away (``"rms"``); or the root mean square of (x_i - mu_li)^2 / (v_li + floor)
        over R_l, the Mahalanobis form of a diagonal Gaussian with the category's own
        variances (Eq. 2), its log-determinant left out (``"diagonal"``; see
        :func:`coconcepts.concepts.distance.prototype_distances`); or the Mahalanobis
        distance over R_l under shrinkage LDA's pooled covariance of the learning rows,
        divided by |R_l| (``"mahalanobis"``, :mod:`coconcepts.concepts.mahalanobis`; it keeps
        the standardised learning rows, and ``partial_fit`` appends to them, so that its
        covariance is the one a fit on every row so far would compute).
    variance_floor : float, default=0.3
        The floor added to each variance by ``distance="diagonal"``, in standardised units.
    shrink_threshold : float or None, default=None
        Shrink the (standardised) category means toward the overall centroid as
        :class:`sklearn.neighbors.NearestCentroid` does, before Eq. 3 measures from them
        (:func:`coconcepts.concepts.statistics.shrunken_means`). Relevance is still decided on the
        unshrunk means (Algorithm 1 as it is).
    priors : None, "uniform", "empirical" or array-like, default=None
        Class priors pi_l in Eqs. 5 / 8: s(l) = (pi_l / d_l) / sum_k (pi_k / d_k) (for two
        categories pi_l d_other / (pi_l d_other + pi_other d_l)). ``"empirical"``: each
        class's share of the learning examples; ``"uniform"`` gives the same similarities as
        None; an array is one prior per class of ``classes_``, normalised to sum to one.
    standardize : bool, default=True
        Standardise features with the learning set's mean and population standard deviation
        (a constant feature keeps scale 1) before everything else.
    relevance_params : dict, default=None
        Extra parameters of the clusterer (e.g. ``{"threshold": 1.5}``).
    random_state : int, Generator or None, default=None
        Seed of the clusterer.

    Attributes
    ----------
    classes_ : ndarray of shape (n_classes,)
    n_features_in_ : int
    feature_names_in_ : ndarray of shape (n_features_in_,)
        Only when ``X`` had string column names.
    statistics_ : CategoryStatistics
        Counts, raw means and sums of squared deviations per class (what ``partial_fit`` merges).
    center_ : ndarray of shape (n_features_in_,)
        Standardisation offset (zeros without standardisation).
    scale_ : ndarray of shape (n_features_in_,)
        Standardisation scale (ones without standardisation).
    means_ : ndarray of shape (n_classes, n_features_in_)
        Standardised class means (Eq. 1).
    variances_ : ndarray of shape (n_classes, n_features_in_)
        Standardised population variances (Eq. 2).
    relevance_ : ndarray of shape (n_classes, n_features_in_)
        '+', '-' or '*' per class and feature.
    relevance_info_ : RelevanceResult
        The clusterer used, its centres and their names.
    fallback_classes_ : list
        Classes with no relevant feature, whose distance uses every feature instead (Eq. 3
        over an empty set would put every object at distance 0 from them).
    centroids_ : ndarray of shape (n_classes, n_features_in_)
        The means distances are measured from: ``means_``, shrunk if ``shrink_threshold``.
    class_prior_ : ndarray of shape (n_classes,) or None
        The priors of Eq. 5, None without priors.
    learning_rows_, learning_codes_, covariance_, mahalanobis_
        With ``distance="mahalanobis"`` only: the standardised learning rows, their classes,
        the pooled covariance and the distance over each class's relevant features.

    Examples
    --------
    Three classes, each away from the population on two of six features (worked by hand:
    class "a" sits at +2 on feature 0 and -2 on feature 2, the rest is noise around 0):

    >>> rng = np.random.default_rng(0)
    >>> means = np.array([[2, 0, -2, 0, 0, 0], [-2, 2, 0, 0, 0, 0], [0, -2, 2, 0, 0, 0]], float)
    >>> X = np.vstack([m + rng.normal(0, 0.3, (10, 6)) for m in means])
    >>> clf = PrototypeClassifier(random_state=0).fit(X, np.repeat(["a", "b", "c"], 10))
    >>> ["".join(labels) for labels in clf.relevance_]
    ['+*-***', '-+****', '*-+***']
    >>> clf.predict(means).tolist()
    ['a', 'b', 'c']
    """

    def __init__(
        self,
        *,
        relevance: str = "rgng",
        spread: str = "std",
        pooled: bool = True,
        relevance_scope: str | None = None,
        distance: str = "paper",
        variance_floor: float = 0.3,
        shrink_threshold: float | None = None,
        priors=None,
        standardize: bool = True,
        relevance_params: dict | None = None,
        random_state=None,
    ) -> None:
        self.relevance = relevance
        self.spread = spread
        self.pooled = pooled
        self.relevance_scope = relevance_scope
        self.distance = distance
        self.variance_floor = variance_floor
        self.shrink_threshold = shrink_threshold
        self.priors = priors
        self.standardize = standardize
        self.relevance_params = relevance_params
        self.random_state = random_state

    @property
    def scope(self) -> str:
        """The relevance scope in use: ``relevance_scope``, or what ``pooled`` says."""
        if self.relevance_scope is not None:
            return self.relevance_scope
        return "pooled" if self.pooled else "category"

    _parameter_constraints: ClassVar[dict] = PROTOTYPE_CONSTRAINTS

    @fit_context
    def fit(self, X, y, *, feature_groups=None) -> PrototypeClassifier:
        """Learn the prototypes from scratch (forgetting any previous fit).

        Parameters
        ----------
        X : array-like of shape (n_objects, n_features)
        y : array-like of shape (n_objects,)
        feature_groups : array-like of shape (n_features,), optional
            The block (modality) of each feature, for ``relevance_scope="modality"``.
        """
        check_relevance_params(self)  # as a loaded model's: fit never saves one that load refuses
        X, y = validate_data(self, X, y, reset=True, dtype=np.float64)
        check_classification_targets(y)
        self.feature_groups_ = check_feature_groups(feature_groups, X.shape[1])
        self.classes_, codes = np.unique(y, return_inverse=True)
        stats = CategoryStatistics.from_data(X, codes, len(self.classes_))
        self._from_statistics(stats)
        if self.distance == "mahalanobis":
            self._set_learning_rows((X - self.center_) / self.scale_, codes)
        return self

    @fit_context
    def partial_fit(self, X, y, classes=None, *, feature_groups=None) -> PrototypeClassifier:
        """Learn from one more chunk of examples (a robot that keeps learning).

        Parameters
        ----------
        X : array-like of shape (n_objects, n_features)
        y : array-like of shape (n_objects,)
        classes : array-like of shape (n_classes,), optional
            Every class there will ever be; required on the first call.
        feature_groups : array-like of shape (n_features,), optional
            As for :meth:`fit`; read on the first call and kept.
        """
        first = not hasattr(self, "classes_")
        if not first and self.distance == "mahalanobis" and not hasattr(self, "learning_rows_"):
            refuse_online(self.distance, "partial_fit after a fit that kept no learning rows")
        if first:
            if classes is None:
                raise ValueError("classes must be given on the first call to partial_fit")
            self.classes_ = np.unique(np.asarray(classes))
        elif classes is not None and not np.array_equal(np.unique(classes), self.classes_):
            raise ValueError("classes differ from those given on the first call to partial_fit")
        X, y = validate_data(self, X, y, reset=first, dtype=np.float64)
        check_classification_targets(y)
        if first:
            self.feature_groups_ = check_feature_groups(feature_groups, X.shape[1])
        unknown = np.setdiff1d(np.unique(y), self.classes_)
        if unknown.size:
            raise ValueError(f"labels {unknown.tolist()} are not among the classes {self.classes_.tolist()}")
        codes = np.searchsorted(self.classes_, y)
        stats = CategoryStatistics.from_data(X, codes, len(self.classes_))
        if self.distance == "mahalanobis":
            # The online Ledoit-Wolf: the covariance's low-rank factor is the rows themselves, so
            # the chunk's raw rows join the kept ones (back in raw units) and everything is derived
            # as fit derives it, in the merged standardisation.
            if not first:
                X = np.vstack([self.learning_rows_ * self.scale_ + self.center_, X])
                codes = np.concatenate([self.learning_codes_, codes])
        if not first:
            stats = self.statistics_.merge(stats)
        self._from_statistics(stats)
        if self.distance == "mahalanobis":
            self._set_learning_rows((X - self.center_) / self.scale_, codes)
        return self

    @fit_context
    def fit_statistics(
        self, stats: CategoryStatistics, classes, *, feature_groups=None, learning_rows=None, learning_codes=None
    ) -> PrototypeClassifier:
        """Learn from class statistics alone (sorted ``classes``), as :meth:`fit` would from their examples.

        ``distance="mahalanobis"`` needs the learning rows too (standardised as the statistics
        are, with the class position of each): its covariance is of the rows themselves.
        """
        if learning_rows is None or learning_codes is None:
            refuse_online(self.distance, "fit_statistics without the learning rows")
        self.classes_, self.n_features_in_ = np.asarray(classes), stats.means.shape[1]
        self.feature_groups_ = check_feature_groups(feature_groups, self.n_features_in_)
        self._from_statistics(stats)
        if self.distance == "mahalanobis":
            codes = np.asarray(learning_codes, dtype=np.intp)
            if not np.array_equal(np.bincount(codes, minlength=len(self.classes_)), stats.counts):
                raise ValueError("the learning rows' classes do not match the class counts")
            self._set_learning_rows(np.asarray(learning_rows, dtype=np.float64), codes)
        return self

    def _from_statistics(
        self,
        stats: CategoryStatistics,
        *,
        center: np.ndarray | None = None,
        scale: np.ndarray | None = None,
        relevance: RelevanceResult | None = None,
    ) -> None:
        """Derive everything fitted from ``stats``: what ``fit``, ``partial_fit`` and loading share.

        Standardisation, Eqs. 1 and 2 and the relevance labels come from the statistics unless
        given (a loaded model gives the ones it was saved with, so that it predicts the same
        numbers bit for bit).
        """
        n_features = stats.means.shape[1]
        if center is None or scale is None:
            if self.standardize:
                _, center, variance = stats.pooled()
                scale = np.sqrt(variance)
                scale[scale <= 1e-12 * np.maximum(np.abs(center), 1.0)] = 1.0
            else:
                center, scale = np.zeros(n_features), np.ones(n_features)
        self._set_statistics(stats, center, scale)
        seen = stats.counts > 0
        if relevance is not None:
            self.set_relevance(relevance.labels.reshape(self.means_.shape), relevance)
            return
        if check_decision(self.relevance, self.distance):  # labelled once the covariance is known
            self.set_relevance(*decision_relevance(self.means_, self.statistics_.counts, None))
            return
        spreads = np.sqrt(self.variances_) if self.spread == "std" else self.variances_
        result = label_relevance(
            self.means_[seen],
            spreads[seen],
            method=self.relevance,
            pooled=self.scope != "category",
            random_state=self.random_state,
            params=self.relevance_params,
            counts=stats.counts[seen],
            variances=self.variances_[seen],
            feature_groups=getattr(self, "feature_groups_", None) if self.scope == "modality" else None,
        )
        labels = np.full(self.means_.shape, "*", dtype="<U1")
        labels[seen] = result.labels
        self.set_relevance(labels, result)

    def _check_fitted(self) -> None:
        check_is_fitted(self)

    def distances(self, X) -> np.ndarray:
        """Eq. 3 (or ``distance``'s rule): distance of each object to each class, (n_objects, n_classes)."""
        check_is_fitted(self)
        return self._distances(validate_data(self, X, reset=False, dtype=np.float64))

    def predict_proba(self, X) -> np.ndarray:
        """Eqs. 5 / 8 (with ``priors`` if given): similarity to each class, rows summing to one."""
        check_is_fitted(self)
        return self._similarities(validate_data(self, X, reset=False, dtype=np.float64))

    def __sklearn_tags__(self):
        tags = super().__sklearn_tags__()
        tags.input_tags.allow_nan = False
        return tags

