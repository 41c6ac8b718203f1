"""Locomotion evolution runs: the results folder, its logs, plots and report (``docs/evolve.md``).

- :mod:`.evolve_config`: the ``bolero evolve`` configuration (Listing 2 shape) and its default;
- :mod:`.evolve`: :class:`~.evolve.EvolutionRun`, SABRE's loop with logs, checkpoints, resume
  (its hooks in :mod:`.run_hooks`; the task is ``locomotion_env.LocomotionTask``);
- :mod:`.layout`, :mod:`.records`, :mod:`.metadata`: the folder, its CSV logs, its metadata;
- :mod:`.plots`, :mod:`.report`, :mod:`.figures`: learning curve, species, the HTML report;
- :mod:`.export`: graphs for DFKI's c_bagel.

SABRE, bagel and locomotion_env are imported inside functions only (DESIGN.md section 2).
"""

from __future__ import annotations

from .evolve import EvolutionRun, StopFlag, sigint_stops
from .evolve_config import EvolveConfig, default_evolve_config_path, load_evolve_config
from .export import ExportError, export_c_bagel, to_c_bagel
from .layout import RunError, RunLayout, is_run_folder, resolve_graph

__all__ = [
    "EvolutionRun",
    "EvolveConfig",
    "ExportError",
    "RunError",
    "RunLayout",
    "StopFlag",
    "default_evolve_config_path",
    "export_c_bagel",
    "is_run_folder",
    "load_evolve_config",
    "resolve_graph",
    "sigint_stops",
    "to_c_bagel",
]
