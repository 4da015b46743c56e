"""Evaluation on any feature table: grouped folds, named models, accuracy over folds.

:func:`evaluate_table` is what ``coconcepts evaluate`` runs; see ``docs/evaluate.md``.
"""

from .evaluate import EvaluationResult, ModelResult, Summary, evaluate_table, plan_folds
from .folds import Fold, given_test_fold, grouped_folds, groups_of, split_folds
from .models import ModelSpec, default_models
from .scoring import Count, axis_counts, noun_count
from .target_search import TargetCV
from .weight_search import DEFAULT_WEIGHT_GRID, CoLearnerCV

__all__ = [
    "DEFAULT_WEIGHT_GRID",
    "CoLearnerCV",
    "Count",
    "EvaluationResult",
    "Fold",
    "ModelResult",
    "ModelSpec",
    "Summary",
    "TargetCV",
    "axis_counts",
    "default_models",
    "evaluate_table",
    "given_test_fold",
    "grouped_folds",
    "groups_of",
    "noun_count",
    "plan_folds",
    "split_folds",
]
