"""Asking what it most needs: which unlabelled object would an answer teach the robot most about?

For every object the robot has its confidences: s_comb of each noun (Eq. 4) and of the two poles
of each axis (Eq. 7). A person's answer gives the noun and the poles, so it is worth most where
the robot is least sure. Two measures of that, each summed over the noun and every axis (an
answer tells all of them at once), and a baseline:

* ``"entropy"`` (the default): the expected information of the answer, in bits, when the
  confidences are read as probabilities: ``H(noun) + sum_axes H(axis)``, with
  ``H = -sum p log2 p``. With the answer revealing the label, this is the expected information
  gain about the labels (uncertainty sampling, Lewis and Gale 1994).
* ``"margin"``: one minus the gap between the two most confident nouns, plus, per axis, one
  minus the gap between its two poles (Scheffer et al. 2001).
* ``"random"``: a seeded random order (what a robot that does not choose gets).

Objects are ranked by their score, highest first (ties in the given order).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from ..concepts.colearner_answers import check_fitted
from ..errors import ParameterError
from ..seeds import seed_sequence

__all__ = ["STRATEGIES", "Need", "need_scores", "rank_objects"]


def _entropy_bits(p: np.ndarray) -> np.ndarray:
    p = np.clip(np.asarray(p, dtype=float), 0.0, 1.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        terms = np.where(p > 0, -p * np.log2(np.where(p > 0, p, 1.0)), 0.0)
    return terms.sum(axis=1)


def _margin(p: np.ndarray) -> np.ndarray:
    if p.shape[1] < 2:
        return np.zeros(len(p))
    top = np.sort(p, axis=1)[:, ::-1]
    return 1.0 - (top[:, 0] - top[:, 1])


STRATEGIES = {"entropy": _entropy_bits, "margin": _margin, "random": None}


@dataclass(frozen=True)
class Need:
    """How much an answer about one object would teach.

    Attributes
    ----------
    object : str
        The object's id (the frame's index).
    score : float
        The strategy's score (module docstring); higher is asked first.
    noun : str
        The noun the robot predicts now, and ``confidence`` its s_comb.
    confidence : float
    unsure_axes : tuple of str
        Axes whose two poles are within 0.2 of each other, least sure first.
    """

    object: str
    score: float
    noun: str
    confidence: float
    unsure_axes: tuple[str, ...]


def _confidences(model, features: pd.DataFrame) -> tuple[pd.DataFrame, pd.DataFrame]:
    """s_comb of every noun and pole (Eqs. 4, 7), from one pass of perception."""
    noun_perc, adjective_perc = model.perceptual_scores(features)
    nouns, adjectives = model.combined_scores(noun_perc, adjective_perc)
    vocabulary = model.vocabulary_
    return (pd.DataFrame(nouns, index=features.index, columns=list(vocabulary.nouns)),
            pd.DataFrame(adjectives, index=features.index, columns=list(vocabulary.adjectives)))


def need_scores(model, features: pd.DataFrame, *, strategy: str = "entropy", random_state=None,
                confidences=None) -> pd.Series:
    """Each object's score under ``strategy`` (module docstring), indexed as ``features``."""
    check_fitted(model)
    if strategy not in STRATEGIES:
        raise ParameterError(f"strategy must be one of {sorted(STRATEGIES)}, not {strategy!r}")
    if strategy == "random":
        rng = np.random.default_rng(seed_sequence(0 if random_state is None else random_state))
        return pd.Series(rng.random(len(features)), index=features.index)
    measure = STRATEGIES[strategy]
    nouns, adjectives = confidences if confidences is not None else _confidences(model, features)
    nouns, adjectives = nouns.to_numpy(), adjectives.to_numpy()
    score = measure(nouns)
    for k in range(len(model.vocabulary_.axes)):
        score = score + measure(adjectives[:, 2 * k : 2 * k + 2])
    return pd.Series(score, index=features.index)


def rank_objects(model, features: pd.DataFrame, *, strategy: str = "entropy", exclude=(),
                 random_state=None, first=()) -> list[Need]:
    """The objects of ``features`` (rows, indexed by id) best first, leaving out ``exclude``.

    The objects in ``first`` (ids, or the object of a row ``object/trial``) come before all
    others, best first among themselves: those people disagree about, for a third person to
    settle (:meth:`~coconcepts.game.classroom.Classroom.disputed`).

    Examples
    --------
    >>> from coconcepts.data.paper import table_i_labels
    >>> from coconcepts.data.synthetic import make_feature_table
    >>> from coconcepts.concepts.colearner import CoLearner
    >>> t = make_feature_table(table_i_labels(), seed=0)
    >>> model = CoLearner(random_state=0).fit(t.features, t.nouns, t.poles, modalities=t.modalities)
    >>> needs = rank_objects(model, t.features)
    >>> len(needs), needs[0].score >= needs[-1].score
    (20, True)
    """
    check_fitted(model)
    excluded = {str(e) for e in exclude}
    keep = [str(i) not in excluded for i in features.index]
    features = features.loc[keep]
    if features.empty:
        return []
    nouns, adjectives = _confidences(model, features)
    scores = need_scores(model, features, strategy=strategy, random_state=random_state,
                         confidences=(nouns, adjectives))
    order = np.argsort(-scores.to_numpy(), kind="stable")
    ahead = {str(f) for f in first}
    if ahead:
        disputed = np.array([str(i) in ahead or str(i).split("/", 1)[0] in ahead for i in features.index])
        order = np.concatenate([order[disputed[order]], order[~disputed[order]]])
    needs = []
    for position in order:
        row = adjectives.iloc[position]
        gaps = [(abs(row[a.first] - row[a.second]), a.name) for a in model.vocabulary_.axes]
        unsure = tuple(name for gap, name in sorted(gaps) if gap < 0.2)
        best = nouns.iloc[position]
        needs.append(Need(str(features.index[position]), float(scores.iloc[position]), str(best.idxmax()),
                          float(best.max()), unsure))
    return needs
