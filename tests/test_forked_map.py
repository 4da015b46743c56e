"""``forked_map`` and ``forked_call``: work in processes forked from this one, or here where forking is not right."""

from __future__ import annotations

import os
import sys
import threading

import pytest

from coconcepts import parallel
from coconcepts.errors import DataError
from coconcepts.parallel import forked_call, forked_map


def _pid_and_square(value: int) -> tuple[int, int]:
    if value < 0:
        raise ValueError(f"no square of {value} here")
    return os.getpid(), value * value


def test_forked_map_maps_in_order_in_forked_workers_and_raises_their_errors():
    # The function refers to data of this process that never pickles: the workers inherit it.
    unpicklable = {"offset": 10, "lock": threading.Lock()}
    results = list(forked_map(lambda v: (os.getpid(), v + unpicklable["offset"]), range(7), n_jobs=2))
    assert [value for _, value in results] == list(range(10, 17))
    # The first here (the workers inherit what it loaded), the others in the workers.
    assert results[0][0] == os.getpid() and os.getpid() not in {pid for pid, _ in results[1:]}
    with pytest.raises(ValueError, match="no square of -2 here"):
        list(forked_map(_pid_and_square, [1, -2, 3], n_jobs=2))
    assert parallel._FORKED is None  # nothing of a finished map is kept


@pytest.mark.parametrize("why", ["one job", "two items", "not linux", "daemonic"])
def test_forked_map_maps_here_where_it_should_not_fork(why, monkeypatch):
    items, n_jobs = [1, 2, 3], -1
    if why == "one job":
        n_jobs = None
    elif why == "two items":  # the first is mapped here anyway: one worker would not gain
        items = [4, 5]
    elif why == "not linux":
        monkeypatch.setattr(sys, "platform", "darwin")
    else:  # a worker of a multiprocessing pool, which may not have children
        monkeypatch.setattr(parallel.multiprocessing.current_process(), "daemon", True, raising=False)
    results = list(forked_map(_pid_and_square, items, n_jobs=n_jobs))
    assert results == [(os.getpid(), v * v) for v in items]


def _read_or_refuse(path: str) -> str:
    if path.endswith(".bad"):
        raise DataError("feature value 'x' is not a number", file=path, row=3, column="a:b")
    return f"read {path} in {os.getpid()}"


def test_forked_call_returns_the_childs_result_or_raises_its_error_whole():
    result = forked_call(_read_or_refuse, "t.csv").result()
    assert result.startswith("read t.csv in ") and result != f"read t.csv in {os.getpid()}"
    with pytest.raises(DataError) as raised:
        forked_call(_read_or_refuse, "t.bad").result()
    # Where it is wrong survives the trip back, as the command line prints it.
    assert (raised.value.file, raised.value.row, raised.value.column) == ("t.bad", 3, "a:b")


def test_forked_call_calls_here_where_it_should_not_fork(monkeypatch):
    monkeypatch.setattr(sys, "platform", "win32")
    assert forked_call(_read_or_refuse, "t.csv").result() == f"read t.csv in {os.getpid()}"
    with pytest.raises(DataError, match="line 3"):
        forked_call(_read_or_refuse, "t.bad").result()


def test_fit_reads_its_table_itself_when_the_forked_reader_dies(tmp_path, monkeypatch):
    from concurrent.futures import Future
    from concurrent.futures.process import BrokenProcessPool

    from typer.testing import CliRunner

    from coconcepts.cli import app
    from coconcepts.data.paper import table_i_labels
    from coconcepts.data.synthetic import make_feature_table
    from coconcepts.data.table_io import write_table

    write_table(make_feature_table(table_i_labels(), seed=0), tmp_path / "learn.csv")

    calls = []

    def killed(function, /, *args, **kwargs):
        calls.append(function.__name__)
        dead = Future()
        dead.set_exception(BrokenProcessPool("A process in the process pool was terminated abruptly"))
        return dead

    monkeypatch.setattr(parallel, "forked_call", killed)
    result = CliRunner().invoke(app, ["fit", str(tmp_path / "learn.csv"), "-o", str(tmp_path / "m.json"),
                                      "--setting", "paper"])
    assert result.exit_code == 0, result.output
    assert calls == ["read_table"] and (tmp_path / "m.json").exists()
