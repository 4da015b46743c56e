"""Named settings (issue 9): "paper" and "recommended" one word apart, in Python and on the command line."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest
from threadpoolctl import threadpool_limits
from typer.testing import CliRunner

from coconcepts import CoLearner, ParameterError, load_model, read_table, write_table
from coconcepts.cli import app
from coconcepts.concepts.settings import SETTINGS, describe_setting, setting_params, setting_search
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.evaluation import ModelSpec
from coconcepts.evaluation import models as model_specs
from coconcepts.evaluation.baseline_set import BASELINES, DEFAULT_BASELINES
from coconcepts.evaluation.baselines import SVMBaseline
from coconcepts.evaluation.models import CHOSEN_SETTING, setting_models
from coconcepts.evaluation.setting_search import SettingCV, resolve_settings
from coconcepts.evaluation.weight_search import CoLearnerCV

runner = CliRunner()


@pytest.fixture(autouse=True, scope="module")
def _one_thread():
    with threadpool_limits(1):
        yield


def run(*args):
    return runner.invoke(app, [str(a) for a in args], env={"COLUMNS": "200"})


def labels(copies: int) -> pd.DataFrame:
    base = table_i_labels()
    return pd.concat([base.set_axis([f"{name}_{k}" for name in base.index]) for k in range(copies)])


@pytest.fixture(scope="module")
def learning():
    table = make_feature_table(labels(2), seed=0)
    return table.features, table.nouns.to_numpy(dtype=str), table.poles, list(table.modalities), table.objects


# -- the settings ------------------------------------------------------------------------------


def test_paper_is_the_default_and_recommended_one_word_away():
    assert set(SETTINGS) == {"paper", "recommended", "evidence", "mahalanobis", "targeted", "axis-weights"}
    assert CoLearner.from_setting("paper").get_params() == CoLearner().get_params()
    defaults = CoLearner().get_params()
    assert all(defaults[key] == value for key, value in setting_params("paper").items())
    recommended = CoLearner.from_setting("recommended").get_params()
    changed = {key for key in recommended if recommended[key] != defaults[key]}
    assert changed == {"relevance", "distance", "w_an"}
    assert (recommended["relevance"], recommended["distance"], recommended["w_an"]) == ("tscore", "diagonal", 0.0)
    evidence = CoLearner.from_setting("evidence").get_params()
    assert {key for key in evidence if evidence[key] != recommended[key]} == {"cooccurrence"}
    assert evidence["cooccurrence"] == "beta-binomial"
    assert "Eq. 3" in describe_setting("paper")
    assert set(setting_params("recommended")) - set(setting_params("recommended", weights=False)) == {"w_an", "w_na"}


def test_overrides_and_unknown_names():
    model = CoLearner.from_setting("recommended", w_an=0.5, variance_floor=1.0, random_state=3)
    assert (model.w_an, model.variance_floor, model.random_state, model.distance) == (0.5, 1.0, 3, "diagonal")
    with pytest.raises(ParameterError, match="unknown setting 'best'"):
        CoLearner.from_setting("best")
    params = setting_params("paper")
    params["relevance"] = "kmeans"  # a copy: the setting itself is unchanged
    assert setting_params("paper")["relevance"] == "rgng"
    with pytest.raises(TypeError):
        SETTINGS["paper"]["relevance"] = "kmeans"


@pytest.mark.slow
def test_the_mahalanobis_setting_is_recommended_with_the_covariance_distance(learning):
    recommended, mahalanobis = setting_params("recommended"), setting_params("mahalanobis")
    assert {key for key in recommended if recommended[key] != mahalanobis[key]} == {"distance"}
    assert mahalanobis["distance"] == "mahalanobis" and "covariance" in describe_setting("mahalanobis")
    X, nouns, poles, modalities, objects = learning
    search = SettingCV(settings=["recommended", "mahalanobis"], w_grid=(0.0, 0.2), cv=3, random_state=0)
    search.fit(X, nouns, poles, modalities=modalities, groups=objects)
    assert list(search.cv_results_.index) == ["recommended", "mahalanobis"]
    assert search.setting_ in ("recommended", "mahalanobis")
    assert search.predict(X)["noun"].notna().all()


@pytest.mark.parametrize("name", ["paper", "recommended", "evidence", "mahalanobis", "axis-weights"])
def test_a_setting_round_trips_through_save_and_load(learning, tmp_path, name):
    X, nouns, poles, modalities, _ = learning
    learner = CoLearner.from_setting(name, random_state=0).fit(X, nouns, poles, modalities=modalities)
    learner.save(tmp_path / "model.json")
    loaded = load_model(tmp_path / "model.json")
    assert loaded.get_params() == learner.get_params() == CoLearner.from_setting(name, random_state=0).get_params()
    test = make_feature_table(table_i_labels(), seed=7).features
    pd.testing.assert_frame_equal(loaded.predict(test), learner.predict(test))
    pd.testing.assert_frame_equal(loaded.predict_nouns(test), learner.predict_nouns(test))


# -- choosing a setting by inner cross-validation ---------------------------------------------


@pytest.mark.slow
def test_setting_cv_chooses_the_better_setting_whatever_the_order(learning):
    X, nouns, poles, modalities, objects = learning
    good = {"relevance": "kmeans"}
    bad = {"relevance": "kmeans", "shrink_threshold": 1e6}  # every prototype on the centroid: chance
    for candidates in ({"bad": bad, "good": good}, {"good": good, "bad": bad}):
        search = SettingCV(settings=candidates, w_grid=(0.0, 0.5), cv=3, n_repeats=1, random_state=0)
        search.fit(X, nouns, poles, modalities=modalities, groups=objects)
        assert search.setting_ == "good" and search.best_params_["setting"] == "good"
        assert search.cv_results_.loc["good", "score"] > search.cv_results_.loc["bad", "score"]
        assert search.model_.shrink_threshold is None
        assert (search.model_.w_an, search.model_.w_na) == (search.best_params_["w_an"], search.best_params_["w_na"])
        assert search.predict_nouns(X).shape == (len(X), 4)
    tie = SettingCV(settings={"first": good, "second": dict(good)}, w_grid=(0.0,), cv=3, random_state=0)
    assert tie.fit(X, nouns, poles, groups=objects).setting_ == "first"
    # Each candidate's weights are chosen as CoLearnerCV chooses them, repeats and rule passed on
    # (one grouping above, two below; five by default).
    assert (SettingCV().n_repeats, SettingCV().rule) == (5, "best")
    assert (search.search_.n_repeats, search.search_.rule) == (1, "best")
    assert search.agreement_ == search.search_.agreement_ and len(search.search_.repeat_choices_) == 1
    two = SettingCV(settings={"good": good}, w_grid=(0.0, 0.5), cv=3, n_repeats=2, rule="one-se", random_state=0)
    two.fit(X, nouns, poles, modalities=modalities, groups=objects)
    assert (two.search_.n_repeats, two.search_.rule, two.search_.n_splits_) == (2, "one-se", 6)


def test_settings_are_resolved_by_name():
    # Without their weights: those are what the search chooses.
    assert resolve_settings(["recommended"]) == {"recommended": setting_params("recommended", weights=False)}
    assert resolve_settings({"mine": {"w_an": 0.5, "distance": "rms"}}) == {"mine": {"distance": "rms"}}
    with pytest.raises(ParameterError, match="twice"):
        resolve_settings(["paper", "paper"])
    with pytest.raises(ParameterError, match="unknown setting"):
        setting_models(["paper", "fast"])


def test_setting_models_rows():
    names = [spec.name for spec in setting_models(["paper", "recommended"], 0.1, 0.3)]
    assert names == [
        "paper s_perc", "paper s_comb (w_an=0.1, w_na=0.3)", "paper s_comb (cross-validated w)",
        "recommended s_perc", "recommended s_comb (w_an=0.1, w_na=0.3)", "recommended s_comb (cross-validated w)",
        CHOSEN_SETTING, *[BASELINES[key].name for key in DEFAULT_BASELINES],
    ]
    own = [spec.name for spec in setting_models(["paper", "recommended"], baselines=())]
    assert own[1] == "paper s_comb (w_an=0.2, w_na=0.2)" and own[4] == "recommended s_comb (w_an=0, w_na=0.2)"
    specs = setting_models(["recommended"], colearner_params={"variance_floor": 1.0}, choose=True)
    assert CHOSEN_SETTING not in [spec.name for spec in specs]  # one setting: nothing to choose
    model = specs[0].make(0)
    assert (model.relevance, model.distance, model.variance_floor, model.w_an) == ("tscore", "diagonal", 1.0, 0.0)


def test_axis_weights_is_targeted_whose_cross_validated_row_chooses_w_na_per_axis():
    assert setting_params("axis-weights") == setting_params("targeted")
    assert setting_search("axis-weights") == {"w_na_scope": "axis"} and setting_search("targeted") == {}
    with pytest.raises(ParameterError, match="unknown setting"):
        setting_search("fast")
    specs = {spec.name: spec for spec in setting_models(["targeted", "axis-weights"], inner_repeats=2, baselines=())}
    own = specs["axis-weights s_comb (cross-validated w)"].make(0)
    shared = specs["targeted s_comb (cross-validated w)"].make(0)
    assert (own.w_na_scope, own.n_repeats, shared.w_na_scope) == ("axis", 2, "shared")
    assert own.colearner_params == shared.colearner_params
    # Where the weights are fixed, the two are one co-learner.
    assert specs["axis-weights s_perc"].make(0).get_params() == specs["targeted s_perc"].make(0).get_params()
    assert "own w_na" in describe_setting("axis-weights")


# -- the command line -------------------------------------------------------------------------


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    path = tmp_path_factory.mktemp("settings")
    write_table(make_feature_table(labels(2), seed=0), path / "learn.csv")
    return path


def test_fit_with_a_setting(folder, tmp_path):
    assert run("fit", folder / "learn.csv", "-o", tmp_path / "r.json", "--setting", "recommended").exit_code == 0
    params = load_model(tmp_path / "r.json").get_params()
    assert (params["relevance"], params["distance"], params["w_an"], params["w_na"]) == ("tscore", "diagonal", 0.0, 0.2)
    result = run(
        "fit", folder / "learn.csv", "-o", tmp_path / "k.json", "--setting", "recommended", "--relevance", "fisher",
        "--w-an", "0.3",
    )
    assert result.exit_code == 0, result.output
    params = load_model(tmp_path / "k.json").get_params()
    assert (params["relevance"], params["distance"], params["w_an"]) == ("fisher", "diagonal", 0.3)
    assert run("fit", folder / "learn.csv", "-o", tmp_path / "p.json", "--setting", "paper").exit_code == 0
    paper = load_model(tmp_path / "p.json")
    assert (paper.distance, paper.relevance, paper.w_an, paper.w_na) == ("paper", "rgng", 0.2, 0.2)


def test_fit_by_default_is_axis_weights_with_its_weights_searched_as_evaluate_searches_them(folder, tmp_path):
    result = run("fit", folder / "learn.csv", "-o", tmp_path / "a.json")
    assert result.exit_code == 0, result.output
    model = load_model(tmp_path / "a.json")
    table = read_table(folder / "learn.csv")
    # evaluate's cross-validated row of the setting, on the same rows with the same seed.
    searched = CoLearnerCV(
        colearner_params=setting_params("axis-weights", weights=False), random_state=0, w_na_scope="axis"
    ).fit(table.features, table.nouns, table.poles, modalities=table.modalities, groups=table.objects)
    assert model.distance == "mahalanobis" and model.targets["nouns"]["relevance"] == "decision"
    assert model.w_an == searched.w_an_
    assert {axis: model.targets[axis]["w_na"] for axis in searched.axis_w_na_} == searched.axis_w_na_
    assert model.get_params() == searched.model_.get_params()
    # The command says where the weights came from, and how to fit the paper's method instead.
    output = " ".join(result.output.split())
    assert "weights chosen by inner cross-validation" in output and "--setting paper" in output
    assert "w_an " + f"{searched.w_an_:g}" in output
    # The inner folds scored in one process write the same file as on every core (the default).
    result = run("fit", folder / "learn.csv", "-o", tmp_path / "one.json", "--jobs", "1")
    assert result.exit_code == 0, result.output
    assert (tmp_path / "one.json").read_bytes() == (tmp_path / "a.json").read_bytes()
    assert run("fit", folder / "learn.csv", "-o", tmp_path / "z.json", "--jobs", "0").exit_code == 1
    assert not (tmp_path / "z.json").exists()
    # A weight given is fixed, and nothing is searched; a relevance given is every target's.
    result = run("fit", folder / "learn.csv", "-o", tmp_path / "w.json", "--w-na", "0.3", "--relevance", "kmeans")
    assert result.exit_code == 0, result.output
    fixed = load_model(tmp_path / "w.json")
    assert (fixed.w_an, fixed.w_na, fixed.relevance, fixed.targets) == (0.0, 0.3, "kmeans", None)
    assert "w_an 0, w_na 0.3" in " ".join(result.output.split())


def test_fit_with_an_unknown_setting_is_a_clean_error(folder, tmp_path):
    result = run("fit", folder / "learn.csv", "-o", tmp_path / "x.json", "--setting", "best")
    assert result.exit_code == 1
    assert "unknown setting 'best'" in result.output and "Traceback" not in result.output
    assert not (tmp_path / "x.json").exists()


def _fast_svm(random_state):
    return SVMBaseline(C_grid=(1.0,), gamma_grid=(1.0,), cv=2, random_state=random_state)


_SETTING_MODELS = model_specs.setting_models  # the original, before a test patches it


def _fast_setting_models(names, w_an, w_na, **kwargs):
    kwargs["baselines"] = "svm"
    specs = _SETTING_MODELS(names, w_an, w_na, w_grid=(0.0, 0.5), inner_cv=2, **kwargs)
    return [ModelSpec("SVM", _fast_svm) if spec.name == "SVM" else spec for spec in specs]


def _evaluate_settings(folder, tmp_path, monkeypatch, settings: str, *extra):
    """``evaluate`` of the learning table, 2 folds, one inner grouping of the weights (and of the
    setting's choice), the settings' rows made small (:func:`_fast_setting_models`): the result
    and its JSON."""
    monkeypatch.setattr("coconcepts.evaluation.models.setting_models", _fast_setting_models)
    out = tmp_path / "evaluated.json"
    result = run("evaluate", folder / "learn.csv", "--folds", "2", "--settings", settings, *extra,
                 "--inner-repeats", "1", "--json", out)
    assert result.exit_code == 0, result.output
    return result, json.loads(out.read_text())


@pytest.mark.slow
def test_evaluate_compares_settings_side_by_side(folder, tmp_path, monkeypatch):
    result, data = _evaluate_settings(folder, tmp_path, monkeypatch, "paper,recommended", "--relevance", "kmeans")
    expected = [spec.name for spec in _fast_setting_models(["paper", "recommended"], None, None)]
    assert "recommended s_comb (w_an=0, w_na=0.2)" in expected  # each setting's own fixed weights
    assert list(data["models"]) == expected
    assert data["settings"]["colearner_settings"] == ["paper", "recommended"]
    assert data["settings"]["relevance"] == "kmeans"
    chosen = data["models"][CHOSEN_SETTING]["best_params_per_fold"]
    assert len(chosen) == 2 and all(p["setting"] in ("paper", "recommended") for p in chosen)
    assert "setting (w_an, w_na) chosen per fold" in result.output
    assert "recommended s_perc" in result.stdout
    bad = run("evaluate", folder / "learn.csv", "--settings", "paper,fast")
    assert bad.exit_code == 1 and "unknown setting 'fast'" in bad.output
    assert np.isfinite(data["models"]["recommended s_perc"]["nouns"]["mean"])


@pytest.mark.slow  # seconds: evaluate with the per-target search in every fold
def test_evaluate_has_the_per_target_row_and_prints_each_fold_s_choice(folder, tmp_path, monkeypatch):
    result, data = _evaluate_settings(folder, tmp_path, monkeypatch, "targeted,per-target")
    row = "per-target choice by inner CV (cross-validated w)"
    assert list(data["models"])[:4] == ["targeted s_perc", "targeted s_comb (w_an=0, w_na=0.2)",
                                        "targeted s_comb (cross-validated w)", row]
    chosen = data["models"][row]["best_params_per_fold"]
    assert len(chosen) == 2 and all(set(p["targets"]) == {"nouns", *data["axes"]} for p in chosen)
    assert "nouns' candidate/axes' initials (w_an, w_na) chosen per fold" in result.output
    assert data["settings"]["relevance"] == {"targeted": "tscore", "per-target": "per target"}


@pytest.mark.slow
def test_evaluate_prints_each_axis_s_own_w_na_of_the_axis_weights_row(folder, tmp_path, monkeypatch):
    result, data = _evaluate_settings(folder, tmp_path, monkeypatch, "axis-weights")
    chosen = data["models"]["axis-weights s_comb (cross-validated w)"]["best_params_per_fold"]
    assert len(chosen) == 2 and all(list(p["axis_w_na"]) == data["axes"] for p in chosen)
    assert all(set(p["axis_w_na"].values()) <= {0.0, 0.5} for p in chosen)
    assert "axis-weights s_comb (cross-validated w): (w_an, w_na) chosen per fold" in result.output
    assert " axes " in result.output
