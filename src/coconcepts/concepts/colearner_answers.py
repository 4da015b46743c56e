"""What a fitted co-learner answers, from its state alone: s_perc (Eqs. 5, 8) and s_comb (Eqs. 4, 6, 7).

A mixin of both :class:`~coconcepts.concepts.colearner.CoLearner` (the scikit-learn estimator,
which learns) and :class:`~coconcepts.concepts.fitted.FittedCoLearner` (read from a model file,
which imports no scikit-learn): the one implementation of a co-learner's answers. Its classifiers
answer through :class:`~coconcepts.concepts.prototype_answers.PrototypeAnswers`, and the
combination is :mod:`.combination`'s.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..errors import DataError
from .combination import adjective_cooccurrence, combine, noun_cooccurrence
from .cooccurrence import cooccurrence_weights
from .inputs import check_features
from .predictions import predicted_labels
from .targets import axis_weights

__all__ = ["CoLearnerAnswers", "check_fitted"]


def check_fitted(model) -> None:
    """Refuse what is not a fitted co-learner: the estimator or :class:`~coconcepts.concepts.fitted.FittedCoLearner`.

    An unfitted :class:`~coconcepts.concepts.colearner.CoLearner` raises scikit-learn's
    ``NotFittedError`` (its ``check_is_fitted``); this imports no scikit-learn itself.

    Raises
    ------
    NotFittedError, TypeError
    """
    check = getattr(model, "_check_fitted", None)
    if check is not None:
        check()
    if not hasattr(model, "noun_classifier_"):
        raise TypeError(f"a fitted co-learner is needed, not {type(model).__name__}")


class CoLearnerAnswers:
    """The answers of a fitted co-learner (a mixin): its scores, combined or not, and its predictions.

    Reads ``w_an``, ``w_na``, ``cooccurrence_value`` and the fitted attributes of
    :class:`~coconcepts.concepts.colearner.CoLearner` (``vocabulary_``, ``center_``,
    ``scale_``, ``noun_classifier_``, ``axis_classifiers_``, ``cooccurrence_prototypes_``, ...).
    """

    def _check_fitted(self) -> None:
        """Raise if not fitted (the estimator's is scikit-learn's ``check_is_fitted``)."""

    @property
    def cooccurrence_weights_(self) -> pd.DataFrame:
        """c(n, a): 1 where Table II is '+', else 0; or, ``cooccurrence_value="shrunk"``, the shrunk fraction."""
        shrunk = self.cooccurrence_evidence_.shrunk if self.cooccurrence_value == "shrunk" else None
        return cooccurrence_weights(self.cooccurrence_prototypes_, shrunk)

    def _standardize(self, X) -> tuple[np.ndarray, pd.Index]:
        self._check_fitted()
        X_array, _names = check_features(X, expected=self.feature_names_in_)
        if X_array.shape[1] != self.n_features_in_:
            raise DataError(f"X has {X_array.shape[1]} features, the model was learned with {self.n_features_in_}")
        index = X.index if isinstance(X, pd.DataFrame) else pd.RangeIndex(len(X_array))
        return (X_array - self.center_) / self.scale_, index

    def perceptual_scores(self, X) -> tuple[np.ndarray, np.ndarray]:
        """s_perc of every noun (Eq. 5) and of every adjective (Eq. 8), in vocabulary order.

        Returns
        -------
        nouns : ndarray of shape (n_objects, n_nouns)
        adjectives : ndarray of shape (n_objects, n_adjectives)
        """
        standardized, _ = self._standardize(X)
        return self._perceptual(standardized)

    def _perceptual(self, standardized: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        nouns = self.noun_classifier_.predict_proba(standardized)
        order = np.searchsorted(self.noun_classifier_.classes_, list(self.vocabulary_.nouns))
        adjectives = []
        for axis in self.vocabulary_.axes:
            clf = self.axis_classifiers_[axis.name]
            proba = clf.predict_proba(standardized)
            adjectives.append(proba[:, np.searchsorted(clf.classes_, list(axis.poles))])
        adjective_array = np.hstack(adjectives) if adjectives else np.zeros((len(standardized), 0))
        return nouns[:, order], adjective_array

    def _axis_columns(self) -> list[np.ndarray]:
        return [np.array([2 * k, 2 * k + 1]) for k in range(len(self.vocabulary_.axes))]

    def combined_scores(
        self,
        noun_perceptual: np.ndarray,
        adjective_perceptual: np.ndarray,
        *,
        w_an: float | None = None,
        w_na: float | None = None,
        cooccurrence_weights: np.ndarray | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """s_comb of nouns (Eqs. 4, 6) and of adjectives (Eq. 7) from the perceptual ones.

        The adjectives fed to Eq. 4 are predicted with w_na = 0 and the noun fed to Eq. 7 with
        w_an = 0 (Sect. II-G), which avoids the cycle. Exposed so that experiments can feed
        in perceptual similarities of their own (e.g. corrupted ones, Fig. 5b) and sweep the
        weights (``w_an``, ``w_na`` override the model's own; a ``w_na`` given is every axis's,
        over any axis's own in ``targets``) without refitting; a sweep may pass
        ``cooccurrence_weights_.to_numpy()`` once as ``cooccurrence_weights``, which is otherwise
        read off the model at each call.
        """
        given_na = w_na is not None
        w_an = self.w_an if w_an is None else w_an
        w_na = self.w_na if w_na is None else w_na
        weights = self.cooccurrence_weights_.to_numpy() if cooccurrence_weights is None else cooccurrence_weights
        axis_columns = self._axis_columns()
        predicted_adjectives = np.column_stack(
            [cols[np.argmax(adjective_perceptual[:, cols], axis=1)] for cols in axis_columns]
        ) if axis_columns else np.zeros((len(noun_perceptual), 0), dtype=int)
        predicted_nouns = np.argmax(noun_perceptual, axis=1)
        nouns = combine(noun_perceptual, noun_cooccurrence(weights, predicted_adjectives), w_an)
        if not axis_columns:
            return nouns, adjective_perceptual
        cooccurrence = adjective_cooccurrence(weights, predicted_nouns)
        # An axis may take its own w_na (targets); a w_na given here is every axis's (a sweep).
        per_axis = axis_weights(w_na, None if given_na else self.targets, [a.name for a in self.vocabulary_.axes])
        if len(set(per_axis)) == 1:
            return nouns, combine(adjective_perceptual, cooccurrence, per_axis[0], axis_columns)
        adjectives = np.empty_like(np.asarray(adjective_perceptual, dtype=float))
        for cols, weight in zip(axis_columns, per_axis, strict=True):
            adjectives[:, cols] = combine(adjective_perceptual[:, cols], cooccurrence[:, cols], weight)
        return nouns, adjectives

    def predict_nouns(self, X, *, combined: bool = True) -> pd.DataFrame:
        """Confidence of every noun: s_perc (Eq. 5) or s_comb (Eq. 4), rows summing to one."""
        standardized, index = self._standardize(X)
        nouns, adjectives = self._perceptual(standardized)
        if combined:
            nouns, _ = self.combined_scores(nouns, adjectives)
        return pd.DataFrame(nouns, index=index, columns=list(self.vocabulary_.nouns))

    def predict_adjectives(self, X, *, combined: bool = True) -> pd.DataFrame:
        """Confidence of every pole: s_perc (Eq. 8) or s_comb (Eq. 7); an axis's poles sum to one."""
        standardized, index = self._standardize(X)
        nouns, adjectives = self._perceptual(standardized)
        if combined:
            _, adjectives = self.combined_scores(nouns, adjectives)
        return pd.DataFrame(adjectives, index=index, columns=list(self.vocabulary_.adjectives))

    def predict(self, X, *, combined: bool = True) -> pd.DataFrame:
        """The predicted noun (column ``noun``) and pole of every axis (one column per axis)."""
        noun_scores = self.predict_nouns(X, combined=combined)
        adjective_scores = self.predict_adjectives(X, combined=combined)
        return predicted_labels(noun_scores, adjective_scores, self.vocabulary_.axes)
