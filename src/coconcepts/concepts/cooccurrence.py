"""Noun–adjective co-occurrence: counts (Table I), fractions, prototypes (Table II), c(n, a).

For every noun, count how many of its learning objects carry each adjective (Table I). Divide
by the number of the noun's objects whose pole on that adjective's axis is known (with every
pole known, as in the paper, that is the noun's object count), and cluster these fractions into
three groups: '+' (consistent co-occurrence) near 1, '-' (consistent non-co-occurrence) near 0,
'*' in between (Table II). c(n, a) is 1 for a '+' pair and 0 otherwise (Sect. II-F: "if a noun
is not consistently co-occurring with an adjective, that adjective does not contribute").

The default clusterer, three-means on the fractions started from their minimum, median and
maximum, reproduces Table II from Table I exactly (see the tests).

Beyond the paper, ``method="beta-binomial"`` labels a pair by its evidence rather than by where
its fraction falls among the others' (:mod:`~coconcepts.concepts.cooccurrence_evidence`): '+' or '-' only where the
noun's rate of the adjective differs from the axis's overall rate by more than the few objects it
rests on allow, '*' otherwise; and c(n, a) may be the noun's shrunk fraction instead of 1
(:func:`cooccurrence_weights` with ``shrunk``), so that a noun that says little pulls little.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from ..data.vocabulary import Vocabulary
from ..errors import ClusteringError, ParameterError
from ..seeds import spawn_seeds
from .cooccurrence_evidence import CooccurrenceEvidence, cooccurrence_evidence

__all__ = [
    "COOCCURRENCE_METHODS",
    "COOCCURRENCE_VALUES",
    "cooccurrence_counts",
    "cooccurrence_fractions",
    "cooccurrence_prototypes",
    "cooccurrence_weights",
    "known_pole_counts",
    "learn_cooccurrence",
    "three_means",
]

COOCCURRENCE_METHODS = ("three-means", "kmeans", "rgng", "beta-binomial")

#: c(n, a) of a pair: ``"binary"`` (the paper: 1 for '+', 0 otherwise) or ``"shrunk"`` (the
#: shrunk fraction for '+' and '-', 0 for '*').
COOCCURRENCE_VALUES = ("binary", "shrunk")



def cooccurrence_counts(
    nouns: pd.Series, poles: pd.DataFrame, vocabulary: Vocabulary
) -> pd.DataFrame:
    """Table I: for each noun, how many of its objects carry each adjective.

    Parameters
    ----------
    nouns : Series of shape (n_objects,)
        The noun of each learning object.
    poles : DataFrame of shape (n_objects, n_axes)
        One column per axis (``"hard-soft"``), a pole or missing per object.
    vocabulary : Vocabulary
        The nouns and axes (rows and column pairs of the result).

    Returns
    -------
    DataFrame of shape (n_nouns, n_adjectives)
        Integer counts; rows are nouns, columns the adjectives axis by axis.
    """
    nouns = np.asarray(nouns, dtype=object)
    # One (noun x object) indicator against one (object x adjective) indicator: a product of
    # small integer matrices (cell by cell through pandas, it was most of a fit on 20 objects).
    of_noun = np.array([nouns == noun for noun in vocabulary.nouns], dtype=np.int64).reshape(-1, len(nouns))
    has_pole = np.array(
        [np.asarray(poles[axis.name], dtype=object) == pole for axis in vocabulary.axes for pole in axis.poles],
        dtype=np.int64,
    ).reshape(-1, len(nouns))
    counts = pd.DataFrame(of_noun @ has_pole.T, index=list(vocabulary.nouns), columns=list(vocabulary.adjectives))
    counts.index.name, counts.columns.name = "noun", "adjective"
    return counts


def known_pole_counts(counts: pd.DataFrame, vocabulary: Vocabulary) -> pd.DataFrame:
    """For each noun and adjective, how many of the noun's objects have a known pole on its axis."""
    return pd.DataFrame(_known(counts, vocabulary), index=counts.index, columns=counts.columns)


def cooccurrence_fractions(counts: pd.DataFrame, vocabulary: Vocabulary) -> pd.DataFrame:
    """Counts over the number of objects with a known pole on the axis (NaN where none is known)."""
    known = _known(counts, vocabulary).astype(float)
    fractions = np.full(known.shape, np.nan)
    np.divide(counts.to_numpy(dtype=float), known, out=fractions, where=known > 0)
    return pd.DataFrame(fractions, index=counts.index, columns=counts.columns)


def _known(counts: pd.DataFrame, vocabulary: Vocabulary) -> np.ndarray:
    # In numpy: column by column through pandas it was a sixth of a fit on CY101.
    values = counts.to_numpy()
    known = values.copy()
    for axis in vocabulary.axes:
        first, second = counts.columns.get_loc(axis.first), counts.columns.get_loc(axis.second)
        known[:, first] = known[:, second] = values[:, first] + values[:, second]
    return known


def three_means(values: np.ndarray, *, max_iter: int = 100) -> tuple[np.ndarray, np.ndarray]:
    """One-dimensional k-means with k = 3, started from the minimum, median and maximum.

    Deterministic: no random start, ties to the lower centre.

    Parameters
    ----------
    values : ndarray of shape (n,)
        Finite numbers with at least three distinct values.

    Returns
    -------
    assignment : ndarray of shape (n,)
        Index (0 lowest, 2 highest centre) of each value's cluster.
    centres : ndarray of shape (3,)
        The centres, ascending.

    Examples
    --------
    >>> assignment, centres = three_means(np.array([0.0, 0.1, 0.5, 0.55, 0.9, 1.0]))
    >>> assignment.tolist(), centres.round(3).tolist()
    ([0, 0, 1, 1, 2, 2], [0.05, 0.525, 0.95])
    """
    values = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(values)):
        raise ClusteringError("co-occurrence fractions must be finite to cluster")
    if len(np.unique(values)) < 3:
        raise ClusteringError(
            f"{len(np.unique(values))} distinct co-occurrence fraction(s) cannot form 3 clusters"
        )
    centres = np.array([values.min(), np.median(values), values.max()])
    assignment = np.zeros(len(values), dtype=int)
    for _ in range(max_iter):
        assignment = np.argmin(np.abs(values[:, None] - centres[None, :]), axis=1)
        updated = np.array(
            [values[assignment == k].mean() if np.any(assignment == k) else centres[k] for k in range(3)]
        )
        if np.array_equal(updated, centres):
            break
        centres = updated
    order = np.argsort(centres, kind="stable")
    rank = np.empty(3, dtype=int)
    rank[order] = np.arange(3)
    return rank[assignment], centres[order]


def _cluster_fractions(values: np.ndarray, method: str, random_state) -> np.ndarray:
    """Cluster index 0 (lowest centre) .. 2 (highest) for each value."""
    if method == "three-means":
        return three_means(values)[0]
    points = values.reshape(-1, 1)
    (random_state,) = spawn_seeds(random_state, 1)  # an integer, which every clusterer takes
    if method == "kmeans":
        from sklearn.cluster import KMeans

        model = KMeans(3, n_init=10, random_state=random_state).fit(points)
        centres, assignment = model.cluster_centers_.ravel(), model.labels_
    else:
        from .rgng import RobustGrowingNeuralGas

        model = RobustGrowingNeuralGas(n_clusters=3, max_nodes=3, random_state=random_state)
        model.fit(points)
        centres = model.cluster_centers_.ravel()
        assignment = np.argmin(np.abs(values[:, None] - centres[None, :]), axis=1)
    order = np.argsort(centres, kind="stable")
    rank = np.empty(len(centres), dtype=int)
    rank[order] = np.arange(len(centres))
    return rank[assignment]


def cooccurrence_prototypes(
    fractions: pd.DataFrame,
    *,
    method: str = "three-means",
    random_state=None,
    counts: pd.DataFrame | None = None,
    vocabulary: Vocabulary | None = None,
    params: dict | None = None,
) -> pd.DataFrame:
    """Table II: '+', '-' or '*' for every noun–adjective pair, by clustering the fractions.

    Parameters
    ----------
    fractions : DataFrame of shape (n_nouns, n_adjectives)
        From :func:`cooccurrence_fractions`; NaN (no known pole) is labelled '*'.
    method : {"three-means", "kmeans", "rgng", "beta-binomial"}
        How the known fractions are clustered; the highest cluster is '+', the lowest '-'.
        ``"beta-binomial"`` does not cluster: it labels each pair by its evidence
        (:func:`~.cooccurrence_evidence.cooccurrence_evidence`), from ``counts`` and ``vocabulary``.
    random_state : int, Generator or None
        Seed for ``"kmeans"`` and ``"rgng"``.
    counts : DataFrame of shape (n_nouns, n_adjectives), optional
        Table I (:func:`cooccurrence_counts`); needed by ``"beta-binomial"``.
    vocabulary : Vocabulary, optional
        Needed by ``"beta-binomial"`` (which adjectives are an axis's two poles).
    params : dict, optional
        ``"beta-binomial"``'s ``level`` and ``prior_strength``.

    Returns
    -------
    DataFrame of the same shape, of '+', '-', '*'.

    Notes
    -----
    Fallback (documented, tested): with fewer than three distinct fractions, a clusterer's 1
    is '+', 0 is '-' and anything between '*'.
    """
    if method not in COOCCURRENCE_METHODS:
        raise ValueError(f"co-occurrence method must be one of {COOCCURRENCE_METHODS}, not {method!r}")
    if method == "beta-binomial":
        if counts is None or vocabulary is None:
            raise ParameterError("the 'beta-binomial' co-occurrence labelling needs the counts and the vocabulary")
        return cooccurrence_evidence(counts, vocabulary, **dict(params or {})).labels
    values = fractions.to_numpy(dtype=float)
    known = np.isfinite(values)
    labels = np.full(values.shape, "*", dtype="<U1")
    known_values = values[known]
    if len(np.unique(known_values)) < 3:
        labels[known & (values == 1.0)] = "+"
        labels[known & (values == 0.0)] = "-"
    else:
        assignment = _cluster_fractions(known_values, method, random_state)
        labels[known] = np.array(["-", "*", "+"])[assignment]
    return pd.DataFrame(labels, index=fractions.index, columns=fractions.columns)


def learn_cooccurrence(
    counts: pd.DataFrame, vocabulary: Vocabulary, *, method: str = "three-means", params: dict | None = None,
    random_state=None,
) -> tuple[pd.DataFrame, pd.DataFrame, CooccurrenceEvidence]:
    """From Table I's counts, what a co-learner keeps: the fractions, Table II and the evidence.

    ``fit`` and ``partial_fit`` both end here, so that they agree.
    """
    fractions = cooccurrence_fractions(counts, vocabulary)
    evidence = cooccurrence_evidence(counts, vocabulary, **dict(params or {}))
    if method == "beta-binomial":
        return fractions, evidence.labels, evidence
    if method not in COOCCURRENCE_METHODS:
        raise ValueError(f"co-occurrence method must be one of {COOCCURRENCE_METHODS}, not {method!r}")
    return fractions, cooccurrence_prototypes(fractions, method=method, random_state=random_state), evidence


def cooccurrence_weights(prototypes: pd.DataFrame, shrunk: pd.DataFrame | None = None) -> pd.DataFrame:
    """c(n, a) of Eqs. 6 and 7: 1.0 for a '+' pair, 0.0 for '-' and '*'.

    With ``shrunk`` (:attr:`~.cooccurrence_evidence.CooccurrenceEvidence.shrunk`), the paper's
    words read literally: "the co-occurrence value of noun n with adjective a taking into
    consideration only consistent dependencies (i.e., non-'*' entries in Table II)": the shrunk
    fraction for '+' and '-', 0 for '*'. A noun whose '+' rests on few objects then pulls less than one of many.
    """
    if shrunk is None:
        return (prototypes == "+").astype(float)
    values = shrunk.loc[prototypes.index, prototypes.columns].to_numpy(dtype=float)
    consistent = (prototypes != "*").to_numpy() & np.isfinite(values)
    return pd.DataFrame(np.where(consistent, values, 0.0), index=prototypes.index, columns=prototypes.columns)
