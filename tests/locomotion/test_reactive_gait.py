"""The shipped reactive gait, graphs/easy4_reactive.yml, walks straight and takes pushes.

Issue 17, item 4: over 30 s on flat ground at 0.25 m/s or faster, the closed-loop gait keeps
its heading change within 0.1 rad and its lateral deviation within 0.3 m, from noisy starts
whose seeds were never used to choose its gains (its header names the selection seeds); and
it survives lateral pushes that topple the open-loop gait it was built from.
"""

from __future__ import annotations

import numpy as np

import locomotion_env as le
from bolero_data import graphs_dir
from locomotion_env.binding import load_graph
from locomotion_env.evaluation import LocomotionTask
from locomotion_env.robustness import push_survivors

REACTIVE = graphs_dir() / "easy4_reactive.yml"
OPEN_LOOP = graphs_dir() / "easy4_evolved.yml"
HELD_OUT = (300, 301, 302)  # start-pose noise seeds; selection used 0-2, 10-13, 100-105
WALKING_SPEED = 0.25        # m/s
MAX_HEADING = 0.1           # rad
MAX_LATERAL = 0.3           # m
PUSH = 2.0                  # N s: 5 pushes in 30 s; the header states both gaits' figures


def test_reactive_gait_is_closed_loop() -> None:
    graph = load_graph(REACTIVE)
    inputs = {n.name for n in graph.nodes if n.type == "INPUT"}
    assert inputs == {"yaw", "roll"}


def test_reactive_gait_walks_straight_from_noisy_starts() -> None:
    task = LocomotionTask(le.EnvConfig().replace(StartPoseNoise=0.05))
    try:
        results = task.evaluate_batch([load_graph(REACTIVE)] * len(HELD_OUT), list(HELD_OUT))
    finally:
        task.close()
    for seed, r in zip(HELD_OUT, results, strict=True):
        m = r.metrics
        assert not r.failed and not m["collided"], seed
        assert m["mean_speed"] >= WALKING_SPEED, (seed, m["mean_speed"])
        assert abs(m["heading"]) <= MAX_HEADING, (seed, m["heading"])
        assert abs(m["lateral_deviation"]) <= MAX_LATERAL, (seed, m["lateral_deviation"])
        assert np.isfinite(r.fitness)


def test_reactive_gait_survives_pushes_that_topple_the_open_loop_gait() -> None:
    # 20 episodes of 30 s in two batches: about 5 s, so it runs by default
    seeds = range(10)
    cfg = le.EnvConfig()
    reactive = push_survivors(str(REACTIVE), cfg, PUSH, seeds)
    open_loop = push_survivors(str(OPEN_LOOP), cfg, PUSH, seeds)
    assert reactive >= 9 > open_loop, (reactive, open_loop)
