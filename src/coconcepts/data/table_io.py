"""Feature tables to and from CSV, and the optional schema that maps a user's own columns."""

from __future__ import annotations

import fnmatch
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import DataError, VocabularyError
from .atomic import atomic_write
from .bounded_load import check_regular_file, load_json, load_yaml, read_small_text
from .table import (
    AXIS_PREFIX,
    META_PREFIX,
    NOUN,
    OBJECT,
    SPLIT,
    SPLITS,
    TRIAL,
    UNKNOWN_POLE,
    FeatureTable,
)
from .table_csv import read_cells
from .vocabulary import Axis, check_word

__all__ = ["MAX_FEATURE_MAGNITUDE", "Schema", "read_schema", "read_table", "table_from_frame", "write_table"]

RESERVED = (OBJECT, NOUN, SPLIT, TRIAL)
#: The largest feature value accepted. Beyond it the squares and sums of the statistics
#: (standardisation, variances, distances) overflow or keep no precision, and the predictions
#: would mean nothing; no measurement comes near it.
MAX_FEATURE_MAGNITUDE = 1e100
#: A schema lists column names; a larger file is not one (and is not read into memory).
MAX_SCHEMA_BYTES = 10_000_000
#: The largest feature table read: a thousand rows of CY101's 4318 features are under 100 MB of
#: text, and a table is read into memory whole, as text first, which takes several times its size.
MAX_TABLE_BYTES = 1 << 30


class Schema(dict):
    """How the columns of a user's CSV map onto the feature table's convention.

    A JSON or YAML file such as::

        object: id                  # the column holding object ids
        noun: category              # the column holding nouns
        trial: repetition           # optional
        split: part                 # optional
        axes:                       # axis name -> column holding its poles
          hard-soft: hardness
        modalities:                 # modality -> column names or glob patterns
          visual: [width, height, "normal_*"]
          audio: ["mfcc_*"]
        ignore: [operator, date]    # columns to carry along and ignore

    Every column must be accounted for, so that a forgotten column is an error, not a silently
    dropped feature.
    """


def read_schema(path: str | Path) -> Schema:
    """Read a schema file (``.json``, ``.yaml`` or ``.yml``)."""
    path = Path(path)
    try:
        text = read_small_text(path, MAX_SCHEMA_BYTES, "schema")
        data = load_yaml(text) if path.suffix.lower() in (".yaml", ".yml") else load_json(text)
    except ValueError as exc:  # not JSON/YAML, too large, too deep, a YAML alias
        raise DataError(f"not a readable schema ({exc})", file=str(path)) from None
    if not isinstance(data, dict):
        raise DataError("a schema holds a mapping (object, noun, axes, modalities)", file=str(path))
    known = {"object", "noun", "trial", "split", "axes", "modalities", "ignore"}
    unknown = sorted(set(data) - known)
    if unknown:
        raise DataError(f"unknown schema key(s) {unknown}; known: {sorted(known)}", file=str(path))
    return Schema(data)


def _rename_by_schema(frame: pd.DataFrame, schema: Schema, source: str) -> pd.DataFrame:
    renames: dict[str, str] = {}
    for key in (OBJECT, NOUN, TRIAL, SPLIT):
        if key in schema:
            renames[str(schema[key])] = key
    for axis_name, column in (schema.get("axes") or {}).items():
        renames[str(column)] = AXIS_PREFIX + Axis.parse(axis_name).name
    for modality, patterns in (schema.get("modalities") or {}).items():
        patterns = [patterns] if isinstance(patterns, str) else list(patterns)
        for pattern in patterns:
            matched = [c for c in frame.columns if fnmatch.fnmatchcase(c, str(pattern))]
            if not matched:
                raise DataError(
                    f"the schema's modality {modality!r} names {pattern!r}, which matches no column",
                    file=source,
                )
            for column in matched:
                renames.setdefault(column, f"{modality}:{column}")
    for column in schema.get("ignore") or []:
        renames[str(column)] = META_PREFIX + str(column)
    missing = [column for column in renames if column not in frame.columns]
    if missing:
        raise DataError(f"the schema names column(s) not in the file: {missing}", file=source)
    return frame.rename(columns=renames)


def read_table(path: str | Path, *, schema: Schema | str | Path | None = None) -> FeatureTable:
    """Read and validate a feature table CSV.

    Parameters
    ----------
    path : path-like
        The CSV file.
    schema : Schema or path-like, optional
        Maps the file's own column names onto the convention of :mod:`coconcepts.data.table`.

    Raises
    ------
    DataError
        Saying what is wrong and where (file, line, column): a file that is not a regular
        file (``/dev/zero``, a pipe: read whole, they have no end) or is larger than
        :data:`MAX_TABLE_BYTES`, a non-numeric or non-finite feature, a pole that is not one of
        its axis's words, a duplicate object id, a column that fits no convention.
    """
    source = str(path)
    try:
        check_regular_file(path, MAX_TABLE_BYTES, "feature table")
    except ValueError as exc:
        raise DataError(str(exc), file=source) from None
    frame = read_cells(path, source)
    if isinstance(schema, (str, Path)):
        schema = read_schema(schema)
    if schema is not None:
        frame = _rename_by_schema(frame, schema, source)
    return _table_from_frame(frame, source)


def table_from_frame(frame: pd.DataFrame, *, source: str = "<table>") -> FeatureTable:
    """Validate an in-memory frame laid out as the CSV convention (extraction, CY101, your own).

    The same checks as :func:`read_table`. Missing values in label columns mean unknown (a
    missing feature is an error, as in a file); numeric feature columns are taken as they are
    (every digit kept), other cells are read as a file's text would be.
    """
    cells = {}
    for column in frame.columns:
        name = str(column)
        label = name in RESERVED or name.startswith((AXIS_PREFIX, META_PREFIX))
        values = frame[column]
        if not label and _is_number_column(values):
            cells[name] = values.to_numpy(dtype=float)
            continue
        cells[name] = pd.Series(
            ["" if label and _is_missing(v) else (repr(float(v)) if isinstance(v, float) else str(v)) for v in values],
            dtype=object,
        ).to_numpy()
    return _table_from_frame(pd.DataFrame(cells), source)


def _is_number_column(values: pd.Series) -> bool:
    return _is_number_dtype(values.dtype)


def _is_number_dtype(dtype) -> bool:
    return pd.api.types.is_numeric_dtype(dtype) and not pd.api.types.is_bool_dtype(dtype)


def _is_missing(value) -> bool:
    if value is None or value is pd.NA:
        return True
    return isinstance(value, float) and np.isnan(value)


def _table_from_frame(frame: pd.DataFrame, source: str) -> FeatureTable:
    frame.columns = [str(c).strip() for c in frame.columns]
    duplicated = frame.columns[frame.columns.duplicated()].tolist()
    if duplicated:
        raise DataError(f"the column {duplicated[0]!r} occurs twice", file=source, row=1)
    if OBJECT not in frame.columns:
        raise DataError(f"has no {OBJECT!r} column (the object ids)", file=source, row=1)
    # The frame's index counts the file's rows from 0 (blank ones included): line = index + 2.
    lines = pd.Series(np.asarray(frame.index, dtype=int) + 2, index=frame.index)
    feature_columns, modalities, axis_columns, meta_columns = [], [], [], []
    for column in frame.columns:
        if column in RESERVED:
            continue
        if column.startswith(AXIS_PREFIX):
            axis_columns.append(column)
        elif column.startswith(META_PREFIX):
            meta_columns.append(column)
        elif ":" in column and column.split(":", 1)[0] and column.split(":", 1)[1]:
            modality, _name = column.split(":", 1)
            feature_columns.append(column)
            modalities.append(modality)
        else:
            raise DataError(
                "fits no column convention: name features '<modality>:<name>', axes "
                f"'{AXIS_PREFIX}<pole>-<pole>', ignored columns '{META_PREFIX}<name>', or map "
                "your columns with a schema file",
                file=source,
                row=1,
                column=column,
            )
    if not feature_columns:
        raise DataError("has no feature columns ('<modality>:<name>')", file=source, row=1)
    names = [column.split(":", 1)[1] for column in feature_columns]
    if len(set(names)) != len(names):
        twice = next(name for name in names if names.count(name) > 1)
        raise DataError(f"the feature name {twice!r} occurs in two modalities", file=source, row=1)

    objects = frame[OBJECT].str.strip()
    for position in np.flatnonzero((objects == "").to_numpy()):
        raise DataError("empty object id", file=source, row=int(lines.iloc[position]), column=OBJECT)
    keys = objects if TRIAL not in frame else objects + "/" + frame[TRIAL].str.strip()
    repeated = keys.duplicated()
    if repeated.any():
        position = int(np.argmax(repeated.to_numpy()))
        first = int(np.argmax((keys == keys.iloc[position]).to_numpy()))
        what = "object id" if TRIAL not in frame else "(object, trial) pair"
        raise DataError(
            f"duplicate {what} {keys.iloc[position]!r} (first on line {lines.iloc[first]})",
            file=source,
            row=int(lines.iloc[position]),
            column=OBJECT,
        )
    index = pd.Index(keys.to_numpy(), name="row")
    features = _parse_features(frame[feature_columns], lines, source)
    features.columns = names
    features.index = index
    poles = _parse_poles(frame[axis_columns], lines, source)
    poles.index = index
    nouns = frame[NOUN].str.strip() if NOUN in frame else pd.Series([""] * len(frame))
    nouns = pd.Series([n if n else None for n in nouns], index=index, dtype=object)
    _refuse_nouns_differing_in_case(nouns, lines, source)
    info = pd.DataFrame(index=index)
    if SPLIT in frame:
        split = frame[SPLIT].str.strip()
        for position in np.flatnonzero((~split.isin([*SPLITS, ""])).to_numpy()):
            raise DataError(
                f"split must be one of {SPLITS} or empty, not {split.iloc[position]!r}",
                file=source,
                row=int(lines.iloc[position]),
                column=SPLIT,
            )
        info[SPLIT] = split.to_numpy()
    if TRIAL in frame:
        info[TRIAL] = frame[TRIAL].str.strip().to_numpy()
    for column in meta_columns:
        info[column] = frame[column].to_numpy()
    lines.index = index
    return FeatureTable(
        features,
        tuple(modalities),
        pd.Series(objects.to_numpy(), index=index),
        nouns,
        poles,
        info,
        source,
        lines,
    )


def _refuse_nouns_differing_in_case(nouns: pd.Series, lines: pd.Series, source: str) -> None:
    spellings = [str(noun) for noun in pd.unique(nouns.dropna().to_numpy())]
    for spelling in spellings:
        try:
            check_word(spelling, "noun")
        except VocabularyError as exc:
            position = int(np.flatnonzero(nouns.to_numpy() == spelling)[0])
            raise DataError(str(exc), file=source, row=int(lines.iloc[position]), column=NOUN) from None
    if len({noun.casefold() for noun in spellings}) == len(spellings):
        return
    first: dict[str, tuple[str, int]] = {}
    for position, noun in enumerate(nouns.to_numpy()):
        if noun is None:
            continue
        key = noun.casefold()
        seen = first.setdefault(key, (noun, position))
        if seen[0] != noun:
            raise DataError(
                f"the noun {noun!r} differs from {seen[0]!r} (line {lines.iloc[seen[1]]}) in case only; "
                "nouns are told apart by their spelling, as poles are: write them alike",
                file=source,
                row=int(lines.iloc[position]),
                column=NOUN,
            )


def _parse_features(raw: pd.DataFrame, lines: pd.Series, source: str) -> pd.DataFrame:
    numbers = np.array([_is_number_dtype(dtype) for dtype in raw.dtypes], dtype=bool)
    if numbers.all():
        array = raw.to_numpy(dtype=float)
    else:
        array = np.empty(raw.shape)
        array[:, numbers] = raw.iloc[:, numbers].to_numpy(dtype=float)
        texts = np.flatnonzero(~numbers)
        for position, cells in zip(texts, raw.iloc[:, texts].to_numpy(dtype=object).T, strict=True):
            array[:, position] = _numbers_of_text(cells, raw, position)
    # The non-finite and the huge are refused alike, whichever comes first in the file.
    with np.errstate(invalid="ignore"):
        bad = ~(np.abs(array) <= MAX_FEATURE_MAGNITUDE)
    if bad.any():
        position, column = (int(v) for v in np.argwhere(bad)[0])
        text = str(raw.iloc[position, column]).strip()
        shown = repr(text) if len(text) <= 40 else repr(text[:40]) + "..."
        if not text:
            problem = "is empty (features may not be missing)"
        elif not _parses_as_float(text):
            problem = f"{shown} is not a number"
        elif np.isfinite(array[position, column]):
            problem = (
                f"{shown} is beyond ±{MAX_FEATURE_MAGNITUDE:g}, too large for the statistics to mean "
                "anything (rescale the feature, e.g. to other units)"
            )
        else:
            problem = f"{shown} is not finite"
        raise DataError(
            f"feature value {problem}",
            file=source,
            row=int(lines.iloc[position]),
            column=raw.columns[column],
        )
    return pd.DataFrame(array, columns=list(raw.columns))


def _numbers_of_text(cells: np.ndarray, raw: pd.DataFrame, position: int) -> np.ndarray:
    """The numbers of a text column, each cell stripped first; NaN where a cell is none.

    pandas converts the cells as they are (spaces and tabs around a number are skipped by its
    parser, as stripping would); a column where some cell is no number so (other white space
    around it, or none at all) is converted again cell by cell stripped, so that the numbers
    are those of the column stripped, to the bit. Stripping every column first took 3 s on
    CY101's 4,318.
    """
    numbers = pd.to_numeric(cells, errors="coerce").astype(float)
    if np.isnan(numbers).any():
        numbers = pd.to_numeric(raw.iloc[:, position].str.strip(), errors="coerce").to_numpy(dtype=float)
    return numbers


def _parses_as_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def _parse_poles(raw: pd.DataFrame, lines: pd.Series, source: str) -> pd.DataFrame:
    poles = {}
    for column in raw.columns:
        try:
            axis = Axis.parse(column[len(AXIS_PREFIX):])
        except VocabularyError as exc:
            raise DataError(str(exc), file=source, row=1, column=column) from None
        values = raw[column].str.strip()
        parsed = []
        for position, value in enumerate(values):
            if value in UNKNOWN_POLE:
                parsed.append(None)
            elif value in axis.poles:
                parsed.append(value)
            else:
                raise DataError(
                    f"{value!r} is not a pole of the axis {axis.name!r} "
                    f"(use {axis.first!r}, {axis.second!r}, or leave it empty if unknown)",
                    file=source,
                    row=int(lines.iloc[position]),
                    column=column,
                )
        poles[axis.name] = parsed
    return pd.DataFrame(poles, index=raw.index, dtype=object)


def write_table(table: FeatureTable, path: str | Path) -> None:
    """Write ``table`` as CSV in the convention of :mod:`coconcepts.data.table`, atomically.

    The one writer of feature tables: every digit of every number is kept (``%.17g``), so that
    a table read back gives the same model, byte for byte, as the table in memory.
    """
    with atomic_write(path, newline="") as handle:
        table.to_frame().to_csv(handle, index=False, float_format="%.17g")
