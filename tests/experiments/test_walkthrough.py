"""The README's walk-through prints the main job's numbers, or says why it does not (issue 25, item 4).

``simulate`` -> ``extract`` -> ``split`` -> ``fit --seed S`` -> ``predict`` makes the features,
the model and the s_perc / s_comb accuracies of ``reproduce --seed S``; ``evaluate LEARN --test
TEST`` seeds its co-learner rows otherwise and says so itself.
"""

from __future__ import annotations

import json
import re
from types import SimpleNamespace

import pytest
from typer.testing import CliRunner

from coconcepts.cli import app
from coconcepts.cli.evaluate import seed_note
from coconcepts.experiments.report import _seed_rule

from .conftest import SEED

runner = CliRunner()
WIDE = {"COLUMNS": "200"}

def _invoke(*argv: str):
    result = runner.invoke(app, list(argv), env=WIDE)
    assert result.exit_code == 0, f"$ coconcepts {' '.join(argv)}\n{result.output}"
    return result


def _accuracy_row(output: str) -> list[float]:
    """The shares of ``predict``'s accuracy row: nouns, each axis, then the adjectives."""
    (row,) = [line for line in output.splitlines() if "test rows" in line]
    return [int(right) / int(total) for right, total in re.findall(r"\d+% \((\d+)/(\d+)\)", row)]


def _result(mode: str, models: tuple[str, ...]):
    return SimpleNamespace(settings={"mode": mode, "random_state": 4}, models=dict.fromkeys(models))


def test_evaluate_says_why_its_colearner_rows_are_not_predicts():
    note = seed_note(_result("test", ("co-learner s_perc", "SVM")))
    assert "--seed 4" in note and "fit --seed 4" in note and "reproduce --seed 4" in note and "SVM" in note
    assert "SVM" not in seed_note(_result("test", ("co-learner s_perc",)))
    assert seed_note(_result("split", ("co-learner s_perc",))) is not None
    # Under folds nothing else prints a comparable number; without a co-learner row, nothing to say.
    assert seed_note(_result("folds", ("co-learner s_perc",))) is None
    assert seed_note(_result("test", ("SVM",))) is None


def test_the_report_says_the_walkthroughs_seed_rule_only_when_it_holds():
    said = _seed_rule({"seed": 2, "model_seed": 2})
    assert "`fit --seed 2` and `predict` make this run's features and model" in said
    assert "another draw of RGNG's clusters" in said  # why evaluate's co-learner rows differ
    # A library call whose co-learner has a stream of its own: predict after fit --seed would differ.
    own = _seed_rule({"seed": 2, "model_seed": 77})
    assert "fit --seed" not in own and "a stream of its own (77)" in own


@pytest.mark.slow
@pytest.mark.xdist_group("small_reproduce")  # one worker runs the session's small run once
def test_the_walkthrough_prints_the_reports_numbers(reproduced, tmp_path, monkeypatch):
    """The README's commands as written, seed 3 (the README's is 0: the same rule, another world),
    beside the session's small run of ``reproduce --seed 3`` (tests/experiments/conftest.py)."""
    monkeypatch.chdir(tmp_path)
    results = json.loads((reproduced / "results.json").read_text())
    report = (reproduced / "report.md").read_text()
    assert f"`fit --seed {SEED}` and `predict` make this run's features" in report
    _invoke("simulate", "world/", "--seed", str(SEED))
    _invoke("extract", "world/", "-o", "features.csv")
    # One seed rule: the same world and features as the main job's, byte for byte.
    assert (tmp_path / "features.csv").read_bytes() == (reproduced / "features.csv").read_bytes()
    _invoke("split", "features.csv")
    _invoke("fit", "learn.csv", "-o", "model.json", "--seed", str(SEED))
    axes = results["settings"]["axes"]
    for flag, row in (([], "s_comb"), (["--perceptual"], "s_perc")):
        printed = _accuracy_row(_invoke("predict", "model.json", "test.csv", *flag).stdout)
        expected = results["test_accuracy"][row]
        assert printed[0] == pytest.approx(expected["nouns"]), row
        for axis, share in zip(axes, printed[1:-1], strict=True):
            assert share == pytest.approx(expected["adjectives"][axis]), (row, axis)
        assert printed[-1] == pytest.approx(expected["adjectives"]["overall"]), row
    evaluated = _invoke(
        "evaluate", "learn.csv", "--test", "test.csv", "--baselines", "svm", "--inner-repeats", "1", "--jobs", "1",
        "--seed", str(SEED),
    )
    said = " ".join(evaluated.stderr.split())
    assert "fit theirs with 3 itself" in said and "the SVM row is seeded as the report's SVM" in said
