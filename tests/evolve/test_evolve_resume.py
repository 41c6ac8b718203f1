"""Resuming ``bolero evolve``: kills in generation 0, damaged and foreign checkpoints, edited
configurations, leftover temporary files; the run's loop is SABRE's and its task the
environment's."""

from __future__ import annotations

import os
import pickle
import shutil
import signal
import subprocess
import sys
import time
import warnings
from pathlib import Path

import pytest
from evolve_helpers import tiny_run, write_tiny_config

from bolero_app.evolution import EvolutionRun, RunLayout, load_evolve_config
from bolero_app.evolution.layout import RunWarning
from locomotion_env import LocomotionTask
from sabre import CheckpointError
from sabre.checkpoint import read_checkpoint, write_checkpoint


class Killed(Exception):
    """Stands for a kill -9 in the middle of a generation."""


class KilledEvaluator:
    """An evaluator that dies on its first batch."""

    def map(self, candidates, seeds):
        raise Killed

    def close(self) -> None:
        pass


def _same_results(folder: Path) -> None:
    """``folder`` holds exactly the results of the tiny two-generation run."""
    full = RunLayout(tiny_run())
    done = RunLayout(folder)
    assert done.fitness_log.read_text() == full.fitness_log.read_text()
    assert done.species.read_text() == full.species.read_text()
    assert done.best.read_bytes() == full.best.read_bytes()
    assert sorted(p.name for p in done.best_dir.iterdir()) == sorted(
        p.name for p in full.best_dir.iterdir())


def _copy_of_tiny_run(tmp_path: Path) -> Path:
    folder = tmp_path / "run"
    shutil.copytree(tiny_run(), folder)
    return folder


def _resume(cli, folder: Path, *extra) -> tuple[int, str]:
    with warnings.catch_warnings():
        warnings.simplefilter("error", RunWarning)  # none expected
        code, _, err = cli("evolve", "--resume", folder, "--workers", "1", "--quiet",
                           *extra)
    return code, err


def test_a_run_killed_in_generation_0_resumes_from_its_first_checkpoint(cli, tmp_path):
    cfg = load_evolve_config(write_tiny_config(tmp_path)).with_overrides(max_generations=2)
    folder = tmp_path / "killed"
    run = EvolutionRun.create(cfg, folder, workers=1, evaluator=KilledEvaluator())
    with pytest.raises(Killed):
        run.run()
    layout = RunLayout(folder)
    assert [p.name for p in layout.checkpoint_files()] == ["gen_0000.zip"]
    code, err = _resume(cli, folder)
    assert code == 0, err
    _same_results(folder)


def test_kill_9_of_the_whole_process_group_then_resume_is_bit_identical(cli, tmp_path):
    config = write_tiny_config(tmp_path)
    folder = tmp_path / "killed"
    proc = subprocess.Popen(
        [sys.executable, "-m", "bolero_app.cli", "evolve", "--config", str(config),
         "--max-generations", "2", "--workers", "1", "--out", str(folder), "--quiet"],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    first = RunLayout(folder).checkpoint(1)
    deadline = time.monotonic() + 300
    while not first.is_file() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.02)
    assert first.is_file(), proc.stderr.read() if proc.poll() is not None else "timed out"
    os.killpg(proc.pid, signal.SIGKILL)  # while generation 1 is evaluated (about 3 s)
    proc.wait()
    proc.stderr.close()
    assert proc.returncode == -signal.SIGKILL
    assert not RunLayout(folder).checkpoint(2).is_file()
    code, err = _resume(cli, folder)
    assert code == 0, err
    _same_results(folder)


def test_a_folder_without_any_checkpoint_starts_again_at_generation_0(capsys, tmp_path):
    cfg = load_evolve_config(write_tiny_config(tmp_path)).with_overrides(max_generations=2)
    folder = tmp_path / "early"
    EvolutionRun.create(cfg, folder, workers=1)  # killed before the first checkpoint
    with pytest.warns(RunWarning, match="no checkpoint; the run starts again at generation 0"):
        run = EvolutionRun.resume(folder, workers=1)
    run.run()
    _same_results(folder)


def test_a_truncated_newest_checkpoint_falls_back_to_the_one_before(tmp_path):
    folder = _copy_of_tiny_run(tmp_path)
    newest = RunLayout(folder).checkpoint(2)
    newest.write_bytes(newest.read_bytes()[:1000])  # a kill or a full disk during the write
    with pytest.warns(RunWarning) as seen:
        run = EvolutionRun.resume(folder, workers=1)
    messages = [str(w.message) for w in seen]
    assert any(str(newest) in m and "damaged" in m for m in messages), messages
    assert any("resuming from" in m and "gen_0001.zip" in m for m in messages), messages
    assert run.sabre.generation == 1
    run.run()
    _same_results(folder)


def test_leftover_temporary_files_are_cleaned_up(cli, tmp_path):
    folder = _copy_of_tiny_run(tmp_path)
    layout = RunLayout(folder)
    leftovers = [layout.checkpoints / ".gen_0003.zip.k2j3h4.tmp", folder / ".fitness_log.csv.tmp",
                 layout.best_dir / "gen_0002.yml.tmp"]
    for path in leftovers:
        path.write_bytes(b"half a file")
    code, err = _resume(cli, folder)
    assert code == 0, err
    assert not any(path.exists() for path in leftovers)
    _same_results(folder)


def test_an_edited_configuration_is_refused(cli, tmp_path):
    folder = _copy_of_tiny_run(tmp_path)
    config = folder / "config.yml"
    text = config.read_text()
    config.write_text(text.replace("MaxTime: 2000", "MaxTime: 1500"))
    code, err = _resume(cli, folder)
    line = next(i for i, t in enumerate(config.read_text().splitlines(), 1) if "MaxTime" in t)
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert f"{config}:{line}: Environment.MaxTime was 2000.0 when the run started and is now " \
        "1500.0" in " ".join(err.split())
    assert "Traceback" not in err
    # the budget may change: a third generation
    config.write_text(text.replace("max_generations: 2", "max_generations: 3"))
    code, err = _resume(cli, folder)
    assert code == 0, err
    assert RunLayout(folder).checkpoint(3).is_file()


def test_a_checkpoint_of_wrong_content_is_one_line_and_exit_2(cli, tmp_path):
    folder = _copy_of_tiny_run(tmp_path)
    newest = RunLayout(folder).checkpoint(2)
    state, graphs = read_checkpoint(newest)
    del state["config"]
    write_checkpoint(newest, {k: v for k, v in state.items() if k not in ("format", "version")},
                     graphs)
    code, err = _resume(cli, folder)
    assert code == 2 and len(err.strip().splitlines()) == 1, err
    assert f"{newest}: key 'config': missing" in " ".join(err.split())
    with pytest.raises(CheckpointError):  # not skipped: it is not damaged, it is wrong
        EvolutionRun.resume(folder)


def test_pickle_checkpoints_of_older_versions_are_refused(cli, tmp_path):
    folder = _copy_of_tiny_run(tmp_path)
    for path in RunLayout(folder).checkpoint_files():
        path.unlink()
    old = folder / "checkpoints" / "gen_0002.pkl"
    old.write_bytes(pickle.dumps({"format": "sabre-checkpoint", "version": 1}))
    code, err = _resume(cli, folder)
    assert code == 2 and "gen_0002.pkl: a pickle checkpoint" in " ".join(err.split()), err
    assert "unpickling can run code" in " ".join(err.split())


def test_the_run_evaluates_on_the_environment_s_own_picklable_task(tmp_path):
    cfg = load_evolve_config(write_tiny_config(tmp_path))
    run = EvolutionRun.create(cfg, tmp_path / "run", workers=1)
    evaluator = run._make_evaluator()
    try:
        assert type(evaluator.task) is LocomotionTask
        clone = pickle.loads(pickle.dumps(evaluator.task))
        assert clone.config == cfg.env
    finally:
        evaluator.close()
