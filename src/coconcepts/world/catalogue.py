"""The 40 objects of the simulated world: which nouns and poles they carry.

Every object has a noun (its shape: box, cylinder, cup = open cylinder with a cavity, ball =
sphere) and one pole on each of the five axes; :mod:`coconcepts.world.bodies` draws a physical
body for it from which those poles follow.

**Learning objects (20)** have exactly the counts of Table I (read from the package's
``paper_tables.json``). For a noun with ``n`` objects and ``k`` of them carrying an axis'
first pole, the first pole goes to the noun's *first* ``k`` objects on the material and content
axes (hard-soft, noisy-silent) and to its *last* ``k`` objects on the size axes (tall-short,
thin-thick). So rattles are hard containers, and the soft, tall and thin cylinders are the
same few foam rods, as in a real collection; round-edgy follows from the shape. The result:

=============  ==========================================================================
box_01-02      hard noisy short thick edgy
box_03         hard silent short thick edgy
box_04         hard silent short thin edgy
cylinder_01-02 hard noisy short thick round
cylinder_03    hard silent short thin round
cylinder_04-05 hard silent tall thin round
cylinder_06    soft silent tall thin round
cup_01-04      hard noisy short thick round
ball_01        hard noisy short thick round
ball_02        hard silent short thick round
ball_03-05     soft silent short thick round
ball_06        soft silent short thin round
=============  ==========================================================================

**Test objects (20)**, five of each noun (``TEST_MAKEUP``), numbered on from the learning
ones. Every pole occurs, and some objects are of kinds never or rarely seen in learning: a
tall box, a soft box, a soft and a short thin cylinder, a tall cup, a silent cup, a soft thin
cup, a soft noisy ball and a thin noisy ball:

=============  ==========================================================================
box_05         hard noisy short thick edgy
box_06         hard silent short thin edgy
box_07         hard silent tall thin edgy
box_08         soft silent short thick edgy
box_09         hard noisy short thin edgy
cylinder_07    hard noisy tall thin round
cylinder_08    hard silent short thick round
cylinder_09    soft silent tall thin round
cylinder_10    hard noisy short thick round
cylinder_11    soft silent short thin round
cup_05-06      hard noisy short thick round
cup_07         hard noisy tall thick round
cup_08         hard silent short thick round
cup_09         soft noisy short thin round
ball_07        hard silent short thick round
ball_08, 11    soft silent short thick round
ball_09        soft noisy short thick round
ball_10        hard noisy short thin round
=============  ==========================================================================

In all: hard 13 / soft 7, noisy 10 / silent 10, tall 4 / short 16, thin 8 / thick 12,
round 15 / edgy 5. No ball is tall: a ball 13 cm high would be 13 cm wide, beyond the hand.

**Test objects like the learning ones** (``WorldParameters.test_makeup = "as_learning"``, a
probe, off by default). The paper's 40 objects were "arbitrarily divided into two equal
groups" (Sect. III), so its test objects come from the same collection as its learning ones.
With this probe each noun's five test objects take the poles of that noun's learning objects
(Table I's assignment above): test object ``j`` (0-4) of a noun with ``L`` learning objects
takes those of the noun's learning object ``floor((2 j + 1) L / 10)`` (0-based), the centres
of five equal slices of its list. With ``L = 4`` that is its learning objects 1, 2, 3, 3, 4
(1-based; the third twice); with ``L = 6``, 1, 2, 4, 5, 6 (the third left out). On every axis
the count of a pole among a noun's five test objects is then the nearest whole number to five
times its Table I share (for a share of one half: two or three), so each test proportion lies
within 0.1 of the noun's learning one (box noisy 2/5 against 2/4, cylinder tall 3/5 against
3/6; every other within 0.067). The bodies are drawn afresh, from the same streams:

=============  ==========================================================================
box_05-06      hard noisy short thick edgy
box_07-08      hard silent short thick edgy
box_09         hard silent short thin edgy
cylinder_07-08 hard noisy short thick round
cylinder_09-10 hard silent tall thin round
cylinder_11    soft silent tall thin round
cup_05-09      hard noisy short thick round
ball_07        hard noisy short thick round
ball_08        hard silent short thick round
ball_09-10     soft silent short thick round
ball_11        soft silent short thin round
=============  ==========================================================================

In all: hard 16 / soft 4, noisy 10 / silent 10, tall 3 / short 17, thin 5 / thick 15, round 15
/ edgy 5 (the learning objects: hard 15 / soft 5, noisy 9 / silent 11, tall 3 / short 17,
thin 6 / thick 14, round 16 / edgy 4).
"""

from __future__ import annotations

import numpy as np

from ..data.paper import paper_tables
from ..errors import ParameterError, VocabularyError
from .annotators import sample_annotated_object
from .bodies import Blueprint, ObjectSpec, sample_object, shape_pole
from .parameters import WorldParameters
from .variety import add_handle, vary_shape

__all__ = ["TEST_MAKEUP", "TEST_MAKEUPS", "make_catalogue", "object_blueprints", "object_seed"]

#: The axes whose first pole goes to a noun's first objects (the others: to its last ones).
_LEADING_AXES = ("hard-soft", "noisy-silent")

#: The 20 test objects: noun and the poles of hard-soft, noisy-silent, tall-short, thin-thick.
TEST_MAKEUP: tuple[tuple[str, str, str, str, str], ...] = (
    ("box", "hard", "noisy", "short", "thick"),
    ("box", "hard", "silent", "short", "thin"),
    ("box", "hard", "silent", "tall", "thin"),
    ("box", "soft", "silent", "short", "thick"),
    ("box", "hard", "noisy", "short", "thin"),
    ("cylinder", "hard", "noisy", "tall", "thin"),
    ("cylinder", "hard", "silent", "short", "thick"),
    ("cylinder", "soft", "silent", "tall", "thin"),
    ("cylinder", "hard", "noisy", "short", "thick"),
    ("cylinder", "soft", "silent", "short", "thin"),
    ("cup", "hard", "noisy", "short", "thick"),
    ("cup", "hard", "noisy", "short", "thick"),
    ("cup", "hard", "noisy", "tall", "thick"),
    ("cup", "hard", "silent", "short", "thick"),
    ("cup", "soft", "noisy", "short", "thin"),
    ("ball", "hard", "silent", "short", "thick"),
    ("ball", "soft", "silent", "short", "thick"),
    ("ball", "soft", "noisy", "short", "thick"),
    ("ball", "hard", "noisy", "short", "thin"),
    ("ball", "soft", "silent", "short", "thick"),
)
_TEST_AXES = ("hard-soft", "noisy-silent", "tall-short", "thin-thick")

#: The values of ``WorldParameters.test_makeup``: ``TEST_MAKEUP``, or test objects that take
#: their noun's learning objects' poles (a probe; see the module's docstring).
TEST_MAKEUPS = ("varied", "as_learning")
#: How many test objects each noun has.
_TESTS_PER_NOUN = 5


def _axis_names(tables: dict) -> list[str]:
    return [f"{first}-{second}" for first, second in tables["axes"]]


def _learning_poles(tables: dict, noun: str, n_objects: int) -> list[dict[str, str]]:
    counts = tables["table_I_counts"][noun]
    poles: list[dict[str, str]] = [{} for _ in range(n_objects)]
    for first, second in tables["axes"]:
        axis, k = f"{first}-{second}", int(counts[first])
        if k + int(counts[second]) != n_objects:
            raise VocabularyError(f"Table I: {noun}'s {axis} counts do not add up to {n_objects}")
        if axis == "round-edgy":
            # The shape decides; Table I must agree with it rather than the other way round.
            pole = shape_pole(noun)
            if int(counts[pole]) != n_objects:
                raise VocabularyError(f"Table I: not every {noun} is {pole}, as its shape is")
            chosen = range(n_objects) if pole == first else range(0)
        elif axis in _LEADING_AXES:
            chosen = range(k)
        else:
            chosen = range(n_objects - k, n_objects)
        for index in range(n_objects):
            poles[index][axis] = first if index in chosen else second
    return poles


def _as_learning_makeup(tables: dict) -> list[tuple[str, ...]]:
    """Five test objects per noun taking the poles of its learning objects ``floor((2j+1)L/10)``."""
    makeup = []
    for noun in tables["nouns"]:
        n_learning = int(tables["learning_objects_per_noun"][noun])
        learning = _learning_poles(tables, noun, n_learning)
        for j in range(_TESTS_PER_NOUN):
            poles = learning[(2 * j + 1) * n_learning // (2 * _TESTS_PER_NOUN)]
            makeup.append((noun, *[poles[axis] for axis in _TEST_AXES]))
    return makeup


def object_blueprints(test_makeup: str = "varied") -> tuple[Blueprint, ...]:
    """The 40 objects' words: 20 learning objects (Table I exactly), then 20 test objects.

    Parameters
    ----------
    test_makeup : {"varied", "as_learning"}
        ``"varied"``: the test objects of ``TEST_MAKEUP``; ``"as_learning"`` (a probe): each
        noun's five take the poles of its learning objects (see the module's docstring).

    Returns
    -------
    tuple of Blueprint of length 40
        Learning objects noun by noun (box_01-04, cylinder_01-06, cup_01-04, ball_01-06),
        then the test objects (box_05-09, cylinder_07-11, cup_05-09, ball_07-11).

    Raises
    ------
    ParameterError
        For an unknown ``test_makeup``.

    Examples
    --------
    >>> blueprints = object_blueprints()
    >>> len(blueprints), blueprints[0].object_id, blueprints[0].poles["hard-soft"]
    (40, 'box_01', 'hard')
    """
    if test_makeup not in TEST_MAKEUPS:
        raise ParameterError(f"test_makeup must be one of {', '.join(map(repr, TEST_MAKEUPS))}, not {test_makeup!r}")
    tables = paper_tables()
    axes = _axis_names(tables)
    result: list[Blueprint] = []
    numbers = dict.fromkeys(tables["nouns"], 0)
    for noun in tables["nouns"]:
        for poles in _learning_poles(tables, noun, int(tables["learning_objects_per_noun"][noun])):
            numbers[noun] += 1
            result.append(Blueprint(f"{noun}_{numbers[noun]:02d}", noun, "learn", poles))
    makeup = TEST_MAKEUP if test_makeup == "varied" else _as_learning_makeup(tables)
    for noun, *test_poles in makeup:
        poles = dict(zip(_TEST_AXES, test_poles, strict=True))
        poles["round-edgy"] = shape_pole(noun)
        numbers[noun] += 1
        result.append(Blueprint(f"{noun}_{numbers[noun]:02d}", noun, "test",
                                {axis: poles[axis] for axis in axes}))
    return tuple(result)


def make_catalogue(seed: int = 0, parameters: WorldParameters | None = None) -> tuple[ObjectSpec, ...]:
    """The 40 objects with bodies drawn from ``seed``.

    With ``parameters.label_model == "annotators"`` (the ``icub`` set) the bodies are drawn
    across the thresholds and simulated annotators give the poles
    (:func:`~coconcepts.world.annotators.sample_annotated_object`); by default the poles follow
    from the bodies by the thresholds (:func:`~coconcepts.world.bodies.sample_object`). Either
    way each object carries its blueprint's poles: Table I exactly, and ``TEST_MAKEUP`` (or,
    with ``parameters.test_makeup == "as_learning"``, its noun's learning objects' poles).

    Object ``i`` (in :func:`object_blueprints` order) draws its body from
    ``numpy.random.SeedSequence(seed).spawn(40)[i].spawn(2)[0]``; the sensors use the second
    child, so a body does not change when a sensor model does.

    Parameters
    ----------
    seed : int
        Non-negative.
    parameters : WorldParameters, optional
        The world; only its ``label_model``, ``annotators``, ``shape_variety``,
        ``cup_handles`` and ``test_makeup`` matter here (with ``shape_variety`` each object's form is drawn after
        its body, from the same stream, by :func:`~coconcepts.world.variety.vary_shape`; with
        ``cup_handles`` a mug's handle after that, by
        :func:`~coconcepts.world.variety.add_handle`).

    Returns
    -------
    tuple of ObjectSpec of length 40

    Examples
    --------
    >>> catalogue = make_catalogue(seed=3)
    >>> sum(spec.split == "learn" for spec in catalogue)
    20
    """
    label_model = "threshold" if parameters is None else parameters.label_model
    if label_model == "threshold":
        def draw(blueprint, rng):
            return sample_object(blueprint, rng)
    elif label_model == "annotators":
        def draw(blueprint, rng):
            return sample_annotated_object(blueprint, rng, parameters.annotators)
    else:
        raise ParameterError(f"label_model must be 'threshold' or 'annotators', not {label_model!r}")
    variety = parameters is not None and parameters.shape_variety
    handles = parameters is not None and parameters.cup_handles
    catalogue = []
    makeup = "varied" if parameters is None else parameters.test_makeup
    for index, blueprint in enumerate(object_blueprints(makeup)):
        rng = np.random.default_rng(object_seed(seed, index, 0))
        spec = draw(blueprint, rng)
        # The form is drawn after the body, from the same stream: the body stays as it was.
        spec = vary_shape(spec, rng) if variety else spec
        # A mug's handle last of all (a probe): its other draws stay as they were.
        catalogue.append(add_handle(spec, rng, parameters.cup_handle_yaw_rad) if handles else spec)
    return tuple(catalogue)


def object_seed(seed: int, index: int, stream: int) -> np.random.SeedSequence:
    """``SeedSequence(seed).spawn(...)[index].spawn(...)[stream]``, without spawning state."""
    return np.random.SeedSequence(seed, spawn_key=(index, stream))
