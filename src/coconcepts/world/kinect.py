"""A Kinect over the table: what a structured-light depth sensor suffers from, from published measurements.

:func:`kinect_cloud` replaces the ideal camera of :mod:`.depth_camera` when
``parameters.depth_model == "kinect"``. The scene is the object *and the table* around it; each
pixel of a regular grid (``camera_resolution_px`` over ``camera_fov_rad``) measures:

1. **Lateral noise** (Nguyen, Izadi and Lovell, "Modeling Kinect sensor noise for improved 3D
   reconstruction and tracking", 3DIMPVT 2012): the pixel reads the depth of the point seen
   ``sigma_L(theta) = 0.8 + 0.035 theta / (pi/2 - theta)`` pixels away (Gaussian, in both image
   directions), theta the angle between the surface normal there and the line of sight. Edges
   fray and blur: a pixel next to an object's silhouette may read the object's depth or the
   table's.
2. **Missing returns** where the IR projector, 7.5 cm to the camera's right (Khoshelham and
   Elberink, "Accuracy and resolution of Kinect depth data for indoor mapping applications",
   Sensors 12:1437, 2012), cannot light the surface: the projector's shadow beside an object's
   edges, on the table and inside a cup.
3. **Axial noise** along the optical axis, ``sigma_z = 0.0012 + 0.0019 (z - 0.4)^2`` metres,
   plus ``0.0001 theta^2 / (sqrt(z) (pi/2 - theta)^2)`` beyond 60 degrees (Nguyen et al. 2012).
   The published fit diverges at grazing angles, and is applied as published: a silhouette
   pixel seen nearly edge-on can land centimetres away.
4. **Disparity quantisation**: the sensor reports integer disparities, which are equal steps of
   1/z, ``2.85e-3`` per metre (Khoshelham and Elberink 2012): 1.2 mm steps at 0.65 m.

Then the tabletop segmentation of the paper's PCL pipeline: points within
``segmentation_margin_m`` of the table plane go with the table, and the object's cloud is the
Euclidean cluster (``cluster_tolerance_m``, PCL's tutorial value 2 cm) of the remaining points
that holds the most of them, so table points that noise and quantisation lift above the margin
next to the object leak into it. At most ``cloud_points`` are kept, chosen at random.
"""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components
from scipy.spatial import cKDTree

from .bodies import ObjectSpec
from .depth_camera import Placement, camera_axes, object_rotation, ray_cast
from .parameters import WorldParameters

__all__ = ["axial_noise_m", "kinect_cloud", "lateral_noise_px"]

_RIGHT_ANGLE = np.pi / 2
_STEEP = np.pi / 3


def lateral_noise_px(theta: np.ndarray, parameters: WorldParameters) -> np.ndarray:
    """Nguyen et al.'s lateral noise, pixels, at angle ``theta`` (radians) from facing the camera.

    >>> round(float(lateral_noise_px(np.array(0.0), WorldParameters())), 3)
    0.8
    """
    a, b = parameters.lateral_noise_px
    theta = np.minimum(theta, _RIGHT_ANGLE - 1e-6)
    return a + b * theta / (_RIGHT_ANGLE - theta)


def axial_noise_m(z: np.ndarray, theta: np.ndarray, parameters: WorldParameters) -> np.ndarray:
    """Nguyen et al.'s axial noise, metres, at depth ``z`` (metres) and angle ``theta``.

    >>> round(float(axial_noise_m(np.array(0.65), np.array(0.0), WorldParameters())) * 1000, 2)
    1.32
    """
    a, b, z0 = parameters.axial_noise_m
    theta = np.minimum(theta, _RIGHT_ANGLE - 1e-6)
    steep = parameters.axial_angle_noise_m * theta**2 / (np.sqrt(z) * (_RIGHT_ANGLE - theta) ** 2)
    return a + b * (z - z0) ** 2 + np.where(theta > _STEEP, steep, 0.0)


def _scene_hits(spec, placement, origins, directions, parameters):
    """First hit of each ray (robot frame) with the object or the table plane: distance, unit normal."""
    rotation = object_rotation(placement.yaw)
    local_origin = np.ascontiguousarray((origins - placement.position) @ rotation)
    distance, normal = ray_cast(spec, local_origin, directions @ rotation, placement.sag_m, return_normals=True)
    normal = normal @ rotation.T
    with np.errstate(divide="ignore", invalid="ignore"):
        to_table = (parameters.table_height_m - origins[:, 2]) / directions[:, 2]
    table = np.isfinite(to_table) & (to_table > 0) & ~(distance <= to_table)
    distance = np.where(table, to_table, distance)
    normal[table] = (0.0, 0.0, 1.0)
    return distance, normal


def _pixel_rays(spec, placement, parameters):
    """The grid of pixel directions over the object's image, widened to the cluster tolerance."""
    camera = np.asarray(parameters.camera_position_m, dtype=float)
    forward, right, up = camera_axes(parameters)
    rotation = object_rotation(placement.yaw)
    reach = parameters.cluster_tolerance_m
    half = np.array([spec.depth_m / 2 + reach, spec.width_m / 2 + reach])
    if spec.handle is not None:  # a mug's handle reaches out to any side
        half = np.maximum(half, spec.handle.outer_m + reach)
    corners = np.array(
        [[sx * half[0], sy * half[1], z] for sx in (-1, 1) for sy in (-1, 1) for z in (0.0, spec.height_m)]
    )
    relative = corners @ rotation.T + placement.position - camera
    u, v = relative @ right / (relative @ forward), relative @ up / (relative @ forward)
    pixel = 2 * np.tan(parameters.camera_fov_rad / 2) / parameters.camera_resolution_px
    columns = np.arange(np.floor(u.min() / pixel), np.ceil(u.max() / pixel) + 1)
    rows = np.arange(np.floor(v.min() / pixel), np.ceil(v.max() / pixel) + 1)
    grid_u, grid_v = (g.reshape(-1) for g in np.meshgrid(columns, rows))
    return grid_u, grid_v, pixel, (camera, forward, right, up)


def _directions(u, v, pixel, frame):
    _, forward, right, up = frame
    directions = forward + (u * pixel)[:, None] * right + (v * pixel)[:, None] * up
    return directions / np.linalg.norm(directions, axis=1, keepdims=True)


def _angle(normal, direction) -> np.ndarray:
    return np.arccos(np.clip(np.abs(np.einsum("ij,ij->i", normal, direction)), 0.0, 1.0))


def kinect_cloud(
    spec: ObjectSpec, placement: Placement, rng: np.random.Generator, parameters: WorldParameters
) -> np.ndarray:
    """The segmented cloud a Kinect measures of ``spec`` standing at ``placement`` (module docstring).

    Parameters
    ----------
    spec : ObjectSpec
    placement : Placement
    rng : numpy.random.Generator
        Lateral and axial noise, and which points are kept.
    parameters : WorldParameters
        Camera pose and resolution, the Kinect fields, segmentation margin, cloud size.

    Returns
    -------
    ndarray of shape (n_points, 3)
        Robot frame, metres; at most ``parameters.cloud_points`` points.
    """
    u, v, pixel, frame = _pixel_rays(spec, placement, parameters)
    camera, forward, right, _ = frame
    origins = np.broadcast_to(camera, (len(u), 3))
    nominal = _directions(u, v, pixel, frame)
    # 1. Lateral noise: the depth comes from a point displaced by sigma_L(theta) pixels.
    _, normal = _scene_hits(spec, placement, origins, nominal, parameters)
    spread = lateral_noise_px(_angle(normal, nominal), parameters)
    shifted = _directions(u + spread * rng.normal(size=len(u)), v + spread * rng.normal(size=len(u)), pixel, frame)
    distance, normal = _scene_hits(spec, placement, origins, shifted, parameters)
    seen = np.isfinite(distance)
    points = camera + distance[:, None] * shifted
    # 2. The projector's shadow: no return where it cannot light the point.
    projector = camera + parameters.projector_baseline_m * right
    towards = points - projector
    length = np.linalg.norm(towards, axis=1)
    lit, _ = _scene_hits(
        spec, placement, np.broadcast_to(projector, (len(u), 3)), towards / length[:, None], parameters
    )
    seen &= lit >= length - 1e-6
    # 3. Axial noise along the optical axis; 4. quantised in steps of 1/z.
    depth = (points - camera) @ forward
    theta = _angle(normal, shifted)
    depth = depth + axial_noise_m(depth, theta, parameters) * rng.normal(size=len(depth))
    step = parameters.inverse_depth_step_per_m
    seen &= depth > 0
    depth = 1.0 / (np.round(1.0 / np.where(seen, depth, 1.0) / step) * step)
    cloud = camera + (depth / (nominal @ forward))[:, None] * nominal
    cloud = cloud[seen & (cloud[:, 2] > parameters.table_height_m + parameters.segmentation_margin_m)]
    cloud = _object_cluster(cloud, parameters.cluster_tolerance_m)
    if len(cloud) > parameters.cloud_points:
        cloud = cloud[np.sort(rng.choice(len(cloud), size=parameters.cloud_points, replace=False))]
    return cloud


def _object_cluster(cloud: np.ndarray, tolerance: float) -> np.ndarray:
    """The Euclidean cluster (points linked by gaps below ``tolerance``) with the most points.

    Linked on the centroids of voxels a quarter of the tolerance wide (a pixel-dense cloud has
    thousands of points within 2 cm of each other; PCL pipelines voxel-downsample first too), so
    a gap is judged to within about 2 mm of the tolerance.
    """
    if len(cloud) < 2:
        return cloud
    voxel = tolerance / 4
    _, voxel_of, counts = np.unique(
        np.floor(cloud / voxel).astype(np.int64), axis=0, return_inverse=True, return_counts=True
    )
    voxel_of = voxel_of.reshape(-1)
    centroids = np.zeros((len(counts), 3))
    np.add.at(centroids, voxel_of, cloud)
    centroids /= counts[:, None]
    pairs = cKDTree(centroids).query_pairs(tolerance, output_type="ndarray")
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(len(counts), len(counts)))
    _, labels = connected_components(graph, directed=False)
    sizes = np.bincount(labels, weights=counts)
    return cloud[labels[voxel_of] == np.argmax(sizes)]
