"""Evaluation on any feature table: grouped folds, named models, accuracy over folds.

:func:`evaluate_table` is what ``coconcepts evaluate`` runs; see ``docs/evaluate.md``.
"""

from __future__ import annotations

import importlib

#: Where each name lives, imported on first use: ``coconcepts predict`` scores its answers with
#: :mod:`.scoring` alone, which must not import the models (scikit-learn; issue 27).
_HOMES = {
    "EvaluationResult": "evaluate",
    "ModelResult": "evaluate",
    "Summary": "evaluate",
    "evaluate_table": "evaluate",
    "plan_folds": "evaluate",
    "Fold": "folds",
    "given_test_fold": "folds",
    "grouped_folds": "folds",
    "groups_of": "folds",
    "split_folds": "folds",
    "ModelSpec": "models",
    "default_models": "models",
    "Count": "scoring",
    "axis_counts": "scoring",
    "noun_count": "scoring",
    "TargetCV": "target_search",
    "DEFAULT_WEIGHT_GRID": "weight_search",
    "CoLearnerCV": "weight_search",
}


def __getattr__(name: str):
    if name in _HOMES:
        return getattr(importlib.import_module(f".{_HOMES[name]}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(__all__)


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
