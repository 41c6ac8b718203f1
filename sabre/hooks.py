"""What SABRE's one generation loop tells the code around it, and how that code joins in.

After every generation :meth:`sabre.Sabre.tell` builds one :class:`GenerationReport`
and hands it to each hook's :meth:`RunHook.on_generation`, in order; before every
generation :meth:`sabre.Sabre.stop` asks each hook's :meth:`RunHook.should_stop`
for reasons to stop (pycma style: a dict of criterion to value, empty to go on).
An application adds its records, checkpoints and progress display as hooks instead
of running a loop of its own; :class:`CheckpointWriter` is the checkpoint hook.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .algorithm import Sabre

__all__ = ["GenerationReport", "RunHook", "CallbackHook", "CheckpointWriter", "stop_message",
           "STOP_MESSAGES"]

#: How :func:`stop_message` words SABRE's own stop criteria (``{}``: the criterion's value).
STOP_MESSAGES = {
    "target_fitness": "target fitness {} reached",
    "max_evaluations": "max_evaluations {} reached",
    "max_generations": "max_generations {} reached",
    "max_stagnant_generations": "no better fitness in {} generations",
}


@dataclass
class GenerationReport:
    """One generation of a SABRE run, as the hooks (and ``callback=``) receive it.

    Attributes
    ----------
    generation : int
        Index of the generation just evaluated (0 is the initial population).
    evaluations : int
        Evaluations so far, in total.
    best_fitness : float
        Lowest fitness found so far (hall of fame).
    median_fitness : float
        Median fitness of this generation.
    best_metrics : dict of str to float
        Metrics of the best individual so far.
    n_species : int
        Species after this generation's speciation.
    threshold : float
        Compatibility threshold for the next generation.
    max_evaluations, max_generations : int or None
        The budget.
    evaluated : list of Genome
        The genomes evaluated in this generation, in the order :meth:`Sabre.ask` gave.
    results : list of EvaluationResult
        Their results, in the same order.
    generation_time : float
        Wall time of this generation, from ``ask`` to the end of ``tell`` (s).
    elapsed : float
        Wall time since this session's first ``ask`` (s).
    session_evaluations : int
        Evaluations in this session.
    time_left : float or None
        Estimated wall time to the end of the budget (s); an application may lower it
        (``dataclasses.replace``) for limits of its own.
    """

    generation: int
    evaluations: int
    best_fitness: float
    median_fitness: float
    best_metrics: dict[str, float] = field(default_factory=dict)
    n_species: int = 0
    threshold: float = 0.0
    max_evaluations: int | None = None
    max_generations: int | None = None
    evaluated: list = field(default_factory=list, repr=False)
    results: list = field(default_factory=list, repr=False)
    generation_time: float = math.nan
    elapsed: float = math.nan
    session_evaluations: int = 0
    time_left: float | None = None

    @property
    def evaluations_per_second(self) -> float:
        """Evaluations per wall-time second in this session (NaN before any time passed)."""
        return self.session_evaluations / self.elapsed if self.elapsed > 0 else math.nan


class RunHook:
    """Base of the hooks of a SABRE run; every method does nothing.

    Subclass it and override what you need; pass instances as ``hooks=`` to
    :class:`sabre.Sabre` or :meth:`sabre.Sabre.run`.
    """

    def on_generation(self, sabre: Sabre, report: GenerationReport) -> None:
        """Called after every generation (after speciation and the logbook)."""

    def should_stop(self, sabre: Sabre) -> dict[str, Any]:
        """Reasons to stop before the next generation (criterion -> value); empty: go on."""
        return {}


class CallbackHook(RunHook):
    """A plain ``callback(report)`` as a hook (what ``Sabre(callback=...)`` adds)."""

    def __init__(self, callback: Callable[[GenerationReport], None]) -> None:
        self.callback = callback

    def on_generation(self, sabre: Sabre, report: GenerationReport) -> None:
        self.callback(report)


class CheckpointWriter(RunHook):
    """Writes the run's checkpoint after every ``every`` generations.

    Parameters
    ----------
    path : str, Path or callable
        The checkpoint file, or ``path(generations) -> Path`` for one file per
        generation count.
    every : int
        Write after every this many generations.
    keep : int, optional
        With one file per generation: keep the newest ``keep`` files that match
        ``pattern`` in the checkpoint's folder, delete older ones (after the write).
    pattern : str
        Glob of those files (sorted by name, oldest first).
    extra : mapping or callable, optional
        JSON data of the application stored with the state (see
        :meth:`sabre.Sabre.save_checkpoint`), or ``extra(sabre)`` giving it.
    """

    def __init__(self, path: str | Path | Callable[[int], Path], every: int = 1, *,
                 keep: int | None = None, pattern: str = "gen_*",
                 extra: Mapping[str, Any] | Callable[[Sabre], Mapping[str, Any]] | None = None
                 ) -> None:
        self.path = path
        self.every = int(every)
        self.keep = keep
        self.pattern = pattern
        self.extra = extra

    def path_for(self, generations: int) -> Path:
        """The checkpoint file after ``generations`` completed generations."""
        return Path(self.path(generations) if callable(self.path) else self.path)

    def write(self, sabre: Sabre) -> Path:
        """Write the checkpoint now (and prune old ones); return its path."""
        extra = self.extra(sabre) if callable(self.extra) else self.extra
        path = sabre.save_checkpoint(self.path_for(sabre.generation), extra=extra)
        if self.keep is not None:
            for old in sorted(path.parent.glob(self.pattern))[:-self.keep]:
                old.unlink(missing_ok=True)
        return path

    def on_generation(self, sabre: Sabre, report: GenerationReport) -> None:
        if sabre.generation % self.every == 0:
            self.write(sabre)


def stop_message(reasons: Mapping[str, Any], formats: Mapping[str, str] | None = None) -> str:
    """The reasons of :meth:`sabre.Sabre.stop` as one line (``""`` for none).

    A text value is used as it is; other values go into the criterion's entry of
    ``formats`` or :data:`STOP_MESSAGES`, else read ``criterion value``.
    """
    table = {**STOP_MESSAGES, **(formats or {})}
    parts = []
    for key, value in reasons.items():
        if isinstance(value, str):
            parts.append(value)
        elif key in table:
            parts.append(table[key].format(value))
        else:
            parts.append(f"{key} {value}")
    return "; ".join(parts)
