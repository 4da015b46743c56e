"""Relevance labels '+', '-', '*' (Algorithm 1): naming clusters, thresholds, the clusterers."""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest
from numpy.testing import assert_allclose
from threadpoolctl import threadpool_limits

from coconcepts import ClusteringError
from coconcepts.concepts.relevance import METHODS, RelevanceResult, label_relevance, name_clusters, threshold_labels

HAS_RGNG = importlib.util.find_spec("coconcepts.concepts.rgng") is not None
CLUSTER_METHODS = ["kmeans", "gmm", pytest.param("rgng", marks=pytest.mark.skipif(not HAS_RGNG, reason="no rgng yet"))]


@pytest.fixture(autouse=True, scope="module")
def _one_thread():
    # k-means on a few dozen points is dominated by OpenMP thread start-up; one thread is faster.
    with threadpool_limits(1):
        yield


def _three_blobs(n_categories: int = 4, n_features: int = 15, seed: int = 0):
    """(means, spreads, truth): every point near (1.5, 0.3) '+', (0, 1) '*' or (-1.5, 0.3) '-'."""
    rng = np.random.default_rng(seed)
    centres = {"+": (1.5, 0.3), "*": (0.0, 1.0), "-": (-1.5, 0.3)}
    truth = np.array(list("+*-") * (n_categories * n_features // 3 + 1))[: n_categories * n_features]
    truth = rng.permutation(truth).reshape(n_categories, n_features)
    points = np.array([centres[label] for label in truth.ravel()]) + rng.normal(0, 0.05, (truth.size, 2))
    return points[:, 0].reshape(truth.shape), points[:, 1].reshape(truth.shape), truth


# -- name_clusters ---------------------------------------------------------------------------


def test_name_clusters_rule():
    # Consistency |mu| / spread: 1.2 / 0.3 = 4, 0 / 1 = 0, 1.1 / 0.4 = 2.75. Lowest (0) is '*';
    # of the others the higher mean (1.2) is '+', the lower (-1.1) '-'.
    assert name_clusters(np.array([[1.2, 0.3], [0.0, 1.0], [-1.1, 0.4]])).tolist() == ["+", "*", "-"]
    # Order of the centres does not matter.
    assert name_clusters(np.array([[-1.1, 0.4], [1.2, 0.3], [0.0, 1.0]])).tolist() == ["-", "+", "*"]


def test_name_clusters_star_is_lowest_consistency_not_smallest_mean():
    # Consistency: 0.5 / 0.05 = 10, 2 / 4 = 0.5, -1 / 0.1 = 10. The centre with the largest mean
    # is the least consistent, so it is '*'; of the other two 0.5 is '+', -1 is '-'.
    assert name_clusters(np.array([[0.5, 0.05], [2.0, 4.0], [-1.0, 0.1]])).tolist() == ["+", "*", "-"]


def test_name_clusters_sign_guard():
    # Consistency 0.5 / 0.1 = 5, 1.5 / 0.2 = 7.5, 0 / 1 = 0: the third is '*'; by mean 1.5 is '+'
    # and 0.5 '-', but a '-' group with a positive mean is not consistently negative.
    centres = np.array([[0.5, 0.1], [1.5, 0.2], [0.0, 1.0]])
    assert name_clusters(centres).tolist() == ["*", "+", "*"]
    assert name_clusters(centres, sign_guard=False).tolist() == ["-", "+", "*"]
    # Mirror image: a '+' group whose mean is negative becomes '*'.
    mirrored = centres * np.array([-1.0, 1.0])
    assert name_clusters(mirrored).tolist() == ["*", "-", "*"]
    assert name_clusters(mirrored, sign_guard=False).tolist() == ["+", "-", "*"]
    # A mean of exactly zero is neither positive nor negative.
    assert name_clusters(np.array([[0.0, 0.1], [-2.0, 0.1], [0.0, 5.0]])).tolist() == ["*", "-", "*"]


def test_name_clusters_ties():
    # Consistency |mu| / (spread + eps) ties exactly at 0 for two centres of mean 0: the larger
    # spread (2) is the '*'; the other is left as '-' (with no sign guard to turn it into '*').
    centres = np.array([[0.0, 1.0], [0.0, 2.0], [2.0, 0.1]])
    assert name_clusters(centres, sign_guard=False).tolist() == ["-", "*", "+"]
    assert name_clusters(centres[[1, 0, 2]], sign_guard=False).tolist() == ["*", "-", "+"]
    # Near ties are no ties: 1 / (1 + eps) is below 2 / (2 + eps), so (1, 1) is the '*'.
    assert name_clusters(np.array([[1.0, 1.0], [2.0, 2.0], [-3.0, 0.1]])).tolist() == ["*", "+", "-"]
    # Consistency and spread tie (|mean| 1 both): the first centre is the '*'.
    assert name_clusters(np.array([[1.0, 1.0], [-1.0, 1.0], [5.0, 0.1]])).tolist() == ["*", "-", "+"]
    # The same with the two swapped: the first (-1) is '*'; the '-' left over (mean 1) fails the sign guard.
    assert name_clusters(np.array([[-1.0, 1.0], [1.0, 1.0], [5.0, 0.1]])).tolist() == ["*", "*", "+"]
    # Two centres of equal mean among the consistent ones: the first is '+'.
    assert name_clusters(np.array([[1.0, 0.1], [1.0, 0.1], [0.0, 1.0]]), sign_guard=False).tolist() == [
        "+",
        "-",
        "*",
    ]


def test_name_clusters_with_other_numbers_of_centres():
    # Four centres: only one '+' and one '-', every other '*'.
    four = np.array([[2.0, 0.1], [0.0, 1.0], [1.0, 0.5], [-2.0, 0.1]])
    assert name_clusters(four).tolist() == ["+", "*", "*", "-"]
    # Two centres: the least consistent is '*', the other '+' if its mean is positive.
    assert name_clusters(np.array([[0.0, 1.0], [2.0, 0.1]])).tolist() == ["*", "+"]
    assert name_clusters(np.array([[0.0, 1.0], [-2.0, 0.1]])).tolist() == ["*", "*"]


# -- threshold_labels ------------------------------------------------------------------------


def test_threshold_labels():
    means = np.array([2.0, 0.1, -3.0, 1.0, -1.0, 0.5])
    spreads = np.array([1.0, 1.0, 1.0, 1.0, 1.0, 0.1])
    # Ratios 2, 0.1, -3, 1 (not > 1), -1 (not < -1), 5.
    assert threshold_labels(means, spreads).tolist() == ["+", "*", "-", "*", "*", "+"]
    assert threshold_labels(means, spreads, threshold=2.5).tolist() == ["*", "*", "-", "*", "*", "+"]
    assert threshold_labels(means, spreads, threshold=0.05).tolist() == ["+", "+", "-", "+", "-", "+"]


def test_threshold_labels_zero_spread_and_shape():
    # A feature with no spread at all is as consistent as can be, whatever the sign of its mean.
    assert threshold_labels(np.array([0.01, -0.01, 0.0]), np.zeros(3)).tolist() == ["+", "-", "*"]
    labels = threshold_labels(np.ones((2, 3)), np.full((2, 3), 0.5))
    assert labels.shape == (2, 3)
    assert (labels == "+").all()


def test_label_relevance_threshold_method_and_its_parameter():
    means = np.array([[2.0, 0.1, -3.0], [0.5, -0.5, 0.0]])
    spreads = np.ones((2, 3))
    result = label_relevance(means, spreads, method="threshold")
    assert result.labels.tolist() == [["+", "*", "-"], ["*", "*", "*"]]
    assert result.method == "threshold"
    assert result.centres == []
    assert result.fallback is None
    loose = label_relevance(means, spreads, method="threshold", params={"threshold": 0.4})
    assert loose.labels.tolist() == [["+", "*", "-"], ["+", "-", "*"]]


# -- label_relevance with clusterers ---------------------------------------------------------


@pytest.mark.parametrize("method", CLUSTER_METHODS)
def test_clusterers_find_three_clear_groups(method):
    means, spreads, truth = _three_blobs()
    result = label_relevance(means, spreads, method=method, random_state=0)
    assert result.method == method
    assert result.fallback is None
    assert result.labels.shape == truth.shape
    assert (result.labels == truth).all()
    (centres,) = result.centres
    assert centres.shape == (3, 2)
    assert sorted(result.centre_labels[0]) == ["*", "+", "-"]
    # The '+' centre sits near (1.5, 0.3), the '-' near (-1.5, 0.3), the '*' near (0, 1).
    by_name = dict(zip(result.centre_labels[0], centres, strict=True))
    assert_allclose(by_name["+"], [1.5, 0.3], atol=0.1)
    assert_allclose(by_name["-"], [-1.5, 0.3], atol=0.1)
    assert_allclose(by_name["*"], [0.0, 1.0], atol=0.1)


@pytest.mark.parametrize("method", CLUSTER_METHODS)
def test_clusterers_are_seeded(method):
    rng = np.random.default_rng(5)
    means, spreads = rng.normal(size=(3, 12)), rng.uniform(0.1, 1.5, size=(3, 12))
    first = label_relevance(means, spreads, method=method, random_state=7)
    second = label_relevance(means, spreads, method=method, random_state=7)
    assert first.labels.tolist() == second.labels.tolist()
    assert_allclose(first.centres[0], second.centres[0])


def test_every_method_is_known():
    assert set(METHODS) >= {"kmeans", "gmm", "threshold", "rgng"}
    with pytest.raises(ValueError, match="relevance method"):
        label_relevance(np.zeros((1, 3)), np.ones((1, 3)), method="svm")


# A case where pooling matters: category 0's points are far from zero, category 1's all close to it.
POOLING_MEANS = np.array([[2.0, 0.0, -2.0, 1.9, 0.1, -2.1], [0.2, 0.25, 0.0, -0.2, -0.25, 0.01]])
POOLING_SPREADS = np.array([[0.3, 1.0, 0.3, 0.2, 1.1, 0.3], [0.05, 0.05, 1.0, 0.05, 0.05, 1.0]])


@pytest.mark.parametrize("method", ["kmeans", "gmm"])
def test_pooled_versus_per_category(method):
    pooled = label_relevance(POOLING_MEANS, POOLING_SPREADS, method=method, pooled=True, random_state=0)
    alone = label_relevance(POOLING_MEANS, POOLING_SPREADS, method=method, pooled=False, random_state=0)
    # Pooled, category 1's small means sit with the inconsistent group of category 0: all '*'.
    assert pooled.labels.tolist() == [["+", "*", "-", "+", "*", "-"], ["*"] * 6]
    assert len(pooled.centres) == 1
    # Alone, category 1 is split into its own three groups.
    assert alone.labels.tolist() == [["+", "*", "-", "+", "*", "-"], ["+", "+", "*", "-", "-", "*"]]
    assert len(alone.centres) == 2
    # Per category is exactly each category clustered on its own.
    for k in range(2):
        one = label_relevance(POOLING_MEANS[[k]], POOLING_SPREADS[[k]], method=method, random_state=0)
        assert one.labels[0].tolist() == alone.labels[k].tolist()


def test_fallback_for_fewer_than_three_distinct_points():
    # Two distinct (mean, spread) points cannot form three clusters: the threshold rule labels them.
    means = np.array([[1.5, 1.5, -1.5, -1.5]])
    spreads = np.array([[0.5, 0.5, 0.5, 0.5]])
    for method in ("kmeans", "gmm"):
        result = label_relevance(means, spreads, method=method, random_state=0)
        assert result.labels.tolist() == [["+", "+", "-", "-"]]
        assert result.method == "threshold"
        assert "2 distinct" in result.fallback
        assert result.centres == []


def test_distinct_points_counted_up_to_three_as_numpy_counts_them():
    # The fallback's count stops at three (all it needs); below that it is np.unique's, 0.0 and
    # -0.0 one point.
    from coconcepts.concepts.relevance import _distinct_rows

    rng = np.random.default_rng(0)
    for _ in range(500):
        n = int(rng.integers(0, 10))
        points = rng.integers(-1, 2, size=(n, 2)).astype(float) * rng.choice([1.0, -1.0], size=(n, 2))
        expected = len(np.unique(points, axis=0)) if n else 0
        assert _distinct_rows(points, up_to=3) == min(expected, 3)
    zeros = np.array([[0.0, 1.0], [-0.0, 1.0], [0.0, -1.0], [-0.0, -1.0]])
    means, spreads = zeros[:, 0][None, :], np.abs(zeros[:, 1])[None, :]
    assert "1 distinct" in label_relevance(means, spreads, method="kmeans", random_state=0).fallback


def test_fallback_per_category_only_where_needed():
    # Per category: category 0 has three distinct points, category 1 only one (repeated).
    means = np.array([[2.0, 0.0, -2.0], [0.5, 0.5, 0.5]])
    spreads = np.array([[0.1, 1.0, 0.1], [1.0, 1.0, 1.0]])
    result = label_relevance(means, spreads, method="kmeans", pooled=False, random_state=0)
    assert result.labels.tolist() == [["+", "*", "-"], ["*", "*", "*"]]
    assert result.method == "kmeans"
    assert "1 distinct" in result.fallback
    assert len(result.centres) == 1


@pytest.mark.parametrize("method", [*METHODS])
@pytest.mark.parametrize("where", ["means", "spreads"])
@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_input_is_a_clustering_error(method, where, bad):
    means, spreads = np.array([[1.0, 0.0, -1.0]]), np.array([[0.1, 1.0, 0.1]])
    (means if where == "means" else spreads)[0, 1] = bad
    with pytest.raises(ClusteringError, match="finite"):
        label_relevance(means, spreads, method=method, random_state=0)


def test_shapes_must_agree():
    with pytest.raises(ValueError, match="same shape"):
        label_relevance(np.zeros((2, 3)), np.ones((2, 4)))
    with pytest.raises(ValueError, match="same shape"):
        label_relevance(np.zeros(3), np.ones(3))


def test_point_guard():
    # k-means groups (-0.1, 0) with (1, 0) and (1.1, 0) (centre (0.67, 0): '+'), far from the
    # '*' group at spread 3 and the '-' group at mean -5. The point guard turns that one point,
    # whose mean is negative, into '*'.
    means = np.array([[1.0, 1.1, -0.1, 0.0, 0.1, -5.0, -5.1]])
    spreads = np.array([[0.0, 0.0, 0.0, 3.0, 3.1, 0.0, 0.0]])
    plain = label_relevance(means, spreads, method="kmeans", random_state=0)
    assert plain.labels.tolist() == [["+", "+", "+", "*", "*", "-", "-"]]
    guarded = label_relevance(means, spreads, method="kmeans", random_state=0, point_guard=True)
    assert guarded.labels.tolist() == [["+", "+", "*", "*", "*", "-", "-"]]


def test_relevance_result_round_trips_through_plain_data():
    means, spreads, _ = _three_blobs(n_categories=2, n_features=6)
    result = label_relevance(means, spreads, method="kmeans", random_state=0)
    back = RelevanceResult.from_dict(result.to_dict())
    assert back.labels.tolist() == result.labels.tolist()
    assert back.method == result.method
    assert_allclose(back.centres[0], result.centres[0])
    assert back.centre_labels == result.centre_labels
    assert back.fallback == result.fallback
