"""The report's own list of where this reproduction departs from the paper, each measured where it can be.

Nine departures, (a) to (i), said in the report itself rather than only in docs/: how the
features are scaled, what Eq. 2's spread is, how '+', '-', '*' are named, the SVM's
configuration, which learning object carries which labels, where proprioception comes from,
whether nouns help adjectives more than the reverse (measured both ways), what s_comb at 0.2
does to the test nouns, and the paper's Table VI checked against Eq. 7 beside our s_perc.
"""

from __future__ import annotations

import numpy as np

from ..data.paper import paper_tables
from .report_sections import PAPER_BEST_WEIGHT, pct, table
from .tables import FLIP_AT_02

__all__ = ["FLIP_AT_02", "departure_lines", "relevance_balance", "svm_config_text", "table_vi_weights"]


def table_vi_weights() -> tuple[list[float], list[float]]:
    """The w_na each entry of the paper's Table VI implies under Eq. 7, and its s_perc values.

    With c in {0, 1} and the pair normalised, Eq. 7 gives ``(1 - w) p + w`` where the noun's
    co-occurrence backs perception's pole and ``(1 - w) p`` where it opposes it; so an entry
    whose pole is unchanged implies ``w = (s_comb - p) / (1 - p)`` if s_comb rose and
    ``w = 1 - s_comb / p`` if it fell. Entries whose pole changed or did not move are left out.

    Examples
    --------
    >>> weights, s_perc = table_vi_weights()
    >>> len(s_perc), round(float(np.median(weights)), 2)
    (25, 0.1)
    """
    weights, values = [], []
    for row in paper_tables()["table_VI_adjectives_percent"]["rows"]:
        for pole, percent in row["perceptual"].items():
            p = percent / 100
            values.append(p)
            combined = row["combined"].get(pole)
            if combined is None or combined == percent:
                continue
            c = combined / 100
            weights.append((c - p) / (1 - p) if c > p else 1 - c / p)
    return weights, values


def _gains(results: dict) -> dict:
    weights = results["settings"]["weights"]
    fig_a = [p["overall"] for p in results["fig_5a"]]
    fig_b, clean = results["fig_5b"]["mean"], results["fig_5b"]["clean"]
    k = weights.index(PAPER_BEST_WEIGHT) if PAPER_BEST_WEIGHT in weights else 0
    return {
        "a_best": max(fig_a[1:]) - fig_a[0] if len(fig_a) > 1 else 0.0,
        "a_02": fig_a[k] - fig_a[0],
        "b_best": max(fig_b[1:]) - fig_b[0] if len(fig_b) > 1 else 0.0,
        "b_02": fig_b[k] - fig_b[0],
        "clean_02": clean[k] - clean[0],
    }


def relevance_balance(results: dict) -> str:
    """What departure (a) does to each axis here, measured: each pole's learning examples and relevant features.

    Standardised, an axis' two poles of k and n - k learning objects have means with
    k mu_rare + (n - k) mu_common = 0 on every feature, so the common pole sits near the
    population's mean and Algorithm 1 leaves it few relevant features; Eq. 3 then puts an
    object near the prototype of few features. Empty when the run has no Tables III/IV.
    """
    adjectives = results.get("tables_iii_iv", {}).get("adjectives", {})
    counts = results.get("cooccurrence_counts", {})
    axes = results["settings"].get("axes", [])
    parts = []
    for axis in axes:
        poles = axis.split("-")
        if not all(p in adjectives for p in poles):
            continue
        described = []
        for pole in poles:
            objects = sum(int(row.get(pole, 0)) for row in counts.values())
            relevant = sum(c["+"] + c["-"] for c in adjectives[pole]["counts"].values())
            described.append(f"{pole} {relevant} ({objects} examples)")
        parts.append(", ".join(described))
    if not parts:
        return ""
    return (
        " Standardising also sets perception's confidence: a pole of few learning objects has a mean far "
        "from the population's, the common pole's is k / (n - k) of it, so Algorithm 1 leaves the common "
        "pole few relevant features and Eq. 3 puts an object near the prototype of few features. Relevant "
        f"features of each pole's prototype in this run (its learning examples in brackets): {'; '.join(parts)}. "
        "Prototypes learned on unstandardised features keep about as many for both poles (`docs/world.md` "
        "measures what that does to s_perc and to the nouns)."
    )


def svm_config_text(results: dict) -> str:
    """Departure (d) measured: the SVM's inner folds and its chosen (C, gamma) per target in this run.

    Empty when the run kept no configuration (a baseline without a grid, an older results file).

    Examples
    --------
    >>> svm_config_text({"svm_config": {"n_splits": {"noun": 4}, "best_params": {"noun": {"C": 10.0, "gamma": 0.1}}}})
    '; in this run: nouns 4 folds, C 10, gamma 0.1'
    """
    config = results.get("svm_config")
    if not config:
        return ""
    parts = []
    for target, folds in config["n_splits"].items():
        chosen = config["best_params"].get(target) or {}
        name = "nouns" if target == "noun" else target
        parts.append(", ".join([f"{name} {folds} folds", *(f"{key} {value:g}" for key, value in chosen.items())]))
    return "; in this run: " + "; ".join(parts)


def departure_lines(results: dict) -> list[str]:
    """Markdown: the nine departures (a)-(i), with this run's numbers where they are measured."""
    s, ta = results["settings"], results["test_accuracy"]
    g = _gains(results)
    weights_vi, paper_s = table_vi_weights()
    ours = np.asarray(results.get("perception_confidence", []), dtype=float)
    ours_text = (
        f"ours (the chosen pole of the {len(ours)} test pairs): median {pct(float(np.median(ours)))}, "
        f"{np.mean(ours < FLIP_AT_02):.0%} below 62.5%"
        if len(ours)
        else "ours: not measured in this run"
    )
    paper_below = float(np.mean(np.asarray(paper_s) < FLIP_AT_02))
    spread = s.get("spread", "std")
    if g["a_best"] > g["b_best"] + 1e-12:
        direction = "nouns help adjectives more than adjectives help nouns, as the paper says"
    elif g["b_best"] > g["a_best"] + 1e-12:
        direction = "here adjectives help (corrupted) nouns more than nouns help adjectives, the reverse of the paper"
    else:
        direction = "neither helps the other more"
    noun_change = ta["s_comb"]["nouns"] - ta["s_perc"]["nouns"]
    lines = [
        "## Where this run departs from the paper",
        "",
        "- **(a) Features standardised on the learning set.** Every feature is centred and scaled by the "
        "learning set's mean and standard deviation before prototypes are learned, so '+' and '-' mean "
        "above and below the population of learning objects; the paper's features are not standardised, "
        "and its '+' is a positive feature (see the counts under Tables III and IV)." + relevance_balance(results),
        f"- **(b) Eq. 2's spread.** Eq. 2 names the variance; the spread clustered here is the `{spread}` "
        "(standard deviation: in the same units as the mean, so |mu| / sigma is a consistency).",
        "- **(c) '+', '-', '*' named by a rule.** The paper assigns the three clusters by hand; here the "
        "cluster of lowest |mu| / sigma is '*', the higher of the other two '+', the lower '-' (a '+' "
        "cluster whose mean is not positive becomes '*'), and RGNG is stopped at three nodes "
        "(`max_nodes = 3`, the paper's recipe for a fixed number of clusters).",
        "- **(d) The SVM's configuration.** An RBF SVC on the standardised features; C in (1, 0.1, 10, 100) "
        "and gamma in (1, 0.1, 10) x 1/n_features chosen by inner grouped 5-fold cross-validation (fewer "
        "folds where a class has fewer learning objects)" + svm_config_text(results) + "; it "
        "predicts with its own decisions (one-vs-one votes), and Platt's sigmoid "
        "on cross-validated decision values gives its confidences only. The paper says only \"5-fold "
        "cross-validation\".",
        "- **(e) Which learning object carries which labels is ours.** Table I fixes each noun's totals per "
        "pole, not the combinations; ours are in `docs/world.md` (a pole goes to a noun's first objects "
        "on hard-soft and noisy-silent, its last on tall-short and thin-thick).",
        "- **(f) Proprioception from finger joints.** Sect. II-C counts \"two joints on iCub's arm\" while "
        "Sect. II-A takes \"the joint values of fingers\"; ours are the index and middle fingers' proximal "
        "flexions during the grasp (12 features, as the paper's).",
        f"- **(g) Nouns against adjectives, checked both ways.** Nouns help adjectives (Fig. 5a) by "
        f"{g['a_02']:+.0%} at w_na = 0.2 and {g['a_best']:+.0%} at the best w_na > 0; adjectives help "
        f"corrupted nouns (Fig. 5b) by {g['b_02']:+.0%} at w_an = 0.2 and {g['b_best']:+.0%} at the best "
        f"w_an > 0, and clean nouns by {g['clean_02']:+.0%} at 0.2: {direction}.",
        f"- **(h) s_comb at 0.2 and the test nouns.** With w_an = {s['table_weight']} the test nouns go from "
        f"{pct(ta['s_perc']['nouns'])} (s_perc) to {pct(ta['s_comb']['nouns'])} (s_comb), "
        f"{noun_change:+.0%}; the paper prints 100% for s_perc and no s_comb figure for the nouns.",
        f"- **(i) The paper's Table VI against Eq. 7.** Its 25 s_perc values have a median of "
        f"{pct(float(np.median(paper_s)))}, {paper_below:.0%} below 62.5%; {ours_text}. Read through Eq. 7 "
        f"(c in {{0, 1}}, the pair normalised), its s_comb values imply w_na = {np.median(weights_vi):.2f} "
        f"(median of {len(weights_vi)} entries, {min(weights_vi):.2f} to {max(weights_vi):.2f}), not the 0.2 "
        "the paper states for Tables VI and VII.",
    ]
    rows = [
        ["paper, Table VI (25 values)", pct(float(np.median(paper_s))), f"{paper_below:.0%}",
         f"{pct(min(paper_s))} to {pct(max(paper_s))}"],
    ]
    if len(ours):
        rows.append(
            ["ours, test pairs", pct(float(np.median(ours))), f"{np.mean(ours < FLIP_AT_02):.0%}",
             f"{pct(float(ours.min()))} to {pct(float(ours.max()))}"]
        )
    lines += ["", *table(["s_perc of the chosen pole", "median", "below 62.5%", "range"], rows)]
    return lines
