"""Evaluation throughput of the back-ends on the default controller, in one run.

Rows: raw MuJoCo physics of one episode (no controller, one core); the default
controller ``graphs/easy4_cpg.yml`` evaluated in process (one core, then one
batch on threaded ``mujoco.rollout``); a local pool of 1 and 2 worker processes;
a 2-worker Dask LocalCluster. Each back-end evaluates the same ``--evaluations``
episodes (30 s of simulated time each, fresh copies of the graph as evolution
would give) ``--repeats`` times, interleaved with the others (the machine is
shared and noisy), and its best run counts. Every back-end must return the same
fitness values.

Derived figures: parallel efficiency (2 pool workers against 1, target >= 0.9;
also from CPU time, which a busy shared machine hardly changes, though it misses
idle workers), how much slower Dask is than the 2-worker pool (target <= 2 %),
Dask's overhead per evaluation (the extra worker time per evaluation, and the
cost of an empty evaluation), start-up times, and the resident memory of the
main process and the workers over a long run of small generations of an empty
task (it must stay flat).

Run::

    python benchmarks/bench_parallel.py [--evaluations 8] [--repeats 2] [--generations 150]
"""

from __future__ import annotations

import argparse
import os
import pickle
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import psutil
from rich.console import Console
from rich.table import Table

from bolero_core.parallel import DaskEvaluator, ProcessPoolEvaluator, SerialEvaluator
from bolero_core.parallel.testing import QuadraticTask

TARGET_EFFICIENCY = 0.9
TARGET_DASK_SLOWDOWN = 0.02


@dataclass
class Row:
    """One timed back-end."""

    name: str
    cores: int
    seconds: float = float("inf")
    cpu: float = float("inf")
    fitness: tuple[float, ...] = ()

    def rate(self, n: int) -> float:
        return n / self.seconds


def default_controller():
    """The default controller graph, as a picklable candidate."""
    import bagel
    from bolero_data import graphs_dir

    return bagel.load_graph(str(graphs_dir() / "easy4_cpg.yml"))


def raw_physics_seconds(task, repeats: int) -> float:
    """Best time of one episode of bare physics: ``mujoco.rollout`` of constant controls."""
    import mujoco
    from mujoco import rollout

    robot = task.robot
    model = robot.model
    n_steps = int(round(robot.config.max_time_ms / robot.config.timestep_ms))
    ctrl = model.key_ctrl[0] if model.nkey else np.zeros(model.nu)
    controls = np.tile(ctrl, (1, n_steps, 1))
    state = robot.start_state(0)[None]
    data = mujoco.MjData(model)
    best = float("inf")
    for _ in range(repeats):
        start = time.perf_counter()
        rollout.rollout(model, data, state, controls)
        best = min(best, time.perf_counter() - start)
    return best


def our_cpu_seconds() -> float:
    """CPU time of this process and all its descendants (workers, Dask scheduler and nannies).

    Unlike wall time it hardly depends on what else the shared machine runs.
    """
    me = psutil.Process()
    total = 0.0
    for proc in [me, *me.children(recursive=True)]:
        try:
            times = proc.cpu_times()
            total += times.user + times.system
        except psutil.NoSuchProcess:
            pass
    return total


def tree_rss(pids: list[int]) -> float:
    """Resident memory of the given processes, MB."""
    total = 0
    for pid in pids:
        try:
            total += psutil.Process(pid).memory_info().rss
        except psutil.NoSuchProcess:
            pass
    return total / 1e6


def memory_run(evaluator, pids: Callable[[], list[int]], generations: int) -> tuple[float, float]:
    """RSS (MB) of the main process and workers after 10 % and after all of a long run."""
    rng = np.random.default_rng(0)
    early = 0.0
    for generation in range(generations):
        candidates = list(rng.normal(size=(32, 8)))
        evaluator.map(candidates, list(range(generation * 32, (generation + 1) * 32)))
        if generation == max(1, generations // 10):
            early = tree_rss([os.getpid(), *pids()])
    return early, tree_rss([os.getpid(), *pids()])


def empty_overhead(evaluator, n: int = 400) -> float:
    """Milliseconds of wall time per evaluation of a task that does nothing."""
    evaluator.map([0.0] * 8, list(range(8)))
    start = time.perf_counter()
    evaluator.map([0.0] * n, list(range(n)))
    return (time.perf_counter() - start) / n * 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--evaluations", type=int, default=8, help="episodes per timed run")
    parser.add_argument("--repeats", type=int, default=2, help="timed runs per back-end")
    parser.add_argument("--generations", type=int, default=150,
                        help="generations of 32 empty evaluations for the memory check")
    args = parser.parse_args()
    console = Console()

    from locomotion_env import LocomotionTask

    load_start = os.getloadavg()[0]
    n = args.evaluations
    graph = default_controller()
    candidates, seeds = [graph] * n, list(range(n))
    one_thread = LocomotionTask(nthread=1)
    threads = LocomotionTask(nthread=2)

    start = time.perf_counter()
    pool1 = ProcessPoolEvaluator(one_thread, n_workers=1)
    pool2 = ProcessPoolEvaluator(one_thread, n_workers=2)
    pool2.worker_pids()
    pool1.worker_pids()
    pool_start = time.perf_counter() - start
    start = time.perf_counter()
    dask2 = DaskEvaluator(one_thread, "local:2")
    dask_start = time.perf_counter() - start
    serial = SerialEvaluator(one_thread)
    batched = SerialEvaluator(threads)
    backends = [
        (Row("in process", 1), serial),
        (Row("in process, one batch on 2 rollout threads", 2), batched),
        (Row("local pool, 1 worker", 1), pool1),
        (Row("local pool, 2 workers", 2), pool2),
        (Row("Dask LocalCluster, 2 workers", 2), dask2),
    ]
    try:
        for evaluator in (pool1, pool2, dask2):  # each worker loads the model before timing
            evaluator.map(candidates[:2], seeds[:2])
        serial.map(candidates[:1], seeds[:1])
        batched.map(candidates[:1], seeds[:1])
        raw = raw_physics_seconds(one_thread, args.repeats + 1)
        for repeat in range(args.repeats):
            order = backends if repeat % 2 == 0 else backends[::-1]
            for row, evaluator in order:
                # Fresh graph objects, as evolution gives: nothing cached on one object
                # favours the in-process rows (the workers get unpickled copies anyway).
                batch = [pickle.loads(pickle.dumps(c)) for c in candidates]
                cpu, start = our_cpu_seconds(), time.perf_counter()
                results = evaluator.map(batch, seeds)
                row.seconds = min(row.seconds, time.perf_counter() - start)
                row.cpu = min(row.cpu, our_cpu_seconds() - cpu)
                row.fitness = tuple(r.fitness for r in results)
        reference = backends[0][0].fitness

        table = Table(title=f"Evaluations of the default controller (30 s episodes), best of "
                            f"{args.repeats} runs of {n}")
        for column in ("back-end", "cores", "evals/s", "vs in process", "CPU s/eval",
                       "same results"):
            table.add_column(column, justify="left" if column == "back-end" else "right")
        base = backends[0][0].rate(n)
        table.add_row("raw physics (mujoco.rollout, no controller)", "1", f"{1 / raw:.2f}",
                      f"{(1 / raw) / base:.2f}", f"{raw:.3f}", "-")
        for row, _ in backends:
            table.add_row(row.name, str(row.cores), f"{row.rate(n):.3f}",
                          f"{row.rate(n) / base:.2f}", f"{row.cpu / n:.3f}",
                          "yes" if row.fitness == reference else "NO")
        console.print(table)

        rate = {row.name: row.rate(n) for row, _ in backends}
        efficiency = rate["local pool, 2 workers"] / (2 * rate["local pool, 1 worker"])
        slowdown = rate["local pool, 2 workers"] / rate["Dask LocalCluster, 2 workers"] - 1
        extra_ms = (1 / rate["Dask LocalCluster, 2 workers"]
                    - 1 / rate["local pool, 2 workers"]) * 2 * 1e3
        empty_task = QuadraticTask()
        with ProcessPoolEvaluator(empty_task, n_workers=2) as pe, \
                DaskEvaluator(empty_task, dask2.client) as de:
            empty_pool, empty_dask = empty_overhead(pe), empty_overhead(de)
            pool_mem = memory_run(pe, pe.worker_pids, args.generations)
            dask_mem = memory_run(de, lambda: list(de.worker_pids().values()), args.generations)

        summary = Table(title="Derived figures")
        summary.add_column("figure")
        summary.add_column("value", justify="right")
        summary.add_column("target", justify="right")
        summary.add_row("parallel efficiency, 2 pool workers vs 1", f"{efficiency:.3f}",
                        f">= {TARGET_EFFICIENCY}")
        cpu_efficiency = (backends[2][0].cpu / backends[3][0].cpu)
        summary.add_row("  the same from CPU time (1 worker's CPU/eval over 2 workers')",
                        f"{cpu_efficiency:.3f}", "(load-robust)")
        summary.add_row("Dask slower than the 2-worker pool by", f"{slowdown * 100:+.2f} %",
                        f"<= {TARGET_DASK_SLOWDOWN * 100:.0f} %")
        summary.add_row("Dask extra worker time per evaluation (wall)", f"{extra_ms:+.1f} ms", "")
        cpu = {row.name: row.cpu / n for row, _ in backends}
        summary.add_row("Dask extra CPU per evaluation (all processes)",
                        f"{(cpu['Dask LocalCluster, 2 workers'] - cpu['local pool, 2 workers']) * 1e3:+.1f} ms",
                        "")
        summary.add_row("pool extra CPU per evaluation vs in process",
                        f"{(cpu['local pool, 2 workers'] - cpu['in process']) * 1e3:+.1f} ms", "")
        summary.add_row("empty evaluation, 2-worker pool", f"{empty_pool:.2f} ms", "")
        summary.add_row("empty evaluation, 2-worker Dask", f"{empty_dask:.2f} ms", "")
        summary.add_row("start-up: pools of 1 and 2 workers ready", f"{pool_start:.2f} s", "")
        summary.add_row("start-up: Dask LocalCluster of 2", f"{dask_start:.2f} s", "")
        for name, (early, late) in (("pool", pool_mem), ("Dask", dask_mem)):
            summary.add_row(f"RSS main+workers, {name}, generation "
                            f"{max(1, args.generations // 10)} -> {args.generations}",
                            f"{early:.0f} -> {late:.0f} MB ({late - early:+.1f})", "flat")
        summary.add_row("machine load average (1 min) at start -> end",
                        f"{load_start:.1f} -> {os.getloadavg()[0]:.1f}", f"< {os.cpu_count()}")
        console.print(summary)
        if any(row.fitness != reference for row, _ in backends):
            raise SystemExit("back-ends disagree on the fitness values")
    finally:
        for evaluator in (pool1, pool2, dask2):
            evaluator.close()
        threads.close()


if __name__ == "__main__":
    main()
