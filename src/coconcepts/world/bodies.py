"""The physical body behind each object, and the thresholds its poles follow from.

The poles are not stickers: each object gets a sampled body from which every pole follows by a
documented threshold, and the sensor models only ever see the body.

=============  ==========================================================================
axis           the physics it follows from
=============  ==========================================================================
hard-soft      Young's modulus: hard at or above ``HARD_MODULUS_PA`` (1 MPa). Hard bodies
               are hollow shells of plastic, wood, card, metal or ceramic (E log-uniform in
               0.1-10 GPa, density 500-2500 kg/m³, loss factor 0.005-0.05, wall 1.5-4 mm);
               soft ones are foam (E log-uniform in 15-150 kPa, density 25-120 kg/m³, loss
               factor 0.15-0.5), solid unless they must hold something (a cup, or loose
               contents: wall 6-12 mm).
noisy-silent   Loose contents: a noisy body holds 4-20 loose items of 0.5-5 g each (beads,
               pebbles, coins; their own click at 2.5-7 kHz) that rattle when shaken; a
               silent one holds nothing loose.
tall-short     Height: tall at or above ``TALL_HEIGHT_M`` (0.13 m); tall heights are drawn in
               0.15-0.22 m, short ones in 0.04-0.11 m.
thin-thick     Width (across the grasp, the robot's y): thin below ``THIN_WIDTH_M`` (0.06 m);
               thin widths are drawn in 0.035-0.055 m, thick ones in 0.065-0.10 m. A
               cylinder's, cup's or ball's width is its (outer) diameter; a ball's height is
               its diameter too; a box's depth is drawn in 0.05-0.12 m.
round-edgy     Shape: a box is edgy, a cylinder, cup or ball round.
=============  ==========================================================================

The gaps between the drawn ranges (0.11-0.15 m, 0.055-0.065 m) are what a person labelling the
objects would leave: nobody calls a 12.9 cm can short and a 13.1 cm one tall. Walls are at
most a fifth of the smallest extent; the mass is the material's (the walls' volume times the
density) plus the contents'.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from itertools import pairwise

import numpy as np

from ..errors import VocabularyError
from .handles import Handle

__all__ = [
    "BOX_DEPTH_RANGE_M",
    "HARD_MODULUS_PA",
    "ITEM_RANGES",
    "MATERIAL_RANGES",
    "TALL_HEIGHT_M",
    "THIN_WIDTH_M",
    "Blueprint",
    "Contents",
    "Material",
    "ObjectSpec",
    "assemble_object",
    "body_mass",
    "draw_wall",
    "physical_poles",
    "sample_object",
    "shape_pole",
]

HARD_MODULUS_PA = 1e6
TALL_HEIGHT_M = 0.13
THIN_WIDTH_M = 0.06
_HEIGHT_RANGES = {"tall": (0.15, 0.22), "short": (0.04, 0.11)}
_WIDTH_RANGES = {"thin": (0.035, 0.055), "thick": (0.065, 0.10)}
BOX_DEPTH_RANGE_M = _BOX_DEPTH_RANGE = (0.05, 0.12)
_HARD = {"modulus": (1e8, 1e10), "density": (500.0, 2500.0), "loss": (0.005, 0.05),
         "wall": (0.0015, 0.004)}
_SOFT = {"modulus": (1.5e4, 1.5e5), "density": (25.0, 120.0), "loss": (0.15, 0.5),
         "wall": (0.006, 0.012)}
ITEM_RANGES = _ITEMS = {"count": (4, 20), "mass": (0.0005, 0.005), "frequency": (2500.0, 7000.0)}
#: The hard and the soft materials' ranges (modulus, density, loss factor, wall).
MATERIAL_RANGES = {"hard": _HARD, "soft": _SOFT}


@dataclass(frozen=True)
class Material:
    """What a body is made of.

    Attributes
    ----------
    youngs_modulus_pa : float
        Stiffness; hard-soft follows from it (``HARD_MODULUS_PA``).
    density_kg_m3 : float
        Mass per volume of the material.
    loss_factor : float
        Fraction of vibration energy lost per radian (damping of the wall's ringing); also the
        fraction of a held indentation force that relaxes away.
    """

    youngs_modulus_pa: float
    density_kg_m3: float
    loss_factor: float


@dataclass(frozen=True)
class Contents:
    """Loose items inside a body (none for a silent one).

    Attributes
    ----------
    n_items : int
        How many loose items; 0 for none.
    item_mass_kg : float
        Mass of one item.
    item_frequency_hz : float
        The resonance of an item's own click when it hits something.
    """

    n_items: int = 0
    item_mass_kg: float = 0.0
    item_frequency_hz: float = 0.0


@dataclass(frozen=True)
class Blueprint:
    """The words of one object, before a body is drawn for it.

    Attributes
    ----------
    object_id : str
        Unique over both splits (``"box_01"``).
    noun : str
        One of box, cylinder, cup, ball; also the body's shape.
    split : {"learn", "test"}
    poles : mapping of str to str
        Axis (``"hard-soft"``) to pole, for all five axes.
    """

    object_id: str
    noun: str
    split: str
    poles: Mapping[str, str]


@dataclass(frozen=True)
class ObjectSpec:
    """One object's words and its latent physical body.

    Attributes
    ----------
    object_id, noun, split : str
        Id (``"box_01"``), noun, and ``"learn"`` or ``"test"``.
    poles : mapping of str to str
        Axis (``"hard-soft"``) to pole; equal to :func:`physical_poles` of the body.
    shape : {"box", "cylinder", "cup", "ball"}
        The geometry; a cup is an open cylinder whose cavity goes down to a bottom of
        thickness ``wall_m``.
    width_m, depth_m, height_m : float
        Outer extents along the object's own y (across the grasp), x (away from the robot) and
        z, metres; for round shapes width and depth are the diameter.
    wall_m : float or None
        Wall thickness of a hollow body; ``None`` for a solid one.
    material : Material
        The body's material.
    contents : Contents
        Loose items inside.
    mass_kg : float
        Body plus contents.
    agreement : mapping of str to float
        With simulated annotators (:mod:`coconcepts.world.annotators`): per axis, the share of
        annotators who would give the object its pole (1/2: a borderline object); empty when
        the poles follow from the thresholds.
    variant : str
        The form drawn by :mod:`coconcepts.world.variety` (``"bottle"``, ``"tapered"``, ...);
        empty for the primitive shape.
    profile : tuple of (height, radius) pairs, or None
        A cylinder's or cup's outer radius at knots of height from 0 to ``height_m``, linear
        between them (metres); None: straight, of radius ``width_m / 2``. A squashed ball is
        an ellipsoid of horizontal diameter ``width_m`` and vertical ``height_m``.
    handle : Handle or None
        A mug's handle (``WorldParameters.cup_handles``); None: none. The extents above are
        the body's without it.
    """

    object_id: str
    noun: str
    split: str
    poles: Mapping[str, str]
    shape: str
    width_m: float
    depth_m: float
    height_m: float
    wall_m: float | None
    material: Material
    contents: Contents
    mass_kg: float
    agreement: Mapping[str, float] = field(default_factory=dict)
    variant: str = ""
    profile: tuple[tuple[float, float], ...] | None = None
    handle: Handle | None = None


def shape_pole(shape: str) -> str:
    """The round-edgy pole of a shape: a box is edgy, the others round."""
    return "edgy" if shape == "box" else "round"


def _log_uniform(rng: np.random.Generator, low: float, high: float) -> float:
    return float(np.exp(rng.uniform(np.log(low), np.log(high))))


def _body_volume(shape: str, width: float, depth: float, height: float, wall: float | None
                 ) -> float:
    """Volume of material (not of the enclosed air) of a body, m³."""
    radius = width / 2
    outer = {"box": width * depth * height, "cylinder": np.pi * radius**2 * height,
             "cup": np.pi * radius**2 * height, "ball": 4 / 3 * np.pi * radius**3}[shape]
    if wall is None:
        return float(outer)
    inner_radius = radius - wall
    inner = {
        "box": (width - 2 * wall) * (depth - 2 * wall) * (height - 2 * wall),
        "cylinder": np.pi * inner_radius**2 * (height - 2 * wall),
        "cup": np.pi * inner_radius**2 * (height - wall),  # open at the top
        "ball": 4 / 3 * np.pi * inner_radius**3,
    }[shape]
    return float(outer - inner)


def _frustum(z0: float, r0: float, z1: float, r1: float) -> float:
    return float(np.pi * (z1 - z0) * (r0**2 + r0 * r1 + r1**2) / 3)


def _profile_volume(spec: ObjectSpec) -> float:
    """Material volume of a varied body (:mod:`coconcepts.world.variety`), m³: the outer
    volume less the cavity, a hollow profile's inner surface lying one wall inside."""
    wall = spec.wall_m
    if spec.shape == "ball":
        outer = np.pi / 6 * spec.width_m**2 * spec.height_m
        if wall is None:
            return float(outer)
        return float(outer - np.pi / 6 * (spec.width_m - 2 * wall) ** 2 * (spec.height_m - 2 * wall))
    if spec.shape == "box":
        return _body_volume("box", spec.width_m, spec.depth_m, spec.height_m, wall)
    knots = spec.profile or ((0.0, spec.width_m / 2), (spec.height_m, spec.width_m / 2))
    pieces = list(pairwise(knots))
    outer = sum(_frustum(z0, r0, z1, r1) for (z0, r0), (z1, r1) in pieces)
    if wall is None:
        return outer
    # The cavity: from one wall up (to one wall below the top, or the open rim of a cup).
    top = spec.height_m if spec.shape == "cup" else spec.height_m - wall
    heights, radii = zip(*knots, strict=True)
    cut = sorted({wall, top, *(z for z in heights if wall < z < top)})
    inner = [max(float(np.interp(z, heights, radii)) - wall, 0.0) for z in cut]
    cavity = sum(_frustum(z0, r0, z1, r1) for (z0, r0), (z1, r1) in pairwise(zip(cut, inner, strict=True)))
    return float(outer - cavity)


def body_mass(spec: ObjectSpec) -> float:
    """The mass of ``spec``'s body (its material's volume times its density, a handle's
    included) plus its contents, kg."""
    if spec.variant:
        volume = _profile_volume(spec)
    else:
        volume = _body_volume(spec.shape, spec.width_m, spec.depth_m, spec.height_m, spec.wall_m)
    if spec.handle is not None:
        volume += spec.handle.volume_m3
    return float(spec.material.density_kg_m3 * volume + spec.contents.n_items * spec.contents.item_mass_kg)


def sample_object(blueprint: Blueprint, rng: np.random.Generator) -> ObjectSpec:
    """Draw a physical body whose poles are those of ``blueprint``.

    Parameters
    ----------
    blueprint : Blueprint
        The object's words.
    rng : numpy.random.Generator
        The only source of randomness.

    Returns
    -------
    ObjectSpec
        With ``physical_poles(spec) == blueprint.poles``.
    """
    poles, shape = blueprint.poles, blueprint.noun
    low_h, high_h = _HEIGHT_RANGES[poles["tall-short"]]
    low_w, high_w = _WIDTH_RANGES[poles["thin-thick"]]
    if shape == "ball":
        # A ball's height is its width: draw the diameter where both ranges allow it.
        low, high = max(low_h, low_w), min(high_h, high_w)
        if low >= high:
            raise VocabularyError(f"{blueprint.object_id}: no ball is both "
                                  f"{poles['tall-short']} and {poles['thin-thick']}")
        width = height = depth = float(rng.uniform(low, high))
    else:
        width, height = float(rng.uniform(low_w, high_w)), float(rng.uniform(low_h, high_h))
        depth = float(rng.uniform(*_BOX_DEPTH_RANGE)) if shape == "box" else width
    hard, noisy = poles["hard-soft"] == "hard", poles["noisy-silent"] == "noisy"
    kind = _HARD if hard else _SOFT
    material = Material(
        youngs_modulus_pa=_log_uniform(rng, *kind["modulus"]),
        density_kg_m3=float(rng.uniform(*kind["density"])),
        loss_factor=_log_uniform(rng, *kind["loss"]),
    )
    wall = draw_wall(rng, hard, hard or noisy or shape == "cup", (width, depth, height))
    contents = Contents()
    if noisy:
        contents = Contents(
            n_items=int(rng.integers(_ITEMS["count"][0], _ITEMS["count"][1] + 1)),
            item_mass_kg=_log_uniform(rng, *_ITEMS["mass"]),
            item_frequency_hz=float(rng.uniform(*_ITEMS["frequency"])),
        )
    return assemble_object(blueprint, (width, depth, height), wall, material, contents)


def draw_wall(rng: np.random.Generator, hard: bool, hollow: bool, extents: tuple[float, float, float]
              ) -> float | None:
    """A hollow body's wall (a hard shell's or a soft container's range), at most a fifth of
    the smallest extent; None (and no draw) for a solid body."""
    if not hollow:
        return None
    kind = _HARD if hard else _SOFT
    return min(float(rng.uniform(*kind["wall"])), 0.2 * min(extents))


def assemble_object(blueprint: Blueprint, extents: tuple[float, float, float], wall: float | None,
                    material: Material, contents: Contents, **extra) -> ObjectSpec:
    """The :class:`ObjectSpec` of drawn extents (width, depth, height), wall, material and
    contents: the mass is the material's volume times its density plus the contents'."""
    width, depth, height = extents
    mass = material.density_kg_m3 * _body_volume(blueprint.noun, width, depth, height, wall)
    mass += contents.n_items * contents.item_mass_kg
    return ObjectSpec(
        object_id=blueprint.object_id, noun=blueprint.noun, split=blueprint.split,
        poles=dict(blueprint.poles), shape=blueprint.noun, width_m=width, depth_m=depth,
        height_m=height, wall_m=wall, material=material, contents=contents, mass_kg=float(mass),
        **extra,
    )


def physical_poles(spec: ObjectSpec) -> dict[str, str]:
    """The poles that follow from a body by the documented thresholds.

    Examples
    --------
    >>> from coconcepts.world import make_catalogue
    >>> spec = make_catalogue(seed=0)[0]
    >>> physical_poles(spec) == dict(spec.poles)
    True
    """
    return {
        "hard-soft": "hard" if spec.material.youngs_modulus_pa >= HARD_MODULUS_PA else "soft",
        "noisy-silent": "noisy" if spec.contents.n_items > 0 else "silent",
        "tall-short": "tall" if spec.height_m >= TALL_HEIGHT_M else "short",
        "thin-thick": "thin" if spec.width_m < THIN_WIDTH_M else "thick",
        "round-edgy": shape_pole(spec.shape),
    }
