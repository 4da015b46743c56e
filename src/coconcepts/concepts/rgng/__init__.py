"""Robust Growing Neural Gas (Qin and Suganthan, 2004): the estimator, its network, its MDL, its loops.

:mod:`.estimator` is the scikit-learn clusterer; :mod:`.network` grows and trains the prototypes
(Eqs. 6-10, 14), :mod:`.mdl` scores a stage by its description length (Eqs. 11-13), and
:mod:`.kernel` runs the per-input loops compiled by numba (:mod:`.compiled` loads it on first use).
:mod:`.params` is the estimator's table of parameters, which a model file's reader checks
without importing the estimator (or scikit-learn): the estimator is imported on first use.
"""

from __future__ import annotations

__all__ = ["RobustGrowingNeuralGas"]


def __getattr__(name: str):
    if name == "RobustGrowingNeuralGas":
        from .estimator import RobustGrowingNeuralGas

        return RobustGrowingNeuralGas
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
