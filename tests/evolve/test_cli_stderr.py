"""The command line prints one line per warning and per fault, and keeps Dask's loggers quiet."""

from __future__ import annotations

import io
import logging
import os
import warnings

from rich.console import Console

from bolero_app.cli.stderr_lines import one_line_stderr
from bolero_data import graphs_dir


def test_a_warning_is_one_line_without_a_source_line(cli, tmp_path):
    graph = tmp_path / "extra.yml"
    text = (graphs_dir() / "easy4_cpg.yml").read_text(encoding="utf-8")
    graph.write_text(text + "bogus_top_key: 1\n", encoding="utf-8")
    line = len(text.splitlines()) + 1
    code, _, err = cli("graph", "validate", graph)
    assert code == 0, err
    assert err.splitlines() == [f"warning: {graph}:{line}: unknown top-level key "
                                "'bogus_top_key' kept"]


def _console() -> tuple[Console, io.StringIO]:
    text = io.StringIO()
    return Console(file=text, width=300, color_system=None), text


def test_log_records_are_one_line_and_dask_is_quiet():
    console, text = _console()
    before = warnings.showwarning
    old = os.environ.get("DASK_LOGGING__DISTRIBUTED")
    with one_line_stderr(console):
        assert os.environ["DASK_LOGGING__DISTRIBUTED"] == "critical"  # for Dask workers
        logging.getLogger("bolero_core.parallel").warning(
            "a worker process died (%s); its evaluation runs again\non another worker", "signal 9")
        logging.getLogger("distributed.scheduler").error("Task marked as failed because ...")
        logging.getLogger("distributed.nanny").warning("Worker process 7 was killed by signal 9")
        warnings.warn("overflow in exp", RuntimeWarning, stacklevel=1)
    assert text.getvalue().splitlines() == [
        "warning: a worker process died (signal 9); its evaluation runs again on another worker",
        "warning: overflow in exp (RuntimeWarning)"]
    assert warnings.showwarning is before
    assert os.environ.get("DASK_LOGGING__DISTRIBUTED") == old
    assert not any(h.__class__.__name__ == "_ConsoleHandler" for h in logging.getLogger().handlers)


def test_verbose_keeps_dask_loggers():
    console, text = _console()
    with one_line_stderr(console, verbose=True):
        logging.getLogger("distributed.scheduler").error("Task marked as failed")
    assert text.getvalue().splitlines() == ["error: Task marked as failed"]
