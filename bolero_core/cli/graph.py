"""``bolero graph ...``: validate, inspect, run, draw, flatten and export BAGEL graphs."""

from __future__ import annotations

import typer

from .app import app

graph_app = typer.Typer(help="Work with BAGEL graph files.", no_args_is_help=True)
app.add_typer(graph_app, name="graph")
