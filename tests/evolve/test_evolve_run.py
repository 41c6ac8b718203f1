"""``bolero evolve`` end to end: the results folder, resume, stop flag, Ctrl-C, errors."""

from __future__ import annotations

import csv
import json
import os
import signal
from pathlib import Path

import numpy as np
import pytest
import yaml
from evolve_helpers import tiny_run, write_tiny_config

import bagel
from bolero_app.evolution import (
    EvolutionRun,
    RunLayout,
    StopFlag,
    load_evolve_config,
    sigint_stops,
)
from bolero_app.evolution.export import check_c_bagel


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def test_results_folder_is_complete():
    run = RunLayout(tiny_run())
    for path in (run.config, run.metadata, run.logbook, run.fitness_log, run.species, run.best,
                 run.best_flat, run.summary, run.generation_best(0), run.generation_best(1),
                 run.generation_best(0, flat=True), run.generation_best(1, flat=True)):
        assert path.is_file(), path
    assert sorted(p.name for p in run.checkpoints.iterdir()) == ["gen_0001.zip", "gen_0002.zip"]

    meta = json.loads(run.metadata.read_text())
    for key in ("seed", "hostname", "cpu_count", "start_time", "end_time", "load_average"):
        assert key in meta
    assert meta["status"] == "finished" and meta["end_time"] is not None
    for package in ("pybolero", "mujoco", "numpy", "deap"):
        assert meta["packages"][package], package

    log = _rows(run.fitness_log)
    summary = json.loads(run.summary.read_text())
    assert summary["evaluations"] == len(log) > 6 and summary["generations"] == 2
    assert {r["generation"] for r in log} == {"0", "1"}
    for key in ("id", "fitness", "p_x", "theta", "rho", "slip_percent", "f_t1", "f_t2",
                "mean_speed", "collided"):
        assert key in log[0], key
    best_row = min(log, key=lambda r: float(r["fitness"]))
    assert summary["best_fitness"] == float(best_row["fitness"])
    assert summary["best_id"] == int(best_row["id"])
    assert summary["best_metrics"]["mean_speed"] == pytest.approx(float(best_row["mean_speed"]))
    assert summary["wall_time_s"] > 0 and summary["status"] == "finished"

    book = _rows(run.logbook)
    assert [int(r["generation"]) for r in book] == [0, 1]
    assert float(book[-1]["best"]) == summary["best_fitness"]
    assert int(book[-1]["evals"]) == len(log)


def test_config_yml_is_the_resolved_configuration():
    run = RunLayout(tiny_run())
    data = yaml.safe_load(run.config.read_text())
    assert data["BehaviorSearch"]["population_size"] == 6
    assert data["BehaviorSearch"]["max_generations"] == 2
    assert data["BehaviorSearch"]["initial_graph"] == "easy4_cpg.yml"
    assert data["Environment"]["MaxTime"] == 2000
    again = load_evolve_config(run.config)
    assert again.sabre.population_size == 6 and again.env.max_time_ms == 2000
    assert again.keep_checkpoints == 2 and again.time_limit is None


def test_best_graphs_load_and_the_flat_ones_compute_the_same():
    run = RunLayout(tiny_run())
    best = bagel.load_graph(run.best)
    flat = bagel.load_graph(run.best_flat)
    check_c_bagel(flat)
    assert not flat.parameters and all(n.type != "SUBGRAPH" for n in flat.nodes)
    a, b = best.compile(), flat.compile()
    x = np.zeros((150, 0))
    np.testing.assert_array_equal(a.run(x), b.run(x))


def test_resume_continues_bit_identically(cli, tmp_path):
    config = write_tiny_config(tmp_path)
    part = tmp_path / "part"
    code, out, _ = cli("evolve", "--config", config, "--max-generations", "1",
                       "--workers", "1", "--out", part, "--quiet")
    assert code == 0 and out.strip() == str(part)
    assert json.loads((part / "summary.json").read_text())["generations"] == 1
    code, out, _ = cli("evolve", "--resume", part, "--max-generations", "2",
                       "--workers", "1", "--quiet")
    assert code == 0
    full = RunLayout(tiny_run())
    resumed = RunLayout(part)
    assert resumed.fitness_log.read_text() == full.fitness_log.read_text()
    assert resumed.species.read_text() == full.species.read_text()
    assert resumed.best.read_bytes() == full.best.read_bytes()
    assert resumed.generation_best(1).read_bytes() == full.generation_best(1).read_bytes()
    strip = [{k: v for k, v in r.items() if k != "elapsed_s"} for r in _rows(full.logbook)]
    assert [{k: v for k, v in r.items() if k != "elapsed_s"}
            for r in _rows(resumed.logbook)] == strip
    meta = json.loads(resumed.metadata.read_text())
    assert meta["resumed"][0]["generation"] == 1 and meta["status"] == "finished"


def test_stop_flag_ends_the_run_after_a_checkpoint(tmp_path):
    cfg = load_evolve_config(write_tiny_config(tmp_path)).with_overrides(max_generations=3)
    run = EvolutionRun.create(cfg, tmp_path / "run", workers=1)
    flag = StopFlag()
    seen = []

    def progress(info):
        seen.append(info.generation)
        flag.set("test stop")

    summary = run.run(progress=progress, stop=flag)
    assert seen == [0]
    assert summary["status"] == "interrupted" and summary["generations"] == 1
    assert (tmp_path / "run" / "checkpoints" / "gen_0001.zip").is_file()
    meta = json.loads((tmp_path / "run" / "metadata.json").read_text())
    assert meta["status"] == "interrupted" and meta["stop_reason"] == "test stop"


def test_first_ctrl_c_sets_the_flag_and_the_second_aborts():
    # Python's own handler first: under nohup or as a background job the test process
    # starts with Ctrl-C ignored, which sigint_stops keeps (tests/evolve/test_evolve_signals.py).
    before = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        flag = StopFlag()
        notes = []
        with sigint_stops(flag, lambda: notes.append("stop")):
            os.kill(os.getpid(), signal.SIGINT)
            assert flag and notes == ["stop"] and flag.exit_status == 130
            with pytest.raises(KeyboardInterrupt):
                os.kill(os.getpid(), signal.SIGINT)
        assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    finally:
        signal.signal(signal.SIGINT, before)


def test_time_limit_stops_before_a_generation_that_does_not_fit(tmp_path):
    cfg = load_evolve_config(write_tiny_config(tmp_path)).with_overrides(
        max_generations=5, time_limit=0.001)
    summary = EvolutionRun.create(cfg, tmp_path / "run", workers=1).run()
    assert summary["generations"] == 1  # the first generation alone takes longer than 0.06 s
    assert "time limit" in summary["stop_reason"]


def test_errors_are_one_line(cli, tmp_path):
    config = write_tiny_config(tmp_path)
    code, _, err = cli("evolve", "--resume", tmp_path, "--seed", "3")
    assert code == 2 and "cannot change a run that is resumed" in err
    code, _, err = cli("evolve", "--resume", tmp_path)
    assert code == 2 and "not a results folder" in err and "Traceback" not in err
    code, _, err = cli("evolve", "--config", config, "--out", tmp_path, "--quiet")
    assert code == 2 and "exists and is not empty" in err
    bad = tmp_path / "bad.yml"
    bad.write_text("Environment:\n  type: locomotion_environment\n  MaxTimee: 3\n")
    code, _, err = cli("evolve", "--config", bad, "--out", tmp_path / "x")
    assert code == 2 and f"{bad}:3: unknown environment key 'MaxTimee'" in err
    assert len(err.strip().splitlines()) == 1


def test_default_configuration():
    cfg = load_evolve_config()
    assert cfg.time_limit == 5 and cfg.sabre.initial_graph == "easy4_cpg.yml"
    assert cfg.sabre.max_evaluations == 1250 and cfg.env.max_time_ms == 10000
    # the noise-aware search on 2 perturbed episodes per candidate (docs/evolve.md)
    assert cfg.sabre.search == "cma_niches" and cfg.sabre.evaluation.episodes == 2
    over = cfg.with_overrides(max_evaluations=7, seed=3, time_limit=0)
    assert over.sabre.max_evaluations == 7 and over.seed == 3 and over.time_limit is None


def test_resume_after_a_crash_before_the_checkpoint_cuts_the_logs(cli, tmp_path):
    import shutil

    full = tiny_run()
    crashed = tmp_path / "crashed"
    shutil.copytree(full, crashed)
    (crashed / "checkpoints" / "gen_0002.zip").unlink()  # generation 1 logged, not checkpointed
    code, _, err = cli("evolve", "--resume", crashed, "--workers", "1", "--quiet")
    assert code == 0, err
    assert (crashed / "fitness_log.csv").read_text() == (full / "fitness_log.csv").read_text()
    assert (crashed / "best.yml").read_bytes() == (full / "best.yml").read_bytes()
    assert sorted(p.name for p in (crashed / "best").iterdir()) == sorted(
        p.name for p in (full / "best").iterdir())


def test_worker_processes_give_the_same_generation(cli, tmp_path):
    config = write_tiny_config(tmp_path)
    out = tmp_path / "pool"
    code, _, err = cli("evolve", "--config", config, "--max-generations", "1",
                       "--workers", "2", "--out", out, "--quiet")
    assert code == 0, err
    serial = [r for r in _rows(RunLayout(tiny_run()).fitness_log) if r["generation"] == "0"]
    assert _rows(out / "fitness_log.csv") == serial
    assert json.loads((out / "metadata.json").read_text())["workers"] == 2
