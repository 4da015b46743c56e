"""The microphone while the robot shakes the object: motor noise, rattling contents, the room.

The hand moves the object along a horizontal sinusoid (``shake_frequency_hz``,
``shake_amplitude_m``, ramped in and out). Three sounds reach the microphone:

* the arm's motors and gearbox: low-pass noise whose level follows the hand's speed and grows
  with the load;
* for a body with loose contents, impacts: in every half cycle whose peak acceleration exceeds
  ``release_acceleration_m_s2`` each item leaves its wall with probability
  ``impact_probability`` and crosses a gap ``g`` (a random part of the cavity) under the
  container's acceleration ``a``, arriving after ``sqrt(2 g / a)`` at speed ``sqrt(2 g a)``.
  Its impulse ``m v (1 + e)`` (restitution ``e = 0.5``) excites the wall's bending modes, which
  ring at frequencies set by the wall's stiffness, density, thickness and size, decay at a
  rate set by its loss factor and radiate as well as a panel of their size can (a small panel
  hardly radiates low modes), plus the item's own short click;
* the room and the microphone's own broadband noise.

A body without loose contents (silent) makes no impacts: only motor and room noise remain.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import butter, fftconvolve, sosfilt

from .bodies import ObjectSpec
from .parameters import WorldParameters

__all__ = ["impact_response", "room_noise", "shake_motion", "shaking_sound"]

RESTITUTION = 0.5
#: Frequency ratios of a panel's first bending modes (a plate's, roughly).
_MODE_RATIOS = np.array([1.0, 1.59, 2.14, 2.65, 3.16])
#: Loss factor of the loose items themselves (hard beads, pebbles, coins).
_ITEM_LOSS_FACTOR = 0.02
_LOWEST_MODE_HZ = 150.0
SPEED_OF_SOUND_M_S = 343.0


def shake_motion(parameters: WorldParameters) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Time, hand speed and hand acceleration over the whole recording.

    Returns
    -------
    time, speed, acceleration : ndarray of shape (n_samples,)
        Seconds from the start of the recording; metres per second and per second squared
        along the shake (speed is signed).
    """
    rate = parameters.sample_rate
    n_samples = round((2 * parameters.silence_s + parameters.shake_duration_s) * rate)
    time = np.arange(n_samples) / rate
    local = time - parameters.silence_s
    duration, ramp = parameters.shake_duration_s, parameters.shake_ramp_s
    envelope = np.clip(np.minimum(local, duration - local) / ramp, 0.0, 1.0)
    envelope = 0.5 - 0.5 * np.cos(np.pi * envelope)
    displacement = parameters.shake_amplitude_m * envelope * np.sin(
        2 * np.pi * parameters.shake_frequency_hz * local
    )
    speed = np.gradient(displacement, time)
    return time, speed, np.gradient(speed, time)


def impact_response(spec: ObjectSpec, rng: np.random.Generator, parameters: WorldParameters
                    ) -> np.ndarray:
    """Microphone output for a unit impulse (1 kg m/s) of an item hitting the wall.

    Parameters
    ----------
    spec : ObjectSpec
        The body (its material, wall and size set the modes) and its contents.
    rng : numpy.random.Generator
        Small detuning of the modes and their signs.
    parameters : WorldParameters
        ``impact_gain``, ``click_gain``, ``soft_wall_modulus_pa``, ``mode_constant``.

    Returns
    -------
    ndarray of shape (n_response,)
        The impulse response at ``parameters.sample_rate``.
    """
    material, rate = spec.material, parameters.sample_rate
    nyquist_band = 0.45 * rate
    wave_speed = np.sqrt(material.youngs_modulus_pa / material.density_kg_m3)
    panel = float(np.median([spec.width_m, spec.depth_m, spec.height_m]))
    wall = spec.wall_m if spec.wall_m is not None else panel / 4
    lowest = parameters.mode_constant * wave_speed * wall / panel**2
    lowest = float(np.clip(lowest, _LOWEST_MODE_HZ, nyquist_band / _MODE_RATIOS[-1]))
    frequencies = lowest * _MODE_RATIOS * (1 + rng.normal(0.0, 0.02, size=len(_MODE_RATIOS)))
    amplitudes = rng.choice([-1.0, 1.0], size=len(_MODE_RATIOS)) / np.arange(1, 6)
    # A panel small against the wavelength barely radiates: pressure ~ sqrt of the radiation
    # efficiency (ka)² / (1 + (ka)²) of a source of radius a = panel / 2.
    ka_squared = (np.pi * frequencies * panel / SPEED_OF_SOUND_M_S) ** 2
    amplitudes *= np.sqrt(ka_squared / (1 + ka_squared))
    decays = 1 / (np.pi * frequencies * material.loss_factor)
    radiation = material.youngs_modulus_pa / (
        material.youngs_modulus_pa + parameters.soft_wall_modulus_pa
    )
    click_frequency = min(spec.contents.item_frequency_hz or 4000.0, nyquist_band)
    click_decay = 1 / (np.pi * click_frequency * _ITEM_LOSS_FACTOR)
    length = min(0.25, 5 * max(decays.max(), click_decay))
    time = np.arange(int(length * rate) + 1) / rate
    walls = (amplitudes[:, None] * np.exp(-time / decays[:, None])
             * np.sin(2 * np.pi * frequencies[:, None] * time)).sum(axis=0)
    click = np.exp(-time / click_decay) * np.sin(2 * np.pi * click_frequency * time)
    response = radiation * walls + parameters.click_gain * (0.25 + 0.75 * radiation) * click
    return parameters.impact_gain * response


def _impact_train(spec: ObjectSpec, rng: np.random.Generator, parameters: WorldParameters,
                  n_samples: int) -> np.ndarray:
    """Impulses (kg m/s) of the loose items on the walls, one sample per impact."""
    contents = spec.contents
    impulses = np.zeros(n_samples)
    if contents.n_items == 0:
        return impulses
    omega = 2 * np.pi * parameters.shake_frequency_hz
    wall = spec.wall_m or 0.0
    cavity = max(min(spec.width_m, spec.depth_m) - 2 * wall, 0.005)
    _, _, acceleration = shake_motion(parameters)
    half_cycles = int(np.floor(2 * parameters.shake_duration_s * parameters.shake_frequency_hz))
    for half_cycle in range(half_cycles):
        peak_time = parameters.silence_s + (0.25 + 0.5 * half_cycle) / parameters.shake_frequency_hz
        peak = abs(acceleration[min(round(peak_time * parameters.sample_rate), n_samples - 1)])
        if peak <= parameters.release_acceleration_m_s2:
            continue
        # |a| = peak |cos(omega (t - peak_time))| passes the release threshold this early:
        release = peak_time - np.arccos(parameters.release_acceleration_m_s2 / peak) / omega
        hits = rng.random(contents.n_items) < parameters.impact_probability
        gaps = cavity * rng.uniform(0.3, 0.9, size=int(hits.sum()))
        times = release + np.sqrt(2 * gaps / peak) + rng.normal(
            0.0, parameters.impact_jitter_s, size=len(gaps))
        speeds = np.sqrt(2 * gaps * peak) * rng.uniform(0.5, 1.0, size=len(gaps))
        indices = np.round(times * parameters.sample_rate).astype(int)
        inside = (indices >= 0) & (indices < n_samples)
        np.add.at(impulses, indices[inside],
                  contents.item_mass_kg * speeds[inside] * (1 + RESTITUTION))
    return impulses


def room_noise(rng: np.random.Generator, parameters: WorldParameters, n_samples: int) -> np.ndarray:
    """The room's noise, as an open microphone beside a robot hears it: pink (1/f power, most of
    it low: ventilation, the robot's own fans, voices farther off), at a level that differs
    from one trial to the next (log-uniform over ``room_noise_spread`` decades about
    ``room_noise_rms``)."""
    spectrum = np.fft.rfft(rng.normal(size=n_samples))
    frequencies = np.fft.rfftfreq(n_samples, 1.0 / parameters.sample_rate)
    spectrum[1:] /= np.sqrt(frequencies[1:] / frequencies[1])
    spectrum[0] = 0.0
    pink = np.fft.irfft(spectrum, n=n_samples)
    pink /= np.sqrt(np.mean(pink**2))
    level = parameters.room_noise_rms * 10.0 ** (parameters.room_noise_spread * rng.uniform(-0.5, 0.5))
    return level * pink


def shaking_sound(spec: ObjectSpec, rng: np.random.Generator, parameters: WorldParameters
                  ) -> np.ndarray:
    """What the microphone records while ``spec`` is shaken.

    Parameters
    ----------
    spec : ObjectSpec
        The body and its contents.
    rng : numpy.random.Generator
        Every random part of the sound.
    parameters : WorldParameters
        Shake, noise levels and sound card.

    Returns
    -------
    ndarray of shape (n_samples,)
        Mono, in [-1, 1], rounded to ``adc_bits``;
        ``n_samples = (2 silence_s + shake_duration_s) sample_rate``.
    """
    rate = parameters.sample_rate
    _, speed, _ = shake_motion(parameters)
    n_samples = len(speed)
    peak_speed = 2 * np.pi * parameters.shake_frequency_hz * parameters.shake_amplitude_m
    whine = sosfilt(butter(2, parameters.motor_noise_cutoff_hz, fs=rate, output="sos"),
                    rng.normal(size=n_samples))
    whine /= np.sqrt(np.mean(whine**2))
    load = 1 + spec.mass_kg / 1.0
    sound = parameters.motor_noise_rms * load * np.abs(speed) / peak_speed * whine
    impulses = _impact_train(spec, rng, parameters, n_samples)
    if impulses.any():
        sound += fftconvolve(impulses, impact_response(spec, rng, parameters))[:n_samples]
    sound += rng.normal(0.0, parameters.mic_noise_rms, size=n_samples)
    if parameters.room_noise_rms > 0:
        sound += room_noise(rng, parameters, n_samples)
    full_scale = 2.0 ** (parameters.adc_bits - 1)
    return np.clip(np.round(sound * full_scale), -full_scale, full_scale - 1) / full_scale
