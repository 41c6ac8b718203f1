"""The objectives of the ``Fitness`` key: values on hand-made metrics, the paper's unchanged,
the wiring through every evaluation path, and configuration errors."""

from __future__ import annotations

import json
import math

import pytest
from loco_helpers import GRAPHS

import bagel
import locomotion_env as le
from locomotion_env.errors import EnvConfigError
from locomotion_env.fitness import COLLISION_FITNESS, FAILURE_FITNESS, EpisodeMetrics
from locomotion_env.noisy_evaluation import MultiEpisodeTask
from locomotion_env.objectives import OBJECTIVES, Objective


def _metrics(**changes) -> EpisodeMetrics:
    """A walking episode of 30 s with round numbers (1 s countdown)."""
    values = dict(p_x=6.0, theta=1.0, rho=0.5, sigma_theta=0.1, sigma_rho=0.05, sigma_alpha=0.02,
                  sigma_beta=0.03, sigma_vx=0.1, sigma_pz=0.01, slip_percent=12.0,
                  mean_speed=0.2, duration_s=30.0, heading=-0.2, lateral_deviation=0.5)
    values.update(changes)
    return EpisodeMetrics(**values)


T2 = 0.1 + 0.05 + 0.02 + 0.03 + 0.1 + 0.01  # f_t2 of _metrics()


def test_paper_objective_is_equation_1():
    m = _metrics()
    expected = 12.0 + 0.5 * (1.5 / 3.1 + T2)  # p_x = 6 m is past the 3 m cap
    assert Objective("paper").fitness(m) == pytest.approx(expected, rel=1e-12)
    assert Objective("paper").fitness(m) == m.fitness == le.paper_fitness(m)
    assert Objective("paper").terms(m) == {}


def test_walk_objective_by_hand():
    walk = Objective("walk", scored_s=29.0)
    assert walk.distance_cap == pytest.approx(8.7)
    m = _metrics()  # 6 m: under the scaled cap, 0.2 of the 0.3 m/s target
    f_t1 = 1.5 / (6.0 + 0.1)
    f_speed = 100.0 * (1.0 - 0.2 / 0.3)
    f_heading = 10.0 * 0.2  # 10 per rad of heading change
    assert walk.fitness(m) == pytest.approx(12.0 + 0.5 * (f_t1 + T2) + f_speed + f_heading,
                                            rel=1e-12)
    terms = walk.terms(m)
    assert terms["f_t1_walk"] == pytest.approx(f_t1)
    assert terms["f_speed"] == pytest.approx(f_speed)
    assert terms["f_heading"] == pytest.approx(f_heading)
    assert terms["paper_fitness"] == le.paper_fitness(m)
    fast = _metrics(p_x=12.0, mean_speed=0.4, heading=0.0)  # past the cap and the target, straight
    assert walk.fitness(fast) == pytest.approx(12.0 + 0.5 * (1.5 / 8.8 + T2), rel=1e-12)
    assert walk.terms(fast)["f_speed"] == 0.0
    # a short episode has a shorter cap
    assert Objective("walk", scored_s=9.0).distance_cap == pytest.approx(2.7)


def test_walk_ranks_a_low_slip_shuffle_below_a_slipping_walk():
    """The paper's trap: a near-standing gait with little slip scores as well as a walk."""
    shuffle = _metrics(p_x=0.27, mean_speed=0.009, slip_percent=14.0)
    slow = _metrics(p_x=3.0, mean_speed=0.1, slip_percent=30.0)
    walk = _metrics(p_x=8.7, mean_speed=0.3, slip_percent=17.0)
    paper = Objective("paper")
    assert paper.fitness(shuffle) < paper.fitness(walk)  # the trap, as measured
    obj = Objective("walk")
    assert obj.fitness(walk) < obj.fitness(slow) < obj.fitness(shuffle)
    assert obj.fitness(shuffle) - obj.fitness(walk) > 50
    standing = _metrics(p_x=0.0, mean_speed=0.0, slip_percent=100.0)
    assert obj.fitness(standing) > obj.fitness(shuffle)
    assert obj.terms(_metrics(mean_speed=math.nan))["f_speed"] == 100.0
    # of two gaits at the target speed, the one that turns costs more
    turning = _metrics(p_x=8.7, mean_speed=0.3, slip_percent=17.0, heading=0.7)
    assert obj.fitness(turning) - obj.fitness(walk) == pytest.approx(10.0 * (0.7 - 0.2))


def test_straight_objective_by_hand():
    m = _metrics()
    obj = Objective("straight")
    assert obj.fitness(m) == pytest.approx(le.paper_fitness(m) + 10 * 0.2 + 10 * 0.5, rel=1e-12)
    assert obj.terms(m)["f_heading"] == pytest.approx(2.0)
    assert obj.terms(m)["f_lateral"] == pytest.approx(5.0)
    assert obj.fitness(_metrics(heading=0.0, lateral_deviation=0.0)) == le.paper_fitness(m)


@pytest.mark.parametrize("name", OBJECTIVES)
def test_collision_and_failure_branches_are_the_papers(name):
    obj = Objective(name)
    hit = _metrics(collided=True, collision_time_ms=1234.0)
    assert obj.fitness(hit) == COLLISION_FITNESS - 1234.0
    assert obj.fitness(_metrics(failed=True, failures=1, failure="x")) == FAILURE_FITNESS
    assert obj.fitness(_metrics(theta=math.nan)) == FAILURE_FITNESS
    assert all(math.isnan(v) for k, v in obj.terms(hit).items() if k != "paper_fitness")


def test_unknown_objective_is_refused():
    with pytest.raises(ValueError, match="not one of paper, walk, straight"):
        Objective("wlak")


# ---- wiring --------------------------------------------------------------------------------

CPG = str(GRAPHS / "easy4_cpg.yml")
SHORT = {"MaxTime": 1500, "EvaluationCountdown": 500}


def test_paper_key_adds_nothing(short_config):
    """``Fitness: paper`` gives the numbers and the terms of before the key existed."""
    graph = bagel.load_graph(CPG)
    f0, m0 = le.evaluate(graph, SHORT)
    f1, m1 = le.evaluate(graph, {**SHORT, "Fitness": "paper"})
    assert f0 == f1 and m0.as_dict() == m1.as_dict()
    assert m0.objective is None and "paper_fitness" not in m0.as_dict()
    assert le.EnvConfig().fitness == "paper"


@pytest.mark.parametrize("name", ["walk", "straight"])
def test_every_path_scores_the_objective(name):
    graph = bagel.load_graph(CPG)
    env = {**SHORT, "Fitness": name}
    paper, _ = le.evaluate(graph, SHORT)
    f, m = le.evaluate(graph, env)
    assert m.objective == Objective(name, 1.0)
    assert f == m.fitness == Objective(name, 1.0).fitness(m) != paper
    assert m.as_dict()["paper_fitness"] == paper
    step, _ = le.evaluate(graph, env, path="step")
    assert step == f
    task = le.LocomotionTask(env, nthread=1)
    batch = task.evaluate_batch([graph, graph], [0, 1])
    params = bagel.ParameterView(graph).get()[None]
    rows = task.evaluate_parameters(graph, params, [0])
    task.close()
    assert [r.fitness for r in batch] == [f, f] and rows[0].fitness == f
    assert batch[0].metrics["fitness"] == f and batch[0].metrics["paper_fitness"] == paper
    noisy = MultiEpisodeTask(env, episodes=2, noise={"start_pose_noise": 0.05}, nthread=1)
    r = noisy.evaluate_batch([graph], [7])[0]
    noisy.close()
    assert r.fitness == pytest.approx((r.metrics["ep0_fitness"] + r.metrics["ep1_fitness"]) / 2)
    own = "f_speed" if name == "walk" else "f_heading"
    assert f"ep0_{own}" in r.metrics and "ep1_paper_fitness" in r.metrics


def test_gym_and_bolero_environment_report_the_objective():
    import numpy as np

    env = le.Easy4Env(config={**SHORT, "Fitness": "walk"}, start_pose_noise=0.0)
    env.reset(seed=0)
    info: dict = {}
    done = False
    while not done:
        _, _, term, trunc, info = env.step(np.zeros(env.action_space.shape))
        done = term or trunc
    assert info["fitness"] == info["metrics"]["fitness"]
    assert info["paper_fitness"] == info["metrics"]["paper_fitness"] < info["fitness"]
    bolero_env = le.LocomotionEnvironment(MaxTime=1500, EvaluationCountdown=500, Fitness="walk")
    bolero_env.init()
    assert bolero_env.robot.config.fitness == "walk"


# ---- configuration ---------------------------------------------------------------------------

def test_config_key_both_spellings(tmp_path):
    for key in ("Fitness", "fitness"):
        path = tmp_path / f"{key}.yml"
        path.write_text(f"MaxTime: 2000\n{key}: walk\n")
        cfg = le.load_env_config(path)
        assert cfg.fitness == "walk" and cfg.to_mapping()["Fitness"] == "walk"
    assert le.EnvConfig().replace(Fitness="straight").fitness == "straight"


@pytest.mark.parametrize("text, line", [
    ("MaxTime: 2000\nFitness: wlak\n", 2),
    ("Environment:\n  MaxTime: 2000\n  fitness: wlak\n", 3),
    ("Fitness: [walk]\n", 1),
])
def test_config_bad_objective_names_file_line_and_key(tmp_path, text, line):
    path = tmp_path / "env.yml"
    path.write_text(text)
    with pytest.raises(EnvConfigError) as info:
        le.load_env_config(path)
    message = str(info.value)
    assert message.startswith(f"{path}:{line}: Fitness: ")
    assert "not one of paper, walk, straight" in message and "\n" not in message
    if "wlak" in text:
        assert "did you mean 'walk'" in message


def test_config_objective_given_twice(tmp_path):
    path = tmp_path / "env.yml"
    path.write_text("Fitness: walk\nfitness: paper\n")
    with pytest.raises(EnvConfigError, match="given twice"):
        le.load_env_config(path)


# ---- command line --------------------------------------------------------------------------

@pytest.fixture
def short_env(tmp_path):
    path = tmp_path / "env.yml"
    path.write_text("MaxTime: 1500\nEvaluationCountdown: 500\n")
    return path


def test_eval_fitness_option(cli, short_env):
    code, out, _ = cli("eval", CPG, "--config", short_env, "--json", "--fitness", "walk")
    assert code == 0
    data = json.loads(out)
    f, m = le.evaluate(bagel.load_graph(CPG), {**SHORT, "Fitness": "walk"})
    assert data["fitness"] == f and data["metrics"]["objective"] == "walk"
    assert data["metrics"]["f_speed"] == pytest.approx(m.as_dict()["f_speed"])
    code, out, _ = cli("eval", CPG, "--config", short_env, "--json")
    assert "objective" not in json.loads(out)["metrics"]  # the paper's output is unchanged
    code, out, _ = cli("eval", CPG, "--config", short_env, "--fitness", "straight")
    assert code == 0 and "f_heading" in out and "straight objective" in out


def test_eval_bad_fitness_is_one_line(cli, short_env):
    code, out, err = cli("eval", CPG, "--config", short_env, "--fitness", "wlak")
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and "Fitness" in err and "did you mean 'walk'" in err


def test_evolve_fitness_option_reaches_the_run(cli, tmp_path):
    from bolero_app.evolution.evolve_config import load_evolve_config

    cfg = load_evolve_config().with_overrides(fitness="walk")
    assert cfg.env.fitness == "walk" and cfg.to_dict()["Environment"]["Fitness"] == "walk"
    assert load_evolve_config().env.fitness == "paper"
    code, _, err = cli("evolve", "--resume", tmp_path, "--fitness", "walk")
    assert code == 2 and "--fitness cannot change a run that is resumed" in err
