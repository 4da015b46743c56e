"""A depth camera over the table: ray casting onto the object's true surface, with range noise.

The camera is a pinhole at ``camera_position_m`` looking at ``camera_target_m``. Each pixel over
the object's image casts one ray through its centre; the ray's first crossing with the object's
surface is what the camera measures, so only the visible side of an object is ever seen
(a box shows its top and the faces turned to the camera, a cup its outer wall, rim, the inside
of its far wall and, when the angle allows, its bottom; a mug's handle, with
``cup_handles``, is three boxes). The measured range is the true one
plus Gaussian noise along the ray, of standard deviation ``range_noise_m * range**2`` (range
in metres), as for a structured-light sensor. Points within ``segmentation_margin_m`` of the table plane
are lost with the table, as in tabletop segmentation; at most ``cloud_points`` of the rest are
kept, chosen at random.

Object frame: origin at the centre of the body's footprint on the table, z up, x along the
object's depth and y along its width; ``box_yaw_rad`` turns boxes about z, round shapes need
no turn. A soft ball rests flattened by its own weight (Hertz contact with the rigid table).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .bodies import ObjectSpec
from .handles import handle_candidates, handle_normals
from .parameters import WorldParameters

__all__ = ["Placement", "camera_axes", "depth_image_cloud", "object_rotation", "place_object", "ray_cast"]

GRAVITY_M_S2 = 9.81


@dataclass(frozen=True)
class Placement:
    """Where an object stands on the table.

    Attributes
    ----------
    position : ndarray of shape (3,)
        The object frame's origin in the robot frame (on the table top), metres.
    yaw : float
        Turn of the object frame about z, radians.
    sag_m : float
        How much lower the body's top is than its undeformed height (a soft ball's
        flattening under its weight).
    """

    position: np.ndarray
    yaw: float
    sag_m: float


def place_object(
    spec: ObjectSpec, rng: np.random.Generator, parameters: WorldParameters
) -> Placement:
    """Put ``spec`` at a random place in the workspace, in its noun's orientation.

    Parameters
    ----------
    spec : ObjectSpec
        The body.
    rng : numpy.random.Generator
        Draws the position, uniform over ``workspace_x_m`` x ``workspace_y_m``.
    parameters : WorldParameters
        Workspace, table height, box orientation, Poisson's ratio (for a ball's sag).

    Returns
    -------
    Placement
    """
    x = rng.uniform(*parameters.workspace_x_m)
    y = rng.uniform(*parameters.workspace_y_m)
    yaw = parameters.box_yaw_rad if spec.shape == "box" else 0.0
    sag = 0.0
    if spec.shape == "ball":
        # Hertz: a sphere of radius R under load F on a rigid plane sinks by
        # (9 F² / (16 E*² R))^(1/3), E* = E / (1 - nu²).
        modulus = spec.material.youngs_modulus_pa / (1 - parameters.poisson_ratio**2)
        load = spec.mass_kg * GRAVITY_M_S2
        sag = (9 * load**2 / (16 * modulus**2 * spec.width_m / 2)) ** (1 / 3)
    return Placement(np.array([x, y, parameters.table_height_m]), float(yaw), float(sag))


def object_rotation(yaw: float) -> np.ndarray:
    cos, sin = np.cos(yaw), np.sin(yaw)
    return np.array([[cos, -sin, 0.0], [sin, cos, 0.0], [0.0, 0.0, 1.0]])


def _plane_hits(origin, direction, height, inside):
    """Distances to the plane z = height where ``inside(x, y)`` holds, else inf."""
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (height - origin[:, 2]) / direction[:, 2]
        points = origin + t[:, None] * direction
    ok = np.isfinite(t) & inside(points[:, 0], points[:, 1])
    return np.where(ok, t, np.inf)


def _cylinder_hits(origin, direction, radius, z_low, z_high):
    """Both crossings with the side of a vertical cylinder about the z axis, (n, 2)."""
    a = direction[:, 0] ** 2 + direction[:, 1] ** 2
    b = 2 * (origin[:, 0] * direction[:, 0] + origin[:, 1] * direction[:, 1])
    c = origin[:, 0] ** 2 + origin[:, 1] ** 2 - radius**2
    return _quadratic_hits(origin, direction, a, b, c, z_low, z_high)


def _quadratic_hits(origin, direction, a, b, c, z_low, z_high):
    discriminant = b**2 - 4 * a * c
    root = np.sqrt(np.where(discriminant >= 0, discriminant, np.nan))
    with np.errstate(divide="ignore", invalid="ignore"):
        roots = np.stack([(-b - root) / (2 * a), (-b + root) / (2 * a)], axis=1)
    z = origin[:, 2, None] + roots * direction[:, 2, None]
    ok = np.isfinite(roots) & (z >= z_low) & (z <= z_high)
    return np.where(ok, roots, np.inf)


def ray_cast(
    spec: ObjectSpec, origin: np.ndarray, direction: np.ndarray, sag_m: float = 0.0, *, return_normals: bool = False
):
    """Distance along each ray to its first crossing with the object's surface.

    The first crossing with a closed body's boundary is the visible point, so every patch of
    the boundary (faces, walls, rim, cavity) is intersected on its own and the nearest kept.

    Parameters
    ----------
    spec : ObjectSpec
        The body.
    origin, direction : ndarray of shape (n_rays, 3)
        Rays in the object frame; ``direction`` of unit length.
    sag_m : float
        A ball's flattening: its centre sits this much below its radius.
    return_normals : bool
        Also return the outward unit normal of the surface patch each ray hits (NaN where it
        misses): the depth camera's angle-dependent noise needs it.

    Returns
    -------
    distances : ndarray of shape (n_rays,)
        Distances (metres), ``inf`` where a ray misses; crossings behind the origin never
        count.
    normals : ndarray of shape (n_rays, 3)
        Only with ``return_normals``.

    Examples
    --------
    >>> from coconcepts.world.catalogue import make_catalogue
    >>> box = make_catalogue(seed=0)[0]
    >>> down = ray_cast(box, np.array([[0.0, 0.0, 1.0]]), np.array([[0.0, 0.0, -1.0]]))
    >>> bool(np.isclose(down[0], 1.0 - box.height_m))
    True
    """
    half_width, half_depth, height = spec.width_m / 2, spec.depth_m / 2, spec.height_m
    candidates: list[np.ndarray] = []
    # The patch each candidate column is: "box", "sphere", "side", "inner", "up", "down", or
    # for a varied form a ("cone", slope, intercept, outward) or ("ellipsoid", squash) tuple.
    patches: list = []
    centre, entry = np.zeros(3), None
    if spec.shape == "box":
        with np.errstate(divide="ignore", invalid="ignore"):
            low = (np.array([-half_depth, -half_width, 0.0]) - origin) / direction
            high = (np.array([half_depth, half_width, height]) - origin) / direction
        entry = np.minimum(low, high)
        near = np.nanmax(entry, axis=1)
        far = np.nanmin(np.maximum(low, high), axis=1)
        candidates.append(np.where((near <= far) & (far > 0), near, np.inf)[:, None])
        patches.append("box")
    elif spec.shape == "ball" and spec.variant:
        # A squashed ball (coconcepts.world.variety): an ellipsoid, its vertical axis scaled.
        radius, squash = half_width, spec.width_m / spec.height_m
        centre = np.array([0.0, 0.0, height / 2 - sag_m])
        scaled_origin = (origin - centre) * np.array([1.0, 1.0, squash])
        scaled_direction = direction * np.array([1.0, 1.0, squash])
        a = np.einsum("ij,ij->i", scaled_direction, scaled_direction)
        b = 2 * np.einsum("ij,ij->i", scaled_origin, scaled_direction)
        c = np.einsum("ij,ij->i", scaled_origin, scaled_origin) - radius**2
        candidates.append(_quadratic_hits(scaled_origin, scaled_direction, a, b, c, -np.inf, np.inf))
        patches += [("ellipsoid", squash), ("ellipsoid", squash)]
    elif spec.variant and spec.profile is not None:
        _profile_candidates(spec, origin, direction, candidates, patches)
    elif spec.shape == "ball":
        radius = half_width
        centre = np.array([0.0, 0.0, radius - sag_m])
        relative = origin - centre
        a = np.ones(len(origin))
        b = 2 * np.einsum("ij,ij->i", relative, direction)
        c = np.einsum("ij,ij->i", relative, relative) - radius**2
        candidates.append(_quadratic_hits(relative, direction, a, b, c, -np.inf, np.inf))
        patches += ["sphere", "sphere"]
    else:
        radius = half_width

        def within(limit_low: float, limit_high: float):
            return lambda x, y: (x**2 + y**2 >= limit_low**2) & (x**2 + y**2 <= limit_high**2)

        candidates.append(_cylinder_hits(origin, direction, radius, 0.0, height))
        candidates.append(_plane_hits(origin, direction, 0.0, within(0.0, radius))[:, None])
        patches += ["side", "side", "down"]
        if spec.shape == "cylinder":
            candidates.append(_plane_hits(origin, direction, height, within(0.0, radius))[:, None])
            patches.append("up")
        else:  # a cup: open at the top, its cavity going down to a bottom of one wall
            wall = spec.wall_m
            inner = radius - wall
            candidates.append(_cylinder_hits(origin, direction, inner, wall, height))
            candidates.append(_plane_hits(origin, direction, height, within(inner, radius))[:, None])
            candidates.append(_plane_hits(origin, direction, wall, within(0.0, inner))[:, None])
            patches += ["inner", "inner", "up", "up"]
    if spec.handle is not None:  # a mug's handle (coconcepts.world.handles): three boxes
        handle_candidates(spec.handle, origin, direction, candidates, patches)
    distances = np.concatenate(candidates, axis=1)
    distances = np.where(distances > 1e-9, distances, np.inf)
    nearest = distances.min(axis=1)
    if not return_normals:
        return nearest
    return nearest, _normals(distances, patches, origin, direction, nearest, centre, entry)


def _cone_hits(origin, direction, z_low, r_low, z_high, r_high):
    """Both crossings with the side of a vertical frustum about the z axis, (n, 2), and the
    radius's slope and intercept (radius = intercept + slope z)."""
    slope = (r_high - r_low) / (z_high - z_low)
    intercept = r_low - slope * z_low
    at_origin = intercept + slope * origin[:, 2]
    a = direction[:, 0] ** 2 + direction[:, 1] ** 2 - slope**2 * direction[:, 2] ** 2
    b = 2 * (origin[:, 0] * direction[:, 0] + origin[:, 1] * direction[:, 1]) - 2 * slope * direction[:, 2] * at_origin
    c = origin[:, 0] ** 2 + origin[:, 1] ** 2 - at_origin**2
    return _quadratic_hits(origin, direction, a, b, c, z_low, z_high), slope, intercept


def _profile_candidates(spec, origin, direction, candidates: list, patches: list) -> None:
    """The patches of a varied round body (a stack of frusta, :mod:`coconcepts.world.variety`):
    its outer sides, its base, and a cylinder's top or a cup's rim, cavity and inner bottom."""
    heights, radii = (np.asarray(v, dtype=float) for v in zip(*spec.profile, strict=True))
    height = spec.height_m

    def ring(inner: float, outer: float):
        return lambda x, y: (x**2 + y**2 >= inner**2) & (x**2 + y**2 <= outer**2)

    for k in range(len(heights) - 1):
        hits, slope, intercept = _cone_hits(origin, direction, heights[k], radii[k], heights[k + 1], radii[k + 1])
        candidates.append(hits)
        patches += [("cone", slope, intercept, 1.0)] * 2
    candidates.append(_plane_hits(origin, direction, 0.0, ring(0.0, radii[0]))[:, None])
    patches.append("down")
    if spec.shape == "cylinder":
        candidates.append(_plane_hits(origin, direction, height, ring(0.0, radii[-1]))[:, None])
        patches.append("up")
        return
    wall = spec.wall_m
    cut = np.array(sorted({wall, height, *(z for z in heights if wall < z < height)}))
    inner = np.interp(cut, heights, radii) - wall
    for k in range(len(cut) - 1):
        hits, slope, intercept = _cone_hits(origin, direction, cut[k], inner[k], cut[k + 1], inner[k + 1])
        candidates.append(hits)
        patches += [("cone", slope, intercept, -1.0)] * 2
    candidates.append(_plane_hits(origin, direction, height, ring(inner[-1], radii[-1]))[:, None])
    candidates.append(_plane_hits(origin, direction, wall, ring(0.0, inner[0]))[:, None])
    patches += ["up", "up"]


def _normals(distances, patches, origin, direction, nearest, centre, box_entry) -> np.ndarray:
    """The outward normal of the patch each ray hits first (see :func:`ray_cast`)."""
    hit = np.isfinite(nearest)
    winner = np.argmin(distances, axis=1)
    points = origin + np.where(hit, nearest, 0.0)[:, None] * direction
    normals = np.full(origin.shape, np.nan)
    for column, patch in enumerate(patches):
        rows = hit & (winner == column)
        if isinstance(patch, tuple) and patch[0] == "cone":
            # outward: the gradient of x² + y² - radius(z)², turned inward on a cavity's wall
            _, slope, intercept, outward = patch
            p = points[rows]
            normal = np.column_stack([p[:, 0], p[:, 1], -slope * (intercept + slope * p[:, 2])]) * outward
        elif isinstance(patch, tuple) and patch[0] == "slab":  # a box of a handle
            normal = handle_normals(patch, rows)
        elif isinstance(patch, tuple):  # an ellipsoid of vertical scale ``squash``
            normal = (points[rows] - centre) * np.array([1.0, 1.0, patch[1] ** 2])
        elif patch == "box":
            axis = np.nanargmax(np.where(np.isnan(box_entry[rows]), -np.inf, box_entry[rows]), axis=1)
            normal = np.zeros((int(rows.sum()), 3))
            normal[np.arange(len(axis)), axis] = -np.sign(direction[rows, axis])
        elif patch == "sphere":
            normal = points[rows] - centre
        elif patch in ("side", "inner"):
            normal = points[rows] * np.array([1.0, 1.0, 0.0]) * (1.0 if patch == "side" else -1.0)
        else:
            normal = np.tile([0.0, 0.0, 1.0 if patch == "up" else -1.0], (int(rows.sum()), 1))
        normals[rows] = normal / np.linalg.norm(normal, axis=1, keepdims=True)
    return normals


def camera_axes(parameters: WorldParameters) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    position = np.asarray(parameters.camera_position_m, dtype=float)
    forward = np.asarray(parameters.camera_target_m, dtype=float) - position
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, [0.0, 0.0, 1.0])
    right /= np.linalg.norm(right)
    return forward, right, np.cross(right, forward)


def depth_image_cloud(
    spec: ObjectSpec,
    placement: Placement,
    rng: np.random.Generator,
    parameters: WorldParameters,
) -> np.ndarray:
    """The segmented cloud the depth camera measures of ``spec`` standing at ``placement``.

    Parameters
    ----------
    spec : ObjectSpec
        The body.
    placement : Placement
        Where it stands (see :func:`place_object`).
    rng : numpy.random.Generator
        Range noise and which points are kept.
    parameters : WorldParameters
        Camera pose, resolution, noise, segmentation margin, cloud size.

    Returns
    -------
    ndarray of shape (n_points, 3)
        Robot frame, metres; ``n_points <= parameters.cloud_points`` (fewer when the object
        covers fewer pixels).
    """
    camera = np.asarray(parameters.camera_position_m, dtype=float)
    forward, right, up = camera_axes(parameters)
    rotation = object_rotation(placement.yaw)
    # The object's image: project its bounding box's corners, cover them with pixels.
    half = np.array([spec.depth_m / 2, spec.width_m / 2])
    if spec.handle is not None:  # the handle reaches out to any side
        half = np.maximum(half, spec.handle.outer_m)
    corners = np.array([[sx * half[0], sy * half[1], z] for sx in (-1, 1) for sy in (-1, 1)
                        for z in (0.0, spec.height_m)])
    relative = corners @ rotation.T + placement.position - camera
    u = relative @ right / (relative @ forward)
    v = relative @ up / (relative @ forward)
    pixel = 2 * np.tan(parameters.camera_fov_rad / 2) / parameters.camera_resolution_px
    columns = np.arange(np.floor(u.min() / pixel), np.ceil(u.max() / pixel) + 1) * pixel
    rows = np.arange(np.floor(v.min() / pixel), np.ceil(v.max() / pixel) + 1) * pixel
    grid_u, grid_v = np.meshgrid(columns, rows)
    directions = (forward + grid_u.reshape(-1, 1) * right + grid_v.reshape(-1, 1) * up)
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    local_origin = np.broadcast_to((camera - placement.position) @ rotation, directions.shape)
    distances = ray_cast(spec, np.ascontiguousarray(local_origin), directions @ rotation,
                         placement.sag_m)
    seen = np.isfinite(distances)
    distances, directions = distances[seen], directions[seen]
    spread = parameters.range_noise_m * distances**2  # distances in metres, noise at 1 m
    distances = distances + spread * rng.normal(size=len(distances))
    cloud = camera + distances[:, None] * directions
    cloud = cloud[cloud[:, 2] > parameters.table_height_m + parameters.segmentation_margin_m]
    if len(cloud) > parameters.cloud_points:
        keep = np.sort(rng.choice(len(cloud), size=parameters.cloud_points, replace=False))
        cloud = cloud[keep]
    return cloud
