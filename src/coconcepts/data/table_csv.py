"""The cells of a feature table's CSV file, as text: the one place pandas reads the file.

What :func:`~coconcepts.data.table_io.read_table` checks before the columns mean anything: the
file parses as CSV, is not JSON or another delimiter's, repeats no column, has no row longer
than the header; blank rows are dropped but keep their line numbers (the frame's index).
"""

from __future__ import annotations

import re
from collections import Counter
from pathlib import Path

import numpy as np
import pandas as pd

from ..errors import DataError
from .table import OBJECT

__all__ = ["read_cells"]

_OTHER_DELIMITERS = {";": "semicolon", "\t": "tab", "|": "vertical bar"}


def read_cells(path: str | Path, source: str) -> pd.DataFrame:
    """Every cell of the CSV at ``path`` as text, blank rows dropped, the index the row's
    position in the file (blank rows counted: line = index + 2).

    Raises
    ------
    DataError
        If the file is no readable CSV, is empty, is JSON, is one column that looks separated
        by another delimiter, repeats a column, or has rows longer than its header.
    """
    try:
        # Blank lines are read (and dropped below) rather than skipped, so that they still count
        # in the line numbers of error messages.
        frame = pd.read_csv(path, dtype=str, keep_default_na=False, skipinitialspace=True, skip_blank_lines=False)
        names = _header_names(path, frame)
    except (pd.errors.ParserError, UnicodeDecodeError) as exc:
        _refuse_json(path, source)  # a model file's lists of numbers are rows of many cells to pandas
        raise DataError(f"not a readable CSV file ({exc})", file=source) from None
    except pd.errors.EmptyDataError:
        raise DataError("is empty", file=source) from None
    if len(names) == 1 and OBJECT not in names:
        _refuse_other_delimiter(names[0], source)
    counts = Counter(names)
    repeated = [name for name in names if counts[name] > 1]
    if repeated:
        raise DataError(f"the column {repeated[0]!r} occurs twice", file=source, row=1, column=repeated[0])
    if not isinstance(frame.index, pd.RangeIndex):
        # pandas takes the extra leading cells as an index when every row has too many.
        raise DataError("the rows have more cells than the header has columns", file=source, row=2)
    return frame[~_blank_rows(frame)]


def _header_names(path: str | Path, frame: pd.DataFrame) -> list[str]:
    """The header's names as written (stripped), for the checks of repeats and delimiters.

    pandas renames what the header repeats (``x``, ``x.1``) and names an empty cell
    (``Unnamed: 2``); only where a name looks like that, two names are alike once stripped, or
    the header is one column (the delimiter check reads it) is the header read again as
    written (a tenth of a second on CY101's 4,333 columns, where it is never needed).
    """
    columns = [str(column) for column in frame.columns]
    names = [column.strip() for column in columns]
    renamed = any(column.startswith("Unnamed:") or _RENAMED_REPEAT.search(column) for column in columns)
    if len(names) > 1 and not renamed and len(set(names)) == len(names):
        return names
    header = pd.read_csv(path, header=None, nrows=1, dtype=str, keep_default_na=False, skipinitialspace=True)
    return [str(name).strip() for name in header.iloc[0]]


_RENAMED_REPEAT = re.compile(r"\.\d+$")


def _blank_rows(frame: pd.DataFrame) -> np.ndarray:
    """Which rows are blank (every cell empty or white space), to be dropped but counted.

    A blank row is blank in its first column, so only the rows that are (few: none in most
    files) are looked at whole; stripping every cell of CY101's 4,333 columns took 4 s.
    """
    blank = (frame.iloc[:, 0].str.strip() == "").to_numpy(dtype=bool, copy=True)
    candidates = np.flatnonzero(blank)
    if candidates.size:
        cells = frame.iloc[candidates].to_numpy(dtype=object).ravel()
        stripped = pd.Series(cells, dtype=frame.dtypes.iloc[0]).str.strip().to_numpy(dtype=object)
        blank[candidates] = (stripped == "").reshape(len(candidates), -1).all(axis=1)
    return blank


def _refuse_json(path: str | Path, source: str) -> None:
    with open(path, "rb") as handle:
        start = handle.read(256).lstrip()
    if start.startswith((b"{", b"[")):
        raise DataError(_JSON, file=source, row=1)


_JSON = "is JSON (a model written by 'fit'?), not a CSV feature table"


def _refuse_other_delimiter(header: str, source: str) -> None:
    if header.startswith(("{", "[")):
        raise DataError(_JSON, file=source, row=1)
    for delimiter, name in _OTHER_DELIMITERS.items():
        if header.count(delimiter) >= 1:
            raise DataError(
                f"its header is one column that looks {name}-separated ({delimiter!r}); feature "
                "tables are comma-separated (in pandas: df.to_csv(path, index=False))",
                file=source,
                row=1,
            )
