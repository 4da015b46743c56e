"""Fixtures every room of the tests shares: the toy table of Table I and one fitted model per kind.

Fitted once per session, not once per test: a test that changes a model takes a copy
(``copy.deepcopy``), and one that needs another setting or seed fits its own. The slow tests
(``@pytest.mark.slow``, registered in pyproject.toml) are left out by ``pytest -m "not slow"``,
the quick subset of CONTRIBUTING.md.
"""

from __future__ import annotations

import pytest

from coconcepts.concepts.colearner import CoLearner
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table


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
