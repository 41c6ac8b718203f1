"""Plots of a run's logs: the learning curve and the species over generations.

They read only the CSV files of a results folder (:mod:`bolero_app.evolution.layout`),
so they need neither MuJoCo nor SABRE. The gait plots, which simulate the best
graph, are in :mod:`bolero_app.evolution.episode_plots`.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from .figures import PlotError, new_figure, save_figure, set_title
from .layout import RunLayout, read_csv

if TYPE_CHECKING:
    from matplotlib.figure import Figure

__all__ = ["plot_learning_curve", "plot_species", "load_logbook"]


def _floats(rows: list[dict[str, str]], key: str) -> np.ndarray:
    out = []
    for r in rows:
        value = r.get(key, "")
        out.append(float(value) if value not in ("", None) else math.nan)
    return np.array(out, dtype=float)


def load_logbook(run: str | Path) -> dict[str, np.ndarray]:
    """Columns of ``RUN/logbook.csv`` as float arrays, one entry per generation.

    Raises
    ------
    RunError
        If the file is missing; PlotError if it has no rows yet.
    """
    rows = read_csv(RunLayout(Path(run)).logbook)
    if not rows:
        raise PlotError(f"{run}: the logbook is empty (no generation has finished)")
    return {key: _floats(rows, key) for key in rows[0]}


def plot_learning_curve(run: str | Path, path: str | Path | None = None) -> Figure:
    """Fitness (log scale) and the best individual's forward speed over the evaluations.

    Top: best so far, best and median of each generation. Bottom: mean forward speed
    of the best individual so far (m/s).
    """
    log = load_logbook(run)
    x = log["evals"]
    fig = new_figure(8.0, 6.0)
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=(2, 1))
    top.plot(x, log["best"], color="C0", linewidth=2, label="best so far", drawstyle="steps-post")
    top.plot(x, log["min"], color="C0", marker=".", linestyle="none", label="best of generation")
    top.plot(x, log["median"], color="C1", label="median of generation")
    values = np.concatenate([log["best"], log["median"]])
    values = values[np.isfinite(values) & (values > 0)]
    if values.size and values.max() / max(values.min(), 1e-12) > 20:
        top.set_yscale("log")
    top.set_ylabel("fitness (cost, minimised)")
    top.grid(True, which="both", alpha=0.3)
    top.legend(loc="upper right", fontsize="small")
    set_title(top, f"Learning curve of {Path(run).name}")
    speed = log.get("best_speed")
    if speed is not None and np.isfinite(speed).any():
        bottom.plot(x, speed, color="C2", drawstyle="steps-post")
        bottom.axhline(0.25, color="0.5", linestyle="--", linewidth=1, label="0.25 m/s")
        bottom.legend(loc="lower right", fontsize="small")
    bottom.set_ylabel("speed of best (m/s)")
    bottom.set_xlabel("evaluations")
    bottom.grid(True, alpha=0.3)
    if path is not None:
        save_figure(fig, path)
    return fig


def plot_species(run: str | Path, path: str | Path | None = None) -> Figure:
    """Species sizes over the generations (stacked), from ``RUN/species.csv``."""
    rows = read_csv(RunLayout(Path(run)).species)
    if not rows:
        raise PlotError(f"{run}: species.csv is empty (no generation has finished)")
    gens = sorted({int(r["generation"]) for r in rows})
    keys = sorted({int(r["species"]) for r in rows})
    col = {g: i for i, g in enumerate(gens)}
    sizes = np.zeros((len(keys), len(gens)))
    for r in rows:
        sizes[keys.index(int(r["species"])), col[int(r["generation"])]] = float(r["size"])
    fig = new_figure(8.0, 6.0)  # as the learning curve: the report shows them side by side
    ax = fig.subplots()
    ax.stackplot(gens, sizes, labels=[f"species {k}" for k in keys],
                 colors=[f"C{i % 10}" for i in range(len(keys))], alpha=0.85)
    ax.set_xlabel("generation")
    ax.set_ylabel("members")
    ax.set_xlim(gens[0], max(gens[-1], gens[0] + 1))
    ax.grid(True, alpha=0.3)
    if len(keys) <= 12:
        ax.legend(loc="upper left", fontsize="x-small", ncols=min(4, len(keys)))
    set_title(ax, f"Species of {Path(run).name} ({len(keys)} in all)")
    if path is not None:
        save_figure(fig, path)
    return fig
