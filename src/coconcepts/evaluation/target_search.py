"""A co-learner whose nouns and every axis choose their own classifier by inner grouped cross-validation.

One setting for nouns and adjectives together trades one for the other (issue 26): on CY101 the
Mahalanobis distance wins the nouns and some axes, the diagonal one other axes. So each target
(the nouns, each axis) chooses among candidate classifier parameters (distance, relevance rule,
variance floor) on the learning data only: every candidate co-learner is fitted once per inner
fold (the same folds for all, as :class:`~.weight_search.CoLearnerCV` deals them), and each
target takes the candidate of highest pooled perceptual accuracy (s_perc) on it, the first
listed on a tie. The weights are then chosen on the same folds from the chosen candidates'
perceptual similarities (Eqs. 4 and 7 need no refit, and the co-occurrence is the same for
every candidate), and the co-learner is refitted on all the learning data with
``targets=`` saying which each target took; its model file keeps that.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import ClassVar

import numpy as np
import pandas as pd
from sklearn.base import BaseEstimator

from ..concepts.colearner import CoLearner
from ..concepts.combination import check_weight
from ..concepts.parameters import RANDOM_STATE, Integral, Interval, StrOptions, fit_context
from ..concepts.settings import setting_params
from ..concepts.targets import NOUNS, TARGET_KEYS
from ..errors import DataError, ParameterError
from ..seeds import derived_seed, spawn_seeds
from .scoring import Count, axis_counts, noun_count
from .weight_choice import RULES, choice_agreement, choose_weight
from .weight_search import DEFAULT_WEIGHT_GRID, RefittedCoLearner, inner_splits

__all__ = ["DEFAULT_CANDIDATES", "TargetCV"]

#: The candidates every target chooses among: the recommended diagonal distance with t-score
#: relevance; the Mahalanobis distance with the same relevance; the Mahalanobis distance over
#: the features that carry half of its own decision (:mod:`coconcepts.concepts.decision_relevance`);
#: and over every feature that takes part in it (shrinkage LDA's decision, with equal class
#: shares). On CY101's ten folds (s_perc, nouns / axes' mean, before 42ac271 gave coverage 1 one
#: set for all categories): 0.94 / 0.88, 0.96 / 0.93, 0.80 / 0.94 and 0.97 / 0.92, each axis
#: best under another (docs/beyond_the_paper.md; the last one's nouns now 0.98).
DEFAULT_CANDIDATES: Mapping[str, Mapping] = {
    "diagonal": {"distance": "diagonal", "relevance": "tscore"},
    "mahalanobis": {"distance": "mahalanobis", "relevance": "tscore"},
    "decision": {"distance": "mahalanobis", "relevance": "decision", "relevance_params": {"coverage": 0.5}},
    "all": {"distance": "mahalanobis", "relevance": "decision", "relevance_params": {"coverage": 1.0}},
}


class TargetCV(RefittedCoLearner, BaseEstimator):
    """:class:`CoLearner` whose nouns and axes each choose a classifier, and whose weights, by inner CV.

    Parameters
    ----------
    candidates : mapping of str to dict, default=DEFAULT_CANDIDATES
        Classifier parameters by name (keys among
        :data:`coconcepts.concepts.targets.TARGET_KEYS`); the first listed wins a tie.
    setting : str, default="recommended"
        The named setting of everything the targets share (co-occurrence, priors, ...).
    w_grid : sequence of float, default=(0, 0.1, ..., 1)
        Candidate weights.
    cv : int, default=5
        Inner folds (fewer when a noun has fewer groups).
    n_repeats : int, default=1
        Groupings of the objects into inner folds (as :class:`~.weight_search.CoLearnerCV`).
    rule : {"best", "one-se"}, default="best"
        How the weights are read off the inner accuracies.
    random_state : int or None, default=None

    Attributes
    ----------
    targets_ : dict of str to str
        The candidate each target took (``"nouns"`` and every axis).
    cv_results_ : DataFrame
        Pooled inner perceptual accuracy, candidates by targets.
    w_an_, w_na_ : float
        The chosen weights.
    best_params_ : dict
        ``{"targets": targets_, "w_an": ..., "w_na": ...}``.
    agreement_ : float
        The share of repeats whose own choice of the weights is the final one.
    n_splits_ : int
        Inner folds that were scored, over all repeats.
    model_ : CoLearner
        Refitted on all learning data, with ``targets=`` the chosen candidates' parameters.
    """

    def __init__(
        self,
        *,
        candidates: Mapping[str, Mapping] = DEFAULT_CANDIDATES,
        setting: str = "recommended",
        w_grid: Sequence[float] = DEFAULT_WEIGHT_GRID,
        cv: int = 5,
        n_repeats: int = 1,
        rule: str = "best",
        random_state=None,
    ) -> None:
        self.candidates = candidates
        self.setting = setting
        self.w_grid = w_grid
        self.cv = cv
        self.n_repeats = n_repeats
        self.rule = rule
        self.random_state = random_state

    _parameter_constraints: ClassVar[dict] = {
        "candidates": [Mapping],
        "setting": [str],
        "w_grid": ["array-like"],
        "cv": [Interval(Integral, 2, None, closed="left")],
        "n_repeats": [Interval(Integral, 1, None, closed="left")],
        "rule": [StrOptions(set(RULES))],
        "random_state": RANDOM_STATE,
    }

    def _shared(self) -> dict:
        return setting_params(self.setting, weights=False)

    def _checked_candidates(self) -> dict[str, dict]:
        if not self.candidates:
            raise ParameterError("no candidate to choose among")
        checked = {}
        for name, params in self.candidates.items():
            unknown = sorted(set(params) - set(TARGET_KEYS))
            if unknown:
                raise ParameterError(f"candidate {name!r} sets {', '.join(unknown)}; a target may set "
                                     f"{', '.join(TARGET_KEYS)}")
            checked[str(name)] = dict(params)
        return checked

    @fit_context
    def fit(self, X, nouns, adjectives: pd.DataFrame, *, modalities=None, groups=None) -> TargetCV:
        """Choose every target's candidate and the weights on ``X`` (learning data only), then refit.

        Parameters are those of :meth:`CoLearnerCV.fit <.weight_search.CoLearnerCV.fit>`.
        """
        candidates = self._checked_candidates()
        grid = np.array(sorted({check_weight("w_grid", w) for w in self.w_grid}), dtype=float)
        if not len(grid):
            raise ParameterError("w_grid holds no weight")
        fold_seed, learner_seed = spawn_seeds(self.random_state, 2)
        frame = X if isinstance(X, pd.DataFrame) else pd.DataFrame(np.asarray(X, dtype=float))
        nouns = np.asarray(list(nouns), dtype=object)
        adjectives = pd.DataFrame(adjectives).reset_index(drop=True)
        groups = np.arange(len(frame)) if groups is None else np.asarray(list(groups), dtype=object)
        if not len(nouns) == len(adjectives) == len(groups) == len(frame):
            raise DataError(f"{len(frame)} rows of features, {len(nouns)} nouns, {len(adjectives)} rows of "
                            f"adjectives and {len(groups)} groups")
        shared = self._shared()
        # Every scored inner fold: per candidate its learner and perceptual similarities of the test part.
        folds = []
        for repeat in range(int(self.n_repeats)):
            seed = fold_seed if repeat == 0 else derived_seed(fold_seed, "repeat", repeat)
            scored = []
            for learn, test in inner_splits(nouns, groups, int(self.cv), seed):
                try:
                    fitted = {
                        name: CoLearner(**(shared | params), w_an=0.0, w_na=0.0, random_state=learner_seed).fit(
                            frame.iloc[learn], nouns[learn], adjectives.iloc[learn], modalities=modalities
                        )
                        for name, params in candidates.items()
                    }
                except DataError:
                    continue
                perceptual = {name: learner.perceptual_scores(frame.iloc[test]) for name, learner in fitted.items()}
                scored.append((fitted, perceptual, test))
            folds.append(scored)
        self.n_splits_ = sum(len(scored) for scored in folds)
        axes = [str(column) for column in adjectives.columns]
        self.cv_results_ = self._perceptual_accuracies(candidates, folds, nouns, adjectives, groups, axes)
        self.targets_ = {target: str(self.cv_results_[target].idxmax()) for target in self.cv_results_.columns}
        self._choose_weights(grid, folds, nouns, adjectives, groups)
        targets = {target: candidates[name] for target, name in self.targets_.items()}
        self.model_ = CoLearner(**shared, targets=targets, w_an=self.w_an_, w_na=self.w_na_,
                                random_state=learner_seed).fit(X, nouns, adjectives, modalities=modalities)
        return self

    @staticmethod
    def _perceptual_accuracies(candidates, folds, nouns, adjectives, groups, axes) -> pd.DataFrame:
        """Pooled inner s_perc accuracy of every candidate on every target (NaN where nothing was scored)."""
        counts = {name: {target: Count(0, 0) for target in [NOUNS, *axes]} for name in candidates}
        for scored in folds:
            for fitted, perceptual, test in scored:
                for name, learner in fitted.items():
                    noun_scores, adjective_scores = perceptual[name]
                    counts[name][NOUNS] += noun_count(noun_scores, list(learner.vocabulary_.nouns), nouns[test],
                                                      groups[test])
                    per_axis = axis_counts(
                        pd.DataFrame(adjective_scores, columns=list(learner.vocabulary_.adjectives)),
                        learner.vocabulary_.axes, adjectives.iloc[test].reset_index(drop=True), groups[test],
                    )
                    for axis, count in per_axis.items():
                        counts[name][axis] += count
        table = pd.DataFrame(
            {target: [counts[name][target].accuracy for name in candidates] for target in [NOUNS, *axes]},
            index=pd.Index(list(candidates), name="candidate"),
        )
        # A target nothing scored takes the first candidate (idxmax of all-NaN would fail).
        return table.apply(lambda column: column.fillna(-1.0) if column.isna().all() else column)

    def _choose_weights(self, grid, folds, nouns, adjectives, groups) -> None:
        """w_an and w_na from the chosen candidates' perceptual similarities, on the same inner folds."""
        counts = {"noun": [], "adjective": []}
        for scored in folds:
            noun_folds, adjective_folds = [], []
            for fitted, perceptual, test in scored:
                learner = fitted[self.targets_[NOUNS]]
                noun_perceptual = perceptual[self.targets_[NOUNS]][0]
                # Each axis's two columns from the candidate that axis took.
                columns = []
                for axis in learner.vocabulary_.axes:
                    chosen = perceptual[self.targets_.get(axis.name, self.targets_[NOUNS])][1]
                    start = 2 * learner.vocabulary_.axes.index(axis)
                    columns.append(chosen[:, start : start + 2])
                adjective_perceptual = np.hstack(columns) if columns else np.zeros((len(test), 0))
                noun_counts, adjective_counts = [], []
                for weight in grid:
                    noun_scores, adjective_scores = learner.combined_scores(
                        noun_perceptual, adjective_perceptual, w_an=weight, w_na=weight
                    )
                    noun_counts.append(noun_count(noun_scores, list(learner.vocabulary_.nouns), nouns[test],
                                                  groups[test]))
                    per_axis = axis_counts(
                        pd.DataFrame(adjective_scores, columns=list(learner.vocabulary_.adjectives)),
                        learner.vocabulary_.axes, adjectives.iloc[test].reset_index(drop=True), groups[test],
                    )
                    adjective_counts.append(sum(per_axis.values(), Count(0, 0)))
                noun_folds.append(noun_counts)
                adjective_folds.append(adjective_counts)
            counts["noun"].append(noun_folds)
            counts["adjective"].append(adjective_folds)
        chosen, per_repeat = {}, {}
        for target, weight in (("noun", "w_an"), ("adjective", "w_na")):
            chosen[weight] = choose_weight(grid, counts[target], self.rule)[0]
            per_repeat[weight] = [choose_weight(grid, [repeat], self.rule)[0] for repeat in counts[target]]
        self.w_an_, self.w_na_ = chosen["w_an"], chosen["w_na"]
        self.best_params_ = {"targets": dict(self.targets_), "w_an": self.w_an_, "w_na": self.w_na_}
        choices = [{"w_an": a, "w_na": b} for a, b in zip(per_repeat["w_an"], per_repeat["w_na"], strict=True)]
        self.agreement_ = choice_agreement(choices, {"w_an": self.w_an_, "w_na": self.w_na_})
