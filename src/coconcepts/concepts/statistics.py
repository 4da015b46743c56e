"""Per-category sufficient statistics (count, mean, sum of squared deviations), mergeable.

Eqs. 1 and 2 of the paper need only these, and they merge exactly (up to rounding) over
chunks, which is what lets :meth:`PrototypeClassifier.partial_fit` learn online and still give
the statistics of one ``fit`` over everything.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["CategoryStatistics", "shrunken_means"]


@dataclass(frozen=True)
class CategoryStatistics:
    """Counts, means and sums of squared deviations of every category, in raw feature units.

    Attributes
    ----------
    counts : ndarray of shape (n_categories,)
        Examples seen per category.
    means : ndarray of shape (n_categories, n_features)
        Mean per category and feature (Eq. 1); 0 for a category with no example.
    m2 : ndarray of shape (n_categories, n_features)
        Sum of squared deviations from the mean; Eq. 2's variance is ``m2 / counts``.

    Examples
    --------
    Hand-worked: values 1, 3 give mean 2 and m2 = 1 + 1 = 2 (population variance 1).

    >>> stats = CategoryStatistics.from_data(np.array([[1.0], [3.0]]), np.array([0, 0]), 1)
    >>> stats.means.tolist(), stats.m2.tolist(), stats.variances.tolist()
    ([[2.0]], [[2.0]], [[1.0]])
    """

    counts: np.ndarray
    means: np.ndarray
    m2: np.ndarray

    @classmethod
    def empty(cls, n_categories: int, n_features: int) -> CategoryStatistics:
        """No examples yet."""
        zeros = np.zeros((n_categories, n_features))
        return cls(np.zeros(n_categories), zeros, zeros.copy())

    @classmethod
    def from_data(cls, X: np.ndarray, codes: np.ndarray, n_categories: int) -> CategoryStatistics:
        """Statistics of ``X`` grouped by integer category ``codes`` in ``range(n_categories)``."""
        X = np.asarray(X, dtype=float)
        codes = np.asarray(codes, dtype=np.intp)
        counts = np.bincount(codes, minlength=n_categories).astype(float)
        from scipy import sparse  # here: reading a model file does not sum rows

        # Summing rows per category through a sparse 0/1 matrix adds them in row order, bit for
        # bit as np.add.at does, but an order of magnitude faster.
        indicator = sparse.csr_matrix(
            (np.ones(len(codes)), (codes, np.arange(len(codes)))), shape=(n_categories, len(codes))
        )
        sums = np.asarray(indicator @ X)
        means = np.divide(sums, counts[:, None], out=np.zeros_like(sums), where=counts[:, None] > 0)
        # One temporary the size of X, squared in place (the second pass keeps m2 accurate).
        deviations = means[codes]
        np.subtract(X, deviations, out=deviations)
        np.multiply(deviations, deviations, out=deviations)
        m2 = np.asarray(indicator @ deviations)
        return cls(counts, means, m2)

    def merge(self, other: CategoryStatistics) -> CategoryStatistics:
        """The statistics of both sets of examples together (Chan et al.'s pairwise update)."""
        n_a, n_b = self.counts[:, None], other.counts[:, None]
        total = n_a + n_b
        safe = np.where(total > 0, total, 1.0)
        delta = other.means - self.means
        means = self.means + delta * (n_b / safe)
        m2 = self.m2 + other.m2 + delta * delta * (n_a * n_b / safe)
        return CategoryStatistics(total[:, 0], means, m2)

    def reindexed(self, positions: np.ndarray, n_categories: int) -> CategoryStatistics:
        """These categories at ``positions`` among ``n_categories``, the others empty (a vocabulary that grew)."""
        grown = CategoryStatistics.empty(n_categories, self.means.shape[1])
        positions = np.asarray(positions, dtype=np.intp)
        grown.counts[positions], grown.means[positions], grown.m2[positions] = self.counts, self.means, self.m2
        return grown

    def standardized(self, center: np.ndarray, scale: np.ndarray) -> CategoryStatistics:
        """The statistics of ``(X - center) / scale`` (a category with no example keeps mean 0)."""
        seen = self.counts[:, None] > 0
        means = np.where(seen, (self.means - center) / scale, 0.0)
        return CategoryStatistics(self.counts.copy(), means, self.m2 / scale**2)

    def unstandardized(self, center: np.ndarray, scale: np.ndarray) -> CategoryStatistics:
        """Inverse of :meth:`standardized`: the statistics of ``X * scale + center``."""
        seen = self.counts[:, None] > 0
        means = np.where(seen, self.means * scale + center, 0.0)
        return CategoryStatistics(self.counts.copy(), means, self.m2 * scale**2)

    @property
    def variances(self) -> np.ndarray:
        """Population variance per category and feature (Eq. 2); 0 with no example."""
        n = self.counts[:, None]
        return np.divide(self.m2, n, out=np.zeros_like(self.m2), where=n > 0)

    def pooled(self) -> tuple[float, np.ndarray, np.ndarray]:
        """Count, mean and population variance of all examples of all categories together."""
        total = float(self.counts.sum())
        if total == 0:
            zeros = np.zeros(self.means.shape[1])
            return 0.0, zeros, zeros.copy()
        weights = self.counts[:, None] / total
        mean = np.sum(weights * self.means, axis=0)
        between = np.sum(self.counts[:, None] * (self.means - mean) ** 2, axis=0)
        return total, mean, (self.m2.sum(axis=0) + between) / total


def shrunken_means(
    means: np.ndarray, m2: np.ndarray, counts: np.ndarray, shrink_threshold: float
) -> np.ndarray:
    """Category means shrunk toward the overall centroid, as scikit-learn's NearestCentroid does.

    With N objects in K categories, s_i the pooled within-category standard deviation of
    feature i (sum of squared deviations over N - K) plus its median over features, and
    m_l = sqrt(1/n_l - 1/N): the deviation d_li = (mu_li - c_i) / (m_l s_i) of each mean from
    the centroid c is soft-thresholded by ``shrink_threshold`` (moved toward 0 by that much,
    and to 0 if it would cross it), and mu'_li = c_i + m_l s_i d'_li (Tibshirani et al.'s
    nearest shrunken centroid).

    Parameters
    ----------
    means, m2 : ndarray of shape (n_categories, n_features)
        Means and sums of squared deviations, in the units the distances use.
    counts : ndarray of shape (n_categories,)
        Examples per category; a category with none is left as it is.
    shrink_threshold : float
        0 leaves every mean as it is; a large value puts every mean on the centroid.

    Examples
    --------
    Two categories of two examples at -1, -1 and 1, 1 (within spread 0, so s = 0 and there is
    nothing to measure deviations by) keep their means; a spread gives shrinkage:

    >>> shrunken_means(np.array([[-1.0], [1.0]]), np.array([[0.0], [0.0]]), np.array([2.0, 2.0]), 1.0)
    array([[-1.],
           [ 1.]])
    >>> shrunken_means(np.array([[-1.0], [1.0]]), np.array([[2.0], [2.0]]), np.array([2.0, 2.0]), 0.5).round(4)
    array([[-0.2929],
           [ 0.2929]])
    """
    means = np.asarray(means, dtype=float)
    seen = np.asarray(counts, dtype=float) > 0
    n = np.asarray(counts, dtype=float)[seen]
    total, k = n.sum(), len(n)
    if not shrink_threshold or k == 0:
        return means.copy()
    centroid = (n[:, None] * means[seen]).sum(axis=0) / total
    within = np.sqrt(np.asarray(m2, dtype=float)[seen].sum(axis=0) / max(total - k, 1.0))
    spread = within + np.median(within)
    m = np.sqrt(np.maximum(1.0 / n - 1.0 / total, 0.0))[:, None]
    scale = m * spread
    with np.errstate(divide="ignore", invalid="ignore"):
        deviation = np.where(scale > 0, (means[seen] - centroid) / scale, 0.0)
    shrunk = np.sign(deviation) * np.maximum(np.abs(deviation) - shrink_threshold, 0.0)
    out = means.copy()
    # Where the scale is 0 the deviation is undefined (no spread to measure it by): keep the mean.
    out[seen] = np.where(scale > 0, centroid + scale * shrunk, means[seen])
    return out
