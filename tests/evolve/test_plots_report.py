"""``bolero plot ...`` commands of runs and gaits, and ``bolero report`` (files, page, video)."""

from __future__ import annotations

import shutil
import subprocess

import pytest
from evolve_helpers import is_mp4, is_png, run_cli, tiny_run

from bolero_app.evolution.report import referenced_files

GRAPH = "easy4_cpg.yml"  # a shipped graph, found by name


@pytest.mark.parametrize("command", ["learning-curve", "species", "gait", "joints", "body",
                                     "sideview"])
def test_plot_of_a_run_writes_a_png(capsys, tmp_path, command):
    out = tmp_path / f"{command}.png"
    code, _, err = run_cli(capsys, "plot", command, tiny_run(), "-o", out)
    assert code == 0, err
    assert is_png(out)


@pytest.mark.parametrize("command", ["gait", "sideview"])
def test_gait_plot_of_a_graph_file_as_svg(capsys, tmp_path, command):
    out = tmp_path / f"{command}.svg"
    code, _, err = run_cli(capsys, "plot", command, GRAPH, "--seconds", "3", "-o", out)
    assert code == 0, err
    text = out.read_text()
    assert text.lstrip().startswith("<?xml") and "<svg" in text and len(text) > 5000


def test_plot_errors_are_one_line(capsys, tmp_path):
    code, _, err = run_cli(capsys, "plot", "gait", GRAPH, "-o", tmp_path / "x.jpg")
    assert code == 2 and "unknown image format" in err
    code, _, err = run_cli(capsys, "plot", "learning-curve", tmp_path, "-o", tmp_path / "x.png")
    assert code == 2 and "logbook.csv" in err


def test_duty_factors_and_cycle_of_the_default_gait():
    from bolero_app.evolution.episode_plots import duty_factors
    from locomotion_env import EnvConfig
    from locomotion_env.episode_record import cycle_period, record_episode

    record = record_episode(_graph(), EnvConfig(max_time_ms=6000.0))
    assert cycle_period(record) == pytest.approx(1.4)  # the graph's 5/7 Hz
    record.frequency_hint = None
    assert cycle_period(record) == pytest.approx(1.4, abs=0.1)  # found from the joint angles
    duty = duty_factors(record)
    assert set(duty) == {"fl", "fr", "rl", "rr"}
    assert all(0.3 < d < 0.95 for d in duty.values())


def _graph():
    from bolero_data import graphs_dir

    return graphs_dir() / GRAPH


def test_report_references_only_files_that_exist(capsys):
    run = tiny_run()
    code, out, err = run_cli(capsys, "report", run, "--seconds", "1")
    assert code == 0, err
    index = run / "report" / "index.html"
    assert out.strip() == str(index)
    files = referenced_files(index)
    names = {p.name for p in files}
    assert {"learning_curve.png", "species.png", "gait.png", "joints.png", "body.png",
            "sideview.png", "best.mp4"} <= names
    for path in files:
        assert path.is_file(), path
        assert is_mp4(path) if path.suffix == ".mp4" else is_png(path), path
    page = index.read_text()
    assert "best fitness" in page and "MaxTime" in page  # summary and config are shown


def test_report_renders_in_headless_chromium(tmp_path):
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if browser is None:
        pytest.skip("chromium is not installed")
    run = tiny_run()
    index = run / "report" / "index.html"
    if not index.is_file():
        from bolero_app.evolution.report import write_report

        write_report(run, video_seconds=1.0)
    shot = tmp_path / "page.png"
    subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu",
                    f"--screenshot={shot}", "--window-size=1200,2000", index.as_uri()],
                   check=True, timeout=120, capture_output=True)
    assert is_png(shot)


def test_replay_and_eval_accept_a_run_folder(capsys, tmp_path):
    import json

    run = tiny_run()
    video = tmp_path / "best.mp4"
    code, _, err = run_cli(capsys, "replay", run, "--video", video, "--seconds", "1",
                           "--width", "160", "--height", "120")
    assert code == 0, err
    assert is_mp4(video)
    code, out, err = run_cli(capsys, "eval", run, "--json")
    assert code == 0, err
    summary = json.loads((run / "summary.json").read_text())
    assert json.loads(out)["fitness"] == summary["best_fitness"]  # in the run's environment
