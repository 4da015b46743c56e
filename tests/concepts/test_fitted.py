"""The model that answers only (``concepts/fitted.py``, issue 27): the estimator's answers, bit for bit,
its checks on loading, and no scikit-learn or scipy.stats on the answering path.

Equal to the last bit, not within a tolerance: the estimator and the fitted model call the same
functions (``prototype_answers``, ``colearner_answers``) on the same arrays in the same order, so
any difference would be a second implementation of the equations creeping in.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from numpy.testing import assert_array_equal

from coconcepts import ModelFileError
from coconcepts.concepts.colearner import CoLearner, load_model
from coconcepts.concepts.fitted import FittedCoLearner, FittedPrototypes, load_fitted
from coconcepts.concepts.prototype import PrototypeClassifier
from coconcepts.game.learned import model_text

#: The named settings, and the variants of no setting that change the answering path.
EXTRA = {
    "shrunk co-occurrence, priors, shrinkage": {
        "setting": "evidence", "cooccurrence_value": "shrunk", "priors": "empirical", "shrink_threshold": 0.5,
    },
    "rms": {"setting": "recommended", "distance": "rms"},
    # Each axis's own w_na (issue 26's axis-weights as its cross-validated row refits it).
    "axes' own w_na": {"setting": "recommended", "targets": {"hard-soft": {"w_na": 0.9}, "tall-short": {"w_na": 0.0}}},
}


def _fit(table, setting: str, **params) -> CoLearner:
    model = CoLearner.from_setting(setting, random_state=0, **params)
    return model.fit(table.features, table.nouns, table.poles, modalities=table.modalities)


@pytest.fixture(scope="module")
def models(paper_table, paper_model, recommended_model):
    fitted = {"paper": paper_model, "recommended": recommended_model}
    for setting in ("evidence", "mahalanobis", "targeted"):
        fitted[setting] = _fit(paper_table, setting)
    for name, params in EXTRA.items():
        fitted[name] = _fit(paper_table, **params)
    return fitted


SETTINGS = ["paper", "recommended", "evidence", "mahalanobis", "targeted", *EXTRA]


@pytest.mark.parametrize("setting", SETTINGS)
def test_the_fitted_model_answers_as_the_estimator_to_the_last_bit(models, paper_table, setting):
    estimator = models[setting]
    fitted = FittedCoLearner.from_dict(estimator.to_dict())
    X = paper_table.features
    noisy = X + np.random.default_rng(1).normal(0, 0.5, X.shape)  # away from the learning rows too
    for rows in (X, noisy):
        for combined in (True, False):
            for method in ("predict_nouns", "predict_adjectives"):
                mine = getattr(fitted, method)(rows, combined=combined)
                theirs = getattr(estimator, method)(rows, combined=combined)
                assert_array_equal(mine, theirs)
                assert list(mine.columns) == list(theirs.columns)
            assert fitted.predict(rows, combined=combined).equals(estimator.predict(rows, combined=combined))
        for mine, theirs in zip(fitted.perceptual_scores(rows), estimator.perceptual_scores(rows), strict=True):
            assert_array_equal(mine, theirs)
    assert_array_equal(fitted.cooccurrence_weights_, estimator.cooccurrence_weights_)
    for name, clf in estimator.axis_classifiers_.items():
        standardized = (X.to_numpy() - estimator.center_) / estimator.scale_
        assert_array_equal(fitted.axis_classifiers_[name].distances(standardized), clf.distances(standardized))


@pytest.mark.parametrize("setting", SETTINGS)
def test_its_state_writes_back_the_estimators_file(models, setting):
    estimator = models[setting]
    fitted = FittedCoLearner.from_dict(estimator.to_dict())
    # Key for key, in the same order: a lessons database knows its base by the digest of this text.
    assert model_text(fitted) == model_text(estimator)
    assert fitted.cooccurrence_evidence_.labels.equals(estimator.cooccurrence_evidence_.labels)


def test_load_fitted_reads_what_load_model_reads(recommended_model, tmp_path):
    path = tmp_path / "model.json"
    recommended_model.save(path)
    fitted, estimator = load_fitted(path), load_model(path)
    assert isinstance(fitted, FittedCoLearner)
    assert isinstance(fitted.noun_classifier_, FittedPrototypes)
    assert_array_equal(fitted.noun_classifier_.relevance_, estimator.noun_classifier_.relevance_)
    learner = fitted.learner()
    assert isinstance(learner, CoLearner)
    assert learner.get_params() == estimator.get_params()


def test_the_fitted_model_is_public():
    import coconcepts

    assert coconcepts.load_fitted is load_fitted
    assert coconcepts.FittedCoLearner is FittedCoLearner


def test_the_defaults_are_the_estimators():
    assert FittedPrototypes.DEFAULTS == PrototypeClassifier().get_params()
    assert FittedCoLearner.DEFAULTS == CoLearner().get_params()
    assert FittedPrototypes._parameter_constraints is PrototypeClassifier._parameter_constraints
    assert FittedCoLearner._parameter_constraints is CoLearner._parameter_constraints


@pytest.mark.parametrize(
    ("change", "words"),
    [
        (lambda data: data["params"].__setitem__("w_an", 2), "The 'w_an' parameter of CoLearner"),
        (lambda data: data["params"].__setitem__("spooky", 1), "unexpected keyword argument 'spooky'"),
        (lambda data: data["noun_classifier"]["params"].__setitem__("distance", "far"), "'distance' parameter"),
        (lambda data: data["noun_classifier"].__setitem__("scale", [1e-320] * len(data["noun_classifier"]["scale"])),
         "scale"),
    ],
)
def test_a_damaged_file_is_one_clear_line_for_both_readers(recommended_model, tmp_path, change, words):
    path = tmp_path / "model.json"
    recommended_model.save(path)
    data = json.loads(path.read_text())
    change(data)
    path.write_text(json.dumps(data))
    with pytest.raises(ModelFileError, match=str(path)) as fitted_error:
        load_fitted(path)
    with pytest.raises(ModelFileError) as estimator_error:
        load_model(path)
    assert "\n" not in str(fitted_error.value)
    assert words in str(fitted_error.value)
    assert str(fitted_error.value) == str(estimator_error.value)  # the same check, in the same words


@pytest.mark.slow  # seconds: processes of their own
def test_the_answering_commands_import_no_scikit_learn_and_no_scipy_stats(paper_table, recommended_model, models,
                                                                         tmp_path):
    """One process runs ``guess``, ``show`` and ``predict`` as the command line does, for three settings,
    then opens ``serve``'s classroom and asks for its first page and a guess."""
    from coconcepts.data.table_io import write_table

    table = tmp_path / "objects.csv"
    write_table(paper_table, table)
    commands = []
    for setting in ("recommended", "mahalanobis", "evidence"):
        path = tmp_path / f"{setting}.json"
        models[setting].save(path)
        commands += [
            ["guess", str(path), "hard", "round"],
            ["show", str(path)],
            ["predict", str(path), str(table)],
            ["predict", str(path), str(table), "--perceptual", "-o", str(tmp_path / "out.csv")],
        ]
    script = textwrap.dedent(
        f"""
        import sys
        from coconcepts.cli import app
        for command in {commands!r}:
            code = app(command, standalone_mode=False)
            assert not code, (command, code)
        from pathlib import Path
        from starlette.testclient import TestClient
        from coconcepts.cli.learn import open_classroom
        from coconcepts.web import create_app
        _, _, shelf, classroom = open_classroom(
            Path({str(tmp_path / "recommended.json")!r}), Path({str(table)!r}), None, None, None, True, None,
            need_objects=True,
        )
        client = TestClient(create_app(classroom, shelf), base_url="http://127.0.0.1")
        for page in ("/", "/guess?adjectives=hard+round"):
            assert client.get(page).status_code == 200, page
        heavy = sorted(m for m in sys.modules if m.split(".")[0] == "sklearn" or m.startswith("scipy.stats"))
        print("HEAVY", heavy)
        """
    )
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=False)
    assert done.returncode == 0, done.stderr
    assert "HEAVY []" in done.stdout, done.stdout.splitlines()[-1]
