"""Figs. 5a and 5b and the perception / co-occurrence disagreements of the simulated world, per sensor set.

Run ``python benchmarks/sensor_sets.py [--seeds 5] [--sensors ideal,kinect,icub] [--corruptions 20]``:
for each sensor set and seed it runs the pipeline of ``coconcepts reproduce`` (simulate, perceive,
learn, the paper's experiments; Table V's cross-validation left out, it does not enter these
numbers, and Fig. 5b averaged over ``--corruptions`` corruptions per seed rather than 50) and
prints the Markdown tables of ``docs/world.md``: where each seed's curve peaks, by how much it
beats w = 0, and in how many seeds.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import numpy as np

from coconcepts.evaluation.baselines import SVMBaseline
from coconcepts.experiments import run_reproduction
from coconcepts.experiments.pipeline import simulated_table


def _run(sensors: str, seed: int, jobs: int, corruptions: int) -> dict:
    with tempfile.TemporaryDirectory() as folder:
        table = simulated_table(Path(folder), seed=seed, sensors=sensors, n_jobs=jobs)
    learn, test = table.split()
    results, _ = run_reproduction(
        learn,
        test,
        baseline_factory=lambda s: SVMBaseline(random_state=s),
        seed=seed,
        n_corruption_seeds=corruptions,
        model_seed=seed,  # the main job's co-learner seed (`coconcepts reproduce` and `fit --seed`)
        table_v_folds=None,
    )
    return results


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--sensors", default="ideal,kinect,icub")
    parser.add_argument("--corruptions", type=int, default=20)
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    fig_rows, disagreement_rows, axis_rows, summary_rows = [], [], {}, []
    for sensors in args.sensors.split(","):
        curves, curves_b, pooled = [], [], {}
        for seed in range(args.seeds):
            start = time.perf_counter()
            results = _run(sensors, seed, args.jobs, args.corruptions)
            weights = results["settings"]["weights"]
            curve = [p["overall"] for p in results["fig_5a"]]
            curves.append(curve)
            curves_b.append(results["fig_5b"]["mean"])
            best = int(np.argmax(curve))
            nouns = results["test_accuracy"]["s_perc"]["nouns"]
            fig_rows.append(
                [
                    sensors,
                    seed,
                    nouns,
                    curve[0],
                    curve[weights.index(0.2)],
                    f"{curve[best]:.0%} at {weights[best]}",
                    curve[-1],
                ]
            )
            total = results["disagreement"]["all"]
            s_perc = [p for name, e in results["disagreement"].items() if name != "all" for p in e["s_perc"]]
            disagreement_rows.append(
                [
                    sensors,
                    seed,
                    total["pairs"],
                    total["informative"],
                    total["disagree"],
                    total["perception_right"],
                    total["cooccurrence_right"],
                    f"{np.median(s_perc):.0%}" if s_perc else "–",
                ]
            )
            for name, entry in results["disagreement"].items():
                if name != "all":
                    into = pooled.setdefault(name, {"disagree": 0, "perception_right": 0, "s_perc": []})
                    into["disagree"] += entry["disagree"]
                    into["perception_right"] += entry["perception_right"]
                    into["s_perc"] += entry["s_perc"]
            print(f"{sensors} seed {seed}: {time.perf_counter() - start:.1f} s", flush=True)
        mean = np.mean(curves, axis=0)
        std = np.std(curves, axis=0)
        k = weights.index(0.2)
        fig_rows.append(
            [
                sensors,
                "mean ± std",
                "",
                f"{mean[0]:.0%} ± {std[0]:.0%}",
                f"{mean[k]:.0%} ± {std[k]:.0%}",
                f"{mean.max():.0%} at {weights[int(np.argmax(mean))]}",
                f"{mean[-1]:.0%} ± {std[-1]:.0%}",
            ]
        )
        axis_rows[sensors] = pooled
        summary_rows += [_summary(sensors, "Fig. 5a", weights, curves), _summary(sensors, "Fig. 5b", weights, curves_b)]
    _print(["sensors", "seed", "test nouns s_perc", "Fig. 5a at w_na = 0", "at 0.2", "best", "at 1"], fig_rows)
    _print(
        [
            "sensors",
            "seed",
            "test pairs",
            "co-occurrence speaks",
            "disagree",
            "perception right",
            "co-occurrence right",
            "perception's s_perc there (median)",
        ],
        disagreement_rows,
    )
    _print(
        [
            "sensors",
            "figure",
            "at w = 0 (mean ± std over seeds)",
            "at 0.2",
            "peak of the mean curve",
            "best w > 0 minus w = 0 (mean)",
            "seeds where 0.2 beats 0",
            "seeds where some w > 0 beats 0",
            "each seed's peak",
        ],
        summary_rows,
    )
    for sensors, pooled in axis_rows.items():
        rows = [
            [name, e["disagree"], e["perception_right"], f"{np.median(e['s_perc']):.0%}" if e["s_perc"] else "–"]
            for name, e in pooled.items()
        ]
        print(f"\n{sensors}, {args.seeds} seeds pooled:")
        _print(["axis", "disagree", "perception right", "perception's s_perc (median)"], rows)


def _summary(sensors: str, figure: str, weights: list, curves: list) -> list:
    """Where the mean curve peaks, by how much the best w > 0 beats w = 0, and in how many seeds."""
    curves = np.asarray(curves, dtype=float)
    mean, std = curves.mean(axis=0), curves.std(axis=0)
    k = weights.index(0.2)
    gains = curves[:, 1:].max(axis=1) - curves[:, 0]
    peaks = ", ".join(str(weights[int(np.argmax(c))]) for c in curves)
    return [
        sensors,
        figure,
        f"{mean[0]:.1%} ± {std[0]:.1%}",
        f"{mean[k]:.1%} ± {std[k]:.1%}",
        f"{mean.max():.1%} at {weights[int(np.argmax(mean))]}",
        f"{gains.mean():+.1%}",
        f"{int(np.sum(curves[:, k] > curves[:, 0] + 1e-12))} of {len(curves)}",
        f"{int(np.sum(gains > 1e-12))} of {len(curves)}",
        peaks,
    ]


def _print(header: list, rows: list) -> None:
    print("\n| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for row in rows:
        print("| " + " | ".join(f"{v:.0%}" if isinstance(v, float) else str(v) for v in row) + " |")


if __name__ == "__main__":
    main()
