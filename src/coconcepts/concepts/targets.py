"""Per-target classifier parameters of a co-learner: the nouns and each axis with a distance of their own.

A :class:`~coconcepts.concepts.colearner.CoLearner` passes one set of classifier parameters
to every classifier; its ``targets`` parameter overrides some of them for the noun classifier
(``"nouns"``) or for one axis (its name, ``"hard-soft"``), so that each target can take the
distance, relevance rule and variance floor that suit it (chosen by inner cross-validation in
:class:`~coconcepts.evaluation.target_search.TargetCV`). The model file keeps ``targets`` with
the other parameters, so it says which each target took.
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
        unknown = sorted(set(params) - set(TARGET_KEYS))
        if unknown:
            raise ParameterError(
                f"targets[{name!r}] sets {', '.join(unknown)}; a target may set {', '.join(TARGET_KEYS)}"
            )
        checked[str(name)] = dict(params)
    return checked


def target_params(shared: Mapping, targets: Mapping | None, target: str | None) -> dict:
    """The classifier parameters of one target: the shared ones, with the target's own on top.

    Examples
    --------
    >>> target_params({"distance": "diagonal", "relevance": "tscore"}, {"nouns": {"distance": "mahalanobis"}}, "nouns")
    {'distance': 'mahalanobis', 'relevance': 'tscore'}
    """
    return dict(shared) | dict((targets or {}).get(target, {}) if target is not None else {})


def pools_adjectives(model) -> bool:
    """Whether one clustering of all adjectives' points labels every axis of a fitted co-learner.

    Algorithm 1 pools them for its clusterers; a statistic judges each (category, feature) on
    its own, and an axis with parameters of its own is labelled by them alone.
    """
    axes = set(model.targets or {}) - {NOUNS}
    return (model.noun_classifier_.scope != "category" and model.relevance not in (*SCORES, DECISION)
            and len(model.vocabulary_.axes) > 1 and not axes)


def pool_adjective_relevance(model, random_state: int) -> None:
    """Relabel every axis classifier of ``model`` from one clustering of all adjectives' points."""
    classifiers = model.axis_classifiers_.values()
    modality = next(iter(classifiers)).scope == "modality"
    relabel_pooled(classifiers, method=model.relevance, spread=model.spread, random_state=random_state,
                   params=model.relevance_params, feature_groups=model.modalities_ if modality else None)
