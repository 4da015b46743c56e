"""Learning from people: lessons, the lessons file, the classroom, asking, and the games' new rules."""

from __future__ import annotations

import math
import threading

import numpy as np
import pandas as pd
import pytest

from coconcepts.concepts.colearner import CoLearner, load_model
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.data.table_io import read_table, write_table
from coconcepts.errors import CoconceptsError, DataError, ParameterError, VocabularyError
from coconcepts.game import TwentyQuestions, judge_fit, rank_nouns
from coconcepts.game.ask import need_scores, rank_objects
from coconcepts.game.classroom import Classroom
from coconcepts.game.disagreement import resolve
from coconcepts.game.lessons import Lesson, lessons_frame, lessons_table
from coconcepts.game.lessons_db import LessonsDB
from coconcepts.game.objects import Shelf
from coconcepts.game.questions import entropy


@pytest.fixture(scope="module")
def table():
    return make_feature_table(table_i_labels(), seed=0)


@pytest.fixture()
def model(table):
    return CoLearner.from_setting("recommended", random_state=0).fit(
        table.features, table.nouns, table.poles, modalities=table.modalities
    )


@pytest.fixture(scope="module")
def others():
    """Objects the model never learned from: the same world, another seed."""
    return make_feature_table(table_i_labels(), seed=5)


# -- "What object is it?": ranked by probability, and saying when nothing fits ------------------


def test_the_default_ranking_puts_the_probabilities_in_rank_order(table):
    model = CoLearner(random_state=0).fit(table.features, table.nouns, table.poles, modalities=table.modalities)
    for words in (["short", "thick"], ["round", "thin", "soft", "tall"], ["hard", "round"]):
        probabilities = [s.probability for s in rank_nouns(model, words)]
        assert probabilities == sorted(probabilities, reverse=True)
    with pytest.raises(ParameterError):
        rank_nouns(model, ["hard"], by="size")


def test_adjectives_that_fit_no_noun_are_said_not_to_fit(table):
    model = CoLearner(random_state=0).fit(table.features, table.nouns, table.poles, modalities=table.modalities)
    assert not judge_fit(model, "round thin soft tall").fits  # Table VIII's low row: c_n 0.25 at best
    assert judge_fit(model, "hard short thick edgy").fits
    assert judge_fit(model, "edgy").best_c_n == 1.0


# -- twenty questions: nouns, a budget, and a question that ends it ---------------------------


def test_a_noun_question_gains_the_binary_entropy_of_its_posterior(model):
    game = TwentyQuestions(model)
    posterior = game.posterior()
    for question in game.questions():
        if question.noun is not None:
            p = posterior[question.noun]
            assert question.information_gain == pytest.approx(entropy(np.array([p, 1 - p])))
            assert question.text == f"Is it a {question.noun}?"


def test_the_next_question_is_the_one_expected_to_end_the_game_soonest(model):
    from coconcepts.game.questions import search_cost

    # Hand-worked: four equally likely nouns take 1, 2, 3, 3 questions asked one by one.
    assert search_cost(np.full(4, 0.25)) == pytest.approx(2.25)
    game = TwentyQuestions(model)
    questions = game.questions()
    assert questions[0].expected_questions == min(q.expected_questions for q in questions)
    posterior = game.posterior().to_numpy()
    for question in questions:
        if question.noun is not None:
            p = posterior[list(game.bayes.nouns).index(question.noun)]
            rest = np.delete(posterior, list(game.bayes.nouns).index(question.noun))
            assert question.expected_questions == pytest.approx(1 + (1 - p) * search_cost(rest / rest.sum()))
    gain = TwentyQuestions(model, rule="information-gain").questions()
    assert gain[0].information_gain == max(q.information_gain for q in gain)
    with pytest.raises(ParameterError):
        TwentyQuestions(model, rule="luck")


def test_yes_to_a_noun_ends_the_game_and_no_rules_it_out(model):
    game = TwentyQuestions(model)
    no = game.answer("box", False)
    assert no.posterior()["box"] == 0 and no.ruled_out == ("box",)
    assert math.isclose(no.posterior().sum(), 1.0)
    assert all(q.noun != "box" for q in no.questions())
    yes = no.answer("Cup", True)  # case is forgiven
    assert yes.finished and yes.next_question() is None and yes.ranking()[0].noun == "cup"
    with pytest.raises(VocabularyError, match="asked about already"):
        no.answer("box", True)
    maybe = game.answer("ball", None)
    pd.testing.assert_series_equal(maybe.posterior(), game.posterior())


def test_twenty_questions_ends_within_its_budget_and_when_every_noun_is_ruled_out(model):
    game = TwentyQuestions(model, max_questions=2, threshold=1.0)
    while (question := game.next_question()) is not None:
        game = game.answer(question.word, None)
    assert len(game.answers) == 2
    game = TwentyQuestions(model, threshold=1.0)
    for noun in model.vocabulary_.nouns:
        game = game.answer(noun, False)
    assert game.finished
    with pytest.raises(ParameterError):
        TwentyQuestions(model, max_questions=0)


def test_a_truthful_player_is_always_named_right_with_noun_questions(model, table):
    for row in table.features.index:
        game = TwentyQuestions(model)
        truth, poles = table.nouns[row], table.poles.loc[row]
        while (question := game.next_question()) is not None:
            if question.noun is not None:
                game = game.answer(question.noun, question.noun == truth)
            else:
                pole = poles[question.axis]
                game = game.answer(question.adjective, None if pole is None else pole == question.adjective)
        assert game.ranking()[0].noun == truth


# -- lessons and their file ---------------------------------------------------------------------


def _lesson(table, row, noun=None, poles=None, game="test"):
    features = table.features.loc[row]
    return Lesson(row, features, noun or table.nouns[row], poles or {}, source=f"t#{row}", game=game)


def exported(room):
    """The room's lessons in force as the feature table 'coconcepts lessons MODEL export' writes."""
    kept = room.kept(in_force=True)
    return lessons_table(resolve([k.lesson for k in kept]), room.base.feature_names_in_, room.base.modalities_,
                         [k.id for k in kept])


def test_the_lessons_export_is_a_feature_table_fit_reads_as_it_is(table, model, tmp_path):
    room = Classroom(model, lessons=tmp_path / "lessons.sqlite")
    room.teach(_lesson(table, "box_01", poles={"hard-soft": "hard"}))
    assert room.teach(_lesson(table, "box_01", noun="cup")).trial == 2  # the same object again: trial 2
    room.teach(_lesson(table, "ball_01", poles={"light-heavy": "light"}))
    frame = lessons_frame([k.lesson for k in room.kept()], model.feature_names_in_, model.modalities_,
                          [k.id for k in room.kept()])
    frame.to_csv(tmp_path / "lessons.csv", index=False)
    lessons = read_table(tmp_path / "lessons.csv")
    assert list(lessons.features.index) == ["box_01/1", "box_01/2", "ball_01/1"]
    assert list(lessons.poles.columns) == ["hard-soft", "light-heavy"]
    assert lessons.poles.loc["box_01/2", "hard-soft"] is None
    np.testing.assert_array_equal(lessons.features.to_numpy(), table.features.loc[["box_01", "box_01", "ball_01"]])
    assert {"meta:source", "meta:game", "meta:time", "meta:teacher", "meta:origin", "meta:lesson"} <= set(
        lessons.info.columns)
    with pytest.raises(DataError, match="other features"):
        LessonsDB(tmp_path / "lessons.sqlite", ["a", "b"], ["x", "x"])


def test_bad_lessons_are_refused(table):
    with pytest.raises(VocabularyError):
        _lesson(table, "box_01", noun="a, b")
    with pytest.raises(VocabularyError, match="not a pole"):
        _lesson(table, "box_01", poles={"hard-soft": "squishy"})


# -- the classroom: learning from lessons -------------------------------------------------------


def test_a_lesson_changes_the_next_answer_and_equals_a_fit_on_everything(table, others, model, tmp_path):
    room = Classroom(model, lessons=tmp_path / "lessons.sqlite", save=tmp_path / "model.json")
    row = others.features.loc["box_01"]
    assert room.model.predict_nouns(row.to_frame().T).iloc[0].idxmax() == "box"
    # A person insists that this box is a cup, three times over (a lesson per game).
    for _ in range(3):
        taught = room.teach(room.lesson("box_01", row, "cup", {"round-edgy": "round"}, game="describe"))
    assert taught.before == "box" or taught.after == "cup"
    assert taught.trial == 3 and not taught.new_noun and taught.saved == tmp_path / "model.json"
    grown = pd.concat([table.features, pd.DataFrame([row] * 3)])
    poles = pd.concat([table.poles, pd.DataFrame({"round-edgy": ["round"] * 3})]).astype(object)
    fresh = CoLearner.from_setting("recommended", random_state=0).fit(
        grown, [*table.nouns, "cup", "cup", "cup"], poles.where(poles.notna(), None), modalities=table.modalities
    )
    pd.testing.assert_frame_equal(room.model.predict_nouns(others.features), fresh.predict_nouns(others.features))
    saved = load_model(tmp_path / "model.json")
    pd.testing.assert_frame_equal(saved.predict_nouns(others.features), fresh.predict_nouns(others.features))
    assert len(exported(room)) == 3


def test_a_new_noun_is_learned_and_a_new_axis_waits_for_its_second_pole(others, model):
    room = Classroom(model)
    first = room.teach(room.lesson("ball_01", others.features.loc["ball_01"], "sponge", {"light-heavy": "light"}))
    assert first.new_noun and first.after == "sponge"
    assert first.waiting == (("light-heavy", "heavy"),)
    assert "light-heavy" not in room.model.vocabulary_.axis_names
    assert "light-heavy" in room.vocabulary.axis_names  # known, waiting
    second = room.teach(room.lesson("box_01", others.features.loc["box_01"], "box", {"light-heavy": "heavy"}))
    assert second.new_axes == ("light-heavy",) and second.waiting == ()
    assert room.model.cooccurrence_counts_.loc["sponge", "light"] == 1
    with pytest.raises(VocabularyError, match="is an adjective"):
        room.lesson("box_01", others.features.loc["box_01"], "hard")
    with pytest.raises(CoconceptsError):
        room.lesson("box_01", others.features.loc["box_01"], "box", {"hard-light": "hard"})


def test_many_players_teaching_at_once_lose_nothing(table, others, model, tmp_path):
    room = Classroom(model, lessons=tmp_path / "lessons.sqlite", save=tmp_path / "model.json")
    rows = list(others.features.index)
    errors = []

    def teach(row):
        try:
            room.teach(room.lesson(row, others.features.loc[row], others.nouns[row], game="threads"))
        except Exception as exc:  # pragma: no cover - reported below
            errors.append(exc)

    threads = [threading.Thread(target=teach, args=(row,)) for row in rows]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(timeout=60)
    assert not errors
    lessons = exported(room)
    assert sorted(lessons.objects) == sorted(rows)
    fresh = CoLearner.from_setting("recommended", random_state=0).fit(
        pd.concat([table.features, lessons.features]), [*table.nouns, *lessons.nouns],
        pd.concat([table.poles, pd.DataFrame(index=lessons.features.index)]).astype(object).where(
            lambda f: f.notna(), None),
        modalities=table.modalities,
    )
    pd.testing.assert_frame_equal(load_model(tmp_path / "model.json").predict_nouns(others.features),
                                  fresh.predict_nouns(others.features), atol=1e-12)


# -- asking what it most needs ------------------------------------------------------------------


def test_the_object_asked_first_is_the_least_certain(model, others):
    needs = rank_objects(model, others.features)
    scores = need_scores(model, others.features)
    assert needs[0].score == pytest.approx(scores.max())
    assert [n.score for n in needs] == sorted((n.score for n in needs), reverse=True)
    margin = rank_objects(model, others.features, strategy="margin", exclude=[needs[0].object])
    assert needs[0].object not in {n.object for n in margin} and len(margin) == len(needs) - 1
    a = [n.object for n in rank_objects(model, others.features, strategy="random", random_state=3)]
    assert a == [n.object for n in rank_objects(model, others.features, strategy="random", random_state=3)]
    with pytest.raises(ParameterError):
        need_scores(model, others.features, strategy="greedy")


def test_a_shelf_of_table_rows_names_finds_and_sources_them(model, others, tmp_path):
    write_table(others, tmp_path / "objects.csv")
    shelf = Shelf(model, table=read_table(tmp_path / "objects.csv"))
    assert len(shelf) == 20 and shelf.check("box_01") == "box_01"
    np.testing.assert_array_equal(shelf.features("box_01").to_numpy(), others.features.loc["box_01"].to_numpy())
    assert shelf.source("box_01").endswith("objects.csv#box_01")
    assert shelf.cloud("box_01") is None
    with pytest.raises(VocabularyError, match="did you mean 'box_01'"):
        shelf.check("box_1")
