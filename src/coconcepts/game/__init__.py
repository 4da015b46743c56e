"""The games of co-learned concepts: "What object is it?" (Table VIII), twenty questions, describe,
and learning from the people who play them (lessons, a classroom, asking what it most needs).

Pure functions and immutable states: a fitted :class:`~coconcepts.CoLearner` and words in,
ranked scores out. The terminal (``coconcepts guess``, ``play``, ``ask``) and the web page
(``coconcepts serve``) are thin layers over them.
"""

from __future__ import annotations

import importlib

#: Where each name lives: imported on first use, so that ``coconcepts guess`` (which needs
#: :mod:`.guess` only) does not import the classroom and its lessons database.
_HOMES = {
    "Need": "ask",
    "rank_objects": "ask",
    "Classroom": "classroom",
    "Taught": "classroom",
    "Fit": "guess",
    "NounScore": "guess",
    "check_adjectives": "guess",
    "judge_fit": "guess",
    "noun_cooccurrence_scores": "guess",
    "rank_nouns": "guess",
    "Lesson": "lessons",
    "KeptLesson": "lessons_db",
    "LessonsDB": "lessons_db",
    "AdjectiveNaiveBayes": "naive_bayes",
    "Shelf": "objects",
    "Answer": "questions",
    "Question": "questions",
    "TwentyQuestions": "questions",
}


def __getattr__(name: str):
    if name in _HOMES:
        return getattr(importlib.import_module(f".{_HOMES[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(__all__)


__all__ = [
    "AdjectiveNaiveBayes",
    "Answer",
    "Classroom",
    "Fit",
    "KeptLesson",
    "Lesson",
    "LessonsDB",
    "Need",
    "NounScore",
    "Question",
    "Shelf",
    "Taught",
    "TwentyQuestions",
    "check_adjectives",
    "judge_fit",
    "noun_cooccurrence_scores",
    "rank_nouns",
    "rank_objects",
]
