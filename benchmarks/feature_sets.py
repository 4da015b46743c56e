"""The robustness suite of issue 26: every setting beside every default baseline, on many feature sets.

Run ``python benchmarks/feature_sets.py [--data ../shared/data/cy101] [--folds 10] [--tables all]
[--settings recommended,mahalanobis,targeted,per-target] [--baselines default] [--inner-repeats 1]
[--json out.json]`` (``--load a.json b.json`` prints the tables of saved runs). It runs
``coconcepts evaluate``'s protocol (grouped folds by object, every choice made on the learning
part only) on CY101 whole (one row per object), CY101 per trial
(500 rows, the five trials of an object kept in one fold and voting as one object) and CY101 cut
by behaviour (look, grasp, lift_slow, hold, shake, low_drop, tap, push, poke, crush: the columns
``<modality>:<behaviour>__...`` alone, 408 to 640 features each). The settings were chosen on
the whole table; the other tables are feature sets they were never tuned on.

Per table it prints every row's nouns and axes' mean, the best default baseline on each, and
each co-learner row's margin to it (in accuracy and in objects); then, per co-learner row, the
win / tie / loss count over the tables, a tie being within one object of the table's objects
(0.01 on CY101's 100). ``docs/beyond_the_paper.md`` holds the table of one run. A co-learner row
is its setting with weights chosen by inner cross-validation (``<setting> s_comb
(cross-validated w)``), or the per-target choice of :class:`coconcepts.evaluation.target_search.TargetCV`.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import time
from pathlib import Path

import numpy as np

from _machine import header
from coconcepts.data.cy101 import load_cy101
from coconcepts.data.table import FeatureTable
from coconcepts.evaluation.baseline_set import BASELINES, DEFAULT_BASELINES
from coconcepts.evaluation.evaluate import evaluate_table
from coconcepts.evaluation.models import PER_TARGET_ROW, baseline_models, setting_models

BEHAVIOURS = ("look", "grasp", "lift_slow", "hold", "shake", "low_drop", "tap", "push", "poke", "crush")


def behaviour_table(table: FeatureTable, behaviour: str) -> FeatureTable:
    """The table's columns of one behaviour (``<modality>:<behaviour>__<modality>__<i>``) alone."""
    keep = np.array([name.split(":", 1)[-1].split("__", 1)[0] == behaviour for name in table.features.columns])
    if not keep.any():
        raise SystemExit(f"no column of the behaviour {behaviour!r}")
    modalities = tuple(m for m, k in zip(table.modalities, keep, strict=True) if k)
    return dataclasses.replace(table, features=table.features.loc[:, keep], modalities=modalities)


def tables(data: Path, wanted: str):
    """(name, table) of the suite, in order; ``wanted`` a comma-separated subset of the names or "all"."""
    whole = load_cy101(data)
    names = ["whole", "per trial", *BEHAVIOURS]
    chosen = names if wanted == "all" else [name.strip() for name in wanted.split(",")]
    for name in chosen:
        if name == "whole":
            yield name, whole
        elif name == "per trial":
            yield name, load_cy101(data, per="trial")
        elif name in BEHAVIOURS:
            yield name, behaviour_table(whole, name)
        else:
            raise SystemExit(f"unknown table {name!r}; choose among {', '.join(names)} or 'all'")


def colearner_rows(result, settings) -> list[str]:
    """The rows the suite counts: each setting's cross-validated-w row, and the per-target one."""
    rows = [f"{name} s_comb (cross-validated w)" for name in settings if name != "per-target"]
    if "per-target" in settings:
        rows.append(PER_TARGET_ROW)
    return [row for row in rows if row in result.models]


def summarise(name: str, table: FeatureTable, result, settings, baselines, seconds: float) -> dict:
    n_objects = table.objects.nunique()
    models = result.models
    values = {row: (models[row].nouns.mean, models[row].axes_mean_value()) for row in models}
    baseline_names = [spec.name for spec in baseline_models(baselines) if spec.name in models]
    best = {}
    for k, target in enumerate(("nouns", "axes")):
        scored = [(values[row][k], row) for row in baseline_names]
        best[target] = max(scored) if scored else (float("nan"), "none")
    margins = {}
    for row in colearner_rows(result, settings):
        margins[row] = {}
        for k, target in enumerate(("nouns", "axes")):
            margin = values[row][k] - best[target][0]
            # A tie: within one object of the table's objects (on the axes' mean, one object of one axis).
            verdict = "tie" if abs(margin) <= 1.0 / n_objects + 1e-9 else ("win" if margin > 0 else "loss")
            margins[row][target] = {"margin": margin, "objects": margin * n_objects, "verdict": verdict}
    return {
        "table": name,
        "rows": len(table),
        "objects": int(n_objects),
        "features": table.features.shape[1],
        "seconds": seconds,
        "values": {row: {"nouns": v[0], "axes": v[1]} for row, v in values.items()},
        "best_baseline": {target: {"model": b[1], "value": b[0]} for target, b in best.items()},
        "margins": margins,
        "chosen": {row: [p for p in models[row].best_params if p] for row in colearner_rows(result, settings)},
    }


def print_table(summary: dict) -> None:
    print(f"\n### {summary['table']}: {summary['rows']} rows, {summary['objects']} objects, "
          f"{summary['features']} features ({summary['seconds']:.0f} s)")
    print("| model | nouns | axes' mean |")
    print("|---|---|---|")
    for row, v in summary["values"].items():
        print(f"| {row} | {v['nouns']:.3f} | {v['axes']:.3f} |")
    best = summary["best_baseline"]
    print(f"best baseline: nouns {best['nouns']['model']} {best['nouns']['value']:.3f}, "
          f"axes' mean {best['axes']['model']} {best['axes']['value']:.3f}")
    for row, targets in summary["margins"].items():
        text = ", ".join(f"{t} {m['margin']:+.3f} ({m['objects']:+.1f} objects, {m['verdict']})"
                         for t, m in targets.items())
        print(f"  {row}: {text}")


def print_suite(summaries: list[dict]) -> None:
    print("\n## The suite: margin to the best default baseline (nouns / axes' mean), win-tie-loss\n")
    rows = list(summaries[0]["margins"])
    print("| table | best baseline (nouns / axes) | " + " | ".join(rows) + " |")
    print("|---|---|" + "---|" * len(rows))
    for s in summaries:
        best = s["best_baseline"]
        cells = [f"{s['margins'][r]['nouns']['margin']:+.2f} / {s['margins'][r]['axes']['margin']:+.2f}" for r in rows]
        print(f"| {s['table']} | {best['nouns']['value']:.2f} {best['nouns']['model']} / "
              f"{best['axes']['value']:.2f} {best['axes']['model']} | " + " | ".join(cells) + " |")
    for target in ("nouns", "axes"):
        counts = []
        for r in rows:
            verdicts = [s["margins"][r][target]["verdict"] for s in summaries]
            counts.append(f"{verdicts.count('win')}-{verdicts.count('tie')}-{verdicts.count('loss')}")
        print(f"| win-tie-loss, {target} | | " + " | ".join(counts) + " |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--data", type=Path, default=Path(__file__).resolve().parents[2] / "shared/data/cy101")
    parser.add_argument("--tables", default="all")
    parser.add_argument("--folds", type=int, default=10)
    parser.add_argument("--settings", default="recommended,mahalanobis,targeted,per-target")
    parser.add_argument("--baselines", default="default")
    parser.add_argument("--inner-repeats", type=int, default=1)
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", type=Path, default=None)
    parser.add_argument("--load", type=Path, nargs="+", default=None,
                        help="Print the tables of saved runs (their --json files, in order) instead of running.")
    args = parser.parse_args()
    if args.load:
        summaries = [s for path in args.load for s in json.loads(path.read_text(encoding="utf-8"))["tables"]]
        for summary in summaries:
            print_table(summary)
        print_suite(summaries)
        return
    header("CY101 whole, per trial and per behaviour: every setting beside every default baseline (issue 26)")
    settings = [name.strip() for name in args.settings.split(",") if name.strip()]
    baselines = DEFAULT_BASELINES if args.baselines == "default" else (
        tuple(BASELINES) if args.baselines == "all" else args.baselines)
    summaries = []
    for name, table in tables(args.data, args.tables):
        models = setting_models(settings, baselines=baselines, inner_repeats=args.inner_repeats, choose=False)
        start = time.perf_counter()
        result = evaluate_table(table, folds=args.folds, random_state=args.seed, n_jobs=args.jobs, models=models)
        summaries.append(summarise(name, table, result, settings, baselines, time.perf_counter() - start))
        print_table(summaries[-1])
        if args.json is not None:  # after every table: a long run that stops keeps what it did
            args.json.write_text(json.dumps({"args": {k: str(v) for k, v in vars(args).items()},
                                             "tables": summaries}, indent=1) + "\n", encoding="utf-8")
    print_suite(summaries)


if __name__ == "__main__":
    main()
