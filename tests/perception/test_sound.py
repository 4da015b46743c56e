"""Audio features against librosa called directly, and signals whose answer is known.

coconcepts computes the MFCCs itself (importing librosa compiles numba code for half a minute on
a fresh install); librosa, a test dependency, is the reference they must equal.
"""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from coconcepts.perception.sound import MFCC_PARAMETERS, N_MFCC, mfcc_ranges, mfccs

librosa = pytest.importorskip("librosa")


def rattle(sample_rate: int, seconds: float = 1.0) -> np.ndarray:
    """A seeded synthetic shake: a chirp, clicks of loose contents, a little noise."""
    rng = np.random.default_rng(0)
    t = np.arange(int(sample_rate * seconds)) / sample_rate
    signal = 0.3 * np.sin(2 * np.pi * (200 + 800 * t) * t)
    clicks = np.zeros_like(t)
    clicks[rng.integers(0, len(t), 40)] = rng.uniform(0.3, 0.6, 40)
    return signal + clicks + 0.01 * rng.standard_normal(len(t))


@pytest.mark.slow
@pytest.mark.parametrize("sample_rate", [16000, 44100])
def test_mfcc_ranges_equal_librosa_computed_directly(sample_rate):
    sound = rattle(sample_rate)
    # librosa's own defaults, not our parameter table: the table must spell out the defaults.
    coefficients = librosa.feature.mfcc(y=sound, sr=sample_rate, n_mfcc=13)
    expected = coefficients.max(axis=1) - coefficients.min(axis=1)
    ranges = mfcc_ranges(sound, sample_rate)
    assert ranges.shape == (N_MFCC,)
    np.testing.assert_allclose(ranges, expected, rtol=1e-12, atol=1e-9)
    assert np.all(ranges > 0)


@pytest.mark.slow
@pytest.mark.parametrize("sample_rate", [8000, 11025, 22050, 48000])
@pytest.mark.parametrize("n_samples", [2048, 2049, 3000, 5000, 44100])
def test_mfccs_are_librosas_bit_for_bit(sample_rate, n_samples):
    # Short sounds (librosa pads them whole) and long ones (it pads head and tail apart).
    sound = rattle(sample_rate, n_samples / sample_rate)
    expected = librosa.feature.mfcc(y=sound, sr=sample_rate, n_mfcc=13)
    assert np.array_equal(mfccs(sound, sample_rate), expected)


@pytest.mark.slow
def test_perception_does_not_import_librosa():
    code = (
        "import sys, numpy as np\n"
        "from coconcepts.perception.sound import mfcc_ranges\n"
        "mfcc_ranges(np.sin(np.arange(4096) / 7), 16000)\n"
        "print('librosa' in sys.modules)\n"
    )
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout == "False\n"


def test_a_steady_signal_has_no_range():
    # Every frame of silence is the same frame, so every coefficient is constant over time.
    assert np.array_equal(mfcc_ranges(np.zeros(8000), 8000), np.zeros(N_MFCC))


def test_parameters_are_read_only():
    with pytest.raises(TypeError):
        MFCC_PARAMETERS["n_mfcc"] = 20  # type: ignore[index]


@pytest.mark.parametrize(
    ("sound", "message"),
    [
        (np.zeros(100), "at least one frame"),
        (np.zeros((4096, 2)), "mono"),
        (np.full(4096, np.nan), "non-finite"),
    ],
)
def test_unusable_sounds_are_refused(sound, message):
    with pytest.raises(ValueError, match=message):
        mfcc_ranges(sound, 16000)
