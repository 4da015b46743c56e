"""How the cross-validated weights are read off the inner folds, and what each reading does to the suite.

Run ``python benchmarks/weight_rules.py --record out.npz [--tables ...] [--folds 5]
[--inner-repeats 5] [--configs targeted,decision]`` to fit, per table of
``benchmarks/feature_sets.py``, per outer fold and per co-learner configuration, every inner fold
of :class:`coconcepts.evaluation.weight_search.CoLearnerCV` once (the same seeds as the suite's row
``"<config> s_comb (cross-validated w)"``, so that the rule ``best`` repeats the suite's numbers
to the digit) and keep, for every weight of the grid, the right answers of every axis and of
the nouns, in the inner folds and on the outer test part. Then ``python
benchmarks/weight_rules.py --load out.npz --suite suite.json`` applies each rule of
:data:`RULES` to what was recorded, without fitting again, and prints per table the axes' mean
each rule reaches, against the best default baseline and ``recommended`` of a saved suite run
(``feature_sets.py --json``). The weights only enter prediction, so a rule is a function of the
recorded counts alone.

Issue 26: the axes' verdicts moved by up to 2.8 objects between one and five inner repeats,
because w_na is chosen on 4-5 objects per noun; this measures which steadier reading (one
standard error, toward the paper's 0.2, the goal's own mean over axes, per axis) holds on every
table.
"""

from __future__ import annotations

import argparse
import json
import time
import warnings
from pathlib import Path

import numpy as np
import pandas as pd
from threadpoolctl import threadpool_limits

from _machine import header
from coconcepts.concepts.colearner import CoLearner
from coconcepts.concepts.settings import SETTINGS, setting_params
from coconcepts.errors import DataError
from coconcepts.evaluation.evaluate import plan_folds
from coconcepts.evaluation.scoring import axis_counts, noun_count
from coconcepts.evaluation.weight_search import DEFAULT_WEIGHT_GRID, inner_splits
from coconcepts.seeds import derived_seed, spawn_seeds
from feature_sets import tables

GRID = np.array(DEFAULT_WEIGHT_GRID)


def config_params(name: str, axis_names) -> dict:
    """The co-learner parameters of a configuration: a named setting, or a probe built on ``targeted``."""
    if name in SETTINGS:
        return setting_params(name, weights=False)
    params = setting_params("targeted", weights=False)
    if name == "decision":  # every axis by decision relevance at coverage 0.5, the nouns at 1 (a probe)
        return params | {"relevance": "decision", "relevance_params": {"coverage": 0.5},
                         "targets": {"nouns": {"relevance_params": {"coverage": 1.0}}}}
    if name.startswith("decision-"):  # the axes by decision relevance at this coverage, the nouns at 1
        coverage = float(name.split("-", 1)[1])
        params["targets"] = {"nouns": {"relevance": "decision", "relevance_params": {"coverage": 1.0}}} | {
            axis: {"relevance": "decision", "relevance_params": {"coverage": coverage}} for axis in axis_names}
        return params
    raise SystemExit(f"unknown configuration {name!r}")


def counts_at_weights(learner: CoLearner, X, nouns, poles, groups):
    """Per weight of the grid: (noun right, noun total) and per axis (right, total), shape (w, 1 + axes, 2)."""
    noun_perceptual, adjective_perceptual = learner.perceptual_scores(X)
    classes = list(learner.vocabulary_.nouns)
    columns = list(learner.vocabulary_.adjectives)
    axes = learner.vocabulary_.axes
    out = np.zeros((len(GRID), 1 + len(axes), 2), dtype=int)
    for k, weight in enumerate(GRID):
        noun_scores, adjective_scores = learner.combined_scores(noun_perceptual, adjective_perceptual,
                                                                w_an=weight, w_na=weight)
        c = noun_count(noun_scores, classes, nouns, groups)
        out[k, 0] = c.correct, c.total
        per_axis = axis_counts(pd.DataFrame(adjective_scores, columns=columns), axes,
                               poles.reset_index(drop=True), groups)
        for j, axis in enumerate(axes):
            out[k, 1 + j] = per_axis[axis.name].correct, per_axis[axis.name].total
    return out


def record_fold(fold, params: dict, row: str, f: int, n_repeats: int, cv: int = 5, seed: int = 0):
    """The inner counts ``[repeat][inner fold]`` (NaN-free; a skipped fold is all zero) and the outer ones."""
    task_seed = derived_seed(seed, "model", f, row)  # evaluate_table's seed of the suite's (fold, row) task
    fold_seed, learner_seed = spawn_seeds(task_seed, 2)
    learn = fold.learn
    X = learn.features
    nouns = learn.nouns.to_numpy().astype(object)
    poles = learn.poles.reset_index(drop=True)
    groups = np.asarray(fold.learn_groups, dtype=object)
    inner = np.zeros((n_repeats, cv, len(GRID), 1 + len(learn.axes), 2), dtype=int)
    for repeat in range(n_repeats):
        repeat_seed = fold_seed if repeat == 0 else derived_seed(fold_seed, "repeat", repeat)
        for i, (part, test) in enumerate(inner_splits(nouns, groups, cv, repeat_seed)):
            try:
                learner = CoLearner(w_an=0.0, w_na=0.0, random_state=learner_seed, **params).fit(
                    X.iloc[part], nouns[part], poles.iloc[part], modalities=learn.modalities)
            except DataError:
                continue
            inner[repeat, i] = counts_at_weights(learner, X.iloc[test], nouns[test], poles.iloc[test], groups[test])
    learner = CoLearner(w_an=0.0, w_na=0.0, random_state=learner_seed, **params).fit(
        X, nouns, poles, modalities=learn.modalities)
    test = fold.test
    outer = counts_at_weights(learner, test.features, test.nouns.tolist(), test.poles, test.objects.to_numpy())
    return inner, outer


def record(args) -> None:
    header("The weights' inner and outer answers at every weight, per table, fold and configuration (issue 26)")
    store = {}
    for name, table in tables(args.data, args.tables):
        _, folds = plan_folds(table, folds=args.folds, random_state=derived_seed(args.seed, "folds"))
        axis_names = [axis.name for axis in table.axes]
        for config in args.configs.split(","):
            start = time.perf_counter()
            params = config_params(config, axis_names)
            row = f"{config} s_comb (cross-validated w)"
            with threadpool_limits(limits=1):
                pairs = [record_fold(fold, params, row, f, args.inner_repeats, seed=args.seed)
                         for f, fold in enumerate(folds)]
            store[f"{name}|{config}|inner"] = np.stack([p[0] for p in pairs])
            store[f"{name}|{config}|outer"] = np.stack([p[1] for p in pairs])
            store[f"{name}|axes"] = np.array(axis_names)
            np.savez_compressed(args.record, **store)  # after every table: a long run keeps what it did
            print(f"{name} / {config}: {time.perf_counter() - start:.0f} s", flush=True)


# ---- the rules: each maps one outer fold's inner counts to one w_na per axis -------------------

def _accuracies(inner: np.ndarray):
    """Per (repeat, inner fold, weight, axis): accuracy (NaN where nothing scored), and the pooled counts."""
    right, total = inner[..., 0].astype(float), inner[..., 1].astype(float)
    with np.errstate(invalid="ignore", divide="ignore"):
        return right / total, right, total


def _one_se_threshold(acc_fold: np.ndarray, pooled: np.ndarray) -> float:
    """The best pooled accuracy less its standard error over the folds of each repeat (mean over repeats)."""
    best = int(np.nanargmax(pooled))
    errors = []
    for repeat in acc_fold:
        values = repeat[:, best]
        values = values[np.isfinite(values)]
        if len(values) > 1:
            errors.append(np.std(values, ddof=1) / np.sqrt(len(values)))
    return pooled[best] - (float(np.mean(errors)) if errors else 0.0)


def _pick(pooled: np.ndarray, acc_fold: np.ndarray, how: str) -> float:
    """One weight from pooled accuracies per weight and per-(repeat, fold, weight) accuracies."""
    if how == "best":
        return float(GRID[int(np.nanargmax(pooled))])
    if how == "smooth":  # the best of the pooled curve averaged with its neighbours: a flat curve's noise evens out
        padded = np.concatenate([pooled[:1], pooled, pooled[-1:]])
        return float(GRID[int(np.nanargmax((padded[:-2] + padded[1:-1] + padded[2:]) / 3))])
    threshold = _one_se_threshold(acc_fold, pooled) - 1e-12
    within = np.flatnonzero(np.nan_to_num(pooled, nan=-1.0) >= threshold)
    if how == "one-se":
        return float(GRID[within[0]])
    if how == "one-se-0.2":  # within one standard error of the best, the nearest to the paper's 0.2
        return float(GRID[within[np.argmin(np.abs(GRID[within] - 0.2) + 1e-9 * GRID[within])]])
    raise ValueError(how)


def rule_weights(inner: np.ndarray, rule: str) -> np.ndarray:
    """w_na per axis of one outer fold; ``inner`` of shape (repeats, folds, weights, 1 + axes, 2)."""
    n_axes = inner.shape[3] - 1
    axes = inner[:, :, :, 1:, :]
    acc, right, total = _accuracies(axes)
    if rule.startswith("fixed-"):
        return np.full(n_axes, float(rule.split("-", 1)[1]))
    base, _, how = rule.partition(":")  # "pooled:best", "mean:one-se", "axis:best", ...
    if base == "median":  # each repeat's own best (pooled answers), then their median
        per_repeat = [rule_weights(inner[r:r + 1], "pooled:best")[0] for r in range(len(inner))]
        return np.full(n_axes, float(GRID[np.argmin(np.abs(GRID - np.median(per_repeat)))]))
    if base == "pooled":  # today: every (object, axis) answer pooled, one w_na for all
        pooled = right.sum(axis=(0, 1, 3)) / total.sum(axis=(0, 1, 3))
        fold_acc = right.sum(axis=3) / np.where(total.sum(axis=3) > 0, total.sum(axis=3), np.nan)
        return np.full(n_axes, _pick(pooled, fold_acc, how))
    if base == "mean":  # the goal's unit: the mean over axes of each axis's pooled inner accuracy
        per_axis = right.sum(axis=(0, 1)) / total.sum(axis=(0, 1))  # (weights, axes)
        pooled = np.nanmean(per_axis, axis=1)
        with warnings.catch_warnings():  # an inner fold without a known pole of some axis
            warnings.simplefilter("ignore", RuntimeWarning)
            fold_acc = np.nanmean(acc, axis=3)
        return np.full(n_axes, _pick(pooled, fold_acc, how))
    if base == "axis":  # one w_na per axis, from that axis's answers alone
        out = np.zeros(n_axes)
        for j in range(n_axes):
            t = total[..., j].sum(axis=(0, 1))
            pooled = np.divide(right[..., j].sum(axis=(0, 1)), t, out=np.full(len(GRID), np.nan), where=t > 0)
            out[j] = GRID[0] if not np.any(t > 0) else _pick(pooled, acc[..., j], how)
        return out
    raise ValueError(rule)


RULES = ("pooled:best", "pooled:one-se", "pooled:one-se-0.2", "pooled:smooth", "median", "mean:best", "mean:one-se",
         "mean:one-se-0.2", "mean:smooth", "axis:best", "axis:one-se-0.2", "axis:smooth", "fixed-0.2", "fixed-0.0")


def axes_mean(inner: np.ndarray, outer: np.ndarray, rule: str) -> tuple[float, np.ndarray]:
    """The suite's axes' mean of one table under a rule (mean over axes of the mean over folds), and the weights."""
    n_axes = outer.shape[2] - 1
    acc = np.full((len(outer), n_axes), np.nan)
    chosen = np.zeros((len(outer), n_axes))
    for f in range(len(outer)):
        chosen[f] = rule_weights(inner[f, :], rule)
        for j in range(n_axes):
            k = int(np.argmin(np.abs(GRID - chosen[f, j])))
            right, total = outer[f, k, 1 + j]
            acc[f, j] = right / total if total else np.nan
    return float(np.nanmean(np.nanmean(acc, axis=0))), chosen


def repeats_of(inner: np.ndarray, n: int) -> np.ndarray:
    """The inner counts of the first ``n`` repeats (the first is the grouping of one repeat)."""
    return inner[:, :n]


def load(args) -> None:
    data = np.load(args.load)
    suite = {s["table"]: s for path in args.suite for s in json.loads(Path(path).read_text())["tables"]}
    keys = list(dict.fromkeys(k.rsplit("|", 1)[0] for k in data.files if not k.endswith("|axes")))
    configs = list(dict.fromkeys(k.split("|")[1] for k in keys))
    table_names = list(dict.fromkeys(k.split("|")[0] for k in keys))
    for repeats in args.repeats:
        print(f"\n## {repeats} inner repeat(s): axes' mean less the best default baseline / less recommended "
              "(its row as the suite runs it: rule pooled:best), in objects")
        reference = {name: axes_mean(repeats_of(data[f"{name}|recommended|inner"], repeats),
                                     data[f"{name}|recommended|outer"], "pooled:best")[0]
                     for name in table_names if f"{name}|recommended|inner" in data.files}
        for config in configs:
            print(f"\n### {config}\n")
            print("| rule | " + " | ".join(table_names) + " | losses | worst to baseline | worst to recommended |")
            print("|---|" + "---|" * (len(table_names) + 3))
            for rule in RULES:
                cells, to_base, to_rec = [], [], []
                for name in table_names:
                    if f"{name}|{config}|inner" not in data.files:
                        cells.append("")
                        continue
                    inner = repeats_of(data[f"{name}|{config}|inner"], repeats)
                    value, _ = axes_mean(inner, data[f"{name}|{config}|outer"], rule)
                    s = suite.get(name)
                    if s is None or name not in reference:
                        cells.append(f"{value:.3f}")
                        continue
                    n = s["objects"]
                    to_base.append((value - s["best_baseline"]["axes"]["value"]) * n)
                    to_rec.append((value - reference[name]) * n)
                    cells.append(f"{to_base[-1]:+.1f} / {to_rec[-1]:+.1f}")
                losses = sum(d < -1 - 1e-6 for d in to_base) + sum(d < -1 - 1e-6 for d in to_rec)
                print(f"| {rule} | " + " | ".join(cells) + f" | {losses} | {min(to_base, default=np.nan):+.1f} | "
                      f"{min(to_rec, default=np.nan):+.1f} |")
        if args.values:
            values = {k: axes_mean(repeats_of(data[f"{k}|inner"], repeats), data[f"{k}|outer"], "pooled:best")[0]
                      for k in keys}
            print("\naxes' mean, rule pooled:best (the suite's row): "
                  + ", ".join(f"{k.replace('|', ' ')} {v:.3f}" for k, v in values.items()))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--data", type=Path, default=Path(__file__).resolve().parents[2] / "shared/data/cy101")
    parser.add_argument("--tables", default="all")
    parser.add_argument("--folds", type=int, default=5)
    parser.add_argument("--inner-repeats", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0, help="The suite's --seed (folds and tasks), for --record.")
    parser.add_argument("--configs", default="targeted,decision-0.5")
    parser.add_argument("--record", type=Path, default=None)
    parser.add_argument("--load", type=Path, default=None)
    parser.add_argument("--suite", nargs="+", default=[])
    parser.add_argument("--repeats", type=int, nargs="+", default=[1, 5])
    parser.add_argument("--values", action="store_true", help="Print every row's axes' mean under the suite's rule.")
    args = parser.parse_args()
    if args.load:
        load(args)
    elif args.record:
        record(args)
    else:
        parser.error("give --record or --load")


if __name__ == "__main__":
    main()
