"""Per-target classifier parameters of a co-learner: the nouns and each axis with a distance of their own.

A :class:`~coconcepts.concepts.colearner.CoLearner` passes one set of classifier parameters
to every classifier; its ``targets`` parameter overrides some of them for the noun classifier
(``"nouns"``) or for one axis (its name, ``"hard-soft"``), so that each target can take the
distance, relevance rule and variance floor that suit it (chosen by inner cross-validation in
:class:`~coconcepts.evaluation.target_search.TargetCV`). An axis may also take its own Eq. 7
weight (``{"hard-soft": {"w_na": 0.6}}``, chosen per axis by
:class:`~coconcepts.evaluation.weight_search.CoLearnerCV` with ``w_na_scope="axis"``): how much
the predicted noun decides an axis differs from axis to axis. The model file keeps ``targets``
with the other parameters, so it says which each target took.
"""

from __future__ import annotations

from collections.abc import Mapping

from ..errors import ParameterError
from .decision_relevance import DECISION
from .feature_scores import SCORES
from .relevance import relabel_pooled

__all__ = [
    "NOUNS",
    "SHARED",
    "TARGET_KEYS",
    "WEIGHT_KEYS",
    "axis_weights",
    "check_targets",
    "keeps_rows",
    "pool_adjective_relevance",
    "pools_adjectives",
    "target_params",
]

#: The noun classifier's key in ``targets``.
NOUNS = "nouns"

#: The classifier parameters a target may take for itself; the co-occurrence and the weights
#: are the co-learner's, shared by every target.
TARGET_KEYS = ("relevance", "relevance_params", "distance", "variance_floor", "shrink_threshold", "spread")

#: The weights an axis may take for itself (Eq. 7's w_na); the nouns' w_an stays the co-learner's.
WEIGHT_KEYS = ("w_na",)

#: The co-learner's parameters every classifier shares (unless its target overrides them).
SHARED = ("relevance", "spread", "pooled", "relevance_scope", "distance", "variance_floor", "shrink_threshold",
          "priors", "relevance_params")


def keeps_rows(distance: str, targets: Mapping | None) -> bool:
    """Whether some classifier measures the Mahalanobis distance, and so needs the learning rows.

    >>> keeps_rows("diagonal", {"nouns": {"distance": "mahalanobis"}})
    True
    """
    return distance == "mahalanobis" or any(t.get("distance") == "mahalanobis" for t in (targets or {}).values())


def check_targets(targets: Mapping | None, axis_names) -> dict[str, dict]:
    """``targets`` as a plain dict, every key a target of the vocabulary and every value overridable.

    Parameters
    ----------
    targets : mapping of str to mapping, or None
        ``{"nouns": {...}, "<axis>": {...}}``.
    axis_names : sequence of str
        The axes of the vocabulary.

    Raises
    ------
    ParameterError
        Naming the unknown target or parameter.

    Examples
    --------
    >>> check_targets({"nouns": {"distance": "mahalanobis"}}, ["hard-soft"])
    {'nouns': {'distance': 'mahalanobis'}}
    >>> check_targets({"big-small": {}}, ["hard-soft"])
    Traceback (most recent call last):
    ...
    coconcepts.errors.ParameterError: targets names 'big-small', which is neither 'nouns' nor an axis (hard-soft)
    """
    if targets is None:
        return {}
    known = [NOUNS, *axis_names]
    checked = {}
    for name, params in targets.items():
        if name not in known:
            raise ParameterError(
                f"targets names {name!r}, which is neither 'nouns' nor an axis ({', '.join(axis_names)})"
            )
        if not isinstance(params, Mapping):
            raise ParameterError(f"targets[{name!r}] must be a dict of classifier parameters")
        allowed = TARGET_KEYS if name == NOUNS else (*TARGET_KEYS, *WEIGHT_KEYS)
        unknown = sorted(set(params) - set(allowed))
        if unknown:
            raise ParameterError(
                f"targets[{name!r}] sets {', '.join(unknown)}; {'the nouns' if name == NOUNS else 'an axis'} "
                f"may set {', '.join(allowed)}"
            )
        for key in WEIGHT_KEYS:
            if key in params:
                weight = params[key]
                if isinstance(weight, bool) or not isinstance(weight, (int, float)) or not 0.0 <= weight <= 1.0:
                    raise ParameterError(f"targets[{name!r}][{key!r}] must be a number in [0, 1], not {weight!r}")
        checked[str(name)] = dict(params)
    return checked


def axis_weights(w_na: float, targets: Mapping | None, axis_names) -> list[float]:
    """Eq. 7's weight of every axis, in order: the axis's own ``w_na`` where ``targets`` gives one.

    Examples
    --------
    >>> axis_weights(0.2, {"big-small": {"w_na": 0.7}, "nouns": {}}, ["hard-soft", "big-small"])
    [0.2, 0.7]
    """
    targets = targets or {}
    return [float(targets.get(name, {}).get("w_na", w_na)) for name in axis_names]


def target_params(shared: Mapping, targets: Mapping | None, target: str | None) -> dict:
    """The classifier parameters of one target: the shared ones, with the target's own on top.

    Examples
    --------
    >>> target_params({"distance": "diagonal", "relevance": "tscore"}, {"nouns": {"distance": "mahalanobis"}}, "nouns")
    {'distance': 'mahalanobis', 'relevance': 'tscore'}

    An axis's own weight is the co-learner's, not its classifier's, and is left out:

    >>> target_params({"distance": "diagonal"}, {"big-small": {"w_na": 0.7}}, "big-small")
    {'distance': 'diagonal'}
    """
    own = dict((targets or {}).get(target, {}) if target is not None else {})
    return dict(shared) | {key: value for key, value in own.items() if key not in WEIGHT_KEYS}


def pools_adjectives(model) -> bool:
    """Whether one clustering of all adjectives' points labels every axis of a fitted co-learner.

    Algorithm 1 pools them for its clusterers; a statistic judges each (category, feature) on
    its own, and an axis with parameters of its own is labelled by them alone.
    """
    # An axis with only a weight of its own is still labelled as the others are.
    axes = {name for name, params in (model.targets or {}).items() if name != NOUNS and set(params) - set(WEIGHT_KEYS)}
    return (model.noun_classifier_.scope != "category" and model.relevance not in (*SCORES, DECISION)
            and len(model.vocabulary_.axes) > 1 and not axes)


def pool_adjective_relevance(model, random_state: int) -> None:
    """Relabel every axis classifier of ``model`` from one clustering of all adjectives' points."""
    classifiers = model.axis_classifiers_.values()
    modality = next(iter(classifiers)).scope == "modality"
    relabel_pooled(classifiers, method=model.relevance, spread=model.spread, random_state=random_state,
                   params=model.relevance_params, feature_groups=model.modalities_ if modality else None)
