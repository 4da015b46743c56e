"""``coconcepts split``: one table in, its learning and test parts out, by object."""

from __future__ import annotations

import pandas as pd
import pytest
from typer.testing import CliRunner

from coconcepts import read_table
from coconcepts.cli import app
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.data.table_io import write_table

runner = CliRunner()


def run(*args):
    return runner.invoke(app, [str(a) for a in args], env={"COLUMNS": "200"})


def _table_with_trials(path):
    """The toy table of Table I's 20 objects, each object twice (two trials)."""
    frame = make_feature_table(table_i_labels(), seed=0).to_frame()
    trials = pd.concat([frame.assign(trial=1), frame.assign(trial=2)], ignore_index=True)
    trials.insert(1, "trial", trials.pop("trial"))
    trials.to_csv(path, index=False)


def test_a_split_column_is_cut_along(tmp_path):
    frame = make_feature_table(table_i_labels(), seed=0).to_frame()
    frame.insert(2, "split", ["test" if i % 4 == 0 else "learn" for i in range(len(frame))])
    frame.to_csv(tmp_path / "features.csv", index=False)
    result = run("split", tmp_path / "features.csv", "--learn", tmp_path / "l.csv", "--test", tmp_path / "t.csv")
    assert result.exit_code == 0, result.output
    assert "wrote 15 objects to" in result.output and "the table's own split column" in result.output
    learn, test = read_table(tmp_path / "l.csv"), read_table(tmp_path / "t.csv")
    assert list(test.objects) == list(frame.object[frame.split == "test"])
    assert list(learn.objects) == list(frame.object[frame.split == "learn"])
    assert learn.features.equals(make_feature_table(table_i_labels(), seed=0).subset(frame.split == "learn").features)


def test_without_a_split_column_each_nouns_objects_are_drawn_and_trials_stay_together(tmp_path):
    _table_with_trials(tmp_path / "trials.csv")
    args = ("split", tmp_path / "trials.csv", "--learn", tmp_path / "l.csv", "--test", tmp_path / "t.csv")
    assert run(*args, "--test-size", "0.5", "--seed", "3").exit_code == 0
    learn, test = read_table(tmp_path / "l.csv"), read_table(tmp_path / "t.csv")
    assert set(learn.objects).isdisjoint(test.objects)
    assert len(learn) + len(test) == 40 and test.objects.nunique() == 10
    assert (test.objects.value_counts() == 2).all()
    # Half of each noun's objects (Table I: 4 boxes, 4 cups, 6 cylinders, 6 balls).
    per_noun = test.nouns.groupby(test.objects).first().value_counts().to_dict()
    assert per_noun == {"cylinder": 3, "ball": 3, "box": 2, "cup": 2}
    first = (tmp_path / "t.csv").read_bytes()
    assert run(*args, "--test-size", "0.5", "--seed", "3").exit_code == 0
    assert (tmp_path / "t.csv").read_bytes() == first


def test_the_two_parts_may_not_be_one_file(tmp_path):
    write_table(make_feature_table(table_i_labels(), seed=0), tmp_path / "features.csv")
    result = run("split", tmp_path / "features.csv", "--learn", tmp_path / "a.csv", "--test", tmp_path / "a.csv")
    assert result.exit_code == 1 and "name the same file" in result.output
    assert not (tmp_path / "a.csv").exists()


def _table_with_split_column(path):
    frame = make_feature_table(table_i_labels(), seed=0).to_frame()
    frame.insert(2, "split", ["test" if i % 3 == 0 else "learn" for i in range(len(frame))])
    frame.to_csv(path, index=False)
    return frame


def test_drawing_anew_drops_the_table_s_own_split_column_and_says_so(tmp_path):
    _table_with_split_column(tmp_path / "features.csv")
    args = ("split", tmp_path / "features.csv", "--learn", tmp_path / "l.csv", "--test", tmp_path / "t.csv")
    result = run(*args, "--test-size", "0.5")
    assert result.exit_code == 0, result.output
    assert "the table's own split column was dropped" in result.output
    learn = read_table(tmp_path / "l.csv")
    assert "split" not in pd.read_csv(tmp_path / "l.csv").columns
    # fit learns from every row of the learning part, not only the rows the old column marked.
    assert len(learn.learning_rows()) == len(learn) == 10


def test_a_split_column_with_a_noun_only_in_its_test_rows_is_refused(tmp_path):
    frame = make_feature_table(table_i_labels(), seed=0).to_frame()
    frame.insert(2, "split", ["test" if noun == "cup" or i % 4 == 0 else "learn" for i, noun in enumerate(frame.noun)])
    frame.to_csv(tmp_path / "features.csv", index=False)
    result = run("split", tmp_path / "features.csv", "--learn", tmp_path / "l.csv", "--test", tmp_path / "t.csv")
    assert result.exit_code == 1
    assert "the noun 'cup' has no learning example" in result.output
    assert not (tmp_path / "l.csv").exists() and not (tmp_path / "t.csv").exists()


@pytest.mark.parametrize("option", ["--learn", "--test"])
def test_a_part_may_not_be_the_table_split(tmp_path, option):
    table = tmp_path / "features.csv"
    write_table(make_feature_table(table_i_labels(), seed=0), table)
    before = table.read_bytes()
    other = "--test" if option == "--learn" else "--learn"
    result = run("split", table, option, tmp_path / "." / "features.csv", other, tmp_path / "other.csv")
    assert result.exit_code == 1
    assert f"{option} names the table to split" in result.output
    assert table.read_bytes() == before and not (tmp_path / "other.csv").exists()


def test_a_hard_link_of_the_table_is_the_table(tmp_path):
    table = tmp_path / "features.csv"
    write_table(make_feature_table(table_i_labels(), seed=0), table)
    (tmp_path / "link.csv").hardlink_to(table)
    result = run("split", table, "--learn", tmp_path / "l.csv", "--test", tmp_path / "link.csv")
    assert result.exit_code == 1 and "--test names the table to split" in result.output
    assert not (tmp_path / "l.csv").exists()


@pytest.mark.parametrize("size", ["0.01", "1e-300"])
def test_a_test_size_that_draws_no_object_is_refused(tmp_path, size):
    write_table(make_feature_table(table_i_labels(), seed=0), tmp_path / "features.csv")
    result = run("split", tmp_path / "features.csv", "--learn", tmp_path / "l.csv", "--test", tmp_path / "t.csv",
                 "--test-size", size)
    assert result.exit_code == 1
    assert f"a test size of {float(size):g} draws no object of the 20 for the test part" in result.output
    assert not (tmp_path / "l.csv").exists() and not (tmp_path / "t.csv").exists()


def test_one_object_per_noun_leaves_nothing_to_test_and_is_refused(tmp_path):
    frame = make_feature_table(table_i_labels(), seed=0).to_frame().groupby("noun").head(1)
    frame.to_csv(tmp_path / "features.csv", index=False)
    result = run("split", tmp_path / "features.csv", "--learn", tmp_path / "l.csv", "--test", tmp_path / "t.csv")
    assert result.exit_code == 1
    assert "every noun has one object only" in result.output
    assert not (tmp_path / "l.csv").exists() and not (tmp_path / "t.csv").exists()
