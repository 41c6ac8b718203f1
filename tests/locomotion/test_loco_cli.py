"""``bolero eval`` and ``bolero replay`` through the CLI entry point."""

from __future__ import annotations

import json

import pytest
from loco_helpers import GRAPHS

import bagel
import locomotion_env as le
from locomotion_env.robustness import default_perturbations, evaluate_robustness


@pytest.fixture
def short_env(tmp_path):
    path = tmp_path / "env.yml"
    path.write_text("MaxTime: 1500\nEvaluationCountdown: 500\n")
    return path


def test_commands_are_listed(cli):
    code, out, _ = cli("--help")
    assert code == 0 and "eval" in out and "replay" in out


def test_eval_json_prints_fitness_and_every_term(cli, short_env):
    code, out, _ = cli("eval", str(GRAPHS / "easy4_cpg.yml"), "--config", str(short_env), "--json")
    assert code == 0
    data = json.loads(out)
    fitness, metrics = le.evaluate(bagel.load_graph(str(GRAPHS / "easy4_cpg.yml")), short_env)
    assert data["fitness"] == fitness
    for key in ("p_x", "theta", "rho", "sigma_theta", "sigma_rho", "sigma_alpha", "sigma_beta",
                "sigma_vx", "sigma_pz", "slip_percent", "collided", "collision_time_ms", "f_t1", "f_t2"):
        assert key in data["metrics"]
    assert data["metrics"]["collision_time_ms"] is None  # NaN becomes null


def test_eval_table_by_shipped_name(cli, short_env):
    code, out, _ = cli("eval", "easy4_cpg.yml", "--config", str(short_env))
    assert code == 0
    assert "slip_percent" in out and "fitness" in out


def test_eval_robust_reports_every_condition(cli, short_env):
    code, out, _ = cli("eval", "easy4_evolved.yml", "--config", short_env, "--robust", "2",
                       "--json")
    assert code == 0
    data = json.loads(out)
    names = [s["perturbation"] for s in data["summary"]]
    assert names == ["nominal", "friction 0.7", "friction 0.9", "torso +10 %", "start noise 0.05 rad"]
    assert [s["n"] for s in data["summary"]] == [1, 1, 1, 1, 2]
    want = evaluate_robustness(GRAPHS / "easy4_evolved.yml", short_env, default_perturbations(2))
    assert [r["fitness"] for r in data["episodes"]] == [r["fitness"] for r in want]
    code, out, _ = cli("eval", "easy4_evolved.yml", "--config", short_env, "--robust", "1")
    assert code == 0 and "torso +10 %" in out and "collisions" in out


def test_bad_config_is_one_line_and_exit_2(cli, tmp_path):
    bad = tmp_path / "env.yml"
    bad.write_text("MaxTime: 1500\nMaxTimee: 3\n")
    code, out, err = cli("eval", "easy4_cpg.yml", "--config", str(bad))
    assert code == 2
    assert "env.yml:2:" in err and "MaxTimee" in err and "Traceback" not in err
    code, _, err = cli("eval", "no_such_graph.yml")
    assert code == 2 and "not found" in err


def test_replay_writes_a_video(cli, tmp_path):
    video = tmp_path / "walk.mp4"
    code, _, err = cli("replay", "easy4_cpg.yml", "--video", str(video), "--seconds", "0.3",
                       "--width", "160", "--height", "120")
    assert code == 0, err
    assert video.stat().st_size > 1000
    assert "wrote 9 frames" in err
