"""Locomotion evolution into a results folder: SABRE, the parallel evaluator, logs and checkpoints.

:class:`EvolutionRun` drives SABRE's ask/tell loop itself, so that after every
generation it can write the logs, the best graphs and a checkpoint, report
progress, and stop cleanly: on SABRE's own criteria (evaluations, generations,
target fitness), on the wall-time limit (before a generation that would not fit),
or when a :class:`StopFlag` is set (Ctrl-C; see :func:`sigint_stops`). The
folder layout is described in :mod:`bolero_app.evolution.layout`.

Within one generation the order is: evaluate, ``tell``, write the logs and best
graphs, then the checkpoint (atomic). A checkpoint therefore always has its logs;
a resumed run cuts the logs back to the checkpoint's generation and continues
bit-identically (the evaluation seeds depend only on the run seed, the
generation and the individual's position).
"""

from __future__ import annotations

import math
import signal
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from .evolve_config import EvolveConfig, load_evolve_config
from .layout import RunError, RunLayout, is_run_folder, read_json
from .metadata import collect_metadata, now_iso, write_json
from .records import CsvLog

__all__ = ["EvolutionRun", "GenerationInfo", "StopFlag", "sigint_stops", "default_run_folder",
           "FITNESS_LOG_COLUMNS", "LOGBOOK_COLUMNS", "SPECIES_COLUMNS"]

#: First columns of ``fitness_log.csv``; every metric of the evaluation follows.
FITNESS_LOG_COLUMNS = ("generation", "id", "fitness", "failed", "error", "species", "born",
                       "nodes", "edges")
#: Columns of ``logbook.csv``: SABRE's logbook, then the best so far and the wall time.
LOGBOOK_COLUMNS = ("generation", "nevals", "evals", "species", "threshold", "min", "median",
                   "mean", "max", "nodes", "edges", "best", "best_speed", "elapsed_s")
#: Columns of ``species.csv``.
SPECIES_COLUMNS = ("generation", "species", "size", "best_fitness", "created")


def default_run_folder(root: Path | None = None) -> Path:
    """``runs/evolve-<YYYYmmdd-HHMMSS>`` under ``root`` (the current folder), made unique."""
    base = (root or Path.cwd()) / "runs" / f"evolve-{time.strftime('%Y%m%d-%H%M%S')}"
    candidate, n = base, 1
    while candidate.exists():
        n += 1
        candidate = base.with_name(f"{base.name}-{n}")
    return candidate


class StopFlag:
    """Asks a run to stop after the current generation (thread- and signal-safe)."""

    def __init__(self) -> None:
        self._event = threading.Event()
        self.reason = ""

    def set(self, reason: str = "stop requested") -> None:
        """Request the stop."""
        self.reason = reason
        self._event.set()

    def __bool__(self) -> bool:
        return self._event.is_set()


@contextmanager
def sigint_stops(flag: StopFlag, notify: Callable[[], None] | None = None) -> Iterator[StopFlag]:
    """Within the block, the first Ctrl-C sets ``flag``; the second raises KeyboardInterrupt.

    Parameters
    ----------
    flag : StopFlag
    notify : callable, optional
        Called (in the signal handler) on the first Ctrl-C, e.g. to print a message.
    """
    if threading.current_thread() is not threading.main_thread():
        yield flag  # signals are delivered to the main thread only
        return

    def handler(signum, frame):
        if flag:
            raise KeyboardInterrupt
        flag.set("interrupted (Ctrl-C)")
        if notify is not None:
            notify()

    previous = signal.signal(signal.SIGINT, handler)
    try:
        yield flag
    finally:
        signal.signal(signal.SIGINT, previous)


@dataclass
class GenerationInfo:
    """Progress after a generation (what the live display shows).

    Attributes
    ----------
    generation : int
        Index of the generation just finished (0 is the initial population).
    evaluations : int
        Evaluations so far in the run.
    max_evaluations, max_generations : int or None
        The budget.
    best_fitness, median_fitness : float
        Best so far; median of this generation.
    best_speed : float
        Mean forward speed of the best individual so far (m/s).
    best_collided : bool
        Whether the best individual's torso touched the ground.
    species : int
        Number of species.
    evaluations_per_second : float
        In this session.
    elapsed : float
        Wall time of this session (s).
    time_left : float or None
        Estimated seconds to the end of the budget or time limit.
    """

    generation: int
    evaluations: int
    max_evaluations: int | None
    max_generations: int | None
    best_fitness: float
    median_fitness: float
    best_speed: float
    best_collided: bool
    species: int
    evaluations_per_second: float
    elapsed: float
    time_left: float | None


class EvolutionRun:
    """One evolution into one results folder (new, or resumed from its checkpoint).

    Use :meth:`create` for a new run and :meth:`resume` to continue one.

    Attributes
    ----------
    config : EvolveConfig
    layout : RunLayout
    sabre : sabre.Sabre
    stop_reason : str
        Why the run stopped (after :meth:`run`).
    """

    def __init__(self, config: EvolveConfig, layout: RunLayout, sabre: Any, metadata: dict,
                 *, workers: int | None = None, dask: str | None = None,
                 elapsed_before: float = 0.0, logbook_extra: dict[int, dict] | None = None,
                 evaluator: Any = None) -> None:
        self.config = config
        self.layout = layout
        self.sabre = sabre
        self.metadata = metadata
        self.workers = workers
        self.dask = dask
        self.stop_reason = ""
        self._evaluator = evaluator
        self._elapsed_before = float(elapsed_before)
        self._extra = dict(logbook_extra or {})  # per generation: elapsed_s, best_speed
        self._best_uid: int | None = None
        self.fitness_log = CsvLog(layout.fitness_log, FITNESS_LOG_COLUMNS)
        self.logbook_log = CsvLog(layout.logbook, LOGBOOK_COLUMNS)
        self.species_log = CsvLog(layout.species, SPECIES_COLUMNS)

    # --- construction ---------------------------------------------------------------------

    @classmethod
    def create(cls, config: EvolveConfig, out: str | Path, *, workers: int | None = None,
               dask: str | None = None, evaluator: Any = None) -> EvolutionRun:
        """Start a new run in ``out`` (created; it must not hold a run already).

        Raises
        ------
        RunError
            If ``out`` is a file or a folder that is not empty.
        """
        import yaml

        from sabre import Sabre

        layout = RunLayout(Path(out))
        if layout.root.exists() and (not layout.root.is_dir() or any(layout.root.iterdir())):
            hint = " (continue it with --resume)" if is_run_folder(layout.root) else ""
            raise RunError(f"{layout.root}: exists and is not empty; choose a new --out{hint}")
        layout.root.mkdir(parents=True, exist_ok=True)
        layout.checkpoints.mkdir()
        layout.best_dir.mkdir()
        layout.config.write_text(_config_header(config) + yaml.safe_dump(
            config.to_dict(), sort_keys=False), encoding="utf-8")
        metadata = collect_metadata(config.seed, workers=_workers(workers, dask), dask=dask,
                                    resumed=[])
        write_json(layout.metadata, metadata)
        return cls(config, layout, Sabre(config.sabre), metadata, workers=workers, dask=dask,
                   evaluator=evaluator)

    @classmethod
    def resume(cls, folder: str | Path, *, max_evaluations: int | None = None,
               max_generations: int | None = None, time_limit: float | None = None,
               workers: int | None = None, dask: str | None = None,
               evaluator: Any = None) -> EvolutionRun:
        """Continue the run in ``folder`` from its newest checkpoint.

        Only the budget and the time limit may change; everything else comes from the
        folder's ``config.yml`` and checkpoint.

        Raises
        ------
        RunError
            If the folder is not a run or has no checkpoint.
        """
        import yaml

        from sabre import Sabre

        layout = RunLayout(Path(folder))
        if not is_run_folder(layout.root):
            raise RunError(f"{layout.root}: not a results folder of bolero evolve "
                           "(no config.yml and metadata.json)")
        config = load_evolve_config(layout.config).with_overrides(
            max_evaluations=max_evaluations, max_generations=max_generations,
            time_limit=time_limit)
        sabre = Sabre.from_checkpoint(layout.latest_checkpoint())
        sabre.config = replace(sabre.config, max_evaluations=config.sabre.max_evaluations,
                               max_generations=config.sabre.max_generations)
        config = replace(config, sabre=replace(config.sabre, max_evaluations=sabre.config.max_evaluations,
                                               max_generations=sabre.config.max_generations))
        layout.config.write_text(_config_header(config) + yaml.safe_dump(
            config.to_dict(), sort_keys=False), encoding="utf-8")
        metadata = read_json(layout.metadata)
        extra = _read_logbook_extra(layout, sabre.generation)
        metadata.setdefault("resumed", []).append({"time": now_iso(), "generation": sabre.generation,
                                                  "workers": _workers(workers, dask), "dask": dask})
        metadata.update(status="running", end_time=None)
        write_json(layout.metadata, metadata)
        run = cls(config, layout, sabre, metadata, workers=workers, dask=dask,
                  elapsed_before=extra.get(sabre.generation - 1, {}).get("elapsed_s", 0.0),
                  logbook_extra=extra, evaluator=evaluator)
        for log in (run.fitness_log, run.species_log):
            log.truncate(sabre.generation)
        for path in layout.best_dir.glob("gen_*.yml"):  # from generations that run again
            if int(path.stem.split("_")[1]) >= sabre.generation:
                path.unlink()
        run._write_logbook()
        return run

    # --- the loop ---------------------------------------------------------------------------

    def _make_evaluator(self) -> Any:
        from bolero_core.parallel import make_evaluator

        from .evolve_task import GraphLocomotionTask

        return make_evaluator(GraphLocomotionTask(self.config.env), workers=self.workers,
                              dask=self.dask)

    def _check_stop(self, stop: StopFlag | None, started: float, generation_time: float) -> str:
        from sabre import stop_message

        reason = stop_message(self.sabre.stop())
        if reason:
            return reason
        if stop:
            return stop.reason or "stop requested"
        limit = self.config.time_limit
        if limit is not None:
            elapsed = time.monotonic() - started
            if elapsed + generation_time > limit * 60.0:
                return f"time limit of {limit:g} min reached"
        return ""

    def run(self, progress: Callable[[GenerationInfo], None] | None = None,
            stop: StopFlag | None = None) -> dict[str, Any]:
        """Evolve until a stop criterion holds; return the summary (also in ``summary.json``).

        Parameters
        ----------
        progress : callable, optional
            ``progress(info: GenerationInfo)`` after every generation.
        stop : StopFlag, optional
            Checked between generations.
        """
        started = time.monotonic()
        session_evals = 0
        generation_time = 0.0
        own_evaluator = self._evaluator is None
        evaluator = self._make_evaluator() if own_evaluator else self._evaluator
        status = "failed"
        try:
            while True:
                self.stop_reason = self._check_stop(stop, started, generation_time)
                if self.stop_reason:
                    break
                t0 = time.monotonic()
                todo = self.sabre.ask()
                seeds = self.sabre.pending_seeds()
                results = evaluator.map([self.sabre.candidate(g) for g in todo], seeds)
                self.sabre.tell(results)
                session_evals += len(todo)
                generation_time = time.monotonic() - t0
                elapsed = time.monotonic() - started
                self._record_generation(todo, results, self._elapsed_before + elapsed)
                if progress is not None:
                    progress(self._info(session_evals, elapsed, generation_time))
            status = "interrupted" if stop else "finished"
        except KeyboardInterrupt:
            status = "aborted"
            self.stop_reason = "aborted (second Ctrl-C) during a generation; resume from the last checkpoint"
            raise
        finally:
            if own_evaluator:
                evaluator.close()
            self._finish(status, time.monotonic() - started)
        return self.summary()

    # --- after a generation -------------------------------------------------------------------

    def _info(self, session_evals: int, elapsed: float, generation_time: float) -> GenerationInfo:
        s = self.sabre
        cfg = s.config
        best = s.best
        rate = session_evals / elapsed if elapsed > 0 else math.nan
        left = []
        if cfg.max_evaluations is not None and rate > 0:
            left.append(max(0, cfg.max_evaluations - s.evaluations) / rate)
        if cfg.max_generations is not None:
            left.append(max(0, cfg.max_generations - s.generation) * generation_time)
        if self.config.time_limit is not None:
            left.append(max(0.0, self.config.time_limit * 60.0 - elapsed))
        return GenerationInfo(
            generation=s.generation - 1, evaluations=s.evaluations,
            max_evaluations=cfg.max_evaluations, max_generations=cfg.max_generations,
            best_fitness=float(best.fitness.values[0]),
            median_fitness=float(s.logbook[-1]["median"]),
            best_speed=float(best.metrics.get("mean_speed", math.nan)),
            best_collided=bool(best.metrics.get("collided", 0.0)), species=len(s.species),
            evaluations_per_second=rate, elapsed=elapsed, time_left=min(left) if left else None)

    def _species_of(self) -> dict[int, int]:
        return {id(m): sp.key for sp in self.sabre.species for m in sp.members}

    def _record_generation(self, todo: list, results: list, elapsed: float) -> None:
        from bagel import save_graph

        from .export import to_c_bagel

        s = self.sabre
        gen = s.generation - 1
        layout = self.layout
        species = self._species_of()
        rows = []
        for genome, result in zip(todo, results, strict=True):
            row = {"generation": gen, "id": genome.uid, "fitness": float(result.fitness),
                   "failed": bool(result.failed), "error": result.error,
                   "species": species.get(id(genome), ""), "born": genome.born,
                   "nodes": genome.n_nodes, "edges": genome.n_edges}
            row.update({k: v for k, v in result.metrics.items() if k not in row})
            rows.append(row)
        self.fitness_log.append(rows)
        self.species_log.append([
            {"generation": gen, "species": sp.key, "size": len(sp.members),
             "best_fitness": sp.current_best(), "created": sp.created} for sp in s.species])
        self._extra[gen] = {"elapsed_s": elapsed,
                            "best_speed": float(s.best.metrics.get("mean_speed", math.nan))}
        self._write_logbook()
        gen_best = min(s.population, key=lambda g: g.fitness.values[0])
        save_graph(gen_best.graph, layout.generation_best(gen))
        save_graph(to_c_bagel(gen_best.graph), layout.generation_best(gen, flat=True))
        best = s.best
        if best.uid != self._best_uid or not layout.best.is_file():
            save_graph(best.graph, layout.best)
            save_graph(to_c_bagel(best.graph), layout.best_flat)
            self._best_uid = best.uid
        self._write_summary(status="running", wall_time=elapsed)
        s.save_checkpoint(layout.checkpoint(s.generation))
        for old in sorted(layout.checkpoints.glob("gen_*.pkl"))[:-self.config.keep_checkpoints]:
            old.unlink()

    def _write_logbook(self) -> None:
        rows = []
        best = math.inf
        for record in self.sabre.logbook:
            gen = int(record["gen"])
            best = min(best, float(record["min"]))
            extra = self._extra.get(gen, {})
            rows.append({"generation": gen, **{k: record[k] for k in record if k != "gen"},
                         "best": best, "best_speed": extra.get("best_speed", math.nan),
                         "elapsed_s": extra.get("elapsed_s", math.nan)})
        self.logbook_log.replace_all(rows)

    # --- summary and end ---------------------------------------------------------------------

    def summary(self) -> dict[str, Any]:
        """Best fitness, its metrics, evaluations, generations and wall time so far."""
        return read_json(self.layout.summary) if self.layout.summary.is_file() else {}

    def _write_summary(self, status: str, wall_time: float) -> None:
        s = self.sabre
        best = s.best
        data = {
            "status": status,
            "stop_reason": self.stop_reason,
            "best_fitness": None if best is None else float(best.fitness.values[0]),
            "best_id": None if best is None else int(best.uid),
            "best_born": None if best is None else int(best.born),
            "best_metrics": {} if best is None else dict(best.metrics),
            "best_graph": "best.yml" if best is not None else None,
            "best_flat_graph": "best_flat.yml" if best is not None else None,
            "evaluations": int(s.evaluations),
            "generations": int(s.generation),
            "wall_time_s": float(wall_time),
            "evaluations_per_second": (float(s.evaluations / wall_time) if wall_time > 0
                                       else None),
            "species": len(s.species),
            "seed": int(s.config.seed),
        }
        write_json(self.layout.summary, data)

    def _finish(self, status: str, session_time: float) -> None:
        total = self._elapsed_before + session_time
        if self.sabre.generation > 0:
            self._write_summary(status=status, wall_time=total)
        self.metadata.update(status=status, end_time=now_iso(), stop_reason=self.stop_reason,
                             wall_time_s=total)
        write_json(self.layout.metadata, self.metadata)


def _workers(workers: int | None, dask: str | None) -> int | None:
    """The number of local worker processes a run uses (None on Dask)."""
    from bolero_core.parallel import available_cores

    if dask is not None:
        return None
    return available_cores() if workers is None else int(workers)


def _config_header(config: EvolveConfig) -> str:
    source = f" from {config.source}" if config.source else ""
    return (f"# Resolved configuration of this run{source}.\n"
            "# bolero evolve --config config.yml repeats it; --resume DIR continues it.\n")


def _read_logbook_extra(layout: RunLayout, generations: int) -> dict[int, dict]:
    """``elapsed_s`` and ``best_speed`` of each completed generation, from ``logbook.csv``."""
    from .layout import read_csv

    if not layout.logbook.is_file():
        return {}
    out = {}
    for row in read_csv(layout.logbook):
        gen = int(row["generation"])
        if gen < generations:
            out[gen] = {k: float(row[k]) for k in ("elapsed_s", "best_speed") if row.get(k)}
    return out
