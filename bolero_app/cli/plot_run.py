"""``bolero plot learning-curve|species RUN`` and ``bolero plot gait|joints|body|sideview GRAPH_OR_RUN``.

Run plots read the results folder's CSV logs; gait plots simulate a graph (a run's
best graph in the run's environment, or a graph file in the default environment or
``--config``). The image format follows the file name (.png, .svg, .pdf).
"""

from __future__ import annotations

from pathlib import Path

import typer

from .app import console
from .plot import plot_app

__all__ = ["learning_curve_cmd", "species_cmd", "gait_cmd", "joints_cmd", "body_cmd",
           "sideview_cmd"]

_OUT = typer.Option(..., "--output", "-o", help="Image file (.png, .svg or .pdf).")
_SOURCE = typer.Argument(..., help="Graph file (.yml), shipped graph name, or results folder.")
_CONFIG = typer.Option(None, "--config", "-c",
                       help="Environment configuration [default: the run's, or EASY4 30 s].")
_SECONDS = typer.Option(None, "--seconds", min=0.1,
                        help="Simulated seconds [default: the whole episode].")


def _wrote(path: Path) -> None:
    console.print(f"wrote {path}", highlight=False, soft_wrap=True)


@plot_app.command("learning-curve")
def learning_curve_cmd(run: Path = typer.Argument(..., help="Results folder of bolero evolve."),
                       output: Path = _OUT) -> None:
    """Fitness over the evaluations (best so far, best and median per generation) and speed."""
    from ..evolution.figures import check_figure_path
    from ..evolution.plots import plot_learning_curve

    plot_learning_curve(run, check_figure_path(output))
    _wrote(output)


@plot_app.command("species")
def species_cmd(run: Path = typer.Argument(..., help="Results folder of bolero evolve."),
                output: Path = _OUT) -> None:
    """Species sizes over the generations (stacked)."""
    from ..evolution.figures import check_figure_path
    from ..evolution.plots import plot_species

    plot_species(run, check_figure_path(output))
    _wrote(output)


def _record(source: str, config: Path | None, seconds: float | None):
    """Simulate the graph of ``source`` (a file or a run's best) and record the episode."""
    import bagel
    from locomotion_env import load_env_config
    from locomotion_env.episode_record import record_episode

    from ..evolution.layout import RunLayout, is_run_folder, resolve_graph

    graph_file = resolve_graph(source)
    env = None
    label = graph_file.name
    if config is not None:
        env = load_env_config(config)
    elif is_run_folder(source):
        env = load_env_config(RunLayout(Path(source)).config)
        label = f"best of {Path(source).name}"
    return record_episode(bagel.load_graph(graph_file), env, seconds=seconds, label=label)


def _window(start: float | None, end: float | None) -> tuple[float, float] | None:
    if start is None and end is None:
        return None
    if start is None or end is None or not end > start >= 0:
        raise typer.BadParameter("give both --start and --end, with 0 <= start < end")
    return start, end


@plot_app.command("gait")
def gait_cmd(source: str = _SOURCE, output: Path = _OUT, config: Path = _CONFIG,
             seconds: float = _SECONDS,
             start: float = typer.Option(None, "--start", help="Start of the window shown (s)."),
             end: float = typer.Option(None, "--end", help="End of the window shown (s).")) -> None:
    """Footfall diagram: stance and swing of each leg over time, with duty factors."""
    from bolero_app.evolution.episode_plots import plot_gait

    from ..evolution.figures import check_figure_path

    check_figure_path(output)
    plot_gait(_record(source, config, seconds), output, window=_window(start, end))
    _wrote(output)


@plot_app.command("joints")
def joints_cmd(source: str = _SOURCE, output: Path = _OUT, config: Path = _CONFIG,
               seconds: float = _SECONDS,
               start: float = typer.Option(None, "--start", help="Start of the window shown (s)."),
               end: float = typer.Option(None, "--end", help="End of the window shown (s).")) -> None:
    """Joint angles per leg over time, measured and (for open loop) commanded."""
    from bolero_app.evolution.episode_plots import plot_joints

    from ..evolution.figures import check_figure_path

    check_figure_path(output)
    plot_joints(_record(source, config, seconds), output, window=_window(start, end))
    _wrote(output)


@plot_app.command("body")
def body_cmd(source: str = _SOURCE, output: Path = _OUT, config: Path = _CONFIG,
             seconds: float = _SECONDS) -> None:
    """Torso height, roll, pitch and forward speed over the episode."""
    from bolero_app.evolution.episode_plots import plot_body

    from ..evolution.figures import check_figure_path

    check_figure_path(output)
    plot_body(_record(source, config, seconds), output)
    _wrote(output)


@plot_app.command("sideview")
def sideview_cmd(source: str = _SOURCE, output: Path = _OUT, config: Path = _CONFIG,
                 seconds: float = _SECONDS,
                 frames: int = typer.Option(12, "--frames", min=2, help="Stick figures per cycle."),
                 start: float = typer.Option(None, "--start",
                                             help="Start of the cycle (s) [default: the last].")) -> None:
    """The paper's Figure 6: torso and legs from the side over one control cycle."""
    from bolero_app.evolution.episode_plots import plot_sideview

    from ..evolution.figures import check_figure_path

    check_figure_path(output)
    plot_sideview(_record(source, config, seconds), output, frames=frames, start=start)
    _wrote(output)
