"""RGNG's compiled loops on the first run after an install: told apart, and compiled once."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

pytest.importorskip("numba")

PROBE = (
    "from coconcepts.concepts.rgng import compiled, estimator\n"
    "before = compiled.needs_compiling()\n"
    "estimator.compile_loops()\n"
    "from coconcepts.concepts.rgng import kernel\n"
    "loops = (kernel._pass, kernel._distance_sums, kernel.outlier_scan)\n"
    "hits = sum(sum(loop.stats.cache_hits.values()) for loop in loops)\n"
    "print(before, compiled.needs_compiling(), hits)\n"
)


@pytest.mark.slow
def test_an_empty_cache_needs_compiling_once(tmp_path):
    # A new NUMBA_CACHE_DIR is the cache of a fresh install.
    env = os.environ | {"NUMBA_CACHE_DIR": str(tmp_path / "numba")}

    def probe() -> list[str]:
        run = subprocess.run([sys.executable, "-c", PROBE], env=env, capture_output=True, text=True, check=True)
        return run.stdout.split()

    assert probe() == ["True", "False", "0"]  # compiled, nothing loaded from the cache
    # The next process loads all three loops from the cache, for the argument types of a fit.
    assert probe() == ["False", "False", "3"]
