"""Compare models on a feature table: noun and per-axis accuracy, mean and spread over folds.

Every (fold, model) pair is one task run through :class:`joblib.Parallel`, so that the same
work can run on more cores (``n_jobs``) or on another joblib backend (a Dask cluster, through
``joblib.parallel_config(backend="dask")``). A task sees only its fold's learning rows when it
fits: standardisation, relevance, co-occurrence and the cross-validated weights all come from
them. Each task runs with one BLAS/OpenMP thread and seeds of its own, so the numbers are the
same whatever ``n_jobs``.
"""

from __future__ import annotations

import inspect
import time
import warnings
from collections.abc import Callable, Sequence

import numpy as np
from joblib import Parallel, delayed, parallel_config

from ..concepts.combination import check_weight
from ..concepts.inputs import check_learning_table
from ..data.table import OBJECT, SPLIT, FeatureTable
from ..errors import DataError, ParameterError
from ..parallel import one_thread
from ..seeds import derived_seed
from .folds import Fold, given_test_fold, grouped_folds, groups_of, split_folds
from .models import ModelSpec, default_models
from .results import EvaluationResult, ModelResult, Summary
from .scoring import Count, axis_counts, noun_count, scored_predictions

__all__ = ["EvaluationResult", "ModelResult", "Summary", "chance_rows", "evaluate_table", "plan_folds"]

DEFAULT_FOLDS = 5


def plan_folds(
    table: FeatureTable,
    *,
    test: FeatureTable | None = None,
    folds: int | str | None = None,
    group_by: str = OBJECT,
    random_state=0,
) -> tuple[str, list[Fold]]:
    """The folds to evaluate on, and what they are (``"test"``, ``"split"`` or ``"folds"``).

    A given ``test`` table is scored after learning from ``table``; ``folds`` (a number, or
    ``"loo"``) cuts ``table`` into grouped folds; with neither, a table with ``learn`` and
    ``test`` rows in its split column is split by it, and any other table gets 5 grouped folds
    (fewer when it has fewer groups).
    """
    if test is not None and folds is not None:
        raise ParameterError("give a test table or a number of folds, not both")
    if test is not None:
        return "test", given_test_fold(table, test, group_by=group_by)
    if folds is not None:
        return "folds", grouped_folds(table, folds, group_by=group_by, random_state=random_state)
    if SPLIT in table.info and {"learn", "test"} <= set(table.info[SPLIT]):
        return "split", split_folds(table, group_by=group_by)
    n_groups = len(np.unique(groups_of(table, group_by)))
    if n_groups < 2:
        raise DataError("holds fewer than two objects (groups); there is nothing to cross-validate", file=table.source)
    return "folds", grouped_folds(table, min(DEFAULT_FOLDS, n_groups), group_by=group_by, random_state=random_state)


def evaluate_table(
    table: FeatureTable,
    *,
    test: FeatureTable | None = None,
    folds: int | str | None = None,
    group_by: str = OBJECT,
    w_an: float = 0.2,
    w_na: float = 0.2,
    random_state: int = 0,
    n_jobs: int | None = 1,
    on_progress: Callable[[int, int], None] | None = None,
    models: Sequence[ModelSpec] | None = None,
) -> EvaluationResult:
    """Learn every model on every fold's learning part and score it on the fold's test part.

    Parameters
    ----------
    table : FeatureTable
        The data (every learning row needs a noun).
    test : FeatureTable, optional
        Score on this table after learning from ``table`` (its ``learn`` rows, if it has a
        split column). Must have the same features.
    folds : int or "loo", optional
        Grouped folds of ``table`` (see :func:`plan_folds` for the default).
    group_by : str
        What folds never split: ``"object"`` or an ``info`` column (``"meta:session"``).
    w_an, w_na : float in [0, 1]
        The weights of the ``s_comb`` row.
    random_state : int, Generator or None
        Seeds the folds and, through streams of their own, every (fold, model) task
        (:func:`coconcepts.seeds.derived_seed`).
    n_jobs : int or None
        Parallel (fold, model) tasks, as joblib counts them (-1: every core).
    on_progress : callable, optional
        Called as ``on_progress(done, total)`` after each task.
    models : sequence of ModelSpec, optional
        What to compare; :func:`~coconcepts.evaluation.models.default_models` by default.

    Returns
    -------
    EvaluationResult
    """
    w_an, w_na = check_weight("w_an", w_an), check_weight("w_na", w_na)
    if n_jobs == 0:
        raise ParameterError("n_jobs must not be 0 (1 for one process, -1 for every core)")
    specs = list(default_models(w_an, w_na) if models is None else models)
    names = [spec.name for spec in specs]
    if len(set(names)) != len(names):
        raise ParameterError(f"two models share a name: {names}")
    mode, fold_list = plan_folds(
        table, test=test, folds=folds, group_by=group_by, random_state=derived_seed(random_state, "folds")
    )
    # As fit judges its table, so that fit and evaluate agree (one noun, nouns of one object).
    check_learning_table(table if mode == "folds" else fold_list[0].learn, folds=mode == "folds")
    for fold in fold_list:
        _check_learnable(fold)
    axes = table.axes
    tasks = [(f, m) for f in range(len(fold_list)) for m in range(len(specs))]
    results: dict[tuple[int, int], tuple[Count, dict[str, Count], dict | None]] = {}
    parallel = Parallel(n_jobs=n_jobs, return_as="generator_unordered")
    outputs = parallel(delayed(_run_task)(f, m, fold_list[f], specs[m], axes, random_state) for f, m in tasks)
    for done, (f, m, output) in enumerate(outputs, start=1):
        results[f, m] = output
        if on_progress is not None:
            on_progress(done, len(tasks))
    model_results = summarise_models(specs, results, len(fold_list), axes)
    settings = {
        "mode": mode,
        "n_folds": len(fold_list),
        "group_by": group_by,
        "w_an": w_an,
        "w_na": w_na,
        "random_state": random_state,
        "data": table.source,
        "test": None if test is None else test.source,
        "models": [spec.name for spec in specs],
        "seeds": "folds and every (fold, model) task from streams of random_state (coconcepts.seeds.derived_seed)",
        "trials": "an object's rows are never split; their confidences (a baseline's decisions) are averaged "
        "and the object counts once",
        "versions": _versions(),
    }
    return EvaluationResult(
        settings,
        tuple(table.vocabulary().nouns),
        tuple(axis.name for axis in axes),
        tuple(fold.describe() for fold in fold_list),
        model_results,
        chance_rows(table if test is None else test, axes),
    )


def _check_learnable(fold: Fold) -> None:
    try:
        fold.learn.check_learnable()
    except DataError as exc:
        hint = " (try fewer folds)" if fold.name.startswith("fold") else ""
        raise DataError(
            f"the learning part of {fold.name} {exc.message}{hint}", file=exc.file, row=exc.row, column=exc.column
        ) from None


def _run_task(f: int, m: int, fold: Fold, spec: ModelSpec, axes, random_state):
    """Fit one model on one fold's learning rows; count its right answers on the test rows.

    A model with ``decision_scores`` (a baseline) is scored by its own decisions, any other by
    the argmax of its confidences. Warnings are counted, not shown; the time is the task's.
    """
    start = time.perf_counter()
    # The task is the unit of parallel work: anything parallel inside it (a grid search) runs
    # in this process, so that its warnings are counted here whatever the backend (Dask too).
    with (
        one_thread(),
        parallel_config(backend="sequential"),
        warnings.catch_warnings(record=True) as caught,
    ):
        warnings.simplefilter("always")
        # A stream per (fold, model), keyed by the model's name: a model's numbers do not depend
        # on which other models are compared, nor on the order the tasks run in.
        model = spec.make(derived_seed(random_state, "model", f, spec.name))
        learn = fold.learn
        fit_kwargs = {"modalities": learn.modalities}
        if "groups" in inspect.signature(model.fit).parameters:
            fit_kwargs["groups"] = fold.learn_groups
        model.fit(learn.features, learn.nouns.to_numpy(), learn.poles, **fit_kwargs)
        test = fold.test
        noun_scores, adjective_scores = scored_predictions(model, test.features, **spec.predict_params)
    counted = dict(getattr(model, "warnings_", {}))
    for warning in caught:
        message = str(warning.message).splitlines()[0]
        counted[message] = counted.get(message, 0) + 1
    objects = test.objects.to_numpy()
    nouns = noun_count(noun_scores.to_numpy(), list(noun_scores.columns), test.nouns.tolist(), objects)
    per_axis = axis_counts(adjective_scores, axes, test.poles, objects)
    chosen = getattr(model, "best_params_", None)
    if chosen is not None and hasattr(model, "agreement_"):
        # How stable the choice is: the share of the inner repeats that alone chose the same weights.
        chosen = chosen | {"agreement": model.agreement_, "n_repeats": int(model.n_repeats)}
    output = (nouns, per_axis, chosen, counted, time.perf_counter() - start)
    return f, m, output


def summarise_models(specs, results: dict, n_folds: int, axes) -> dict[str, ModelResult]:
    """Per model, the folds' noun and axis counts as summaries, its warnings and its time.

    ``results[f, m]`` is fold f's ``(noun count, {axis: count}, best params, warnings,
    seconds)`` for model m.
    """
    model_results = {}
    for m, spec in enumerate(specs):
        per_fold = [results[f, m] for f in range(n_folds)]
        axis_summaries = {axis.name: Summary.of([out[1][axis.name] for out in per_fold]) for axis in axes}
        axes_mean = tuple(_nanmean([out[1][axis.name].accuracy for axis in axes]) for out in per_fold)
        scored_pairs = tuple(sum(out[1][axis.name].total for axis in axes) for out in per_fold)
        right_pairs = tuple(sum(out[1][axis.name].correct for axis in axes) for out in per_fold)
        counted: dict[str, int] = {}
        for out in per_fold:
            for message, count in out[3].items():
                counted[message] = counted.get(message, 0) + count
        model_results[spec.name] = ModelResult(
            spec.name,
            Summary.of([out[0] for out in per_fold]),
            axis_summaries,
            Summary(axes_mean, scored_pairs, right_pairs),
            tuple(out[2] for out in per_fold),
            counted,
            float(sum(out[4] for out in per_fold)),
        )
    return model_results


def chance_rows(table: FeatureTable, axes) -> dict[str, dict[str, float]]:
    """The accuracy of guessing, per target: always the majority class, and a stratified guess.

    Computed from the class shares of the whole table, each object counted once (its first
    row), not fold by fold: under leave-one-out the left-out object's class is always the
    rarer one once it is removed, so a majority guess learned per fold scores 0 for a balanced
    pair. Majority: the largest share; stratified (guessing each class with its share): the sum
    of squared shares. The axes' mean is the mean over the axes, as for the models.

    Examples
    --------
    >>> import pandas as pd
    >>> table = FeatureTable.from_arrays(pd.DataFrame({"x": [0.0, 1, 2, 3]}), nouns=["a", "a", "a", "b"])
    >>> chance_rows(table, ())["chance: majority class"]["nouns"]
    0.75
    """
    first = ~table.objects.duplicated().to_numpy()

    def shares(values) -> np.ndarray:
        known = [v for v in values if v is not None and not (isinstance(v, float) and np.isnan(v))]
        if not known:
            return np.array([])
        _, counts = np.unique(np.asarray(known, dtype=str), return_counts=True)
        return counts / counts.sum()

    targets = {"nouns": shares(table.nouns.to_numpy()[first])}
    targets |= {axis.name: shares(table.poles[axis.name].to_numpy()[first]) for axis in axes}
    rows = {}
    for row, rule in (("chance: majority class", np.max), ("chance: stratified guess", lambda p: float(np.sum(p**2)))):
        values = {name: float(rule(p)) if len(p) else float("nan") for name, p in targets.items()}
        axis_values = [values[axis.name] for axis in axes if not np.isnan(values[axis.name])]
        values["axes' mean"] = float(np.mean(axis_values)) if axis_values else float("nan")
        rows[row] = values
    return rows


def _versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    found = {}
    for package in ("coconcepts", "numpy", "scipy", "scikit-learn", "pandas"):
        try:
            found[package] = version(package)
        except PackageNotFoundError:
            found[package] = "unknown"
    return found


def _nanmean(values: Sequence[float]) -> float:
    scored = [v for v in values if not np.isnan(v)]
    return float(np.mean(scored)) if scored else float("nan")
