"""``coconcepts lessons MODEL``: what people taught the robot, who, when; undo, export, refit."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path
from typing import Annotated

import typer

from ._common import check_output_file, console, err_console, fail, handle_errors, print_wide
from .learn import LessonsOption, lessons_paths

__all__ = ["lessons"]


class Action(StrEnum):
    """What ``coconcepts lessons`` does."""

    list = "list"
    undo = "undo"
    export = "export"
    refit = "refit"


@handle_errors
def lessons(
    model_json: Annotated[Path, typer.Argument(help="A model that learned from people (play, ask, serve).")],
    action: Annotated[Action, typer.Argument(help="list, undo N, export -o FILE, or refit TABLE -o MODEL.")] = (
        Action.list
    ),
    argument: Annotated[
        str | None, typer.Argument(help="undo: the lesson's number; refit: the model's learning table.")
    ] = None,
    output: Annotated[
        Path | None, typer.Option("--output", "-o", help="export: the feature table; refit: the model to write.")
    ] = None,
    table: Annotated[
        Path | None, typer.Option("--table", help="undo: the learning table, for a lesson read from an old CSV.")
    ] = None,
    every: Annotated[bool, typer.Option("--all", help="list: the undone lessons too.")] = False,
    lessons_db: LessonsOption = None,
) -> None:
    """List the lessons people gave (who, when, what, what it contradicts), undo one, export or refit.

    'undo N' rebuilds the model without lesson N (it stays in the list, marked undone); 'export
    -o lessons.csv' writes the lessons in force as a feature table 'fit' reads; 'refit TABLE -o
    MODEL' fits TABLE (the model's learning table) and learns the lessons in force onto it.
    """
    from ..concepts.colearner import load_model
    from ..game.classroom import Classroom
    from ..game.learned import read_mark

    database, old_csv = lessons_paths(model_json, lessons_db)
    if not database.exists() and not old_csv.exists():
        if action is Action.list:
            console.print(f"No lessons yet in {database} (teach with play, ask or serve).", highlight=False)
            return
        raise fail(f"{database}: no lessons yet (teach with play, ask or serve)")
    if action in (Action.export, Action.refit) and output is None:
        raise fail(f"lessons {action.value} needs -o FILE")
    if action is Action.undo and (argument is None or not argument.isdigit()):
        raise fail("lessons undo needs the lesson's number (see 'coconcepts lessons MODEL')")
    if action is Action.refit and argument is None:
        raise fail("lessons refit needs the model's learning table: coconcepts lessons MODEL refit TABLE -o MODEL")
    if output is not None:
        check_output_file(output, "-o")
    model = load_model(model_json)
    classroom = Classroom(model, lessons=database, save=model_json, mark=read_mark(model_json), old_csv=old_csv)
    for note in classroom.notes:
        err_console.print(f"coconcepts: {note}", highlight=False)
    if action is Action.list:
        _print_list(classroom, every)
    elif action is Action.undo:
        learning = _read(table, model) if table is not None else None
        undone = classroom.undo(int(argument), table=learning)
        err_console.print(f"coconcepts: lesson {undone.id} ({undone.lesson.object} is a {undone.lesson.noun}) undone; "
                          f"the model is rebuilt from {len(classroom.lessons)} lessons in force and saved to "
                          f"{model_json}", highlight=False)
    elif action is Action.export:
        _export(classroom, output)
    else:
        _refit(classroom, _read(Path(argument), model), output, model_json)


def _read(path: Path, model):
    from ..data.table import check_same_features
    from ..data.table_io import read_table

    table = read_table(path)
    check_same_features(model.feature_names_in_, table)
    return table


def _print_list(classroom, every: bool) -> None:
    from rich.markup import escape
    from rich.table import Table

    kept = classroom.kept()
    said = classroom.contradictions()
    shown = [k for k in kept if every or k.undone is None]
    grid = Table(title=f"Lessons in {classroom.db.path} ({len(classroom.lessons)} in force)", title_justify="left")
    for column in ("#", "when (UTC)", "who", "from", "object", "noun", "adjectives", "disagrees"):
        grid.add_column(column, overflow="fold")
    for item in shown:
        lesson = item.lesson
        state = [] if item.undone is None else [f"undone {item.undone[:16].replace('T', ' ')}"]
        grid.add_row(
            str(item.id), lesson.time[:16].replace("T", " "), escape(lesson.teacher or "?"),
            lesson.origin + (" (learned before the database)" if item.in_base else ""), escape(lesson.object),
            escape(lesson.noun), escape(", ".join(lesson.poles.values()) or "-"),
            escape("; ".join(state + said.get(item.id, []))),
            style="dim" if item.undone is not None else ("yellow" if item.id in said else None),
        )
    print_wide(grid)
    if not shown:
        console.print("No lessons in force.")


def _export(classroom, output: Path) -> None:
    from ..data.atomic import atomic_write
    from ..game.disagreement import resolve
    from ..game.lessons import lessons_frame

    kept = classroom.kept(in_force=True)
    if not kept:
        raise fail("no lessons in force to export")
    # The poles as they are learned (people's disagreements resolved), so that fit on the
    # learning table plus this export gives the model itself.
    resolved = resolve([k.lesson for k in kept])
    model = classroom.base
    frame = lessons_frame(resolved, model.feature_names_in_, model.modalities_, numbers=[k.id for k in kept])
    with atomic_write(output, newline="") as handle:
        frame.to_csv(handle, index=False)
    err_console.print(f"coconcepts: {len(kept)} lessons in force written to {output} (a feature table 'fit' reads)",
                      highlight=False)


def _refit(classroom, table, output: Path, model_json: Path) -> None:
    from ..game.learned import learn

    if output.resolve() == model_json.resolve():
        classroom.refit(table)
        err_console.print(f"coconcepts: {model_json} fitted anew on {table.source} and {len(classroom.lessons)} "
                          "lessons in force; the lessons database follows it", highlight=False)
        return
    # Another file: a plain model, the database stays with MODEL.
    from ..concepts.colearner import fit_table

    base = fit_table(table, **classroom.base.get_params())
    learn(base, classroom.lessons).save(output)
    err_console.print(f"coconcepts: {output} fitted on {table.source} and {len(classroom.lessons)} lessons in force",
                      highlight=False)
