"""Where joblib's parallel work runs: this machine's processes, or a Dask cluster.

Everything coconcepts runs in parallel (extraction, simulation, folds, sweeps, seeds) goes
through :class:`joblib.Parallel`. Inside :func:`parallel_backend` with a Dask scheduler, the very
same code runs on the cluster through joblib's Dask backend; the numbers do not change.
"""

from __future__ import annotations

import contextlib
import sys
from collections.abc import Iterator

from .errors import ParameterError

__all__ = ["one_thread", "parallel_backend"]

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
