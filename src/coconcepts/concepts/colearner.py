"""Nouns and adjectives learned together: prototypes plus co-occurrence (Eqs. 4, 6, 7)."""

from __future__ import annotations

from collections.abc import Sequence
from typing import ClassVar

import numpy as np
import pandas as pd
from sklearn.base import BaseEstimator
from sklearn.utils.validation import check_is_fitted

from ..data.table import FeatureTable
from ..errors import DataError
from ..seeds import spawn_seeds
from .colearner_answers import CoLearnerAnswers
from .colearner_params import COLEARNER_CONSTRAINTS
from .colearner_state import CoLearnerState, read_colearner
from .constraints import ValidatedParams
from .cooccurrence import cooccurrence_counts, learn_cooccurrence
from .inputs import check_features, check_learning_table, check_nouns, check_poles
from .parameters import fit_context
from .prototype import PrototypeClassifier
from .state_checks import check_relevance_params
from .targets import NOUNS, SHARED, check_targets, pool_adjective_relevance, pools_adjectives, target_params

__all__ = ["CoLearner", "fit_table", "learnable_rows", "load_model", "save_model"]


class CoLearner(CoLearnerState, CoLearnerAnswers, ValidatedParams, BaseEstimator):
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
        "<axis>": {...}}`` (:mod:`~coconcepts.concepts.targets`); an axis may also set its own
        Eq. 7 weight, ``{"<axis>": {"w_na": 0.6}}``, over ``w_na``.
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

    _parameter_constraints: ClassVar[dict] = COLEARNER_CONSTRAINTS

    def _classifier(self, random_state, target: str | None = None) -> PrototypeClassifier:
        params = target_params({name: getattr(self, name) for name in SHARED}, self.targets, target)
        return PrototypeClassifier(**params, standardize=False, random_state=random_state)

    @classmethod
    def _classifier_class(cls) -> type[PrototypeClassifier]:
        """The classifier a model file's states are read into (:meth:`from_dict`): the estimator."""
        return PrototypeClassifier

    def _check_fitted(self) -> None:
        check_is_fitted(self, "noun_classifier_")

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
        self.center_, self.scale_ = self._standardisation(X_array)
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

    @staticmethod
    def _standardisation(X: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The learning set's centre and scale: each feature's mean and standard deviation.

        A constant feature keeps the scale 1 (it is 0 after centring whatever the scale). The
        one place a subclass may read the features otherwise
        (:class:`~coconcepts.experiments.paper_reading.AsPerceivedCoLearner`: the paper's).
        """
        center = X.mean(axis=0)
        scale = X.std(axis=0)
        scale[scale <= 1e-12 * np.maximum(np.abs(center), 1.0)] = 1.0
        return center, scale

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


def save_model(model: CoLearner, path) -> None:
    """Write a fitted :class:`CoLearner` to ``path`` as a JSON model file (atomically)."""
    model.save(path)


def load_model(path) -> CoLearner:
    """Read a model file written by :func:`save_model` (or ``coconcepts fit``); never runs code.

    The estimator, which can go on learning; :func:`coconcepts.concepts.fitted.load_fitted`
    reads the same file into a model that answers only, without importing scikit-learn.

    Raises
    ------
    ModelFileError
        If the file is not JSON, not a coconcepts model, of a newer version, or damaged.
    """
    return read_colearner(CoLearner, path)


def learnable_rows(table: FeatureTable) -> FeatureTable:
    """A table's learning rows (:meth:`FeatureTable.learning_rows`), checked as a fit needs them.

    Every row has a noun and every pole an example (:meth:`FeatureTable.check_learnable`), and
    there are two nouns at least (:func:`~.inputs.check_learning_table`, which warns of nouns
    of one object and of duplicated rows).
    """
    table = table.learning_rows()
    check_learning_table(table)
    table.check_learnable()
    return table


def fit_table(table: FeatureTable, *, setting: str = "paper", **params) -> CoLearner:
    """A :class:`CoLearner` of a named setting (``params`` override it), fitted on a feature table.

    Learns from the table's learning rows (:meth:`FeatureTable.learning_rows`), after checking
    that every row has a noun and every pole an example (:meth:`FeatureTable.check_learnable`)
    and that it holds two nouns at least (:func:`~.inputs.check_learning_table`, which warns of
    nouns of one object and of duplicated rows).
    """
    table = learnable_rows(table)
    model = CoLearner.from_setting(setting, **params)
    return model.fit(table.features, table.nouns, table.poles, modalities=table.modalities)
