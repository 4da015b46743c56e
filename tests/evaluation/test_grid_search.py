"""The baselines' grid search with one scaling per fold chooses and fits what GridSearchCV does."""

from __future__ import annotations

import warnings

import joblib
import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from sklearn.metrics import balanced_accuracy_score
from sklearn.model_selection import GridSearchCV
from sklearn.neighbors import KNeighborsClassifier
from sklearn.pipeline import Pipeline
from sklearn.preprocessing import StandardScaler
from sklearn.svm import SVC

from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.evaluation import baselines
from coconcepts.evaluation.baseline_set import BASELINES
from coconcepts.evaluation.baselines import TunedBaseline
from coconcepts.evaluation.grid_search import balanced_accuracy, scaled_grid_search
from coconcepts.evaluation.splits import grouped_splits

codes = st.lists(st.integers(0, 3), min_size=1, max_size=30)


@settings(max_examples=200, deadline=None)
@given(codes, st.data())
def test_balanced_accuracy_is_scikit_learns_to_the_bit_and_warns_alike(y_true, data):
    y_pred = data.draw(st.lists(st.integers(0, 4), min_size=len(y_true), max_size=len(y_true)))
    y_true, y_pred = np.array(y_true), np.array(y_pred)
    with warnings.catch_warnings(record=True) as ours:
        warnings.simplefilter("always")
        mine = balanced_accuracy(y_true, y_pred)
    with warnings.catch_warnings(record=True) as theirs:
        warnings.simplefilter("always")
        expected = balanced_accuracy_score(y_true, y_pred)
    assert mine == expected
    assert [str(w.message) for w in ours] == [str(w.message) for w in theirs]


def _noisy_table():
    """Table I's toy table with noise added to its features, so that the grid's points score apart."""
    table = make_feature_table(table_i_labels(), seed=0)
    return (table.features + np.random.default_rng(1).normal(0, 3.0, table.features.shape)).to_numpy(), table


def _targets(table):
    """The nouns and every axis's known poles, as TunedBaseline fits them (integer codes)."""
    yield None, np.unique(np.asarray(table.nouns), return_inverse=True)[1]
    for axis in table.poles.columns:
        known = table.poles[axis].notna().to_numpy()
        yield known, np.unique(table.poles[axis][known].to_numpy(dtype=str), return_inverse=True)[1]


@pytest.mark.parametrize(
    "estimator, grid",
    [
        (SVC(), {"model__C": [0.1, 10.0], "model__gamma": [0.001, 0.01, 0.1]}),
        (KNeighborsClassifier(), {"model__n_neighbors": [5, 1, 3], "model__weights": ["uniform", "distance"]}),
    ],
    ids=["svm", "knn"],
)
def test_the_same_choice_and_the_same_model_as_grid_search_cv(estimator, grid):
    X_all, table = _noisy_table()
    for known, y in _targets(table):
        X = X_all if known is None else X_all[known]
        folds = grouped_splits(y, np.arange(len(y)), 3, random_state=0)
        pipeline = Pipeline([("scale", StandardScaler()), ("model", estimator)])
        best, fitted = scaled_grid_search(pipeline, grid, folds, X, y)
        search = GridSearchCV(pipeline, grid, cv=folds, scoring="balanced_accuracy").fit(X, y)
        assert best == search.best_params_
        np.testing.assert_array_equal(fitted.predict(X), search.best_estimator_.predict(X))
        if hasattr(fitted, "decision_function"):
            np.testing.assert_array_equal(fitted.decision_function(X), search.best_estimator_.decision_function(X))


def test_ties_go_to_the_first_point_of_the_grid_as_in_grid_search_cv():
    X, y = np.arange(12, dtype=float)[:, None], np.repeat([0, 1], 6)  # every C separates it
    folds = grouped_splits(y, np.arange(12), 3, random_state=0)
    pipeline = Pipeline([("scale", StandardScaler()), ("model", SVC(kernel="linear"))])
    grid = {"model__C": [10.0, 1.0, 0.1]}
    best, _ = scaled_grid_search(pipeline, grid, folds, X, y)
    assert best == GridSearchCV(pipeline, grid, cv=folds, scoring="balanced_accuracy").fit(X, y).best_params_
    assert best == {"model__C": 10.0}


def test_a_grid_beyond_the_model_or_a_failing_fit_is_left_to_grid_search_cv():
    X, y = np.random.default_rng(0).normal(size=(12, 3)), np.repeat([0, 1], 6)
    folds = grouped_splits(y, np.arange(12), 3, random_state=0)
    pipeline = Pipeline([("scale", StandardScaler()), ("model", KNeighborsClassifier())])
    assert scaled_grid_search(pipeline, {"scale__with_mean": [True, False]}, folds, X, y) is None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        too_many = scaled_grid_search(pipeline, {"model__n_neighbors": [1, 50]}, folds, X, y)
    assert too_many is None and caught == []  # its fits' warnings are not counted twice


def _small(key: str):
    """The baseline as evaluate makes it; the forest with 5 trees, not 300 (the same search)."""
    model = BASELINES[key].make(0)
    if key == "forest":
        model.set_params(estimator__n_estimators=5)
    return model


@pytest.mark.slow  # every baseline fitted twice (a second or two each)
@pytest.mark.parametrize("key", sorted(BASELINES))
def test_every_baseline_is_the_one_grid_search_cv_makes(key, monkeypatch):
    table = make_feature_table(table_i_labels(), seed=2)
    X = table.features.to_numpy()
    fast = _small(key).fit(X, table.nouns, table.poles)
    monkeypatch.setattr(baselines, "scaled_grid_search", lambda *args: None)
    slow = _small(key).fit(X, table.nouns, table.poles)
    assert getattr(fast, "best_params_", None) == getattr(slow, "best_params_", None)
    assert getattr(fast, "warnings_", None) == getattr(slow, "warnings_", None)
    for ours, theirs in zip(fast.decision_scores(X), slow.decision_scores(X), strict=True):
        pd.testing.assert_frame_equal(ours, theirs, check_exact=True)


def test_parallel_jobs_take_grid_search_cv(monkeypatch):
    called = []
    monkeypatch.setattr(baselines, "scaled_grid_search", lambda *args: called.append(1))
    X = np.array([[0.0], [0.1], [0.2], [0.3], [1.0], [1.1], [1.2], [1.3]])
    nouns, adjectives = ["box"] * 4 + ["ball"] * 4, pd.DataFrame({"hard-soft": ["hard"] * 4 + ["soft"] * 4})
    knn = TunedBaseline(KNeighborsClassifier(), param_grid={"n_neighbors": [1, 3]}, cv=2, n_jobs=2, random_state=0)
    with joblib.parallel_config(backend="threading"):  # GridSearchCV's two jobs, without starting processes
        knn.fit(X, nouns, adjectives)
    assert called == []
    TunedBaseline(KNeighborsClassifier(), param_grid={"n_neighbors": [1, 3]}, cv=2, random_state=0).fit(
        X, nouns, adjectives
    )
    assert called


def test_a_grid_point_whose_model_is_not_finite_is_scored_out_as_grid_search_cv_does(monkeypatch):
    # NearestCentroid's shrink threshold over features most of which are constant within every
    # class makes centroids NaN (0 / 0), as on CY101's look table. scikit-learn's predictions
    # refuse them, so GridSearchCV scores such a point out; with its finiteness checks off, a
    # NaN model scored as if it answered, was chosen, and refused to answer after the search.
    table = make_feature_table(table_i_labels(), seed=0)
    X = table.features.to_numpy().copy()
    informative = X.shape[1] * 3 // 10
    X[:, informative:] = 0.0
    X[:, :informative] += np.random.default_rng(0).normal(0, 3.0, (len(X), informative))
    fast = _small("nc").fit(X, table.nouns, table.poles)
    monkeypatch.setattr(baselines, "scaled_grid_search", lambda *args: None)
    slow = _small("nc").fit(X, table.nouns, table.poles)
    assert fast.best_params_ == slow.best_params_
    for ours, theirs in zip(fast.decision_scores(X), slow.decision_scores(X), strict=True):
        pd.testing.assert_frame_equal(ours, theirs, check_exact=True)
        assert np.isfinite(ours.to_numpy()).all()
