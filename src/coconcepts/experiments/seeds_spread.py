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
from .paper_confidence import paper_confidence_figures
from .reproduction import fig_5a_curve, fig_5b_curves
from .tables import FLIP_AT_02, perception_figures

__all__ = ["SPREAD_HEADER", "confidence_cells", "main_seed_figures", "seed_figures", "spread_lines", "spread_row",
           "spread_summary"]


def _figures(model, test, weights, n_corruption_seeds, probability, corruption_seed, n_jobs) -> dict:
    per_seed, _ = fig_5b_curves(model, test, weights, probability, n_corruption_seeds, corruption_seed, n_jobs=n_jobs)
    return {
        "fig_5a": [p["overall"] for p in fig_5a_curve(model, test, weights)],
        "fig_5b": per_seed.mean(axis=0).tolist(),
    } | perception_figures(model, test)


def seed_figures(
    learn, test, seed: int, *, relevance: str, weights, n_corruption_seeds: int, probability: float,
    table_weight: float, n_jobs: int = 1, paper_confidence: bool = False,
) -> dict:
    """Figs. 5a, 5b (its corruptions' mean) and perception's confidence on the world of ``seed``.

    ``learn`` and ``test`` are that world's tables; the co-learner and the corruptions get the
    seeds the main job's :func:`~.reproduction.run_reproduction` would give them (the
    co-learner ``seed`` itself, as ``coconcepts fit --seed``). ``paper_confidence`` adds
    ``"paper_confidence"``: :func:`~.paper_confidence.paper_confidence_figures` of this
    co-learner (the report's figures at the paper's confidence).
    """
    model_seed, (_, _, corruption_seed) = seed, spawn_seeds(seed, 3)
    model = quiet_fit(
        CoLearner(relevance=relevance, w_an=table_weight, w_na=table_weight, random_state=model_seed), learn
    )
    figures = {"seed": seed} | _figures(model, test, weights, n_corruption_seeds, probability, corruption_seed, n_jobs)
    if paper_confidence:
        corruptions = {"probability": probability, "n_seeds": n_corruption_seeds, "seed": corruption_seed,
                       "n_jobs": n_jobs}
        by_reading = paper_confidence_figures(model, learn, test, weights, corruptions)
        figures["paper_confidence"] = {name: {"seed": seed} | f for name, f in by_reading.items()}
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


def spread_row(name: str, f: dict, k: int, n: int) -> list[str]:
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


SPREAD_HEADER = ["", "at w = 0", "at w = 0.2", "0.2 minus 0", "peak of the mean curve", "seeds where 0.2 beats 0",
                 "each seed's peak"]


def confidence_cells(spread: dict) -> tuple[str, str, str]:
    """Perception's confidence over the worlds of ``spread``, mean ± std (the values, over one world):
    the chosen pole's median s_perc, the test pairs below 62.5%, the test nouns by s_perc."""
    from .report_sections import pct

    def cell(key: str) -> str:
        value = spread[key]
        return f"{pct(value['mean'])} ± {pct(value['std'])}" if len(spread["seeds"]) > 1 else pct(value["mean"])

    return cell("median_s_perc"), cell("below_62_5"), cell("nouns_s_perc")


def spread_lines(results: dict) -> list[str]:
    """Markdown: Figs. 5a and 5b over the seeds (or a line saying the run has one world only)."""
    from .report_sections import table

    spread = results.get("seeds")
    title = "## Figs. 5a and 5b over several worlds"
    if not spread:
        return [
            title,
            "",
            "This run has one world (one seed). `coconcepts reproduce --seeds 5` adds the mean and spread of "
            "Figs. 5a and 5b over five worlds; `docs/world.md` gives them for every sensor set "
            "(`python benchmarks/sensor_sets.py`).",
        ]
    weights = results["settings"]["weights"]
    k = weights.index(0.2) if 0.2 in weights else 0
    n = len(spread["seeds"])
    rows = [
        spread_row(name, spread[figure], k, n)
        for name, figure in (("Fig. 5a (adjectives, w_na)", "fig_5a"), ("Fig. 5b (corrupted nouns, w_an)", "fig_5b"))
    ]
    return [
        title,
        "",
        f"Seeds {', '.join(str(s) for s in spread['seeds'])} (mean ± standard deviation over the worlds):",
        "",
        *table(SPREAD_HEADER, rows),
        "",
        "Perception's confidence over the same worlds: the chosen pole's median s_perc {}, {} of the test pairs "
        "below 62.5%, test nouns by s_perc {} (the paper's Table VI: 55%, 84%, and 100% of the nouns).".format(
            *confidence_cells(spread)
        ),
    ]
