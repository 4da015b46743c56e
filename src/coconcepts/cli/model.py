"""``coconcepts fit``, ``predict`` and ``show``: learn a model, use it, look inside it."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ._common import (
    check_output_file,
    console,
    count_of,
    err_console,
    fail,
    handle_errors,
    load_model_given,
    print_frame,
    progress_bar,
    require_rows,
)

__all__ = ["fit", "predict", "show"]

#: The relevance rules, for the help (kept in step with ``concepts.relevance.METHODS`` by a test).
RELEVANCE_RULES = "rgng, kmeans, gmm, threshold, tscore, fisher"

#: The named settings, for the help (kept in step with ``concepts.settings.SETTINGS`` by a test).
SETTING_NAMES = "paper, recommended, evidence, mahalanobis, targeted, axis-weights"

#: ``fit``'s setting when none is named: the one that met issue 26's goal on its twelve feature
#: sets, its weights cross-validated (docs/beyond_the_paper.md); ``--setting paper`` is the paper's.
FIT_SETTING = "axis-weights"

Schema = Annotated[Path | None, typer.Option(help="Schema mapping your own column names.")]
ModelFile = Annotated[Path, typer.Argument(help="A model written by 'coconcepts fit'.")]


@handle_errors
def fit(
    learn_csv: Annotated[Path, typer.Argument(help="Feature table to learn from (see the README).")],
    output: Annotated[Path, typer.Option("-o", "--output", help="Where to write the model (JSON).")],
    schema: Schema = None,
    setting: Annotated[
        str,
        typer.Option(
            "--setting",
            help=f"Named setting: {SETTING_NAMES} ('paper' is the paper exactly, as 'reproduce' fits it; "
            "docs/method.md says what each is). axis-weights chooses its weights by inner CV on the learning rows.",
        ),
    ] = FIT_SETTING,
    relevance: Annotated[
        str | None,
        typer.Option(help=f"Relevance rule: {RELEVANCE_RULES} (default: the setting's; given, every target's)."),
    ] = None,
    w_an: Annotated[
        float | None,
        typer.Option(
            help="Weight of adjectives in noun prediction (Eq. 4); default: the setting's (paper 0.2; "
            "axis-weights: cross-validated). Giving a weight fixes both."
        ),
    ] = None,
    w_na: Annotated[
        float | None,
        typer.Option(
            help="Weight of the noun in adjective prediction (Eq. 7); default: the setting's (paper 0.2; "
            "axis-weights: cross-validated, one per axis). Giving a weight fixes both."
        ),
    ] = None,
    seed: Annotated[int, typer.Option(help="Seed of the clusterers and of the weights' inner folds.")] = 0,
    jobs: Annotated[
        int,
        typer.Option(help="Processes scoring the weights' inner folds; default -1, every core. The model is the same."),
    ] = -1,
) -> None:
    """Learn noun and adjective prototypes and their co-occurrence from a feature table.

    When the table's split column marks rows, only its 'learn' rows are learned from. The
    default setting, axis-weights, chooses w_an and each axis's w_na by inner cross-validation
    on those rows (5 folds grouped by object, 5 groupings); --setting paper is the paper's
    method with its weights 0.2, the model 'reproduce' reports on.
    """
    from concurrent.futures.process import BrokenProcessPool

    from ..data.table_io import read_table
    from ..parallel import forked_call

    check_output_file(output, "-o")
    if jobs == 0:
        raise fail("--jobs must not be 0 (1 for one process, -1 for every core)")
    given = {"relevance": relevance, "w_an": w_an, "w_na": w_na}
    overrides = {key: value for key, value in given.items() if value is not None}
    # The table is read on another core while scikit-learn is imported here.
    reading = forked_call(read_table, learn_csv, schema=schema)
    from ..evaluation.setting_fit import fit_setting

    try:
        table = reading.result()
    except BrokenProcessPool:  # the reader was killed (out of memory?): read here, where errors are said
        table = read_table(learn_csv, schema=schema)
    with progress_bar() as progress:
        task = progress.add_task("choosing the weights: inner folds", total=None, visible=False)

        def on_progress(done: int, total: int) -> None:
            progress.update(task, completed=done, total=total, visible=True)

        fitted = fit_setting(
            table, setting=setting, random_state=seed, on_progress=on_progress, n_jobs=jobs, **overrides
        )
    model = fitted.model
    model.save(output)
    vocabulary = model.vocabulary_
    rows = int(model.noun_classifier_.statistics_.counts.sum())
    err_console.print(
        f"learned {count_of(len(vocabulary.nouns), 'noun')} and {count_of(len(vocabulary.axes), 'axis', 'axes')} "
        f"from {count_of(rows, 'row')}, {count_of(model.n_features_in_, 'feature')} -> {output}",
        highlight=False,
    )
    err_console.print(_weights_line(setting, fitted), highlight=False)


def _weights_line(setting: str, fitted) -> str:
    """What setting was fitted and where its weights came from (the paper's is one word away)."""
    model, search = fitted.model, fitted.search
    paper = "" if setting == "paper" else " (not the paper's: --setting paper fits the paper's, as 'reproduce' does)"
    if search is None:
        return f"setting {setting}{paper}: w_an {model.w_an:g}, w_na {model.w_na:g}"
    axes = ", ".join(f"{axis} {weight:g}" for axis, weight in search.axis_w_na_.items())
    return (
        f"setting {setting}{paper}: weights chosen by inner cross-validation on the learning rows "
        f"({search.n_splits_} inner folds): w_an {search.w_an_:g}; w_na per axis: {axes}"
    )


@handle_errors
def predict(
    model_json: ModelFile,
    data_csv: Annotated[Path, typer.Argument(help="Feature table of the objects to name.")],
    output: Annotated[Path | None, typer.Option("-o", "--output", help="Write CSV here instead of a table.")] = None,
    schema: Schema = None,
    perceptual: Annotated[bool, typer.Option(help="Perception only (s_perc), without co-occurrence.")] = False,
    split: Annotated[
        str | None,
        typer.Option("--split", help="Only the rows of this part of the table's split column: 'test' or 'learn'."),
    ] = None,
) -> None:
    """Name each object's noun and adjectives, with confidences.

    When the table knows some nouns or poles, the accuracy on them follows, each object counted
    once, per part of the table's split column: its 'learn' rows are marked, because a model
    that learned from them is not tested on them (--split test keeps the test rows only).
    """
    import pandas as pd

    from ..concepts.predictions import prediction_frame, write_predictions
    from ..data.table import SPLIT, SPLITS
    from ..data.table_io import read_table

    check_output_file(output, "-o")
    if split is not None and split not in SPLITS:
        raise fail(f"--split is 'test' or 'learn', not {split!r}")
    model = load_model_given(model_json, data_csv)
    table = read_table(data_csv, schema=schema)
    if split is not None:
        if SPLIT not in table.info:
            raise fail(f"{data_csv}: has no split column; --split {split} needs one")
        table = table.subset((table.info[SPLIT] == split).to_numpy())
    require_rows(table, "predict")
    frame = prediction_frame(model, table, combined=not perceptual)
    kind = "s_perc" if perceptual else "s_comb"
    if output is not None:
        write_predictions(frame, output)
        err_console.print(f"predicted {count_of(len(frame), 'object')} -> {output}", highlight=False)
        _print_accuracy(model, table, frame, kind, err_console)
        return
    shown = pd.DataFrame(index=frame["object"])
    if SPLIT in table.info:
        shown[SPLIT] = table.info[SPLIT].to_numpy()
    shown["noun"] = [f"{n} {c:.0%}" for n, c in zip(frame["noun"], frame["noun_confidence"], strict=True)]
    for axis in model.vocabulary_.axes:
        poles, confidences = frame[axis.name], frame[f"{axis.name}_confidence"]
        shown[axis.name] = [f"{p} {c:.0%}" for p, c in zip(poles, confidences, strict=True)]
    print_frame(shown, f"Predictions ({kind})", "object")
    _print_accuracy(model, table, frame, kind, console)


#: How the parts of a split column are named in the accuracy table.
_PARTS = {"test": "test rows", "learn": "learn rows", "": "unmarked rows"}


def _print_accuracy(model, table, frame, kind: str, to) -> None:
    """Accuracy per target where the table knows the answers, per part of its split column."""
    import numpy as np
    import pandas as pd

    from ..data.table import SPLIT
    from ..evaluation.scoring import prediction_counts

    if not (table.nouns.notna().any() or table.poles.notna().any(axis=None)):
        return
    parts = table.info[SPLIT].to_numpy() if SPLIT in table.info else np.full(len(table), "all", dtype=object)
    rows = {}
    for part in dict.fromkeys(parts):
        rows_of_part = parts == part
        counts = prediction_counts(
            frame[rows_of_part],
            model.vocabulary_.axes,
            table.nouns[rows_of_part].tolist(),
            table.poles[rows_of_part],
            table.objects[rows_of_part].to_numpy(),
        )
        cells = {name: f"{c.accuracy:.0%} ({c.correct}/{c.total})" if c.total else "" for name, c in counts.items()}
        rows[_PARTS.get(part, "all rows")] = cells
    table_of_counts = pd.DataFrame.from_dict(rows, orient="index").rename(columns={"noun": "nouns"})
    print_frame(table_of_counts, f"Accuracy ({kind}), each object counted once", "rows", console=to)
    if "learn" in set(parts):
        to.print("learn rows: no test of a model that learned them (--split test leaves them out)", highlight=False)


@handle_errors
def show(
    model_json: ModelFile,
    full: Annotated[
        bool, typer.Option("--full", help="Print every feature's '+', '-', '*' (the paper's Tables III, IV).")
    ] = False,
    as_json: Annotated[bool, typer.Option("--json", help="Print JSON instead of tables (every feature).")] = False,
    plot: Annotated[
        Path | None,
        typer.Option(
            "--plot", help="Also draw the relevance pictures into this file: PNG, SVG, PDF, JPEG... by its suffix."
        ),
    ] = None,
) -> None:
    """Print the prototypes (Tables III, IV) and the co-occurrence (Tables I, II).

    By default each prototype is summarised per modality: how many features are '+' (above the
    population), '-' (below) and '*' (not relevant), and its strongest relevant features (the
    standardised mean beside each); --full prints every feature's label, as the paper's tables do.
    """
    import json

    from ..concepts import prototype_strings as strings
    from ..concepts.fitted import load_fitted

    check_output_file(plot, "--plot")
    model = load_fitted(model_json)  # shows only: no scikit-learn to import (issue 27)
    if plot is not None:
        from ..plots import plot_relevance

        plot_relevance(model, plot)
        err_console.print(f"relevance pictures -> {plot}", highlight=False)
    counts, prototypes = model.cooccurrence_counts_, model.cooccurrence_prototypes_
    if as_json:
        data = {
            "noun_prototypes": strings.noun_prototype_frame(model).to_dict("index"),
            "adjective_prototypes": strings.adjective_prototype_frame(model).to_dict("index"),
            "cooccurrence_counts": counts.astype(int).to_dict("index"),
            "cooccurrence_prototypes": prototypes.to_dict("index"),
            "relevance_method": model.noun_classifier_.relevance_info_.method,
        }
        typer.echo(json.dumps(data, indent=1))
        return
    if full:
        print_frame(strings.noun_prototype_frame(model), "Noun prototypes (as Table III)", "noun")
        print_frame(strings.adjective_prototype_frame(model), "Adjective prototypes (as Table IV)", "adjective")
    else:
        kept = "; --full for every feature"
        print_frame(strings.noun_prototype_summary(model), f"Noun prototypes per modality (Table III{kept})", "noun")
        title = f"Adjective prototypes per modality (Table IV{kept})"
        print_frame(strings.adjective_prototype_summary(model), title, "adjective")
    print_frame(counts, "Co-occurrence counts (as Table I)", "noun")
    print_frame(prototypes, "Co-occurrence prototypes (as Table II)", "noun")
