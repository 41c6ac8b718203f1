"""SABRE as a bolero_core :class:`~bolero_core.behavior_search.BehaviorSearch`.

Registered as ``sabre_behavior_search`` (and as the paper's spelling
``sabre_behaivor_search``), configured as in the paper's Listing 2::

    BehaviorSearch:
      type: sabre_behavior_search
      ConfigFile: GaussConfig/Sabre.yml

The Controller either asks for one behaviour at a time or, through
:meth:`SabreBehaviorSearch.get_next_behavior_batch`, for a whole generation that
it hands to its batch :class:`~bolero_core.evaluation.Evaluator`. Feedback is a
reward (maximised); SABRE's fitness is its negated sum.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from bagel.yamltext import YamlError, expand_user
from bolero_core.behavior_search.base import BehaviorSearch
from bolero_core.evaluation import EvaluationResult
from bolero_core.representation.base import Behavior
from bolero_core.representation.graph_behavior import GraphBehavior

from .algorithm import Sabre
from .config import load_config
from .errors import SabreConfigError, SabreError

__all__ = ["SabreBehaviorSearch", "graph_policy", "GraphPolicy", "default_config_path"]

#: The checkpoint in a results folder (JSON and BAGEL YAML in a ZIP archive, no pickle).
CHECKPOINT_FILE = "sabre_checkpoint.zip"
BEST_GRAPH_FILE = "best_graph.yml"


def default_config_path() -> Path:
    """The shipped default configuration, ``sabre/default_sabre.yml``."""
    return Path(__file__).resolve().parent / "default_sabre.yml"


def graph_policy(graph: Any) -> GraphBehavior:
    """A genome's graph as a behaviour: bolero_core's one graph adapter, every parameter
    exposed, the observations ignored by a graph without inputs (an open-loop CPG).

    Parameters
    ----------
    graph : bagel.Graph
        The controller (copied).
    """
    return GraphBehavior(graph, parameters="all", ignore_inputs=not graph.input_names)


#: Former name of :func:`graph_policy` (it was a second graph adapter).
GraphPolicy = graph_policy


class SabreBehaviorSearch(BehaviorSearch):
    """Structure and parameter evolution of a BAGEL controller (the paper's SABRE).

    Parameters
    ----------
    ConfigFile : str, optional
        SABRE configuration (``sabre.yml``); relative paths are resolved against
        ``config_dir``, then the current folder. Default: the shipped
        ``sabre/default_sabre.yml``.
    config_dir : str, optional
        Folder of the bolero configuration file (set by the config runner).
    initial_graph : bagel.Graph or str, optional
        Overrides the configuration's ``initial_graph``.
    **overrides
        Keys of ``sabre.yml`` that replace the file's (e.g. ``population_size``),
        checked as the file's keys are.

    Attributes
    ----------
    sabre : Sabre
        The evolution (built in :meth:`init`).
    """

    def __init__(self, ConfigFile: str | None = None, config_dir: str | None = None,  # noqa: N803
                 initial_graph: Any = None, **overrides: Any) -> None:
        try:
            path = default_config_path() if ConfigFile is None else expand_user(ConfigFile,
                                                                                ConfigFile)
        except YamlError as exc:  # ~user without a home folder
            raise SabreConfigError(exc.problem, key="ConfigFile") from None
        if not path.is_absolute():
            base = Path(config_dir) if config_dir is not None else Path.cwd()
            path = base / path if (base / path).is_file() else path
        graph = initial_graph
        if isinstance(graph, str | Path):
            overrides["initial_graph"] = str(graph)
            graph = None
        self.config = load_config(path, overrides)
        self._initial_graph = graph
        self.sabre: Sabre | None = None
        self.n_inputs = self.n_outputs = None
        self._queue: list = []
        self._results: list[EvaluationResult] = []
        self._current = 0

    # --- BehaviorSearch --------------------------------------------------------------------

    input_names: list[str] | None = None  # set_input_names; None: inputs by position

    def set_input_names(self, names: Sequence[str]) -> None:
        """The environment's output names: every individual reads its inputs by name
        (a graph with sensor genes takes its observations from the whole vector)."""
        self.input_names = list(names)

    def init(self, n_inputs: int, n_outputs: int) -> None:
        """Build the evolution and check the graph against the environment's sizes."""
        self.n_inputs, self.n_outputs = int(n_inputs), int(n_outputs)
        if self.sabre is None:
            self.sabre = Sabre(self.config, self._initial_graph)
        self._policy(self.sabre.template.graph)

    def _policy(self, graph: Any) -> GraphBehavior:
        policy = graph_policy(graph)
        if self.input_names is not None:
            policy.set_input_names(self.input_names)
        policy.init(self.n_inputs, self.n_outputs)
        return policy

    def _require(self) -> Sabre:
        if self.sabre is None:
            raise SabreError("call init(n_inputs, n_outputs) first")
        return self.sabre

    def _fill_queue(self) -> None:
        if self._current >= len(self._queue):
            self._queue = self._require().ask()
            self._results = []
            self._current = 0

    def _behavior(self, genome: Any) -> GraphBehavior:
        return self._policy(genome.graph)

    def get_next_behavior(self) -> Behavior:
        """The next individual of the current generation, as a behaviour."""
        self._fill_queue()
        return self._behavior(self._queue[self._current])

    def set_evaluation_feedback(self, feedbacks: np.ndarray) -> None:
        """Rewards of the last behaviour's episode; fitness is their negated sum."""
        total = float(np.sum(feedbacks))
        if np.isnan(total):
            result = EvaluationResult(np.inf, failed=True, error="NaN feedback")
        else:
            result = EvaluationResult(-total)
        self._results.append(result)
        self._current += 1
        if self._current == len(self._queue):
            self._require().tell(self._results)

    def get_next_behavior_batch(self) -> list[Behavior]:
        """All not yet evaluated individuals of the current generation."""
        self._fill_queue()
        return [self._behavior(g) for g in self._queue[self._current:]]

    def set_evaluation_feedback_batch(self, feedbacks: Sequence[np.ndarray]) -> None:
        """Rewards of the behaviours of :meth:`get_next_behavior_batch`, in order."""
        for f in feedbacks:
            self.set_evaluation_feedback(f)

    def get_best_behavior(self) -> Behavior:
        """The best individual so far (the initial graph before any feedback)."""
        sabre = self._require()
        best = sabre.best if sabre.best is not None else sabre.template
        return self._behavior(best)

    def stop(self) -> dict[str, Any]:
        """SABRE's stop reasons (see :meth:`sabre.Sabre.stop`); empty while it goes on."""
        return self._require().stop()

    def is_behavior_learning_done(self) -> bool:
        """True when a stop criterion of SABRE's holds (evaluations, generations, target,
        stagnation)."""
        return bool(self.stop())

    def write_results(self, result_path: str | Path) -> None:
        """Write the checkpoint and the best graph (plain BAGEL YAML) into ``result_path``."""
        import bagel

        sabre = self._require()
        folder = Path(result_path)
        folder.mkdir(parents=True, exist_ok=True)
        sabre.save_checkpoint(folder / CHECKPOINT_FILE)
        if sabre.best is not None:
            bagel.save_graph(sabre.best.graph, folder / BEST_GRAPH_FILE)

    def get_behavior_from_results(self, result_path: str | Path) -> Behavior:
        """Restore the search from ``result_path`` and return its best behaviour."""
        self.sabre = Sabre.from_checkpoint(Path(result_path) / CHECKPOINT_FILE)
        self.config = self.sabre.config
        self._queue, self._results, self._current = [], [], 0
        if self.n_inputs is None:
            graph = self.sabre.template.graph
            self.n_inputs, self.n_outputs = len(graph.input_names), len(graph.output_names)
        return self.get_best_behavior()
