"""Inputs with no end, or nested without end (issue 23): refused before they are read.

A feature table read from ``/dev/zero`` or a named pipe would be read forever (or wait forever
for a writer); a YARP data line nested 100,000 ``(`` deep, or a ``meta.json`` nested 100,000
deep, would exhaust the stack. Each is one line, exit 1, nothing written.
"""

from __future__ import annotations

import os

import pytest

from coconcepts.data import table_io
from coconcepts.data.recordings import recording_id

NOT_REGULAR = "is not a regular file (a device, a pipe or a socket), which a feature table must be"


@pytest.mark.parametrize("command", ["fit", "evaluate", "split"])
def test_a_feature_table_that_is_a_device_is_refused_without_reading_it(tmp_path, h, tree, command):
    if not os.path.exists("/dev/zero"):
        pytest.skip("no /dev/zero here")
    snapshot = tree()
    args = {"fit": ("-o", tmp_path / "model.json"), "evaluate": (), "split": ("--learn", tmp_path / "l.csv")}
    line = h.error_line(h.invoke(command, "/dev/zero", *args[command], cwd=tmp_path))
    assert line == f"error: /dev/zero: {NOT_REGULAR}"
    snapshot.assert_unchanged()


def test_a_feature_table_that_is_a_named_pipe_is_refused_without_waiting_for_a_writer(tmp_path, h, tree):
    pipe = tmp_path / "learn.csv"
    os.mkfifo(pipe)
    snapshot = tree()
    line = h.error_line(h.invoke("fit", pipe, "-o", tmp_path / "model.json"))
    assert line.endswith(f"learn.csv: {NOT_REGULAR}")
    snapshot.assert_unchanged()


def test_a_feature_table_larger_than_the_bound_is_refused_before_reading(tmp_path, h, tree, learn_csv, monkeypatch):
    bound = learn_csv.stat().st_size - 1
    monkeypatch.setattr(table_io, "MAX_TABLE_BYTES", bound)
    snapshot = tree()
    line = h.error_line(h.invoke("fit", learn_csv, "-o", tmp_path / "model.json"))
    assert line.endswith(f"learn.csv: is larger than {bound:,} bytes, more than any feature table should be")
    snapshot.assert_unchanged()


def test_a_folder_given_as_a_feature_table_is_still_one_line(tmp_path, h, tree):
    (tmp_path / "folder.csv").mkdir()
    line = h.error_line(h.invoke("fit", tmp_path / "folder.csv", "-o", tmp_path / "model.json"))
    assert line.endswith("folder.csv: is a folder, not a file")


def test_a_yarp_line_nested_100000_deep_is_refused(tmp_path, h, tree):
    dump = h.write_yarp_dump(tmp_path / "dump")
    data = dump / "skin" / "data.log"
    lines = data.read_text().splitlines()
    packet, stamp = lines[5].split()[:2]
    lines[5] = f"{packet} {stamp} " + "(" * 100_000 + "1" + ")" * 100_000
    data.write_text("\n".join(lines) + "\n")
    mapping = h.write_json(tmp_path / "map.json", h.yarp_mapping([("box", 0.0, 1.5)]))
    snapshot = tree()
    line = h.error_line(h.invoke("import-yarp", dump, "--map", mapping, "-o", tmp_path / "out"))
    assert "skin/data.log, port /skin, 0.100 s: not a Bottle of numbers (nested deeper than 32 levels)" in line
    snapshot.assert_unchanged()


def test_a_yarp_bottle_nested_a_few_levels_is_read(tmp_path, h):
    dump = h.write_yarp_dump(tmp_path / "dump")
    data = dump / "skin" / "data.log"
    lines = data.read_text().splitlines()
    lines = [" ".join([*line.split()[:2], "((", *line.split()[2:], "))"]) for line in lines]
    data.write_text("\n".join(lines) + "\n")
    mapping = h.write_json(tmp_path / "map.json", h.yarp_mapping([("box", 0.0, 1.5)]))
    result = h.invoke("import-yarp", dump, "--map", mapping, "-o", tmp_path / "out")
    assert result.exit_code == 0, result.output


def test_a_recordings_folder_s_name_is_read_within_bounds(tmp_path, h):
    folder = tmp_path / "ball_01"
    folder.mkdir()
    (folder / "meta.json").write_text('{"object": "ball", "x": ' + "[" * 100_000 + "]" * 100_000 + "}")
    assert recording_id(folder) == "ball_01"
    (folder / "meta.json").write_text('{"object": "ball", "trial": 3}')
    assert recording_id(folder) == "ball/3"
