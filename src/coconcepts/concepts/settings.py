"""Named settings of the co-learner: the paper's method exactly, the recommended variants, and more.

``CoLearner.from_setting("paper")`` and ``CoLearner.from_setting("recommended")`` are one word
apart; so are ``coconcepts fit --setting paper`` and ``--setting recommended``, and
``coconcepts evaluate --settings paper,recommended`` puts them side by side. ``"mahalanobis"``
is the recommended setting with the covariance-aware distance of issue 19, a candidate for
``evaluate --settings recommended,mahalanobis`` to choose by inner cross-validation. The recommended
setting is the one the grouped cross-validation of ``benchmarks/ablation_cy101.py`` supports
(``docs/beyond_the_paper.md`` has the table and the reasons). ``evidence`` is the recommended
setting with co-occurrence prototypes that carry their evidence (issue 18), a candidate.
``targeted`` is ``mahalanobis`` with the nouns' distance over every feature of their decision
(issue 26): on the twelve feature sets of ``benchmarks/feature_sets.py`` it ties the best
default baseline on nouns, and on the axes' mean falls short of issue 26's goal on one or two
(docs/beyond_the_paper.md); a candidate for the recommended setting. ``axis-weights`` is
``targeted`` whose cross-validated weights give each axis its own w_na (:data:`SEARCHES`): the
same co-learner wherever the weights are fixed (``CoLearner.from_setting``, ``fit --w-na``),
another reading of the inner folds wherever they are chosen (``evaluate``'s cross-validated
row, and ``coconcepts fit``, whose default it is: :mod:`coconcepts.evaluation.setting_fit`); on
the suite it meets issue 26's goal at ``evaluate``'s 5 inner repeats (docs/beyond_the_paper.md).
"""

from __future__ import annotations

import copy
from types import MappingProxyType

from ..errors import ParameterError

__all__ = ["SEARCHES", "SETTINGS", "WEIGHTS", "describe_setting", "setting_params", "setting_search"]

#: The co-occurrence weights. A setting fixes them too (so that ``fit --setting recommended``
#: is safe as it is), but cross-validation may choose them instead: see :func:`setting_params`.
WEIGHTS = ("w_an", "w_na")

#: Every parameter a setting fixes.
_PAPER = {
    "w_an": 0.2,  # Tables VI and VII
    "w_na": 0.2,
    "relevance": "rgng",  # Algorithm 1: RGNG's three-prototype stage on the (mean, spread) points
    "spread": "std",
    "pooled": True,  # all nouns' points together, all adjectives' points together
    "relevance_scope": None,
    "relevance_params": None,
    "distance": "paper",  # Eq. 3: Euclidean over the category's relevant features
    "variance_floor": 0.3,
    "shrink_threshold": None,
    "priors": None,  # Eqs. 5 and 8 as they are
    "cooccurrence": "three-means",  # Table II from Table I exactly
    "cooccurrence_value": "binary",  # c(n, a) = 1 for '+', 0 otherwise
    "cooccurrence_params": None,
}

_RECOMMENDED = _PAPER | {
    # A feature is relevant for a category when its Welch t against the other categories'
    # examples exceeds 3; the sign of the difference makes it '+' or '-'.
    "relevance": "tscore",
    # Root mean square of (x - mu)^2 / (variance + 0.3) over the relevant features: comparable
    # across categories with different numbers of relevant features, and each feature
    # weighted by the category's own spread.
    "distance": "diagonal",
    # Inner cross-validation on CY101 chose w_an = 0 in every fold (the predicted adjectives are
    # less reliable than the noun's own similarities, which are flat enough for 0.2 of
    # co-occurrence to override them), and w_na = 0.1-0.2 (the noun helps the adjectives).
    "w_an": 0.0,
    "w_na": 0.2,
}

_EVIDENCE = _RECOMMENDED | {
    # A (noun, adjective) pair is '+' or '-' only where the noun's rate differs from the axis's
    # overall rate beyond what its few objects allow (beta-binomial, empirical Bayes per axis),
    # so that a noun the axis does not depend on pulls nothing in Eq. 7.
    "cooccurrence": "beta-binomial",
}

_MAHALANOBIS = _RECOMMENDED | {
    # The recommended relevance, but the distance over each category's relevant features
    # whitened by shrinkage LDA's pooled covariance of the learning rows: on CY101 those
    # features come in blocks of near-copies, which the diagonal distance counts many times
    # (docs/beyond_the_paper.md, issue 19). A candidate for inner cross-validation, not the
    # default: it loses hard-soft.
    "distance": "mahalanobis",
}

_TARGETED = _MAHALANOBIS | {
    # The Mahalanobis setting, but the nouns' distance over every feature that takes part in
    # their decision (relevance="decision", coverage 1: shrinkage LDA's decision with equal class
    # shares), where the t-score relevance leaves out features LDA needs (issue 26). Chosen on
    # CY101 whole; benchmarks/feature_sets.py measures it on feature sets it was not tuned on.
    "targets": {"nouns": {"relevance": "decision", "relevance_params": {"coverage": 1.0}}},
}

#: The settings by name (read-only).
SETTINGS = MappingProxyType(
    {
        "paper": MappingProxyType(_PAPER),
        "recommended": MappingProxyType(_RECOMMENDED),
        "evidence": MappingProxyType(_EVIDENCE),
        "mahalanobis": MappingProxyType(_MAHALANOBIS),
        "targeted": MappingProxyType(_TARGETED),
        # The targeted co-learner; only its cross-validated weights differ (SEARCHES).
        "axis-weights": MappingProxyType(_TARGETED),
    }
)

#: How a setting's weights are chosen where cross-validation chooses them: options of
#: :class:`~coconcepts.evaluation.weight_search.CoLearnerCV` on top of the search's own (a
#: setting not listed takes the search's). ``axis-weights``: one w_na per axis, each read off
#: that axis's inner answers; on issue 26's suite the shared w_na, read off all axes' answers
#: pooled, lost the axes' mean on shake and tap at 5 inner repeats (docs/beyond_the_paper.md).
SEARCHES = MappingProxyType({"axis-weights": MappingProxyType({"w_na_scope": "axis"})})

_DESCRIPTIONS = {
    "paper": "the paper exactly: RGNG pooled relevance, Eq. 3, Eq. 5, no priors",
    "recommended": "t-score relevance (|t| > 3), diagonal distance (RMS of z over relevant features), Eq. 5, "
    "w_an = 0, w_na = 0.2",
    "evidence": "the recommended setting, with co-occurrence labelled by its evidence (beta-binomial, '+' or '-' "
    "only beyond chance)",
    "mahalanobis": "recommended, but the distance over the relevant features under shrinkage LDA's pooled "
    "covariance",
    "targeted": "mahalanobis, but the nouns' distance over every feature of their decision (relevance='decision', "
    "coverage 1)",
    "axis-weights": "targeted, but where the weights are cross-validated, each axis chooses its own w_na",
}


def setting_params(name: str, *, weights: bool = True) -> dict:
    """The :class:`~coconcepts.concepts.colearner.CoLearner` parameters of a named setting (a fresh dict).

    Parameters
    ----------
    name : str
        A name of :data:`SETTINGS` (``"paper"``, ``"recommended"``, ...).
    weights : bool
        Include the co-occurrence weights (leave them out where they are given separately or
        chosen by cross-validation).

    Raises
    ------
    ParameterError
        For an unknown name.

    Examples
    --------
    >>> setting_params("recommended")["distance"]
    'diagonal'
    """
    if name not in SETTINGS:
        raise ParameterError(f"unknown setting {name!r}; choose one of {', '.join(SETTINGS)}")
    # A copy all the way down: a caller may change the targets it is given.
    return {key: copy.deepcopy(value) for key, value in SETTINGS[name].items() if weights or key not in WEIGHTS}


def setting_search(name: str) -> dict:
    """The weight-search options of a named setting (:data:`SEARCHES`; empty for most).

    Examples
    --------
    >>> setting_search("axis-weights"), setting_search("recommended")
    ({'w_na_scope': 'axis'}, {})
    """
    setting_params(name)
    return dict(SEARCHES.get(name, {}))


def describe_setting(name: str) -> str:
    """One line saying what a setting is."""
    setting_params(name)
    return _DESCRIPTIONS[name]
