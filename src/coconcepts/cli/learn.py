"""``coconcepts ask`` and ``coconcepts serve``: the robot asks what it most needs, or plays in a browser.

Both learn from people exactly as ``coconcepts play`` does: each lesson is appended to the
lessons file at once and learned (``CoLearner.partial_fit``), and the model is saved atomically
after it (:mod:`coconcepts.game.classroom`).
"""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from ._common import err_console, fail, handle_errors

__all__ = ["ask", "open_classroom", "serve"]

ModelFile = Annotated[Path, typer.Argument(help="A model written by 'coconcepts fit'.")]
TableOption = Annotated[Path | None, typer.Option("--table", help="Feature table of the objects.")]
RecordingsOption = Annotated[
    Path | None,
    typer.Option("--recordings", help="Recordings folder(s) of the objects (their features, or pictures for --table)."),
]
SchemaOption = Annotated[Path | None, typer.Option(help="Schema mapping the table's own column names.")]
SaveOption = Annotated[
    Path | None, typer.Option("--save", help="Where to save the model after each lesson (default: MODEL_JSON).")
]
NoSaveOption = Annotated[bool, typer.Option("--no-save", help="Learn in memory only; the model file is left as it is.")]
LessonsOption = Annotated[
    Path | None,
    typer.Option("--lessons", help="Lessons database (SQLite), kept with every lesson (default: "
                                   "MODEL.lessons.sqlite; an old MODEL.lessons.csv is read into it once)."),
]
TeacherOption = Annotated[
    str | None, typer.Option("--teacher", help="Who is teaching, kept with each lesson (default: your login name).")
]


def lessons_paths(model_json: Path, lessons: Path | None) -> tuple[Path, Path]:
    """The lessons database of a model and the old lessons CSV read into it once.

    ``--lessons X.csv`` (an old lessons file, as earlier releases took) means the database
    ``X.sqlite`` with ``X.csv`` read into it.
    """
    if lessons is not None and lessons.suffix.lower() == ".csv":
        return lessons.with_suffix(".sqlite"), lessons
    default = model_json.with_name(model_json.stem + ".lessons.sqlite")
    return (lessons or default), model_json.with_name(model_json.stem + ".lessons.csv")


def login_name() -> str:
    """Who is teaching when ``--teacher`` is not given: the login name (empty if it cannot be told)."""
    import getpass

    try:
        return getpass.getuser()
    except (KeyError, OSError):  # no such user in the password database (a container's uid)
        return ""


def open_classroom(model_json, table, recordings, schema, save, no_save, lessons, *, need_objects: bool,
                   teacher: str | None = None):
    """The model, the objects' shelf (or None) and a classroom, from the command's options.

    What the classroom did on start (an old lessons CSV read, a model brought up to date) is
    said on standard error.
    """
    from ..concepts.fitted import load_fitted
    from ..data.table import check_same_features
    from ..data.table_io import read_table
    from ..game.classroom import Classroom
    from ..game.learned import read_mark
    from ..game.objects import Shelf

    # To answer with: it becomes the estimator (scikit-learn) on its first lesson (game.learned.learn),
    # so that the first answers and the first page of serve come at once (issue 27).
    model = load_fitted(model_json)
    feature_table = None
    if table is not None:
        feature_table = read_table(table, schema=schema)
        check_same_features(model.feature_names_in_, feature_table)
    if feature_table is None and recordings is None:
        if need_objects:
            raise fail("give the objects: --table objects.csv or --recordings DIR")
        return model, None, None, None
    shelf = Shelf(model, table=feature_table, recordings=recordings)
    if save is not None and no_save:
        raise fail("--save and --no-save say opposite things: give one")
    save_path = None if no_save else (save or model_json)
    lessons_path, old_csv = lessons_paths(model_json, lessons)
    classroom = Classroom(model, lessons=lessons_path, save=save_path, mark=read_mark(model_json),
                          teacher=login_name() if teacher is None else teacher, old_csv=old_csv)
    for note in classroom.notes:
        err_console.print(f"coconcepts: {note}", highlight=False)
    return classroom.model, feature_table, shelf, classroom


@handle_errors
def ask(
    model_json: ModelFile,
    table: TableOption = None,
    recordings: RecordingsOption = None,
    schema: SchemaOption = None,
    strategy: Annotated[
        str, typer.Option(help="How to choose: entropy (information of the answer), margin, or random.")
    ] = "entropy",
    save: SaveOption = None,
    no_save: NoSaveOption = False,
    lessons: LessonsOption = None,
    teacher: TeacherOption = None,
    seed: Annotated[int, typer.Option(help="Seed of --strategy random.")] = 0,
) -> None:
    """Ask about the objects an answer would teach most, learning from every answer."""
    from ..game.ask import STRATEGIES, rank_objects
    from .terminal_lessons import Teaching, ask_noun, ask_poles, teach
    from .terminal_prompts import Quit, say

    if strategy not in STRATEGIES:
        raise fail(f"--strategy must be one of {', '.join(STRATEGIES)}, not {strategy!r}")
    _, _, shelf, classroom = open_classroom(model_json, table, recordings, schema, save, no_save, lessons,
                                            need_objects=True, teacher=teacher)
    teaching = Teaching(classroom, shelf, "ask", origin="ask")
    asked: set[str] = set()
    say(f"[bold]Teach me.[/] I will ask about the {len(shelf)} objects, the one I would learn most from first.")
    say("Answer with the noun (Enter to accept mine, ? to skip the object). Type quit to leave.")
    try:
        while True:
            model = classroom.model
            needs = rank_objects(model, shelf.frame(), strategy=strategy, exclude=asked, random_state=seed + len(asked),
                                 first=classroom.disputed())
            if not needs:
                say("That was every object. Thank you!")
                return
            need = needs[0]
            asked.add(need.object)
            unsure = f"; I am unsure about {', '.join(need.unsure_axes)}" if need.unsure_axes else ""
            if need.object in classroom.disputed():
                unsure += "; people disagree about it, so I ask you"
            say(f"\n[bold]{need.object}[/]: I think it is a {need.noun} ({need.confidence:.0%}){unsure}. "
                f"[dim]({strategy} {need.score:.2f}; {len(needs) - 1} objects left)[/]")
            noun = ask_noun(teaching, f"What is {need.object}?", default=need.noun)
            if noun is None:
                continue
            predicted = model.predict(shelf.features(need.object).to_frame().T).iloc[0]
            poles = ask_poles(teaching, {axis.name: str(predicted[axis.name]) for axis in model.vocabulary_.axes})
            teach(teaching, need.object, noun, poles)
    except Quit:
        say("Bye.")


@handle_errors
def serve(
    model_json: ModelFile,
    table: TableOption = None,
    recordings: RecordingsOption = None,
    schema: SchemaOption = None,
    port: Annotated[int, typer.Option(help="Port to listen on.")] = 8000,
    host: Annotated[
        str, typer.Option(help="Address to listen on (127.0.0.1: this computer only; any other needs the printed "
                               "token).")
    ] = "127.0.0.1",
    save: SaveOption = None,
    no_save: NoSaveOption = False,
    lessons: LessonsOption = None,
) -> None:
    """Serve a page where people play the three games and teach the robot (Ctrl-C stops it).

    On 127.0.0.1 (the default) only this computer's people reach it. Any other --host (0.0.0.0:
    every network this computer is on) serves it to the network behind a secret token: the
    address printed carries it, and a request without it is refused.
    """
    import os
    import socket

    from ..web import bind, create_app, is_loopback, new_token, run

    _, _, shelf, classroom = open_classroom(model_json, table, recordings, schema, save, no_save, lessons,
                                            need_objects=True)
    sock = bind(host, port)  # before anything is printed: a busy port is one line
    token = None if is_loopback(host) else new_token()
    app = create_app(classroom, shelf, token=token)
    # 0.0.0.0 (or ::) is every address of this computer: show a name the others can reach it by.
    shown = socket.gethostname() if host in ("0.0.0.0", "::") else (f"[{host}]" if ":" in host else host)
    if token is None:
        err_console.print(f"coconcepts: playing at http://{shown}:{port}/ (Ctrl-C stops)", highlight=False)
    else:
        err_console.print(
            f"coconcepts: warning: serving to the network on {host}:{port}; anyone with the address below can "
            "teach the robot, so share it only with the people who should", highlight=False
        )
        err_console.print(f"coconcepts: playing at http://{shown}:{port}/?token={token} (Ctrl-C stops)",
                          highlight=False)
    run(app, sock)
    if classroom.busy:
        # A lesson still being learned when uvicorn gave up waiting: its thread would keep the
        # process alive. Nothing of it is kept (a lesson is kept whole or not at all).
        err_console.print("coconcepts: stopped; the lesson being learned was abandoned", highlight=False)
        os._exit(1)
    err_console.print("coconcepts: stopped", highlight=False)
