"""Interrupted runs leave the earlier run as it was: never new files beside old ones."""

from __future__ import annotations

import pytest

from coconcepts.data.atomic import atomic_folder


def earlier_run(h, folder):
    """What an earlier ``reproduce`` left: a report, a model, results and recordings."""
    for name in ("report.md", "model.json", "results.json", "features.csv", "recordings/learn/box_01/meta.json"):
        h.earlier(folder / name)
    return folder


def test_an_interrupted_reproduce_leaves_the_earlier_run(tmp_path, h, tree, monkeypatch):
    from coconcepts.experiments import pipeline

    out = earlier_run(h, tmp_path / "report")

    def interrupted(recordings, **kwargs):
        (recordings / "learn" / "box_01").mkdir(parents=True)
        (recordings / "learn" / "box_01" / "meta.json").write_text("new")
        raise KeyboardInterrupt  # Ctrl-C while the world is being simulated

    monkeypatch.setattr(pipeline, "simulated_table", interrupted)
    snapshot = tree()
    with pytest.raises(KeyboardInterrupt):
        pipeline.reproduce(out, seed=0)
    snapshot.assert_unchanged()  # the earlier run, and no temporary folder beside it


def test_an_interrupted_simulate_leaves_the_earlier_world(tmp_path, h, tree, monkeypatch):
    from coconcepts.world import simulate

    out = tmp_path / "world"
    h.earlier(out / "learn" / "box_01" / "meta.json")
    h.earlier(out / "notes.txt")
    real, written = simulate._simulate_and_write, []

    def interrupted(*args):
        if len(written) == 3:
            raise KeyboardInterrupt
        written.append(real(*args))
        return written[-1]

    monkeypatch.setattr(simulate, "_simulate_and_write", interrupted)
    snapshot = tree()
    result = h.invoke("simulate", out, "--jobs", "1")
    assert result.exit_code == 130 and "Traceback" not in result.output  # 128 + SIGINT
    snapshot.assert_unchanged()


@pytest.mark.slow  # seconds: processes of their own
def test_a_finished_simulate_replaces_the_objects_and_keeps_other_content(tmp_path, h):
    out = tmp_path / "world"
    h.earlier(out / "learn" / "box_01" / "meta.json")
    h.earlier(out / "learn" / "my_own_object" / "meta.json")
    h.earlier(out / "notes.txt")
    result = h.invoke("simulate", out, "--jobs", "1")
    assert result.exit_code == 0, result.output
    assert h.meta(out / "learn" / "box_01")["object"] == "box_01"
    assert (out / "learn" / "my_own_object" / "meta.json").read_text() == h.EARLIER
    assert (out / "notes.txt").read_text() == h.EARLIER
    assert sorted(p.name for p in tmp_path.iterdir()) == ["world"]  # no temporary folder left
    assert len(list((out / "test").iterdir())) == 20


def test_an_interrupted_demo_leaves_the_earlier_demo(tmp_path, h, tree, monkeypatch):
    from coconcepts.experiments import demo

    out = tmp_path / "demo"
    h.earlier(out / "model.json")
    h.earlier(out / "summary.md")
    real = demo.write_predictions

    def interrupted(frame, path):
        real(frame, path)
        raise KeyboardInterrupt

    monkeypatch.setattr(demo, "write_predictions", interrupted)
    snapshot = tree()
    result = h.invoke("demo", "--out", out)
    assert result.exit_code == 130 and "Traceback" not in result.output
    snapshot.assert_unchanged()


def test_a_failure_while_moving_into_place_puts_the_earlier_run_back(tmp_path, h, tree, monkeypatch):
    import os

    out = earlier_run(h, tmp_path / "report")
    snapshot = tree()
    real, moves = os.rename, []

    def failing(source, target):
        moves.append(target)
        if len(moves) == 5:  # halfway through the run's files
            raise OSError(28, "No space left on device", str(target))
        real(source, target)

    with pytest.raises(OSError), atomic_folder(out) as work:
        for name in ("report.md", "model.json", "results.json", "features.csv"):
            (work / name).write_text("new")
        monkeypatch.setattr(os, "rename", failing)
    monkeypatch.undo()
    snapshot.assert_unchanged()
