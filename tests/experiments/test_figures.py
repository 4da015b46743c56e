"""Figs. 5a and 5b as pictures: the curve at the paper's confidence (the hybrid reading) where the run has it."""

from __future__ import annotations

import matplotlib.pyplot as plt
import pytest

from coconcepts.experiments.figures import _plot_hybrid

WEIGHTS = [0.0, 0.2, 0.5, 1.0]


def _results(seeds) -> dict:
    curve, other = {"mean": [0.6, 0.75, 0.8, 0.8]}, {"mean": [0.5, 0.5, 0.5, 0.5]}
    return {"settings": {"weights": WEIGHTS}, "paper_confidence": {
        "rms": {"seeds": seeds, "fig_5a": curve, "fig_5b": curve},
        "as_perceived": {"seeds": seeds, "fig_5a": other, "fig_5b": other}}}


@pytest.mark.parametrize("seeds, said", [([0, 1, 2], "mean of 3 worlds"), ([0], "this world")])
@pytest.mark.parametrize("figure", ["fig_5a", "fig_5b"])
def test_the_hybrid_s_mean_curve_is_drawn_and_named(seeds, said, figure):
    figure_, axes = plt.subplots()
    _plot_hybrid(axes, _results(seeds), figure)
    rms, as_perceived = axes.get_lines()
    assert list(rms.get_xdata()) == WEIGHTS and list(rms.get_ydata()) == [0.6, 0.75, 0.8, 0.8]
    assert list(as_perceived.get_ydata()) == [0.5] * 4
    assert rms.get_label() == f"paper's confidence: hybrid rms ({said})"
    assert as_perceived.get_label() == f"paper's confidence: hybrid as_perceived ({said})"
    plt.close(figure_)


def test_nothing_is_drawn_without_the_hybrid():
    # a feature table's run, or results written before every report measured the hybrid
    figure, axes = plt.subplots()
    _plot_hybrid(axes, {"settings": {"weights": WEIGHTS}}, "fig_5a")
    only_5a = {"rms": {"seeds": [0], "fig_5a": {"mean": [0] * 4}}}
    _plot_hybrid(axes, {"settings": {"weights": WEIGHTS}, "paper_confidence": only_5a}, "fig_5b")
    assert axes.get_lines() == []
    plt.close(figure)
