"""Locomotion evolution into a results folder: SABRE, the parallel evaluator, logs and checkpoints.

:class:`EvolutionRun` runs SABRE's one generation loop (:meth:`sabre.Sabre.run`) with
hooks of its own (:mod:`.run_hooks`): after every generation they write the logs, the
best graphs and a checkpoint and report progress; before every generation they stop
the run cleanly on the wall-time limit (before a generation that would not fit) or
when a :class:`StopFlag` is set (Ctrl-C, SIGTERM; see :mod:`.signals`), after SABRE's
own criteria (evaluations, generations, target fitness, stagnation). The folder
layout is described in :mod:`bolero_app.evolution.layout`.

Within one generation the order is: evaluate, ``tell``, write the logs and best
graphs, then the checkpoint (atomic). A checkpoint therefore always has its logs;
a resumed run cuts the logs back to the checkpoint's generation and continues
bit-identically (the evaluation seeds depend only on the run seed, the
generation and the individual's position). ``checkpoints/gen_0000.zip`` is written
before the first generation, so a run killed at any point can be resumed.
"""

from __future__ import annotations

import json
import math
import os
import signal
import sys
import time
import warnings
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

from .disk_full import disk_errors, remove_leftovers
from .evolve_config import EvolveConfig, load_evolve_config
from .layout import RunError, RunLayout, RunWarning, is_run_folder, read_json, unique_run_folder
from .metadata import collect_metadata, now_iso, write_json
from .records import CsvLog
from .signals import StopFlag, sigint_stops  # re-exported: they used to live here

__all__ = ["EvolutionRun", "StopFlag", "sigint_stops", "default_run_folder",
           "FITNESS_LOG_COLUMNS", "LOGBOOK_COLUMNS", "SPECIES_COLUMNS", "RESUME_MAY_CHANGE"]

#: First columns of ``fitness_log.csv``; every metric of the evaluation follows.
FITNESS_LOG_COLUMNS = ("generation", "id", "fitness", "failed", "error", "species", "born",
                       "nodes", "edges")
#: Columns of ``logbook.csv``: SABRE's logbook, then the best so far and the wall time.
LOGBOOK_COLUMNS = ("generation", "nevals", "evals", "species", "threshold", "min", "median",
                   "mean", "max", "nodes", "edges", "best", "best_speed", "elapsed_s")
#: Columns of ``species.csv``.
SPECIES_COLUMNS = ("generation", "species", "size", "best_fitness", "created")
#: Keys of ``config.yml`` that may change between the sessions of one run: the budget,
#: the stop criteria and what does not touch the numbers. Any other edit is refused.
RESUME_MAY_CHANGE = frozenset({
    ("BehaviorSearch", "max_evaluations"), ("BehaviorSearch", "max_generations"),
    ("BehaviorSearch", "target_fitness"), ("BehaviorSearch", "max_stagnant_generations"),
    ("Controller", "MaxEvaluations"), ("Evolve", "TimeLimit"), ("Evolve", "KeepCheckpoints"),
    ("Evolve", "Timeout")})


def default_run_folder(root: Path | None = None) -> Path:
    """``runs/evolve-<YYYYmmdd-HHMMSS>`` under ``root`` (the current folder), made unique."""
    return unique_run_folder("evolve", root)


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
        self.rescored: dict[str, Any] | None = None  # held-out re-scoring, at the session's end
        self._graph_texts: dict[int, tuple[str, str]] = {}  # uid -> graph and c_bagel texts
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
        from .preflight import check_setup

        check_setup(config)  # a broken robot or binding fails here, before the folder exists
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
               evaluator: Any = None, timeout: float | None = None) -> EvolutionRun:
        """Continue the run in ``folder`` from its newest valid checkpoint.

        Only the budget, the stop criteria, the time limit and the evaluation timeout
        may change (:data:`RESUME_MAY_CHANGE`, and the arguments); everything else comes
        from the checkpoint, and an edit of any other key of ``config.yml`` is refused.
        A damaged newest checkpoint (truncated, as by a full disk or a kill) gives way to
        the one before, with a :class:`RunWarning`; a folder without any (killed before
        its first checkpoint) starts again at generation 0. Temporary files of an
        interrupted write are deleted.

        Raises
        ------
        RunError
            If the folder is not a run, or ``config.yml`` was edited.
        sabre.CheckpointError
            If a checkpoint is of wrong content (file and key named), or only pickle
            checkpoints of an older version are there.
        """
        import yaml

        layout = RunLayout(Path(folder))
        if not is_run_folder(layout.root):
            raise RunError(f"{layout.root}: not a results folder of bolero evolve "
                           "(no config.yml and metadata.json)")
        remove_leftovers(layout)
        on_disk = load_evolve_config(layout.config)
        config = on_disk.with_overrides(
            max_evaluations=max_evaluations, max_generations=max_generations,
            time_limit=time_limit, timeout=timeout)
        from .preflight import check_setup

        check_setup(config)  # the robot file may have changed since
        sabre = _newest_checkpoint(layout)
        if sabre is None:
            from sabre import Sabre

            warnings.warn(f"{layout.checkpoints}: no checkpoint; the run starts again at "
                          "generation 0", RunWarning, stacklevel=2)
            sabre = Sabre(config.sabre)
        else:
            _check_unchanged(layout, on_disk, sabre.checkpoint_extra.get("evolve_config"))
        sabre.config = replace(sabre.config, **{key: getattr(config.sabre, key)
                                                for key in _SABRE_STOP_KEYS})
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
        from locomotion_env.noisy_evaluation import evaluation_task

        ev = self.config.sabre.evaluation  # K episodes with common random numbers, or one
        task = evaluation_task(self.config.env, ev.episodes, ev.aggregate,
                               vars(ev.perturbations))
        in_process = _workers(self.workers, self.dask) == 1  # cannot stop an evaluation
        return make_evaluator(task, workers=self.workers,
                              dask=self.dask, timeout=None if in_process else self.config.timeout)

    def checkpoint_writer(self) -> Any:
        """The ``sabre.CheckpointWriter`` of this run: ``checkpoints/gen_NNNN.zip``, the
        newest ``KeepCheckpoints`` kept, the resolved configuration stored with each."""
        from sabre import CheckpointWriter

        return CheckpointWriter(self.layout.checkpoint, keep=self.config.keep_checkpoints,
                                pattern="gen_*.zip",
                                extra={"evolve_config": _as_json(self.config.to_dict())})

    def run(self, progress: Callable[[Any], None] | None = None,
            stop: StopFlag | None = None) -> dict[str, Any]:
        """Evolve until a stop criterion holds; return the summary (also in ``summary.json``).

        The loop is SABRE's (:meth:`sabre.Sabre.run`); this run's records, checkpoints,
        progress and limits are its hooks (:mod:`.run_hooks`).

        Parameters
        ----------
        progress : callable, optional
            ``progress(report: sabre.GenerationReport)`` after every generation, its
            ``time_left`` including the time limit.
        stop : StopFlag, optional
            Checked between generations.
        """
        from sabre import stop_message

        from .preflight import FailedGenerationHook
        from .run_hooks import STOP_FORMATS, LimitsHook, ProgressHook, RecordsHook

        if self.sabre.generation == 0 and not self.layout.checkpoint(0).is_file():
            try:  # before the clock starts: a run killed in generation 0 resumes from here
                with disk_errors(self.layout):
                    self.checkpoint_writer().write(self.sabre)
            except BaseException:
                self._finish("failed", 0.0)
                raise
        started = time.monotonic()
        own_evaluator = self._evaluator is None
        evaluator = self._make_evaluator() if own_evaluator else self._evaluator
        if own_evaluator:  # our task takes packed graphs: each structure is pickled once
            self.sabre.candidate = _packed_candidate()
        writer = self.checkpoint_writer()
        hooks = [FailedGenerationHook(), RecordsHook(self, started), writer,
                 LimitsHook(stop, self.config.time_limit, started)]
        if progress is not None:
            hooks.append(ProgressHook(progress, self.config.time_limit, started))
        status = "failed"
        try:
            with disk_errors(self.layout):  # a full disk: one error naming the file
                self.sabre.run(evaluator, hooks=hooks)
            self.stop_reason = stop_message(self.sabre.stop_reasons, STOP_FORMATS)
            status = "interrupted" if stop else "finished"
            if self.sabre.best is not None:
                from .rescored import rescored_summary

                self.rescored = rescored_summary(self.sabre, self.config.env)
        except RunError as exc:  # a broken setup or a full disk: metadata.json says why
            self.stop_reason = str(exc)
            raise
        except KeyboardInterrupt as exc:  # signals.Aborted says which signal it was
            status = "aborted"
            what = "SIGTERM" if getattr(exc, "signum", None) == signal.SIGTERM else "Ctrl-C"
            self.stop_reason = (f"aborted (a second {what}) during a generation; resume from the "
                                "last checkpoint")
            raise
        finally:
            if own_evaluator:
                evaluator.close()
            self._finish(status, time.monotonic() - started)
        return self.summary()

    # --- after a generation -------------------------------------------------------------------

    def _species_of(self) -> dict[int, int]:
        return {id(m): sp.key for sp in self.sabre.species for m in sp.members}

    def record(self, report: Any, session_time: float) -> None:
        """Write one generation: its fitness-log and species rows, the logbook, the best
        graphs and the running summary (the checkpoint follows).

        Parameters
        ----------
        report : sabre.GenerationReport
        session_time : float
            Wall time of this session so far (s).
        """
        s = self.sabre
        gen = report.generation
        elapsed = self._elapsed_before + session_time
        layout = self.layout
        species = self._species_of()
        rows = []
        for genome, result in zip(report.evaluated, report.results, strict=True):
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
        self._save_graphs(gen_best, layout.generation_best(gen), layout.generation_best(gen, flat=True))
        best = s.best
        if best.uid != self._best_uid or not layout.best.is_file():
            self._save_graphs(best, layout.best, layout.best_flat)
            self._best_uid = best.uid
        self._write_summary(status="running", wall_time=elapsed)

    def _save_graphs(self, genome: Any, path: Path, flat_path: Path) -> None:
        """Write a genome's graph and its c_bagel version (``bagel.save_graph``'s files).

        Their texts are kept for the last few genomes: the best of a generation is mostly
        the one before it (an elite), and flattening and writing 200 nodes is not free.
        """
        texts = self._graph_texts.get(genome.uid)
        if texts is None:
            from bagel import validate
            from bagel.io import graph_to_yaml_string

            from .export import to_c_bagel

            flat = to_c_bagel(genome.graph)  # flattening validates the graph first
            validate(flat)
            text = graph_to_yaml_string(genome.graph)
            _write_text(path, text)
            texts = (text, graph_to_yaml_string(flat))
            kept = list(self._graph_texts.items())[-3:]
            self._graph_texts = {**dict(kept), genome.uid: texts}
        else:
            _write_text(path, texts[0])
        _write_text(flat_path, texts[1])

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
        if self.rescored is not None:
            data["rescored"] = self.rescored
        write_json(self.layout.summary, data)

    def _finish(self, status: str, session_time: float) -> None:
        total = self._elapsed_before + session_time
        # Called while an error propagates too: then a full disk must not hide that error.
        # metadata.json first: on a nearly full disk its status matters most.
        failing = sys.exc_info()[0] is not None
        self.metadata.update(status=status, end_time=now_iso(), stop_reason=self.stop_reason,
                             wall_time_s=total)
        with disk_errors(self.layout, suppress=failing):
            write_json(self.layout.metadata, self.metadata)
        if self.sabre.generation > 0:
            with disk_errors(self.layout, suppress=failing):
                self._write_summary(status=status, wall_time=total)


def _write_text(path: Path, text: str) -> None:
    """Write ``text`` to ``path`` through a temporary file (never half-written)."""
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)


def _packed_candidate() -> Callable[[Any], Any]:
    """``candidate(genome)``: the genome's graph as a ``PackedGraph`` (see
    :mod:`bolero_core.parallel.packing`), with the same numbers."""
    from bolero_core.parallel.packing import GraphPacker

    packer = GraphPacker()
    return lambda genome: packer(genome.graph)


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


#: SABRE's keys among :data:`RESUME_MAY_CHANGE`: a resumed run takes them from config.yml.
_SABRE_STOP_KEYS = tuple(key for section, key in sorted(RESUME_MAY_CHANGE)
                         if section == "BehaviorSearch")


def _as_json(data: Any) -> Any:
    """``data`` as JSON gives it back (tuples become lists), for comparisons."""
    return json.loads(json.dumps(data))


def _newest_checkpoint(layout: RunLayout) -> Any:
    """The run restored from the newest readable checkpoint, or None if there is none.

    A damaged checkpoint is skipped with a warning; one of wrong content is an error.
    """
    from sabre import CheckpointError, Sabre

    found = layout.checkpoint_files()
    for path in reversed(found):
        try:
            sabre = Sabre.from_checkpoint(path)
        except CheckpointError as exc:
            if not exc.damaged:
                raise
            warnings.warn(f"{exc}; trying the checkpoint before it", RunWarning, stacklevel=3)
            continue
        if path != found[-1]:
            warnings.warn(f"resuming from {path} (generation {sabre.generation})", RunWarning,
                          stacklevel=3)
        return sabre
    old = sorted(layout.checkpoints.glob("gen_*.pkl"))
    if old and not found:
        raise RunError(f"{old[-1]}: a pickle checkpoint of an older pybolero; it is not loaded "
                       "because unpickling can run code (start the run again with --config "
                       f"{layout.config})")
    return None


def _first_difference(old: Any, new: Any, path: tuple = ()) -> tuple | None:
    """``(path, old value, new value)`` of the first key where two configurations differ."""
    if path in RESUME_MAY_CHANGE:
        return None
    if isinstance(old, dict) and isinstance(new, dict):
        for key in [*old, *(k for k in new if k not in old)]:
            found = _first_difference(old.get(key), new.get(key), (*path, key))
            if found is not None:
                return found
        return None
    return None if old == new else (path, old, new)


def _check_unchanged(layout: RunLayout, on_disk: EvolveConfig, stored: Any) -> None:
    """Refuse an edit of ``config.yml`` since the checkpoint, except :data:`RESUME_MAY_CHANGE`."""
    if stored is None:
        return
    found = _first_difference(stored, _as_json(on_disk.to_dict()))
    if found is None:
        return
    path, old, new = found
    from bolero_core.config import load

    lines = load(layout.config).lines
    line = next((lines[path[:n]] for n in range(len(path), 0, -1) if path[:n] in lines), None)
    where = f"{layout.config}:{line}" if line is not None else str(layout.config)
    raise RunError(f"{where}: {'.'.join(map(str, path))} was {old!r} when the run started and "
                   f"is now {new!r}; a resumed run keeps its configuration (only the budget, "
                   "the stop criteria, TimeLimit, KeepCheckpoints and Timeout may change): undo "
                   f"the edit, or start a new run with --config {layout.config}")
