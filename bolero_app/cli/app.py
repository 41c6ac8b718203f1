"""Root typer application; command groups register themselves in :mod:`.commands`."""

from __future__ import annotations

import typer
from rich.console import Console

__all__ = ["app", "console", "is_user_error", "USER_ERROR_MODULES"]

console = Console(stderr=True)

app = typer.Typer(
    name="bolero",
    help="Behaviour learning for legged robots: BAGEL graphs, SABRE evolution, MuJoCo locomotion.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
)

# Errors from these packages that derive from ValueError are user errors.
USER_ERROR_MODULES = ("bagel", "sabre", "locomotion_env", "bolero_core", "bolero_app")


def is_user_error(exc: BaseException) -> bool:
    """True for an error caused by bad input (one red line, exit 2), not a bug."""
    if isinstance(exc, FileNotFoundError | IsADirectoryError | PermissionError):
        return True
    module = type(exc).__module__.split(".")[0]
    return isinstance(exc, ValueError) and module in USER_ERROR_MODULES


@app.callback()
def _root(
    verbose: bool = typer.Option(False, "--verbose", "-v", help="Show tracebacks of errors."),
) -> None:
    """Behaviour learning for legged robots."""


# Command groups: importing them registers their commands on ``app``.
from . import env, evolve, graph, plot, run  # noqa: E402, F401, I001
from . import graph_cpg, plot_cpg  # noqa: E402, F401
from . import plot_run  # noqa: E402, F401
from . import graph_export  # noqa: E402, F401
