"""Locomotion evaluation throughput: episodes per second of our evaluation against raw physics.

Rows, all 30 s episodes of the EASY4-like robot, measured in this one run:

- (a) raw physics: ``mujoco.rollout`` of the environment's model under a zero command
  (standing), no controller, no metrics: the baseline;
- (a') raw physics under the controller's own precomputed control sequence (the same
  physics work as (b), so b / a' isolates our overhead from what the gait costs);
- (b) our evaluation: :class:`locomotion_env.LocomotionTask` ``.evaluate_batch`` of the
  controller (controls computed chunk by chunk, chunked rollouts with early abort,
  signals and metrics), for the default CPG graph ``graphs/easy4_cpg.yml`` (if bagel can
  load it) and the fixed sine trot.

"serial" runs everything on the calling thread (``nthread=0``); "2 workers" uses two
rollout threads (and, for (b), computes the next chunk's controls while they run). Each
repeat measures every row once, in turn, and a row keeps its best wall time and its best
CPU time (``time.process_time``, all threads of this process): on a shared, loaded machine
the CPU-time ratios of the serial rows are the steadier measure of our overhead.

Run::

    python benchmarks/bench_env.py [--episodes 8] [--repeat 3]

With ``--closed-loop`` it measures the closed-loop table instead (:func:`closed_loop_table`):
evaluations per second of a closed-loop CPG (the default CPG with yaw-rate feedback into the
hip-yaw outputs and roll feedback into the hip-roll outputs, each individual with its own
gains) on the batched closed-loop path, against the open-loop rollout path of the default
CPG (the same graph size) and against the step-by-step path, serial, with 2 rollout threads
and on a pool of 2 worker processes (the pool's candidates packed and chunked as ``bolero
evolve`` sends them); medians over the repeats.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import mujoco
import numpy as np
from mujoco import rollout
from rich.console import Console
from rich.table import Table

import locomotion_env as le
from locomotion_env.batching import control_sequence

TARGET_RATIO = 0.9
GRAPH = Path(__file__).resolve().parents[1] / "graphs" / "easy4_cpg.yml"


def raw_physics(robot: le.RobotModel, controls: np.ndarray, n: int, nthread: int):
    """A closure rolling out ``n`` episodes of ``controls`` (n_ctrl, n_act) with plain rollout.

    The episodes are simulated in 1 s pieces into output buffers allocated once, so the
    baseline pays for physics and the unavoidable copy of states and sensor values, not for
    allocating and touching a 30 s output array on every call.
    """
    chunk = int(round(1.0 / robot.config.timestep))
    u = np.repeat(controls, robot.config.n_substeps, axis=0)
    pieces = [np.ascontiguousarray(np.broadcast_to(u[k:k + chunk], (n, *u[k:k + chunk].shape)))
              for k in range(0, u.shape[0], chunk)]
    start = np.tile(robot.init_state, (n, 1))
    out_state = np.empty((n, chunk, robot.n_state))
    out_sens = np.empty((n, chunk, robot.model.nsensordata))
    pool = rollout.Rollout(nthread=nthread)
    datas = [mujoco.MjData(robot.model) for _ in range(max(1, nthread))]

    def run():
        state = start.copy()
        for piece in pieces:
            steps = piece.shape[1]
            pool.rollout(robot.model, datas, state, piece, state=out_state[:, :steps],
                         sensordata=out_sens[:, :steps])
            state = out_state[:, steps - 1].copy()

    return run, pool


def controllers() -> dict[str, object]:
    out: dict[str, object] = {}
    try:
        import bagel

        out["default CPG graph"] = bagel.load_graph(str(GRAPH))
    except Exception as exc:  # noqa: BLE001 - the benchmark runs without the graph too
        Console(stderr=True).print(f"[yellow]CPG graph not available ({exc}); sine trot only[/yellow]")
    out["sine trot"] = le.sine_trot()
    return out


CLOSED_TARGET = 0.8


def sensor_cpg(n: int, seed: int = 0) -> list:
    """``n`` closed-loop CPGs of one structure: the default CPG, yaw rate into the four
    hip-yaw outputs and roll into the four hip-roll outputs, with seeded gains (small enough
    to walk: mostly the open-loop gait's physics)."""
    import bagel

    base = bagel.load_graph(str(GRAPH))
    for obs, joint in (("yaw_rate", "hip_yaw"), ("roll", "hip_roll")):
        node = base.add_node("INPUT", obs)
        for leg in ("fl", "fr", "rl", "rr"):
            base.add_edge(node.id, 0, base.node_by_name(f"{leg}_{joint}").id, 0, weight=0.0)
    bagel.validate(base)
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        g = base.copy()
        for e in g.edges:
            if g.node(e.from_id).type == "INPUT":
                e.weight = float(rng.uniform(-0.1, 0.1))
        out.append(g)
    return out


def closed_loop_table(n: int, repeat: int) -> None:
    """Closed-loop evaluations per second against the open-loop path, in one run."""
    import os

    import bagel
    from bolero_core.parallel.packing import GraphPacker
    from bolero_core.parallel.pool import ProcessPoolEvaluator
    from locomotion_env import closed_loop

    cfg = le.EnvConfig()
    ol = [bagel.load_graph(str(GRAPH))] * n
    cl = sensor_cpg(n)
    seeds = list(range(n))

    def whole(fn):
        def run():
            closed_loop.SPLIT = False
            try:
                fn()
            finally:
                closed_loop.SPLIT = True
        return run

    def stepped():
        for g in cl:
            le.evaluate(g, cfg, path="step")

    rows = []  # (workers, label, closure)
    closers = []
    for workers, nthread in (("serial", 0), ("2 threads", 2)):
        task = le.LocomotionTask(cfg, nthread=nthread)
        closers.append(task.close)
        rows.append((workers, "(o) open loop, default CPG", lambda t=task: t.evaluate_batch(ol, seeds)))
        rows.append((workers, "(c) closed loop, batched", lambda t=task: t.evaluate_batch(cl, seeds)))
        rows.append((workers, "(w) closed loop, batched, whole graph stepped",
                     whole(lambda t=task: t.evaluate_batch(cl, seeds))))
    rows.append(("serial", "(s) closed loop, step by step", stepped))
    pool = ProcessPoolEvaluator(le.LocomotionTask(cfg), n_workers=2)
    closers.append(pool.close)
    # as bolero evolve sends them: packed (each structure once per message), chunked as the
    # task asks (closed loop: one chunk per worker)
    packer = GraphPacker()
    rows.append(("pool of 2", "(o) open loop, default CPG",
                 lambda: pool.map([packer(g) for g in ol], seeds)))
    rows.append(("pool of 2", "(c) closed loop, batched",
                 lambda: pool.map([packer(g) for g in cl], seeds)))
    for _, _, fn in rows:  # warm up: compile, load the model, start the workers
        if fn is not stepped:
            fn()
    wall = {(w, label): [] for w, label, _ in rows}
    cpu = {(w, label): [] for w, label, _ in rows}
    for _ in range(repeat):
        for workers, label, fn in rows:
            t0, c0 = time.perf_counter(), time.process_time()
            fn()
            wall[workers, label].append(time.perf_counter() - t0)
            cpu[workers, label].append(time.process_time() - c0)
    for close in closers:
        close()
    load = os.getloadavg()
    table = Table(title=f"closed-loop evaluation, {n} episodes of {cfg.max_time_ms / 1000:g} s, "
                        f"median of {repeat}, load {load[0]:.1f} {load[1]:.1f} {load[2]:.1f}")
    for col in ("workers", "row", "evaluations/s", "vs (o)", "evaluations/CPU-s", "vs (o) (CPU)"):
        table.add_column(col, justify="left" if col in ("workers", "row") else "right")
    for workers, label, _ in rows:
        med = float(np.median(wall[workers, label]))
        med_cpu = float(np.median(cpu[workers, label]))
        base = (workers, "(o) open loop, default CPG")
        ratio = f"{np.median(wall[base]) / med:.2f}" if base in wall else ""
        # a pool's work is in its workers: the main process's CPU time says nothing there
        cpu_cells = ("", "") if workers == "pool of 2" else (
            f"{n / med_cpu:.2f}", f"{np.median(cpu[base]) / med_cpu:.2f}" if base in cpu else "")
        table.add_row(workers, label, f"{n / med:.2f}", ratio, *cpu_cells)
    console = Console(width=200)
    console.print(table)
    console.print(f"target: (c) vs (o) >= {CLOSED_TARGET} (evaluations per second of the batched "
                  "closed-loop path against the open-loop rollout path)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=8, help="episodes per timing")
    parser.add_argument("--repeat", type=int, default=3, help="rounds over all rows (best is kept)")
    parser.add_argument("--closed-loop", action="store_true",
                        help="the closed-loop table instead (medians of the rounds)")
    args = parser.parse_args()
    n = args.episodes
    if args.closed_loop:
        closed_loop_table(n, args.repeat)
        return

    robot = le.load_robot(le.EnvConfig())
    cfg = robot.config
    rows = []  # (workers, label, closure, baseline label)
    closers = []
    ctrls = controllers()
    for workers, nthread in (("serial", 0), ("2 workers", 2)):
        run, pool = raw_physics(robot, np.zeros((cfg.n_control_steps, robot.n_act)), n, nthread)
        closers.append(pool.close)
        base = (workers, "(a) raw physics, zero command")
        rows.append((*base, run, None))
        task = le.LocomotionTask(cfg, nthread=nthread)
        closers.append(task.close)
        for name, controller in ctrls.items():
            seq, _, _ = control_sequence(le.bind_controller(controller, robot),
                                         cfg.n_control_steps, cfg.control_period)
            run_same, pool = raw_physics(robot, seq, n, nthread)
            closers.append(pool.close)
            rows.append((workers, f"(a') raw physics, {name} controls", run_same, None))

            def ours(c=controller, t=task):
                t.evaluate_batch([c] * n, list(range(n)))

            rows.append((workers, f"(b) evaluation, {name}", ours, f"(a') raw physics, {name} controls"))
    fitness = {name: le.evaluate(c, cfg)[0] for name, c in ctrls.items()}

    wall = {(w, label): np.inf for w, label, _, _ in rows}
    cpu = dict(wall)
    for _ in range(args.repeat):
        for workers, label, fn, _ in rows:
            t0, c0 = time.perf_counter(), time.process_time()
            fn()
            wall[workers, label] = min(wall[workers, label], time.perf_counter() - t0)
            cpu[workers, label] = min(cpu[workers, label], time.process_time() - c0)
    for close in closers:
        close()

    table = Table(title=f"locomotion evaluation, {n} episodes of {cfg.max_time_ms / 1000:g} s "
                        f"(dt {cfg.timestep_ms:g} ms, control {cfg.control_period_ms:g} ms), "
                        f"best of {args.repeat}")
    for col in ("workers", "row", "episodes/s", "b/a", "b/a'", "episodes/CPU-s", "b/a (CPU)",
                "b/a' (CPU)"):
        table.add_column(col, justify="left" if col in ("workers", "row") else "right")
    for workers, label, _, same in rows:
        a = (workers, "(a) raw physics, zero command")
        key = (workers, label)
        ratio = f"{wall[a] / wall[key]:.2f}"
        ratio_cpu = f"{cpu[a] / cpu[key]:.2f}"
        r2 = "" if same is None else f"{wall[workers, same] / wall[key]:.2f}"
        r2_cpu = "" if same is None else f"{cpu[workers, same] / cpu[key]:.2f}"
        shown = label
        for name, f in fitness.items():
            if label == f"(b) evaluation, {name}":
                shown = f"{label} (fitness {f:.4g})"
        table.add_row(workers, shown, f"{n / wall[key]:.2f}", ratio, r2, f"{n / cpu[key]:.2f}",
                      ratio_cpu, r2_cpu)
    console = Console(width=200)
    console.print(table)
    console.print(f"target: (b) / (a) >= {TARGET_RATIO}; (b) / (a') is our own overhead, (a') / (a) what "
                  "the gait's physics costs over standing")


if __name__ == "__main__":
    main()
