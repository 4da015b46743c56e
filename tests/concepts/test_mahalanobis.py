"""distance="mahalanobis" (issue 19): against a dense computation, against shrinkage LDA, wide, saved, online."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from sklearn.discriminant_analysis import _class_cov
from sklearn.utils.estimator_checks import parametrize_with_checks
from threadpoolctl import threadpool_limits

from coconcepts import CoLearner, ParameterError, PrototypeClassifier, load_model
from coconcepts.concepts import shrunk_covariance
from coconcepts.concepts.relevance import RelevanceResult
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.errors import ModelFileError
from coconcepts.evaluation.shrinkage_lda import ShrinkageLDA
from coconcepts.game.classroom import Classroom


@pytest.fixture(autouse=True, scope="module")
def _one_thread():
    with threadpool_limits(1):
        yield


def blobs(n_per_class: int, n_features: int, classes: str = "abc", seed: int = 0):
    """Classes apart on a few features each, with features correlated in pairs (so Sigma is not diagonal)."""
    rng = np.random.default_rng(seed)
    X, y = [], []
    for k, label in enumerate(classes):
        centre = np.zeros(n_features)
        centre[2 * k : 2 * k + 2] = 1.5
        shared = rng.normal(size=(n_per_class, n_features // 2))
        noise = rng.normal(size=(n_per_class, n_features))
        X.append(centre + noise + np.repeat(shared, 2, axis=1)[:, :n_features] * rng.uniform(0.5, 2, n_features))
        y += [label] * n_per_class
    return np.vstack(X) * rng.uniform(0.5, 5, n_features) + rng.normal(0, 3, n_features), np.array(y)


def dense_distances(clf: PrototypeClassifier, X_learn, y_learn, X) -> np.ndarray:
    """d_l by numpy's inverse of the p x p pooled covariance's submatrix, the covariance scikit-learn's."""
    rows = (X_learn - clf.center_) / clf.scale_
    _, counts = np.unique(y_learn, return_counts=True)
    sigma = _class_cov(rows, y_learn, counts / len(y_learn), shrinkage="auto")
    Z = (X - clf.center_) / clf.scale_
    out = np.empty((len(X), len(clf.classes_)))
    for k, mask in enumerate(clf.relevant_mask()):
        difference = (Z - clf.means_[k])[:, mask]
        inverse = np.linalg.inv(sigma[np.ix_(mask, mask)])
        out[:, k] = np.sqrt(np.einsum("ij,jk,ik->i", difference, inverse, difference) / mask.sum())
    return out


def test_the_distance_is_the_dense_mahalanobis_distance_over_the_relevant_features():
    # 40 features, 24 rows: both the Woodbury solve (|R_l| > 24) and the direct one (|R_l| <= 24).
    X, y = blobs(8, 40)
    X_test, _ = blobs(5, 40, seed=1)
    clf = PrototypeClassifier(relevance="tscore", distance="mahalanobis").fit(X, y)
    sizes = clf.relevant_mask().sum(axis=1)
    assert (sizes < 40).any() and (sizes > len(X)).any() and (sizes <= len(X)).any(), sizes
    assert_allclose(clf.distances(X_test), dense_distances(clf, X, y, X_test), rtol=0, atol=1e-10)
    # On a prototype's own mean the distance is zero, and Eq. 5 gives it everything.
    mean = clf.center_ + clf.scale_ * clf.means_[1]
    assert clf.distances(mean[np.newaxis])[0, 1] == 0.0
    assert_array_equal(clf.predict_proba(mean[np.newaxis]), [[0.0, 1.0, 0.0]])


def test_categories_over_the_same_features_share_one_submatrix_and_one_solve(monkeypatch):
    # relevance="decision" at coverage 1 gives every class the same features, as the nouns of
    # the targeted setting: one Sigma_RR for them all, and their distances still the dense ones.
    X, y = blobs(8, 40)
    X_test, _ = blobs(5, 40, seed=1)
    clf = PrototypeClassifier(relevance="decision", relevance_params={"coverage": 1.0}, distance="mahalanobis")
    clf.fit(X, y)
    masks = clf.relevant_mask()
    assert (masks == masks[0]).all() and masks[0].sum() > len(X)  # the Woodbury solve
    parts = clf.mahalanobis_.parts
    assert all(part is parts[0] for part in parts)
    solves = []
    original = shrunk_covariance.DiagonalPlusLowRank.quadratic_form
    monkeypatch.setattr(shrunk_covariance.DiagonalPlusLowRank, "quadratic_form",
                        lambda self, B: solves.append(B.shape) or original(self, B))
    assert_allclose(clf.distances(X_test), dense_distances(clf, X, y, X_test), rtol=0, atol=1e-10)
    assert solves == [(len(X_test) * 3, masks[0].sum())]  # every (object, class) difference in one
    # Where the features differ, each class keeps its own, and the distances are the dense ones.
    tscore = PrototypeClassifier(relevance="tscore", distance="mahalanobis").fit(X, y)
    assert len({id(part) for part in tscore.mahalanobis_.parts}) == len({m.tobytes() for m in tscore.relevant_mask()})


def test_over_every_feature_with_balanced_classes_it_decides_as_shrinkage_lda():
    # LDA's decision is argmin_k (x - mu_k)^T Sigma^-1 (x - mu_k) / 2 - log pi_k: with equal
    # priors, the nearest mean under Sigma, which is what Eq. 5 over every feature picks.
    X, y = blobs(10, 12, classes="abcd")
    X_test, _ = blobs(25, 12, classes="abcd", seed=2)
    clf = PrototypeClassifier(relevance="tscore", distance="mahalanobis").fit(X, y)
    clf.set_relevance(np.full(clf.means_.shape, "+"), RelevanceResult(np.array([]), "every feature"))
    lda = ShrinkageLDA().fit((X - clf.center_) / clf.scale_, y)
    predicted = lda.predict((X_test - clf.center_) / clf.scale_)
    assert_array_equal(clf.predict(X_test), predicted)
    assert set(predicted) == set("abcd")  # not a trivial answer


def test_wide_data_never_builds_a_p_by_p_matrix(monkeypatch):
    n_features = 3000
    X, y = blobs(6, n_features)
    dense = shrunk_covariance.DiagonalPlusLowRank.dense

    def small_only(self):
        assert self.diagonal.shape[0] <= len(X), "a p x p matrix was built"
        return dense(self)

    monkeypatch.setattr(shrunk_covariance.DiagonalPlusLowRank, "dense", small_only)
    clf = PrototypeClassifier(relevance="tscore", distance="mahalanobis").fit(X, y)
    assert clf.covariance_.factor.shape == (n_features, len(X))
    assert (clf.relevant_mask().sum(axis=1) > len(X)).any()  # some category is solved by Woodbury
    distances = clf.distances(X)
    assert np.isfinite(distances).all() and (distances >= 0).all()
    assert np.mean(clf.predict(X) == y) == 1.0


def test_a_refit_with_another_distance_forgets_the_rows():
    X, y = blobs(6, 8)
    clf = PrototypeClassifier(relevance="tscore", distance="mahalanobis").fit(X, y)
    assert clf.learning_rows_.shape == X.shape
    clf.set_params(distance="diagonal").fit(X, y)
    assert not hasattr(clf, "learning_rows_") and not hasattr(clf, "mahalanobis_")
    assert "learning_rows" not in clf.to_dict()


def test_an_unknown_distance_is_refused_by_name():
    with pytest.raises(ParameterError, match="'distance' parameter"):
        PrototypeClassifier(distance="mahalanobs").fit(*blobs(4, 6))


# -- saving and loading ------------------------------------------------------------------------


def test_the_classifier_round_trips_through_json_and_predicts_the_same_numbers():
    X, y = blobs(8, 10)
    X_test, _ = blobs(5, 10, seed=3)
    clf = PrototypeClassifier(relevance="tscore", distance="mahalanobis").fit(X, y)
    state = json.loads(json.dumps(clf.to_dict()))
    assert len(state["learning_rows"]) == len(X)
    assert state["learning_codes"] == np.unique(y, return_inverse=True)[1].tolist()
    loaded = PrototypeClassifier.from_dict(state)
    assert_array_equal(loaded.predict_proba(X_test), clf.predict_proba(X_test))
    assert_array_equal(loaded.covariance_.factor, clf.covariance_.factor)


def test_codes_that_do_not_match_the_counts_are_refused():
    X, y = blobs(8, 10)
    state = PrototypeClassifier(relevance="tscore", distance="mahalanobis").fit(X, y).to_dict()
    state["learning_codes"][0] = 2
    with pytest.raises(ValueError, match="do not match the class counts"):
        PrototypeClassifier.from_dict(state)
    state["learning_codes"][0] = 0.5
    with pytest.raises(ValueError, match="class positions"):
        PrototypeClassifier.from_dict(state)


@pytest.fixture(scope="module")
def learning():
    base = table_i_labels()
    labels = pd.concat([base.set_axis([f"{name}_{k}" for name in base.index]) for k in range(2)])
    table = make_feature_table(labels, seed=0)
    return table.features, table.nouns.to_numpy(dtype=str), table.poles, list(table.modalities)


def test_a_colearner_saves_the_rows_once_and_loads_to_the_same_predictions(learning, tmp_path):
    X, nouns, poles, modalities = learning
    learner = CoLearner.from_setting("mahalanobis", random_state=0).fit(X, nouns, poles, modalities=modalities)
    path = tmp_path / "model.json"
    learner.save(path)
    data = json.loads(path.read_text(encoding="utf-8"))
    assert len(data["noun_classifier"]["learning_rows"]) == len(X)
    for name, state in data["axis_classifiers"].items():
        assert "learning_rows" not in state
        assert state["learning_row_index"] == np.flatnonzero(poles[name].notna()).tolist()
    loaded = load_model(path)
    for combined in (False, True):
        assert_array_equal(loaded.predict_nouns(X, combined=combined), learner.predict_nouns(X, combined=combined))
        assert_array_equal(
            loaded.predict_adjectives(X, combined=combined), learner.predict_adjectives(X, combined=combined)
        )
    loaded.save(tmp_path / "again.json")
    assert (tmp_path / "again.json").read_bytes() == path.read_bytes()


def test_a_damaged_row_index_is_a_damaged_model(learning, tmp_path):
    X, nouns, poles, modalities = learning
    data = CoLearner.from_setting("mahalanobis", random_state=0).fit(X, nouns, poles, modalities=modalities).to_dict()
    axis = next(iter(data["axis_classifiers"]))
    data["axis_classifiers"][axis]["learning_row_index"][-1] = len(X)
    path = tmp_path / "model.json"
    path.write_text(json.dumps({"format": "coconcepts.model", "version": 1, **data}), encoding="utf-8")
    with pytest.raises(ModelFileError, match="learning rows of"):
        load_model(path)


# -- online learning ---------------------------------------------------------------------------


def test_online_learning_equals_a_fit_on_every_row_and_statistics_alone_are_refused(learning):
    X, y = blobs(6, 8)
    whole = PrototypeClassifier(relevance="tscore", distance="mahalanobis").fit(X, y)
    grown = PrototypeClassifier(relevance="tscore", distance="mahalanobis")
    for chunk in np.array_split(np.arange(len(X)), 3):
        grown.partial_fit(X[chunk], y[chunk], classes=np.unique(y))
    np.testing.assert_allclose(grown.learning_rows_, whole.learning_rows_, atol=1e-12)
    np.testing.assert_allclose(grown.covariance_.dense(), whole.covariance_.dense(), atol=1e-12)
    np.testing.assert_allclose(grown.distances(X), whole.distances(X), rtol=1e-9)
    with pytest.raises(ParameterError, match="fit_statistics without the learning rows"):
        PrototypeClassifier(distance="mahalanobis").fit_statistics(whole.statistics_, whole.classes_)
    X, nouns, poles, modalities = learning
    learner = CoLearner.from_setting("mahalanobis", random_state=0).fit(X, nouns, poles, modalities=modalities)
    # A classroom learns every lesson by partial_fit, which this distance now supports.
    assert Classroom(learner).model is learner


# -- scikit-learn's estimator checks -------------------------------------------------------------

@parametrize_with_checks([PrototypeClassifier(relevance="tscore", distance="mahalanobis", random_state=0)])
def test_scikit_learn_estimator_checks(estimator, check):
    check(estimator)
