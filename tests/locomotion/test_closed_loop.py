"""Batched closed-loop evaluation: bit for bit the step path, for every individual of a batch."""

from __future__ import annotations

from dataclasses import fields

import numpy as np
import pytest
from loco_helpers import GRAPHS

import bagel
import locomotion_env as le
from bagel.codegen_c import c_compiler
from locomotion_env import closed_loop
from locomotion_env.closed_loop import (
    ClosedLoopRunner,
    _Observations,
    _SplitGraph,
    _WholeGraph,
    population_controller,
)
from locomotion_env.evaluation import _step_episode
from locomotion_env.signals import Signals
from locomotion_env.simulation import _observer

THREE_S = {"MaxTime": 3000}

#: (observation, CPG output fed, weight): every kind of observation the runner reads
SENSORS = [("yaw_rate", "fl_hip_yaw", 0.3), ("roll", "fl_hip_roll", 0.2), ("pitch", "rr_hip_pitch", 0.1),
           ("yaw", "fr_hip_yaw", -0.2), ("fl_contact", "rl_hip_roll", 0.05),
           ("fl_knee_vel", "rr_hip_yaw", 0.02), ("rl_knee_pos", "rr_hip_roll", 0.1),
           ("roll_rate", "fr_hip_roll", 0.05), ("time", "rl_hip_yaw", 0.001)]
ROLL_GAIN = "roll.out1->fl_hip_roll.in1.weight"
INVERSE_BIAS = "inv_contact.in1.bias"


def closed_loop_cpg() -> bagel.Graph:
    """The default CPG with sensor feedback added to its outputs, and 1 / (b + fr_contact)
    into the rear-left knee (b = 0 makes the target infinite when the foot lifts)."""
    g = bagel.load_graph(str(GRAPHS / "easy4_cpg.yml"))
    for obs, out, w in SENSORS:
        node = g.add_node("INPUT", obs)
        g.add_edge(node.id, 0, g.node_by_name(out).id, 0, weight=w)
    contact = g.add_node("INPUT", "fr_contact")
    inverse = g.add_node("DIVIDE", "inv_contact")
    inverse.inputs[0].bias = 1.0
    g.add_edge(contact.id, 0, inverse.id, 0, weight=1.0)
    g.add_edge(inverse.id, 0, g.node_by_name("rl_knee").id, 0, weight=0.01)
    bagel.validate(g)
    return g


def with_values(graph: bagel.Graph, **values: float) -> bagel.Graph:
    """A copy with some parameters set (``ParameterView`` names, passed as a dict)."""
    g = graph.copy()
    view = bagel.ParameterView(g)
    x = view.get()
    for name, v in values.items():
        x[view.index(name)] = v
    view.set(x)
    return g


@pytest.fixture(scope="module")
def robot():
    return le.load_robot(le.EnvConfig.from_mapping(THREE_S))


@pytest.fixture(scope="module")
def population():
    """Walkers with different gains, one that collides at 1.6 s and one whose target turns
    infinite at 0.48 s (both end early; the others run the whole episode)."""
    g = closed_loop_cpg()
    return [with_values(g, **{ROLL_GAIN: 0.2}), with_values(g, **{ROLL_GAIN: 20.0}),
            with_values(g, **{ROLL_GAIN: 5.0, "yaw_rate.out1->fl_hip_yaw.in1.weight": -1.0}),
            with_values(g, **{INVERSE_BIAS: 0.0}), with_values(g, **{ROLL_GAIN: 1.0})]


@pytest.fixture(scope="module")
def reference(robot, population):
    return [_step_episode(le.bind_controller(g, robot), robot, seed) for seed, g in enumerate(population)]


def _assert_same_outcome(a, b) -> None:
    for f in fields(Signals):
        x, y = getattr(a.signals, f.name), getattr(b.signals, f.name)
        assert x.shape == y.shape, f.name
        assert x.tobytes() == y.tobytes(), f.name  # bit for bit (NaN and -0.0 included)
    assert a.collision_step == b.collision_step
    assert a.failure == b.failure


def test_population_has_early_ends(reference):
    # the batch below must cover a collision and an invalid action, not only walkers
    assert reference[1].collision_step is not None and reference[1].collision_step < 1000
    assert reference[3].failure.startswith("invalid action (non-finite) at t = 0.")
    assert [o.collision_step is None and not o.failure for o in reference] == [True, False, True, False,
                                                                               True]


@pytest.mark.parametrize("nthread", [0, 2])
def test_batched_closed_loop_is_bit_identical_to_stepping(robot, population, reference, nthread):
    ev = bagel.GraphEvaluator.stack(population)
    bound = le.bind_controller(population[0], robot)
    starts = np.stack([robot.start_state(seed) for seed in range(len(population))])
    runner = ClosedLoopRunner(robot, nthread=nthread)
    try:
        outcomes = runner.run(ev, bound.in_idx, bound.out_idx, starts)
        again = runner.run(ev, bound.in_idx, bound.out_idx, starts[::-1].copy())  # reset, reordered
    finally:
        runner.close()
    for a, b in zip(reference, outcomes, strict=True):
        _assert_same_outcome(a, b)
    assert len(outcomes[0].signals) == robot.config.n_steps
    # starts reversed: the same graphs on other seeds are other episodes only with noise
    assert robot.config.start_pose_noise == 0.0
    for a, b in zip(outcomes, again, strict=True):
        _assert_same_outcome(a, b)


@pytest.mark.parametrize(("nthread", "backend"), [(0, "c"), (2, "c"), (0, "compiled")])
def test_split_population_is_bit_identical_to_stepping(monkeypatch, robot, population, reference,
                                                       nthread, backend):
    """The CPG ahead (``run``), the sensor paths stepped (C or numpy): the step path's numbers."""
    monkeypatch.setattr(closed_loop, "STEP_BACKEND", backend)
    bound = le.bind_controller(population[0], robot)
    rows = np.stack([bagel.parameter_table(g) for g in population])
    controller = population_controller(robot, bound, rows=rows)
    assert isinstance(controller, _SplitGraph)
    assert controller.step_ev.backend == (backend if c_compiler() else "compiled")
    assert len(controller.step_ev.graph.nodes) < len(population[0].nodes)
    starts = np.stack([robot.start_state(seed) for seed in range(len(population))])
    runner = ClosedLoopRunner(robot, nthread=nthread)
    try:
        outcomes = runner.run_controller(controller, starts)
        again = runner.run_controller(controller, starts)  # reset between episodes
    finally:
        runner.close()
    for a, b, c in zip(reference, outcomes, again, strict=True):
        _assert_same_outcome(a, b)
        _assert_same_outcome(a, c)


def test_sensor_into_the_phase_steps_the_whole_graph(robot):
    """Foot contact into the phase generator: (nearly) everything depends on a sensor, so
    the whole graph is stepped, with the step path's numbers."""
    g = bagel.load_graph(str(GRAPHS / "easy4_cpg.yml"))
    contact = g.add_node("INPUT", "fl_contact")
    g.add_edge(contact.id, 0, g.node_by_name("phase").id, 0, weight=0.2)
    graphs = [g, with_values(g, **{"fl_contact.out1->phase.frequency.weight": -0.3})]
    bound = le.bind_controller(g, robot)
    controller = population_controller(robot, bound, rows=np.stack(
        [bagel.parameter_table(h) for h in graphs]))
    assert isinstance(controller, _WholeGraph)
    runner = ClosedLoopRunner(robot, nthread=0)
    try:
        outcomes = runner.run_controller(controller, np.stack([robot.start_state(0)] * 2))
    finally:
        runner.close()
    for h, b in zip(graphs, outcomes, strict=True):
        _assert_same_outcome(_step_episode(le.bind_controller(h, robot), robot, 0), b)


def test_observations_are_the_step_paths(robot):
    rng = np.random.default_rng(3)
    names = robot.observation_names
    obs = _Observations(robot, np.arange(len(names)))
    states = np.tile(robot.init_state, (7, 1)) + rng.normal(0.0, 0.3, (7, robot.n_state))
    q = 1 + robot.root_qpos_adr + 3
    states[:, q:q + 4] /= np.linalg.norm(states[:, q:q + 4], axis=1, keepdims=True)
    states[0, q:q + 4] = [0.5, 0.5, 0.5, 0.5]  # pitch argument exactly 0 / clipped cases
    sens = rng.normal(0.0, 1.0, (7, robot.model.nsensordata))
    sens[:, robot.layout.foot_contact] = rng.integers(0, 3, (7, len(robot.layout.foot_contact)))
    x = np.zeros((7, len(names)))
    obs.fill(12, states, sens, x)
    observe = _observer(robot)
    for i in range(7):
        ref = observe(states[i], sens[i], np.zeros(len(names)))
        ref[0] = 12 * robot.config.control_period
        assert x[i].tobytes() == ref.tobytes()


def test_task_batches_by_structure_and_matches_stepping(monkeypatch, population, reference):
    """A mixed batch: two closed-loop structures, an open-loop graph and a callable."""
    other = closed_loop_cpg()
    extra = other.add_node("INPUT", "pitch_rate")
    other.add_edge(extra.id, 0, other.node_by_name("fl_knee").id, 0, weight=0.05)
    other_b = with_values(other, **{ROLL_GAIN: 3.0})
    cpg = bagel.load_graph(str(GRAPHS / "easy4_cpg.yml"))

    def reactive(t, obs):
        return np.full(16, 0.1 * obs[36])

    candidates = [population[0], other, cpg, population[1], reactive, other_b, population[3]]
    seeds = [0, 5, 6, 1, 4, 2, 3]
    batches = []
    real_run = ClosedLoopRunner.run_controller

    def counting_run(self, controller, *args):
        batches.append(controller.n)
        assert isinstance(controller, _SplitGraph)
        return real_run(self, controller, *args)

    monkeypatch.setattr(ClosedLoopRunner, "run_controller", counting_run)
    task = le.LocomotionTask(THREE_S, nthread=2)
    try:
        results = task.evaluate_batch(candidates, seeds)
        serial = task.evaluate_batch(candidates, seeds, serial=True)
    finally:
        task.close()
    assert sorted(batches) == [2, 2, 3, 3]  # both structures batched, on both paths
    for cand, seed, r, s in zip(candidates, seeds, results, serial, strict=True):
        f, m = le.evaluate(cand, THREE_S, seed, path="step")
        assert r.fitness == s.fitness == f
        np.testing.assert_equal(r.metrics, m.as_dict())
        np.testing.assert_equal(s.metrics, m.as_dict())
    assert results[3].metrics["collided"] and results[6].failed


def test_evaluate_parameters_closed_loop(population):
    view = bagel.ParameterView(population[0])
    params = np.stack([bagel.ParameterView(g).get() for g in population])
    assert view.names == bagel.ParameterView(population[1]).names
    task = le.LocomotionTask(THREE_S, nthread=0)
    try:
        rows = task.evaluate_parameters(population[0], params, [0, 1, 2, 3, 4])
        each = task.evaluate_batch(population, [0, 1, 2, 3, 4])
    finally:
        task.close()
    assert [r.fitness for r in rows] == [r.fitness for r in each]
    np.testing.assert_equal([r.metrics for r in rows], [r.metrics for r in each])
    assert [r.error for r in rows] == [r.error for r in each]


def test_a_graph_step_that_raises_is_stepped_one_by_one(monkeypatch, population, reference):
    """A fault of the batched step cannot be attributed: each individual is stepped alone."""

    def raising(self, *args):
        raise closed_loop.GraphFault("ValueError: boom")

    monkeypatch.setattr(ClosedLoopRunner, "run_controller", raising)
    task = le.LocomotionTask(THREE_S, nthread=0)
    try:
        results = task.evaluate_batch(population[:3], [0, 1, 2])
        rows = task.evaluate_parameters(population[0], np.stack(
            [bagel.ParameterView(g).get() for g in population[:3]]), [0, 1, 2])
    finally:
        task.close()
    for ref, r, p in zip(reference[:3], results, rows, strict=True):
        m = ref.metrics(task.robot)
        assert r.fitness == p.fitness == m.fitness
        assert not r.failed


def test_pool_workers_batch_their_chunks_with_the_same_numbers(population, reference):
    """Through bolero_core's process pool (chunks of 2 per worker): the step path's numbers."""
    from bolero_core.parallel.pool import ProcessPoolEvaluator

    with ProcessPoolEvaluator(le.LocomotionTask(THREE_S), n_workers=2, chunk_size=2) as ev:
        results = ev.map(population[:4], [0, 1, 2, 3])
    robot = le.load_robot(le.EnvConfig.from_mapping(THREE_S))
    for ref, r in zip(reference[:4], results, strict=True):
        m = ref.metrics(robot)
        assert r.fitness == m.fitness
        np.testing.assert_equal(r.metrics, m.as_dict())


def test_a_single_split_graph_takes_the_batched_path(monkeypatch, population, reference):
    sizes = []
    real_run = ClosedLoopRunner.run_controller

    def counting_run(self, controller, *args):
        sizes.append(controller.n)
        return real_run(self, controller, *args)

    monkeypatch.setattr(ClosedLoopRunner, "run_controller", counting_run)
    task = le.LocomotionTask(THREE_S, nthread=0)
    try:
        result = task.evaluate_batch([population[1]], [1])[0]
    finally:
        task.close()
    assert sizes == [1]
    m = reference[1].metrics(task.robot)
    assert result.fitness == m.fitness and result.metrics["collided"]


def test_packed_graphs_join_the_batch_as_parameter_rows(monkeypatch, population, reference):
    """Packed closed-loop candidates (as bolero evolve sends them) are batched from their
    numbers without rebuilding the graphs; one alone in a structure that does not split is
    rebuilt and stepped. Every result is the step path's."""
    from bolero_core.parallel.packing import GraphPacker, PackedGraph

    g = bagel.load_graph(str(GRAPHS / "easy4_cpg.yml"))
    contact = g.add_node("INPUT", "fl_contact")
    g.add_edge(contact.id, 0, g.node_by_name("phase").id, 0, weight=0.2)  # no split
    packer = GraphPacker()
    candidates = [packer(h) for h in population[:4]] + [packer(g)]
    assert all(isinstance(c, PackedGraph) for c in candidates)
    rebuilt = []
    real_graph = PackedGraph.graph

    def counting_graph(self):
        rebuilt.append(self.digest)
        return real_graph(self)

    sizes = []
    real_run = ClosedLoopRunner.run_controller

    def counting_run(self, controller, *args):
        sizes.append(controller.n)
        return real_run(self, controller, *args)

    monkeypatch.setattr(PackedGraph, "graph", counting_graph)
    monkeypatch.setattr(ClosedLoopRunner, "run_controller", counting_run)
    task = le.LocomotionTask(THREE_S, nthread=0)
    try:
        results = task.evaluate_batch(candidates, [0, 1, 2, 3, 4])
    finally:
        task.close()
    assert sizes == [4]  # the four of one structure in one batch
    assert rebuilt == [candidates[4].digest]  # only the one stepped alone
    for ref, r in zip(reference[:4], results[:4], strict=True):
        m = ref.metrics(task.robot)
        assert r.fitness == m.fitness
        np.testing.assert_equal(r.metrics, m.as_dict())
    f, m = le.evaluate(g, THREE_S, 4, path="step")
    assert results[4].fitness == f
    np.testing.assert_equal(results[4].metrics, m.as_dict())


def test_closed_loop_batches_go_one_chunk_per_worker(population):
    """The task asks a parallel back-end for one chunk per worker when a batch holds
    closed-loop graphs (each chunk is one batched evaluation), and for nothing otherwise."""
    from bolero_core.parallel.common import LazyBatch
    from bolero_core.parallel.packing import GraphPacker

    task = le.LocomotionTask(THREE_S, nthread=0)
    cpg = bagel.load_graph(str(GRAPHS / "easy4_cpg.yml"))
    assert task.chunk_sizes([cpg] * 6, 2) is None
    assert task.chunk_sizes([], 2) is None
    assert task.chunk_sizes(population, 2) == [3, 2]
    assert task.chunk_sizes([cpg, cpg, population[0]], 2) == [2, 1]
    packer = GraphPacker()
    assert task.chunk_sizes([packer(g) for g in population[:4]], 2) == [2, 2]
    lazy = LazyBatch(population[:4], packer)
    assert task.chunk_sizes(lazy, 2) == [2, 2] and lazy.peek(1) is None  # only the first made
