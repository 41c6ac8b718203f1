"""Smoke test of benchmarks/locomotion/run_locomotion.py and the robustness helper."""

from __future__ import annotations

import csv
import importlib.util
import math
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "benchmarks" / "locomotion" / "run_locomotion.py"


def _load_script():
    spec = importlib.util.spec_from_file_location("run_locomotion", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    sys.modules["run_locomotion"] = module
    spec.loader.exec_module(module)
    return module


def test_perturbed_robot_changes_a_copy():
    import locomotion_env as le
    from locomotion_env.robustness import perturbed_robot

    robot = le.load_robot(le.EnvConfig())
    before_friction = robot.model.geom_friction.copy()
    before_mass = robot.model.body_mass.copy()
    changed = perturbed_robot(robot, friction=0.7, torso_mass_scale=1.1)
    ground = robot.model.geom_bodyid == 0
    np.testing.assert_allclose(changed.model.geom_friction[ground, 0], 0.7)
    np.testing.assert_allclose(changed.model.geom_friction[~ground], before_friction[~ground])
    assert changed.model.body_mass[robot.body_id] == pytest.approx(1.1 * before_mass[robot.body_id])
    np.testing.assert_array_equal(robot.model.geom_friction, before_friction)
    np.testing.assert_array_equal(robot.model.body_mass, before_mass)


def test_perturbation_rejects_bad_values():
    from locomotion_env import LocomotionError
    from locomotion_env.robustness import Perturbation

    with pytest.raises(LocomotionError, match="friction"):
        Perturbation("x", friction=0.0)
    with pytest.raises(LocomotionError, match="torso_mass_scale"):
        Perturbation("x", torso_mass_scale=-1.0)


@pytest.mark.slow  # about 10 s of CPU (a dozen graph compilations); 40 s on a loaded machine
def test_benchmark_script_tiny_budget(tmp_path):
    pytest.importorskip("matplotlib")
    mod = _load_script()
    out = tmp_path / "loco"
    assert mod.main(["--seeds", "1", "--budget-evals", "4", "--population", "2",
                     "--max-time-ms", "1500", "--distance-seconds", "1.5", "--noise-seeds", "1", "--workers", "1",
                     "--out", str(out)]) == 0
    for name in ("table.md", "table.csv", "learning_curves.png", "robustness.md", "best.yml",
                 "metadata.json"):
        assert (out / name).is_file(), name
    import json

    packages = json.loads((out / "metadata.json").read_text(encoding="utf-8"))["packages"]
    assert packages["mujoco"] and packages["mujoco-core"] and packages["cma"] and packages["deap"]
    with open(out / "table.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    runs = [r for r in rows if r["seed"] != "median"]
    assert sorted(r["method"] for r in runs) == ["cmaes", "sabre", "sabre_fixed"]
    for r in runs:
        assert int(r["evals"]) == 4
        with open(out / "runs" / f"{r['method']}-s0.csv", encoding="utf-8") as fh:
            trace = list(csv.DictReader(fh))
        assert len(trace) == 4
        # the table's best is the minimum over the run's evaluations
        assert float(r["fitness"]) == pytest.approx(min(float(t["fitness"]) for t in trace),
                                                    rel=1e-5)
    medians = {r["method"]: r for r in rows if r["seed"] == "median"}
    assert float(medians["cmaes"]["ratio_to_cmaes"]) == pytest.approx(1.0)
    robust = (out / "robustness.md").read_text(encoding="utf-8")
    for cond in ("nominal", "friction 0.7", "friction 0.9", "torso +10 %", "start noise"):
        assert cond in robust
    assert not math.isnan(float(runs[0]["dist_20s"]))


def _load_methods():
    path = ROOT / "benchmarks" / "locomotion" / "methods.py"
    spec = importlib.util.spec_from_file_location("loco_methods", path)
    module = importlib.util.module_from_spec(spec)
    sys.modules["loco_methods"] = module  # dataclasses look their module up
    spec.loader.exec_module(module)
    return module


class _Result:
    def __init__(self, fitness, speed, collided=False):
        self.fitness = fitness
        self.metrics = {"mean_speed": speed, "collided": collided, "failed": False}


class _Graph:
    def __init__(self, name):
        self.name = name

    def copy(self):
        return _Graph(self.name)


def test_trace_tracks_best_and_best_walker_separately():
    m = _load_methods()
    trace = m.Trace("cmaes", 0)
    # a slow best, then a walker that is worse, a colliding fast one, a better walker
    trace.add([_Graph("slow")], [_Result(10.0, 0.10)], 0.0)
    trace.add([_Graph("w1"), _Graph("crash")], [_Result(12.0, 0.30), _Result(1.0, 0.40, True)], 0.0)
    trace.add([_Graph("w2")], [_Result(11.0, 0.26)], 0.0)
    assert trace.best_fitness == 1.0 and trace.best_graph.name == "crash"
    assert trace.evals_to_walk is None  # the best-so-far never walks
    assert trace.evals_to_any_walk == 2
    assert trace.walker_fitness == 11.0 and trace.walker_graph.name == "w2"


def test_sabre_config_scales_new_structure_with_sigma():
    m = _load_methods()
    shipped = m.sabre_config(0, 100, 10, False)
    small = m.sabre_config(0, 100, 10, False, sigma=0.002)
    assert small["perturbation"]["sigma_init"] == 0.002
    assert small["perturbation"]["sigma_min"] == pytest.approx(0.0002)
    assert small["structure"]["kernel_amplitude"] == [-0.004, 0.004]
    assert small["structure"]["new_weight_std"] == pytest.approx(0.02)
    # without a sigma, SABRE's shipped settings are kept
    assert shipped["structure"]["new_weight_std"] == 1.0
    from sabre.config import config_from_dict

    config_from_dict(small)  # the scaled settings are a valid SABRE configuration


def test_perturbed_task_matches_the_robustness_episode():
    import pickle

    import bagel
    import locomotion_env as le
    from bolero_data import graphs_dir
    from locomotion_env.robustness import Perturbation, PerturbedTask, evaluate_robustness

    graph = bagel.load_graph(graphs_dir() / "easy4_cpg.yml")
    cfg = le.EnvConfig(max_time_ms=1500.0, countdown_ms=500.0)
    p = Perturbation("mixed", friction=0.7, torso_mass_scale=1.1, start_pose_noise=0.05, seeds=(3,))
    task = pickle.loads(pickle.dumps(PerturbedTask(p, cfg, nthread=1)))
    try:
        got = task.evaluate_batch([graph], [3])[0]
    finally:
        task.close()
    want = evaluate_robustness(graph, cfg, [p])[0]
    assert got.fitness == pytest.approx(want["fitness"], rel=1e-12)
    assert got.metrics["mean_speed"] == pytest.approx(want["mean_speed"], rel=1e-12)
    nominal = le.LocomotionTask(cfg, nthread=1)
    try:
        assert nominal.evaluate_batch([graph], [3])[0].fitness != got.fitness
    finally:
        nominal.close()
