"""The main job run small once per session, read by the tests of the report and of the walk-through."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from coconcepts.cli import app

#: The main job small: seed 3, its numbers at the defaults but for Fig. 5b's corruptions, the
#: sweep's points (neither reaches the test set's accuracy) and one world (the further worlds of
#: the default ``--seeds 5`` are checked with two, tests/experiments/test_reproduction.py).
SEED = 3
SMALL_REPRODUCE = ["--seed", str(SEED), "--jobs", "1", "--corruption-seeds", "2", "--sweep-points", "3", "--seeds", "1"]


def reproduce_into(out) -> None:
    """``coconcepts reproduce --out OUT`` with :data:`SMALL_REPRODUCE`."""
    result = CliRunner().invoke(app, ["reproduce", "--out", str(out), *SMALL_REPRODUCE])
    assert result.exit_code == 0, result.output


@pytest.fixture(scope="session")
def reproduced(tmp_path_factory):
    """One small run of the command (the whole pipeline), its folder read by the tests; the
    tests that read it share an xdist group, so that one worker runs it once."""
    out = tmp_path_factory.mktemp("reproduce") / "a"
    reproduce_into(out)
    return out
