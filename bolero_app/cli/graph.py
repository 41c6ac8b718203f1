"""``bolero graph ...``: validate, inspect, run, draw and flatten BAGEL graphs.

Results go to stdout (tables, DOT, YAML, JSON); messages go to the stderr console.
A bad graph or a bad input raises :class:`bagel.BagelError`, which the CLI's ``main()``
prints as one red line with exit status 2. The work is done by ``bagel`` and
:mod:`bolero_app.graph_sources`, :mod:`bolero_app.graph_run` and :mod:`bolero_app.tables`.
"""

from __future__ import annotations

from pathlib import Path

import typer

from .output import console, stdout_console, wrote

__all__ = ["validate_cmd", "info_cmd", "run_cmd", "dot_cmd", "draw_cmd", "flatten_cmd",
           "schema_cmd"]

_SEARCH_HELP = "Extra folder to look up sub-graph files in (repeatable)."
_ALLOW_HELP = ("Extra folder sub-graph files may be read from, besides the graph's own folder "
               "tree, the search path and the shipped library (repeatable).")


def validate_cmd(
    files: list[Path] = typer.Argument(..., help="Graph files (.yml) to check."),
    search_path: list[Path] = typer.Option(None, "--search-path", "-I", help=_SEARCH_HELP),
    allow_dir: list[Path] = typer.Option(None, "--allow-dir", help=_ALLOW_HELP),
    c_bagel: bool = typer.Option(False, "--c-bagel",
                                 help="Also list, one line each, what c_bagel would not load "
                                      "or would compute differently (MEDIAN ports as notes)."),
) -> None:
    """Check graph files: print OK per valid file, one error line per invalid file (exit 2).

    With --c-bagel a file is OK only if c_bagel would also load it and compute the same.
    """
    from rich.markup import escape

    from ..graph_sources import c_bagel_report, check_graph_files

    failed = 0
    for path, error in check_graph_files(files, search_path, allow_dir):
        problems = [] if error is not None or not c_bagel else \
            c_bagel_report(path, search_path, allow_dir)
        for p in problems:
            label = "[red]c_bagel:[/red]" if p.fatal else "[yellow]note:[/yellow]"
            console.print(f"{label} {escape(p.text)}", highlight=False, soft_wrap=True)
        if error is None and not any(p.fatal for p in problems):
            typer.echo(f"OK {path}")
        elif error is None:
            failed += 1
        else:
            failed += 1
            console.print(f"[red]error:[/red] {escape(str(error))}", highlight=False,
                          soft_wrap=True)
    if failed:
        raise typer.Exit(2)


def info_cmd(
    file: Path = typer.Argument(..., help="Graph file (.yml)."),
    search_path: list[Path] = typer.Option(None, "--search-path", "-I", help=_SEARCH_HELP),
    allow_dir: list[Path] = typer.Option(None, "--allow-dir", help=_ALLOW_HELP),
) -> None:
    """Show inputs, outputs, node and edge counts, the delay edges and the parameters."""
    from ..graph_sources import load_graph_file
    from ..tables import graph_summary_tables

    out = stdout_console()
    for table in graph_summary_tables(load_graph_file(file, search_path, allow_dir), title=str(file)):
        out.print(table)


def run_cmd(
    file: Path = typer.Argument(..., help="Graph file (.yml)."),
    steps: int = typer.Option(None, "--steps", "-n", min=1,
                              help="Number of steps (default: the CSV's rows, else 1)."),
    inputs: list[str] = typer.Option(None, "--input", "-i", metavar="NAME=VALUE",
                                     help="Constant value of one graph input (repeatable)."),
    input_csv: Path = typer.Option(None, "--input-csv", metavar="FILE",
                                   help="CSV: a header of input names, one row per step."),
    as_json: bool = typer.Option(False, "--json",
                                 help="Print JSON: output names and one list of values per step."),
    csv_out: Path = typer.Option(None, "--csv", metavar="OUT", help="Write the outputs as CSV."),
    plot: Path = typer.Option(None, "--plot", metavar="OUT.png", help="Plot the outputs."),
    backend: str = typer.Option("compiled", help="Evaluator: compiled or interpreter."),
    search_path: list[Path] = typer.Option(None, "--search-path", "-I", help=_SEARCH_HELP),
    allow_dir: list[Path] = typer.Option(None, "--allow-dir", help=_ALLOW_HELP),
) -> None:
    """Run a graph from reset for some steps and print (or save) its outputs.

    Inputs not given are 0. Values keep full float precision; NaN and infinity are
    written NaN / Infinity / -Infinity in --json (as Python's json module reads and
    writes them) and nan / inf / -inf in CSV.
    """
    if as_json and csv_out is not None:
        raise typer.BadParameter("give either --json or --csv, not both", param_hint="--json")
    from ..graph_run import outputs_json, run_graph, write_outputs_csv
    from ..graph_sources import load_graph_file
    from ..tables import values_table

    graph = load_graph_file(file, search_path, allow_dir)
    values, missing = run_graph(graph, inputs or [], input_csv, steps, backend)
    if missing:
        console.print(f"inputs not given are 0: {', '.join(missing)}", highlight=False,
                      soft_wrap=True)
    names = graph.output_names
    if as_json:
        typer.echo(outputs_json(names, values))
    elif csv_out is not None:
        write_outputs_csv(csv_out, names, values)
        console.print(f"wrote {len(values)} steps to {csv_out}", highlight=False, soft_wrap=True)
    elif plot is None:
        stdout_console().print(values_table(names, values))
    if plot is not None:
        from bagel.draw import plot_outputs

        plot_outputs(names, values, plot, title=file.name)
        wrote(plot)


def dot_cmd(
    file: Path = typer.Argument(..., help="Graph file (.yml)."),
    output: Path = typer.Option(None, "--output", "-o", help="Write here instead of stdout."),
    search_path: list[Path] = typer.Option(None, "--search-path", "-I", help=_SEARCH_HELP),
    allow_dir: list[Path] = typer.Option(None, "--allow-dir", help=_ALLOW_HELP),
) -> None:
    """Print the graph in Graphviz DOT format (render it with: dot -Tsvg); delays are dashed."""
    from bagel.dot import to_dot

    from ..graph_sources import load_graph_file

    text = to_dot(load_graph_file(file, search_path, allow_dir))
    if output is None:
        typer.echo(text, nl=False)
    else:
        output.write_text(text, encoding="utf-8")
        wrote(output)


def draw_cmd(
    file: Path = typer.Argument(..., help="Graph file (.yml)."),
    output: Path = typer.Option(..., "--output", "-o", help="Image file (.png, .svg or .pdf)."),
    search_path: list[Path] = typer.Option(None, "--search-path", "-I", help=_SEARCH_HELP),
    allow_dir: list[Path] = typer.Option(None, "--allow-dir", help=_ALLOW_HELP),
) -> None:
    """Draw the graph with matplotlib (layered layout; delay edges dashed)."""
    from bagel.draw import save_drawing

    from ..graph_sources import load_graph_file

    save_drawing(load_graph_file(file, search_path, allow_dir), output, title=file.name)
    wrote(output)


def flatten_cmd(
    file: Path = typer.Argument(..., help="Graph file (.yml)."),
    output: Path = typer.Option(None, "--output", "-o", help="Write here instead of stdout."),
    search_path: list[Path] = typer.Option(None, "--search-path", "-I", help=_SEARCH_HELP),
    allow_dir: list[Path] = typer.Option(None, "--allow-dir", help=_ALLOW_HELP),
) -> None:
    """Inline all sub-graphs: one graph file without SUBGRAPH nodes, computing the same."""
    import bagel

    from ..graph_sources import load_graph_file

    flat = bagel.flatten(load_graph_file(file, search_path, allow_dir))
    if output is None:
        typer.echo(flat.to_yaml_string(), nl=False)
    else:
        bagel.save_graph(flat, output)
        wrote(output)


def schema_cmd() -> None:
    """Print where the graph file's JSON Schema is and the line that hooks it into VS Code."""
    from bagel.schema import schema_modeline, schema_path

    typer.echo(str(schema_path()))
    typer.echo(schema_modeline())
