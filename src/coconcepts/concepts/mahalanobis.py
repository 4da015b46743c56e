"""The Mahalanobis distance over each category's relevant features, under shrinkage LDA's covariance.

``distance="mahalanobis"`` of :class:`~coconcepts.concepts.prototype.PrototypeClassifier`:

    d_l = sqrt( (1 / |R_l|) (x - mu_l)_R^T Sigma_RR^-1 (x - mu_l)_R ),

with R_l the relevant features of category l and Sigma the pooled Ledoit-Wolf within-class
covariance of the (standardised) learning rows, weighted by the classes' shares of them: the
covariance of scikit-learn's ``LinearDiscriminantAnalysis(solver="lsqr", shrinkage="auto")``
(:func:`~coconcepts.concepts.shrunk_covariance.pooled_shrunk_covariance`). ``Sigma_RR`` is its
principal submatrix on R_l, a diagonal plus a rank-n term like Sigma itself, so it is solved
by the Woodbury identity on the factor's rows in R_l, O(|R_l| n^2), never as a p x p matrix.

Why: the diagonal distances count every relevant feature as independent evidence, and on
CY101 the relevant features come in blocks of near-copies (``docs/beyond_the_paper.md``,
issue 19); the pooled covariance whitens the blocks first. Over all features (every R_l all
features) and with equal class shares the nearest prototype is LDA's decision.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from ..errors import ParameterError
from ..parallel import one_thread
from .distance import BLOCK_BYTES
from .shrunk_covariance import DiagonalPlusLowRank, pooled_shrunk_covariance

__all__ = ["RelevantMahalanobis", "learning_covariance", "refuse_online"]

#: The differences one solve takes at most, in bytes (32 MiB; a few copies are held at once).
SOLVE_BLOCK_BYTES = 32 * BLOCK_BYTES


def refuse_online(distance: str, method: str) -> None:
    """Refuse learning without the learning rows for ``distance="mahalanobis"``, saying why.

    ``partial_fit`` keeps the rows and learns online (the covariance's low-rank factor grows
    with them); what is refused is learning from class statistics alone.

    Raises
    ------
    ParameterError
        If ``distance`` is ``"mahalanobis"``: the pooled Ledoit-Wolf covariance cannot be had
        from each category's counts, means and sums of squares (its shrinkage weights and
        low-rank factor are of the rows themselves).

    Examples
    --------
    >>> refuse_online("diagonal", "partial_fit")
    """
    if distance == "mahalanobis":
        raise ParameterError(
            f"distance='mahalanobis' cannot learn with {method}: its pooled Ledoit-Wolf covariance is "
            "computed from the learning rows themselves, not from each category's counts, means and "
            "variances; give the rows, or choose another distance"
        )


def learning_covariance(rows: np.ndarray, codes: np.ndarray, n_classes: int) -> DiagonalPlusLowRank:
    """Shrinkage LDA's pooled covariance of the learning rows, with the classes' shares as priors.

    Parameters
    ----------
    rows : ndarray of shape (n_objects, n_features)
        The standardised learning rows.
    codes : ndarray of int of shape (n_objects,)
        The class of each row, in ``range(n_classes)``; every class has a row.
    n_classes : int

    Returns
    -------
    DiagonalPlusLowRank
        ``Delta + U U^T``, ``U`` of shape (n_features, n_objects).
    """
    counts = np.bincount(codes, minlength=n_classes)
    covariance, _ = pooled_shrunk_covariance(rows, codes, counts[counts > 0] / len(codes))
    return covariance


@dataclass(frozen=True, eq=False)
class RelevantMahalanobis:
    """The Mahalanobis distance of every category over its relevant features (see the module).

    Parameters
    ----------
    covariance : DiagonalPlusLowRank
        The pooled covariance, p x p in dual form.
    relevant : ndarray of bool of shape (n_categories, n_features)
        The features each category's distance sums over.

    Examples
    --------
    Worked by hand: with the identity as covariance (no low-rank part) the distance is the
    root mean square over R_l; x = (1, 2, 3) from 0 over the first two features is
    sqrt((1 + 4) / 2).

    >>> identity = DiagonalPlusLowRank(np.ones(3), np.zeros((3, 1)))
    >>> distance = RelevantMahalanobis(identity, np.array([[True, True, False]]))
    >>> round(float(distance.distances(np.array([[1.0, 2.0, 3.0]]), np.zeros((1, 3)))[0, 0] ** 2), 12)
    2.5
    """

    covariance: DiagonalPlusLowRank
    relevant: np.ndarray

    @cached_property
    def parts(self) -> tuple[DiagonalPlusLowRank, ...]:
        """``Sigma_RR`` of every category, each keeping its Woodbury factors once computed.

        Categories with the same relevant features share one (the same object): the nouns of
        ``relevance="decision"`` at coverage 1 all sum over the same features, and each
        submatrix's factors cost O(|R_l| n^2) to compute.
        """
        shared: dict[bytes, DiagonalPlusLowRank] = {}
        parts = []
        for mask in self.relevant:
            key = np.packbits(mask).tobytes()
            if key not in shared:
                shared[key] = DiagonalPlusLowRank(self.covariance.diagonal[mask], self.covariance.factor[mask])
            parts.append(shared[key])
        return tuple(parts)

    @cached_property
    def _groups(self) -> tuple[tuple[DiagonalPlusLowRank, np.ndarray, np.ndarray], ...]:
        """(submatrix, its categories, their relevant features) for each distinct set of features."""
        order: dict[int, list[int]] = {}
        for category, part in enumerate(self.parts):
            order.setdefault(id(part), []).append(category)
        return tuple(
            (self.parts[members[0]], np.array(members), self.relevant[members[0]]) for members in order.values()
        )

    def distances(self, X: np.ndarray, means: np.ndarray) -> np.ndarray:
        """d_l of every object and category.

        Parameters
        ----------
        X : ndarray of shape (n_objects, n_features)
            Standardised as the learning rows were.
        means : ndarray of shape (n_categories, n_features)
            The prototypes' means mu_l.

        Returns
        -------
        ndarray of shape (n_objects, n_categories)
        """
        X = np.asarray(X, dtype=np.float64)
        out = np.empty((X.shape[0], len(self.relevant)))
        sizes = self.relevant.sum(axis=1)
        # One BLAS thread, as in every fit (parameters.fit_context): numpy's products and
        # scipy's Cholesky solves run on two OpenBLAS libraries, and each one's idle threads
        # spin while the other's work (on 2 cores a 35 x 35 solve of 40 columns took 14 ms so,
        # 0.09 ms on one thread).
        with one_thread():
            self._fill(X, means, sizes, out)
        return out

    def _fill(self, X: np.ndarray, means: np.ndarray, sizes: np.ndarray, out: np.ndarray) -> None:
        for part, categories, mask in self._groups:
            # The categories that share their features share one solve, over every
            # (object, category) difference at once; a block of objects at a time, since the
            # solve holds copies of the differences. The block is larger than the diagonal
            # distances' because each solve has a fixed cost of O(|R_l| n) per column block:
            # with every noun over every feature of CY101 (20 nouns, 4,000 features) a block of
            # one object per solve took 10 ms a solve, 1 s of a 2.9 s weight search of one grouping.
            width = len(categories) * max(1, int(mask.sum()))
            rows = max(1, SOLVE_BLOCK_BYTES // (8 * width))
            centred = means[np.ix_(categories, mask)]
            for start in range(0, X.shape[0], rows):
                block = X[start : start + rows][:, mask]
                differences = (block[:, np.newaxis, :] - centred[np.newaxis, :, :]).reshape(-1, centred.shape[1])
                squared = part.quadratic_form(differences).reshape(len(block), len(categories)) / sizes[categories]
                # A positive definite form is never negative; rounding can make it -1e-17.
                out[start : start + rows, categories] = np.sqrt(np.maximum(squared, 0.0))
