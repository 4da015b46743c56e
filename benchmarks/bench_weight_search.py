"""The weight search of ``coconcepts fit``'s default on a feature table, beside scikit-learn's own search.

``CoLearnerCV`` of the ``axis-weights`` setting (5 inner folds grouped by object, 5 groupings,
the grid 0, 0.1, ..., 1: 25 co-learner fits and 11 weights scored per fold, then one fit on
every row), timed in this process on a table already read; beside it, over the same kind of
folds (5 grouped folds, 5 groupings), ``GridSearchCV`` of scikit-learn's ``NearestCentroid``
(``shrink_threshold`` in None, 0.5) on the nouns alone, the prototype classifier a user would
reach for: 2 x 25 fits. (Shrinkage LDA's ``GridSearchCV`` builds a 4,318 x 4,318 covariance per
fit and took minutes here.) Median of ``--rounds``, wall and CPU time, after one untimed run (the
first imports and warms the caches). The weights chosen are printed, so that a change of the
code that moves them shows. ``--jobs 1,-1`` (the default) times each search in one process and
then on every core (``CoLearnerCV``'s inner folds forked, as ``coconcepts fit`` scores them;
``GridSearchCV``'s fits in joblib's workers), the same choices either way.

    python benchmarks/bench_weight_search.py --table cy101.csv [--rounds 3] [--jobs 1,-1]

``cy101.csv`` is made by ``coconcepts convert-cy101`` (docs/cy101.md).
"""

from __future__ import annotations

import argparse
import os
import statistics
import time


def _timed(run, rounds: int) -> tuple[float, float, object]:
    run()  # untimed: imports, caches
    walls, cpus, result = [], [], None
    for _ in range(rounds):
        wall, cpu = time.perf_counter(), time.process_time()
        result = run()
        walls.append(time.perf_counter() - wall)
        cpus.append(time.process_time() - cpu)
    return statistics.median(walls), statistics.median(cpus), result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--table", required=True)
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--jobs", default="1,-1", help="n_jobs of both searches, one row each")
    args = parser.parse_args()
    from sklearn.model_selection import GridSearchCV, StratifiedGroupKFold
    from sklearn.neighbors import NearestCentroid

    from _machine import header
    from coconcepts.concepts.settings import setting_params, setting_search
    from coconcepts.data.table_io import read_table
    from coconcepts.evaluation.weight_search import CoLearnerCV

    header("the weight search of fit's default (axis-weights) beside scikit-learn's GridSearchCV")
    table = read_table(args.table)
    groups = table.objects.to_numpy()
    print(f"table: {args.table}, {len(table)} rows x {table.features.shape[1]} features; rounds: {args.rounds}")

    def search(jobs):
        cv = CoLearnerCV(colearner_params=setting_params("axis-weights", weights=False), random_state=0,
                         n_jobs=jobs, **setting_search("axis-weights"))
        return cv.fit(table.features, table.nouns, table.poles, modalities=table.modalities, groups=groups)

    def centroids(jobs):
        X, y = table.features.to_numpy(), table.nouns.to_numpy().astype(str)
        folds = [split for seed in range(5)
                 for split in StratifiedGroupKFold(5, shuffle=True, random_state=seed).split(X, y, groups)]
        grid = GridSearchCV(NearestCentroid(), {"shrink_threshold": [None, 0.5]}, cv=folds, n_jobs=jobs)
        return grid.fit(X, y)

    print("\n| search | n_jobs | wall [s] | CPU of this process [s] | chosen |")
    print("|---|---:|---:|---:|---|")
    for jobs in (int(j) for j in args.jobs.split(",")):
        wall, cpu, found = _timed(lambda jobs=jobs: search(jobs), args.rounds)
        print(f"| CoLearnerCV, axis-weights, 5 x 5 inner folds | {jobs} | {wall:.2f} | {cpu:.2f} | "
              f"{found.best_params_} |", flush=True)
        wall, cpu, grid = _timed(lambda jobs=jobs: centroids(jobs), args.rounds)
        print(f"| GridSearchCV, NearestCentroid (nouns), 5 x 5 folds | {jobs} | {wall:.2f} | {cpu:.2f} | "
              f"{grid.best_params_} |", flush=True)
    print("\nload average at the end: " + ", ".join(f"{load:.2f}" for load in os.getloadavg()))


if __name__ == "__main__":
    main()
