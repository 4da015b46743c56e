"""The icub sensor set: people's graded labels over bodies that cross the boundaries, the iCub's skin,
encoders and a room's noise; Table I kept exactly, the old sets unchanged."""

from __future__ import annotations

import json
from dataclasses import replace
from importlib import resources

import numpy as np
import pytest

from coconcepts.errors import ParameterError
from coconcepts.world import (
    DEFAULT_SENSORS,
    TALL_HEIGHT_M,
    THIN_WIDTH_M,
    WorldParameters,
    fingertip_pressure,
    joint_encoders,
    make_catalogue,
    physical_poles,
    sensor_parameters,
    shaking_sound,
    simulate_grasp,
    simulate_object,
)
from coconcepts.world.annotators import Annotators, annotator_share
from coconcepts.world.catalogue import TEST_MAKEUP, object_blueprints

TABLES = json.loads(resources.files("coconcepts").joinpath("data/paper_tables.json").read_text("utf-8"))
ICUB = sensor_parameters("icub")


def _counts(specs) -> dict:
    counts = {noun: dict.fromkeys(TABLES["adjectives"], 0) for noun in TABLES["nouns"]}
    for spec in specs:
        for pole in spec.poles.values():
            counts[spec.noun][pole] += 1
    return counts


def test_icub_is_the_default_and_the_old_sets_stay():
    assert DEFAULT_SENSORS == "icub"
    assert sensor_parameters() is ICUB
    assert sensor_parameters("kinect").label_model == "threshold"
    with pytest.raises(ParameterError, match="unknown sensor set 'icu'"):
        sensor_parameters("icu")


@pytest.mark.parametrize("seed", [0, 3])
def test_annotated_learning_objects_keep_table_I_and_test_objects_their_make_up(seed):
    catalogue = make_catalogue(seed, ICUB)
    assert _counts([s for s in catalogue if s.split == "learn"]) == TABLES["table_I_counts"]
    test = [s for s in catalogue if s.split == "test"]
    axes = ("hard-soft", "noisy-silent", "tall-short", "thin-thick")
    # icub's test objects are of the learning objects' kinds (test_makeup "as_learning")
    expected = [b for b in object_blueprints("as_learning") if b.split == "test"]
    assert [(s.noun, *[s.poles[a] for a in axes]) for s in test] == [(b.noun, *[b.poles[a] for a in axes])
                                                                      for b in expected]
    varied = [s for s in make_catalogue(seed, replace(ICUB, test_makeup="varied")) if s.split == "test"]
    assert [(s.noun, *[s.poles[a] for a in axes]) for s in varied] == list(TEST_MAKEUP)


def test_the_threshold_catalogue_is_unchanged_by_the_new_code():
    # ideal and kinect draw their bodies as before: same seed, same bodies, poles by threshold
    assert make_catalogue(0) == make_catalogue(0, sensor_parameters("kinect"))
    assert all(physical_poles(s) == dict(s.poles) and s.agreement == {} for s in make_catalogue(0))


def test_some_annotated_objects_are_borderline_and_cross_the_thresholds():
    specs = [s for seed in range(5) for s in make_catalogue(seed, ICUB)]
    shares = [v for s in specs for a, v in s.agreement.items() if a != "round-edgy"]
    assert all(0.0 < v <= 1.0 for v in shares)
    assert sum(v < 0.7 for v in shares) >= 20  # people disagree on a fair number of them
    # a pole is no longer a side of the threshold: some tall objects are below it, some thin above
    assert any(s.poles["tall-short"] == "tall" and s.height_m < TALL_HEIGHT_M for s in specs) or any(
        s.poles["tall-short"] == "short" and s.height_m >= TALL_HEIGHT_M for s in specs
    )
    assert any(s.poles["thin-thick"] == "thin" and s.width_m >= THIN_WIDTH_M for s in specs) or any(
        s.poles["thin-thick"] == "thick" and s.width_m < THIN_WIDTH_M for s in specs
    )
    assert any(physical_poles(s) != dict(s.poles) for s in specs)


def test_annotator_share_is_a_logistic_about_each_threshold():
    a = Annotators()
    assert annotator_share("tall-short", TALL_HEIGHT_M, a) == pytest.approx(0.5)
    assert annotator_share("tall-short", 0.14, a) == pytest.approx(1 / (1 + np.exp(-1)))
    assert annotator_share("thin-thick", 0.05, a) > 0.5 > annotator_share("thin-thick", 0.07, a)
    assert annotator_share("hard-soft", 1e6, a) == pytest.approx(0.5)
    assert annotator_share("noisy-silent", 0.0, a) == 0.0
    assert annotator_share("noisy-silent", 0.05, a) > 0.99
    with pytest.raises(ParameterError, match="height_scale_m"):
        Annotators(height_scale_m=0.0)


def test_icub_recordings_repeat_for_a_seed():
    spec = make_catalogue(0, ICUB)[0]
    one = simulate_object(spec, np.random.default_rng(5), ICUB)
    two = simulate_object(spec, np.random.default_rng(5), ICUB)
    assert np.array_equal(one.sound, two.sound) and np.array_equal(one.cloud, two.cloud)
    assert one.tactile.equals(two.tactile) and one.joints.equals(two.joints)


def test_the_skin_reports_whole_counts_and_the_joints_whole_steps():
    spec = make_catalogue(0, ICUB)[0]
    trace = simulate_grasp(spec, np.random.default_rng(1), ICUB)
    tactile = fingertip_pressure(trace, np.random.default_rng(2), ICUB)
    counts = tactile[["index_kpa", "middle_kpa"]].to_numpy() / (ICUB.tactile_saturation_kpa / ICUB.tactile_counts)
    assert np.allclose(counts, np.round(counts))
    joints = joint_encoders(trace, np.random.default_rng(3), ICUB)
    steps = joints[["index_flexion_rad", "middle_flexion_rad"]].to_numpy() / ICUB.encoder_resolution_rad
    assert np.allclose(steps, np.round(steps))


def test_skin_drift_and_sensitivity_vary_from_grasp_to_grasp():
    spec = make_catalogue(0, ICUB)[0]
    trace = simulate_grasp(spec, np.random.default_rng(1), ICUB)
    quiet = replace(ICUB, tactile_noise_kpa=0.0, tactile_counts=0)
    peaks = [fingertip_pressure(trace, np.random.default_rng(k), quiet)["index_kpa"].max() for k in range(8)]
    assert np.std(peaks) > 1.0  # kPa: the same squeeze reads differently
    still = replace(quiet, tactile_gain_spread=0.0, tactile_drift_kpa=0.0, tactile_drift_rate_kpa_s=0.0)
    same = [fingertip_pressure(trace, np.random.default_rng(k), still)["index_kpa"].max() for k in range(3)]
    assert np.ptp(same) == 0.0


def test_the_room_is_heard():
    silent = next(s for s in make_catalogue(0, ICUB) if s.contents.n_items == 0)
    quiet = replace(ICUB, room_noise_rms=0.0)
    before = int(ICUB.silence_s * ICUB.sample_rate)  # the recording before the shake: the room alone
    loud = np.sqrt(np.mean(shaking_sound(silent, np.random.default_rng(0), ICUB)[:before] ** 2))
    calm = np.sqrt(np.mean(shaking_sound(silent, np.random.default_rng(0), quiet)[:before] ** 2))
    assert loud > calm * 1.2


def test_an_unknown_label_model_is_one_clear_error():
    with pytest.raises(ParameterError, match="label_model"):
        make_catalogue(0, WorldParameters(label_model="voting"))
