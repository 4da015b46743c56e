"""An axis independent of the nouns and one that follows them (issue 18): what Eq. 7 does to each.

Under leave-one-out and 5-fold CV, at every w_na: the co-occurrence that carries its evidence
(``cooccurrence="beta-binomial"``) costs the independent axis nothing and lifts the dependent one;
Table II's three-means on the same folds labels the independent axis's chance fractions and costs
it objects.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest
from threadpoolctl import threadpool_limits

from coconcepts import CoLearner
from coconcepts.concepts.settings import setting_params
from coconcepts.evaluation.splits import grouped_splits


@pytest.fixture(autouse=True, scope="module")
def _one_thread():
    with threadpool_limits(1):
        yield


GRID = tuple(round(0.1 * k, 1) for k in range(11))


def _independent_and_dependent(seed: int = 0) -> tuple[pd.DataFrame, np.ndarray, pd.DataFrame]:
    """Eight nouns of six objects. heavy-light is drawn for each object independently of its noun and
    is well perceived (two features move by +/- 1.2, noise 1); hard-soft follows the noun (the first
    four nouns are hard) and is barely perceived (+/- 0.35); six features tell the nouns apart and
    six are noise."""
    rng = np.random.default_rng(seed)
    nouns = np.repeat([f"noun{i}" for i in range(8)], 6)
    heavy = rng.random(len(nouns)) < 0.5
    hard = np.isin(nouns, [f"noun{i}" for i in range(4)])
    noun_means = rng.normal(0, 3.0, (8, 6))
    n = len(nouns)
    X = np.hstack(
        [
            noun_means[np.searchsorted(np.unique(nouns), nouns)] + rng.normal(0, 1.0, (n, 6)),
            np.where(heavy, 1.2, -1.2)[:, None] + rng.normal(0, 1.0, (n, 2)),
            np.where(hard, 0.35, -0.35)[:, None] + rng.normal(0, 1.0, (n, 2)),
            rng.normal(0, 1.0, (n, 6)),
        ]
    )
    poles = pd.DataFrame(
        {"heavy-light": np.where(heavy, "heavy", "light"), "hard-soft": np.where(hard, "hard", "soft")}
    )
    return pd.DataFrame(X, columns=[f"x{i}" for i in range(X.shape[1])]), nouns, poles


def _right_per_weight(X, nouns, poles, splits, params) -> dict[str, np.ndarray]:
    """Right answers per axis at every w_na of GRID, over the splits' test objects.

    Ties of s_comb (at w_na = 1 a '*' noun leaves both poles at zero) are broken by s_perc, as
    Figs. 5a and 5b are (:func:`coconcepts.experiments.reproduction.break_ties`).
    """
    right = {axis: np.zeros(len(GRID), dtype=int) for axis in poles}
    for learn, test in splits:
        model = CoLearner(**params, random_state=0).fit(X.iloc[learn], nouns[learn], poles.iloc[learn])
        noun_perceptual, adjective_perceptual = model.perceptual_scores(X.iloc[test])
        for k, w_na in enumerate(GRID):
            _, combined = model.combined_scores(noun_perceptual, adjective_perceptual, w_na=w_na)
            combined = combined + 1e-9 * adjective_perceptual
            for j, axis in enumerate(model.vocabulary_.axes):
                picked = axis.pick(combined[:, 2 * j], combined[:, 2 * j + 1])
                right[axis.name][k] += int(np.sum(picked == poles[axis.name].to_numpy()[test]))
    return right


@pytest.fixture(scope="module")
def independent_and_dependent():
    return _independent_and_dependent()


@pytest.mark.slow
@pytest.mark.parametrize("protocol", ["leave-one-out", "5 folds"])
def test_an_axis_independent_of_the_nouns_loses_nothing_and_one_that_follows_them_gains(
    independent_and_dependent, protocol
):
    X, nouns, poles = independent_and_dependent
    if protocol == "leave-one-out":
        splits = [(np.delete(np.arange(len(X)), i), np.array([i])) for i in range(len(X))]
    else:
        splits = grouped_splits(nouns, np.arange(len(X)), 5, random_state=0)
    evidence = setting_params("evidence")
    right = _right_per_weight(X, nouns, poles, splits, evidence)
    independent, dependent = right["heavy-light"], right["hard-soft"]
    # At any w_na, the independent axis within one object of w_na = 0 (it is exactly level here).
    assert independent.min() >= independent[0] - 1, independent
    # The dependent axis gains at every w_na from 0.2 on (from 32 of 48 to 44-46).
    assert (dependent[2:] > dependent[0]).all(), dependent
    assert dependent.max() >= dependent[0] + 10, dependent
    # Table II's three-means on the same folds: the chance fractions of the independent axis are
    # labelled, and Eq. 7 costs it objects (46 -> 39-40 at w_na >= 0.5).
    paper_labels = _right_per_weight(X, nouns, poles, splits, setting_params("recommended"))
    assert paper_labels["heavy-light"].min() <= independent[0] - 5, paper_labels["heavy-light"]
