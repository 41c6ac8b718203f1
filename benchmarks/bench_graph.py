"""Graph evaluation speed: ns per node per step of the interpreter, compiled and batched evaluators.

The main workload is a chain of 1000 function nodes alternating PIPE and SIN (every weight
0.9) between one INPUT and one OUTPUT node; the second is the shipped CPG controller
(graphs/easy4_cpg.yml). All back-ends run in this one process, one after the other, on the
same inputs. The optional C back-ends (:mod:`bagel.codegen_c`, when a C compiler is found) are
timed too, single instance and batched: ``c`` (bit for bit) and ``c_fast`` (pow of the
exponents 2 and -2 and of the base e replaced; within 1e-12, the "max|diff|" column). The
batched step runs twice: with the grouped code (the default,
:mod:`bagel.codegen_grouped`) and with the per-node code (:mod:`bagel.codegen_batch`), the
baseline of the "vs base" column; the single-instance rows are compared with the interpreter.
The machine is shared and noisy, so only same-run ratios mean much, and the table is printed
with ``uptime``'s load. A time is the best of ``--repeat`` runs of ``--steps`` steps, after a
short warm-up, both as CPU time of this thread (what the code costs; the targets are judged on
it) and as wall time (which includes waiting for a core on a loaded machine).

Per node means per *function* node (the chain's 1000; for a graph with sub-graphs, the
function and extern nodes of all sub-graph instances). For a batch the figure is per node per
instance-step: the time of one step divided by nodes times instances.

The "run" rows time ``Evaluator.run`` over the same inputs: all steps at once (the compiled
back-end computes every node outside a recurrent block for the whole sequence in one numpy
expression), with exactly the numbers of single-instance stepping.

Run::

    python benchmarks/bench_graph.py [--steps 100] [--repeat 3]
"""

from __future__ import annotations

import argparse
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.table import Table

import bagel
import bagel.compile_cache as cc
from bagel.codegen_c import c_compiler

#: Targets in ns per node per (instance-)step: c_bagel does 17 to 20 ns (DESIGN.md section 9).
TARGET_BATCHED_NS = 10.0
TARGET_COMPILED_NS = 150.0
#: Target of one single-instance step of the CPG controller, in us.
TARGET_CPG_STEP_US = 30.0
CHAIN_LENGTH = 1000
BATCHES = (64, 256)


@dataclass
class Result:
    """One timed configuration."""

    workload: str
    backend: str
    instances: int
    ns_per_node: float
    us_per_step: float
    max_diff: float
    target: float | None = None
    wall_ns_per_node: float = float("nan")
    baseline: str = "interpreter"
    target_us: float | None = None


def chain_graph(length: int = CHAIN_LENGTH, weight: float = 0.9) -> bagel.Graph:
    """INPUT -> PIPE -> SIN -> PIPE -> ... (``length`` function nodes) -> OUTPUT."""
    graph = bagel.Graph(source=f"chain of {length} PIPE/SIN nodes")
    prev = graph.add_node("INPUT", "x")
    for i in range(length):
        node = graph.add_node("PIPE" if i % 2 == 0 else "SIN", f"n{i}")
        graph.add_edge(prev.id, 0, node.id, 0, weight)
        prev = node
    out = graph.add_node("OUTPUT", "y")
    graph.add_edge(prev.id, 0, out.id, 0, weight)
    return graph


def function_nodes(graph: bagel.Graph) -> int:
    """Function and extern nodes of ``graph`` and of all its sub-graph instances."""
    own = sum(1 for n in graph.nodes if n.type not in ("INPUT", "OUTPUT", "SUBGRAPH"))
    return own + sum(function_nodes(n.subgraph) for n in graph.nodes
                     if n.type == "SUBGRAPH" and n.subgraph is not None)


def time_steps(evaluator: bagel.GraphEvaluator, inputs: np.ndarray,
               repeat: int) -> tuple[float, float, np.ndarray]:
    """Best times of stepping through ``inputs`` (one row per step) from reset.

    Returns
    -------
    cpu, wall : float
        Best CPU time of this thread and best wall time of one pass over all rows, in s.
    last : array
        Outputs of the last step (to compare the back-ends).
    """
    warm = max(1, len(inputs) // 10)
    for row in inputs[:warm]:
        evaluator.step(row)
    cpu = wall = float("inf")
    last = None
    for _ in range(repeat):
        evaluator.reset()
        start, start_cpu = time.perf_counter(), time.thread_time()
        for row in inputs:
            last = evaluator.step(row)
        cpu = min(cpu, time.thread_time() - start_cpu)
        wall = min(wall, time.perf_counter() - start)
    return cpu, wall, np.asarray(last)


def time_run(evaluator: bagel.GraphEvaluator, inputs: np.ndarray,
             repeat: int) -> tuple[float, float, np.ndarray]:
    """Best CPU and wall time (s) of one ``evaluator.run(inputs)`` from reset, and its last
    outputs."""
    evaluator.run(inputs[: max(1, len(inputs) // 10)])  # warm-up (compiles the run code)
    cpu = wall = float("inf")
    out = None
    for _ in range(repeat):
        evaluator.reset()
        start, start_cpu = time.perf_counter(), time.thread_time()
        out = evaluator.run(inputs)
        cpu = min(cpu, time.thread_time() - start_cpu)
        wall = min(wall, time.perf_counter() - start)
    return cpu, wall, np.asarray(out)[-1]


def compile_with(graph: bagel.Graph, batch: int | None, backend: str,
                 generator: str) -> bagel.GraphEvaluator:
    """``graph.compile`` with the batched step's code from ``generator`` ("grouped" or
    "per-node", :data:`bagel.compile_cache.BATCH_CODE`), built now."""
    cc.BATCH_CODE = generator
    try:
        evaluator = graph.compile(batch=batch, backend=backend)
        if batch is not None and backend == "compiled":
            evaluator.step(np.zeros((batch, len(graph.input_names))))  # builds the step code
    finally:
        cc.BATCH_CODE = "grouped"
    return evaluator


def bench_workload(name: str, graph: bagel.Graph, steps: int, repeat: int,
                   cpg: bool) -> list[Result]:
    """Time the interpreter, the compiled evaluator and the batched ones (grouped and
    per-node code) on ``graph``; ``cpg``: the targets of the CPG workload, else the chain's."""
    rng = np.random.default_rng(0)
    n_in = len(graph.input_names)
    nodes = function_nodes(graph)
    single = rng.uniform(-1.0, 1.0, (steps, n_in))
    configs = [("interpreter", None, False, "grouped"), ("compiled", None, False, "grouped")]
    for b in BATCHES:
        configs += [("compiled", b, False, "per-node"), ("compiled", b, False, "grouped")]
    configs += [("compiled", None, True, "grouped")]
    configs += [("compiled", b, True, "grouped") for b in BATCHES]
    if c_compiler() is not None:  # the optional C back-end (bagel.codegen_c)
        configs += [("c", None, False, "c")] + [("c", b, False, "c") for b in BATCHES]
        # pow of the exponents +-2 and of the base e replaced: within 1e-12, not bit for bit
        configs += [("c_fast", None, False, "c_fast")]
        configs += [("c_fast", b, False, "c_fast") for b in BATCHES]
    results = []
    reference = None
    for backend, batch, run, generator in configs:
        evaluator = compile_with(graph, batch, backend, generator)
        n = 1 if batch is None else batch
        # every instance of a batch gets the single-instance inputs, so outputs are comparable
        inputs = single if batch is None else np.repeat(single[:, None, :], batch, axis=1)
        cpu, wall, last = (time_run if run else time_steps)(evaluator, inputs, repeat)
        last = last.reshape(n, -1)
        if reference is None:
            reference = last[0]
        diff = float(np.max(np.abs(last - reference), initial=0.0))
        target = target_us = None
        baseline = "interpreter"
        if backend in ("compiled", "c", "c_fast") and not run:
            if batch is not None:
                target = TARGET_BATCHED_NS if generator in ("grouped", "c", "c_fast") else None
                baseline = f"per-node {batch}"
            elif cpg:
                target_us = TARGET_CPG_STEP_US
            else:
                target = TARGET_COMPILED_NS
        label = backend if batch is None else f"{generator} {batch}"
        if run:
            label = "compiled run" if batch is None else f"run {batch}"
        results.append(Result(name, label, n, cpu / steps / nodes / n * 1e9,
                              cpu / steps * 1e6, diff, target,
                              wall / steps / nodes / n * 1e9, baseline, target_us))
    return results


def load_average() -> str:
    """``uptime``'s load averages (1, 5, 15 min)."""
    try:
        return " ".join(Path("/proc/loadavg").read_text().split()[:3])
    except OSError:
        return "unknown"


def report(results: list[Result], console: Console) -> None:
    """Print the table: ns per node (CPU and wall), speed-up against the row's baseline of the
    same run (the interpreter, or the per-node batched code of the same N), targets."""
    table = Table(title=f"BAGEL graph evaluation (best of runs; lower is better; load "
                        f"{load_average()})")
    for col in ("workload", "backend", "N", "ns/node", "wall ns", "us/step", "vs base",
                "base", "target", "status", "max|diff|"):
        table.add_column(col, justify="left" if col in ("workload", "backend", "status", "base")
                         else "right", no_wrap=True)
    times = {(r.workload, r.backend): r.ns_per_node for r in results}
    for r in results:
        base = times[(r.workload, r.baseline)]
        if r.target is not None:
            met, goal = r.ns_per_node <= r.target, f"{r.target:g} ns"
        elif r.target_us is not None:
            met, goal = r.us_per_step <= r.target_us, f"{r.target_us:g} us"
        else:
            met, goal = None, ""
        status = "" if met is None else ("met" if met else "missed")
        table.add_row(r.workload, r.backend, str(r.instances), f"{r.ns_per_node:.1f}",
                      f"{r.wall_ns_per_node:.1f}", f"{r.us_per_step:.1f}",
                      f"{base / r.ns_per_node:.1f}x", r.baseline, goal, status,
                      f"{r.max_diff:.1e}")
    console.print(table)


def main(argv: list[str] | None = None) -> list[Result]:
    """Run the benchmark and print its table."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=100, help="steps per timed run")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs; the best counts")
    args = parser.parse_args(argv)
    if args.steps < 1 or args.repeat < 1:
        parser.error("--steps and --repeat must be at least 1")
    console = Console(width=150) if not Console().is_terminal else Console()
    results = bench_workload(f"chain {CHAIN_LENGTH}", chain_graph(), args.steps, args.repeat,
                             cpg=False)

    # ---- hook: the default CPG controller, benchmarked when the shipped file exists ----
    try:
        from bolero_data import graphs_dir

        cpg_file: Path | None = graphs_dir() / "easy4_cpg.yml"
    except (ImportError, FileNotFoundError):
        cpg_file = None
    if cpg_file is not None and cpg_file.is_file():
        cpg = bagel.load_graph(cpg_file)
        results += bench_workload(f"easy4_cpg ({function_nodes(cpg)} nodes)", cpg, args.steps,
                                  args.repeat, cpg=True)
    else:
        console.print("graphs/easy4_cpg.yml not found: CPG controller not benchmarked")
    # -------------------------------------------------------------------------------------

    report(results, console)
    console.print(f"{args.steps} steps, best of {args.repeat}. ns/node: CPU time of this thread "
                  "per function node and instance-step (wall ns: the same in wall time); "
                  "us/step: CPU time of one step; N: instances; vs base: speed-up against the "
                  "base row of the same workload and run; max|diff|: last outputs against the "
                  f"interpreter. Targets: compiled single <= {TARGET_COMPILED_NS:g} ns (chain), "
                  f"easy4_cpg step <= {TARGET_CPG_STEP_US:g} us, grouped batched <= "
                  f"{TARGET_BATCHED_NS:g} ns (c_bagel: 17 to 20 ns per node per step).")
    return results


if __name__ == "__main__":
    main()
