"""Feature tables made from others: ``convert-cy101`` (the CY101 files in, one table out) and
``split`` (one table in, its learning and test parts out)."""

from __future__ import annotations

import os
from pathlib import Path

import typer

from ..errors import ParameterError
from ._common import check_output_file, console, count_of, err_console, handle_errors

__all__ = ["convert_cy101", "split"]


@handle_errors
def convert_cy101(
    data_dir: Path = typer.Argument(..., help="The CY101 folder (cy101_trials.csv and its companions)."),
    output: Path = typer.Option(Path("cy101_objects.csv"), "-o", "--output", help="The feature table to write."),
    per: str = typer.Option("object", "--per", help="One row per 'object' (trials averaged) or per 'trial'."),
    axis: list[str] | None = typer.Option(
        None, "--axis", help="An axis to keep (repeat it); default: every axis with enough objects."
    ),
    min_per_pole: int = typer.Option(5, "--min-per-pole", help="Fewest objects a pole may have."),
    paper_modalities: bool = typer.Option(
        False, "--paper-modalities", help="Group features as visual/audio/haptic/proprioceptive."
    ),
) -> None:
    """Read CY101 (or a data set laid out like it) into the feature table convention.

    Nouns are the categories; adjective axes come from the MOSAIC property table, with an
    unknown pole left empty (never read from the 0/1 word columns). See docs/cy101.md.
    """
    from ..data.cy101 import PAPER_MODALITIES, load_cy101
    from ..data.table_io import write_table

    check_output_file(output, "-o")
    if per not in ("object", "trial"):
        raise ParameterError(f"--per is 'object' or 'trial', not {per!r}")
    if not data_dir.is_dir():
        raise ParameterError(f"{data_dir}: not a folder")
    table = load_cy101(
        data_dir,
        per=per,
        axes=axis or None,
        min_per_pole=min_per_pole,
        modality_map=PAPER_MODALITIES if paper_modalities else None,
    )
    write_table(table, output)
    for name in table.poles.columns:
        known = table.poles[name].dropna()
        counts = known.groupby(table.objects[known.index]).first().value_counts()
        poles = ", ".join(f"{pole} {int(counts.get(pole, 0))}" for pole in name.split("-"))
        unknown = table.objects.nunique() - int(counts.sum())
        err_console.print(f"  {name}: {poles}, unknown {unknown} objects", highlight=False)
    console.print(
        f"wrote {count_of(len(table), 'row')} ({count_of(table.objects.nunique(), 'object')}, "
        f"{count_of(table.nouns.nunique(), 'noun')}, {count_of(len(table.feature_names), 'feature')}, "
        f"{count_of(len(table.poles.columns), 'axis', 'axes')}) to {output}",
        highlight=False,
        soft_wrap=True,
    )


def _same_file(a: Path, b: Path) -> bool:
    """Whether ``a`` and ``b`` are one file (by path, or as links of one file)."""
    if a.resolve() == b.resolve():
        return True
    try:
        return os.path.samefile(a, b)
    except OSError:  # one of them does not exist (yet)
        return False


@handle_errors
def split(
    table_csv: Path = typer.Argument(..., help="Feature table to split (see the README)."),
    learn: Path = typer.Option(Path("learn.csv"), "--learn", help="Where to write the learning part."),
    test: Path = typer.Option(Path("test.csv"), "--test", help="Where to write the test part."),
    test_size: float | None = typer.Option(
        None, "--test-size", help="Share of each noun's objects tested (default: the table's split, or 0.5)."
    ),
    seed: int = typer.Option(0, help="Seed of the draw of the test objects."),
    schema: Path | None = typer.Option(None, help="Schema mapping your own column names."),
) -> None:
    """Write a table's learning part and test part as two tables.

    A table whose split column marks 'learn' and 'test' rows is cut along it (extract's table
    of the simulated world is); any other table, or any with --test-size, gives that share of
    each noun's objects to the test part, drawn with --seed, every row (trial) of an object on
    the same side. Then 'fit LEARN', 'predict MODEL TEST', 'evaluate LEARN --test TEST'.
    """
    from ..data.table_io import read_table, write_table
    from ..experiments.real_data import learning_and_test_parts

    check_output_file(learn, "--learn")
    check_output_file(test, "--test")
    if learn.resolve() == test.resolve():
        raise ParameterError(f"--learn and --test name the same file, {learn}")
    for option, path in (("--learn", learn), ("--test", test)):
        if _same_file(path, table_csv):
            raise ParameterError(f"{option} names the table to split, {table_csv}; it would be overwritten")
    table = read_table(table_csv, schema=schema)
    learn_part, test_part, rule = learning_and_test_parts(table, test_size, seed=seed)
    write_table(learn_part, learn)
    write_table(test_part, test)
    console.print(
        f"wrote {count_of(learn_part.objects.nunique(), 'object')} to {learn} and "
        f"{test_part.objects.nunique()} to {test}: {rule}",
        highlight=False,
        soft_wrap=True,
    )
