"""``concepts/constraints.py`` checks parameters as scikit-learn's ``validate_parameter_constraints`` does:
the same verdict and the same words for every rule of every table, over values of every kind.
"""

from __future__ import annotations

import numpy as np
import pytest
from sklearn.utils import _param_validation as sk

from coconcepts import ParameterError
from coconcepts.concepts import constraints as light
from coconcepts.concepts.colearner_params import COLEARNER_CONSTRAINTS
from coconcepts.concepts.prototype_params import PROTOTYPE_CONSTRAINTS
from coconcepts.concepts.rgng.params import RGNG_CONSTRAINTS
from coconcepts.concepts.state_checks import COOCCURRENCE_PARAMS, RELEVANCE_PARAMS

TABLES = {
    "PrototypeClassifier": PROTOTYPE_CONSTRAINTS,
    "CoLearner": COLEARNER_CONSTRAINTS,
    "RobustGrowingNeuralGas": RGNG_CONSTRAINTS,
    "cooccurrence_params": COOCCURRENCE_PARAMS,
    **{f"relevance_params of {method!r}": table for method, table in RELEVANCE_PARAMS.items()},
}

VALUES = [
    None, True, False, np.True_, 0, 1, 2, 3, -1, 100, 101, 1000, 1001, 2**32, 0.0, 0.5, 1.0, 1.5, -0.5, 1e-320,
    1e100, 1e101, np.nan, np.inf, -np.inf, np.float64(0.2), np.int64(5), "std", "rgng", "auto", "paper", "",
    "evil", {}, {"a": 1}, [1, 2], (0.5, 0.5), np.array([0.5, 0.5]), np.random.default_rng(0),
    np.random.RandomState(0), object(),
]


def _scikit_learn(rule):
    """The scikit-learn constraint a rule of our tables stands for."""
    if isinstance(rule, light.StrOptions):
        return sk.StrOptions(rule.options)
    if isinstance(rule, light.Options):
        return sk.Options(rule.type, rule.options)
    if isinstance(rule, light.Interval):
        return sk.Interval(rule.type, rule.left, rule.right, closed=rule.closed)
    return rule


def _verdict(check, constraints, value):
    try:
        check(constraints, {"p": value}, "Caller")
    except (ParameterError, sk.InvalidParameterError) as exc:
        return str(exc)
    return "ok"


@pytest.mark.parametrize("table", TABLES)
def test_every_rule_gives_scikit_learns_verdict_in_its_words(table):
    for name, rules in TABLES[table].items():
        ours = {"p": rules}
        theirs = {"p": [_scikit_learn(rule) for rule in rules]}
        for value in VALUES:
            expected = _verdict(sk.validate_parameter_constraints, theirs, value)
            assert _verdict(light.validate_parameter_constraints, ours, value) == expected, (table, name, value)


def test_a_bad_parameter_is_a_parameter_error_naming_it_when_fitting():
    from coconcepts.concepts.prototype import PrototypeClassifier

    with pytest.raises(ParameterError, match=r"The 'variance_floor' parameter of PrototypeClassifier must be a float"):
        PrototypeClassifier(variance_floor=-1).fit(np.eye(4), ["a", "a", "b", "b"])


def test_an_unknown_rule_is_refused():
    with pytest.raises(ValueError, match="unknown constraint"):
        light.constraint_of("verbose")
