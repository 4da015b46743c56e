"""Within-noun shape variety: real cups taper, bottles have shoulders, balls are not quite round.

The geometric primitives of :mod:`coconcepts.world.bodies` make every cylinder a perfect can and
every cup a straight mug, so a noun's objects differ only in size and a pole's few learning
objects (the three tall cylinders) agree on nearly every visual feature. Real objects of a noun
vary in form. With ``WorldParameters.shape_variety`` (the ``icub`` set turns it on) each object
draws, after its body, one variant of its noun's form from its own seed:

========  ===============  ===================================================================
noun      variant (share)  what varies, over what range (all chosen: no published survey of
                           household objects' forms was found)
========  ===============  ===================================================================
cylinder  straight (1/3)   a can, a rod, a tube: as before
cylinder  tapered (1/3)    a frustum: one end's radius ``U(0.7, 0.95)`` of the other's, the
                           narrow end up or down with equal chance (a beaker, a vase, a jar)
cylinder  bottle (1/3)     a body up to ``U(0.55, 0.75)`` of the height, a conical shoulder of
                           ``U(0.10, 0.20)`` of the height, then a neck of ``U(0.35, 0.55)``
                           of the body's radius to the top
cup       straight (1/2)   a mug: as before
cup       tapered (1/2)    a drinking cup or flower pot: its base ``U(0.65, 0.9)`` of the rim
ball      squashed         the vertical axis ``U(0.85, 1.0)`` of the horizontal diameter (an
                           ellipsoid: a worn, a stitched or a toy ball); the horizontal
                           diameter keeps the drawn width
box       aspect           the depth (towards the camera) is the width times a log-uniform
                           factor in ``0.5-2.5``, clipped to 3-20 cm (a flat box, a long one),
                           in place of the 5-12 cm of the primitives
========  ===============  ===================================================================

A round body's form is its ``profile``: the outer radius at knots of height, linear between
them, from the base (z = 0) to the top (z = height). Its width (the thin-thick quantity, and
the outer bounding diameter) is the widest part: a bottle's body, a cup's rim. The body's
height, material, wall and contents are those drawn before, so the labels (by threshold or by
annotators) stand as they were; the mass is recomputed from the new volume. With the variety
off, nothing here is drawn and the bodies are the primitives, byte for byte.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from .bodies import ObjectSpec, body_mass
from .handles import draw_handle

__all__ = ["VARIANTS", "add_handle", "contact_radius", "profile_radius", "vary_shape"]

#: The variants of each noun's form, drawn with equal chance.
VARIANTS = {
    "cylinder": ("straight", "tapered", "bottle"),
    "cup": ("straight", "tapered"),
    "ball": ("squashed",),
    "box": ("aspect",),
}
_TAPER_CYLINDER = (0.7, 0.95)
_TAPER_CUP = (0.65, 0.9)
_BOTTLE_BODY, _BOTTLE_SHOULDER, _BOTTLE_NECK = (0.55, 0.75), (0.10, 0.20), (0.35, 0.55)
_BALL_SQUASH = (0.85, 1.0)
_BOX_ASPECT, _BOX_DEPTH = (0.5, 2.5), (0.03, 0.20)


def vary_shape(spec: ObjectSpec, rng: np.random.Generator) -> ObjectSpec:
    """``spec`` with one variant of its noun's form drawn from ``rng`` (see the module's table).

    Examples
    --------
    >>> from coconcepts.world.catalogue import make_catalogue
    >>> spec = vary_shape(make_catalogue(seed=0)[5], np.random.default_rng(0))
    >>> spec.shape, spec.variant
    ('cylinder', 'bottle')
    """
    variant = VARIANTS[spec.shape][int(rng.integers(len(VARIANTS[spec.shape])))]
    radius, height = spec.width_m / 2, spec.height_m
    changes: dict = {"variant": variant}
    if variant == "tapered":
        low, high = _TAPER_CYLINDER if spec.shape == "cylinder" else _TAPER_CUP
        narrow = radius * float(rng.uniform(low, high))
        # A cup narrows to its base; a cylinder's narrow end is up or down.
        up = spec.shape == "cylinder" and rng.random() < 0.5
        changes["profile"] = ((0.0, radius), (height, narrow)) if up else ((0.0, narrow), (height, radius))
    elif variant == "bottle":
        body = height * float(rng.uniform(*_BOTTLE_BODY))
        shoulder = min(body + height * float(rng.uniform(*_BOTTLE_SHOULDER)), 0.95 * height)
        neck = radius * float(rng.uniform(*_BOTTLE_NECK))
        changes["profile"] = ((0.0, radius), (body, radius), (shoulder, neck), (height, neck))
    elif variant == "squashed":
        changes["height_m"] = spec.width_m * float(rng.uniform(*_BALL_SQUASH))
        changes["depth_m"] = spec.width_m
    elif variant == "aspect":
        factor = float(np.exp(rng.uniform(*np.log(_BOX_ASPECT))))
        changes["depth_m"] = float(np.clip(spec.width_m * factor, *_BOX_DEPTH))
    varied = replace(spec, **changes)
    if spec.wall_m is not None:
        # The wall stays at most a fifth of the smallest extent (a neck's diameter included).
        smallest = min(varied.width_m, varied.depth_m, varied.height_m, 2 * _narrowest(varied))
        varied = replace(varied, wall_m=min(spec.wall_m, 0.2 * smallest))
    return replace(varied, mass_kg=body_mass(varied))


def add_handle(spec: ObjectSpec, rng: np.random.Generator, yaw: float | None = None) -> ObjectSpec:
    """``spec`` with a handle (:mod:`coconcepts.world.handles`) if it is a straight cup (a
    mug), its mass grown by the handle's; any other body unchanged, and nothing drawn.

    Examples
    --------
    >>> from coconcepts.world.catalogue import make_catalogue
    >>> mug = next(s for s in make_catalogue(seed=0) if s.noun == "cup")
    >>> handled = add_handle(mug, np.random.default_rng(0))
    >>> handled.handle is not None, handled.width_m == mug.width_m, handled.mass_kg > mug.mass_kg
    (True, True, True)
    """
    if spec.shape != "cup" or spec.profile is not None:
        return spec
    handle = draw_handle(spec.width_m / 2, spec.height_m, spec.wall_m, rng, yaw)
    handled = replace(spec, handle=handle)
    return replace(handled, mass_kg=body_mass(handled))


def _narrowest(spec: ObjectSpec) -> float:
    if spec.profile is None:
        return spec.width_m / 2
    return min(r for _, r in spec.profile)


def profile_radius(spec: ObjectSpec, z: float) -> float:
    """The outer radius of a round body at height ``z`` (a ball's horizontal one).

    Examples
    --------
    >>> from coconcepts.world.catalogue import make_catalogue
    >>> spec = make_catalogue(seed=0)[5]
    >>> profile_radius(spec, spec.height_m / 2) == spec.width_m / 2
    True
    """
    if spec.shape == "ball":
        half = spec.height_m / 2
        below = 1.0 - ((z - half) / half) ** 2
        return spec.width_m / 2 * float(np.sqrt(below)) if below > 0 else 0.0
    if spec.profile is None:
        return spec.width_m / 2
    heights, radii = zip(*spec.profile, strict=True)
    return float(np.interp(z, heights, radii))


def contact_radius(spec: ObjectSpec, z: float) -> float:
    """The radius of curvature a fingertip meets at height ``z`` (Hertz's R of the object).

    A flat face (a box) is infinite; a ball's is its radius; a round wall's is its local
    diameter (twice its radius across, its straight line along the height standing in for
    the second curvature, as :mod:`coconcepts.world.grasp` always took it; a frustum's slope
    is neglected).
    """
    if spec.shape == "box":
        return float("inf")
    if spec.shape == "ball":
        return spec.width_m / 2
    return 2 * profile_radius(spec, z)
