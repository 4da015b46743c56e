"""coconcepts.evaluation.target_search: the nouns and every axis choose their own classifier (issue 26)."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from coconcepts import load_model
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.errors import ParameterError
from coconcepts.evaluation.models import PER_TARGET, PER_TARGET_ROW, setting_models
from coconcepts.evaluation.target_search import DEFAULT_CANDIDATES, TargetCV


@pytest.fixture(scope="module")
def table():
    base = table_i_labels()
    labels = pd.concat([base.set_axis([f"{name}_{k}" for name in base.index]) for k in range(3)])
    return make_feature_table(labels, seed=0)


@pytest.fixture(scope="module")
def search(table):
    return TargetCV(cv=3, random_state=0).fit(
        table.features, table.nouns, table.poles, modalities=table.modalities, groups=table.objects
    )


def test_each_target_takes_its_best_candidate_and_the_model_says_which(search, table, tmp_path):
    results = search.cv_results_
    assert list(results.index) == list(DEFAULT_CANDIDATES)
    assert list(results.columns) == ["nouns", *table.poles.columns]
    for target, name in search.targets_.items():
        column = results[target].to_numpy()
        # The first candidate of highest inner accuracy.
        assert name == list(DEFAULT_CANDIDATES)[int(np.argmax(column))]
    model = search.model_
    assert model.targets == {target: DEFAULT_CANDIDATES[name] for target, name in search.targets_.items()}
    assert model.noun_classifier_.distance == DEFAULT_CANDIDATES[search.targets_["nouns"]]["distance"]
    for axis, clf in model.axis_classifiers_.items():
        assert clf.distance == DEFAULT_CANDIDATES[search.targets_[axis]]["distance"]
    assert search.best_params_ == {"targets": search.targets_, "w_an": search.w_an_, "w_na": search.w_na_}
    assert search.n_splits_ > 0
    # The model file keeps the choice, and the loaded model predicts as the fitted one.
    model.save(tmp_path / "m.json")
    loaded = load_model(tmp_path / "m.json")
    assert loaded.targets == model.targets
    pd.testing.assert_frame_equal(loaded.predict_adjectives(table.features), model.predict_adjectives(table.features))


def test_repeatable_for_a_seed_and_one_candidate_is_that_candidate(table, search):
    again = TargetCV(cv=3, random_state=0).fit(
        table.features, table.nouns, table.poles, modalities=table.modalities, groups=table.objects
    )
    assert again.targets_ == search.targets_
    pd.testing.assert_frame_equal(again.cv_results_, search.cv_results_)
    only = TargetCV(candidates={"diagonal": DEFAULT_CANDIDATES["diagonal"]}, cv=3, random_state=0).fit(
        table.features, table.nouns, table.poles, modalities=table.modalities, groups=table.objects
    )
    assert set(only.targets_.values()) == {"diagonal"}


def test_bad_candidates_are_refused_by_name(table):
    with pytest.raises(ParameterError, match="candidate 'x' sets cooccurrence"):
        TargetCV(candidates={"x": {"cooccurrence": "kmeans"}}).fit(table.features, table.nouns, table.poles)
    with pytest.raises(ParameterError, match="no candidate"):
        TargetCV(candidates={}).fit(table.features, table.nouns, table.poles)


def test_evaluate_has_a_per_target_row():
    names = [spec.name for spec in setting_models(["recommended", PER_TARGET], baselines=())]
    assert names[-1] == PER_TARGET_ROW and len(names) == 4


def test_with_one_candidate_it_is_the_weight_search_of_that_setting(table):
    from coconcepts.concepts.settings import setting_params
    from coconcepts.evaluation.weight_search import CoLearnerCV

    fit = {"modalities": table.modalities, "groups": table.objects}
    only = TargetCV(candidates={"diagonal": DEFAULT_CANDIDATES["diagonal"]}, cv=3, random_state=0).fit(
        table.features, table.nouns, table.poles, **fit
    )
    params = setting_params("recommended", weights=False) | DEFAULT_CANDIDATES["diagonal"]
    weights = CoLearnerCV(cv=3, n_repeats=1, colearner_params=params, random_state=0).fit(
        table.features, table.nouns, table.poles, **fit
    )
    assert (only.w_an_, only.w_na_) == (weights.w_an_, weights.w_na_)
    pd.testing.assert_frame_equal(only.predict_nouns(table.features), weights.predict_nouns(table.features))
