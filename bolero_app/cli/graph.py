"""``bolero graph ...``: validate, inspect, run, draw, flatten and export BAGEL graphs.

Results go to stdout (tables, DOT, YAML, JSON); messages go to the stderr console.
A bad graph or a bad input raises :class:`bagel.BagelError`, which the CLI's ``main()``
prints as one red line with exit status 2. The commands are thin: the work is done by
``bagel`` and by the small helpers at the end of this module.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import typer

from .app import app, console

if TYPE_CHECKING:
    import numpy as np
    from rich.table import Table

    from bagel import Graph

__all__ = ["graph_app", "input_matrix", "outputs_json", "write_outputs_csv", "summary_tables"]

graph_app = typer.Typer(help="Work with BAGEL graph files.", no_args_is_help=True)
app.add_typer(graph_app, name="graph")

_SEARCH_HELP = "Extra folder to look up sub-graph files in (repeatable)."


@graph_app.command("validate")
def validate_cmd(
    files: list[Path] = typer.Argument(..., help="Graph files (.yml) to check."),
    search_path: list[Path] = typer.Option(None, "--search-path", "-I", help=_SEARCH_HELP),
) -> None:
    """Check graph files: print OK per valid file, one error line per invalid file (exit 2)."""
    from rich.markup import escape

    import bagel

    failed = 0
    for path in files:
        try:
            bagel.validate(_load(path, search_path))
        except bagel.BagelError as exc:
            failed += 1
            console.print(f"[red]error:[/red] {escape(str(exc))}", highlight=False, soft_wrap=True)
        else:
            typer.echo(f"OK {path}")
    if failed:
        raise typer.Exit(2)


@graph_app.command("info")
def info_cmd(
    file: Path = typer.Argument(..., help="Graph file (.yml)."),
    search_path: list[Path] = typer.Option(None, "--search-path", "-I", help=_SEARCH_HELP),
) -> None:
    """Show inputs, outputs, node and edge counts, the delay edges and the parameters."""
    out = _stdout()
    for table in summary_tables(_load(file, search_path), title=str(file)):
        out.print(table)


@graph_app.command("run")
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
) -> None:
    """Run a graph from reset for some steps and print (or save) its outputs.

    Inputs not given are 0. Values keep full float precision; NaN and infinity are
    written NaN / Infinity / -Infinity in --json (as Python's json module reads and
    writes them) and nan / inf / -inf in CSV.
    """
    if as_json and csv_out is not None:
        raise typer.BadParameter("give either --json or --csv, not both", param_hint="--json")
    graph = _load(file, search_path)
    matrix, missing = input_matrix(graph, inputs or [], input_csv, steps)
    if missing:
        console.print(f"inputs not given are 0: {', '.join(missing)}", highlight=False,
                      soft_wrap=True)
    values = graph.compile(backend=backend).run(matrix)
    if as_json:
        typer.echo(outputs_json(graph.output_names, values))
    elif csv_out is not None:
        write_outputs_csv(csv_out, graph.output_names, values)
        console.print(f"wrote {len(values)} steps to {csv_out}", highlight=False, soft_wrap=True)
    elif plot is None:
        _stdout().print(_values_table(graph.output_names, values))
    if plot is not None:
        from bagel.draw import plot_outputs

        plot_outputs(graph.output_names, values, plot, title=file.name)
        console.print(f"wrote {plot}", highlight=False, soft_wrap=True)


@graph_app.command("dot")
def dot_cmd(
    file: Path = typer.Argument(..., help="Graph file (.yml)."),
    output: Path = typer.Option(None, "--output", "-o", help="Write here instead of stdout."),
    search_path: list[Path] = typer.Option(None, "--search-path", "-I", help=_SEARCH_HELP),
) -> None:
    """Print the graph in Graphviz DOT format (render it with: dot -Tsvg); delays are dashed."""
    from bagel.dot import to_dot

    text = to_dot(_load(file, search_path))
    if output is None:
        typer.echo(text, nl=False)
    else:
        output.write_text(text, encoding="utf-8")
        console.print(f"wrote {output}", highlight=False, soft_wrap=True)


@graph_app.command("draw")
def draw_cmd(
    file: Path = typer.Argument(..., help="Graph file (.yml)."),
    output: Path = typer.Option(..., "--output", "-o", help="Image file (.png, .svg or .pdf)."),
    search_path: list[Path] = typer.Option(None, "--search-path", "-I", help=_SEARCH_HELP),
) -> None:
    """Draw the graph with matplotlib (layered layout; delay edges dashed)."""
    from bagel.draw import save_drawing

    save_drawing(_load(file, search_path), output, title=file.name)
    console.print(f"wrote {output}", highlight=False, soft_wrap=True)


@graph_app.command("flatten")
def flatten_cmd(
    file: Path = typer.Argument(..., help="Graph file (.yml)."),
    output: Path = typer.Option(None, "--output", "-o", help="Write here instead of stdout."),
    search_path: list[Path] = typer.Option(None, "--search-path", "-I", help=_SEARCH_HELP),
) -> None:
    """Inline all sub-graphs: one graph file without SUBGRAPH nodes, computing the same."""
    import bagel

    flat = bagel.flatten(_load(file, search_path))
    if output is None:
        typer.echo(flat.to_yaml_string(), nl=False)
    else:
        bagel.save_graph(flat, output)
        console.print(f"wrote {output}", highlight=False, soft_wrap=True)


@graph_app.command("schema")
def schema_cmd() -> None:
    """Print where the graph file's JSON Schema is and the line that hooks it into VS Code."""
    from bagel.schema import schema_modeline, schema_path

    typer.echo(str(schema_path()))
    typer.echo(schema_modeline())


# ----------------------------------------------------------------------------- helpers
def _load(path: Path, search_path: list[Path] | None) -> Graph:
    """Load a graph file with the optional extra sub-graph folders.

    A name that is not a file here is looked up among the shipped graphs, so
    ``bolero graph info easy4_cpg.yml`` works on any install.
    """
    import bagel
    from bolero_data import find_graph

    # a missing file keeps its own name, so the error names what the user typed
    path = find_graph(path) or path
    return bagel.load_graph(path, search_path=list(search_path or []) or None)


def _stdout():
    """A rich console on stdout for result tables (wide when writing to a file or pipe)."""
    from rich.console import Console

    out = Console(soft_wrap=True)
    if not out.is_terminal:
        out.width = max(out.width, 160)
    return out


def _unknown_input(name: str, graph: Graph, where: str) -> Exception:
    from bagel.errors import BagelError, did_you_mean

    known = ", ".join(graph.input_names) or "none"
    return BagelError(f"{where}unknown graph input {name!r}"
                      f"{did_you_mean(name, graph.input_names)} (inputs: {known})")


def _parse_assignments(graph: Graph, items: list[str]) -> dict[str, float]:
    """``["x=1", "y=nan"]`` -> ``{"x": 1.0, "y": nan}``, checking the names."""
    from bagel import BagelError

    out: dict[str, float] = {}
    for item in items:
        name, sep, text = item.partition("=")
        name = name.strip()
        if not sep or not name:
            raise BagelError(f"--input expects NAME=VALUE, got {item!r}")
        if name not in graph.input_names:
            raise _unknown_input(name, graph, "--input: ")
        if name in out:
            raise BagelError(f"--input: graph input {name!r} given twice")
        try:
            out[name] = float(text)
        except ValueError:
            raise BagelError(f"--input {name}: {text!r} is not a number") from None
    return out


def _read_input_csv(graph: Graph, path: Path) -> tuple[list[str], np.ndarray]:
    """Read a CSV of input values: header of input names, one row of numbers per step.

    Returns
    -------
    names : list of str
        The header, each a graph input.
    values : array, shape (n_rows, len(names))
    """
    import csv

    import numpy as np

    from bagel import BagelError

    try:
        with open(path, newline="", encoding="utf-8") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise BagelError(f"{path}:1: empty CSV file (expected a header of input names)")
            names = [h.strip() for h in header]
            for col, name in enumerate(names, start=1):
                if name not in graph.input_names:
                    raise _unknown_input(name, graph, f"{path}:1: column {col}: ")
                if names.index(name) != col - 1:
                    raise BagelError(f"{path}:1: column {col}: input {name!r} appears twice")
            rows = []
            for row in reader:
                if not any(cell.strip() for cell in row):
                    continue  # blank line
                line = reader.line_num
                if len(row) != len(names):
                    raise BagelError(f"{path}:{line}: expected {len(names)} values, got {len(row)}")
                try:
                    rows.append([float(cell) for cell in row])
                except ValueError:
                    bad = next(c for c in row if not _is_float(c))
                    col = row.index(bad)
                    raise BagelError(f"{path}:{line}: column {names[col]!r}: {bad.strip()!r} is "
                                     "not a number") from None
    except UnicodeDecodeError as exc:
        raise BagelError(f"{path}: not a UTF-8 text file ({exc.reason})") from None
    except OSError as exc:
        raise BagelError(f"{path}: cannot read input CSV: {exc.strerror or exc}") from None
    return names, np.array(rows, dtype=float).reshape(len(rows), len(names))


def _is_float(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def input_matrix(graph: Graph, assignments: list[str], csv_path: Path | None,
                 steps: int | None) -> tuple[np.ndarray, list[str]]:
    """Build the per-step input values of ``bolero graph run``.

    Parameters
    ----------
    graph : Graph
        The graph to run.
    assignments : list of str
        ``NAME=VALUE`` constants.
    csv_path : Path or None
        CSV with a header of input names and one row per step.
    steps : int or None
        Number of steps (default: the CSV's rows, else 1); at most the CSV's rows.

    Returns
    -------
    inputs : array, shape (steps, n_inputs)
        Values in ``graph.input_names`` order; 0 where not given.
    missing : list of str
        The inputs given neither as constant nor as CSV column.
    """
    import numpy as np

    from bagel import BagelError

    constants = _parse_assignments(graph, assignments)
    columns: list[str] = []
    table = None
    if csv_path is not None:
        columns, table = _read_input_csv(graph, csv_path)
        both = [n for n in columns if n in constants]
        if both:
            raise BagelError(f"graph input {both[0]!r} is given by both --input and {csv_path}")
        if steps is None:
            steps = len(table)
        if len(table) < steps:
            raise BagelError(f"{csv_path}: has {len(table)} rows of inputs, --steps asks for "
                             f"{steps}")
        if steps == 0:
            raise BagelError(f"{csv_path}: no rows of input values")
    steps = 1 if steps is None else steps
    matrix = np.zeros((steps, len(graph.input_names)))
    col = {n: i for i, n in enumerate(graph.input_names)}
    for name, value in constants.items():
        matrix[:, col[name]] = value
    for j, name in enumerate(columns):
        matrix[:, col[name]] = table[:steps, j]
    missing = [n for n in graph.input_names if n not in constants and n not in columns]
    return matrix, missing


def outputs_json(names: list[str], values: np.ndarray) -> str:
    """``{"outputs": [names], "values": [[one list per step]]}`` with repr-exact floats.

    NaN and infinities are written as ``NaN``, ``Infinity`` and ``-Infinity`` (Python's
    ``json`` default; not strict JSON).
    """
    import json

    return json.dumps({"outputs": list(names), "values": values.tolist()})


def write_outputs_csv(path: Path, names: list[str], values: np.ndarray) -> None:
    """Write a CSV: header of output names, one row per step, repr-exact floats."""
    import csv

    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow(names)
        writer.writerows([repr(float(v)) for v in row] for row in values)


def _values_table(names: list[str], values: np.ndarray) -> Table:
    from rich.table import Table

    table = Table("step", *names)
    for k, row in enumerate(values, start=1):
        table.add_row(str(k), *(repr(float(v)) for v in row))
    return table


def _port(node, kind: str, index: int) -> str:
    ports = node.outputs if kind == "out" else node.inputs
    name = ports[index].name if 0 <= index < len(ports) else f"#{index}"
    return f"{node.name}.{name}"


def summary_tables(graph: Graph, title: str = "") -> list[Table]:
    """The tables ``bolero graph info`` prints.

    Overview (inputs, outputs, counts), node counts per type, edge counts per kind, the delay
    edges (``from.port -> to.port``), the sub-graph instances, and the parameters with the
    declared ones' bounds.
    """
    from collections import Counter

    from rich.table import Table

    import bagel

    nodes = graph.node_map()
    delays = bagel.delay_edges(graph)
    view = bagel.ParameterView(graph)
    declared = bagel.ParameterView(graph, declared_only=True)
    instances = list(graph.iter_subgraphs())
    total_nodes = len(graph.nodes) + sum(len(n.subgraph.nodes) for _, n in instances)

    overview = Table("", "", title=title or None, show_header=False)
    overview.add_row("inputs", ", ".join(graph.input_names) or "-")
    overview.add_row("outputs", ", ".join(graph.output_names) or "-")
    overview.add_row("nodes", f"{len(graph.nodes)}"
                     + (f" ({total_nodes} with all sub-graph instances)" if instances else ""))
    overview.add_row("edges", f"{len(graph.edges)} ({len(delays)} "
                     f"{'delay' if len(delays) == 1 else 'delays'})")
    overview.add_row("parameters", f"{len(view)} ({len(declared)} declared)")
    tables = [overview]

    per_type = Counter(n.type for n in graph.nodes)
    types = Table("node type", "count", title="nodes per type")
    for t in bagel.NODE_TYPES:
        if per_type[t]:
            types.add_row(t, str(per_type[t]))
    tables.append(types)

    kinds = Counter()
    for k, e in enumerate(graph.edges):
        kinds[_delay_kind(e) if k in delays else "same step"] += 1
        if e.ignore_for_sort:
            kinds["ignore_for_sort"] += 1
    edge_table = Table("edge kind", "count", title="edges per kind")
    for kind in ("same step", "delay: back edge", "delay: self-loop", "delay: unsorted",
                 "ignore_for_sort"):
        if kinds[kind]:
            edge_table.add_row(kind, str(kinds[kind]))
    tables.append(edge_table)

    if delays:
        delay_table = Table("edge", "from", "to", "weight", "why",
                            title="delay edges (carry the previous step's value)")
        for k in delays:
            e = graph.edges[k]
            delay_table.add_row(str(k), _port(nodes[e.from_id], "out", e.from_output),
                                _port(nodes[e.to_id], "in", e.to_input), repr(e.weight),
                                _delay_kind(e).removeprefix("delay: "))
        tables.append(delay_table)

    if instances:
        sub_table = Table("instance", "file", "nodes", "edges", title="sub-graph instances")
        for path, node in instances:
            sub_table.add_row(path, node.subgraph_name or "", str(len(node.subgraph.nodes)),
                              str(len(node.subgraph.edges)))
        tables.append(sub_table)

    if len(declared):
        par_table = Table(title="declared parameters")
        for column in ("parameter", "value", "lower", "upper", "description"):
            par_table.add_column(column, overflow="fold")
        for name, value, lo, hi, text in zip(declared.names, declared.get(), declared.lower,
                                             declared.upper, declared.descriptions, strict=True):
            par_table.add_row(name, repr(float(value)), repr(float(lo)), repr(float(hi)), text)
        tables.append(par_table)
    return tables


def _delay_kind(edge) -> str:
    if edge.is_self_loop:
        return "delay: self-loop"
    if edge.ignore_for_sort:
        return "delay: unsorted"
    return "delay: back edge"
