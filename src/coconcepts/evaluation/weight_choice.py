"""How a weight is read off inner-fold counts: the rule, the pooled accuracies and their errors, the choice's stability.

The reading half of :class:`~.weight_search.CoLearnerCV` (and of the searches built on it,
:mod:`.setting_search`, :mod:`.target_search`): given, for every inner fold of every grouping,
the right answers at each weight of the grid, which weight the rule takes.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from ..errors import ParameterError
from .scoring import Count

__all__ = ["RULES", "choice_agreement", "choose_weight"]

#: How a weight is read off the pooled inner accuracies: the best (smallest on a tie), or the
#: smallest within one standard error of the best.
RULES = ("best", "one-se")

def choose_weight(
    grid: np.ndarray, counts: Sequence[Sequence[Sequence[Count]]], rule: str = "best"
) -> tuple[float, np.ndarray, np.ndarray]:
    """The weight ``rule`` reads off inner-fold counts, with the pooled accuracies and their errors.

    Parameters
    ----------
    grid : ndarray of shape (n_weights,)
        Ascending.
    counts : nested sequence ``[repeat][fold][weight]`` of Count
        Right answers of each scored inner fold at each weight.
    rule : {"best", "one-se"}

    Returns
    -------
    weight : float
        ``"best"``: the smallest of highest pooled accuracy; ``"one-se"``: the smallest whose
        pooled accuracy is at least the best's minus its standard error. The smallest of the
        grid when nothing was scored.
    accuracy : ndarray of shape (n_weights,)
        Right answers over scored ones, all repeats and folds pooled (NaN: nothing scored).
    std_error : ndarray of shape (n_weights,)
        Per repeat, the standard deviation of the folds' accuracies over the square root of
        their number (ddof 1; NaN with fewer than two folds); averaged over repeats.

    Examples
    --------
    Hand-worked, one repeat of two folds of ten: at w = 0, 6 and 9 right (pooled 0.75); at 0.5,
    7 and 9 (0.8); at 1, 7 and 10 (0.85, the best; fold accuracies 0.7 and 1.0, standard
    deviation 0.212, standard error 0.212 / sqrt(2) = 0.15). Within 0.15 of 0.85, the smallest
    weight is 0 (0.75 >= 0.70).

    >>> fold_1 = [Count(6, 10), Count(7, 10), Count(7, 10)]
    >>> fold_2 = [Count(9, 10), Count(9, 10), Count(10, 10)]
    >>> grid = np.array([0.0, 0.5, 1.0])
    >>> choose_weight(grid, [[fold_1, fold_2]], "best")[0], choose_weight(grid, [[fold_1, fold_2]], "one-se")[0]
    (1.0, 0.0)
    """
    if rule not in RULES:
        raise ParameterError(f"rule must be one of {RULES}, not {rule!r}")
    folds = [fold for repeat in counts for fold in repeat]
    correct = np.array([[c.correct for c in fold] for fold in folds], dtype=float).reshape(-1, len(grid))
    total = np.array([[c.total for c in fold] for fold in folds], dtype=float).reshape(-1, len(grid))
    scored = total.sum(axis=0)
    accuracy = np.divide(correct.sum(axis=0), scored, out=np.full(len(grid), np.nan), where=scored > 0)
    errors = np.array([_std_error(repeat, len(grid)) for repeat in counts]).reshape(-1, len(grid))
    known = np.isfinite(errors)
    std_error = np.divide(
        np.where(known, errors, 0.0).sum(axis=0), known.sum(axis=0), out=np.full(len(grid), np.nan),
        where=known.any(axis=0),
    )
    if not np.any(scored > 0):
        return float(grid[0]), accuracy, std_error
    best = int(np.argmax(np.nan_to_num(accuracy, nan=-1.0)))
    if rule == "best":
        return float(grid[best]), accuracy, std_error
    threshold = accuracy[best] - np.nan_to_num(std_error[best], nan=0.0)
    # A small tolerance: a weight level with the best is within any error, even 0.
    return float(grid[int(np.argmax(np.nan_to_num(accuracy, nan=-1.0) >= threshold - 1e-12))]), accuracy, std_error


def choice_agreement(choices: Sequence[dict], final: dict) -> float:
    """The share of the repeats whose own choice is the final one (both weights alike).

    Parameters
    ----------
    choices : sequence of dict
        Each repeat's ``{"w_an": ..., "w_na": ...}``.
    final : dict
        The choice read off all repeats pooled.

    Returns
    -------
    float in [0, 1]
        NaN with no repeat.

    Examples
    --------
    Hand-worked: of four repeats, the first two chose the final (0, 0.2); the third agrees on
    w_an only, the fourth on w_na only; so 2 of 4 agree.

    >>> final = {"w_an": 0.0, "w_na": 0.2}
    >>> choices = [final, dict(final), {"w_an": 0.0, "w_na": 0.1}, {"w_an": 0.3, "w_na": 0.2}]
    >>> choice_agreement(choices, final)
    0.5
    """
    if not len(choices):
        return float("nan")
    return float(np.mean([all(choice[key] == final[key] for key in final) for choice in choices]))


def _std_error(folds: Sequence[Sequence[Count]], n_weights: int) -> np.ndarray:
    """Per weight, the standard error of one repeat's mean fold accuracy (NaN with fewer than two folds)."""
    out = np.full(n_weights, np.nan)
    for k in range(n_weights):
        accuracies = np.array([fold[k].accuracy for fold in folds if fold[k].total], dtype=float)
        if len(accuracies) > 1:
            out[k] = np.std(accuracies, ddof=1) / np.sqrt(len(accuracies))
    return out
