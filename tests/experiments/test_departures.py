"""The report's departures from the paper, and the paper's own numbers they are read against."""

from __future__ import annotations

import numpy as np
import pytest

from coconcepts.experiments.paper_prototypes import PAPER_PROTOTYPE_STRINGS, paper_label_counts
from coconcepts.experiments.report_departures import relevance_balance, table_vi_weights
from coconcepts.experiments.seeds_spread import spread_summary


def test_table_vi_fits_w_na_near_a_tenth_not_a_fifth():
    weights, s_perc = table_vi_weights()
    assert len(s_perc) == 25 and min(s_perc) == pytest.approx(0.51) and max(s_perc) == pytest.approx(0.73)
    assert sum(p < 0.625 for p in s_perc) == 21  # the paper's 84%
    # O1's hard: 61% -> 65% with co-occurrence backing it: w = 0.04 / 0.39
    assert weights[0] == pytest.approx(0.04 / 0.39)
    assert 0.08 < np.median(weights) < 0.12


def test_the_papers_printed_strings_are_mostly_plus():
    counts = paper_label_counts()
    total = counts["all"]["all"]
    n = sum(total.values())
    assert round(total["+"] / n, 2) == 0.56 and round(total["-"] / n, 2) == 0.06
    assert set(PAPER_PROTOTYPE_STRINGS["nouns"]) == {"box", "cylinder", "cup", "ball"}
    assert len(PAPER_PROTOTYPE_STRINGS["adjectives"]) == 10
    both = {m: counts["nouns"][m]["+"] + counts["adjectives"][m]["+"] for m in counts["all"]}
    assert both == {m: c["+"] for m, c in counts["all"].items()}


def test_spread_summary_counts_the_seeds_where_0_2_beats_0():
    weights = [0.0, 0.2, 1.0]
    per_seed = [
        {"seed": 0, "fig_5a": [0.8, 0.82, 0.7], "fig_5b": [0.5, 0.5, 0.6], "median_s_perc": 0.8,
         "below_62_5": 0.2, "nouns_s_perc": 0.9},
        {"seed": 1, "fig_5a": [0.8, 0.78, 0.7], "fig_5b": [0.5, 0.6, 0.6], "median_s_perc": 0.6,
         "below_62_5": 0.4, "nouns_s_perc": 1.0},
    ]
    summary = spread_summary(per_seed, weights)
    assert summary["fig_5a"]["seeds_0_2_beats_0"] == 1 and summary["fig_5a"]["peaks"] == [0.2, 0.0]
    assert summary["fig_5a"]["mean"] == pytest.approx([0.8, 0.8, 0.7])
    assert summary["fig_5b"]["peak_weight"] == 1.0 and summary["fig_5b"]["gain_at_0_2"] == pytest.approx(0.05)
    assert summary["median_s_perc"] == pytest.approx({"mean": 0.7, "std": 0.1})


def test_departure_a_counts_each_poles_relevant_features_and_learning_examples():
    def counts(plus, minus):
        return {"counts": {"visual": {"+": plus, "-": 0, "*": 0}, "haptic": {"+": 0, "-": minus, "*": 0}}}

    results = {
        "settings": {"axes": ["tall-short", "light-heavy"]},
        "cooccurrence_counts": {"cylinder": {"tall": 3, "short": 3}, "box": {"tall": 0, "short": 14}},
        "tables_iii_iv": {"adjectives": {"tall": counts(70, 10), "short": counts(4, 6)}},
    }
    text = relevance_balance(results)
    assert "tall 80 (3 examples), short 10 (17 examples)" in text
    assert "light" not in text  # an axis without Tables III/IV is left out, not guessed
    assert relevance_balance({"settings": {"axes": []}}) == ""
