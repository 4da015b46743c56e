"""The models ``coconcepts evaluate`` compares, as named factories.

A :class:`ModelSpec` is a name and a function of the seed that returns an unfitted model with
the co-learner's interface: ``fit(X, nouns, adjectives, modalities=..., [groups=...])``,
``predict_nouns(X)`` and ``predict_adjectives(X)``. A model whose ``fit`` takes ``groups`` is
given the object of each learning row, so that its own inner cross-validation never splits an
object. Comparing other settings is a longer list of specs: :func:`setting_models` gives the
co-learner rows of each named setting (``"paper"``, ``"recommended"``) side by side, and a row
whose setting is chosen by inner cross-validation.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from ..concepts.colearner import CoLearner
from ..concepts.combination import check_weight
from ..concepts.settings import SETTINGS, WEIGHTS, setting_params, setting_search
from .baseline_set import DEFAULT_BASELINES, resolve_baselines
from .setting_search import SettingCV, resolve_settings
from .target_search import TargetCV
from .weight_search import DEFAULT_WEIGHT_GRID, CoLearnerCV

__all__ = ["CHOSEN_SETTING", "PER_TARGET", "PER_TARGET_ROW", "ModelSpec", "baseline_models", "default_models",
           "setting_models"]

#: The row whose setting (and weights) inner cross-validation chooses.
CHOSEN_SETTING = "setting chosen by inner CV (cross-validated w)"
#: The name ``--settings`` takes for :class:`~.target_search.TargetCV`, and its row.
PER_TARGET = "per-target"
PER_TARGET_ROW = "per-target choice by inner CV (cross-validated w)"


@dataclass(frozen=True)
class ModelSpec:
    """A named factory of unfitted models.

    Attributes
    ----------
    name : str
        The row's name in the results.
    make : callable
        ``make(random_state)`` returns a fresh, unfitted model. Prefer a module-level function
        or a :func:`functools.partial` of one, so that it pickles for parallel workers.
    predict_params : dict
        Passed to ``predict_nouns`` and ``predict_adjectives`` (``{"combined": False}`` for
        a co-learner's perceptual similarities).

    Examples
    --------
    >>> spec = ModelSpec("co-learner s_perc", functools.partial(_colearner, 0.0, 0.0))
    >>> spec.make(0).w_an
    0.0
    """

    name: str
    make: Callable[[object], object]
    predict_params: dict = field(default_factory=dict)


def _colearner(w_an: float, w_na: float, random_state, **params) -> CoLearner:
    return CoLearner(w_an=w_an, w_na=w_na, random_state=random_state, **params)


def _colearner_cv(
    w_grid: Sequence[float], cv: int, random_state, *, search: dict | None = None, **params
) -> CoLearnerCV:
    # ``search``: the inner repeats and the rule (CoLearnerCV's defaults when not given).
    return CoLearnerCV(
        w_grid=w_grid, cv=cv, colearner_params=params or None, random_state=random_state, **(search or {})
    )


def _setting_cv(
    settings: dict, w_grid: Sequence[float], cv: int, random_state, *, search: dict | None = None, **params
) -> SettingCV:
    return SettingCV(
        settings=settings, w_grid=w_grid, cv=cv, colearner_params=params or None, random_state=random_state,
        **(search or {}),
    )


def _target_cv(cv: int, random_state, *, search: dict | None = None) -> TargetCV:
    return TargetCV(cv=cv, random_state=random_state, **(search or {}))


def baseline_models(baselines: Sequence[str] | str = DEFAULT_BASELINES) -> list[ModelSpec]:
    """The rows of the baselines, by their short names (:mod:`.baseline_set`).

    Examples
    --------
    >>> [spec.name for spec in baseline_models("svm,lda")]
    ['SVM', 'shrinkage LDA']
    """
    return [ModelSpec(baseline.name, baseline.make) for baseline in resolve_baselines(baselines)]


def default_models(
    w_an: float = 0.2,
    w_na: float = 0.2,
    *,
    w_grid: Sequence[float] = DEFAULT_WEIGHT_GRID,
    inner_cv: int = 5,
    inner_repeats: int = 5,
    weight_rule: str = "best",
    colearner_params: dict | None = None,
    baselines: Sequence[str] | str = DEFAULT_BASELINES,
) -> list[ModelSpec]:
    """The co-learner three ways (perception, fixed weights, weights by inner CV), then the baselines.

    Parameters
    ----------
    w_an, w_na : float in [0, 1]
        The weights of the ``s_comb`` row given by the user.
    w_grid : sequence of float
        The weights the cross-validated row chooses among.
    inner_cv : int
        Its inner folds.
    inner_repeats, weight_rule
        Its groupings into inner folds and how it reads the weights off them (``n_repeats``
        and ``rule`` of :class:`CoLearnerCV`).
    colearner_params : dict, optional
        Passed to every :class:`CoLearner` (``relevance``, ...).
    baselines : sequence of str or str
        Short names of :data:`.baseline_set.BASELINES`.

    Examples
    --------
    >>> [spec.name for spec in default_models(baselines="svm")]  # doctest: +NORMALIZE_WHITESPACE
    ['co-learner s_perc', 'co-learner s_comb (w_an=0.2, w_na=0.2)',
     'co-learner s_comb (cross-validated w)', 'SVM']
    """
    w_an, w_na = check_weight("w_an", w_an), check_weight("w_na", w_na)
    params = dict(colearner_params or {})
    search = {"n_repeats": inner_repeats, "rule": weight_rule}
    return [
        ModelSpec("co-learner s_perc", functools.partial(_colearner, 0.0, 0.0, **params), {"combined": False}),
        ModelSpec(
            f"co-learner s_comb (w_an={w_an:g}, w_na={w_na:g})",
            functools.partial(_colearner, w_an, w_na, **params),
        ),
        ModelSpec(
            "co-learner s_comb (cross-validated w)",
            functools.partial(_colearner_cv, tuple(w_grid), inner_cv, search=search, **params),
        ),
        *baseline_models(baselines),
    ]


def setting_models(
    settings: Sequence[str] = ("paper", "recommended"),
    w_an: float | None = None,
    w_na: float | None = None,
    *,
    w_grid: Sequence[float] = DEFAULT_WEIGHT_GRID,
    inner_cv: int = 5,
    inner_repeats: int = 5,
    weight_rule: str = "best",
    colearner_params: dict | None = None,
    choose: bool = True,
    baselines: Sequence[str] | str = DEFAULT_BASELINES,
) -> list[ModelSpec]:
    """The co-learner rows of every setting side by side, then the baselines.

    For each setting: ``"<setting> s_perc"``, ``"<setting> s_comb (w_an=…, w_na=…)"`` at the
    setting's own weights (or ``w_an``, ``w_na`` where given) and ``"<setting> s_comb
    (cross-validated w)"``; with ``choose`` and two settings or more, :data:`CHOSEN_SETTING`
    (:class:`SettingCV` over the settings, each read by the search's own options); then the
    baselines. A setting's cross-validated row takes its own weight-search options
    (:data:`coconcepts.concepts.settings.SEARCHES`: ``axis-weights`` chooses w_na per axis).

    Parameters
    ----------
    settings : sequence of str
        Names of :data:`coconcepts.concepts.settings.SETTINGS`.
    w_an, w_na : float in [0, 1] or None
        The fixed-weight row's weights for every setting; None: each setting's own.
    w_grid, inner_cv, inner_repeats, weight_rule, baselines
        As for :func:`default_models`.
    colearner_params : dict, optional
        Passed to every co-learner on top of its setting (e.g. ``{"relevance": "kmeans"}``).
    choose : bool
        Add the row whose setting inner cross-validation chooses.

    ``"per-target"`` among ``settings`` is the row of :class:`~.target_search.TargetCV` (the
    nouns and every axis choosing their own classifier), after the named settings' rows.

    Examples
    --------
    >>> [spec.name for spec in setting_models(["paper", "recommended"])][:4]  # doctest: +NORMALIZE_WHITESPACE
    ['paper s_perc', 'paper s_comb (w_an=0.2, w_na=0.2)', 'paper s_comb (cross-validated w)',
     'recommended s_perc']
    >>> setting_models(["recommended"])[1].name
    'recommended s_comb (w_an=0, w_na=0.2)'
    """
    given = {key: check_weight(key, value) for key, value in (("w_an", w_an), ("w_na", w_na)) if value is not None}
    per_target = PER_TARGET in settings
    named = [name for name in settings if name != PER_TARGET]
    resolved = resolve_settings(named) if named else {}
    extra = dict(colearner_params or {})
    search = {"n_repeats": inner_repeats, "rule": weight_rule}
    specs = []
    for name, params in resolved.items():
        weights = {key: setting_params(name)[key] for key in WEIGHTS} | given if name in SETTINGS else given
        fixed_an, fixed_na = weights.get("w_an", 0.2), weights.get("w_na", 0.2)
        params = params | extra
        specs += [
            ModelSpec(f"{name} s_perc", functools.partial(_colearner, 0.0, 0.0, **params), {"combined": False}),
            ModelSpec(
                f"{name} s_comb (w_an={fixed_an:g}, w_na={fixed_na:g})",
                functools.partial(_colearner, fixed_an, fixed_na, **params),
            ),
            ModelSpec(
                f"{name} s_comb (cross-validated w)",
                # A setting may read its weights off the inner folds its own way (SEARCHES).
                functools.partial(_colearner_cv, tuple(w_grid), inner_cv,
                                  search=search | (setting_search(name) if name in SETTINGS else {}), **params),
            ),
        ]
    if choose and len(resolved) > 1:
        chosen = functools.partial(_setting_cv, resolved, tuple(w_grid), inner_cv, search=search, **extra)
        specs.append(ModelSpec(CHOSEN_SETTING, chosen))
    if per_target:
        specs.append(ModelSpec(PER_TARGET_ROW, functools.partial(_target_cv, inner_cv, search=search)))
    return specs + baseline_models(baselines)
