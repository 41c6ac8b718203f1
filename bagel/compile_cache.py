"""Compiled code shared by the evaluators of graphs with the same structure.

Compiling a graph of a few hundred nodes (checking it, building its plan, generating and
compiling code) takes far longer than a parameter change, and optimizers and evolution build
many evaluators of graphs that differ only in their numbers. So the work that depends on
the structure alone is kept per :func:`bagel.structure.structure_key` (a bounded,
least-recently-used table per process): an evaluator of an already seen structure only reads
its graph's numbers. The table holds no numbers, and a key captures everything the check,
the plan and the code depend on, so sharing never changes a result.
"""

from __future__ import annotations

import threading
from collections import OrderedDict
from collections.abc import Hashable

import numpy as np

from .model import Graph
from .plan import Plan, build_plan
from .structure import structure_key

__all__ = ["Compiled", "compiled_for", "clear_cache", "CACHE_SIZE", "BATCH_CODE"]

#: Generator of the batched step: ``"grouped"`` (one numpy call per group of like nodes,
#: :mod:`bagel.codegen_grouped`) or ``"per-node"`` (:mod:`bagel.codegen_batch`, the baseline
#: of ``benchmarks/bench_graph.py``). Both give the same numbers bit for bit.
BATCH_CODE = "grouped"

#: Structures kept per process (a few MB each for a graph of a few hundred nodes).
CACHE_SIZE = 32

_LOCK = threading.Lock()
_CACHE: OrderedDict[Hashable, Compiled] = OrderedDict()


class Compiled:
    """What a valid graph's structure compiles to; the programs are built on first use.

    Attributes
    ----------
    plan : Plan
    names : list of str
        Names of every parameter (full :class:`bagel.ParameterView` order).
    index : dict of str to int
        Position of each name.
    lower, upper : array, shape (n_params,)
        Declared bounds of every parameter.
    """

    def __init__(self, graph: Graph) -> None:
        from .parameters import ParameterView

        view = ParameterView(graph)
        from .codegen_grouped import group_slots

        # slots renumbered for the grouped batched code (names only: no number changes)
        self.plan: Plan = group_slots(build_plan(graph))
        self.names: list[str] = list(view.names)
        self.index: dict[str, int] = {n: i for i, n in enumerate(self.names)}
        self.lower: np.ndarray = view.lower.copy()
        self.upper: np.ndarray = view.upper.copy()
        self.has_extern = any(op.kind == "EXTERN" for op in self.plan.live_ops())
        self._programs: dict[str, object] = {}
        self._lock = threading.Lock()

    def _get(self, kind: str, build):
        with self._lock:
            program = self._programs.get(kind)
            if program is None:
                program = self._programs[kind] = build(self.plan)
            return program

    def scalar(self):
        """The :class:`bagel.codegen_scalar.ScalarCode`."""
        from .codegen_scalar import ScalarCode

        return self._get("scalar", ScalarCode)

    def batch(self):
        """The batched step's code: :class:`bagel.codegen_grouped.GroupedCode` (per-node
        :class:`bagel.codegen_batch.BatchCode` for graphs with extern nodes, or when
        :data:`BATCH_CODE` says ``"per-node"``)."""
        if BATCH_CODE == "per-node":
            from .codegen_batch import BatchCode

            return self._get("batch per-node", BatchCode)
        from .codegen_grouped import grouped_or_per_node

        return self._get("batch", grouped_or_per_node)

    def c(self):
        """The :class:`bagel.codegen_c.CCode` (built with the system C compiler)."""
        from .codegen_c import CCode

        return self._get("c", CCode)

    def c_fast(self):
        """The :class:`bagel.codegen_c.CCode` with ``fast=True`` (the ``"c_fast"`` back-end)."""
        from .codegen_c import CCode

        return self._get("c_fast", lambda plan: CCode(plan, fast=True))

    def sequence(self):
        """The :class:`bagel.codegen_sequence.SequenceProgram` (graphs without externs)."""
        from .codegen_sequence import SequenceProgram

        return self._get("sequence", SequenceProgram)


_UNKNOWN = object()


def compiled_for(graph: Graph, key: Hashable | None = _UNKNOWN) -> Compiled:  # type: ignore[assignment]
    """The shared :class:`Compiled` of ``graph``'s structure (checking ``graph`` first).

    A structure seen before is not checked again: only the numbers are (by
    :func:`bagel.structure.parameter_table`, which the evaluator reads anyway). Graphs
    with extern nodes are compiled each time.

    Parameters
    ----------
    graph : Graph
    key : optional
        ``structure_key(graph)``, if the caller has it.

    Raises
    ------
    BagelError
        If ``graph`` is not valid.
    """
    from .validate import validate

    if key is _UNKNOWN:
        key = structure_key(graph)
    if key is not None:
        with _LOCK:
            hit = _CACHE.get(key)
            if hit is not None:
                _CACHE.move_to_end(key)
                return hit
    validate(graph)
    entry = Compiled(graph)
    if key is not None:
        with _LOCK:
            entry = _CACHE.setdefault(key, entry)
            _CACHE.move_to_end(key)
            while len(_CACHE) > CACHE_SIZE:
                _CACHE.popitem(last=False)
    return entry


def clear_cache() -> None:
    """Forget every shared structure (for tests and memory)."""
    with _LOCK:
        _CACHE.clear()
