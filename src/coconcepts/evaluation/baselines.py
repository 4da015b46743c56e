"""Baselines with the co-learner's interface: the SVM of Sect. II-H and what else a careful user runs.

Each baseline learns one classifier for x -> noun and one per adjective axis for x -> pole
(the objects whose pole on that axis is unknown are left out of that axis), each inside a
``Pipeline(StandardScaler, classifier)`` fitted on the learning data only, its hyper-parameters
chosen by ``GridSearchCV`` over inner folds that never split a group
(:func:`.splits.grouped_splits`). They answer the same calls as
:class:`~coconcepts.concepts.colearner.CoLearner` (``fit``, ``predict_nouns``,
``predict_adjectives``, ``predict``), so that experiments and ``coconcepts evaluate`` put them
side by side, and :meth:`~TunedBaseline.decision_scores`, by which they are scored: the
classifier's own ``predict``. They have no co-occurrence: their confidences are perceptual only.
The named set of them is :mod:`.baseline_set`.
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from sklearn.base import BaseEstimator, clone
from sklearn.calibration import CalibratedClassifierCV
from sklearn.model_selection import GridSearchCV
from sklearn.pipeline import Pipeline
from sklearn.preprocessing import StandardScaler
from sklearn.svm import SVC
from sklearn.utils.validation import check_is_fitted

from ..concepts.inputs import check_features, check_nouns, check_poles
from ..concepts.predictions import predicted_labels
from ..errors import DataError
from ..seeds import derived_seed
from .grid_search import scaled_grid_search
from .splits import grouped_splits

__all__ = ["SVMBaseline", "ScaledBaseline", "TunedBaseline", "cv_splits"]

NOUN_TARGET = "noun"
#: Inner model selection by balanced accuracy: on an axis with a rare pole, a classifier that
#: always says the common pole ties a real one on accuracy and would win the tie.
SCORING = "balanced_accuracy"


def cv_splits(y: np.ndarray, requested: int, groups: np.ndarray | None = None) -> int:
    """The number of inner folds ``y`` allows: ``requested``, or fewer for a small class.

    Every inner learning part must hold every class, so a class with 4 examples (the paper's
    boxes), or 4 groups, allows 4 folds at most. Returns 1 when a class has a single example
    (or group), where no cross-validation is possible.

    Examples
    --------
    >>> cv_splits(np.array(["box"] * 4 + ["ball"] * 6), 5)
    4
    """
    labels = np.asarray(y)
    if groups is None:
        _, counts = np.unique(labels, return_counts=True)
        fewest = int(counts.min())
    else:
        groups = np.asarray(groups, dtype=object)
        fewest = min(len(set(groups[labels == label])) for label in np.unique(labels))
    return int(max(1, min(requested, fewest)))


class _PerTargetModels(BaseEstimator):
    """One classifier for the nouns and one per axis; subclasses say how each is learned."""

    def _fit_target(self, target: str, X: np.ndarray, y: np.ndarray, groups: np.ndarray | None):
        raise NotImplementedError

    def fit(
        self,
        X,
        nouns: Sequence[str],
        adjectives: pd.DataFrame,
        *,
        modalities: Sequence[str] | None = None,
        groups: Sequence | None = None,
    ):
        """Learn x -> noun and, for every axis, x -> pole.

        Parameters
        ----------
        X : array-like of shape (n_objects, n_features)
            Features (a DataFrame's column names are kept).
        nouns : array-like of shape (n_objects,)
            One noun per object.
        adjectives : DataFrame of shape (n_objects, n_axes)
            One column per axis named ``"<pole>-<pole>"``, values a pole or missing.
        modalities : sequence of str, optional
            The modality group of each feature (kept, unused).
        groups : array-like of shape (n_objects,), optional
            The object each row belongs to; inner cross-validation never splits a group.
        """
        X_array, names = check_features(X)
        nouns = check_nouns(nouns, len(X_array))
        poles, vocabulary = check_poles(adjectives, len(X_array), nouns)
        groups_array = None if groups is None else np.asarray(list(groups), dtype=object)
        if groups_array is not None and len(groups_array) != len(X_array):
            raise DataError(f"{len(groups_array)} groups for {len(X_array)} objects")
        self.feature_names_in_ = names
        self.n_features_in_ = X_array.shape[1]
        self.modalities_ = tuple(modalities) if modalities is not None else ("features",) * X_array.shape[1]
        self.vocabulary_ = vocabulary
        self._start_fit()
        self.models_, self.target_classes_ = {}, {}
        self._learn(NOUN_TARGET, X_array, nouns, groups_array)
        for axis in vocabulary.axes:
            known = poles[axis.name].notna().to_numpy()
            y = poles[axis.name][known].to_numpy(dtype=object).astype(str)
            self._learn(axis.name, X_array[known], y, None if groups_array is None else groups_array[known])
        return self

    def _learn(self, target: str, X: np.ndarray, y: np.ndarray, groups: np.ndarray | None) -> None:
        if len(np.unique(y)) < 2:
            what = "nouns" if target == NOUN_TARGET else f"the axis {target!r}"
            raise DataError(f"{what}: a classifier needs examples of two classes at least, not only {y[0]!r}")
        # Integer codes: scikit-learn checks and scores them faster than strings.
        classes, codes = np.unique(y, return_inverse=True)
        self.target_classes_[target] = classes
        self.models_[target] = self._fit_target(target, X, codes, groups)

    def _start_fit(self) -> None:
        """Forget what a previous fit learned beyond ``models_``."""

    def _proba(self, target: str, X_array: np.ndarray, classes: Sequence[str]) -> np.ndarray:
        model = self.models_[target]
        proba = model.predict_proba(X_array)
        learned = [str(c) for c in self.target_classes_[target][model.classes_]]
        return proba[:, [learned.index(c) for c in classes]]

    def _check(self, X) -> tuple[np.ndarray, pd.Index]:
        check_is_fitted(self, "models_")
        X_array, _ = check_features(X, expected=self.feature_names_in_)
        if X_array.shape[1] != self.n_features_in_:
            raise DataError(f"X has {X_array.shape[1]} features, the model was learned with {self.n_features_in_}")
        index = X.index if isinstance(X, pd.DataFrame) else pd.RangeIndex(len(X_array))
        return X_array, index

    def predict_nouns(self, X, *, combined: bool = False) -> pd.DataFrame:
        """Confidence of every noun, rows summing to one.

        ``combined`` is accepted for the co-learner's interface; a baseline has no
        co-occurrence, so it changes nothing.
        """
        X_array, index = self._check(X)
        nouns = list(self.vocabulary_.nouns)
        return pd.DataFrame(self._proba(NOUN_TARGET, X_array, nouns), index=index, columns=nouns)

    def predict_adjectives(self, X, *, combined: bool = False) -> pd.DataFrame:
        """Confidence of every pole, axis by axis; an axis's two poles sum to one."""
        X_array, index = self._check(X)
        blocks = [self._proba(axis.name, X_array, list(axis.poles)) for axis in self.vocabulary_.axes]
        values = np.hstack(blocks) if blocks else np.zeros((len(X_array), 0))
        return pd.DataFrame(values, index=index, columns=list(self.vocabulary_.adjectives))

    def _decide(self, target: str, X_array: np.ndarray, classes: Sequence[str]) -> np.ndarray:
        """One-hot of the model's own ``predict`` (not the argmax of its confidences)."""
        codes = np.asarray(self.models_[target].predict(X_array), dtype=int)
        predicted = np.asarray(self.target_classes_[target], dtype=object)[codes]
        return (predicted[:, None] == np.asarray(classes, dtype=object)[None, :]).astype(float)

    def decision_scores(self, X) -> tuple[pd.DataFrame, pd.DataFrame]:
        """The model's own decisions, one-hot per noun and per pole, for scoring.

        A baseline is scored by what its classifier predicts (an SVM by its one-vs-one vote),
        never by the argmax of its confidences, which for a calibrated SVM can differ. Several
        trials of one object then vote (``evaluation.scoring`` averages these rows).
        """
        X_array, index = self._check(X)
        nouns = list(self.vocabulary_.nouns)
        noun_scores = pd.DataFrame(self._decide(NOUN_TARGET, X_array, nouns), index=index, columns=nouns)
        blocks = [self._decide(axis.name, X_array, list(axis.poles)) for axis in self.vocabulary_.axes]
        values = np.hstack(blocks) if blocks else np.zeros((len(X_array), 0))
        return noun_scores, pd.DataFrame(values, index=index, columns=list(self.vocabulary_.adjectives))

    def predict(self, X, *, combined: bool = False) -> pd.DataFrame:
        """The predicted noun (column ``noun``) and pole of every axis, by the models' own decisions."""
        noun_scores, adjective_scores = self.decision_scores(X)
        return predicted_labels(noun_scores, adjective_scores, self.vocabulary_.axes)


class TunedBaseline(_PerTargetModels):
    """Any scikit-learn classifier on standardised features, its grid chosen by inner grouped CV.

    For the nouns and for every axis, ``GridSearchCV(Pipeline(StandardScaler(), estimator),
    param_grid, scoring="balanced_accuracy")`` over ``cv`` inner folds of the learning data
    (fewer for a small class; grouped by ``groups`` when ``fit`` is given them), refitted on all
    of it with the parameters chosen. A target whose smallest class has one example (or group)
    cannot be cross-validated: it gets the grid's first point. Warnings of the classifier
    (NearestCentroid's about constant features, lbfgs's about iterations) are counted in
    ``warnings_`` instead of reaching the terminal, and ``coconcepts evaluate`` summarises them.

    Parameters
    ----------
    estimator : scikit-learn classifier
    param_grid : mapping of str to sequence, optional
        The estimator's parameters to choose among (without the ``model__`` prefix); none by
        default.
    cv : int, default=5
    random_state : int, Generator or None, default=None
        Seeds each target's inner folds (a stream each) and the estimator, if it takes one.
    n_jobs : int or None, default=None
        Parallel jobs of the grid search.

    Attributes
    ----------
    models_ : dict of str to Pipeline
        ``"noun"`` and one per axis name, fitted on integer codes of the classes.
    target_classes_ : dict of str to ndarray of str
    best_params_ : dict of str to dict
        The parameters chosen for every target (empty without a grid; the SVM's gamma in
        multiples of 1 / n_features).
    n_splits_ : dict of str to int
    warnings_ : dict of str to int
        Each warning's message (its first line) and how often it was raised.

    Examples
    --------
    >>> from sklearn.neighbors import KNeighborsClassifier
    >>> X = np.array([[0.0], [0.1], [0.2], [1.0], [1.1], [1.2]])
    >>> adjectives = pd.DataFrame({"hard-soft": ["hard"] * 3 + ["soft"] * 3})
    >>> knn = TunedBaseline(KNeighborsClassifier(), param_grid={"n_neighbors": [1, 3]}, random_state=0)
    >>> knn.fit(X, ["box"] * 3 + ["ball"] * 3, adjectives).predict(np.array([[0.05]]))["noun"].tolist()
    ['box']
    """

    def __init__(
        self,
        estimator,
        *,
        param_grid: Mapping[str, Sequence] | None = None,
        cv: int = 5,
        random_state=None,
        n_jobs: int | None = None,
    ) -> None:
        self.estimator = estimator
        self.param_grid = param_grid
        self.cv = cv
        self.random_state = random_state
        self.n_jobs = n_jobs

    def _start_fit(self) -> None:
        self.best_params_, self.n_splits_, self.warnings_ = {}, {}, {}

    def _pipeline(self, target: str) -> Pipeline:
        estimator = clone(self.estimator)
        if "random_state" in estimator.get_params():
            estimator.set_params(random_state=derived_seed(self.random_state, "estimator", target))
        return Pipeline([("scale", StandardScaler()), ("model", estimator)])

    def _grid(self, target: str, X: np.ndarray) -> dict[str, list]:
        return {f"model__{name}": list(values) for name, values in dict(self.param_grid or {}).items()}

    def _folds(self, target: str, y: np.ndarray, groups: np.ndarray | None, n_splits: int):
        groups = np.arange(len(y)) if groups is None else groups
        # Each target's folds from a stream of its own.
        return grouped_splits(y, groups, n_splits, random_state=derived_seed(self.random_state, target))

    def _fit_target(self, target, X, y, groups):
        # scikit-learn's own checks stay on, the finiteness checks too: fit checked X once, but a
        # fitted model's own arrays pass through them as well (NearestCentroid's shrunk centroids
        # are NaN where most features are constant; its predictions refuse them, and GridSearchCV
        # scores that grid point out). The parameters' checks stay for a grid a user gives.
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            model = self._search(target, X, y, groups)
        for warning in caught:
            message = str(warning.message).splitlines()[0]
            self.warnings_[message] = self.warnings_.get(message, 0) + 1
        return model

    def _search(self, target, X, y, groups):
        pipeline, grid = self._pipeline(target), self._grid(target, X)
        n_splits = cv_splits(y, self.cv, groups)
        self.n_splits_[target] = n_splits
        if not grid:
            self.best_params_[target] = {}
            return pipeline.fit(X, y)
        if n_splits < 2:
            first = {name: values[0] for name, values in grid.items()}
            self.best_params_[target] = {name.removeprefix("model__"): value for name, value in first.items()}
            return pipeline.set_params(**first).fit(X, y)
        folds = self._folds(target, y, groups, n_splits)
        found = scaled_grid_search(pipeline, grid, folds, X, y) if self.n_jobs in (None, 1) else None
        if found is None:  # in parallel, or a fit failed: GridSearchCV itself, which says how
            search = GridSearchCV(pipeline, grid, cv=folds, scoring=SCORING, n_jobs=self.n_jobs).fit(X, y)
            found = search.best_params_, search.best_estimator_
        best_params, best = found
        self.best_params_[target] = {name.removeprefix("model__"): v for name, v in best_params.items()}
        return best


class ScaledBaseline(TunedBaseline):
    """A scikit-learn classifier on standardised features, with no hyper-parameters to choose.

    Examples
    --------
    >>> from sklearn.naive_bayes import GaussianNB
    >>> X = np.array([[0.0], [0.1], [1.0], [1.1]])
    >>> adjectives = pd.DataFrame({"hard-soft": ["hard", "hard", "soft", "soft"]})
    >>> model = ScaledBaseline(GaussianNB()).fit(X, ["box", "box", "ball", "ball"], adjectives)
    >>> model.predict(np.array([[1.05]])).iloc[0].tolist()
    ['ball', 'soft']
    """

    def __init__(self, estimator) -> None:
        super().__init__(estimator)


class SVMBaseline(TunedBaseline):
    """The SVM of Sect. II-H: an RBF SVC on standardised features, C and gamma by inner grouped CV.

    It predicts with the SVC's own decision (one-vs-one votes, ties broken by the decision
    values, ``break_ties=True``). Its confidences (``predict_nouns``, ``predict_adjectives``)
    are Platt's sigmoid fitted on cross-validated decision values of the same folds
    (``CalibratedClassifierCV(..., ensemble=False)``; ``SVC(probability=True)`` is deprecated):
    confidences only, since with 20 nouns of 4-5 objects the argmax of such probabilities names
    far fewer objects right than the SVC itself.

    The gamma grid is in units of scikit-learn's ``"scale"`` (1 / (n_features * var(X)), which
    is 1 / n_features on standardised features), so that it means the same on 20 features as
    on 4318: ``gamma_grid=(1, 0.1, 10)`` multiplies it.

    Parameters
    ----------
    C_grid : sequence of float, default=(1, 0.1, 10, 100)
        The default first: a tie, and a target too small to cross-validate, get it.
    gamma_grid : sequence of float, default=(1, 0.1, 10)
        Multiples of ``1 / n_features``.
    cv : int, default=5
        Inner folds of the grid search and of the calibration (fewer for a small class).
    random_state : int, Generator or None, default=None
    n_jobs : int or None, default=None

    Examples
    --------
    >>> X = np.array([[0.0], [0.1], [0.2], [1.0], [1.1], [1.2]])
    >>> adjectives = pd.DataFrame({"hard-soft": ["hard"] * 3 + ["soft"] * 3})
    >>> svm = SVMBaseline(random_state=0).fit(X, ["box"] * 3 + ["ball"] * 3, adjectives)
    >>> svm.predict(np.array([[0.05], [1.15]]))["noun"].tolist()
    ['box', 'ball']
    >>> svm.n_splits_["noun"]
    3
    """

    def __init__(
        self,
        *,
        C_grid: Sequence[float] = (1.0, 0.1, 10.0, 100.0),
        gamma_grid: Sequence[float] = (1.0, 0.1, 10.0),
        cv: int = 5,
        random_state=None,
        n_jobs: int | None = None,
    ) -> None:
        self.C_grid = C_grid
        self.gamma_grid = gamma_grid
        self.cv = cv
        self.random_state = random_state
        self.n_jobs = n_jobs

    @property
    def estimator(self):
        return SVC(kernel="rbf", break_ties=True)

    @property
    def param_grid(self):
        return None  # set per target in _grid: gamma depends on the number of features

    def _grid(self, target: str, X: np.ndarray) -> dict[str, list]:
        unit = 1.0 / max(X.shape[1], 1)
        return {"model__C": list(self.C_grid), "model__gamma": [float(g) * unit for g in self.gamma_grid]}

    def _search(self, target, X, y, groups):
        best = super()._search(target, X, y, groups)
        # Reported in the grid's own units (multiples of 1 / n_features), as they were asked.
        chosen = self.best_params_[target]
        chosen["gamma"] = float(np.round(chosen["gamma"] * max(X.shape[1], 1), 12))
        n_splits = self.n_splits_[target]
        if n_splits < 2:
            everything = np.arange(len(y))
            folds = [(everything, everything)]  # calibrated on its own data: optimistic, still probabilities
        else:
            folds = self._folds(target, y, groups, n_splits)
        calibrated = CalibratedClassifierCV(clone(best), method="sigmoid", cv=folds, ensemble=False)
        return calibrated.fit(X, y)

    def _decide(self, target: str, X_array: np.ndarray, classes: Sequence[str]) -> np.ndarray:
        # The refitted SVC inside the calibration, not the calibrated probabilities' argmax.
        svc = self.models_[target].calibrated_classifiers_[0].estimator
        codes = np.asarray(svc.predict(X_array), dtype=int)
        predicted = np.asarray(self.target_classes_[target], dtype=object)[codes]
        return (predicted[:, None] == np.asarray(classes, dtype=object)[None, :]).astype(float)
