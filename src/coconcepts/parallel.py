"""Where joblib's parallel work runs: this machine's processes, or a Dask cluster.

Everything coconcepts runs in parallel (extraction, simulation, folds, sweeps, seeds) goes
through :class:`joblib.Parallel`. Inside :func:`parallel_backend` with a Dask scheduler, the very
same code runs on the cluster through joblib's Dask backend; the numbers do not change.

Two exceptions, for work of a few seconds in one command: :func:`forked_map` and
:func:`forked_call` fork this process instead, on Linux, because a joblib worker imports
scikit-learn afresh (1.5-2 s), longer than ``coconcepts fit``'s whole weight search on 2 cores.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import sys
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import Future, ProcessPoolExecutor

from .errors import ParameterError

__all__ = ["forked_call", "forked_map", "one_thread", "parallel_backend"]

LOCAL = "local"
#: How long to wait for a Dask scheduler to answer before saying it cannot be reached.
CONNECT_TIMEOUT = "10s"


@contextlib.contextmanager
def parallel_backend(dask: str | None = None, *, local_workers: int = 2) -> Iterator[object | None]:
    """Run the joblib work inside this block on a Dask cluster (or, without ``dask``, locally).

    Parameters
    ----------
    dask : str or None
        ``None``: joblib's own processes. ``"local"``: start a ``LocalCluster`` on this machine
        for the block. Anything else: the address of a running scheduler, such as
        ``"tcp://10.0.0.5:8786"`` (start one with ``dask scheduler`` and workers with
        ``dask worker tcp://10.0.0.5:8786`` on each machine, all with coconcepts installed).
    local_workers : int
        Worker processes of a ``"local"`` cluster.

    Yields
    ------
    distributed.Client or None
    """
    if dask is None:
        yield None
        return
    try:
        import joblib
        from dask.distributed import Client, LocalCluster
    except ImportError:
        raise ParameterError("running on Dask needs the optional extra: pip install 'coconcepts[dask]'") from None
    cluster = None
    try:
        if dask == LOCAL:
            cluster = LocalCluster(
                n_workers=local_workers, threads_per_worker=1, dashboard_address=None, processes=True
            )
            client = Client(cluster)
        else:
            try:
                client = Client(dask, timeout=CONNECT_TIMEOUT)
            except (OSError, TimeoutError) as exc:
                raise ParameterError(f"cannot reach the Dask scheduler at {dask!r} ({exc})") from None
        with client, joblib.parallel_config(backend="dask"):
            yield client
    finally:
        if cluster is not None:
            cluster.close()


def one_thread():
    """A ``with`` block in which BLAS and OpenMP use one thread each; their limits come back after it.

    The same as ``threadpoolctl.threadpool_limits(1)``, but with one controller per process:
    making a controller looks through every loaded library (6.5 ms here, against 0.02 ms to
    limit with one made before), and the relevance clusterers ask once per category, thousands
    of times in an ``evaluate``. The controller is made again when modules were imported since
    (the only way a new BLAS or OpenMP library comes in), so that none goes unlimited.

    Returns
    -------
    context manager
        threadpoolctl's limiter: ``with one_thread(): ...``.
    """
    global _CONTROLLER
    loaded = len(sys.modules)
    if _CONTROLLER is None or _CONTROLLER[0] != loaded:
        from threadpoolctl import ThreadpoolController

        _CONTROLLER = (loaded, ThreadpoolController())
    return _CONTROLLER[1].limit(limits=1)


#: (modules loaded when it was made, the threadpoolctl controller) of :func:`one_thread`.
_CONTROLLER: tuple[int, object] | None = None


def forked_map(function: Callable, items: Iterable, n_jobs: int | None = None) -> Iterator:
    """``map(function, items)`` in up to ``n_jobs`` processes forked from this one, in order.

    Forked workers start from this process's memory: its imports, ``function`` and whatever it
    refers to are theirs without pickling, and only the results travel back; the first item is
    mapped in this process before they are forked, so that they inherit what it loaded.
    joblib's workers (loky's) import scikit-learn afresh, 1.5-2 s each, longer than the whole
    weight search they would share on 2 cores. Where forking is not safe or not possible (not Linux: macOS's
    system libraries are not fork-safe, Windows cannot; inside a daemonic worker, which may
    not have children) or with one job, the items are mapped in this process, giving the same
    results.

    Parameters
    ----------
    function : callable
        Called with each item; its results must pickle (they come back through a pipe).
    items : iterable
    n_jobs : int or None
        joblib's convention: None or 1 is this process, -1 every core, -2 all but one.

    Yields
    ------
    object
        ``function(item)`` for each item, in the items' order.
    """
    from joblib import effective_n_jobs

    items = list(items)
    forking = n_jobs not in (None, 1) and _can_fork()  # checked first: joblib warns in a daemon
    workers = min(effective_n_jobs(n_jobs), len(items) - 1) if forking else 1
    if workers <= 1:
        yield from map(function, items)
        return
    # The first item here: what it loads on first use (numba's compiled RGNG, 0.5 s; modules
    # imported when first needed) is then loaded once, and every worker inherits it.
    yield function(items[0])
    global _FORKED
    _FORKED = (function, items)
    try:
        with multiprocessing.get_context("fork").Pool(workers) as pool:
            yield from pool.imap(_call_forked, range(1, len(items)))
    finally:
        _FORKED = None


def forked_call(function: Callable, /, *args, **kwargs) -> Future:
    """Start ``function(*args, **kwargs)`` in a process forked from this one; its future.

    What this process does meanwhile runs on another core: ``coconcepts fit`` reads its table
    so while it imports scikit-learn (2 s, most of it scipy.stats, which scikit-learn imports
    whole). Where :func:`forked_map` would not fork, the call is made here and now, and the
    future is done.

    Parameters
    ----------
    function : callable
        Its arguments, result and errors must pickle: the call travels to the child, its result
        or error back.

    Returns
    -------
    concurrent.futures.Future
        ``.result()`` is the function's result, or raises its error.
    """
    if not _can_fork():
        done = Future()
        try:
            done.set_result(function(*args, **kwargs))
        except Exception as exc:  # raised by .result(), as the child's would be
            done.set_exception(exc)
        return done
    executor = ProcessPoolExecutor(max_workers=1, mp_context=multiprocessing.get_context("fork"))
    future = executor.submit(function, *args, **kwargs)
    executor.shutdown(wait=False)  # the worker ends after this one call
    return future


def _can_fork() -> bool:
    return sys.platform.startswith("linux") and not multiprocessing.current_process().daemon


def _call_forked(position: int):
    function, items = _FORKED
    return function(items[position])


#: (function, items) of the running :func:`forked_map`, inherited by its forked workers.
_FORKED: tuple[Callable, list] | None = None
