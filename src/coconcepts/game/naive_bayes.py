"""The games' calibrated probability: naive Bayes over adjectives, from smoothed co-occurrence.

The paper's c_n (Eq. 6) ranks nouns but is not a probability: it ignores how often a noun was
seen, and a '*' pair counts as much as a '-' one. Beside it the games use a small generative
model read off the same learning set (Table I):

* the prior of a noun is the share of the learning objects that carry it,
  ``P(n) = N_n / N``;
* each axis is an independent yes/no trait given the noun, with Laplace-smoothed co-occurrence
  fractions, ``P(a | n) = (count(n, a) + alpha) / (known(n, axis) + 2 alpha)``, where
  ``count(n, a)`` is Table I and ``known(n, axis)`` the number of the noun's objects whose pole
  on ``a``'s axis is known (with every pole known, ``N_n``);
* given poles ``A`` (at most one per axis), ``P(n | A) = P(n) prod_a P(a | n) / Z``.

Smoothing keeps every noun possible: a pole that none of a noun's learning objects had still
gets ``alpha / (known + 2 alpha)``, so an answer against what was learned lowers a noun without
ruling it out.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..concepts.colearner_answers import check_fitted
from ..concepts.cooccurrence import known_pole_counts
from ..errors import ParameterError

__all__ = ["AdjectiveNaiveBayes", "noun_object_counts"]


def noun_object_counts(model) -> pd.Series:
    """How many learning objects each noun had, in vocabulary order.

    Read from the noun classifier's statistics; a model without them falls back on the largest
    number of known poles over the axes (the same when every pole is known).
    """
    nouns = list(model.vocabulary_.nouns)
    statistics = getattr(model.noun_classifier_, "statistics_", None)
    if statistics is not None:
        by_class = dict(zip(model.noun_classifier_.classes_.tolist(), np.asarray(statistics.counts), strict=True))
        return pd.Series([float(by_class[noun]) for noun in nouns], index=nouns)
    known = known_pole_counts(model.cooccurrence_counts_, model.vocabulary_)
    return known.max(axis=1).astype(float).loc[nouns]


@dataclass(frozen=True, eq=False)
class AdjectiveNaiveBayes:
    """Naive Bayes over a model's adjectives (see the module docstring for the model).

    Parameters
    ----------
    nouns : tuple of str
    adjectives : tuple of str
        Every pole, axis by axis, as ``Vocabulary.adjectives``.
    prior : ndarray of shape (n_nouns,)
        P(n), summing to one.
    likelihood : ndarray of shape (n_nouns, n_adjectives)
        P(a | n); the two poles of an axis sum to one for every noun.
    counts : ndarray of shape (n_nouns, n_adjectives)
        Table I, the learned co-occurrence counts.

    Examples
    --------
    >>> from coconcepts.data.paper import table_i_labels
    >>> from coconcepts.data.synthetic import make_feature_table
    >>> from coconcepts.concepts.colearner import CoLearner
    >>> t = make_feature_table(table_i_labels(), seed=0)
    >>> model = CoLearner(random_state=0).fit(t.features, t.nouns, t.poles, modalities=t.modalities)
    >>> bayes = AdjectiveNaiveBayes.from_model(model)
    >>> bayes.prior.tolist()
    [0.2, 0.3, 0.2, 0.3]
    >>> round(float(bayes.likelihood[0, bayes.adjectives.index("edgy")]), 4)  # (4 + 1) / (4 + 2)
    0.8333
    """

    nouns: tuple[str, ...]
    adjectives: tuple[str, ...]
    prior: np.ndarray
    likelihood: np.ndarray
    counts: np.ndarray

    @classmethod
    def from_model(cls, model, *, alpha: float = 1.0) -> AdjectiveNaiveBayes:
        """The naive Bayes model of a fitted :class:`~coconcepts.CoLearner`.

        Parameters
        ----------
        model : CoLearner
            Fitted.
        alpha : float, default=1.0
            Laplace pseudo-count added to each pole of each axis (> 0).
        """
        check_fitted(model)
        alpha = check_alpha(alpha)
        vocabulary = model.vocabulary_
        nouns, adjectives = list(vocabulary.nouns), list(vocabulary.adjectives)
        counts = model.cooccurrence_counts_.loc[nouns, adjectives].to_numpy(dtype=float)
        known = known_pole_counts(model.cooccurrence_counts_, vocabulary).loc[nouns, adjectives]
        likelihood = (counts + alpha) / (known.to_numpy(dtype=float) + 2 * alpha)
        objects = noun_object_counts(model).to_numpy()
        prior = objects / objects.sum()
        return cls(tuple(nouns), tuple(adjectives), prior, likelihood, counts)

    def columns(self, adjectives: Iterable[str]) -> list[int]:
        """The likelihood columns of ``adjectives`` (already checked to be known)."""
        return [self.adjectives.index(adjective) for adjective in adjectives]

    def posterior(self, adjectives: Iterable[str]) -> np.ndarray:
        """P(n | adjectives) of every noun, summing to one (the prior for no adjectives)."""
        log_joint = np.log(self.prior) + np.log(self.likelihood[:, self.columns(adjectives)]).sum(axis=1)
        log_joint -= log_joint.max()
        joint = np.exp(log_joint)
        return joint / joint.sum()

    def predictive(self, posterior: np.ndarray, adjective: str) -> float:
        """P(the object has ``adjective``) when the noun is distributed as ``posterior``."""
        return float(posterior @ self.likelihood[:, self.adjectives.index(adjective)])

    def update(self, posterior: np.ndarray, adjective: str) -> np.ndarray:
        """The posterior after learning that the object has ``adjective`` (Bayes' rule)."""
        joint = posterior * self.likelihood[:, self.adjectives.index(adjective)]
        return joint / joint.sum()


def check_alpha(alpha: float) -> float:
    """``alpha`` as a float if it is a positive number, else a :class:`ParameterError`."""
    try:
        value = float(alpha)
    except (TypeError, ValueError):
        raise ParameterError(f"alpha must be a positive number, not {alpha!r}") from None
    if not np.isfinite(value) or value <= 0:
        raise ParameterError(f"alpha must be a positive number (Laplace smoothing), not {alpha!r}")
    return value
