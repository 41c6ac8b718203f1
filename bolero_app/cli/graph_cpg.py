"""``bolero graph new cpg``: write a new CPG controller graph (docs/cpg.md)."""

from __future__ import annotations

from pathlib import Path

import typer

from .output import console

__all__ = ["new_cpg_cmd"]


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
    from ..graph_templates import write_cpg_controller

    graph, n = write_cpg_controller(output, legs, joints_per_leg, kernels, frequency=frequency,
                                    duty=duty, frequency_input=frequency_input, force=force)
    console.print(f"wrote {output}: {legs} legs x {joints_per_leg} joints x {kernels} kernels, "
                  f"{len(graph.output_names)} outputs, {n} declared parameters", highlight=False,
                  soft_wrap=True)
