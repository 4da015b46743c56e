"""``coconcepts reproduce``: the paper's whole experiment, on the simulated world or a feature table."""

from __future__ import annotations

from pathlib import Path

import typer

from ._common import DASK_HELP, check_output_folder, check_test_objects, err_console, fail, handle_errors, progress_bar

__all__ = ["reproduce"]


@handle_errors
def reproduce(
    out: Path = typer.Option(Path("report"), "--out", help="Folder for the report, figures and data."),
    seed: int = typer.Option(0, min=0, help="Seed of the world, the clusterers, the SVM and the corruptions."),
    jobs: int = typer.Option(2, "--jobs", help="Parallel workers (joblib); the numbers do not depend on it."),
    relevance: str = typer.Option("rgng", help="Relevance clusterer of the prototypes."),
    corruption_seeds: int = typer.Option(50, min=1, help="Corruptions averaged in Fig. 5b."),
    sweep_points: int = typer.Option(21, min=2, help="Weights from 0 to 1 in Figs. 5a and 5b."),
    dask: str | None = typer.Option(None, "--dask", help=DASK_HELP),
    data: Path | None = typer.Option(
        None, "--data", help="Run on this feature table (CSV) instead of the simulated world."
    ),
    test_size: float | None = typer.Option(
        None,
        "--test-size",
        help="With --data: share of each noun's objects tested (default: the table's split, or 0.5).",
    ),
    folds: int = typer.Option(5, "--folds", min=2, help="With --data: grouped folds of the table for the spreads."),
    sensors: str | None = typer.Option(
        None, "--sensors", help="The simulated world's sensors: icub (default), kinect or ideal."
    ),
    test_objects: str | None = typer.Option(
        None,
        "--test-objects",
        help="The simulated test objects: as_learning (each noun's five of its learning objects' kinds; icub's) "
        "or varied (kinds rare or absent in learning among them; ideal's and kinect's). Default: the sensors' own.",
    ),
    seeds: int | None = typer.Option(
        None,
        "--seeds",
        min=1,
        help="Worlds for the spread of Figs. 5a and 5b: --seed and the next SEEDS - 1, each about half a run "
        "more (default 5; 1: this world only).",
    ),
    paper_reading: bool = typer.Option(
        False,
        "--paper-reading",
        help="Also report the prototypes learned on the features as perceived, neither centred nor scaled (the "
        "paper's reading): their '+' / '-' / '*' counts and perception's confidence beside ours. (Figs. 5a and 5b "
        "at the paper's confidence are in every report.)",
    ),
) -> None:
    """Simulate the 40 objects, perceive them, learn, evaluate as Sect. III does, and report.

    Writes OUT/report.md (every table and figure beside the paper's numbers), OUT/fig5a.png,
    OUT/fig5b.png, OUT/results.json, and the data it made: OUT/recordings/,
    OUT/features.csv and OUT/model.json. With --data TABLE.csv it runs the same experiments on
    that table instead (learning and test parts by object, and grouped folds for the spreads),
    writing OUT/report.md, the figures, OUT/results.json, OUT/model.json and OUT/split.csv.
    """
    from ..experiments.pipeline import MAIN_JOB_WORLDS
    from ..experiments.pipeline import reproduce as run
    from ..parallel import parallel_backend

    if data is None and test_size is not None:
        raise fail("--test-size applies to --data only; the simulated world has its own test objects")
    if data is not None and sensors is not None:
        raise fail("--sensors applies to the simulated world only, not to --data")
    if data is not None and test_objects is not None:
        raise fail("--test-objects applies to the simulated world only, not to --data")
    if data is not None and seeds is not None:
        raise fail("--seeds applies to the simulated world only; with --data, --folds gives the spread")
    if data is not None and paper_reading:
        raise fail("--paper-reading applies to the simulated world only, not to --data")

    check_test_objects(test_objects)
    check_output_folder(out, "--out")
    with progress_bar() as progress, parallel_backend(dask):
        tasks: dict[str, int] = {}

        def on_progress(stage: str, done: int, total: int | None) -> None:
            key, _, step = stage.partition(": ")
            if key not in tasks:
                tasks[key] = progress.add_task(key, total=total)
            progress.update(tasks[key], completed=done, total=total, description=step or key)

        if data is None:
            results = run(
                out,
                seed=seed,
                sensors=sensors,
                relevance=relevance,
                n_corruption_seeds=corruption_seeds,
                sweep_points=sweep_points,
                noun_order=_guess_order,
                n_seeds=MAIN_JOB_WORLDS if seeds is None else seeds,
                paper_reading=paper_reading,
                test_objects=test_objects,
                n_jobs=jobs,
                on_progress=on_progress,
            )
        else:
            results = _run_on_table(
                data, out, seed, relevance, corruption_seeds, sweep_points, test_size, folds, jobs, on_progress
            )
    err_console.print("wrote " + ", ".join(results["written"]), highlight=False)
    ta = results["test_accuracy"]
    err_console.print(
        f"test set: nouns s_perc {ta['s_perc']['nouns']:.0%}, SVM {ta['svm']['nouns']:.0%}; "
        f"adjectives s_perc {ta['s_perc']['adjectives']['overall']:.0%}, "
        f"s_comb {ta['s_comb']['adjectives']['overall']:.0%}, SVM {ta['svm']['adjectives']['overall']:.0%}",
        highlight=False,
    )


def _guess_order(model, adjectives) -> list[str]:
    """Table VIII's order of tied nouns: ``coconcepts guess --by c_n``'s (c_n first, ties by probability)."""
    from ..game.guess import rank_nouns

    return [score.noun for score in rank_nouns(model, adjectives, by="c_n")]


def _run_on_table(data, out, seed, relevance, corruption_seeds, sweep_points, test_size, folds, jobs, on_progress):
    from ..data.table_io import read_table
    from ..experiments.pipeline import sweep_weights
    from ..experiments.real_data import reproduce_table

    return reproduce_table(
        read_table(data),
        out,
        test_size=test_size,
        n_folds=folds,
        seed=seed,
        relevance=relevance,
        n_corruption_seeds=corruption_seeds,
        weights=sweep_weights(sweep_points),
        noun_order=_guess_order,
        n_jobs=jobs,
        on_progress=on_progress,
    )
