"""One line on stderr per warning, for the command line only (a library keeps Python's defaults).

- A Python warning prints ``warning: MESSAGE`` (with its category when that is not a
  ``UserWarning``, e.g. a ``RuntimeWarning``), not Python's two lines with a source line.
- A log record of ours (e.g. ``bolero_core.parallel``: a worker died, an
  evaluation timed out, and that no results were lost) prints the same way.
- Dask's own loggers (``distributed``, ``tornado``, ``bokeh``), in this process and
  in the worker processes it starts, are quiet: what matters of theirs, ours says in
  one line. ``--verbose`` shows their warnings and errors too (and tracebacks of errors).
"""

from __future__ import annotations

import logging
import os
import sys
import warnings
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from rich.markup import escape

__all__ = ["one_line_stderr", "QUIET_LOGGERS"]

#: Loggers of other packages that the command line keeps quiet (unless ``--verbose``).
QUIET_LOGGERS = ("distributed", "tornado", "bokeh", "asyncio")

# Read by Dask in every process that imports it later, local Dask workers included.
_DASK_LOG_VARIABLE = "DASK_LOGGING__DISTRIBUTED"


def _one_line(text: str) -> str:
    return " ".join(part.strip() for part in str(text).splitlines() if part.strip())


class _ConsoleHandler(logging.Handler):
    """Prints each record as one ``warning:``/``error:`` line on the console."""

    def __init__(self, console: Any) -> None:
        super().__init__(logging.WARNING)
        self.console = console

    def emit(self, record: logging.LogRecord) -> None:
        try:
            kind = "error" if record.levelno >= logging.ERROR else "warning"
            colour = "red" if kind == "error" else "yellow"
            self.console.print(f"[{colour}]{kind}:[/{colour}] {escape(_one_line(record.getMessage()))}",
                               highlight=False, soft_wrap=True)
        except Exception:  # noqa: BLE001 - logging must never raise
            self.handleError(record)


def _is_ours(record: logging.LogRecord) -> bool:
    return record.name.split(".")[0] not in QUIET_LOGGERS


@contextmanager
def one_line_stderr(console: Any, verbose: bool = False) -> Iterator[None]:
    """Within the block, warnings and log records print as one line each on ``console``.

    Parameters
    ----------
    console : rich.console.Console
        The command line's stderr console.
    verbose : bool
        Keep Dask's loggers as they are (``--verbose``).
    """

    def show(message, category, filename, lineno, file=None, line=None) -> None:
        name = "" if issubclass(category, UserWarning) else f" ({category.__name__})"
        console.print(f"[yellow]warning:[/yellow] {escape(_one_line(str(message)))}{name}",
                      highlight=False, soft_wrap=True)

    root = logging.getLogger()
    handler = _ConsoleHandler(console)
    old_level = os.environ.get(_DASK_LOG_VARIABLE)
    if not verbose:
        handler.addFilter(_is_ours)
        # Dask adds its own stderr handler only when the root logger has none; in a
        # process that imported it already, its level is set here.
        os.environ[_DASK_LOG_VARIABLE] = "critical"
    quieted = {}
    if not verbose and "distributed" in sys.modules:
        for name in QUIET_LOGGERS:
            logger = logging.getLogger(name)
            quieted[name] = logger.level
            logger.setLevel(logging.CRITICAL)
    root.addHandler(handler)
    with warnings.catch_warnings():  # puts warnings.showwarning back at the end
        warnings.showwarning = show
        try:
            yield
        finally:
            root.removeHandler(handler)
            for name, level in quieted.items():
                logging.getLogger(name).setLevel(level)
            if not verbose:
                if old_level is None:
                    os.environ.pop(_DASK_LOG_VARIABLE, None)
                else:
                    os.environ[_DASK_LOG_VARIABLE] = old_level
