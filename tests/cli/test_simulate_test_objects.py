"""``coconcepts simulate --test-objects``: the world's test objects as asked, the sensor set's own by default."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

import coconcepts.world
from coconcepts.cli import app
from coconcepts.world import sensor_parameters


@pytest.fixture()
def simulated_with(monkeypatch):
    """The ``WorldParameters`` ``simulate`` would simulate with (the world itself not simulated)."""
    seen: dict = {}

    def fake(out, *, seed, parameters, n_jobs, on_progress):
        seen["parameters"] = parameters
        return []

    monkeypatch.setattr(coconcepts.world, "simulate_world", fake)
    return seen


@pytest.mark.parametrize("argv, sensors, makeup", [
    ([], "icub", "as_learning"),
    (["--sensors", "kinect"], "kinect", "varied"),
    (["--test-objects", "varied"], "icub", "varied"),
    (["--sensors", "ideal", "--test-objects", "as_learning"], "ideal", "as_learning"),
])
def test_the_test_objects_are_the_sensor_set_s_unless_told(simulated_with, tmp_path, argv, sensors, makeup):
    result = CliRunner().invoke(app, ["simulate", str(tmp_path / "w"), *argv])
    assert result.exit_code == 0, result.output
    parameters = simulated_with["parameters"]
    assert parameters.test_makeup == makeup
    assert f"(seed 0, sensors {sensors}, test objects {makeup})" in result.output  # said, not only done
    # Nothing else of the sensor set changes.
    assert parameters.__class__(**{**vars(sensor_parameters(sensors)), "test_makeup": makeup}) == parameters


def test_unknown_test_objects_are_refused(simulated_with, tmp_path):
    refused = CliRunner().invoke(app, ["simulate", str(tmp_path / "w"), "--test-objects", "same"])
    assert refused.exit_code == 1 and "--test-objects must be varied or as_learning" in refused.output
    assert not simulated_with and not (tmp_path / "w").exists()
