"""coconcepts.evaluation.weight_search: weights chosen stably (issue 18).

Known answers first (the one-standard-error rule and the agreement on hand-made numbers), then
the search itself: repeatable for a seed, each repeat on a grouping of its own, the first being
the grouping a single repeat has always used.
"""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from coconcepts.concepts.colearner import CoLearner
from coconcepts.concepts.settings import setting_params
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.errors import ParameterError
from coconcepts.evaluation.scoring import Count
from coconcepts.evaluation.weight_choice import choice_agreement, choose_weight
from coconcepts.evaluation.weight_search import CoLearnerCV

#: The evidence setting without its weights: t-score relevance, fast (no clustering).
EVIDENCE = setting_params("evidence", weights=False)


def _folds(*columns: tuple[int, ...], of: int = 20) -> list[list[Count]]:
    """Per fold, a Count per weight: ``columns[k][f]`` right of ``of`` at weight k in fold f."""
    return [[Count(column[f], of) for column in columns] for f in range(len(columns[0]))]


# -- known answers ---------------------------------------------------------------------------


def test_the_one_se_rule_takes_the_smallest_weight_within_one_standard_error_of_the_best():
    # Worked by hand: one repeat of three folds of 20 objects, grid 0, 0.1, 0.2, 0.3.
    #   w = 0:   12, 12, 12 right -> pooled 36/60 = 0.600
    #   w = 0.1: 16, 17, 18       -> 51/60 = 0.850
    #   w = 0.2: 16, 18, 20       -> 54/60 = 0.900, the best; fold accuracies 0.8, 0.9, 1.0,
    #            standard deviation (ddof 1) 0.1, standard error 0.1 / sqrt(3) = 0.0577
    #   w = 0.3: 17, 17, 19       -> 53/60 = 0.883
    # Within one standard error of 0.9 means at least 0.8423: 0.1 is the smallest such weight.
    grid = np.array([0.0, 0.1, 0.2, 0.3])
    counts = [_folds((12, 12, 12), (16, 17, 18), (16, 18, 20), (17, 17, 19))]
    weight, accuracy, std_error = choose_weight(grid, counts, "one-se")
    assert weight == 0.1
    np.testing.assert_allclose(accuracy, [0.6, 0.85, 0.9, 53 / 60])
    assert std_error[2] == pytest.approx(0.1 / np.sqrt(3))
    assert std_error[0] == 0.0  # the same accuracy in every fold
    assert choose_weight(grid, counts, "best")[0] == 0.2
    # A second repeat that sees the same is the same evidence: the choice stands.
    assert choose_weight(grid, counts * 2, "one-se")[0] == 0.1


def test_pooling_over_repeats_and_averaging_their_standard_errors():
    # Worked by hand, two weights, two repeats of two folds of 20:
    #   repeat 1: w = 0: 14, 14; w = 1: 15, 17 (fold accuracies 0.75, 0.85: SE 0.05)
    #   repeat 2: w = 0: 14, 16; w = 1: 13, 19 (0.65, 0.95: SE 0.15)
    # pooled: w = 0: 58/80 = 0.725, w = 1: 64/80 = 0.8; the SE of w = 1 is (0.05 + 0.15) / 2 = 0.1,
    # so 0.725 >= 0.8 - 0.1 and the one-SE rule takes 0; repeat 1 alone (SE 0.05) takes 1.
    grid = np.array([0.0, 1.0])
    first, second = _folds((14, 14), (15, 17)), _folds((14, 16), (13, 19))
    weight, accuracy, std_error = choose_weight(grid, [first, second], "one-se")
    assert weight == 0.0
    np.testing.assert_allclose(accuracy, [0.725, 0.8])
    assert std_error[1] == pytest.approx(0.1)
    assert choose_weight(grid, [first], "one-se")[0] == 1.0
    assert choose_weight(grid, [first, second])[0] == 1.0  # the default rule: the best


def test_a_tie_goes_to_the_smaller_weight_and_nothing_scored_to_the_smallest():
    grid = np.array([0.0, 0.5, 1.0])
    assert choose_weight(grid, [_folds((8, 9), (9, 8), (7, 7))], "best")[0] == 0.0
    weight, accuracy, std_error = choose_weight(grid, [[]], "one-se")
    assert weight == 0.0 and np.isnan(accuracy).all() and np.isnan(std_error).all()


def test_a_single_fold_has_no_standard_error_and_the_one_se_rule_reads_as_best():
    grid = np.array([0.0, 0.5])
    weight, _, std_error = choose_weight(grid, [_folds((15,), (16,))], "one-se")
    assert weight == 0.5 and np.isnan(std_error).all()


def test_the_agreement_of_the_repeats_on_a_hand_made_example():
    final = {"w_an": 0.0, "w_na": 0.2}
    # Three of five chose exactly the final; one differs on w_an, one on w_na: 3 / 5.
    choices = [
        {"w_an": 0.0, "w_na": 0.2},
        {"w_an": 0.1, "w_na": 0.2},
        {"w_an": 0.0, "w_na": 0.2},
        {"w_an": 0.0, "w_na": 0.0},
        {"w_an": 0.0, "w_na": 0.2},
    ]
    assert choice_agreement(choices, final) == pytest.approx(0.6)
    assert choice_agreement(choices[:1], final) == 1.0 and choice_agreement(choices[1:2], final) == 0.0
    assert np.isnan(choice_agreement([], final))


def test_an_unknown_rule_is_refused():
    with pytest.raises(ParameterError, match="rule"):
        choose_weight(np.array([0.0]), [[]], "median")
    table = make_feature_table(table_i_labels(), seed=0)
    with pytest.raises(ParameterError, match="rule"):
        CoLearnerCV(rule="median").fit(table.features, table.nouns, table.poles)
    with pytest.raises(ParameterError, match="n_repeats"):
        CoLearnerCV(n_repeats=0).fit(table.features, table.nouns, table.poles)
    # The co-learner's own parameters are checked before any inner fold, by their name: a fit
    # nested in the search's is not checked by scikit-learn.
    with pytest.raises(ParameterError, match="'relevance' parameter"):
        CoLearnerCV(colearner_params={"relevance": "svm"}).fit(table.features, table.nouns, table.poles)


# -- the search ------------------------------------------------------------------------------


@pytest.fixture(scope="module")
def table():
    """Table I's objects twice over, noisy enough that the inner accuracies differ by weight (here
    the best w_an is 0.2 and the one-SE rule's 0)."""
    base = table_i_labels()
    labels = pd.concat([base.set_axis([f"{name}_{k}" for name in base.index]) for k in range(2)])
    return make_feature_table(labels, noise=2.0, seed=5)


def _search(table, random_state=0, on_progress=None, **params) -> CoLearnerCV:
    params = {"w_grid": (0.0, 0.2, 0.5), "cv": 3, "colearner_params": EVIDENCE} | params
    search = CoLearnerCV(random_state=random_state, **params)
    return search.fit(table.features, table.nouns, table.poles, groups=table.objects, on_progress=on_progress)


@pytest.mark.slow
def test_the_choice_is_the_same_for_the_same_seed(table):
    a, b = _search(table), _search(table)
    assert a.best_params_ == b.best_params_ and a.repeat_choices_ == b.repeat_choices_
    assert a.agreement_ == b.agreement_
    assert a.cv_results_.to_numpy().tobytes() == b.cv_results_.to_numpy().tobytes()
    pd.testing.assert_frame_equal(a.predict_adjectives(table.features), b.predict_adjectives(table.features))


def test_each_repeat_groups_the_objects_anew_and_the_first_as_one_repeat_does(table, monkeypatch):
    seen: list[tuple[int, tuple]] = []
    original = CoLearnerCV._splits

    def recording(self, nouns, groups, random_state):
        splits = original(self, nouns, groups, random_state)
        seen.append((random_state, tuple(tuple(sorted(set(groups[test]))) for _, test in splits)))
        return splits

    monkeypatch.setattr(CoLearnerCV, "_splits", recording)
    search = _search(table, n_repeats=4)
    seeds, groupings = zip(*seen, strict=True)
    assert len(set(seeds)) == 4 and len(set(groupings)) > 1
    assert search.n_splits_ == 4 * 3 and len(search.repeat_choices_) == 4
    assert search.agreement_ == choice_agreement(search.repeat_choices_, search.best_params_)
    seen.clear()
    single = _search(table, n_repeats=1)
    assert seen[0] == (seeds[0], groupings[0])
    assert single.repeat_choices_ == [single.best_params_] and single.agreement_ == 1.0


def test_the_weights_are_read_off_the_pooled_results_by_the_rule(table):
    search = _search(table, n_repeats=3, rule="one-se")
    results = search.cv_results_
    assert list(results.columns) == ["noun_accuracy", "noun_std_error", "adjective_accuracy", "adjective_std_error"]
    for target, weight in (("noun", search.w_an_), ("adjective", search.w_na_)):
        accuracy, std_error = results[f"{target}_accuracy"], results[f"{target}_std_error"]
        best = accuracy.idxmax()
        # The smallest weight within one standard error of the best (never above the best).
        within = accuracy.index[accuracy >= accuracy[best] - std_error[best] - 1e-12]
        assert weight == within.min() <= best
    best = _search(table, n_repeats=3)  # the default rule
    assert best.w_an_ == results["noun_accuracy"].idxmax() and best.w_na_ == results["adjective_accuracy"].idxmax()
    assert best.model_.w_na == best.w_na_ and search.model_.w_na == search.w_na_


# -- one w_na per axis (issue 26) --------------------------------------------------------------


def test_each_axis_reads_its_own_w_na_off_its_own_answers(table, monkeypatch):
    shared = _search(table, n_repeats=2)
    per_axis = _search(table, n_repeats=2, w_na_scope="axis")
    # The same inner folds and the same shared choice; the shared scope is today's reading.
    assert per_axis.w_an_ == shared.w_an_ and per_axis.w_na_ == shared.w_na_
    assert per_axis.cv_results_.equals(shared.cv_results_) and per_axis.agreement_ == shared.agreement_
    assert "axis_w_na" not in shared.best_params_ and set(shared.axis_w_na_.values()) == {shared.w_na_}
    axes = list(table.poles.columns)
    assert list(per_axis.best_params_["axis_w_na"]) == axes == list(per_axis.axis_w_na_)
    # Each axis's weight is choose_weight of that axis's own counts, recorded here as they are scored.
    recorded = []
    original = CoLearnerCV._score_groupings

    def recording(self, *args):
        scored = original(self, *args)
        recorded.extend(scored)
        return scored

    monkeypatch.setattr(CoLearnerCV, "_score_groupings", recording)
    again = _search(table, n_repeats=2, w_na_scope="axis")
    grid = np.array([0.0, 0.2, 0.5])
    for axis in axes:
        counts = [[[weight[axis] for weight in fold[1]] for fold in repeat] for repeat in recorded]
        assert again.axis_w_na_[axis] == choose_weight(grid, counts, "best")[0]
    # The refitted model keeps them as its axes' own weights, on top of the setting's targets.
    targets = again.model_.targets
    assert {axis: targets[axis]["w_na"] for axis in axes} == again.axis_w_na_
    assert targets.get("nouns") == EVIDENCE.get("targets", {}).get("nouns")


def test_an_axis_with_its_own_w_na_answers_as_a_model_of_that_weight():
    table = make_feature_table(table_i_labels(), seed=3)
    axes = list(table.poles.columns)
    own = {axis: (0.0, 0.3, 1.0)[k % 3] for k, axis in enumerate(axes)}

    def fitted(w_na, targets=None):
        model = CoLearner.from_setting("recommended", w_na=w_na, targets=targets, random_state=0)
        return model.fit(table.features, table.nouns, table.poles, modalities=table.modalities)

    mixed = fitted(0.2, {axis: {"w_na": w} for axis, w in own.items()}).predict_adjectives(table.features)
    for axis, weight in own.items():
        alone = fitted(weight).predict_adjectives(table.features)
        poles = list(next(a for a in table.vocabulary().axes if a.name == axis).poles)
        pd.testing.assert_frame_equal(mixed[poles], alone[poles])
    # One weight for every axis, given as each axis's own, is the co-learner's w_na.
    same = fitted(0.2, {axis: {"w_na": 0.7} for axis in axes}).predict_adjectives(table.features)
    pd.testing.assert_frame_equal(same, fitted(0.7).predict_adjectives(table.features))
    with pytest.raises(ParameterError, match="w_na"):
        fitted(0.2, {"nouns": {"w_na": 0.5}})
    with pytest.raises(ParameterError, match=r"\[0, 1\]"):
        fitted(0.2, {axes[0]: {"w_na": 1.5}})
    with pytest.raises(ParameterError, match="w_na_scope"):
        CoLearnerCV(w_na_scope="noun").fit(table.features, table.nouns, table.poles)


def test_the_search_reports_its_inner_folds_as_it_goes(table):
    calls = []
    search = _search(table, n_repeats=2, on_progress=lambda done, total: calls.append((done, total)))
    per_grouping = len(calls) // 2
    assert calls == [(k, 2 * per_grouping) for k in range(1, 2 * per_grouping + 1)]
    assert search.n_splits_ <= calls[-1][1]


def test_the_inner_folds_scored_in_forked_processes_choose_as_one_process_does(table):
    one, two = _search(table, n_repeats=2), _search(table, n_repeats=2, n_jobs=2)
    assert two.best_params_ == one.best_params_ and two.repeat_choices_ == one.repeat_choices_
    assert two.cv_results_.to_numpy().tobytes() == one.cv_results_.to_numpy().tobytes()
    assert two.n_splits_ == one.n_splits_
    pd.testing.assert_frame_equal(two.predict(table.features), one.predict(table.features))
    calls = []
    _search(table, n_repeats=2, n_jobs=2, on_progress=lambda done, total: calls.append((done, total)))
    assert calls == [(k, calls[-1][1]) for k in range(1, calls[-1][1] + 1)]
    with pytest.raises(ParameterError, match="n_jobs must not be 0"):
        _search(table, n_jobs=0)
