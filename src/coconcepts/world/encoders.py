"""The two finger joint encoders of the arm (index and middle proximal flexion) during the grasp.

A finger turns about its proximal joint; closing the thumb-to-fingertip aperture by ``c``
turns it by ``c / (2 finger_length_m)`` radians (thumb and finger close symmetrically, small
angles), from 0 with the hand open at ``hand_open_aperture_m``. The aperture is the object's
width less what the grasp squeezed out of the contacts (:mod:`coconcepts.world.grasp`), so the
joints read the object's thickness and, on a soft body, its give. Each reading gets Gaussian
noise (``encoder_noise_rad``), a per-grasp calibration offset (``encoder_offset_rad``, the
``icub`` set only) and is rounded to ``encoder_resolution_rad``.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from .fingertips import sample_times
from .grasp import FINGERS, GraspTrace
from .parameters import WorldParameters

__all__ = ["JOINT_COLUMNS", "joint_encoders"]

#: The columns of the joint stream (after ``time``): radians of flexion.
JOINT_COLUMNS = tuple(f"{finger}_flexion_rad" for finger in FINGERS)


def joint_encoders(
    trace: GraspTrace, rng: np.random.Generator, parameters: WorldParameters
) -> pd.DataFrame:
    """The two joint streams of a grasp.

    Parameters
    ----------
    trace : GraspTrace
        The grasp's true apertures.
    rng : numpy.random.Generator
        Encoder noise.
    parameters : WorldParameters
        ``hand_open_aperture_m``, ``finger_length_m``, ``encoder_noise_rad``,
        ``encoder_resolution_rad``, ``tactile_rate_hz`` (the joints are read with the
        fingertips).

    Returns
    -------
    DataFrame of shape (n_samples, 3)
        Columns ``time`` (s), ``index_flexion_rad``, ``middle_flexion_rad``.
    """
    steps = sample_times(trace, parameters)
    angles = (parameters.hand_open_aperture_m - trace.aperture[steps]) / (
        2 * parameters.finger_length_m
    )
    angles = angles + rng.normal(0.0, parameters.encoder_noise_rad, size=angles.shape)
    if parameters.encoder_offset_rad > 0:
        # A magnetic joint sensor's calibration is off by a little, differently per grasp
        # (drawn only when set, so the other sets keep their noise streams).
        angles = angles + rng.normal(0.0, parameters.encoder_offset_rad, size=angles.shape[1])
    angles = np.round(angles / parameters.encoder_resolution_rad) * parameters.encoder_resolution_rad
    frame = pd.DataFrame(angles, columns=list(JOINT_COLUMNS))
    frame.insert(0, "time", trace.time[steps])
    return frame
