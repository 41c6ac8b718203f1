"""bolero bench: a tiny suite runs, a resumed run skips finished cells, the summary's figures."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest
from scipy.stats import mannwhitneyu

from bolero_app.bench import load_bench_config, run_bench
from bolero_app.bench.cells import DONE, cell_folder, cells
from bolero_core.errors import ConfigError

TINY = """\
seeds: 2
budget: 4
population: 2
problems:
  short:
    graph: easy4_cpg.yml
    environment: {MaxTime: 700, EvaluationCountdown: 500}
methods:
  fixed: {kind: sabre_fixed}
  cmaes: {kind: cmaes}
held_out:
  episodes: 2
  perturbations: {start_pose_noise: 0.05}
"""


@pytest.fixture(scope="module")
def suite(tmp_path_factory):
    folder = tmp_path_factory.mktemp("bench")
    (folder / "tiny.yml").write_text(TINY, encoding="utf-8")
    config = load_bench_config(folder / "tiny.yml")
    seen = []
    result = run_bench(config, folder / "out", workers=1,
                       progress=lambda done, total, label: seen.append((done, total)))
    return config, folder / "out", result, seen


def test_every_cell_runs_and_the_results_folder_is_complete(suite):
    config, out, result, seen = suite
    assert (result["ran"], result["skipped"]) == (4, 0)
    assert seen[-1] == (4, 4)
    for name in ("evaluations.csv", "summary.csv", "summary.md", "learning_curves_short.png"):
        assert (out / name).is_file(), name
    with open(out / "evaluations.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == 4 * 4  # every evaluation of every cell
    assert {(r["method"], r["seed"]) for r in rows} == {(m, s) for m in ("fixed", "cmaes")
                                                        for s in ("0", "1")}
    for cell in cells(config):
        assert (cell_folder(out, cell) / DONE).is_file()
        assert (cell_folder(out, cell) / "best.yml").is_file()


def test_summary_has_medians_iqr_and_p_values(suite):
    config, out, _, _ = suite
    results = {(c[1].name, c[2]): json.loads((cell_folder(out, c) / "result.json").read_text())
               for c in cells(config)}
    with open(out / "summary.csv", newline="") as fh:
        rows = {r["method"]: r for r in csv.DictReader(fh)}
    fixed = [results["fixed", s]["rescored_fitness"] for s in (0, 1)]
    base = [results["cmaes", s]["rescored_fitness"] for s in (0, 1)]
    assert float(rows["fixed"]["rescored_median"]) == pytest.approx(np.median(fixed))
    q1, q3 = np.percentile(fixed, [25, 75])
    assert float(rows["fixed"]["rescored_iqr"]) == pytest.approx(q3 - q1)
    assert float(rows["fixed"]["p_rescored_vs_cmaes"]) == pytest.approx(
        mannwhitneyu(fixed, base, alternative="two-sided").pvalue)
    assert rows["cmaes"]["p_rescored_vs_cmaes"] == "nan"
    assert "Mann-Whitney" in (out / "summary.md").read_text()
    # re-scored on held-out draws, not the selection's single episode
    assert all(r["rescored_fitness"] != r["best_fitness"] for r in results.values())


def test_a_resumed_run_skips_finished_cells(suite):
    config, out, _, _ = suite
    first, second = cells(config)[:2]
    stamp = (cell_folder(out, first) / "result.json").stat().st_mtime_ns
    broken = cell_folder(out, second)
    (broken / DONE).unlink()  # an interrupted cell: no marker
    result = run_bench(config, out, workers=1)
    assert (result["ran"], result["skipped"]) == (1, 3)
    assert (cell_folder(out, first) / "result.json").stat().st_mtime_ns == stamp
    assert (broken / DONE).is_file()
    assert run_bench(config, out, workers=1)["ran"] == 0


def test_bad_suite_is_one_line_naming_file_line_and_key(tmp_path, cli):
    bad = tmp_path / "bad.yml"
    bad.write_text(TINY.replace("kind: cmaes", "kind: cmaez"), encoding="utf-8")
    with pytest.raises(ConfigError, match=r"bad.yml:10: methods.cmaes.kind: 'cmaez'"):
        load_bench_config(bad)
    code, _, err = cli("bench", bad, "--out", tmp_path / "o")
    assert code == 2
    err = err.strip().splitlines()
    assert len(err) == 1 and "methods.cmaes.kind" in err[0] and "did you mean" in err[0]


@pytest.mark.slow
def test_cells_run_on_a_dask_cluster(tmp_path):
    from distributed import LocalCluster

    (tmp_path / "one.yml").write_text(TINY.replace("seeds: 2", "seeds: 1"), encoding="utf-8")
    config = load_bench_config(tmp_path / "one.yml")
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=False,
                      dashboard_address=":0") as cluster:
        result = run_bench(config, tmp_path / "out", dask=cluster.scheduler_address)
    assert (result["ran"], result["skipped"]) == (2, 0)
    local = run_bench(config, tmp_path / "local", workers=1)
    for cell in cells(config):
        a = json.loads((cell_folder(tmp_path / "out", cell) / "result.json").read_text())
        b = json.loads((cell_folder(tmp_path / "local", cell) / "result.json").read_text())
        assert a["best_fitness"] == b["best_fitness"]
        assert a["rescored_fitness"] == b["rescored_fitness"]
    assert local["ran"] == 2


def test_a_registered_optimizer_is_a_method(tmp_path):
    import bagel
    from bolero_app.bench.methods import run_method
    from bolero_data import graphs_dir
    from locomotion_env import LocomotionTask

    graph = bagel.load_graph(str(graphs_dir() / "easy4_cpg.yml"))
    task = LocomotionTask({"MaxTime": 700, "EvaluationCountdown": 500}, nthread=0)
    trace = run_method("optimizer:xnes_optimizer", 4, graph, task, 3, 2,
                       optimizer_options={"variance": 1e-4})
    assert trace.method == "optimizer:xnes_optimizer" and len(trace.fitness) == 3
    assert len(set(trace.fitness)) == 3  # three different samples, each scored


@pytest.mark.parametrize(("old", "new", "where"), [
    ("  fixed: {kind: sabre_fixed}", "  fixed: 3", "methods.fixed: expected a mapping"),
    ("  fixed: {kind: sabre_fixed}", "  fixed: {kind: sabre_fixed, sabre: 1}",
     "methods.fixed.sabre: expected a mapping"),
    ("  episodes: 2", "  episodes: two", "held_out.episodes: expected an integer"),
    ("  episodes: 2", "  episods: 2", "held_out.episods: unknown key (did you mean 'episodes'"),
    ("{start_pose_noise: 0.05}", "{jitter: 1}", "held_out.perturbations: unknown perturbation"),
    ("budget: 4", "budget: 0", "budget: expected an integer >= 1"),
    ("graph: easy4_cpg.yml", "graph: nosuch.yml", "problems.short.graph: no graph file"),
])
def test_bad_values_are_errors_at_their_key(tmp_path, old, new, where):
    bad = tmp_path / "bad.yml"
    bad.write_text(TINY.replace(old, new), encoding="utf-8")
    with pytest.raises(ConfigError) as err:
        load_bench_config(bad)
    assert str(err.value).startswith(f"{bad}:") and where in str(err.value)
