"""A toy model, its table, one recording with a point cloud, and the page served on loopback."""

from __future__ import annotations

import socket
import threading
import time

import numpy as np
import pandas as pd
import pytest

from coconcepts.data.paper import table_i_labels
from coconcepts.data.recordings import Recording, write_recording
from coconcepts.data.synthetic import make_feature_table
from coconcepts.data.table_io import read_table, write_table
from coconcepts.game import Classroom, Shelf
from coconcepts.web import create_app
from coconcepts.web.server import bind, make_server


@pytest.fixture()
def files(tmp_path, paper_table, recommended_model):
    """model.json (20 objects with Table I's labels), objects.csv (20 others), a recording of box_01."""
    learn = paper_table
    recommended_model.save(tmp_path / "model.json")  # the session's model, fitted once (tests/conftest.py)
    write_table(make_feature_table(table_i_labels(), seed=5), tmp_path / "objects.csv")
    rng = np.random.default_rng(0)
    corner = rng.uniform(0, 1, (600, 3)) * [0.1, 0.06, 0.05] + [0.3, 0.0, 0.0]
    time_axis = np.linspace(0, 1, 20)
    streams = pd.DataFrame({"time": time_axis, "a": np.sin(time_axis), "b": np.cos(time_axis)})
    write_recording(tmp_path / "recordings" / "box_01",
                    Recording("box_01", corner, np.zeros(8000), 8000, streams, streams.copy(), noun="box"))
    return {"model": tmp_path / "model.json", "table": tmp_path / "objects.csv", "recordings": tmp_path / "recordings",
            "lessons": tmp_path / "model.lessons.sqlite", "learn": learn}


def make_app(files, **options):
    from coconcepts.concepts.colearner import load_model

    model = load_model(files["model"])
    table = read_table(files["table"])
    shelf = Shelf(model, table=table, recordings=files["recordings"])
    classroom = Classroom(model, lessons=files["lessons"], save=files["model"])
    return create_app(classroom, shelf, **options), classroom


def lessons_in(files):
    """The lessons in force of the page's database, as the feature table 'coconcepts lessons MODEL export' writes."""
    from coconcepts.concepts.colearner import load_model
    from coconcepts.game.disagreement import resolve
    from coconcepts.game.lessons import lessons_table
    from coconcepts.game.lessons_db import LessonsDB

    model = load_model(files["model"])
    kept = LessonsDB(files["lessons"], model.feature_names_in_, model.modalities_).lessons(in_force=True)
    return lessons_table(resolve([k.lesson for k in kept]), model.feature_names_in_, model.modalities_,
                         [k.id for k in kept])


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as probe:
        probe.bind(("127.0.0.1", 0))
        return probe.getsockname()[1]


def serve_in_thread(app, *, head_timeout: float = 10.0, host: str = "127.0.0.1"):
    """``coconcepts serve``'s own server (bound socket, timeouts) in a thread; returns (server, thread, port)."""
    sock = bind(host, 0)
    port = sock.getsockname()[1]
    server = make_server(app, head_timeout=head_timeout)
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    deadline = time.monotonic() + 30
    while not server.started:
        if time.monotonic() > deadline:
            raise RuntimeError("the test server did not start")
        time.sleep(0.05)
    return server, thread, port


@pytest.fixture()
def live(files):
    """The page served by uvicorn on 127.0.0.1 in a thread; yields (base url, classroom, files)."""
    app, classroom = make_app(files)
    server, thread, port = serve_in_thread(app)
    yield f"http://127.0.0.1:{port}", classroom, files
    server.should_exit = True
    thread.join(timeout=15)
