"""Sections of the reproduction reports on categories and objects (Tables III, IV, VI-VIII, disagreements)."""

from __future__ import annotations

import numpy as np

from ..data.vocabulary import Axis
from .report_labels import label_shares_lines
from .report_sections import axis_names, table

__all__ = [
    "N_SHOWN_OBJECTS",
    "disagreement_lines",
    "example_objects",
    "table_viii_lines",
    "tables_iii_iv_lines",
    "tables_vi_vii_lines",
]

N_SHOWN_OBJECTS = 5


def tables_iii_iv_lines(results: dict) -> list[str]:
    """Tables III and IV: the prototypes per modality, counted, their strongest features named."""
    summary = results["tables_iii_iv"]
    modalities = list(summary["modalities"])
    lines = [
        "## Tables III and IV: our noun and adjective prototypes, counted per modality",
        "",
        "Features per modality: " + ", ".join(f"{m} {n}" for m, n in summary["modalities"].items()) + ". "
        "A cell counts the features that are '+' / '-' / '*' (consistently above / below the population, "
        "inconsistent) for the category; 'strongest' names its relevant features whose mean lies farthest "
        "from the population's (standardised units).",
        "",
    ]
    for title, key in (
        ("Table III (nouns): ours, features '+' / '-' / '*' per modality", "nouns"),
        ("Table IV (adjectives): ours, features '+' / '-' / '*' per modality", "adjectives"),
    ):
        rows = []
        for name, entry in summary[key].items():
            cells = [
                "{+} / {-} / {*}".format(**{"+": c["+"], "-": c["-"], "*": c["*"]})
                for c in (entry["counts"][m] for m in modalities)
            ]
            strongest = ", ".join(
                f"{t['modality']}:{t['feature']} ({t['label']}{abs(t['mean']):.1f})" for t in entry["top"]
            )
            rows.append([name, *cells, strongest or "none relevant"])
        lines += [f"**{title}**", "", *table([key[:-1], *modalities, "strongest"], rows), ""]
    lines += label_shares_lines(results)
    strings = summary.get("strings")
    if strings:
        for title, key in (
            ("Table III in the paper's layout: our noun prototypes' strings", "nouns"),
            ("Table IV in the paper's layout: our adjective prototypes' strings", "adjectives"),
        ):
            rows = [[name, *[f"`{by[m]}`" for m in modalities]] for name, by in strings[key].items()]
            lines += [f"**{title}**", "", *table([key[:-1], *modalities], rows), ""]
    return lines


def example_objects(objects: list[dict], axes: list[str], n: int = N_SHOWN_OBJECTS) -> tuple[list[dict], dict]:
    """Test objects for Tables VI and VII: where co-occurrence changed a pole, right and wrong.

    Objects whose s_comb pole differs from the s_perc pole on some axis come first, taken in
    turn from those where a change put a pole right and those where it put one wrong (most
    changes first); the rest are filled with the first object of each noun, then in order.

    Returns
    -------
    chosen : list of dict
        The rows, each with ``changes`` (axis -> "fixed", "broken" or "changed").
    counts : dict
        ``objects``, ``changed_objects``, ``fixed`` and ``broken`` (object, axis) pairs.
    """
    marked, fixed, broken = [], 0, 0
    for row in objects:
        changes = {}
        for name in axes:
            axis = Axis.parse(name)
            perc, comb = (row[m]["adjectives"] for m in ("perceptual", "combined"))
            before, after = (
                axis.pick(perc[axis.first], perc[axis.second]),
                axis.pick(comb[axis.first], comb[axis.second]),
            )
            if before != after:
                truth = row["poles"].get(name)
                changes[name] = "changed" if truth is None else ("fixed" if after == truth else "broken")
        fixed += sum(v == "fixed" for v in changes.values())
        broken += sum(v == "broken" for v in changes.values())
        marked.append(row | {"changes": changes})
    fixes = sorted((r for r in marked if "fixed" in r["changes"].values()), key=lambda r: -len(r["changes"]))
    breaks = sorted(
        (r for r in marked if "broken" in r["changes"].values() and r not in fixes), key=lambda r: -len(r["changes"])
    )
    chosen: list[dict] = []
    for pair in zip(fixes + [None] * n, breaks + [None] * n, strict=False):
        chosen += [r for r in pair if r is not None and r not in chosen]
        if len(chosen) >= n or (len(chosen) >= len(fixes) + len(breaks)):
            break
    seen = {r["noun"] for r in chosen}
    for row in marked:
        if len(chosen) >= n:
            break
        if row["noun"] not in seen and row not in chosen:
            chosen.append(row)
            seen.add(row["noun"])
    chosen += [row for row in marked if row not in chosen][: max(n - len(chosen), 0)]
    counts = {
        "objects": len(objects),
        "changed_objects": sum(bool(r["changes"]) for r in marked),
        "fixed": fixed,
        "broken": broken,
    }
    return chosen[:n], counts


def _adjective_cell(row: dict, method: str, axis: str) -> str:
    parsed = Axis.parse(axis)
    scores = row[method]["adjectives"]
    pole = parsed.pick(scores[parsed.first], scores[parsed.second])
    text = f"{pole} ({scores[pole]:.0%})"
    return f"**{text}**" if row["poles"].get(axis) == pole else text


def _noun_cell(row: dict, method: str, noun: str) -> str:
    text = f"{row[method]['nouns'][noun]:.0%}"
    predicted = max(row[method]["nouns"], key=row[method]["nouns"].get)
    return f"**{text}**" if predicted == noun == row["noun"] else text


def _shown_nouns(row: dict, limit: int = 6) -> list[str]:
    nouns = list(row["perceptual"]["nouns"])
    if len(nouns) <= limit:
        return nouns
    keep = {row["noun"]}
    for method in ("perceptual", "combined", "svm"):
        scores = row[method]["nouns"]
        keep |= set(sorted(scores, key=scores.get, reverse=True)[:3])
    return [noun for noun in nouns if noun in keep]


def tables_vi_vii_lines(results: dict) -> list[str]:
    """Tables VI and VII for test objects where co-occurrence changed a pole."""
    s, axes = results["settings"], axis_names(results)
    shown, counts = example_objects(results["objects"], axes)
    label = [f"O{k} ({row['object']}, {row['noun']})" for k, row in enumerate(shown, 1)]
    lines = [
        f"## Table VI: our predicted adjectives of {len(shown)} test objects",
        "",
        f"At w_na = {s['table_weight']} co-occurrence changed the pole of {counts['fixed'] + counts['broken']} "
        f"(object, axis) pairs of {counts['changed_objects']} of the {counts['objects']} test rows: "
        f"{counts['fixed']} to the right pole, {counts['broken']} to a wrong one. The objects shown are chosen "
        "to show such changes (right and wrong, most changes first), then one of each noun; **bold** is right.",
        "",
    ]
    rows = []
    for k, row in enumerate(shown):
        for a, axis in enumerate(axes):
            mark = {"fixed": " (fixed)", "broken": " (broken)", "changed": " (changed)"}.get(
                row["changes"].get(axis), ""
            )
            rows.append(
                [
                    label[k] if a == 0 else "",
                    axis + mark,
                    *[_adjective_cell(row, m, axis) for m in ("perceptual", "combined", "svm")],
                ]
            )
    lines += table(["object", "axis", "s_perc", f"s_comb (w_na = {s['table_weight']})", "SVM"], rows)
    lines += ["", f"## Table VII: our noun confidences of the same {len(shown)} objects", ""]
    rows = []
    for k, row in enumerate(shown):
        for n, noun in enumerate(_shown_nouns(row)):
            rows.append(
                [
                    label[k] if n == 0 else "",
                    noun,
                    *[_noun_cell(row, m, noun) for m in ("perceptual", "combined", "svm")],
                ]
            )
    lines += table(["object", "noun", "s_perc", f"s_comb (w_an = {s['table_weight']})", "SVM"], rows)
    if len(s.get("nouns", [])) > 6:
        lines += ["", "With many nouns, each object shows its own noun and every method's three best."]
    return lines


def _ranking_text(ranked: list, limit: int = 5) -> str:
    groups: list[list] = []
    for noun, score in ranked:
        if groups and abs(groups[-1][0][1] - score) <= 1e-12:
            groups[-1].append((noun, score))
        else:
            groups.append([(noun, score)])
    parts, shown = [], 0
    for group in groups:
        if shown >= limit:
            parts.append("…")
            break
        parts.append(" = ".join(noun for noun, _ in group) + f" {group[0][1]:.0%}")
        shown += len(group)
    return " > ".join(parts)


def _yes(value: bool) -> str:
    return "yes" if value else "**no**"


def table_viii_lines(results: dict) -> list[str]:
    """Table VIII, scored strictly: ties never count as agreement."""
    games = results["table_viii"]
    order = (
        "tied nouns in `coconcepts guess`'s order (c_n, then its naive Bayes probability, then the vocabulary)"
        if results["settings"].get("tie_order") == "given"
        else "tied nouns in vocabulary order"
    )
    lines = [
        '## Table VIII: "What object is it?", our ranking beside the paper\'s',
        "",
        f"Nouns ranked by c_n (Eq. 6) over the given adjectives, from the learned Table II; '=' is a tie, {order}.",
        "",
    ]
    paper_rows = [g for g in games if "paper_top_two" in g]
    if paper_rows:
        rows, lenient = [], 0
        for game in paper_rows:
            agreement, ranked = game["agreement"], game["ranked"]
            second = sorted({score for _, score in ranked}, reverse=True)[:2][-1]
            lenient += all(dict(ranked)[n] >= second for n in game["paper_top_two"])
            paper = ", ".join(
                f"{n} ({c}%)" for n, c in zip(game["paper_top_two"], game["paper_confidences_percent"], strict=True)
            )
            rows.append(
                [
                    ", ".join(game["adjectives"]),
                    paper,
                    _ranking_text(ranked),
                    _yes(agreement["top"]),
                    _yes(agreement["pair"]),
                    _yes(agreement["order"]),
                ]
            )
        n = len(paper_rows)
        counts = {key: sum(g["agreement"][key] for g in paper_rows) for key in ("top", "pair", "order")}
        lines += table(["adjectives", "paper", "ours", "same top noun", "same pair", "exact order"], rows)
        lines += [
            "",
            f"Strictly: the same top noun in {counts['top']} of {n} rows, the same two nouns in {counts['pair']} of "
            f"{n}, in the paper's exact order in {counts['order']} of {n}. (The earlier count, the paper's nouns at or "
            f"above our second score, gives {lenient} of {n}; it passes any row where every noun ties.) The paper's "
            "percentages cannot come from Eq. 6 as printed (box 73% for four '+' adjectives), so only the nouns "
            "are compared.",
        ]
    data_rows = [g for g in games if "carriers" in g]
    if data_rows:
        rows = []
        for game in data_rows:
            carriers = ", ".join(f"{noun} {count}" for noun, count in list(game["carriers"].items())[:4])
            more = " …" if len(game["carriers"]) > 4 else ""
            rows.append(
                [
                    ", ".join(game["adjectives"]),
                    game["n_objects"],
                    carriers + more,
                    _ranking_text(game["ranked"], limit=4),
                    _yes(game["agreement"]["top"]),
                    _yes(game["agreement"]["carried"]),
                ]
            )
        lines += table(
            [
                "adjectives (most frequent in the data)",
                "objects",
                "their nouns",
                "ours",
                "our one top noun is their most common",
                "our top nouns all carry them",
            ],
            rows,
        )
        n = len(data_rows)
        tops, carried = (sum(g["agreement"][key] for g in data_rows) for key in ("top", "carried"))
        lines += [
            "",
            f"Our single best noun is the carriers' most common noun in {tops} of {n} combinations; every noun "
            f"tied at our top carries the combination in {carried} of {n}.",
        ]
    return lines


def disagreement_lines(results: dict) -> list[str]:
    """Where perception and the noun's co-occurrence disagree, and how far w_na must go to flip them."""
    data = results["disagreement"]
    total = data["all"]
    rows = []
    for name, entry in data.items():
        if name == "all":
            continue
        p = f"{np.median(entry['s_perc']):.0%}" if entry["s_perc"] else "–"
        w = f"{np.median(entry['flip_at']):.2f}" if entry["flip_at"] else "–"
        rows.append(
            [
                name,
                entry["pairs"],
                entry["informative"],
                entry["disagree"],
                entry["perception_right"],
                entry["cooccurrence_right"],
                p,
                w,
            ]
        )
    flips_by_02 = sum(w <= 0.2 for name, e in data.items() if name != "all" for w in e["flip_at"])
    return [
        "## Perception against co-occurrence: the test pairs where they disagree",
        "",
        f"Of the {total['pairs']} test (object, axis) pairs, co-occurrence (the pole Table II marks '+' for the "
        f"noun perception predicts) speaks on {total['informative']} and contradicts perception on "
        f"{total['disagree']}: perception is right on {total['perception_right']} of these, co-occurrence on "
        f"{total['cooccurrence_right']}. Eq. 7 turns perception's pole over once w_na > (2p - 1) / (2p), p its "
        f"s_perc: at w_na = 0.2 only where p < 62.5%, which holds for {flips_by_02} of the {total['disagree']}.",
        "",
        *table(
            [
                "axis",
                "pairs",
                "co-occurrence speaks",
                "disagree",
                "perception right",
                "co-occurrence right",
                "perception's s_perc (median)",
                "flips at w_na (median)",
            ],
            rows,
        ),
    ]
