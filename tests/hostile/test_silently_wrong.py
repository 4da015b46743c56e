"""Tables that used to give silently wrong results: each is refused, or accepted with a word."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from coconcepts import CoLearner
from coconcepts.data.recordings import write_recording
from coconcepts.errors import DataError

#: An evaluate small enough for a warning of the table's: no baseline, one inner repeat.
QUICK_EVALUATE = ("--baselines", "none", "--inner-repeats", "1")

def test_fit_refuses_a_split_column_without_learn_rows(tmp_path, h, tree, learn_csv):
    frame = pd.read_csv(learn_csv)
    frame.insert(2, "split", "test")
    frame.to_csv(learn_csv, index=False)
    model = h.earlier(tmp_path / "model.json")
    snapshot = tree()
    line = h.error_line(h.invoke("fit", learn_csv, "-o", model))
    assert "learn.csv, column 'split': its split column marks no row 'learn'" in line
    snapshot.assert_unchanged()
    assert model.read_text() == h.EARLIER


@pytest.mark.parametrize("value", ["1e308", "-1e308", "1e101"])
def test_fit_refuses_a_finite_but_huge_value(tmp_path, h, tree, learn_csv, value):
    frame = pd.read_csv(learn_csv, dtype=str)
    frame.loc[3, "haptic:hapt_1"] = value
    frame.to_csv(learn_csv, index=False)
    model = h.earlier(tmp_path / "model.json")
    snapshot = tree()
    line = h.error_line(h.invoke("fit", learn_csv, "-o", model))
    assert f"learn.csv, line 5, column 'haptic:hapt_1': feature value '{value}' is beyond ±1e+100" in line
    snapshot.assert_unchanged()


def test_predict_refuses_a_whole_column_of_huge_values(tmp_path, h, tree, learn_csv, model_json):
    frame = pd.read_csv(learn_csv)
    frame["visual:visu_0"] = 1e308
    test = tmp_path / "test.csv"
    frame.to_csv(test, index=False)
    out = h.earlier(tmp_path / "predictions.csv")
    snapshot = tree()
    line = h.error_line(h.invoke("predict", model_json, test, "-o", out))
    assert "test.csv, line 2, column 'visual:visu_0': feature value '1e+308' is beyond ±1e+100" in line
    snapshot.assert_unchanged()


def test_colearner_refuses_huge_values_in_arrays():
    X = np.array([[0.0], [0.1], [1e308], [1.1]])
    with pytest.raises(DataError, match=r"feature 'x0' of object 2 is beyond ±1e\+100"):
        CoLearner().fit(X, ["box", "box", "cup", "cup"], pd.DataFrame(index=range(4)))


@pytest.mark.parametrize("reading", [1e308, -1e308, 1e150])
def test_extract_skips_a_touch_stream_too_large_and_writes_a_table_fit_reads(tmp_path, h, recordings, reading):
    folder = recordings / "cup_01"
    tactile = pd.read_csv(folder / "tactile.csv")
    tactile.loc[3, "index"] = reading
    tactile.to_csv(folder / "tactile.csv", index=False)
    out = tmp_path / "features.csv"
    result = h.invoke("extract", recordings, "-o", out, "--keep-going")
    assert result.exit_code == 0, result.output
    assert "cup_01/tactile.csv: gives a feature" in result.stderr
    assert "wrote 2 rows" in result.stdout and "skipped 1 of 3 folders" in result.stdout
    text = out.read_text()
    assert "inf" not in text and "e+1" not in text
    # What extract writes, fit reads (it refuses nothing extract let through).
    from coconcepts.data.table_io import read_table

    assert len(read_table(out)) == 2


def test_a_single_noun_is_refused_by_fit_and_evaluate_alike(tmp_path, h, tree):
    labels = pd.DataFrame(
        {"noun": ["box"] * 4, "hard-soft": ["hard", "soft"] * 2}, index=[f"box_{k}" for k in range(4)]
    )
    table = h.write_labels(tmp_path / "one.csv", labels)
    model = h.earlier(tmp_path / "model.json")
    snapshot = tree()
    fitted = h.error_line(h.invoke("fit", table, "-o", model))
    evaluated = h.error_line(h.invoke("evaluate", table, "--jobs", "1"))
    message = "one.csv, column 'noun': holds one noun only ('box'); co-learning tells nouns apart"
    assert message in fitted and message in evaluated
    snapshot.assert_unchanged()


@pytest.mark.slow
def test_one_object_per_noun_gets_a_warning_from_fit_and_evaluate(tmp_path, h):
    labels = pd.DataFrame(
        {"noun": ["box", "ball", "cup", "cup", "cup", "cup"], "hard-soft": ["hard", "soft"] * 3},
        index=["box_1", "ball_1", "cup_1", "cup_2", "cup_3", "cup_4"],
    )
    table = h.write_labels(tmp_path / "thin.csv", labels)
    fitted = h.invoke("fit", table, "-o", tmp_path / "model.json")
    assert fitted.exit_code == 0, fitted.output
    assert "warning: " in fitted.stderr and "the nouns 'box', 'ball' have one object only" in fitted.stderr
    evaluated = h.invoke("evaluate", table, "--jobs", "1", "--folds", "loo", *QUICK_EVALUATE)
    assert evaluated.exit_code == 0, evaluated.output
    assert "the nouns 'box', 'ball' have one object only: the fold that tests such an object" in evaluated.stderr
    assert "Traceback" not in fitted.output + evaluated.output


def test_nouns_differing_in_case_are_refused_by_fit_and_evaluate_alike(tmp_path, h, tree, learn_csv):
    frame = pd.read_csv(learn_csv)
    frame.loc[3, "noun"] = frame.loc[3, "noun"].upper()
    frame.to_csv(learn_csv, index=False)
    model = h.earlier(tmp_path / "model.json")
    snapshot = tree()
    fitted = h.error_line(h.invoke("fit", learn_csv, "-o", model))
    evaluated = h.error_line(h.invoke("evaluate", learn_csv, "--jobs", "1"))
    message = "learn.csv, line 5, column 'noun': the noun 'BALL' differs from 'ball' (line 4) in case only"
    assert message in fitted and message in evaluated
    snapshot.assert_unchanged()
    with pytest.raises(DataError, match="differ in case only"):
        CoLearner().fit(np.arange(4.0)[:, None], ["ball", "box", "Ball", "box"], pd.DataFrame(index=range(4)))


@pytest.mark.slow
def test_a_category_of_constant_features_gets_a_warning_from_fit_and_evaluate(tmp_path, h, learn_csv):
    frame = pd.read_csv(learn_csv)
    features = [c for c in frame.columns if ":" in c and not c.startswith("axis:")]
    cups = frame.index[frame["noun"] == "cup"]
    frame.loc[cups, features] = frame.loc[cups[0], features].to_numpy()
    frame.to_csv(learn_csv, index=False)
    fitted = h.invoke("fit", learn_csv, "-o", tmp_path / "model.json")
    assert fitted.exit_code == 0, fitted.output
    message = "every feature is the same in the 2 rows of the noun 'cup' (duplicated rows?)"
    assert message in fitted.stderr
    evaluated = h.invoke("evaluate", learn_csv, "--jobs", "1", "--folds", "loo", *QUICK_EVALUATE)
    assert evaluated.exit_code == 0, evaluated.output
    assert message in evaluated.stderr


def test_extract_of_a_batch_writes_no_inf(tmp_path, h, recordings):
    # A cloud of coordinates far too large: that folder is skipped, named, never written as inf.
    recording = h.make_recording("box_01", 0, noun="box")
    huge = recording.__class__(**{**recording.__dict__, "cloud": recording.cloud * 1e200})
    write_recording(recordings / "box_01", huge)
    out = tmp_path / "features.csv"
    result = h.invoke("extract", recordings, "-o", out)
    line = h.error_line(result)
    assert "1 of 3 recordings folders were damaged" in line
    assert "box_01/cloud.npy: point 0 lies beyond 1e+09 m of the robot" in result.stderr
    assert "inf" not in out.read_text()


def test_a_model_holding_a_non_finite_number_is_never_written(tmp_path, h):
    from coconcepts.data.model_file import write_model_file
    from coconcepts.errors import ModelFileError

    model = h.earlier(tmp_path / "model.json")
    with pytest.raises(ModelFileError, match=r"model\.json: the model holds a number that is not finite"):
        write_model_file(model, {"kind": "CoLearner", "center": [float("inf")]})
    assert model.read_text() == h.EARLIER
