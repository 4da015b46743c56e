"""Reading and checking recordings folders: every fault names the folder and the file."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from ...errors import RecordingError
from ..bounded_load import load_json, read_small_text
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
    fault,
)
from .ply import MAX_CLOUD_POINTS, read_ply

__all__ = ["MAX_COORDINATE", "MAX_META_BYTES", "MAX_TRIAL", "find_recordings", "read_recording", "recording_id"]

#: A meta.json holds a few lines; a larger one is not ours (and is not read into memory).
MAX_META_BYTES = 1_000_000
#: A point farther than this (metres) is no object on the robot's table; beyond it the
#: geometry's squares lose all precision.
MAX_COORDINATE = 1e9
#: Trial numbers beyond this are no count of repetitions (and would not fit the table's integers).
MAX_TRIAL = 1_000_000_000


def find_recordings(root: str | Path) -> list[Path]:
    """The recordings folders under ``root``: ``root`` itself or its sub-folders with ``meta.json``.

    Returns them sorted by path, so that every run sees them in the same order.
    """
    root = Path(root)
    if not root.is_dir():
        raise RecordingError("not a folder", folder=str(root))
    if (root / META_FILE).is_file():
        return [root]
    found = sorted(p.parent for p in root.rglob(META_FILE))
    if not found:
        message = f"no recordings folder (one with {META_FILE}) inside"
        raise RecordingError(message, folder=str(root))
    return found


def recording_id(folder: str | Path) -> str:
    """What a recordings folder's object is called: its meta.json's ``object`` (``object/trial``
    with a trial), or the folder's name when meta.json names none or cannot be read.

    Lenient, for naming only (a game's list of objects): reading the recording
    (:func:`read_recording`) says what is wrong with it. meta.json is read within the bounds of
    :func:`read_recording` (size, nesting), so that a hostile one cannot exhaust the stack.

    Examples
    --------
    >>> recording_id("no/such/box_01")
    'box_01'
    """
    folder = Path(folder)
    try:
        meta = load_json(read_small_text(folder / META_FILE, MAX_META_BYTES, META_FILE))
    except (OSError, ValueError):  # missing, unreadable, not JSON, too large or deep
        meta = None
    if not isinstance(meta, dict):
        return folder.name
    name = str(meta.get("object") or folder.name)
    trial = meta.get("trial")
    return name if trial is None else f"{name}/{trial}"


def read_recording(folder: str | Path) -> Recording:
    """Read and check one recordings folder.

    Raises
    ------
    RecordingError
        Naming the folder and the file: a file missing or unreadable, an empty cloud, a wrong
        sample rate, a NaN, a stream with the wrong columns or time running backwards.
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise RecordingError("not a folder", folder=str(folder))
    meta = _read_meta(folder)
    cloud = _read_cloud(folder)
    sound, rate = _read_sound(folder, meta.get("sample_rate"))
    tactile = _read_stream(folder, TACTILE_FILE)
    joints = _read_stream(folder, JOINTS_FILE)
    origin = meta.get("sensor_origin") or [0.0, 0.0, 0.0]
    return Recording(
        object_id=str(meta["object"]),
        cloud=cloud,
        sound=sound,
        sample_rate=rate,
        tactile=tactile,
        joints=joints,
        noun=meta.get("noun"),
        poles=dict(meta.get("poles") or {}),
        split=meta.get("split"),
        trial=meta.get("trial"),
        sensor_origin=np.asarray(origin, dtype=float),
    )


def _read_meta(folder: Path) -> dict:
    path = folder / META_FILE
    if not path.is_file():
        raise fault(folder, META_FILE, "missing")
    try:
        meta = load_json(read_small_text(path, MAX_META_BYTES, "meta.json"))
    except ValueError as exc:  # not JSON, too large, nested too deep, an integer too long
        raise fault(folder, META_FILE, str(exc)) from None
    if not isinstance(meta, dict):
        raise fault(folder, META_FILE, "must hold a JSON object")
    if meta.get("format", FORMAT_NAME) != FORMAT_NAME:
        raise fault(folder, META_FILE, f"format is {meta.get('format')!r}, not {FORMAT_NAME!r}")
    version = meta.get("version", FORMAT_VERSION)
    if not _is_int(version):
        raise fault(folder, META_FILE, f"'version' must be an integer, not {version!r}")
    if version > FORMAT_VERSION:
        message = f"version {version} is newer than this coconcepts reads"
        raise fault(folder, META_FILE, message)
    if not meta.get("object") or not isinstance(meta["object"], str | int):
        raise fault(folder, META_FILE, "has no 'object' id (a non-empty string)")
    for key in ("noun", "split"):
        if not isinstance(meta.get(key), str | None):
            raise fault(folder, META_FILE, f"{key!r} must be a string or null, not {meta[key]!r}")
    for key, low, high in (("trial", 0, MAX_TRIAL), ("sample_rate", 1, 10**9)):
        value = meta.get(key)
        if value is not None and not (_is_int(value) and low <= value <= high):
            shown = repr(value) if len(repr(value)) <= 40 else repr(value)[:40] + "..."
            message = f"{key!r} must be an integer from {low} to {high:,} or null, not {shown}"
            raise fault(folder, META_FILE, message)
    if meta.get("split") not in (None, *SPLITS):
        message = f"split must be one of {SPLITS} or null, not {meta['split']!r}"
        raise fault(folder, META_FILE, message)
    poles = meta.get("poles") or {}
    if not isinstance(poles, dict):
        raise fault(folder, META_FILE, "'poles' must map axis names to poles")
    for axis, pole in poles.items():
        words = axis.split("-")
        if len(words) != 2 or not all(words):
            raise fault(folder, META_FILE, f"axis {axis!r} is not named '<pole>-<pole>'")
        if pole is not None and pole not in words:
            raise fault(folder, META_FILE, f"pole {pole!r} is not one of axis {axis!r}'s two")
    origin = meta.get("sensor_origin")
    if origin is not None:
        try:
            origin_array = np.asarray(origin, dtype=float)
        except (TypeError, ValueError):
            origin_array = np.array([])
        if origin_array.shape != (3,) or not np.all(np.isfinite(origin_array)):
            raise fault(folder, META_FILE, "'sensor_origin' must be three finite numbers")
    return meta


def _is_int(value) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _read_cloud(folder: Path) -> np.ndarray:
    npy, ply = folder / "cloud.npy", folder / "cloud.ply"
    if npy.is_file() and ply.is_file():
        raise fault(folder, "cloud.npy", "cloud.ply is there too: keep one cloud per folder")
    if npy.is_file():
        name = npy.name
        _check_npy_header(folder, npy)
        try:
            cloud = np.load(npy, allow_pickle=False)
        except (ValueError, OSError, EOFError) as exc:  # an empty file is an EOFError
            raise fault(folder, name, f"not a readable .npy array ({exc})") from None
    elif ply.is_file():
        name = ply.name
        cloud = read_ply(folder, ply)
    else:
        raise fault(folder, "cloud.npy", "missing (neither cloud.npy nor cloud.ply is there)")
    if cloud.ndim != 2 or cloud.shape[1] != 3:
        raise fault(folder, name, f"must hold an array of shape (n_points, 3), not {cloud.shape}")
    if len(cloud) == 0:
        raise fault(folder, name, "the cloud is empty")
    cloud = cloud.astype(np.float64, copy=False)
    bad = ~np.isfinite(cloud).all(axis=1)
    if bad.any():
        raise fault(folder, name, f"point {int(np.argmax(bad))} is not finite (NaN or inf)")
    far = np.abs(cloud).max(axis=1) > MAX_COORDINATE
    if far.any():
        raise fault(folder, name, f"point {int(np.argmax(far))} lies beyond {MAX_COORDINATE:g} m of the robot "
                    "(the cloud is in metres)")
    return cloud


def _check_npy_header(folder: Path, path: Path) -> None:
    """Refuse, before anything is allocated, a ``.npy`` that is no cloud or promises more than it holds."""
    with open(path, "rb") as handle:
        start = handle.read(6)
        if start.startswith(b"PK\x03\x04"):
            raise fault(folder, path.name, "is a .npz archive (numpy.savez), not a .npy array (numpy.save)")
        handle.seek(0)
        try:
            version = np.lib.format.read_magic(handle)
            if version == (1, 0):
                shape, _fortran, dtype = np.lib.format.read_array_header_1_0(handle)
            elif version == (2, 0):
                shape, _fortran, dtype = np.lib.format.read_array_header_2_0(handle)
            else:
                raise ValueError(f".npy format version {version[0]}.{version[1]} is not read")
        except (ValueError, OSError, EOFError, SyntaxError) as exc:
            raise fault(folder, path.name, f"not a readable .npy array ({exc})") from None
        data_bytes = path.stat().st_size - handle.tell()
    if dtype.kind not in "biuf":
        raise fault(folder, path.name, f"must hold real numbers, not {dtype}")
    if len(shape) != 2 or shape[1] != 3:
        raise fault(folder, path.name, f"must hold an array of shape (n_points, 3), not {shape}")
    if shape[0] > MAX_CLOUD_POINTS:
        message = f"its header claims {shape[0]:,} points; a cloud holds at most {MAX_CLOUD_POINTS:,}"
        raise fault(folder, path.name, message)
    if shape[0] * 3 * dtype.itemsize > data_bytes:
        raise fault(folder, path.name, f"its header claims {shape[0]:,} points, but the file holds fewer")


def _read_sound(folder: Path, expected_rate) -> tuple[np.ndarray, int]:
    import soundfile

    path = folder / SOUND_FILE
    if not path.is_file():
        raise fault(folder, SOUND_FILE, "missing")
    try:
        sound, rate = soundfile.read(path, dtype="float64", always_2d=True)
    except (RuntimeError, soundfile.LibsndfileError) as exc:
        raise fault(folder, SOUND_FILE, f"not a readable WAV file ({exc})") from None
    if expected_rate is not None and int(expected_rate) != int(rate):
        raise fault(folder, SOUND_FILE, f"sample rate is {rate} Hz, but meta.json says {expected_rate} Hz")
    if rate < MIN_SAMPLE_RATE:
        raise fault(folder, SOUND_FILE, f"sample rate {rate} Hz is below {MIN_SAMPLE_RATE} Hz")
    sound = sound.mean(axis=1)
    if len(sound) == 0:
        raise fault(folder, SOUND_FILE, "holds no samples")
    if not np.all(np.isfinite(sound)):
        first = int(np.argmax(~np.isfinite(sound)))
        raise fault(folder, SOUND_FILE, f"sample {first} is not finite")
    return sound, int(rate)


def _read_stream(folder: Path, name: str) -> pd.DataFrame:
    path = folder / name
    if not path.is_file():
        raise fault(folder, name, "missing")
    try:
        frame = pd.read_csv(path)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise fault(folder, name, f"not a readable CSV file ({exc})") from None
    columns = list(frame.columns)
    if len(columns) != 3 or columns[0] != "time":
        raise fault(folder, name, f"needs the columns time and two streams, found {columns}")
    if frame.empty:
        raise fault(folder, name, "holds no rows")
    for column in columns:
        values = pd.to_numeric(frame[column], errors="coerce")
        bad = ~np.isfinite(values.to_numpy(dtype=float))
        if bad.any():
            row = int(np.argmax(bad))
            raise fault(
                folder,
                name,
                f"line {row + 2}, column {column!r}: {frame[column].iloc[row]!r} is not a finite number",
            )
        frame[column] = values.astype(float)
    if (np.diff(frame["time"].to_numpy()) < 0).any():
        raise fault(folder, name, "time runs backwards")
    return frame
