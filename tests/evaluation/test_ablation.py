"""The ablation pipeline of issue 9 on small synthetic tables: folds, rows, table, and no leakage."""

from __future__ import annotations

import dataclasses
import functools
import warnings

import numpy as np
import pandas as pd
import pytest
from numpy.testing import assert_array_equal
from sklearn.model_selection import StratifiedGroupKFold
from sklearn.preprocessing import StandardScaler
from threadpoolctl import threadpool_limits

from coconcepts.concepts.colearner import CoLearner
from coconcepts.concepts.settings import setting_params
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.errors import ParameterError
from coconcepts.evaluation import ModelSpec, ablation
from coconcepts.evaluation.ablation import ablation_markdown, ablation_models, evaluate_folds, paper_row
from coconcepts.evaluation.baseline_set import BASELINES
from coconcepts.evaluation.baselines import SVMBaseline
from coconcepts.evaluation.folds import Fold, grouped_folds
from coconcepts.evaluation.models import CHOSEN_SETTING
from coconcepts.evaluation.splits import stratified_group_splits

KMEANS = {"relevance": "kmeans"}
CANDIDATES = {"paper": setting_params("paper") | KMEANS, "recommended": setting_params("recommended")}


@pytest.fixture(autouse=True, scope="module")
def _one_thread():
    with threadpool_limits(1):
        yield


def table_of(copies: int = 2, seed: int = 0):
    base = table_i_labels()
    labels = pd.concat([base.set_axis([f"{name}_{k}" for name in base.index]) for k in range(copies)])
    return make_feature_table(labels, seed=seed)


def _fast_svm(random_state):
    return SVMBaseline(C_grid=(1.0,), gamma_grid=(1.0,), cv=2, random_state=random_state)


def fast_rows(**kwargs) -> list[ModelSpec]:
    """The ablation's rows with k-means as the base clusterer, a small grid, one inner grouping
    (the repeats reaching the searches: test_the_cross_validated_rows_take_the_inner_repeats),
    a one-point SVM."""
    specs = ablation_models(base=KMEANS, w_grid=(0.0, 0.3), inner_cv=2, inner_repeats=1, baselines=False, **kwargs)
    return [*specs, ModelSpec("SVM", _fast_svm)]


# -- folds ------------------------------------------------------------------------------------


def test_ten_folds_when_every_noun_has_five_objects():
    nouns = np.repeat([f"noun{k}" for k in range(20)], 5)
    objects = np.array([f"object{k}" for k in range(100)])
    with pytest.raises(ValueError, match="cannot be greater than the number of members"):
        list(StratifiedGroupKFold(10).split(np.zeros(100), nouns, objects))
    splits = stratified_group_splits(nouns, objects, 10, random_state=3)
    tested = np.concatenate([test for _, test in splits])
    assert sorted(tested.tolist()) == list(range(100))
    for learn, test in splits:
        assert len(test) == 10 and len(np.unique(nouns[test])) == 10  # 10 objects of 10 nouns
        assert not set(learn) & set(test)
    assert_array_equal(splits[4][1], stratified_group_splits(nouns, objects, 10, random_state=3)[4][1])


def test_the_folds_never_split_an_object_and_spread_each_noun():
    nouns = np.repeat(["box", "cup", "ball"], [12, 9, 6])  # 4, 3 and 2 objects of three trials
    objects = np.repeat([f"o{k}" for k in range(9)], 3)
    splits = stratified_group_splits(nouns, objects, 3, random_state=0)
    for _learn, test in splits:
        tested = set(objects[test])
        assert all(set(np.flatnonzero(np.isin(objects, list(tested)))) <= set(test) for _ in [0])
        assert len(tested) == 3
    for noun in ("box", "cup"):
        folds_with = [k for k, (_, test) in enumerate(splits) if noun in nouns[test]]
        assert len(folds_with) == 3  # 4 and 3 objects: in every one of the 3 folds


@pytest.mark.parametrize("n_splits, message", [(1, "2 or more"), (10, "more than the 9 groups"), (True, "2 or more")])
def test_bad_fold_counts(n_splits, message):
    with pytest.raises(ParameterError, match=message):
        stratified_group_splits(np.repeat(["a", "b"], [5, 4]), np.arange(9), n_splits)


# -- the rows, and the table ------------------------------------------------------------------


def test_the_rows_start_with_the_paper_and_change_one_thing_at_a_time():
    names = [spec.name for spec in ablation_models(candidates={"paper": setting_params("paper")})]
    assert names[0] == "paper: RGNG pooled, Eq. 3, Eq. 5"
    assert names[1:1 + len(ablation.CHANGES)] == [name for name, _ in ablation.CHANGES]
    baselines = [b.name for b in BASELINES.values()]
    assert names[-2 - len(baselines):] == ["recommended, s_comb (cross-validated w)", CHOSEN_SETTING, *baselines]
    specs = ablation_models(base=KMEANS, baselines=False)
    assert specs[0].name == paper_row(setting_params("paper") | KMEANS) == "paper: k-means pooled, Eq. 3, Eq. 5"
    assert "relevance: k-means instead of RGNG" not in [spec.name for spec in specs]  # the same as row 1
    for spec, (name, change) in zip(specs[1:], ablation.CHANGES[1:], strict=False):
        model = spec.make(0)
        assert spec.name == name and spec.predict_params == {"combined": False}
        expected = setting_params("paper", weights=False) | KMEANS | change
        assert {key: model.get_params()[key] for key in expected} == expected


@pytest.mark.slow
@pytest.mark.xdist_group("ablation_run")  # one worker makes the recorded run once
def test_the_pipeline_on_a_small_synthetic_table(recorded_run):
    """The ablation's rows over three folds of the recorded run (the no-leakage check below reads
    the same run: one pass of every row, not one per test)."""
    folds, specs, result, seconds, _ = recorded_run
    assert list(result.models) == [spec.name for spec in specs] == list(seconds)
    assert result.settings["n_folds"] == len(folds) == 3 and all(value > 0 for value in seconds.values())
    for name, model in result.models.items():
        assert len(model.nouns.per_fold) == 3, name
        assert 0 <= model.nouns.mean <= 1 and 0 <= model.axes_mean.mean <= 1
    chosen = result.models[CHOSEN_SETTING].best_params
    assert all(p["setting"] in {"paper", "recommended"} and {"w_an", "w_na"} <= set(p) for p in chosen)
    recommended = result.models["recommended: t-score + diagonal"]
    assert recommended.nouns.mean >= 0.7  # four nouns that the visual features tell apart
    text = ablation_markdown(result)
    lines = text.splitlines()
    assert lines[0] == "| model | nouns | " + " | ".join(result.axes) + " | axes' mean |"
    assert len(lines) == 2 + len(specs) and lines[2].startswith("| paper: k-means pooled")
    assert f"{recommended.nouns.mean:.2f} ± {recommended.nouns.std:.2f}" in text


# -- no leakage -------------------------------------------------------------------------------


def _poisoned(fold: Fold, seed: int) -> Fold:
    """The fold with its test rows' features replaced by huge random numbers."""
    rng = np.random.default_rng(seed)
    features = fold.test.features.copy()
    features.loc[:, :] = rng.normal(0, 1e3, features.shape)
    return dataclasses.replace(fold, test=dataclasses.replace(fold.test, features=features))


def _rows(X) -> set:
    return {tuple(row) for row in np.asarray(X, dtype=float)}


def _recording(monkeypatch, learned: list) -> None:
    """Patch the fold task and the fits so that every fit checks, by value, that it sees rows of
    the current fold's learning part only, and every co-learner records what it learned."""
    current: dict = {}

    def task(original):
        @functools.wraps(original)
        def run(f, m, fold, spec, axes, random_state):
            current["learn"], current["test"] = _rows(fold.learn.features), _rows(fold.test.features)
            current["key"] = (f, m)
            return original(f, m, fold, spec, axes, random_state)

        return run

    def checked(original, remember):
        @functools.wraps(original)
        def fit(self, X, *args, **kwargs):
            seen = _rows(X)
            assert seen <= current["learn"] and not seen & current["test"]
            out = original(self, X, *args, **kwargs)
            if remember:
                np.testing.assert_allclose(self.center_, np.asarray(X, dtype=float).mean(axis=0))
                labels = [clf.relevance_.copy() for clf in (self.noun_classifier_, *self.axis_classifiers_.values())]
                learned.append((current["key"], self.center_.copy(), labels, self.cooccurrence_prototypes_.copy()))
            return out

        return fit

    monkeypatch.setattr(ablation, "_run_task", task(ablation._run_task))
    monkeypatch.setattr(CoLearner, "fit", checked(CoLearner.fit, True))
    monkeypatch.setattr(StandardScaler, "fit", checked(StandardScaler.fit, False))


@pytest.fixture(scope="module")
def recorded_run(_one_thread):
    """Every row of the ablation over three folds of a small table, each fit checked and recorded
    (:func:`_recording`): (folds, specs, result, seconds, what each co-learner learned)."""
    folds = grouped_folds(table_of(2, seed=4), 3, random_state=0)
    specs = fast_rows(candidates=CANDIDATES)
    learned: list = []
    with pytest.MonkeyPatch.context() as monkeypatch, warnings.catch_warnings():
        _recording(monkeypatch, learned)
        warnings.filterwarnings("ignore", message="self.within_class_std_dev_")
        result, seconds = evaluate_folds(folds, specs, n_jobs=1)
    return folds, specs, result, seconds, learned


@pytest.mark.slow
@pytest.mark.xdist_group("ablation_run")  # one worker makes the recorded run once
def test_everything_in_a_fold_is_fitted_on_its_learning_part_only(recorded_run, monkeypatch):
    """Standardisation, relevance, co-occurrence, weights, the chosen setting and the baselines'
    scalers: every fit sees rows of the current fold's learning part only (recorded by value,
    in every fold of the recorded run), every co-learner standardises with the mean of the rows
    it was given, and what a fold learns is the same when its test rows are replaced by garbage
    (the first fold again, poisoned: each fold is the same task on other rows)."""
    folds, specs, result, _, recorded = recorded_run
    clean = [entry for entry in recorded if entry[0][0] == 0]  # (fold, model) keys of the first fold
    learned: list = []
    _recording(monkeypatch, learned)
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message="self.within_class_std_dev_")
        poisoned, _ = evaluate_folds([_poisoned(folds[0], 0)], specs, n_jobs=1)
    assert clean and len(clean) == len(learned) and len(recorded) > len(clean)  # the other folds recorded too
    for (key, center, labels, table_ii), (key2, center2, labels2, table_ii2) in zip(clean, learned, strict=True):
        assert key == key2
        assert_array_equal(center, center2)
        for a, b in zip(labels, labels2, strict=True):
            assert_array_equal(a, b)
        pd.testing.assert_frame_equal(table_ii, table_ii2)
    for name, model in result.models.items():
        assert model.best_params[:1] == poisoned.models[name].best_params, name  # weights, setting, C and gamma


def test_the_cross_validated_rows_take_the_inner_repeats():
    """``inner_repeats`` reaches every weight search (1: the single grouping of before issue 18)."""
    from coconcepts.evaluation.ablation import ablation_models

    for repeats in (1, 5):
        specs = ablation_models(
            changes=(), combinations=(), candidates={"a": {}}, baselines=False, inner_repeats=repeats
        )
        searched = [spec.make(0) for spec in specs if "cross-validated" in spec.name]
        assert len(searched) == 3 and all(model.n_repeats == repeats for model in searched)
