"""Choose a back-end from the command-line options ``--workers`` and ``--dask``."""

from __future__ import annotations

from ..evaluation import Evaluator, Task
from .common import available_cores
from .dask_address import parse_dask_address
from .errors import ParallelError

__all__ = ["make_evaluator"]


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
