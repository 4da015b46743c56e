"""Properties every model must have (hypothesis): confidences, invariances, seeding, purity, persistence."""

from __future__ import annotations

import copy
import functools
import importlib.util

import numpy as np
import pandas as pd
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from numpy.testing import assert_allclose
from threadpoolctl import threadpool_limits

from coconcepts import CoLearner, PrototypeClassifier, load_model
from coconcepts.data.paper import paper_vocabulary, table_i_labels
from coconcepts.data.synthetic import make_feature_table

SETTINGS = settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
SLOW_SETTINGS = settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])

weights = st.floats(0.0, 1.0, allow_nan=False)
CLUSTERERS = ["kmeans", "gmm", *(["rgng"] if importlib.util.find_spec("coconcepts.concepts.rgng") else [])]
seeds = st.integers(0, 2**16)


@pytest.fixture(autouse=True, scope="module")
def _one_thread():
    # k-means on a few dozen points is dominated by OpenMP thread start-up; one thread is faster.
    with threadpool_limits(1):
        yield


def _random_labels(seed: int) -> pd.DataFrame:
    """6-16 objects, 2-3 nouns each present, axes hard-soft and round-edgy with both poles present."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(6, 17))
    nouns = np.array(["box", "ball", "cup"][: int(rng.integers(2, 4))])
    labels = pd.DataFrame(index=[f"object_{k:02d}" for k in range(n)])
    labels["noun"] = np.concatenate([nouns, rng.choice(nouns, n - len(nouns))])
    for axis in ("hard-soft", "round-edgy"):
        poles = np.array(axis.split("-"), dtype=object)
        column = np.concatenate([poles, rng.choice(poles, n - 2)]).astype(object)
        column[2:][rng.random(n - 2) < 0.2] = None
        labels[axis] = column
    return labels.sample(frac=1.0, random_state=int(rng.integers(2**31)))


def _random_table(seed: int):
    rng = np.random.default_rng(seed)
    labels = _random_labels(seed) if rng.random() < 0.5 else table_i_labels()
    return make_feature_table(
        labels, noise=float(rng.uniform(0.2, 2.0)), pole_shift=float(rng.uniform(0.0, 2.0)), seed=seed
    )


@functools.cache
def _fitted(seed: int) -> tuple[CoLearner, pd.DataFrame]:
    table = make_feature_table(table_i_labels(), seed=seed)
    return CoLearner(random_state=seed).fit(table.features, table.nouns, table.poles), table.features


def _check_confidences(nouns: np.ndarray, adjectives: np.ndarray) -> None:
    assert np.all((nouns >= 0) & (nouns <= 1))
    assert np.all((adjectives >= 0) & (adjectives <= 1))
    assert_allclose(nouns.sum(axis=1), 1.0, rtol=0, atol=1e-12)
    assert_allclose(adjectives[:, 0::2] + adjectives[:, 1::2], 1.0, rtol=0, atol=1e-12)


# -- confidences -----------------------------------------------------------------------------


@SETTINGS
@given(
    seed=st.integers(0, 1),
    w_an=weights,
    w_na=weights,
    X=hnp.arrays(np.float64, st.tuples(st.integers(1, 4), st.just(20)), elements=st.floats(-1e3, 1e3)),
)
def test_confidences_are_in_the_unit_interval_and_sum_to_one(seed, w_an, w_na, X):
    learner, _ = _fitted(seed)
    noun_perceptual, adjective_perceptual = learner.perceptual_scores(X)
    _check_confidences(noun_perceptual, adjective_perceptual)
    nouns, adjectives = learner.combined_scores(noun_perceptual, adjective_perceptual, w_an=w_an, w_na=w_na)
    _check_confidences(nouns, adjectives)


@SETTINGS
@given(seed=st.integers(0, 1), w_an=weights, w_na=weights, rows=st.integers(0, 19))
def test_predict_gives_confidences_at_any_weights(seed, w_an, w_na, rows):
    fitted, features = _fitted(seed)
    learner = copy.copy(fitted).set_params(w_an=w_an, w_na=w_na)
    data = features.iloc[: rows + 1] + 0.3
    for combined in (True, False):
        nouns = learner.predict_nouns(data, combined=combined)
        adjectives = learner.predict_adjectives(data, combined=combined)
        _check_confidences(nouns.to_numpy(), adjectives.to_numpy())
        for axis in paper_vocabulary().axes:
            assert_allclose(adjectives[axis.first] + adjectives[axis.second], 1.0)


@st.composite
def labelled_points(draw, min_classes=2):
    n_classes = draw(st.integers(min_classes, 4))
    n_features = draw(st.integers(1, 5))
    sizes = draw(st.lists(st.integers(1, 6), min_size=n_classes, max_size=n_classes))
    y = np.repeat(np.array([f"class_{k}" for k in range(n_classes)]), sizes)
    X = draw(
        hnp.arrays(
            np.float64,
            (len(y), n_features),
            elements=st.floats(-100, 100, allow_subnormal=False) | st.sampled_from([0.0, 1.0]),
        )
    )
    return X, y


@pytest.mark.filterwarnings("ignore::sklearn.exceptions.ConvergenceWarning")  # points a hair apart
@SETTINGS
@given(data=labelled_points(), relevance=st.sampled_from([*CLUSTERERS, "threshold"]))
def test_classifier_similarities_on_arbitrary_data(data, relevance):
    X, y = data
    clf = PrototypeClassifier(relevance=relevance, random_state=0).fit(X, y)
    proba = clf.predict_proba(X)
    assert np.all(np.isfinite(proba))
    assert np.all((proba >= 0) & (proba <= 1))
    assert_allclose(proba.sum(axis=1), 1.0, rtol=0, atol=1e-12)
    assert (clf.predict(X) == clf.classes_[np.argmax(proba, axis=1)]).all()


# -- invariances -----------------------------------------------------------------------------


@SETTINGS
@given(data=labelled_points(), order=st.randoms(use_true_random=False))
def test_classifier_is_invariant_to_feature_order(data, order):
    X, y = data
    permutation = list(range(X.shape[1]))
    order.shuffle(permutation)
    plain = PrototypeClassifier(relevance="threshold").fit(X, y)
    permuted = PrototypeClassifier(relevance="threshold").fit(X[:, permutation], y)
    assert permuted.relevance_.tolist() == plain.relevance_[:, permutation].tolist()
    assert_allclose(permuted.predict_proba(X[:, permutation]), plain.predict_proba(X), rtol=1e-9, atol=1e-12)


@pytest.mark.slow
@SLOW_SETTINGS
@given(seed=seeds, permutation=st.permutations(range(20)), w_an=weights, w_na=weights)
def test_colearner_is_invariant_to_feature_order(seed, permutation, w_an, w_na):
    table = _random_table(seed)
    test = make_feature_table(table_i_labels(), seed=seed + 1).features
    params = {"relevance": "threshold", "w_an": w_an, "w_na": w_na}
    plain = CoLearner(**params).fit(table.features, table.nouns, table.poles)
    permuted = CoLearner(**params).fit(table.features.iloc[:, permutation], table.nouns, table.poles)
    for combined in (True, False):
        assert_allclose(
            permuted.predict_nouns(test.iloc[:, permutation], combined=combined),
            plain.predict_nouns(test, combined=combined),
            rtol=1e-9,
            atol=1e-12,
        )
        assert_allclose(
            permuted.predict_adjectives(test.iloc[:, permutation], combined=combined),
            plain.predict_adjectives(test, combined=combined),
            rtol=1e-9,
            atol=1e-12,
        )


# The points and the shift are multiples of 2**-10, so X + shift is exact: a shift of arbitrary
# floats rounds X + shift, and where a class spreads by 1e-7 that rounding (1e-14) comes out of
# the standardisation 1e7 times larger, about 1e-6 in Eq. 5 (seen once): rounding, not the method.
@SETTINGS
@given(data=labelled_points(), shift=st.integers(-50 * 1024, 50 * 1024).map(lambda k: k / 1024))
def test_classifier_is_invariant_to_a_shift_of_all_features(data, shift):
    X, y = data
    X = np.round(X * 1024) / 1024
    plain = PrototypeClassifier(relevance="threshold").fit(X, y)
    shifted = PrototypeClassifier(relevance="threshold").fit(X + shift, y)
    assert_allclose(shifted.means_, plain.means_, atol=1e-6)
    # Eq. 5 jumps where two categories are both at distance zero (they share the mass, while a
    # rounding error of 1e-15 in one mean gives it all to the other): such objects (e.g. every
    # object identical) are left out; everywhere else the similarities agree.
    two_nearest = np.sort(plain.distances(X), axis=1)[:, :2]
    compared = ~np.all(two_nearest < 1e-9, axis=1)
    assert_allclose(shifted.predict_proba(X + shift)[compared], plain.predict_proba(X)[compared], atol=1e-6)


@SLOW_SETTINGS
@given(seed=seeds, shift=st.floats(-1e3, 1e3, allow_subnormal=False))
def test_colearner_is_invariant_to_a_shift_of_all_features(seed, shift):
    table = _random_table(seed)
    test = make_feature_table(table_i_labels(), seed=seed + 1).features
    plain = CoLearner(relevance="threshold").fit(table.features, table.nouns, table.poles)
    shifted = CoLearner(relevance="threshold").fit(table.features + shift, table.nouns, table.poles)
    assert_allclose(shifted.predict_nouns(test + shift), plain.predict_nouns(test), atol=1e-6)
    assert_allclose(shifted.predict_adjectives(test + shift), plain.predict_adjectives(test), atol=1e-6)


# -- seeding ---------------------------------------------------------------------------------


@pytest.mark.filterwarnings("ignore::sklearn.exceptions.ConvergenceWarning")
@SETTINGS
@given(data=labelled_points(), relevance=st.sampled_from(CLUSTERERS), random_state=seeds)
def test_classifier_same_seed_same_bytes(data, relevance, random_state):
    X, y = data
    first = PrototypeClassifier(relevance=relevance, random_state=random_state).fit(X, y)
    second = PrototypeClassifier(relevance=relevance, random_state=random_state).fit(X, y)
    assert first.relevance_.tobytes() == second.relevance_.tobytes()
    assert first.predict_proba(X).tobytes() == second.predict_proba(X).tobytes()


@pytest.mark.slow
@SLOW_SETTINGS
@given(seed=seeds, random_state=seeds)
def test_colearner_same_seed_same_bytes(seed, random_state, tmp_path_factory):
    table = _random_table(seed)
    _check_same_bytes(table, {"relevance": "kmeans", "random_state": random_state}, tmp_path_factory)


def test_colearner_same_seed_same_bytes_with_the_default_clusterer(tmp_path_factory):
    table = make_feature_table(table_i_labels(), seed=11)
    _check_same_bytes(table, {"random_state": 3}, tmp_path_factory)


def _check_same_bytes(table, params, tmp_path_factory):
    models = [CoLearner(**params).fit(table.features, table.nouns, table.poles) for _ in range(2)]
    scores = [m.predict_nouns(table.features).to_numpy().tobytes() for m in models]
    assert scores[0] == scores[1]
    scores = [m.predict_adjectives(table.features).to_numpy().tobytes() for m in models]
    assert scores[0] == scores[1]
    folder = tmp_path_factory.mktemp("seeded")
    for k, model in enumerate(models):
        model.save(folder / f"{k}.json")
    assert (folder / "0.json").read_bytes() == (folder / "1.json").read_bytes()


# -- inputs left unchanged -------------------------------------------------------------------


@SETTINGS
@given(data=labelled_points())
def test_classifier_fit_leaves_its_inputs_unchanged(data):
    X, y = data
    X_before, y_before = X.copy(), y.copy()
    clf = PrototypeClassifier(relevance="threshold").fit(X, y)
    clf.predict_proba(X)
    clf.partial_fit(X, y)
    assert X.tobytes() == X_before.tobytes()
    assert (y == y_before).all()


@SLOW_SETTINGS
@given(seed=seeds)
def test_colearner_fit_leaves_its_inputs_unchanged(seed):
    table = _random_table(seed)
    features, nouns, poles = table.features.copy(), table.nouns.copy(), table.poles.copy()
    learner = CoLearner(relevance="threshold").fit(table.features, table.nouns, table.poles)
    learner.predict(table.features)
    pd.testing.assert_frame_equal(table.features, features)
    pd.testing.assert_series_equal(table.nouns, nouns)
    pd.testing.assert_frame_equal(table.poles, poles)
    # And with plain arrays and lists.
    X, noun_list = table.features.to_numpy(), list(table.nouns)
    X_before = X.copy()
    CoLearner(relevance="threshold").fit(X, noun_list, table.poles)
    assert X.tobytes() == X_before.tobytes()
    assert noun_list == list(nouns)


# -- persistence -----------------------------------------------------------------------------


@pytest.mark.slow
@SLOW_SETTINGS
@given(seed=seeds, relevance=st.sampled_from(["kmeans", "threshold"]), w_an=weights, w_na=weights)
def test_save_then_load_predicts_identically(seed, relevance, w_an, w_na, tmp_path_factory):
    table = _random_table(seed)
    test = make_feature_table(table_i_labels(), seed=seed + 1).features
    learner = CoLearner(relevance=relevance, w_an=w_an, w_na=w_na, random_state=seed).fit(
        table.features, table.nouns, table.poles, modalities=table.modalities
    )
    path = tmp_path_factory.mktemp("model") / "model.json"
    learner.save(path)
    loaded = load_model(path)
    for combined in (True, False):
        assert (
            loaded.predict_nouns(test, combined=combined).to_numpy().tobytes()
            == learner.predict_nouns(test, combined=combined).to_numpy().tobytes()
        )
        assert (
            loaded.predict_adjectives(test, combined=combined).to_numpy().tobytes()
            == learner.predict_adjectives(test, combined=combined).to_numpy().tobytes()
        )
