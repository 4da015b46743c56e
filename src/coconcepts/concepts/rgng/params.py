"""The parameters of :class:`~coconcepts.concepts.rgng.estimator.RobustGrowingNeuralGas`, as one table.

Apart from the estimator so that checking a model file's ``relevance_params``
(:mod:`coconcepts.concepts.state_checks`) imports no scikit-learn.
"""

from __future__ import annotations

from ..constraints import RANDOM_STATE, Integral, Interval, Real

__all__ = ["RGNG_CONSTRAINTS"]

#: The ``_parameter_constraints`` of the clusterer.
RGNG_CONSTRAINTS: dict[str, list] = {
    "max_nodes": [Interval(Integral, 2, None, closed="left")],
    "n_clusters": [Interval(Integral, 2, None, closed="left"), None],
    "max_iter": [Interval(Integral, 1, None, closed="left")],
    "eb_initial": [Interval(Real, 0, 1, closed="right")],
    "eb_final": [Interval(Real, 0, 1, closed="right")],
    "en_initial": [Interval(Real, 0, 1, closed="right")],
    "en_final": [Interval(Real, 0, 1, closed="right")],
    "max_edge_age": [Interval(Integral, 1, None, closed="left")],
    "beta": [Interval(Real, 0, None, closed="left")],
    "sigma_r": [Interval(Real, 0, None, closed="neither")],
    "kappa": [Interval(Real, 0, None, closed="neither")],
    "eta": [Interval(Real, 0, None, closed="neither")],
    "epsilon": [Interval(Real, 0, None, closed="neither")],
    "stop_tol": [Interval(Real, 0, None, closed="left")],
    "prune_edges": ["boolean"],
    "random_state": RANDOM_STATE,
}
