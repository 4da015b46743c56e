"""Teaching the robot at the terminal: "Was I right?", "What is it?", the poles, and what it learned.

Thin: the lessons, the learning and the saving are :mod:`coconcepts.game.classroom`'s; this file
asks and prints. Shared by ``coconcepts play`` and ``coconcepts ask``.
"""

from __future__ import annotations

from dataclasses import dataclass

from rich.markup import escape

from ..errors import CoconceptsError
from ..game.classroom import Classroom, Taught
from ..game.objects import Shelf
from .terminal_prompts import ask, ask_yes_no, complain, say

__all__ = ["Teaching", "ask_noun", "ask_object", "ask_poles", "teach"]

SKIP_WORDS = ("", "?", "skip")


@dataclass
class Teaching:
    """What a game needs to learn: the classroom and the objects its lessons are about."""

    classroom: Classroom
    shelf: Shelf
    game: str
    origin: str = "play"

    @property
    def model(self):
        """The model as it is now (it changes with every lesson)."""
        return self.classroom.model


def ask_object(teaching: Teaching, prompt: str = "Which object was it? (its id, or Enter to skip)") -> str | None:
    """An object of the shelf, or None when the player skips."""
    while True:
        text = ask(escape(prompt), default="")
        if text.lower() in SKIP_WORDS:
            return None
        try:
            return teaching.shelf.check(text)
        except CoconceptsError as exc:
            complain(exc)


def ask_noun(teaching: Teaching, prompt: str = "What is it?", default: str | None = None) -> str | None:
    """A noun (a new one after a confirmation), or None when the player skips."""
    vocabulary = teaching.classroom.vocabulary
    while True:
        text = ask(escape(prompt + (f" [{default}]" if default else "")), default="").strip()
        if not text and default:
            return default
        if text.lower() in SKIP_WORDS:
            return None
        known = {noun.lower(): noun for noun in vocabulary.nouns}
        if text.lower() in known:
            return known[text.lower()]
        if text in vocabulary.adjectives or text.lower() in {a.lower() for a in vocabulary.adjectives}:
            say(f"{escape(repr(text))} is an adjective; I need the noun ({escape(', '.join(vocabulary.nouns))}, ...).")
            continue
        if " " in text or "," in text:
            say("One noun, please (a new one is fine).")
            continue
        if ask_yes_no(f"I don't know {text!r} yet: is it a new kind of object?"):
            return text


def ask_poles(teaching: Teaching, predicted: dict[str, str] | None = None) -> dict[str, str] | None:
    """The object's poles: those the player typed, and the predicted ones the player confirmed.

    With ``predicted``, the player types the wrong ones as they should be; the predicted poles
    left are kept only once confirmed: all at once after saying which they are, or one by one.
    Without, the player names the poles it knows (Enter for none). '?' gives none.
    """
    if predicted:
        shown = ", ".join(predicted.values())
        prompt = (f"Are its adjectives right ({shown})? Type the wrong ones as they should be "
                  "(a new one with its opposite: light/heavy), Enter if all right, ? if you don't know")
    else:
        prompt = "Any adjectives you know for it? (e.g. soft tall; a new one with its opposite: light/heavy)"
    while True:
        text = ask(escape(prompt), default="").strip()
        if text.lower() in ("?", "skip"):
            return None
        try:
            corrections = teaching.classroom.poles_from_words(text) if text else {}
        except CoconceptsError as exc:
            complain(exc)
            continue
        return confirmed_poles(predicted or {}, corrections)


def confirmed_poles(predicted: dict[str, str], corrections: dict[str, str]) -> dict[str, str]:
    """``corrections`` and the predicted poles the player confirms (a pole is never kept unasked)."""
    rest = {axis: pole for axis, pole in predicted.items() if axis not in corrections}
    if not rest:
        return dict(corrections)
    answer = ask_yes_no(f"I will keep {', '.join(rest.values())} as you said them: all right?", allow_unknown=True)
    if answer:
        return dict(corrections) | rest
    say("Then one by one (? if you don't know):")
    kept = dict(corrections)
    for axis, pole in rest.items():
        if ask_yes_no(f"Is it {pole}?", allow_unknown=True):
            kept[axis] = pole
        # "no" or "?": the pole stays unknown; its opposite is not assumed.
    return kept


def teach(teaching: Teaching, object_id: str, noun: str, poles: dict[str, str] | None) -> Taught | None:
    """Give the lesson and say what it changed; a refused lesson is said and returns None."""
    classroom, shelf = teaching.classroom, teaching.shelf
    try:
        lesson = classroom.lesson(
            shelf.object_of(object_id), shelf.features(object_id), noun, poles or {},
            source=shelf.source(object_id), game=teaching.game, origin=teaching.origin,
        )
        taught = classroom.teach(lesson, label=shelf.label(object_id))
    except CoconceptsError as exc:
        complain(exc)
        return None
    said = [f"Thank you: {escape(object_id)} is a [bold]{escape(noun)}[/]"]
    if taught.new_noun:
        said.append("a new kind of object to me")
    for axis in taught.new_axes:
        said.append(f"and I now know {escape(axis)}")
    say(", ".join(said) + ".")
    for axis, pole in taught.waiting:
        say(f"I will learn {escape(axis)} once I have been shown something {escape(pole)} too.")
    change = "still" if taught.after == taught.before else "now"
    say(f"I {change} think it is a [bold]{escape(taught.after)}[/] ({taught.confidence:.0%}).")
    if taught.disagrees:
        say(f"[yellow]Noted, though {escape('; '.join(taught.disagrees))}.[/] I will ask someone else too.")
    where = [f"lesson {taught.number} in {classroom.db.path}"] if classroom.db is not None else []
    if taught.saved is not None:
        where.append(f"model saved to {taught.saved}")
    if where:
        say(f"[dim]({'; '.join(where)})[/]")
    return taught
