"""Locomotion evaluation throughput: episodes per second of our evaluation against raw physics.

Rows, all 30 s episodes of the EASY4-like robot, measured in this one run:

- (a) raw physics: ``mujoco.rollout`` of the environment's model under a zero command
  (standing), no controller, no metrics; the baseline;
- (a') raw physics under the controller's own precomputed control sequence (same
  physics work as (b), so b / a' isolates our overhead from what the gait costs);
- (b) our evaluation: :class:`locomotion_env.LocomotionTask` ``.evaluate_batch`` of the
  controller (controls computed chunk by chunk, chunked rollouts with early abort,
  signals and metrics), for the default CPG graph ``graphs/easy4_cpg.yml`` (if bagel can
  load it) and the fixed sine trot.

"serial" runs everything on the calling thread (``nthread=0``); "2 workers" uses two
rollout threads (and, for (b), computes the next chunk's controls while they run). A
time is the best of ``--repeat`` runs of ``--episodes`` episodes.

Run::

    python benchmarks/bench_env.py [--episodes 8] [--repeat 2]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
from mujoco import rollout
from rich.console import Console
from rich.table import Table

import locomotion_env as le

TARGET_RATIO = 0.9
GRAPH = Path(__file__).resolve().parents[1] / "graphs" / "easy4_cpg.yml"


def best_of(repeat: int, fn) -> float:
    """Smallest wall time (s) of ``repeat`` calls of ``fn``."""
    best = float("inf")
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def raw_physics(robot: le.RobotModel, controls: np.ndarray, n: int, nthread: int):
    """A closure rolling out ``n`` episodes of ``controls`` (n_ctrl, n_act) with plain rollout."""
    import mujoco

    nsub = robot.config.n_substeps
    u = np.ascontiguousarray(np.repeat(controls, nsub, axis=0)[None])  # shared by all episodes
    states = np.tile(robot.init_state, (n, 1))
    pool = rollout.Rollout(nthread=nthread)
    datas = [mujoco.MjData(robot.model) for _ in range(max(1, nthread))]

    def run():
        pool.rollout(robot.model, datas, states, u)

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
    parser.add_argument("--repeat", type=int, default=2, help="timings per row (best is kept)")
    args = parser.parse_args()
    n, repeat = args.episodes, args.repeat

    robot = le.load_robot(le.EnvConfig())
    cfg = robot.config
    rows = []
    for workers, nthread in (("serial", 0), ("2 workers", 2)):
        zero = np.zeros((cfg.n_control_steps, robot.n_act))
        run, pool = raw_physics(robot, zero, n, nthread)
        run()  # warm-up
        base = best_of(repeat, run)
        pool.close()
        rows.append((workers, "(a) raw physics, zero command", n / base, 1.0, None))
        task = le.LocomotionTask(cfg, nthread=nthread)
        for name, controller in controllers().items():
            sequence, _, _ = le.bind_controller(controller, robot).sequence(cfg.n_control_steps,
                                                                            cfg.control_period)
            run_same, pool = raw_physics(robot, sequence, n, nthread)
            same = best_of(repeat, run_same)
            pool.close()
            results = task.evaluate_batch([controller] * n, list(range(n)))
            ours = best_of(repeat, lambda c=controller, t=task: t.evaluate_batch([c] * n, list(range(n))))
            fitness = results[0].fitness
            rows.append((workers, f"(a') raw physics, {name} controls", n / same, base / same, None))
            rows.append((workers, f"(b) evaluation, {name} (fitness {fitness:.4g})", n / ours,
                         base / ours, same / ours))
        task.close()

    table = Table(title=f"locomotion evaluation, {n} episodes of {cfg.max_time_ms / 1000:g} s "
                        f"(dt {cfg.timestep_ms:g} ms, control {cfg.control_period_ms:g} ms)")
    for col in ("workers", "row", "episodes/s", "ratio to (a)", "ratio to (a')"):
        table.add_column(col, justify="left" if col in ("workers", "row") else "right")
    for workers, row, eps, ratio, ratio2 in rows:
        table.add_row(workers, row, f"{eps:.2f}", f"{ratio:.2f}",
                      "" if ratio2 is None else f"{ratio2:.2f}")
    Console().print(table)
    Console().print(f"target: (b) / (a) >= {TARGET_RATIO}")


if __name__ == "__main__":
    main()
