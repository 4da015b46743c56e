"""The same work on a real Dask cluster (a LocalCluster) gives the same numbers as a local run.

Each test that uses a cluster is marked ``slow`` (a cluster starts in seconds, its workers
importing the package). One cluster of the module's own serves the commands, reached at its
address as a user reaches a running scheduler (``--dask tcp://...``); ``--dask local``, which
starts one for the block, is tested by :func:`test_a_local_cluster_runs_the_block_on_its_workers_and_stops`.
The work on it is small: eight objects' recordings; the co-learner's rows and one baseline, two
folds.
"""

from __future__ import annotations

import json
import os
import shutil
import sys
from pathlib import Path

import pandas as pd
import pytest
from joblib import Parallel, delayed
from threadpoolctl import threadpool_limits
from typer.testing import CliRunner

from coconcepts.cli import app
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.data.table_io import write_table
from coconcepts.errors import ParameterError
from coconcepts.evaluation import evaluate_table
from coconcepts.parallel import parallel_backend
from coconcepts.world import simulate_world

pytest.importorskip("distributed", reason="the dask extra is not installed")


#: Objects of the simulated world whose recordings the cluster perceives: two of each noun.
OBJECTS = 8


@pytest.fixture(scope="module")
def recordings(tmp_path_factory):
    """The recordings of :data:`OBJECTS` objects of a simulated world (seed 5), two per noun."""
    world = tmp_path_factory.mktemp("world")
    folders = simulate_world(world, seed=5)
    chosen = tmp_path_factory.mktemp("recordings")
    by_noun: dict[str, list] = {}
    for folder in map(Path, folders):
        by_noun.setdefault(folder.name.rsplit("_", 1)[0], []).append(folder)
    for kept in (folder for group in by_noun.values() for folder in group[: OBJECTS // len(by_noun)]):
        shutil.copytree(kept, chosen / kept.name)
    return chosen


@pytest.fixture(scope="module")
def scheduler():
    """The address of a LocalCluster of two worker processes, running for the module's tests."""
    from dask.distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=":0", processes=True) as cluster:
        yield cluster.scheduler_address


@pytest.mark.slow
def test_extract_on_a_cluster_equals_a_local_run(recordings, scheduler, tmp_path):
    runner = CliRunner()
    local, cluster = tmp_path / "local.csv", tmp_path / "cluster.csv"
    assert runner.invoke(app, ["extract", str(recordings), "-o", str(local), "--jobs", "1"]).exit_code == 0
    result = runner.invoke(app, ["extract", str(recordings), "-o", str(cluster), "--dask", scheduler])
    assert result.exit_code == 0, result.output
    assert len(pd.read_csv(local)) == OBJECTS
    assert cluster.read_bytes() == local.read_bytes()


@pytest.mark.slow
def test_evaluate_on_a_cluster_equals_a_local_run(scheduler):
    table = make_feature_table(table_i_labels(), seed=0)
    from coconcepts.evaluation import default_models

    # one inner grouping of two folds: the weight search whole, a tenth of its default work
    models = default_models(baselines="nc", inner_cv=2, inner_repeats=1)
    params = {"folds": 2, "random_state": 0, "models": models}
    local = evaluate_table(table, **params).to_dict(times=False)
    with parallel_backend(scheduler) as client:
        assert client is not None and len(client.scheduler_info()["workers"]) == 2
        on_cluster = evaluate_table(table, **params).to_dict(times=False)
    assert json.dumps(on_cluster, sort_keys=True) == json.dumps(local, sort_keys=True)


@pytest.mark.slow
def test_a_local_cluster_runs_the_block_on_its_workers_and_stops():
    # "local" starts a LocalCluster for the block: the block's joblib work runs in its worker
    # processes (not this one), and the cluster is gone after it.
    with parallel_backend("local") as client:
        assert client is not None and len(client.scheduler_info()["workers"]) == 2
        pids = set(Parallel(n_jobs=2)(delayed(os.getpid)() for _ in range(4)))
        cluster = client.cluster
    assert os.getpid() not in pids and pids
    assert cluster.status.name == "closed"


@pytest.mark.slow
def test_evaluate_command_takes_dask(scheduler, tmp_path):
    table = make_feature_table(table_i_labels(), seed=0)
    data = tmp_path / "table.csv"
    write_table(table, data)
    outputs = []
    for extra in ([], ["--dask", scheduler]):
        out = tmp_path / f"result{len(extra)}.json"
        small = ["--folds", "2", "--baselines", "nc", "--inner-repeats", "1"]
        result = CliRunner().invoke(app, ["evaluate", str(data), *small, "--json", str(out), *extra])
        assert result.exit_code == 0, result.output
        models = json.loads(out.read_text())["models"]
        outputs.append({name: {k: v for k, v in model.items() if k != "seconds"} for name, model in models.items()})
    assert outputs[0] == outputs[1]


def test_unreachable_scheduler_is_a_clear_error(monkeypatch):
    monkeypatch.setattr("coconcepts.parallel.CONNECT_TIMEOUT", "1s")  # the wait, not its length, is checked
    with pytest.raises(ParameterError, match="cannot reach the Dask scheduler"):
        with parallel_backend("tcp://127.0.0.1:1"):
            pass


def test_without_dask_the_block_runs_locally():
    with parallel_backend(None) as client:
        assert client is None


def test_one_thread_limits_blas_and_openmp_in_the_block_and_restores_them(monkeypatch):
    from threadpoolctl import threadpool_info

    import coconcepts.parallel as parallel

    monkeypatch.setattr(parallel, "_CONTROLLER", None)
    with threadpool_limits(2):  # whatever the suite set: two threads outside the block
        before = [pool["num_threads"] for pool in threadpool_info()]
        with parallel.one_thread():
            assert all(pool["num_threads"] == 1 for pool in threadpool_info())
        assert [pool["num_threads"] for pool in threadpool_info()] == before
    made = parallel._CONTROLLER
    with parallel.one_thread():
        pass
    assert parallel._CONTROLLER is made  # one controller while no module is imported
    monkeypatch.setitem(sys.modules, "a_module_imported_since", object())
    with parallel.one_thread():
        pass
    assert parallel._CONTROLLER is not made  # made again: a new library may have come in
