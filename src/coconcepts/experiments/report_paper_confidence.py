"""The report's section on Figs. 5a and 5b at the paper's confidence (:mod:`.paper_confidence`)."""

from __future__ import annotations

from .paper_confidence import PAPER_CONFIDENCE_READINGS, targets_met
from .seeds_spread import SPREAD_HEADER, confidence_cells, main_seed_figures, spread_row, spread_summary

__all__ = ["paper_confidence_lines"]


def paper_confidence_lines(results: dict) -> list[str]:
    """Markdown: Figs. 5a and 5b of each hybrid reading beside the main model's, with its confidence.

    Nothing for results without them (a feature table's run).
    """
    from .report_sections import table

    readings = results.get("paper_confidence")
    if not readings:
        return []
    weights = results["settings"]["weights"]
    k = weights.index(0.2) if 0.2 in weights else 0
    ours = results.get("seeds") or spread_summary([main_seed_figures(results)], weights)
    first = next(iter(readings.values()))
    n = len(first["seeds"])
    seeds = ", ".join(str(s) for s in first["seeds"])
    worlds = f"Seeds {seeds} (mean ± standard deviation over the worlds)" if n > 1 else f"Seed {seeds} (this world)"
    names = {name: PAPER_CONFIDENCE_READINGS[name][1] for name in readings}
    rows = []
    for figure, what in (("fig_5a", "adjectives, w_na"), ("fig_5b", "corrupted nouns, w_an")):
        label = "Fig. 5a" if figure == "fig_5a" else "Fig. 5b"
        rows += [spread_row(f"{label}, hybrid: {names[name]} ({what})", spread[figure], k, n)
                 for name, spread in readings.items()]
        rows.append(spread_row(f"{label}, ours (the main model, as above)", ours[figure], k, n))
    lines = [
        "",
        "### Figs. 5a and 5b at the paper's confidence (the hybrid reading)",
        "",
        "The main model's perception is surer than the paper's (its confidence just above), because it reads "
        "Table I on standardised features (departure (a)); read without centring, perception is as unsure as "
        "the paper's Table VI shows, but names few nouns. So that the paper's effect is measured at the paper's "
        "confidence, the run also learns a probe, not the main model: the nouns' prototypes of the main model "
        "and the adjectives' learned on uncentred features, combined by Eqs. 4, 6 and 7 as one co-learner's "
        "(`coconcepts.experiments.paper_reading.HybridReading`: this run's seed, relevance rule and Table II), "
        "for two readings of the adjectives' features: "
        + "; ".join(f"`{name}`, the {text}" for name, text in names.items())
        + ". Figs. 5a and 5b are measured on each as above (Fig. 5a: w_an = 0, w_na swept, every known test "
        "(object, axis) pair, ties broken by s_perc; Fig. 5b: the same corruptions of the nouns as ours, w_na = "
        f"0, w_an swept), afterwards, never to choose. {worlds}:",
        "",
        *table(SPREAD_HEADER, rows),
        "",
        "Perception's confidence over the same worlds, the calibration's figures (the chosen pole's median s_perc, "
        "the test pairs below 62.5%, the test nouns by s_perc; the hybrid's nouns are the main model's; the "
        "paper's Table VI: 55%, 84%, 100%): ours {}, {}, {}.".format(*confidence_cells(ours)),
    ]
    for name, spread in readings.items():
        lines[-1] += " `{}`: {}, {}, {} (the targets drawn from Table VI: {}).".format(
            name, *confidence_cells(spread), targets_met(spread)
        )
    lines += ["", _gains(readings, ours, k, n)]
    lines[-1] += (
        " `docs/world.md` (\"The calibration met\", \"Uncentred but unit-free readings\") measures both over five "
        "worlds with the uncorrupted nouns as well (`python benchmarks/calibrate_world.py --reading hybrid-paper-rms "
        "--fig5a --fig5b`, `--reading hybrid`)."
    )
    return lines


def _gains(readings: dict, ours: dict, k: int, n: int) -> str:
    """What the noun's co-occurrence adds to each reading's adjectives, and the adjectives to the corrupted nouns."""
    said = []
    for name, spread in readings.items():
        a, b = spread["fig_5a"], spread["fig_5b"]
        said.append(
            f"`{name}`: the adjectives go from {a['mean'][0]:.1%} to {a['mean'][k]:.1%} at w_na = 0.2 "
            f"({100 * a['gain_at_0_2']:+.1f} points, higher in {a['seeds_0_2_beats_0']} of {n} worlds), the "
            f"corrupted nouns {100 * b['gain_at_0_2']:+.1f} points at w_an = 0.2"
        )
    o = ours["fig_5a"]
    said.append(
        f"ours: {o['mean'][0]:.1%} to {o['mean'][k]:.1%} ({100 * o['gain_at_0_2']:+.1f} points), the corrupted "
        f"nouns {100 * ours['fig_5b']['gain_at_0_2']:+.1f}"
    )
    start = {name: spread["fig_5a"]["mean"][0] for name, spread in readings.items()}
    gain = {name: spread["fig_5a"]["gain_at_0_2"] for name, spread in readings.items()}
    lowest, highest = min(start, key=start.get), max(start, key=start.get)
    follows = ""
    if lowest != highest and gain[lowest] > gain[highest]:
        follows = (
            f" At about the same confidence the reading whose adjectives start lower (`{lowest}`) gains more: what "
            "co-occurrence adds follows how often perception is wrong where the noun knows better, not how unsure "
            "perception is."
        )
    return "With the noun's help, " + "; ".join(said) + "." + follows
