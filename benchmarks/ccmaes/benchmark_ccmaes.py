"""Contextual CMA-ES versus C-REPS: the paper's Figure 7 (Abdolmaleki et al. 2017, Fig. 1).

20 parameters, 50 episodes per generation, affine context features, contexts
drawn uniformly from [1, 2)^d; the sphere with d = 2 over 200 generations and
Rosenbrock with d = 1 over 850 generations. Every (objective, algorithm, seed)
run is independent and runs in its own process.

Usage::

    python benchmarks/ccmaes/benchmark_ccmaes.py --out results/ccmaes --seeds 20

writes ``sphere_plot.png``, ``rosenbrock_plot.png`` and the raw returns
(``returns.npz``) to ``--out`` and prints the final average returns next to
BOLeRo's published ones.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from multiprocessing import get_context
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from objective import OBJECTIVES  # noqa: E402

N_PARAMS = 20
N_SAMPLES_PER_UPDATE = 50
CONTEXT_DIMS = {"sphere": 2, "rosenbrock": 1}
N_GENERATIONS = {"sphere": 200, "rosenbrock": 850}
ALGORITHMS = ("C-CMA-ES", "C-REPS")
# Read off BOLeRo's published plots (benchmarks/ccmaes/*_plot.png): average return
# of the last generation.
BOLERO_FINAL = {
    ("sphere", "C-CMA-ES"): "about -1e-5",
    ("sphere", "C-REPS"): "about -1e2",
    ("rosenbrock", "C-CMA-ES"): "-1e-2 to -1e-3",
    ("rosenbrock", "C-REPS"): "about -1e4",
}


def make_optimizer(algorithm: str, initial_params: np.ndarray, rng: np.random.Generator):
    """The optimizer with the settings of BOLeRo's benchmark."""
    from bolero_core.optimizer.ccmaes import CCMAESOptimizer
    from bolero_core.optimizer.creps import CREPSOptimizer

    common = dict(initial_params=initial_params, covariance=np.eye(N_PARAMS), variance=1.0,
                  n_samples_per_update=N_SAMPLES_PER_UPDATE, context_features="affine",
                  gamma=1e-10, random_state=rng)
    if algorithm == "C-CMA-ES":
        return CCMAESOptimizer(baseline_degree=2, **common)
    if algorithm == "C-REPS":
        return CREPSOptimizer(train_freq=N_SAMPLES_PER_UPDATE, epsilon=1.0, min_eta=1e-10,
                              **common)
    raise ValueError(f"unknown algorithm {algorithm!r}, use one of {ALGORITHMS}")


def run(task: tuple[str, str, int, int]) -> tuple[tuple[str, str, int], np.ndarray, float]:
    """One learning run; returns the return of every episode and the wall time (s)."""
    objective_name, algorithm, seed, n_generations = task
    start = time.perf_counter()
    rng = np.random.default_rng(seed)
    n_context_dims = CONTEXT_DIMS[objective_name]
    n_episodes = n_generations * N_SAMPLES_PER_UPDATE
    contexts = rng.random((n_episodes, n_context_dims)) + 1.0  # uniform on [1, 2)
    objective = OBJECTIVES[objective_name](rng, N_PARAMS, n_context_dims)
    optimizer = make_optimizer(algorithm, rng.standard_normal(N_PARAMS), rng)
    optimizer.init(N_PARAMS, n_context_dims)
    returns = np.empty(n_episodes)
    params = np.empty(N_PARAMS)
    for i in range(n_episodes):
        optimizer.set_context(contexts[i])
        optimizer.get_next_parameters(params)
        returns[i] = objective.feedback(params, contexts[i])
        optimizer.set_evaluation_feedback(np.array([returns[i]]))
    return (objective_name, algorithm, seed), returns, time.perf_counter() - start


def per_generation(returns: np.ndarray) -> np.ndarray:
    """Average return of each generation, shape (n_seeds, n_generations)."""
    n_seeds, n_episodes = returns.shape
    return returns.reshape(n_seeds, n_episodes // N_SAMPLES_PER_UPDATE, -1).mean(axis=2)


def plot(objective_name: str, curves: dict[str, np.ndarray], filename: Path) -> None:
    """Mean +- std over seeds of -log10(-average return), as in BOLeRo's plots, and each seed."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 4))
    for algorithm, generations in curves.items():
        mean, std = generations.mean(axis=0), generations.std(axis=0)
        m_log = -np.log10(-mean)
        l_log = -np.log10(-(mean - std))
        x = np.arange(1, len(mean) + 1)
        line, = ax.plot(x, m_log, lw=2, label=f"{algorithm} (mean of {len(generations)} seeds)")
        # symmetric band in log space, as BOLeRo draws it
        ax.fill_between(x, l_log, 2 * m_log - l_log, alpha=0.25, color=line.get_color())
        for seed_curve in generations:  # each seed, thin
            ax.plot(x, -np.log10(-seed_curve), lw=0.4, alpha=0.5, color=line.get_color())
    m_logs = np.concatenate([-np.log10(-g).ravel() for g in curves.values()])
    low, high = int(np.floor(m_logs.min())), int(np.ceil(m_logs.max()))
    ticks = range(low, high + 1)
    ax.set_yticks(list(ticks), [f"$-10^{{{-t}}}$" for t in ticks])
    ax.set_xlabel("Generation (50 episodes)")
    ax.set_ylabel("Average return")
    ax.set_title(f"{objective_name}, {N_PARAMS} parameters, "
                 f"{CONTEXT_DIMS[objective_name]}-D context")
    ax.set_xlim(0, generations.shape[1])
    ax.legend(loc="lower right")
    fig.tight_layout()
    fig.savefig(filename, dpi=120)
    plt.close(fig)


def replot(out: Path) -> None:
    """Redraw the plots from the ``returns.npz`` of an earlier run in ``out``."""
    arrays = np.load(out / "returns.npz")
    for name in N_GENERATIONS:
        if f"{name}/{ALGORITHMS[0]}" in arrays:
            curves = {a: per_generation(arrays[f"{name}/{a}"]) for a in ALGORITHMS}
            plot(name, curves, out / f"{name}_plot.png")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--out", type=Path, default=Path("results/ccmaes"),
                        help="folder for the plots and raw returns (default: results/ccmaes)")
    parser.add_argument("--seeds", type=int, default=20, help="runs per algorithm (default 20)")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1,
                        help="worker processes (default: all cores)")
    parser.add_argument("--objectives", nargs="+", default=list(N_GENERATIONS),
                        choices=list(N_GENERATIONS))
    parser.add_argument("--generation-fraction", type=float, default=1.0,
                        help="run only this fraction of the generations (a quick look)")
    parser.add_argument("--replot", action="store_true",
                        help="only redraw the plots from the returns.npz in --out")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    if args.replot:
        replot(args.out)
        return 0

    tasks = [(name, algorithm, seed, max(1, int(N_GENERATIONS[name] * args.generation_fraction)))
             for name in args.objectives for algorithm in ALGORITHMS for seed in range(args.seeds)]
    # longest runs first so that the pool stays busy
    tasks.sort(key=lambda t: -t[3])
    returns: dict[tuple[str, str], dict[int, np.ndarray]] = {}
    seconds: dict[tuple[str, str], list[float]] = {}
    start = time.perf_counter()
    with get_context("spawn").Pool(args.jobs) as pool:
        for (name, algorithm, seed), r, wall in pool.imap_unordered(run, tasks):
            returns.setdefault((name, algorithm), {})[seed] = r
            seconds.setdefault((name, algorithm), []).append(wall)
            print(f"  {name:10s} {algorithm:8s} seed {seed:2d}: final generation "
                  f"{r[-N_SAMPLES_PER_UPDATE:].mean():.3e} ({wall:.0f} s)", flush=True)
    total = time.perf_counter() - start

    arrays = {f"{name}/{algorithm}": np.stack([runs[s] for s in sorted(runs)])
              for (name, algorithm), runs in returns.items()}
    np.savez_compressed(args.out / "returns.npz", **arrays)

    print(f"\n{args.seeds} seeds per algorithm, {args.jobs} processes, {total:.0f} s in total")
    print(f"{'objective':10s} {'algorithm':9s} {'gens':>5s} {'final mean':>11s} "
          f"{'median':>10s} {'worst':>10s} {'best':>10s} {'s/run':>6s}  BOLeRo")
    for name in args.objectives:
        curves = {}
        finals = {}
        for algorithm in ALGORITHMS:
            generations = per_generation(arrays[f"{name}/{algorithm}"])
            curves[algorithm] = generations
            final = generations[:, -1]
            finals[algorithm] = final.mean()
            print(f"{name:10s} {algorithm:9s} {generations.shape[1]:5d} {final.mean():11.3e} "
                  f"{np.median(final):10.3e} {final.min():10.3e} {final.max():10.3e} "
                  f"{np.mean(seconds[(name, algorithm)]):6.1f}  {BOLERO_FINAL[(name, algorithm)]}")
        ratio = finals["C-REPS"] / finals["C-CMA-ES"]
        print(f"{name:10s} cost ratio C-REPS / C-CMA-ES (baseline) in the last generation: "
              f"{ratio:.3g}")
        plot(name, curves, args.out / f"{name}_plot.png")
    print(f"plots written to {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
