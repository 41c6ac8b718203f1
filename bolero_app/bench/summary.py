"""The results folder of a benchmark suite, from its finished cells.

- ``evaluations.csv``: every evaluation of every cell (problem, method, seed first);
- ``summary.csv`` and ``summary.md``: per problem and method, the median and IQR over
  seeds of the best (selection) fitness and of the re-scored fitness on the held-out
  perturbations, the evaluations to the first walk (>= 0.25 m/s without collision) with
  how many seeds walked, and the two-sided Mann-Whitney U p-value
  (``scipy.stats.mannwhitneyu``) of the re-scored and of the best fitness against CMA-ES
  (the method of kind ``cmaes``) on the same problem;
- ``learning_curves_<problem>.png``: best-so-far fitness against evaluations, median and
  inter-quartile band over seeds.
"""

from __future__ import annotations

import csv
import json
import math
from pathlib import Path
from typing import Any

import numpy as np

from .cells import DONE, cell_folder, cells
from .config import BenchConfig

__all__ = ["write_summary", "summary_rows", "median_iqr"]


def median_iqr(values: list[float]) -> tuple[float, float]:
    """Median and inter-quartile range (NaN for no values)."""
    v = np.asarray([x for x in values if x is not None], dtype=float)
    if v.size == 0:
        return math.nan, math.nan
    q1, med, q3 = np.percentile(v, [25, 50, 75])
    return float(med), float(q3 - q1)


def _p_value(a: list[float], b: list[float]) -> float:
    from scipy.stats import mannwhitneyu

    if len(a) < 1 or len(b) < 1:
        return math.nan
    return float(mannwhitneyu(a, b, alternative="two-sided").pvalue)


def _results(config: BenchConfig, out: Path) -> list[dict[str, Any]]:
    rows = []
    for cell in cells(config):
        folder = cell_folder(out, cell)
        if (folder / DONE).is_file():
            rows.append(json.loads((folder / "result.json").read_text(encoding="utf-8")))
    return rows


def summary_rows(config: BenchConfig, out: Path) -> list[dict[str, Any]]:
    """One row per problem and method (see the module docstring)."""
    results = _results(config, out)
    rows = []
    for problem in config.problems:
        mine = [r for r in results if r["problem"] == problem.name]
        base = next((m.name for m in config.methods if m.kind == "cmaes"), None)
        base_rows = [r for r in mine if r["method"] == base]
        for method in config.methods:
            group = [r for r in mine if r["method"] == method.name]
            if not group:
                continue
            best, best_iqr = median_iqr([r["best_fitness"] for r in group])
            rescored, rescored_iqr = median_iqr([r["rescored_fitness"] for r in group])
            walked = [r["evals_to_walk"] for r in group if r["evals_to_walk"] is not None]
            # a seed that never walked counts as later than any that did
            to_walk = (float(np.median([r["evals_to_walk"] if r["evals_to_walk"] is not None
                                        else math.inf for r in group]))
                       if 2 * len(walked) > len(group) else math.nan)
            other = base is not None and method.name != base and base_rows
            rows.append({
                "problem": problem.name, "method": method.name, "seeds": len(group),
                "best_median": best, "best_iqr": best_iqr,
                "rescored_median": rescored, "rescored_iqr": rescored_iqr,
                "evals_to_walk_median": to_walk, "walked": f"{len(walked)}/{len(group)}",
                "p_rescored_vs_cmaes": _p_value([r["rescored_fitness"] for r in group],
                                                [r["rescored_fitness"] for r in base_rows])
                if other else math.nan,
                "p_best_vs_cmaes": _p_value([r["best_fitness"] for r in group],
                                            [r["best_fitness"] for r in base_rows])
                if other else math.nan})
    return rows


def _fmt(x: Any) -> str:
    if isinstance(x, float):
        return "-" if not math.isfinite(x) else (f"{x:.3g}" if abs(x) < 0.01 or abs(x) >= 1e4
                                                 else f"{x:.3f}")
    return str(x)


def _curves(config: BenchConfig, out: Path) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    for problem in config.problems:
        fig, ax = plt.subplots(figsize=(8, 5))
        for method in config.methods:
            curves = []
            for seed in config.seeds:
                folder = cell_folder(out, (problem, method, seed))
                if (folder / DONE).is_file():
                    with open(folder / "evaluations.csv", newline="", encoding="utf-8") as fh:
                        curves.append([float(r["best_fitness"]) for r in csv.DictReader(fh)])
            if not curves:
                continue
            n = min(len(c) for c in curves)
            y = np.log10(np.array([c[:n] for c in curves]))
            q1, med, q3 = np.percentile(y, [25, 50, 75], axis=0)
            x = np.arange(1, n + 1)
            ax.plot(x, 10 ** med, label=f"{method.name} (median of {len(curves)})")
            ax.fill_between(x, 10 ** q1, 10 ** q3, alpha=0.25)
        ax.set_yscale("log")
        ax.set_xlabel("evaluations")
        ax.set_ylabel("best fitness so far (minimised)")
        ax.set_title(f"{problem.name}: median and inter-quartile band over seeds")
        ax.legend()
        path = out / f"learning_curves_{problem.name}.png"
        fig.savefig(path, dpi=100, bbox_inches="tight")
        plt.close(fig)
        files.append(path)
    return files


def write_summary(config: BenchConfig, out: str | Path) -> list[Path]:
    """Write ``evaluations.csv``, ``summary.csv``, ``summary.md`` and the learning curves."""
    out = Path(out)
    with open(out / "evaluations.csv", "w", newline="", encoding="utf-8") as fh:
        w = None
        for cell in cells(config):
            folder = cell_folder(out, cell)
            if not (folder / DONE).is_file():
                continue
            with open(folder / "evaluations.csv", newline="", encoding="utf-8") as src:
                for r in csv.DictReader(src):
                    row = {"problem": cell[0].name, "method": cell[1].name, "seed": cell[2], **r}
                    if w is None:
                        w = csv.DictWriter(fh, fieldnames=list(row))
                        w.writeheader()
                    w.writerow(row)
    rows = summary_rows(config, out)
    cols = ["problem", "method", "seeds", "best_median", "best_iqr", "rescored_median",
            "rescored_iqr", "evals_to_walk_median", "walked", "p_rescored_vs_cmaes",
            "p_best_vs_cmaes"]
    with open(out / "summary.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=cols)
        w.writeheader()
        w.writerows(rows)
    h = config.held_out
    lines = [f"Benchmark {config.source}: {len(config.seeds)} seeds, {config.budget} "
             f"evaluations per cell; re-scored: the best individual's {h.aggregate} over "
             f"{h.episodes} held-out episodes ({h.perturbations}, seed {h.seed}); p: "
             "two-sided Mann-Whitney U against CMA-ES.", "",
             "| problem | method | seeds | best fitness median (IQR) | re-scored median (IQR) "
             "| evals to walk (walked) | p re-scored | p best |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['problem']} | {r['method']} | {r['seeds']} | "
                     f"{_fmt(r['best_median'])} ({_fmt(r['best_iqr'])}) | "
                     f"{_fmt(r['rescored_median'])} ({_fmt(r['rescored_iqr'])}) | "
                     f"{_fmt(r['evals_to_walk_median'])} ({r['walked']}) | "
                     f"{_fmt(r['p_rescored_vs_cmaes'])} | {_fmt(r['p_best_vs_cmaes'])} |")
    (out / "summary.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    return [out / "evaluations.csv", out / "summary.csv", out / "summary.md",
            *_curves(config, out)]
