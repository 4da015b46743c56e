"""The robustness suite of issue 26: every setting beside every default baseline, on many feature sets.

Run ``python benchmarks/feature_sets.py [--data ../shared/data/cy101] [--folds 10] [--tables all]
[--settings recommended,mahalanobis,targeted,per-target] [--baselines default] [--inner-repeats 1]
[--jobs 2] [--json out.json] [--merge saved.json ...]`` (``--load a.json b.json`` prints the tables of
saved runs; ``--merge`` fills in the rows this run does not compute from saved runs of the same
table, folds and seed, e.g. ``--settings targeted --baselines none --merge old.json`` after a
change to one setting: a row's numbers depend only on its name, the folds and the seed; a
baseline both runs hold must agree to the digit, or the run stops). It runs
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
from coconcepts.concepts.settings import SETTINGS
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


def colearner_rows(values: dict) -> list[str]:
    """The rows the suite counts, in the settings' order: each setting's cross-validated-w row, the per-target one."""
    order = [f"{name} s_comb (cross-validated w)" for name in SETTINGS] + [PER_TARGET_ROW]
    return [row for row in order if row in values]


def merged_values(name: str, values: dict, folds: int, seed: int, saved: list[dict],
                  baselines: set[str]) -> tuple[dict, list[str], dict]:
    """``values`` with the rows a saved run of the same table, folds and seed has and this one lacks.

    A row's numbers depend only on its name, the folds and the seed (``evaluate`` seeds every
    (fold, model) task by the model's name), so a saved row is the row this run would compute,
    as long as its code has not changed since. A co-learner row both runs hold is this run's (it
    was run again because its code changed; the saved numbers are returned as ``replaced``); a
    baseline both hold must agree to the digit, or the merge stops, saying which.
    """
    merged, added, replaced = dict(values), [], {}
    for summary in saved:
        if summary["table"] != name or summary["folds"] != folds or summary["seed"] != seed:
            continue
        for row, v in summary["values"].items():
            old = (v["nouns"], v["axes"])
            if row not in merged:
                merged[row] = old
                added.append(row)
            elif row in baselines and not np.allclose(merged[row], old, rtol=0, atol=1e-12, equal_nan=True):
                raise SystemExit(f"{name}: the baseline {row!r} is {merged[row]} here and {old} in the saved run: "
                                 "its code changed since; run every row again instead of merging")
            elif row not in added and merged[row] != old:
                replaced[row] = {"nouns": old[0], "axes": old[1]}
    return merged, added, replaced


def summarise(name: str, table: FeatureTable, result, baselines, seconds: float,
              saved: list[dict] | None = None, *, folds: int = 10, seed: int = 0) -> dict:
    """One table's rows, its best default baseline on nouns and on the axes' mean, and each co-learner row's margin.

    ``saved``: summaries of earlier runs whose rows fill in those this run did not compute
    (:func:`merged_values`). The baselines compared are the default ones and those of this run.
    """
    n_objects = table.objects.nunique()
    models = result.models
    values = {row: (models[row].nouns.mean, models[row].axes_mean_value()) for row in models}
    compared = {spec.name for spec in baseline_models(DEFAULT_BASELINES)}
    compared |= {spec.name for spec in baseline_models(baselines)} if baselines else set()
    values, added, replaced = merged_values(name, values, folds, seed, saved or [], compared)
    baseline_names = [row for row in values if row in compared]
    best = {}
    for k, target in enumerate(("nouns", "axes")):
        scored = [(values[row][k], row) for row in baseline_names]
        best[target] = max(scored) if scored else (float("nan"), "none")
    margins = {}
    counted = colearner_rows(values)
    for row in counted:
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
        "folds": folds,
        "seed": seed,
        "seconds": seconds,
        "row_seconds": {row: models[row].seconds for row in models},
        "values": {row: {"nouns": v[0], "axes": v[1]} for row, v in values.items()},
        "merged_rows": added,
        "replaced_rows": replaced,
        "best_baseline": {target: {"model": b[1], "value": b[0]} for target, b in best.items()},
        "margins": margins,
        "chosen": {row: [p for p in models[row].best_params if p] for row in counted if row in models},
    }


def saved_summaries(path: Path) -> list[dict]:
    """The tables of a saved run, each with the folds and seed of its run."""
    saved = json.loads(path.read_text(encoding="utf-8"))
    args = saved.get("args", {})
    for summary in saved["tables"]:
        summary.setdefault("folds", int(args.get("folds", 10)))
        summary.setdefault("seed", int(args.get("seed", 0)))
    return saved["tables"]


def print_table(summary: dict) -> None:
    print(f"\n### {summary['table']}: {summary['rows']} rows, {summary['objects']} objects, "
          f"{summary['features']} features ({summary['seconds']:.0f} s)")
    print("| model | nouns | axes' mean |")
    print("|---|---|---|")
    merged, replaced = summary.get("merged_rows", []), summary.get("replaced_rows", {})
    for row, v in summary["values"].items():
        note = " (saved run)" if row in merged else (
            f" (was {replaced[row]['nouns']:.3f} / {replaced[row]['axes']:.3f})" if row in replaced else "")
        print(f"| {row}{note} | {v['nouns']:.3f} | {v['axes']:.3f} |")
    best = summary["best_baseline"]
    print(f"best baseline: nouns {best['nouns']['model']} {best['nouns']['value']:.3f}, "
          f"axes' mean {best['axes']['model']} {best['axes']['value']:.3f}")
    for row, targets in summary["margins"].items():
        text = ", ".join(f"{t} {m['margin']:+.3f} ({m['objects']:+.1f} objects, {m['verdict']})"
                         for t, m in targets.items())
        print(f"  {row}: {text}")


def print_suite(summaries: list[dict]) -> None:
    print("\n## The suite: margin to the best default baseline (nouns / axes' mean), win-tie-loss\n")
    rows = colearner_rows({row: None for s in summaries for row in s["margins"]})
    print("| table | best baseline (nouns / axes) | " + " | ".join(rows) + " |")
    print("|---|---|" + "---|" * len(rows))
    for s in summaries:
        best = s["best_baseline"]
        cells = [f"{s['margins'][r]['nouns']['margin']:+.2f} / {s['margins'][r]['axes']['margin']:+.2f}"
                 if r in s["margins"] else "not run" for r in rows]
        print(f"| {s['table']} | {best['nouns']['value']:.2f} {best['nouns']['model']} / "
              f"{best['axes']['value']:.2f} {best['axes']['model']} | " + " | ".join(cells) + " |")
    for target in ("nouns", "axes"):
        counts = []
        for r in rows:
            verdicts = [s["margins"][r][target]["verdict"] for s in summaries if r in s["margins"]]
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
    parser.add_argument("--merge", type=Path, nargs="+", default=None,
                        help="Saved runs (--json files) whose rows of the same table, folds and seed fill in the rows "
                        "this run does not compute (a row both hold must agree, or the run stops).")
    args = parser.parse_args()
    if args.load:
        summaries = [s for path in args.load for s in saved_summaries(path)]
        for summary in summaries:
            print_table(summary)
        print_suite(summaries)
        return
    header("CY101 whole, per trial and per behaviour: every setting beside every default baseline (issue 26)")
    settings = [name.strip() for name in args.settings.split(",") if name.strip()]
    baselines = {"default": DEFAULT_BASELINES, "all": tuple(BASELINES), "none": ()}.get(args.baselines, args.baselines)
    saved = [s for path in args.merge or [] for s in saved_summaries(path)]
    summaries = []
    for name, table in tables(args.data, args.tables):
        models = setting_models(settings, baselines=baselines, inner_repeats=args.inner_repeats, choose=False)
        start = time.perf_counter()
        result = evaluate_table(table, folds=args.folds, random_state=args.seed, n_jobs=args.jobs, models=models)
        summaries.append(summarise(name, table, result, baselines, time.perf_counter() - start, saved,
                                   folds=args.folds, seed=args.seed))
        print_table(summaries[-1])
        if args.json is not None:  # after every table: a long run that stops keeps what it did
            args.json.write_text(json.dumps({"args": {k: str(v) for k, v in vars(args).items()},
                                             "tables": summaries}, indent=1) + "\n", encoding="utf-8")
    print_suite(summaries)


if __name__ == "__main__":
    main()
