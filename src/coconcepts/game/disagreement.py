"""When people disagree: which lessons contradict the table or each other, and what is learned then.

Disagreement is information, not noise to be settled by the last word:

- A lesson **contradicts the table** when the object's own table (the one the page or the
  terminal showed it from) gives it another noun, or another pole on an axis the lesson names.
- A lesson **contradicts another teacher** when a lesson in force of the same object, given by
  someone else, says another noun, or another pole on the same axis.
- **What is learned** (:func:`resolve`): on each axis, the lessons in force of one object vote;
  where they disagree, a strict majority gives its pole to every lesson of that object naming the
  axis, and a tie (one says hard,
  one says soft) keeps the object out of that axis (its pole unknown) until a third person tips
  it or a lesson is undone. Nouns are not voted on: every lesson is learned with its own noun
  (an object taught as a cup and as a bowl is an example of each).
"""

from __future__ import annotations

import dataclasses
from collections import Counter

from .lessons import Lesson

__all__ = ["contradictions", "disputed_objects", "resolve"]


def contradictions(kept, *, in_force_only: bool = True) -> dict[int, list[str]]:
    """Per lesson number, what it contradicts, in words (lessons that contradict nothing are left out).

    Parameters
    ----------
    kept : list of KeptLesson
        The database's lessons (:meth:`~coconcepts.game.lessons_db.LessonsDB.lessons`).
    in_force_only : bool
        Compare with lessons not undone only.
    """
    said: dict[int, list[str]] = {}
    live = [k for k in kept if k.undone is None or not in_force_only]
    for item in kept:
        reasons = _against_table(item)
        for other in live:
            if other.id == item.id or other.lesson.object != item.lesson.object:
                continue
            if other.lesson.teacher == item.lesson.teacher:
                continue
            who = f"{other.lesson.teacher or 'someone'} (lesson {other.id})"
            if other.lesson.noun != item.lesson.noun:
                reasons.append(f"{who} says it is a {other.lesson.noun}")
            for axis, pole in item.lesson.poles.items():
                theirs = other.lesson.poles.get(axis)
                if theirs is not None and theirs != pole:
                    reasons.append(f"{who} says {theirs}")
        if reasons:
            said[item.id] = list(dict.fromkeys(reasons))
    return said


def _against_table(item) -> list[str]:
    label = item.label or {}
    reasons = []
    if label.get("noun") and label["noun"] != item.lesson.noun:
        reasons.append(f"the table says it is a {label['noun']}")
    for axis, pole in item.lesson.poles.items():
        theirs = (label.get("poles") or {}).get(axis)
        if theirs and theirs != pole:
            reasons.append(f"the table says {theirs}")
    return reasons


def disputed_objects(kept) -> set[str]:
    """The objects whose lessons in force contradict the table or another teacher's."""
    numbers = contradictions(kept)
    return {k.lesson.object for k in kept if k.id in numbers and k.undone is None}


def resolve(lessons: list[Lesson]) -> list[Lesson]:
    """The lessons as they are learned: per object and axis a strict majority's pole, a tie unknown.

    Lessons of objects taught once, and axes all of an object's lessons agree on, are unchanged;
    a lesson that does not name an axis is not given one.

    Examples
    --------
    >>> import pandas as pd
    >>> x = pd.Series([0.0], index=["f"])
    >>> hard = Lesson("cup_1", x, "cup", {"hard-soft": "hard"}, teacher="ann")
    >>> soft = Lesson("cup_1", x, "cup", {"hard-soft": "soft"}, teacher="bob")
    >>> [dict(lesson.poles) for lesson in resolve([hard, soft])]
    [{}, {}]
    >>> [dict(lesson.poles) for lesson in resolve([hard, soft, hard])]
    [{'hard-soft': 'hard'}, {'hard-soft': 'hard'}, {'hard-soft': 'hard'}]
    """
    votes: dict[tuple[str, str], Counter] = {}
    for lesson in lessons:
        for axis, pole in lesson.poles.items():
            votes.setdefault((lesson.object, axis), Counter())[pole] += 1
    # Only where an object's lessons disagree is anything changed: the axis's pole of each lesson
    # naming it becomes the majority's, or unknown on a tie.
    decided: dict[tuple[str, str], str | None] = {}
    for key, counter in votes.items():
        if len(counter) > 1:
            (first, n_first), (_, n_second) = counter.most_common(2)
            decided[key] = None if n_second == n_first else first
    resolved = []
    for lesson in lessons:
        poles = dict(lesson.poles)
        for axis in list(poles):
            if (lesson.object, axis) in decided:
                pole = decided[(lesson.object, axis)]
                if pole is None:
                    del poles[axis]
                else:
                    poles[axis] = pole
        resolved.append(lesson if poles == dict(lesson.poles) else dataclasses.replace(lesson, poles=poles))
    return resolved
