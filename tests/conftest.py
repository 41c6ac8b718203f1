"""Shared fixtures and test settings."""

from __future__ import annotations

import os

# One BLAS thread: small linear algebra in many tests is far slower with thread
# contention on a 2-core machine. Set before numpy is first imported.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MUJOCO_GL", "egl")

from collections.abc import Callable  # noqa: E402
from pathlib import Path  # noqa: E402
from typing import Any, NamedTuple  # noqa: E402

import pytest  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
DATA = Path(__file__).resolve().parent / "data"


@pytest.fixture
def root() -> Path:
    """The repository's root folder."""
    return ROOT


@pytest.fixture
def data_dir() -> Path:
    """Folder of the test data files."""
    return DATA


#: Set by .ci/run, which installs the system tools: a missing one then fails, not skips.
REQUIRE_TOOLS = os.environ.get("BOLERO_REQUIRE_SYSTEM_TOOLS", "") not in ("", "0")


@pytest.fixture
def system_tool():
    """``system_tool(name, *alternatives)``: the path of a program on PATH.

    A missing program skips the test (the Debian package to install is in .ci/run), or
    fails it when ``BOLERO_REQUIRE_SYSTEM_TOOLS=1`` (as in CI).
    """
    import shutil

    def find(name: str, *alternatives: str) -> str:
        for candidate in (name, *alternatives):
            path = shutil.which(candidate)
            if path is not None:
                return path
        message = f"{name} is not installed (.ci/run installs it with apt-get)"
        if REQUIRE_TOOLS:
            pytest.fail(message)
        pytest.skip(message)

    return find


class CliResult(NamedTuple):
    """What one ``bolero`` command did: exit status, stdout and stderr."""

    code: int
    out: str
    err: str


@pytest.fixture
def cli(capsys) -> Callable[..., CliResult]:
    """Run ``bolero ARGS`` in this process through ``main()``, as the console script does.

    Call it with the command's arguments (paths and numbers are turned into strings); it
    returns a :class:`CliResult` (``code, out, err = cli("graph", "info", path)``). Output
    printed before the call is not part of the result.
    """
    from bolero_app.cli import main

    def run(*args: Any) -> CliResult:
        capsys.readouterr()
        try:
            main([str(a) for a in args])
        except SystemExit as exc:
            code = exc.code
        else:
            code = 0
        captured = capsys.readouterr()
        return CliResult(0 if code is None else int(code), captured.out, captured.err)

    return run
