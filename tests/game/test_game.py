"""The games' pure API: Table VIII, the naive Bayes probability, twenty questions, describe."""

from __future__ import annotations

import math

import numpy as np
import pandas as pd
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from coconcepts.concepts.colearner import CoLearner
from coconcepts.data.paper import paper_tables, table_i_labels, table_ii_prototypes
from coconcepts.data.synthetic import make_feature_table
from coconcepts.errors import CoconceptsError, DataError, ParameterError, VocabularyError
from coconcepts.game import AdjectiveNaiveBayes, TwentyQuestions, check_adjectives, rank_nouns
from coconcepts.game.describe import describe, describe_object, features_from_folder
from coconcepts.game.questions import entropy

TABLE_VIII = paper_tables()["table_VIII_game"]


def _fit(labels: pd.DataFrame, seed: int = 0):
    table = make_feature_table(labels, seed=seed)
    model = CoLearner(random_state=0).fit(table.features, table.nouns, table.poles, modalities=table.modalities)
    return model, table


@pytest.fixture(scope="module")
def paper():
    """A model learned from 20 objects labelled with exactly Table I's counts, and its table."""
    return _fit(table_i_labels())


@pytest.fixture(scope="module")
def model(paper):
    return paper[0]


@pytest.fixture(scope="module")
def two_nouns():
    """Box and cup differ only on round-edgy: every cup round, every box edgy.

    Both are hard in 2 of 4 objects and noisy in 2 of 4, so those axes tell nothing.
    """
    rows = {}
    for noun, shape in (("box", "edgy"), ("cup", "round")):
        for k in range(4):
            rows[f"{noun}_{k}"] = {
                "noun": noun,
                "hard-soft": "hard" if k < 2 else "soft",
                "noisy-silent": "noisy" if k % 2 else "silent",
                "round-edgy": shape,
            }
    return _fit(pd.DataFrame.from_dict(rows, orient="index"))[0]


# -- "What object is it?" (Table VIII) -------------------------------------------------------


def test_the_model_learns_table_ii(model):
    # The premise of the Table VIII test: c(n, a) is read off Table II.
    pd.testing.assert_frame_equal(
        model.cooccurrence_prototypes_.loc[list(table_ii_prototypes().index), list(table_ii_prototypes().columns)],
        table_ii_prototypes(),
        check_names=False,
    )


@pytest.mark.parametrize("row", TABLE_VIII, ids=["-".join(row["adjectives"]) for row in TABLE_VIII])
def test_the_two_best_nouns_of_every_table_viii_row_are_the_papers(model, row):
    scores = rank_nouns(model, row["adjectives"], by="c_n")
    c_n = {score.noun: score.c_n for score in scores}
    ranked = [score.c_n for score in scores]
    # Ties aside: the paper's k-th noun has our k-th best c_n (so a tie at that place counts).
    for place, noun in enumerate(row["top_two"]):
        assert c_n[noun] == pytest.approx(ranked[place]), (place, noun, scores)


def test_c_n_of_the_first_row_by_hand(model):
    # Table II, hard short thick edgy: box has all four '+', cup three (not edgy), ball two
    # (short, thick; its hard is '*'), cylinder one (hard).
    scores = {s.noun: s.c_n for s in rank_nouns(model, ["hard", "short", "thick", "edgy"])}
    assert scores == {"box": 1.0, "cup": 0.75, "ball": 0.5, "cylinder": 0.25}


def test_probability_by_hand_for_edgy(model):
    # Prior 4, 6, 4, 6 of 20; P(edgy | n) = (count + 1) / (objects + 2): box 5/6, cylinder 1/8,
    # cup 1/6, ball 1/8. Joint: 1/6, 3/80, 1/30, 3/80; their sum is 0.275.
    scores = {s.noun: s.probability for s in rank_nouns(model, ["edgy"])}
    joint = {"box": 0.2 * 5 / 6, "cylinder": 0.3 / 8, "cup": 0.2 / 6, "ball": 0.3 / 8}
    for noun, value in joint.items():
        assert scores[noun] == pytest.approx(value / 0.275)


def test_ranking_is_by_c_n_then_probability_and_probabilities_sum_to_one(model):
    scores = rank_nouns(model, ["short", "thick"], by="c_n")  # box, cup and ball all have c_n 1
    keys = [(-s.c_n, -s.probability) for s in scores]
    assert keys == sorted(keys)
    assert [s.noun for s in scores] == ["ball", "cup", "box", "cylinder"]
    assert math.isclose(sum(s.probability for s in scores), 1.0)


@settings(max_examples=40, deadline=None)
@given(st.data())
def test_scores_are_in_range_for_any_set_of_poles(model, data):
    axes = data.draw(st.lists(st.sampled_from(model.vocabulary_.axes), min_size=1, max_size=5, unique=True))
    poles = [data.draw(st.sampled_from(axis.poles)) for axis in axes]
    scores = rank_nouns(model, poles)
    assert sorted(s.noun for s in scores) == sorted(model.vocabulary_.nouns)
    assert all(0 <= s.c_n <= 1 and 0 < s.probability < 1 for s in scores)
    assert math.isclose(sum(s.probability for s in scores), 1.0)
    assert [s.noun for s in rank_nouns(model, poles[::-1])] == [s.noun for s in scores]


def test_the_naive_bayes_model_is_normalised(model):
    bayes = AdjectiveNaiveBayes.from_model(model, alpha=0.5)
    assert bayes.prior.sum() == pytest.approx(1.0)
    for axis in model.vocabulary_.axes:
        pair = bayes.likelihood[:, bayes.columns(axis.poles)]
        np.testing.assert_allclose(pair.sum(axis=1), 1.0)
    with pytest.raises(ParameterError, match="alpha"):
        AdjectiveNaiveBayes.from_model(model, alpha=0)


# -- words ------------------------------------------------------------------------------------


def test_unknown_words_suggest_the_nearest(model):
    with pytest.raises(VocabularyError, match="unknown adjective 'hadr'; did you mean 'hard'"):
        rank_nouns(model, ["hadr", "round"])
    with pytest.raises(VocabularyError, match="'box' is a noun, not an adjective"):
        rank_nouns(model, ["box"])


def test_both_poles_of_one_axis_are_refused_clearly(model):
    with pytest.raises(VocabularyError, match="'hard' and 'soft' are the two poles of the axis 'hard-soft'"):
        rank_nouns(model, ["hard", "round", "soft"])


def test_no_adjective_is_an_error(model):
    for empty in ([], "", " , "):
        with pytest.raises(VocabularyError, match="at least one adjective"):
            rank_nouns(model, empty)


def test_words_are_forgiving_about_case_repeats_and_commas(model):
    assert check_adjectives(model, "Hard, round hard") == ("hard", "round")
    assert rank_nouns(model, "hard,round") == rank_nouns(model, ["hard", "round"])


def test_an_unfitted_model_is_refused():
    from sklearn.exceptions import NotFittedError

    with pytest.raises(NotFittedError):
        rank_nouns(CoLearner(), ["hard"])


# -- twenty questions ---------------------------------------------------------------------------


def test_the_only_informative_question_is_chosen_with_the_gain_worked_out_by_hand(two_nouns):
    game = TwentyQuestions(two_nouns, ask_nouns=False, rule="information-gain")
    question = game.next_question()
    # Prior 1/2 each; P(round | cup) = 5/6, P(round | box) = 1/6 so P(yes) = 1/2 and either
    # answer leaves 5/6 : 1/6. Gain 1 - H(5/6) bits; the other axes are 2 of 4 for both nouns.
    h = -(5 / 6 * math.log2(5 / 6) + 1 / 6 * math.log2(1 / 6))
    assert question.axis == "round-edgy"
    assert question.information_gain == pytest.approx(1 - h)
    assert question.probability_yes == pytest.approx(0.5)
    assert [q.information_gain for q in game.questions()[1:]] == pytest.approx([0.0, 0.0], abs=1e-12)
    after = game.answer("round", True)
    assert after.posterior()["cup"] == pytest.approx(5 / 6)
    # Nothing left to learn: the game ends below the threshold rather than ask in vain.
    assert after.finished and after.next_question() is None
    assert after.ranking()[0].noun == "cup"


def test_a_printed_question_shows_plain_numbers(model):
    # Every question of the game (adjectives and nouns) prints its numbers as numbers.
    for question in TwentyQuestions(model).questions():
        assert "np." not in repr(question), repr(question)
        assert {type(question.information_gain), type(question.probability_yes),
                type(question.expected_questions)} == {float}


def test_no_is_the_antonym_and_dont_know_says_nothing(two_nouns):
    game = TwentyQuestions(two_nouns)
    said_no = game.answer("round", False)
    assert said_no.poles == ("edgy",)
    assert said_no.posterior()["box"] == pytest.approx(5 / 6)
    unknown = game.answer("round", None)
    assert unknown.poles == ()
    assert unknown.asked_axes == ("round-edgy",)
    pd.testing.assert_series_equal(unknown.posterior(), game.posterior())
    with pytest.raises(VocabularyError, match="asked about already"):
        said_no.answer("edgy", True)


def test_the_first_question_of_table_i_and_stopping_when_sure(model):
    game = TwentyQuestions(model, ask_nouns=False, rule="information-gain")
    assert game.next_question().text == "Is it edgy?"  # only boxes are edgy: the best split
    assert max(q.information_gain for q in game.questions()) == game.next_question().information_gain
    sure = TwentyQuestions(model, threshold=0.6, ask_nouns=False).answer("edgy", True)
    assert sure.posterior()["box"] == pytest.approx((0.2 * 5 / 6) / 0.275)
    assert sure.finished and sure.next_question() is None
    with pytest.raises(ParameterError):
        TwentyQuestions(model, threshold=0)


def test_an_answer_against_what_was_learned_is_surprising_but_rules_nothing_out(model):
    # Thinking of a box: edgy, not soft, silent; then a slip: "tall" (no learned box was tall).
    game = TwentyQuestions(model)
    for adjective, yes in (("edgy", True), ("soft", False), ("silent", True)):
        game = game.answer(adjective, yes)
        assert not game.answers[-1].surprising
    assert game.posterior().idxmax() == "box" and game.posterior()["box"] >= 0.5
    game = game.answer("tall", True)
    last = game.answers[-1]
    assert last.surprising and last.against == "box"
    assert "box" in last.contradicts and "cylinder" not in last.contradicts
    assert (game.posterior() > 0).all()
    assert game.ranking()[0].noun == "box"  # the other answers still win it back
    # A reply given less chance than surprise_below is surprising too.
    strict = TwentyQuestions(model, surprise_below=0.3).answer("edgy", True)
    assert strict.answers[-1].probability == pytest.approx(0.275)
    assert strict.answers[-1].surprising and strict.answers[-1].against is None


def test_every_axis_answered_ends_the_game(model):
    game = TwentyQuestions(model, threshold=1.0, ask_nouns=False)
    while (question := game.next_question()) is not None:
        game = game.answer(question.adjective, True)
    assert len(game.answers) == len(model.vocabulary_.axes)
    assert game.questions() == []


@settings(max_examples=30, deadline=None)
@given(st.data())
def test_expected_posterior_is_the_current_one_and_gains_are_non_negative(model, data):
    game = TwentyQuestions(model)
    for axis in data.draw(st.lists(st.sampled_from(model.vocabulary_.axes), max_size=4, unique=True)):
        game = game.answer(axis.first, data.draw(st.sampled_from([True, False, None])))
    posterior = game.posterior().to_numpy()
    for question in game.questions():
        assert question.information_gain >= 0
        assert question.information_gain <= entropy(posterior) + 1e-12
        if question.noun is not None:
            # "Is it a <noun>?": a yes leaves no doubt, so the gain is the binary entropy of P(noun).
            p = question.probability_yes
            assert question.information_gain <= entropy(np.array([p, 1 - p])) + 1e-12 or p == 1
            continue
        antonym = model.vocabulary_.axis_of(question.adjective).other(question.adjective)
        mixed = question.probability_yes * game.bayes.update(posterior, question.adjective) + (
            1 - question.probability_yes
        ) * game.bayes.update(posterior, antonym)
        np.testing.assert_allclose(mixed, posterior, atol=1e-12)


# -- describe ---------------------------------------------------------------------------------


def test_describe_names_what_predict_names(paper):
    model, table = paper
    predicted = model.predict(table.features)
    for row in ["box_01", "cylinder_03", "cup_02", "ball_05"]:
        description = describe_object(model, table, row)
        assert description.noun == predicted.loc[row, "noun"]
        assert [p.pole for p in description.poles] == [predicted.loc[row, a.name] for a in model.vocabulary_.axes]
        assert description.nouns["s_perc"].sum() == pytest.approx(1.0)
        assert description.nouns["s_comb"].sum() == pytest.approx(1.0)
        assert all(0.5 <= p.s_perc <= 1 and 0.5 <= p.s_comb <= 1 for p in description.poles)


def test_the_distinctive_adjectives_follow_the_documented_rule(paper):
    model, table = paper
    scores = model.predict_adjectives(table.features)
    predicted = model.predict(table.features)
    for row in table.features.index:
        description = describe_object(model, table, row, max_adjectives=3)
        contrast = {p.pole: p.contrast for p in description.poles}
        for pole in description.poles:  # contrast: this object's s_comb minus the table's mean
            assert pole.contrast == pytest.approx(scores.loc[row, pole.pole] - scores[pole.pole].mean())
        chosen = list(description.distinctive)
        assert len(chosen) <= 3
        assert all(contrast[pole] > 0 for pole in chosen)
        assert [contrast[pole] for pole in chosen] == sorted((contrast[pole] for pole in chosen), reverse=True)
        # The objects left are exactly the other ones predicted to have every chosen pole.
        others = predicted.drop(index=row)
        axes = {pole: model.vocabulary_.axis_of(pole).name for pole in chosen}
        fits = [o for o in others.index if all(others.loc[o, axes[pole]] == pole for pole in chosen)]
        assert set(description.distractors_left) == set(fits)
        assert description.phrase.endswith(description.noun)


def test_describe_without_a_table_picks_the_most_confident_poles(paper):
    model, table = paper
    features = table.features.loc["cylinder_03"]
    description = describe(model, features, max_adjectives=2)
    by_confidence = sorted(description.poles, key=lambda p: -p.s_comb)
    assert description.distinctive == tuple(p.pole for p in by_confidence[:2])
    assert description.object == "cylinder_03"
    # Names as perception gives them ("<modality>:<name>") are understood too.
    prefixed = features.set_axis([f"{m}:{n}" for m, n in zip(table.modalities, features.index, strict=True)])
    again = describe(model, prefixed, max_adjectives=2)
    assert (again.noun, again.poles) == (description.noun, description.poles)
    assert again.distinctive == description.distinctive


def test_describe_errors(paper):
    model, table = paper
    with pytest.raises(VocabularyError, match="no object 'box_1' in the table; did you mean"):
        describe_object(model, table, "box_1")
    with pytest.raises(DataError, match="one object at a time"):
        describe(model, table.features.iloc[:2])
    with pytest.raises(DataError):
        describe(model, np.zeros(3))
    with pytest.raises(CoconceptsError):
        features_from_folder("/nonexistent/recording")
