"""The paper's experiment on a feature table: the split, the folds, the report, the command."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from coconcepts.cli import app
from coconcepts.data.synthetic import make_feature_table
from coconcepts.data.table import FeatureTable
from coconcepts.data.table_io import write_table
from coconcepts.errors import ParameterError
from coconcepts.experiments.real_data import reproduce_table, split_by_object

pytestmark = pytest.mark.slow  # its module fixtures run Sect. III on tables (seconds)

CY101 = Path(__file__).resolve().parents[3] / "shared" / "data" / "cy101"
WEIGHTS = [0.0, 0.2, 0.5, 1.0]  # what --sweep-points 3 gives


def _labels(n_per_noun: int = 6, seed: int = 0) -> pd.DataFrame:
    """Four nouns, two axes; every noun has both poles of both, some poles unknown."""
    rng = np.random.default_rng(seed)
    rows = {}
    for noun in ("box", "cup", "ball", "can"):
        for k in range(n_per_noun):
            hard = "hard" if (k % 3 != 0) == (noun != "ball") else "soft"
            tall = ["tall", "short"][k % 2] if rng.random() > 0.2 else None
            rows[f"{noun}_{k}"] = {"noun": noun, "hard-soft": hard, "tall-short": tall}
    return pd.DataFrame.from_dict(rows, orient="index")


@pytest.fixture(scope="module")
def table() -> FeatureTable:
    return make_feature_table(_labels(), seed=0)


def test_split_is_by_object_stratified_and_seeded(table):
    learn, test = split_by_object(table, 0.5, seed=1)
    assert set(learn.objects).isdisjoint(test.objects)
    assert test.nouns.value_counts().to_dict() == {"box": 3, "cup": 3, "ball": 3, "can": 3}
    again, _ = split_by_object(table, 0.5, seed=1)
    assert list(again.objects) == list(learn.objects)
    other, _ = split_by_object(table, 0.5, seed=2)
    assert list(other.objects) != list(learn.objects)


def test_odd_counts_reach_the_asked_share_and_keep_a_learning_object():
    labels = _labels(n_per_noun=5)
    _, test = split_by_object(make_feature_table(labels, seed=0), 0.5, seed=0)
    assert len(test) == 10  # round(0.5 * 20), nouns giving 2 or 3 of their 5
    assert set(test.nouns.value_counts()) <= {2, 3}
    small = split_by_object(make_feature_table(labels, seed=0), 0.99, seed=0)[0]
    assert small.nouns.value_counts().min() == 1
    with pytest.raises(ParameterError, match="strictly between 0 and 1"):
        split_by_object(make_feature_table(labels, seed=0), 1.0)


def test_trials_of_an_object_stay_together():
    trials = FeatureTable.from_arrays(
        pd.DataFrame({"x": np.arange(8.0)}, index=[f"r{i}" for i in range(8)]),
        objects=["a", "a", "b", "b", "c", "c", "d", "d"],
        nouns=["box", "box", "box", "box", "cup", "cup", "cup", "cup"],
        poles=pd.DataFrame({"hard-soft": ["hard"] * 8}),
    )
    learn, test = split_by_object(trials, 0.5, seed=0)
    assert sorted(test.objects.value_counts()) == [2, 2] and set(learn.objects).isdisjoint(test.objects)


@pytest.fixture(scope="module")
def run(table, tmp_path_factory):
    out = tmp_path_factory.mktemp("table_report")
    return reproduce_table(table, out, n_folds=2, table_v_folds=2, weights=WEIGHTS, n_corruption_seeds=3), out


def test_results_have_the_simulated_run_s_keys_and_folds(run):
    results, out = run
    for key in ("settings", "table_v", "test_accuracy", "fig_5a", "fig_5b", "table_viii", "tables_iii_iv"):
        assert key in results
    assert results["settings"]["weights"] == WEIGHTS
    folds = results["folds"]
    assert folds["n_folds"] == 2 and len(folds["fig_5a"]["mean"]) == len(WEIGHTS)
    assert set(folds["test_accuracy"]) == {"s_perc", "s_comb", "svm"}
    tested = [obj for fold in folds["folds"] for obj in fold["test_objects"]]
    assert sorted(tested) == sorted(set(tested))  # every object tested in one fold only
    assert results["table_v"]["cv"]["n_folds"] == 2
    saved = json.loads((out / "results.json").read_text())
    assert saved["folds"]["n_folds"] == 2
    split = pd.read_csv(out / "split.csv")
    assert set(split["part"]) == {"learn", "test"} and len(split) == 24


def test_report_reads_fig_5a_against_the_paper_first(run):
    _, out = run
    report = (out / "report.md").read_text()
    assert report.index("**At a glance.**") < report.index("## Fig. 5a") < report.index("## Table V")
    assert "ours, 2 folds (mean ± std)" in report
    for heading in ("Tables III and IV", "Table VI", "Table VII", "Table VIII", "Read this first"):
        assert f"## {heading}" in report
    assert "most frequent in the data" in report
    assert (out / "fig5a.png").read_bytes()[:4] == b"\x89PNG" and (out / "model.json").exists()


@pytest.mark.slow
@pytest.mark.xdist_group("loky_pool")  # one pool of two processes for every n_jobs=2 test (tests/conftest.py)
def test_the_command_runs_on_a_table_and_refuses_mixed_options(table, run, tmp_path):
    path = tmp_path / "table.csv"
    write_table(table, path)
    runner = CliRunner()
    common = ["--sweep-points", "3", "--corruption-seeds", "3", "--jobs", "2", "--folds", "2"]
    result = runner.invoke(app, ["reproduce", "--data", str(path), "--out", str(tmp_path / "r"), *common])
    assert result.exit_code == 0, result.output
    # The same seed gives the same numbers, whatever the workers (the fixture ran with one).
    again = json.loads((tmp_path / "r" / "results.json").read_text())
    first, _ = run
    assert again["fig_5a"] == json.loads(json.dumps(first["fig_5a"]))
    assert again["folds"]["fig_5a"] == json.loads(json.dumps(first["folds"]["fig_5a"]))
    mixed = runner.invoke(app, ["reproduce", "--data", str(path), "--sensors", "kinect", "--out", str(tmp_path / "x")])
    assert mixed.exit_code == 1 and "--sensors applies to the simulated world only" in mixed.output
    alone = runner.invoke(app, ["reproduce", "--test-size", "0.3", "--out", str(tmp_path / "y")])
    assert alone.exit_code == 1 and "--test-size applies to --data only" in alone.output
    bad = runner.invoke(app, ["reproduce", "--data", str(path), "--test-size", "1.5", "--out", str(tmp_path / "z")])
    assert bad.exit_code == 1 and "strictly between 0 and 1" in bad.output


@pytest.mark.slow
@pytest.mark.skipif(not (CY101 / "cy101_trials.csv").exists(), reason=f"CY101 is not at {CY101} (docs/cy101.md)")
def test_cy101_splits_fifty_fifty_two_or_three_per_noun():
    from coconcepts.data.cy101 import load_cy101

    learn, test = split_by_object(load_cy101(CY101), 0.5, seed=0)
    assert len(learn) == len(test) == 50
    assert set(test.nouns.value_counts()) == {2, 3} and test.nouns.nunique() == 20
