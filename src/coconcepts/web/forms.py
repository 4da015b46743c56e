"""Reading what the page sends: the teaching form and twenty questions' answers, checked.

Everything a request carries is checked here before the game sees it; what does not fit is a
:class:`~coconcepts.errors.CoconceptsError` (a 400 page), an unknown object a ``LookupError``
(404).
"""

from __future__ import annotations

from starlette.exceptions import HTTPException
from starlette.requests import Request

from ..data.vocabulary import check_word, suggest
from ..errors import DataError, VocabularyError

__all__ = ["GAMES", "MAX_BODY", "TEACHER_COOKIE", "lesson_from_form", "lesson_number", "parse_answers", "read_form"]

#: The cookie that keeps the teacher's name (the page asks once).
TEACHER_COOKIE = "coconcepts_teacher"

#: The largest request body taken, in bytes: a lesson is a few words.
MAX_BODY = 16_384
#: The most answers a game of twenty questions may carry.
MAX_ANSWERS = 64
GAMES = ("describe", "guess", "questions", "ask")
REPLIES = {"yes": True, "no": False, "maybe": None}


async def read_form(request: Request) -> dict[str, str]:
    """The form's fields (each once); a body that is no form is a 400."""
    kind = request.headers.get("content-type", "").split(";")[0].strip()
    if kind != "application/x-www-form-urlencoded":
        raise HTTPException(415, "send the lesson as a form (application/x-www-form-urlencoded)")
    try:
        form = await request.form(max_files=0, max_fields=200)
    except Exception as exc:  # python-multipart's errors have no common base class
        raise HTTPException(400, f"not a readable form ({type(exc).__name__})") from None
    fields: dict[str, str] = {}
    for key, value in form.multi_items():
        if not isinstance(value, str):
            raise HTTPException(400, "a lesson carries no files")
        if key in fields:
            raise HTTPException(400, f"the field {key!r} is given twice")
        fields[key] = value
    return fields


def parse_answers(items: list[str]) -> list[tuple[str, bool | None]]:
    """``["box:no", "hard:yes", "noisy:maybe"]`` as (word, reply) pairs."""
    if len(items) > MAX_ANSWERS:
        raise DataError(f"at most {MAX_ANSWERS} answers, not {len(items)}")
    answers = []
    for item in items:
        word, _, reply = item.rpartition(":")
        if not word or reply not in REPLIES:
            raise DataError(f"an answer is '<word>:yes', ':no' or ':maybe', not {item!r}")
        answers.append((word, REPLIES[reply]))
    return answers


def lesson_from_form(classroom, shelf, form: dict[str, str]):
    """The lesson the teaching form describes (see ``templates/teach_form.html``)."""
    object_id = form.get("object", "").strip()
    if not object_id:
        raise DataError("the form names no object")
    try:
        object_id = shelf.check(object_id)
    except VocabularyError as exc:
        raise LookupError(str(exc)) from None
    noun = form.get("noun", "").strip()
    vocabulary = classroom.vocabulary
    if not noun:
        raise VocabularyError(f"say what {object_id} is (a noun: {', '.join(vocabulary.nouns)}, or a new one)")
    known = {n.lower(): n for n in vocabulary.nouns}
    noun = known.get(noun.lower(), noun)
    if noun not in vocabulary.nouns and form.get("new") != "yes":
        close = suggest(noun, vocabulary.nouns)
        hint = f" Did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
        raise VocabularyError(
            f"I don't know {noun!r} yet.{hint} If it is a new kind of object, tick 'a new kind of object'."
        )
    poles: dict[str, str] = {}
    for key, value in form.items():
        if not key.startswith("pole:") or not value:
            continue
        axis = vocabulary.axis(key[len("pole:"):])
        if value not in axis.poles:
            raise VocabularyError(f"{value!r} is not a pole of the axis {axis.name!r}")
        poles[axis.name] = value
    poles |= classroom.poles_from_words(form.get("adjectives", ""))
    game = form.get("game", "describe")
    if game not in GAMES:
        raise DataError(f"game must be one of {', '.join(GAMES)}, not {game!r}")
    teacher = form.get("teacher", "").strip()
    if not teacher:
        raise VocabularyError("say who you are: your name goes with the lesson")
    check_word(teacher, "teacher's name")
    unknown = set(form) - {"object", "noun", "new", "adjectives", "game", "teacher"} - {
        k for k in form if k.startswith("pole:")}
    if unknown:
        raise DataError(f"unknown field(s) {sorted(unknown)}")
    return classroom.lesson(shelf.object_of(object_id), shelf.features(object_id), noun, poles,
                            source=shelf.source(object_id), game=game, teacher=teacher, origin="page")


def lesson_number(form: dict[str, str]) -> int:
    """The lesson an undo form names."""
    text = form.get("lesson", "").strip()
    if not text.isdigit() or len(text) > 12 or set(form) - {"lesson"}:
        raise DataError("an undo names one lesson by its number (the form's 'lesson' field, nothing else)")
    return int(text)
