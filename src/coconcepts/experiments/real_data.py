"""Sect. III of the paper on any feature table with nouns and axes (CY101, your own data).

:func:`reproduce_table` splits the table's objects into a learning and a test part, stratified
by noun and seeded (half of each noun's objects by default, as the paper's 20 + 20), runs every
experiment of the simulated run on them (:func:`.reproduction.run_reproduction`), repeats the
numbers of Figs. 5a and 5b and the test accuracies over grouped cross-validation folds of the
whole table (:func:`fold_numbers`), so that each has a spread, and writes the report.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np
import pandas as pd
from joblib import Parallel, delayed

from ..concepts.colearner import CoLearner
from ..data.atomic import atomic_write
from ..data.table import SPLIT, FeatureTable
from ..errors import DataError, ParameterError
from ..evaluation.scoring import scored_predictions
from ..evaluation.splits import grouped_splits
from ..parallel import one_thread
from ..seeds import derived_seed
from .learning_cv import quiet_fit
from .reproduction import (
    REPRODUCTION_DEFAULTS,
    STEPS,
    fig_5a_curve,
    fig_5b_curves,
    paper_games,
    run_reproduction,
    table_accuracies,
)
from .tables import NounOrder, frequent_combinations

__all__ = ["FOLDS", "fold_numbers", "learning_and_test_parts", "reproduce_table", "split_by_object"]

#: The progress stage of the folds (after the steps of :data:`.reproduction.STEPS`).
FOLDS = "folds"


def split_by_object(table: FeatureTable, test_size: float, *, seed: int = 0) -> tuple[FeatureTable, FeatureTable]:
    """A learning and a test part, by object, stratified by noun, seeded.

    Each noun gives ``floor(test_size * n)`` of its ``n`` objects to the test part; the
    remainder needed to reach ``round(test_size * N)`` test objects in all goes to nouns drawn
    at random (so CY101's five objects per noun split 2 + 3 or 3 + 2, 50 + 50 in all). A noun
    always keeps one learning object. All rows (trials) of an object go to the same part.

    Raises
    ------
    ParameterError
        If ``test_size`` is not strictly between 0 and 1, or draws no object for the test part
        (a size below one object, or every noun of one object, which it must keep to learn from).

    Examples
    --------
    >>> from coconcepts.data.synthetic import make_feature_table
    >>> from coconcepts.data.paper import table_i_labels
    >>> learn, test = split_by_object(make_feature_table(table_i_labels(), seed=0), 0.5, seed=0)
    >>> len(learn), len(test)
    (10, 10)
    """
    if not 0.0 < float(test_size) < 1.0:
        raise ParameterError(f"the test size must be a fraction strictly between 0 and 1, not {test_size!r}")
    rng = np.random.default_rng(derived_seed(seed, "learning and test parts"))
    first = ~table.objects.duplicated().to_numpy()
    objects = table.objects.to_numpy()[first]
    nouns = table.nouns.astype(object).fillna("").to_numpy()[first]
    per_noun = {noun: rng.permutation(objects[nouns == noun]) for noun in pd.unique(nouns)}
    quota = {noun: min(int(np.floor(test_size * len(o))), len(o) - 1) for noun, o in per_noun.items()}
    extra = round(test_size * len(objects)) - sum(quota.values())
    room = [noun for noun, o in per_noun.items() if quota[noun] < len(o) - 1]
    for noun in rng.permutation(np.array(room, dtype=object))[: max(extra, 0)]:
        quota[noun] += 1
    tested = {obj for noun, o in per_noun.items() for obj in o[: quota[noun]]}
    if not tested:
        # An empty test part would be written, and every accuracy on it would be undefined.
        if not room:
            raise ParameterError(
                f"every noun has one object only, which it keeps to learn from: no object of the "
                f"{len(objects)} is left for the test part"
            )
        raise ParameterError(
            f"a test size of {test_size:g} draws no object of the {len(objects)} for the test part "
            f"(a size above {0.5 / len(objects):.2g} draws one)"
        )
    in_test = table.objects.isin(tested).to_numpy()
    return table.subset(~in_test), table.subset(in_test)


def _one_fold(k: int, table: FeatureTable, test_rows: np.ndarray, settings: dict, baseline_factory) -> dict:
    in_test = np.zeros(len(table), dtype=bool)
    in_test[test_rows] = True
    learn, test = table.subset(~in_test), table.subset(in_test)
    try:
        learn.check_learnable()
    except DataError as exc:
        raise DataError(f"fold {k + 1}'s learning part: {exc.message} (try fewer folds)") from None
    weight = settings["table_weight"]
    with one_thread():
        model = quiet_fit(
            CoLearner(
                relevance=settings["relevance"],
                w_an=weight,
                w_na=weight,
                random_state=derived_seed(settings["seed"], "fold", k, "co-learner"),
            ),
            learn,
        )
        baseline = quiet_fit(baseline_factory(derived_seed(settings["seed"], "fold", k, "svm")), learn)
        noun_perc, adjective_perc = model.perceptual_scores(test.features)
        per_seed, clean = fig_5b_curves(
            model,
            test,
            settings["weights"],
            settings["corruption_probability"],
            settings["n_corruption_seeds"],
            derived_seed(settings["seed"], "fold", k, "corruptions"),
        )
        accuracy = {
            "s_perc": table_accuracies(noun_perc, adjective_perc, test, model),
            "s_comb": table_accuracies(
                *model.combined_scores(noun_perc, adjective_perc, w_an=weight, w_na=weight), test, model
            ),
            "svm": table_accuracies(
                *(scores.to_numpy() for scores in scored_predictions(baseline, test.features)),
                test,
                model,
            ),
        }
        fig_5a = fig_5a_curve(model, test, settings["weights"])
    return {
        "test_objects": sorted(pd.unique(test.objects.to_numpy()).tolist()),
        "test_accuracy": accuracy,
        "fig_5a": fig_5a,
        "fig_5b": {"mean": per_seed.mean(axis=0).tolist(), "clean": clean},
    }


def _mean_std(dicts: list[dict]) -> dict:
    frame = pd.DataFrame(dicts, dtype=float)
    return {"mean": frame.mean().to_dict(), "std": frame.std(ddof=0).to_dict()}


def fold_numbers(
    table: FeatureTable,
    settings: dict,
    *,
    n_folds: int,
    baseline_factory: Callable[[int], object],
    n_jobs: int = 1,
    on_fold: Callable[[int], None] | None = None,
) -> dict:
    """The test accuracies and Figs. 5a, 5b over ``n_folds`` grouped folds of the whole table.

    Folds are by object, stratified by noun (:func:`~coconcepts.evaluation.splits.grouped_splits`,
    seeded from ``settings["seed"]``); each fold learns a co-learner and an SVM from the other
    folds. ``settings`` holds ``seed``, ``relevance``, ``table_weight``, ``weights``,
    ``corruption_probability`` and ``n_corruption_seeds``.

    Returns
    -------
    dict
        ``n_folds``, ``folds`` (each fold's numbers), and mean and std over folds (population
        std) of ``test_accuracy`` (per method: nouns, each axis, overall), ``fig_5a`` (per weight)
        and ``fig_5b`` (the corrupted mean and the clean accuracy, per weight).
    """
    splits = grouped_splits(
        table.nouns.to_numpy(), table.objects.to_numpy(), n_folds, random_state=derived_seed(settings["seed"], "folds")
    )
    jobs = (
        delayed(_one_fold)(k, table, test_rows, settings, baseline_factory) for k, (_, test_rows) in enumerate(splits)
    )
    folds = []
    for done, fold in enumerate(Parallel(n_jobs=n_jobs, return_as="generator")(jobs), 1):
        folds.append(fold)
        if on_fold is not None:
            on_fold(done)
    n_weights = len(settings["weights"])
    test_accuracy = {
        method: _mean_std(
            [{"nouns": f["test_accuracy"][method]["nouns"], **f["test_accuracy"][method]["adjectives"]} for f in folds]
        )
        for method in ("s_perc", "s_comb", "svm")
    }
    fig_5a = [_mean_std([f["fig_5a"][w] for f in folds]) for w in range(n_weights)]
    corrupted = np.array([f["fig_5b"]["mean"] for f in folds])
    clean = np.array([f["fig_5b"]["clean"] for f in folds])
    return {
        "n_folds": len(splits),
        "folds": folds,
        "test_accuracy": test_accuracy,
        "fig_5a": {"mean": [p["mean"] for p in fig_5a], "std": [p["std"] for p in fig_5a]},
        "fig_5b": {
            "mean": corrupted.mean(axis=0).tolist(),
            "std": corrupted.std(axis=0).tolist(),
            "clean_mean": clean.mean(axis=0).tolist(),
            "clean_std": clean.std(axis=0).tolist(),
        },
    }


def learning_and_test_parts(
    table: FeatureTable, test_size: float | None = None, *, seed: int = 0
) -> tuple[FeatureTable, FeatureTable, str]:
    """The learning and the test part of ``table``, and a sentence saying how they were made.

    Without ``test_size``, a table whose split column marks both ``learn`` and ``test`` rows is
    cut along it; otherwise :func:`split_by_object` draws ``test_size`` (0.5 when not given) of
    each noun's objects for the test part, and the table's split column is dropped from both
    parts (kept, it would still mark some learning rows ``test``, and ``fit`` would learn from
    the others only); the sentence says so.

    Examples
    --------
    >>> from coconcepts.data.synthetic import make_feature_table
    >>> from coconcepts.data.paper import table_i_labels
    >>> learn, test, rule = learning_and_test_parts(make_feature_table(table_i_labels(), seed=0))
    >>> len(learn), len(test), rule
    (10, 10, "0.5 of each noun's objects drawn for the test part (seeded)")
    """
    if test_size is None and SPLIT in table.info:
        split = table.info[SPLIT]
        if (split == "learn").any() and (split == "test").any():
            table.learning_rows()  # refuses a noun of the test rows that no learning row has
            learn, test = table.split()
            left = len(table) - len(learn) - len(test)
            rule = "the table's own split column"
            if left:
                rule += f" ({left} row{'s' if left > 1 else ''} marked neither left out)"
            return learn, test, rule
    size = 0.5 if test_size is None else test_size
    dropped = SPLIT in table.info
    if dropped:
        table = replace(table, info=table.info.drop(columns=SPLIT))
    learn, test = split_by_object(table, size, seed=seed)
    rule = f"{size:g} of each noun's objects drawn for the test part (seeded)"
    return learn, test, rule + ("; the table's own split column was dropped" if dropped else "")


def _games(table: FeatureTable) -> list[dict]:
    games = frequent_combinations(table)
    adjectives = set(table.vocabulary().adjectives)
    paper = paper_games()
    if all(set(game["adjectives"]) <= adjectives for game in paper):
        games = paper + games
    return games


def reproduce_table(
    table: FeatureTable,
    out_dir: str | Path,
    *,
    test_size: float | None = None,
    n_folds: int = 5,
    table_v_folds: int = 5,
    seed: int = 0,
    relevance: str = "rgng",
    n_corruption_seeds: int = 50,
    weights=None,
    noun_order: NounOrder | None = None,
    n_jobs: int = 1,
    on_progress: Callable[[str, int, int | None], None] | None = None,
) -> dict:
    """Run the paper's Sect. III on a feature table and write its report into ``out_dir``.

    Parameters
    ----------
    table : FeatureTable
        Objects with a noun each and at least one adjective axis.
    out_dir : path-like
        Gets ``report.md``, ``fig5a.png``, ``fig5b.png``, ``results.json``, ``model.json`` (the
        model of the learning part) and ``split.csv`` (which object went where).
    test_size : float, optional
        Share of each noun's objects in the test part; by default the table's own ``split``
        column when it marks learning and test rows, else 0.5.
    n_folds : int
        Grouped folds of the whole table for the spreads (CY101: 5 folds test one object of
        every noun each).
    table_v_folds : int
        Folds of Table V's cross-validation of the learning part (the paper's 5).
    seed, relevance, n_corruption_seeds, weights, noun_order, n_jobs
        As for :func:`.reproduction.run_reproduction`.
    on_progress : callable, optional
        ``on_progress(stage, done, total)``: :data:`~.pipeline.COMPILING` on the first run after
        an install, the experiments' steps, then :data:`FOLDS`.

    Returns
    -------
    dict
        The results (as ``results.json``), with ``"written"``: the paths of the files.

    Raises
    ------
    DataError
        A table without nouns or axes, or a part or fold without an example of some pole.
    ParameterError
        A bad ``test_size`` or ``n_folds``.
    """
    from ..evaluation.baselines import SVMBaseline
    from .pipeline import compile_ahead
    from .report_real import write_real_report

    if table.poles.shape[1] == 0:
        raise DataError("has no adjective axis (no 'axis:<pole>-<pole>' column)", file=table.source)
    table.check_learnable()
    report = on_progress or (lambda stage, done, total: None)
    learn, test, split_rule = learning_and_test_parts(table, test_size, seed=seed)
    learn.check_learnable()
    compile_ahead(report)
    weights = REPRODUCTION_DEFAULTS["weights"] if weights is None else [float(w) for w in weights]
    steps = iter(range(1, len(STEPS) + 1))
    results, model = run_reproduction(
        learn,
        test,
        baseline_factory=lambda s: SVMBaseline(random_state=s),
        seed=seed,
        relevance=relevance,
        weights=weights,
        n_corruption_seeds=n_corruption_seeds,
        table_v_folds=table_v_folds,
        games=_games(table),
        noun_order=noun_order,
        n_jobs=n_jobs,
        on_step=lambda name: report(f"experiments: {name}", next(steps), len(STEPS)),
    )
    report(FOLDS, 0, n_folds)
    results["folds"] = fold_numbers(
        table,
        results["settings"],
        n_folds=n_folds,
        baseline_factory=lambda s: SVMBaseline(random_state=s),
        n_jobs=n_jobs,
        on_fold=lambda done: report(FOLDS, done, n_folds),
    )
    results["settings"] |= {
        "data": table.source,
        "split": split_rule,
        "test_size": test_size,
        "n_objects": int(table.objects.nunique()),
    }
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    model.save(out / "model.json")
    parts = pd.DataFrame({"object": pd.unique(table.objects.to_numpy())}).assign(
        part=lambda f: np.where(f["object"].isin(set(test.objects)), "test", "learn")
    )
    with atomic_write(out / "split.csv") as handle:
        parts.to_csv(handle, index=False, lineterminator="\n")
    written = [*write_real_report(results, out), out / "model.json", out / "split.csv"]
    return results | {"written": [str(path) for path in written]}
