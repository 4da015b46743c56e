"""Test objects like the learning ones (``WorldParameters.test_makeup``, ``icub``'s since 25
December 2026): each noun's five test objects take the poles of its learning objects, spread
evenly over them; ``ideal`` and ``kinect`` keep the test objects of ``TEST_MAKEUP``."""

from __future__ import annotations

from collections import Counter
from dataclasses import replace

import pytest

from coconcepts.errors import ParameterError
from coconcepts.experiments.pipeline import world_parameters
from coconcepts.world import SENSOR_SETS, TEST_MAKEUP, WorldParameters, make_catalogue, object_blueprints
from coconcepts.world.catalogue import TEST_MAKEUPS

AXES = ("hard-soft", "noisy-silent", "tall-short", "thin-thick")
ICUB = SENSOR_SETS["icub"]
AS_LEARNING = ICUB
VARIED = replace(ICUB, test_makeup="varied")


def _combination(blueprint) -> tuple[str, ...]:
    return tuple(blueprint.poles[axis] for axis in AXES)


def test_icub_s_test_objects_are_as_learning_the_others_test_makeup():
    assert WorldParameters().test_makeup == "varied" and TEST_MAKEUPS == ("varied", "as_learning")
    assert {name: p.test_makeup for name, p in SENSOR_SETS.items()} == {
        "ideal": "varied", "kinect": "varied", "icub": "as_learning"}
    assert object_blueprints() == object_blueprints("varied")
    test = [b for b in object_blueprints() if b.split == "test"]
    assert [(b.noun, *_combination(b)) for b in test] == list(TEST_MAKEUP)


@pytest.mark.parametrize("seed", [0, 3])
def test_the_learning_objects_are_the_same_with_either_test_makeup(seed):
    # the same streams, the same bodies: the learning objects of either make-up are identical
    varied, as_learning = make_catalogue(seed, VARIED), make_catalogue(seed, AS_LEARNING)
    assert [s for s in varied if s.split == "learn"] == [s for s in as_learning if s.split == "learn"]
    assert [s.object_id for s in varied] == [s.object_id for s in as_learning]


def test_every_as_learning_test_object_is_some_learning_object_of_its_noun():
    blueprints = object_blueprints("as_learning")
    learning = {(b.noun, _combination(b)) for b in blueprints if b.split == "learn"}
    test = [b for b in blueprints if b.split == "test"]
    assert len(test) == 20 and Counter(b.noun for b in test) == dict.fromkeys(("box", "cylinder", "cup", "ball"), 5)
    for blueprint in test:
        assert (blueprint.noun, _combination(blueprint)) in learning
        assert blueprint.poles["round-edgy"] == ("edgy" if blueprint.noun == "box" else "round")


def test_the_rule_and_the_proportions_it_keeps():
    blueprints = object_blueprints("as_learning")
    for noun in ("box", "cylinder", "cup", "ball"):
        learn = [_combination(b) for b in blueprints if b.split == "learn" and b.noun == noun]
        test = [_combination(b) for b in blueprints if b.split == "test" and b.noun == noun]
        # test object j takes learning object floor((2j+1)L/10)
        assert test == [learn[(2 * j + 1) * len(learn) // 10] for j in range(5)]
        for index in range(len(AXES)):
            first = AXES[index].split("-")[0]
            share_learn = sum(c[index] == first for c in learn) / len(learn)
            count_test = sum(c[index] == first for c in test)
            # the nearest whole count to five times the learning share (a half either way)
            assert abs(count_test - 5 * share_learn) <= 0.5
            assert abs(count_test / 5 - share_learn) <= 0.1 + 1e-12


def test_the_annotated_as_learning_objects_carry_their_blueprints_poles():
    for seed in (0, 1):
        catalogue = make_catalogue(seed, AS_LEARNING)
        blueprints = object_blueprints("as_learning")
        assert [dict(s.poles) for s in catalogue] == [b.poles for b in blueprints]


def test_an_unknown_test_makeup_is_one_clear_error():
    with pytest.raises(ParameterError, match="test_makeup must be one of 'varied', 'as_learning', not 'same'"):
        object_blueprints("same")
    with pytest.raises(ParameterError, match="test_makeup"):
        make_catalogue(0, replace(ICUB, test_makeup="same"))


def test_the_field_round_trips_through_a_world_override():
    parameters = world_parameters("icub", {"test_makeup": "varied"})
    assert parameters == VARIED and parameters.test_makeup == "varied"
    assert replace(parameters, test_makeup="as_learning") == ICUB
    assert world_parameters("icub", {"test_makeup": "as_learning"}) == ICUB
    assert world_parameters("kinect", {"test_makeup": "as_learning"}).test_makeup == "as_learning"
