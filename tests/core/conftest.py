"""Fixtures of the bolero_core tests."""

from __future__ import annotations

import pytest


@pytest.fixture
def cli_error(cli):
    """``cli_error(*args)``: run ``bolero ARGS``, check exit status 2 and exactly one line of
    output (no traceback), and return that line."""
    def run(*args) -> str:
        code, out, err = cli(*args)
        assert code == 2, err
        lines = (out + err).strip().splitlines()
        assert len(lines) == 1, lines
        assert "Traceback" not in lines[0]
        return lines[0]

    return run
