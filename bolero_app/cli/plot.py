"""``bolero plot ...``: figures of graphs, runs and gaits."""

from __future__ import annotations

import typer

from .app import app

plot_app = typer.Typer(help="Plot CPG patterns, learning curves and gaits.", no_args_is_help=True)
app.add_typer(plot_app, name="plot")
