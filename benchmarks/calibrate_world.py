"""Perception's uncertainty on the simulated test set, per sensor set: the calibration of ``icub``.

Run ``python benchmarks/calibrate_world.py [--seeds 5] [--sensors ideal,kinect,icub]``. For each
sensor set and seed it runs the first half of ``coconcepts reproduce`` (simulate the world,
perceive it, fit the co-learner with the seed ``reproduce`` gives it) and prints, on the
20 test objects:

* the median s_perc (Eq. 8, the pair normalised) of the pole perception chooses, over the test
  (object, axis) pairs with a known pole;
* the fraction of those pairs whose chosen pole has s_perc below 62.5%, the pairs Eq. 7 can
  turn over at w_na = 0.2;
* the test nouns named by s_perc (Eq. 5).

The targets of issue 25 come from the paper's Table VI, the one place it prints perception's
confidence: median 50-65%, at least 60% of the pairs below 62.5% (paper: 21 of 25, 84%), test
nouns at least 90% (paper: 100%). Fig. 5a is never looked at here: the sensor set is calibrated
on perception's confidence, and Fig. 5a is measured afterwards (``benchmarks/sensor_sets.py``).

``--paper-reading`` fits the co-learner on the features as perceived, neither centred nor
scaled (``coconcepts reproduce --paper-reading``, ``coconcepts.experiments.paper_reading``), in
place of the standardised one: the same figures for the paper's reading of the features.
``--params '{"pooled": false, "spread": "variance"}'`` fits it with other parameters (a probe of
another reading of Algorithm 1, docs/world.md). ``--fig5a`` adds, after the calibration's
figures, the test adjectives with co-occurrence (Eq. 7 at w_an = 0, w_na = 0, 0.2 and the best
of 0.1-1 by tenths; every known test (object, axis) pair, scored as ``evaluate`` scores): the
curve that is measured afterwards, never used to choose.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np

from coconcepts.concepts.colearner import CoLearner
from coconcepts.evaluation.scoring import accuracies
from coconcepts.experiments.learning_cv import quiet_fit
from coconcepts.experiments.paper_reading import AsPerceivedCoLearner
from coconcepts.experiments.pipeline import simulated_table
from coconcepts.experiments.tables import chosen_pole_confidence as confidences

#: Eq. 7 turns perception's pole over at w_na = 0.2 only below this s_perc.
FLIP_AT_02 = 0.625


def chosen_pole_confidence(model, test) -> tuple[np.ndarray, float]:
    """s_perc of perception's pole on every known test (object, axis) pair, and the noun accuracy."""
    noun_perc, _ = model.perceptual_scores(test.features)
    nouns = np.asarray(model.vocabulary_.nouns)[np.argmax(noun_perc, axis=1)]
    return np.asarray(confidences(model, test)), float(np.mean(nouns == test.nouns.to_numpy()))


#: The w_na of ``--fig5a``'s curve: 0, 0.1, ..., 1.
FIG5A_WEIGHTS = tuple(round(0.1 * k, 1) for k in range(11))


def measure(
    sensors: str, seed: int, jobs: int, learner: type[CoLearner] = CoLearner, params: dict | None = None
) -> dict:
    """The three figures for one sensor set and seed (the pipeline of ``coconcepts reproduce``),
    and the test adjectives' accuracy at each w_na of :data:`FIG5A_WEIGHTS` (``"curve"``)."""
    with tempfile.TemporaryDirectory() as folder:
        table = simulated_table(Path(folder), seed=seed, sensors=sensors, n_jobs=jobs)
    learn, test = table.split()
    # the co-learner's seed of the main job (and of `coconcepts fit --seed`): the world's seed
    chosen = {"relevance": "rgng", "w_an": 0.2, "w_na": 0.2} | dict(params or {})
    model = quiet_fit(learner(random_state=seed, **chosen), learn)
    confidence, nouns = chosen_pole_confidence(model, test)
    noun_perceptual, adjective_perceptual = model.perceptual_scores(test.features)
    curve = []
    for weight in FIG5A_WEIGHTS:
        noun_scores, adjective_scores = model.combined_scores(noun_perceptual, adjective_perceptual, w_an=0.0,
                                                              w_na=weight)
        scored = accuracies(noun_scores, adjective_scores, model.vocabulary_, test.nouns.tolist(), test.poles,
                            test.objects.tolist())
        curve.append(scored["adjectives"]["overall"])
    return {
        "median": float(np.median(confidence)),
        "below": float(np.mean(confidence < FLIP_AT_02)),
        "nouns": nouns,
        "pairs": len(confidence),
        "curve": curve,
    }


def _fig5a_cells(curve) -> list[str]:
    """At w_na = 0, at 0.2, and the best of the rest (the smallest w_na on a tie)."""
    best = 1 + int(np.argmax(curve[1:]))
    return [f"{curve[0]:.1%}", f"{curve[2]:.1%}", f"{curve[best]:.1%} at {FIG5A_WEIGHTS[best]:g}"]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--sensors", default="ideal,kinect,icub")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--paper-reading", action="store_true", help="The features as perceived (the paper's).")
    parser.add_argument("--params", type=json.loads, default=None, help="Other CoLearner parameters, as JSON.")
    parser.add_argument("--fig5a", action="store_true", help="Add the test adjectives' Fig. 5a, measured afterwards.")
    args = parser.parse_args()
    learner = AsPerceivedCoLearner if args.paper_reading else CoLearner
    header = ["sensors", "seed", "median s_perc of the chosen pole", "pairs below 62.5%", "test nouns s_perc"]
    if args.fig5a:
        header += ["adjectives at w_na = 0", "at 0.2", "best w_na > 0", "0.2 above 0"]
    if args.params:
        print(f"co-learner parameters: {args.params}")
    rows = []
    for sensors in args.sensors.split(","):
        figures = []
        for seed in range(args.seeds):
            start = time.perf_counter()
            figures.append(measure(sensors, seed, args.jobs, learner, args.params))
            f = figures[-1]
            rows.append([sensors, seed, f"{f['median']:.0%}", f"{f['below']:.0%}", f"{f['nouns']:.0%}"]
                        + ([*_fig5a_cells(f["curve"]), "yes" if f["curve"][2] > f["curve"][0] else "no"]
                           if args.fig5a else []))
            print(f"{sensors} seed {seed}: {time.perf_counter() - start:.1f} s", flush=True)
        mean = {key: np.mean([f[key] for f in figures]) for key in ("median", "below", "nouns")}
        curve = np.mean([f["curve"] for f in figures], axis=0)
        higher = sum(f["curve"][2] > f["curve"][0] for f in figures)
        rows.append([sensors, "mean", f"{mean['median']:.0%}", f"{mean['below']:.0%}", f"{mean['nouns']:.0%}"]
                    + ([*_fig5a_cells(curve), f"in {higher} of {len(figures)}"] if args.fig5a else []))
    rows.append(["paper, Table VI", "", "51-73% (its 25 values)", "84% (21 of 25)", "100%"])
    print("\n| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for row in rows:
        print("| " + " | ".join(str(c) for c in row) + " |")
    print("\nTargets (issue 25): median 50-65%, at least 60% below 62.5%, nouns at least 90%.")


if __name__ == "__main__":
    main()
