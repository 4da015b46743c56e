"""A model file edited by hand (or by an attacker) is checked at load as strictly as fitting
checks a model: parameters within their constraints, the state's own invariants (issue 23).

Each case edits the small fitted model of the conftest (three nouns of two objects, one axis),
then runs ``show`` and ``predict`` on it: one line naming the file and what is wrong, exit 1,
nothing written; and ``ask``, which would otherwise learn a lesson from it, refuses at start.
"""

from __future__ import annotations

import json

import pytest


def _edit(model_json, change) -> None:
    data = json.loads(model_json.read_text())
    change(data)
    model_json.write_text(json.dumps(data))


def _params(key, value):
    return lambda data: data["params"].__setitem__(key, value)


def _noun_classifier(key, value):
    return lambda data: data["noun_classifier"].__setitem__(key, value)


def _cooccurrence(noun, pole, value):
    return lambda data: data["cooccurrence"]["counts"][noun].__setitem__(pole, value)


def _same_name(data):
    data["features"]["names"][1] = data["features"]["names"][0]


def _many_centres(data):
    relevance = data["noun_classifier"]["relevance"]
    relevance["centres"] = relevance["centres"] * 1000
    relevance["centre_labels"] = relevance["centre_labels"] * 1000


def _first_scale(value):
    return lambda data: data["standardization"]["scale"].__setitem__(0, value)


CASES = {
    "unknown relevance key": (
        _params("relevance_params", {"evil": 1}),
        "relevance_params: unknown key 'evil' for relevance='rgng'",
    ),
    "endless clustering": (
        _params("relevance_params", {"max_iter": 1e9}),
        "The 'max_iter' parameter of relevance_params of relevance='rgng' must be an int in the range [1, 1000]",
    ),
    "endless clustering, an int": (
        _params("relevance_params", {"max_iter": 10**9}),
        "The 'max_iter' parameter of relevance_params of relevance='rgng' must be an int in the range [1, 1000]",
    ),
    "a billion centres": (
        _params("relevance_params", {"max_nodes": 10**9}),
        "The 'max_nodes' parameter of relevance_params of relevance='rgng' must be an int in the range [2, 100]",
    ),
    "a classifier's unknown key": (
        lambda data: data["noun_classifier"]["params"].__setitem__("relevance_params", {"evil": 1}),
        "relevance_params: unknown key 'evil'",
    ),
    "unknown co-occurrence key": (
        _params("cooccurrence_params", {"evil": 1}),
        "cooccurrence_params: unknown key 'evil' for the co-occurrence evidence",
    ),
    "a fractional count": (_noun_classifier("counts", [1.5, 2, 2]), "counts has a number that is not whole (1.5)"),
    "a negative co-occurrence count": (
        _cooccurrence("box", "hard", -3),
        "co-occurrence counts has a number that is negative",
    ),
    "a fractional co-occurrence count": (
        _cooccurrence("box", "hard", 0.5),
        "co-occurrence counts has a number that is not whole (0.5)",
    ),
    "more co-occurrences than objects": (
        _cooccurrence("ball", "soft", 7),
        "the co-occurrence counts give the noun 'ball' 8 objects on 'hard-soft', more than its 2",
    ),
    "a feature named twice": (_same_name, "the feature name 'visu_0' occurs twice"),
    "a thousand clusterings of centres": (_many_centres, "1000 relevance clusterings with 1000 sets of names"),
    "a scale of 1e-320": (_first_scale(1e-320), "standardization scale of feature 0 is 1e-320, below 1e-12"),
    "a classifier's scale of 1e-320": (
        lambda data: data["noun_classifier"]["scale"].__setitem__(0, 1e-320),
        "scale of feature 0 is 1e-320, below 1e-12 of its centre's size",
    ),
    "a count of 400 digits": (_noun_classifier("counts", [10**400, 2, 2]), "counts has a number beyond"),
}


@pytest.mark.parametrize("case", CASES)
def test_a_damaged_model_is_refused_at_load(tmp_path, h, tree, model_json, learn_csv, case):
    change, message = CASES[case]
    _edit(model_json, change)
    out = tmp_path / "predictions.csv"
    snapshot = tree()
    for command in (("show", model_json), ("predict", model_json, learn_csv, "-o", out)):
        line = h.error_line(h.invoke(*command))
        assert line.startswith(f"error: {model_json}: damaged coconcepts model ("), line
        assert message in line
    snapshot.assert_unchanged()


def test_a_lesson_surface_refuses_such_a_model_before_any_lesson(tmp_path, h, tree, model_json, learn_csv):
    _edit(model_json, _params("relevance_params", {"max_iter": 1e9}))
    snapshot = tree()
    line = h.error_line(h.invoke("ask", model_json, "--table", learn_csv, input="box\n" * 6))
    assert "The 'max_iter' parameter of relevance_params" in line
    snapshot.assert_unchanged()  # no lessons file, the model as it was


@pytest.mark.parametrize(
    "relevance_params",
    [{"threshold": 2.0, "max_iter": 5, "max_nodes": 4}, {"threshold": -1}, None],
)
def test_parameters_a_fit_accepts_load_again(tmp_path, h, learn_csv, relevance_params):
    from coconcepts import CoLearner, load_model, read_table

    table = read_table(learn_csv)
    model = CoLearner(relevance_params=relevance_params, random_state=0).fit(table.features, table.nouns, table.poles)
    model.save(tmp_path / "model.json")
    assert load_model(tmp_path / "model.json").get_params() == model.get_params()


def test_a_model_file_that_is_a_device_is_refused_without_reading_it(tmp_path, h, tree, learn_csv):
    snapshot = tree()
    line = h.error_line(h.invoke("predict", "/dev/zero", learn_csv, "-o", tmp_path / "predictions.csv"))
    assert line == (
        "error: /dev/zero: not a coconcepts model (is not a regular file (a device, a pipe or a socket), "
        "which a model file must be)"
    )
    snapshot.assert_unchanged()
