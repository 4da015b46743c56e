"""The 100 named features, batch extraction with damaged folders, and ``coconcepts extract``."""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from coconcepts.cli import app
from coconcepts.data.recordings import Recording, write_recording
from coconcepts.errors import RecordingError
from coconcepts.perception import (
    FEATURE_GROUPS,
    FEATURE_NAMES,
    MODALITIES,
    extract_features,
    features_from_recording,
)
from coconcepts.perception.cloud import cloud_features
from coconcepts.perception.sound import mfcc_ranges
from coconcepts.perception.touch import stream_statistics


def make_recording(object_id: str, seed: int, trial=None, **meta) -> Recording:
    """A small box-like object: three visible faces, a short noisy shake, two grasp streams."""
    rng = np.random.default_rng(seed)
    size = rng.uniform(0.04, 0.12, 3)
    u, v = (a.ravel() for a in np.meshgrid(np.linspace(0, 1, 12), np.linspace(0, 1, 12)))
    faces = [np.stack([0 * u, u, v], 1), np.stack([u, v, 0 * u + 1], 1), np.stack([u, 0 * u, v], 1)]
    cloud = np.concatenate(faces) * size + [0.4, 0.0, 0.0]
    time = np.linspace(0, 1, 30)
    return Recording(
        object_id=object_id,
        cloud=cloud,
        sound=0.2 * rng.standard_normal(4000),
        sample_rate=8000,
        tactile=pd.DataFrame({"time": time, "index": rng.uniform(0, 5, 30), "middle": time}),
        joints=pd.DataFrame({"time": time, "j3": rng.normal(20, 1, 30), "j4": -time}),
        trial=trial,
        sensor_origin=np.array([0.0, 0.0, 0.6]),
        **meta,
    )


@pytest.fixture(scope="module")
def batch(tmp_path_factory):
    """Three good objects (one in two trials), one NaN stream, one folder without meta.json."""
    root = tmp_path_factory.mktemp("recordings")
    poles = {"hard-soft": "hard", "round-edgy": "edgy"}
    write_recording(
        root / "a" / "ball_02", make_recording("ball_02", 1, noun="ball", split="test", poles={"hard-soft": "soft"})
    )
    write_recording(
        root / "a" / "box_01_t2", make_recording("box_01", 2, trial=2, noun="box", split="learn", poles=poles)
    )
    write_recording(
        root / "b" / "box_01_t1",
        make_recording("box_01", 3, trial=1, noun="box", split="learn", poles=poles),
        cloud_format="ply",
    )
    write_recording(root / "cup_03", make_recording("cup_03", 4, poles={"noisy-silent": None}))
    damaged = write_recording(root / "cup_04", make_recording("cup_04", 5))
    (damaged / "tactile.csv").write_text("time,index,middle\n0,1,1\n0.1,nan,1\n")
    orphan = write_recording(root / "cup_05", make_recording("cup_05", 6))
    (orphan / "meta.json").unlink()
    return root


def test_feature_names_and_groups():
    assert len(FEATURE_NAMES) == 100 == len(set(FEATURE_NAMES))
    assert [len(FEATURE_GROUPS[m]) for m in MODALITIES] == [63, 13, 12, 12]
    assert FEATURE_NAMES[:4] == ("visual:width", "visual:height", "visual:depth", "visual:normal_azimuth_00")
    assert FEATURE_NAMES[23] == "visual:normal_zenith_00" and FEATURE_NAMES[62] == "visual:shape_index_19"
    assert FEATURE_NAMES[63] == "audio:mfcc_00_range" and FEATURE_NAMES[75] == "audio:mfcc_12_range"
    assert FEATURE_NAMES[76:78] == ("haptic:index_range", "haptic:index_min")
    assert FEATURE_NAMES[82] == "haptic:middle_range" and FEATURE_NAMES[88] == "proprioceptive:joint_0_range"
    assert FEATURE_NAMES[-1] == "proprioceptive:joint_1_std"
    assert FEATURE_NAMES == tuple(name for m in MODALITIES for name in FEATURE_GROUPS[m])


def test_features_from_recording_puts_each_sense_in_its_place():
    recording = make_recording("box_09", 9)
    features = features_from_recording(recording)
    assert list(features.index) == list(FEATURE_NAMES) and features.dtype == float
    assert features.name == "box_09"
    assert np.array_equal(features.iloc[:63], cloud_features(recording.cloud, [0.0, 0.0, 0.6]))
    assert np.array_equal(features.iloc[63:76], mfcc_ranges(recording.sound, 8000))
    assert np.array_equal(features.iloc[76:82], stream_statistics(recording.tactile["index"]))
    assert np.array_equal(features.iloc[94:], stream_statistics(recording.joints["j4"]))


def test_features_from_recording_names_the_sense_that_fails():
    recording = make_recording("box_09", 9)
    short = dataclasses.replace(recording, sound=np.zeros(100))
    with pytest.raises(ValueError, match=r"^sound\.wav: "):
        features_from_recording(short)


def test_extract_reports_and_skips_damaged_folders(batch):
    progress = []
    result = extract_features(batch, on_progress=lambda done, total: progress.append((done, total)))
    assert progress == [(i, 6) for i in range(1, 7)]
    assert [(e.folder, e.file) for e in result.failures] == [
        (str(batch / "cup_04"), "tactile.csv"),
        (str(batch / "cup_05"), "meta.json"),
    ]
    assert all(isinstance(e, RecordingError) for e in result.failures)
    table = result.table.to_frame()
    assert table[["object", "trial"]].values.tolist() == [
        ["ball_02", ""],
        ["box_01", "1"],
        ["box_01", "2"],
        ["cup_03", ""],
    ]
    assert list(table.columns[:7]) == [
        "object",
        "trial",
        "noun",
        "split",
        "axis:hard-soft",
        "axis:noisy-silent",
        "axis:round-edgy",
    ]
    assert list(table.columns[7:]) == list(FEATURE_NAMES)
    assert table["axis:hard-soft"].tolist() == ["soft", "hard", "hard", None]
    assert table["noun"].tolist() == ["ball", "box", "box", None]
    assert table[list(FEATURE_NAMES)].dtypes.eq(float).all()
    assert np.isfinite(table[list(FEATURE_NAMES)].to_numpy()).all()


@pytest.mark.slow
@pytest.mark.xdist_group("loky_pool")  # one pool of two processes for every n_jobs=2 test (tests/conftest.py)
def test_extract_gives_the_same_table_whatever_the_jobs(batch):
    one, two = extract_features(batch, n_jobs=1), extract_features(batch, n_jobs=2)
    pd.testing.assert_frame_equal(one.table.to_frame(), two.table.to_frame(), check_exact=True)
    assert [str(e) for e in one.failures] == [str(e) for e in two.failures]


def test_extract_from_a_list_of_folders_and_duplicates(batch, tmp_path):
    copy = write_recording(tmp_path / "again", make_recording("cup_03", 7))
    result = extract_features([batch / "cup_03", copy])
    assert result.table.objects.tolist() == ["cup_03"] and "trial" not in result.table.info
    assert len(result.failures) == 1 and "already read from" in result.failures[0].message


def test_a_cloud_too_small_names_its_file(tmp_path):
    recording = make_recording("box_07", 7)
    small = dataclasses.replace(recording, cloud=recording.cloud[:4])
    write_recording(tmp_path / "box_07", small, cloud_format="ply")
    result = extract_features(tmp_path)
    assert len(result.table) == 0 and result.failures[0].file == "cloud.ply"


def test_extract_refuses_a_root_without_recordings(tmp_path):
    with pytest.raises(RecordingError, match="no recordings folder"):
        extract_features(tmp_path)


def test_cli_extract_writes_the_table_and_lists_failures(batch, tmp_path):
    output = tmp_path / "out" / "features.csv"
    result = CliRunner().invoke(app, ["extract", str(batch), "-o", str(output), "--jobs", "1", "--keep-going"])
    assert result.exit_code == 0, result.output
    assert "cup_04/tactile.csv" in result.stderr and "cup_05/meta.json" in result.stderr
    assert "wrote 4 rows" in result.stdout and "skipped 2 of 6 folders" in result.stdout
    # Without --keep-going the same table is written, and the skips make the exit status 1.
    again = CliRunner().invoke(app, ["extract", str(batch), "-o", str(output), "--jobs", "1"])
    assert again.exit_code == 1 and "2 of 6 recordings folders were damaged" in again.stderr
    written = pd.read_csv(output, keep_default_na=False, dtype={"trial": str})
    expected = extract_features(batch).table.to_frame()
    assert list(written.columns) == list(expected.columns)
    assert written["trial"].tolist() == ["", "1", "2", ""]
    assert written["axis:noisy-silent"].tolist() == ["", "", "", ""]
    np.testing.assert_allclose(
        written[list(FEATURE_NAMES)].to_numpy(dtype=float), expected[list(FEATURE_NAMES)].to_numpy(), rtol=0, atol=0
    )  # every digit: the one writer keeps them all


def test_cli_extract_fails_when_nothing_is_readable(tmp_path):
    folder = write_recording(tmp_path / "in" / "box_01", make_recording("box_01", 1))
    (folder / "sound.wav").unlink()
    output = tmp_path / "features.csv"
    result = CliRunner().invoke(app, ["extract", str(tmp_path / "in"), "-o", str(output)])
    assert result.exit_code == 1
    assert "box_01/sound.wav: missing" in result.stderr and "could be read" in result.stderr
    assert not output.exists()
    result = CliRunner().invoke(app, ["extract", str(tmp_path / "nowhere"), "-o", str(output)])
    assert result.exit_code == 1 and "not a folder" in result.stderr
