"""The dual Ledoit-Wolf pieces against hand-worked answers, dense numpy and scikit-learn."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose
from sklearn.covariance import ledoit_wolf_shrinkage
from sklearn.discriminant_analysis import LinearDiscriminantAnalysis
from sklearn.preprocessing import StandardScaler

from coconcepts.concepts.shrunk_covariance import (
    DiagonalPlusLowRank,
    class_scaling,
    ledoit_wolf_shrinkage_from_gram,
    pooled_shrunk_covariance,
)
from coconcepts.errors import DataError


def _classes(n_per_class, n_features, seed=0):
    """Gaussian classes on features of very different scales and offsets, feature 1 constant."""
    rng = np.random.default_rng(seed)
    y = np.repeat(np.arange(len(n_per_class)), n_per_class)
    X = rng.normal(size=(len(y), n_features)) * rng.uniform(0.1, 10, n_features) + rng.normal(0, 50, n_features)
    X[:, 0] += 3.0 * y
    X[:, 1] = 7.0
    order = rng.permutation(len(y))
    return X[order], y[order]


# Known answers, worked by hand.


def test_shrinkage_of_the_hand_worked_block():
    # Rows (1, 0), (-1, 0), (1, 2), (-1, -2): mu = 3/2, beta = 3/4, delta = 5/4 (see the docstring).
    X = np.array([[1.0, 0.0], [-1.0, 0.0], [1.0, 2.0], [-1.0, -2.0]])
    assert ledoit_wolf_shrinkage_from_gram(X @ X.T, 2) == pytest.approx(3 / 5, rel=1e-15)


def test_shrinkage_is_one_when_the_sample_covariance_is_diagonal_and_beta_exceeds_delta():
    # Rows (1, 1), (-1, 1), (0, -2): cov = diag(2/3, 2), mu = 4/3, so delta = ((2/3)^2 * 2) / 2
    # = 4/9; sum(diag(G)^2) / n = 24 / 3 = 8 and sum(G^2) / n^2 = 40 / 9, so
    # beta = (8 - 40/9) / 6 = 16/27 > 4/9: beta is clipped to delta and alpha = 1.
    X = np.array([[1.0, 1.0], [-1.0, 1.0], [0.0, -2.0]])
    assert ledoit_wolf_shrinkage_from_gram(X @ X.T, 2) == 1.0


@pytest.mark.parametrize(
    ("X", "why"),
    [
        (np.array([[1.0], [-1.0]]), "one feature: every shrinkage gives the same matrix"),
        (np.zeros((1, 4)), "one row: no spread at all"),
        (np.array([[1.0, -2.0, 3.0], [-1.0, 2.0, -3.0]]), "two rows: beta is exactly 0"),
    ],
)
def test_shrinkage_is_zero_where_scikit_learn_says_zero(X, why):
    assert ledoit_wolf_shrinkage_from_gram(X @ X.T, X.shape[1]) == 0.0, why


# Cross-checks against scikit-learn.


@pytest.mark.parametrize(("n_samples", "n_features"), [(50, 8), (30, 30), (60, 2000), (3, 500)])
def test_shrinkage_equals_scikit_learns_on_centred_blocks(n_samples, n_features):
    rng = np.random.default_rng(n_features)
    X = rng.normal(size=(n_samples, n_features)) @ np.diag(rng.uniform(0.5, 3, n_features))
    X[:, 2] = 0.0
    X -= X.mean(axis=0)
    expected = ledoit_wolf_shrinkage(X, assume_centered=True)
    assert ledoit_wolf_shrinkage_from_gram(X @ X.T, n_features) == pytest.approx(expected, rel=1e-10)


@pytest.mark.parametrize(
    ("n_per_class", "n_features"),
    [((20, 15, 25), 6), ((12, 2, 10, 9), 40), ((30, 30), 300)],
    ids=["n>p", "a class of 2", "wide"],
)
@pytest.mark.parametrize("priors", [None, "given"])
def test_pooled_covariance_and_shrinkages_equal_scikit_learns(n_per_class, n_features, priors):
    X, y = _classes(n_per_class, n_features)
    unequal = np.linspace(1, 2, len(n_per_class))
    weights = np.bincount(y) / len(y) if priors is None else unequal / unequal.sum()
    reference = LinearDiscriminantAnalysis(solver="lsqr", shrinkage="auto", priors=weights).fit(X, y)
    covariance, shrinkages = pooled_shrunk_covariance(X, y, weights)

    assert covariance.factor.shape == (n_features, len(y))
    scale = np.abs(reference.covariance_).max()
    assert_allclose(covariance.dense(), reference.covariance_, rtol=1e-10, atol=1e-12 * scale)
    for label, alpha in enumerate(shrinkages):
        standardised = StandardScaler().fit_transform(X[y == label])
        assert alpha == pytest.approx(ledoit_wolf_shrinkage(standardised), rel=1e-10, abs=1e-14)
    if 2 in n_per_class:
        assert shrinkages[list(n_per_class).index(2)] == 0.0


def test_pooled_covariance_leaves_its_inputs_unchanged():
    X, y = _classes((5, 6), 20)
    X_before, y_before = X.copy(), y.copy()
    priors = np.array([0.5, 0.5])
    pooled_shrunk_covariance(X, y, priors)
    assert_allclose(X, X_before, rtol=0, atol=0)
    assert (y == y_before).all() and (priors == 0.5).all()


# The Woodbury solve against dense numpy.


def _random_matrix(n_features, rank, seed=0, diagonal_scale=1.0):
    rng = np.random.default_rng(seed)
    return DiagonalPlusLowRank(rng.uniform(0.5, 2.0, n_features) * diagonal_scale, rng.normal(size=(n_features, rank)))


@pytest.mark.parametrize(("n_features", "rank"), [(50, 7), (120, 30), (5, 9)], ids=["woodbury", "woodbury", "direct"])
@pytest.mark.parametrize("diagonal_scale", [1.0, 1e-4])
def test_solve_equals_a_dense_solve(n_features, rank, diagonal_scale):
    sigma = _random_matrix(n_features, rank, diagonal_scale=diagonal_scale)
    dense = sigma.dense()
    B = np.random.default_rng(1).normal(size=(n_features, 3))
    solution, expected = sigma.solve(B), np.linalg.solve(dense, B)
    # Any solver's answer is off by about eps * cond(Sigma) in norm (1e-4 makes cond ~ 1e8),
    # so the comparison is normwise per column: small entries carry the rounding of large ones.
    forward_error = np.linalg.norm(solution - expected, axis=0) / np.linalg.norm(expected, axis=0)
    assert (forward_error < 1e-14 * np.linalg.cond(dense)).all()
    # Backward error: the residual is that of a matrix within rounding of Sigma.
    residual = np.linalg.norm(dense @ solution - B, axis=0) / np.linalg.norm(dense, 2)
    residual /= np.linalg.norm(solution, axis=0)
    assert (residual < 1e-14).all()
    assert_allclose(sigma.solve(B[:, 0]), solution[:, 0], rtol=1e-12, atol=1e-12 * np.abs(solution).max())
    assert_allclose(sigma.matvec(B), dense @ B, rtol=1e-12)


def test_quadratic_form_equals_the_dense_one():
    sigma = _random_matrix(60, 8)
    X = np.random.default_rng(2).normal(size=(4, 60))
    expected = np.einsum("ij,ij->i", X, np.linalg.solve(sigma.dense(), X.T).T)
    assert_allclose(sigma.quadratic_form(X), expected, rtol=1e-12)
    assert (sigma.quadratic_form(X) > 0).all()


def test_a_singular_matrix_and_mismatched_shapes_raise_data_error():
    with pytest.raises(DataError, match="singular"):
        DiagonalPlusLowRank(np.r_[np.zeros(5), np.ones(5)], np.ones((10, 2))).solve(np.ones(10))
    # No diagonal at all: the least-squares answer of minimum norm, as numpy's lstsq gives it.
    factor = np.random.default_rng(0).normal(size=(10, 3))
    b = np.random.default_rng(1).normal(size=10)
    expected = np.linalg.lstsq(factor @ factor.T, b, rcond=None)[0]
    assert_allclose(DiagonalPlusLowRank(np.zeros(10), factor).solve(b), expected, rtol=1e-8, atol=1e-10)
    with pytest.raises(DataError, match="shape"):
        DiagonalPlusLowRank(np.ones(10), np.ones((9, 2)))


@pytest.mark.parametrize("n_rows", [1, 2, 5, 40])
def test_class_scaling_is_standard_scalers_to_the_last_bit(n_rows):
    """Issue 27: the covariance of a loaded model is derived without scikit-learn, and so must its scaling be."""
    rng = np.random.default_rng(n_rows)
    rows = rng.normal(size=(n_rows, 6)) * np.array([1e-9, 1.0, 1e6, 1.0, 1.0, 3.0]) + np.array([0, 0, 0, 1e8, 5, -2])
    rows[:, 4] = 5.0  # constant
    rows[:, 5] = 1e12 + rng.normal(size=n_rows) * 1e-6  # constant within rounding
    mean, scale = class_scaling(rows)
    scaler = StandardScaler().fit(rows)
    assert mean.tobytes() == scaler.mean_.tobytes()
    assert scale.tobytes() == scaler.scale_.tobytes()
