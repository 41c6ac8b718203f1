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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=8, help="episodes per timing")
    parser.add_argument("--repeat", type=int, default=3, help="rounds over all rows (best is kept)")
    args = parser.parse_args()
    n = args.episodes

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
