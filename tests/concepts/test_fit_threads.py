"""Every fit computes on one BLAS thread, and the caller's limits come back after it."""

from __future__ import annotations

import pytest
from threadpoolctl import threadpool_info, threadpool_limits

from coconcepts import CoLearner
from coconcepts.concepts import colearner
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table


def _blas_threads() -> set[int]:
    return {pool["num_threads"] for pool in threadpool_info() if pool["user_api"] == "blas"}


def test_a_fit_runs_on_one_blas_thread_and_gives_the_callers_threads_back(monkeypatch):
    table = make_feature_table(table_i_labels(), seed=0)
    seen = []
    original = colearner.check_features

    def recording(*args, **kwargs):  # called inside the fit, where the limit holds
        seen.append(_blas_threads())
        return original(*args, **kwargs)

    monkeypatch.setattr(colearner, "check_features", recording)
    with threadpool_limits(2, user_api="blas"):
        if _blas_threads() != {2}:
            pytest.skip(f"this BLAS does not take 2 threads ({_blas_threads()})")
        CoLearner(random_state=0).fit(table.features, table.nouns, table.poles, modalities=table.modalities)
        assert seen and all(threads == {1} for threads in seen), seen
        assert _blas_threads() == {2}
