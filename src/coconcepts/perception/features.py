"""The 100 features of Sect. II-C, named and grouped, and their extraction from recordings.

Each feature column is ``<modality>:<name>``, in this order:

* ``visual`` (63): ``width``, ``height``, ``depth``, ``normal_azimuth_00`` .. ``_19``,
  ``normal_zenith_00`` .. ``_19``, ``shape_index_00`` .. ``_19`` (see
  :mod:`coconcepts.perception.cloud` for axes, ranges and the sign convention);
* ``audio`` (13): ``mfcc_00_range`` .. ``mfcc_12_range`` (:mod:`~coconcepts.perception.sound`);
* ``haptic`` (12): ``index_<stat>`` then ``middle_<stat>``, the two fingertip streams of
  ``tactile.csv`` by position;
* ``proprioceptive`` (12): ``joint_0_<stat>`` then ``joint_1_<stat>``, the two streams of
  ``joints.csv`` by position (their column names vary from robot to robot);

with ``<stat>`` each of ``range, min, max, mean, variance, std``
(:mod:`~coconcepts.perception.touch`).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

import numpy as np
import pandas as pd
from joblib import Parallel, delayed

from ..data.recordings import (
    JOINTS_FILE,
    META_FILE,
    SOUND_FILE,
    TACTILE_FILE,
    Recording,
    find_recordings,
    read_recording,
)
from ..data.table import FeatureTable
from ..data.table_io import MAX_FEATURE_MAGNITUDE, table_from_frame
from ..errors import RecordingError
from ..parallel import one_thread
from .cloud import DIMENSION_NAMES, N_BINS, cloud_features
from .sound import N_MFCC, mfcc_ranges
from .touch import STATISTICS, stream_statistics

__all__ = [
    "FEATURE_GROUPS",
    "FEATURE_NAMES",
    "MODALITIES",
    "ExtractionResult",
    "extract_features",
    "features_from_recording",
]

MODALITIES = ("visual", "audio", "haptic", "proprioceptive")
FINGERTIPS = ("index", "middle")
JOINTS = ("joint_0", "joint_1")
#: The paper's axes come first, in its order; any other axis follows, sorted.
_PAPER_AXES = ("hard-soft", "noisy-silent", "tall-short", "thin-thick", "round-edgy")
_CLOUD_FILES = ("cloud.npy", "cloud.ply")
_RECORDING_FILES = (META_FILE, *_CLOUD_FILES, SOUND_FILE, TACTILE_FILE, JOINTS_FILE)


def _names(modality: str, names: Iterable[str]) -> tuple[str, ...]:
    return tuple(f"{modality}:{name}" for name in names)


#: Modality to its feature columns, in order.
FEATURE_GROUPS = MappingProxyType(
    {
        "visual": _names(
            "visual",
            [
                *DIMENSION_NAMES,
                *(f"normal_azimuth_{i:02d}" for i in range(N_BINS)),
                *(f"normal_zenith_{i:02d}" for i in range(N_BINS)),
                *(f"shape_index_{i:02d}" for i in range(N_BINS)),
            ],
        ),
        "audio": _names("audio", (f"mfcc_{i:02d}_range" for i in range(N_MFCC))),
        "haptic": _names("haptic", (f"{f}_{s}" for f in FINGERTIPS for s in STATISTICS)),
        "proprioceptive": _names("proprioceptive", (f"{j}_{s}" for j in JOINTS for s in STATISTICS)),
    }
)
#: The 100 feature columns, in order.
FEATURE_NAMES = tuple(name for modality in MODALITIES for name in FEATURE_GROUPS[modality])


@dataclass(frozen=True)
class ExtractionResult:
    """What :func:`extract_features` made of a batch of recordings folders.

    Attributes
    ----------
    table : FeatureTable
        One row per readable folder, sorted by object id then trial, with the ``trial``
        (only when some recording has one), ``noun``, ``split`` and every axis's pole (missing
        where unknown) of its ``meta.json``, and the :data:`FEATURE_NAMES`. Written with
        :func:`coconcepts.data.table_io.write_table` it is the feature table CSV.
    failures : list of RecordingError
        The damaged folders, skipped, sorted by folder.
    """

    table: FeatureTable
    failures: list[RecordingError] = field(default_factory=list)


def _stream_block(frame: pd.DataFrame) -> np.ndarray:
    streams = frame.drop(columns="time", errors="ignore")
    if streams.shape[1] != 2:
        raise ValueError(f"needs two streams besides 'time', found {list(streams.columns)}")
    return np.concatenate([stream_statistics(streams.iloc[:, i].to_numpy()) for i in (0, 1)])


def _feature_values(recording: Recording, folder: Path | None = None) -> np.ndarray:
    """The 100 values; a sense that cannot be computed names its file (and folder, if read)."""
    blocks = (
        ("cloud", lambda: cloud_features(recording.cloud, recording.sensor_origin)),
        (SOUND_FILE, lambda: mfcc_ranges(recording.sound, recording.sample_rate)),
        (TACTILE_FILE, lambda: _stream_block(recording.tactile)),
        (JOINTS_FILE, lambda: _stream_block(recording.joints)),
    )
    values = []
    for file, compute in blocks:
        try:
            # A multi-threaded BLAS sums the mel filter bank in another order (the MFCCs differ
            # in their last bit): one thread everywhere makes the numbers independent of n_jobs.
            # Overflow is checked on the result, below; numpy's warnings of it would only be noise.
            with one_thread(), np.errstate(over="ignore", invalid="ignore"):
                block = compute()
            if not np.all(np.isfinite(block)):
                # Finite but huge readings (1e308) overflow the statistics.
                raise ValueError("gives a feature that is not finite (a reading too large for its statistics?)")
            if np.any(np.abs(block) > MAX_FEATURE_MAGNITUDE):
                # The table's reader would refuse it: extract never writes what fit cannot read.
                raise ValueError(f"gives a feature beyond ±{MAX_FEATURE_MAGNITUDE:g} (a reading far too large?)")
            values.append(block)
        except Exception as exc:
            message = str(exc) if isinstance(exc, ValueError) else (
                f"its features could not be computed ({type(exc).__name__}: {_short(str(exc))})"
            )
            if folder is None:
                if not isinstance(exc, ValueError):
                    raise
                raise ValueError(f"{file}: {message}") from None
            if file == "cloud":
                file = next((n for n in _CLOUD_FILES if (folder / n).is_file()), _CLOUD_FILES[0])
            raise RecordingError(message, folder=str(folder), file=file) from None
    return np.concatenate(values)


def features_from_recording(recording: Recording) -> pd.Series:
    """The 100 features of one recording.

    Parameters
    ----------
    recording : Recording
        As :func:`coconcepts.data.recordings.read_recording` returns it.

    Returns
    -------
    Series of shape (100,)
        Float, indexed by :data:`FEATURE_NAMES`, named by the object id.

    Raises
    ------
    ValueError
        A sense that yields no features (a cloud of fewer than six points, a sound shorter
        than one MFCC frame, a stream that is not two columns besides ``time``), named.
    """
    values = _feature_values(recording)
    return pd.Series(values, index=list(FEATURE_NAMES), name=recording.object_id, dtype=float)


def _extract_one(folder: Path) -> tuple:
    """Features of one folder, as plain data (a RecordingError does not survive pickling)."""
    try:
        recording = read_recording(folder)
        values = _feature_values(recording, folder)
    except RecordingError as exc:
        return ("failed", exc.message, exc.folder, exc.file)
    except OSError as exc:  # unreadable (permissions, a vanished file): damaged all the same
        file = Path(exc.filename).name if exc.filename else None
        return ("failed", exc.strerror or str(exc), str(folder), file)
    except Exception as exc:
        return ("failed", f"could not be read ({type(exc).__name__}: {_short(str(exc))})", str(folder), None)
    meta = {
        "object": recording.object_id,
        "trial": recording.trial,
        "noun": recording.noun,
        "split": recording.split,
        "poles": dict(recording.poles),
    }
    return ("read", str(folder), meta, values)


def _short(text: str, limit: int = 200) -> str:
    text = " ".join(text.split())
    return text if len(text) <= limit else text[:limit] + "..."


def _discover(root: Path) -> list[Path]:
    """Recordings folders under ``root``, and folders holding recording files but no meta.json.

    The latter are returned too, so that a folder whose meta.json is missing is reported as
    damaged rather than passed over without a word.
    """
    if not root.is_dir():
        raise RecordingError("not a folder", folder=str(root))
    folders = sorted(p.parent for p in root.rglob(META_FILE))
    inside_a_recording = set(folders)
    candidates = [root, *(p for p in root.rglob("*") if p.is_dir())]
    orphans = [
        d
        for d in candidates
        if not (d / META_FILE).is_file()
        and any((d / name).is_file() for name in _RECORDING_FILES)
        and inside_a_recording.isdisjoint(d.parents)
    ]
    if not folders and not orphans:
        find_recordings(root)  # raises its "no recordings folder inside" error
    return sorted({*folders, *orphans})


def _table(rows: list[tuple[str, dict, np.ndarray]], source: str) -> FeatureTable:
    axes_seen = {axis for _, meta, _ in rows for axis in meta["poles"]}
    axes = [a for a in _PAPER_AXES if a in axes_seen] + sorted(axes_seen - set(_PAPER_AXES))
    has_trial = any(meta["trial"] is not None for _, meta, _ in rows)
    columns: dict[str, object] = {"object": [meta["object"] for _, meta, _ in rows]}
    if has_trial:
        columns["trial"] = pd.array([meta["trial"] for _, meta, _ in rows], dtype="Int64")
    columns["noun"] = pd.Series([meta["noun"] for _, meta, _ in rows], dtype=object)
    columns["split"] = pd.Series([meta["split"] for _, meta, _ in rows], dtype=object)
    for axis in axes:
        poles = [meta["poles"].get(axis) for _, meta, _ in rows]
        columns[f"axis:{axis}"] = pd.Series(poles, dtype=object)
    meta_frame = pd.DataFrame(columns)
    values = np.array([v for _, _, v in rows], dtype=float).reshape(len(rows), len(FEATURE_NAMES))
    return table_from_frame(
        pd.concat([meta_frame, pd.DataFrame(values, columns=list(FEATURE_NAMES))], axis=1), source=source
    )


def extract_features(
    root_or_folders: str | os.PathLike | Iterable[str | os.PathLike],
    *,
    n_jobs: int = 1,
    on_progress: Callable[[int, int], None] | None = None,
) -> ExtractionResult:
    """Read recordings folders and compute their 100 features, in parallel.

    Parameters
    ----------
    root_or_folders : path-like or iterable of path-like
        A folder to search (itself if it holds ``meta.json``, else every folder below with
        one, and every folder below that holds recording files but no ``meta.json``, which is
        reported as damaged), or the recordings folders themselves.
    n_jobs : int
        Worker processes, as for :class:`joblib.Parallel` (-1: all cores). The numbers do not
        depend on it.
    on_progress : callable, optional
        Called as ``on_progress(done, total)`` each time a folder is finished (read or failed).

    Returns
    -------
    ExtractionResult
        The table of the readable folders and the errors of the others. A damaged folder is
        skipped and reported, never turned into zeros. Two folders with the same object id
        and trial keep the first by path; the other is reported.

    Raises
    ------
    RecordingError
        ``root_or_folders`` is not a folder, or holds no recordings at all.
    """
    if isinstance(root_or_folders, str | os.PathLike):
        folders = _discover(Path(root_or_folders))
    else:
        folders = [Path(folder) for folder in root_or_folders]
    rows, failures = [], []
    jobs = (delayed(_extract_one)(folder) for folder in folders)
    results = Parallel(n_jobs=n_jobs, return_as="generator_unordered")(jobs)
    for done, result in enumerate(results, start=1):
        if result[0] == "read":
            rows.append(result[1:])
        else:
            failures.append(RecordingError(result[1], folder=result[2], file=result[3]))
        if on_progress is not None:
            on_progress(done, len(folders))
    rows.sort(key=lambda row: (row[1]["object"], _trial_key(row[1]["trial"]), row[0]))
    kept, seen = [], {}
    for folder, meta, values in rows:
        key = (meta["object"], meta["trial"])
        if key in seen:
            trial = "" if meta["trial"] is None else f", trial {meta['trial']},"
            message = f"object {meta['object']!r}{trial} was already read from {seen[key]}"
            failures.append(RecordingError(message, folder=folder, file=META_FILE))
            continue
        seen[key] = folder
        kept.append((folder, meta, values))
    failures.sort(key=lambda error: (error.folder, error.file or ""))
    source = str(root_or_folders) if isinstance(root_or_folders, str | os.PathLike) else "<recordings>"
    return ExtractionResult(table=_table(kept, source), failures=failures)


def _trial_key(trial: int | None) -> tuple[int, int]:
    return (0, 0) if trial is None else (1, trial)
