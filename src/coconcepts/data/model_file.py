"""Model files: versioned JSON with a format name, written atomically; loading never runs code.

This module knows the envelope only::

    {"format": "coconcepts.model", "version": 1, "kind": "CoLearner", ...the model's own state...}

The state inside is each estimator's own (``CoLearner.to_dict`` / ``from_dict``); nothing here
sets a fitted attribute. What this module checks is that a file is JSON of bounded size and
depth, of our format, of a version this release reads, and it offers the checks of numbers that
every ``from_dict`` applies to what it reads.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..errors import ModelFileError
from .atomic import atomic_write
from .bounded_load import MAX_DEPTH, check_regular_file, load_json, read_small_text

__all__ = [
    "FORMAT", "MAX_DEPTH", "VERSION", "check_numbers", "json_text", "plain", "read_model_file", "write_model_file",
]

FORMAT = "coconcepts.model"
#: The version written; every version from 1 up to it is read.
VERSION = 1
#: The largest model file read: a ``"mahalanobis"`` model keeps its standardised learning rows,
#: 100 MB for a thousand trials of CY101's 4318 features; ten times that is no model of ours.
MAX_MODEL_BYTES = 1 << 30


def write_model_file(path: str | Path, state: dict) -> None:
    """Write a model's ``state`` (a dict with its ``kind``) as a model file, atomically.

    Raises
    ------
    ModelFileError
        If the state holds a number JSON cannot (NaN, infinity); nothing is written then.
    """
    data = {"format": FORMAT, "version": VERSION, **state}
    try:
        text = json_text(data)
    except ValueError:
        raise ModelFileError(
            f"{path}: the model holds a number that is not finite (features too large for its "
            "statistics?); nothing was written"
        ) from None
    with atomic_write(path) as handle:
        handle.write(text + "\n")


#: The encoder of the values on one line: json's C encoder (an ``indent`` turns it off), each
#: float written by ``float.__repr__``, the shortest text that reads back to the same bits.
_ENCODER = json.JSONEncoder(allow_nan=False)
#: The types JSON writes as they are (exactly these: a subclass, np.float64, is made plain).
_SCALARS = frozenset((str, int, float, bool, type(None)))


def json_text(value, depth: int = 0) -> str:
    """``value`` as JSON: its mappings and lists of lists one item a line, indented by one
    space a level, and every list of numbers or strings on one line.

    What ``json.dumps(value, indent=1)`` writes, except that a flat list is one line: the same
    numbers to the bit, written in C. ``indent=1`` made the encoder Python's own, one call
    per number: 1.7 s for the 1.7 million numbers of a ``targeted`` model of CY101 (0.9 s now).

    Raises
    ------
    ValueError
        If it holds NaN or an infinity (JSON has neither).
    TypeError
        If it holds something JSON has no form for.

    Examples
    --------
    >>> print(json_text({"kind": "CoLearner", "center": [0.1, 2.0], "rows": [[1, 2], [3, 4]], "none": {}}))
    {
     "kind": "CoLearner",
     "center": [0.1, 2.0],
     "rows": [
      [1, 2],
      [3, 4]
     ],
     "none": {}
    }
    """
    if isinstance(value, dict) and value:
        items = [f"{_key_text(key)}: {json_text(item, depth + 1)}" for key, item in value.items()]
        return _block("{", items, "}", depth)
    if isinstance(value, list | tuple) and value and not _SCALARS.issuperset(map(type, value)):
        return _block("[", [json_text(item, depth + 1) for item in value], "]", depth)
    return _ENCODER.encode(value)


def _block(opening: str, items: list[str], closing: str, depth: int) -> str:
    inner = "\n" + " " * (depth + 1)
    return opening + inner + ("," + inner).join(items) + "\n" + " " * depth + closing


def _key_text(key) -> str:
    if isinstance(key, str):
        return _ENCODER.encode(key)
    # json writes a key that is a number, a bool or None as a string of its JSON text ('{"1": 0}').
    return _ENCODER.encode({key: 0})[1:-4]


def read_model_file(path: str | Path) -> dict:
    """The content of a model file, its envelope checked.

    Raises
    ------
    ModelFileError
        If the file is not a regular file, too large, not JSON, too deeply nested, not a
        coconcepts model, or of a newer version.
    """
    path = Path(path)
    try:
        check_regular_file(path, MAX_MODEL_BYTES, "model file")
        text = read_small_text(path, MAX_MODEL_BYTES, "model file")
    except ValueError as exc:  # a device or a pipe, too large, not UTF-8
        reason = "not a text file" if "UTF-8" in str(exc) else str(exc)
        raise ModelFileError(f"{path}: not a coconcepts model ({reason})") from None
    try:
        data = load_json(text, max_depth=MAX_DEPTH)
    except ValueError as exc:  # not JSON, nested too deep, an integer of too many digits
        raise ModelFileError(f"{path}: not a coconcepts model ({exc})") from None
    if not isinstance(data, dict) or data.get("format") != FORMAT:
        raise ModelFileError(f"{path}: not a coconcepts model (no \"format\": \"{FORMAT}\")")
    version = data.get("version")
    if not isinstance(version, int) or isinstance(version, bool) or not 1 <= version <= VERSION:
        raise ModelFileError(f"{path}: model version {version!r}; this coconcepts reads up to {VERSION}")
    return data


def check_numbers(
    name: str,
    values,
    shape: tuple,
    *,
    positive: bool = False,
    nonnegative: bool = False,
    whole: bool = False,
    bound: float | None = None,
) -> np.ndarray:
    """``values`` as a float array of ``shape``, finite (and positive, non-negative, whole
    numbers or at most ``bound`` in size, if asked).

    Raises
    ------
    ValueError
        Naming ``name`` and what is wrong.

    Examples
    --------
    >>> check_numbers("scale", [1.0, 2.0], (2,), positive=True).tolist()
    [1.0, 2.0]
    """
    try:
        array = np.asarray(values, dtype=float)
    except OverflowError:  # an integer of hundreds of digits
        raise ValueError(f"{name} has a number beyond the range of floating point") from None
    if array.shape != shape:
        raise ValueError(f"{name} has shape {array.shape}, expected {shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name} has a number that is not finite")
    if (positive and np.any(array <= 0)) or (nonnegative and np.any(array < 0)):
        raise ValueError(f"{name} has a number that is {'not positive' if positive else 'negative'}")
    if whole and not np.array_equal(array, np.round(array)):
        raise ValueError(f"{name} has a number that is not whole ({array[array != np.round(array)][0]:g})")
    if bound is not None and np.any(np.abs(array) > bound):
        raise ValueError(f"{name} has a number beyond ±{bound:g}")
    return array


def plain(value):
    """A JSON-ready copy: numpy scalars and arrays as Python numbers and lists.

    NaN stays NaN, so that writing it fails (JSON has no NaN) rather than saving a wrong number.
    """
    if isinstance(value, dict):
        return {str(key): plain(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        # A list already plain (most are: a state's arrays become lists below) is copied as it
        # is; a call per number took 1 s on a model of CY101.
        if _SCALARS.issuperset(map(type, value)):
            return list(value)
        return [plain(item) for item in value]
    if isinstance(value, np.ndarray):
        # tolist gives Python numbers and bools already; other arrays' items are made plain.
        return value.tolist() if value.dtype.kind in "biuf" else plain(value.tolist())
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating | float):
        return float(value)
    if isinstance(value, np.bool_):
        return bool(value)
    return value
