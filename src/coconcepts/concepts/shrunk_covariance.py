"""Ledoit-Wolf shrunk covariances kept as a diagonal plus a low-rank term, never as a p x p matrix.

scikit-learn's ``LinearDiscriminantAnalysis(solver="lsqr", shrinkage="auto")`` standardises
each class by its own per-feature scale, shrinks its covariance towards ``mu_k * I`` with the
Ledoit-Wolf weight ``alpha_k``, rescales it back and averages the classes with their priors
(``_cov`` and ``_class_cov`` in ``sklearn/discriminant_analysis.py``). Written out, that pooled
covariance is

    Sigma = sum_k pi_k [(1 - alpha_k) / n_k Xc_k^T Xc_k + alpha_k mu_k diag(s_k^2)]
          = Delta + U U^T,

a diagonal ``Delta`` plus a term of rank at most n (``Xc_k`` the centred rows of class k,
``s_k`` its feature scales). With n objects and p >> n features everything below costs
O(n^2 p): the Ledoit-Wolf weight comes from each class's n_k x n_k Gram matrix, and
``Sigma^-1 B`` from the Woodbury identity with an r x r Cholesky factor.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..errors import DataError

__all__ = ["DiagonalPlusLowRank", "class_scaling", "ledoit_wolf_shrinkage_from_gram", "pooled_shrunk_covariance"]


def class_scaling(rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The mean and scale scikit-learn's ``StandardScaler().fit(rows)`` computes, bit for bit, in numpy.

    Its corrected two-pass variance (Chan, Golub and LeVeque), and scale 1 for a feature whose
    variance is within the pass's rounding error of zero (``_is_constant_feature``), so that a
    model file's Mahalanobis covariance is derived on loading without importing scikit-learn
    (``tests/concepts/test_shrunk_covariance.py`` holds the two equal).

    Examples
    --------
    >>> mean, scale = class_scaling(np.array([[1.0, 5.0], [3.0, 5.0]]))
    >>> mean.tolist(), scale.tolist()
    ([2.0, 5.0], [1.0, 1.0])
    """
    rows = np.asarray(rows, dtype=np.float64)
    n = float(rows.shape[0])
    total = rows.sum(axis=0)
    mean = total / n
    deviations = rows - total / n
    correction = deviations.sum(axis=0)
    deviations **= 2
    variance = (deviations.sum(axis=0) - correction**2 / n) / n
    eps = np.finfo(np.float64).eps
    constant = variance <= n * eps * variance + (n * mean * eps) ** 2
    scale = np.sqrt(variance)
    scale[constant] = 1.0
    return mean, scale


def ledoit_wolf_shrinkage_from_gram(gram: np.ndarray, n_features: int) -> float:
    """The Ledoit-Wolf shrinkage of a centred block, from its Gram matrix alone.

    The same number as ``sklearn.covariance.ledoit_wolf_shrinkage(X, assume_centered=True)``
    for the block ``X`` with ``gram = X @ X.T``: its two sums over p x p matrices have n x n
    forms, ``sum((X.T @ X) ** 2) = sum(gram ** 2)`` and
    ``sum((X**2).T @ X**2) = sum(diag(gram) ** 2)``.

    Parameters
    ----------
    gram : ndarray of shape (n_samples, n_samples)
        ``X @ X.T`` of a block ``X`` whose columns have mean zero.
    n_features : int
        The number of columns of ``X``.

    Returns
    -------
    float
        The weight ``alpha`` in ``(1 - alpha) * cov + alpha * mu * I``, ``mu = trace(cov) / p``;
        0 for one feature or a block with no spread, as in scikit-learn.

    Examples
    --------
    Worked by hand: the rows (1, 0), (-1, 0), (1, 2), (-1, -2) have trace(gram) = 12, so
    mu = 12 / (4 * 2) = 3/2; sum(diag(gram)^2) / n = 52 / 4 = 13 and sum(gram^2) / n^2 =
    112 / 16 = 7, so beta = (13 - 7) / (2 * 4) = 3/4 and delta = (7 - 2 * 3/2 * 3 + 2 * 9/4) / 2
    = 5/4, giving 3/4 / (5/4) = 3/5.

    >>> import numpy as np
    >>> X = np.array([[1.0, 0.0], [-1.0, 0.0], [1.0, 2.0], [-1.0, -2.0]])
    >>> float(ledoit_wolf_shrinkage_from_gram(X @ X.T, n_features=2))
    0.6
    """
    if n_features == 1:
        return 0.0
    n_samples = gram.shape[0]
    trace = np.trace(gram)
    mu = trace / (n_samples * n_features)
    sum_squared_cov = np.sum(gram**2) / n_samples**2
    sum_cov_of_squares = np.sum(np.diag(gram) ** 2)
    # The rest is sklearn's ledoit_wolf_shrinkage term by term, with its min and its zero test.
    beta = (sum_cov_of_squares / n_samples - sum_squared_cov) / (n_features * n_samples)
    delta = (sum_squared_cov - 2.0 * mu * trace / n_samples + n_features * mu**2) / n_features
    beta = min(beta, delta)
    return 0.0 if beta == 0 else float(beta / delta)


@dataclass(frozen=True, eq=False)
class DiagonalPlusLowRank:
    """The symmetric matrix ``diag(diagonal) + factor @ factor.T``, kept in that form.

    Parameters
    ----------
    diagonal : ndarray of shape (n_features,)
        Non-negative; positive wherever the Woodbury solve is used (see :meth:`solve`).
    factor : ndarray of shape (n_features, rank)
        The low-rank factor ``U``.

    Examples
    --------
    Worked by hand: diag(1, 1) + (1, 1)^T (1, 1) = [[2, 1], [1, 2]], which maps (1, 1) to
    (3, 3), so solving for (3, 3) gives (1, 1); and (1, 1) [[2, 1], [1, 2]]^-1 (1, 1)^T = 2/3.

    >>> import numpy as np
    >>> sigma = DiagonalPlusLowRank(np.array([1.0, 1.0]), np.array([[1.0], [1.0]]))
    >>> sigma.dense()
    array([[2., 1.],
           [1., 2.]])
    >>> sigma.solve(np.array([3.0, 3.0]))
    array([1., 1.])
    >>> float(sigma.quadratic_form(np.array([[1.0, 1.0]]))[0].round(12))
    0.666666666667
    """

    diagonal: np.ndarray
    factor: np.ndarray

    def __post_init__(self) -> None:
        if self.diagonal.ndim != 1 or self.factor.ndim != 2 or self.factor.shape[0] != self.diagonal.shape[0]:
            raise DataError(
                f"a diagonal of shape (p,) and a factor of shape (p, r) are needed, "
                f"not {self.diagonal.shape} and {self.factor.shape}"
            )

    def dense(self) -> np.ndarray:
        """The full p x p matrix (for small p: checks and the direct solve)."""
        return np.diag(self.diagonal) + self.factor @ self.factor.T

    @property
    def _direct(self) -> bool:
        # With at least as many columns as rows the dense matrix is no bigger than the factor.
        return self.factor.shape[1] >= self.diagonal.shape[0]

    @cached_property
    def _woodbury(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if not np.all(self.diagonal > 0):
            raise DataError(
                "the matrix is singular: its diagonal part has zeros in some places and its low-rank "
                "part cannot fill them"
            )
        root = np.sqrt(self.diagonal)
        # Sigma = R (I + W W^T) R with R = diag(root): the small matrix is then I + W^T W, whose
        # eigenvalues are >= 1, so its Cholesky factor exists and is well conditioned unless U
        # dwarfs the diagonal.
        scaled = self.factor / root[:, np.newaxis]
        small = scaled.T @ scaled
        small.flat[:: small.shape[0] + 1] += 1.0
        import scipy.linalg  # here: a model that measures no Mahalanobis distance never needs it

        cholesky = scipy.linalg.cholesky(small, lower=True)
        return root, scaled, cholesky

    def matvec(self, B: np.ndarray) -> np.ndarray:
        """``Sigma @ B`` in O(p r) per column."""
        diagonal = self.diagonal if B.ndim == 1 else self.diagonal[:, np.newaxis]
        return diagonal * B + self.factor @ (self.factor.T @ B)

    def _woodbury_solve(self, B: np.ndarray) -> np.ndarray:
        root, scaled, cholesky = self._woodbury
        root = root if B.ndim == 1 else root[:, np.newaxis]
        Y = B / root
        import scipy.linalg

        inner = scipy.linalg.cho_solve((cholesky, True), scaled.T @ Y)
        return (Y - scaled @ inner) / root

    def _minimum_norm_solve(self, B: np.ndarray) -> np.ndarray:
        """``pinv(U U^T) B`` = ``U pinv(U^T U)^2 U^T B``: the least-squares answer of minimum norm.

        For the singular case with no diagonal at all (no class shrunk), where scikit-learn's
        ``lstsq`` gives the same answer from the p x p matrix. Eigenvalues below the rounding
        level of the largest (LAPACK's rule: ``max * eps * size``) count as zero, as in ``lstsq``.
        """
        gram = self.factor.T @ self.factor
        values, vectors = np.linalg.eigh(gram)
        cut = values.max(initial=0.0) * np.finfo(float).eps * max(gram.shape[0], self.factor.shape[0])
        inverse_square = np.where(values > cut, 1.0 / np.where(values > cut, values, 1.0) ** 2, 0.0)
        inner = vectors @ (inverse_square[:, np.newaxis] * (vectors.T @ (self.factor.T @ B))) if B.ndim > 1 else (
            vectors @ (inverse_square * (vectors.T @ (self.factor.T @ B)))
        )
        return self.factor @ inner

    def solve(self, B: np.ndarray) -> np.ndarray:
        """``Sigma^-1 B`` by the Woodbury identity, in O(p r^2 + p r k).

        ``Sigma^-1 = R^-1 (I - W (I + W^T W)^-1 W^T) R^-1`` with ``R = diag(sqrt(diagonal))``
        and ``W = R^-1 U``; the r x r matrix ``I + W^T W`` is solved with its Cholesky factor,
        never inverted. Its condition number, ``1 + ||W||^2``, is that of ``R^-1 Sigma R^-1``
        (the same spectrum bar ones), so the answer is as accurate as a dense solve's (the
        tests compare them). When ``r >= p``
        the p x p matrix is solved directly by least squares, as scikit-learn does, which
        also gives its answer for a singular matrix.

        Parameters
        ----------
        B : ndarray of shape (n_features,) or (n_features, k)
            Right-hand sides.

        Returns
        -------
        ndarray of the shape of B

        Raises
        ------
        DataError
            If ``r < p`` and the diagonal is zero in some places but not all (singular, and no
            cheap least-squares answer). With no diagonal at all the answer is the least-squares
            one of minimum norm, as scikit-learn's (:meth:`_minimum_norm_solve`).
        """
        B = np.asarray(B, dtype=np.float64)
        if self._direct:
            import scipy.linalg

            return scipy.linalg.lstsq(self.dense(), B)[0]
        if not np.any(self.diagonal > 0):
            return self._minimum_norm_solve(B)
        return self._woodbury_solve(B)

    def quadratic_form(self, X: np.ndarray) -> np.ndarray:
        """``x^T Sigma^-1 x`` for every row x of X (a squared Mahalanobis norm), in O(p r^2 + m p r).

        Parameters
        ----------
        X : ndarray of shape (n_rows, n_features)

        Returns
        -------
        ndarray of shape (n_rows,)
        """
        X = np.asarray(X, dtype=np.float64)
        if self._direct or not np.any(self.diagonal > 0):
            return np.einsum("ij,ij->i", X, self.solve(X.T).T)
        # By the Woodbury identity with y = R^-1 x and z = W^T y:
        # x^T Sigma^-1 x = y^T y - z^T (I + W^T W)^-1 z, one product with the factor instead of
        # the solve's two (on CY101's nouns, 4,000 features by 80 objects, half the time).
        root, scaled, cholesky = self._woodbury
        Y = X.T / root[:, np.newaxis]
        Z = scaled.T @ Y
        import scipy.linalg

        inner = scipy.linalg.cho_solve((cholesky, True), Z)
        return np.einsum("ij,ij->j", Y, Y) - np.einsum("ij,ij->j", Z, inner)


def pooled_shrunk_covariance(
    X: np.ndarray, y: np.ndarray, priors: np.ndarray
) -> tuple[DiagonalPlusLowRank, np.ndarray]:
    """The prior-weighted within-class Ledoit-Wolf covariance of scikit-learn's LDA, in dual form.

    Equal, up to rounding, to ``sklearn.discriminant_analysis._class_cov(X, y, priors,
    shrinkage="auto")``: each class is centred, standardised with its own ``StandardScaler``
    (a constant feature keeps scale 1), Ledoit-Wolf shrunk with its own weight ``alpha_k`` and
    ``mu_k = trace / p``, rescaled back, and weighted by its prior.

    Parameters
    ----------
    X : ndarray of shape (n_samples, n_features)
    y : ndarray of shape (n_samples,)
        Class labels; classes are taken in the order of ``numpy.unique(y)``.
    priors : ndarray of shape (n_classes,)
        One weight per class, in that order.

    Returns
    -------
    covariance : DiagonalPlusLowRank
        ``Delta + U U^T`` with ``U`` of shape (n_features, n_samples).
    shrinkages : ndarray of shape (n_classes,)
        ``alpha_k`` of each class.

    Examples
    --------
    Worked by hand: class "a" is the four rows of the example of
    :func:`ledoit_wolf_shrinkage_from_gram`; standardised (scales 1 and sqrt(2)) they are
    (1, 0), (-1, 0), (1, sqrt 2), (-1, -sqrt 2), whose Gram matrix has trace 8, so mu = 1,
    sum(diag^2) / n = 20 / 4 = 5 and sum(gram^2) / n^2 = 48 / 16 = 3: beta = (5 - 3) / 8 = 1/4,
    delta = (3 - 4 + 2) / 2 = 1/2 and alpha = 1/2. The single row of class "b" has no spread
    and is not shrunk. The diagonal is then 0.8 * 1/2 * mu * scale^2 = (0.4, 0.8).

    >>> import numpy as np
    >>> X = np.array([[1.0, 0.0], [-1.0, 0.0], [1.0, 2.0], [-1.0, -2.0], [5.0, 5.0]])
    >>> y = np.array(["a", "a", "a", "a", "b"])
    >>> covariance, shrinkages = pooled_shrunk_covariance(X, y, np.array([0.8, 0.2]))
    >>> shrinkages
    array([0.5, 0. ])
    >>> covariance.diagonal
    array([0.4, 0.8])
    """
    X = np.asarray(X, dtype=np.float64)
    y = np.asarray(y)
    classes = np.unique(y)
    n_features = X.shape[1]
    diagonal = np.zeros(n_features)
    factor_rows = np.empty_like(X)
    shrinkages = np.empty(len(classes))
    start = 0
    for index, label in enumerate(classes):
        rows = X[y == label]
        n_rows = rows.shape[0]
        # scikit-learn's scaler's numbers, so that near-constant features get exactly its scale of 1.
        mean, scale = class_scaling(rows)
        standardised = (rows - mean) / scale
        # ledoit_wolf centres the standardised block once more; so does this, for the same bits.
        standardised -= standardised.mean(axis=0)
        gram = standardised @ standardised.T
        alpha = ledoit_wolf_shrinkage_from_gram(gram, n_features)
        mu = np.trace(gram) / (n_rows * n_features)
        diagonal += priors[index] * alpha * mu * scale**2
        weight = np.sqrt(priors[index] * (1.0 - alpha) / n_rows)
        factor_rows[start : start + n_rows] = weight * (standardised * scale)
        shrinkages[index] = alpha
        start += n_rows
    return DiagonalPlusLowRank(diagonal, factor_rows.T), shrinkages
