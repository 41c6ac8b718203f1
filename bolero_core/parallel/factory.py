"""Choose a back-end from the command-line options ``--workers`` and ``--dask``."""

from __future__ import annotations

import re

from ..evaluation import Evaluator, Task
from .common import available_cores
from .errors import ParallelError

__all__ = ["make_evaluator", "parse_dask_address"]

_LOCAL = re.compile(r"local:(\d+)")
_REMOTE = re.compile(r"(tcp|tls|ucx|ws|wss)://[^\s/:]+:\d+")


def parse_dask_address(address: str) -> tuple[str, int | None]:
    """Check a ``--dask`` value.

    Parameters
    ----------
    address : str
        ``local:N`` (start a LocalCluster of N worker processes) or a
        scheduler address such as ``tcp://HOST:PORT``.

    Returns
    -------
    kind : {"local", "remote"}
    n_workers : int or None
        N for ``local:N``.
    """
    text = address.strip()
    if match := _LOCAL.fullmatch(text):
        n = int(match.group(1))
        if n < 1:
            raise ParallelError(f"--dask {address!r}: a local cluster needs at least 1 worker")
        return "local", n
    if _REMOTE.fullmatch(text):
        return "remote", None
    raise ParallelError(
        f"--dask {address!r} is neither 'local:N' (e.g. local:4) nor a scheduler address "
        "'tcp://HOST:PORT' (e.g. tcp://10.0.0.5:8786)"
    )


def make_evaluator(
    task: Task,
    workers: int | None = None,
    dask: str | None = None,
    timeout: float | None = None,
    **options: object,
) -> Evaluator:
    """The evaluator the command line asks for.

    Parameters
    ----------
    task : callable
        ``task(candidate, seed) -> EvaluationResult``.
    workers : int, optional
        Local worker processes; default one per available core. 1 evaluates in
        process (no timeout then).
    dask : str, optional
        ``local:N`` or ``tcp://HOST:PORT``; excludes ``workers``.
    timeout : float, optional
        Seconds one evaluation may run (retried once, then failed).
    **options
        Passed on to the back-end (``retries``, ``failure_fitness``, ``chunk_size``, ...).

    Returns
    -------
    evaluator : Evaluator
        A :class:`SerialEvaluator`, :class:`ProcessPoolEvaluator` or :class:`DaskEvaluator`.
    """
    if dask is not None:
        if workers is not None:
            raise ParallelError(
                "--workers and --dask exclude each other (a Dask cluster has its own workers)"
            )
        parse_dask_address(dask)
        from .dask_backend import DaskEvaluator

        return DaskEvaluator(task, dask, timeout=timeout, **options)
    if workers is not None and workers < 1:
        raise ParallelError(f"--workers must be at least 1, got {workers}")
    n = available_cores() if workers is None else int(workers)
    if n == 1:
        from .serial import SerialEvaluator

        serial_options = {k: v for k, v in options.items() if k == "failure_fitness"}
        return SerialEvaluator(task, timeout=timeout, **serial_options)
    from .pool import ProcessPoolEvaluator

    return ProcessPoolEvaluator(task, n_workers=n, timeout=timeout, **options)
