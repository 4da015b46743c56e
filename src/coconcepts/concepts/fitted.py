"""A fitted model read from its file that answers at once: no scikit-learn, no refitting.

``coconcepts guess``, ``predict``, ``show`` and the games only answer: they need the model's
arrays and the equations, not an estimator that learns. Importing scikit-learn costs a second
or more (it pulls in scipy.stats), several times reading and answering (issue 27), so these
read the model file into a :class:`FittedCoLearner`: the same reader and checks as
:func:`coconcepts.concepts.colearner.load_model` (:mod:`.colearner_state`,
:mod:`.prototype_state`, :mod:`.state_checks`, :mod:`.constraints`), the same derivation of
the fitted state and the same answers (:mod:`.prototype_answers`, :mod:`.colearner_answers`):
one implementation of Eqs. 3-8 that the estimators share, so that its answers are the
estimator's, bit for bit (``tests/concepts/test_fitted.py``).

What learns (``fit``, ``partial_fit``, the classroom's lessons) keeps the estimator;
:meth:`FittedCoLearner.learner` turns an answering model into one.
"""

from __future__ import annotations

from functools import cached_property
from typing import ClassVar

import numpy as np

from ..errors import DataError
from .colearner_answers import CoLearnerAnswers
from .colearner_params import COLEARNER_CONSTRAINTS
from .colearner_state import CoLearnerState, read_colearner
from .prototype_answers import PrototypeAnswers
from .prototype_params import PROTOTYPE_CONSTRAINTS
from .prototype_state import PrototypeState

__all__ = ["FittedCoLearner", "FittedPrototypes", "load_fitted"]


class _Parameters:
    """Parameters as the estimators keep them: given by name, the rest at their defaults (a mixin)."""

    #: The estimator's parameters and defaults (``tests/concepts/test_fitted.py`` holds them equal).
    DEFAULTS: ClassVar[dict] = {}
    #: The estimator this stands for, named in the messages (a bad file reads as it would for it).
    _estimator_name: ClassVar[str] = ""

    def __init__(self, **params) -> None:
        unknown = sorted(set(params) - set(self.DEFAULTS))
        if unknown:  # as the estimator's __init__ refuses it, in Python's words
            raise TypeError(f"{self._estimator_name}.__init__() got an unexpected keyword argument {unknown[0]!r}")
        for name, default in self.DEFAULTS.items():
            setattr(self, name, params.get(name, default))

    def get_params(self, deep: bool = False) -> dict:
        """The parameters by name, as scikit-learn's ``get_params`` gives them: in sorted order.

        The order matters: a model's file text (and the digest a lessons database keeps of its
        base) must be the estimator's, key for key.
        """
        return {name: getattr(self, name) for name in sorted(self.DEFAULTS)}


class FittedPrototypes(_Parameters, PrototypeState, PrototypeAnswers):
    """A fitted prototype classifier as read from a model file: its state and its answers only.

    The state and answers of :class:`~coconcepts.concepts.prototype.PrototypeClassifier`
    (``classes_``, ``means_``, ``relevance_``, ..., ``predict_proba``, ``predict``), without
    its fitting and without scikit-learn. Made by :meth:`from_dict`.
    """

    DEFAULTS: ClassVar[dict] = {
        "relevance": "rgng",
        "spread": "std",
        "pooled": True,
        "relevance_scope": None,
        "distance": "paper",
        "variance_floor": 0.3,
        "shrink_threshold": None,
        "priors": None,
        "standardize": True,
        "relevance_params": None,
        "random_state": None,
    }
    _parameter_constraints: ClassVar[dict] = PROTOTYPE_CONSTRAINTS
    _estimator_name: ClassVar[str] = "PrototypeClassifier"

    def _rows(self, X) -> np.ndarray:
        """``X`` as finite float rows of the classifier's features (the estimator's ``validate_data``)."""
        X = np.asarray(X, dtype=np.float64)
        if X.ndim != 2 or X.shape[1] != self.n_features_in_:
            raise DataError(f"X of shape {X.shape}: expected rows of {self.n_features_in_} features")
        if not np.all(np.isfinite(X)):
            raise DataError("X holds NaN or infinite values")
        return X

    def distances(self, X) -> np.ndarray:
        """Eq. 3 (or ``distance``'s rule): distance of each object to each class, (n_objects, n_classes)."""
        return self._distances(self._rows(X))

    def predict_proba(self, X) -> np.ndarray:
        """Eqs. 5 / 8 (with ``priors`` if given): similarity to each class, rows summing to one."""
        return self._similarities(self._rows(X))


class FittedCoLearner(_Parameters, CoLearnerState, CoLearnerAnswers):
    """A fitted co-learner as read from a model file: its state and its answers, no scikit-learn.

    The attributes and answering methods of :class:`~coconcepts.concepts.colearner.CoLearner`
    (``vocabulary_``, ``noun_classifier_``, ``cooccurrence_counts_``, ...,
    ``predict_nouns``, ``predict_adjectives``, ``predict``, ``perceptual_scores``,
    ``combined_scores``), so that the games and the command line take either. Made by
    :func:`load_fitted` (or :meth:`from_dict`); it does not learn (:meth:`learner` does).

    Examples
    --------
    >>> from coconcepts.concepts.colearner import CoLearner
    >>> X = np.array([[0.0], [0.1], [1.0], [1.1], [2.0], [2.1]])
    >>> import pandas as pd
    >>> adjectives = pd.DataFrame({"hard-soft": ["hard", "hard", "hard", "soft", "soft", "soft"]})
    >>> learner = CoLearner(random_state=0).fit(X, ["box", "box", "cup", "cup", "ball", "ball"], adjectives)
    >>> fitted = FittedCoLearner.from_dict(learner.to_dict())
    >>> fitted.predict(np.array([[0.05], [2.05]]))["noun"].tolist()
    ['box', 'ball']
    """

    DEFAULTS: ClassVar[dict] = {
        "w_an": 0.2,
        "w_na": 0.2,
        "relevance": "rgng",
        "spread": "std",
        "pooled": True,
        "cooccurrence": "three-means",
        "cooccurrence_value": "binary",
        "cooccurrence_params": None,
        "relevance_params": None,
        "relevance_scope": None,
        "distance": "paper",
        "variance_floor": 0.3,
        "shrink_threshold": None,
        "priors": None,
        "targets": None,
        "random_state": None,
    }
    _parameter_constraints: ClassVar[dict] = COLEARNER_CONSTRAINTS
    _estimator_name: ClassVar[str] = "CoLearner"
    # The evidence (scipy.special's incomplete beta) only when asked for: the answers of
    # cooccurrence_value="binary" never need it.
    _evidence_on_load = False

    @classmethod
    def _classifier_class(cls) -> type[FittedPrototypes]:
        return FittedPrototypes

    @cached_property
    def cooccurrence_evidence_(self):
        """The beta-binomial evidence of Table I's counts, derived on first use as loading derives it."""
        return self._derived_evidence()

    def learner(self):
        """The :class:`~coconcepts.concepts.colearner.CoLearner` of this state, which can go on learning.

        Imports scikit-learn; the estimator is read from this model's own state, so that it
        answers exactly as this does.
        """
        from .colearner import CoLearner

        return CoLearner.from_dict(self.to_dict())


def load_fitted(path) -> FittedCoLearner:
    """Read a model file written by ``coconcepts fit`` (or ``save_model``) to answer with; never runs code.

    Checked as :func:`coconcepts.concepts.colearner.load_model` checks it (the same reader).

    Raises
    ------
    ModelFileError
        If the file is not JSON, not a coconcepts model, of a newer version, or damaged.
    """
    return read_colearner(FittedCoLearner, path)
