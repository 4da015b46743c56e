"""The model ``coconcepts fit`` writes: a setting's co-learner, its weights searched where the setting says so.

Most settings fix their co-occurrence weights (``paper``: w_an = w_na = 0.2, Tables VI and
VII), and a fit is one :meth:`CoLearner.fit`. A setting with a weight search of its own
(:data:`coconcepts.concepts.settings.SEARCHES`: ``axis-weights``) is the one issue 26's
robustness suite measured with its weights cross-validated, so ``fit`` gives the same: w_an,
and each axis's w_na, chosen by :class:`~.weight_search.CoLearnerCV` on the learning rows only
(the inner folds of ``evaluate``'s cross-validated row: 5 folds grouped by object, 5
groupings, the grid 0, 0.1, ..., 1), then one fit on all of them with those weights. Weights
given by the caller are kept as given instead, and nothing is searched.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ..concepts.colearner import CoLearner, fit_table, learnable_rows
from ..concepts.settings import WEIGHTS, setting_params, setting_search
from ..data.table import FeatureTable
from .folds import groups_of
from .weight_search import CoLearnerCV

__all__ = ["SettingFit", "fit_setting"]


@dataclass(frozen=True)
class SettingFit:
    """A fitted co-learner and, where its weights were searched, the search.

    Attributes
    ----------
    model : CoLearner
        Fitted on the table's learning rows.
    search : CoLearnerCV or None
        The weight search whose ``model_`` is ``model`` (``best_params_``, ``cv_results_``,
        ``agreement_``); None where the weights were fixed.
    """

    model: CoLearner
    search: CoLearnerCV | None


def fit_setting(
    table: FeatureTable,
    *,
    setting: str,
    random_state=0,
    inner_cv: int = 5,
    inner_repeats: int = 5,
    on_progress: Callable[[int, int], None] | None = None,
    n_jobs: int | None = None,
    **params,
) -> SettingFit:
    """Fit the co-learner of a named setting on a table's learning rows, searching its weights if it says so.

    Parameters
    ----------
    table : FeatureTable
        Its learning rows are learned from (:meth:`FeatureTable.learning_rows`); every row of
        an object stays on one side of every inner fold.
    setting : str
        A name of :data:`coconcepts.concepts.settings.SETTINGS`.
    random_state : int, default=0
        The co-learner's seed; with a search, the seed of the search (its inner folds and its
        co-learners each draw a stream of it, as in ``evaluate``).
    inner_cv, inner_repeats : int, default=5
        The search's inner folds and groupings of the objects into folds.
    on_progress : callable, optional
        Called with (inner folds done, inner folds in all) during a search.
    n_jobs : int or None, optional
        Processes that score the search's inner folds (:class:`CoLearnerCV`'s ``n_jobs``); the
        model does not depend on it.
    **params
        Override the setting's parameters (``relevance``, ``w_an``, ``w_na``, ...). A weight
        given here is fixed, and then neither weight is searched. A ``relevance`` given here is
        every target's: the setting's own per-target rule (``targets``, e.g. the nouns'
        ``"decision"`` of ``targeted``) gives way to it.

    Returns
    -------
    SettingFit

    Examples
    --------
    >>> from coconcepts.data.paper import table_i_labels
    >>> from coconcepts.data.synthetic import make_feature_table
    >>> table = make_feature_table(table_i_labels(), seed=0)
    >>> fitted = fit_setting(table, setting="axis-weights", inner_repeats=1)
    >>> sorted(fitted.search.best_params_), fitted.model.targets["hard-soft"]["w_na"] in fitted.search.w_grid
    (['axis_w_na', 'w_an', 'w_na'], True)
    >>> fit_setting(table, setting="paper").search is None
    True
    """
    if "relevance" in params and "targets" not in params:
        params["targets"] = _without_relevance(setting_params(setting).get("targets"))
    search = setting_search(setting)
    if not search or any(key in params for key in WEIGHTS):
        return SettingFit(fit_table(table, setting=setting, random_state=random_state, **params), None)
    learning = learnable_rows(table)
    searched = CoLearnerCV(
        cv=inner_cv,
        n_repeats=inner_repeats,
        colearner_params=setting_params(setting, weights=False) | params,
        random_state=random_state,
        n_jobs=n_jobs,
        **search,
    ).fit(
        learning.features,
        learning.nouns,
        learning.poles,
        modalities=learning.modalities,
        groups=groups_of(learning),
        on_progress=on_progress,
    )
    return SettingFit(searched.model_, searched)


def _without_relevance(targets: dict | None) -> dict | None:
    """A setting's per-target parameters but their relevance rules (``None`` when nothing is left)."""
    kept = {
        name: {key: value for key, value in own.items() if key not in ("relevance", "relevance_params")}
        for name, own in (targets or {}).items()
    }
    kept = {name: own for name, own in kept.items() if own}
    return kept or None
