"""The parameters of :class:`~coconcepts.concepts.colearner.CoLearner`, as one table.

Apart from the estimator so that a model file's reader (:mod:`.fitted`) checks a co-learner's
parameters as fitting does, with the same table, without importing scikit-learn.
"""

from __future__ import annotations

from .constraints import Interval, Real, StrOptions
from .cooccurrence import COOCCURRENCE_METHODS, COOCCURRENCE_VALUES
from .prototype_params import PROTOTYPE_CONSTRAINTS
from .similarity import PRIORS

__all__ = ["COLEARNER_CONSTRAINTS"]

#: The ``_parameter_constraints`` of the co-learner (:mod:`.constraints`).
COLEARNER_CONSTRAINTS: dict[str, list] = {
    "w_an": [Interval(Real, 0, 1, closed="both")],
    "w_na": [Interval(Real, 0, 1, closed="both")],
    "cooccurrence": [StrOptions(set(COOCCURRENCE_METHODS))],
    "cooccurrence_value": [StrOptions(set(COOCCURRENCE_VALUES))],
    "cooccurrence_params": [dict, None],
    # One classifier's parameters, but priors by name only: an array fits one set of classes.
    **{name: rule for name, rule in PROTOTYPE_CONSTRAINTS.items() if name not in ("standardize", "priors")},
    "priors": [StrOptions(set(PRIORS)), None],
    "targets": [dict, None],
}
