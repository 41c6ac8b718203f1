"""``bolero graph new cpg``: write a new CPG controller graph (docs/cpg.md)."""

from __future__ import annotations

from pathlib import Path

import typer

from .app import console
from .graph import graph_app

__all__ = ["new_app"]

new_app = typer.Typer(help="Write new graph files from templates.", no_args_is_help=True)
graph_app.add_typer(new_app, name="new")


@new_app.command("cpg")
def new_cpg_cmd(
    output: Path = typer.Option(..., "--output", "-o", help="Graph file to write (.yml)."),
    legs: int = typer.Option(4, "--legs", min=1, help="Number of legs L."),
    joints_per_leg: int = typer.Option(4, "--joints-per-leg", min=1,
                                       help="Joints per leg J."),
    kernels: int = typer.Option(2, "--kernels", min=1,
                                help="Gaussian kernels per joint pattern K."),
    frequency: float = typer.Option(0.5, "--frequency", help="Gait frequency (Hz, 0.2 to 3)."),
    duty: float = typer.Option(0.5, "--duty", help="Duty of every leg (0.05 to 0.95)."),
    frequency_input: bool = typer.Option(
        False, "--frequency-input/--no-frequency-input",
        help="Add a graph input 'frequency' (Hz) that is added to the tuned frequency."),
    force: bool = typer.Option(False, "--force", "-f", help="Overwrite an existing file."),
) -> None:
    """Write a CPG controller: one phase generator, per leg pulse and slope, per joint a pattern.

    Outputs are named {leg}_{joint} (EASY4's fl fr rl rr and hip_yaw hip_roll hip_pitch knee
    for 4 legs of 4 joints); every tunable value is declared with its bounds.
    """
    from bagel import save_graph
    from bagel.cpg import new_controller

    if output.exists() and not force:
        from bagel import BagelError

        raise BagelError(f"{output} exists already (use --force to overwrite it)")
    graph = new_controller(legs, joints_per_leg, kernels, frequency=frequency, duty=duty,
                           frequency_input=frequency_input)
    save_graph(graph, output)
    from bagel import ParameterView

    n = len(ParameterView(graph, declared_only=True))
    console.print(f"wrote {output}: {legs} legs x {joints_per_leg} joints x {kernels} kernels, "
                  f"{len(graph.output_names)} outputs, {n} declared parameters", highlight=False)
