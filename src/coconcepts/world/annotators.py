"""Objects labelled by people: bodies drawn across the boundaries, poles given by annotators.

The paper's adjectives came from people, and people disagree near a boundary (is a 14 cm cup
tall?). With annotators (the ``icub`` sensor set, ``WorldParameters.label_model =
"annotators"``) an object's sizes, stiffness and contents are drawn over ranges that cross the
thresholds of :mod:`coconcepts.world.bodies`, and the share of annotators who call the object
by an axis' first pole is a logistic function of the physical quantity:

=============  ====================================  =========================================
axis           quantity x                             share calling it the first pole
=============  ====================================  =========================================
hard-soft      log10 of Young's modulus (Pa)          ``sigma((x - 6) / modulus_scale)``
noisy-silent   log10 of the loose contents' mass (kg)  ``sigma((x - log10 m0) / rattle_scale)``,
                                                      0 with nothing loose
tall-short     height (m)                             ``sigma((x - 0.13) / height_scale)``
thin-thick     width across the grasp (m)             ``sigma((0.06 - x) / width_scale)``
=============  ====================================  =========================================

``sigma`` is the logistic function. An object must carry the poles its blueprint names (the
learning objects keep Table I exactly, the test objects :data:`~.catalogue.TEST_MAKEUP`), so
each quantity is drawn from its pole's wide range and kept with the probability that an
annotator gives that pole (rejection sampling): the bodies of an axis' two poles overlap near
the threshold, and some objects are borderline, as real ones are. Round-edgy is the shape's.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError, VocabularyError
from .bodies import (
    BOX_DEPTH_RANGE_M,
    HARD_MODULUS_PA,
    ITEM_RANGES,
    MATERIAL_RANGES,
    TALL_HEIGHT_M,
    THIN_WIDTH_M,
    Blueprint,
    Contents,
    Material,
    ObjectSpec,
    assemble_object,
    draw_wall,
)

__all__ = ["ANNOTATED_RANGES", "Annotators", "annotator_share", "sample_annotated_object"]

#: The wide ranges each pole's quantity is drawn from before the annotators keep or reject it.
#: Each crosses the threshold, so that both poles of an axis occur on both sides of it.
ANNOTATED_RANGES = {
    "height_m": {"tall": (0.10, 0.22), "short": (0.04, 0.16)},
    "width_m": {"thin": (0.035, 0.075), "thick": (0.045, 0.10)},
    "modulus_pa": {"hard": (2e5, 1e10), "soft": (1.5e4, 5e6)},
    # noisy: 1-20 items of 0.2-5 g; silent: nothing loose, or (half the time) 1-4 light items
    "items": {"noisy": ((1, 20), (0.0002, 0.005)), "silent": ((1, 4), (0.0001, 0.0015))},
}
_MAX_DRAWS = 10_000


@dataclass(frozen=True)
class Annotators:
    """How sharply simulated annotators draw each boundary (the logistic's scale).

    Attributes
    ----------
    height_scale_m, width_scale_m : float
        Scale of the logistic in height and width (metres): at the threshold plus one scale,
        73% of the annotators say tall (thick).
    modulus_scale_decades : float
        Scale in decades of Young's modulus about 1 MPa.
    rattle_mass_kg : float
        Loose contents of this total mass are called noisy by half the annotators.
    rattle_scale_decades : float
        Scale in decades of the loose mass.
    """

    height_scale_m: float = 0.01
    width_scale_m: float = 0.005
    modulus_scale_decades: float = 0.25
    rattle_mass_kg: float = 0.002
    rattle_scale_decades: float = 0.3

    def __post_init__(self) -> None:
        for name in ("height_scale_m", "width_scale_m", "modulus_scale_decades", "rattle_mass_kg",
                     "rattle_scale_decades"):
            value = getattr(self, name)
            if not np.isfinite(value) or value <= 0:
                raise ParameterError(f"Annotators.{name} must be a positive number, not {value!r}")


def _sigma(z: float) -> float:
    return float(1.0 / (1.0 + np.exp(-z)))


def annotator_share(axis: str, quantity: float, annotators: Annotators) -> float:
    """The share of annotators who call a body of this ``quantity`` by ``axis``' first pole.

    ``quantity`` is the height or width in metres, Young's modulus in Pa, or the loose
    contents' total mass in kg (0: nothing loose, never noisy).

    Examples
    --------
    >>> round(annotator_share("tall-short", 0.14, Annotators()), 2)   # a 14 cm cup
    0.73
    >>> annotator_share("noisy-silent", 0.0, Annotators())
    0.0
    """
    a = annotators
    if axis == "tall-short":
        return _sigma((quantity - TALL_HEIGHT_M) / a.height_scale_m)
    if axis == "thin-thick":
        return _sigma((THIN_WIDTH_M - quantity) / a.width_scale_m)
    if axis == "hard-soft":
        return _sigma((np.log10(quantity) - np.log10(HARD_MODULUS_PA)) / a.modulus_scale_decades)
    if axis == "noisy-silent":
        if quantity <= 0:
            return 0.0
        return _sigma((np.log10(quantity) - np.log10(a.rattle_mass_kg)) / a.rattle_scale_decades)
    raise VocabularyError(f"annotators label hard-soft, noisy-silent, tall-short, thin-thick, not {axis!r}")


def _first(axis: str) -> str:
    return axis.split("-")[0]


def _kept(axis: str, pole: str, quantity: float, annotators: Annotators) -> float:
    """The share of annotators giving ``pole`` (0 to 1); a draw is kept with that probability."""
    share = annotator_share(axis, quantity, annotators)
    return share if pole == _first(axis) else 1.0 - share


def _draw(rng: np.random.Generator, object_id: str, draw, keep) -> tuple:
    """Draw until the annotators give the wanted poles (``keep`` returns their share)."""
    for _ in range(_MAX_DRAWS):
        value = draw()
        share = keep(value)
        if rng.random() < share:
            return value, share
    raise VocabularyError(f"{object_id}: no body in the ranges gets its poles from the annotators")


def _log_uniform(rng: np.random.Generator, low: float, high: float) -> float:
    return float(np.exp(rng.uniform(np.log(low), np.log(high))))


def _contents(rng: np.random.Generator, noisy: bool) -> Contents:
    if not noisy and rng.random() < 0.5:
        return Contents()
    (low_n, high_n), (low_m, high_m) = ANNOTATED_RANGES["items"]["noisy" if noisy else "silent"]
    return Contents(
        n_items=int(rng.integers(low_n, high_n + 1)),
        item_mass_kg=_log_uniform(rng, low_m, high_m),
        item_frequency_hz=float(rng.uniform(*ITEM_RANGES["frequency"])),
    )


def sample_annotated_object(blueprint: Blueprint, rng: np.random.Generator, annotators: Annotators) -> ObjectSpec:
    """Draw a body across the boundaries that the annotators call by ``blueprint``'s poles.

    Returns
    -------
    ObjectSpec
        With ``poles`` those of the blueprint and ``agreement`` the share of annotators who
        give each of them (1 on round-edgy).
    """
    poles, shape, oid = blueprint.poles, blueprint.noun, blueprint.object_id
    heights = ANNOTATED_RANGES["height_m"][poles["tall-short"]]
    widths = ANNOTATED_RANGES["width_m"][poles["thin-thick"]]
    agreement: dict[str, float] = {}
    if shape == "ball":
        low, high = max(heights[0], widths[0]), min(heights[1], widths[1])
        if low >= high:
            raise VocabularyError(f"{oid}: no ball is both {poles['tall-short']} and {poles['thin-thick']}")

        def both(d: float) -> float:
            return _kept("tall-short", poles["tall-short"], d, annotators) * _kept(
                "thin-thick", poles["thin-thick"], d, annotators
            )

        width, _ = _draw(rng, oid, lambda: float(rng.uniform(low, high)), both)
        height = depth = width
        agreement["tall-short"] = _kept("tall-short", poles["tall-short"], width, annotators)
        agreement["thin-thick"] = _kept("thin-thick", poles["thin-thick"], width, annotators)
    else:
        width, agreement["thin-thick"] = _draw(
            rng, oid, lambda: float(rng.uniform(*widths)),
            lambda w: _kept("thin-thick", poles["thin-thick"], w, annotators),
        )
        height, agreement["tall-short"] = _draw(
            rng, oid, lambda: float(rng.uniform(*heights)),
            lambda h: _kept("tall-short", poles["tall-short"], h, annotators),
        )
        depth = float(rng.uniform(*BOX_DEPTH_RANGE_M)) if shape == "box" else width
    modulus, agreement["hard-soft"] = _draw(
        rng, oid, lambda: _log_uniform(rng, *ANNOTATED_RANGES["modulus_pa"][poles["hard-soft"]]),
        lambda e: _kept("hard-soft", poles["hard-soft"], e, annotators),
    )
    noisy = poles["noisy-silent"] == "noisy"
    contents, agreement["noisy-silent"] = _draw(
        rng, oid, lambda: _contents(rng, noisy),
        lambda c: _kept("noisy-silent", poles["noisy-silent"], c.n_items * c.item_mass_kg, annotators),
    )
    # The material is what its stiffness makes it: a shell above 1 MPa, foam or rubber below,
    # whatever the annotators called it.
    physically_hard = modulus >= HARD_MODULUS_PA
    kind = MATERIAL_RANGES["hard" if physically_hard else "soft"]
    material = Material(
        youngs_modulus_pa=modulus,
        density_kg_m3=float(rng.uniform(*kind["density"])),
        loss_factor=_log_uniform(rng, *kind["loss"]),
    )
    hollow = physically_hard or contents.n_items > 0 or shape == "cup"
    wall = draw_wall(rng, physically_hard, hollow, (width, depth, height))
    agreement["round-edgy"] = 1.0
    order = {axis: agreement[axis] for axis in poles}
    return assemble_object(blueprint, (width, depth, height), wall, material, contents, agreement=order)
