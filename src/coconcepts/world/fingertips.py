"""The fingertip pressure sensors (index and middle) during the grasp.

Each fingertip is a capacitive taxel pad. Its reading is the peak contact pressure of the
grasp (:mod:`coconcepts.world.grasp`), seen through the pad's first-order lag
(``tactile_time_constant_s``), plus independent Gaussian noise (``tactile_noise_kpa``), and
clipped to ``[0, tactile_saturation_kpa]``. It is sampled at ``tactile_rate_hz``. The ``icub``
sensor set adds the capacitive skin's own errors: a per-grasp sensitivity (where the contact
falls on the 12 taxels), a thermal drift of the baseline, and whole counts (the iCub's taxels
report 8-bit values, about 235 of them between no touch and full scale).
"""

from __future__ import annotations

import numpy as np
import pandas as pd
from scipy.signal import lfilter

from .grasp import FINGERS, SIMULATION_STEP_S, GraspTrace
from .parameters import WorldParameters

__all__ = ["TACTILE_COLUMNS", "fingertip_pressure", "sample_times"]

#: The columns of the tactile stream (after ``time``): kPa under each fingertip.
TACTILE_COLUMNS = tuple(f"{finger}_kpa" for finger in FINGERS)


def sample_times(trace: GraspTrace, parameters: WorldParameters) -> np.ndarray:
    """Indices into the trace's steps at which the sensors sample, ``tactile_rate_hz`` apart."""
    stride = max(1, round(1 / (parameters.tactile_rate_hz * SIMULATION_STEP_S)))
    return np.arange(0, len(trace.time), stride)


def _skin_effects(readings: np.ndarray, time: np.ndarray, rng: np.random.Generator,
                  parameters: WorldParameters) -> np.ndarray:
    """The capacitive skin's per-grasp errors: sensitivity and thermal drift.

    Nothing is drawn when both are zero, so the sets without them keep their noise streams.
    Sensitivity: the contact falls somewhere on a fingertip's 12 taxels, which differ and
    overlap, so a given pressure reads higher or lower from grasp to grasp (log-normal gain,
    ``tactile_gain_spread``). Drift: the baseline left after the skin's thermal compensation
    is off by a per-grasp offset (``tactile_drift_kpa``) that creeps on at a per-grasp rate
    (``tactile_drift_rate_kpa_s``).
    """
    n_fingers = readings.shape[1]
    if parameters.tactile_gain_spread > 0:
        readings = readings * np.exp(rng.normal(0.0, parameters.tactile_gain_spread, size=n_fingers))
    if parameters.tactile_drift_kpa > 0 or parameters.tactile_drift_rate_kpa_s > 0:
        offset = rng.normal(0.0, parameters.tactile_drift_kpa, size=n_fingers)
        rate = rng.normal(0.0, parameters.tactile_drift_rate_kpa_s, size=n_fingers)
        readings = readings + offset + np.outer(time - time[0], rate)
    return readings


def fingertip_pressure(
    trace: GraspTrace, rng: np.random.Generator, parameters: WorldParameters
) -> pd.DataFrame:
    """The two fingertip streams of a grasp.

    Parameters
    ----------
    trace : GraspTrace
        The grasp's true contact pressures.
    rng : numpy.random.Generator
        Sensor noise.
    parameters : WorldParameters
        ``tactile_rate_hz``, ``tactile_time_constant_s``, ``tactile_noise_kpa``,
        ``tactile_saturation_kpa``, and the skin's ``tactile_gain_spread``,
        ``tactile_drift_kpa``, ``tactile_drift_rate_kpa_s``, ``tactile_counts``.

    Returns
    -------
    DataFrame of shape (n_samples, 3)
        Columns ``time`` (s), ``index_kpa``, ``middle_kpa``.
    """
    # A first-order lag, discretised exactly at the simulation step.
    decay = np.exp(-SIMULATION_STEP_S / parameters.tactile_time_constant_s)
    lagged = lfilter([1 - decay], [1, -decay], trace.pressure_kpa, axis=0)
    steps = sample_times(trace, parameters)
    readings = lagged[steps] + rng.normal(0.0, parameters.tactile_noise_kpa,
                                          size=(len(steps), len(FINGERS)))
    readings = _skin_effects(readings, trace.time[steps], rng, parameters)
    readings = np.clip(readings, 0.0, parameters.tactile_saturation_kpa)
    if parameters.tactile_counts:
        # The taxel reports whole counts; the reading is what the counts say, in kPa.
        step = parameters.tactile_saturation_kpa / parameters.tactile_counts
        readings = np.round(readings / step) * step
    frame = pd.DataFrame(readings, columns=list(TACTILE_COLUMNS))
    frame.insert(0, "time", trace.time[steps])
    return frame
