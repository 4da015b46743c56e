"""Sections of the reproduction reports on accuracy (Table V, the test set, Figs. 5a and 5b).

Shared by the simulated run and the run on a table;
each function takes the results of :func:`~.reproduction.run_reproduction` (and, for a table,
the folds of :mod:`.real_data`) and returns Markdown lines. The paper's own numbers come from
``paper_tables.json``; where the paper prints no number (its Fig. 5a is a picture), the text's
claim is quoted instead.
"""

from __future__ import annotations

import numpy as np

from ..data.paper import paper_tables

__all__ = [
    "PAPER_BEST_WEIGHT",
    "PAPER_TEST_NOUNS",
    "axis_names",
    "fig_5a_lines",
    "fig_5b_lines",
    "pct",
    "spread",
    "table",
    "table_v_lines",
    "test_accuracy_lines",
]

#: Where the paper's Fig. 5a peaks (its text: "w_na is taken as 0.2 where prediction
#: performance is maximized"), and its nouns' test accuracy with s_perc (Sect. III-A).
PAPER_BEST_WEIGHT, PAPER_TEST_NOUNS = 0.2, 1.0
_MARKS = (0.0, 0.1, 0.2, 0.3, 0.5, 0.8, 1.0)


def pct(value) -> str:
    """A share as a whole percentage, '–' for none."""
    return "–" if value is None or (isinstance(value, float) and np.isnan(value)) else f"{value:.0%}"


def spread(mean, std) -> str:
    """``mean ± std`` as percentages."""
    return "–" if mean is None or np.isnan(mean) else f"{mean:.0%} ± {std:.0%}"


def table(header: list[str], rows: list[list]) -> list[str]:
    """A Markdown table."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    return lines + ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]


def axis_names(results: dict) -> list[str]:
    return [name for name in results["test_accuracy"]["s_perc"]["adjectives"] if name != "overall"]


def table_v_lines(results: dict) -> list[str]:
    """Table V: learning-set accuracy, as fitted and cross-validated, beside the paper's."""
    tv, paper_v = results["table_v"], paper_tables()["table_V_learning_set_accuracy"]
    cv = tv.get("cv")
    header = ["", "s_perc, own data", "s_perc, CV", "SVM, own data", "SVM, CV", "paper s_perc", "paper SVM"]

    def cell(block, key):
        if block is None:
            return "–"
        return pct(block[key] if key == "nouns" else block["adjectives"]["overall"])

    rows = []
    for label, key in (("nouns", "nouns"), ("adjectives", "adjectives")):
        rows.append(
            [
                label,
                cell(tv["s_perc"], key),
                cell(cv and cv["s_perc"], key),
                cell(tv["svm"], key),
                cell(cv and cv["svm"], key),
                pct(paper_v[key]["s_perc"]),
                pct(paper_v[key]["svm"]),
            ]
        )
    folds = f"{cv['n_folds']}-fold grouped cross-validation of the learning part" if cv else "no cross-validation"
    return [
        "## Table V: accuracy on the learning set",
        "",
        *table(header, rows),
        "",
        f"'Own data': each model predicts the objects it was fitted on. 'CV': {folds} (by object, "
        "stratified by noun), each object predicted by models fitted without it. The paper calls Table V "
        'accuracy "on the training set" and trains its SVM "with 5-fold cross-validation"; which of the '
        "two its 90% / 88% are, it does not say. An SVM scored on its own data says little: it can fit "
        "its learning set perfectly.",
    ]


def test_accuracy_lines(results: dict, folds: dict | None = None) -> list[str]:
    """Accuracy on the test part, every method, with the paper's column."""
    ta, s = results["test_accuracy"], results["settings"]
    axes = axis_names(results)
    methods = (("s_perc", "s_perc"), (f"s_comb (w = {s['table_weight']})", "s_comb"), ("SVM", "svm"))
    rows = [
        [
            name,
            pct(ta[key]["nouns"]),
            pct(ta[key]["adjectives"]["overall"]),
            *[pct(ta[key]["adjectives"][a]) for a in axes],
        ]
        for name, key in methods
    ]
    rows.append(["paper, s_perc", pct(PAPER_TEST_NOUNS), "not printed", *["–" for _ in axes]])
    header = ["", "nouns", "adjectives", *axes]
    lines = ["## Accuracy on the test set, ours beside the paper's", "", *table(header, rows), ""]
    if folds is not None:
        ft = folds["test_accuracy"]
        rows = [
            [
                name,
                spread(ft[key]["mean"]["nouns"], ft[key]["std"]["nouns"]),
                spread(ft[key]["mean"]["overall"], ft[key]["std"]["overall"]),
                *[spread(ft[key]["mean"][a], ft[key]["std"][a]) for a in axes],
            ]
            for name, key in methods
        ]
        lines += [
            f"Over {folds['n_folds']} grouped folds of the whole table (mean ± std over folds):",
            "",
            *table(["", "nouns", "adjectives", *axes], rows),
            "",
        ]
    lines.append(
        "The paper: s_perc names 100% of the test nouns; it prints no test-set figure for the adjectives "
        "except the curve of Fig. 5a. Adjective accuracy counts each (object, axis) pair with a known pole once."
    )
    return lines


def _best(weights, values) -> tuple[float, float]:
    k = int(np.nanargmax(values))
    return weights[k], values[k]


def fig_5a_lines(results: dict, folds: dict | None = None) -> list[str]:
    """Fig. 5a: adjective accuracy against w_na, read against the paper's at a glance."""
    weights = results["settings"]["weights"]
    curve = [p["overall"] for p in results["fig_5a"]]
    best_w, best = _best(weights, curve)
    at = {w: curve[weights.index(w)] for w in (0.0, PAPER_BEST_WEIGHT, 1.0) if w in weights}
    rows = [
        ["at w_na = 0 (perception alone)", pct(at.get(0.0)), "not printed"],
        [f"at w_na = {PAPER_BEST_WEIGHT}", pct(at.get(PAPER_BEST_WEIGHT)), "the curve's best"],
        ["best", f"{pct(best)} at w_na = {best_w}", f"at w_na = {PAPER_BEST_WEIGHT}"],
        [
            "change from w_na = 0 to the best",
            f"{best - curve[0]:+.0%}",
            'a rise ("co-occurrence ... corrects wrong predictions")',
        ],
        ["at w_na = 1 (the noun alone)", pct(at.get(1.0)), "not printed"],
    ]
    header = ["Fig. 5a", "ours", "paper"]
    if folds is not None:
        mean = [p["overall"] for p in folds["fig_5a"]["mean"]]
        std = [p["overall"] for p in folds["fig_5a"]["std"]]
        fold_best_w, fold_best = _best(weights, mean)
        k0, k2 = 0, weights.index(PAPER_BEST_WEIGHT) if PAPER_BEST_WEIGHT in weights else 0
        fold_cells = [
            spread(mean[k0], std[k0]),
            spread(mean[k2], std[k2]),
            f"{pct(fold_best)} at w_na = {fold_best_w}",
            f"{fold_best - mean[0]:+.0%}",
            spread(mean[-1], std[-1]),
        ]
        header = ["Fig. 5a", "ours, the split", f"ours, {folds['n_folds']} folds (mean ± std)", "paper"]
        rows = [[r[0], r[1], c, r[2]] for r, c in zip(rows, fold_cells, strict=True)]
    lines = ["## Fig. 5a: adjective accuracy against w_na", "", "![Fig. 5a](fig5a.png)", "", *table(header, rows), ""]
    marks = [w for w in _MARKS if w in weights]
    axes = axis_names(results)
    per_axis = [[a, *[pct(results["fig_5a"][weights.index(w)][a]) for w in marks]] for a in axes]
    lines += table(
        ["w_na", *[str(w) for w in marks]],
        [["all axes", *[pct(curve[weights.index(w)]) for w in marks]], *per_axis],
    )
    lines += [
        "",
        "Ties of s_comb are broken by s_perc (at w_na = 1 the co-occurrence alone often gives both poles "
        "the same score; the first pole would otherwise take every such tie).",
    ]
    return lines


def fig_5b_lines(results: dict, folds: dict | None = None) -> list[str]:
    """Fig. 5b: noun accuracy against w_an with corrupted perception."""
    weights, s = results["settings"]["weights"], results["settings"]
    fb = results["fig_5b"]
    best_w, best = _best(weights, fb["mean"])
    rows = [
        ["no corruption, w_an = 0", pct(fb["clean"][0]), pct(PAPER_TEST_NOUNS)],
        [f"{s['corruption_probability']:.0%} corrupted, w_an = 0", spread(fb["mean"][0], fb["std"][0]), "not printed"],
        ["corrupted, best", f"{pct(best)} at w_an = {best_w}", "a rise, smaller than Fig. 5a's"],
        ["corrupted, w_an = 1", spread(fb["mean"][-1], fb["std"][-1]), "not printed"],
    ]
    lines = [
        f"## Fig. 5b: noun accuracy against w_an, {s['corruption_probability']:.0%} of perception corrupted",
        "",
        "![Fig. 5b](fig5b.png)",
        "",
        *table(["Fig. 5b (mean ± std over corruptions)", "ours", "paper"], rows),
        "",
    ]
    marks = [w for w in _MARKS if w in weights]
    rows = [
        ["mean", *[pct(fb["mean"][weights.index(w)]) for w in marks]],
        ["std", *[f"{fb['std'][weights.index(w)]:.2f}" for w in marks]],
        ["no corruption", *[pct(fb["clean"][weights.index(w)]) for w in marks]],
    ]
    if folds is not None:
        fm, fs = folds["fig_5b"]["mean"], folds["fig_5b"]["std"]
        rows.append(
            [
                f"{folds['n_folds']} folds, corrupted",
                *[spread(fm[weights.index(w)], fs[weights.index(w)]) for w in marks],
            ]
        )
    lines += table(["w_an", *[str(w) for w in marks]], rows)
    lines += [
        "",
        f"Each of {s['n_corruption_seeds']} corruptions replaces, with probability "
        f"{s['corruption_probability']}, every s_perc^n of a test object by 1 - s_perc^n. Ties of s_comb "
        "are broken by the (corrupted) s_perc, so the end of the curve keeps its spread.",
    ]
    return lines
