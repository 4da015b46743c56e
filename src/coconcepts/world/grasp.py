"""The grasp: a force-limited pinch of the object between thumb and index and middle fingers.

The hand pre-shapes to the object's width plus ``pregrasp_clearance_m`` and closes at
``finger_speed_m_s``. Each finger ``i`` closes on its own until it touches, then a
proportional force controller sets its closing speed to ``grasp_gain * (F_target_i - F_i)``
(capped at the free speed). The total target is ``grasp_force_n + m g / (2 mu)``, what
friction needs to hold the object's weight; the index finger takes a random share of it
around one half, the middle finger the rest.

Contact mechanics (Hertz): a fingertip of radius ``R_f`` and the object's surface meet with
effective radius ``1/R = 1/R_f + 1/R_o`` (``R_o`` infinite on a box's face, the radius on a
ball, twice the radius on a cylinder's or cup's side, whose other curvature is zero) and
effective modulus ``1/E* = (1 - nu²)/E_f + (1 - nu²)/E_o``. The finger closes the aperture by
``delta`` beyond first touch; the thumb's contact on the other side takes the same force, so
each contact is indented by ``delta / 2`` and::

    F = 4/3 E* sqrt(R) (delta / 2)**1.5 * (1 - rho (1 - exp(-t_contact / tau)))

where the last factor is the material's stress relaxation (``rho`` = its loss factor, at most
0.5; ``tau`` = ``relaxation_time_s``): a soft foam gives way under a held squeeze and the
controller closes further. The contact radius is ``a = sqrt(R delta / 2)`` and the peak
pressure ``p0 = 3 F / (2 pi a²)``: a hard body is touched on a small, highly pressed spot and
reaches its force after a short closing; a soft one yields over a wide spot, slowly.

The index finger touches at half the object's height, the middle finger ``finger_spacing_m``
lower: on a ball it meets a narrower circle (or, on a small ball, nothing at all, and closes
to its stop).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .bodies import ObjectSpec
from .depth_camera import GRAVITY_M_S2
from .parameters import WorldParameters
from .variety import contact_radius, profile_radius

__all__ = ["FINGERS", "GraspTrace", "simulate_grasp"]

#: The two fingers whose tips carry the pressure sensors, in stream order.
FINGERS = ("index", "middle")
#: Integration step of the grasp dynamics; the sensors sample from it.
SIMULATION_STEP_S = 0.001
#: A squeezed body never closes to less than this fraction of its width (fingers stall).
_MIN_WIDTH_FRACTION = 0.5


@dataclass(frozen=True)
class GraspTrace:
    """The true state of a grasp over time, before any sensor sees it.

    Attributes
    ----------
    time : ndarray of shape (n_steps,)
        Seconds since the hand started to close, every ``SIMULATION_STEP_S``.
    aperture : ndarray of shape (n_steps, 2)
        Thumb-to-fingertip distance of index and middle finger, metres.
    force : ndarray of shape (n_steps, 2)
        Normal contact force of each finger, newtons.
    pressure_kpa : ndarray of shape (n_steps, 2)
        Peak contact pressure under each fingertip, kPa (0 without contact).
    """

    time: np.ndarray
    aperture: np.ndarray
    force: np.ndarray
    pressure_kpa: np.ndarray


def _contact_widths(spec: ObjectSpec, spacing: float, index_height: float | None = None) -> list[float | None]:
    """The object's width where each finger touches it (``None``: the finger misses it).

    The index finger touches at ``index_height`` above the table (half the body's height by
    default), the middle finger ``spacing`` lower; only a ball's width changes with height.
    """
    if spec.variant:  # a varied form (coconcepts.world.variety): its width where each finger is
        index = spec.height_m / 2 if index_height is None else index_height
        varied = [2 * profile_radius(spec, z) if spec.shape != "box" else spec.width_m
                  for z in (index, index - spacing)]
        return [w if w > 0 else None for w in varied]
    if spec.shape != "ball":
        return [spec.width_m, spec.width_m]
    radius = spec.width_m / 2
    if index_height is None:  # at the equator
        below = radius**2 - spacing**2
        return [spec.width_m, 2 * float(np.sqrt(below)) if below > 0 else None]
    widths: list[float | None] = []
    for height in (index_height, index_height - spacing):
        below = radius**2 - (height - radius) ** 2
        widths.append(2 * float(np.sqrt(below)) if below > 0 else None)
    return widths


def _object_radius(spec: ObjectSpec, height: float) -> float:
    """The object's radius of curvature where a finger touches it at ``height``."""
    if spec.variant:
        return contact_radius(spec, height)
    return {"box": np.inf, "ball": spec.width_m / 2}.get(spec.shape, spec.width_m)


def simulate_grasp(
    spec: ObjectSpec,
    rng: np.random.Generator,
    parameters: WorldParameters,
    *,
    seen_width_m: float | None = None,
    seen_height_m: float | None = None,
) -> GraspTrace:
    """Integrate the grasp of ``spec`` over ``grasp_duration_s``.

    Parameters
    ----------
    spec : ObjectSpec
        The body.
    rng : numpy.random.Generator
        The share of force the index finger takes.
    parameters : WorldParameters
        Hand, controller and fingertip constants.
    seen_width_m, seen_height_m : float, optional
        The object's width and height as the camera saw them: the hand pre-shapes to the seen
        width plus ``pregrasp_clearance_m`` and the index finger aims at half the seen height
        (``grasp_from_cloud``). By default the true body's.

    Returns
    -------
    GraspTrace
    """
    p = parameters
    n_steps = round(p.grasp_duration_s / SIMULATION_STEP_S)
    time = np.arange(n_steps) * SIMULATION_STEP_S
    index_share = 0.5 + rng.uniform(-p.finger_share_spread, p.finger_share_spread)
    total_target = p.grasp_force_n + spec.mass_kg * GRAVITY_M_S2 / (2 * p.friction_coefficient)
    targets = (total_target * index_share, total_target * (1 - index_share))
    squeeze = 1 - p.poisson_ratio**2
    modulus = 1 / (squeeze / p.fingertip_modulus_pa + squeeze / spec.material.youngs_modulus_pa)
    relaxing = min(0.5, spec.material.loss_factor)
    start = (spec.width_m if seen_width_m is None else seen_width_m) + p.pregrasp_clearance_m
    index_height = None if seen_height_m is None else seen_height_m / 2
    aperture = np.empty((n_steps, 2))
    force = np.zeros((n_steps, 2))
    pressure = np.zeros((n_steps, 2))
    touch_heights = [spec.height_m / 2 if index_height is None else index_height]
    touch_heights.append(touch_heights[0] - p.finger_spacing_m)
    for finger, width in enumerate(_contact_widths(spec, p.finger_spacing_m, index_height)):
        radius = 1 / (1 / p.fingertip_radius_m + 1 / _object_radius(spec, touch_heights[finger]))
        stiffness = 4 / 3 * modulus * math.sqrt(radius)
        stop = 0.0 if width is None else _MIN_WIDTH_FRACTION * width
        target, current, touched_at = targets[finger], start, None
        # Plain floats: this loop runs 2000 times per finger, numpy scalars would dominate.
        for step in range(n_steps):
            now = step * SIMULATION_STEP_S
            closing = 0.0 if width is None else max(width - current, 0.0)
            speed = p.finger_speed_m_s
            if closing > 0:
                if touched_at is None:
                    touched_at = now
                relaxed = 1 - relaxing * (1 - math.exp(-(now - touched_at) / p.relaxation_time_s))
                contact_force = stiffness * (closing / 2) ** 1.5 * relaxed
                force[step, finger] = contact_force
                pressure[step, finger] = 1.5 * contact_force / (math.pi * radius * closing / 2) / 1e3
                speed = min(max(p.grasp_gain_m_per_s_n * (target - contact_force),
                                -p.finger_speed_m_s), p.finger_speed_m_s)
            aperture[step, finger] = current
            current = max(current - speed * SIMULATION_STEP_S, stop)
    return GraspTrace(time, aperture, force, pressure)
