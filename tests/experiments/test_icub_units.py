"""The paper's reading in the iCub's own units (``calibrate_world.py --reading paper-units``): the conversion."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from coconcepts.data.table import FeatureTable
from coconcepts.experiments.paper_reading import HISTOGRAM_PREFIXES, in_icub_units
from coconcepts.perception import FEATURE_NAMES

#: Two objects: a cloud at the world's cap and a smaller one.
POINTS = np.array([3000, 1455])


@pytest.fixture()
def table() -> FeatureTable:
    rng = np.random.default_rng(0)
    modalities, names = zip(*(name.split(":") for name in FEATURE_NAMES), strict=True)
    features = pd.DataFrame(rng.uniform(0.1, 2.0, size=(2, len(names))), columns=list(names), index=["a", "b"])
    for prefix in HISTOGRAM_PREFIXES:  # shares of the cloud's points, as perception gives them
        bins = [n for n in names if n.startswith(prefix)]
        features[bins] = features[bins].div(features[bins].sum(axis=1), axis=0)
    index = features.index
    nouns = pd.Series(["box", "cup"], index=index)
    return FeatureTable(features, tuple(modalities), pd.Series(index, index=index), nouns,
                        pd.DataFrame(index=index), pd.DataFrame(index=index))


def test_histograms_become_counts_joints_degrees_and_the_rest_is_untouched(table):
    before = table.features.copy()
    out = in_icub_units(table, POINTS).features
    for prefix in HISTOGRAM_PREFIXES:
        bins = [n for n in out.columns if n.startswith(prefix)]
        assert len(bins) == 20 and np.allclose(out[bins].sum(axis=1), POINTS)
    joints = [n for n in out.columns if n.startswith("joint_")]
    assert len(joints) == 12
    for name in joints:
        power = 2 if name.endswith("_variance") else 1
        assert np.allclose(out[name], before[name] * (180 / np.pi) ** power)
    untouched = [n for n in out.columns if n.startswith(("width", "height", "depth", "mfcc_", "index_", "middle_"))]
    assert len(untouched) == 3 + 13 + 12
    assert out[untouched].equals(before[untouched])
    assert table.features.equals(before)  # the input table is not changed


def test_the_other_choices_scale_their_own_columns_only(table):
    before = table.features
    out = in_icub_units(table, 2000, degrees=False, tactile_scale=235 / 300, length_scale=1000).features
    hist = [n for n in out.columns if n.startswith(HISTOGRAM_PREFIXES)]
    assert np.allclose(out[hist], before[hist] * 2000)  # one number: every object's count
    touch = [n for n in out.columns if n.startswith(("index_", "middle_"))]
    for name in touch:
        power = 2 if name.endswith("_variance") else 1
        assert np.allclose(out[name], before[name] * (235 / 300) ** power)
    dims = ["width", "height", "depth"]
    assert np.allclose(out[dims], before[dims] * 1000)
    rest = [n for n in out.columns if n.startswith(("joint_", "mfcc_"))]
    assert out[rest].equals(before[rest])
