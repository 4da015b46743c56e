"""coconcepts.evaluation and ``coconcepts evaluate``: folds, scores, leakage, the command."""

from __future__ import annotations

import functools
import json
import re

import numpy as np
import pandas as pd
import pytest
from sklearn.preprocessing import StandardScaler
from threadpoolctl import threadpool_limits
from typer.testing import CliRunner

from coconcepts.cli import app
from coconcepts.concepts.colearner import CoLearner
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.data.table import FeatureTable
from coconcepts.data.table_io import write_table
from coconcepts.errors import DataError, ParameterError
from coconcepts.evaluation import (
    CoLearnerCV,
    ModelSpec,
    default_models,
    evaluate_table,
    grouped_folds,
    noun_count,
)
from coconcepts.evaluation.baselines import SVMBaseline

runner = CliRunner()

#: Known answers, and tests where relevance is not the point (for speed), use k-means relevance.
#: With RGNG (the default since the RGNG issue) separable_table's '+' features come out '*' and
#: s_perc falls to 0.6-0.7 on some folds: a finding about RGNG, reported, not tested here.
KMEANS = {"relevance": "kmeans"}


def _fast_svm(random_state):
    return SVMBaseline(C_grid=(1.0, 10.0), gamma_grid=(1.0,), random_state=random_state)


def fast_models(w_an: float = 0.2, w_na: float = 0.2, **kwargs) -> list[ModelSpec]:
    """The default comparison with a smaller SVM grid and weight grid, for speed."""
    kwargs.setdefault("baselines", "svm,nc,gnb")  # the quick ones; every baseline: test_baseline_set.py
    specs = default_models(w_an, w_na, w_grid=(0.0, 0.2, 0.5), inner_cv=3, **kwargs)
    return [ModelSpec("SVM", _fast_svm) if spec.name == "SVM" else spec for spec in specs]


def labels(copies: int = 2) -> pd.DataFrame:
    """Table I's 20 objects, ``copies`` times over under new ids."""
    base = table_i_labels()
    frames = [base.set_axis([f"{name}_{k}" for name in base.index]) for k in range(copies)]
    return pd.concat(frames)


def with_info(table: FeatureTable, **columns) -> FeatureTable:
    info = table.info.copy()
    for name, values in columns.items():
        info[name] = list(values)
    return FeatureTable(table.features, table.modalities, table.objects, table.nouns, table.poles, info)


def trials_table(n_trials: int = 3, seed: int = 0) -> FeatureTable:
    """Each of Table I's objects seen ``n_trials`` times: rows ``object/trial``."""
    base = make_feature_table(table_i_labels(), noise=0.3, seed=seed)
    rng = np.random.default_rng(seed)
    rows = np.repeat(np.arange(len(base)), n_trials)
    features = base.features.iloc[rows].to_numpy() + rng.normal(0, 0.1, (len(rows), base.features.shape[1]))
    objects = base.objects.to_numpy()[rows]
    trial = np.tile(np.arange(n_trials), len(base)).astype(str)
    index = [f"{o}/{t}" for o, t in zip(objects, trial, strict=True)]
    return FeatureTable.from_arrays(
        pd.DataFrame(features, index=index, columns=base.features.columns),
        modalities=base.modalities,
        objects=objects,
        nouns=base.nouns.to_numpy()[rows],
        poles=base.poles.iloc[rows],
        info=pd.DataFrame({"trial": trial}),
    )


# -- known answers ---------------------------------------------------------------------------


def separable_table(copies: int = 3, seed: int = 0) -> FeatureTable:
    """Worked out by hand: two features name the noun (box ++, cylinder +-, cup -+, ball --),
    one feature per axis names its pole (+ first pole, - second), every noun comes in every
    combination of poles, and two features are noise. Any sensible model is always right."""
    rng = np.random.default_rng(seed)
    signs = {"box": (1, 1), "cylinder": (1, -1), "cup": (-1, 1), "ball": (-1, -1)}
    rows, nouns, poles = [], [], []
    for _copy in range(copies):
        for noun, (a, b) in signs.items():
            for hard in (1, -1):
                for round_ in (1, -1):
                    rows.append([5 * a, 5 * b, 5 * hard, 5 * round_, *rng.normal(0, 1, 2)])
                    nouns.append(noun)
                    poles.append(
                        {"hard-soft": "hard" if hard > 0 else "soft", "round-edgy": "round" if round_ > 0 else "edgy"}
                    )
    features = np.asarray(rows, dtype=float)
    features[:, :4] += rng.normal(0, 0.05, (len(rows), 4))
    index = [f"{noun}_{k}" for k, noun in enumerate(nouns)]
    return FeatureTable.from_arrays(
        pd.DataFrame(features, index=index, columns=["n1", "n2", "hardness", "roundness", "z1", "z2"]),
        nouns=nouns,
        poles=pd.DataFrame(poles),
    )


@pytest.mark.slow
def test_perfectly_separable_features_give_accuracy_one_for_every_model():
    # Six copies: with three (32 learning objects per fold) the RBF SVM misnames one box whose
    # noise feature lies 2.2 sd out in most draws of the folds; with six it never does (fold
    # seeds 0-3 checked by hand).
    table = separable_table(copies=6)
    result = evaluate_table(table, folds=3, models=fast_models(colearner_params=KMEANS))
    assert len(result.models) == 6
    for name, model in result.models.items():
        if name == "NearestCentroid":
            # Euclidean to the centroids: the axis features (+-5 around every noun's centroid)
            # and the noise weigh as much as the noun's features, so an object whose noise lies
            # far out can be named wrong (31 of 32 in one fold): NearestCentroid as it is.
            assert model.nouns.mean >= 0.95 and model.axes_mean.mean == 1.0
            continue
        assert model.nouns.mean == 1.0, name
        assert model.axes_mean.mean == 1.0, name
        assert all(summary.mean == 1.0 for summary in model.axes.values()), name
        assert model.nouns.std == 0.0


@pytest.mark.slow
def test_an_axis_of_pure_noise_scores_near_chance_and_the_others_do_not():
    table = separable_table(copies=4)
    rng = np.random.default_rng(0)
    poles = table.poles.copy()
    poles["noisy-silent"] = rng.permutation(["noisy", "silent"] * (len(table) // 2))
    table = FeatureTable.from_arrays(table.features, nouns=table.nouns, poles=poles)
    specs = [
        s
        for s in fast_models(colearner_params=KMEANS)
        if s.name in ("co-learner s_perc", "NearestCentroid", "GaussianNB")
    ]
    result = evaluate_table(table, folds=4, models=specs)
    for name, model in result.models.items():
        assert model.axes["noisy-silent"].mean < 0.75, name
        assert model.axes["hard-soft"].mean == model.axes["round-edgy"].mean == 1.0, name
        assert model.nouns.mean == 1.0, name


def test_noun_count_votes_with_mean_confidences_per_object():
    # Worked by hand: object a's rows average (0.55, 0.45) -> box (right); b -> ball (right);
    # c's only labelled row says box but the noun is ball (wrong). Row 4 has no noun.
    scores = np.array([[0.9, 0.1], [0.2, 0.8], [0.3, 0.7], [0.6, 0.4], [0.0, 1.0]])
    count = noun_count(scores, ["box", "ball"], ["box", "box", "ball", "ball", None], ["a", "a", "b", "c", "c"])
    assert (count.correct, count.total) == (2, 3)


def test_accuracy_at_zero_weight_is_the_perceptual_accuracy():
    table = make_feature_table(labels(2), seed=4)
    specs = default_models(0.0, 0.0, colearner_params=KMEANS)[:2]
    result = evaluate_table(table, folds=3, models=specs)
    s_perc, s_comb = result.models.values()
    assert s_perc.nouns.per_fold == s_comb.nouns.per_fold
    assert s_perc.axes_mean.per_fold == s_comb.axes_mean.per_fold


# -- folds -----------------------------------------------------------------------------------


def test_folds_never_split_the_trials_of_one_object():
    table = trials_table(3)
    folds = grouped_folds(table, 5, random_state=0)
    assert len(folds) == 5
    tested = []
    for fold in folds:
        assert not set(fold.learn.objects) & set(fold.test.objects)
        tested += list(fold.test.objects.unique())
        assert (fold.test.objects.value_counts() == 3).all()
    assert sorted(tested) == sorted(table.objects.unique())
    result = evaluate_table(table, folds=5, models=default_models(colearner_params=KMEANS)[:1])
    # Each object counts once, however many trials it has.
    assert sum(result.models["co-learner s_perc"].nouns.n_per_fold) == 20


def test_leave_one_object_out_and_grouping_by_a_meta_column():
    table = with_info(make_feature_table(table_i_labels(), seed=0), **{"meta:session": np.arange(20) % 4})
    assert len(grouped_folds(table, "loo")) == 20
    by_session = grouped_folds(table, 2, group_by="session")
    for fold in by_session:
        assert not set(fold.learn.info["meta:session"]) & set(fold.test.info["meta:session"])


def test_a_group_column_that_splits_an_object_is_refused():
    table = trials_table(2)
    table = with_info(table, **{"meta:hand": ["left", "right"] * 20})
    with pytest.raises(ParameterError, match="never split"):
        grouped_folds(table, 2, group_by="meta:hand")


@pytest.mark.parametrize(("folds", "message"), [(21, "more than the 20 groups"), (1, "2 or more"), ("x", "number")])
def test_bad_fold_counts(folds, message):
    with pytest.raises(ParameterError, match=message):
        grouped_folds(make_feature_table(table_i_labels(), seed=0), folds)


def test_a_split_column_is_used_when_no_folds_are_given():
    table = make_feature_table(labels(2), seed=0)
    table = with_info(table, split=["learn"] * 20 + ["test"] * 20)
    result = evaluate_table(table, models=default_models(colearner_params=KMEANS)[:1])
    assert result.settings["mode"] == "split" and result.settings["n_folds"] == 1
    assert result.folds[0]["learn_rows"] == 20 and result.folds[0]["test_rows"] == 20
    summary = result.models["co-learner s_perc"].nouns
    assert np.isnan(summary.std) and summary.to_dict()["std"] is None


def test_a_fold_without_some_pole_says_so():
    table_labels = labels(1)
    table_labels.iloc[:, 1] = "hard"
    table_labels.iloc[0, 1] = "soft"  # one soft object: the fold testing it has no soft to learn from
    table = make_feature_table(table_labels, seed=0)
    with pytest.raises(DataError, match=r"learning part of fold .* 'soft'.*fewer folds"):
        evaluate_table(table, folds=2, models=default_models()[:1])


# -- the models ------------------------------------------------------------------------------


def test_the_cross_validated_weights_are_chosen_from_the_grid_on_learning_data():
    table = make_feature_table(labels(2), seed=5)
    # One grouping and the best weight: the search as it was before issue 18 (the repeats and
    # the one-SE rule: test_weight_search.py).
    model = CoLearnerCV(w_grid=(0.0, 0.3, 0.6), cv=3, n_repeats=1, rule="best", colearner_params=KMEANS, random_state=0)
    with threadpool_limits(1):  # k-means on tiny data is many times faster on one thread
        model.fit(table.features, table.nouns, table.poles, groups=table.objects)
    assert model.w_an_ in (0.0, 0.3, 0.6) and model.w_na_ in (0.0, 0.3, 0.6)
    assert model.best_params_ == {"w_an": model.w_an_, "w_na": model.w_na_}
    assert list(model.cv_results_.index) == [0.0, 0.3, 0.6] and model.n_splits_ == 3
    best = model.cv_results_["noun_accuracy"]
    assert best[model.w_an_] == best.max()
    assert model.model_.w_an == model.w_an_ and model.model_.w_na == model.w_na_
    # Only the weights differ from a plain co-learner learned from the same data.
    plain = CoLearner(w_an=model.w_an_, w_na=model.w_na_, random_state=0, **KMEANS)
    with threadpool_limits(1):
        plain.fit(table.features, table.nouns, table.poles)
    pd.testing.assert_frame_equal(model.predict_nouns(table.features), plain.predict_nouns(table.features))


@pytest.mark.slow
@pytest.mark.xdist_group("loky_pool")  # one pool of two processes for every n_jobs=2 test (tests/conftest.py)
def test_the_same_numbers_whatever_n_jobs():
    table = make_feature_table(table_i_labels(), seed=2)
    # The default relevance (RGNG) in fresh worker processes; the cross-validated row is left
    # out for time (it is made of the same seeded co-learner fits).
    specs = [spec for spec in fast_models() if "cross" not in spec.name]
    one = evaluate_table(table, folds=2, models=specs, n_jobs=1, random_state=7).to_dict(times=False)
    two = evaluate_table(table, folds=2, models=specs, n_jobs=2, random_state=7).to_dict(times=False)
    assert one == two
    other_seed = evaluate_table(table, folds=2, models=specs[:1], random_state=8).to_dict(times=False)
    assert other_seed["folds"] != one["folds"]


# -- no leakage ------------------------------------------------------------------------------

SEEN: list[tuple[str, tuple[str, ...]]] = []


class Recorder:
    """A model that remembers which rows it was fitted on and asked about."""

    def fit(self, X, nouns, adjectives, *, modalities=None, groups=None):
        SEEN.append(("fit", tuple(X.index)))
        self.nouns_ = list(dict.fromkeys(nouns))
        self.adjectives_ = [pole for name in adjectives.columns for pole in name.split("-")]
        return self

    def predict_nouns(self, X):
        SEEN.append(("predict", tuple(X.index)))
        return pd.DataFrame(1.0 / len(self.nouns_), index=X.index, columns=self.nouns_)

    def predict_adjectives(self, X):
        return pd.DataFrame(0.5, index=X.index, columns=self.adjectives_)


def test_the_test_rows_of_a_fold_never_reach_fit():
    SEEN.clear()
    table = trials_table(2)
    result = evaluate_table(table, folds=4, models=[ModelSpec("recorder", lambda seed: Recorder())])
    assert len(SEEN) == 8
    for k, fold in enumerate(result.folds):
        (kind_fit, fitted), (kind_predict, predicted) = SEEN[2 * k], SEEN[2 * k + 1]
        assert (kind_fit, kind_predict) == ("fit", "predict")
        tested_objects = set(fold["test_objects"])
        assert not {row.split("/")[0] for row in fitted} & tested_objects
        assert {row.split("/")[0] for row in predicted} == tested_objects
        assert len(fitted) + len(predicted) == len(table)


@pytest.mark.slow
def test_no_model_fits_anything_on_test_rows(monkeypatch):
    """Every fit inside every model (the SVM's grid search and calibration, the inner CV of the
    weights, NearestCentroid, GaussianNB) sees learning rows only: recorded by value."""
    table = make_feature_table(labels(2), seed=6)
    table = with_info(table, split=["learn"] * 20 + ["test"] * 20)
    test_rows = {tuple(row) for row in table.features.to_numpy()[20:]}
    fitted_rows: list[tuple] = []

    def recording(original):
        @functools.wraps(original)
        def fit(self, X, *args, **kwargs):
            fitted_rows.extend(tuple(row) for row in np.asarray(X, dtype=float))
            return original(self, X, *args, **kwargs)

        return fit

    monkeypatch.setattr(StandardScaler, "fit", recording(StandardScaler.fit))
    monkeypatch.setattr(CoLearner, "fit", recording(CoLearner.fit))
    evaluate_table(table, models=fast_models(colearner_params=KMEANS), n_jobs=1)
    assert fitted_rows and not set(fitted_rows) & test_rows
    assert {tuple(row) for row in table.features.to_numpy()[:20]} <= set(fitted_rows)


# -- the command -----------------------------------------------------------------------------


@pytest.fixture(scope="module")
def csv_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("evaluate")
    table = make_feature_table(labels(2), seed=0)
    write_table(with_info(table, split=["learn"] * 20 + ["test"] * 20), folder / "split.csv")
    write_table(make_feature_table(table_i_labels(), seed=0), folder / "learn.csv")
    write_table(make_feature_table(table_i_labels(), seed=1), folder / "test.csv")
    other = make_feature_table(table_i_labels(), seed=1)
    other = FeatureTable.from_arrays(
        other.features.rename(columns={"visu_0": "width"}),
        modalities=other.modalities,
        nouns=other.nouns,
        poles=other.poles,
    )
    write_table(other, folder / "other.csv")
    return folder


@pytest.mark.slow
def test_the_command_prints_the_table_and_writes_json(csv_files):
    out = csv_files / "results.json"
    result = runner.invoke(app, ["evaluate", str(csv_files / "split.csv"), "--json", str(out), "--seed", "1"])
    assert result.exit_code == 0, result.output
    assert "learn rows against test rows" in result.stdout and "SVM" in result.stdout
    data = json.loads(out.read_text())
    # Not a terminal: the table keeps its full width, a row's name and its cells on one line.
    row = [line for line in result.stdout.splitlines() if "co-learner s_comb (cross-validated w)" in line]
    assert len(row) == 1 and len(re.findall(r"\d\.\d\d", row[0])) == 2 + len(data["axes"]), result.stdout
    assert "extra trees" not in result.stdout  # not a default baseline: 'all' or 'forest' asks for it
    assert list(data["models"]) == [spec.name for spec in default_models()]
    assert set(data) == {"settings", "nouns", "axes", "folds", "models", "chance"}
    assert data["settings"]["mode"] == "split" and data["settings"]["random_state"] == 1
    assert data["settings"]["relevance"] == CoLearner().relevance
    svm = data["models"]["SVM"]
    assert svm["nouns"]["mean"] > 0.5  # chance: 0.3
    assert set(svm["axes"]) == set(data["axes"]) and svm["axes_mean"]["mean"] > 0.7
    assert set(svm["nouns"]) == {"mean", "std", "pooled", "interval_95", "per_fold", "n_per_fold", "correct_per_fold"}
    assert svm["best_params_per_fold"][0]["noun"]["C"] in (0.1, 1.0, 10.0, 100.0)
    searched = data["models"]["co-learner s_comb (cross-validated w)"]
    weights = searched["best_params_per_fold"][0]
    assert set(weights) == {"w_an", "w_na", "agreement", "n_repeats"}
    assert weights["n_repeats"] == data["settings"]["inner_repeats"] == 5
    assert data["settings"]["weight_rule"] == "best" and data["settings"]["inner_cv"] == 5
    assert searched["weight_agreement"]["value"] == weights["agreement"]  # one fold: the split
    assert "how many of 5 inner repeats alone chose the same" in " ".join(result.stderr.split())


@pytest.mark.slow
def test_the_command_with_a_test_file(csv_files, monkeypatch):
    monkeypatch.setattr("coconcepts.evaluation.default_models", fast_models)
    result = runner.invoke(app, ["evaluate", str(csv_files / "learn.csv"), "--test", str(csv_files / "test.csv")])
    assert result.exit_code == 0, result.output
    assert "test table" in result.stdout


@pytest.mark.slow
def test_the_inner_repeats_and_the_weight_rule_reach_the_search_and_the_json(csv_files, tmp_path, monkeypatch):
    monkeypatch.setattr("coconcepts.evaluation.default_models", fast_models)
    out = tmp_path / "search.json"
    result = runner.invoke(
        app,
        ["evaluate", str(csv_files / "learn.csv"), "--test", str(csv_files / "test.csv"), "--baselines", "none",
         "--inner-repeats", "2", "--weight-rule", "best", "--json", str(out)],
    )
    assert result.exit_code == 0, result.output
    data = json.loads(out.read_text())
    assert (data["settings"]["inner_repeats"], data["settings"]["weight_rule"]) == (2, "best")
    (weights,) = data["models"]["co-learner s_comb (cross-validated w)"]["best_params_per_fold"]
    assert weights["n_repeats"] == 2 and weights["agreement"] in (0.0, 0.5, 1.0)
    assert f"{round(2 * weights['agreement'])}/2" in result.stderr


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        (["--w-an", "1.5"], "w_an must be in [0, 1]"),
        (["--w-na", "-0.1"], "w_na must be in [0, 1]"),
        (["--folds", "3", "--group-by", "colour"], "no column 'colour'"),
        (["--folds", "21"], "more than the 20 groups"),
        (["--folds", "many"], "number of folds"),
        (["--test", "{folder}/other.csv"], "lacks 1 feature"),
        (["--test", "{folder}/test.csv", "--folds", "2"], "not both"),
        (["--test", "{folder}/missing.csv"], "no such file"),
        (["--jobs", "0"], "must not be 0"),
        (["--relevance", "tarot"], "--relevance must be one of"),
        (["--weight-rule", "median"], "--weight-rule must be one of best, one-se"),
        (["--inner-repeats", "0"], "--inner-repeats must be at least 1"),
    ],
)
def test_bad_arguments_are_clean_errors(csv_files, arguments, message):
    arguments = [a.format(folder=csv_files) for a in arguments]
    result = runner.invoke(app, ["evaluate", str(csv_files / "learn.csv"), *arguments])
    assert result.exit_code == 1, result.output
    assert message in " ".join(result.stderr.split())
    assert "Traceback" not in result.output


@pytest.mark.slow
def test_two_folds_of_the_paper_set_leave_a_rare_noun_for_the_inner_folds():
    """Half of Table I's set holds two boxes: the inner CV of the weights must still run.

    The weights' row alone, as ``evaluate`` makes it by default (5 inner folds of 5 repeats): the
    other rows add nothing here (0.8 of 5.2 CPU-s; the baselines' inner folds on a small class:
    tests/evaluation/test_baselines.py, ``cv_splits``)."""
    from coconcepts.evaluation.weight_search import CoLearnerCV

    table = make_feature_table(table_i_labels(), seed=0)
    searched = [spec for spec in default_models() if spec.name == "co-learner s_comb (cross-validated w)"]
    result = evaluate_table(table, folds=2, models=searched, random_state=0).to_dict(times=False)
    assert list(result["models"]) == ["co-learner s_comb (cross-validated w)"]
    assert result["models"]["co-learner s_comb (cross-validated w)"]["nouns"]["mean"] > 0.25  # four nouns: chance
    nouns = np.array(["box", "ball", "ball", "ball"])
    splits = CoLearnerCV(cv=5)._splits(nouns, np.array(["a", "b", "c", "d"]), 0)
    assert all(
        set(np.array(["a", "b", "c", "d"])[test]).isdisjoint(np.array(["a", "b", "c", "d"])[learn])
        for learn, test in splits
    )


def test_more_folds_than_objects_per_noun_still_stratifies_and_never_splits_an_object():
    """CY101 has 5 objects per noun and wants 10 folds, which StratifiedGroupKFold refuses."""
    from coconcepts.evaluation.folds import grouped_folds

    table = make_feature_table(table_i_labels(), seed=0)  # 4 boxes, 4 cups: fewer than 6 folds
    folds = grouped_folds(table, 6, random_state=0)
    assert len(folds) == 6
    tested = [obj for fold in folds for obj in fold.test.objects]
    assert sorted(tested) == sorted(table.objects)
    for fold in folds:
        assert set(fold.learn.objects).isdisjoint(fold.test.objects)
        # Stratified as far as the folds allow: no fold tests two boxes while another has none.
        assert (fold.test.nouns == "box").sum() <= 1
