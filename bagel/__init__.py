"""bagel: a BAGEL-compatible hierarchical dataflow graph engine.

Load a graph file, step it, tune its parameters::

    import bagel
    graph = bagel.load_graph("controller.yml")
    ev = graph.compile()                      # a GraphEvaluator; compile(batch=256) for a population
    y = ev.step({"x": 1.0})                   # outputs in graph.output_names order

Semantics are those of DFKI's c_bagel (DESIGN.md section 3); see ``docs/graph-format.md``.
"""

from .errors import BagelError, BagelWarning
from .evaluator import Evaluator, GraphEvaluator
from .externs import ExternNode, register_extern, registered_externs, unregister_extern
from .io import load_graph, save_graph
from .model import Edge, Graph, InputPort, Node, OutputPort, ParameterSpec
from .nodetypes import MERGE_TYPES, NODE_TYPES
from .order import delay_edges, evaluation_order, unevaluated_nodes
from .parameters import ParameterView
from .structure import parameter_table, structure_key
from .validate import validate

__all__ = [
    "BagelError",
    "BagelWarning",
    "Edge",
    "Evaluator",
    "GraphEvaluator",
    "ExternNode",
    "Graph",
    "InputPort",
    "MERGE_TYPES",
    "NODE_TYPES",
    "Node",
    "OutputPort",
    "ParameterSpec",
    "ParameterView",
    "delay_edges",
    "evaluation_order",
    "flatten",
    "load_graph",
    "parameter_table",
    "register_extern",
    "registered_externs",
    "save_graph",
    "structure_key",
    "unevaluated_nodes",
    "unregister_extern",
    "validate",
]


def flatten(graph: Graph) -> Graph:
    """Inline every sub-graph (see :func:`bagel.flattening.flatten_graph`)."""
    from .flattening import flatten_graph

    return flatten_graph(graph)


# Imported on first use, so that ``import bagel`` stays light.
_LAZY = {"GraphController": ".graph_controller"}
__all__ += list(_LAZY)


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        return getattr(importlib.import_module(_LAZY[name], __name__), name)
    raise AttributeError(f"module 'bagel' has no attribute {name!r}")
