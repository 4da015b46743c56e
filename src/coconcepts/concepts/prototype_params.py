"""The parameters of :class:`~coconcepts.concepts.prototype.PrototypeClassifier`, as one table.

Kept apart from the classifier so that its module stays about the equations. scikit-learn
asks that ``__init__`` only store its arguments; the table is checked when fitting starts
(:func:`~coconcepts.concepts.parameters.fit_context`) and when a model is loaded, so that a
hand-edited file cannot smuggle in a bad value.
"""

from __future__ import annotations

import numpy as np

from .constraints import RANDOM_STATE, Interval, Real, StrOptions
from .decision_relevance import DECISION
from .distance import DISTANCES
from .relevance import METHODS
from .similarity import PRIORS

__all__ = ["PROTOTYPE_CONSTRAINTS", "SCOPES", "SPREADS", "check_feature_groups"]

SPREADS = ("std", "variance")
#: Where relevance is decided: all categories and features together (Algorithm 1), each
#: category alone, or all categories one block of features (modality) at a time.
SCOPES = ("pooled", "category", "modality")

#: The ``_parameter_constraints`` of the classifier (:mod:`.constraints`); the co-learner shares them.
PROTOTYPE_CONSTRAINTS: dict[str, list] = {
    "relevance": [StrOptions({*METHODS, DECISION})],
    "spread": [StrOptions(set(SPREADS))],
    "pooled": ["boolean"],
    "relevance_scope": [StrOptions(set(SCOPES)), None],
    "distance": [StrOptions(set(DISTANCES))],
    "variance_floor": [Interval(Real, 0, None, closed="neither")],
    "shrink_threshold": [Interval(Real, 0, None, closed="left"), None],
    "priors": [StrOptions(set(PRIORS)), "array-like", None],
    "standardize": ["boolean"],
    "relevance_params": [dict, None],
    "random_state": RANDOM_STATE,
}


def check_feature_groups(feature_groups, n_features: int) -> np.ndarray | None:
    """The block label of every feature as strings, or None when none were given."""
    if feature_groups is None:
        return None
    groups = np.asarray(feature_groups, dtype=object).astype(str)
    if groups.shape != (n_features,):
        raise ValueError(f"{groups.size} feature groups for {n_features} features")
    return groups
