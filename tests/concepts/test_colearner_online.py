"""CoLearner.partial_fit: one more chunk of objects gives the model a fresh fit on all of them gives."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from coconcepts.concepts.colearner import CoLearner, load_model
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table
from coconcepts.errors import DataError, VocabularyError


@pytest.fixture(scope="module")
def table():
    return make_feature_table(table_i_labels(), seed=0)


#: The co-occurrence that carries its evidence, with c(n, a) the shrunk fraction (issue 18), and
#: w_an = 0.2 so that Eq. 6 reads it too (the evidence setting's own w_an is 0).
SHRUNK = "evidence, shrunk c"


def assert_same_model(a: CoLearner, b: CoLearner, X) -> None:
    assert a.vocabulary_ == b.vocabulary_
    np.testing.assert_allclose(a.center_, b.center_, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(a.scale_, b.scale_, rtol=1e-12)
    for name in ("noun_classifier_",):
        assert (getattr(a, name).relevance_ == getattr(b, name).relevance_).all()
    for axis in a.vocabulary_.axes:
        assert (a.axis_classifiers_[axis.name].relevance_ == b.axis_classifiers_[axis.name].relevance_).all()
        np.testing.assert_allclose(
            a.axis_classifiers_[axis.name].means_, b.axis_classifiers_[axis.name].means_, atol=1e-10
        )
    pd.testing.assert_frame_equal(a.cooccurrence_counts_, b.cooccurrence_counts_)
    pd.testing.assert_frame_equal(a.cooccurrence_prototypes_, b.cooccurrence_prototypes_)
    pd.testing.assert_frame_equal(a.cooccurrence_evidence_.shrunk, b.cooccurrence_evidence_.shrunk)
    for combined in (False, True):
        pd.testing.assert_frame_equal(a.predict_nouns(X, combined=combined), b.predict_nouns(X, combined=combined),
                                      atol=1e-10, rtol=1e-9)
        pd.testing.assert_frame_equal(
            a.predict_adjectives(X, combined=combined), b.predict_adjectives(X, combined=combined),
            atol=1e-10, rtol=1e-9,
        )


#: Nouns by the Mahalanobis distance, every axis by the diagonal one but "hard-soft" (issue 26);
#: and one axis alone by it, whose rows the model then keeps beside its classifiers.
PER_TARGET = "per target"
ONE_AXIS = "one axis by mahalanobis"


def _fit(setting, X, nouns, poles, modalities):
    if setting == SHRUNK:
        model = CoLearner.from_setting("evidence", cooccurrence_value="shrunk", w_an=0.2, random_state=0)
    elif setting == PER_TARGET:
        targets = {"nouns": {"distance": "mahalanobis"}, "hard-soft": {"distance": "mahalanobis"}}
        model = CoLearner.from_setting("recommended", targets=targets, random_state=0)
    elif setting == ONE_AXIS:
        targets = {"hard-soft": {"distance": "mahalanobis"}}
        model = CoLearner.from_setting("recommended", targets=targets, random_state=0)
    else:
        model = CoLearner.from_setting(setting, random_state=0)
    return model.fit(X, nouns, poles, modalities=modalities)


@pytest.mark.parametrize("setting", ["paper", "recommended", "evidence", SHRUNK, "mahalanobis", PER_TARGET, ONE_AXIS])
def test_partial_fit_over_chunks_equals_one_fit(table, setting):
    X, nouns, poles, mods = table.features, table.nouns, table.poles, table.modalities
    whole = _fit(setting, X, nouns, poles, mods)
    # Every noun and pole is in the first chunk: the other objects come one or a few at a time.
    order = np.r_[np.arange(0, 20, 2), np.arange(1, 20, 2)]
    first, rest = order[:12], order[12:]
    grown = _fit(setting, X.iloc[first], nouns.iloc[first], poles.iloc[first], mods)
    for chunk in np.array_split(rest, 3):
        grown.partial_fit(X.iloc[chunk], nouns.iloc[chunk], poles.iloc[chunk])
    grown_again = _fit(setting, X.iloc[order], nouns.iloc[order], poles.iloc[order], mods)
    assert_same_model(grown, grown_again, X)
    # The order of the objects does not change the model either (up to rounding).
    assert_same_model(grown, whole, X)


def test_a_new_noun_and_a_new_axis_grow_the_vocabulary(table):
    X, nouns, poles, mods = table.features, table.nouns, table.poles, table.modalities
    model = _fit("paper", X, nouns, poles, mods)
    rng = np.random.default_rng(1)
    extra = pd.DataFrame(rng.normal(size=(3, X.shape[1])), columns=X.columns, index=["mug_1", "mug_2", "mug_3"])
    extra_poles = pd.DataFrame(
        {"hard-soft": ["hard", "hard", None], "light-heavy": ["light", "heavy", "heavy"]}, index=extra.index
    )
    model.partial_fit(extra, ["mug", "mug", "box"], extra_poles)
    assert model.vocabulary_.nouns == ("box", "cylinder", "cup", "ball", "mug")
    assert model.vocabulary_.axis_names[-1] == "light-heavy"
    all_X = pd.concat([X, extra])
    all_poles = pd.concat([poles, extra_poles]).astype(object)
    all_poles = all_poles.where(all_poles.notna(), None)
    fresh = _fit("paper", all_X, [*nouns, "mug", "mug", "box"], all_poles, mods)
    assert_same_model(model, fresh, all_X)
    assert model.cooccurrence_counts_.loc["mug", "light"] == 1


@pytest.mark.parametrize("setting", ["recommended", "evidence", SHRUNK, "mahalanobis", PER_TARGET, ONE_AXIS])
def test_partial_fit_of_a_loaded_model_equals_fit(table, tmp_path, setting):
    X, nouns, poles, mods = table.features, table.nouns, table.poles, table.modalities
    _fit(setting, X.iloc[:14], nouns.iloc[:14], poles.iloc[:14], mods).save(tmp_path / "m.json")
    loaded = load_model(tmp_path / "m.json").partial_fit(X.iloc[14:], nouns.iloc[14:], poles.iloc[14:])
    whole = _fit(setting, X, nouns, poles, mods)
    assert_same_model(loaded, whole, X)
    # The evidence is learned again from the grown counts, not kept from the file.
    pd.testing.assert_series_equal(
        loaded.cooccurrence_evidence_.prior_strength, whole.cooccurrence_evidence_.prior_strength
    )
    pd.testing.assert_frame_equal(loaded.cooccurrence_weights_, whole.cooccurrence_weights_, atol=1e-12)


def test_partial_fit_leaves_its_inputs_unchanged_and_unfitted_is_fit(table):
    X, nouns, poles = table.features.copy(), table.nouns.copy(), table.poles.copy()
    model = CoLearner(random_state=0).partial_fit(X, nouns, poles, modalities=table.modalities)
    pd.testing.assert_frame_equal(X, table.features)
    pd.testing.assert_frame_equal(poles, table.poles)
    assert_same_model(model, _fit("paper", X, nouns, poles, table.modalities), X)


def test_a_new_axis_needs_both_poles_and_other_errors(table):
    X, nouns, poles, mods = table.features, table.nouns, table.poles, table.modalities
    model = _fit("recommended", X, nouns, poles, mods)
    before = model.to_dict()
    row = X.iloc[:1]
    with pytest.raises(DataError, match="the pole 'heavy' of the axis 'light-heavy' has no learning example"):
        model.partial_fit(row, ["box"], pd.DataFrame({"light-heavy": ["light"]}))
    with pytest.raises(VocabularyError, match="name it 'hard-soft'"):
        model.partial_fit(row, ["box"], pd.DataFrame({"soft-hard": ["soft"]}))
    with pytest.raises(DataError, match="not a pole"):
        model.partial_fit(row, ["box"], pd.DataFrame({"hard-soft": ["squishy"]}))
    with pytest.raises(DataError, match="features"):
        model.partial_fit(row.iloc[:, :3], ["box"])
    assert model.to_dict() == before  # a refused chunk changes nothing
    # A chunk without adjectives teaches the noun only.
    model.partial_fit(row, ["ball"])
    assert model.cooccurrence_counts_.loc["ball"].sum() == table.poles[table.nouns == "ball"].notna().sum().sum()
