"""The report's '+', '-', '*' of Tables III and IV beside the paper's, in both readings of the features.

Per modality, the shares of '+', '-' and '*' of our prototypes (features standardised on the
learning set), of our relevance read with the sign of each feature as perceived, of the
prototypes learned on the features as perceived (``reproduce --paper-reading``,
:mod:`.paper_reading`) when the run has them, and of the strings the paper prints; then what
the paper's reading does to perception's confidence and to the test nouns.
"""

from __future__ import annotations

import numpy as np

from .report_departures import FLIP_AT_02
from .report_sections import pct, table

__all__ = ["label_shares_lines", "shares", "summed"]

#: The paper's Table VI: perception's confidence, the median and the share below 62.5% of its 25 values.
_PAPER_CONFIDENCE = "median 55%, 84% below 62.5%"


def shares(counts: dict) -> str:
    """``+ / - / *`` as shares of their total, '–' for none."""
    total = sum(counts.values())
    if not total:
        return "–"
    return " / ".join(f"{counts[symbol] / total:.0%}" for symbol in "+-*")


def summed(summary: dict, key: str, modality: str | None) -> dict:
    """The counts under ``key`` of every noun and adjective, in one modality or (None) all."""
    out = dict.fromkeys("+-*", 0)
    for table_key in ("nouns", "adjectives"):
        for entry in summary[table_key].values():
            for m, counts in entry[key].items():
                if modality is None or m == modality:
                    for symbol in "+-*":
                        out[symbol] += counts[symbol]
    return out


def label_shares_lines(results: dict) -> list[str]:
    """Markdown: shares of '+', '-', '*' per modality in each reading beside the paper's, and why they differ."""
    from .paper_prototypes import paper_label_counts

    summary = results["tables_iii_iv"]
    modalities = list(summary["modalities"])
    reading = results.get("paper_reading")
    paper = paper_label_counts()["all"]
    has_sign = all("counts_unstandardised" in e for e in summary["nouns"].values())
    rows = []
    for modality in [*modalities, None]:
        name = modality or "all"
        row = [name, shares(summed(summary, "counts", modality))]
        if has_sign:
            row.append(shares(summed(summary, "counts_unstandardised", modality)))
        if reading is not None:
            row.append(shares(summed(reading["tables_iii_iv"], "counts", modality)))
        row.append(shares(paper[name]) if name in paper else "–")
        rows.append(row)
    header = ["modality", "ours (standardised): + / - / *"]
    if has_sign:
        header.append("ours, signs as perceived: + / - / *")
    if reading is not None:
        header.append("learned as perceived (the paper's reading): + / - / *")
    header.append("paper (printed strings): + / - / *")
    lines = [
        "**Tables III and IV: '+', '-', '*' beside the paper's** (nouns and adjectives together)",
        "",
        *table(header, rows),
        "",
        "Ours are mostly '-' and '*' where the paper's are mostly '+': our features are standardised on the "
        "learning set, so '+' means above the population and every feature is '+' for some categories and "
        "'-' for others; the paper's features are not standardised (histogram bins, ranges and energies are "
        "positive), so a consistent feature is '+'. 'Signs as perceived' keeps our relevance and labels a "
        "relevant feature '+' where its mean as perceived (unstandardised) is positive. The paper's counts are "
        "of the strings its text prints, legible in part only (`coconcepts.experiments.paper_prototypes`).",
        "",
    ]
    if reading is None and "sensors" not in results["settings"]:
        return lines  # a feature table's run (`reproduce --data`): the option is the simulated world's
    if reading is None:
        return [
            *lines,
            "`coconcepts reproduce --paper-reading` also learns the prototypes (Algorithm 1, this run's seed) on "
            "the features as perceived, neither centred nor scaled, as the paper reads them, and adds their "
            "counts to this table and what that reading does to perception's confidence and to the test nouns.",
            "",
        ]
    return [*lines, *_reading_lines(results, reading, modalities)]


def _reading_lines(results: dict, reading: dict, modalities: list[str]) -> list[str]:
    ours_perc, theirs, confidence = results["test_accuracy"]["s_perc"], reading["test_s_perc"], reading["confidence"]
    ours = np.asarray(results.get("perception_confidence", []), dtype=float)
    ours_text = (
        f"median {pct(float(np.median(ours)))}, {np.mean(ours < FLIP_AT_02):.0%} below 62.5%" if len(ours) else "–"
    )
    sizes = ", ".join(f"{m} {reading['feature_size'][m]:.3g}" for m in modalities if m in reading["feature_size"])
    kept = []
    for m in modalities:
        counts = summed(reading["tables_iii_iv"], "counts", m)
        kept.append(f"{m} {1 - counts['*'] / max(sum(counts.values()), 1):.0%}")
    rows = [
        ["standardised (ours, every other table of this report)", pct(ours_perc["nouns"]),
         pct(ours_perc["adjectives"]["overall"]), ours_text],
        ["as perceived (the paper's reading, `--paper-reading`)", pct(theirs["nouns"]),
         pct(theirs["adjectives"]["overall"]),
         f"median {pct(confidence['median'])}, {pct(confidence['below_flip'])} below 62.5%"],
        ["paper", "100%", "not printed", _PAPER_CONFIDENCE + " (Table VI)"],
    ]
    return [
        "**The paper's reading: the prototypes learned on the features as perceived** (`--paper-reading`)",
        "",
        *table(["features as Algorithm 1 reads them", "test nouns, s_perc", "test adjectives, s_perc",
                "perception's confidence (chosen pole, test pairs)"], rows),
        "",
        "The same co-learner, seed and relevance rule, on the features neither centred nor scaled. Pooled in "
        "the features' own units, the (mean, spread) points of the large-valued features set Algorithm 1's "
        f"three clusters (the median |mean| of a modality's features here: {sizes}), and the small-valued ones "
        f"fall in '*' (the share of relevant (category, feature) pairs per modality: {', '.join(kept)}). "
        "`docs/world.md` measures both readings over five worlds.",
        "",
    ]
