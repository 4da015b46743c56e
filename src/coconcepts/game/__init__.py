"""The games of co-learned concepts: "What object is it?" (Table VIII), twenty questions, describe,
and learning from the people who play them (lessons, a classroom, asking what it most needs).

Pure functions and immutable states: a fitted :class:`~coconcepts.CoLearner` and words in,
ranked scores out. The terminal (``coconcepts guess``, ``play``, ``ask``) and the web page
(``coconcepts serve``) are thin layers over them.
"""

from .ask import Need, rank_objects
from .classroom import Classroom, Taught
from .guess import Fit, NounScore, check_adjectives, judge_fit, noun_cooccurrence_scores, rank_nouns
from .lessons import Lesson
from .lessons_db import KeptLesson, LessonsDB
from .naive_bayes import AdjectiveNaiveBayes
from .objects import Shelf
from .questions import Answer, Question, TwentyQuestions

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
