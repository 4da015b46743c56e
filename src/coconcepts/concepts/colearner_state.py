"""A co-learner's state on disk: what it writes into a model file, and how it is rebuilt from one.

A mixin of :class:`~coconcepts.concepts.colearner.CoLearner` and of the light
:class:`~coconcepts.concepts.fitted.FittedCoLearner` (one reader, one set of checks, for the
estimator and for the model that answers only), kept in its own module so that the
estimator's module stays about the equations; the file's envelope (format, version, atomic
write) is :mod:`coconcepts.data.model_file`'s.
"""

from __future__ import annotations

from typing import Self

import numpy as np
import pandas as pd

from ..data.model_file import check_numbers, plain, read_model_file, write_model_file
from ..data.vocabulary import Vocabulary
from ..errors import ModelFileError
from .constraints import check_parameters
from .cooccurrence import cooccurrence_fractions
from .cooccurrence_evidence import cooccurrence_evidence
from .prototype_state import check_row_index
from .state_checks import check_cooccurrence_counts, check_relevance_params, check_standardization, check_unique_names
from .targets import check_targets, keeps_rows

__all__ = ["KIND", "CoLearnerState", "read_colearner"]

#: The ``kind`` of a co-learner's model file.
KIND = "CoLearner"


def _frame_to_dict(frame: pd.DataFrame) -> dict:
    return {str(row): {str(col): plain(frame.loc[row, col]) for col in frame.columns} for row in frame.index}


class CoLearnerState:
    """``save``, ``to_dict`` and ``from_dict`` of a co-learner (a mixin)."""

    #: Derive ``cooccurrence_evidence_`` when reading (the estimator), or when first asked for.
    _evidence_on_load = True

    @classmethod
    def _classifier_class(cls) -> type:
        """The class each classifier's state is read into (the estimator's, or the light one)."""
        raise NotImplementedError

    def _keeps_rows(self) -> bool:
        """Whether some classifier measures the Mahalanobis distance (and so needs the learning rows)."""
        return keeps_rows(self.distance, self.targets)

    def save(self, path) -> None:
        """Save to a JSON model file, atomically (:func:`coconcepts.data.model_file.write_model_file`)."""
        write_model_file(path, self.to_dict())

    def to_dict(self) -> dict:
        """The fitted co-learner as plain data (JSON-ready), with its ``kind``; see :meth:`from_dict`."""
        self._check_fitted()
        params = self.get_params()
        if not isinstance(params["random_state"], int | None):
            params["random_state"] = None
        if params.get("targets") is None:  # as files were before issue 26, which older versions read
            params.pop("targets", None)
        # The rows once: in a Mahalanobis noun classifier's state, else beside the classifiers.
        rows = {}
        if hasattr(self, "learning_rows_") and self.noun_classifier_.distance != "mahalanobis":
            rows = {"learning_rows": self.learning_rows_, "learning_nouns": self.learning_nouns_}
        return plain(
            rows | {
                "kind": KIND,
                "params": params,
                "vocabulary": self.vocabulary_.to_dict(),
                "features": {"names": [str(n) for n in self.feature_names_in_], "modalities": list(self.modalities_)},
                "standardization": {"center": self.center_, "scale": self.scale_},
                "noun_classifier": self.noun_classifier_.to_dict(),
                "axis_classifiers": {name: self._axis_state(name) for name in self.axis_classifiers_},
                "cooccurrence": {
                    "counts": _frame_to_dict(self.cooccurrence_counts_),
                    "prototypes": _frame_to_dict(self.cooccurrence_prototypes_),
                },
            }
        )

    def _axis_state(self, name: str) -> dict:
        """An axis classifier's state; with ``distance="mahalanobis"`` its learning rows by position.

        Every axis classifier learns from some of the noun classifier's rows (the objects whose
        pole is known), which the noun classifier's state holds once: 100 x 4318 numbers on
        CY101, which nine copies would make 80 MB of JSON.
        """
        clf = self.axis_classifiers_[name]
        if clf.distance != "mahalanobis":
            return clf.to_dict()
        return clf.to_dict(learning_rows=False) | {"learning_row_index": self.axis_learning_rows_[name].tolist()}

    @classmethod
    def from_dict(cls, data: dict) -> Self:
        """Inverse of :meth:`to_dict` (and of version 1 model files), with no refitting.

        Raises
        ------
        ValueError, KeyError, TypeError, IndexError
            For data that no fitted co-learner could have written.
        """
        if data.get("kind") != KIND:
            raise ValueError(f"unknown model kind {data.get('kind')!r}")
        model = cls(**data["params"])
        check_parameters(model)
        check_relevance_params(model)
        vocabulary = Vocabulary.from_dict(data["vocabulary"])
        model.vocabulary_ = vocabulary
        check_targets(model.targets, vocabulary.axis_names)
        model.feature_names_in_ = np.asarray(data["features"]["names"], dtype=object)
        n = model.n_features_in_ = len(model.feature_names_in_)
        check_unique_names("feature name", model.feature_names_in_)
        model.modalities_ = tuple(str(m) for m in data["features"]["modalities"])
        if len(model.modalities_) != n:
            raise ValueError(f"{len(model.modalities_)} modalities for {n} features")
        standardization = data["standardization"]
        model.center_, model.scale_ = check_standardization(
            standardization["center"], standardization["scale"], n, "standardization "
        )
        model.noun_classifier_ = cls._classifier_class().from_dict(data["noun_classifier"])
        model.axis_classifiers_ = {}
        rows = getattr(model.noun_classifier_, "learning_rows_", None)
        if rows is not None:
            model.learning_rows_, model.learning_nouns_ = rows, model.noun_classifier_.learning_codes_
        elif "learning_rows" in data:  # a Mahalanobis axis beside a noun classifier of another distance
            codes = check_row_index(data["learning_nouns"], len(vocabulary.nouns), "learning nouns", increasing=False)
            rows = check_numbers("learning rows", data["learning_rows"], (len(codes), n))
            model.learning_rows_, model.learning_nouns_ = rows, codes
        if model._keeps_rows():
            model.axis_learning_rows_ = {}
        for axis in vocabulary.axes:
            state = data["axis_classifiers"][axis.name]
            if state["params"]["distance"] == "mahalanobis":
                index = check_row_index(state["learning_row_index"], len(rows), f"learning rows of {axis.name!r}")
                model.axis_learning_rows_[axis.name] = index
                model.axis_classifiers_[axis.name] = cls._classifier_class().from_dict(state, learning_rows=rows[index])
            else:
                model.axis_classifiers_[axis.name] = cls._classifier_class().from_dict(state)
        named = [("noun classifier", model.noun_classifier_, vocabulary.nouns)]
        named += [(f"axis classifier {a.name!r}", model.axis_classifiers_[a.name], a.poles) for a in vocabulary.axes]
        for name, clf, classes in named:
            if clf.classes_.tolist() != sorted(classes):
                raise ValueError(f"the {name} has classes {clf.classes_.tolist()}, expected {sorted(classes)}")
            if clf.n_features_in_ != n:
                raise ValueError(f"the {name} has {clf.n_features_in_} features, the model {n}")
        nouns, adjectives = list(vocabulary.nouns), list(vocabulary.adjectives)
        counts = pd.DataFrame(data["cooccurrence"]["counts"]).T.loc[nouns, adjectives]
        counts = check_cooccurrence_counts(counts, model.noun_classifier_, vocabulary)
        counts.index.name, counts.columns.name = "noun", "adjective"
        model.cooccurrence_counts_ = counts
        model.cooccurrence_fractions_ = cooccurrence_fractions(counts, vocabulary)
        prototypes = pd.DataFrame(data["cooccurrence"]["prototypes"]).T.loc[nouns, adjectives]
        prototypes.index.name, prototypes.columns.name = "noun", "adjective"
        bad = set(np.unique(prototypes.to_numpy())) - {"+", "-", "*"}
        if bad:
            raise ValueError(f"co-occurrence prototypes hold {sorted(bad)}")
        model.cooccurrence_prototypes_ = prototypes
        if cls._evidence_on_load:  # else derived when first asked for (FittedCoLearner's)
            model.cooccurrence_evidence_ = model._derived_evidence()
        return model

    def _derived_evidence(self):
        """Table I's evidence, derived as fit derives it (Table II itself is read: a clusterer's labels)."""
        params = dict(self.cooccurrence_params or {})
        return cooccurrence_evidence(self.cooccurrence_counts_, self.vocabulary_, **params)


def read_colearner(cls: type, path):
    """The co-learner of class ``cls`` a model file holds (:meth:`CoLearnerState.from_dict`), checked.

    Raises
    ------
    ModelFileError
        If the file is not JSON, not a coconcepts model, of a newer version, or damaged (one
        line naming the file and what is wrong).
    """
    data = read_model_file(path)
    try:
        return cls.from_dict(data)
    except (KeyError, TypeError, ValueError, IndexError, AttributeError) as exc:
        raise ModelFileError(f"{path}: damaged coconcepts model ({type(exc).__name__}: {exc})") from None
