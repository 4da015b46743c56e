"""relevance="decision" (issue 26): the features that carry the Mahalanobis decision, '+'/'-' by the means."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal
from threadpoolctl import threadpool_limits

from coconcepts import CoLearner, ParameterError, PrototypeClassifier, load_model
from coconcepts.concepts.decision_relevance import decision_contributions, decision_labels
from coconcepts.concepts.shrunk_covariance import DiagonalPlusLowRank
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.evaluation.shrinkage_lda import ShrinkageLDA


@pytest.fixture(autouse=True, scope="module")
def _one_thread():
    with threadpool_limits(1):
        yield


def blobs(n_per_class: int, n_features: int, classes: str = "abc", seed: int = 0):
    """Classes apart on two features each, every feature with a near-copy (so Sigma is not diagonal)."""
    rng = np.random.default_rng(seed)
    X, y = [], []
    for k, label in enumerate(classes):
        centre = np.zeros(n_features)
        centre[2 * k : 2 * k + 2] = 1.5
        shared = rng.normal(size=(n_per_class, n_features // 2))
        rows = np.repeat(shared, 2, axis=1) + 0.3 * rng.normal(size=(n_per_class, n_features))
        X.append(centre + rows)
        y += [label] * n_per_class
    return np.vstack(X), np.array(y)


def test_the_contributions_add_up_to_the_squared_separation_against_a_dense_solve():
    X, y = blobs(8, 10)
    clf = PrototypeClassifier(relevance="decision", distance="mahalanobis").fit(X, y)
    differences, contributions = decision_contributions(clf.means_, clf.statistics_.counts, clf.covariance_)
    dense = np.linalg.solve(clf.covariance_.dense(), differences.T).T
    assert_allclose(contributions, differences * dense, rtol=1e-8, atol=1e-10)
    assert_allclose(contributions.sum(axis=1), np.einsum("ij,ij->i", differences, dense), rtol=1e-8)
    # The labels: the fewest features carrying 0.9 of |c|, signed by the difference of means.
    labels = clf.relevance_
    for row, diff, contribution in zip(labels, differences, contributions, strict=True):
        chosen = row != "*"
        size = np.abs(contribution)
        assert size[chosen].sum() >= 0.9 * size.sum() - 1e-12
        assert size[chosen].min() >= size[~chosen].max(initial=0.0)
        assert_array_equal(row[chosen], np.where(diff[chosen] > 0, "+", "-"))


def test_with_full_coverage_and_balanced_classes_it_decides_as_shrinkage_lda():
    X, y = blobs(10, 12, classes="abcd")
    X_test, _ = blobs(25, 12, classes="abcd", seed=2)
    clf = PrototypeClassifier(relevance="decision", distance="mahalanobis", relevance_params={"coverage": 1.0}).fit(
        X, y
    )
    assert (clf.relevance_ != "*").all()
    lda = ShrinkageLDA().fit((X - clf.center_) / clf.scale_, y)
    predicted = lda.predict((X_test - clf.center_) / clf.scale_)
    assert_array_equal(clf.predict(X_test), predicted)
    assert set(predicted) == set("abcd")


def test_with_full_coverage_every_category_sums_over_the_same_features():
    # Worked by hand, Sigma = I, one example each: on the second feature a sits exactly at the
    # rest's mean (0 = (1 - 1) / 2), so its contribution there is 0; cut by a's own |c| alone,
    # a's distance would leave out a feature b and c pay for.
    identity = DiagonalPlusLowRank(np.ones(2), np.zeros((2, 1)))
    means, counts = np.array([[1.0, 0.0], [-1.0, 1.0], [-1.0, -1.0]]), np.array([1, 1, 1])
    assert decision_contributions(means, counts, identity)[1][0, 1] == 0.0
    assert ["".join(r) for r in decision_labels(means, counts, identity, coverage=1.0)] == ["++", "-+", "--"]
    assert "".join(decision_labels(means, counts, identity, coverage=0.99)[0]) == "+*"
    # The same case in data: a's values on the last feature are +-1 (mean exactly 0), b's and c's
    # +2 and -2; an object far out on it is named as shrinkage LDA names it.
    X, y = blobs(10, 12, classes="abc")
    X[:, -1] = np.concatenate([np.tile([1.0, -1.0], 5), np.full(10, 2.0), np.full(10, -2.0)])
    X[10:, -1] += np.random.default_rng(3).normal(scale=0.1, size=20)
    X[10:20, -1] += 2.0 - X[10:20, -1].mean()
    X[20:, -1] += -2.0 - X[20:, -1].mean()
    clf = PrototypeClassifier(relevance="decision", distance="mahalanobis", relevance_params={"coverage": 1.0}).fit(
        X, y
    )
    assert (clf.relevance_ != "*").all()
    X_test, _ = blobs(25, 12, classes="abc", seed=2)
    X_test[:, -1] = np.linspace(-40.0, 40.0, len(X_test))
    lda = ShrinkageLDA().fit((X - clf.center_) / clf.scale_, y)
    assert_array_equal(clf.predict(X_test), lda.predict((X_test - clf.center_) / clf.scale_))


def test_worked_coverages_and_bad_parameters():
    identity = DiagonalPlusLowRank(np.ones(3), np.zeros((3, 1)))
    means, counts = np.array([[3.0, 1.0, 0.0], [0.0, 0.0, 0.0]]), np.array([1, 1])
    # Delta of the first is (3, 1, 0): c = (9, 1, 0); 0.9 of 10 is the first feature alone.
    assert ["".join(r) for r in decision_labels(means, counts, identity, coverage=0.9)] == ["+**", "-**"]
    assert ["".join(r) for r in decision_labels(means, counts, identity, coverage=1.0)] == ["++*", "--*"]
    with pytest.raises(ValueError, match="coverage"):
        decision_labels(means, counts, identity, coverage=0.0)
    X, y = blobs(6, 8)
    with pytest.raises(ParameterError, match="needs distance='mahalanobis'"):
        PrototypeClassifier(relevance="decision", distance="diagonal").fit(X, y)
    with pytest.raises(ParameterError, match="coverage"):
        PrototypeClassifier(relevance="decision", distance="mahalanobis", relevance_params={"coverage": 2}).fit(X, y)
    with pytest.raises(ParameterError, match="unknown key 'top_k' for relevance='decision'"):
        PrototypeClassifier(relevance="decision", distance="mahalanobis", relevance_params={"top_k": 2}).fit(X, y)


def test_online_saved_and_loaded_it_is_the_same_model(tmp_path):
    table = make_feature_table(table_i_labels(), seed=0)
    X, nouns, poles, mods = table.features, table.nouns, table.poles, table.modalities
    params = {"relevance": "decision", "distance": "mahalanobis"}
    whole = CoLearner.from_setting("recommended", random_state=0, **params).fit(X, nouns, poles, modalities=mods)
    grown = CoLearner.from_setting("recommended", random_state=0, **params).fit(
        X.iloc[:12], nouns.iloc[:12], poles.iloc[:12], modalities=mods
    )
    grown.partial_fit(X.iloc[12:], nouns.iloc[12:], poles.iloc[12:])
    assert_array_equal(grown.noun_classifier_.relevance_, whole.noun_classifier_.relevance_)
    assert_allclose(grown.predict_nouns(X), whole.predict_nouns(X), atol=1e-10)
    whole.save(tmp_path / "m.json")
    loaded = load_model(tmp_path / "m.json")
    assert_array_equal(loaded.predict_adjectives(X), whole.predict_adjectives(X))
    for axis in whole.vocabulary_.axis_names:
        assert_array_equal(loaded.axis_classifiers_[axis].relevance_, whole.axis_classifiers_[axis].relevance_)
