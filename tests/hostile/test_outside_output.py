"""Nothing is written outside the output folder, no episode is lost, and -o keeps links and pipes."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest


@pytest.fixture
def dump(tmp_path, h):
    return h.write_yarp_dump(tmp_path / "dump")


@pytest.mark.parametrize(
    ("object_id", "folder"), [("..", "__"), (".", "_"), (".hidden", "_hidden"), ("a/../../b", "a_.._.._b")]
)
def test_import_yarp_keeps_dotted_ids_inside_the_output(tmp_path, h, tree, dump, object_id, folder):
    mapping = h.write_json(tmp_path / "map.json", h.yarp_mapping([(object_id, 0.0, 1.5), ("box", 1.5, 3.0)]))
    out = tmp_path / "parent" / "out"
    parent_meta = h.earlier(tmp_path / "parent" / "meta.json")
    snapshot = tree()
    result = h.invoke("import-yarp", dump, "--map", mapping, "-o", out)
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in out.iterdir()) == sorted([folder, "box"])
    assert h.meta(out / folder)["object"] == object_id
    snapshot.assert_unchanged(inside="parent/out")
    assert parent_meta.read_text() == h.EARLIER


@pytest.mark.parametrize(
    ("first", "second", "shared"),
    [("a/b", "a_b", "a_b"), ("Box", "box", "Box"), ("box_trial1", "box", "box_trial1")],
)
def test_import_yarp_refuses_two_episodes_for_one_folder(tmp_path, h, tree, dump, first, second, shared):
    episodes = [(first, 0.0, 1.0), (second, 1.0, 2.0)]
    if first == "box_trial1":  # "box" twice is numbered box_trial1 and box_trial2
        episodes.append(("box", 2.0, 3.0))
    mapping = h.write_json(tmp_path / "map.json", h.yarp_mapping(episodes))
    out = tmp_path / "out"
    h.earlier(out / shared / "meta.json")
    snapshot = tree()
    line = h.error_line(h.invoke("import-yarp", dump, "--map", mapping, "-o", out))
    assert f"the episodes of {first!r}" in line and f"{second!r}" in line
    assert f"would both be written to the folder {shared!r}" in line
    snapshot.assert_unchanged()


def test_import_ros_keeps_dotted_ids_inside_and_refuses_a_shared_folder(tmp_path, h, tree):
    pytest.importorskip("rosbags")
    bag = h.write_ros_bag(tmp_path / "log.bag")
    out = tmp_path / "parent" / "out"
    parent_meta = h.earlier(tmp_path / "parent" / "meta.json")
    mapping = h.write_json(tmp_path / "map.json", h.ros_mapping([("..", 0.0, 1.5), ("a/b", 1.5, 3.0)]))
    snapshot = tree()
    result = h.invoke("import-ros", bag, "--map", mapping, "-o", out)
    assert result.exit_code == 0, result.output
    assert sorted(p.name for p in out.iterdir()) == ["__", "a_b"]
    snapshot.assert_unchanged(inside="parent/out")
    assert parent_meta.read_text() == h.EARLIER
    clash = h.write_json(tmp_path / "clash.json", h.ros_mapping([("a_b", 0.0, 1.5), ("a/b", 1.5, 3.0)]))
    snapshot = tree()
    line = h.error_line(h.invoke("import-ros", bag, "--map", clash, "-o", out))
    assert "the episodes of 'a_b' and 'a/b' would both be written to the folder 'a_b'" in line
    snapshot.assert_unchanged()


def test_yarp_depth_file_names_outside_the_dump_are_refused(tmp_path, h, tree):
    dump = h.write_yarp_dump(tmp_path / "dump", depth=True)
    secret = tmp_path / "secret.float"
    secret.write_bytes(np.array([2, 2], "<u8").tobytes() + np.full(4, 0.5, "<f4").tobytes())
    data = dump / "cam" / "data.log"
    data.write_text(data.read_text().replace("00000000.float", "../../secret.float"))
    intrinsics = {"fx": 1, "fy": 1, "cx": 1, "cy": 1}
    mapping = h.yarp_mapping([("box", 0.0, 1.5)], cloud={"port": "/cam", "intrinsics": intrinsics})
    mapping = h.write_json(tmp_path / "map.json", mapping)
    snapshot = tree()
    line = h.error_line(h.invoke("import-yarp", dump, "--map", mapping, "-o", tmp_path / "out"))
    assert "port /cam" in line
    assert "the depth file '../../secret.float' is not a file name of the port's dump folder" in line
    snapshot.assert_unchanged()


def test_output_through_a_symlink_replaces_its_target_and_keeps_the_link(tmp_path, h, learn_csv):
    target = h.earlier(tmp_path / "models" / "real.json")
    link = tmp_path / "model.json"
    link.symlink_to(target)
    result = h.invoke("fit", learn_csv, "-o", link)
    assert result.exit_code == 0, result.output
    assert link.is_symlink() and link.resolve() == target.resolve()
    assert '"format": "coconcepts.model"' in target.read_text()
    assert sorted(p.name for p in target.parent.iterdir()) == ["real.json"]  # no temporary left


def test_output_into_a_named_pipe_writes_into_it(tmp_path, h, learn_csv, model_json):
    pipe = tmp_path / "predictions.csv"
    os.mkfifo(pipe)
    received = []
    reader = threading.Thread(target=lambda: received.append(pipe.read_text()))
    reader.start()
    result = h.invoke("predict", model_json, learn_csv, "-o", pipe)
    reader.join(timeout=60)
    assert result.exit_code == 0, result.output
    assert stat.S_ISFIFO(pipe.stat().st_mode)
    assert received and received[0].startswith("object,noun,noun_confidence")


@pytest.mark.skipif(os.geteuid() != 0, reason="making a device node needs root")
def test_output_onto_a_character_device_writes_into_it(tmp_path, h, learn_csv):
    device = tmp_path / "null"
    os.mknod(device, 0o666 | stat.S_IFCHR, os.makedev(1, 3))  # a /dev/null of our own
    result = h.invoke("fit", learn_csv, "-o", device)
    assert result.exit_code == 0, result.output
    assert stat.S_ISCHR(device.stat().st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["learn.csv", "null"]


@pytest.mark.slow
def test_output_to_dev_stdout_through_the_installed_command(tmp_path, fitted):
    table, model = fitted
    script = Path(sys.executable).with_name("coconcepts")
    program = [str(script)] if script.exists() else [sys.executable, "-m", "coconcepts"]
    command = [*program, "predict", str(model), str(table), "-o", "/dev/stdout"]
    done = subprocess.run(command, capture_output=True, text=True, timeout=300, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("object,noun,noun_confidence")
    assert "Traceback" not in done.stderr
