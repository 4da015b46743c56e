"""The README's walk-through prints the main job's numbers, or says why it does not (issue 25, item 4).

``simulate`` -> ``extract`` -> ``split`` -> ``fit --seed S`` -> ``predict`` makes the features,
the model and the s_perc / s_comb accuracies of ``reproduce --seed S``; ``evaluate LEARN --test
TEST`` seeds its co-learner rows otherwise and says so itself. Here: what the commands say; that
their numbers agree is checked on the README's own run of them (``tests/test_readme.py``,
:func:`_the_walkthrough_prints_the_reports_numbers`), not on a second run of the pipeline.
"""

from __future__ import annotations

from types import SimpleNamespace

from coconcepts.cli.evaluate import seed_note
from coconcepts.experiments.report import _seed_rule


def _result(mode: str, models: tuple[str, ...]):
    return SimpleNamespace(settings={"mode": mode, "random_state": 4}, models=dict.fromkeys(models))


def test_evaluate_says_why_its_colearner_rows_are_not_predicts():
    note = seed_note(_result("test", ("co-learner s_perc", "SVM")))
    assert "--seed 4" in note and "fit --setting paper --seed 4" in note
    assert "reproduce --seed 4" in note and "SVM" in note
    assert "SVM" not in seed_note(_result("test", ("co-learner s_perc",)))
    assert seed_note(_result("split", ("co-learner s_perc",))) is not None
    # Under folds nothing else prints a comparable number; without a co-learner row, nothing to say.
    assert seed_note(_result("folds", ("co-learner s_perc",))) is None
    assert seed_note(_result("test", ("SVM",))) is None


def test_the_report_says_the_walkthroughs_seed_rule_only_when_it_holds():
    said = _seed_rule({"seed": 2, "model_seed": 2})
    assert "`fit --setting paper --seed 2` and `predict` make this run's features and model" in said
    assert "another draw of RGNG's clusters" in said  # why evaluate's co-learner rows differ
    # A library call whose co-learner has a stream of its own: predict after fit --seed would differ.
    own = _seed_rule({"seed": 2, "model_seed": 77})
    assert "fit --seed" not in own and "a stream of its own (77)" in own
