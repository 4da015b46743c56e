"""CY101 into the feature table: a hand-made fixture shaped like it, then the real files."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from typer.testing import CliRunner

from coconcepts.cli import app
from coconcepts.data.cy101 import CY101_AXES, PAPER_MODALITIES, load_cy101
from coconcepts.data.table_io import read_table, write_table
from coconcepts.errors import DataError

pytestmark = pytest.mark.slow  # its fixtures read the real CY101 (seconds)

CY101 = Path(__file__).resolve().parents[3] / "shared" / "data" / "cy101"

BLOCKS = """context,behavior,modality,n_dims,description,first_column,last_column
look_color,look,color,2,colour,look__color__0,look__color__1
lift_slow_haptics,lift_slow,haptics,1,efforts,lift_slow__haptics__0,lift_slow__haptics__0
"""

# Hardness: a1 soft, a2 both poles (unknown), b1 hard, b2 absent (unknown).
# Weight: every object known, two per pole.
PROPERTIES = """object,property,values,n_mentions
a1,Hardness,soft;squishy,3
a2,Hardness,hard;soft,2
b1,Hardness,hard,1
a1,Weight,light,1
a2,Weight,light,1
b1,Weight,heavy,2
b2,Weight,heavy,1
b2,Size,wide,1
"""


def make_cy101(folder: Path) -> Path:
    """Four objects (two apples, two boxes), three trials each; b1's trial 2 lacks a colour."""
    rows = []
    for k, (obj, category) in enumerate([("a1", "apple"), ("a2", "apple"), ("b1", "box"), ("b2", "box")]):
        for trial in (1, 2, 3):
            rows.append(
                {
                    "object": obj,
                    "trial": trial,
                    "category": category,
                    "weight": 1.0 + k,
                    "height": 2.0,
                    "imputed_contexts": "look_color" if (obj, trial) == ("a1", 3) else "",
                    "look__color__0": 10.0 * k + trial,
                    "look__color__1": np.nan if (obj, trial) == ("b1", 2) else float(trial * trial),
                    "lift_slow__haptics__0": -float(k),
                    # A 0 word label means "nobody said it": it must not make b2 soft.
                    "adj_hard": 0,
                    "adj_soft": 0,
                    "noun_box": int(category == "box"),
                }
            )
    folder.mkdir(parents=True, exist_ok=True)
    pd.DataFrame(rows).to_csv(folder / "cy101_trials.csv", index=False)
    (folder / "cy101_feature_blocks.csv").write_text(BLOCKS)
    (folder / "cy101_mosaic_properties_partial.csv").write_text(PROPERTIES)
    return folder


@pytest.fixture
def fake(tmp_path: Path) -> Path:
    return make_cy101(tmp_path / "cy101")


def test_per_object_rows_features_and_means(fake):
    table = load_cy101(fake, min_per_pole=1)
    assert table.objects.tolist() == ["a1", "a2", "b1", "b2"]
    assert table.nouns.tolist() == ["apple", "apple", "box", "box"]
    assert table.feature_names == ("look__color__0", "look__color__1", "lift_slow__haptics__0")
    assert table.modalities == ("color", "color", "haptics")
    # Hand-worked: look__color__0 of a2 (k = 1) is the mean of 11, 12, 13.
    assert table.features.loc["a2", "look__color__0"] == pytest.approx(12.0)
    # b1's missing trial 2 is skipped: the mean of trials 1 and 3 (1 and 9), not of three.
    assert table.features.loc["b1", "look__color__1"] == pytest.approx(5.0)
    assert table.features.loc["a1", "look__color__1"] == pytest.approx((1 + 4 + 9) / 3)
    assert table.info["meta:imputed"].tolist() == ["", "", "look__color__1", ""]
    assert table.info.loc["a1", "meta:imputed_contexts"] == "trial 3: look_color"
    assert "trial" not in table.info


def test_unknown_poles_stay_unknown(fake):
    poles = load_cy101(fake, min_per_pole=1).poles
    assert list(poles.columns) == ["hard-soft", "heavy-light"]
    assert poles["hard-soft"].tolist() == ["soft", None, "hard", None]
    assert poles["heavy-light"].tolist() == ["light", "light", "heavy", "heavy"]


def test_min_per_pole_keeps_only_real_contrasts(fake):
    assert list(load_cy101(fake, min_per_pole=2).poles.columns) == ["heavy-light"]
    with pytest.raises(DataError, match="hard-soft"):
        load_cy101(fake, axes=["hard-soft"], min_per_pole=2)
    with pytest.raises(DataError, match="unknown CY101 axis"):
        load_cy101(fake, axes=["wet-dry"])


def test_per_trial_rows_impute_from_the_other_trials(fake):
    table = load_cy101(fake, per="trial", min_per_pole=1)
    assert len(table) == 12
    assert table.info["trial"].tolist() == ["1", "2", "3"] * 4
    assert table.features.index[0] == "a1/1"
    assert table.features.loc["b1/2", "look__color__1"] == pytest.approx(5.0)
    assert table.info.loc["b1/2", "meta:imputed"] == "look__color__1"
    assert (table.info["meta:imputed"] != "").sum() == 1
    assert table.poles.loc["a1/2", "hard-soft"] == "soft"
    # Averaging the trials gives the per-object table.
    means = table.features.groupby(table.objects.to_numpy()).mean()
    np.testing.assert_allclose(means.to_numpy(), load_cy101(fake, min_per_pole=1).features.to_numpy())


def test_paper_modalities_and_round_trip(fake, tmp_path):
    table = load_cy101(fake, per="trial", min_per_pole=1, modality_map=PAPER_MODALITIES)
    assert table.modalities == ("visual", "visual", "proprioceptive")
    write_table(table, tmp_path / "out.csv")
    again = read_table(tmp_path / "out.csv")
    assert again.feature_names == table.feature_names and again.modalities == table.modalities
    np.testing.assert_array_equal(again.features.to_numpy(), table.features.to_numpy())
    assert again.poles.equals(table.poles)
    again.check_learnable()


def test_damaged_files_are_data_errors(fake):
    blocks = (fake / "cy101_feature_blocks.csv").read_text().replace("look__color__1\n", "look__color__2\n")
    (fake / "cy101_feature_blocks.csv").write_text(blocks)
    with pytest.raises(DataError, match="block"):
        load_cy101(fake)
    make_cy101(fake)
    trials = pd.read_csv(fake / "cy101_trials.csv")
    trials["tap__audio__0"] = 1.0
    trials.to_csv(fake / "cy101_trials.csv", index=False)
    with pytest.raises(DataError, match="no block lists"):
        load_cy101(fake)
    with pytest.raises(DataError, match="per must be"):
        load_cy101(fake, per="row")


def test_convert_command(fake, tmp_path):
    out = tmp_path / "objects.csv"
    result = CliRunner().invoke(
        app, ["convert-cy101", str(fake), "-o", str(out), "--per", "trial", "--min-per-pole", "1"]
    )
    assert result.exit_code == 0, result.output
    table = read_table(out)
    assert len(table) == 12 and list(table.poles.columns) == ["hard-soft", "heavy-light"]
    bad = CliRunner().invoke(app, ["convert-cy101", str(fake), "-o", str(tmp_path / "x.csv"), "--per", "row"])
    assert bad.exit_code == 1 and not (tmp_path / "x.csv").exists()


# -- the real data set ---------------------------------------------------------------------

needs_cy101 = pytest.mark.skipif(
    not (CY101 / "cy101_trials.csv").exists(), reason=f"CY101 is not at {CY101} (see docs/cy101.md)"
)

#: Objects per pole, counted by hand from cy101_mosaic_properties_partial.csv (docs/cy101.md).
POLE_COUNTS = {
    "hard-soft": {"hard": 26, "soft": 17},
    "heavy-light": {"heavy": 25, "light": 21},
    "rigid-deformable": {"rigid": 25, "deformable": 23},
    "tall-short": {"tall": 20, "short": 21},
    "big-small": {"big": 17, "small": 21},
    "full-empty": {"full": 21, "empty": 28},
    "open-closed": {"open": 21, "closed": 29},
    "transparent-opaque": {"transparent": 9, "opaque": 9},
}


@pytest.fixture(scope="module")
def objects():
    if not (CY101 / "cy101_trials.csv").exists():
        pytest.skip(f"CY101 is not at {CY101}")
    return load_cy101(CY101)


@pytest.fixture(scope="module")
def trials():
    if not (CY101 / "cy101_trials.csv").exists():
        pytest.skip(f"CY101 is not at {CY101}")
    return load_cy101(CY101, per="trial")


@needs_cy101
def test_cy101_objects_and_nouns(objects):
    assert len(objects) == 100 and objects.objects.is_unique
    assert objects.nouns.value_counts().tolist() == [5] * 20
    assert len(objects.feature_names) == 4318
    assert set(objects.modalities) == {"surf", "color", "flow", "audio", "vibro", "haptics", "fingers"}
    assert objects.feature_names[0] == "look__surf__0"


@needs_cy101
def test_cy101_axes_and_pole_counts(objects):
    assert list(objects.poles.columns) == [axis.name for axis in CY101_AXES]
    for name, expected in POLE_COUNTS.items():
        assert objects.poles[name].value_counts().to_dict() == expected, name
    # Objects the property table leaves out are unknown, whatever their 0/1 word columns say.
    assert objects.poles.loc["smallstuffedanimal_moose", "heavy-light"] is None
    assert objects.poles.loc["smallstuffedanimal_moose", "hard-soft"] == "soft"
    # The source calls weight_5 light; kept as published (docs/cy101.md).
    assert objects.poles.loc["weight_5", "heavy-light"] == "light"
    objects.check_learnable()


@needs_cy101
def test_cy101_missing_value_averaged_over_the_other_trials(objects):
    # Trials 1, 3, 4, 5 hold 106, 109, 99, 97; trial 2 is blank.
    assert objects.features.loc["smallstuffedanimal_moose", "look__color__82"] == pytest.approx(102.75)
    assert objects.info.loc["smallstuffedanimal_moose", "meta:imputed"] == "look__color__82"
    assert np.isfinite(objects.features.to_numpy()).all()
    published = pd.read_csv(CY101 / "cy101_objects.csv", index_col="object")
    np.testing.assert_allclose(
        objects.features.to_numpy(),
        published.loc[objects.objects, list(objects.feature_names)].to_numpy(),
        rtol=1e-3,
        atol=1e-6,
    )


@needs_cy101
def test_cy101_per_trial(trials):
    assert len(trials) == 500
    assert trials.info["trial"].tolist() == ["1", "2", "3", "4", "5"] * 100
    assert trials.objects.value_counts().eq(5).all()
    assert trials.features.loc["smallstuffedanimal_moose/2", "look__color__82"] == pytest.approx(102.75)
    assert trials.info.loc["smallstuffedanimal_moose/2", "meta:imputed"] == "look__color__82"
    assert (trials.info["meta:imputed"] != "").sum() == 1
    assert trials.info.loc["noodle_1/1", "meta:imputed_contexts"] == "tap_haptics"
    # Every trial of an object carries the object's poles.
    assert trials.poles.groupby(trials.objects.to_numpy()).nunique().le(1).all().all()
