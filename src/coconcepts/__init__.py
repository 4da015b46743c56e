"""coconcepts: a robot learns what things are (nouns) and what they are like (adjectives), together.

The flat public API; see the README for the command line. Names are imported when first used
(PEP 562), so that ``import coconcepts`` (and the command line's start) stays quick.
"""

from __future__ import annotations

import importlib

__version__ = "0.1.0"

#: Every public name and the module it lives in.
_HOMES = {
    "Axis": "data.vocabulary",
    "ClusteringError": "errors",
    "CoLearner": "concepts.colearner",
    "CoconceptsError": "errors",
    "DataError": "errors",
    "FeatureTable": "data.table",
    "FittedCoLearner": "concepts.fitted",
    "ModelFileError": "errors",
    "ParameterError": "errors",
    "PrototypeClassifier": "concepts.prototype",
    "RecordingError": "errors",
    "RobustGrowingNeuralGas": "concepts.rgng",
    "ShrinkageLDA": "evaluation.shrinkage_lda",
    "SVMBaseline": "evaluation.baselines",
    "Vocabulary": "data.vocabulary",
    "VocabularyError": "errors",
    "cooccurrence_counts": "concepts.cooccurrence",
    "cooccurrence_evidence": "concepts.cooccurrence_evidence",
    "cooccurrence_fractions": "concepts.cooccurrence",
    "cooccurrence_prototypes": "concepts.cooccurrence",
    "cooccurrence_weights": "concepts.cooccurrence",
    "evaluate_table": "evaluation.evaluate",
    "extract_features": "perception.features",
    "fit_table": "concepts.colearner",
    "label_relevance": "concepts.relevance",
    "load_cy101": "data.cy101",
    "load_fitted": "concepts.fitted",
    "load_model": "concepts.colearner",
    "name_clusters": "concepts.relevance",
    "read_recording": "data.recordings",
    "read_table": "data.table_io",
    "reproduce": "experiments.pipeline",
    "save_model": "concepts.colearner",
    "simulate_world": "world.simulate",
    "table_from_frame": "data.table_io",
    "write_recording": "data.recordings",
    "write_table": "data.table_io",
}

__all__ = ["__version__", *sorted(_HOMES)]


def __getattr__(name: str):
    if name in _HOMES:
        value = getattr(importlib.import_module(f"{__name__}.{_HOMES[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_HOMES))
