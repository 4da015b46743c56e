"""Cup handles, a probe off by default: a mug's recording is unchanged without them; with them
its cloud reaches out to one side, its mass grows by the handle's, and the fingers still close
on the body."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from coconcepts.world import SENSOR_SETS, make_catalogue, sensor_parameters, simulate_grasp, simulate_object
from coconcepts.world.depth_camera import depth_image_cloud, place_object, ray_cast
from coconcepts.world.variety import add_handle

ICUB = sensor_parameters("icub")
HANDLES = replace(ICUB, cup_handles=True)
#: The ideal camera without range noise: the geometry alone.
STILL = replace(SENSOR_SETS["ideal"], range_noise_m=0.0)


def _mug(seed: int = 0):
    """A straight cup of the icub world (cup_04 of seed 0)."""
    mug = make_catalogue(seed, ICUB)[13]
    assert mug.noun == "cup" and mug.variant == "straight"
    return mug


def test_handles_are_off_in_every_sensor_set_and_a_mugs_recording_is_as_it_was():
    assert not any(parameters.cup_handles for parameters in SENSOR_SETS.values())
    mug = _mug()
    assert mug.handle is None
    recording = simulate_object(mug, np.random.default_rng(0), ICUB)
    # pinned before handles existed (icub, seed 0, cup_04, recording stream 0), to 1e-9: not
    # to the bit, so that another numpy's last digits do not fail it
    assert len(recording.cloud) == 2639
    assert float(recording.cloud.sum()) == pytest.approx(1154.2499913864654, rel=1e-9)
    assert float(np.sum(recording.sound**2)) == pytest.approx(3.087769713252783, rel=1e-9)
    assert float(recording.tactile["index_kpa"].sum()) == pytest.approx(12211.914893617022, rel=1e-9)
    assert float(recording.joints["index_flexion_rad"].sum()) == pytest.approx(165.4975, rel=1e-9)
    assert mug.mass_kg == pytest.approx(0.048975211361094825, rel=1e-9)


@pytest.mark.parametrize("parameters", [HANDLES, replace(SENSOR_SETS["kinect"], cup_handles=True)])
def test_only_mugs_get_a_handle_drawn_last(parameters):
    plain = make_catalogue(1, replace(parameters, cup_handles=False))
    handled = make_catalogue(1, parameters)
    for before, after in zip(plain, handled, strict=True):
        mug = after.shape == "cup" and after.profile is None
        assert (after.handle is not None) == mug
        # every other draw of the object stays as it was: the body, its form and its poles
        assert replace(after, handle=None, mass_kg=before.mass_kg) == before
        if mug:
            density = after.material.density_kg_m3
            assert after.mass_kg - before.mass_kg == pytest.approx(density * after.handle.volume_m3)
    assert any(s.handle is not None for s in handled)


def test_a_handle_is_seen_on_its_side_and_weighs_its_volume():
    mug = _mug()
    handled = add_handle(mug, np.random.default_rng(0), yaw=np.pi / 2)  # to the robot's left (+y)
    handle, radius = handled.handle, mug.width_m / 2
    extent = handle.top_m - handle.bottom_m
    t, b = handle.thickness_m, handle.strip_width_m
    volume = 2 * (handle.outer_m - handle.joint_m) * b * t + (extent - 2 * t) * b * t
    assert handle.volume_m3 == pytest.approx(volume)
    assert handled.mass_kg == pytest.approx(mug.mass_kg + mug.material.density_kg_m3 * volume)
    assert 0.5 * mug.height_m <= extent <= 0.8 * mug.height_m
    assert (handled.width_m, handled.height_m, handled.poles) == (mug.width_m, mug.height_m, mug.poles)

    def cloud(spec):
        placement = place_object(spec, np.random.default_rng(3), STILL)
        points = depth_image_cloud(spec, placement, np.random.default_rng(4), STILL)
        return points - placement.position

    plain, seen = cloud(mug), cloud(handled)
    assert np.hypot(plain[:, 0], plain[:, 1]).max() < radius + 1e-6
    beyond = seen[np.hypot(seen[:, 0], seen[:, 1]) > radius + 0.003]
    assert len(beyond) > 50
    assert np.all(beyond[:, 1] > radius)  # on its side only, out to its bar
    assert handle.outer_m - 0.003 < beyond[:, 1].max() <= handle.outer_m + 1e-9
    # a ray straight down onto the upper arm meets its top, facing up
    origin = np.array([[0.0, (handle.joint_m + handle.outer_m) / 2, 1.0]])
    distance, normal = ray_cast(handled, origin, np.array([[0.0, 0.0, -1.0]]), return_normals=True)
    assert distance[0] == pytest.approx(1.0 - handle.top_m)
    assert normal[0] == pytest.approx([0.0, 0.0, 1.0])


def test_the_fingers_close_on_the_body_not_the_handle():
    mug = _mug()
    handled = add_handle(mug, np.random.default_rng(0), yaw=np.pi / 2)
    seen_width = handled.handle.outer_m + mug.width_m / 2  # the camera sees the handle too
    grasp = simulate_grasp(handled, np.random.default_rng(0), HANDLES, seen_width_m=seen_width)
    touched = np.argmax(grasp.force[:, 0] > 0)
    assert grasp.aperture[0, 0] == pytest.approx(seen_width + HANDLES.pregrasp_clearance_m)
    assert mug.width_m - 1e-3 <= grasp.aperture[touched, 0] <= mug.width_m
