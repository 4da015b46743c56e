"""The baselines of coconcepts.evaluation.baselines: the SVM of Sect. II-H and ScaledBaseline."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from sklearn.exceptions import NotFittedError
from sklearn.naive_bayes import GaussianNB
from sklearn.neighbors import NearestCentroid

from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.errors import DataError
from coconcepts.evaluation.baselines import ScaledBaseline, SVMBaseline, cv_splits

pytestmark = pytest.mark.slow  # its module fixture tunes the SVM by inner grouped CV (seconds)

#: A grid of one point, for tests where the grid search is not the point.
FAST = {"C_grid": (1.0,), "gamma_grid": (1.0,)}


@pytest.fixture(scope="module")
def learn():
    return make_feature_table(table_i_labels(), seed=0)


@pytest.fixture(scope="module")
def test_table():
    return make_feature_table(table_i_labels(), seed=1)


@pytest.fixture(scope="module")
def svm(learn):
    return SVMBaseline(random_state=0).fit(learn.features, learn.nouns, learn.poles, modalities=learn.modalities)


def accuracies(model, table) -> tuple[float, dict[str, float]]:
    predicted = model.predict(table.features)
    nouns = float(np.mean(predicted["noun"].to_numpy() == table.nouns.to_numpy()))
    axes = {a: float(np.mean(predicted[a].to_numpy() == table.poles[a].to_numpy())) for a in table.poles}
    return nouns, axes


def test_svm_is_well_above_chance_on_an_easy_table(svm, test_table):
    nouns, axes = accuracies(svm, test_table)
    assert nouns >= 0.75  # chance: 0.3 (the largest noun's share)
    assert min(axes.values()) >= 0.75  # chance: 0.5 or the larger pole's share
    assert np.mean(list(axes.values())) >= 0.9


def test_grid_search_and_calibration_folds_follow_the_smallest_class(svm):
    # Table I's learning set has 4 boxes and 4 cups: 4 folds for the nouns, not 5.
    assert svm.n_splits_["noun"] == 4
    assert svm.n_splits_["noun"] == cv_splits(np.array(table_i_labels()["noun"]), 5)
    for target, params in svm.best_params_.items():
        assert params["C"] in svm.C_grid and params["gamma"] in svm.gamma_grid, target
    assert set(svm.best_params_) == {"noun", *table_i_labels().columns.drop("noun")}


def test_probabilities_sum_to_one_and_agree_with_predict(svm, test_table):
    nouns = svm.predict_nouns(test_table.features)
    adjectives = svm.predict_adjectives(test_table.features)
    assert list(nouns.columns) == ["box", "cylinder", "cup", "ball"]
    assert list(nouns.index) == list(test_table.features.index)
    np.testing.assert_allclose(nouns.sum(axis=1), 1.0)
    assert ((nouns >= 0) & (nouns <= 1)).all().all()
    for axis in test_table.axes:
        np.testing.assert_allclose(adjectives[list(axis.poles)].sum(axis=1), 1.0)


def test_the_svm_predicts_with_the_svc_s_own_decision(svm, test_table):
    # Not the argmax of the calibrated probabilities: the refitted SVC's one-vs-one vote.
    predicted = svm.predict(test_table.features)
    for target, column in (("noun", "noun"), *((a.name, a.name) for a in test_table.axes)):
        svc = svm.models_[target].calibrated_classifiers_[0].estimator
        own = svm.target_classes_[target][svc.predict(test_table.features.to_numpy())]
        assert (predicted[column].to_numpy() == own).all(), target
        assert svc.named_steps["model"].break_ties


@pytest.mark.slow
def test_the_same_seed_gives_the_same_model(learn, test_table):
    grid = {"C_grid": (1.0, 10.0), "gamma_grid": (1.0, 0.1)}
    first, again = (SVMBaseline(random_state=3, **grid).fit(learn.features, learn.nouns, learn.poles) for _ in "ab")
    assert again.best_params_ == first.best_params_
    for method in ("predict_nouns", "predict_adjectives"):
        np.testing.assert_array_equal(
            getattr(again, method)(test_table.features), getattr(first, method)(test_table.features)
        )


def test_unknown_poles_are_left_out_of_their_axis(learn):
    poles = learn.poles.copy()
    poles.iloc[:3, 0] = None
    model = SVMBaseline(random_state=0, **FAST).fit(learn.features, learn.nouns, poles)
    axis = poles.columns[0]
    svc = model.models_[axis].calibrated_classifiers_[0].estimator.named_steps["model"]
    assert svc.shape_fit_[0] == len(learn) - 3
    noun_svc = model.models_["noun"].calibrated_classifiers_[0].estimator.named_steps["model"]
    assert noun_svc.shape_fit_[0] == len(learn)


def test_fit_leaves_its_inputs_unchanged(learn):
    features, poles, nouns = learn.features.copy(), learn.poles.copy(), learn.nouns.copy()
    SVMBaseline(random_state=0, **FAST).fit(learn.features, learn.nouns, learn.poles)
    pd.testing.assert_frame_equal(features, learn.features)
    pd.testing.assert_frame_equal(poles, learn.poles)
    pd.testing.assert_series_equal(nouns, learn.nouns)


def test_a_class_of_one_example_gets_default_parameters_and_still_probabilities():
    X = np.array([[0.0, 0.0], [0.2, 0.1], [0.1, 0.3], [3.0, 3.0], [3.1, 2.9], [6.0, 0.0]])
    nouns = ["box", "box", "box", "ball", "ball", "cup"]
    adjectives = pd.DataFrame({"hard-soft": ["hard", "hard", "hard", "soft", "soft", "soft"]})
    model = SVMBaseline(random_state=0).fit(X, nouns, adjectives)
    assert model.n_splits_["noun"] == 1
    assert model.best_params_["noun"] == {"C": 1.0, "gamma": 1.0}  # the grid's first point: the defaults
    assert model.n_splits_["hard-soft"] == 3
    np.testing.assert_allclose(model.predict_nouns(X).sum(axis=1), 1.0)


def test_groups_limit_the_inner_folds_to_whole_objects():
    # Two objects per noun, three trials each: at most 2 folds keep every object whole.
    rng = np.random.default_rng(0)
    objects = np.repeat(["a1", "a2", "b1", "b2"], 3)
    nouns = np.repeat(["box", "box", "ball", "ball"], 3)
    X = rng.normal(size=(12, 3)) + (nouns == "box")[:, None] * 4.0
    adjectives = pd.DataFrame({"hard-soft": np.where(nouns == "box", "hard", "soft")})
    model = SVMBaseline(random_state=0, **FAST).fit(X, nouns, adjectives, groups=objects)
    assert model.n_splits_ == {"noun": 2, "hard-soft": 2}
    ungrouped = SVMBaseline(random_state=0, **FAST).fit(X, nouns, adjectives)
    assert ungrouped.n_splits_["noun"] == 5


def test_predicting_before_fitting_raises():
    with pytest.raises(NotFittedError):
        SVMBaseline().predict_nouns(np.zeros((1, 2)))


def test_other_features_than_learned_are_an_error(svm, test_table):
    with pytest.raises(DataError, match="differ"):
        svm.predict_nouns(test_table.features.rename(columns={"visu_0": "other"}))


def test_a_single_noun_is_an_error():
    X = np.array([[0.0], [1.0], [2.0], [3.0]])
    with pytest.raises(DataError, match="two classes"):
        SVMBaseline(**FAST).fit(X, ["box"] * 4, pd.DataFrame({"hard-soft": ["hard", "soft"] * 2}))


@pytest.mark.parametrize("estimator", [NearestCentroid(), GaussianNB()])
def test_scaled_baselines_share_the_interface(estimator, learn, test_table):
    model = ScaledBaseline(estimator).fit(learn.features, learn.nouns, learn.poles)
    nouns, axes = accuracies(model, test_table)
    assert nouns >= 0.6 and np.mean(list(axes.values())) >= 0.8
    adjectives = model.predict_adjectives(test_table.features)
    for axis in test_table.axes:
        np.testing.assert_allclose(adjectives[list(axis.poles)].sum(axis=1), 1.0)
    assert model.estimator is estimator  # cloned, not fitted in place
