"""``bolero bench``: the benchmark-suite runner (docs/bench.md).

:func:`load_bench_config` reads a suite (problems, methods, seeds), :func:`run_bench`
runs its cells resumably and writes the results folder.
"""

from .config import BenchConfig, load_bench_config
from .runner import run_bench

__all__ = ["BenchConfig", "load_bench_config", "run_bench"]
