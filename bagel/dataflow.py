"""How the operations of a plan depend on each other across steps.

The compiled back-ends use three facts about a :class:`bagel.plan.Plan` (its live
operations, in step order):

- *state*: a slot read by an operation at or before the one that writes it carries the
  previous step's value (a delay); these slots are what a step hands to the next;
- *constants*: an operation that reads no external input and only same-step values of
  constant operations (or ports without edges) has the same value in every step, a function
  of the parameters alone, so it is computed once per parameter change;
- *recurrent blocks*: the strongly connected components of the dependency relation (delayed
  reads included) that contain a cycle. Every other operation is a pure function of the
  whole sequences of values it reads, so a run of many steps can compute it for all steps at
  once (:mod:`bagel.codegen_sequence`); only the blocks need a loop over time.
"""

from __future__ import annotations

from dataclasses import dataclass

from .plan import OpPlan

__all__ = ["Dataflow", "analyse"]


@dataclass
class Dataflow:
    """Dependency facts of a list of operations (see the module docstring).

    Attributes
    ----------
    writer : dict of int to int
        Slot -> index of the operation writing it.
    state : list of int
        Slots carried from one step to the next, sorted.
    constant : list of bool
        Per operation: its value does not depend on the step.
    delayed : list of set of int
        Per operation: the slots it reads with a delay (previous step's value).
    stages : list of list of int
        Operations grouped in a valid order of computation for a whole run: a stage with one
        operation that is not in :attr:`recurrent` is computed for all steps at once; a
        recurrent stage (several operations, or one that reads itself) is stepped.
    recurrent : list of bool
        Per stage: whether it needs a loop over time.
    """

    writer: dict[int, int]
    state: list[int]
    constant: list[bool]
    delayed: list[set[int]]
    stages: list[list[int]]
    recurrent: list[bool]


def analyse(ops: list[OpPlan]) -> Dataflow:
    """Compute the :class:`Dataflow` of ``ops`` (live operations in step order)."""
    import networkx as nx  # only when compiling (networkx takes a while to import)

    writer = {s: i for i, op in enumerate(ops) for s in op.outs}
    reads = [op.reads() for op in ops]
    delayed = [{s for s in r if writer[s] >= i} for i, r in enumerate(reads)]
    state = sorted(set().union(*delayed)) if ops else []
    constant: list[bool] = []
    for i, op in enumerate(ops):
        ok = (op.kind != "EXTERN" and not delayed[i]
              and all(p.external is None for p in op.ports)
              and all(constant[writer[s]] for s in reads[i]))
        constant.append(ok)
    deps = nx.DiGraph()
    deps.add_nodes_from(range(len(ops)))
    deps.add_edges_from((writer[s], i) for i, r in enumerate(reads) for s in r)
    cond = nx.condensation(deps)
    members = cond.graph["mapping"]  # op -> component
    comps: dict[int, list[int]] = {}
    for i in range(len(ops)):
        comps.setdefault(members[i], []).append(i)
    order = nx.lexicographical_topological_sort(cond, key=lambda c: min(comps[c]))
    stages = [sorted(comps[c]) for c in order]
    recurrent = [len(st) > 1 or deps.has_edge(st[0], st[0]) for st in stages]
    return Dataflow(writer, state, constant, delayed, stages, recurrent)
