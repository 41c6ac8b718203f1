"""Evaluation: determinism, rollout path = step path, collision abort, failures, batches, seeds."""

from __future__ import annotations

import pickle

import mujoco
import numpy as np
import pytest
from loco_helpers import GRAPHS, constant

import bagel
import locomotion_env as le
from bolero_core.evaluation import InProcessEvaluator
from locomotion_env.fitness import COLLISION_FITNESS, FAILURE_FITNESS

FIVE_S = {"MaxTime": 5000}


def test_same_controller_twice_is_bit_identical():
    a = le.evaluate(le.sine_trot(), FIVE_S)
    b = le.evaluate(le.sine_trot(), FIVE_S)
    assert a[0] == b[0] and a[1] == b[1]


def test_rollout_path_equals_step_path():
    fr, mr = le.evaluate(le.sine_trot(), FIVE_S, path="rollout")
    fs, ms = le.evaluate(le.sine_trot(), FIVE_S, path="step")
    trot = le.sine_trot().fn
    fc, mc = le.evaluate(lambda t, obs: {k: v[0] for k, v in trot(np.array([t])).items()}, FIVE_S)
    assert fr == fs == fc
    assert mr == ms == mc
    assert mr.p_x > 0.2 and not mr.collided  # it does walk


def test_batch_with_threads_equals_single_evaluations():
    controllers = [le.sine_trot(), le.sine_trot(frequency=0.5), le.sine_trot(hip_amplitude=0.2)]
    task = le.LocomotionTask(FIVE_S, nthread=2)
    try:
        batch = task.evaluate_batch(controllers, [0, 1, 2])
    finally:
        task.close()
    for controller, result in zip(controllers, batch, strict=True):
        fitness, metrics = le.evaluate(controller, FIVE_S)
        assert result.fitness == fitness and result.metrics == metrics.as_dict()


def test_cpg_graph_rollout_equals_step():
    graph = bagel.load_graph(str(GRAPHS / "easy4_cpg.yml"))
    cfg = {"MaxTime": 2000}
    assert le.bind_controller(graph, le.load_robot(le.EnvConfig.from_mapping(cfg))).open_loop
    fr, mr = le.evaluate(graph, cfg, path="rollout")
    fs, ms = le.evaluate(graph, cfg, path="step")
    assert fr == fs and mr == ms


def _first_non_foot_ground_contact(robot, controls) -> tuple[int, set[str]]:
    """Independent check with plain mj_step: first step with a non-foot robot geom on the floor."""
    m = robot.model
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, robot.init_state, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    feet = {m.geom(f).id for f in robot.feet}
    floor = m.geom("ground/floor").id
    nsub = robot.config.n_substeps
    for k in range(robot.config.n_steps):
        d.ctrl[:] = controls[k // nsub]
        mujoco.mj_step(m, d)  # d.contact: contacts found at the start of step k
        hits = {m.geom(g).name for c in d.contact[: d.ncon]
                for g in (int(c.geom1), int(c.geom2))
                if {int(c.geom1), int(c.geom2)} & {floor} and not {int(c.geom1), int(c.geom2)} & feet}
        hits.discard("ground/floor")
        if hits:
            return k, hits
    return -1, set()


def test_torso_hitting_the_ground_aborts_at_the_right_time(robot):
    dive = constant(robot, hip_pitch=-1.5)  # legs swing back, the torso falls on its nose
    for path in ("rollout", "step"):
        fitness, m = le.evaluate(dive, robot.config, path=path)
        assert m.collided
        k, geoms = _first_non_foot_ground_contact(robot, np.tile(dive.fn(np.zeros(1))[0], (300, 1)))
        assert k > 0 and "torso_front" in geoms
        assert m.collision_time_ms == pytest.approx(k * 2.0)
        assert fitness == COLLISION_FITNESS - m.collision_time_ms
        assert m.duration_s == pytest.approx(k * 0.002)


def test_nan_action_fails_with_the_failure_fitness():
    def nan_after_1s(t):
        return np.where(t[:, None] >= 1.0, np.nan, 0.0) * np.ones((1, 16))

    results = [le.evaluate(le.OpenLoop(nan_after_1s), FIVE_S, path=p) for p in ("rollout", "step")]
    for fitness, m in results:
        assert fitness == FAILURE_FITNESS and m.failed and m.failures == 1
        assert "non-finite" in m.failure and m.duration_s == pytest.approx(1.0)
    assert results[0][1] == results[1][1]


def test_controller_exception_does_not_escape():
    def broken(t, obs):
        if t >= 0.5:
            raise RuntimeError("boom")
        return np.zeros(16)

    fitness, m = le.evaluate(broken, FIVE_S)
    assert fitness == FAILURE_FITNESS and "boom" in m.failure
    assert m.duration_s == pytest.approx(0.5)


DIVERGING = """
<mujoco>
  <option timestep="0.002"/>
  <worldbody>
    <geom name="floor" type="plane" size="0 0 0.1"/>
    <body name="base" pos="0 0 0.3">
      <freejoint/>
      <geom type="box" size="0.1 0.1 0.02" mass="1"/>
      <body name="leg" pos="0 0 -0.05">
        <joint name="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0 0 0 0 0 -0.2" size="0.01" mass="0.01"/>
        <geom name="toe" type="sphere" pos="0 0 -0.22" size="0.02" mass="0.01"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor name="hinge" joint="hinge" gear="1e30"/></actuator>
</mujoco>
"""


def test_diverging_simulation_fails_on_both_paths(tmp_path):
    path = tmp_path / "diverge.xml"
    path.write_text(DIVERGING)
    cfg = {"RobotScene": str(path), "GroundScene": None, "FeetNodeNames": ["toe"],
           "EvaluationNodeName": "base", "MaxTime": 2000}
    kick = le.OpenLoop(lambda t: np.where(t[:, None] >= 0.2, 1e10, 0.0))
    out = [le.evaluate(kick, cfg, path=p) for p in ("rollout", "step")]
    for fitness, m in out:
        assert fitness == FAILURE_FITNESS and m.failed and "diverged" in m.failure
        assert m.duration_s < 0.3
    assert out[0][1] == out[1][1]


def test_task_reports_failures_and_never_raises():
    task = le.LocomotionTask({"MaxTime": 1500}, nthread=0)
    bad_nan = le.OpenLoop(lambda t: np.full((len(t), 16), np.nan))
    results = task.evaluate_batch([le.sine_trot(), bad_nan, "no_such_graph.yml",
                                   lambda t, o: 1 / 0], [0, 1, 2, 3])
    assert [r.failed for r in results] == [False, True, True, True]
    assert sum(r.metrics["failures"] for r in results) == 3
    assert all(r.fitness == FAILURE_FITNESS for r in results[1:])
    assert "ZeroDivisionError" in results[3].error


def test_task_is_picklable_and_works_with_the_evaluator():
    task = le.LocomotionTask({"MaxTime": 1500}, nthread=0)
    task(le.sine_trot(), 0)  # loads the model
    clone = pickle.loads(pickle.dumps(task))
    assert clone._robot is None  # the model is not pickled
    with InProcessEvaluator(clone) as ev:
        out = ev.map([le.sine_trot()], [0])
    assert out[0].fitness == le.evaluate(le.sine_trot(), {"MaxTime": 1500})[0]


def test_seed_matters_only_with_start_pose_noise():
    plain = [le.evaluate(le.sine_trot(), {"MaxTime": 1500}, seed=s)[0] for s in (1, 2)]
    assert plain[0] == plain[1]
    noisy = {"MaxTime": 1500, "StartPoseNoise": 0.05}
    a, b, c = (le.evaluate(le.sine_trot(), noisy, seed=s)[0] for s in (1, 1, 2))
    assert a == b and a != c


class SineGraph:
    """A duck-typed batched BAGEL graph: per individual, knees = amplitude * sin(2 pi time)."""

    input_names = ["time"]
    output_names = ["fl_knee", "fr_knee"]

    def compile(self, batch=None):
        return SineEvaluator(batch)


class SineEvaluator:
    def __init__(self, batch):
        self.batch = batch
        self.amplitude = np.full(batch or 1, 0.3)

    def set_parameters(self, values):
        self.amplitude = np.asarray(values, dtype=float)[:, 0]

    def reset(self):
        pass

    def step(self, x):
        x = np.asarray(x, dtype=float)
        t = x[..., 0]
        y = (self.amplitude * np.sin(2 * np.pi * t))[..., None] * np.ones(2)
        return y if self.batch else y.reshape(2)

    def run(self, inputs):
        return np.stack([self.step(x) for x in inputs])


def test_population_of_graphs_matches_single_evaluations():
    task = le.LocomotionTask({"MaxTime": 1500}, nthread=2)
    amps = np.array([[0.1], [0.4], [0.2]])
    try:
        batch = task.evaluate_parameters(SineGraph(), amps, [0, 1, 2])
    finally:
        task.close()
    for amp, result in zip(amps[:, 0], batch, strict=True):
        single = le.OpenLoop(lambda t, a=amp: {"fl_knee": a * np.sin(2 * np.pi * t),
                                               "fr_knee": a * np.sin(2 * np.pi * t)})
        assert result.fitness == le.evaluate(single, {"MaxTime": 1500})[0]


class KneeReflex:
    """A closed-loop bolero Behavior: bends the knees in proportion to the torso pitch."""

    def init(self, n_inputs, n_outputs):
        self.n_outputs = n_outputs
        self.obs = np.zeros(n_inputs)

    def set_meta_parameters(self, keys, meta_parameters):
        pass

    def set_inputs(self, inputs):
        self.obs[:] = inputs

    def step(self):
        pass

    def get_outputs(self, outputs):
        outputs[:] = 0.0
        outputs[3::4] = 0.2 + 2.0 * self.obs[34]  # knees; obs[34] is the pitch


def test_behaviors_are_closed_loop_and_match_a_callable():
    from bolero_core.representation import ConstantBehavior

    fitness, m = le.evaluate(ConstantBehavior(), {"MaxTime": 1500})
    assert fitness == le.evaluate(lambda t, o: np.zeros(16), {"MaxTime": 1500})[0]
    reflex = KneeReflex()
    robot = le.load_robot(le.EnvConfig.from_mapping({"MaxTime": 1500}))
    assert robot.observation_names[34] == "pitch"
    assert not le.bind_controller(reflex, robot).open_loop

    def same(t, obs):
        out = np.zeros(16)
        out[3::4] = 0.2 + 2.0 * obs[34]
        return out

    assert le.evaluate(reflex, {"MaxTime": 1500})[0] == le.evaluate(same, {"MaxTime": 1500})[0]
