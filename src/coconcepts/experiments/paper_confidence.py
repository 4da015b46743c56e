"""Figs. 5a and 5b at the paper's confidence: the main model's nouns, the adjectives of an uncentred reading.

The main model standardises every feature (the report's departure (a)), and on the simulated
world that makes perception surer of itself than the paper's Table VI shows (``docs/world.md``,
"What sets the confidence"). Read without centring, perception is as unsure as the paper's, but
the nouns are lost. So every report on the simulated world also measures Figs. 5a and 5b on
:class:`~.paper_reading.HybridReading`: the nouns' prototypes of the main model and the
adjectives' of an uncentred reading, combined by Eqs. 4, 6 and 7 as one co-learner's, for each
of :data:`PAPER_CONFIDENCE_READINGS`:

* ``"rms"``: each feature divided by its root mean square over the learning set, not centred
  (:class:`~.scaled_reading.RmsCoLearner`: the paper's reading without its units), the reading
  whose confidence is nearest Table VI's (``docs/world.md``, "The calibration met");
* ``"as_perceived"``: the features as perceived, neither centred nor scaled (the paper's own
  reading, :class:`~.paper_reading.AsPerceivedCoLearner`).

:data:`CONFIDENCE_TARGETS` are the calibration's targets drawn from Table VI, and
:func:`targets_met` says in words which a reading's confidence meets.
"""

from __future__ import annotations

from ..concepts.colearner import CoLearner
from ..data.table import FeatureTable
from .paper_reading import AsPerceivedCoLearner, hybrid_figures
from .scaled_reading import RmsCoLearner

__all__ = ["CONFIDENCE_TARGETS", "PAPER_CONFIDENCE_READINGS", "paper_confidence_figures", "targets_met"]

#: The uncentred readings whose adjectives the hybrid takes, by name: the class, and how the
#: report names it. The first is the report's first row.
PAPER_CONFIDENCE_READINGS: dict[str, tuple[type[CoLearner], str]] = {
    "rms": (RmsCoLearner, "features divided by their root mean square, not centred"),
    "as_perceived": (AsPerceivedCoLearner, "features as perceived (the paper's reading)"),
}

#: Perception's confidence as the paper's Table VI prints it, the calibration's targets
#: (docs/world.md; ``benchmarks/calibrate_world.py``): the chosen pole's median s_perc within
#: (low, high), the share of test pairs below 62.5% at least, the test nouns by s_perc at least.
CONFIDENCE_TARGETS = {"median_s_perc": (0.50, 0.65), "below_62_5": 0.60, "nouns_s_perc": 0.90}


def paper_confidence_figures(
    model: CoLearner, learn: FeatureTable, test: FeatureTable, weights, corruptions: dict, *,
    fitted: dict[str, CoLearner] | None = None,
) -> dict[str, dict]:
    """Per reading of :data:`PAPER_CONFIDENCE_READINGS`, :func:`~.paper_reading.hybrid_figures`.

    Parameters
    ----------
    model : CoLearner
        The main model, fitted on ``learn``: its nouns, its parameters and seed for each reading.
    learn, test : FeatureTable
    weights : sequence of float
        The w_na of Fig. 5a and the w_an of Fig. 5b.
    corruptions : dict
        The main model's corruptions of Fig. 5b (``probability``, ``n_seeds``, ``seed``, ``n_jobs``).
    fitted : dict, optional
        A reading already fitted with ``model``'s parameters on ``learn``, by name (the paper's
        reading of ``--paper-reading``), not fitted again.

    Returns
    -------
    dict
        By reading name: Figs. 5a and 5b (``"fig_5a"``, ``"fig_5b"``) and perception's confidence.
    """
    fitted = fitted or {}
    return {
        name: hybrid_figures(model, test, weights, learn=learn, as_perceived=fitted.get(name), reading=reading,
                             corruptions=corruptions)
        for name, (reading, _) in PAPER_CONFIDENCE_READINGS.items()
    }


def targets_met(spread: dict) -> str:
    """Which of :data:`CONFIDENCE_TARGETS` the means over the worlds of ``spread`` meet, in words.

    Examples
    --------
    >>> spread = {"median_s_perc": {"mean": 0.58}, "below_62_5": {"mean": 0.79}, "nouns_s_perc": {"mean": 0.86}}
    >>> targets_met(spread)
    'median 50-65%: 58%, met; at least 60% below 62.5%: 79%, met; nouns at least 90%: 86%, missed: 2 of 3 met'
    """
    low, high = CONFIDENCE_TARGETS["median_s_perc"]
    median, below, nouns = (spread[key]["mean"] for key in ("median_s_perc", "below_62_5", "nouns_s_perc"))
    checks = [
        (f"median 50-65%: {median:.0%}", low <= median <= high),
        (f"at least 60% below 62.5%: {below:.0%}", below >= CONFIDENCE_TARGETS["below_62_5"]),
        (f"nouns at least 90%: {nouns:.0%}", nouns >= CONFIDENCE_TARGETS["nouns_s_perc"]),
    ]
    met = sum(ok for _, ok in checks)
    said = "; ".join(f"{text}, {'met' if ok else 'missed'}" for text, ok in checks)
    return f"{said}: {'all three met' if met == 3 else f'{met} of 3 met'}"
