"""The paper's reading (``reproduce --paper-reading``): the co-learner on the features as perceived (item 6)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from typer.testing import CliRunner

from coconcepts.cli import app
from coconcepts.concepts.colearner import CoLearner
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.experiments.demo import toy_test_labels
from coconcepts.experiments.learning_cv import quiet_fit
from coconcepts.experiments.paper_reading import AsPerceivedCoLearner, HybridReading, paper_reading
from coconcepts.experiments.report_labels import label_shares_lines, summed
from coconcepts.experiments.tables import prototype_summary

#: Added to every feature, so that every feature is positive, as the paper's are.
OFFSET = 20.0


@pytest.fixture(scope="module")
def positive_tables():
    learn = make_feature_table(table_i_labels(), seed=0, world_seed=0)
    test = make_feature_table(toy_test_labels(seed=1), seed=1, world_seed=0)
    return tuple(dataclasses.replace(t, features=t.features + OFFSET) for t in (learn, test))


@pytest.fixture(scope="module")
def reading(positive_tables):
    return paper_reading(*positive_tables, random_state=0)


def test_the_paper_reading_neither_centres_nor_scales(positive_tables):
    learn, _ = positive_tables
    model = quiet_fit(AsPerceivedCoLearner(random_state=0), learn)
    assert np.all(model.center_ == 0.0) and np.all(model.scale_ == 1.0)
    # Its prototypes' means are the features' own: the learning mean of a noun's objects.
    box = int(np.searchsorted(model.noun_classifier_.classes_, "box"))
    rows = learn.nouns.to_numpy() == "box"
    assert np.allclose(model.noun_classifier_.means_[box], learn.features.to_numpy()[rows].mean(axis=0))
    # The standardising co-learner is unchanged: centred on the learning mean.
    standard = quiet_fit(CoLearner(random_state=0), learn)
    assert np.allclose(standard.center_, learn.features.to_numpy().mean(axis=0))


def test_on_positive_features_the_paper_reading_has_no_minus_and_ours_has(positive_tables, reading):
    learn, _ = positive_tables
    ours = prototype_summary(quiet_fit(CoLearner(random_state=0), learn))
    assert summed(ours, "counts", None)["-"] > 0  # standardised: below the population
    theirs = summed(reading["tables_iii_iv"], "counts", None)
    assert theirs["-"] == 0 and theirs["+"] > 0  # as perceived: a consistent positive feature is '+'


def test_the_paper_reading_measures_the_test_set(reading, positive_tables):
    _, test = positive_tables
    confidence = reading["confidence"]
    known = int(test.poles.notna().to_numpy().sum())
    assert confidence["pairs"] == known
    assert 0.5 <= confidence["median"] <= 1.0 and 0.0 <= confidence["below_flip"] <= 1.0
    assert 0.0 <= reading["test_s_perc"]["nouns"] <= 1.0
    assert set(reading["feature_size"]) == set(test.modalities)
    assert reading["feature_size"]["visual"] > OFFSET / 2  # |mean| of the features as perceived


def test_the_hybrid_probe_is_the_standardised_nouns_and_the_paper_reading_s_adjectives(positive_tables):
    learn, test = positive_tables
    params = {"relevance": "rgng", "w_an": 0.2, "w_na": 0.2, "random_state": 0}
    hybrid = HybridReading.fit(learn, **params)
    standard = quiet_fit(CoLearner(**params), learn)
    perceived = quiet_fit(AsPerceivedCoLearner(**params), learn)
    nouns, adjectives = hybrid.perceptual_scores(test.features)
    standard_nouns, standard_adjectives = standard.perceptual_scores(test.features)
    perceived_nouns, perceived_adjectives = perceived.perceptual_scores(test.features)
    assert np.array_equal(nouns, standard_nouns) and np.array_equal(adjectives, perceived_adjectives)
    # Not vacuous: the two readings' scores differ on both, so the hybrid is neither model.
    assert not np.allclose(nouns, perceived_nouns) and not np.allclose(adjectives, standard_adjectives)
    # Eqs. 4, 6, 7 on those two scores: either model's combination (they share Table II).
    assert hybrid.standardised.cooccurrence_prototypes_.equals(perceived.cooccurrence_prototypes_)
    for w_an, w_na in ((0.0, 0.2), (0.2, 0.0), (0.3, 0.7)):
        combined = hybrid.combined_scores(nouns, adjectives, w_an=w_an, w_na=w_na)
        for ours, theirs in zip(combined, perceived.combined_scores(nouns, adjectives, w_an=w_an, w_na=w_na),
                                strict=True):
            assert np.array_equal(ours, theirs)
    with pytest.raises(ValueError, match="differ"):
        HybridReading(standard, quiet_fit(AsPerceivedCoLearner(**params | {"w_na": 0.5}), learn))


def _results(reading=None, *, simulated=True) -> dict:
    counts = {"visual": {"+": 2, "-": 1, "*": 1}}
    entry = {"counts": counts, "counts_unstandardised": counts, "top": []}
    results = {
        "settings": {"sensors": "icub"} if simulated else {},
        "tables_iii_iv": {"modalities": {"visual": 4}, "nouns": {"box": entry}, "adjectives": {"hard": entry}},
        "test_accuracy": {"s_perc": {"nouns": 0.8, "adjectives": {"overall": 0.77}}},
        "perception_confidence": [0.55, 0.7, 0.9],
    }
    if reading is not None:
        results["paper_reading"] = reading
    return results


def test_the_report_offers_the_paper_reading_and_shows_it_when_asked(reading):
    offered = "\n".join(label_shares_lines(_results()))
    assert "`coconcepts reproduce --paper-reading`" in offered and "learned as perceived" not in offered
    # A feature table's report (`reproduce --data`) does not offer an option it refuses.
    assert "--paper-reading" not in "\n".join(label_shares_lines(_results(simulated=False)))
    reading = dict(reading, tables_iii_iv=_results()["tables_iii_iv"], feature_size={"visual": 0.04})
    shown = "\n".join(label_shares_lines(_results(reading)))
    assert "learned as perceived (the paper's reading): + / - / *" in shown
    assert "**The paper's reading: the prototypes learned on the features as perceived**" in shown
    assert "median 70%, 33% below 62.5%" in shown  # ours, from perception_confidence
    assert "visual 0.04" in shown and "visual 75%" in shown  # its feature sizes; 3 of 4 relevant


def test_the_command_refuses_the_paper_reading_of_a_feature_table(tmp_path):
    result = CliRunner().invoke(app, ["reproduce", "--data", str(tmp_path / "t.csv"), "--paper-reading"])
    assert result.exit_code != 0 and "--paper-reading applies to the simulated world only" in result.output
