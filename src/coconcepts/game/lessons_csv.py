"""Reading an old lessons CSV (``MODEL.lessons.csv``, written by earlier releases) into lessons, strictly.

The file is read once into the lessons database and never written again. It is read by the one
feature-table reader (:func:`coconcepts.data.table_io.read_table`), so that a damaged file (a
line cut short, a cell that is no number, a pole that is not its axis's) is refused with its
file and line, and then checked to be a lessons file of the model's features: the ``object``,
``trial`` and ``noun`` columns, exactly the model's feature columns, nothing else but ``axis:``
and ``meta:`` columns. A file that does not pass is refused whole: a lesson is never half-kept.
"""

from __future__ import annotations

from pathlib import Path

from ..errors import DataError
from .lessons import GAME, SOURCE, TIME, Lesson

__all__ = ["read_lessons_csv"]


def read_lessons_csv(path, names, modalities) -> list[Lesson]:
    """Every lesson of the old lessons file at ``path``, checked (see the module docstring).

    Raises
    ------
    DataError
        Naming the file (and the line, where one is at fault).
    """
    from ..data.table_io import read_table

    path = Path(path)
    if path.is_dir():
        raise DataError("is a folder, not a lessons file", file=str(path))
    header = _header(path)
    expected = [f"{m}:{n}" for n, m in zip(names, modalities, strict=True)]
    features = [c for c in header if c not in ("object", "trial", "noun") and not c.startswith(("axis:", "meta:"))]
    if not {"object", "trial", "noun"} <= set(header):
        raise DataError("is no lessons file (it lacks the object, trial and noun columns)", file=str(path))
    if features != expected:
        extra = [c for c in features if c not in expected]
        missing = [c for c in expected if c not in features]
        what = (f"a column that is no feature of the model ({extra[0]!r})" if extra
                else f"not the model's feature {missing[0]!r}" if missing else "the model's features in another order")
        raise DataError(f"holds lessons of other features than the model's: {what}", file=str(path), row=1)
    table = read_table(path)
    info = table.info
    lessons = []
    for position in range(len(table)):
        poles = {axis: str(pole) for axis, pole in table.poles.iloc[position].items() if _given(pole)}
        meta = {key: str(info.iloc[position][key]) for key in (SOURCE, GAME, TIME)
                if info is not None and key in info.columns and _given(info.iloc[position][key])}
        when = {"time": meta[TIME]} if TIME in meta else {}
        lessons.append(Lesson(str(table.objects.iloc[position]), table.features.iloc[position],
                              str(table.nouns.iloc[position]), poles, source=meta.get(SOURCE, ""),
                              game=meta.get(GAME, ""), origin="csv", **when))
    return lessons


def _header(path: Path) -> list[str]:
    """The header, once every line is known to have as many cells (a line cut short is refused)."""
    import csv

    try:
        with open(path, newline="", encoding="utf-8") as handle:
            reader = csv.reader(handle)
            header = next(reader, [])
            for row in reader:
                if row and len(row) != len(header):
                    raise DataError(f"has {len(row)} cells where the header has {len(header)} (a line cut short, "
                                    "or one cell too many)", file=str(path), row=reader.line_num)
            return header
    except (UnicodeDecodeError, csv.Error) as exc:
        raise DataError(f"not a lessons file ({exc})", file=str(path)) from None


def _given(value) -> bool:
    return value is not None and str(value) not in ("", "nan", "None", "<NA>")
