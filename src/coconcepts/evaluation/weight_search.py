"""A co-learner whose co-occurrence weights are chosen by inner grouped cross-validation.

The weights only enter prediction (Eqs. 4 and 7), so each inner fold fits one
:class:`~coconcepts.concepts.colearner.CoLearner` and scores every weight of the grid from the same
perceptual similarities. Because the adjectives fed to Eq. 4 are predicted with w_na = 0 and the
noun fed to Eq. 7 with w_an = 0, noun accuracy depends on w_an alone and adjective accuracy on
w_na alone: the two weights are chosen independently, each from its own accuracy.

Chosen stably (issue 18): one grouping of a few dozen objects into inner folds is a noisy
estimate, and the weight of highest accuracy moves between groupings where the accuracy curve is
flat. So the inner cross-validation is repeated over ``n_repeats`` groupings and pooled. By
default (``rule="best"``) the weight of highest pooled accuracy wins; ``rule="one-se"`` takes
the smallest weight whose pooled accuracy is within one standard error of the best (the standard
error of the best weight's accuracy over the inner folds, Hastie, Tibshirani and Friedman, *The
Elements of Statistical Learning*, Sect. 7.10): no more co-occurrence than the data clearly
support. Each repeat's own choice is kept, and how often it agrees with the final one
(``agreement_``). Why "best" is the default: on CY101 the one-SE rule gives up half of what
co-occurrence adds to the axes, and the axis it protects (one independent of the nouns, under
Table II's labelling) the evidence labelling protects already (``docs/beyond_the_paper.md``).

One w_na for every axis (``w_na_scope="shared"``, read off all (object, axis) answers pooled), or
one per axis (``w_na_scope="axis"``, each read off that axis's answers alone by the same rule,
and kept in the refitted model's ``targets``): how much the predicted noun should decide an axis
differs between axes (an axis that follows the nouns wants much co-occurrence, one that does not
wants little), and issue 26's suite measures the axes' mean, where every axis counts alike.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import ClassVar

import numpy as np
import pandas as pd
from sklearn.base import BaseEstimator
from sklearn.utils.validation import check_is_fitted

from ..concepts.colearner import CoLearner
from ..concepts.combination import check_weight
from ..concepts.parameters import RANDOM_STATE, Integral, Interval, StrOptions, check_parameters, fit_context
from ..errors import DataError, ParameterError
from ..parallel import forked_map
from ..seeds import derived_seed, spawn_seeds
from .scoring import Count, HeldOutVotes
from .splits import grouped_splits
from .weight_choice import RULES, choice_agreement, choose_weight

__all__ = ["DEFAULT_WEIGHT_GRID", "SCOPES", "CoLearnerCV", "RefittedCoLearner", "inner_splits"]

#: 0, 0.1, ..., 1.
DEFAULT_WEIGHT_GRID = tuple(round(0.1 * k, 1) for k in range(11))

#: Whose answers w_na is read off: every axis's pooled (one weight), or each axis's own.
SCOPES = ("shared", "axis")


class RefittedCoLearner:
    """Predictions of a search's refitted ``model_``: what the weight and setting searches share."""

    @property
    def vocabulary_(self):
        """The refitted co-learner's vocabulary."""
        check_is_fitted(self, "model_")
        return self.model_.vocabulary_

    def predict_nouns(self, X, *, combined: bool = True) -> pd.DataFrame:
        """:meth:`CoLearner.predict_nouns` of the chosen model."""
        check_is_fitted(self, "model_")
        return self.model_.predict_nouns(X, combined=combined)

    def predict_adjectives(self, X, *, combined: bool = True) -> pd.DataFrame:
        """:meth:`CoLearner.predict_adjectives` of the chosen model."""
        check_is_fitted(self, "model_")
        return self.model_.predict_adjectives(X, combined=combined)

    def predict(self, X, *, combined: bool = True) -> pd.DataFrame:
        """:meth:`CoLearner.predict` of the chosen model."""
        check_is_fitted(self, "model_")
        return self.model_.predict(X, combined=combined)


class CoLearnerCV(RefittedCoLearner, BaseEstimator):
    """:class:`CoLearner` with w_an and w_na chosen by grouped cross-validation on its learning data.

    For each weight of ``w_grid``, noun accuracy (for w_an) and adjective accuracy over all
    (object, axis) pairs with a known pole (for w_na) are pooled over ``cv`` inner folds that
    never split a group (stratified by noun, :func:`.splits.grouped_splits`), repeated over
    ``n_repeats`` groupings of the objects into folds; ``rule`` reads the weight off the pooled
    accuracies (:func:`choose_weight`). The co-learner is then refitted on all the learning data
    with the chosen weights. An inner fold whose learning part lacks an example of some pole is
    skipped; when every fold is (``n_splits_ == 0``), the smallest weight of the grid is chosen.

    Parameters
    ----------
    w_grid : sequence of float in [0, 1], default=(0, 0.1, ..., 1)
        Candidate weights (sorted, duplicates dropped).
    cv : int, default=5
        Inner folds (fewer when there are fewer groups).
    n_repeats : int, default=5
        Groupings of the objects into inner folds, each from a seed of its own; the first is
        the grouping of ``n_repeats=1``.
    rule : {"best", "one-se"}, default="best"
        ``"best"``: the weight of highest pooled accuracy, the smallest on a tie. ``"one-se"``:
        the smallest weight within one standard error of it.
    w_na_scope : {"shared", "axis"}, default="shared"
        ``"shared"``: one w_na, from every axis's answers pooled. ``"axis"``: one per axis, from
        its own answers (an axis with none scored takes the shared one); the refitted model
        keeps them as ``targets={"<axis>": {"w_na": ...}}``.
    colearner_params : dict, optional
        Passed to every :class:`CoLearner` (``relevance``, ``pooled``, ...).
    random_state : int, Generator or None, default=None
        Seeds the inner folds and the co-learners (a stream each).
    n_jobs : int or None, default=None
        Processes that score the inner folds (joblib's convention: None is this one, -1 every
        core), forked from this one where it can (:func:`~coconcepts.parallel.forked_map`); the
        weights chosen do not depend on it.

    Attributes
    ----------
    w_an_, w_na_ : float
        The chosen weights (``w_na_``: the shared one, whatever the scope).
    axis_w_na_ : dict of str to float
        Each axis's w_na: ``w_na_`` for every axis with ``w_na_scope="shared"``.
    best_params_ : dict
        ``{"w_an": w_an_, "w_na": w_na_}``, and ``"axis_w_na": axis_w_na_`` with
        ``w_na_scope="axis"``.
    cv_results_ : DataFrame
        Indexed by weight: pooled inner ``noun_accuracy`` (at w_an = weight) and
        ``adjective_accuracy`` (at w_na = weight), and their standard errors over the inner
        folds (``noun_std_error``, ``adjective_std_error``; the mean over repeats).
    repeat_choices_ : list of dict
        ``{"w_an": ..., "w_na": ...}`` that each repeat alone would have chosen by ``rule``.
    agreement_ : float
        The share of repeats whose own choice of both weights is the final one (1 with one
        repeat): how stable the choice is (the shared w_na, whatever the scope).
    n_splits_ : int
        Inner folds that were scored, over all repeats.
    model_ : CoLearner
        Refitted on all learning data with the chosen weights.
    """

    def __init__(
        self,
        *,
        w_grid: Sequence[float] = DEFAULT_WEIGHT_GRID,
        cv: int = 5,
        n_repeats: int = 5,
        rule: str = "best",
        w_na_scope: str = "shared",
        colearner_params: dict | None = None,
        random_state=None,
        n_jobs: int | None = None,
    ) -> None:
        self.w_grid = w_grid
        self.cv = cv
        self.n_repeats = n_repeats
        self.rule = rule
        self.w_na_scope = w_na_scope
        self.colearner_params = colearner_params
        self.random_state = random_state
        self.n_jobs = n_jobs

    _parameter_constraints: ClassVar[dict] = {
        "w_grid": ["array-like"],
        "cv": [Interval(Integral, 2, None, closed="left")],
        "n_repeats": [Interval(Integral, 1, None, closed="left")],
        "rule": [StrOptions(set(RULES))],
        "w_na_scope": [StrOptions(set(SCOPES))],
        "colearner_params": [dict, None],
        "random_state": RANDOM_STATE,
        "n_jobs": [Integral, None],
    }

    def _colearner(self, w_an: float, w_na: float, axis_w_na: dict | None = None) -> CoLearner:
        params = dict(self.colearner_params or {})
        if axis_w_na:  # each axis's own w_na, on top of the targets given
            targets = {name: dict(value) for name, value in (params.get("targets") or {}).items()}
            for axis, weight in axis_w_na.items():
                targets[axis] = targets.get(axis, {}) | {"w_na": weight}
            params["targets"] = targets
        return CoLearner(w_an=w_an, w_na=w_na, random_state=self._learner_seed, **params)

    @fit_context
    def fit(
        self,
        X,
        nouns: Sequence[str],
        adjectives: pd.DataFrame,
        *,
        modalities: Sequence[str] | None = None,
        groups: Sequence | None = None,
        on_progress: Callable[[int, int], None] | None = None,
    ) -> CoLearnerCV:
        """Choose the weights by inner cross-validation, then learn from all of ``X``.

        Parameters are those of :meth:`CoLearner.fit`, ``groups`` (the object of each row;
        every row its own object when not given) and ``on_progress``, called with (inner folds
        done, inner folds in all) after each (the command line's progress bar).
        """
        grid = np.array(sorted({check_weight("w_grid", w) for w in self.w_grid}), dtype=float)
        if not len(grid):
            raise ParameterError("w_grid holds no weight")
        if self.n_jobs == 0:
            raise ParameterError("n_jobs must not be 0 (None or 1 for one process, -1 for every core)")
        # The inner folds and the co-learners draw from streams of their own.
        self._fold_seed, self._learner_seed = spawn_seeds(self.random_state, 2)
        # Checked here, once: scikit-learn skips the checks of a fit nested in another's.
        check_parameters(self._colearner(0.0, 0.0))
        frame = X if isinstance(X, pd.DataFrame) else pd.DataFrame(np.asarray(X, dtype=float))
        nouns = np.asarray(list(nouns), dtype=object)
        adjectives = pd.DataFrame(adjectives).reset_index(drop=True)
        groups = np.arange(len(frame)) if groups is None else np.asarray(list(groups), dtype=object)
        if not len(nouns) == len(adjectives) == len(groups) == len(frame):
            raise DataError(
                f"{len(frame)} rows of features, {len(nouns)} nouns, {len(adjectives)} rows of "
                f"adjectives and {len(groups)} groups"
            )
        # counts[target][repeat][fold] = (correct, total) per weight; a skipped fold is left out.
        counts = {"noun": [], "adjective": []}
        axis_names = [str(name) for name in adjectives.columns]
        per_axis = {name: [] for name in axis_names}
        self.n_splits_ = 0
        for scored in self._score_groupings(frame, nouns, adjectives, groups, modalities, grid, on_progress):
            counts["noun"].append([fold[0] for fold in scored])
            counts["adjective"].append([[sum(weight.values(), Count(0, 0)) for weight in fold[1]] for fold in scored])
            for name in axis_names:
                per_axis[name].append([[weight.get(name, Count(0, 0)) for weight in fold[1]] for fold in scored])
            self.n_splits_ += len(scored)
        chosen, columns, per_repeat = {}, {}, {}
        for target, weight in (("noun", "w_an"), ("adjective", "w_na")):
            chosen[weight], accuracy, std_error = choose_weight(grid, counts[target], self.rule)
            columns[f"{target}_accuracy"], columns[f"{target}_std_error"] = accuracy, std_error
            per_repeat[weight] = [choose_weight(grid, [folds], self.rule)[0] for folds in counts[target]]
        self.cv_results_ = pd.DataFrame(columns, index=pd.Index(grid, name="weight"))
        self.w_an_, self.w_na_ = chosen["w_an"], chosen["w_na"]
        # Each axis's own w_na where its answers were scored (an axis of the vocabulary, then);
        # every other axis takes the shared one.
        own = {}
        if self.w_na_scope == "axis":
            for name in axis_names:
                if any(c.total for repeat in per_axis[name] for fold in repeat for c in fold):
                    own[name] = choose_weight(grid, per_axis[name], self.rule)[0]
        self.axis_w_na_ = {name: own.get(name, self.w_na_) for name in axis_names}
        self.best_params_ = {"w_an": self.w_an_, "w_na": self.w_na_}
        if self.w_na_scope == "axis":
            self.best_params_["axis_w_na"] = dict(self.axis_w_na_)
        self.repeat_choices_ = [
            {"w_an": w_an, "w_na": w_na} for w_an, w_na in zip(per_repeat["w_an"], per_repeat["w_na"], strict=True)
        ]
        self.agreement_ = choice_agreement(self.repeat_choices_, {"w_an": self.w_an_, "w_na": self.w_na_})
        self.model_ = self._colearner(self.w_an_, self.w_na_, own).fit(X, nouns, adjectives, modalities=modalities)
        return self

    def _score_groupings(self, frame, nouns, adjectives, groups, modalities, grid, on_progress) -> list[list[tuple]]:
        """Every grouping's scored inner folds: per grouping, per scored fold, (noun counts, per-axis counts).

        The folds of all groupings are dealt first, then scored in up to ``n_jobs`` forked
        processes (:func:`~coconcepts.parallel.forked_map`); each fold's co-learner draws the same
        seed wherever it runs, so the counts do not depend on ``n_jobs``. ``on_progress``, if
        given, is called with (folds done, folds) after each.
        """
        plan = []
        for repeat in range(int(self.n_repeats)):
            # The first grouping is the one a single repeat has always used; the others are keyed.
            seed = self._fold_seed if repeat == 0 else derived_seed(self._fold_seed, "repeat", repeat)
            plan.extend((repeat, learn, test) for learn, test in self._splits(nouns, groups, seed))

        def score(step):
            _repeat, learn, test = step
            return self._score_fold(frame, nouns, adjectives, groups, modalities, grid, learn, test)

        scored = [[] for _ in range(int(self.n_repeats))]
        for done, ((repeat, _learn, _test), counts) in enumerate(
            zip(plan, forked_map(score, plan, self.n_jobs), strict=True), start=1
        ):
            if counts is not None:
                scored[repeat].append(counts)
            if on_progress is not None:
                on_progress(done, len(plan))
        return scored

    def _score_fold(self, frame, nouns, adjectives, groups, modalities, grid, learn, test) -> tuple | None:
        """One inner fold's (noun counts, per-axis counts) per weight; None when it cannot be learned."""
        try:
            learner = self._colearner(0.0, 0.0).fit(
                frame.iloc[learn], nouns[learn], adjectives.iloc[learn], modalities=modalities
            )
        except DataError:
            return None
        noun_perceptual, adjective_perceptual = learner.perceptual_scores(frame.iloc[test])
        classes = list(learner.vocabulary_.nouns)
        adjective_columns = list(learner.vocabulary_.adjectives)
        # The fold's ballots and c(n, a) once, for all the weights of the grid.
        votes = HeldOutVotes(
            nouns[test], adjectives.iloc[test].reset_index(drop=True), learner.vocabulary_.axes, groups[test]
        )
        cooccurrence = learner.cooccurrence_weights_.to_numpy()
        noun_counts, adjective_counts = [], []
        for weight in grid:
            noun_scores, adjective_scores = learner.combined_scores(
                noun_perceptual, adjective_perceptual, w_an=weight, w_na=weight, cooccurrence_weights=cooccurrence
            )
            noun_counts.append(votes.noun_count(noun_scores, classes))
            adjective_counts.append(votes.axis_counts(adjective_scores, adjective_columns))
        return noun_counts, adjective_counts

    def _splits(self, nouns: np.ndarray, groups: np.ndarray, random_state) -> list[tuple[np.ndarray, np.ndarray]]:
        return inner_splits(nouns, groups, int(self.cv), random_state)


def inner_splits(nouns: np.ndarray, groups: np.ndarray, cv: int, random_state) -> list[tuple[np.ndarray, np.ndarray]]:
    """The inner folds of a search: grouped, stratified by noun, at most ``cv`` of them.

    Raises
    ------
    DataError
        When the learning data hold one object only.
    """
    n_splits = min(cv, len(np.unique(groups)))
    if n_splits < 2:
        raise DataError("cannot cross-validate the weights: the learning data hold one object only")
    # Every noun in every inner learning part, where the groups allow it: as many folds as
    # the rarest noun has groups (a rare noun, two boxes in half of the paper's set, gets
    # fewer folds), or, with a noun of one group, all the folds asked for.
    fewest = int(pd.Series(groups).groupby(nouns.astype(str)).nunique().min())
    if fewest >= 2:
        n_splits = min(n_splits, fewest)
    return grouped_splits(nouns.astype(str), groups, n_splits, random_state=random_state)
