"""The on-disk format of one object's raw recordings (see :mod:`.format`): read, validated, written."""

from .format import (
    FORMAT_NAME,
    FORMAT_VERSION,
    JOINTS_FILE,
    META_FILE,
    MIN_SAMPLE_RATE,
    SOUND_FILE,
    SPLITS,
    TACTILE_FILE,
    Recording,
)
from .read import find_recordings, read_recording, recording_id
from .write import write_recording

__all__ = [
    "FORMAT_NAME",
    "FORMAT_VERSION",
    "JOINTS_FILE",
    "META_FILE",
    "MIN_SAMPLE_RATE",
    "SOUND_FILE",
    "SPLITS",
    "TACTILE_FILE",
    "Recording",
    "find_recordings",
    "read_recording",
    "recording_id",
    "write_recording",
]
