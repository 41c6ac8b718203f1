"""``bolero graph export --c-bagel GRAPH -o OUT.yml``: a graph file for DFKI's c_bagel."""

from __future__ import annotations

from pathlib import Path

import typer

from .output import wrote

__all__ = ["export_cmd"]


def export_cmd(
    source: str = typer.Argument(..., help="Graph file (.yml), or a results folder (its best graph)."),
    output: Path = typer.Option(..., "--output", "-o", help="The YAML file to write."),
    c_bagel: bool = typer.Option(False, "--c-bagel",
                                 help="Flatten and keep only c_bagel's node types and keys "
                                      "(the only format so far; required)."),
    allow_dir: list[Path] = typer.Option(
        None, "--allow-dir", help="Extra folder sub-graph files may be read from (repeatable)."),
) -> None:
    """Write a flattened graph with only c_bagel's node types and keys, every key written.

    A graph c_bagel would not run alike is refused; MEDIAN ports are warned about.
    """
    if not c_bagel:
        raise typer.BadParameter("choose the format: --c-bagel")
    from ..evolution.export import export_c_bagel

    wrote(export_c_bagel(source, output, allowed_dirs=allow_dir or None))
