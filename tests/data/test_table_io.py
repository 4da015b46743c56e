"""Feature tables as CSV: the column convention, round trips, schema files, and errors that say where."""

from __future__ import annotations

import json

import numpy as np
import pandas as pd
import pytest

from coconcepts import DataError, FeatureTable, read_table, write_table
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.data.table import check_same_features
from coconcepts.data.table_io import read_schema, table_from_frame

HEADER = "object,noun,split,axis:hard-soft,axis:round-edgy,visual:width,visual:height,audio:mfcc_00_range"
ROWS = [
    "box_01,box,learn,hard,edgy,0.12,0.08,3.5",
    "box_02,box,learn,hard,,0.11,0.09,3.1",
    "ball_01,ball,learn,soft,round,0.09,0.09,1.2",
    "ball_02,ball,test,?,round,0.1,0.1,1.0",
]


def _csv(tmp_path, lines, name="table.csv"):
    path = tmp_path / name
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def _error(path, **kwargs) -> DataError:
    with pytest.raises(DataError) as caught:
        read_table(path, **kwargs)
    return caught.value


# -- reading the convention ------------------------------------------------------------------


def test_read_the_convention(tmp_path):
    table = read_table(_csv(tmp_path, [HEADER, *ROWS]))
    assert isinstance(table, FeatureTable)
    assert len(table) == 4
    assert table.feature_names == ("width", "height", "mfcc_00_range")
    assert table.modalities == ("visual", "visual", "audio")
    assert table.features.loc["box_01"].tolist() == [0.12, 0.08, 3.5]
    assert table.features.dtypes.tolist() == [np.float64] * 3
    assert table.objects.tolist() == ["box_01", "box_02", "ball_01", "ball_02"]
    assert table.nouns.tolist() == ["box", "box", "ball", "ball"]
    assert [axis.name for axis in table.axes] == ["hard-soft", "round-edgy"]
    # An empty cell and '?' are unknown poles.
    assert table.poles["hard-soft"].tolist() == ["hard", "hard", "soft", None]
    assert table.poles["round-edgy"].tolist() == ["edgy", None, "round", "round"]
    assert table.info["split"].tolist() == ["learn", "learn", "learn", "test"]
    assert table.lines.tolist() == [2, 3, 4, 5]
    assert table.source == str(tmp_path / "table.csv")
    assert table.vocabulary().nouns == ("box", "ball")


def test_split_and_subset(tmp_path):
    learn, test = read_table(_csv(tmp_path, [HEADER, *ROWS])).split()
    assert learn.objects.tolist() == ["box_01", "box_02", "ball_01"]
    assert test.objects.tolist() == ["ball_02"]
    assert test.line_of(0) == 5


def test_spaces_around_cells_are_ignored(tmp_path):
    table = read_table(_csv(tmp_path, ["object, noun, axis:hard-soft, visual:width", "box_01 , box , hard , 1.5 "]))
    assert table.objects.tolist() == ["box_01"]
    assert table.nouns.tolist() == ["box"]
    assert table.poles["hard-soft"].tolist() == ["hard"]
    assert table.features["width"].tolist() == [1.5]


def test_trials_of_one_object(tmp_path):
    lines = ["object,trial,noun,visual:width", "box_01,1,box,1.0", "box_01,2,box,1.1", "ball_01,1,ball,2.0"]
    table = read_table(_csv(tmp_path, lines))
    assert list(table.features.index) == ["box_01/1", "box_01/2", "ball_01/1"]
    assert table.objects.tolist() == ["box_01", "box_01", "ball_01"]
    assert table.info["trial"].tolist() == ["1", "2", "1"]


def test_meta_columns_are_carried_and_ignored(tmp_path):
    table = read_table(_csv(tmp_path, ["object,noun,meta:operator,visual:width", "box_01,box,ada,1.0"]))
    assert table.feature_names == ("width",)
    assert table.info["meta:operator"].tolist() == ["ada"]


def test_prediction_tables_need_no_noun_or_axes(tmp_path):
    table = read_table(_csv(tmp_path, ["object,visual:width,audio:loudness", "thing_1,1.0,2.0"]))
    assert table.nouns.tolist() == [None]
    assert table.axes == ()


def test_blank_lines_are_skipped_but_counted(tmp_path):
    path = _csv(tmp_path, [HEADER, ROWS[0], "", ROWS[1], "", ""])
    assert read_table(path).lines.tolist() == [2, 4]
    bad = _csv(tmp_path, [HEADER, ROWS[0], "", "box_02,box,learn,hard,,0.11,wide,3.1"], name="bad.csv")
    error = _error(bad)
    assert (error.row, error.column) == (4, "visual:height")


# -- writing and round trips -----------------------------------------------------------------


def test_round_trip_of_a_file(tmp_path):
    original = read_table(_csv(tmp_path, [HEADER, *ROWS]))
    write_table(original, tmp_path / "copy.csv")
    copy = read_table(tmp_path / "copy.csv")
    pd.testing.assert_frame_equal(copy.features, original.features)
    assert copy.modalities == original.modalities
    assert copy.nouns.tolist() == original.nouns.tolist()
    pd.testing.assert_frame_equal(copy.poles, original.poles)
    pd.testing.assert_frame_equal(copy.info, original.info)
    # Writing what was read gives the same file again.
    write_table(copy, tmp_path / "again.csv")
    assert (tmp_path / "again.csv").read_bytes() == (tmp_path / "copy.csv").read_bytes()


def test_round_trip_keeps_every_digit(tmp_path):
    table = make_feature_table(table_i_labels(), seed=0)
    path = tmp_path / "synthetic.csv"
    write_table(table, path)
    back = read_table(path)
    assert back.features.to_numpy().tobytes() == table.features.to_numpy().tobytes()
    assert back.feature_names == table.feature_names
    assert back.modalities == table.modalities
    assert back.nouns.tolist() == table.nouns.tolist()
    assert back.poles.to_numpy().tolist() == table.poles.to_numpy().tolist()
    assert back.objects.tolist() == table.objects.tolist()


def test_round_trip_of_unknown_poles_trials_and_meta(tmp_path):
    features = pd.DataFrame({"width": [0.1, 1 / 3, -2e-300], "loudness": [1e100, 0.0, -0.0]})
    table = FeatureTable.from_arrays(
        features,
        modalities=["visual", "audio"],
        objects=["box_01", "box_01", "ball_01"],
        nouns=["box", "box", "ball"],
        poles=pd.DataFrame({"hard-soft": ["hard", None, "soft"]}),
        info=pd.DataFrame({"trial": ["1", "2", "1"], "meta:note": ["a", "", "c,d"]}),
    )
    path = tmp_path / "trials.csv"
    write_table(table, path)
    back = read_table(path)
    assert back.features.to_numpy().tobytes() == table.features.to_numpy().tobytes()
    assert back.poles["hard-soft"].tolist() == ["hard", None, "soft"]
    assert back.info["trial"].tolist() == ["1", "2", "1"]
    assert back.info["meta:note"].tolist() == ["a", "", "c,d"]


def test_write_is_atomic(tmp_path):
    table = read_table(_csv(tmp_path, [HEADER, *ROWS]))
    target = tmp_path / "out" / "table.csv"
    write_table(table, target)
    assert sorted(p.name for p in target.parent.iterdir()) == ["table.csv"]


def test_table_from_frame_validates_like_a_file():
    frame = pd.DataFrame(
        {"object": ["box_01", "ball_01"], "noun": ["box", "ball"], "axis:hard-soft": ["hard", np.nan],
         "visual:width": [0.1, 0.2]}
    )
    table = table_from_frame(frame)
    assert table.features["width"].tolist() == [0.1, 0.2]
    assert table.poles["hard-soft"].tolist() == ["hard", None]
    frame.loc[1, "visual:width"] = np.inf
    with pytest.raises(DataError, match="not finite"):
        table_from_frame(frame)


# -- schema files ----------------------------------------------------------------------------

USER_HEADER = "id,category,hardness,width,height,normal_01,normal_02,mfcc_a,mfcc_b,operator"
USER_ROWS = [
    "b1,box,hard,0.12,0.08,0.5,0.5,3.5,1.0,ada",
    "c1,ball,soft,0.09,0.09,0.2,0.8,1.2,0.5,bob",
]
SCHEMA = {
    "object": "id",
    "noun": "category",
    "axes": {"hard-soft": "hardness"},
    "modalities": {"visual": ["width", "height", "normal_*"], "audio": ["mfcc_*"]},
    "ignore": ["operator"],
}
SCHEMA_YAML = """\
object: id
noun: category
axes: {hard-soft: hardness}
modalities:
  visual: [width, height, "normal_*"]
  audio: ["mfcc_*"]
ignore: [operator]
"""


def _check_user_table(table):
    assert table.objects.tolist() == ["b1", "c1"]
    assert table.nouns.tolist() == ["box", "ball"]
    assert table.poles["hard-soft"].tolist() == ["hard", "soft"]
    assert table.feature_names == ("width", "height", "normal_01", "normal_02", "mfcc_a", "mfcc_b")
    assert table.modalities == ("visual",) * 4 + ("audio",) * 2
    assert table.info["meta:operator"].tolist() == ["ada", "bob"]


def test_schema_json(tmp_path):
    (tmp_path / "schema.json").write_text(json.dumps(SCHEMA), encoding="utf-8")
    table = read_table(_csv(tmp_path, [USER_HEADER, *USER_ROWS]), schema=tmp_path / "schema.json")
    _check_user_table(table)


@pytest.mark.parametrize("suffix", [".yaml", ".yml"])
def test_schema_yaml(tmp_path, suffix):
    schema = tmp_path / f"schema{suffix}"
    schema.write_text(SCHEMA_YAML, encoding="utf-8")
    assert read_schema(schema) == SCHEMA
    _check_user_table(read_table(_csv(tmp_path, [USER_HEADER, *USER_ROWS]), schema=str(schema)))
    _check_user_table(read_table(_csv(tmp_path, [USER_HEADER, *USER_ROWS]), schema=read_schema(schema)))


def test_schema_errors_name_the_file_and_the_problem(tmp_path):
    data = _csv(tmp_path, [USER_HEADER, *USER_ROWS])
    cases = {
        "unknown.json": ({**SCHEMA, "colour": "red"}, "unknown schema key"),
        "missing.json": ({**SCHEMA, "noun": "kind"}, "not in the file"),
        "nomatch.json": (
            {**SCHEMA, "modalities": {**SCHEMA["modalities"], "haptic": ["touch_*"]}},
            "matches no column",
        ),
        "list.json": ([1, 2], "mapping"),
    }
    for name, (schema, message) in cases.items():
        path = tmp_path / name
        path.write_text(json.dumps(schema), encoding="utf-8")
        with pytest.raises(DataError, match=message) as caught:
            read_table(data, schema=path)
        assert caught.value.file in (str(path), str(data))
    unreadable = tmp_path / "broken.yaml"
    unreadable.write_text("object: [id\n", encoding="utf-8")
    with pytest.raises(DataError, match="not a readable schema") as caught:
        read_table(data, schema=unreadable)
    assert caught.value.file == str(unreadable)


def test_a_column_the_schema_forgets_is_an_error(tmp_path):
    schema = {key: value for key, value in SCHEMA.items() if key != "ignore"}
    (tmp_path / "schema.json").write_text(json.dumps(schema), encoding="utf-8")
    error = _error(_csv(tmp_path, [USER_HEADER, *USER_ROWS]), schema=tmp_path / "schema.json")
    assert (error.row, error.column) == (1, "operator")
    assert "fits no column convention" in error.message


# -- errors say what and where ---------------------------------------------------------------


def _bad_row(row: str) -> list[str]:
    return [HEADER, ROWS[0], row, *ROWS[2:]]


@pytest.mark.parametrize(
    ("row", "column", "message"),
    [
        ("box_02,box,learn,hard,,0.11,wide,3.1", "visual:height", "'wide' is not a number"),
        ("box_02,box,learn,hard,,0.11,inf,3.1", "visual:height", "'inf' is not finite"),
        ("box_02,box,learn,hard,,0.11,-inf,3.1", "visual:height", "'-inf' is not finite"),
        ("box_02,box,learn,hard,,0.11,nan,3.1", "visual:height", "'nan' is not finite"),
        ("box_02,box,learn,hard,,0.11,NaN,3.1", "visual:height", "'NaN' is not finite"),
        ("box_02,box,learn,hard,,0.11,1e999,3.1", "visual:height", "'1e999' is not finite"),
        ("box_02,box,learn,hard,,,0.09,3.1", "visual:width", "is empty"),
        ("box_02,box,learn,hard,,0.11,0.09,", "audio:mfcc_00_range", "is empty"),
        ("box_02,box,learn,hrad,,0.11,0.09,3.1", "axis:hard-soft", "'hrad' is not a pole of the axis 'hard-soft'"),
        ("box_02,box,learn,hard,soft,0.11,0.09,3.1", "axis:round-edgy", "'soft' is not a pole"),
        ("box_01,box,learn,hard,,0.11,0.09,3.1", "object", "duplicate object id 'box_01' (first on line 2)"),
        (",box,learn,hard,,0.11,0.09,3.1", "object", "empty object id"),
        ("box_02,box,train,hard,,0.11,0.09,3.1", "split", "split must be one of"),
    ],
    ids=["text", "inf", "-inf", "nan", "NaN", "overflow", "empty", "empty-last", "pole", "other-axis-pole",
         "duplicate", "no-id", "split"],
)
def test_bad_cells(tmp_path, row, column, message):
    path = _csv(tmp_path, _bad_row(row))
    error = _error(path)
    assert error.file == str(path)
    assert error.row == 3
    assert error.column == column
    assert message in error.message
    assert str(error).startswith(f"{path}, line 3, column {column!r}: ")


@pytest.mark.parametrize(
    ("header", "column", "message"),
    [
        ("object,noun,colour,visual:width", "colour", "fits no column convention"),
        ("object,noun,visual:,visual:width", "visual:", "fits no column convention"),
        ("object,noun,axis:hard,visual:width", "axis:hard", "'<pole>-<pole>'"),
        ("object,noun,axis:hard-hard,visual:width", "axis:hard-hard", "two different poles"),
    ],
)
def test_bad_header_columns(tmp_path, header, column, message):
    path = _csv(tmp_path, [header, "box_01,box,x,1.0"])
    error = _error(path)
    assert (error.file, error.row, error.column) == (str(path), 1, column)
    assert message in error.message


@pytest.mark.parametrize(
    ("header", "row", "message"),
    [
        ("noun,visual:width", "box,1.0", "has no 'object' column"),
        ("object,noun", "box_01,box", "has no feature columns"),
        ("object,noun,visual:width,audio:width", "box_01,box,1.0,2.0", "occurs in two modalities"),
        ("object,noun,visual:width,visual:width", "box_01,box,1.0,2.0", "the column 'visual:width' occurs twice"),
        ("object,noun,visual:width", "box_01,box,1.0,2.0,3.0", "more cells than the header"),
    ],
)
def test_bad_headers(tmp_path, header, row, message):
    path = _csv(tmp_path, [header, row])
    error = _error(path)
    assert error.file == str(path)
    assert error.row in (1, 2)
    assert message in error.message


def test_unreadable_files(tmp_path):
    empty = tmp_path / "empty.csv"
    empty.write_text("", encoding="utf-8")
    assert "is empty" in _error(empty).message
    ragged = _csv(tmp_path, ["object,noun,visual:width", "box_01,box,1.0", "box_02,box,1.0,2.0"], name="ragged.csv")
    assert "not a readable CSV" in _error(ragged).message
    binary = tmp_path / "binary.csv"
    binary.write_bytes(b"object,visual:w\n\xff\xfe\x00,1\n")
    assert _error(binary).file == str(binary)


def test_check_learnable(tmp_path):
    read_table(_csv(tmp_path, [HEADER, *ROWS])).check_learnable()
    no_noun = read_table(_csv(tmp_path, _bad_row("box_02,,learn,hard,,0.11,0.09,3.1"), name="no_noun.csv"))
    with pytest.raises(DataError, match="no noun") as caught:
        no_noun.check_learnable()
    assert (caught.value.row, caught.value.column) == (3, "noun")
    only_hard = [HEADER, ROWS[0], ROWS[1], "ball_01,ball,learn,hard,round,0.09,0.09,1.2"]
    no_soft = read_table(_csv(tmp_path, only_hard, name="no_soft.csv"))
    with pytest.raises(DataError, match="the pole 'soft' has no learning example") as caught:
        no_soft.check_learnable()
    assert caught.value.column == "axis:hard-soft"
    assert caught.value.file == str(tmp_path / "no_soft.csv")
    with pytest.raises(DataError, match="no objects"):
        read_table(_csv(tmp_path, [HEADER], name="header_only.csv")).check_learnable()


def test_check_same_features(tmp_path):
    table = read_table(_csv(tmp_path, [HEADER, *ROWS]))
    check_same_features(["width", "height", "mfcc_00_range"], table)
    with pytest.raises(DataError, match="lacks 1 feature") as caught:
        check_same_features(["width", "height", "mfcc_00_range", "depth"], table)
    assert "'depth'" in caught.value.message
    assert caught.value.file == str(tmp_path / "table.csv")
    with pytest.raises(DataError, match="never saw") as caught:
        check_same_features(["width", "height"], table)
    assert "'mfcc_00_range'" in caught.value.message
    with pytest.raises(DataError, match="another order"):
        check_same_features(["height", "width", "mfcc_00_range"], table)


def test_written_files_get_the_usual_permissions(tmp_path):
    """atomic_write's temporary file is private; the output it becomes must not be."""
    import os

    from coconcepts.data.atomic import atomic_write

    umask = os.umask(0o022)
    try:
        with atomic_write(tmp_path / "out.txt") as handle:
            handle.write("x")
    finally:
        os.umask(umask)
    assert (tmp_path / "out.txt").stat().st_mode & 0o777 == 0o644


# -- the numbers as written, read quickly (issue 26's cost) -----------------------------------


def _as_written(lines: list[str], column: str) -> np.ndarray:
    """The numbers of ``column`` as the reader once took them: each cell stripped, then converted."""
    cells = [line.split(",")[lines[0].split(",").index(column)] for line in lines[1:]]
    return pd.to_numeric(pd.Series(cells, dtype=str).str.strip(), errors="coerce").to_numpy(dtype=float)


def test_numbers_are_those_of_the_cells_stripped_to_the_bit(tmp_path):
    # Read column by column without stripping, then again stripped where a cell was no number
    # so: every kind of cell must come out as the old per-cell stripping made it.
    rng = np.random.default_rng(0)
    edges = [5e-324, -0.0, 2.2250738585072009e-308]
    values = np.concatenate([rng.normal(size=40) * 10.0 ** rng.integers(-300, 100, 40), edges])
    digits17 = [f"{v:.17g}" for v in values]
    shortest = [repr(float(v)) for v in values]
    whole = [str(int(v)) for v in rng.integers(-(2**62), 2**62, len(values))]
    spaced = [(f"\u00a0{v}", f"{v}\u2003", f" {v}\t")[i % 3] for i, v in enumerate(shortest)]  # NBSP, em space
    mixed = [w if i % 2 else d for i, (w, d) in enumerate(zip(whole, digits17, strict=True))]
    big = ["12345678901234567891", "99999999999999999999999", "9007199254740993"] * (len(values) // 3) + ["1"] * (
        len(values) % 3
    )
    columns = {"f:digits17": digits17, "f:shortest": shortest, "f:whole": whole, "f:spaced": spaced,
               "f:mixed": mixed, "f:big": big}
    lines = ["object," + ",".join(columns)]
    lines += [f"o{i}," + ",".join(cells[i] for cells in columns.values()) for i in range(len(values))]
    table = read_table(_csv(tmp_path, lines))
    for column in columns:
        expected = _as_written(lines, column)
        assert table.features[column[2:]].to_numpy().tobytes() == expected.tobytes(), column
        stripped = [float(cell.strip()) for cell in columns[column]]
        assert table.features[column[2:]].tolist() == stripped, column


#: Cells Python's float reads (1000, Arabic-Indic 12) and pandas does not.
PYTHON_FLOATS = ("1_000", "\u0661\u0662")


@pytest.mark.parametrize("cell", ["TRUE", "True", "false", "0x10", *PYTHON_FLOATS, "\u22121", "1.5f"])
def test_cells_that_other_parsers_take_are_refused(tmp_path, cell):
    # pandas' parser would read TRUE as 1.0 in a float column, Python's float 1_000 and Arabic-Indic 12.
    error = _error(_csv(tmp_path, _bad_row(f"box_02,box,learn,hard,,0.11,{cell},3.1")))
    assert (error.row, error.column) == (3, "visual:height")
    # (Python's float reads these two, so the message calls them "not finite", as it did before.)
    problem = "not finite" if cell in PYTHON_FLOATS else "not a number"
    assert f"{cell!r} is {problem}" in error.message


def test_rows_of_white_space_and_commas_are_blank(tmp_path):
    lines = [HEADER, ROWS[0], " \t ", ",,,,,,,", " , ,\t, , , , , ", ROWS[1]]
    table = read_table(_csv(tmp_path, lines))
    assert table.objects.tolist() == ["box_01", "box_02"]
    assert table.lines.tolist() == [2, 6]
    # Blank in the first column only is a row without its id, not a blank row.
    error = _error(_csv(tmp_path, [HEADER, ROWS[0], " ,box,learn,hard,,0.11,0.09,3.1"], name="no_id.csv"))
    assert (error.row, error.column, error.message) == (3, "object", "empty object id")


@pytest.mark.parametrize(
    ("header", "column"),
    [
        ("object,noun,visual:width ,visual:width", "visual:width"),  # alike once stripped
        ("object,noun,visual:width,visual:width.1,visual:width", "visual:width"),  # renamed by pandas too
        ("object,noun,,,visual:width", ""),  # two empty names
        ("object,noun, ,visual:width,  ", ""),  # white space only
    ],
)
def test_repeated_header_names_as_written(tmp_path, header, column):
    cells = ",".join(["box_01", "box", *["1.0"] * (len(header.split(",")) - 2)])
    error = _error(_csv(tmp_path, [header, cells]))
    assert (error.row, error.column) == (1, column)
    assert f"the column {column!r} occurs twice" in error.message


def test_names_that_look_renamed_are_names(tmp_path):
    # "x.1" and "Unnamed: 3" are what pandas calls a repeat and an empty name; written, they are names.
    table = read_table(_csv(tmp_path, ["object,visual:width.1,visual:Unnamed: 3", "box_01,1.0,2.0"]))
    assert table.feature_names == ("width.1", "Unnamed: 3")


def test_a_model_file_given_as_a_table_is_said_to_be_json(tmp_path):
    # A model's lists of numbers are one line each: to pandas, rows of more cells than the header.
    path = tmp_path / "model.json"
    path.write_text('{\n "format": "coconcepts.model",\n "center": [0.1, 0.2, 0.3],\n "x": [1, 2]\n}\n')
    error = _error(path)
    assert (error.row, error.message) == (1, "is JSON (a model written by 'fit'?), not a CSV feature table")
