"""Evaluations each optimizer needs to reach a regret of 1e-8 on BBOB functions.

Functions: Sphere (f1), Ellipsoidal (f2), Rosenbrock (f8) and Rastrigin (f3) in
2, 10 and 20 dimensions (bolero_core's seeded instances). Every optimizer starts
at the origin with step size 2 (variance 4) and runs until the target or the
budget (``--budget-factor`` times the dimension) is reached. The baseline is
pycma called directly (``cma.CMAEvolutionStrategy``, same start, same step
size), measured in the same run; nevergrad's CMA joins when nevergrad is
installed (``pip install pybolero[bench]``). The table gives the evaluations to
the target and their ratio to pycma's; a failed run shows the best regret it
reached. A PNG shows the best regret over the evaluations.

Run: ``python benchmarks/bench_optimizers.py [--quick] [--out DIR]``
(default output folder: ``benchmarks/results/`` beside this script).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from collections.abc import Callable
from pathlib import Path

# one BLAS thread: on a shared, loaded machine multi-threaded BLAS makes the small
# linear algebra of the optimizers up to 75 times slower (must precede numpy's import)
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from bolero_core.environment.bbob import FUNCTIONS  # noqa: E402
from bolero_core.optimizer import (  # noqa: E402
    ACMESOptimizer,
    BIPOPCMAESOptimizer,
    CEMOptimizer,
    CMAESOptimizer,
    IPOPCMAESOptimizer,
    RandomOptimizer,
    REPSOptimizer,
    XNESOptimizer,
)

TARGET = 1e-8
VARIANCE = 4.0
BASELINE = "pycma (direct)"

# name -> factory(n_dims, seed) of a bolero_core optimizer
OPTIMIZERS: dict[str, Callable[[int, int], object]] = {
    "CMA-ES": lambda d, s: CMAESOptimizer(variance=VARIANCE, random_state=s),
    "active CMA-ES": lambda d, s: CMAESOptimizer(variance=VARIANCE, active=True, random_state=s),
    "IPOP-CMA-ES": lambda d, s: IPOPCMAESOptimizer(variance=VARIANCE, random_state=s),
    "BIPOP-CMA-ES": lambda d, s: BIPOPCMAESOptimizer(variance=VARIANCE, random_state=s),
    "ACM-ES": lambda d, s: ACMESOptimizer(variance=VARIANCE, random_state=s),
    "xNES": lambda d, s: XNESOptimizer(variance=VARIANCE, random_state=s),
    "REPS": lambda d, s: REPSOptimizer(variance=VARIANCE, random_state=s),
    "CEM": lambda d, s: CEMOptimizer(variance=VARIANCE, extra_noise=1e-3, random_state=s),
    "Random": lambda d, s: RandomOptimizer(covariance=np.full(d, VARIANCE), random_state=s),
}
# optimizers too slow in Python for high dimensions: name -> largest dimension run
MAX_DIMS = {"ACM-ES": 10}


class Recorder:
    """Objective wrapper that counts evaluations and keeps the best regret curve."""

    def __init__(self, function, budget: int) -> None:
        self.function = function
        self.budget = budget
        self.n_evals = 0
        self.best = math.inf
        self.hit: int | None = None
        self.curve: list[tuple[int, float]] = []

    def regret(self, x) -> float:
        value = self.function.f_opt - self.function.feedback(np.asarray(x, dtype=float))
        self.n_evals += 1
        if value < self.best:
            self.best = value
            self.curve.append((self.n_evals, max(value, 1e-12)))
            if value <= TARGET and self.hit is None:
                self.hit = self.n_evals
        return value

    @property
    def done(self) -> bool:
        return self.hit is not None or self.n_evals >= self.budget


def run_bolero(factory, function, n_dims: int, budget: int, seed: int) -> Recorder:
    rec = Recorder(function, budget)
    opt = factory(n_dims, seed)
    opt.init(n_dims)
    x = np.empty(n_dims)
    while not rec.done:
        opt.get_next_parameters(x)
        opt.set_evaluation_feedback(-rec.regret(x))
    return rec


def run_pycma(function, n_dims: int, budget: int, seed: int) -> Recorder:
    import cma

    rec = Recorder(function, budget)
    es = cma.CMAEvolutionStrategy(np.zeros(n_dims), math.sqrt(VARIANCE),
                                  {"seed": seed + 1, "verbose": -9, "verb_log": 0,
                                   "verb_disp": 0, "maxiter": np.inf})
    while not rec.done:
        X = es.ask()
        values = []
        for x in X:
            values.append(rec.regret(x))
            if rec.done:
                break
        if len(values) < len(X):
            break
        es.tell(X, values)
    return rec


def run_nevergrad(function, n_dims: int, budget: int, seed: int) -> Recorder:
    import nevergrad as ng

    rec = Recorder(function, budget)
    param = ng.p.Array(init=np.zeros(n_dims)).set_mutation(sigma=math.sqrt(VARIANCE))
    param.random_state = np.random.RandomState(seed)
    opt = ng.optimizers.registry["CMA"](parametrization=param, budget=budget)
    while not rec.done:
        cand = opt.ask()
        opt.tell(cand, rec.regret(cand.value))
    return rec


def nevergrad_available() -> bool:
    try:
        import nevergrad  # noqa: F401
    except ImportError:
        return False
    return True


def cell(rec: Recorder | None) -> str:
    if rec is None:
        return "skipped"
    if rec.hit is not None:
        return str(rec.hit)
    return f"fail ({rec.best:.0e})"


def ratio(rec: Recorder | None, base: Recorder) -> str:
    if rec is None or rec.hit is None or base.hit is None:
        return ""
    return f"{rec.hit / base.hit:.2f}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dims", type=int, nargs="+", default=[2, 10, 20])
    parser.add_argument("--functions", nargs="+",
                        default=["Sphere", "Ellipsoidal", "Rosenbrock", "Rastrigin"])
    parser.add_argument("--optimizers", nargs="+", default=list(OPTIMIZERS))
    parser.add_argument("--budget-factor", type=int, default=2000,
                        help="budget = factor * dimension evaluations")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--quick", action="store_true",
                        help="2 and 10 dimensions, budget 500 * D")
    parser.add_argument("--out", type=Path, default=Path(__file__).parent / "results")
    args = parser.parse_args(argv)
    if args.quick:
        args.dims, args.budget_factor = [2, 10], 500
    unknown = sorted(set(args.optimizers) - set(OPTIMIZERS))
    if unknown:
        parser.error(f"unknown optimizers {unknown}; choose from {list(OPTIMIZERS)}")

    import cma  # noqa: F401  (imported here so its import time is not measured)

    runners: dict[str, Callable] = {BASELINE: run_pycma}
    if nevergrad_available():
        runners["nevergrad CMA"] = run_nevergrad
    else:
        print("nevergrad not installed (pip install pybolero[bench]): its column is left out",
              file=sys.stderr)
    names = list(runners) + args.optimizers
    results: dict[tuple[str, int], dict[str, Recorder | None]] = {}
    seconds: dict[str, float] = dict.fromkeys(names, 0.0)
    for fname in args.functions:
        for d in args.dims:
            budget = args.budget_factor * d
            row: dict[str, Recorder | None] = {}
            for name in names:
                if d > MAX_DIMS.get(name, d):
                    row[name] = None
                    continue
                function = FUNCTIONS[fname](args.seed, d)
                t0 = time.perf_counter()
                if name in runners:
                    row[name] = runners[name](function, d, budget, args.seed)
                else:
                    row[name] = run_bolero(OPTIMIZERS[name], function, d, budget, args.seed)
                seconds[name] += time.perf_counter() - t0
            results[(fname, d)] = row
            print(f"{fname:>11} {d:>2}-D: " + ", ".join(f"{n}={cell(r)}" for n, r in row.items()),
                  file=sys.stderr, flush=True)

    print_table(results, names)
    print("\nwall-clock seconds per optimizer (whole run): "
          + ", ".join(f"{n} {s:.1f}" for n, s in seconds.items()))
    args.out.mkdir(parents=True, exist_ok=True)
    png = args.out / "bench_optimizers.png"
    plot(results, names, args.functions, args.dims, png)
    print(f"curves: {png}")
    return 0


def print_table(results, names) -> None:
    base_name = names[0]
    header = ["function", "D"] + [f"{n} (ratio)" if n != base_name else n for n in names]
    rows = []
    for (fname, d), row in results.items():
        base = row[base_name]
        cells = [fname, str(d)]
        for n in names:
            r = ratio(row[n], base)
            cells.append(cell(row[n]) + (f" ({r})" if r and n != base_name else ""))
        rows.append(cells)
    widths = [max(len(h), *(len(r[i]) for r in rows)) for i, h in enumerate(header)]
    print(f"\nevaluations to regret {TARGET:g} (ratio to {base_name} in the same run)")
    print(" | ".join(h.ljust(w) for h, w in zip(header, widths, strict=True)))
    print("-+-".join("-" * w for w in widths))
    for r in rows:
        print(" | ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)))


def plot(results, names, functions, dims, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(len(dims), len(functions), figsize=(4 * len(functions),
                                                                 3 * len(dims)), squeeze=False)
    # a fixed colour per optimizer, whichever runs are skipped in a panel
    colours = {n: plt.cm.tab10(i % 10) for i, n in enumerate(names)}
    styles = {n: "--" if n == BASELINE else ("-" if i < 10 else ":") for i, n in enumerate(names)}
    for j, fname in enumerate(functions):
        for i, d in enumerate(dims):
            ax = axes[i][j]
            for n in names:
                rec = results[(fname, d)][n]
                if rec is None or not rec.curve:
                    continue
                evals, regrets = zip(*rec.curve, strict=True)
                ax.step(list(evals) + [rec.n_evals], list(regrets) + [regrets[-1]],
                        where="post", label=n, color=colours[n],
                        lw=2 if n == BASELINE else 1, ls=styles[n])
            ax.set_yscale("log")
            ax.axhline(TARGET, color="k", ls=":", lw=0.8)
            ax.set_title(f"{fname}, {d}-D", fontsize=9)
            ax.set_xlabel("evaluations", fontsize=8)
            ax.set_ylabel("best regret", fontsize=8)
    handles = [plt.Line2D([], [], color=colours[n], ls=styles[n]) for n in names]
    fig.legend(handles, names, loc="lower center", ncol=min(len(names), 6), fontsize=7)
    fig.subplots_adjust(bottom=0.12)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(path, dpi=100)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
