"""Fig. 5a and 5b of the paper as PNG files (matplotlib, Agg backend).

Both mark the paper's best weight (0.2, from its text; its figures' values are not printed) so
that a curve can be read against the paper's at a glance; a run over folds (``results["folds"]``)
adds the folds' mean ± std as a band.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

from ..data.atomic import atomic_write

__all__ = ["plot_fig_5a", "plot_fig_5b"]

#: The paper's best co-occurrence weight ("w_na is taken as 0.2 where prediction performance is
#: maximized").
PAPER_BEST_WEIGHT = 0.2


def _save(figure, path: Path) -> None:
    with atomic_write(path, "wb") as handle:
        figure.savefig(handle, format="png", dpi=130, bbox_inches="tight", metadata={"Software": None})
    plt.close(figure)


#: The hybrid readings' curves: colour and line style, by reading (:mod:`.paper_confidence`).
_HYBRID_STYLE = {"rms": ("tab:green", "-."), "as_perceived": ("tab:olive", ":")}


def _plot_hybrid(axes, results: dict, figure: str) -> None:
    """Each hybrid reading's mean curve over the run's worlds (the figure at the paper's confidence), if any."""
    for name, spread in (results.get("paper_confidence") or {}).items():
        if figure not in spread:
            continue
        n = len(spread["seeds"])
        worlds = f"mean of {n} worlds" if n > 1 else "this world"
        colour, style = _HYBRID_STYLE.get(name, ("tab:gray", "--"))
        axes.plot(results["settings"]["weights"], spread[figure]["mean"], color=colour, lw=2, ls=style,
                  label=f"paper's confidence: hybrid {name} ({worlds})")


def plot_fig_5a(results: dict, path: Path) -> None:
    """Adjective accuracy on the test set against w_na (Fig. 5a), per axis and overall."""
    weights = results["settings"]["weights"]
    figure, axes = plt.subplots(figsize=(6.4, 4.0))
    axis_names = [name for name in results["fig_5a"][0] if name != "overall"]
    for name in axis_names:
        axes.plot(weights, [point[name] for point in results["fig_5a"]], lw=1, alpha=0.6, label=name)
    folds = results.get("folds")
    overall = [p["overall"] for p in results["fig_5a"]]
    axes.plot(weights, overall, color="black", lw=2.5, label="all axes" + (", the split" if folds else ""))
    if folds is not None:
        mean = [p["overall"] for p in folds["fig_5a"]["mean"]]
        std = [p["overall"] for p in folds["fig_5a"]["std"]]
        axes.fill_between(
            weights,
            [m - d for m, d in zip(mean, std, strict=True)],
            [m + d for m, d in zip(mean, std, strict=True)],
            color="black",
            alpha=0.15,
            label=f"all axes, {folds['n_folds']} folds (mean ± std)",
        )
        axes.plot(weights, mean, color="black", lw=1.2, ls="--")
    _plot_hybrid(axes, results, "fig_5a")
    axes.axvline(PAPER_BEST_WEIGHT, color="tab:red", ls=":", lw=1.2, label="paper's best ($w_{na}$ = 0.2)")
    axes.set_xlabel("$w_{na}$ (weight of the noun's co-occurrence, Eq. 7)")
    axes.set_ylabel("adjective accuracy, test set")
    axes.set_ylim(0, 1.02)
    axes.set_title("Fig. 5a: adjective prediction")
    axes.legend(fontsize=7 if len(axis_names) > 5 else 8, loc="lower left", ncol=2 if len(axis_names) > 5 else 1)
    axes.grid(alpha=0.3)
    _save(figure, path)


def plot_fig_5b(results: dict, path: Path) -> None:
    """Noun accuracy against w_an with 40% of the perceptual noun scores corrupted (Fig. 5b)."""
    weights = results["settings"]["weights"]
    curve = results["fig_5b"]
    mean, std = curve["mean"], curve["std"]
    figure, axes = plt.subplots(figsize=(6.4, 4.0))
    axes.fill_between(weights, curve["min"], curve["max"], color="tab:blue", alpha=0.12, label="min–max over seeds")
    axes.fill_between(
        weights,
        [m - s for m, s in zip(mean, std, strict=True)],
        [m + s for m, s in zip(mean, std, strict=True)],
        color="tab:blue",
        alpha=0.3,
        label="mean ± std",
    )
    axes.plot(
        weights, mean, color="tab:blue", lw=2.5, label=f"corrupted ({results['settings']['n_corruption_seeds']} seeds)"
    )
    axes.plot(weights, curve["clean"], color="black", ls="--", lw=1.2, label="no corruption")
    _plot_hybrid(axes, results, "fig_5b")
    axes.axhline(1.0, color="tab:red", ls=":", lw=1.2, label="paper, no corruption (100%)")
    axes.set_xlabel("$w_{an}$ (weight of the adjectives' co-occurrence, Eq. 4)")
    axes.set_ylabel("noun accuracy, test set")
    axes.set_ylim(0, 1.02)
    axes.set_title(f"Fig. 5b: noun prediction, {results['settings']['corruption_probability']:.0%} corrupted")
    axes.legend(fontsize=8, loc="lower right")
    axes.grid(alpha=0.3)
    _save(figure, path)
