"""Fixtures every room of the tests shares: the toy table of Table I and one fitted model per kind.

Fitted once per session, not once per test: a test that changes a model takes a copy
(``copy.deepcopy``), and one that needs another setting or seed fits its own. The slow tests
(``@pytest.mark.slow``, registered in pyproject.toml) are left out by ``pytest -m "not slow"``,
the quick subset of CONTRIBUTING.md.

Every test process computes on one thread (:func:`pytest_configure`). The main job, run small
once (:func:`reproduced`), is read by the README's script and by the tests of the report.
"""

from __future__ import annotations

import os

import pytest
from threadpoolctl import threadpool_limits
from typer.testing import CliRunner

from coconcepts.cli import app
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
    an explicit ``n_jobs=2``, and those tests share the xdist group ``loky_pool``: joblib keeps
    its pool of two processes for the next call with as many jobs, so one worker starts two
    processes (each importing scikit-learn and the package, seconds) once, not once a test. A
    variable the user set is kept.
    """
    for name in THREAD_VARIABLES:
        os.environ.setdefault(name, "1")
    os.environ.setdefault(JOBLIB_VARIABLE, "1")
    threadpool_limits(1)


def pytest_collection_modifyitems(config, items):
    """The modules with a slow test first, each whole and in its order, and the tests of a
    module that read a fixture of the module on one worker: no test of seconds left for the
    end, and every module fixture made once.

    pytest-xdist (``--dist loadgroup``) hands the tests out in this order as the workers ask
    for more (the groups of ``xdist_group`` first, the largest first): a test of seconds handed
    out last keeps one core busy while the other waits. Tests without a group go out one or two
    at a time, so a module's tests were spread over both workers, each making the module's
    fixtures, and again after each test of another module in between (``reproduce``'s module
    run three times, CY101's table twice): those tests get one group, the group one of them
    names (``loky_pool``'s tests read their modules' fixtures too) or else their module's.
    Whole modules, so that a module's fixtures are not made again for its quick tests; a stable
    sort on the files' names, so that every worker collects the same order (xdist refuses to
    start otherwise).
    """
    slow = {item.path for item in items if item.get_closest_marker("slow") is not None}
    items.sort(key=lambda item: item.path not in slow)
    readers = [item for item in items if _reads_a_module_fixture(item)]
    named = {}
    for item in readers:
        if (mark := item.get_closest_marker("xdist_group")) is not None:
            named.setdefault(item.path, mark.args[0])
    for item in readers:
        if item.get_closest_marker("xdist_group") is None:
            item.add_marker(pytest.mark.xdist_group(named.get(item.path, item.nodeid.split("::")[0])))


def _reads_a_module_fixture(item) -> bool:
    info = getattr(item, "_fixtureinfo", None)  # a doctest has none
    return info is not None and any(defs[-1].scope == "module" for defs in info.name2fixturedefs.values())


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


#: The main job small: its numbers at the defaults (seed 0, the README's) but for Fig. 5b's
#: corruptions, the sweep's points (neither reaches the test set's accuracy) and one world (the
#: further worlds of the default ``--seeds 5`` are checked with two,
#: tests/experiments/test_reproduction.py), in this process (``--jobs 1``). The README's
#: ``coconcepts reproduce --out report`` with these flags is this run (tests/test_readme.py).
SMALL_REPRODUCE = ("--corruption-seeds", "2", "--sweep-points", "3", "--jobs", "1", "--seeds", "1")
#: The seed of :data:`SMALL_REPRODUCE`'s run: the command's default.
SMALL_REPRODUCE_SEED = 0


@pytest.fixture(scope="session")
def reproduced(tmp_path_factory):
    """``coconcepts reproduce --out report`` with :data:`SMALL_REPRODUCE`, run once per session:
    the folder it wrote (the whole pipeline), read by the README's script (whose own
    ``reproduce --out report`` this is) and by the tests of the report. The tests that read it
    share the xdist group ``small_reproduce``, so that one worker runs it once."""
    out = tmp_path_factory.mktemp("reproduce") / "report"
    result = CliRunner().invoke(app, ["reproduce", "--out", str(out), *SMALL_REPRODUCE])
    assert result.exit_code == 0, result.output
    return out
