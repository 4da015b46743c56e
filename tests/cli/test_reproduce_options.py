"""``coconcepts reproduce``'s options reach the pipeline: five worlds by default on the simulated
world (issue 25: Figs. 5a and 5b over five seeds in the report), none with ``--data``."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from coconcepts.cli import app
from coconcepts.experiments import pipeline


@pytest.fixture()
def called(monkeypatch):
    """The keyword arguments ``reproduce`` ran the pipeline with (the pipeline itself not run)."""
    seen: dict = {}

    def fake(out, **kwargs):
        seen.update(kwargs)
        raise SystemExit(0)

    monkeypatch.setattr(pipeline, "reproduce", fake)
    return seen


@pytest.mark.parametrize("argv, worlds", [([], pipeline.MAIN_JOB_WORLDS), (["--seeds", "1"], 1), (["--seeds", "3"], 3)])
def test_the_main_job_spreads_over_five_worlds_unless_told(called, tmp_path, argv, worlds):
    result = CliRunner().invoke(app, ["reproduce", "--out", str(tmp_path / "r"), *argv])
    assert result.exit_code == 0, result.output
    assert called["n_seeds"] == worlds
    assert pipeline.MAIN_JOB_WORLDS == 5


def test_the_seed_reaches_the_pipeline(called, tmp_path):
    # The suite's runs of the command are at the default seed (tests/conftest.py's `reproduced`).
    result = CliRunner().invoke(app, ["reproduce", "--out", str(tmp_path / "r"), "--seed", "3"])
    assert result.exit_code == 0, result.output
    assert called["seed"] == 3


def test_seeds_with_a_table_is_refused(tmp_path):
    refused = CliRunner().invoke(app, ["reproduce", "--data", str(tmp_path / "t.csv"), "--seeds", "2"])
    assert refused.exit_code == 1 and "--seeds applies to the simulated world only" in refused.output


@pytest.mark.parametrize("argv, makeup", [([], None), (["--test-objects", "varied"], "varied"),
                                          (["--test-objects", "as_learning"], "as_learning")])
def test_the_test_objects_reach_the_pipeline(called, tmp_path, argv, makeup):
    result = CliRunner().invoke(app, ["reproduce", "--out", str(tmp_path / "r"), *argv])
    assert result.exit_code == 0, result.output
    assert called["test_objects"] == makeup  # None: the sensor set's own


def test_unknown_test_objects_are_refused_before_any_work(called, tmp_path):
    refused = CliRunner().invoke(app, ["reproduce", "--out", str(tmp_path / "r"), "--test-objects", "same"])
    assert refused.exit_code == 1 and not called
    assert "--test-objects must be varied or as_learning, not 'same'" in refused.output
    assert not (tmp_path / "r").exists()
    refused = CliRunner().invoke(app, ["reproduce", "--data", str(tmp_path / "t.csv"), "--test-objects", "varied"])
    assert refused.exit_code == 1 and "--test-objects applies to the simulated world only" in refused.output
