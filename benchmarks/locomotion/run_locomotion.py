"""Locomotion benchmark: SABRE, fixed-structure SABRE and CMA-ES on the paper's fitness.

Every method starts from the default EASY4 trot (``graphs/easy4_cpg.yml``) and gets
the same number of evaluations per seed; all are scored by the paper's fitness
(equations 1 to 3, 30 s episodes, first second unscored). Written to ``--out``:

- ``table.md`` / ``table.csv``: per run and the median per method: evaluations and
  wall time until the best-so-far individual first walks (>= 0.25 m/s mean forward
  speed over the scored window, no collision), final best fitness and its terms,
  mean speed, forward distance in 20 s; the ratio of each method's median best
  fitness to CMA-ES's (the baseline of this run);
- ``learning_curves.png``: best-so-far fitness against evaluations (median and the
  range over seeds);
- ``best_gait.png`` and ``best_sideview.png`` (the paper's Figure 6) of the overall best;
- ``robustness.md`` / ``robustness.csv``: the overall best re-evaluated with ground
  friction 0.7 and 0.9, a 10 % heavier torso and noisy start poses;
- ``runs/``: one CSV per run (every evaluation) and each run's best graph;
- ``metadata.json``: every package's version, the machine and the command, as for
  ``bolero evolve``.

Full version (6 to 9 minutes per run on a quiet 2-core machine; docs/results.md)::

    python benchmarks/locomotion/run_locomotion.py --seeds 3 --budget-evals 2000 --population 20

Runs are interleaved by seed (seed 0 of every method, then seed 1, ...) so that a
change of machine load affects every method alike.

``bolero bench benchmarks/locomotion/compare.yml`` runs these defaults as a resumable
suite with rank tests and held-out re-scoring (docs/bench.md); the figures and the
robustness check here remain this script's.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from methods import METHODS, Trace, run_method, save_trace  # noqa: E402

LABELS = {"sabre": "SABRE (structure + parameters)", "sabre_fixed": "SABRE, fixed structure",
          "cmaes": "CMA-ES, fixed graph"}
TERMS = ("f_s", "f_t1", "f_t2", "theta", "rho", "p_x")


def _seeds(text: str) -> list[int]:
    """``3`` means seeds 0, 1, 2; ``4,7`` means those seeds."""
    if "," in text:
        return [int(s) for s in text.split(",") if s.strip()]
    n = int(text)
    if n < 1:
        raise argparse.ArgumentTypeError(f"--seeds needs at least 1 seed, got {n}")
    return list(range(n))


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--seeds", type=_seeds, default=[0, 1, 2], help="count, or comma list")
    p.add_argument("--budget-evals", type=int, default=2000, help="evaluations per run")
    p.add_argument("--population", type=int, default=20,
                   help="SABRE population and CMA-ES samples per update")
    p.add_argument("--sigma", type=float, default=0.002,
                   help="initial step size, fraction of each parameter's range, for SABRE "
                        "and CMA-ES (default 0.002: the tuned default gait sits in a fitness "
                        "valley about 1e-3 of each range wide)")
    p.add_argument("--methods", default=",".join(METHODS), help="comma list of " + ", ".join(METHODS))
    p.add_argument("--sabre", action="append", default=[], metavar="KEY=VALUE",
                   help="override a SABRE configuration key (dotted, e.g. "
                        "selection.tournament_size=2; the value is read as YAML); repeatable")
    p.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="rollout threads")
    p.add_argument("--graph", default=None, help="initial graph (default: shipped easy4_cpg.yml)")
    p.add_argument("--max-time-ms", type=float, default=30000.0, help="episode length (ms)")
    p.add_argument("--distance-seconds", type=float, default=20.0,
                   help="simulated time of the distance column (s)")
    p.add_argument("--noise-seeds", type=int, default=5, help="start poses in the robustness check")
    p.add_argument("--no-robustness", action="store_true", help="skip the robustness check")
    p.add_argument("--no-plots", action="store_true", help="skip the images")
    p.add_argument("--out", type=Path, default=Path("results/locomotion"))
    args = p.parse_args(argv)
    args.methods = [m.strip() for m in args.methods.split(",") if m.strip()]
    args.sabre_overrides = {}
    for item in args.sabre:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            p.error(f"--sabre needs KEY=VALUE, got {item!r}")
        args.sabre_overrides[key.strip()] = yaml.safe_load(value)
    bad = [m for m in args.methods if m not in METHODS]
    if bad:
        p.error(f"unknown method {bad[0]!r}; use {', '.join(METHODS)}")
    if args.budget_evals < 1 or args.population < 2:
        p.error("--budget-evals must be >= 1 and --population >= 2")
    return args


def _fmt(x, digits: int = 3) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "-"
    if isinstance(x, int):
        return str(x)
    return f"{x:.{digits}g}" if abs(x) >= 1000 else f"{x:.{digits}f}"


def run_rows(traces: list[Trace], dist20: dict, rescored: dict) -> list[dict]:
    rows = []
    for t in traces:
        m = t.best_metrics
        r = rescored.get((t.method, t.seed), {})
        rows.append({"method": t.method, "seed": t.seed, "evals": len(t.fitness),
                     "wall_s": t.elapsed[-1] if t.elapsed else math.nan,
                     "evals_to_walk": t.evals_to_walk, "time_to_walk_s": t.time_to_walk,
                     "evals_to_any_walk": t.evals_to_any_walk,
                     "time_to_any_walk_s": t.time_to_any_walk,
                     "walker_fitness": t.walker_fitness,
                     "walker_speed": float(t.walker_metrics.get("mean_speed", math.nan)),
                     "fitness": t.best_fitness,
                     **{k: float(m.get(k, math.nan)) for k in TERMS},
                     "mean_speed": float(m.get("mean_speed", math.nan)),
                     "dist_20s": dist20.get((t.method, t.seed), math.nan),
                     "collided": bool(m.get("collided")),
                     "rescored_fitness": r.get("fitness", math.nan),
                     "rescored_speed": r.get("mean_speed", math.nan)})
    return rows


def median_rows(rows: list[dict], methods: list[str]) -> list[dict]:
    out = []
    for method in methods:
        group = [r for r in rows if r["method"] == method]
        if not group:
            continue
        med = {"method": method, "seed": "median"}
        for key in ("evals", "wall_s", "fitness", *TERMS, "mean_speed", "dist_20s",
                    "walker_fitness", "walker_speed", "rescored_fitness", "rescored_speed"):
            med[key] = float(np.nanmedian([r[key] for r in group]))
        for key in ("evals_to_walk", "time_to_walk_s", "evals_to_any_walk", "time_to_any_walk_s"):
            vals = [r[key] for r in group]
            # a run that never walked counts as "later than any that did"
            reached = [v for v in vals if v is not None]
            med[key] = (float(np.median([v if v is not None else math.inf for v in vals]))
                        if len(reached) * 2 > len(vals) else None)
            med[key + "_reached"] = f"{len(reached)}/{len(vals)}"
        med["collided"] = sum(r["collided"] for r in group)
        out.append(med)
    base = next((m["fitness"] for m in out if m["method"] == "cmaes"), None)
    for m in out:
        m["ratio_to_cmaes"] = m["fitness"] / base if base else math.nan
    return out


COLUMNS = ("method", "seed", "evals", "wall_s", "evals_to_walk", "time_to_walk_s",
           "evals_to_any_walk", "time_to_any_walk_s", "fitness", *TERMS, "mean_speed",
           "dist_20s", "collided", "walker_fitness", "walker_speed", "rescored_fitness",
           "rescored_speed")


def write_table(rows: list[dict], medians: list[dict], out: Path, header: str) -> str:
    with open(out / "table.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=[*COLUMNS, "ratio_to_cmaes"], extrasaction="ignore")
        w.writeheader()
        for r in rows + medians:
            w.writerow({k: ("" if v is None else v) for k, v in r.items()})
    names = {"evals_to_walk": "evals to 0.25 m/s", "time_to_walk_s": "time to 0.25 m/s (s)",
             "evals_to_any_walk": "evals to any walker",
             "time_to_any_walk_s": "time to any walker (s)",
             "walker_fitness": "best walker fitness", "walker_speed": "best walker speed",
             "rescored_fitness": "re-scored fitness", "rescored_speed": "re-scored speed",
             "fitness": "best fitness", "mean_speed": "speed (m/s)", "dist_20s": "p_x in 20 s (m)",
             "wall_s": "wall (s)", "collided": "collided"}
    cols = list(COLUMNS)
    lines = [header, "", "| " + " | ".join(names.get(c, c) for c in cols) + " |",
             "|" + "---|" * len(cols)]
    for r in rows:
        lines.append("| " + " | ".join(_fmt(r[c]) if c not in ("method", "seed", "collided")
                                      else str(r[c]) for c in cols) + " |")
    lines += ["", "Median over seeds (evals/time to 0.25 m/s: median with a run that never "
              "walked counted as never; `reached` = runs that walked; \"walker\": the best "
              "individual that walks at 0.25 m/s without a collision; \"re-scored\": the "
              "best individual's median over start poses with 0.05 rad of noise per joint):",
              "",
              "| method | best fitness | ratio to CMA-ES | f_s | f_t1 | f_t2 | speed (m/s) | "
              "p_x in 20 s (m) | evals to 0.25 m/s (reached) | time to 0.25 m/s (s) | "
              "evals to any walker | best walker fitness | best walker speed (m/s) | "
              "re-scored fitness | re-scored speed (m/s) |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for m in medians:
        lines.append(f"| {LABELS[m['method']]} | {_fmt(m['fitness'])} | {_fmt(m['ratio_to_cmaes'])} | "
                     f"{_fmt(m['f_s'])} | {_fmt(m['f_t1'])} | {_fmt(m['f_t2'])} | "
                     f"{_fmt(m['mean_speed'])} | {_fmt(m['dist_20s'])} | "
                     f"{_fmt(m['evals_to_walk'])} ({m['evals_to_walk_reached']}) | "
                     f"{_fmt(m['time_to_walk_s'], 1)} | {_fmt(m['evals_to_any_walk'])} | "
                     f"{_fmt(m['walker_fitness'])} | {_fmt(m['walker_speed'])} | "
                     f"{_fmt(m['rescored_fitness'])} | {_fmt(m['rescored_speed'])} |")
    text = "\n".join(lines) + "\n"
    (out / "table.md").write_text(text, encoding="utf-8")
    return text


def plot_curves(traces: list[Trace], methods: list[str], path: Path) -> None:
    from bolero_app.evolution.figures import new_figure, save_figure

    fig = new_figure(7.0, 4.2)
    ax = fig.add_subplot()
    for k, method in enumerate(methods):
        group = [t for t in traces if t.method == method and t.fitness]
        if not group:
            continue
        n = min(len(t.fitness) for t in group)
        curves = np.array([t.best_so_far()[:n] for t in group])
        x = np.arange(1, n + 1)
        color = f"C{k}"
        ax.plot(x, np.median(curves, axis=0), color=color, label=f"{LABELS[method]} (median)")
        if len(group) > 1:
            ax.fill_between(x, curves.min(axis=0), curves.max(axis=0), color=color, alpha=0.2,
                            linewidth=0)
    # collisions score 1e8 - t; show the walking range and leave those off the chart
    walking = [f for t in traces for f in t.best_so_far() if f < 1e6]
    if walking:
        lo, hi = min(walking), max(walking)
        pad = 0.05 * (hi - lo) + 1e-3 * abs(hi)
        ax.set_ylim(lo - pad, hi + pad)
        ax.text(0.99, 0.01, "collisions (fitness 1e8 - t) are above the chart", ha="right",
                va="bottom", fontsize=7, transform=ax.transAxes)
    ax.set_xlabel("evaluations")
    ax.set_ylabel("best paper fitness so far (lower is better)")
    ax.set_title(f"EASY4 locomotion, {len({t.seed for t in traces})} seeds (band: min to max)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    save_figure(fig, path, dpi=90)


def gait_plots(graph, out: Path, label: str, config) -> list[Path]:
    """Gait diagram and side view of ``graph``; skipped with a message if unavailable."""
    try:
        from bolero_app.evolution.episode_plots import plot_gait, plot_sideview
        from locomotion_env.episode_record import record_episode
    except ImportError as exc:
        print(f"gait plots skipped: {exc}")
        return []
    record = record_episode(graph, config, label=label)
    paths = [out / "best_gait.png", out / "best_sideview.png"]
    plot_gait(record, paths[0])
    plot_sideview(record, paths[1])
    return paths


def distance_in(graphs: dict, seconds: float, task_cls, workers: int) -> dict:
    """Forward distance p_x (m) of each graph after ``seconds`` of simulation."""
    from locomotion_env import EnvConfig

    cfg = EnvConfig().replace(MaxTime=seconds * 1000.0)
    task = task_cls(cfg, nthread=workers)
    keys = list(graphs)
    res = task.evaluate_batch([graphs[k] for k in keys], [0] * len(keys))
    task.close()
    return {k: float(r.metrics.get("p_x", math.nan)) for k, r in zip(keys, res, strict=True)}


def rescore(graphs: dict, config, task_cls, workers: int, noise: float, n: int) -> dict:
    """Median fitness and speed of each graph over ``n`` start poses with ``noise`` rad.

    The searches score every candidate on one deterministic episode, so a best
    individual may owe part of its fitness to that one start; this is the check.
    """
    cfg = config.replace(StartPoseNoise=noise)
    task = task_cls(cfg, nthread=workers)
    keys = list(graphs)
    seeds = list(range(1, n + 1))
    res = task.evaluate_batch([graphs[k] for k in keys for _ in seeds], seeds * len(keys))
    task.close()
    out = {}
    for i, k in enumerate(keys):
        part = res[i * n:(i + 1) * n]
        out[k] = {"fitness": float(np.median([r.fitness for r in part])),
                  "mean_speed": float(np.median([r.metrics.get("mean_speed", math.nan)
                                                 for r in part]))}
    return out


def robustness(graphs: dict, out: Path, noise_seeds: int, config) -> str:
    """Re-evaluate each ``{label: graph}`` under the issue's changes; one table each."""
    from locomotion_env.robustness import default_perturbations, evaluate_robustness, summarise

    all_rows, lines = [], []
    for label, graph in graphs.items():
        rows = evaluate_robustness(graph, config, default_perturbations(noise_seeds))
        all_rows += [{"graph": label, **r} for r in rows]
        lines += [f"{label}:", "",
                  "| condition | episodes | collisions | speed min / median / max (m/s) | "
                  "fitness min / median / max |", "|---|---|---|---|---|"]
        for s in summarise(rows):
            lines.append(f"| {s['perturbation']} | {s['n']} | {s['collisions']} | "
                         f"{s['speed_min']:.3f} / {s['speed_median']:.3f} / "
                         f"{s['speed_max']:.3f} | {_fmt(s['fitness_min'])} / "
                         f"{_fmt(s['fitness_median'])} / {_fmt(s['fitness_max'])} |")
        lines.append("")
    with open(out / "robustness.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=list(all_rows[0]))
        w.writeheader()
        w.writerows(all_rows)
    text = "\n".join(lines)
    (out / "robustness.md").write_text(text, encoding="utf-8")
    return text


def save_walker(trace: Trace, out: Path) -> Path:
    """Write the best walking graph with its figures in a leading comment."""
    import bagel

    m = trace.walker_metrics
    path = out / "best_walker.yml"
    bagel.save_graph(trace.walker_graph, path)
    head = (f"# Evolved EASY4 controller: {LABELS[trace.method]}, seed {trace.seed}, "
            f"from graphs/easy4_cpg.yml ({len(trace.fitness)} evaluations).\n"
            f"# {m.get('duration_s', math.nan):g} s episode: paper fitness {trace.walker_fitness:.3f} "
            f"(f_s {m.get('f_s', math.nan):.3f}, f_t1 {m.get('f_t1', math.nan):.3f}, "
            f"f_t2 {m.get('f_t2', math.nan):.3f}), mean forward speed "
            f"{m.get('mean_speed', math.nan):.3f} m/s, p_x {m.get('p_x', math.nan):.2f} m, "
            f"no collision.\n")
    path.write_text(head + path.read_text(encoding="utf-8"), encoding="utf-8")
    return path


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    import bagel
    from locomotion_env import EnvConfig, LocomotionTask

    graph = bagel.load_graph(args.graph or Path(__file__).resolve().parents[2] / "graphs"
                             / "easy4_cpg.yml")
    env = EnvConfig().replace(MaxTime=args.max_time_ms)
    out = args.out
    out.mkdir(parents=True, exist_ok=True)
    from bolero_app.evolution.metadata import collect_metadata, write_json

    # every package's version: the searches' numbers depend on mujoco, numpy, deap and cma
    write_json(out / "metadata.json", collect_metadata(args.seeds[0], seeds=list(args.seeds)))
    load0 = os.getloadavg()[0]
    started = time.strftime("%Y-%m-%d %H:%M")
    print(f"budget {args.budget_evals} evaluations per run, population {args.population}, "
          f"seeds {args.seeds}, {args.workers} rollout threads, load average {load0:.1f}")
    traces: list[Trace] = []
    for seed in args.seeds:
        for method in args.methods:
            task = LocomotionTask(env, nthread=args.workers)
            trace = run_method(method, seed, graph, task, args.budget_evals, args.population,
                               args.sigma, args.sabre_overrides)
            task.close()
            save_trace(trace, out / "runs")
            traces.append(trace)
            print(f"{method:12s} seed {seed}: best {trace.best_fitness:.3f} "
                  f"speed {trace.best_metrics.get('mean_speed', math.nan):.3f} m/s, "
                  f"{len(trace.fitness)} evals in {trace.elapsed[-1]:.0f} s, "
                  f"walks after {trace.evals_to_walk} evals / {trace.time_to_walk} s", flush=True)
    best = min(traces, key=lambda t: t.best_fitness)
    dist20 = distance_in({(t.method, t.seed): t.best_graph for t in traces}, args.distance_seconds,
                         LocomotionTask, args.workers)
    rescored = rescore({(t.method, t.seed): t.best_graph for t in traces}, env,
                       LocomotionTask, args.workers, 0.05, args.noise_seeds)
    rows = run_rows(traces, dist20, rescored)
    medians = median_rows(rows, args.methods)
    load1 = os.getloadavg()[0]
    header = (f"Locomotion benchmark, {started}, {platform.node()} ({os.cpu_count()} CPUs, "
              f"load average {load0:.1f} at start, {load1:.1f} at end); budget "
              f"{args.budget_evals} evaluations per run, population {args.population}, "
              f"seeds {args.seeds}, sigma {args.sigma}, "
              f"SABRE overrides {args.sabre_overrides or 'none'}, "
              f"{args.max_time_ms / 1000:g} s episodes, "
              f"{args.workers} rollout threads. Overall best: {best.method} seed {best.seed}.")
    print(write_table(rows, medians, out, header))
    bagel.save_graph(best.best_graph, out / "best.yml")
    if not args.no_plots:
        plot_curves(traces, args.methods, out / "learning_curves.png")
        gait_plots(best.best_graph, out, f"{best.method} seed {best.seed}", env)
    walker = min(traces, key=lambda t: t.walker_fitness)
    if walker.walker_graph is not None:
        print(f"best walker: {walker.method} seed {walker.seed}, fitness "
              f"{walker.walker_fitness:.3f}, written to {save_walker(walker, out)}")
    if not args.no_robustness:
        checks = {f"overall best ({best.method}, seed {best.seed})": best.best_graph}
        if walker.walker_graph is not None and walker.walker_fitness > best.best_fitness:
            checks[f"best walker ({walker.method}, seed {walker.seed})"] = walker.walker_graph
        checks["initial graph"] = graph
        print(robustness(checks, out, args.noise_seeds, env))
    print(f"written to {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
