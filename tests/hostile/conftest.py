"""Hostile and mistaken input (issue 13): small generated fixtures and the checks every case makes.

Each test runs one command the way a user would (through the Typer app, in-process, which is
what the installed ``coconcepts`` script calls) and asserts four things: the exit status; one
line ``error: ...`` saying what and where, and no traceback; that nothing was written outside
the output folder; and that no earlier output was damaged. The fixtures are made here, a few
kilobytes each; no real data.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from coconcepts.cli import app
from coconcepts.data.recordings import Recording, write_recording
from coconcepts.data.synthetic import make_feature_table
from coconcepts.data.table_io import write_table

#: What an earlier run left in an output's place; it must survive every failed command.
EARLIER = "an earlier output that must survive\n"


def invoke(*args, cwd: Path | None = None, input: str | None = None):
    """Run ``coconcepts ARGS`` in-process; the result has ``exit_code``, ``stdout``, ``stderr``."""
    import os

    old = os.getcwd()
    if cwd is not None:
        os.chdir(cwd)
    try:
        return CliRunner().invoke(app, [str(a) for a in args], input=input, terminal_width=200)
    finally:
        os.chdir(old)


def error_line(result, status: int = 1) -> str:
    """The one ``error:`` line of a failed command, after checking its status and that no
    traceback or unexpected exception came with it."""
    assert result.exit_code == status, (result.exit_code, result.output)
    assert result.exception is None or isinstance(result.exception, SystemExit), repr(result.exception)
    assert "Traceback" not in result.output
    errors = [line for line in result.stderr.splitlines() if line.startswith("error:")]
    assert len(errors) == 1, result.stderr
    # One line: nothing of the message spills onto further lines.
    after = result.stderr.split(errors[0], 1)[1].strip()
    assert after == "", result.stderr
    return errors[0]


class Tree:
    """A snapshot of every file under a folder (content hashes), to tell what a command changed."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.before = self._state()

    def _state(self) -> dict[str, str]:
        state = {}
        for path in sorted(self.root.rglob("*")):
            key = str(path.relative_to(self.root))
            if path.is_symlink():
                state[key] = "link:" + str(path.readlink())
            elif path.is_file():
                state[key] = hashlib.sha256(path.read_bytes()).hexdigest()
            elif path.is_dir():
                state[key] = "dir"
            else:
                state[key] = "special"
        return state

    def changed(self, *, inside: str | None = None) -> list[str]:
        """Paths added, removed or changed, leaving out those under ``inside`` (the output)."""
        after = self._state()
        keys = set(self.before) | set(after)
        changed = sorted(k for k in keys if self.before.get(k) != after.get(k))
        if inside is not None:
            changed = [k for k in changed if k != inside and not k.startswith(inside.rstrip("/") + "/")]
        return changed

    def assert_unchanged(self, *, inside: str | None = None) -> None:
        assert self.changed(inside=inside) == []


@pytest.fixture
def tree(tmp_path):
    """``tree()`` snapshots ``tmp_path`` now (call it once the fixtures are in place)."""
    return lambda: Tree(tmp_path)


LABELS = pd.DataFrame(
    {
        "noun": ["box", "box", "ball", "ball", "cup", "cup"],
        "hard-soft": ["hard", "soft", "hard", "soft", "hard", "soft"],
    },
    index=["box_1", "box_2", "ball_1", "ball_2", "cup_1", "cup_2"],
)


def labels_table(labels: pd.DataFrame, seed: int = 0):
    return make_feature_table(labels, seed=seed)


def write_labels(path: Path, labels: pd.DataFrame = LABELS, seed: int = 0) -> Path:
    write_table(labels_table(labels, seed), path)
    return path


@pytest.fixture(scope="session")
def fitted(tmp_path_factory):
    """A learning table (six objects, three nouns, one axis) and the model fitted on it."""
    folder = tmp_path_factory.mktemp("fitted")
    table = write_labels(folder / "learn.csv")
    model = folder / "model.json"
    result = invoke("fit", table, "-o", model, "--setting", "paper")  # the cases edit the paper's model file
    assert result.exit_code == 0, result.output
    return table, model


@pytest.fixture
def learn_csv(tmp_path, fitted) -> Path:
    """A copy of the learning table in the test's own folder."""
    path = tmp_path / "learn.csv"
    path.write_bytes(fitted[0].read_bytes())
    return path


@pytest.fixture
def model_json(tmp_path, fitted) -> Path:
    path = tmp_path / "model.json"
    path.write_bytes(fitted[1].read_bytes())
    return path


def make_recording(object_id: str, seed: int = 0, **meta) -> Recording:
    """A small box-like object: three visible faces, a short noisy shake, two grasp streams."""
    rng = np.random.default_rng(seed)
    size = rng.uniform(0.04, 0.12, 3)
    u, v = (a.ravel() for a in np.meshgrid(np.linspace(0, 1, 10), np.linspace(0, 1, 10)))
    faces = [np.stack([0 * u, u, v], 1), np.stack([u, v, 0 * u + 1], 1), np.stack([u, 0 * u, v], 1)]
    time = np.linspace(0, 1, 20)
    return Recording(
        object_id=object_id,
        cloud=np.concatenate(faces) * size + [0.4, 0.0, 0.0],
        sound=0.2 * rng.standard_normal(3000),
        sample_rate=8000,
        tactile=pd.DataFrame({"time": time, "index": rng.uniform(0, 5, 20), "middle": time}),
        joints=pd.DataFrame({"time": time, "j3": rng.normal(20, 1, 20), "j4": -time}),
        sensor_origin=np.array([0.0, 0.0, 0.6]),
        **meta,
    )


@pytest.fixture
def recordings(tmp_path) -> Path:
    """Three good recordings folders under ``tmp_path/rec``; a test damages one of them."""
    root = tmp_path / "rec"
    for k, (name, noun) in enumerate((("box_01", "box"), ("ball_01", "ball"), ("cup_01", "cup"))):
        write_recording(root / name, make_recording(name, k, noun=noun, poles={"hard-soft": "hard"}))
    return root


def earlier(path: Path) -> Path:
    """Put an earlier output at ``path``."""
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(EARLIER)
    return path


def meta(folder: Path) -> dict:
    return json.loads((folder / "meta.json").read_text())



#: The first stamp of the generated robot logs (seconds since 1970).
T0 = 1_700_000_000.0


def yarp_mapping(episodes, **extra) -> dict:
    """A mapping of the dump :func:`write_yarp_dump` writes, cut into ``episodes``."""
    return {
        "cloud": {"port": "/cam"},
        "audio": {"port": "/mic", "encoding": "f32le"},
        "tactile": {"port": "/skin", "indices": ["0", "1"]},
        "joints": {"port": "/arm"},
        "sample_rate": 8000,
        "episodes": [{"object": o, "start": s, "end": e} for o, s, e in episodes],
        **extra,
    }


def _port(root: Path, name: str, lines: list[str], kind: str = "Bottle") -> Path:
    folder = root / name
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "info.log").write_text(f"Type: {kind};\nStamp: tx;\n")
    (folder / "data.log").write_text("\n".join(lines) + "\n")
    return folder


def write_yarp_dump(root: Path, *, skin_stamps: list[str] | None = None, depth: bool = False) -> Path:
    """Four seconds of a small iCub-like dump: skin and arm at 50 Hz, sound, a cloud a second.

    ``skin_stamps`` replaces the skin port's time stamps (as text); with ``depth`` the cloud
    port is a ``Depth`` dump whose files the test writes itself (``cam/0000000<k>.float``).
    """
    rng = np.random.default_rng(0)
    stamps = skin_stamps or [f"{T0 + 0.02 * k:.6f}" for k in range(200)]
    _port(root, "skin", [f"{k} {t} {1 + k % 7} {2 + k % 5} 3" for k, t in enumerate(stamps)])
    _port(root, "arm", [f"{k} {T0 + 0.02 * k:.6f} {k % 11} {k % 13}" for k in range(200)])
    _port(root, "mic", [f"{k} {T0 + 0.1 * k:.6f} " + " ".join(f"{v:.4f}" for v in rng.uniform(-0.5, 0.5, 800))
                        for k in range(40)])
    if depth:
        _port(root, "cam", [f"{k} {T0 + 0.2 + k:.6f} {k:08d}.float [mflt]" for k in range(4)], kind="Depth")
    else:
        cloud = lambda k: " ".join(f"{v:.5f}" for v in (rng.uniform(0.3, 0.5, (120, 3)).ravel()))  # noqa: E731
        _port(root, "cam", [f"{k} {T0 + 0.2 + k:.6f} {cloud(k)}" for k in range(4)])
    return root


def write_ros_bag(path: Path) -> Path:
    """Four seconds of a small ROS 1 bag: /points, /audio (float samples), /taxels, /joints."""
    from rosbags.rosbag1 import Writer
    from rosbags.typesys import Stores, get_typestore

    store = get_typestore(Stores.ROS1_NOETIC)
    types = store.types
    rng = np.random.default_rng(0)
    layout = types["std_msgs/msg/MultiArrayLayout"](dim=[], data_offset=0)
    Field = types["sensor_msgs/msg/PointField"]
    fields = [Field(name=n, offset=o, datatype=7, count=1) for n, o in (("x", 0), ("y", 4), ("z", 8))]
    t0 = int(T0) * 10**9
    messages = []
    for k in range(200):
        t = t0 + k * 20_000_000
        for topic in ("/taxels", "/joints"):
            data = np.array([k % 7, k % 5], dtype=float)
            messages.append((topic, "std_msgs/msg/Float64MultiArray", t,
                             types["std_msgs/msg/Float64MultiArray"](layout=layout, data=data)))
    for k in range(40):
        samples = (rng.uniform(-0.5, 0.5, 800)).astype(np.float32)
        messages.append(("/audio", "std_msgs/msg/Float32MultiArray", t0 + k * 100_000_000,
                         types["std_msgs/msg/Float32MultiArray"](layout=layout, data=samples)))
    for k in range(4):
        t = t0 + 200_000_000 + k * 10**9
        points = rng.uniform(0.3, 0.5, (120, 3)).astype("<f4")
        header = types["std_msgs/msg/Header"](
            seq=k, stamp=types["builtin_interfaces/msg/Time"](sec=t // 10**9, nanosec=t % 10**9), frame_id="cam")
        messages.append(("/points", "sensor_msgs/msg/PointCloud2", t, types["sensor_msgs/msg/PointCloud2"](
            header=header, height=1, width=120, fields=fields, is_bigendian=False, point_step=12,
            row_step=1440, data=points.view(np.uint8).ravel(), is_dense=True)))
    with Writer(path) as writer:
        connections = {}
        for topic, msgtype, t, message in sorted(messages, key=lambda m: m[2]):
            if topic not in connections:
                connections[topic] = writer.add_connection(topic, msgtype, typestore=store)
            writer.write(connections[topic], t, store.serialize_ros1(message, msgtype))
    return path


def ros_mapping(episodes) -> dict:
    return {
        "cloud": {"topic": "/points"},
        "audio": {"topic": "/audio"},
        "tactile": {"topic": "/taxels"},
        "joints": {"topic": "/joints"},
        "sample_rate": 8000,
        "episodes": [{"object": o, "start": s, "end": e} for o, s, e in episodes],
    }


def write_json(path: Path, data) -> Path:
    path.write_text(json.dumps(data))
    return path


class Helpers:
    """The helpers above, handed to the tests as the fixture ``h`` (test modules import no conftest)."""

    EARLIER = EARLIER
    LABELS = LABELS
    invoke = staticmethod(invoke)
    error_line = staticmethod(error_line)
    earlier = staticmethod(earlier)
    write_labels = staticmethod(write_labels)
    labels_table = staticmethod(labels_table)
    make_recording = staticmethod(make_recording)
    meta = staticmethod(meta)
    T0 = T0
    yarp_mapping = staticmethod(yarp_mapping)
    write_yarp_dump = staticmethod(write_yarp_dump)
    write_ros_bag = staticmethod(write_ros_bag)
    ros_mapping = staticmethod(ros_mapping)
    write_json = staticmethod(write_json)


@pytest.fixture
def h() -> type[Helpers]:
    return Helpers
