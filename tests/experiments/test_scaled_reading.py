"""The uncentred unit-free readings (``calibrate_world.py --reading paper-rms`` and the others): their scales."""

from __future__ import annotations

import dataclasses

import numpy as np
import pandas as pd
import pytest

from coconcepts.concepts.colearner import CoLearner
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.experiments.learning_cv import quiet_fit
from coconcepts.experiments.paper_reading import HybridReading
from coconcepts.experiments.scaled_reading import (
    SCALED_READINGS,
    BlockRmsCoLearner,
    MeanAbsCoLearner,
    ModalityRmsCoLearner,
    RmsCoLearner,
    UnitGroupRmsCoLearner,
    grouped_rms,
    histogram_groups,
    unit_groups,
)

#: Two objects, three features: one of mixed sign, one positive, one 0 on both (a scale of 0).
X = np.array([[1.0, 2.0, 0.0], [-3.0, 4.0, 0.0]])


def _standardised(cls, modalities=None, names=None):
    """``cls``'s centre and scale of :data:`X` as ``fit`` computes them (before its classifiers)."""
    model = cls()
    model.modalities_ = tuple(modalities or ("features",) * X.shape[1])
    model.feature_names_in_ = np.asarray(names or [f"x{i}" for i in range(X.shape[1])], dtype=object)
    return model._standardisation(X)


def test_the_root_mean_square_of_each_feature():
    center, scale = _standardised(RmsCoLearner)
    assert center.tolist() == [0.0, 0.0, 0.0]
    # sqrt((1 + 9) / 2), sqrt((4 + 16) / 2), and 1 for the feature that is 0 everywhere
    assert np.allclose(scale, [np.sqrt(5.0), np.sqrt(10.0), 1.0])


def test_the_mean_absolute_value_of_each_feature():
    center, scale = _standardised(MeanAbsCoLearner)
    assert center.tolist() == [0.0, 0.0, 0.0]
    assert np.allclose(scale, [(1 + 3) / 2, (2 + 4) / 2, 1.0])


def test_one_root_mean_square_per_modality():
    center, scale = _standardised(ModalityRmsCoLearner, modalities=["visual", "visual", "audio"])
    assert center.tolist() == [0.0, 0.0, 0.0]
    # visual: sqrt((1 + 9 + 4 + 16) / 4) for both; audio is 0 everywhere: 1
    assert np.allclose(scale, [np.sqrt(7.5), np.sqrt(7.5), 1.0])
    # with one modality for all: one scale for all, sqrt(30 / 6)
    assert np.allclose(_standardised(ModalityRmsCoLearner)[1], np.sqrt(5.0))


def test_one_root_mean_square_per_unit_group():
    names = ["index_max", "index_min", "index_variance"]
    center, scale = _standardised(UnitGroupRmsCoLearner, modalities=["haptic"] * 3, names=names)
    assert center.tolist() == [0.0, 0.0, 0.0]
    # the fingertip's kPa statistics together, its variance (kPa², here 0 everywhere) alone
    assert np.allclose(scale, [np.sqrt(7.5), np.sqrt(7.5), 1.0])


def test_one_root_mean_square_per_histogram_and_each_other_feature_its_own():
    names = ["shape_index_00", "shape_index_01", "width"]
    center, scale = _standardised(BlockRmsCoLearner, modalities=["visual"] * 3, names=names)
    assert center.tolist() == [0.0, 0.0, 0.0]
    assert np.allclose(scale, [np.sqrt(7.5), np.sqrt(7.5), 1.0])
    center, scale = _standardised(BlockRmsCoLearner, modalities=["visual"] * 3, names=["width", "height", "depth"])
    assert np.allclose(scale, [np.sqrt(5.0), np.sqrt(10.0), 1.0])  # no histogram: RmsCoLearner's scales


def test_the_unit_groups_of_perception_s_features():
    from coconcepts.perception import FEATURE_NAMES

    modalities, names = zip(*(name.split(":") for name in FEATURE_NAMES), strict=True)
    groups = unit_groups(names, modalities)
    sizes = pd.Series(groups).value_counts().to_dict()
    assert sizes == {
        "visual:normal_azimuth": 20, "visual:normal_zenith": 20, "visual:shape_index": 20, "audio:mfcc": 13,
        "visual:dimensions": 3, "haptic:index": 5, "haptic:middle": 5, "proprioceptive:joint_0": 5,
        "proprioceptive:joint_1": 5, "haptic:index_variance": 1, "haptic:middle_variance": 1,
        "proprioceptive:joint_0_variance": 1, "proprioceptive:joint_1_variance": 1,
    }


def test_grouped_rms_refuses_groups_of_another_length():
    with pytest.raises(ValueError, match="2 groups for 3 features"):
        grouped_rms(X, ["a", "b"])


@pytest.fixture(scope="module")
def learn():
    table = make_feature_table(table_i_labels(), seed=0, world_seed=0)
    return dataclasses.replace(table, features=table.features + 20.0)  # positive, as perception's are


@pytest.mark.parametrize("name", sorted(SCALED_READINGS))
def test_a_fitted_model_keeps_its_reading_s_centre_and_scale(learn, name):
    features = learn.features.to_numpy()
    model = quiet_fit(SCALED_READINGS[name](random_state=0), learn)
    assert np.all(model.center_ == 0.0)
    expected = {
        "paper-rms": np.sqrt(np.mean(features**2, axis=0)),
        "paper-mean-abs": np.mean(np.abs(features), axis=0),
        "paper-modality-rms": grouped_rms(features, learn.modalities),
        "paper-group-rms": grouped_rms(features, unit_groups(learn.features.columns, learn.modalities)),
        "paper-block-rms": grouped_rms(features, histogram_groups(learn.features.columns, learn.modalities)),
    }[name]
    assert np.allclose(model.scale_, expected)
    # The prototypes are read on the scaled features: a noun's mean is its objects' mean over the scale.
    box = int(np.searchsorted(model.noun_classifier_.classes_, "box"))
    rows = learn.nouns.to_numpy() == "box"
    assert np.allclose(model.noun_classifier_.means_[box], features[rows].mean(axis=0) / expected)


def test_a_scaled_reading_s_hybrid_takes_its_adjectives_and_the_standardised_nouns(learn):
    params = {"relevance": "rgng", "w_an": 0.2, "w_na": 0.2, "random_state": 0}
    standard = quiet_fit(CoLearner(**params), learn)
    scaled = quiet_fit(RmsCoLearner(**params), learn)
    hybrid = HybridReading(standard, scaled)
    nouns, adjectives = hybrid.perceptual_scores(learn.features)
    assert np.array_equal(nouns, standard.perceptual_scores(learn.features)[0])
    assert np.array_equal(adjectives, scaled.perceptual_scores(learn.features)[1])
