"""The reproduction pipeline: structure of its results and numbers that follow from the method."""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from coconcepts.cli import app
from coconcepts.data.paper import table_i_labels, table_ii_prototypes
from coconcepts.data.synthetic import make_feature_table
from coconcepts.evaluation.baselines import SVMBaseline
from coconcepts.experiments import run_reproduction
from coconcepts.experiments.demo import toy_test_labels
from coconcepts.experiments.report import write_report
from coconcepts.experiments.reproduction import corrupt_noun_scores

from ..conftest import SMALL_REPRODUCE
from ..conftest import SMALL_REPRODUCE_SEED as SEED

pytestmark = pytest.mark.slow  # its module fixture runs the reproduction (seconds)

WEIGHTS = [0.0, 0.2, 0.5, 1.0]


@pytest.fixture(scope="module")
def tables():
    learn = make_feature_table(table_i_labels(), seed=0, world_seed=0)
    test = make_feature_table(toy_test_labels(seed=1), seed=1, world_seed=0)
    return learn, test


@pytest.fixture(scope="module")
def run(tables):
    learn, test = tables
    return run_reproduction(
        learn,
        test,
        baseline_factory=lambda seed: SVMBaseline(random_state=seed),
        seed=0,
        weights=WEIGHTS,
        n_corruption_seeds=5,
        table_v_folds=2,
    )


def test_accuracy_at_zero_weight_is_the_perceptual_accuracy(run):
    results, _ = run
    perceptual = results["test_accuracy"]["s_perc"]
    assert results["fig_5a"][0] == perceptual["adjectives"]
    assert results["fig_5b"]["clean"][0] == perceptual["nouns"]


def test_table_weight_row_is_the_sweep_point(run):
    # Eq. 7 takes the noun predicted with w_an = 0, so the adjectives at w_na = 0.2 do not
    # depend on w_an: the s_comb row of the test table is Fig. 5a's point at 0.2.
    results, _ = run
    assert results["settings"]["table_weight"] == 0.2
    assert results["fig_5a"][WEIGHTS.index(0.2)] == results["test_accuracy"]["s_comb"]["adjectives"]


@pytest.mark.slow
@pytest.mark.xdist_group("loky_pool")  # one pool of two processes for every n_jobs=2 test (tests/conftest.py)
def test_sweep_is_deterministic_for_a_seed(tables, run):
    learn, test = tables
    again, _ = run_reproduction(
        learn,
        test,
        baseline_factory=lambda s: SVMBaseline(random_state=s),
        seed=0,
        weights=WEIGHTS,
        n_corruption_seeds=5,
        table_v_folds=2,
        n_jobs=2,
    )
    assert json.dumps(again, sort_keys=True) == json.dumps(run[0], sort_keys=True)


def test_svm_row_exists_and_beats_chance(run):
    results, _ = run
    svm = results["test_accuracy"]["svm"]
    assert svm["nouns"] > 0.25 + 0.15  # four nouns: chance is 25%
    assert svm["adjectives"]["overall"] > 0.5 + 0.1  # two poles per axis: chance is 50%
    assert set(results["table_v"]) == {"s_perc", "svm", "cv"}
    assert set(results["table_v"]["cv"]) == {"n_folds", "s_perc", "svm"}


def test_corruption_flips_every_noun_of_a_corrupted_object():
    scores = np.array([[0.7, 0.2, 0.1], [0.1, 0.1, 0.8]])
    assert np.allclose(corrupt_noun_scores(scores, 1.0, np.random.default_rng(0)), 1 - scores)
    assert np.array_equal(corrupt_noun_scores(scores, 0.0, np.random.default_rng(0)), scores)


def test_corrupted_accuracy_falls_near_sixty_percent_of_clean(run):
    results, _ = run
    # Worked by hand: an upside-down ranking is always wrong with more than two nouns, so
    # the expected accuracy is (1 - 0.4) x clean accuracy; 5 seeds of 20 objects scatter around it.
    clean, corrupted = results["fig_5b"]["clean"][0], results["fig_5b"]["mean"][0]
    assert corrupted == pytest.approx(0.6 * clean, abs=0.2)


def test_table_ii_and_game_rows(run):
    results, _ = run
    assert results["cooccurrence_prototypes"] == table_ii_prototypes().to_dict("index")
    assert len(results["table_viii"]) == 9
    edgy = results["table_viii"][-1]
    assert edgy["ranked"][0] == ("box", 1.0)
    assert set(edgy["agreement"]) == {"top", "pair", "order"}


def test_fig_5b_keeps_its_spread_at_w_1(run):
    # At w_an = 1 s_comb is the adjectives' co-occurrence alone and ties often; broken by the
    # corrupted s_perc, the corruptions still differ there (by the first noun, they would not).
    results, _ = run
    assert results["fig_5b"]["std"][-1] > 0


def test_results_carry_the_keys_both_runs_share(run):
    results, _ = run
    for key in ("settings", "table_v", "test_accuracy", "fig_5a", "fig_5b", "table_viii", "tables_iii_iv"):
        assert key in results
    assert results["table_v"]["cv"]["n_folds"] == 2


def test_report_files_and_sections(run, tmp_path):
    results, _ = run
    written = write_report(results, tmp_path)
    assert [p.name for p in written] == ["report.md", "fig5a.png", "fig5b.png", "results.json"]
    report = (tmp_path / "report.md").read_text()
    for heading in (
        "Table V",
        "Fig. 5a",
        "Fig. 5b",
        "Tables I and II",
        "Table VI",
        "Table VII",
        "Table VIII",
        "Tables III and IV",
        "Read this first",
        "Where and why",
        "Where this run departs from the paper",
        "Figs. 5a and 5b over several worlds",
    ):
        assert f"## {heading}" in report
    for letter in "abcdefghi":  # the nine departures, said in the report itself
        assert f"- **({letter}) " in report
    assert "beside the paper's** (nouns and adjectives together)" in report
    assert "Table III in the paper's layout: our noun prototypes' strings" in report
    # Headings that say what they show (issue 25, item 7): ours, and where the paper's stands beside.
    for heading in (
        "## Tables I and II: our learned co-occurrence, checked against the paper's",
        "## Tables III and IV: our noun and adjective prototypes, counted per modality",
        "**Table III (nouns): ours, features '+' / '-' / '*' per modality**",
        "**Table IV (adjectives): ours, features '+' / '-' / '*' per modality**",
        "## Table VI: our predicted adjectives of",
        '## Table VIII: "What object is it?", our ranking beside the paper\'s',
        "## Accuracy on the test set, ours beside the paper's",
    ):
        assert heading in report, heading
    assert "paper, s_perc" in report  # the paper's column of the test set
    assert "(fewer folds where a class has fewer learning objects); in this run: nouns " in report  # (d), measured
    assert "`coconcepts reproduce --paper-reading` also learns the prototypes" not in report  # a table's run
    assert "Strictly: the same top noun in" in report
    assert "three-means" in report and "TEST_MAKEUP" in report
    assert (tmp_path / "fig5a.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert json.loads((tmp_path / "results.json").read_text())["settings"]["weights"] == WEIGHTS
    assert not list(tmp_path.glob(".*.tmp"))


@pytest.fixture(scope="module")
def with_reading(tmp_path_factory):
    """The session's small run again with ``--paper-reading --seeds 2``: the folder it wrote."""
    out = tmp_path_factory.mktemp("reproduce") / "reading"
    argv = ["reproduce", "--out", str(out), *SMALL_REPRODUCE, "--paper-reading", "--seeds", "2"]
    result = CliRunner().invoke(app, argv)
    assert result.exit_code == 0, result.output
    return out


@pytest.mark.slow
@pytest.mark.xdist_group("small_reproduce")  # one worker runs the session's small run once
def test_reproduce_command_end_to_end(reproduced, with_reading, tmp_path):
    """The real pipeline, small: simulate, perceive, learn, evaluate, report; run twice, the
    second time with ``--paper-reading --seeds 2``: the same numbers and the same report, the
    paper's reading and a second world's spread beside them (one run for the three checks: each
    run is the whole pipeline)."""
    out = with_reading
    first = (reproduced / "report.md").read_text()
    assert "Co-occurrence prototypes equal Table II: **yes**" in first
    plain = json.loads((reproduced / "results.json").read_text())
    assert plain["settings"]["weights"] == [0.0, 0.2, 0.5, 1.0]
    assert plain["settings"]["n_learn"] == 20 and plain["settings"]["n_test"] == 20
    assert plain["settings"]["sensors"] == "icub" and plain["settings"]["test_objects"] == "as_learning"
    read = json.loads((out / "results.json").read_text())
    added = ("paper_reading", "seeds", "paper_confidence")  # the latter over the two worlds, not over one
    assert {k: v for k, v in read.items() if k not in added} == {
        k: v for k, v in plain.items() if k != "paper_confidence"}
    for name, spread in plain["paper_confidence"].items():  # this world's, with or without the paper's reading
        assert read["paper_confidence"][name]["per_seed"][0] == spread["per_seed"][0]
    # The same report, byte for byte, from the same numbers without what the options add.
    again = {k: v for k, v in read.items() if k not in added} | {"paper_confidence": plain["paper_confidence"]}
    write_report(again, tmp_path / "again")
    assert (tmp_path / "again" / "report.md").read_text() == first
    assert read["paper_reading"]["confidence"]["pairs"] == len(plain["perception_confidence"])
    report = (out / "report.md").read_text()
    assert "**The paper's reading: the prototypes learned on the features as perceived**" in report
    assert "`coconcepts reproduce --paper-reading` also learns" in first
    # The spread over two worlds: this one, read off the run, and the next one.
    spread = read["seeds"]
    assert spread["seeds"] == [SEED, SEED + 1]
    assert spread["per_seed"][0]["fig_5a"] == [p["overall"] for p in plain["fig_5a"]]
    assert len(spread["fig_5a"]["mean"]) == len(plain["settings"]["weights"]) == 4
    assert f"Seeds {SEED}, {SEED + 1} (mean ± standard deviation over the worlds)" in report
    # The figures at the paper's confidence are every run's, not --paper-reading's only.
    assert "### Figs. 5a and 5b at the paper's confidence (the hybrid reading)" in first
    assert list(plain["paper_confidence"]) == ["rms", "as_perceived"]
    assert all(spread["seeds"] == [SEED] for spread in plain["paper_confidence"].values())


def _hybrid_by_hand(learn, test, weights, seed, settings, reading) -> dict:
    """The hybrid probe measured directly: Fig. 5a (w_an = 0, ties by s_perc), Fig. 5b (the main
    job's corruptions of the nouns, w_na = 0, ties by the corrupted s_perc) and its confidence."""
    from coconcepts.evaluation.scoring import accuracies
    from coconcepts.experiments.paper_reading import HybridReading
    from coconcepts.experiments.reproduction import break_ties, corrupt_noun_scores
    from coconcepts.seeds import spawn_seeds

    hybrid = HybridReading.fit(learn, reading, relevance="rgng", w_an=0.2, w_na=0.2, random_state=seed)
    nouns, adjectives = hybrid.perceptual_scores(test.features)
    truth = (hybrid.vocabulary_, test.nouns.tolist(), test.poles, test.objects.tolist())
    curve = []
    for w in weights:
        combined = hybrid.combined_scores(nouns, adjectives, w_an=0.0, w_na=w)[1]
        curve.append(accuracies(nouns, break_ties(combined, adjectives), *truth)["adjectives"]["overall"])
    chosen = []  # s_perc of the chosen pole on every known (object, axis) pair
    for k, axis in enumerate(hybrid.vocabulary_.axes):
        chosen.extend(adjectives[test.poles[axis.name].notna().to_numpy(), 2 * k : 2 * k + 2].max(axis=1))
    named = np.asarray(hybrid.vocabulary_.nouns)[nouns.argmax(axis=1)] == test.nouns.to_numpy()
    truth = test.nouns.to_numpy()  # one row per simulated object
    corrupted_curves = []
    for k in range(settings["n_corruption_seeds"]):
        rng = np.random.default_rng([spawn_seeds(seed, 3)[2], k])
        corrupted = corrupt_noun_scores(nouns, settings["corruption_probability"], rng)
        row = []
        for w in weights:
            combined = break_ties(hybrid.combined_scores(corrupted, adjectives, w_an=w, w_na=0.0)[0], corrupted)
            row.append(np.mean(np.asarray(hybrid.vocabulary_.nouns)[combined.argmax(axis=1)] == truth))
        corrupted_curves.append(row)
    return {"fig_5a": curve, "fig_5b": np.mean(corrupted_curves, axis=0).tolist(), "median": np.median(chosen),
            "below": np.mean(np.asarray(chosen) < 0.625), "nouns": named.mean()}


@pytest.mark.slow
@pytest.mark.xdist_group("small_reproduce")  # one worker runs the session's small run once
def test_the_report_measures_the_hybrid_probe_s_figs_5a_and_5b(with_reading, tmp_path):
    """The report holds each hybrid reading's Figs. 5a and 5b over the run's worlds (here two,
    with ``--paper-reading``, which fits the as-perceived reading once for both uses): the
    numbers are a direct computation with HybridReading on this world (its features, written by
    the run) and on the next one (simulated again), and the report prints their mean and spread."""
    from coconcepts.data.table_io import read_table
    from coconcepts.experiments.paper_reading import AsPerceivedCoLearner
    from coconcepts.experiments.pipeline import simulated_table
    from coconcepts.experiments.scaled_reading import RmsCoLearner

    read = json.loads((with_reading / "results.json").read_text())
    weights = read["settings"]["weights"]
    worlds = [read_table(with_reading / "features.csv").split(),
              simulated_table(tmp_path / "next", seed=SEED + 1).split()]
    report = (with_reading / "report.md").read_text()
    assert "### Figs. 5a and 5b at the paper's confidence (the hybrid reading)" in report
    assert "a probe, not the main model" in report and '`docs/world.md` ("The calibration met"' in report
    k = weights.index(0.2)
    for name, reading, label in (("rms", RmsCoLearner, "features divided by their root mean square, not centred"),
                                 ("as_perceived", AsPerceivedCoLearner, "features as perceived (the paper's reading)")):
        by_hand = [_hybrid_by_hand(learn, test, weights, seed, read["settings"], reading)
                   for seed, (learn, test) in enumerate(worlds, start=SEED)]
        hybrid = read["paper_confidence"][name]
        assert hybrid["seeds"] == [SEED, SEED + 1]
        for measured, direct in zip(hybrid["per_seed"], by_hand, strict=True):
            assert measured["fig_5a"] == direct["fig_5a"]
            np.testing.assert_allclose(measured["fig_5b"], direct["fig_5b"], rtol=0, atol=1e-12)
            assert measured["median_s_perc"] == direct["median"] and measured["below_62_5"] == direct["below"]
            assert measured["nouns_s_perc"] == direct["nouns"]
        # Its nouns are the standardised model's, as the main job's own test nouns.
        assert hybrid["per_seed"][0]["nouns_s_perc"] == read["test_accuracy"]["s_perc"]["nouns"]
        # The same corruptions of the same nouns: at w_an = 0 the hybrid's Fig. 5b is the main job's.
        assert [s["fig_5b"][0] for s in hybrid["per_seed"]] == [s["fig_5b"][0] for s in read["seeds"]["per_seed"]]
        curves = np.array([d["fig_5a"] for d in by_hand])
        mean, std = curves.mean(axis=0), curves.std(axis=0)
        row = (f"| Fig. 5a, hybrid: {label} (adjectives, w_na) | {mean[0]:.1%} ± {std[0]:.1%} | {mean[k]:.1%} ± "
               f"{std[k]:.1%} | {mean[k] - mean[0]:+.1%} | {mean.max():.1%} at {weights[int(mean.argmax())]} | "
               f"{int(np.sum(curves[:, k] > curves[:, 0]))} of 2 |")
        assert row in report, row
        b = np.array([d["fig_5b"] for d in by_hand]).mean(axis=0)
        assert f"| Fig. 5b, hybrid: {label} (corrupted nouns, w_an) | {b[0]:.1%} ± " in report
        assert f"the corrupted nouns {100 * (b[k] - b[0]):+.1f} points at w_an = 0.2" in report
    # The two readings differ (the probe is not the same model twice).
    assert read["paper_confidence"]["rms"]["fig_5a"] != read["paper_confidence"]["as_perceived"]["fig_5a"]


@pytest.mark.slow
@pytest.mark.xdist_group("small_reproduce")  # one worker runs the session's small run once
def test_a_further_world_s_figures_are_the_full_runs(reproduced):
    """A further world of ``--seeds`` is learned and swept as the main job would: on the
    session's world (its features, written by the run), the half run gives the full run's
    Figs. 5a and 5b and perception's confidence."""
    from coconcepts.data.table_io import read_table
    from coconcepts.experiments.seeds_spread import main_seed_figures, seed_figures

    results = json.loads((reproduced / "results.json").read_text())
    s = results["settings"]
    learn, test = read_table(reproduced / "features.csv").split()
    half = seed_figures(
        learn, test, SEED, relevance=s["relevance"], weights=s["weights"], n_corruption_seeds=s["n_corruption_seeds"],
        probability=s["corruption_probability"], table_weight=s["table_weight"],
    )
    assert half == main_seed_figures(results)


@pytest.mark.slow
@pytest.mark.xdist_group("small_reproduce")  # one worker runs the session's small run once
def test_the_svm_of_reproduce_is_the_svm_of_evaluate(reproduced):
    # One SVM everywhere: the same features, the same seed, the same numbers in both commands.
    from coconcepts.data.table_io import read_table
    from coconcepts.evaluation import evaluate_table
    from coconcepts.evaluation.models import baseline_models

    results = json.loads((reproduced / "results.json").read_text())
    table = read_table(reproduced / "features.csv")
    evaluated = evaluate_table(table, models=baseline_models("svm"), random_state=SEED)
    svm = evaluated.models["SVM"]
    assert evaluated.settings["mode"] == "split"
    assert results["test_accuracy"]["svm"]["nouns"] == svm.nouns.mean
    for axis in evaluated.axes:
        assert results["test_accuracy"]["svm"]["adjectives"][axis] == svm.axes[axis].mean


def test_the_report_measures_departure_i_on_this_run(run):
    results, _ = run
    confidence = results["perception_confidence"]
    assert len(confidence) == sum(
        entry["pairs"] for name, entry in results["disagreement"].items() if name != "all"
    )
    assert all(0.5 <= p <= 1.0 for p in confidence)  # the chosen pole of a normalised pair


def test_the_report_reads_figs_5a_and_5b_whichever_way_they_go(run, tmp_path):
    """Which reading of Figs. 5a and 5b the report gives depends on the run's numbers, so on its
    seed (the suite's runs are at seed 0): this run's results with Fig. 5a lifted 10 points above
    its w = 0 and Fig. 5b flat read as the paper's, nouns helping adjectives."""
    import copy

    results = copy.deepcopy(run[0])
    first = results["fig_5a"][0]["overall"]
    for point in results["fig_5a"][1:]:
        point["overall"] = first + 0.1
    results["fig_5b"]["mean"] = [results["fig_5b"]["mean"][0]] * len(results["fig_5b"]["mean"])
    write_report(results, tmp_path)
    report = " ".join((tmp_path / "report.md").read_text().split())
    assert "10% more, as the paper reports" in report
    assert "nouns help adjectives more than adjectives help nouns, as the paper says" in report
