"""Parallel and distributed evaluation back-ends behind the one batch interface.

- :class:`SerialEvaluator`: in process (``--workers 1``).
- :class:`ProcessPoolEvaluator`: local worker processes, one per core (the default).
- :class:`DaskEvaluator`: a Dask cluster (``--dask tcp://HOST:PORT`` or ``--dask local:N``).
- :func:`make_evaluator`: picks one from the command-line options.

Every evaluation carries its own seed, so results do not depend on the back-end
or the number of workers. See ``docs/cluster.md``.
"""

from __future__ import annotations

from typing import Any

from .common import (
    DEFAULT_FAILURE_FITNESS,
    EvaluatorStats,
    available_cores,
    evaluate_chunk,
    worker_threads,
)
from .dask_address import parse_dask_address
from .errors import ParallelError
from .factory import make_evaluator
from .pool import ProcessPoolEvaluator
from .serial import SerialEvaluator

__all__ = [
    "DEFAULT_FAILURE_FITNESS",
    "DaskEvaluator",
    "EvaluatorStats",
    "ParallelError",
    "ProcessPoolEvaluator",
    "SerialEvaluator",
    "available_cores",
    "evaluate_chunk",
    "make_evaluator",
    "parse_dask_address",
    "worker_threads",
]


def __getattr__(name: str) -> Any:
    # distributed is imported only when a Dask back-end is asked for.
    if name == "DaskEvaluator":
        from .dask_backend import DaskEvaluator

        return DaskEvaluator
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
