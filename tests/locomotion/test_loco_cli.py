"""``bolero eval`` and ``bolero replay`` through the CLI entry point."""

from __future__ import annotations

import json

import pytest
from loco_helpers import GRAPHS

import locomotion_env as le
from bolero_app.cli import main

pytest.importorskip("bagel")


def run(capsys, *args) -> tuple[int, str, str]:
    with pytest.raises(SystemExit) as exc:
        main(list(args))
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


@pytest.fixture
def short_env(tmp_path):
    path = tmp_path / "env.yml"
    path.write_text("MaxTime: 1500\nEvaluationCountdown: 500\n")
    return path


def test_commands_are_listed(capsys):
    code, out, _ = run(capsys, "--help")
    assert code == 0 and "eval" in out and "replay" in out


def test_eval_json_prints_fitness_and_every_term(capsys, short_env):
    import bagel

    code, out, _ = run(capsys, "eval", str(GRAPHS / "easy4_cpg.yml"), "--config", str(short_env), "--json")
    assert code in (0, None)
    data = json.loads(out)
    fitness, metrics = le.evaluate(bagel.load_graph(str(GRAPHS / "easy4_cpg.yml")), short_env)
    assert data["fitness"] == fitness
    for key in ("p_x", "theta", "rho", "sigma_theta", "sigma_rho", "sigma_alpha", "sigma_beta",
                "sigma_vx", "sigma_pz", "slip_percent", "collided", "collision_time_ms", "f_t1", "f_t2"):
        assert key in data["metrics"]
    assert data["metrics"]["collision_time_ms"] is None  # NaN becomes null


def test_eval_table_by_shipped_name(capsys, short_env):
    code, out, _ = run(capsys, "eval", "easy4_cpg.yml", "--config", str(short_env))
    assert code in (0, None)
    assert "slip_percent" in out and "fitness" in out


def test_eval_robust_reports_every_condition(capsys, short_env):
    from locomotion_env.robustness import default_perturbations, evaluate_robustness

    code, out, _ = run(capsys, "eval", "easy4_evolved.yml", "--config", str(short_env),
                       "--robust", "2", "--json")
    assert code == 0
    data = json.loads(out)
    names = [s["perturbation"] for s in data["summary"]]
    assert names == ["nominal", "friction 0.7", "friction 0.9", "torso +10 %", "start noise 0.05 rad"]
    assert [s["n"] for s in data["summary"]] == [1, 1, 1, 1, 2]
    want = evaluate_robustness(GRAPHS / "easy4_evolved.yml", short_env, default_perturbations(2))
    assert [r["fitness"] for r in data["episodes"]] == [r["fitness"] for r in want]
    code, out, _ = run(capsys, "eval", "easy4_evolved.yml", "--config", str(short_env),
                       "--robust", "1")
    assert code == 0 and "torso +10 %" in out and "collisions" in out


def test_bad_config_is_one_line_and_exit_2(capsys, tmp_path):
    bad = tmp_path / "env.yml"
    bad.write_text("MaxTime: 1500\nMaxTimee: 3\n")
    code, out, err = run(capsys, "eval", "easy4_cpg.yml", "--config", str(bad))
    assert code == 2
    assert "line 2" in err and "MaxTimee" in err and "Traceback" not in err
    code, _, err = run(capsys, "eval", "no_such_graph.yml")
    assert code == 2 and "not found" in err


def test_replay_writes_a_video(capsys, tmp_path):
    pytest.importorskip("imageio_ffmpeg")
    video = tmp_path / "walk.mp4"
    code, _, err = run(capsys, "replay", "easy4_cpg.yml", "--video", str(video), "--seconds", "0.3",
                       "--width", "160", "--height", "120")
    if code == 2 and "renderer" in err:
        pytest.skip(f"no offscreen OpenGL here: {err.strip()}")
    assert code in (0, None), err
    assert video.stat().st_size > 1000
    assert "wrote 9 frames" in err
