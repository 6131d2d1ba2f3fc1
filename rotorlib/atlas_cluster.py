"""The Dask cluster an atlas runs on: a local one of single-threaded workers, a remote one checked before use.

:meth:`rotorlib.atlas.Study.run` connects through :func:`connect` (a local cluster started and closed there, an
address, or a client left open), waits for a worker and refuses a cluster whose scheduler or workers import
another rotorlib.

**Threads.** Every chunk runs its numba kernel single-threaded (``numba.set_num_threads(1)``; local workers also
get ``NUMBA_NUM_THREADS=1``): the parallelism is one worker process per core, so two workers use two cores without
oversubscription. Start remote workers the same way: ``dask worker ADDRESS --nworkers N --nthreads 1``.

**Scripts.** A script that runs a study on the local cluster must call :meth:`~rotorlib.atlas.Study.run` under
``if __name__ == "__main__":`` (Python's rule for spawned processes: each worker process starts by importing the
script); its imports may stay at the top. Such a worker has imported numba before its nanny sets
``NUMBA_NUM_THREADS=1``, and numba, which reads the variable at import and again at every compilation, refused the
first compilation of a task ("Cannot set NUMBA_NUM_THREADS ... currently have 1, trying to set 2"); each task now
re-reads numba's configuration before starting numba's thread pool
(:func:`numba_follows_environment`), so it works like a notebook does.
"""

from __future__ import annotations

import contextlib
import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from .cache import source_hash
from .errors import InputError, RotorlibError

__all__ = ["ENV_SCHEDULER", "local_cluster"]

ENV_SCHEDULER = "ROTORLIB_DASK_SCHEDULER"
# Seconds Study.run (and branch_atlas) waits for a cluster's first worker before refusing it (workers of a local
# cluster start in a few seconds; remote ones that are started by hand may need the argument raised)
WORKER_TIMEOUT_S = 30.0


def numba_follows_environment() -> None:
    """Make numba's configuration agree with ``NUMBA_NUM_THREADS`` as this process's environment now says.

    numba reads its configuration when it is imported and reads the environment again at every compilation; if
    ``NUMBA_NUM_THREADS`` changed in between and the thread pool has started, that compilation raises "Cannot set
    NUMBA_NUM_THREADS to a different value once the threads have been launched". This is what happens on a
    worker of :func:`local_cluster` when the client is a script that imports rotorlib at its top: a spawned worker
    process starts by importing the client's main module, so numba is imported (pool size: the number of cores)
    before the nanny sets the worker's environment (``NUMBA_NUM_THREADS=1``); the task then starts the pool with
    the stale size and its first compilation fails. (Notebooks, and scripts that import rotorlib inside
    ``if __name__ == "__main__":``, have no main module to import, or one that does not import numba.)

    Re-reading the configuration before the pool starts lets the variable take effect. If the pool is already
    running, the variable is set back to the pool's size instead, so that compilations go on: each task still runs
    on one thread (``numba.set_num_threads(1)``), the extra pool threads stay idle.
    """
    import numba

    want = os.environ.get("NUMBA_NUM_THREADS")
    try:
        if want is None or int(want) == numba.config.NUMBA_NUM_THREADS:
            return
    except ValueError:
        return  # not a number: numba's own error at the next compilation says what is wrong
    try:
        numba.config.reload_config()
    except RuntimeError:  # the pool runs with the old size (nothing of the configuration was changed)
        os.environ["NUMBA_NUM_THREADS"] = str(numba.config.NUMBA_NUM_THREADS)


def local_cluster(n_workers: int | None = None, **kwargs: Any):
    """The ``distributed.LocalCluster`` that :meth:`~rotorlib.atlas.Study.run` starts: one single-threaded process
    per worker.

    Start one yourself to run several studies on it (``study.run(scheduler=cluster.scheduler_address)``) without
    paying the start-up each time; use it as a context manager so that it is closed. Workers get
    ``NUMBA_NUM_THREADS=1`` (unless this process's environment sets it), so that numba never starts more threads
    than the one each task uses. ``kwargs`` go to ``LocalCluster``.

    Parameters
    ----------
    n_workers
        Default: one per usable core.
    """
    from distributed import LocalCluster

    n = n_workers or len(os.sched_getaffinity(0))
    # Nanny's env is set in the worker process after it has started, before it runs a task; numba reads it at
    # import, which in a worker spawned for a script that imports rotorlib at its top comes first: the task
    # reconciles the two (numba_follows_environment). Not distributed.nanny.pre-spawn-environ: the nanny applies
    # that to its own, i.e. this, process's os.environ and leaves it there, and numba here then refuses to compile
    # ("Cannot set NUMBA_NUM_THREADS to a different value once the threads have been launched").
    env = {"NUMBA_NUM_THREADS": os.environ.get("NUMBA_NUM_THREADS", "1"), **kwargs.pop("env", {})}
    options = {"threads_per_worker": 1, "processes": True, "dashboard_address": None, **kwargs}
    return LocalCluster(n_workers=n, env=env, **options)


def check_cluster(client: Any) -> None:
    """Refuse a cluster whose scheduler or workers cannot import this rotorlib (before any task is sent).

    The scheduler unpickles the tasks too (it needs ``rotorlib.atlas`` importable), the workers run them. A worker
    that joins later is still checked, chunk by chunk, by :meth:`~rotorlib.atlas.Study._store`.
    """
    here = source_hash()
    try:
        found = {"scheduler": client.run_on_scheduler(source_hash), **client.run(source_hash)}
    except Exception as exc:
        raise RotorlibError(f"atlas: the Dask cluster at {client.scheduler.address} cannot run rotorlib ({exc}): "
                            "allowed: a scheduler and workers that import the same rotorlib as the client "
                            "(install it there, or set PYTHONPATH)") from exc
    bad = sorted(k for k, v in found.items() if v != here)
    if bad:
        raise RotorlibError(f"atlas: the rotorlib source on {', '.join(bad)} ({found[bad[0]][:12]}) differs from "
                            f"the client's ({here[:12]}, {Path(__file__).parent}): allowed: a scheduler and workers "
                            "that import the same rotorlib as the client (install it there, or set PYTHONPATH)")


@contextlib.contextmanager
def _client(scheduler: Any, n_workers: int | None) -> Iterator[Any]:
    """A ``distributed.Client`` for ``scheduler``; what this opens, it closes."""
    from distributed import Client

    if isinstance(scheduler, Client):
        yield scheduler
        return
    if not isinstance(scheduler, str):
        raise InputError(f"Study.run: scheduler = {scheduler!r}: allowed: None, 'local', 'synchronous', an "
                         "address 'tcp://host:port' or a distributed.Client")
    if scheduler == "local":
        with local_cluster(n_workers) as cluster, Client(cluster, set_as_default=False) as client:
            yield client
        return
    try:  # waits up to the Dask setting distributed.comm.timeouts.connect (30 s unless configured)
        client = Client(scheduler, set_as_default=False)
    except (OSError, TimeoutError) as exc:
        raise RotorlibError(f"atlas: cannot reach the Dask scheduler at {scheduler!r} ({exc}): allowed: the "
                            f"address of a running scheduler (argument or ${ENV_SCHEDULER})") from exc
    with client:
        yield client


def default_scheduler(scheduler: Any) -> Any:
    """``scheduler``, or if None the one ``$ROTORLIB_DASK_SCHEDULER`` names, else ``"local"``."""
    return scheduler if scheduler is not None else os.environ.get(ENV_SCHEDULER) or "local"


@contextlib.contextmanager
def connect(scheduler: Any, n_workers: int | None, timeout_s: float = WORKER_TIMEOUT_S) -> Iterator[Any]:
    """A ``distributed.Client`` for ``scheduler`` (a local cluster of ``n_workers``, an address or a client) that
    has a worker within ``timeout_s`` seconds and whose scheduler and workers run this rotorlib
    (:func:`wait_for_workers`, :func:`check_cluster`); what this opens, it closes."""
    with _client(scheduler, n_workers) as client:
        wait_for_workers(client, timeout_s)
        check_cluster(client)
        yield client


def wait_for_workers(client: Any, timeout_s: float) -> None:
    """Refuse a cluster that has no worker after ``timeout_s`` seconds (its tasks would wait for one forever)."""
    try:
        client.wait_for_workers(1, timeout=timeout_s)
    except TimeoutError:
        address = client.scheduler.address
        raise RotorlibError(f"atlas: the Dask cluster at {address} has no worker after {timeout_s:g} s: allowed: a "
                            f"cluster with workers (start them with: dask worker {address} --nworkers N --nthreads "
                            "1), or a longer Study.run(worker_timeout_s=...)") from None
