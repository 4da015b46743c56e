"""Models as versioned JSON: exact round trips, clear errors for damaged files, never pickle."""

from __future__ import annotations

import copy
import json
import pickle

import numpy as np
import pytest
from threadpoolctl import threadpool_limits

from coconcepts import CoLearner, ModelFileError, load_model, save_model
from coconcepts.data.model_file import FORMAT, VERSION
from coconcepts.data.paper import table_i_labels
from coconcepts.data.synthetic import make_feature_table


@pytest.fixture(autouse=True, scope="module")
def _one_thread():
    # k-means on a few dozen points is dominated by OpenMP thread start-up; one thread is faster.
    with threadpool_limits(1):
        yield


@pytest.fixture(scope="module")
def testing():
    return make_feature_table(table_i_labels(), seed=3).features


@pytest.fixture(scope="module")
def learner():
    table = make_feature_table(table_i_labels(), seed=0)
    return CoLearner(w_an=0.3, w_na=0.1, random_state=0).fit(
        table.features, table.nouns, table.poles, modalities=table.modalities
    )


@pytest.fixture(scope="module")
def saved(learner, tmp_path_factory):
    path = tmp_path_factory.mktemp("model") / "model.json"
    learner.save(path)
    return path


@pytest.fixture(scope="module")
def saved_data(saved):
    return json.loads(saved.read_text(encoding="utf-8"))


# -- round trip ------------------------------------------------------------------------------


def test_round_trip_predicts_exactly_the_same_numbers(learner, saved, testing):
    loaded = load_model(saved)
    for combined in (True, False):
        for method in ("predict_nouns", "predict_adjectives"):
            before = getattr(learner, method)(testing, combined=combined)
            after = getattr(loaded, method)(testing, combined=combined)
            assert before.to_numpy().tobytes() == after.to_numpy().tobytes()
            assert list(before.columns) == list(after.columns)
    assert loaded.predict(testing).equals(learner.predict(testing))


def test_round_trip_keeps_every_learned_thing(learner, saved):
    loaded = load_model(saved)
    assert loaded.get_params() == learner.get_params()
    assert loaded.vocabulary_ == learner.vocabulary_
    assert list(loaded.feature_names_in_) == list(learner.feature_names_in_)
    assert loaded.modalities_ == learner.modalities_
    assert loaded.center_.tobytes() == learner.center_.tobytes()
    assert loaded.scale_.tobytes() == learner.scale_.tobytes()
    assert (loaded.cooccurrence_counts_.to_numpy() == learner.cooccurrence_counts_.to_numpy()).all()
    assert (loaded.cooccurrence_prototypes_.to_numpy() == learner.cooccurrence_prototypes_.to_numpy()).all()
    pairs = [(loaded.noun_classifier_, learner.noun_classifier_)]
    pairs += [(loaded.axis_classifiers_[name], clf) for name, clf in learner.axis_classifiers_.items()]
    for after, before in pairs:
        assert after.classes_.tolist() == before.classes_.tolist()
        assert after.relevance_.tolist() == before.relevance_.tolist()
        assert after.means_.tobytes() == before.means_.tobytes()
        assert after.variances_.tobytes() == before.variances_.tobytes()
        assert after.statistics_.counts.tolist() == before.statistics_.counts.tolist()
        assert after.fallback_classes_ == before.fallback_classes_
        assert after.relevance_info_.method == before.relevance_info_.method
        assert after.relevance_info_.centre_labels == before.relevance_info_.centre_labels


def test_saving_again_gives_the_same_bytes(learner, saved, tmp_path):
    again = tmp_path / "again.json"
    save_model(load_model(saved), again)
    assert again.read_bytes() == saved.read_bytes()
    learner.save(tmp_path / "twice.json")
    assert (tmp_path / "twice.json").read_bytes() == saved.read_bytes()


def test_the_file_is_plain_versioned_json(saved_data):
    assert saved_data["format"] == FORMAT == "coconcepts.model"
    assert saved_data["version"] == VERSION == 1
    assert saved_data["kind"] == "CoLearner"
    for key in ("params", "vocabulary", "features", "standardization", "noun_classifier", "axis_classifiers",
                "cooccurrence"):
        assert key in saved_data


def test_a_saved_model_can_be_loaded_for_more_learning(saved, testing):
    # A loaded model is an ordinary estimator: it can be refitted.
    loaded = load_model(saved)
    table = make_feature_table(table_i_labels(), seed=7)
    loaded.fit(table.features, table.nouns, table.poles)
    assert loaded.predict_nouns(testing).shape == (20, 4)


def test_saving_leaves_no_partial_file_on_failure(learner, tmp_path):
    target = tmp_path / "model.json"
    broken = copy.copy(learner)
    broken.center_ = np.full_like(learner.center_, np.nan)  # JSON without NaN cannot hold it
    with pytest.raises(ValueError):
        save_model(broken, target)
    assert list(tmp_path.iterdir()) == []


# -- damaged files ---------------------------------------------------------------------------


def _write(tmp_path, data, name="damaged.json"):
    path = tmp_path / name
    path.write_text(data if isinstance(data, str) else json.dumps(data), encoding="utf-8")
    return path


def _without(data, *keys):
    data = copy.deepcopy(data)
    target = data
    for key in keys[:-1]:
        target = target[key]
    del target[keys[-1]]
    return data


def _with(data, value, *keys):
    data = copy.deepcopy(data)
    target = data
    for key in keys[:-1]:
        target = target[key]
    target[keys[-1]] = value
    return data


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("", "not valid JSON"),
        ("this is not json", "not valid JSON"),
        ("object,noun\nbox_01,box\n", "not valid JSON"),
        ("[1, 2, 3]", "not a coconcepts model"),
        ('"coconcepts.model"', "not a coconcepts model"),
        ("{}", "not a coconcepts model"),
        ('{"format": "something.else", "version": 1}', "not a coconcepts model"),
    ],
    ids=["empty", "text", "csv", "list", "string", "empty-object", "other-format"],
)
def test_not_a_model(tmp_path, text, message):
    path = _write(tmp_path, text)
    with pytest.raises(ModelFileError, match=message) as caught:
        load_model(path)
    assert str(path) in str(caught.value)


def test_not_a_text_file(tmp_path):
    path = tmp_path / "model.json"
    path.write_bytes(b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe")
    with pytest.raises(ModelFileError, match="not a text file"):
        load_model(path)


@pytest.mark.parametrize("version", [2, 99, 0, -1, "1", None, 1.5, True])
def test_wrong_version(tmp_path, saved_data, version):
    path = _write(tmp_path, _with(saved_data, version, "version"))
    with pytest.raises(ModelFileError, match="version") as caught:
        load_model(path)
    assert str(path) in str(caught.value)
    assert f"reads up to {VERSION}" in str(caught.value)


def test_missing_version(tmp_path, saved_data):
    with pytest.raises(ModelFileError, match="version"):
        load_model(_write(tmp_path, _without(saved_data, "version")))


@pytest.mark.parametrize("fraction", [0.1, 0.5, 0.9, 0.999])
def test_truncated_file(tmp_path, saved, fraction):
    text = saved.read_text(encoding="utf-8")
    path = _write(tmp_path, text[: int(len(text) * fraction)])
    with pytest.raises(ModelFileError, match="not valid JSON") as caught:
        load_model(path)
    assert str(path) in str(caught.value)


@pytest.mark.parametrize(
    "keys",
    [
        ("kind",),
        ("params",),
        ("vocabulary",),
        ("vocabulary", "axes"),
        ("features",),
        ("features", "names"),
        ("standardization",),
        ("noun_classifier",),
        ("noun_classifier", "counts"),
        ("noun_classifier", "raw_means"),
        ("noun_classifier", "relevance"),
        ("noun_classifier", "relevance", "labels"),
        ("axis_classifiers",),
        ("axis_classifiers", "hard-soft"),
        ("cooccurrence",),
        ("cooccurrence", "prototypes"),
        ("cooccurrence", "counts", "box"),
    ],
    ids="/".join,
)
def test_missing_keys(tmp_path, saved_data, keys):
    path = _write(tmp_path, _without(saved_data, *keys))
    with pytest.raises(ModelFileError, match="damaged coconcepts model") as caught:
        load_model(path)
    assert str(path) in str(caught.value)


def _replace_labels(data, label):
    labels = data["noun_classifier"]["relevance"]["labels"]
    data["noun_classifier"]["relevance"]["labels"] = [label * len(row) for row in labels]


def _shorten(values):
    return values[:3]


DAMAGE = {
    "unknown kind": lambda d: d.update(kind="SVC"),
    "unknown parameter": lambda d: d["params"].update(colour="red"),
    "weight out of range": lambda d: d["params"].update(w_an=5),
    "bad axis name": lambda d: d["vocabulary"].update(axes=["hard"]),
    "fewer modalities": lambda d: d["features"].update(modalities=_shorten(d["features"]["modalities"])),
    "fewer feature names": lambda d: d["features"].update(names=_shorten(d["features"]["names"])),
    "short centre": lambda d: d["standardization"].update(center=_shorten(d["standardization"]["center"])),
    "centre not a list": lambda d: d["standardization"].update(center="NaN"),
    "zero scale": lambda d: d["standardization"].update(scale=[0.0] * len(d["standardization"]["scale"])),
    "negative count": lambda d: d["noun_classifier"].update(counts=[-1] * len(d["noun_classifier"]["counts"])),
    "other classes": lambda d: d["noun_classifier"].update(classes=["a", "b", "c", "d"]),
    "short means": lambda d: d["noun_classifier"].update(raw_means=_shorten(d["noun_classifier"]["raw_means"])),
    "foreign relevance symbol": lambda d: _replace_labels(d, "x"),
    "unknown relevance method": lambda d: d["noun_classifier"]["params"].update(relevance="svm"),
    "foreign co-occurrence symbol": lambda d: d["cooccurrence"]["prototypes"]["box"].update(hard="?"),
    "count not a number": lambda d: d["cooccurrence"]["counts"]["box"].update(hard="many"),
    "features not a mapping": lambda d: d.update(features=[1, 2]),
}


@pytest.mark.parametrize("damage", list(DAMAGE), ids=list(DAMAGE))
def test_damaged_values(tmp_path, saved_data, damage):
    data = copy.deepcopy(saved_data)
    DAMAGE[damage](data)
    path = _write(tmp_path, data)
    with pytest.raises(ModelFileError, match="damaged coconcepts model") as caught:
        load_model(path)
    assert str(path) in str(caught.value)


def test_non_finite_numbers_in_the_file(tmp_path, saved_data):
    # Python's json reads NaN and Infinity; a model holding them is damaged.
    text = json.dumps(saved_data)
    first = json.dumps(saved_data["standardization"]["scale"][0])
    path = _write(tmp_path, text.replace(f'"scale": [{first}', '"scale": [Infinity', 1))
    assert "Infinity" in path.read_text()
    with pytest.raises(ModelFileError, match="damaged"):
        load_model(path)


# -- never pickle -----------------------------------------------------------------------------


class _Trap:
    """Unpickling this would create ``path``."""

    def __init__(self, path):
        self.path = str(path)

    def __reduce__(self):
        return (open, (self.path, "w"))


@pytest.mark.parametrize("protocol", [0, pickle.HIGHEST_PROTOCOL])
def test_a_pickle_is_never_unpickled(tmp_path, protocol):
    marker = tmp_path / "code-ran"
    path = tmp_path / "model.json"
    path.write_bytes(pickle.dumps(_Trap(marker), protocol=protocol))
    with pytest.raises(ModelFileError, match="not a coconcepts model"):
        load_model(path)
    assert not marker.exists()


def test_a_pickled_learner_is_not_a_model(learner, tmp_path):
    path = tmp_path / "model.pkl"
    path.write_bytes(pickle.dumps(learner))
    with pytest.raises(ModelFileError, match="not a coconcepts model"):
        load_model(path)


def test_loading_never_calls_pickle(saved, testing, monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("load_model must not unpickle")

    monkeypatch.setattr(pickle, "load", refuse)
    monkeypatch.setattr(pickle, "loads", refuse)
    monkeypatch.setattr(pickle, "Unpickler", refuse)
    assert load_model(saved).predict_nouns(testing).shape == (20, 4)


# -- files written by earlier releases, and hostile nesting -----------------------------------

DATA = __import__("pathlib").Path(__file__).parent / "fixtures"


@pytest.mark.parametrize("reader", ["load_model", "load_fitted"])
def test_a_version_1_file_of_the_first_release_loads_and_predicts_its_numbers(reader):
    # model_v1.json and its predictions were written by the first release (commit 6d18bf9),
    # before the estimators wrote their own state; they must go on loading the same, into the
    # estimator and into the model that answers only (issue 27).
    import coconcepts

    model = getattr(coconcepts, reader)(DATA / "model_v1.json")
    expected = json.loads((DATA / "model_v1_predictions.json").read_text(encoding="utf-8"))
    testing = make_feature_table(table_i_labels(), seed=3).features
    np.testing.assert_array_equal(model.predict_nouns(testing).to_numpy(), expected["nouns"])
    np.testing.assert_array_equal(model.predict_adjectives(testing).to_numpy(), expected["adjectives"])
    np.testing.assert_array_equal(model.predict_nouns(testing, combined=False).to_numpy(), expected["nouns_perceptual"])


def test_the_version_1_file_reads_with_the_papers_co_occurrence(tmp_path):
    # Written before the co-occurrence had options (issue 18): its parameters lack them, and it
    # loads with the paper's (three-means, c = 1 for '+'), its Table II as written.
    data = json.loads((DATA / "model_v1.json").read_text(encoding="utf-8"))
    assert "cooccurrence_value" not in data["params"] and "cooccurrence_params" not in data["params"]
    model = load_model(DATA / "model_v1.json")
    assert (model.cooccurrence, model.cooccurrence_value, model.cooccurrence_params) == ("three-means", "binary", None)
    written = data["cooccurrence"]["prototypes"]
    for noun, labels in written.items():
        assert model.cooccurrence_prototypes_.loc[noun].to_dict() == labels
    assert (model.cooccurrence_weights_ == (model.cooccurrence_prototypes_ == "+")).all().all()


@pytest.mark.parametrize("value", ["binary", "shrunk"])
def test_co_occurrence_by_its_evidence_round_trips(tmp_path, testing, value):
    table = make_feature_table(table_i_labels(), seed=0)
    learner = CoLearner(
        relevance="threshold", cooccurrence="beta-binomial", cooccurrence_value=value,
        cooccurrence_params={"level": 0.9}, random_state=0,
    ).fit(table.features, table.nouns, table.poles)
    learner.save(tmp_path / "model.json")
    loaded = load_model(tmp_path / "model.json")
    assert loaded.get_params() == learner.get_params()
    assert loaded.cooccurrence_prototypes_.equals(learner.cooccurrence_prototypes_)
    def same(a, b) -> bool:
        return a.to_numpy().tobytes() == b.to_numpy().tobytes()

    assert same(loaded.cooccurrence_evidence_.shrunk, learner.cooccurrence_evidence_.shrunk)
    assert same(loaded.cooccurrence_weights_, learner.cooccurrence_weights_)
    for method in ("predict_nouns", "predict_adjectives"):
        assert same(getattr(loaded, method)(testing), getattr(learner, method)(testing))


def test_a_model_nested_too_deep_is_refused_before_parsing(tmp_path):
    path = _write(tmp_path, '{"format": "coconcepts.model", "version": 1, "x": ' + "[" * 100_000 + "]" * 100_000 + "}")
    with pytest.raises(ModelFileError, match="nested deeper"):
        load_model(path)


def test_brackets_inside_strings_do_not_count_as_nesting(tmp_path, saved_data):
    data = copy.deepcopy(saved_data)
    data["features"]["names"][0] = "[" * 100
    learner = CoLearner.from_dict(data)
    path = tmp_path / "model.json"
    learner.save(path)
    assert load_model(path).feature_names_in_[0] == "[" * 100


@pytest.mark.parametrize(
    ("text", "depth"),
    [
        ("", 0), ("1", 0), ("[]", 1), ('{"a": [1, [2, "]]]"]]}', 3), ('["\\"[[["]', 1), ('["\\\\", [[]]]', 3),
        ('["[[[', 1), ('["a\\', 1), ("]]][[", 0), ('[{"\\u005b": "}"}, ["\\\\\\"[", []]]', 3),
    ],
)
def test_the_depth_is_the_brackets_outside_strings(text, depth):
    from coconcepts.data.bounded_load import json_depth

    assert json_depth(text) == depth


def test_the_depth_of_random_text_is_that_of_a_walk_through_it():
    # The walk character by character that json_depth once was, against the regular expressions.
    from coconcepts.data.bounded_load import json_depth

    def walk(text):
        depth = deepest = 0
        in_string = escaped = False
        for char in text:
            if in_string:
                escaped, in_string = (False, True) if escaped else (char == "\\", char != '"')
            elif char == '"':
                in_string = True
            elif char in "[{":
                depth += 1
                deepest = max(deepest, depth)
            elif char in "]}":
                depth -= 1
        return deepest

    rng = np.random.default_rng(0)
    alphabet = np.array(list('[]{}"\\a,:\n é'))
    for _ in range(3000):
        text = "".join(rng.choice(alphabet, size=int(rng.integers(0, 30))))
        assert json_depth(text) == walk(text), repr(text)


def test_each_estimator_writes_and_reads_its_own_state(learner):
    from coconcepts import PrototypeClassifier

    clf = learner.noun_classifier_
    again = PrototypeClassifier.from_dict(json.loads(json.dumps(clf.to_dict())))
    assert again.means_.tobytes() == clf.means_.tobytes()
    assert again.relevance_.tolist() == clf.relevance_.tolist()
    assert CoLearner.from_dict(learner.to_dict()).to_dict() == learner.to_dict()


# -- the text written (issue 26's cost: a model of CY101 written in C) -------------------------


def _structure(rng) -> dict:
    """Nested mappings and lists like a model's state, with floats of every size and sign."""
    floats = np.concatenate([rng.normal(size=200) * 10.0 ** rng.integers(-320, 308, 200),
                             [5e-324, -0.0, 0.0, 1e308, -2.2250738585072014e-308, 0.1, 1 / 3]])
    return {
        "kind": "CoLearner",
        "names": ["look__surf__0", "é\n\"", ""],
        "center": floats.tolist(),
        "rows": rng.normal(size=(4, 7)).tolist(),
        "mixed": [1, 2.5, True, None, "x", [3, 4], {"a": []}],
        "empty": {"list": [], "map": {}, "nested": [[], {}]},
        "counts": {"ball": {"hard": 3, "soft": 0}},
    }


def test_the_text_reads_back_to_the_same_bits():
    from coconcepts.data.model_file import json_text

    data = _structure(np.random.default_rng(0))
    back = json.loads(json_text(data))
    assert back == data
    assert np.array(back["center"]).tobytes() == np.array(data["center"]).tobytes()  # -0.0 kept too
    assert np.array(back["rows"]).tobytes() == np.array(data["rows"]).tobytes()


def test_the_text_is_json_dumps_with_each_flat_list_on_one_line():
    from coconcepts.data.model_file import json_text

    data = _structure(np.random.default_rng(1))
    text = json_text(data)
    # Mappings and lists of lists as indent=1 lays them out: where no list is flat, the same text.
    no_flat_lists = {"a": {"b": 1, "c": None, "d": {"e": "f"}}, "g": 2.5, "h": {}}
    assert json_text(no_flat_lists) == json.dumps(no_flat_lists, indent=1)
    # A flat list is json.dumps' one line.
    assert f' "center": {json.dumps(data["center"])},\n' in text
    assert f'\n  {json.dumps(data["rows"][0])},\n' in text
    # Otherwise only the white space differs (no string here holds a space).
    assert "".join(text.split()) == "".join(json.dumps(data, indent=1).split())


def test_the_text_writes_keys_as_json_does():
    from coconcepts.data.model_file import json_text

    data = {1: "one", 2.5: [1], None: {}, False: "no", "s": 0}
    assert json.loads(json_text(data)) == json.loads(json.dumps(data))


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), -float("inf")])
def test_the_text_refuses_what_json_has_no_number_for(bad):
    from coconcepts.data.model_file import json_text

    with pytest.raises(ValueError):
        json_text({"a": {"b": [[1.0, bad]]}})


def test_plain_copies_arrays_and_lists_as_plain_numbers():
    from coconcepts.data.model_file import plain

    state = {"f": np.array([0.1, -0.0]), "f32": np.array([0.1], dtype=np.float32), "i": np.arange(3),
             "b": np.array([True, False]), "o": np.array(["a", np.float64(2.0)], dtype=object),
             "l": [np.int64(3), 1.5], "t": (np.float64(2.5), "x")}
    out = plain(state)
    assert out == {"f": [0.1, -0.0], "f32": [float(np.float32(0.1))], "i": [0, 1, 2], "b": [True, False],
                   "o": ["a", 2.0], "l": [3, 1.5], "t": [2.5, "x"]}
    for values in out.values():
        assert all(type(value) in (float, int, bool, str) for value in values)
    assert json.dumps(out)
