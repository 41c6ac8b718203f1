"""An open-loop graph (no INPUT nodes, e.g. the EASY4 CPG) as a tunable behaviour for any optimizer.

``bolero_core.representation.GraphBehavior`` requires the environment's observation vector to match the
graph's inputs; a CPG has none, while the locomotion environment always offers its
observations. :class:`OpenLoopGraphBehavior` ignores them, so that BOLeRo's optimizers
(``cmaes_optimizer``, ...) can tune the declared parameters of the same graph that
SABRE evolves::

    BehaviorSearch:
      type: black_box_search
      behavior:
        type: open_loop_graph_behavior
        graph: easy4_cpg.yml
      optimizer:
        type: cmaes_optimizer
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import BoleroError
from .base import BlackBoxBehavior

__all__ = ["OpenLoopGraphBehavior"]


class OpenLoopGraphBehavior(BlackBoxBehavior):
    """The declared parameters of a graph without inputs, as a black-box behaviour.

    Parameters
    ----------
    graph : str or Path or bagel.Graph
        The graph, or its file: looked up next to the configuration file
        (``config_dir``), then as given, then among the shipped graphs.
    clip : bool
        Clip parameters into their declared bounds (default) instead of refusing them.
    config_dir : str, optional
        Folder of the configuration file (the config runner sets it).

    Attributes
    ----------
    behavior : bolero_core.representation.GraphBehavior
        The wrapped behaviour (its parameter vector is this one's).
    parameter_names : list of str
        Names of the parameters.
    """

    def __init__(self, graph: Any, clip: bool = True, config_dir: str | None = None) -> None:
        from .graph_behavior import GraphBehavior

        if isinstance(graph, str | Path):
            graph = _find(Path(graph), config_dir)
        self.behavior = GraphBehavior(graph, parameters="declared", clip=clip)
        if self.behavior.input_names:
            raise BoleroError(f"the graph has inputs ({', '.join(self.behavior.input_names)}); "
                              "use bolero_core.representation.GraphBehavior for a closed-loop graph")
        self.parameter_names = self.behavior.parameter_names
        self._outputs = np.zeros(len(self.behavior.output_names))

    def init(self, n_inputs: int, n_outputs: int) -> None:
        """Check the number of actions; the observations (any number) are ignored."""
        if n_outputs != len(self.behavior.output_names):
            raise BoleroError(f"the environment takes {n_outputs} actions, the graph has "
                              f"{len(self.behavior.output_names)} outputs")

    def set_meta_parameters(self, keys: Sequence[str], meta_parameters: Sequence) -> None:
        """Set graph parameters by name (see ``bolero_core.representation.GraphBehavior.set_meta_parameters``)."""
        self.behavior.set_meta_parameters(keys, meta_parameters)

    def set_inputs(self, inputs: np.ndarray) -> None:
        """Ignore the observation: the graph is open-loop."""

    def step(self) -> None:
        """One graph step."""
        self.behavior.step()

    def get_outputs(self, outputs: np.ndarray) -> None:
        """Write the last step's joint targets, shape (n_outputs,)."""
        self.behavior.get_outputs(outputs)

    def get_n_params(self) -> int:
        """Number of declared parameters."""
        return self.behavior.get_n_params()

    def get_params(self) -> np.ndarray:
        """Current parameters, shape (n_params,)."""
        return self.behavior.get_params()

    def set_params(self, params: np.ndarray) -> None:
        """Replace the parameters, shape (n_params,)."""
        self.behavior.set_params(params)

    def reset(self) -> None:
        """Reset the graph's state before an episode."""
        self.behavior.reset()


def _find(path: Path, config_dir: str | None) -> Path:
    from bolero_data import find_graph

    if not path.is_absolute() and config_dir is not None and (Path(config_dir) / path).is_file():
        return Path(config_dir) / path
    found = find_graph(path)
    if found is None:
        raise BoleroError(f"{path}: no such graph file or shipped graph")
    return found
