"""What a fitted prototype classifier answers, from its state alone: Eqs. 1-3, 5 and 8 applied.

A mixin of both :class:`~coconcepts.concepts.prototype.PrototypeClassifier` (the scikit-learn
estimator, which fits) and :class:`~coconcepts.concepts.fitted.FittedPrototypes` (read from a
model file, which imports no scikit-learn): the one implementation of deriving the fitted state
from the class statistics and relevance labels, and of the distances and similarities. The
equations themselves are the functions of :mod:`.distance`, :mod:`.similarity`,
:mod:`.statistics` and :mod:`.mahalanobis`.
"""

from __future__ import annotations

import numpy as np

from .decision_relevance import DECISION, decision_relevance
from .distance import prototype_distances
from .mahalanobis import RelevantMahalanobis, learning_covariance
from .relevance import RelevanceResult
from .similarity import class_priors, prior_weighted_similarity
from .statistics import CategoryStatistics, shrunken_means

__all__ = ["PrototypeAnswers"]


class PrototypeAnswers:
    """The fitted state's derivation and the answers of a prototype classifier (a mixin).

    Reads the parameters ``distance``, ``variance_floor``, ``shrink_threshold``, ``priors``,
    ``relevance`` and ``relevance_params``, and ``classes_``; sets and reads the fitted
    attributes of :class:`~coconcepts.concepts.prototype.PrototypeClassifier`.
    """

    def _check_fitted(self) -> None:
        """Raise if not fitted (the estimator's is scikit-learn's ``check_is_fitted``)."""

    def _set_statistics(self, stats: CategoryStatistics, center: np.ndarray, scale: np.ndarray) -> None:
        """The class statistics and standardisation, and Eqs. 1 and 2 in standardised units from them."""
        self.statistics_ = stats
        for name in ("learning_rows_", "learning_codes_", "covariance_", "mahalanobis_"):
            self.__dict__.pop(name, None)  # a refit forgets them, whatever the distance
        self.center_, self.scale_ = center, scale
        seen = stats.counts > 0
        self.means_ = np.where(seen[:, None], (stats.means - center) / scale, 0.0)
        self.variances_ = stats.variances / scale**2

    def set_relevance(self, labels: np.ndarray, info: RelevanceResult):
        """Replace the relevance labels (e.g. by ones pooled over several classifiers).

        Parameters
        ----------
        labels : ndarray of shape (n_classes, n_features_in_)
            '+', '-' or '*'.
        info : RelevanceResult
            How they were made.

        Returns
        -------
        self
        """
        labels = np.asarray(labels, dtype="<U1")
        if labels.shape != self.means_.shape:
            raise ValueError(f"relevance labels of shape {labels.shape}, expected {self.means_.shape}")
        self.relevance_, self.relevance_info_ = labels, info
        none = ~(labels != "*").any(axis=1)
        self.fallback_classes_ = self.classes_[none & (self.statistics_.counts > 0)].tolist()
        # Derived here because loading a model and pooled relabelling both end here.
        if self.shrink_threshold:
            m2 = self.statistics_.m2 / self.scale_**2
            self.centroids_ = shrunken_means(self.means_, m2, self.statistics_.counts, self.shrink_threshold)
        else:
            self.centroids_ = self.means_
        self.class_prior_ = class_priors(self.priors, self.statistics_.counts)
        if hasattr(self, "covariance_"):
            self.mahalanobis_ = RelevantMahalanobis(self.covariance_, self.relevant_mask())
        return self

    def _set_learning_rows(self, rows: np.ndarray, codes: np.ndarray, *, relabel: bool = True) -> None:
        """Keep the standardised learning rows of ``distance="mahalanobis"`` and derive its covariance.

        With ``relevance="decision"`` the labels are read off the covariance's decision here
        (:mod:`.decision_relevance`), unless ``relabel`` is False (a loaded model keeps its own).
        """
        self.learning_rows_, self.learning_codes_ = rows, codes
        self.covariance_ = learning_covariance(rows, codes, len(self.classes_))
        if relabel and self.relevance == DECISION:  # set_relevance derives mahalanobis_ too
            self.set_relevance(*decision_relevance(self.means_, self.statistics_.counts, self.covariance_,
                                                   self.relevance_params))
            return
        self.mahalanobis_ = RelevantMahalanobis(self.covariance_, self.relevant_mask())

    def relevant_mask(self) -> np.ndarray:
        """Boolean (n_classes, n_features): the features each class's Eq. 3 sums over."""
        self._check_fitted()
        mask = self.relevance_ != "*"
        mask[~mask.any(axis=1)] = True
        return mask

    def _distances(self, X: np.ndarray) -> np.ndarray:
        """Eq. 3 (or ``distance``'s rule) of checked rows ``X`` in raw units, (n_objects, n_classes)."""
        distances = prototype_distances(
            (X - self.center_) / self.scale_,
            self.centroids_,
            self.relevant_mask(),
            rule=self.distance,
            variances=self.variances_,
            variance_floor=self.variance_floor,
            mahalanobis=self.mahalanobis_.distances if hasattr(self, "mahalanobis_") else None,
        )
        distances[:, self.statistics_.counts == 0] = np.inf
        return distances

    def _similarities(self, X: np.ndarray) -> np.ndarray:
        """Eqs. 5 / 8 (with the class priors if any) of checked rows ``X``: rows summing to one."""
        return prior_weighted_similarity(self._distances(X), self.class_prior_)

    def decision_function(self, X) -> np.ndarray:
        """The similarities of :meth:`predict_proba`; with two classes, s(classes_[1]) - s(classes_[0])."""
        proba = self.predict_proba(X)  # the estimator's checks its input as scikit-learn asks
        if len(self.classes_) == 2:
            return proba[:, 1] - proba[:, 0]
        return proba

    def predict(self, X) -> np.ndarray:
        """The most similar class of each object (ties: the first in ``classes_``)."""
        proba = self.predict_proba(X)
        return self.classes_[np.argmax(proba, axis=1)]
