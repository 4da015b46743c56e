"""The baselines' grid search: one scaling per inner fold against GridSearchCV, side by side.

Not a test: run it by hand, ``python benchmarks/bench_grid_search.py [--repeats 3] [--threads 1]``
(about a minute). For every baseline of ``coconcepts evaluate`` (evaluation/baseline_set.py),
its fit on the toy table of Table I (20 objects, the nouns and five axes: six grid searches)
and on a table of 100 objects (``make_feature_table`` of five copies of Table I's labels),
once with :func:`coconcepts.evaluation.grid_search.scaled_grid_search` (the default) and once
with scikit-learn's ``GridSearchCV`` (what the baselines ran before issue 27), the fastest of
``--repeats`` each, and whether both chose the same parameters and make the same decisions.
``--threads`` caps BLAS and OpenMP (threadpoolctl) for the whole run; 0 leaves them alone.
"""

from __future__ import annotations

import argparse

import numpy as np
import pandas as pd
from threadpoolctl import threadpool_limits

from _machine import header, timed
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.evaluation import baselines
from coconcepts.evaluation.baseline_set import BASELINES

SCALED = baselines.scaled_grid_search


def fit(key: str, table, *, scaled: bool):
    baselines.scaled_grid_search = SCALED if scaled else (lambda *args: None)
    try:
        return BASELINES[key].make(0).fit(table.features.to_numpy(), table.nouns, table.poles)
    finally:
        baselines.scaled_grid_search = SCALED


def same(a, b, X) -> bool:
    decisions = all(np.array_equal(x.to_numpy(), y.to_numpy()) for x, y in zip(a.decision_scores(X),
                                                                                 b.decision_scores(X), strict=True))
    return decisions and getattr(a, "best_params_", None) == getattr(b, "best_params_", None)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, default=1)
    args = parser.parse_args()
    header("The baselines' grid search: one scaling per inner fold against GridSearchCV (issue 27)")
    print(f"BLAS and OpenMP threads: {args.threads or 'as the libraries chose'}\n")
    labels = table_i_labels()
    tables = {
        "Table I, 20 objects": make_feature_table(labels, seed=0),
        "100 objects": make_feature_table(
            pd.concat([labels.set_axis([f"{name}_{k}" for name in labels.index]) for k in range(5)]), seed=0
        ),
    }
    print("| table | baseline | GridSearchCV [s] | one scaling per fold [s] | speed-up | same choices and decisions |")
    print("|---|---|---:|---:|---:|---|")
    limits = threadpool_limits(args.threads) if args.threads else None
    try:
        for name, table in tables.items():
            X = table.features.to_numpy()
            for key in BASELINES:
                theirs_s, theirs = timed(lambda key=key, table=table: fit(key, table, scaled=False), args.repeats)
                ours_s, ours = timed(lambda key=key, table=table: fit(key, table, scaled=True), args.repeats)
                print(f"| {name} | {key} | {theirs_s:.3f} | {ours_s:.3f} | {theirs_s / ours_s:.1f}x | "
                      f"{'yes' if same(ours, theirs, X) else 'NO'} |")
    finally:
        if limits is not None:
            limits.restore_original_limits()


if __name__ == "__main__":
    main()
