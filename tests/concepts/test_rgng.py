"""RobustGrowingNeuralGas (issue 3): known answers, determinism, bad input, naming.

The blob fixture follows the paper's known-answer check on its data set D1 (700 points in five
Gaussian clusters, plus outliers; minimum MDL at c = 5, Table 3 of Qin and Suganthan 2004):
five blobs of 140 points (sd 0.2) on a pentagon of radius 1.5, so O(1) in scale as RGNG's
absolute sigma_r and eta require, and 70 uniform outliers (10 %) in the blobs' bounding box
widened by 3 on every side.
"""

from __future__ import annotations

import functools
import hashlib

import numpy as np
import pytest
from sklearn.cluster import KMeans
from sklearn.exceptions import NotFittedError
from sklearn.utils.estimator_checks import parametrize_with_checks

from coconcepts.concepts.relevance import name_clusters
from coconcepts.concepts.rgng import RobustGrowingNeuralGas
from coconcepts.concepts.rgng.mdl import bits_per_vector, description_length, residual_bits
from coconcepts.errors import ClusteringError

ANGLES = np.pi / 2 + 2 * np.pi * np.arange(5) / 5
TRUE_MEANS = 1.5 * np.column_stack([np.cos(ANGLES), np.sin(ANGLES)])
BLOB_SD = 0.2
SEEDS = (0, 1, 2)


def five_blobs(seed: int, with_outliers: bool) -> tuple[np.ndarray, np.ndarray]:
    """The points and which of them are injected outliers; the blobs do not depend on the flag."""
    rng = np.random.default_rng(seed)
    inliers = np.vstack([rng.normal(mean, BLOB_SD, (140, 2)) for mean in TRUE_MEANS])
    n_outliers = 70 if with_outliers else 0
    outliers = rng.uniform(TRUE_MEANS.min(0) - 3, TRUE_MEANS.max(0) + 3, (n_outliers, 2))
    is_outlier = np.r_[np.zeros(len(inliers), bool), np.ones(n_outliers, bool)]
    return np.vstack([inliers, outliers]), is_outlier


@functools.cache
def fitted_blobs(seed: int, with_outliers: bool) -> tuple[RobustGrowingNeuralGas, np.ndarray]:
    X, _ = five_blobs(seed, with_outliers)
    # Seven nodes: two stages past the answer, so a minimum at 5 is a real minimum.
    return RobustGrowingNeuralGas(max_nodes=7, random_state=seed).fit(X), X


# --- known answers -------------------------------------------------------------------------


@pytest.mark.parametrize("with_outliers", [False, True])
@pytest.mark.parametrize("seed", SEEDS)
def test_mdl_minimum_is_at_five_clusters(seed, with_outliers):
    model, _ = fitted_blobs(seed, with_outliers)
    assert model.stage_sizes_.tolist() == [2, 3, 4, 5, 6, 7]
    assert model.stage_sizes_[np.argmin(model.mdl_)] == 5
    assert model.n_clusters_ == 5
    assert model.cluster_centers_.shape == (5, 2)


@pytest.mark.parametrize("with_outliers", [False, True])
@pytest.mark.parametrize("seed", SEEDS)
def test_centres_land_near_the_true_means(seed, with_outliers):
    model, _ = fitted_blobs(seed, with_outliers)
    distance = np.linalg.norm(TRUE_MEANS[:, None, :] - model.cluster_centers_[None], axis=2)
    nearest_centre = distance.argmin(axis=1)
    assert len(set(nearest_centre.tolist())) == 5  # one centre per blob
    # 0.25 = 1.25 blob sd, a seventh of the 1.76 between neighbouring blobs. The online
    # update leaves the last-trained prototypes some jitter (rate up to 0.1) and a pull
    # towards their neighbours (Eq. 10), so k-means-like precision is not expected.
    assert distance.min(axis=1).max() < 0.25


@pytest.mark.parametrize("seed", SEEDS)
def test_most_injected_outliers_are_flagged(seed):
    model, X = fitted_blobs(seed, True)
    _, injected = five_blobs(seed, True)
    assert model.outliers_.shape == (len(X),)
    assert model.outliers_[injected].mean() > 0.5
    assert model.outliers_[~injected].mean() < 0.01


@pytest.mark.parametrize("seed", SEEDS)
def test_clean_blobs_have_almost_no_outliers(seed):
    model, _ = fitted_blobs(seed, False)
    assert model.outliers_.mean() < 0.01


@pytest.mark.parametrize("with_outliers", [False, True])
def test_predict_agrees_with_labels_on_the_training_data(with_outliers):
    model, X = fitted_blobs(0, with_outliers)
    np.testing.assert_array_equal(model.predict(X), model.labels_)


def test_fit_predict_returns_the_labels():
    X = small_blobs()
    model = RobustGrowingNeuralGas(max_nodes=3, random_state=0)
    np.testing.assert_array_equal(model.fit_predict(X), model.labels_)
    np.testing.assert_array_equal(model.predict(X), model.labels_)


def test_stage_records_line_up():
    model, _ = fitted_blobs(0, True)
    assert len(model.mdl_) == len(model.stage_sizes_) == len(model.stage_centers_)
    for size, centres in zip(model.stage_sizes_, model.stage_centers_, strict=True):
        assert centres.shape == (size, 2)
    chosen = int(np.argmin(model.mdl_))
    np.testing.assert_array_equal(model.stage_centers_[chosen], model.cluster_centers_)
    assert 1 <= model.n_iter_ <= model.max_iter


# --- MDL by hand ---------------------------------------------------------------------------


def test_bits_per_vector_by_hand():
    # range 1, eta 1/4: ceil(log2 4) + 1 = 3 bits per dimension.
    assert bits_per_vector(np.array([[0.0, 0.5], [1.0, 0.2]]), 0.25) == 6.0


def test_residual_bits_by_hand():
    # 0 costs the 1-bit floor, 1 costs log2(1 / 0.25) = 2 bits, 0.1 is below eta: 1 bit.
    np.testing.assert_allclose(residual_bits(np.array([[0.0, 1.0], [0.1, -1.0]]), 0.25), [3, 3])


def test_description_length_by_hand():
    # 1-D, eta 1/4, range 4: K = ceil(log2 16) + 1 = 5. The point 4 is alone in its field, so
    # the outlier test always takes it (phi = 1) and drops its prototype: c = 2. The other
    # four sit on their prototypes (1 bit each) and moving one would change the length by
    # K - log2 c - kappa * 1 = 2.8 > 0, so they stay. MDL = c K + |I| log2 c + kappa sum L
    # + |O| K = 10 + 4 + 4.8 + 5 = 23.8.
    X = np.array([[0.0], [0.0], [1.0], [1.0], [4.0]])
    mdl, outliers = description_length(
        X, np.array([[0.0], [1.0], [4.0]]), kappa=1.2, eta=0.25, epsilon=1e-5
    )
    assert mdl == pytest.approx(23.8)
    assert outliers.tolist() == [False, False, False, False, True]


# --- determinism ---------------------------------------------------------------------------


def small_blobs(seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return np.vstack([rng.normal(mean, 0.1, (30, 2)) for mean in TRUE_MEANS[:3]])


def fitted_bytes(model: RobustGrowingNeuralGas) -> list[bytes]:
    arrays = [model.cluster_centers_, model.labels_, model.outliers_, model.mdl_]
    return [a.tobytes() for a in arrays + list(model.stage_centers_)]


def test_same_seed_gives_the_same_bytes():
    X = small_blobs()
    first = RobustGrowingNeuralGas(max_nodes=4, random_state=7).fit(X)
    second = RobustGrowingNeuralGas(max_nodes=4, random_state=7).fit(X.copy())
    assert fitted_bytes(first) == fitted_bytes(second)


def test_different_seeds_may_differ_and_fit_leaves_x_alone():
    X = small_blobs()
    before = X.copy()
    fits = [RobustGrowingNeuralGas(max_nodes=4, random_state=s).fit(X) for s in (7, 8)]
    np.testing.assert_array_equal(X, before)
    assert fitted_bytes(fits[0]) != fitted_bytes(fits[1])


def test_a_refit_forgets_the_previous_fit():
    model = RobustGrowingNeuralGas(max_nodes=4, random_state=0)
    model.fit(small_blobs(0))
    model.fit(small_blobs(1)[:, :1])
    assert model.n_features_in_ == 1
    assert model.cluster_centers_.shape[1] == 1


# --- n_clusters ----------------------------------------------------------------------------


def test_n_clusters_picks_that_stage_and_raises_max_nodes():
    X = small_blobs()
    model = RobustGrowingNeuralGas(max_nodes=2, n_clusters=4, random_state=0).fit(X)
    assert model.n_clusters_ == 4
    assert 4 in model.stage_sizes_.tolist()
    assert model.stage_sizes_.max() == 4


# --- input that cannot be clustered --------------------------------------------------------


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
def test_non_finite_input_raises(bad):
    X = small_blobs()
    X[3, 1] = bad
    with pytest.raises(ClusteringError, match="NaN or infinity"):
        RobustGrowingNeuralGas(max_nodes=3).fit(X)


def test_identical_points_raise():
    with pytest.raises(ClusteringError, match="identical"):
        RobustGrowingNeuralGas(max_nodes=3).fit(np.ones((20, 2)))


def test_one_sample_raises():
    with pytest.raises(ClusteringError, match="n_samples=1"):
        RobustGrowingNeuralGas(max_nodes=3).fit([[0.0, 1.0]])


@pytest.mark.parametrize("params", [{"max_nodes": 5}, {"max_nodes": 2, "n_clusters": 4}])
def test_fewer_distinct_points_than_prototypes_raise(params):
    X = np.repeat([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]], 10, axis=0)  # 30 points, 3 distinct
    with pytest.raises(ClusteringError, match="3 distinct points"):
        RobustGrowingNeuralGas(**params).fit(X)
    RobustGrowingNeuralGas(max_nodes=3, random_state=0).fit(X)  # 3 prototypes do fit


def test_clustering_error_is_a_value_error():
    assert issubclass(ClusteringError, ValueError)


def test_predict_checks_its_input():
    model = RobustGrowingNeuralGas(max_nodes=3, random_state=0)
    with pytest.raises(NotFittedError):
        model.predict(small_blobs())
    model.fit(small_blobs())
    with pytest.raises(ClusteringError, match="NaN"):
        model.predict([[np.nan, 0.0]])
    with pytest.raises(ValueError, match="features"):
        model.predict([[0.0, 0.0, 0.0]])


@pytest.mark.parametrize(
    ("params", "error"),
    [
        ({"max_nodes": 1}, ValueError),
        ({"max_nodes": 2.5}, TypeError),
        ({"n_clusters": 1}, ValueError),
        ({"eta": 0.0}, ValueError),
        ({"eb_initial": 1.5}, ValueError),
        ({"prune_edges": "yes"}, TypeError),
    ],
)
def test_bad_parameters_are_refused_in_fit(params, error):
    model = RobustGrowingNeuralGas(**params)  # __init__ only stores them
    with pytest.raises(error):
        model.fit(small_blobs())


def test_the_matlab_edge_variant_runs():
    model = RobustGrowingNeuralGas(max_nodes=4, prune_edges=False, random_state=0)
    model.fit(small_blobs())
    assert model.stage_sizes_.tolist() == [2, 3, 4]


# --- naming the three-cluster stage (RGNG.md) ----------------------------------------------


def relevance_points(seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(mean, spread) points of 8 categories x 12 z-scored features, 4 relevant per category.

    A relevant feature puts a category's 10 members at +-1.5 (noise sd 0.4) before z-scoring;
    an irrelevant one is N(0, 1). Returns the points and their true labels '+', '-', '*'.
    """
    rng = np.random.default_rng(seed)
    n_categories, n_features, n_members = 8, 12, 10
    truth = np.full((n_categories, n_features), "*")
    values = []
    for category in range(n_categories):
        relevant = rng.choice(n_features, 4, replace=False)
        signs = rng.choice([-1.0, 1.0], 4)
        members = rng.normal(0.0, 1.0, (n_members, n_features))
        members[:, relevant] = 1.5 * signs + rng.normal(0.0, 0.4, (n_members, 4))
        truth[category, relevant] = np.where(signs > 0, "+", "-")
        values.append(members)
    z = np.concatenate(values)
    z = ((z - z.mean(0)) / z.std(0)).reshape(n_categories, n_members, n_features)
    return np.column_stack([z.mean(1).ravel(), z.std(1).ravel()]), truth.ravel()


@functools.cache
def relevance_accuracies(n_draws: int = 5) -> tuple[float, float]:
    """Mean fraction labelled right by RGNG's 3-cluster stage and by 3-means, with the rule."""
    rgng, kmeans = [], []
    for seed in range(n_draws):
        points, truth = relevance_points(seed)
        model = RobustGrowingNeuralGas(n_clusters=3, max_nodes=3, random_state=seed)
        model.fit(points)
        rgng.append(np.mean(name_clusters(model.cluster_centers_)[model.labels_] == truth))
        km = KMeans(3, n_init=10, random_state=seed).fit(points)
        kmeans.append(np.mean(name_clusters(km.cluster_centers_)[km.labels_] == truth))
    return float(np.mean(rgng)), float(np.mean(kmeans))


def test_three_cluster_stage_names_relevance_nearly_as_well_as_kmeans():
    rgng, kmeans = relevance_accuracies()
    assert rgng > 0.85
    assert rgng >= kmeans - 0.05


@pytest.mark.xfail(
    strict=True,
    reason="Faithful RGNG: the neighbours' pull (Eq. 10) with restricting distances inflated "
    "by Eq. 7 draws the '+' and '-' centres towards the big '*' cluster, so fewer borderline "
    "relevant points are labelled right than with k-means (0.877 vs 0.923 over these 5 "
    "draws, 0.895 vs 0.931 over 10).",
)
def test_three_cluster_stage_names_relevance_as_often_as_kmeans():
    rgng, kmeans = relevance_accuracies()
    assert rgng >= kmeans


# --- outputs recorded from the NumPy implementation -----------------------------------------
# RECORDED holds what the per-input NumPy loop (commit 5e1834f, before the compiled kernel)
# returned for these inputs; both the compiled loops and the NumPy loops kept as their
# reference must reproduce it. Floats are compared to 1e-9 relative (the recording machine's
# exact bits also depend on numpy's SIMD exp), the labels and outlier masks exactly, through a
# digest.


def three_d_blobs() -> np.ndarray:
    rng = np.random.default_rng(5)
    return np.vstack([rng.normal(m, 0.15, (25, 3)) for m in ([0, 0, 0], [1, 1, 0], [0, 1, 1])])


RECORDED_INPUTS = {
    "relevance": (lambda: relevance_points(0)[0], {"n_clusters": 3, "max_nodes": 3, "random_state": 0}),
    "three_blobs": (lambda: small_blobs(0), {"n_clusters": 3, "max_nodes": 3, "random_state": 0}),
    "five_blobs_outliers": (lambda: five_blobs(0, True)[0], {"max_nodes": 7, "random_state": 0}),
    "pruning": (lambda: small_blobs(0), {"max_nodes": 4, "max_edge_age": 8, "random_state": 0}),
    "matlab_edges": (lambda: small_blobs(1), {"max_nodes": 4, "prune_edges": False, "random_state": 2}),
    "three_d": (three_d_blobs, {"max_nodes": 4, "random_state": 4}),
    "one_d": (lambda: small_blobs(0)[:, :1], {"max_nodes": 3, "random_state": 1}),
}


def digest(values: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(values, dtype="<i8").tobytes()).hexdigest()[:16]


def fit(X: np.ndarray, compiled: bool = True, **params) -> RobustGrowingNeuralGas:
    model = RobustGrowingNeuralGas(**params)
    model._compiled_loops = compiled  # False: the NumPy loops, the reference
    return model.fit(X)


@pytest.mark.slow
@pytest.mark.parametrize("compiled", [True, False], ids=["compiled", "numpy"])
@pytest.mark.parametrize("case", list(RECORDED_INPUTS))
def test_outputs_match_the_recorded_numpy_implementation(case, compiled):
    data, params = RECORDED_INPUTS[case]
    X = data()
    model = fit(X, compiled, **params)
    expected = RECORDED[case]
    assert model.stage_sizes_.tolist() == expected["sizes"]
    assert model.n_iter_ == expected["n_iter"]
    np.testing.assert_allclose(model.mdl_, expected["mdl"], rtol=1e-9, atol=0)
    centres = np.concatenate(model.stage_centers_).ravel()
    np.testing.assert_allclose(centres, expected["centres"], rtol=1e-9, atol=1e-12)
    assert digest(model.labels_) == expected["labels"]
    assert digest(np.flatnonzero(model.outliers_)) == expected["outliers"]


# --- the compiled loops against the NumPy loops --------------------------------------------
# The kernel does the NumPy loops' arithmetic in the same order, but takes the repulsion's exp
# (Eq. 10) from the C library, which differs from NumPy's SIMD exp in the last bit for about
# 5 % of arguments (x86-64 with AVX512F), and adds long sums sequentially where NumPy may not
# (8 features or more). So the two agree within rounding, not to the bit. Measured on the
# cases below and the recorded ones above (numpy 2.4.6, numba 0.68.1, x86-64 with AVX512F):
# 13 of the 14 give the same bytes, the largest difference of a centre is 1.3e-15 relative
# (1.1e-16 absolute, "ties") and of an MDL 1.2e-16 relative. On 27 further fits (2, 5 and 10
# features, sigma_r up to 2) it stayed below 5e-13 relative, 2e-14 absolute, with the same
# labels. 1e-9 leaves room for other platforms' exp and still catches any change of the
# arithmetic, which moves the centres by far more.
LOOPS_RTOL = 1e-9


def grid_with_ties() -> np.ndarray:
    """Every point of a 5 x 5 grid four times: many inputs equidistant from two prototypes."""
    grid = np.stack(np.meshgrid(np.arange(5.0), np.arange(5.0)), axis=-1).reshape(-1, 2) / 4
    return np.repeat(grid, 4, axis=0)


def five_feature_blobs() -> np.ndarray:
    rng = np.random.default_rng(11)
    return np.vstack([rng.normal(rng.uniform(-1, 1, 5), 0.2, (40, 5)) for _ in range(3)])


def noisy_line(seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    t = rng.uniform(-1.0, 1.0, 150)
    return np.column_stack([t, 0.5 * t + rng.normal(0.0, 0.05, 150)])


COMPARED_INPUTS = {
    "ties": (grid_with_ties, {"max_nodes": 5, "random_state": 3}),
    "ten_nodes": (lambda: five_blobs(1, True)[0][::3], {"max_nodes": 10, "random_state": 1}),
    "early_stop": (lambda: noisy_line(0), {"max_nodes": 4, "stop_tol": 0.03, "random_state": 5}),
    "pruning_often": (lambda: noisy_line(1), {"max_nodes": 4, "max_edge_age": 3, "random_state": 6}),
    "fixed_rates": (lambda: small_blobs(2), {"n_clusters": 3, "max_nodes": 3, "eb_final": 0.1, "random_state": 7}),
    "matlab_edges_1d": (lambda: noisy_line(2)[:, :1], {"max_nodes": 5, "prune_edges": False, "random_state": 8}),
    "five_features": (lambda: five_feature_blobs(), {"max_nodes": 4, "random_state": 9}),
}


def kernel():
    return pytest.importorskip("coconcepts.concepts.rgng.kernel")


def assert_same_fit_within_rounding(fast: RobustGrowingNeuralGas, reference: RobustGrowingNeuralGas) -> None:
    """The same stages, clusters and labels, and the same numbers up to ``LOOPS_RTOL``."""
    assert fast.stage_sizes_.tolist() == reference.stage_sizes_.tolist()
    assert fast.n_clusters_ == reference.n_clusters_
    np.testing.assert_array_equal(fast.labels_, reference.labels_)
    np.testing.assert_allclose(fast.mdl_, reference.mdl_, rtol=LOOPS_RTOL, atol=0)
    for ours, theirs in zip(fast.stage_centers_, reference.stage_centers_, strict=True):
        np.testing.assert_allclose(ours, theirs, rtol=LOOPS_RTOL, atol=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("case", list(COMPARED_INPUTS))
def test_compiled_loops_reproduce_the_numpy_loops(case):
    data, params = COMPARED_INPUTS[case]
    X = data()
    fast, reference = fit(X, True, **params), fit(X, False, **params)
    assert_same_fit_within_rounding(fast, reference)
    assert fast.n_iter_ == reference.n_iter_
    np.testing.assert_array_equal(fast.outliers_, reference.outliers_)


def test_the_compared_cases_stop_early_and_remove_prototypes(monkeypatch):
    from coconcepts.concepts.rgng import network as rgng_network

    data, params = COMPARED_INPUTS["early_stop"]
    assert fit(data(), **params).n_iter_ < params.get("max_iter", 10)
    removed = []
    remove = rgng_network.GrowingNetwork.remove
    monkeypatch.setattr(
        rgng_network.GrowingNetwork, "remove", lambda network, nodes: removed.append(nodes) or remove(network, nodes)
    )
    data, params = COMPARED_INPUTS["pruning_often"]
    fit(data(), **params)
    assert len(removed) > 5


@pytest.mark.parametrize("n_features", [1, 2])
@pytest.mark.parametrize("n_centres", [2, 3, 10])
def test_compiled_distances_are_numpys(n_features, n_centres):
    from coconcepts.concepts.rgng.mdl import pairwise_distances

    rng = np.random.default_rng(n_centres)
    X, centres = rng.normal(size=(5000, n_features)), rng.normal(size=(n_centres, n_features))
    distances = pairwise_distances(X, centres, 1e-5)
    assert n_features <= kernel().EINSUM_EXACT_FEATURES
    assert kernel().pairwise_distances(X, centres, 1e-5).tobytes() == distances.tobytes()
    harmonic = 1.0 / np.mean(1.0 / distances, axis=0)
    assert kernel().restricting_distances(X, centres, 1e-5).tobytes() == harmonic.tobytes()


def test_compiled_outlier_scan_is_the_python_one():
    from coconcepts.concepts.rgng.mdl import _outlier_scan

    rng = np.random.default_rng(0)
    nearest = rng.choice(6, 400, p=[0.4, 0.3, 0.2, 0.0975, 0.0025, 0.0])
    nearest[:2] = [4, 5]  # two fields of one point each (phi = 1)
    counts = np.bincount(nearest, minlength=7)
    residual = rng.uniform(1.0, 60.0, 400)
    order = rng.permutation(400)
    for K in (20.0, 45.0, 90.0):
        expected = _outlier_scan(order, nearest, counts.copy(), residual, 7, K, 1.2)
        got = kernel().outlier_scan(order, nearest, counts.copy(), residual, 7, K, 1.2)
        np.testing.assert_array_equal(got[0], expected[0])
        assert (int(got[1]), int(got[2])) == expected[1:]
        assert 0 < expected[0].sum() < 400 or K != 45.0


def test_without_numba_the_numpy_loops_run(monkeypatch):
    from coconcepts.concepts.rgng import compiled as compiled_loops

    X = small_blobs(3)
    compiled = fit(X, max_nodes=4, random_state=0)
    monkeypatch.setattr(compiled_loops, "compiled_kernel", lambda: None)
    assert_same_fit_within_rounding(compiled, fit(X, max_nodes=4, random_state=0))


# --- scikit-learn's estimator checks -------------------------------------------------------

_N_CLUSTERS_ONE = (
    "RGNG starts from two prototypes, so the n_clusters=1 that this check sets cannot be met"
)


def _expected_failed_checks(estimator) -> dict[str, str]:
    return {
        name: _N_CLUSTERS_ONE
        for name in (
            "check_dont_overwrite_parameters",
            "check_methods_subset_invariance",
            "check_fit2d_1sample",
            "check_fit2d_1feature",
            "check_fit2d_predict1d",
        )
    }


@parametrize_with_checks(
    [RobustGrowingNeuralGas(max_nodes=3, random_state=0)],
    expected_failed_checks=_expected_failed_checks,
)
def test_sklearn_estimator_checks(estimator, check):
    check(estimator)


# fmt: off
RECORDED = {
    "relevance": {
        "sizes": [2, 3],
        "n_iter": 10,
        "mdl": [3732.1464589494876, 3694.3887152194256],
        "centres": [
            -0.49364966844328295, 0.6340341061861521, 0.49979813471854223, 0.6434243100534065,
            -0.7555253774780645, 0.5771732428342763, 0.9039286838081071, 0.4197552745368589,
            0.06306941072910865, 0.8013543931818654,
        ],
        "labels": "9ad416509f063a9f",
        "outliers": "e3b0c44298fc1c14",
    },
    "three_blobs": {
        "sizes": [2, 3],
        "n_iter": 10,
        "mdl": [3564.358713958692, 3179.961468835873],
        "centres": [
            -0.8747648959958816, -1.1084926775833612, -0.619726375261509, 1.0512012699697262,
            -0.8891474134983987, -1.1797316522288617, -0.03505227390912039, 1.512679849783614,
            -1.3481077261624397, 0.48648263732334046,
        ],
        "labels": "348b29e8ac4ef1b9",
        "outliers": "e3b0c44298fc1c14",
    },
    "five_blobs_outliers": {
        "sizes": [2, 3, 4, 5, 6, 7],
        "n_iter": 10,
        "mdl": [
            31900.16502846336, 31476.738511220785, 30435.12425232545,
            29006.40857521351, 29231.712339193604, 29455.189015842374,
        ],
        "centres": [
            -0.7505136843909392, 1.0166336943941061, 0.6912866895986508, -0.8648963402900988,
            -0.681063457689972, 0.8621946395486856, -0.8649074869250255, -0.9848907447805954,
            1.0810372100126335, -0.2594700650536818, -0.8868824012858035, 0.9108484552361551,
            -0.8514160392720959, -1.1496859982184104, 0.9368849333511211, -1.209962238831534,
            1.2511420234348765, 0.5311076085387636, -1.4482993797551738, 0.48996975671780396,
            -0.8845611651805189, -1.1896369105380493, 0.8665477836366828, -1.1767122297137917,
            1.386509766227673, 0.5731642964416128, -0.11130825318428983, 1.482998740675341,
            -1.450672067840533, 0.47383686888750276, -0.9294592752938263, -1.2041689396933477,
            0.8689676690469773, -1.258839259482494, 1.4325620993415704, 0.4093270204334229,
            -0.06908658475645107, 1.4691281212384215, 0.8667146445932258, 1.484045824961409,
            -1.3830456663536805, 0.4250760968912858, -0.9099752736786656, -1.1864621903387103,
            0.8849618470621744, -1.2721986702642827, 1.4782069193491596, 0.41611751584540857,
            -0.04501589398932025, 1.5337552069674252, 1.007948647905052, 1.4844109805547567,
            -1.5888085305828479, 1.8013742069648768,
        ],
        "labels": "adc87386987c8b53",
        "outliers": "479954b1985583e7",
    },
    "pruning": {
        "sizes": [2, 3, 2, 3, 3, 3, 3, 3, 4],
        "n_iter": 10,
        "mdl": [
            3564.358713958692, 3177.9521919841804, 3502.2111943644927,
            3182.6695154022095, 3569.5080616482624, 3175.7909953919425,
            3326.177790857363, 3562.47248364846, 3241.939560916429,
        ],
        "centres": [
            -0.8747648959958816, -1.1084926775833612, -0.619726375261509, 1.0512012699697262,
            -0.885542572187078, -1.1800043930115511, -0.033990712312056706, 1.5138545184905567,
            -1.3481077067642024, 0.4864826326830855, -0.06951699931938427, 1.4521112556897087,
            -1.2144846458315197, -0.11836912518433484, -0.04423668764629178, 1.5045000441435736,
            -0.9114928856471428, -1.1575542248347404, -1.3909085608291447, 0.47700084639111917,
            -0.8875687954647579, -1.2137185001014987, -1.0744762242581618, 0.7161377987986101,
            -1.1089005135139585, -0.31347306176527456, -0.9025765149506101, -1.1798009869300288,
            -1.3447645812737175, 0.444387731551621, -0.04957780612138782, 1.5097531654451122,
            -0.8976727953025886, -1.198545420604475, -0.2676756237303284, 1.338517884559892,
            -1.3542689355229403, 0.4642875364890832, -0.01678698867522601, 1.523202106673307,
            -1.2383066314717326, -0.051263267048833897, -0.7245575716843232, 0.8916282081573158,
            -0.013416731268752854, 1.5244101929185674, -0.9067663627108515, -1.176725165068401,
            -0.6964764739661209, 0.9907618813055653, -1.3850995881677444, 0.3956843379038365,
        ],
        "labels": "0fe7df2f99a10b71",
        "outliers": "e3b0c44298fc1c14",
    },
    "matlab_edges": {
        "sizes": [2, 3, 4],
        "n_iter": 10,
        "mdl": [3588.9731096991177, 3112.292934029729, 3188.2088821754396],
        "centres": [
            -0.5990329242770971, 1.0376014572042112, -0.8788430859417551, -1.1187349690493742,
            -0.023164555578014365, 1.4687419833447732, -0.8954614543302624, -1.1875975293570833,
            -1.3885252280782667, 0.47323094487000755, 0.007045185674708769, 1.4902468427676847,
            -0.9137555651993537, -1.1843756749372527, -1.4297750006162777, 0.4164866452710015,
            -0.7132828942982752, 0.978481110183599,
        ],
        "labels": "1c15dddac21fd442",
        "outliers": "e3b0c44298fc1c14",
    },
    "three_d": {
        "sizes": [2, 3, 4],
        "n_iter": 10,
        "mdl": [4262.598027723443, 4086.1580042763567, 4075.1054993213584],
        "centres": [
            -0.01427809735781823, 0.5575746231136965, 0.5158597008952468, 0.9971902710710275,
            0.9292604088071605, 0.02905001697929479, 0.01353928819636981, 1.0180731192588108,
            0.9562959042113142, 0.9753278174735198, 0.9465776438883862, -0.006250203978809362,
            0.016759972349241994, 0.06684148397803195, -0.007990069636025712, -0.01826380846525926,
            1.0443341508448836, 1.0197628490591406, 1.036834398706963, 0.9710025331790766,
            -0.033188886298413586, -0.055082961817451384, 0.003420588732979376, -0.01486707056732539,
            0.27188156278602493, 0.6145941352523117, 0.2767457108888776,
        ],
        "labels": "b0572f7459185c8b",
        "outliers": "1023cd53096fa66c",
    },
    "one_d": {
        "sizes": [2, 3],
        "n_iter": 10,
        "mdl": [1705.6073743512977, 1650.9738015629598],
        "centres": [
            -1.2001985218882936, -0.0666294928724811, -1.4741285289614612, -0.026138917425890303,
            -0.8530177241638288,
        ],
        "labels": "454b7f39fade5420",
        "outliers": "a113ba8d5f4d405c",
    },
}
# fmt: on


def test_first_occurrences_are_those_np_unique_gives():
    # Hashed as complex numbers for two columns (relevance's points), np.unique's otherwise: the
    # first position of every distinct row, in order, 0.0 and -0.0 one number.
    from coconcepts.concepts.rgng.estimator import first_occurrences

    rng = np.random.default_rng(0)
    for columns in (1, 2, 3):
        for _ in range(50):
            n = int(rng.integers(1, 60))
            X = rng.integers(-2, 3, size=(n, columns)).astype(float) * rng.choice([1.0, -1.0], size=(n, columns))
            expected = np.sort(np.unique(X, axis=0, return_index=True)[1])
            assert first_occurrences(X).tolist() == expected.tolist()
    X = rng.normal(size=(5000, 2))
    X[::3] = X[0]
    assert first_occurrences(X).tolist() == np.sort(np.unique(X, axis=0, return_index=True)[1]).tolist()
