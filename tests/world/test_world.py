"""The simulated world: Table I's counts, physics that makes sense, seeds that repeat."""

from __future__ import annotations

import json
from dataclasses import replace
from importlib import resources

import numpy as np
import pytest
from joblib import parallel_config

from coconcepts.data.recordings import find_recordings, read_recording
from coconcepts.world import (
    TALL_HEIGHT_M,
    THIN_WIDTH_M,
    Contents,
    Material,
    WorldParameters,
    depth_image_cloud,
    fingertip_pressure,
    joint_encoders,
    make_catalogue,
    object_blueprints,
    physical_poles,
    place_object,
    ray_cast,
    shaking_sound,
    simulate_grasp,
    simulate_object,
    simulate_world,
)

TABLES = json.loads(
    resources.files("coconcepts").joinpath("data/paper_tables.json").read_text("utf-8")
)
AXES = [f"{first}-{second}" for first, second in TABLES["axes"]]
NOISE_FREE = replace(WorldParameters(), range_noise_m=0.0)


def _by_id(seed: int = 0) -> dict:
    return {spec.object_id: spec for spec in make_catalogue(seed)}


def _counts(specs) -> dict:
    counts = {noun: dict.fromkeys(TABLES["adjectives"], 0) for noun in TABLES["nouns"]}
    for spec in specs:
        for pole in spec.poles.values():
            counts[spec.noun][pole] += 1
    return counts


# -- the catalogue ------------------------------------------------------------------------


@pytest.mark.parametrize("seed", [0, 1, 7])
def test_learning_objects_have_exactly_table_I(seed):
    learning = [spec for spec in make_catalogue(seed) if spec.split == "learn"]
    assert len(learning) == 20
    assert _counts(learning) == TABLES["table_I_counts"]
    per_noun = {noun: sum(s.noun == noun for s in learning) for noun in TABLES["nouns"]}
    assert per_noun == TABLES["learning_objects_per_noun"]


def test_test_objects_five_per_noun_with_every_pole():
    test = [spec for spec in make_catalogue(0) if spec.split == "test"]
    assert len(test) == 20
    assert {noun: sum(s.noun == noun for s in test) for noun in TABLES["nouns"]} == dict.fromkeys(
        TABLES["nouns"], 5
    )
    seen = {pole for spec in test for pole in spec.poles.values()}
    assert seen == set(TABLES["adjectives"])
    # kinds rare or absent in learning are there
    kinds = {(s.noun, s.poles["hard-soft"], s.poles["tall-short"]) for s in test}
    assert ("cylinder", "soft", "tall") in kinds and ("box", "hard", "tall") in kinds


def test_ids_unique_and_every_axis_present():
    blueprints = object_blueprints()
    assert len({b.object_id for b in blueprints}) == 40
    assert all(list(b.poles) == AXES for b in blueprints)


@pytest.mark.parametrize("seed", range(5))
def test_poles_follow_from_the_sampled_bodies(seed):
    for spec in make_catalogue(seed):
        assert physical_poles(spec) == dict(spec.poles)
        # tall/short and thin/thick by the documented thresholds, with a labeller's margin
        if spec.poles["tall-short"] == "tall":
            assert spec.height_m >= TALL_HEIGHT_M + 0.01
        else:
            assert spec.height_m <= TALL_HEIGHT_M - 0.01
        assert (spec.width_m < THIN_WIDTH_M) == (spec.poles["thin-thick"] == "thin")
        assert spec.mass_kg > 0
        assert (spec.contents.n_items > 0) == (spec.poles["noisy-silent"] == "noisy")


def test_different_seeds_draw_different_bodies():
    first, second = make_catalogue(0), make_catalogue(1)
    assert [s.poles for s in first] == [s.poles for s in second]
    assert [s.height_m for s in first] != [s.height_m for s in second]
    assert make_catalogue(0) == first


# -- the depth camera ---------------------------------------------------------------------


def _camera_cloud(spec, seed=0, parameters=NOISE_FREE):
    rng = np.random.default_rng(seed)
    placement = place_object(spec, rng, parameters)
    return depth_image_cloud(spec, placement, rng, parameters), placement


def test_box_cloud_is_its_visible_faces_only():
    box = _by_id()["box_01"]
    cloud, placement = _camera_cloud(box)
    assert len(cloud) == NOISE_FREE.cloud_points
    local = cloud - placement.position  # boxes are not turned by default
    half = np.array([box.depth_m / 2, box.width_m / 2])
    upper = np.array([half[0], half[1], box.height_m])
    lower = np.array([-half[0], -half[1], 0.0])
    assert np.all(local >= lower - 1e-9) and np.all(local <= upper + 1e-9)
    # each point lies on a face, and that face is turned to the camera
    camera = np.asarray(NOISE_FREE.camera_position_m) - placement.position
    normals = np.vstack([np.eye(3), -np.eye(3)])
    for normal, bound in zip(normals, np.concatenate([upper, -lower]), strict=True):
        on_face = np.abs(local @ normal - bound) < 1e-9
        if on_face.any():
            assert normal @ (camera - normal * bound) > 0, normal
    assert not np.any(np.abs(local[:, 2]) < 1e-6)  # never the bottom
    assert not np.any(np.abs(local[:, 0] - half[0]) < 1e-9)  # never the far face


def test_noisy_box_cloud_within_bounding_box_plus_noise():
    parameters = WorldParameters()
    box = _by_id()["box_03"]
    cloud, placement = _camera_cloud(box, parameters=parameters)
    local = cloud - placement.position
    margin = 5 * parameters.range_noise_m
    half = np.array([box.depth_m / 2, box.width_m / 2, box.height_m])
    assert np.all(local[:, :2] >= -half[:2] - margin) and np.all(local[:, :2] <= half[:2] + margin)
    assert np.all(local[:, 2] <= box.height_m + margin)
    assert np.all(local[:, 2] > parameters.segmentation_margin_m)


def test_cup_cloud_sees_into_its_cavity():
    cup = _by_id()["cup_01"]
    cloud, placement = _camera_cloud(cup)
    local = cloud - placement.position
    radius = np.hypot(local[:, 0], local[:, 1])
    inner = cup.width_m / 2 - cup.wall_m
    in_cavity = (radius <= inner + 1e-9) & (local[:, 2] < cup.height_m - 1e-6)
    assert in_cavity.sum() > 100
    assert np.all(radius <= cup.width_m / 2 + 1e-9)


def test_ball_cloud_on_its_sphere_and_upper_side():
    ball = _by_id()["ball_02"]
    cloud, placement = _camera_cloud(ball)
    radius = ball.width_m / 2
    centre = placement.position + np.array([0.0, 0.0, radius - placement.sag_m])
    assert np.allclose(np.linalg.norm(cloud - centre, axis=1), radius)
    assert np.mean(cloud[:, 2] > centre[2]) > 0.6  # the camera looks down on it


def test_ray_cast_known_distances():
    ball = _by_id()["ball_03"]
    origin = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, ball.width_m / 2]])
    direction = np.array([[0.0, 0.0, -1.0], [0.0, 0.0, 1.0]])  # down onto it; past it
    distances = ray_cast(ball, origin, direction)
    assert distances[0] == pytest.approx(1.0 - ball.width_m)
    assert np.isinf(distances[1])


# -- the microphone -----------------------------------------------------------------------


def _impact_band_energy(sound, sample_rate, low_hz=1000.0):
    spectrum = np.abs(np.fft.rfft(sound)) ** 2
    return spectrum[np.fft.rfftfreq(len(sound), 1 / sample_rate) > low_hz].sum()


def test_noisy_objects_rattle_in_the_impact_band():
    parameters = WorldParameters()
    energy = {}
    for spec in make_catalogue(0):
        sound = shaking_sound(spec, np.random.default_rng(1), parameters)
        assert np.all(np.abs(sound) <= 1) and len(sound) == 27200
        energy[spec.object_id] = (spec, _impact_band_energy(sound, parameters.sample_rate))
    silent = [e for s, e in energy.values() if s.poles["noisy-silent"] == "silent"]
    hard_noisy = [e for s, e in energy.values() if s.poles["noisy-silent"] == "noisy"
                  and s.poles["hard-soft"] == "hard"]
    assert min(hard_noisy) > 3 * max(silent)
    # the same body, emptied, goes quiet
    cup = energy["cup_01"][0]
    emptied = shaking_sound(replace(cup, contents=Contents()), np.random.default_rng(1), parameters)
    assert energy["cup_01"][1] > 10 * _impact_band_energy(emptied, parameters.sample_rate)


# -- fingertips and joints ----------------------------------------------------------------


def test_hard_fingertip_pressure_rises_faster_and_higher_than_soft():
    parameters = WorldParameters()
    hard = _by_id()["cylinder_05"]
    soft = replace(hard, material=Material(5e4, 60.0, 0.3), wall_m=None)
    readings = {}
    for name, spec in (("hard", hard), ("soft", soft)):
        trace = simulate_grasp(spec, np.random.default_rng(0), parameters)
        readings[name] = fingertip_pressure(trace, np.random.default_rng(0), parameters)
    peak = {name: frame[["index_kpa", "middle_kpa"]].to_numpy().max() for name, frame in
            readings.items()}
    assert peak["hard"] > 2 * peak["soft"]

    def time_to_half_peak(frame):
        values = frame["index_kpa"].to_numpy()
        first = np.argmax(values > 0.1 * values.max())
        return frame["time"].iloc[np.argmax(values > 0.5 * values.max())] - frame["time"].iloc[first]

    assert time_to_half_peak(readings["hard"]) < time_to_half_peak(readings["soft"])


def test_joints_follow_the_grasp_width_and_the_give():
    parameters = WorldParameters()
    specs = _by_id()
    final = {}
    for name in ("cylinder_03", "cylinder_01", "cylinder_06"):  # hard thin, hard thick, soft thin
        trace = simulate_grasp(specs[name], np.random.default_rng(0), parameters)
        joints = joint_encoders(trace, np.random.default_rng(0), parameters)
        assert list(joints.columns) == ["time", "index_flexion_rad", "middle_flexion_rad"]
        steps = np.diff(joints["index_flexion_rad"].to_numpy())
        steps = np.abs(steps[steps != 0])
        assert np.allclose(steps / parameters.encoder_resolution_rad,
                           np.round(steps / parameters.encoder_resolution_rad))
        final[name] = joints["index_flexion_rad"].iloc[-20:].mean()
        by_width = (parameters.hand_open_aperture_m - specs[name].width_m) / (
            2 * parameters.finger_length_m)
        final[name + " width"] = by_width
    assert final["cylinder_03"] > final["cylinder_01"]  # thinner: fingers flex more
    assert final["cylinder_03"] == pytest.approx(final["cylinder_03 width"], abs=0.03)
    # the soft one gives: the joints close well beyond its width
    assert final["cylinder_06"] - final["cylinder_06 width"] > 0.04


# -- the whole world ----------------------------------------------------------------------


@pytest.mark.slow
def test_same_seed_same_bytes_whatever_the_jobs(tmp_path):
    calls = []
    first = simulate_world(tmp_path / "a", seed=3, on_progress=lambda d, t: calls.append((d, t)))
    # Threads, not processes: the same out-of-order completion, without a pool's start-up.
    with parallel_config(backend="threading"):
        second = simulate_world(tmp_path / "b", seed=3, n_jobs=2)
    assert calls == [(done, 40) for done in range(1, 41)]
    assert [p.relative_to(tmp_path / "a") for p in first] == [
        p.relative_to(tmp_path / "b") for p in second]
    files = sorted(p.relative_to(tmp_path / "a") for p in (tmp_path / "a").rglob("*") if p.is_file())
    assert len(files) == 40 * 5
    for name in files:
        assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    recordings = [read_recording(folder) for folder in find_recordings(tmp_path / "a")]
    assert sorted(r.split for r in recordings).count("learn") == 20
    assert all(r.poles == dict(zip(AXES, r.poles.values(), strict=True)) for r in recordings)


def test_different_seeds_give_different_recordings():
    spec = make_catalogue(0)[0]
    one = simulate_object(spec, np.random.default_rng(0))
    other = simulate_object(spec, np.random.default_rng(1))
    again = simulate_object(spec, np.random.default_rng(0))
    assert not np.array_equal(one.cloud, other.cloud)
    assert not np.array_equal(one.sound, other.sound)
    assert np.array_equal(one.cloud, again.cloud) and np.array_equal(one.sound, again.sound)
    assert one.tactile.equals(again.tactile) and one.joints.equals(again.joints)


def test_bad_seed_is_refused(tmp_path):
    with pytest.raises(ValueError, match="non-negative"):
        simulate_world(tmp_path, seed=-1)
