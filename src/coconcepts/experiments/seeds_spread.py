"""Figs. 5a and 5b and perception's confidence over several worlds, for the report's spread.

``coconcepts reproduce --seeds N`` runs the whole experiment on the world of ``--seed`` and,
for each of the next ``N - 1`` seeds, only what these figures need: simulate and perceive that
world, fit the co-learner (with the seed streams :func:`~.reproduction.run_reproduction` gives
it), and sweep Figs. 5a and 5b. :func:`seed_figures` is one such world; :func:`spread_summary`
puts the seeds together.
"""

from __future__ import annotations

import numpy as np

from ..concepts.colearner import CoLearner
from ..seeds import spawn_seeds
from .learning_cv import quiet_fit
from .paper_reading import hybrid_figures
from .reproduction import fig_5a_curve, fig_5b_curves
from .tables import FLIP_AT_02, perception_figures

__all__ = ["CONFIDENCE_TARGETS", "hybrid_lines", "main_seed_figures", "seed_figures", "spread_lines", "spread_summary"]


def _figures(model, test, weights, n_corruption_seeds, probability, corruption_seed, n_jobs) -> dict:
    per_seed, _ = fig_5b_curves(model, test, weights, probability, n_corruption_seeds, corruption_seed, n_jobs=n_jobs)
    return {
        "fig_5a": [p["overall"] for p in fig_5a_curve(model, test, weights)],
        "fig_5b": per_seed.mean(axis=0).tolist(),
    } | perception_figures(model, test)


def seed_figures(
    learn, test, seed: int, *, relevance: str, weights, n_corruption_seeds: int, probability: float,
    table_weight: float, n_jobs: int = 1, hybrid: bool = False,
) -> dict:
    """Figs. 5a, 5b (its corruptions' mean) and perception's confidence on the world of ``seed``.

    ``learn`` and ``test`` are that world's tables; the co-learner and the corruptions get the
    seeds the main job's :func:`~.reproduction.run_reproduction` would give them (the
    co-learner ``seed`` itself, as ``coconcepts fit --seed``). ``hybrid`` adds ``"hybrid"``:
    :func:`~.paper_reading.hybrid_figures` of this co-learner and the paper's reading of the
    same parameters (the report's figures at the paper's confidence).
    """
    model_seed, (_, _, corruption_seed) = seed, spawn_seeds(seed, 3)
    model = quiet_fit(
        CoLearner(relevance=relevance, w_an=table_weight, w_na=table_weight, random_state=model_seed), learn
    )
    figures = {"seed": seed} | _figures(model, test, weights, n_corruption_seeds, probability, corruption_seed, n_jobs)
    if hybrid:
        corruptions = {"probability": probability, "n_seeds": n_corruption_seeds, "seed": corruption_seed,
                       "n_jobs": n_jobs}
        figures["hybrid"] = {"seed": seed} | hybrid_figures(model, test, weights, learn=learn, corruptions=corruptions)
    return figures


def main_seed_figures(results: dict) -> dict:
    """The same figures, read from the full run's results."""
    confidence = np.asarray(results["perception_confidence"])
    return {
        "seed": results["settings"]["seed"],
        "fig_5a": [p["overall"] for p in results["fig_5a"]],
        "fig_5b": list(results["fig_5b"]["mean"]),
        "median_s_perc": float(np.median(confidence)),
        "below_62_5": float(np.mean(confidence < FLIP_AT_02)),
        "nouns_s_perc": results["test_accuracy"]["s_perc"]["nouns"],
    }


def spread_summary(per_seed: list[dict], weights, figures=("fig_5a", "fig_5b")) -> dict:
    """Mean and spread over seeds, where each of ``figures`` peaks, and in how many seeds w = 0.2 beats w = 0."""
    weights = list(weights)
    k = weights.index(0.2) if 0.2 in weights else 0
    out: dict = {"seeds": [s["seed"] for s in per_seed], "per_seed": per_seed}
    for figure in figures:
        curves = np.asarray([s[figure] for s in per_seed], dtype=float)
        mean = curves.mean(axis=0)
        out[figure] = {
            "mean": mean.tolist(),
            "std": curves.std(axis=0).tolist(),
            "peak_weight": weights[int(np.argmax(mean))],
            "peaks": [weights[int(np.argmax(c))] for c in curves],
            "gain_at_0_2": float(mean[k] - mean[0]),
            "seeds_0_2_beats_0": int(np.sum(curves[:, k] > curves[:, 0] + 1e-12)),
        }
    for key in ("median_s_perc", "below_62_5", "nouns_s_perc"):
        values = [s[key] for s in per_seed]
        out[key] = {"mean": float(np.mean(values)), "std": float(np.std(values))}
    return out


def _row(name: str, f: dict, k: int, n: int) -> list[str]:
    """A row of the spread tables: one figure's mean (± std over ``n`` worlds) at w = 0 and 0.2, and its peaks."""
    def cell(i: int) -> str:
        return f"{f['mean'][i]:.1%} ± {f['std'][i]:.1%}" if n > 1 else f"{f['mean'][i]:.1%}"

    return [
        name,
        cell(0),
        cell(k),
        f"{f['gain_at_0_2']:+.1%}",
        f"{max(f['mean']):.1%} at {f['peak_weight']}",
        f"{f['seeds_0_2_beats_0']} of {n}",
        ", ".join(str(w) for w in f["peaks"]),
    ]


_HEADER = ["", "at w = 0", "at w = 0.2", "0.2 minus 0", "peak of the mean curve", "seeds where 0.2 beats 0",
           "each seed's peak"]


def _confidence(spread: dict) -> tuple[str, str, str]:
    """Perception's confidence over the worlds of ``spread``, mean ± std (the values, over one world):
    the chosen pole's median s_perc, the test pairs below 62.5%, the test nouns by s_perc."""
    from .report_sections import pct

    def cell(key: str) -> str:
        value = spread[key]
        return f"{pct(value['mean'])} ± {pct(value['std'])}" if len(spread["seeds"]) > 1 else pct(value["mean"])

    return cell("median_s_perc"), cell("below_62_5"), cell("nouns_s_perc")


def spread_lines(results: dict) -> list[str]:
    """Markdown: Figs. 5a and 5b over the seeds (or a line saying the run has one world only), and
    the hybrid probe's where the run has them (:func:`hybrid_lines`)."""
    from .report_sections import table

    spread = results.get("seeds")
    title = "## Figs. 5a and 5b over several worlds"
    hybrid = hybrid_lines(results)
    if not spread:
        return [
            title,
            "",
            "This run has one world (one seed). `coconcepts reproduce --seeds 5` adds the mean and spread of "
            "Figs. 5a and 5b over five worlds; `docs/world.md` gives them for every sensor set "
            "(`python benchmarks/sensor_sets.py`).",
            *hybrid,
        ]
    weights = results["settings"]["weights"]
    k = weights.index(0.2) if 0.2 in weights else 0
    n = len(spread["seeds"])
    rows = [
        _row(name, spread[figure], k, n)
        for name, figure in (("Fig. 5a (adjectives, w_na)", "fig_5a"), ("Fig. 5b (corrupted nouns, w_an)", "fig_5b"))
    ]
    return [
        title,
        "",
        f"Seeds {', '.join(str(s) for s in spread['seeds'])} (mean ± standard deviation over the worlds):",
        "",
        *table(_HEADER, rows),
        "",
        "Perception's confidence over the same worlds: the chosen pole's median s_perc {}, {} of the test pairs "
        "below 62.5%, test nouns by s_perc {} (the paper's Table VI: 55%, 84%, and 100% of the nouns).".format(
            *_confidence(spread)
        ),
        *hybrid,
    ]


#: Perception's confidence as the paper's Table VI prints it, the targets of the calibration
#: (docs/world.md; ``benchmarks/calibrate_world.py``): the chosen pole's median s_perc, the share of
#: test pairs below 62.5% at least, the test nouns by s_perc at least.
CONFIDENCE_TARGETS = {"median_s_perc": (0.50, 0.65), "below_62_5": 0.60, "nouns_s_perc": 0.90}


def _targets_met(spread: dict) -> str:
    """Which of :data:`CONFIDENCE_TARGETS` the means over the worlds of ``spread`` meet, in words."""
    low, high = CONFIDENCE_TARGETS["median_s_perc"]
    median, below, nouns = (spread[key]["mean"] for key in ("median_s_perc", "below_62_5", "nouns_s_perc"))
    checks = [
        (f"median 50-65%: {median:.0%}", low <= median <= high),
        (f"at least 60% below 62.5%: {below:.0%}", below >= CONFIDENCE_TARGETS["below_62_5"]),
        (f"nouns at least 90%: {nouns:.0%}", nouns >= CONFIDENCE_TARGETS["nouns_s_perc"]),
    ]
    met = sum(ok for _, ok in checks)
    said = "; ".join(f"{text}, {'met' if ok else 'missed'}" for text, ok in checks)
    return f"{said}: {'all three met' if met == 3 else f'{met} of 3 met'}, on the mean over the worlds"


def hybrid_lines(results: dict) -> list[str]:
    """Markdown: Figs. 5a and 5b of the hybrid probe beside ours: the figures at the paper's confidence.

    Nothing for results without them (on a feature table, or written before they were measured)."""
    from .report_sections import table

    # Until 25 December 2026 the probe was --paper-reading's and its results lived there.
    hybrid = results.get("hybrid") or (results.get("paper_reading") or {}).get("hybrid")
    if hybrid is None:
        return []
    weights = results["settings"]["weights"]
    k = weights.index(0.2) if 0.2 in weights else 0
    n = len(hybrid["seeds"])
    ours = results.get("seeds") or spread_summary([main_seed_figures(results)], weights)
    h, o = hybrid["fig_5a"], ours["fig_5a"]
    rows = [_row("Fig. 5a, the hybrid (adjectives, w_na)", h, k, n),
            _row("Fig. 5a, ours (standardised, as above)", o, k, n)]
    if "fig_5b" in hybrid:  # results of before the hybrid's Fig. 5b have its Fig. 5a only
        rows += [_row("Fig. 5b, the hybrid (corrupted nouns, w_an)", hybrid["fig_5b"], k, n),
                 _row("Fig. 5b, ours (as above)", ours["fig_5b"], k, n)]
    seeds = ", ".join(str(s) for s in hybrid["seeds"])
    worlds = f"Seeds {seeds} (mean ± standard deviation over the worlds)" if n > 1 else f"Seed {seeds} (this world)"
    which = "above" if h["mean"][k] > o["mean"][0] else "below"
    lines = [
        "",
        "### Figs. 5a and 5b at the paper's confidence (the hybrid reading)",
        "",
        "The main model's perception is surer than the paper's (its confidence just above), because it reads "
        "Table I on standardised features (departure (a)); the paper's reading of the features (as perceived, "
        "neither centred nor scaled) gives perception the paper's confidence but names few nouns. So that the "
        "paper's effect is measured at the paper's confidence, the run also learns a probe, not the main model: "
        "the nouns' prototypes on the standardised features (the main model's), the adjectives' on the features "
        "as perceived, combined by Eqs. 4, 6 and 7 as one co-learner's "
        "(`coconcepts.experiments.paper_reading.HybridReading`: this run's seed, relevance rule and Table II). "
        "Figs. 5a and 5b are measured on it as above (Fig. 5a: w_an = 0, w_na swept, every known test (object, "
        "axis) pair, ties broken by s_perc; Fig. 5b: the same corruptions of the nouns as ours, w_na = 0, w_an "
        f"swept), afterwards, never to choose. {worlds}:",
        "",
        *table(_HEADER, rows),
        "",
        "The hybrid's perception over the same worlds, the calibration's figures: the chosen pole's median s_perc "
        "{}, {} of the test pairs below 62.5%, test nouns by s_perc {} (its nouns are ours by construction; ours: "
        "{}, {}, {}; the paper's Table VI: 55%, 84%, and 100% of the nouns).".format(
            *_confidence(hybrid), *_confidence(ours)
        ) + f" Against the targets drawn from Table VI ({_targets_met(hybrid)}).",
        "",
        f"With the noun's help the hybrid's adjectives gain {100 * h['gain_at_0_2']:+.1f} points at w_na = 0.2 "
        f"(0.2 beats 0 in {h['seeds_0_2_beats_0']} of {n} worlds), ours {100 * o['gain_at_0_2']:+.1f}; at 0.2 "
        f"they are {which} ours with no help ({h['mean'][k]:.1%} against {o['mean'][0]:.1%}).",
    ]
    if "fig_5b" in hybrid:
        hb, ob = hybrid["fig_5b"], ours["fig_5b"]
        lines[-1] += (
            f" The corrupted nouns gain {100 * hb['gain_at_0_2']:+.1f} points at w_an = 0.2 from the hybrid's "
            f"adjectives (0.2 beats 0 in {hb['seeds_0_2_beats_0']} of {n} worlds), {100 * ob['gain_at_0_2']:+.1f} "
            "from ours."
        )
    lines[-1] += (
        " `docs/world.md` (\"A hybrid probe\") measures it over five worlds with the uncorrupted nouns as well "
        "(`python benchmarks/calibrate_world.py --reading hybrid --fig5a --fig5b`)."
    )
    return lines
