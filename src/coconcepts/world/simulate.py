"""Run the simulated world: every object seen, shaken and grasped, its recordings written.

The robot's routine of Sect. II-D of the paper, per object: the depth camera sees it where it
stands on the table, the hand grasps it (fingertips and finger joints recorded), then the arm
shakes it (microphone recorded).

Seeding: object ``i`` of the catalogue draws its body from
``SeedSequence(seed).spawn(40)[i].spawn(2)[0]`` and its recordings from ``[1]``; the latter is
split once more per sensor (placement and camera, microphone, grasp, fingertips, encoders). So
the files depend on ``seed`` and the parameters only, not on ``n_jobs`` or on which other
objects are simulated, and the same seed writes byte-identical files.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

import numpy as np
from joblib import Parallel, delayed

from ..data.recordings import Recording, write_recording
from ..errors import ParameterError
from .bodies import ObjectSpec
from .catalogue import make_catalogue, object_seed
from .depth_camera import depth_image_cloud, place_object
from .encoders import joint_encoders
from .fingertips import fingertip_pressure
from .grasp import simulate_grasp
from .kinect import kinect_cloud
from .microphone import shaking_sound
from .parameters import WorldParameters

__all__ = ["DEFAULT_PARAMETERS", "DEPTH_MODELS", "simulate_object", "simulate_world"]

#: The default world (frozen, so safe to share as a default argument).
DEFAULT_PARAMETERS = WorldParameters()

#: The depth camera of each ``WorldParameters.depth_model``.
DEPTH_MODELS = {"ideal": depth_image_cloud, "kinect": kinect_cloud}


def simulate_object(
    spec: ObjectSpec, rng: np.random.Generator, parameters: WorldParameters = DEFAULT_PARAMETERS
) -> Recording:
    """Everything the robot records of one object: a pure function of its arguments.

    Parameters
    ----------
    spec : ObjectSpec
        The object (see :func:`~coconcepts.world.make_catalogue`).
    rng : numpy.random.Generator
        The only source of randomness; one child generator is spawned from it per sensor.
    parameters : WorldParameters
        The world's setup and noise levels.

    Returns
    -------
    Recording
        With the object's noun, poles and split, ``sensor_origin`` at the camera.

    Examples
    --------
    >>> from coconcepts.world import make_catalogue
    >>> recording = simulate_object(make_catalogue(seed=0)[0], np.random.default_rng(0))
    >>> recording.cloud.shape[1], recording.sample_rate, list(recording.tactile.columns)
    (3, 16000, ['time', 'index_kpa', 'middle_kpa'])
    """
    camera_rng, microphone_rng, grasp_rng, tactile_rng, encoder_rng = rng.spawn(5)
    placement = place_object(spec, camera_rng, parameters)
    if parameters.depth_model not in DEPTH_MODELS:
        raise ParameterError(f"depth_model must be one of {', '.join(DEPTH_MODELS)}, not {parameters.depth_model!r}")
    cloud = DEPTH_MODELS[parameters.depth_model](spec, placement, camera_rng, parameters)
    seen = {}
    if parameters.grasp_from_cloud and len(cloud):
        seen = {
            "seen_width_m": float(np.ptp(cloud[:, 1])),
            "seen_height_m": float(cloud[:, 2].max() - parameters.table_height_m),
        }
    grasp = simulate_grasp(spec, grasp_rng, parameters, **seen)
    return Recording(
        object_id=spec.object_id,
        cloud=cloud,
        sound=shaking_sound(spec, microphone_rng, parameters),
        sample_rate=parameters.sample_rate,
        tactile=fingertip_pressure(grasp, tactile_rng, parameters),
        joints=joint_encoders(grasp, encoder_rng, parameters),
        noun=spec.noun,
        poles=dict(spec.poles),
        split=spec.split,
        trial=None,
        sensor_origin=np.asarray(parameters.camera_position_m, dtype=float),
    )


def _simulate_and_write(
    spec: ObjectSpec, index: int, seed: int, parameters: WorldParameters, out_dir: Path
) -> Path:
    rng = np.random.default_rng(object_seed(seed, index, 1))
    recording = simulate_object(spec, rng, parameters)
    folder = write_recording(out_dir / spec.split / spec.object_id, recording)
    return folder


def simulate_world(
    out_dir: str | os.PathLike,
    *,
    seed: int = 0,
    parameters: WorldParameters = DEFAULT_PARAMETERS,
    n_jobs: int = 1,
    on_progress: Callable[[int, int], None] | None = None,
) -> list[Path]:
    """Simulate the 40 objects and write one recordings folder each.

    Parameters
    ----------
    out_dir : path-like
        Created if needed. Objects go to ``out_dir/learn/<object_id>`` and
        ``out_dir/test/<object_id>`` (the split is in each ``meta.json`` too); other content
        is left alone, an existing object folder is overwritten.
    seed : int
        Non-negative; the same seed gives byte-identical files.
    parameters : WorldParameters
        The world's setup and noise levels.
    n_jobs : int
        Worker processes, as for :class:`joblib.Parallel` (-1: all cores); the files do not
        depend on it.
    on_progress : callable, optional
        Called as ``on_progress(done, total)`` after each object is written.

    Returns
    -------
    list of Path
        The 40 folders, in catalogue order (learning objects, then test objects).

    Raises
    ------
    ValueError
        A negative or non-integer seed.
    """
    if isinstance(seed, bool) or not isinstance(seed, int | np.integer) or seed < 0:
        raise ValueError(f"seed must be a non-negative integer, not {seed!r}")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    catalogue = make_catalogue(int(seed), parameters)
    jobs = (
        delayed(_simulate_and_write)(spec, index, int(seed), parameters, out_dir)
        for index, spec in enumerate(catalogue)
    )
    folders = []
    for done, folder in enumerate(Parallel(n_jobs=n_jobs, return_as="generator")(jobs), 1):
        folders.append(folder)
        if on_progress is not None:
            on_progress(done, len(catalogue))
    return folders
