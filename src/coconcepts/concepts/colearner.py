"""Nouns and adjectives learned together: prototypes plus co-occurrence (Eqs. 4, 6, 7)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import ClassVar

import numpy as np
import pandas as pd
from sklearn.base import BaseEstimator
from sklearn.utils.validation import check_is_fitted

from ..data.model_file import read_model_file
from ..data.table import FeatureTable
from ..errors import DataError, ModelFileError
from ..seeds import spawn_seeds
from .colearner_state import CoLearnerState
from .combination import adjective_cooccurrence, combine, noun_cooccurrence
from .cooccurrence import (
    COOCCURRENCE_METHODS,
    COOCCURRENCE_VALUES,
    cooccurrence_counts,
    cooccurrence_weights,
    learn_cooccurrence,
)
from .inputs import check_features, check_learning_table, check_nouns, check_poles
from .parameters import Interval, Real, StrOptions, fit_context
from .predictions import predicted_labels
from .prototype import PrototypeClassifier
from .prototype_params import PROTOTYPE_CONSTRAINTS
from .similarity import PRIORS
from .state_checks import check_relevance_params
from .targets import NOUNS, SHARED, check_targets, keeps_rows, pool_adjective_relevance, pools_adjectives, target_params

__all__ = ["CoLearner", "fit_table", "load_model", "save_model"]


class CoLearner(CoLearnerState, BaseEstimator):
    """A noun classifier, one classifier per adjective axis, and their co-occurrence.

    Parameters
    ----------
    w_an : float, default=0.2
        Weight of the adjectives' co-occurrence in noun prediction (Eq. 4), in [0, 1].
    w_na : float, default=0.2
        Weight of the noun's co-occurrence in adjective prediction (Eq. 7), in [0, 1].
    relevance : {"rgng", "kmeans", "gmm", "threshold"}, default="rgng"
        Clusterer of the (mean, spread) points (see :class:`PrototypeClassifier`).
    spread : {"std", "variance"}, default="std"
    pooled : bool, default=True
        Pool the points of all nouns together, and of all adjectives (every axis's poles)
        together, as Algorithm 1 does; else cluster each category on its own.
    relevance_scope, distance, variance_floor, shrink_threshold, priors
        The variants beyond the paper, passed to every :class:`PrototypeClassifier` (see
        there; the defaults are the paper's rule). With ``relevance_scope="modality"`` the
        blocks are ``fit``'s ``modalities``, and the adjectives are pooled per block.
        ``priors`` is None, ``"uniform"`` or ``"empirical"`` here (an array of priors would
        fit one classifier's classes only).
    cooccurrence : {"three-means", "kmeans", "rgng", "beta-binomial"}, default="three-means"
        Clusterer of the co-occurrence fractions (Table II), or ``"beta-binomial"``: '+' or '-'
        only beyond chance (:mod:`~coconcepts.concepts.cooccurrence_evidence`).
    cooccurrence_value : {"binary", "shrunk"}, default="binary"
        c(n, a): 1 for '+', else 0 (the paper); or the shrunk fraction for '+' and '-', 0 for '*'.
    cooccurrence_params : dict, optional
        The evidence's ``level`` and ``prior_strength``.
    relevance_params : dict, optional
    targets : dict, optional
        Classifier parameters of one target on top of the shared ones: ``{"nouns": {...},
        "<axis>": {...}}`` (:mod:`~coconcepts.concepts.targets`).
    random_state : int or None, default=None

    Attributes
    ----------
    vocabulary_ : Vocabulary
    feature_names_in_ : ndarray of str
    modalities_ : tuple of str
        Modality group of each feature (``"features"`` when none were given).
    center_, scale_ : ndarray of shape (n_features,)
        The learning set's standardisation.
    noun_classifier_ : PrototypeClassifier
    axis_classifiers_ : dict of str to PrototypeClassifier
        One per axis, learned from the objects whose pole on that axis is known.
    cooccurrence_counts_ : DataFrame (nouns x adjectives)
        Table I.
    cooccurrence_fractions_ : DataFrame
    cooccurrence_prototypes_ : DataFrame of '+', '-', '*'
        Table II.
    cooccurrence_evidence_ : CooccurrenceEvidence
        The overall rates, shrunk fractions and posteriors behind ``"beta-binomial"``.

    Named settings (:mod:`coconcepts.concepts.settings`) are one word apart:
    ``CoLearner.from_setting("paper")`` is the paper's method exactly (the defaults),
    ``CoLearner.from_setting("recommended")`` the variants that won the CY101 ablation.

    Examples
    --------
    >>> X = np.array([[0.0], [0.1], [1.0], [1.1], [2.0], [2.1]])
    >>> adjectives = pd.DataFrame({"hard-soft": ["hard", "hard", "hard", "soft", "soft", "soft"]})
    >>> learner = CoLearner(random_state=0).fit(X, ["box", "box", "cup", "cup", "ball", "ball"],
    ...                                         adjectives)
    >>> learner.predict(np.array([[0.05], [2.05]]))["noun"].tolist()
    ['box', 'ball']
    """

    def __init__(
        self,
        *,
        w_an: float = 0.2,
        w_na: float = 0.2,
        relevance: str = "rgng",
        spread: str = "std",
        pooled: bool = True,
        cooccurrence: str = "three-means",
        cooccurrence_value: str = "binary",
        cooccurrence_params: dict | None = None,
        relevance_params: dict | None = None,
        relevance_scope: str | None = None,
        distance: str = "paper",
        variance_floor: float = 0.3,
        shrink_threshold: float | None = None,
        priors=None,
        targets: dict | None = None,
        random_state=None,
    ) -> None:
        self.w_an = w_an
        self.w_na = w_na
        self.relevance = relevance
        self.spread = spread
        self.pooled = pooled
        self.cooccurrence = cooccurrence
        self.cooccurrence_value = cooccurrence_value
        self.cooccurrence_params = cooccurrence_params
        self.relevance_params = relevance_params
        self.relevance_scope = relevance_scope
        self.distance = distance
        self.variance_floor = variance_floor
        self.shrink_threshold = shrink_threshold
        self.priors = priors
        self.targets = targets
        self.random_state = random_state

    @classmethod
    def from_setting(cls, name: str, **overrides) -> CoLearner:
        """A co-learner of a named setting (``"paper"``, ``"recommended"``), any parameter overridden.

        >>> CoLearner.from_setting("paper").get_params() == CoLearner().get_params()
        True
        """
        from .settings import setting_params

        return cls(**(setting_params(name) | overrides))

    _parameter_constraints: ClassVar[dict] = {
        "w_an": [Interval(Real, 0, 1, closed="both")],
        "w_na": [Interval(Real, 0, 1, closed="both")],
        "cooccurrence": [StrOptions(set(COOCCURRENCE_METHODS))],
        "cooccurrence_value": [StrOptions(set(COOCCURRENCE_VALUES))],
        "cooccurrence_params": [dict, None],
        # One classifier's parameters, but priors by name only: an array fits one set of classes.
        **{name: rule for name, rule in PROTOTYPE_CONSTRAINTS.items() if name not in ("standardize", "priors")},
        "priors": [StrOptions(set(PRIORS)), None],
        "targets": [dict, None],
    }

    def _classifier(self, random_state, target: str | None = None) -> PrototypeClassifier:
        params = target_params({name: getattr(self, name) for name in SHARED}, self.targets, target)
        return PrototypeClassifier(**params, standardize=False, random_state=random_state)

    def _keeps_rows(self) -> bool:
        """Whether some classifier measures the Mahalanobis distance (and so needs the learning rows)."""
        return keeps_rows(self.distance, self.targets)

    @fit_context
    def fit(
        self,
        X,
        nouns: Sequence[str],
        adjectives: pd.DataFrame,
        *,
        modalities: Sequence[str] | None = None,
    ) -> CoLearner:
        """Learn noun and adjective prototypes and their co-occurrence.

        Parameters
        ----------
        X : array-like of shape (n_objects, n_features)
            Features (a DataFrame's column names are kept).
        nouns : array-like of shape (n_objects,)
            One noun per object.
        adjectives : DataFrame of shape (n_objects, n_axes)
            One column per axis named ``"<pole>-<pole>"``, values a pole or missing.
        modalities : sequence of str, optional
            The modality group of each feature, for printing prototypes.
        """
        check_relevance_params(self)  # as a loaded model's: fit never saves one that load refuses
        X_array, names = check_features(X)
        nouns = check_nouns(nouns, len(X_array), two_at_least=True)
        poles, vocabulary = check_poles(adjectives, len(X_array), nouns)
        self.feature_names_in_ = names
        self.n_features_in_ = X_array.shape[1]
        self.modalities_ = tuple(modalities) if modalities is not None else ("features",) * X_array.shape[1]
        if len(self.modalities_) != X_array.shape[1]:
            raise DataError(f"{len(self.modalities_)} modalities given for {X_array.shape[1]} features")
        self.vocabulary_ = vocabulary
        check_targets(self.targets, vocabulary.axis_names)
        # One standardisation for every classifier, so that pooled relevance compares like with like.
        self.center_ = X_array.mean(axis=0)
        scale = X_array.std(axis=0)
        scale[scale <= 1e-12 * np.maximum(np.abs(self.center_), 1.0)] = 1.0
        self.scale_ = scale
        standardized = (X_array - self.center_) / self.scale_
        groups = list(self.modalities_)
        # Independent streams: the noun classifier, the pooled adjectives, the co-occurrence, each axis.
        noun_seed, adjective_seed, cooccurrence_seed, *axis_seeds = spawn_seeds(
            self.random_state, 3 + len(vocabulary.axes)
        )
        self.noun_classifier_ = self._classifier(noun_seed, NOUNS).fit(standardized, nouns, feature_groups=groups)
        self.axis_classifiers_ = {}
        for axis, axis_seed in zip(vocabulary.axes, axis_seeds, strict=True):
            known = poles[axis.name].notna().to_numpy()
            self.axis_classifiers_[axis.name] = self._classifier(axis_seed, axis.name).fit(
                standardized[known], poles[axis.name][known].to_numpy(dtype=object).astype(str), feature_groups=groups
            )
        for name in ("learning_rows_", "learning_nouns_", "axis_learning_rows_"):
            self.__dict__.pop(name, None)  # a refit forgets them
        if self._keeps_rows():  # the rows once, each axis classifier's by position among them
            self.learning_rows_ = standardized
            self.learning_nouns_ = np.searchsorted(self.noun_classifier_.classes_, nouns)
            self.axis_learning_rows_ = {a.name: np.flatnonzero(poles[a.name].notna()) for a in vocabulary.axes
                                        if self.axis_classifiers_[a.name].distance == "mahalanobis"}
        if pools_adjectives(self):
            pool_adjective_relevance(self, adjective_seed)
        self._learn_cooccurrence(cooccurrence_counts(pd.Series(nouns), poles, vocabulary), cooccurrence_seed)
        return self

    def _learn_cooccurrence(self, counts: pd.DataFrame, random_state) -> None:
        """Table I's counts into the fractions, Table II and the evidence (``fit`` and ``partial_fit``)."""
        self.cooccurrence_counts_ = counts
        self.cooccurrence_fractions_, self.cooccurrence_prototypes_, self.cooccurrence_evidence_ = learn_cooccurrence(
            counts, self.vocabulary_, method=self.cooccurrence, params=self.cooccurrence_params,
            random_state=random_state,
        )

    @fit_context
    def partial_fit(
        self, X, nouns: Sequence[str], adjectives: pd.DataFrame | None = None, *, modalities=None
    ) -> CoLearner:
        """Learn one more chunk of objects: the same model as :meth:`fit` on all objects so far.

        The parameters are :meth:`fit`'s; a column of ``adjectives`` may leave out an axis (its
        poles unknown for the chunk). An unknown noun is a new category and an unknown axis a new
        one (it needs an example of each pole, as in ``fit``). Unfitted, this is ``fit``.
        See :mod:`coconcepts.concepts.colearner_online`.

        Examples
        --------
        >>> X = np.array([[0.0], [0.1], [1.0], [1.1], [2.0], [2.1]])
        >>> adjectives = pd.DataFrame({"hard-soft": ["hard", "hard", "hard", "soft", "soft", "soft"]})
        >>> learner = CoLearner(random_state=0).fit(X[:4], ["box", "box", "cup", "cup"], adjectives[:4])
        >>> learner.partial_fit(X[4:], ["ball", "ball"], adjectives[4:]).vocabulary_.nouns
        ('box', 'cup', 'ball')
        """
        if not hasattr(self, "noun_classifier_"):
            return self.fit(X, nouns, adjectives, modalities=modalities)
        from .colearner_online import partial_fit

        return partial_fit(self, X, nouns, adjectives, modalities=modalities)

    # -- prediction -------------------------------------------------------------------------

    @property
    def cooccurrence_weights_(self) -> pd.DataFrame:
        """c(n, a): 1 where Table II is '+', else 0; or, ``cooccurrence_value="shrunk"``, the shrunk fraction."""
        shrunk = self.cooccurrence_evidence_.shrunk if self.cooccurrence_value == "shrunk" else None
        return cooccurrence_weights(self.cooccurrence_prototypes_, shrunk)

    def _standardize(self, X) -> tuple[np.ndarray, pd.Index]:
        check_is_fitted(self, "noun_classifier_")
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
    ) -> tuple[np.ndarray, np.ndarray]:
        """s_comb of nouns (Eqs. 4, 6) and of adjectives (Eq. 7) from the perceptual ones.

        The adjectives fed to Eq. 4 are predicted with w_na = 0 and the noun fed to Eq. 7 with
        w_an = 0 (Sect. II-G), which avoids the cycle. Exposed so that experiments can feed
        in perceptual similarities of their own (e.g. corrupted ones, Fig. 5b) and sweep the
        weights (``w_an``, ``w_na`` override the model's own) without refitting.
        """
        w_an = self.w_an if w_an is None else w_an
        w_na = self.w_na if w_na is None else w_na
        weights = self.cooccurrence_weights_.to_numpy()
        axis_columns = self._axis_columns()
        predicted_adjectives = np.column_stack(
            [cols[np.argmax(adjective_perceptual[:, cols], axis=1)] for cols in axis_columns]
        ) if axis_columns else np.zeros((len(noun_perceptual), 0), dtype=int)
        predicted_nouns = np.argmax(noun_perceptual, axis=1)
        nouns = combine(noun_perceptual, noun_cooccurrence(weights, predicted_adjectives), w_an)
        adjectives = combine(
            adjective_perceptual,
            adjective_cooccurrence(weights, predicted_nouns),
            w_na,
            axis_columns,
        ) if axis_columns else adjective_perceptual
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


def save_model(model: CoLearner, path) -> None:
    """Write a fitted :class:`CoLearner` to ``path`` as a JSON model file (atomically)."""
    model.save(path)


def load_model(path) -> CoLearner:
    """Read a model file written by :func:`save_model` (or ``coconcepts fit``); never runs code.

    Raises
    ------
    ModelFileError
        If the file is not JSON, not a coconcepts model, of a newer version, or damaged.
    """
    data = read_model_file(path)
    try:
        return CoLearner.from_dict(data)
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as exc:
        raise ModelFileError(f"{path}: damaged coconcepts model ({type(exc).__name__}: {exc})") from None


def fit_table(table: FeatureTable, *, setting: str = "paper", **params) -> CoLearner:
    """A :class:`CoLearner` of a named setting (``params`` override it), fitted on a feature table.

    Learns from the table's learning rows (:meth:`FeatureTable.learning_rows`), after checking
    that every row has a noun and every pole an example (:meth:`FeatureTable.check_learnable`)
    and that it holds two nouns at least (:func:`~.inputs.check_learning_table`, which warns of
    nouns of one object and of duplicated rows).
    """
    table = table.learning_rows()
    check_learning_table(table)
    table.check_learnable()
    model = CoLearner.from_setting(setting, **params)
    return model.fit(table.features, table.nouns, table.poles, modalities=table.modalities)
