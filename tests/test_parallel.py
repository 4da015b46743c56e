"""The same work on a real Dask cluster (a LocalCluster) gives the same numbers as a local run.

Each test that starts a cluster is marked ``slow`` (a cluster starts in seconds); the work on it
is small: the co-learner's rows and one baseline, two folds.
"""

from __future__ import annotations

import json

import pytest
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


@pytest.fixture(scope="module")
def recordings(tmp_path_factory):
    folder = tmp_path_factory.mktemp("world")
    simulate_world(folder, seed=5)
    return folder


@pytest.mark.slow
def test_extract_on_a_local_cluster_equals_a_local_run(recordings, tmp_path):
    runner = CliRunner()
    local, cluster = tmp_path / "local.csv", tmp_path / "cluster.csv"
    assert runner.invoke(app, ["extract", str(recordings), "-o", str(local), "--jobs", "1"]).exit_code == 0
    result = runner.invoke(app, ["extract", str(recordings), "-o", str(cluster), "--dask", "local"])
    assert result.exit_code == 0, result.output
    assert cluster.read_bytes() == local.read_bytes()


@pytest.mark.slow
def test_evaluate_on_a_local_cluster_equals_a_local_run():
    table = make_feature_table(table_i_labels(), seed=0)
    from coconcepts.evaluation import default_models

    # one inner grouping of two folds: the weight search whole, a tenth of its default work
    models = default_models(baselines="nc", inner_cv=2, inner_repeats=1)
    params = {"folds": 2, "random_state": 0, "models": models}
    local = evaluate_table(table, **params).to_dict(times=False)
    with parallel_backend("local") as client:
        assert client is not None and len(client.scheduler_info()["workers"]) == 2
        on_cluster = evaluate_table(table, **params).to_dict(times=False)
    assert json.dumps(on_cluster, sort_keys=True) == json.dumps(local, sort_keys=True)


@pytest.mark.slow
def test_evaluate_command_takes_dask(tmp_path):
    table = make_feature_table(table_i_labels(), seed=0)
    data = tmp_path / "table.csv"
    write_table(table, data)
    outputs = []
    for extra in ([], ["--dask", "local"]):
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
