"""The named baselines: each learns, predicts with its own decision, and is chosen by inner CV."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.errors import ParameterError
from coconcepts.evaluation.baseline_set import BASELINES, DEFAULT_BASELINES, make_baseline, resolve_baselines


@pytest.fixture(scope="module")
def tables():
    return make_feature_table(table_i_labels(), seed=0), make_feature_table(table_i_labels(), seed=1)


@pytest.mark.slow
@pytest.mark.parametrize("key", list(BASELINES))
def test_every_baseline_learns_the_easy_table(key, tables):
    learn, test = tables
    model = make_baseline(key, random_state=0)
    if key == "forest":
        # 30 trees of its 300: the same grid and inner CV, a tenth of the work (the easy table
        # needs no more); its 300 are the ones of docs/beyond_the_paper.md's CY101 run.
        model.set_params(estimator=model.estimator.set_params(n_estimators=30))
    model.fit(learn.features, learn.nouns, learn.poles)
    predicted = model.predict(test.features)
    nouns = np.mean(predicted["noun"].to_numpy() == test.nouns.to_numpy())
    axes = [np.mean(predicted[a].to_numpy() == test.poles[a].to_numpy()) for a in test.poles]
    assert nouns >= 0.6 and np.mean(axes) >= 0.75, (key, nouns, axes)  # chance 0.3 and about 0.6
    noun_scores, adjective_scores = model.decision_scores(test.features)
    assert set(np.unique(noun_scores.to_numpy())) <= {0.0, 1.0}
    assert set(np.unique(adjective_scores.to_numpy())) <= {0.0, 1.0}
    assert (noun_scores.sum(axis=1) == 1).all()
    assert (noun_scores.idxmax(axis=1) == predicted["noun"]).all()
    confidences = model.predict_nouns(test.features)
    np.testing.assert_allclose(confidences.sum(axis=1), 1.0)
    for target, params in model.best_params_.items():
        grid = dict(model.param_grid or {})
        if key == "svm":
            grid = {"C": model.C_grid, "gamma": model.gamma_grid}
        assert all(value in grid[name] for name, value in params.items()), (target, params)


@pytest.mark.slow
def test_the_same_seed_gives_the_same_decisions(tables):
    learn, test = tables
    from sklearn.base import clone
    from sklearn.ensemble import ExtraTreesClassifier

    from coconcepts.evaluation.baselines import TunedBaseline

    trees = ExtraTreesClassifier(n_estimators=20)
    small = TunedBaseline(trees, param_grid={"max_features": [0.2, 0.5]}, random_state=4)
    runs = [clone(small).fit(learn.features, learn.nouns, learn.poles) for _ in "ab"]
    pd.testing.assert_frame_equal(runs[0].predict(test.features), runs[1].predict(test.features))


@pytest.mark.slow
def test_warnings_are_counted_not_shown(tables, recwarn):
    learn, _ = tables
    features = learn.features.copy()
    features["constant"] = 1.0  # NearestCentroid warns of a feature constant within every class
    model = make_baseline("nc", random_state=0).fit(features, learn.nouns, learn.poles)
    assert sum(model.warnings_.values()) > 0
    assert len(recwarn) == 0


def test_names_resolve_and_mistakes_are_named():
    assert [b.key for b in resolve_baselines("svm,lda")] == ["svm", "lda"]
    assert DEFAULT_BASELINES == tuple(key for key in BASELINES if key != "forest")
    with pytest.raises(ParameterError, match="unknown baseline 'tree'"):
        resolve_baselines("tree")
    with pytest.raises(ParameterError, match="twice"):
        resolve_baselines(["svm", "svm"])


def test_the_help_names_every_baseline():
    from coconcepts.cli.evaluate import BASELINE_KEYS

    assert BASELINE_KEYS.split(", ") == list(BASELINES)


def test_knn_answers_for_an_axis_known_for_fewer_objects_than_its_k_and_chooses_as_before_elsewhere():
    # An axis known for three objects: no inner folds, and the grid's first k (5) more than its
    # rows; scikit-learn would fit, then refuse to predict (found on a third of CY101's nouns).
    from sklearn.neighbors import KNeighborsClassifier

    from coconcepts.evaluation.baselines import TunedBaseline

    table = make_feature_table(table_i_labels(), seed=0)
    poles = table.poles.copy()
    axis = poles.columns[0]
    first, second = axis.split("-")
    kept = [*np.flatnonzero(poles[axis] == first)[:2], np.flatnonzero(poles[axis] == second)[0]]
    poles[axis] = [pole if k in kept else None for k, pole in enumerate(poles[axis])]
    knn = make_baseline("knn", random_state=0).fit(table.features, table.nouns, poles, groups=table.objects)
    assert knn.best_params_[axis]["n_neighbors"] <= 3
    assert len(knn.predict(table.features)) == len(table.features)
    # Where every k of the grid fits, the choices are the plain search's.
    plain = TunedBaseline(
        KNeighborsClassifier(), param_grid={"n_neighbors": [5, 1, 3, 7], "weights": ["uniform", "distance"]},
        random_state=0,
    ).fit(table.features, table.nouns, table.poles, groups=table.objects)
    capped = make_baseline("knn", random_state=0).fit(table.features, table.nouns, table.poles, groups=table.objects)
    assert capped.best_params_ == plain.best_params_
