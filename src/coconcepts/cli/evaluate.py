"""``coconcepts evaluate``: the co-learner beside the SVM and plain baselines, on any table."""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Annotated

import typer

from ..errors import ParameterError
from ._common import DASK_HELP, check_output_file, console, err_console, handle_errors, print_wide, progress_bar
from .model import RELEVANCE_RULES, SETTING_NAMES

#: The baselines' short names, for the help (kept in step with evaluation.baseline_set by a test).
BASELINE_KEYS = "svm, logreg, lda, knn, nc, gnb, forest"

__all__ = ["evaluate", "in_our_words", "result_table", "seed_note"]

#: ``--folds loo``: leave one group out (``coconcepts.evaluation.folds.LEAVE_ONE_OUT``).
LEAVE_ONE_OUT = "loo"


def parse_folds(text: str | None) -> int | str | None:
    """``--folds``: a number of folds, or ``loo`` for leave-one-group-out."""
    if text is None:
        return None
    text = text.strip().lower()
    if text == LEAVE_ONE_OUT:
        return LEAVE_ONE_OUT
    try:
        return int(text)
    except ValueError:
        raise ParameterError(f"--folds is a number of folds or {LEAVE_ONE_OUT!r}, not {text!r}") from None


#: Other libraries' warnings that ``evaluate`` counts, each said once in our words (the start of
#: the library's message -> what it means here).
OUR_WORDS = {
    # scikit-learn's NearestCentroid, in two sentences run together ("...deviation.Inputs within...").
    "self.within_class_std_dev_ has at least 1 zero standard deviation": (
        "NearestCentroid: a feature is constant within a class (its within-class deviation is 0)"
    ),
}


def in_our_words(message: str) -> str:
    """A model's warning as ``evaluate`` prints it: a known one in our words, any other as it came.

    Examples
    --------
    >>> in_our_words("self.within_class_std_dev_ has at least 1 zero standard deviation.Inputs within ...")
    'NearestCentroid: a feature is constant within a class (its within-class deviation is 0)'
    >>> in_our_words("Stochastic Optimizer: Maximum iterations reached.The fit may be poor.")
    'Stochastic Optimizer: Maximum iterations reached. The fit may be poor.'
    """
    for start, ours in OUR_WORDS.items():
        if message.startswith(start):
            return ours
    # Sentences that another library joined without a space (one message per line above).
    return re.sub(r"(?<=[a-z)])\.(?=[A-Z])", ". ", message)


def _cell(summary) -> str:
    """``mean ± std`` over folds, or under leave-one-out ``pooled [low, high]`` (95 % Wilson)."""
    if summary.one_object_per_fold:
        low, high = summary.interval
        return f"{summary.pooled:.2f} [{low:.2f}, {high:.2f}]"
    return _mean_std(summary.mean, summary.std)


def _mean_std(mean: float | None, std: float | None) -> str:
    if mean is None or (isinstance(mean, float) and math.isnan(mean)):
        return "–"
    if std is None or (isinstance(std, float) and math.isnan(std)):
        return f"{mean:.2f}"
    return f"{mean:.2f} ± {std:.2f}"


def result_table(result, width: int | None = None):
    """Rows = models, then the chance rows; columns = nouns, each axis, the axes' mean.

    Cells are "mean ± std" over folds, or, when every fold tests one object (leave-one-out),
    the pooled accuracy with its 95 % interval. The axes' mean is the mean of the axis columns
    shown (its spread: of the per-fold means). Each cell stays on one line when ``width`` (the
    console's) allows; else cells wrap too.
    """
    from rich.table import Table

    settings = result.settings
    if settings["mode"] == "folds":
        how = f"{settings['n_folds']} folds grouped by {settings['group_by']}"
    elif settings["mode"] == "split":
        how = "learn rows against test rows (split column)"
    else:
        how = f"test table {settings['test']}"
    loo = any(model.nouns.one_object_per_fold for model in result.models.values())
    if settings["mode"] != "folds":
        reading = "one test part, no spread"
    else:
        reading = "pooled accuracy [95% interval]" if loo else "mean ± std over folds"
    table = Table(title=f"Accuracy ({reading}), {how}, seed {settings['random_state']}", title_justify="left")
    columns = ("nouns", *result.axes, "axes' mean")
    one_line = width is None or width >= 20 + len(columns) * (18 if loo else 14)
    table.add_column("model", overflow="fold")
    for column in columns:
        table.add_column(column, justify="right", overflow="fold", min_width=(17 if loo else 11) if one_line else None)
    for name, model in result.models.items():
        cells = [_cell(model.nouns), *(_cell(model.axes[axis]) for axis in result.axes)]
        spread = float("nan") if loo else model.axes_mean.std
        cells.append(_mean_std(model.axes_mean_value(), spread))
        table.add_row(name, *cells)
    for name, values in result.chance.items():
        table.add_row(name, *[_mean_std(values.get(column), None) for column in columns], style="dim")
    return table


def seed_note(result) -> str | None:
    """Why the co-learner rows of one test part differ from ``predict`` after ``fit --seed``.

    Every (fold, model) task has a seed of its own drawn from ``--seed``
    (:func:`coconcepts.seeds.derived_seed`), so that no row depends on another; ``fit --setting
    paper --seed`` and ``reproduce --seed`` fit their co-learner with the seed itself. On the same two tables
    the co-learner rows are then another draw of RGNG's clusters, and the command says so
    (issue 25: each command says why its number differs). None under folds, which neither
    ``predict`` nor the report has, and without a co-learner row.
    """
    settings = result.settings
    if settings["mode"] == "folds" or not any(name.startswith("co-learner") for name in result.models):
        return None
    seed = settings["random_state"]
    svm = "; the SVM row is seeded as the report's SVM (the same numbers)" if "SVM" in result.models else ""
    return (
        f"co-learner rows: each row's co-learner is seeded by a stream of its own drawn from --seed {seed} "
        "(coconcepts.seeds), so that no row depends on another; `coconcepts fit --setting paper --seed "
        f"{seed}` and `coconcepts reproduce --seed {seed}` fit theirs with {seed} itself, so `predict` and "
        "the report's s_perc and s_comb rows are another draw of RGNG's clusters (the same method) and may "
        f"differ from these rows{svm}"
    )


def _chosen(params: dict) -> str:
    """One fold's choice: ``recommended (0, 0.2) 4/5`` (setting, weights, inner repeats that agree)."""
    text = (f"{params['setting']} " if "setting" in params else "") + f"({params['w_an']:g}, {params['w_na']:g})"
    if "targets" in params:  # nouns' candidate, then each axis's initial
        targets = dict(params["targets"])
        text = f"{targets.pop('nouns')}/{''.join(name[0] for name in targets.values())} " + text
    if "axis_w_na" in params:  # each axis's own w_na, in the axes' order
        text += " axes " + "/".join(f"{w:g}" for w in params["axis_w_na"].values())
    if "agreement" in params:
        text += f" {round(params['agreement'] * params['n_repeats'])}/{params['n_repeats']}"
    return text


@handle_errors
def evaluate(
    data_csv: Annotated[Path, typer.Argument(help="Feature table (see the README).")],
    test: Annotated[Path | None, typer.Option("--test", help="Score on this table after learning from DATA.")] = None,
    folds: Annotated[
        str | None,
        typer.Option("--folds", help=f"Grouped cross-validation: K folds, or '{LEAVE_ONE_OUT}' (one group out)."),
    ] = None,
    group_by: Annotated[
        str, typer.Option("--group-by", help="What folds never split: 'object' or a meta:/info column.")
    ] = "object",
    w_an: Annotated[
        float | None,
        typer.Option(help="Weight of adjectives in noun prediction (Eq. 4), s_comb row (0.2, or the setting's)."),
    ] = None,
    w_na: Annotated[
        float | None,
        typer.Option(help="Weight of the noun in adjective prediction (Eq. 7), s_comb row (0.2, or the setting's)."),
    ] = None,
    seed: Annotated[int, typer.Option(help="Seed of the folds and the models.")] = 0,
    jobs: Annotated[
        int, typer.Option(help="Parallel (fold, model) tasks; default -1, every core. The numbers do not change.")
    ] = -1,
    dask: Annotated[str | None, typer.Option("--dask", help=DASK_HELP)] = None,
    json_out: Annotated[Path | None, typer.Option("--json", help="Also write every number here (JSON).")] = None,
    schema: Annotated[Path | None, typer.Option(help="Schema mapping your own column names.")] = None,
    relevance: Annotated[
        str | None,
        typer.Option(help=f"Relevance rule of the co-learner rows: {RELEVANCE_RULES} (default: the co-learner's)."),
    ] = None,
    settings: Annotated[
        str | None,
        typer.Option(
            "--settings",
            help=f"Named settings side by side ({SETTING_NAMES}), e.g. "
            "'paper,recommended'; 'per-target' adds the row whose nouns and axes each choose their classifier by "
            "inner CV (docs/beyond_the_paper.md).",
        ),
    ] = None,
    baselines: Annotated[
        str,
        typer.Option(
            "--baselines",
            help=f"Baselines beside the co-learner, comma-separated: {BASELINE_KEYS}; each in a pipeline "
            "with its scaling fitted per fold and its hyper-parameters by inner grouped CV. 'default': all but "
            "forest, those that finish within a few minutes on CY101 on 2 cores (forest, 300 extra trees, alone "
            "takes about 20 CPU-minutes there); 'all' for every one; 'none' for none.",
        ),
    ] = "default",
    inner_repeats: Annotated[
        int,
        typer.Option(
            "--inner-repeats", help="Groupings of the learning objects into 5 inner folds for the cross-validated w."
        ),
    ] = 5,
    weight_rule: Annotated[
        str,
        typer.Option(
            "--weight-rule",
            help="How the cross-validated w is read off the inner folds, all repeats pooled: 'best' (of highest "
            "accuracy, the smaller on a tie) or 'one-se' (the smallest within one standard error of the best).",
        ),
    ] = "best",
) -> None:
    """Compare the co-learner with strong baselines on a feature table, with chance beside them.

    Rows: the co-learner at s_perc, at s_comb with fixed weights and with weights chosen by
    inner cross-validation; the baselines (scored by their own predict); the chance of
    guessing the majority class and of a stratified guess (class shares of the whole table).
    Columns: noun and per-axis accuracy, mean ± std over folds that never split an object
    (under leave-one-out, the pooled accuracy and its 95 % interval), and the axes' mean (the
    mean of the axis columns).

    Several rows (trials) of one object are never split across folds; at scoring, their
    confidences (a baseline's decisions) are averaged and the object counts once.

    Without --test or --folds, a table with a split column learns on its 'learn' rows and
    is scored on its 'test' rows; any other table gets 5 folds grouped by object.

    With --settings, the three co-learner rows come once per setting (the fixed weights: each
    setting's own, unless --w-an or --w-na are given), and with two settings or more a row
    whose setting and weights inner cross-validation chooses. Warnings of the models are
    counted and summarised once.

    The cross-validated w: 5 inner folds of the learning objects, over --inner-repeats
    groupings pooled, read by --weight-rule; the weights of every fold are printed with how
    many repeats, alone, chose the same.
    """
    import json

    from ..concepts.relevance import METHODS
    from ..data.atomic import atomic_write
    from ..data.table_io import read_table
    from ..evaluation import default_models, evaluate_table
    from ..evaluation.baseline_set import BASELINES, DEFAULT_BASELINES, resolve_baselines
    from ..evaluation.models import setting_models
    from ..parallel import parallel_backend

    check_output_file(json_out, "--json")
    n_folds = parse_folds(folds)
    if test is not None and n_folds is not None:
        raise ParameterError("give --test or --folds, not both")
    if jobs == 0:
        raise ParameterError("--jobs must not be 0 (1 for one process, -1 for every core)")
    from ..evaluation.weight_choice import RULES

    if inner_repeats < 1:
        raise ParameterError(f"--inner-repeats must be at least 1, not {inner_repeats}")
    if weight_rule not in RULES:
        raise ParameterError(f"--weight-rule must be one of {', '.join(RULES)}, not {weight_rule!r}")
    search = {"inner_repeats": inner_repeats, "weight_rule": weight_rule}
    if relevance is not None and relevance not in METHODS:
        raise ParameterError(f"--relevance must be one of {', '.join(METHODS)}, not {relevance!r}")
    extra = None if relevance is None else {"relevance": relevance}
    names = None if settings is None else [name.strip() for name in settings.split(",") if name.strip()]
    wanted = baselines.strip()
    named = {"none": (), "default": DEFAULT_BASELINES, "all": tuple(BASELINES)}
    chosen_baselines = named.get(wanted, wanted)
    fixed_an, fixed_na = 0.2 if w_an is None else w_an, 0.2 if w_na is None else w_na
    if names is None:
        models = default_models(fixed_an, fixed_na, colearner_params=extra, baselines=chosen_baselines, **search)
    else:
        models = setting_models(names, w_an, w_na, colearner_params=extra, baselines=chosen_baselines, **search)
    table = read_table(data_csv, schema=schema)
    test_table = None if test is None else read_table(test, schema=schema)
    with progress_bar() as progress:
        task = progress.add_task("evaluating", total=None)

        def on_progress(done: int, total: int) -> None:
            progress.update(task, completed=done, total=total)

        with parallel_backend(dask):
            result = evaluate_table(
                table,
                test=test_table,
                folds=n_folds,
                group_by=group_by,
                w_an=fixed_an,
                w_na=fixed_na,
                random_state=seed,
                n_jobs=jobs,
                on_progress=on_progress,
                models=models,
            )
    print_wide(result_table(result, console.width if console.is_terminal else None))
    if result.warnings:
        total = sum(result.warnings.values())
        worst = sorted(result.warnings.items(), key=lambda item: -item[1])[:3]
        listed = "; ".join(f"{count} x {in_our_words(message)}" for message, count in worst)
        err_console.print(f"{total} warnings of the models (counted, not shown one by one): {listed}", highlight=False)
    for name, model in result.models.items():
        chosen = [params for params in model.best_params if params is not None and "w_an" in params]
        if chosen:
            weights = ", ".join(_chosen(p) for p in chosen)
            what = "setting (w_an, w_na)" if "setting" in chosen[0] else "(w_an, w_na)"
            if "targets" in chosen[0]:
                what = "nouns' candidate/axes' initials (w_an, w_na)"
            agree = ""
            if "agreement" in chosen[0]:
                share = sum(p["agreement"] for p in chosen) / len(chosen)
                repeats = chosen[0]["n_repeats"]
                agree = f", with how many of {repeats} inner repeats alone chose the same ({share:.0%} in all)"
            err_console.print(f"{name}: {what} chosen per fold{agree}: {weights}", highlight=False)
    note = seed_note(result)
    if note is not None:
        err_console.print(note, highlight=False)
    if json_out is not None:
        from ..concepts.colearner import CoLearner
        from ..concepts.settings import setting_params

        data = result.to_dict()
        data["settings"]["relevance"] = relevance or (
            CoLearner().relevance
            if names is None
            else {name: setting_params(name)["relevance"] if name != "per-target" else "per target" for name in names}
        )
        data["settings"]["colearner_settings"] = names
        data["settings"]["baselines"] = [b.key for b in resolve_baselines(chosen_baselines)]
        data["settings"]["inner_cv"] = 5
        data["settings"] |= search
        with atomic_write(json_out) as handle:
            json.dump(data, handle, indent=1)
            handle.write("\n")
        err_console.print(f"results -> {json_out}", highlight=False)
