""" "What object is it?" (Sect. III-B, Table VIII): adjectives in, nouns ranked out.

Two scores per noun:

* ``c_n``, Eq. 6 of the paper: the share of the given adjectives that consistently co-occur
  with the noun, ``c_n = sum_{a in A} c(n, a) / |A|`` with ``c(n, a) = 1`` for a '+' pair of
  Table II and 0 otherwise;
* ``probability``, P(n | A) of the naive Bayes model of :mod:`coconcepts.game.naive_bayes`
  (Laplace-smoothed Table I fractions and a prior from the nouns' learning counts), a calibrated
  probability over the nouns that also breaks c_n's many ties.

Nouns are ranked by probability, then by c_n, then in vocabulary order, so that the
probabilities read in rank order; ``by="c_n"`` ranks as the paper's Table VIII does (c_n, then
probability). :func:`judge_fit` says when the adjectives fit no learned noun well (the paper:
low confidences are a sign that a description fits nothing learned).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..concepts.colearner_answers import check_fitted
from ..concepts.combination import noun_cooccurrence
from ..data.vocabulary import suggest
from ..errors import ParameterError, VocabularyError
from .naive_bayes import AdjectiveNaiveBayes

__all__ = [
    "RANKINGS",
    "Fit",
    "NounScore",
    "check_adjectives",
    "judge_fit",
    "noun_cooccurrence_scores",
    "parse_words",
    "rank_nouns",
]


@dataclass(frozen=True)
class NounScore:
    """One noun's scores for a set of adjectives.

    Attributes
    ----------
    noun : str
    c_n : float
        Eq. 6 of the paper, in [0, 1].
    probability : float
        P(noun | adjectives) under the smoothed naive Bayes model; over all nouns they sum to one.
    """

    noun: str
    c_n: float
    probability: float


def parse_words(text: str) -> list[str]:
    """The words of ``text``, split at spaces and commas.

    Examples
    --------
    >>> parse_words(" hard, round  noisy")
    ['hard', 'round', 'noisy']
    """
    return [word for word in re.split(r"[\s,;]+", text) if word]


def check_adjectives(model, adjectives: Iterable[str] | str) -> tuple[str, ...]:
    """The given adjectives, checked against the model's vocabulary, repeats dropped.

    Parameters
    ----------
    model : CoLearner
        Fitted.
    adjectives : iterable of str, or str
        Poles such as ``["hard", "round"]``; a string is split at spaces and commas. Case is
        ignored when it does not match exactly.

    Returns
    -------
    tuple of str
        The known poles, in the order given.

    Raises
    ------
    VocabularyError
        No adjective; an unknown word (naming the nearest known ones); a noun given as an
        adjective; or both poles of one axis (an object is hard or soft, not both).
    """
    check_fitted(model)
    vocabulary = model.vocabulary_
    words = parse_words(adjectives) if isinstance(adjectives, str) else [str(word).strip() for word in adjectives]
    words = [word for word in words if word]
    if not words:
        raise VocabularyError(f"give at least one adjective (known: {', '.join(vocabulary.adjectives)})")
    lower = {adjective.lower(): adjective for adjective in vocabulary.adjectives}
    checked: list[str] = []
    for word in words:
        adjective = word if word in vocabulary.adjectives else lower.get(word.lower())
        if adjective is None:
            raise VocabularyError(_unknown_adjective(word, vocabulary))
        if adjective in checked:
            continue
        antonym = vocabulary.axis_of(adjective).other(adjective)
        if antonym in checked:
            raise VocabularyError(
                f"{antonym!r} and {adjective!r} are the two poles of the axis "
                f"{vocabulary.axis_of(adjective).name!r}: an object is one or the other, so give only one of them"
            )
        checked.append(adjective)
    return tuple(checked)


def _unknown_adjective(word: str, vocabulary) -> str:
    known = vocabulary.adjectives
    if word in vocabulary.nouns or word.lower() in {noun.lower() for noun in vocabulary.nouns}:
        return f"{word!r} is a noun, not an adjective (adjectives: {', '.join(known)})"
    close = suggest(word, known) or suggest(word.lower(), known)
    hint = f"; did you mean {' or '.join(repr(c) for c in close)}?" if close else ""
    return f"unknown adjective {word!r}{hint} (known: {', '.join(known)})"


def noun_cooccurrence_scores(model, adjectives: Iterable[str] | str) -> pd.Series:
    """c_n of every noun for the given adjectives (Eq. 6 of the paper).

    Parameters
    ----------
    model : CoLearner
        Fitted.
    adjectives : iterable of str, or str
        Checked by :func:`check_adjectives`.

    Returns
    -------
    Series of shape (n_nouns,)
        In [0, 1], indexed by noun in vocabulary order.
    """
    checked = check_adjectives(model, adjectives)
    weights = model.cooccurrence_weights_.loc[list(model.vocabulary_.nouns)]
    columns = [list(weights.columns).index(adjective) for adjective in checked]
    return pd.Series(noun_cooccurrence(weights.to_numpy(), np.array([columns]))[0], index=weights.index)


RANKINGS = ("probability", "c_n")


def rank_nouns(
    model, adjectives: Iterable[str] | str, *, alpha: float = 1.0, by: str = "probability"
) -> list[NounScore]:
    """Every noun, best first, with its c_n (Eq. 6) and its probability given ``adjectives``.

    Parameters
    ----------
    model : CoLearner
        Fitted.
    adjectives : iterable of str, or str
        Poles, at most one per axis (see :func:`check_adjectives`).
    alpha : float, default=1.0
        Laplace pseudo-count of the naive Bayes probability.
    by : {"probability", "c_n"}, default="probability"
        Rank by probability (ties by c_n), so that the probabilities read in rank order; or by
        c_n as the paper's Table VIII does (ties by probability).

    Returns
    -------
    list of NounScore
        Ranked by ``by``, then by the other score, then in vocabulary order.

    Examples
    --------
    >>> from coconcepts.data.paper import table_i_labels
    >>> from coconcepts.data.synthetic import make_feature_table
    >>> from coconcepts.concepts.colearner import CoLearner
    >>> t = make_feature_table(table_i_labels(), seed=0)
    >>> model = CoLearner(random_state=0).fit(t.features, t.nouns, t.poles, modalities=t.modalities)
    >>> [(s.noun, s.c_n) for s in rank_nouns(model, ["hard", "short", "thick", "edgy"], by="c_n")[:2]]
    [('box', 1.0), ('cup', 0.75)]
    """
    if by not in RANKINGS:
        raise ParameterError(f"by must be one of {RANKINGS}, not {by!r}")
    checked = check_adjectives(model, adjectives)
    c_n = noun_cooccurrence_scores(model, checked)
    probability = AdjectiveNaiveBayes.from_model(model, alpha=alpha).posterior(checked)
    nouns = list(model.vocabulary_.nouns)

    def key(k: int):
        c, p = -round(float(c_n.iloc[k]), 12), -round(float(probability[k]), 12)
        return (c, p, k) if by == "c_n" else (p, c, k)

    return [NounScore(nouns[k], float(c_n.iloc[k]), float(probability[k])) for k in sorted(range(len(nouns)), key=key)]


@dataclass(frozen=True)
class Fit:
    """How well some adjectives fit the nouns learned (the paper: a low score says they fit none).

    Attributes
    ----------
    fits : bool
        Some noun's c_n (Eq. 6) reaches ``fit_below``: a learned noun consistently carries at
        least that share of the adjectives.
    best_c_n : float
        The largest c_n.
    noun : str
        The most probable noun.
    unseen : tuple of str
        The adjectives that none of ``noun``'s learning objects had (Table I count 0).
    """

    fits: bool
    best_c_n: float
    noun: str
    unseen: tuple[str, ...]


def judge_fit(model, adjectives: Iterable[str] | str, *, alpha: float = 1.0, fit_below: float = 0.5) -> Fit:
    """Whether ``adjectives`` describe any learned noun well (see :class:`Fit`).

    Examples
    --------
    >>> from coconcepts.data.paper import table_i_labels
    >>> from coconcepts.data.synthetic import make_feature_table
    >>> from coconcepts.concepts.colearner import CoLearner
    >>> t = make_feature_table(table_i_labels(), seed=0)
    >>> model = CoLearner(random_state=0).fit(t.features, t.nouns, t.poles, modalities=t.modalities)
    >>> judge_fit(model, "round thin soft tall")
    Fit(fits=False, best_c_n=0.25, noun='cylinder', unseen=())
    >>> judge_fit(model, "soft edgy").unseen  # the likeliest noun, box, was never soft
    ('soft',)
    """
    if not 0.0 <= float(fit_below) <= 1.0:
        raise ParameterError(f"fit_below must be in [0, 1], not {fit_below!r}")
    checked = check_adjectives(model, adjectives)
    scores = rank_nouns(model, checked, alpha=alpha)
    best = max(score.c_n for score in scores)
    noun = scores[0].noun
    unseen = tuple(a for a in checked if model.cooccurrence_counts_.loc[noun, a] == 0)
    return Fit(best >= float(fit_below) - 1e-12, float(best), noun, unseen)
