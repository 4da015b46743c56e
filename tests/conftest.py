"""Fixtures every room of the tests shares: the toy table of Table I and one fitted model per kind.

Fitted once per session, not once per test: a test that changes a model takes a copy
(``copy.deepcopy``), and one that needs another setting or seed fits its own. The slow tests
(``@pytest.mark.slow``, registered in pyproject.toml) are left out by ``pytest -m "not slow"``,
the quick subset of CONTRIBUTING.md.

Every test process computes on one thread (:func:`pytest_configure`).
"""

from __future__ import annotations

import os

import pytest
from threadpoolctl import threadpool_limits

from coconcepts.concepts.colearner import CoLearner
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table

#: The variables that set the threads of BLAS and OpenMP in the processes the tests start.
THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
#: The cores joblib counts (loky's ``cpu_count``), and so what ``n_jobs=-1`` means.
JOBLIB_VARIABLE = "LOKY_MAX_CPU_COUNT"


def pytest_configure(config):
    """One BLAS and OpenMP thread in every test process, and in the processes they start; and
    "every core" (``--jobs -1``, ``evaluate``'s default) is one.

    The suite runs on one pytest-xdist worker per core: a worker that also spread its BLAS and
    OpenMP work over every core would ask for more threads than cores, and OpenMP's threads then
    wait for each other (measured on 2 cores shared with another job: the kNN baseline's fit on
    Table I, 10.3 s with two OpenMP threads, 0.39 s with one). Likewise a command run with
    ``-1`` would start joblib's worker processes beside the busy xdist workers, each importing
    scikit-learn and the package again: ``coconcepts evaluate`` on the demo's table took 13 CPU
    seconds so, 6 in one process (:data:`JOBLIB_VARIABLE`). The parallel paths are tested with
    an explicit ``n_jobs=2``. A variable the user set is kept.
    """
    for name in THREAD_VARIABLES:
        os.environ.setdefault(name, "1")
    os.environ.setdefault(JOBLIB_VARIABLE, "1")
    threadpool_limits(1)


@pytest.fixture(scope="session")
def paper_table():
    """20 toy objects labelled with exactly Table I's counts (``make_feature_table(..., seed=0)``)."""
    return make_feature_table(table_i_labels(), seed=0)


def _fit(setting: str, table):
    return CoLearner.from_setting(setting, random_state=0).fit(
        table.features, table.nouns, table.poles, modalities=table.modalities
    )


@pytest.fixture(scope="session")
def paper_model(paper_table):
    """The paper's co-learner (``setting="paper"``, seed 0) fitted on :func:`paper_table`. Do not change it."""
    return _fit("paper", paper_table)


@pytest.fixture(scope="session")
def recommended_model(paper_table):
    """The ``recommended`` co-learner (seed 0) fitted on :func:`paper_table`. Do not change it."""
    return _fit("recommended", paper_table)
