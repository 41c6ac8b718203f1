"""New graph files from templates (``bolero graph new ...``)."""

from __future__ import annotations

from pathlib import Path

from bagel import BagelError, Graph, ParameterView, save_graph
from bagel.cpg import new_controller

__all__ = ["write_cpg_controller"]


def write_cpg_controller(output: str | Path, legs: int = 4, joints_per_leg: int = 4,
                         kernels: int = 2, *, frequency: float = 0.5, duty: float = 0.5,
                         frequency_input: bool = False, force: bool = False
                         ) -> tuple[Graph, int]:
    """Write a new CPG controller graph (:func:`bagel.cpg.new_controller`) to ``output``.

    Parameters
    ----------
    output : str or Path
        The graph file to write (``.yml``).
    legs, joints_per_leg, kernels : int
        L legs, J joints per leg, K Gaussian kernels per joint pattern.
    frequency : float
        Gait frequency (Hz).
    duty : float
        Duty of every leg (fraction of the cycle in stance).
    frequency_input : bool
        Add a graph input ``frequency`` (Hz) added to the tuned frequency.
    force : bool
        Overwrite an existing file.

    Returns
    -------
    graph : Graph
        The graph written.
    n_declared : int
        Its number of declared (tunable, bounded) parameters.

    Raises
    ------
    BagelError
        If ``output`` exists and ``force`` is false, or for values out of range.
    """
    output = Path(output)
    if output.exists() and not force:
        raise BagelError(f"{output} exists already (use --force to overwrite it)")
    graph = new_controller(legs, joints_per_leg, kernels, frequency=frequency, duty=duty,
                           frequency_input=frequency_input)
    save_graph(graph, output)
    return graph, len(ParameterView(graph, declared_only=True))
