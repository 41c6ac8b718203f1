"""Grouped batched back-end: one numpy call per group of like nodes, not per node.

The per-node batched code (:mod:`bagel.codegen_batch`) pays numpy's call overhead, about a
microsecond, for every arithmetic operation of every node, so below a few hundred instances a
step costs far more than its arithmetic. Most graphs repeat themselves: the 16 joint patterns
of a CPG are copies of one sub-graph. This generator puts every live operation on a *level*
(:func:`levels`) and groups the operations of one level with the same node type and the same
port layout (merge types, edge counts, external input): a group of ``n`` operations is
computed on arrays of shape (n, batch) in the calls that one operation needs. Its inputs are
read straight from the value array ``V`` (shape (n_slots, batch)) through a strided view when
their slots are evenly spaced (copies of one sub-graph are) or gathered by index otherwise, and
its outputs are written into ``V`` the same way.

Every element goes through the same operations in the same order as in the per-node code
(the same ufuncs, with the same operands), so both give the same numbers bit for bit;
grouping only changes how many elements one call handles. Operations without a partner, and
graphs with extern nodes (Python objects with side effects), use the per-node code.
Constant operations (:mod:`bagel.dataflow`) are computed when the step is built, as there, and
copied into ``V`` at their level, one call per level.

Levels keep the step's meaning: an operation comes on a later level than every operation
whose same-step value it reads, and on an earlier level than the writer of every slot it
reads with a delay (so it still sees the previous step's value). Both kinds of constraint
point forward in step order, so the levels always exist; within a level, groups do not
read each other's outputs.
"""

from __future__ import annotations

from dataclasses import replace

from .codegen_batch import (
    _BINARY,
    _EPS,
    _NEG_SLOPE,
    _PASS,
    _UNARY,
    BatchCode,
    emit_merge,
    factory_source,
)
from .codegen_batch import _Gen as _NodeGen
from .dataflow import Dataflow, analyse
from .plan import OpPlan, Plan

__all__ = ["GroupedCode", "generate_grouped_source", "grouped_or_per_node", "levels", "groups",
           "group_slots"]


def levels(ops: list[OpPlan], flow: Dataflow) -> list[int]:
    """Level of every operation (see the module docstring): the smallest levels that keep
    every same-step read after its writer and every delayed read before its writer."""
    level = [0] * len(ops)
    readers_delayed: dict[int, list[int]] = {}  # op -> earlier ops reading its outputs delayed
    for j, d in enumerate(flow.delayed):
        for s in d:
            i = flow.writer[s]
            if i != j:
                readers_delayed.setdefault(i, []).append(j)
    for j, op in enumerate(ops):
        lv = 0
        for s in op.reads():
            i = flow.writer[s]
            if i < j:
                lv = max(lv, level[i] + 1)
        for r in readers_delayed.get(j, ()):
            lv = max(lv, level[r] + 1)
        level[j] = lv
    return level


def _signature(op: OpPlan) -> tuple:
    return tuple((p.merge, len(p.edges), p.external is not None) for p in op.ports)


def groups(ops: list[OpPlan], flow: Dataflow) -> list[list[int]]:
    """Operations grouped by level, then by node type and port layout (constant operations
    in one group per level), in level order; within a level by first operation."""
    level = levels(ops, flow)
    keyed: dict[tuple, list[int]] = {}
    for k, op in enumerate(ops):
        if op.kind == "EXTERN":
            key: tuple = (level[k], "EXTERN", k)
        elif flow.constant[k]:
            key = (level[k], "CONST")
        else:
            key = (level[k], op.kind, _signature(op))
        keyed.setdefault(key, []).append(k)
    return sorted(keyed.values(), key=lambda g: (level[g[0]], g[0]))


def group_slots(plan: Plan) -> Plan:
    """``plan`` with its value slots renumbered so that the outputs of each group
    (:func:`groups`) are consecutive rows, in the group's order (the graph outputs keep the
    last slots). Slot numbers are names only, so every back-end computes the same numbers on
    the renumbered plan; the grouped code then reads and writes whole blocks of rows, which
    numpy handles as one flat loop instead of one loop per row."""
    ops = plan.live_ops()
    n_out = len(plan.outputs)
    fixed = set(plan.outputs)
    order = [s for ks in groups(ops, analyse(ops)) for k in ks for s in ops[k].outs
             if s not in fixed]
    seen = set(order)
    order += [s for s in range(plan.n_slots) if s not in seen and s not in fixed]
    row = {s: r for r, s in enumerate(order)}
    row.update((s, plan.n_slots - n_out + j) for j, s in enumerate(plan.outputs))

    def op_rows(op: OpPlan) -> OpPlan:
        ports = [replace(p, edges=[(row[s], w) for s, w in p.edges]) for p in op.ports]
        return replace(op, ports=ports, outs=[row[s] for s in op.outs])

    return replace(plan, ops=[op_rows(op) for op in plan.ops],
                   outputs=[row[s] for s in plan.outputs])


def _stride(slots: list[int]) -> int | None:
    """The common positive step of ``slots``, or None if they are not evenly spaced."""
    if len(slots) == 1:
        return 1
    step = slots[1] - slots[0]
    if step <= 0 or any(b - a != step for a, b in zip(slots, slots[1:], strict=False)):
        return None
    return step


class _Gen(_NodeGen):
    """The per-node generator, with groups of two or more operations vectorised."""

    def __init__(self, plan: Plan, ops: list[OpPlan]) -> None:
        super().__init__(plan, ops)
        self.defs: list[str] = []  # factory lines of the groups (after the constants)
        self.n_names = 0
        self.scratch: dict[tuple[int, int], str] = {}  # (rows, k) -> shared scratch buffer

    def name(self, prefix: str) -> str:
        # "g" keeps these apart from the per-node generator's names (c0, v1, ...)
        self.n_names += 1
        return f"g{prefix}{self.n_names}"

    def buffer(self, n: int, k: int, kind: str = "f") -> str:
        """Scratch buffer ``k`` of shape (n, batch) (bool for ``kind="b"``), shared by groups."""
        key = (n, k if kind == "f" else -1 - k)
        if key not in self.scratch:
            name = self.scratch[key] = f"z{n}_{k}{kind}"
            dtype = ", dtype=_bool" if kind == "b" else ""
            self.defs.insert(0, f"{name} = _empty(({n}, B){dtype})")
        return self.scratch[key]

    def stacked(self, indices: list[int]) -> str:
        """Factory name of the parameters ``indices`` as rows (shape (n, 1) or (n, batch))."""
        name = self.name("w")
        self.defs.append(f"{name} = _stack(T, {indices!r}, B)")
        return name

    def rows_view(self, array: str, slots: list[int]) -> str | None:
        """A view of rows ``slots`` of ``array`` when they are evenly spaced, else None."""
        step = _stride(slots)
        if step is None:
            return None
        name = self.name("r")
        self.defs.append(f"{name} = {array}[{slots[0]}:{slots[-1] + 1}:{step}]")
        return name

    def read(self, array: str, slots: list[int], k: int) -> str:
        """Name of an (n, batch) array holding rows ``slots`` of ``array`` this step."""
        view = self.rows_view(array, slots)
        if view is not None:
            return view
        idx = self.name("i")
        self.defs.append(f"{idx} = _index({slots!r})")
        buf = self.buffer(len(slots), k)
        self.lines.append(f"_take({array}, {idx}, 0, {buf})")
        return buf

    def group_constant(self, members: list[OpPlan], p: int) -> str | None:
        """For port ``p`` without edges: factory name of its values (as :meth:`constant`)."""
        port = members[0].ports[p]
        if port.edges or port.external is not None:
            return None
        b = self.stacked([op.ports[p].bias for op in members])
        d = self.stacked([op.ports[p].default for op in members])
        expr = {
            "SUM": f"_add({b}, {d})",
            "PRODUCT": f"_mul({b}, {d})",
            "MIN": f"_where(_less({d}, {b}), {d}, {b})",
            "MAX": f"_where(_greater({d}, {b}), {d}, {b})",
            "MEDIAN": f"_add({d}, {b})",
            "NORM": f"_sqrt(_add(_mul({b}, {b}), _mul({d}, {d})))",
        }.get(port.merge, f"_add(_div(_add(0.0, {d}), 1.0), {b})")  # MEAN, WEIGHTED_SUM
        name = self.name("c")
        self.defs.append(f"{name} = {expr}")
        return name

    def group_merge(self, members: list[OpPlan], p: int, m: str, n_scratch: int) -> int:
        """Code leaving port ``p``'s merged values of ``members`` in ``m`` (shape (n, batch)),
        the operations of :meth:`merge`, in its order, on rows; returns the number of scratch
        buffers used from ``n_scratch`` on."""
        n = len(members)
        first = members[0].ports[p]
        kind = first.merge
        L = self.lines
        b = self.stacked([op.ports[p].bias for op in members])
        sources: list[tuple[str, str | None]] = []
        k = n_scratch
        if first.external is not None:
            sources.append((self.read("U", [op.ports[p].external for op in members], k), None))
            k += 1
        for e in range(len(first.edges)):
            src = self.read("V", [op.ports[p].edges[e][0] for op in members], k)
            sources.append((src, self.stacked([op.ports[p].edges[e][1] for op in members])))
            k += 1
        t0, t1, t2 = (self.buffer(n, k + j) for j in range(3))
        k0 = self.buffer(n, 0, "b")

        h = median_call = None
        if kind == "MEDIAN":  # the rows of every source, stacked, for one median call
            h = self.name("h")
            self.defs.append(f"{h} = _empty(({len(sources)}, {n}, B))")
            median_call = f"_median({h}.reshape({len(sources)}, -1), {m}.reshape(-1))"
        emit_merge(L, kind, b, "", sources, m, (t0, t1, t2), k0, h or "", median_call)
        return k + 3 - n_scratch

    def group(self, ks: list[int]) -> None:
        """Emit the vectorised code of the operations ``ks`` (one type, one port layout)."""
        members = [self.ops[k] for k in ks]
        n = len(members)
        kind = members[0].kind
        outs = [op.outs[0] for op in members]
        L = self.lines
        view = self.rows_view("V", outs)
        out = view if view is not None else self.buffer(n, 0)
        n_scratch = 1  # scratch 0 may hold the outputs
        # merging straight into the outputs is safe unless a member reads its own slot
        direct = view is not None and not any(op.outs[0] in op.reads() for op in members)
        n_ports = len(members[0].ports)
        args = []
        for p in range(n_ports):
            const = self.group_constant(members, p)
            if const is not None:
                args.append(const)
                continue
            if kind in _PASS and direct and members[0].ports[p].merge != "MEDIAN":
                m = out  # (the median writes through a flat view: it needs a buffer)
            else:
                m = self.buffer(n, n_scratch)
                n_scratch += 1
            n_scratch += self.group_merge(members, p, m, n_scratch)
            args.append(m)
        a = args
        k0 = self.buffer(n, 0, "b")
        t0 = self.buffer(n, n_scratch)
        if kind in _PASS:
            if a[0] != out:
                L.append(f"_copy({out}, {a[0]})")
        elif kind == "DIVIDE":
            L.append(f"_div(1.0, {a[0]}, {out})")
        elif kind == "FSIGMOID":
            L.append(f"_mul({a[0]}, {_NEG_SLOPE}, {out})")
            L.append(f"_exp({out}, {out})")
            L.append(f"_add({out}, 1.0, {out})")
            L.append(f"_div(1.0, {out}, {out})")
        elif kind in _UNARY:
            L.append(f"{_UNARY[kind]}({a[0]}, {out})")
        elif kind in _BINARY:
            L.append(f"{_BINARY[kind]}({a[0]}, {a[1]}, {out})")
        elif kind == ">0":
            L.append(f"_greater({a[0]}, 0.0, {k0})")
            L.append(f"_copy({out}, {a[2]})")
            L.append(f"_copy({out}, {a[1]}, where={k0})")
        elif kind == "==0":
            L.append(f"_fabs({a[0]}, {t0})")
            L.append(f"_less({t0}, {_EPS}, {k0})")
            L.append(f"_copy({out}, {a[2]})")
            L.append(f"_copy({out}, {a[1]}, where={k0})")
        else:
            raise ValueError(f"unknown node type {kind!r}")
        if view is None:
            idx = self.name("i")
            self.defs.append(f"{idx} = _index({outs!r})")
            L.append(f"V[{idx}] = {out}")

    def constants_into_rows(self, ks: list[int]) -> None:
        """Copy the values of the constant operations ``ks`` (computed in the factory) into
        their rows, where later groups read them."""
        slots = [self.ops[k].outs[0] for k in ks]
        if len(slots) == 1:
            self.lines.append(f"_copy(v{slots[0]}, q{slots[0]})")
            return
        q = self.name("Q")
        self.defs.append(f"{q} = _rows([{', '.join(f'q{s}' for s in slots)}])")
        view = self.rows_view("V", slots)
        if view is not None:
            self.lines.append(f"_copy({view}, {q})")
        else:
            idx = self.name("i")
            self.defs.append(f"{idx} = _index({slots!r})")
            self.lines.append(f"V[{idx}] = {q}")

    def body(self) -> list[str]:
        needed = set(self.flow.state)  # constant rows that the step must hold in V
        for k, op in enumerate(self.ops):
            if not self.flow.constant[k]:
                needed |= op.reads()
            elif op.top_output:
                needed.add(op.outs[0])
        for k, op in enumerate(self.ops):  # the constant operations, in the factory
            if self.flow.constant[k]:
                slot = op.outs[0]
                step_lines, self.lines = self.lines, self.folded
                self.lines.append(f"q{slot} = V[{slot}].copy()")
                self.op(k, op, f"q{slot}")
                self.lines = step_lines
        for ks in groups(self.ops, self.flow):
            if self.flow.constant[ks[0]]:
                ks = [k for k in ks if self.ops[k].outs[0] in needed]
                if ks:
                    self.constants_into_rows(ks)
            elif len(ks) == 1:
                self.op(ks[0], self.ops[ks[0]])
            else:
                self.group(ks)
        return self.lines


def generate_grouped_source(plan: Plan) -> tuple[str, list[int]]:
    """Source of the factory ``_make(T, V, U, M, E, K, X)`` (as
    :func:`bagel.codegen_batch.generate_batch_source`) and the extern op indices."""
    return factory_source(plan, _Gen, head=("B = V.shape[1]",))


class GroupedCode(BatchCode):
    """The grouped factory of a plan (same interface as :class:`bagel.codegen_batch.BatchCode`,
    so :class:`bagel.codegen_batch.BatchProgram` runs it)."""

    generate = staticmethod(generate_grouped_source)
    filename = "<bagel grouped batch graph>"


def grouped_or_per_node(plan: Plan) -> BatchCode:
    """:class:`GroupedCode` of ``plan``, or the per-node code for graphs with extern nodes."""
    if any(op.kind == "EXTERN" for op in plan.live_ops()):
        return BatchCode(plan)
    return GroupedCode(plan)
