"""A broken setup fails before the first generation (exit 2, one line naming the file), and a
generation that failed as a whole stops the run; the evaluation timeout reaches the workers."""

from __future__ import annotations

import json
import re

import pytest
from evolve_helpers import TINY_CONFIG, tiny_run, write_tiny_config

from bolero_app.evolution import EvolutionRun, load_evolve_config
from bolero_app.evolution.preflight import SetupError, check_generation
from bolero_core.errors import ConfigError
from bolero_core.evaluation import EvaluationResult
from bolero_core.parallel import SerialEvaluator
from bolero_data import graphs_dir, robots_dir

ROBOT_FREE = "<mujoco><worldbody><geom type='plane' size='1 1 0.1'/></worldbody></mujoco>\n"


def _config(tmp_path, environment: str = "", search: str = "") -> str:
    text = TINY_CONFIG.replace("  type: locomotion_environment\n",
                               "  type: locomotion_environment\n" + environment)
    text = text.replace("  type: sabre_behavior_search\n", "  type: sabre_behavior_search\n" + search)
    path = tmp_path / "config.yml"
    path.write_text(text, encoding="utf-8")
    return str(path)


def _bad_robot_cases(tmp_path):
    (tmp_path / "malformed.xml").write_text("<mujoco><worldbody><body name='x'>\n")
    (tmp_path / "binary.xml").write_bytes(b"\x00\x01\x89PNG\xff\xfe" * 50)
    (tmp_path / "no_robot.xml").write_text(ROBOT_FREE)
    return {
        "malformed MJCF": (f"  RobotScene: {tmp_path / 'malformed.xml'}\n", "malformed.xml"),
        "binary MJCF": (f"  RobotScene: {tmp_path / 'binary.xml'}\n", "binary.xml"),
        "not a robot": (f"  RobotScene: {tmp_path / 'no_robot.xml'}\n", "no_robot.xml"),
        "/etc/passwd": ("  RobotScene: /etc/passwd\n", "/etc/passwd"),
        "malformed ground": (f"  GroundScene: {tmp_path / 'malformed.xml'}\n", "malformed.xml"),
        "bogus feet": ("  FeetNodeNames: [fl_foot, fr_foot, rl_foot, no_such_foot]\n",
                       "no_such_foot"),
    }


CASES = ["malformed MJCF", "binary MJCF", "not a robot", "/etc/passwd", "malformed ground",
         "bogus feet"]


@pytest.mark.parametrize("case", CASES)
def test_a_broken_robot_fails_before_the_first_generation(cli, tmp_path, case):
    environment, named = _bad_robot_cases(tmp_path)[case]
    out = tmp_path / "run"
    code, stdout, err = cli("evolve", "--config", _config(tmp_path, environment),
                            "--workers", "1", "--out", out, "--quiet")
    assert code == 2, err
    lines = err.strip().splitlines()
    assert lines[-1].startswith("error: ") and named in lines[-1] and "Traceback" not in err
    assert not [line for line in lines if not line.startswith(("error:", "warning:"))]
    assert not out.exists()  # nothing to clean up, --out can be used again


def test_graph_outputs_that_do_not_match_the_joints_fail_before_the_first_generation(cli,
                                                                                      tmp_path):
    text = (graphs_dir() / "easy4_cpg.yml").read_text(encoding="utf-8")
    renamed = re.sub(r"\bfl_hip_yaw\b", "fl_hip_yow", text)  # an OUTPUT no actuator has
    assert renamed != text
    graph = tmp_path / "renamed.yml"
    graph.write_text(renamed, encoding="utf-8")
    out = tmp_path / "run"
    code, _, err = cli("evolve", "--config",
                       _config(tmp_path, search=f"  initial_graph: {graph}\n"),
                       "--workers", "1", "--out", out, "--quiet")
    assert code == 2, err
    last = err.strip().splitlines()[-1]
    assert str(graph) in last and "'fl_hip_yow'" in last and "fl_hip_yaw" in last
    assert not out.exists()


def test_resume_checks_the_robot_again(cli, tmp_path):
    robot = tmp_path / "robot.xml"
    robot.write_text((robots_dir() / "easy4" / "easy4.xml").read_text(encoding="utf-8"))
    config = _config(tmp_path, f"  RobotScene: {robot}\n")
    out = tmp_path / "run"
    code, _, err = cli("evolve", "--config", config, "--max-generations", "1",
                       "--workers", "1", "--out", out, "--quiet")
    assert code == 0, err
    robot.write_text("<mujoco><worldbody>\n")  # the robot file broke since
    code, _, err = cli("evolve", "--resume", out, "--workers", "1", "--quiet")
    assert code == 2 and str(robot) in err.strip().splitlines()[-1], err


class _BrokenSimulator:
    """A task whose every evaluation fails the same way (a simulator that cannot start)."""

    def __call__(self, candidate, seed):
        raise RuntimeError("the simulator cannot start")


def test_a_generation_that_failed_for_one_cause_stops_the_run(tmp_path):
    cfg = load_evolve_config(write_tiny_config(tmp_path))
    run = EvolutionRun.create(cfg, tmp_path / "run", evaluator=SerialEvaluator(_BrokenSimulator()))
    with pytest.raises(SetupError, match=r"every evaluation of generation 0 failed \(6 of 6\), "
                                         r"all with: RuntimeError: the simulator cannot start"):
        run.run()
    meta = json.loads((tmp_path / "run" / "metadata.json").read_text())
    assert meta["status"] == "failed"
    assert not (tmp_path / "run" / "fitness_log.csv").is_file()  # not recorded as a generation


def test_check_generation_lets_mixed_failures_pass():
    ok = EvaluationResult(1.0, {})
    bad = EvaluationResult(2e8, {}, failed=True, error="diverged at t=0.3 s")
    other = EvaluationResult(2e8, {}, failed=True, error="diverged at t=0.7 s")
    check_generation([ok, bad, bad], 0)  # some evaluations worked
    check_generation([bad, other], 0)  # different causes: the candidates' fault
    check_generation([bad], 0)  # one evaluation says little
    with pytest.raises(SetupError, match="generation 4 failed"):
        check_generation([bad, bad], 4)


def test_timeout_goes_from_config_and_command_line_to_the_evaluator(capsys, tmp_path):
    config = write_tiny_config(tmp_path)
    cfg = load_evolve_config(config)
    assert cfg.timeout == 300.0 and cfg.to_dict()["Evolve"]["Timeout"] == 300.0
    assert cfg.with_overrides(timeout=0).timeout is None
    assert cfg.with_overrides(timeout=7).timeout == 7.0
    run = EvolutionRun.create(cfg.with_overrides(timeout=7), tmp_path / "a", workers=2)
    with run._make_evaluator() as evaluator:
        assert evaluator.timeout == 7.0
    bad = tmp_path / "bad.yml"
    bad.write_text(TINY_CONFIG.replace("  KeepCheckpoints: 2\n", "  KeepCheckpoints: 2\n"
                                       "  Timeout: -1\n"))
    with pytest.raises(ConfigError, match=r"bad.yml:14: .*Timeout: expected a positive number"):
        load_evolve_config(bad)


def test_the_timeout_may_change_when_a_run_is_resumed(cli, tmp_path):
    import shutil

    run = tmp_path / "run"
    shutil.copytree(tiny_run(), run)
    config = run / "config.yml"
    config.write_text(config.read_text().replace("Timeout: 300.0", "Timeout: 30.0"))
    code, _, err = cli("evolve", "--resume", run, "--workers", "1", "--quiet")
    assert code == 0, err
    assert load_evolve_config(config).timeout == 30.0
    code, _, err = cli("evolve", "--resume", run, "--timeout", "0", "--quiet")
    assert code == 0, err
    assert load_evolve_config(config).timeout is None


@pytest.mark.slow  # four worker restarts
def test_every_evaluation_timing_out_stops_the_run_with_exit_2(cli, tmp_path):
    config = tmp_path / "two.yml"
    config.write_text(TINY_CONFIG.replace("population_size: 6", "population_size: 2"))
    out = tmp_path / "run"
    code, _, err = cli("evolve", "--config", config, "--workers", "2",
                       "--timeout", "0.001", "--out", out, "--quiet")
    assert code == 2, err
    last = err.strip().splitlines()[-1]
    assert "every evaluation of generation 0 failed (2 of 2)" in last
    assert "timed out after 0.001 s (2 attempts)" in last
    assert "Timeout: 0.001" in (out / "config.yml").read_text()
    assert json.loads((out / "metadata.json").read_text())["status"] == "failed"
