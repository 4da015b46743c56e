"""Where joblib's parallel work runs: this machine's processes, or a Dask cluster.

Everything coconcepts runs in parallel (extraction, simulation, folds, sweeps, seeds) goes
through :class:`joblib.Parallel`. Inside :func:`parallel_backend` with a Dask scheduler, the very
same code runs on the cluster through joblib's Dask backend; the numbers do not change.
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator

from .errors import ParameterError

__all__ = ["parallel_backend"]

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
