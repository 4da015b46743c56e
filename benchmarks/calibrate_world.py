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

``--reading hybrid`` is a probe (docs/world.md): the nouns' prototypes on the standardised
features and the adjectives' on the features as perceived, combined by Eqs. 4, 6 and 7 as one
co-learner's (``coconcepts.experiments.paper_reading.HybridReading``: two co-learners of the
same parameters and seed, the nouns' s_perc of one, the adjectives' of the other, the
co-occurrence they share). ``--reading paper`` is ``--paper-reading``; ``--reading
standardised`` the default. ``--fig5b`` adds the test nouns with the adjectives' help on the
uncorrupted test set (Eq. 4 and 6 at w_na = 0, w_an = 0, 0.2 and the best of 0.1-1 by tenths):
the analogue of Fig. 5b without its corruption, measured afterwards as ``--fig5a`` is.

``--reading paper-units`` is another probe (docs/world.md): the paper's reading fitted on the
features converted to the units the paper's pipeline would plausibly have given them
(``coconcepts.experiments.paper_reading.in_icub_units``): every histogram bin times the number of
points of the object's own cloud (counts; read from the simulated recordings), the joints in
degrees, the fingertips in the taxels' whole counts (``tactile_counts`` per
``tactile_saturation_kpa`` of the sensor set), the dimensions in metres. ``--units '{"points":
"cap", "tactile_counts": false, "length_scale": 1000}'`` changes a choice: ``points`` "cloud"
(the default), "cap" (the sensor set's ``cloud_points`` for every object) or a number;
``degrees``, ``tactile_counts`` true or false; ``length_scale`` the dimensions' unit per metre.
``--labels`` adds, per seed, the shares of relevant (category, feature) pairs per modality and
the '+', '-', '*' shares of Tables III and IV (not for the hybrid).

``--reading paper-rms``, ``paper-mean-abs``, ``paper-modality-rms``, ``paper-group-rms`` and
``paper-block-rms`` are probes of uncentred but unit-free readings
(``coconcepts.experiments.scaled_reading``): centre 0, each feature divided by its root mean
square over the learning set, by its mean absolute value, by its modality's root mean square, by
its unit group's (each histogram, the dimensions, the MFCC ranges, each fingertip's or joint's
statistics, each variance), or by its histogram's (every other feature by its own). ``--reading
hybrid-paper-rms`` (and so on) takes the nouns' s_perc from the standardised co-learner and the
adjectives' from that reading, as ``--reading hybrid`` does from the paper's.

``--world '{"cup_handles": true}'`` simulates each sensor set with those fields of
``WorldParameters`` replaced (a world probe, docs/world.md; JSON, as ``--params`` takes the
co-learner's). ``--wrong-nouns`` lists, per seed, the test objects whose noun s_perc names
wrongly (``cup_05 -> cylinder``).
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np

from coconcepts.concepts.colearner import CoLearner
from coconcepts.data.recordings import find_recordings, read_recording
from coconcepts.experiments.learning_cv import quiet_fit
from coconcepts.experiments.paper_confidence import targets_met
from coconcepts.experiments.paper_reading import AsPerceivedCoLearner, HybridReading, in_icub_units
from coconcepts.experiments.pipeline import simulated_table, world_parameters
from coconcepts.experiments.report_labels import summed
from coconcepts.experiments.reproduction import fig_5a_curve, table_accuracies
from coconcepts.experiments.scaled_reading import SCALED_READINGS
from coconcepts.experiments.tables import perception_figures, prototype_summary

#: The w_na of ``--fig5a``'s curve: 0, 0.1, ..., 1.
FIG5A_WEIGHTS = tuple(round(0.1 * k, 1) for k in range(11))


#: The readings of ``--reading``: the co-learner, the paper's reading, the hybrid probe, the units probe,
#: the uncentred unit-free probes (``coconcepts.experiments.scaled_reading``) and a hybrid of each.
READINGS = ("standardised", "paper", "hybrid", "paper-units", *SCALED_READINGS,
            *(f"hybrid-{name}" for name in SCALED_READINGS))

#: The choices of ``--reading paper-units`` (``--units`` replaces them).
UNITS = {"points": "cloud", "degrees": True, "tactile_counts": True, "length_scale": 1.0}


def fit_reading(reading: str, learn, **params):
    """The model of ``reading`` fitted on ``learn``: a co-learner, or :class:`HybridReading`."""
    if reading == "hybrid":
        return HybridReading.fit(learn, **params)
    if reading.startswith("hybrid-"):  # the nouns standardised, the adjectives of a scaled reading
        return HybridReading.fit(learn, SCALED_READINGS[reading.removeprefix("hybrid-")], **params)
    learner = {"standardised": CoLearner, "paper": AsPerceivedCoLearner, "paper-units": AsPerceivedCoLearner,
               **SCALED_READINGS}[reading]
    return quiet_fit(learner(**params), learn)


def cloud_points(folder: Path) -> dict[str, int]:
    """The number of points of each object's cloud in the recordings under ``folder``."""
    return {(r := read_recording(f)).object_id: len(r.cloud) for f in find_recordings(folder)}


def units_tables(learn, test, points: dict[str, int], sensors: str, world: dict | None, units: dict | None):
    """``learn`` and ``test`` in the units of ``--reading paper-units`` (:data:`UNITS`, ``units`` replacing)."""
    chosen = UNITS | dict(units or {})
    parameters = world_parameters(sensors, world)  # the world the tables were simulated in
    # A sensor set of continuous readings (tactile_counts 0) stays in kPa.
    counted = chosen["tactile_counts"] and parameters.tactile_counts
    tactile = parameters.tactile_counts / parameters.tactile_saturation_kpa if counted else 1.0
    out = []
    for table in (learn, test):
        if chosen["points"] == "cloud":
            n = [points[str(o)] for o in table.objects]
        elif chosen["points"] == "cap":
            n = parameters.cloud_points
        else:
            n = float(chosen["points"])
        out.append(in_icub_units(table, n, degrees=chosen["degrees"], tactile_scale=tactile,
                                 length_scale=chosen["length_scale"]))
    return tuple(out)


def label_shares(model) -> dict:
    """Per modality the share of relevant (category, feature) pairs, and the '+', '-', '*' shares in all."""
    summary = prototype_summary(model)
    out = {}
    for modality in summary["modalities"]:
        counts = summed(summary, "counts", modality)
        out[modality] = 1 - counts["*"] / max(sum(counts.values()), 1)
    counts = summed(summary, "counts", None)
    total = sum(counts.values())
    return {"relevant": out, "symbols": {symbol: counts[symbol] / total for symbol in "+-*"}}


def measure(
    sensors: str, seed: int, jobs: int, learner: type[CoLearner] | str = CoLearner, params: dict | None = None,
    world: dict | None = None, units: dict | None = None,
) -> dict:
    """The three figures for one sensor set and seed (the pipeline of ``coconcepts reproduce``),
    the test adjectives' accuracy at each w_na of :data:`FIG5A_WEIGHTS` with w_an = 0 (``"curve"``)
    and the test nouns' at each w_an with w_na = 0 (``"noun_curve"``, uncorrupted), and the test
    objects whose noun s_perc names wrongly (``"wrong_nouns"``: id, true noun, named noun).
    ``learner`` is a co-learner class or a name of :data:`READINGS`; ``world`` replaces fields
    of the sensor set's ``WorldParameters``; ``units`` replaces :data:`UNITS` (``"paper-units"``).
    A co-learner's result adds ``"labels"`` (:func:`label_shares`)."""
    with tempfile.TemporaryDirectory() as folder:
        table = simulated_table(Path(folder), seed=seed, sensors=sensors, n_jobs=jobs, world=world)
        points = cloud_points(Path(folder)) if learner == "paper-units" else {}
    learn, test = table.split()
    if learner == "paper-units":
        learn, test = units_tables(learn, test, points, sensors, world, units)
    # the co-learner's seed of the main job (and of `coconcepts fit --seed`): the world's seed
    chosen = {"relevance": "rgng", "w_an": 0.2, "w_na": 0.2} | dict(params or {}) | {"random_state": seed}
    if isinstance(learner, str):
        model = fit_reading(learner, learn, **chosen)
    else:
        model = quiet_fit(learner(**chosen), learn)
    figures = perception_figures(model, test)  # as the report's (coconcepts.experiments.tables)
    # Scored as `evaluate` scores: a tie of s_comb (at w = 1) goes to the first pole or noun.
    curve = [point["overall"] for point in fig_5a_curve(model, test, FIG5A_WEIGHTS, tie_break=False)]
    noun_perceptual, adjective_perceptual = model.perceptual_scores(test.features)
    named = np.asarray(model.vocabulary_.nouns)[np.argmax(noun_perceptual, axis=1)]
    wrong = [(str(row), str(true), str(guess))
             for row, true, guess in zip(test.features.index, test.nouns, named, strict=True) if true != guess]
    noun_curve = []
    for weight in FIG5A_WEIGHTS:
        scores = model.combined_scores(noun_perceptual, adjective_perceptual, w_an=weight, w_na=0.0)
        noun_curve.append(table_accuracies(*scores, test, model)["nouns"])
    return {
        "labels": None if isinstance(model, HybridReading) else label_shares(model),
        "median": figures["median_s_perc"],
        "below": figures["below_62_5"],
        "nouns": figures["nouns_s_perc"],
        "curve": curve,
        "noun_curve": noun_curve,
        "wrong_nouns": wrong,
    }


def _fig5a_cells(curve) -> list[str]:
    """At w_na = 0, at 0.2, and the best of the rest (the smallest w_na on a tie)."""
    best = 1 + int(np.argmax(curve[1:]))
    return [f"{curve[0]:.1%}", f"{curve[2]:.1%}", f"{curve[best]:.1%} at {FIG5A_WEIGHTS[best]:g}"]


def _curve_cells(curve, higher) -> list[str]:
    """:func:`_fig5a_cells` and whether (or in how many seeds) 0.2 is above 0."""
    return [*_fig5a_cells(curve), higher]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--sensors", default="ideal,kinect,icub")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--reading", choices=READINGS, default=None,
                        help="standardised (the co-learner's), paper (as perceived); hybrid, paper-units, "
                             "paper-rms, paper-mean-abs, paper-modality-rms, paper-group-rms, paper-block-rms and "
                             "hybrid-<each>: probes (hybrid and hybrid-paper-rms: the report's).")
    parser.add_argument("--paper-reading", action="store_true", help="The features as perceived (the paper's).")
    parser.add_argument("--params", type=json.loads, default=None, help="Other CoLearner parameters, as JSON.")
    parser.add_argument("--world", type=json.loads, default=None,
                        help="WorldParameters fields replaced on top of each sensor set, as JSON (a world probe).")
    parser.add_argument("--units", type=json.loads, default=None,
                        help="The choices of --reading paper-units replaced, as JSON (see above).")
    parser.add_argument("--labels", action="store_true",
                        help="Per seed, the relevant pairs per modality and the '+', '-', '*' shares.")
    parser.add_argument("--wrong-nouns", action="store_true",
                        help="List the test objects whose noun s_perc names wrongly.")
    parser.add_argument("--fig5a", action="store_true", help="Add the test adjectives' Fig. 5a, measured afterwards.")
    parser.add_argument("--fig5b", action="store_true",
                        help="Add the test nouns with the adjectives' help (w_an swept, w_na = 0, uncorrupted).")
    args = parser.parse_args()
    if args.paper_reading and args.reading not in (None, "paper"):
        parser.error("--paper-reading is --reading paper")
    reading = args.reading or ("paper" if args.paper_reading else "standardised")
    header = ["sensors", "seed", "median s_perc of the chosen pole", "pairs below 62.5%", "test nouns s_perc"]
    if args.fig5a:
        header += ["adjectives at w_na = 0", "at 0.2", "best w_na > 0", "0.2 above 0"]
    if args.fig5b:
        header += ["nouns at w_an = 0", "at 0.2", "best w_an > 0", "0.2 above 0"]
    print(f"reading: {reading}")
    if args.params:
        print(f"co-learner parameters: {args.params}")
    if args.world:
        print(f"world parameters replaced: {args.world}")
    if reading == "paper-units":
        print(f"units: {UNITS | dict(args.units or {})}")
    curves = [key for key, wanted in (("curve", args.fig5a), ("noun_curve", args.fig5b)) if wanted]
    rows, met = [], []
    for sensors in args.sensors.split(","):
        figures = []
        for seed in range(args.seeds):
            start = time.perf_counter()
            figures.append(measure(sensors, seed, args.jobs, reading, args.params, args.world, args.units))
            f = figures[-1]
            row = [sensors, seed, f"{f['median']:.0%}", f"{f['below']:.0%}", f"{f['nouns']:.0%}"]
            for key in curves:
                row += _curve_cells(f[key], "yes" if f[key][2] > f[key][0] else "no")
            rows.append(row)
            print(f"{sensors} seed {seed}: {time.perf_counter() - start:.1f} s", flush=True)
            if args.wrong_nouns:
                wrong = ", ".join(f"{row} ({true}) -> {guess}" for row, true, guess in f["wrong_nouns"])
                print(f"  wrong test nouns: {wrong or 'none'}", flush=True)
            if args.labels and f["labels"]:
                relevant = ", ".join(f"{m} {share:.0%}" for m, share in f["labels"]["relevant"].items())
                symbols = " / ".join(f"{f['labels']['symbols'][s]:.0%}" for s in "+-*")
                print(f"  relevant pairs: {relevant}; + / - / *: {symbols}", flush=True)
        mean = {key: np.mean([f[key] for f in figures]) for key in ("median", "below", "nouns")}
        row = [sensors, "mean", f"{mean['median']:.0%}", f"{mean['below']:.0%}", f"{mean['nouns']:.0%}"]
        for key in curves:
            higher = sum(f[key][2] > f[key][0] for f in figures)
            row += _curve_cells(np.mean([f[key] for f in figures], axis=0), f"in {higher} of {len(figures)}")
        rows.append(row)
        # the report's own check of the targets (coconcepts.experiments.paper_confidence)
        met.append(f"{sensors}: " + targets_met({"median_s_perc": {"mean": mean["median"]},
                                                  "below_62_5": {"mean": mean["below"]},
                                                  "nouns_s_perc": {"mean": mean["nouns"]}}))
        if args.labels and figures[0]["labels"]:
            relevant = {m: np.mean([f["labels"]["relevant"][m] for f in figures])
                        for m in figures[0]["labels"]["relevant"]}
            symbols = {s: np.mean([f["labels"]["symbols"][s] for f in figures]) for s in "+-*"}
            print(f"{sensors} mean: relevant pairs " + ", ".join(f"{m} {v:.0%}" for m, v in relevant.items())
                  + "; + / - / *: " + " / ".join(f"{symbols[s]:.0%}" for s in "+-*"), flush=True)
    rows.append(["paper, Table VI", "", "51-73% (its 25 values)", "84% (21 of 25)", "100%"])
    print("\n| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for row in rows:
        print("| " + " | ".join(str(c) for c in row) + " |")
    print("\nTargets (issue 25, from Table VI), on the mean over the seeds:")
    for line in met:
        print(f"  {line}")


if __name__ == "__main__":
    main()
