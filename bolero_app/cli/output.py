"""Where the ``bolero`` commands write: the stderr console for messages, stdout for results.

A leaf module: the command modules import it, it imports none of them.
"""

from __future__ import annotations

from pathlib import Path

from rich.console import Console

__all__ = ["console", "stdout_console", "wrote", "is_user_error", "USER_ERROR_MODULES"]

#: Messages, progress and errors (stderr), so that stdout carries only results.
console = Console(stderr=True)

# Errors from these packages that derive from ValueError are user errors.
USER_ERROR_MODULES = ("bagel", "sabre", "locomotion_env", "bolero_core", "bolero_app")


def stdout_console(wide: bool = True) -> Console:
    """A rich console on stdout for result tables.

    ``wide``: at least 160 columns when writing to a file or pipe (graph tables with long
    port names); the score tables keep the terminal's width.
    """
    out = Console(soft_wrap=True)
    if wide and not out.is_terminal:
        out.width = max(out.width, 160)
    return out


def wrote(path: str | Path, detail: str = "") -> None:
    """The message ``wrote PATH`` (and ``detail``) on stderr."""
    console.print(f"wrote {path}{detail}", highlight=False, soft_wrap=True)


def is_user_error(exc: BaseException) -> bool:
    """True for an error caused by bad input (one red line, exit 2), not a bug."""
    if isinstance(exc, FileNotFoundError | IsADirectoryError | PermissionError):
        return True
    module = type(exc).__module__.split(".")[0]
    return isinstance(exc, ValueError) and module in USER_ERROR_MODULES
