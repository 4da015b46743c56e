"""``coconcepts guess`` and ``coconcepts play``: the games of :mod:`coconcepts.game` in the terminal."""

from __future__ import annotations

from enum import StrEnum
from pathlib import Path

import typer

from ._common import console, handle_errors

__all__ = ["Mode", "guess", "play"]


class Mode(StrEnum):
    """The three games of ``coconcepts play``."""

    guess = "guess"
    questions = "questions"
    describe = "describe"


@handle_errors
def guess(
    model_json: Path = typer.Argument(..., help="A model written by 'coconcepts fit'."),
    adjectives: list[str] = typer.Argument(..., help="Adjectives, e.g. hard round (one pole per axis)."),
    alpha: float = typer.Option(1.0, help="Laplace pseudo-count of the probability."),
    by: str = typer.Option(
        "probability", "--by", help="Rank by 'probability' (ties by c_n) or by 'c_n' as the paper's Table VIII does."
    ),
) -> None:
    """What object is it? Rank the nouns for some adjectives (Table VIII, Eq. 6)."""
    from ..concepts.fitted import load_fitted
    from ..game.guess import check_adjectives, parse_words, rank_nouns
    from .terminal_games import _verdict, score_table

    model = load_fitted(model_json)  # answers only: no scikit-learn to import (issue 27)
    words = [word for argument in adjectives for word in parse_words(argument)]
    scores = rank_nouns(model, words, alpha=alpha, by=by)
    console.print(score_table(scores, "What object is it? " + ", ".join(words)))
    console.print(_verdict(model, scores, check_adjectives(model, words)), highlight=False, soft_wrap=True)


@handle_errors
def play(
    model_json: Path = typer.Argument(..., help="A model written by 'coconcepts fit'."),
    mode: Mode = typer.Option(Mode.guess, "--mode", "-m", help="guess, questions or describe."),
    table: Path | None = typer.Option(
        None, "--table", help="Feature table of the objects: to describe them, and to learn about them."
    ),
    recordings: Path | None = typer.Option(
        None, "--recordings", help="Recordings folder(s) of the objects, read into features to learn from."
    ),
    schema: Path | None = typer.Option(None, help="Schema mapping the table's own column names."),
    threshold: float = typer.Option(0.9, help="Twenty questions: name the noun once this sure."),
    ask_nouns: bool = typer.Option(True, "--nouns/--no-nouns", help="Twenty questions: also ask 'Is it a box?'."),
    save: Path | None = typer.Option(
        None, "--save", help="Save the model here after each lesson (default: MODEL_JSON)."
    ),
    no_save: bool = typer.Option(False, "--no-save", help="Learn in memory only; the model file is left as it is."),
    lessons: Path | None = typer.Option(
        None, "--lessons", help="Lessons database (SQLite), kept with every lesson (default: MODEL.lessons.sqlite; "
                                "an old MODEL.lessons.csv is read into it once)."
    ),
    teacher: str | None = typer.Option(
        None, "--teacher", help="Who is teaching, kept with each lesson (default: your login name)."
    ),
) -> None:
    """Play interactively: guess the object, twenty questions, or describe an object.

    With --table or --recordings the robot asks after each game whether it was right and learns
    from the answer (the lesson is kept in the lessons database, the model saved).
    """
    from ..game.questions import TwentyQuestions
    from .learn import open_classroom
    from .terminal_games import Quit, Teaching, play_describe, play_guess, play_questions, say

    model, feature_table, shelf, classroom = open_classroom(
        model_json, table, recordings, schema, save, no_save, lessons, need_objects=False, teacher=teacher
    )
    TwentyQuestions(model, threshold=threshold)  # checks the threshold before play starts
    teaching = Teaching(classroom, shelf, mode.value, origin="play") if classroom is not None else None
    if teaching is None and mode is not Mode.describe:
        say("[dim](Start with --table objects.csv or --recordings DIR and I will learn from you.)[/]")
    try:
        if mode is Mode.guess:
            play_guess(model, teaching)
        elif mode is Mode.questions:
            play_questions(model, threshold, teaching, ask_nouns=ask_nouns)
        else:
            play_describe(model, feature_table, teaching)
    except Quit:
        say("Bye.")
