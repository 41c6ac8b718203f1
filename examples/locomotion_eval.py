"""Score controllers on the EASY4-like robot with the paper's fitness, one way and in a batch.

Evaluates the fixed sine trot and (if bagel can load it) the shipped CPG graph for 10 s,
prints the terms of the fitness, checks that the rollout path and the step path agree, and
scores a small batch on two rollout threads.

Run::

    python examples/locomotion_eval.py
"""

from __future__ import annotations

from pathlib import Path

import locomotion_env as le

CONFIG = {"MaxTime": 10000}  # 10 s episodes (1 s unscored) keep the example short


def show(name: str, fitness: float, m: le.EpisodeMetrics) -> None:
    print(f"{name}: fitness {fitness:.3f} = f_s {m.slip_percent:.2f} "
          f"+ 0.5 * (f_t1 {m.f_t1:.3f} + f_t2 {m.f_t2:.3f})")
    print(f"  walked {m.p_x:.2f} m at {m.mean_speed:.3f} m/s, heading change {m.heading:+.2f} rad, "
          f"torque {m.theta:.2f} Nm, load {m.rho:.2f} Nm, collided: {m.collided}")


def main() -> None:
    controllers = {"sine trot": le.sine_trot()}
    graph_file = Path(__file__).resolve().parent.parent / "graphs" / "easy4_cpg.yml"
    try:
        import bagel

        controllers["CPG graph"] = bagel.load_graph(str(graph_file))
    except Exception as exc:  # noqa: BLE001 - the example also runs without the graph
        print(f"(skipping the CPG graph: {exc})")

    for name, controller in controllers.items():
        fitness, metrics = le.evaluate(controller, CONFIG)
        show(name, fitness, metrics)
        step_fitness, _ = le.evaluate(controller, CONFIG, path="step")
        print(f"  step path gives the same fitness: {step_fitness == fitness}")

    task = le.LocomotionTask(CONFIG, nthread=2)
    try:
        batch = [le.sine_trot(frequency=f) for f in (0.4, 0.6, 0.8)]
        for f, result in zip((0.4, 0.6, 0.8), task.evaluate_batch(batch, [0, 1, 2]), strict=True):
            print(f"trot at {f} Hz: fitness {result.fitness:.3f}, p_x {result.metrics['p_x']:.2f} m")
    finally:
        task.close()


if __name__ == "__main__":
    main()
