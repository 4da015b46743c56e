"""Cup handles, a probe of the world (``WorldParameters.cup_handles``, off by default).

With it on, every straight cup (a mug: every cup without ``shape_variety``, the ``straight``
half with it) gets a handle, drawn after everything else the object draws, from its own
stream (:func:`coconcepts.world.variety.add_handle`), so its other draws do not change. The
handle is a strip of the body's own material bent into a C: two arms straight out from the
wall and an upright bar joining their ends, each a box, so the loop is open and the camera
can see through it.

=================  ======================================================================
what               drawn over (all chosen: no survey of mugs' handles was found)
=================  ======================================================================
direction          uniform about the vertical (a mug is put down any way round), or every
                   handle at ``WorldParameters.cup_handle_yaw_rad``
reach              the bar's outer face ``U(20, 35)`` mm out from the wall (room for one or
                   two fingers)
height             ``U(0.5, 0.8)`` of the cup's height, centred on its mid-height
strip thickness    ``U(6, 10)`` mm, at most a quarter of the handle's height (the loop stays
                   open over at least half of it)
strip width        ``U(10, 16)`` mm across the handle, at most what keeps the arms within
                   the outer half of the wall where they join it
=================  ======================================================================

The body stays as drawn: its width (the thin-thick quantity, and what the fingers close on),
height, wall and poles. The mass adds the strip's volume times the body's density. The grasp
is the body's: the fingers close on the wall where they did without a handle (a person takes a
mug by its body, or by its handle, never both at once; the hand here takes the body); the
handle changes it through the width the camera sees (with ``grasp_from_cloud`` the hand
pre-shapes to it) and through the weight the force must hold. Not modelled: a finger landing
on the handle, a handle's own ringing when the cup is shaken.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["HANDLE_RANGES", "Handle", "draw_handle", "handle_candidates", "handle_normals"]

#: The drawn ranges of the module's table (metres, or a share of the cup's height).
HANDLE_RANGES = {"reach": (0.020, 0.035), "height": (0.5, 0.8), "thickness": (0.006, 0.010),
                 "strip_width": (0.010, 0.016)}


@dataclass(frozen=True)
class Handle:
    """A mug's handle (:mod:`coconcepts.world.handles`): a strip of the body's material bent
    into a C, two arms out from the wall and an upright bar joining their ends.

    In the handle's frame x points out from the cup's axis along the handle, y across it, z
    up (the cup's); the object frame is that turned by ``yaw_rad`` about z.

    Attributes
    ----------
    yaw_rad : float
        The direction the handle points, from the object frame's x (away from the robot)
        counter-clockwise seen from above.
    joint_m : float
        Distance from the cup's axis where the arms start: where the wall's outer surface
        meets the arms' edges, so that they join the wall.
    outer_m : float
        Distance from the cup's axis to the bar's outer face.
    thickness_m : float
        The strip's thickness (the arms' vertical extent, the bar's radial one).
    strip_width_m : float
        The strip's width across the handle (along the handle frame's y).
    bottom_m, top_m : float
        Heights of the lower arm's underside and the upper arm's top.
    """

    yaw_rad: float
    joint_m: float
    outer_m: float
    thickness_m: float
    strip_width_m: float
    bottom_m: float
    top_m: float

    @property
    def boxes(self) -> tuple[tuple[tuple[float, float, float], tuple[float, float, float]], ...]:
        """The lower arm, the upper arm and the bar: (low corner, high corner) in the handle's frame."""
        half, t = self.strip_width_m / 2, self.thickness_m
        return (
            ((self.joint_m, -half, self.bottom_m), (self.outer_m, half, self.bottom_m + t)),
            ((self.joint_m, -half, self.top_m - t), (self.outer_m, half, self.top_m)),
            ((self.outer_m - t, -half, self.bottom_m + t), (self.outer_m, half, self.top_m - t)),
        )

    @property
    def volume_m3(self) -> float:
        """The strip's volume: the three boxes (the arms' overlap with the wall, at most
        ``strip_width**2 / (8 radius)`` deep, counted with them)."""
        return float(sum(np.prod(np.subtract(high, low)) for low, high in self.boxes))



def _turn(yaw: float) -> np.ndarray:
    """The handle's frame to the object's: a turn by ``yaw`` about z."""
    cos, sin = np.cos(yaw), np.sin(yaw)
    return np.array([[cos, -sin, 0.0], [sin, cos, 0.0], [0.0, 0.0, 1.0]])


def draw_handle(radius: float, height: float, wall: float, rng: np.random.Generator,
                yaw: float | None = None) -> Handle:
    """A handle for a straight cup of outer ``radius``, ``height`` and ``wall`` (the module's
    table); ``yaw`` None: a uniform direction, else that one (the draw is made either way, so
    the sizes do not depend on it).

    Examples
    --------
    >>> handle = draw_handle(0.04, 0.10, 0.003, np.random.default_rng(0))
    >>> 0.06 <= handle.outer_m <= 0.075, 0.05 <= handle.top_m - handle.bottom_m <= 0.08
    (True, True)
    """
    drawn_yaw = float(rng.uniform(0.0, 2 * np.pi))
    reach = float(rng.uniform(*HANDLE_RANGES["reach"]))
    extent = height * float(rng.uniform(*HANDLE_RANGES["height"]))
    thickness = min(float(rng.uniform(*HANDLE_RANGES["thickness"])), extent / 4)
    # the arms end inside the wall's outer half at their middle, so they join it and never
    # show in the cavity
    widest = 2 * np.sqrt(radius**2 - (radius - wall / 2) ** 2)
    strip = min(float(rng.uniform(*HANDLE_RANGES["strip_width"])), float(widest))
    return Handle(
        yaw_rad=drawn_yaw if yaw is None else float(yaw),
        joint_m=float(np.sqrt(radius**2 - (strip / 2) ** 2)),
        outer_m=radius + reach,
        thickness_m=thickness,
        strip_width_m=strip,
        bottom_m=(height - extent) / 2,
        top_m=(height + extent) / 2,
    )


def handle_candidates(handle: Handle, origin: np.ndarray, direction: np.ndarray, candidates: list,
                      patches: list) -> None:
    """Append to ``candidates`` each ray's distance to each of the handle's three boxes (object
    frame, ``inf`` where it misses) and to ``patches`` their patch for :func:`handle_normals`."""
    turn = _turn(handle.yaw_rad)
    local_origin, local_direction = origin @ turn, direction @ turn
    for low, high in handle.boxes:
        with np.errstate(divide="ignore", invalid="ignore"):
            near_planes = (np.asarray(low) - local_origin) / local_direction
            far_planes = (np.asarray(high) - local_origin) / local_direction
        entry = np.minimum(near_planes, far_planes)
        near = np.nanmax(entry, axis=1)
        far = np.nanmin(np.maximum(near_planes, far_planes), axis=1)
        candidates.append(np.where((near <= far) & (far > 0), near, np.inf)[:, None])
        patches.append(("slab", entry, local_direction, turn))


def handle_normals(patch: tuple, rows: np.ndarray) -> np.ndarray:
    """The outward normals (object frame, not normalised) of a handle box's ``patch`` where
    ``rows`` hit it first: the face the ray entered by."""
    _, entry, local_direction, turn = patch
    entered = np.where(np.isnan(entry[rows]), -np.inf, entry[rows])
    axis = np.argmax(entered, axis=1)
    normal = np.zeros((len(axis), 3))
    normal[np.arange(len(axis)), axis] = -np.sign(local_direction[rows][np.arange(len(axis)), axis])
    return normal @ turn.T
