"""The evaluation task of ``bolero evolve``: graphs on the locomotion benchmark, compiled once.

Compiling the EASY4 CPG (about 240 nodes) costs about as much as simulating a 10 s
episode, and most offspring of a generation share their parent's structure. So
:class:`GraphLocomotionTask` keeps compiled evaluators per graph structure
(:func:`sabre.tasks.structure_key`) and only sets the parameters of a cached one;
the graphs of a batch then run together on ``locomotion_env``'s threaded
``mujoco.rollout`` path (:meth:`locomotion_env.LocomotionTask.evaluate_batch`).
Results are bit-identical to evaluating the graphs directly.
"""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Sequence
from typing import Any

__all__ = ["GraphLocomotionTask"]


class _Compiled:
    """A graph's names with an already compiled evaluator (what the environment binds)."""

    def __init__(self, graph: Any, evaluator: Any) -> None:
        self.input_names = list(graph.input_names)
        self.output_names = list(graph.output_names)
        self.name = "genome"
        self._evaluator = evaluator

    def compile(self, *args: Any, **kwargs: Any) -> Any:
        return self._evaluator


class GraphLocomotionTask:
    """Scores BAGEL graphs with the paper's fitness; picklable for the process pool.

    Parameters
    ----------
    env_config : locomotion_env.EnvConfig or mapping
        The environment.
    cache_size : int
        Compiled evaluators kept in each process.
    nthread : int, optional
        ``mujoco.rollout`` threads per batch; default
        :func:`bolero_core.parallel.worker_threads` (1 in a pool worker, all cores in
        the main process).

    Attributes
    ----------
    failure_fitness : float
        Fitness of an evaluation that failed (``locomotion_env.FAILURE_FITNESS``).
    compiled_ : int
        Evaluators compiled so far in this process.
    evaluations_ : int
        Graphs evaluated so far in this process.
    """

    def __init__(self, env_config: Any, cache_size: int = 48, nthread: int | None = None) -> None:
        from locomotion_env import FAILURE_FITNESS, EnvConfig

        self.env_config = (env_config if isinstance(env_config, EnvConfig)
                           else EnvConfig.from_mapping(env_config))
        self.cache_size = int(cache_size)
        self.nthread = nthread
        self.failure_fitness = float(FAILURE_FITNESS)
        self._reset_state()

    def _reset_state(self) -> None:
        self._task = None
        self._cache: OrderedDict = OrderedDict()
        self.compiled_ = 0
        self.evaluations_ = 0

    def __getstate__(self) -> dict:
        return {"env_config": self.env_config, "cache_size": self.cache_size,
                "nthread": self.nthread, "failure_fitness": self.failure_fitness}

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        self._reset_state()

    @property
    def task(self) -> Any:
        """The ``locomotion_env.LocomotionTask`` of this process."""
        if self._task is None:
            from locomotion_env import LocomotionTask

            from ..parallel import worker_threads

            n = worker_threads() if self.nthread is None else self.nthread
            self._task = LocomotionTask(self.env_config, nthread=n)
        return self._task

    def close(self) -> None:
        """Stop the rollout threads of this process."""
        if self._task is not None:
            self._task.close()

    def _evaluators(self, key: Any, graph: Any, count: int) -> list:
        pool = self._cache.pop(key, [])
        while len(pool) < count:
            pool.append(graph.compile())
            self.compiled_ += 1
        self._cache[key] = pool
        while sum(len(v) for v in self._cache.values()) > self.cache_size and len(self._cache) > 1:
            self._cache.popitem(last=False)
        return pool

    def _prepare(self, graphs: Sequence[Any]) -> list:
        from bagel import ParameterView
        from sabre.tasks import structure_key

        out: list = []
        used: dict = {}
        for graph in graphs:
            if not hasattr(graph, "nodes"):  # not a bagel graph: let the environment decide
                out.append(graph)
                continue
            try:
                key = structure_key(graph)
                k = used.get(key, 0)
                used[key] = k + 1
                ev = self._evaluators(key, graph, k + 1)[k]
                ev.set_parameters(ParameterView(graph).get())
                ev.reset()
                out.append(_Compiled(graph, ev))
                self.evaluations_ += 1
            except Exception:  # noqa: BLE001 - the environment reports a bad graph itself
                out.append(graph)
        return out

    def evaluate_batch(self, candidates: Sequence[Any], seeds: Sequence[int]) -> list:
        """Score graphs, results in input order (see ``LocomotionTask.evaluate_batch``)."""
        return self.task.evaluate_batch(self._prepare(candidates), seeds)

    def __call__(self, candidate: Any, seed: int) -> Any:
        """Score one graph."""
        return self.evaluate_batch([candidate], [seed])[0]
