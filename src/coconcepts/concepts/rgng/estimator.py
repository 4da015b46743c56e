"""Robust Growing Neural Gas (Qin and Suganthan, Neural Networks 17:1135-1148, 2004).

GNG run as a sequence of growth stages, each with a fixed number of prototypes trained for
``max_iter`` epochs, with three robust changes to the update: a per-prototype restricting
distance caps how far one input can pull a prototype (Eqs. 6-8), learning rates shrink with a
prototype's age (Eq. 9), and the winner's topological neighbours are pushed away from it
(Eq. 10). Every stage is scored by its description length (Eqs. 11-13, in ``mdl``); the
prototype set of smallest MDL is the result. ``shared/design/RGNG.md`` gives the details and
where the authors' Matlab release differs from the paper (this module follows the paper).
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np
from sklearn.base import BaseEstimator, ClusterMixin
from sklearn.utils.validation import check_is_fitted, validate_data

from ...errors import ClusteringError
from ...seeds import seed_sequence
from ..constraints import ValidatedParams
from ..parameters import fit_context
from .mdl import description_length, pairwise_distances
from .network import GrowingNetwork, StageSettings, train_stage
from .params import RGNG_CONSTRAINTS

__all__ = ["RobustGrowingNeuralGas", "compile_loops", "first_occurrences"]

_STAGE_PARAMETERS = (
    "max_iter",
    "eb_initial",
    "eb_final",
    "en_initial",
    "en_final",
    "max_edge_age",
    "beta",
    "sigma_r",
    "epsilon",
    "stop_tol",
    "prune_edges",
)


class RobustGrowingNeuralGas(ValidatedParams, ClusterMixin, BaseEstimator):
    """Robust Growing Neural Gas clustering, as in Qin and Suganthan (2004).

    The network starts with two prototypes (distinct data points chosen at random) and grows
    by one prototype per stage, inserted near the prototype of largest robust accumulated
    error (Eq. 14), until it has ``max_nodes``. Each stage is trained for ``max_iter`` epochs
    of the robust update (Eqs. 6-10) and scored by its description length (Eqs. 11-13). The
    fitted clustering is the stage of smallest MDL, or the stage with ``n_clusters``
    prototypes if that is given.

    ``sigma_r`` and ``eta`` are absolute lengths, so the data should be O(1) in scale (for
    example each feature mapped to [-1, 1] or z-scored).

    Parameters
    ----------
    max_nodes : int, default=10
        Largest number of prototypes (``pre_numnode`` of the paper); also the denominator of
        the learning-rate decay of Eq. 9. Raised to ``n_clusters`` if that is larger.
    n_clusters : int or None, default=None
        If given, return the stage with exactly this many prototypes instead of the MDL
        optimum. ``max_nodes=n_clusters`` is the paper's recipe for a fixed number.
    max_iter : int, default=10
        Epochs (passes over all inputs, in random order) per growth stage.
    eb_initial, eb_final : float, default=0.1, 0.01
        Learning rate of the winner for a new prototype and after ``max_nodes`` insertions.
    en_initial, en_final : float, default=0.005, 0.0005
        Learning rate of the winner's neighbours, likewise.
    max_edge_age : int, default=100
        Edges older than this are removed (``a_max``).
    beta : float, default=2.0
        Multiplier of the repulsion of the winner's neighbours (Eq. 10).
    sigma_r : float, default=0.1
        Distance scale over which the repulsion fades, exp(-d / sigma_r).
    kappa : float, default=1.2
        Weight of the residual bits against the model bits in the MDL.
    eta : float, default=5e-6
        Data resolution of the MDL's bit counts.
    epsilon : float, default=1e-5
        Added to every distance.
    stop_tol : float, default=1e-5
        A stage ends early once the mean prototype displacement over one epoch is at most this.
    prune_edges : bool, default=True
        Remove old edges, and prototypes left without edges, during training (the paper). If
        False, keep every edge and rebuild the edges by competitive Hebbian learning after
        each stage (the authors' Matlab code).
    random_state : int, numpy.random.Generator or None, default=None
        Seeds the one generator that picks the initial prototypes and orders every epoch.

    Attributes
    ----------
    cluster_centers_ : ndarray of shape (n_clusters_, n_features)
        Prototypes of the chosen stage.
    labels_ : ndarray of shape (n_samples,)
        Index of the nearest centre of each training point.
    n_clusters_ : int
        Number of prototypes of the chosen stage.
    outliers_ : ndarray of shape (n_samples,), dtype bool
        Training points that the chosen stage's MDL outlier test codes as outliers.
    mdl_ : ndarray of shape (n_stages,)
        Description length (bits) of every growth stage.
    stage_sizes_ : ndarray of shape (n_stages,)
        Number of prototypes of every stage (``mdl_[i]`` belongs to ``stage_sizes_[i]``).
    stage_centers_ : list of ndarray
        Prototypes of every stage.
    n_iter_ : int
        Epochs run by the chosen stage (fewer than ``max_iter`` if it stopped early).
    n_features_in_ : int
        Number of features seen in ``fit``.

    Notes
    -----
    Choices where the paper is silent (RGNG.md lists the rest): every prototype counts in
    the MDL's model cost, an idle one (empty receptive field) too, until the outlier test
    frees it; the outlier test's typicality order ignores empty fields; an insertion whose
    prototype q has no neighbour goes towards the prototype of second largest error; and the
    growth stops after ``4 * max_nodes`` stages even if pruning keeps shrinking the network.
    The fit needs at least ``n_clusters`` (else ``max_nodes``) distinct points.

    The per-input loops run compiled by numba (``kernel``), about 100 times faster than
    in NumPy and with the same results within rounding (the compiled loop takes the C
    library's exponential, NumPy its own). The first fit of a process imports numba and loads
    them from numba's on-disk cache (a fraction of a second); the very first one compiles
    them (a few seconds).

    References
    ----------
    A. K. Qin and P. N. Suganthan, "Robust growing neural gas algorithm with application in
    cluster analysis", Neural Networks 17(8-9):1135-1148, 2004.

    Examples
    --------
    >>> import numpy as np
    >>> from coconcepts.concepts.rgng import RobustGrowingNeuralGas
    >>> rng = np.random.default_rng(0)
    >>> X = np.vstack([rng.normal(m, 0.1, size=(40, 2)) for m in ([0, 0], [2, 2], [0, 2])])
    >>> rgng = RobustGrowingNeuralGas(max_nodes=5, random_state=0).fit(X)
    >>> int(rgng.n_clusters_)
    3
    >>> rgng.predict([[2.1, 1.9]]).shape
    (1,)
    """

    _parameter_constraints: ClassVar[dict] = RGNG_CONSTRAINTS

    # The per-input loops run compiled by numba (``kernel``); False runs the NumPy loops
    # they are checked against (tests only; the results agree within rounding, about 100x
    # slower).
    _compiled_loops: bool = True

    def __init__(
        self,
        *,
        max_nodes: int = 10,
        n_clusters: int | None = None,
        max_iter: int = 10,
        eb_initial: float = 0.1,
        eb_final: float = 0.01,
        en_initial: float = 0.005,
        en_final: float = 0.0005,
        max_edge_age: int = 100,
        beta: float = 2.0,
        sigma_r: float = 0.1,
        kappa: float = 1.2,
        eta: float = 5e-6,
        epsilon: float = 1e-5,
        stop_tol: float = 1e-5,
        prune_edges: bool = True,
        random_state: int | np.random.Generator | None = None,
    ) -> None:
        self.max_nodes = max_nodes
        self.n_clusters = n_clusters
        self.max_iter = max_iter
        self.eb_initial = eb_initial
        self.eb_final = eb_final
        self.en_initial = en_initial
        self.en_final = en_final
        self.max_edge_age = max_edge_age
        self.beta = beta
        self.sigma_r = sigma_r
        self.kappa = kappa
        self.eta = eta
        self.epsilon = epsilon
        self.stop_tol = stop_tol
        self.prune_edges = prune_edges
        self.random_state = random_state

    @fit_context
    def fit(self, X, y=None) -> RobustGrowingNeuralGas:
        """Grow the network stage by stage and keep the stage of smallest MDL.

        Parameters
        ----------
        X : array-like of shape (n_samples, n_features)
            Finite points, O(1) in scale.
        y : None
            Ignored.

        Returns
        -------
        self

        Raises
        ------
        ClusteringError
            If X holds non-finite values, or fewer distinct points than the prototypes
            needed (``n_clusters``, else ``max_nodes``).
        """
        X = validate_data(self, X, dtype=np.float64, ensure_all_finite=False)
        _check_finite(X)
        max_nodes = max(self.max_nodes, self.n_clusters or 0)
        needed = self.n_clusters if self.n_clusters is not None else max_nodes
        distinct = first_occurrences(X)
        if len(X) == 1:
            raise ClusteringError("n_samples=1: RGNG needs at least 2 distinct points")
        if len(distinct) == 1:
            raise ClusteringError(f"all {len(X)} points are identical; there is nothing to cluster")
        if len(distinct) < needed:
            raise ClusteringError(
                f"{len(distinct)} distinct points cannot feed {needed} prototypes; "
                "lower max_nodes (or n_clusters) or give more points"
            )

        rng = self.random_state
        if not isinstance(rng, np.random.Generator):
            rng = np.random.default_rng(seed_sequence(rng))  # the same stream as default_rng(int)
        network = GrowingNetwork(X[distinct[rng.choice(len(distinct), 2, replace=False)]])
        settings = StageSettings(
            max_nodes=max_nodes,
            **{name: getattr(self, name) for name in _STAGE_PARAMETERS},
        )
        sizes, centres, mdls, outlier_masks, epochs = [], [], [], [], []
        # Prototypes left without edges are removed, so a stage can shrink; the cap only
        # guards against a network that keeps losing what it gains.
        for _ in range(4 * max_nodes):
            epochs.append(train_stage(network, X, rng, settings, compiled=self._compiled_loops))
            if not self.prune_edges:
                network.rebuild_edges(X, self.epsilon)
            mdl, outliers = description_length(
                X, network.W, kappa=self.kappa, eta=self.eta, epsilon=self.epsilon, compiled=self._compiled_loops
            )
            sizes.append(len(network.W))
            centres.append(network.W.copy())
            mdls.append(mdl)
            outlier_masks.append(outliers)
            if len(network.W) >= max_nodes:
                break
            network.insert(X, self.epsilon)

        mdls, sizes = np.asarray(mdls), np.asarray(sizes, dtype=np.int64)
        chosen = self._choose_stage(mdls, sizes)
        self.mdl_ = mdls
        self.stage_sizes_ = sizes
        self.stage_centers_ = centres
        self.cluster_centers_ = centres[chosen]
        self.n_clusters_ = len(self.cluster_centers_)
        self.outliers_ = outlier_masks[chosen]
        self.n_iter_ = epochs[chosen]
        self.labels_ = self._nearest(X)
        return self

    def predict(self, X) -> np.ndarray:
        """Index of the nearest centre of every point (the lowest index on a tie).

        Parameters
        ----------
        X : array-like of shape (n_samples, n_features)

        Returns
        -------
        ndarray of shape (n_samples,)
        """
        check_is_fitted(self)
        X = validate_data(self, X, dtype=np.float64, ensure_all_finite=False, reset=False)
        _check_finite(X)
        return self._nearest(X)

    def _nearest(self, X: np.ndarray) -> np.ndarray:
        return np.argmin(pairwise_distances(X, self.cluster_centers_, 0.0), axis=1)

    def _choose_stage(self, mdls: np.ndarray, sizes: np.ndarray) -> int:
        # np.argmin returns the first minimum, so a tie keeps the stage with fewer prototypes.
        if self.n_clusters is None:
            return int(np.argmin(mdls))
        # A stage can shrink (prototypes without edges are removed), so the size asked for
        # may recur; of those stages keep the one of smallest MDL.
        candidates = np.flatnonzero(sizes == self.n_clusters)
        if candidates.size == 0:
            raise ClusteringError(
                f"the network never reached {self.n_clusters} prototypes "
                f"(stage sizes {sizes.tolist()})"
            )
        return int(candidates[np.argmin(mdls[candidates])])


def first_occurrences(X: np.ndarray) -> np.ndarray:
    """The positions of the rows of finite ``X`` not seen above them, in order (rows equal as
    numbers: 0.0 and -0.0 alike).

    What ``np.sort(np.unique(X, axis=0, return_index=True)[1])`` gives; for the (mean, spread)
    points that relevance clusters, by hashing each point as one complex number instead of
    sorting them (10-15x faster: the sorts took 0.4 s of a ``paper`` fit on CY101).

    Examples
    --------
    >>> first_occurrences(np.array([[1.0, 2.0], [0.0, 1.0], [1.0, 2.0], [-0.0, 1.0], [3.0, 1.0]])).tolist()
    [0, 1, 4]
    """
    if X.ndim != 2 or X.shape[1] != 2:
        return np.sort(np.unique(X, axis=0, return_index=True)[1])
    import pandas as pd

    points = np.empty(len(X), dtype=complex)
    points.real, points.imag = X[:, 0] + 0.0, X[:, 1] + 0.0  # + 0.0: -0.0 becomes 0.0
    return np.flatnonzero(~pd.Series(points).duplicated().to_numpy())


def _check_finite(X: np.ndarray) -> None:
    if not np.isfinite(X).all():
        raise ClusteringError("X contains NaN or infinity; RGNG needs finite values")


def compile_loops() -> None:
    """Compile RGNG's loops (or load them from numba's cache) by clustering a few points.

    Every loop is compiled for the argument types a fit gives it, so that later fits, in this
    process or in a worker, find them compiled or cached.
    """
    from .compiled import compiled_kernel

    if compiled_kernel() is None:
        return
    rng = np.random.default_rng(0)
    points = np.concatenate([rng.normal(-1, 0.1, (20, 1)), rng.normal(1, 0.1, (20, 1)), [[4.0]]])
    RobustGrowingNeuralGas(max_nodes=3, max_iter=2, random_state=0).fit(points)
