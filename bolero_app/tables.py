"""The rich tables the commands print: a graph's summary, its outputs, a controller's score.

Building a table is kept here, out of the command line (``bolero_app.cli``), which only
prints what these functions return.
"""

from __future__ import annotations

from collections import Counter
from typing import TYPE_CHECKING, Any

from rich.table import Table

import bagel

if TYPE_CHECKING:
    import numpy as np

    from bagel import Graph
    from locomotion_env.fitness import EpisodeMetrics

__all__ = ["graph_summary_tables", "values_table", "metrics_table", "robustness_table"]


def metrics_table(title: str, metrics: EpisodeMetrics) -> Table:
    """Every term of a score: term, value, unit, meaning (``bolero eval``)."""
    # here, not at the top: locomotion_env takes seconds to import, bolero graph info none
    from locomotion_env.report import metrics_rows

    table = Table(title=title)
    for column in ("term", "value", "unit", "meaning"):
        table.add_column(column, justify="right" if column == "value" else "left")
    for row in metrics_rows(metrics):
        table.add_row(*row)
    return table


def robustness_table(title: str, summary: list[dict[str, Any]]) -> Table:
    """One row per condition of the robustness check (``bolero eval --robust N``)."""
    table = Table(title=title)
    for column in ("condition", "episodes", "collisions", "speed min / median / max (m/s)",
                   "fitness min / median / max"):
        table.add_column(column)
    for s in summary:
        table.add_row(s["perturbation"], str(s["n"]), str(s["collisions"]),
                      f"{s['speed_min']:.3f} / {s['speed_median']:.3f} / {s['speed_max']:.3f}",
                      f"{s['fitness_min']:.4g} / {s['fitness_median']:.4g} / "
                      f"{s['fitness_max']:.4g}")
    return table


def values_table(names: list[str], values: np.ndarray) -> Table:
    """One row per step: the step number (from 1) and each output, repr-exact."""
    table = Table("step", *names)
    for k, row in enumerate(values, start=1):
        table.add_row(str(k), *(repr(float(v)) for v in row))
    return table


def _port(node, kind: str, index: int) -> str:
    ports = node.outputs if kind == "out" else node.inputs
    name = ports[index].name if 0 <= index < len(ports) else f"#{index}"
    return f"{node.name}.{name}"


def graph_summary_tables(graph: Graph, title: str = "") -> list[Table]:
    """The tables ``bolero graph info`` prints.

    Overview (inputs, outputs, counts), node counts per type, edge counts per kind, the delay
    edges (``from.port -> to.port``), the sub-graph instances, and the parameters with the
    declared ones' bounds.
    """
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
