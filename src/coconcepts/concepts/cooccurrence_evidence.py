"""Co-occurrence that carries its evidence: which (noun, adjective) pairs stand out beyond chance.

Table II's labelling (three-means on the fractions, :mod:`coconcepts.concepts.cooccurrence`)
asks where a fraction falls among the others; it has no notion of how few objects a fraction
rests on. With one object left out of a noun whose objects are half heavy, its fraction moves to
0.4 or 0.6, becomes the extreme of an axis the nouns do not decide at all, and is labelled '+'
and '-'; Eq. 7 then pushes every object of that noun toward one pole. Here a pair is '+' or '-'
only where the noun's rate differs from the axis's overall rate by more than its count allows,
under a beta-binomial model whose spread of rates is each axis's own (empirical Bayes).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from numbers import Real

import numpy as np
import pandas as pd

from ..data.vocabulary import Vocabulary
from ..errors import ParameterError

__all__ = ["EVIDENCE_LEVEL", "PRIOR_STRENGTHS", "CooccurrenceEvidence", "cooccurrence_evidence"]

#: The prior strengths (in objects) among which empirical Bayes chooses each axis's: 10^-3 to 10^4.
PRIOR_STRENGTHS = np.logspace(-3.0, 4.0, 281)

#: A pair is '+' (or '-') where the posterior probability that the noun's rate of the adjective
#: is above (below) the axis's overall rate is at least this.
EVIDENCE_LEVEL = 0.95


@dataclass(frozen=True)
class CooccurrenceEvidence:
    """What Table I's counts say of every (noun, adjective) pair, under a beta-binomial model.

    Attributes
    ----------
    overall : Series of shape (n_adjectives,)
        p_a: the adjective's share of the objects whose pole on its axis is known.
    prior_strength : Series of shape (n_adjectives,)
        alpha of the adjective's axis (the same for both poles), in objects; NaN where the
        learning objects show one pole of the axis only.
    shrunk : DataFrame of shape (n_nouns, n_adjectives)
        The noun's rate, shrunk toward p_a by its count: (k + alpha p_a) / (m + alpha); NaN
        where the noun has no object of known pole on the axis.
    posterior : DataFrame of shape (n_nouns, n_adjectives)
        P(rate > p_a | k, m), the posterior probability that the noun carries the adjective
        more often than the axis's objects overall.
    labels : DataFrame of shape (n_nouns, n_adjectives)
        '+' where ``posterior`` is at least the level and ``shrunk`` above one half, '-' where
        the antonym's is, '*' otherwise.
    """

    overall: pd.Series
    prior_strength: pd.Series
    shrunk: pd.DataFrame
    posterior: pd.DataFrame
    labels: pd.DataFrame


def cooccurrence_evidence(
    counts: pd.DataFrame,
    vocabulary: Vocabulary,
    *,
    level: float = EVIDENCE_LEVEL,
    prior_strength: float | None = None,
) -> CooccurrenceEvidence:
    """Label each pair by whether its fraction differs from the axis's overall rate beyond chance.

    Per axis, with p the first pole's share of all objects whose pole is known: each noun's rate
    r_n of the first pole has the prior Beta(alpha p, alpha (1 - p)), centred on p, and its k of
    m objects are binomial given r_n, so its posterior is Beta(k + alpha p, m - k + alpha (1 - p))
    (the beta-binomial model). alpha, how far the nouns' rates spread around p, is the axis's
    own, chosen by empirical Bayes: the largest strength of :data:`PRIOR_STRENGTHS` maximising the
    marginal likelihood of all nouns' counts. An axis the nouns decide (rates near 0 and 1) gets
    a small alpha, and two objects of two can be '+'; an axis independent of the nouns (rates
    equal up to sampling) gets a large one, and nothing stands out.

    A pair is '+' where P(r_n > p) >= ``level`` and the shrunk rate is above one half, '-' where
    P(r_n < p) >= ``level`` and it is below, '*' otherwise; the two poles of an axis mirror each
    other. The first condition is the evidence; the second keeps Table II's sense, since Eq. 7
    pushes toward a '+' pole: a noun whose objects are tall half the time is more often tall
    than objects overall when only 15 % are, but it is not a tall noun.

    Parameters
    ----------
    counts : DataFrame of shape (n_nouns, n_adjectives)
        Table I (:func:`cooccurrence_counts`).
    vocabulary : Vocabulary
    level : float in (0.5, 1), default=0.95
    prior_strength : float > 0, optional
        A fixed alpha for every axis instead of empirical Bayes.

    Returns
    -------
    CooccurrenceEvidence

    Examples
    --------
    Worked by hand: four nouns of four objects on one axis, p = 1/2. When the nouns decide the
    axis (4, 0, 4, 0 of 4 hard) the likelihood grows as alpha falls (the grid's lowest, 0.001,
    wins) and every pair stands out; when each noun has 2 hard of 4, it grows with alpha (the
    highest, 10^4, wins: the nouns are the binomial's draws around p) and nothing does.

    >>> from coconcepts.data.vocabulary import Vocabulary
    >>> vocabulary = Vocabulary.create(["a", "b", "c", "d"], ["hard-soft"])
    >>> decided = pd.DataFrame({"hard": [4, 0, 4, 0], "soft": [0, 4, 0, 4]}, index=list("abcd"))
    >>> evidence = cooccurrence_evidence(decided, vocabulary)
    >>> float(evidence.prior_strength["hard"]), evidence.labels["hard"].tolist(), evidence.labels["soft"].tolist()
    (0.001, ['+', '-', '+', '-'], ['-', '+', '-', '+'])
    >>> even = pd.DataFrame({"hard": [2, 2, 2, 2], "soft": [2, 2, 2, 2]}, index=list("abcd"))
    >>> evidence = cooccurrence_evidence(even, vocabulary)
    >>> float(evidence.prior_strength["hard"]), evidence.labels["hard"].tolist()
    (10000.0, ['*', '*', '*', '*'])
    """
    if not 0.5 < float(level) < 1.0:
        raise ParameterError(f"the co-occurrence evidence level must be in (0.5, 1), not {level!r}")
    if prior_strength is not None and not (isinstance(prior_strength, Real) and 0 < prior_strength < np.inf):
        raise ParameterError(f"the co-occurrence prior strength must be a positive number, not {prior_strength!r}")
    # numpy arrays filled axis by axis, framed once at the end: cell assignments through pandas'
    # .loc took most of the 40 ms this costs on CY101 (20 nouns, 8 axes), in every fit.
    column = {str(name): k for k, name in enumerate(counts.columns)}
    shrunk, posterior = np.full(counts.shape, np.nan), np.full(counts.shape, np.nan)
    labels = np.full(counts.shape, "*", dtype=object)
    overall, strength = np.full(counts.shape[1], np.nan), np.full(counts.shape[1], np.nan)
    for axis in vocabulary.axes:
        one, other = column[axis.first], column[axis.second]
        k = counts[axis.first].to_numpy(dtype=float)
        m = k + counts[axis.second].to_numpy(dtype=float)  # the noun's objects of known pole
        seen = m > 0
        if not seen.any():
            continue
        p = k[seen].sum() / m[seen].sum()
        overall[one], overall[other] = p, 1.0 - p
        if not 0.0 < p < 1.0:  # one pole only: every noun is at the overall rate
            shrunk[seen, one], shrunk[seen, other] = p, 1.0 - p
            posterior[seen, one] = posterior[seen, other] = 0.5
            continue
        alpha = _prior_strength(k[seen], m[seen], p) if prior_strength is None else float(prior_strength)
        strength[one] = strength[other] = alpha
        a, b = k[seen] + alpha * p, m[seen] - k[seen] + alpha * (1.0 - p)
        from scipy.special import betainc  # here: an answer that needs no evidence never imports scipy

        above, below = betainc(b, a, 1.0 - p), betainc(a, b, p)  # P(r > p), P(r < p)
        rate = a / (a + b)
        shrunk[seen, one], shrunk[seen, other] = rate, 1.0 - rate
        posterior[seen, one], posterior[seen, other] = above, below
        first = np.where((above >= level) & (rate > 0.5), "+", np.where((below >= level) & (rate < 0.5), "-", "*"))
        labels[seen, one] = first
        labels[seen, other] = np.array([{"+": "-", "-": "+"}.get(x, "*") for x in first])
    frame = functools.partial(pd.DataFrame, index=counts.index, columns=counts.columns)
    return CooccurrenceEvidence(
        pd.Series(overall, index=counts.columns),
        pd.Series(strength, index=counts.columns),
        frame(shrunk),
        frame(posterior),
        frame(labels),
    )


def _prior_strength(k: np.ndarray, m: np.ndarray, p: float) -> float:
    """Empirical Bayes: the alpha of largest beta-binomial marginal likelihood (the largest on a tie).

    With every noun of one object the likelihood does not depend on alpha (one object cannot
    show a spread of rates): the tie goes to the largest alpha, which labels nothing.
    """
    from scipy.special import betaln

    alpha = PRIOR_STRENGTHS[:, None]
    log_likelihood = np.sum(
        betaln(k + alpha * p, m - k + alpha * (1.0 - p)) - betaln(alpha * p, alpha * (1.0 - p)), axis=1
    )
    best = log_likelihood.max()
    return float(PRIOR_STRENGTHS[np.flatnonzero(log_likelihood >= best - 1e-9 * max(1.0, abs(best)))[-1]])
