"""Within-noun shape variety (icub): tapered and bottle-shaped cylinders, tapered cups, squashed
balls, boxes of varied aspect; seen by the camera as drawn, weighed by their volume, poles kept."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from coconcepts.world import make_catalogue, sensor_parameters, simulate_object
from coconcepts.world.bodies import body_mass
from coconcepts.world.depth_camera import ray_cast
from coconcepts.world.variety import VARIANTS, profile_radius, vary_shape

ICUB = sensor_parameters("icub")


def _solid(spec, **changes):
    """``spec`` as a solid body with a stated form (mass recomputed)."""
    spec = replace(spec, wall_m=None, **changes)
    return replace(spec, mass_kg=body_mass(spec))


def _down(spec, x: float) -> float:
    """Height where a ray straight down at (x, 0) first meets the body (nan: it misses)."""
    distance = ray_cast(spec, np.array([[x, 0.0, 1.0]]), np.array([[0.0, 0.0, -1.0]]))[0]
    return 1.0 - distance if np.isfinite(distance) else float("nan")


def test_the_variety_is_icubs_only_and_leaves_the_poles_and_the_old_sets():
    assert ICUB.shape_variety and not sensor_parameters("kinect").shape_variety
    plain = make_catalogue(0, replace(ICUB, shape_variety=False))
    varied = make_catalogue(0, ICUB)
    assert [s.poles for s in plain] == [s.poles for s in varied]
    # the body is drawn first, the form after it: stiffness, contents and the drawn sizes stay
    assert [(s.material, s.contents, s.width_m) for s in plain] == [(s.material, s.contents, s.width_m) for s in varied]
    assert all(s.variant == "" and s.profile is None for s in plain)
    seen = {(s.noun, s.variant) for seed in range(3) for s in make_catalogue(seed, ICUB)}
    assert seen == {(noun, v) for noun, variants in VARIANTS.items() for v in variants}


def test_a_bottle_is_seen_with_its_shoulder_and_neck():
    cylinder = next(s for s in make_catalogue(0) if s.noun == "cylinder")
    radius, height = cylinder.width_m / 2, cylinder.height_m
    knots = ((0.0, radius), (0.6 * height, radius), (0.8 * height, 0.4 * radius), (height, 0.4 * radius))
    bottle = _solid(cylinder, variant="bottle", profile=knots)
    assert _down(bottle, 0.2 * radius) == pytest.approx(height)  # the neck's top
    # halfway out from the neck to the body's wall, a ray meets the shoulder halfway up it
    assert _down(bottle, 0.7 * radius) == pytest.approx(0.7 * height, abs=1e-9)
    assert np.isnan(_down(bottle, 1.01 * radius))
    assert profile_radius(bottle, 0.3 * height) == radius
    # its mass is the volume of the three frusta times the density
    volume = np.pi * (0.6 * height * radius**2
                      + 0.2 * height * (radius**2 + 0.4 * radius**2 + 0.16 * radius**2) / 3
                      + 0.2 * height * 0.16 * radius**2)
    expected = volume * bottle.material.density_kg_m3 + bottle.contents.n_items * bottle.contents.item_mass_kg
    assert bottle.mass_kg == pytest.approx(expected)


def test_a_tapered_cup_shows_its_rim_and_a_narrower_bottom():
    cup = next(s for s in make_catalogue(0) if s.noun == "cup")
    rim, wall = cup.width_m / 2, cup.wall_m
    tapered = replace(cup, variant="tapered", profile=((0.0, 0.7 * rim), (cup.height_m, rim)))
    assert _down(tapered, rim - wall / 2) == pytest.approx(cup.height_m)  # the rim
    assert _down(tapered, 0.0) == pytest.approx(wall)  # the inside bottom
    # a ray going up just beside the narrow base meets the outer wall where it has widened to it
    up = ray_cast(tapered, np.array([[0.8 * rim, 0.0, -1.0]]), np.array([[0.0, 0.0, 1.0]]))[0]
    assert np.isfinite(up)
    assert body_mass(tapered) < body_mass(cup)


def test_a_squashed_ball_is_an_ellipsoid_and_its_normals_are_the_surfaces():
    ball = next(s for s in make_catalogue(0) if s.noun == "ball")
    squashed = _solid(ball, variant="squashed", height_m=0.9 * ball.width_m)
    assert _down(squashed, 0.0) == pytest.approx(squashed.height_m)
    assert profile_radius(squashed, squashed.height_m / 2) == pytest.approx(ball.width_m / 2)
    origin, direction = np.array([[0.6 * ball.width_m / 2, 0.0, 1.0]]), np.array([[0.0, 0.0, -1.0]])
    _, normal = ray_cast(squashed, origin, direction, return_normals=True)
    # on x²/a² + (z - c)²/b² = 1 the normal is (x / a², (z - c) / b²), normalised
    a, b = ball.width_m / 2, squashed.height_m / 2
    z = _down(squashed, 0.6 * a)
    expected = np.array([0.6 * a / a**2, 0.0, (z - b) / b**2])
    assert normal[0] == pytest.approx(expected / np.linalg.norm(expected))


def test_varied_objects_are_simulated_and_their_walls_fit_them():
    specs = [s for seed in range(3) for s in make_catalogue(seed, ICUB)]
    for spec in specs:
        assert spec.mass_kg > 0
        if spec.wall_m is not None and spec.profile is not None:
            assert spec.wall_m <= 0.2 * 2 * min(r for _, r in spec.profile) + 1e-12
    bottle = next(s for s in specs if s.variant == "bottle")
    recording = simulate_object(bottle, np.random.default_rng(0), ICUB)
    assert len(recording.cloud) > 100 and recording.tactile[["index_kpa", "middle_kpa"]].to_numpy().max() > 0
    assert vary_shape(bottle, np.random.default_rng(1)).variant in VARIANTS["cylinder"]
