"""End-to-end evolution throughput: ``bolero evolve``'s loop against raw physics.

One run, every row measured in it (the machine is shared and noisy):

- **evolve**: ``bolero evolve``'s own run (the embedded default configuration, a fixed
  seed, ``--evaluations`` evaluations) on a pool of ``--workers`` processes. Its rate is
  the simulated seconds it really simulated (each episode's duration: colliding
  children stop early) per second of the generation loop (:meth:`sabre.Sabre.run`).
- **raw physics**: one persistent ``mujoco.rollout.Rollout`` of ``--workers`` threads
  simulating the same episodes (the same number of physics steps each) under the default
  CPG's control sequence, all at once, no controller, no metrics: the baseline.
- **dask** (``--dask``): the same run on a Dask cluster started here as separate processes
  on loopback (``dask scheduler`` and ``--workers`` single-threaded ``dask worker``
  processes), checked to give the pool's results byte for byte.

Each repeat measures the rows in turn; the table gives medians and each repeat's ratios.
A profile of one repeat says where the loop's time goes: waiting for the evaluations
(split into the workers' busy time and the time they waited at the generation barrier),
SABRE's variation (``ask``) and speciation and statistics (``tell``), the results folder's
logs and best graphs, the checkpoints; and, replaying the run's candidates on one thread,
how a worker's busy time splits into physics, controls, compiling, metrics and the rest,
and what pickling the candidates costs.

Run::

    python benchmarks/bench_evolve.py [--evaluations 300] [--repeats 3] [--dask]
"""

from __future__ import annotations

import argparse
import contextlib
import cProfile
import csv
import os
import pickle
import pstats
import shutil
import statistics
import tempfile
import time
from collections import defaultdict
from pathlib import Path

import mujoco
import numpy as np
from mujoco import rollout
from rich.console import Console
from rich.table import Table

TARGET_RATIO = 0.85
DASK_TARGET = 0.9
GRAPH = Path(__file__).resolve().parents[1] / "graphs" / "easy4_cpg.yml"
#: Files of a run that must agree byte for byte between back-ends (logbook.csv without its
#: wall-time column is compared separately).
SAME_FILES = ("fitness_log.csv", "species.csv", "best.yml")


class Timers:
    """Wall time spent in chosen methods, by label, while :meth:`installed`."""

    def __init__(self) -> None:
        self.seconds: dict[str, float] = defaultdict(float)
        self.evaluators: list = []

    @contextlib.contextmanager
    def installed(self):
        import sabre.algorithm as algorithm
        import sabre.hooks as hooks
        from bolero_app.evolution import evolve, run_hooks

        targets = [(algorithm.Sabre, "run", "loop"), (algorithm.Sabre, "ask", "ask"),
                   (algorithm.Sabre, "_end_generation", "tell"),
                   (run_hooks.RecordsHook, "on_generation", "records"),
                   (hooks.CheckpointWriter, "on_generation", "checkpoint"),
                   (evolve.EvolutionRun, "_make_evaluator", "start")]
        saved = [(cls, name, getattr(cls, name)) for cls, name, _ in targets]
        for cls, name, label in targets:
            setattr(cls, name, self._timed(getattr(cls, name), label))
        try:
            yield self
        finally:
            for cls, name, method in saved:
                setattr(cls, name, method)

    def _timed(self, method, label):
        timers = self

        def timed(*args, **kwargs):
            t = time.perf_counter()
            try:
                result = method(*args, **kwargs)
            finally:
                timers.seconds[label] += time.perf_counter() - t
            if label == "start":
                timers.evaluators.append(result)
                result.map = timers._timed(result.map, "map")
            return result

        return timed


def episode_steps(folder: Path, timestep: float) -> np.ndarray:
    """Physics steps of every episode a run simulated (from ``fitness_log.csv``): an
    evaluation of K episodes (noise-aware evaluation) logs each episode's ``ep<k>_duration_s``,
    and its ``duration_s`` is their mean, so each episode counts on its own."""
    steps = []
    with open(folder / "fitness_log.csv", newline="") as f:
        reader = csv.DictReader(f)
        per_episode = sorted((c for c in reader.fieldnames or ()
                              if c.startswith("ep") and c.endswith("_duration_s")),
                             key=lambda c: int(c[2:].split("_")[0]))
        for row in reader:
            cols = [c for c in per_episode if row[c] not in ("", None)] or ["duration_s"]
            steps.extend(int(round(float(row[c]) / timestep)) for c in cols)
    return np.array(steps)


def evolve_once(folder: Path, evaluations: int, seed: int, workers: int | None,
                dask: str | None, capture: list | None = None) -> dict:
    """One instrumented ``bolero evolve`` run into ``folder``; its timings."""
    from bolero_app.evolution.evolve import EvolutionRun
    from bolero_app.evolution.evolve_config import load_evolve_config

    cfg = load_evolve_config(None).with_overrides(max_evaluations=evaluations, seed=seed,
                                                  time_limit=0)
    timers = Timers()
    with timers.installed():
        run = EvolutionRun.create(cfg, folder, workers=workers, dask=dask)
        if capture is not None:  # the candidates of each generation, for the replay
            original = run.sabre.run

            def capturing(evaluator, *args, **kwargs):
                inner = evaluator.map

                def recording(candidates, seeds):
                    capture.append((list(candidates), list(seeds)))
                    return inner(candidates, seeds)

                evaluator.map = recording
                return original(evaluator, *args, **kwargs)

            run.sabre.run = capturing
        t = time.perf_counter()
        run.run()
        wall = time.perf_counter() - t
    out = dict(timers.seconds, run=wall)
    stats = timers.evaluators[0].stats if timers.evaluators else None
    out["busy"] = getattr(stats, "busy_seconds", 0.0)
    out["env"] = cfg.env
    return out


def raw_physics(env, steps: np.ndarray, nthread: int) -> float:
    """Seconds a persistent rollout of ``nthread`` threads takes for episodes of ``steps``
    physics steps each, all at once, under the default CPG's controls."""
    import bagel
    import locomotion_env as le
    from locomotion_env.batching import control_sequence

    robot = le.load_robot(env)
    cfg = robot.config
    controls, _, _ = control_sequence(le.bind_controller(bagel.load_graph(str(GRAPH)), robot),
                                      cfg.n_control_steps, cfg.control_period)
    u = np.repeat(controls, cfg.n_substeps, axis=0)
    chunk = int(round(1.0 / cfg.timestep))
    n = len(steps)
    pool = rollout.Rollout(nthread=nthread)
    datas = [mujoco.MjData(robot.model) for _ in range(max(1, nthread))]
    state = np.tile(robot.init_state, (n, 1))
    out_state = np.empty((n, chunk, robot.n_state))
    out_sens = np.empty((n, chunk, robot.model.nsensordata))
    t = time.perf_counter()
    done = 0
    while True:
        active = np.flatnonzero(steps > done)
        if not active.size:
            break
        k = int(min(chunk, (steps[active] - done).min()))
        piece = np.ascontiguousarray(np.broadcast_to(u[done:done + k], (active.size, k, u.shape[1])))
        s_out, z_out = out_state[:active.size, :k], out_sens[:active.size, :k]
        if k != chunk:
            s_out, z_out = np.empty(s_out.shape), np.empty(z_out.shape)
        pool.rollout([robot.model] * active.size, datas, np.ascontiguousarray(state[active]), piece,
                     nstep=k, state=s_out, sensordata=z_out, skip_checks=True)
        state[active] = s_out[:, -1]
        done += k
    seconds = time.perf_counter() - t
    pool.close()
    return seconds


def same_results(a: Path, b: Path) -> bool:
    """The two runs' logbooks (without the wall-time column) and results files are equal."""
    def logbook(folder: Path) -> list[str]:
        lines = (folder / "logbook.csv").read_text().splitlines()
        return [",".join(line.split(",")[:13]) for line in lines]

    return logbook(a) == logbook(b) and all(
        (a / f).read_bytes() == (b / f).read_bytes() for f in SAME_FILES)


# --- the worker's busy time, replayed on one thread ------------------------------------------

#: Profile rows: label and the parts of a function's file path that put its own time there.
CATEGORIES = (
    ("physics (mujoco.rollout)", ("rollout",)),
    ("controls (graph steps)", ("<bagel compiled", "codegen_sequence.py:499", "evaluator.py")),
    ("compiling structures", ("codegen", "compile_cache", "plan.py", "dataflow", "validate",
                              "builtins.compile", "ast.py", "networkx", "order.py")),
    ("binding, graph copies", ("binding.py", "model.py", "structure.py", "parameters.py",
                               "packing.py", "pickle")),
    ("signals and metrics", ("signals.py", "fitness.py", "simulation.py:1", "objectives")),
)


def replay_profile(env, batches: list, workers: int) -> tuple[dict[str, float], float, float]:
    """A worker's share of the run, replayed on this thread: seconds by category, and the
    main process's pickling and a worker's unpickling of the candidates (s, whole run)."""
    from bolero_core.parallel.common import guided_chunks
    from bolero_core.parallel.packing import _TEMPLATES
    from locomotion_env import LocomotionTask

    os.environ["BOLERO_EVAL_THREADS"] = "1"
    task = LocomotionTask(env, nthread=0)  # one thread: CPU time is wall time
    chunks = []
    for candidates, seeds in batches:
        start = 0
        for k in guided_chunks(len(candidates), workers):
            chunks.append((candidates[start:start + k], seeds[start:start + k]))
            start += k
    t = time.perf_counter()
    payloads = [pickle.dumps(c, protocol=pickle.HIGHEST_PROTOCOL) for c in chunks]
    pickling = time.perf_counter() - t
    _TEMPLATES.clear()
    t = time.perf_counter()
    chunks = [pickle.loads(p) for p in payloads]
    unpickling = time.perf_counter() - t
    _TEMPLATES.clear()
    profile = cProfile.Profile()
    profile.enable()
    for candidates, seeds in chunks:
        task.evaluate_batch(candidates, seeds)
    profile.disable()
    seconds: dict[str, float] = defaultdict(float)
    for (path, line, name), row in pstats.Stats(profile).stats.items():
        where = f"{path}:{line} {name}"
        label = next((lab for lab, keys in CATEGORIES if any(k in where for k in keys)), "other")
        seconds[label] += row[2]  # own time
    return dict(seconds), pickling, unpickling


# --- the Dask cluster ---------------------------------------------------------------------

def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--evaluations", type=int, default=300)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--dask", action="store_true",
                        help="add a row for a separate-process Dask cluster on loopback")
    parser.add_argument("--no-profile", action="store_true", help="skip the replay profile")
    args = parser.parse_args()
    console = Console()
    load_before = os.getloadavg()
    scratch = Path(tempfile.mkdtemp(prefix="bench-evolve-"))
    rows: dict[str, list[float]] = defaultdict(list)
    profiles: list[dict] = []
    batches: list = []
    identical = []
    cluster = contextlib.nullcontext(None)
    if args.dask:
        from bolero_core.parallel.loopback import loopback_cluster

        cluster = loopback_cluster(args.workers)
    try:
        with cluster as address:
            for r in range(args.repeats):
                pool_dir = scratch / f"pool-{r}"
                timing = evolve_once(pool_dir, args.evaluations, args.seed, args.workers, None,
                                     capture=batches if r == 0 else None)
                env = timing["env"]
                steps = episode_steps(pool_dir, env.timestep)
                simulated = float(steps.sum() * env.timestep)
                raw = raw_physics(env, steps, args.workers)
                rows["evolve"].append(simulated / timing["loop"])
                rows["raw"].append(simulated / raw)
                rows["ratio"].append(rows["evolve"][-1] / rows["raw"][-1])
                rows["run_ratio"].append(simulated / timing["run"] / rows["raw"][-1])
                timing["simulated"], timing["raw"] = simulated, raw
                profiles.append(timing)
                if address is not None:
                    dask_dir = scratch / f"dask-{r}"
                    d = evolve_once(dask_dir, args.evaluations, args.seed, None, address)
                    rows["dask"].append(simulated / d["loop"])
                    rows["dask_ratio"].append(d["loop"] and timing["loop"] / d["loop"])
                    identical.append(same_results(pool_dir, dask_dir))
                line = (f"repeat {r + 1}: raw {rows['raw'][-1]:.1f}, evolve {rows['evolve'][-1]:.1f} "
                        f"sim s/s, ratio {rows['ratio'][-1]:.2f}")
                if address is not None:
                    line += (f"; dask {rows['dask'][-1]:.1f} sim s/s, {rows['dask_ratio'][-1]:.2f} "
                             f"of pool, identical {identical[-1]}")
                console.print(line + f"; load {os.getloadavg()[0]:.1f}")
                shutil.rmtree(pool_dir, ignore_errors=True)
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    load_after = os.getloadavg()
    med = {k: statistics.median(v) for k, v in rows.items()}
    p = sorted(profiles, key=lambda t: t["loop"])[len(profiles) // 2]
    console.print(f"bench_evolve: {args.evaluations} evaluations, seed {args.seed}, "
                  f"{args.workers} workers, {args.repeats} repeats; {p['simulated']:.0f} simulated s "
                  f"per run; load {load_before[0]:.2f} before, {load_after[0]:.2f} after "
                  f"(1-min average); {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}")
    table = Table(title="simulated seconds per wall second (median of repeats)")
    for col in ("row", "sim s / s", "ratio", "each repeat", "target"):
        table.add_column(col, justify="left" if col == "row" else "right")
    each = ", ".join(f"{x:.2f}" for x in rows["ratio"])
    table.add_row(f"raw physics, rollout {args.workers} threads", f"{med['raw']:.1f}", "1.00", "", "")
    table.add_row(f"bolero evolve loop, pool of {args.workers}", f"{med['evolve']:.1f}",
                  f"{med['ratio']:.2f}", each, f">= {TARGET_RATIO}")
    table.add_row("  whole run (with worker start-up)", "", f"{med['run_ratio']:.2f}",
                  ", ".join(f"{x:.2f}" for x in rows["run_ratio"]), "")
    if rows.get("dask"):
        table.add_row(f"bolero evolve loop, Dask {args.workers} worker processes",
                      f"{med['dask']:.1f}", f"{med['dask_ratio']:.2f} of pool",
                      ", ".join(f"{x:.2f}" for x in rows["dask_ratio"]), f">= {DASK_TARGET}")
        table.add_row("  Dask results identical to the pool's", "", "", str(all(identical)), "")
    console.print(table)
    prof = Table(title=f"where the loop's {p['loop']:.1f} s go (median repeat)")
    prof.add_column("part")
    prof.add_column("s", justify="right")
    prof.add_column("% of loop", justify="right")
    loop = p["loop"]
    evaluating = p.get("map", 0.0)
    busy = p.get("busy", 0.0) / args.workers
    parts = [("physics at raw speed (raw rollout time)", p["raw"]),
             ("evaluating: workers busy beyond raw physics", busy - p["raw"]),
             ("evaluating: workers idle at the generation barrier", evaluating - busy),
             ("SABRE variation (ask)", p.get("ask", 0.0)),
             ("SABRE speciation, statistics (tell)",
              p.get("tell", 0.0) - p.get("records", 0.0) - p.get("checkpoint", 0.0)),
             ("logs and best graphs (records)", p.get("records", 0.0)),
             ("checkpoints", p.get("checkpoint", 0.0))]
    parts.append(("rest of the loop", loop - evaluating - p.get("ask", 0.0) - p.get("tell", 0.0)))
    for name, s in parts:
        prof.add_row(name, f"{s:.2f}", f"{100 * s / loop:.1f}")
    prof.add_row("(worker start-up, before the loop)", f"{p.get('start', 0.0):.2f}", "")
    console.print(prof)
    if not args.no_profile and batches:
        seconds, pickling, unpickling = replay_profile(profiles[0]["env"], batches, args.workers)
        total = sum(seconds.values())
        rep = Table(title=f"a worker's time, replayed on one thread ({total:.1f} s for all "
                          f"{sum(len(b[0]) for b in batches)} evaluations, cProfile)")
        rep.add_column("part")
        rep.add_column("s", justify="right")
        rep.add_column("%", justify="right")
        for name, _ in (*CATEGORIES, ("other", ())):
            rep.add_row(name, f"{seconds.get(name, 0.0):.2f}",
                        f"{100 * seconds.get(name, 0.0) / total:.1f}")
        rep.add_row("pickling the candidates (main process)", f"{pickling:.2f}", "")
        rep.add_row("unpickling them (workers, structures cached)", f"{unpickling:.2f}", "")
        console.print(rep)


if __name__ == "__main__":
    main()
