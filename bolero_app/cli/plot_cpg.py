"""``bolero plot cpg``: the four panels of the paper's Figure 5 for one joint (docs/cpg.md)."""

from __future__ import annotations

from pathlib import Path

import typer

from .output import wrote

__all__ = ["plot_cpg_cmd"]


def plot_cpg_cmd(
    graph: Path = typer.Argument(..., help="CPG controller graph (.yml)."),
    output: Path = typer.Option(..., "--output", "-o", help="Image file (.png, .pdf, .svg)."),
    leg: str = typer.Option(None, "--leg", help="Leg name or 0-based index (default: first)."),
    joint: str = typer.Option(None, "--joint",
                              help="Joint name or 0-based index within the leg (default: "
                                   "the joint with the largest motion)."),
    cycles: float = typer.Option(2.0, "--cycles", min=0.1, help="Gait cycles shown."),
) -> None:
    """Plot global phase, pulse, local phase and joint pattern of one joint over two cycles."""
    import bagel
    from bagel.cpg.plot import plot_cpg

    wrote(plot_cpg(bagel.load_graph(graph), output, leg=leg, joint=joint, cycles=cycles))
