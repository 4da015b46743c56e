"""``coconcepts simulate``: the simulated tabletop world's recordings, written to a folder."""

from __future__ import annotations

import time
from dataclasses import replace
from pathlib import Path
from typing import Annotated

import typer

from ._common import check_output_folder, check_test_objects, console, fail, handle_errors, progress_bar

__all__ = ["simulate"]


@handle_errors
def simulate(
    out_dir: Annotated[Path, typer.Argument(help="Folder to write the recordings into.")],
    seed: Annotated[
        int, typer.Option("--seed", "-s", help="The world's seed; the same seed, the same files.")
    ] = 0,
    jobs: Annotated[
        int, typer.Option("--jobs", "-j", help="Worker processes (-1: all cores).")
    ] = 1,
    sensors: Annotated[
        str | None,
        typer.Option(
            "--sensors",
            help="The robot's sensors: icub (default, as `coconcepts reproduce`), kinect or ideal.",
        ),
    ] = None,
    test_objects: Annotated[
        str | None,
        typer.Option(
            "--test-objects",
            help="The test objects: as_learning (each noun's five of its learning objects' kinds; icub's) or "
            "varied (kinds rare or absent in learning among them; ideal's and kinect's). Default: the sensors' own.",
        ),
    ] = None,
) -> None:
    """Simulate 40 objects (20 learning, Table I; 20 test) and write their raw recordings.

    Each object gets a folder OUT_DIR/learn/<object> or OUT_DIR/test/<object> with its point
    cloud, shaking sound, fingertip and joint streams and meta.json. The folders are written
    beside OUT_DIR first and moved in together at the end, each replacing the folder of the same
    object; an interrupted run leaves OUT_DIR as it was.
    """
    from ..data.atomic import atomic_folder
    from ..world import DEFAULT_SENSORS, sensor_parameters, simulate_world

    if seed < 0:
        raise fail(f"--seed must be a non-negative integer, not {seed}")
    if jobs == 0:
        raise fail("--jobs must be a positive number of workers, or -1 for all cores")
    check_test_objects(test_objects)
    check_output_folder(out_dir, "OUT_DIR")
    sensors = DEFAULT_SENSORS if sensors is None else sensors
    parameters = sensor_parameters(sensors)
    if test_objects is not None:
        parameters = replace(parameters, test_makeup=test_objects)
    started = time.perf_counter()
    with progress_bar() as progress:
        task = progress.add_task("simulating", total=None)

        def advance(done: int, total: int) -> None:
            progress.update(task, completed=done, total=total)

        with atomic_folder(out_dir, unit_depth=2) as work:
            folders = simulate_world(work, seed=seed, parameters=parameters, n_jobs=jobs, on_progress=advance)
    elapsed = time.perf_counter() - started
    console.print(
        f"wrote {len(folders)} recordings folders to {out_dir} (seed {seed}, sensors {sensors}, test objects "
        f"{parameters.test_makeup}) in {elapsed:.1f} s",
        highlight=False,
        soft_wrap=True,
    )
