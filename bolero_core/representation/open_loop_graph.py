"""``open_loop_graph_behavior``: the name under which configs ask for an open-loop graph.

:class:`OpenLoopGraphBehavior` is :class:`~bolero_core.representation.GraphBehavior` with
``ignore_inputs=True`` and ``clip=True``, nothing more: a graph without INPUT nodes (the
EASY4 CPG) whose declared parameters BOLeRo's optimizers tune while the environment's
observations are ignored. It is kept so that existing configs and imports keep working::

    behavior:
      type: open_loop_graph_behavior     # = type: graph_behavior, ignore_inputs: true, clip: true
      graph: easy4_cpg.yml
"""

from __future__ import annotations

import os

from bagel.model import Graph

from .graph_behavior import GraphBehavior

__all__ = ["OpenLoopGraphBehavior"]


class OpenLoopGraphBehavior(GraphBehavior):
    """``GraphBehavior(graph, ..., ignore_inputs=True)``, clipping into the bounds by default.

    Parameters
    ----------
    graph : Graph or str or Path, optional
        As for :class:`GraphBehavior` (default: an empty graph).
    clip : bool
        Clip parameters into their declared bounds (default) instead of refusing them.
    parameters, backend, search_path, config_dir
        As for :class:`GraphBehavior`.
    """

    def __init__(self, graph: Graph | str | os.PathLike | None = None, clip: bool = True,
                 parameters: str = "declared", backend: str = "compiled",
                 search_path: list[str] | None = None, config_dir: str | None = None) -> None:
        super().__init__(graph, parameters=parameters, clip=clip, backend=backend,
                         search_path=search_path, ignore_inputs=True, config_dir=config_dir)
