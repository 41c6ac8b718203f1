"""The ``bolero`` command line.

Each command group lives in its own module and imports heavy packages only
inside the command that needs them; :mod:`.app` assembles them into one typer app. An expected error (a bad graph, config or
robot file) prints one red line and exits with status 2; a traceback is shown only
with ``--verbose``.
"""

from __future__ import annotations

import signal
import sys

from rich.markup import escape

from .app import app
from .output import console, is_user_error
from .stderr_lines import one_line_stderr

__all__ = ["main", "app"]


def main(argv: list[str] | None = None) -> None:
    """Entry point of the ``bolero`` console script."""
    args = list(sys.argv[1:] if argv is None else argv)
    verbose = "--verbose" in args or "-v" in args
    try:
        # standalone mode: typer handles usage errors and --help itself (exit 0 or 2)
        with one_line_stderr(console, verbose):
            app(args=args, prog_name="bolero")
    except SystemExit:
        raise
    except KeyboardInterrupt as exc:  # a second Ctrl-C or SIGTERM (Aborted) carries its signal
        console.print("[yellow]interrupted[/yellow]")
        sys.exit(128 + getattr(exc, "signum", signal.SIGINT))
    except Exception as exc:  # the one place that turns errors into exit codes
        if verbose:
            console.print_exception()
        if is_user_error(exc):
            console.print(f"[red]error:[/red] {escape(str(exc))}", highlight=False, soft_wrap=True)
            sys.exit(2)
        console.print(f"[red]internal error:[/red] {type(exc).__name__}: {escape(str(exc))}"
                      " (run with --verbose for the traceback)", highlight=False, soft_wrap=True)
        sys.exit(1)
