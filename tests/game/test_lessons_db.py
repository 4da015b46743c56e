"""The classroom's memory (issue 24): the lessons database, the model kept in step with it, undo,
refit, export, an old CSV read once, disagreements, and two processes killed while they teach."""

from __future__ import annotations

import os
import random
import signal
import sqlite3
import threading
import time

import numpy as np
import pandas as pd
import pytest

from coconcepts.concepts.colearner import CoLearner, load_model
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.data.table_io import read_table, write_table
from coconcepts.errors import DataError
from coconcepts.game.classroom import Classroom
from coconcepts.game.disagreement import contradictions, resolve
from coconcepts.game.learned import read_mark
from coconcepts.game.lessons import Lesson, lessons_frame, lessons_table
from coconcepts.game.lessons_csv import read_lessons_csv


@pytest.fixture()
def table(paper_table):
    return paper_table  # the session's Table I toy table (tests/conftest.py), not built again


@pytest.fixture(scope="module")
def others():
    return make_feature_table(table_i_labels(), seed=5)


@pytest.fixture()
def model(table):
    return CoLearner.from_setting("recommended", random_state=0).fit(
        table.features, table.nouns, table.poles, modalities=table.modalities
    )


@pytest.fixture()
def saved(model, tmp_path):
    path = tmp_path / "model.json"
    model.save(path)
    return path


def open_room(path, **options):
    return Classroom(load_model(path), lessons=path.with_name("model.lessons.sqlite"), save=path,
                     mark=read_mark(path), **options)


def lesson(others, row, noun=None, poles=None, teacher="ann"):
    return Lesson(row, others.features.loc[row], noun or others.nouns[row], poles or {}, teacher=teacher,
                  origin="play", game="describe")


def refit_on(table, kept):
    """A fresh fit on the learning table plus the lessons in force, as people's disagreements resolve them."""
    lessons = lessons_table(resolve([k.lesson for k in kept]), table.feature_names, table.modalities)
    poles = pd.concat([table.poles, lessons.poles], ignore_index=True).astype(object)
    return CoLearner.from_setting("recommended", random_state=0).fit(
        pd.concat([table.features, lessons.features]), [*table.nouns, *lessons.nouns],
        poles.where(poles.notna(), None), modalities=table.modalities,
    )


def same_answers(a, b, features) -> None:
    pd.testing.assert_frame_equal(a.predict_nouns(features), b.predict_nouns(features), atol=1e-12)
    pd.testing.assert_frame_equal(a.predict_adjectives(features), b.predict_adjectives(features), atol=1e-12)


def test_every_lesson_is_kept_with_who_when_and_where(saved, others):
    room = open_room(saved, teacher="ann")
    taught = room.teach(room.lesson("box_01", others.features.loc["box_01"], "cup", origin="page"))
    assert taught.number == 1 and taught.trial == 1
    (kept,) = room.kept()
    assert kept.lesson.teacher == "ann" and kept.lesson.origin == "page" and kept.lesson.time.endswith("+00:00")
    with sqlite3.connect(saved.with_name("model.lessons.sqlite")) as connection:
        assert connection.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
        assert connection.execute("SELECT teacher, origin, undone FROM lessons").fetchall() == [("ann", "page", None)]
    assert read_mark(saved)["revision"] == 1
    assert not list(saved.parent.glob("*.lock"))  # no lock file of our own


def test_a_new_database_opened_while_another_writer_makes_it_waits_for_it(saved, others):
    # Turning a new file to WAL takes a lock SQLite's busy timeout does not wait for: under
    # load, players teaching at once saw "database is locked" at once. Here another connection
    # holds the new, empty file's write lock (rollback mode, before WAL) for 0.3 s.
    path = saved.with_name("model.lessons.sqlite")
    other = sqlite3.connect(path, isolation_level=None, check_same_thread=False)
    other.execute("BEGIN IMMEDIATE")
    plain = sqlite3.connect(path, timeout=5)
    with pytest.raises(sqlite3.OperationalError, match="locked"):  # at once, despite its timeout
        plain.execute("PRAGMA journal_mode=WAL")
    plain.close()
    releaser = threading.Timer(0.3, lambda: (other.execute("ROLLBACK"), other.close()))
    releaser.start()
    try:
        room = open_room(saved)
        taught = room.teach(room.lesson("box_01", others.features.loc["box_01"], "cup", origin="page"))
    finally:
        releaser.join()
    assert taught.number == 1
    with sqlite3.connect(path) as connection:
        assert connection.execute("PRAGMA journal_mode").fetchone()[0] == "wal"


def test_a_lesson_whose_model_cannot_be_saved_is_kept_nowhere(saved, others, tmp_path):
    blocked = tmp_path / "gone" / "model.json"
    blocked.parent.write_text("a file where the model's folder was")
    room = Classroom(load_model(saved), lessons=tmp_path / "model.lessons.sqlite", save=blocked)
    before = room.model
    with pytest.raises(DataError, match="cannot save the model") as caught:
        room.teach(lesson(others, "box_01", "cup"))
    assert str(blocked) in str(caught.value) and "nothing of the change was kept" in str(caught.value)
    assert room.kept() == [] and room.model is before


def test_undo_rebuilds_the_model_as_a_refit_without_the_lesson(saved, table, others):
    room = open_room(saved)
    for row, noun in (("box_01", "cup"), ("ball_01", "sponge"), ("cup_01", "cup")):
        room.teach(lesson(others, row, noun, {"hard-soft": "soft"}))
    undone = room.undo(2)
    assert undone.lesson.noun == "sponge" and [k.id for k in room.kept(in_force=True)] == [1, 3]
    assert room.kept()[1].undone is not None  # still in the list
    fresh = refit_on(table, room.kept(in_force=True))
    same_answers(room.model, fresh, others.features)
    same_answers(load_model(saved), fresh, others.features)
    assert "sponge" not in room.model.vocabulary_.nouns
    with pytest.raises(DataError, match="undone already"):
        room.undo(2)
    with pytest.raises(DataError, match="no lesson 9"):
        room.undo(9)


def test_a_model_behind_or_ahead_of_its_lessons_is_rebuilt_on_start(saved, table, others, model):
    database = saved.with_name("model.lessons.sqlite")
    room = Classroom(model, lessons=database, save=None)  # --no-save: the model file stays behind
    room.teach(lesson(others, "box_01", "cup"))
    behind = open_room(saved)
    assert any("behind its lessons" in note for note in behind.notes)
    same_answers(load_model(saved), refit_on(table, behind.kept(in_force=True)), others.features)
    # Ahead: a process saved the model with lesson 2, then was killed before committing it.
    ahead = open_room(saved)
    ahead.teach(lesson(others, "ball_01", "box"))
    with sqlite3.connect(database) as connection:
        connection.execute("DELETE FROM lessons WHERE id = 2")
        connection.execute("UPDATE meta SET value = '1' WHERE key = 'revision'")
    again = open_room(saved)
    assert any("ahead of its lessons" in note for note in again.notes)
    same_answers(load_model(saved), refit_on(table, again.kept(in_force=True)), others.features)


def test_a_model_that_never_learned_the_lessons_is_refused_with_the_way_on(saved, table, others):
    room = open_room(saved)
    room.teach(lesson(others, "box_01", "cup"))
    CoLearner.from_setting("recommended", random_state=1).fit(  # fitted anew, another seed
        table.features, table.nouns, table.poles, modalities=table.modalities).save(saved)
    with pytest.raises(DataError, match="has not learned the 1 lessons in force") as caught:
        open_room(saved)
    assert "coconcepts lessons MODEL refit TABLE -o MODEL" in str(caught.value)


def test_refit_learns_the_lessons_onto_a_fit_of_the_learning_table(saved, table, others):
    room = open_room(saved)
    room.teach(lesson(others, "box_01", "cup", {"round-edgy": "round"}))
    room.refit(table)
    same_answers(load_model(saved), refit_on(table, room.kept(in_force=True)), others.features)
    assert open_room(saved).notes == []  # in step after the refit


def test_an_old_lessons_csv_is_read_once_and_never_written(saved, table, others, model):
    old = [lesson(others, "box_01", "cup"), lesson(others, "ball_01", "sponge")]
    frame = lessons_frame(old, model.feature_names_in_, model.modalities_)
    csv = saved.with_name("model.lessons.csv")
    frame.to_csv(csv, index=False)
    before = csv.read_bytes()
    # The model had learned them, as the earlier releases saved it after each lesson.
    Classroom(model).teach(old[0])
    room = open_room(saved, old_csv=csv)
    assert any("read the 2 lessons" in note for note in room.notes)
    assert [k.in_base for k in room.kept()] == [True, True] and [k.lesson.origin for k in room.kept()] == ["csv"] * 2
    room.teach(lesson(others, "cup_01", "cup"))
    assert csv.read_bytes() == before
    assert open_room(saved, old_csv=csv).notes == []  # once
    with pytest.raises(DataError, match="read from an old lessons CSV"):
        room.undo(1)
    room.undo(1, table=table)  # with its learning table, the base is fitted anew
    same_answers(load_model(saved), refit_on(table, room.kept(in_force=True)), others.features)


@pytest.mark.parametrize(
    ("damage", "says"),
    [
        (lambda text: text[: text.rindex(",")], "line 3"),  # cut mid-line
        (lambda text: text.rstrip("\n") + ",more\n", "one cell too many"),
        (lambda text: text.replace("object,", "extra,object,", 1), "where the header has"),
        (lambda text: "\n".join(line + ",x" for line in text.splitlines()), "no feature of the model"),
        (lambda text: text.replace("meta:source", "visual:sneaky", 1), "no feature of the model"),
        (lambda text: text.replace(",hard,", ",squishy,", 1), "not a pole"),
    ],
)
def test_a_damaged_old_csv_is_refused_naming_the_file(tmp_path, model, others, damage, says):
    frame = lessons_frame([lesson(others, "box_01", poles={"hard-soft": "hard"}),
                           lesson(others, "box_02", poles={"hard-soft": "hard"})], model.feature_names_in_,
                          model.modalities_)
    path = tmp_path / "old.csv"
    frame.to_csv(path, index=False)
    path.write_text(damage(path.read_text()))
    with pytest.raises(DataError, match=says) as caught:
        read_lessons_csv(path, model.feature_names_in_, model.modalities_)
    assert str(path) in str(caught.value)


def test_a_not_finite_feature_or_a_folder_is_refused(tmp_path, model, others):
    frame = lessons_frame([lesson(others, "box_01")], model.feature_names_in_, model.modalities_)
    frame.iloc[0, 4] = "nan"
    frame.to_csv(tmp_path / "nan.csv", index=False)
    with pytest.raises(DataError, match=r"nan\.csv"):
        read_lessons_csv(tmp_path / "nan.csv", model.feature_names_in_, model.modalities_)
    (tmp_path / "folder.sqlite").mkdir()
    with pytest.raises(DataError, match="is a folder"):
        Classroom(model, lessons=tmp_path / "folder.sqlite")
    (tmp_path / "junk.sqlite").write_text("not a database, just text " * 100)
    with pytest.raises(DataError, match="not a lessons database"):
        Classroom(model, lessons=tmp_path / "junk.sqlite")
    with sqlite3.connect(tmp_path / "other.sqlite") as connection:  # a database, of something else
        connection.execute("CREATE TABLE songs (title TEXT)")
    connection.close()
    with pytest.raises(DataError, match="has no 'meta' table"):
        Classroom(model, lessons=tmp_path / "other.sqlite")


def test_people_who_disagree_are_marked_and_a_tie_keeps_the_object_out_of_the_axis(saved, others):
    room = open_room(saved)
    shelf_label = {"noun": "box", "poles": {"hard-soft": "hard"}}
    room.teach(lesson(others, "box_01", "box", {"hard-soft": "hard"}, teacher="ann"), label=shelf_label)
    taught = room.teach(lesson(others, "box_01", "box", {"hard-soft": "soft"}, teacher="bob"), label=shelf_label)
    assert "ann (lesson 1) says hard" in taught.disagrees and "the table says hard" in taught.disagrees
    assert room.disputed() == {"box_01"}
    before = room.model.axis_classifiers_["hard-soft"].statistics_.counts.copy()
    assert [dict(ls.poles) for ls in resolve(room.lessons)] == [{}, {}]  # neither learned on hard-soft
    third = room.teach(lesson(others, "box_01", "box", {"hard-soft": "hard"}, teacher="cid"), label=shelf_label)
    assert [dict(ls.poles) for ls in resolve(room.lessons)] == [{"hard-soft": "hard"}] * 3
    after = room.model.axis_classifiers_["hard-soft"].statistics_.counts
    assert after.sum() == before.sum() + 3 and third.number == 3
    assert set(contradictions(room.kept())) == {1, 2, 3}  # still shown: people did disagree


def test_objects_people_disagree_about_are_asked_first(saved, others):
    from coconcepts.game.ask import rank_objects

    room = open_room(saved)
    last = rank_objects(room.model, others.features)[-1].object
    room.teach(lesson(others, last, poles={"hard-soft": "hard"}, teacher="ann"))
    room.teach(lesson(others, last, poles={"hard-soft": "soft"}, teacher="bob"))
    assert rank_objects(room.model, others.features, first=room.disputed())[0].object == last


# -- two processes teaching one model, killed at random moments ---------------------------------


def _teacher(path, others, rows, teacher, report) -> None:
    """A child process: teaches ``rows`` one after the other, saying "learned N" after each."""
    try:
        room = open_room(path, teacher=teacher)
        for row in rows:
            taught = room.teach(lesson(others, row, teacher=teacher))
            os.write(report, f"{taught.number}\n".encode())
    finally:
        os._exit(0)


@pytest.mark.slow
def test_two_processes_killed_fifty_times_lose_no_lesson_answered_learned(saved, table, others):
    if not hasattr(os, "fork"):
        pytest.skip("needs fork (POSIX)")
    rng = random.Random(0)
    learned: set[int] = set()
    read_end, write_end = os.pipe()
    os.set_blocking(read_end, False)
    rows = list(others.features.index)
    children: dict[int, float] = {}
    kills = 0

    def start(name: str) -> None:
        chosen = rng.sample(rows, 6)
        pid = os.fork()
        if pid == 0:
            os.close(read_end)
            _teacher(saved, others, chosen, name, write_end)
        # Killed at a random moment within its six lessons (60-200 ms each, growing with the
        # lessons kept), rarely after them: most starts end in a kill, anywhere in a lesson.
        children[pid] = time.monotonic() + rng.uniform(0.02, 0.6)

    def drain() -> None:
        try:
            while chunk := os.read(read_end, 65536):
                learned.update(int(n) for n in chunk.decode().split())
        except BlockingIOError:
            pass

    start("ann")
    start("bob")
    deadline = time.monotonic() + 600
    while kills < 50 and time.monotonic() < deadline:
        time.sleep(0.02)
        drain()
        for pid, when in list(children.items()):
            finished, _ = os.waitpid(pid, os.WNOHANG)
            if finished or time.monotonic() >= when:
                if not finished and kills < 50:
                    os.kill(pid, signal.SIGKILL)
                    os.waitpid(pid, 0)
                    kills += 1
                elif not finished:
                    continue  # the fiftieth kill is done: the other process is stopped below
                del children[pid]
                if kills < 50:
                    start("ann" if kills % 2 else "bob")
    for pid in children:
        os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
    os.close(write_end)
    time.sleep(0.1)
    drain()
    os.close(read_end)
    assert kills == 50 and learned, (kills, len(learned))
    room = open_room(saved)  # a start brings a model saved by a killed process back in step
    kept = room.kept(in_force=True)
    assert learned <= {k.id for k in kept}
    model = load_model(saved)
    assert read_mark(saved)["revision"] == room.db.revision()
    same_answers(model, refit_on(table, kept), others.features)
    np.testing.assert_array_equal(model.noun_classifier_.statistics_.counts.sum(), len(table) + len(kept))


def test_the_lessons_command_lists_undoes_exports_and_refits(saved, table, others, tmp_path):
    from typer.testing import CliRunner

    from coconcepts.cli import app

    room = open_room(saved)
    room.teach(lesson(others, "box_01", "cup", {"hard-soft": "soft"}, teacher="ann"),
               label={"noun": "box", "poles": {"hard-soft": "hard"}})
    room.teach(lesson(others, "box_01", "box", {"hard-soft": "hard"}, teacher="bob"))
    room.teach(lesson(others, "ball_01", "ball", teacher="bob"))
    runner = CliRunner()
    listed = runner.invoke(app, ["lessons", str(saved)], env={"COLUMNS": "200"})
    assert listed.exit_code == 0, listed.output
    assert "ann" in listed.output and "bob" in listed.output and "the table says it is a box" in listed.output
    assert "(lesson 2) says it is a box" in listed.output
    undone = runner.invoke(app, ["lessons", str(saved), "undo", "3"])
    assert undone.exit_code == 0 and "lesson 3 (ball_01 is a ball) undone" in undone.output
    listed = runner.invoke(app, ["lessons", str(saved), "--all"], env={"COLUMNS": "200"})
    assert "undone" in listed.output
    export = tmp_path / "lessons.csv"
    assert runner.invoke(app, ["lessons", str(saved), "export", "-o", str(export)]).exit_code == 0
    write_table(table, tmp_path / "learn.csv")
    lessons = read_table(export)
    assert len(lessons) == 2 and lessons.info["meta:teacher"].tolist() == ["ann", "bob"]
    # fit on the learning table plus the export is the model itself
    same_answers(load_model(saved), refit_on(table, room.kept(in_force=True)), others.features)
    out = tmp_path / "refit.json"
    refit = runner.invoke(app, ["lessons", str(saved), "refit", str(tmp_path / "learn.csv"), "-o", str(out)])
    assert refit.exit_code == 0, refit.output
    same_answers(load_model(out), load_model(saved), others.features)
    bad = runner.invoke(app, ["lessons", str(saved), "undo", "x"])
    assert bad.exit_code == 1 and "lesson's number" in bad.output
    nothing = runner.invoke(app, ["lessons", str(tmp_path / "nothing.json")])
    assert nothing.exit_code == 0 and "No lessons yet" in nothing.output  # nothing to list is no error
    missing = runner.invoke(app, ["lessons", str(tmp_path / "nothing.json"), "export", "-o", str(export)])
    assert missing.exit_code == 1 and "no lessons yet" in missing.output
