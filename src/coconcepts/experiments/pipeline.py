"""The main job as one library call: the paper's whole experiment on the simulated world.

:func:`reproduce` simulates the world's 40 objects as raw recordings, perceives them into the
feature table, learns, runs Sect. III of the paper (:func:`.reproduction.run_reproduction`) and
writes the report. ``coconcepts reproduce`` is a thin layer over it; so is
``benchmarks/world_difficulty.py`` over :func:`simulated_table`.
"""

from __future__ import annotations

import tempfile
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..data.table import FeatureTable
from ..data.table_io import write_table
from ..errors import CoconceptsError
from ..seeds import spawn_seeds

__all__ = [
    "COMPILING",
    "EXPERIMENTS",
    "OTHER_SEEDS",
    "PERCEIVING",
    "SIMULATING",
    "compile_ahead",
    "reproduce",
    "simulated_table",
    "sweep_weights",
    "world_parameters",
]

#: The stages :func:`reproduce` reports progress of, in order (:data:`COMPILING` on the first
#: run after an install only).
COMPILING = "compiling (first run only)"
SIMULATING, PERCEIVING, EXPERIMENTS = "simulating the world", "perceiving the recordings", "experiments"
#: The stage of ``reproduce(..., n_seeds > 1)``'s further worlds.
OTHER_SEEDS = "further worlds: Figs. 5a and 5b"
#: The worlds of ``coconcepts reproduce`` on the simulated world (``--seeds``): Figs. 5a and 5b
#: and perception's confidence with their spread over five seeds, as issue 25 asks of the
#: report (each further world about half a run).
MAIN_JOB_WORLDS = 5

#: ``on_progress(stage, done, total)``: ``total`` is None while unknown.
Progress = Callable[[str, int, int | None], None]


def simulated_table(
    recordings: str | Path,
    *,
    seed: int = 0,
    sensors: str | None = None,
    n_jobs: int = 1,
    on_progress: Progress | None = None,
    world: dict | None = None,
) -> FeatureTable:
    """Simulate the world into ``recordings`` and perceive it: the feature table of its objects.

    ``sensors`` names the sensor set (:data:`coconcepts.world.SENSOR_SETS`; None: the default);
    ``world`` replaces fields of its :class:`~coconcepts.world.WorldParameters` (a probe, e.g.
    ``{"cup_handles": True}``; a list stands for a tuple).

    Raises
    ------
    CoconceptsError
        If a simulated recording cannot be read back (a bug, never the user's input).
    """
    from ..perception import extract_features
    from ..world import simulate_world

    report = on_progress or (lambda stage, done, total: None)
    parameters = world_parameters(sensors, world)
    simulate_world(
        recordings, seed=seed, parameters=parameters, n_jobs=n_jobs, on_progress=lambda d, t: report(SIMULATING, d, t)
    )
    extraction = extract_features(recordings, n_jobs=n_jobs, on_progress=lambda d, t: report(PERCEIVING, d, t))
    if extraction.failures:
        listed = "\n".join(f"  {error}" for error in extraction.failures)
        raise CoconceptsError(f"{len(extraction.failures)} simulated recording(s) could not be read:\n{listed}")
    return extraction.table


def world_parameters(sensors: str | None = None, world: dict | None = None):
    """The :class:`~coconcepts.world.WorldParameters` of a sensor set (None: the default), the
    fields of ``world`` replaced (a probe, e.g. ``{"cup_handles": True}``; a list stands for a tuple)."""
    from ..world import sensor_parameters

    parameters = sensor_parameters(sensors)
    if not world:
        return parameters
    return replace(parameters, **{key: tuple(v) if isinstance(v, list) else v for key, v in world.items()})


def compile_ahead(on_progress: Progress | None = None) -> bool:
    """Compile RGNG's loops now if numba's cache lacks them, reporting :data:`COMPILING`.

    On the first run after an install this takes a few seconds, once, before any parallel
    worker would compile them for itself; later runs load them from numba's cache. Returns
    whether it compiled.
    """
    from ..concepts.rgng import compiled, estimator

    if not compiled.needs_compiling():
        return False
    report = on_progress or (lambda stage, done, total: None)
    report(COMPILING, 0, 1)
    estimator.compile_loops()
    report(COMPILING, 1, 1)
    return True


def sweep_weights(points: int, *, table_weight: float = 0.2) -> list[float]:
    """``points`` weights from 0 to 1 (rounded to 4 places), with ``table_weight`` among them.

    Examples
    --------
    >>> sweep_weights(3)
    [0.0, 0.2, 0.5, 1.0]
    """
    weights = [round(float(w), 4) for w in np.linspace(0.0, 1.0, points)]
    return weights if table_weight in weights else sorted({*weights, table_weight})


def reproduce(
    out_dir: str | Path,
    *,
    seed: int = 0,
    sensors: str | None = None,
    relevance: str = "rgng",
    n_corruption_seeds: int = 50,
    sweep_points: int = 21,
    noun_order=None,
    n_seeds: int = 1,
    paper_reading: bool = False,
    test_objects: str | None = None,
    n_jobs: int = 1,
    on_progress: Progress | None = None,
) -> dict:
    """Run the paper's whole experiment on the simulated world and write its report into ``out_dir``.

    Writes ``report.md`` (every table and figure beside the paper's numbers), ``fig5a.png``,
    ``fig5b.png``, ``results.json``, and the data it made: ``recordings/``, ``features.csv``
    and ``model.json``.

    Parameters
    ----------
    out_dir : path-like
        The folder to write into (made if needed).
    seed : int
        The world's seed; the co-learner, the SVM and the corruptions of Fig. 5b draw streams
        of their own from it (:func:`~.reproduction.run_reproduction`).
    sensors : {"icub", "kinect", "ideal"}, optional
        The sensor set of the simulated world (:data:`coconcepts.world.SENSOR_SETS`); by
        default :data:`coconcepts.world.DEFAULT_SENSORS`.
    relevance : str
        The relevance rule of the prototypes.
    n_corruption_seeds : int
        Corruptions averaged in Fig. 5b.
    sweep_points : int
        Weights from 0 to 1 in Figs. 5a and 5b (0.2 is always among them).
    noun_order : callable, optional
        The order of tied nouns in Table VIII (see :func:`~.reproduction.run_reproduction`).
    n_seeds : int
        Worlds for the spread of Figs. 5a and 5b and of perception's confidence: the world of
        ``seed`` and the next ``n_seeds - 1`` (:mod:`.seeds_spread`; each simulated, perceived
        and learned, about half a full run each); 1: this world only.
    paper_reading : bool
        Also fit the co-learner on the features as perceived, neither centred nor scaled (the
        paper's reading, :mod:`.paper_reading`), for Tables III/IV's counts and perception's
        confidence beside the main model's (about a second more). Either way the results hold
        ``"paper_confidence"``: the report's figures at the paper's confidence, Figs. 5a and 5b
        and perception's confidence of each hybrid reading (:mod:`.paper_confidence`: the main
        model's nouns, an uncentred reading's adjectives) over the ``n_seeds`` worlds.
    test_objects : {"as_learning", "varied"}, optional
        The test objects' make-up (``WorldParameters.test_makeup``, :mod:`coconcepts.world.catalogue`)
        in place of the sensor set's own (``icub``: "as_learning", the others: "varied").
    n_jobs : int
        Parallel workers (joblib); the numbers do not depend on it.
    on_progress : callable, optional
        ``on_progress(stage, done, total)`` as work advances, stage one of :data:`COMPILING`
        (the first run only), :data:`SIMULATING`, :data:`PERCEIVING`, :data:`EXPERIMENTS`.

    Returns
    -------
    dict
        The results (as ``results.json``), with ``"written"``: the paths of the report's files.

    The run is written into a temporary folder beside ``out_dir`` and moved in at the end
    (:func:`~coconcepts.data.atomic.atomic_folder`): an interrupted run leaves an earlier one
    in ``out_dir`` as it was, never a mix of both.
    """
    from ..data.atomic import atomic_folder

    with atomic_folder(out_dir) as work:
        results = _reproduce_into(
            work, seed, sensors, relevance, n_corruption_seeds, sweep_points, noun_order, n_seeds, paper_reading,
            None if test_objects is None else {"test_makeup": test_objects}, n_jobs, on_progress,
        )
    written = [str(Path(out_dir) / Path(path).relative_to(work)) for path in results["written"]]
    return results | {"written": written}


def _reproduce_into(
    out: Path, seed, sensors, relevance, n_corruption_seeds, sweep_points, noun_order, n_seeds, paper_reading,
    world, n_jobs, on_progress,
) -> dict:
    from ..evaluation.baselines import SVMBaseline
    from ..world import DEFAULT_SENSORS
    from .paper_confidence import paper_confidence_figures
    from .report import write_report
    from .reproduction import STEPS, run_reproduction
    from .seeds_spread import spread_summary

    sensors = DEFAULT_SENSORS if sensors is None else sensors
    report = on_progress or (lambda stage, done, total: None)
    compile_ahead(report)
    table = simulated_table(
        out / "recordings", seed=seed, sensors=sensors, n_jobs=n_jobs, on_progress=report, world=world
    )
    write_table(table, out / "features.csv")
    learn, test = table.split()
    steps = iter(range(1, len(STEPS) + 1))
    report(EXPERIMENTS, 0, len(STEPS) + 1)
    results, model = run_reproduction(
        learn,
        test,
        baseline_factory=lambda s: SVMBaseline(random_state=s),
        seed=seed,
        relevance=relevance,
        weights=sweep_weights(sweep_points),
        n_corruption_seeds=n_corruption_seeds,
        noun_order=noun_order,
        model_seed=seed,
        n_jobs=n_jobs,
        on_step=lambda name: report(f"{EXPERIMENTS}: {name}", next(steps), len(STEPS) + 1),
    )
    results["settings"]["sensors"] = sensors
    results["settings"]["test_objects"] = world_parameters(sensors, world).test_makeup
    s = results["settings"]
    # Fig. 5b's corruptions as run_reproduction drew them for the main model: both readings alike.
    corruptions = {"probability": s["corruption_probability"], "n_seeds": s["n_corruption_seeds"],
                   "seed": spawn_seeds(seed, 3)[2], "n_jobs": n_jobs}
    fitted = {}
    if paper_reading:
        from .learning_cv import quiet_fit
        from .paper_reading import AsPerceivedCoLearner
        from .paper_reading import paper_reading as as_perceived

        # The main model's seed and rules: the two readings differ in the features only (fitted
        # once, for its own tables and for the hybrid reading's adjectives below).
        fitted["as_perceived"] = quiet_fit(AsPerceivedCoLearner(**model.get_params()), learn)
        results["paper_reading"] = as_perceived(
            learn, test, relevance=relevance, table_weight=s["table_weight"], random_state=seed,
            model=fitted["as_perceived"],
        )
    # Figs. 5a and 5b at the paper's confidence: the main model's nouns, an uncentred reading's adjectives.
    by_reading = paper_confidence_figures(model, learn, test, s["weights"], corruptions, fitted=fitted)
    worlds = {name: [{"seed": seed} | f] for name, f in by_reading.items()}
    if n_seeds > 1:
        results["seeds"] = _further_worlds(
            results, seed, sensors, world, relevance, n_seeds, n_corruption_seeds, n_jobs, report, worlds
        )
    results["paper_confidence"] = {name: spread_summary(per_world, s["weights"]) for name, per_world in worlds.items()}
    model.save(out / "model.json")
    written = write_report(results, out)
    report(EXPERIMENTS, len(STEPS) + 1, len(STEPS) + 1)
    return results | {"written": [str(path) for path in written]}


def _further_worlds(
    results, seed, sensors, world, relevance, n_seeds, n_corruption_seeds, n_jobs, report, paper_confidence
) -> dict:
    """The spread over ``n_seeds`` worlds; each further world's figures at the paper's confidence
    are appended to ``paper_confidence``'s lists (by reading), which hold this world's."""
    from .seeds_spread import main_seed_figures, seed_figures, spread_summary

    s = results["settings"]
    per_seed = [main_seed_figures(results)]
    report(OTHER_SEEDS, 0, n_seeds - 1)
    for k in range(1, n_seeds):
        with tempfile.TemporaryDirectory() as folder:
            learn, test = simulated_table(
                Path(folder), seed=seed + k, sensors=sensors, n_jobs=n_jobs, world=world
            ).split()
        figures = seed_figures(
            learn,
            test,
            seed + k,
            relevance=relevance,
            weights=s["weights"],
            n_corruption_seeds=n_corruption_seeds,
            probability=s["corruption_probability"],
            table_weight=s["table_weight"],
            n_jobs=n_jobs,
            paper_confidence=True,
        )
        for name, f in figures.pop("paper_confidence").items():
            paper_confidence[name].append(f)
        per_seed.append(figures)
        report(OTHER_SEEDS, k, n_seeds - 1)
    return spread_summary(per_seed, s["weights"])
