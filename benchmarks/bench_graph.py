"""Graph evaluation speed: ns per node per step of the interpreter, compiled and batched evaluators.

The main workload is a chain of 1000 function nodes alternating PIPE and SIN (every weight
0.9) between one INPUT and one OUTPUT node. All back-ends run in this one process, one after
the other, on the same inputs; the interpreter is the baseline of the speed-up column (the
machine is shared and noisy, so only same-run ratios mean much). A time is the best of
``--repeat`` runs of ``--steps`` steps, after a short warm-up.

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

#: Targets in ns per node per (instance-)step: c_bagel does about 17 ns (DESIGN.md section 9).
TARGET_BATCHED_NS = 17.0
TARGET_COMPILED_NS = 150.0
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


def time_steps(evaluator: bagel.GraphEvaluator, inputs: np.ndarray, repeat: int) -> tuple[float, np.ndarray]:
    """Best wall time of stepping through ``inputs`` (one row per step) from reset.

    Returns
    -------
    seconds : float
        Best time of one pass over all rows.
    last : array
        Outputs of the last step (to compare the back-ends).
    """
    warm = max(1, len(inputs) // 10)
    for row in inputs[:warm]:
        evaluator.step(row)
    best = float("inf")
    last = None
    for _ in range(repeat):
        evaluator.reset()
        start = time.perf_counter()
        for row in inputs:
            last = evaluator.step(row)
        best = min(best, time.perf_counter() - start)
    return best, np.asarray(last)


def time_run(evaluator: bagel.GraphEvaluator, inputs: np.ndarray, repeat: int) -> tuple[float, np.ndarray]:
    """Best wall time of one ``evaluator.run(inputs)`` from reset, and its last outputs."""
    evaluator.run(inputs[: max(1, len(inputs) // 10)])  # warm-up (compiles the run code)
    best = float("inf")
    out = None
    for _ in range(repeat):
        evaluator.reset()
        start = time.perf_counter()
        out = evaluator.run(inputs)
        best = min(best, time.perf_counter() - start)
    return best, np.asarray(out)[-1]


def bench_workload(name: str, graph: bagel.Graph, steps: int, repeat: int,
                   targets: bool) -> list[Result]:
    """Time the interpreter, the compiled evaluator and the batched ones on ``graph``."""
    rng = np.random.default_rng(0)
    n_in = len(graph.input_names)
    nodes = function_nodes(graph)
    single = rng.uniform(-1.0, 1.0, (steps, n_in))
    configs = [("interpreter", None, False), ("compiled", None, False)]
    configs += [("compiled", b, False) for b in BATCHES]
    configs += [("compiled", None, True)] + [("compiled", b, True) for b in BATCHES]
    results = []
    reference = None
    for backend, batch, run in configs:
        evaluator = graph.compile(batch=batch, backend=backend)
        n = 1 if batch is None else batch
        # every instance of a batch gets the single-instance inputs, so outputs are comparable
        inputs = single if batch is None else np.repeat(single[:, None, :], batch, axis=1)
        seconds, last = (time_run if run else time_steps)(evaluator, inputs, repeat)
        last = last.reshape(n, -1)
        if reference is None:
            reference = last[0]
        diff = float(np.max(np.abs(last - reference), initial=0.0))
        target = None
        if targets and backend == "compiled" and not run:
            target = TARGET_COMPILED_NS if batch is None else TARGET_BATCHED_NS
        label = backend if batch is None else f"batched {batch}"
        if run:
            label = "compiled run" if batch is None else f"run {batch}"
        results.append(Result(name, label, n, seconds / steps / nodes / n * 1e9,
                              seconds / steps * 1e6, diff, target))
    return results


def report(results: list[Result], console: Console) -> None:
    """Print the table: ns per node, speed-up against the workload's interpreter row, targets."""
    table = Table(title="BAGEL graph evaluation (best of runs; lower is better)")
    for col in ("workload", "backend", "N", "ns/node", "us/step", "vs interp.", "target",
                "status", "max|diff|"):
        table.add_column(col, justify="left" if col in ("workload", "backend", "status")
                         else "right", no_wrap=True)
    baseline = {r.workload: r.ns_per_node for r in results if r.backend == "interpreter"}
    for r in results:
        status = "" if r.target is None else ("met" if r.ns_per_node <= r.target else "missed")
        table.add_row(r.workload, r.backend, str(r.instances), f"{r.ns_per_node:.1f}",
                      f"{r.us_per_step:.1f}", f"{baseline[r.workload] / r.ns_per_node:.1f}x",
                      "" if r.target is None else f"{r.target:g}", status, f"{r.max_diff:.1e}")
    console.print(table)


def main(argv: list[str] | None = None) -> list[Result]:
    """Run the benchmark and print its table."""
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--steps", type=int, default=100, help="steps per timed run")
    parser.add_argument("--repeat", type=int, default=3, help="timed runs; the best counts")
    args = parser.parse_args(argv)
    if args.steps < 1 or args.repeat < 1:
        parser.error("--steps and --repeat must be at least 1")
    console = Console(width=120) if not Console().is_terminal else Console()
    results = bench_workload(f"chain {CHAIN_LENGTH}", chain_graph(), args.steps, args.repeat,
                             targets=True)

    # ---- hook: the default CPG controller, benchmarked when the shipped file exists ----
    try:
        from bolero_data import graphs_dir

        cpg_file: Path | None = graphs_dir() / "easy4_cpg.yml"
    except (ImportError, FileNotFoundError):
        cpg_file = None
    if cpg_file is not None and cpg_file.is_file():
        cpg = bagel.load_graph(cpg_file)
        results += bench_workload(f"easy4_cpg ({function_nodes(cpg)} nodes)", cpg, args.steps,
                                  args.repeat, targets=False)
    else:
        console.print("graphs/easy4_cpg.yml not found: CPG controller not benchmarked")
    # -------------------------------------------------------------------------------------

    report(results, console)
    console.print(f"{args.steps} steps, best of {args.repeat}. ns/node: per function node and "
                  "instance-step; N: instances; vs interp.: speed-up against the interpreter "
                  "row of the same workload; max|diff|: last outputs against the interpreter. "
                  f"Targets: compiled single <= {TARGET_COMPILED_NS:g} ns, batched <= "
                  f"{TARGET_BATCHED_NS:g} ns (c_bagel: about 17 ns per node per step).")
    return results


if __name__ == "__main__":
    main()
