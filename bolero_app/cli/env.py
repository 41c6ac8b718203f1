"""``bolero eval`` and ``bolero replay``: score and show a controller on the robot.

The work is done by :mod:`locomotion_env`; these commands parse options and print.
Results go to stdout, messages to the stderr console. A bad graph, configuration or
robot file raises an error that ``main()`` prints as one red line (exit status 2).
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import typer

from .app import app, console

__all__ = ["eval_cmd", "replay_cmd"]

_CONFIG_HELP = "Environment configuration (YAML, Listing 2 keys; default: EASY4, 30 s)."


def _load_controller(graph: str):
    import bagel
    from locomotion_env.report import find_graph_file

    from ..evolution.layout import is_run_folder, resolve_graph

    if is_run_folder(graph):  # a results folder of bolero evolve: its best graph
        return bagel.load_graph(str(resolve_graph(graph)))
    return bagel.load_graph(str(find_graph_file(graph)))


def _config_of(graph: str, config: Path | None) -> Path | None:
    """A results folder's own environment (its config.yml) unless --config is given."""
    from ..evolution.layout import RunLayout, is_run_folder

    if config is None and is_run_folder(graph):
        return RunLayout(Path(graph)).config
    return config


@app.command("eval")
def eval_cmd(
    graph: str = typer.Argument(..., help="Controller graph (.yml): a path, a shipped graph name, "
                                          "or a results folder of bolero evolve (its best)."),
    config: Path = typer.Option(None, "--config", "-c", help=_CONFIG_HELP),
    as_json: bool = typer.Option(False, "--json", help='Print {"fitness": ..., "metrics": {...}}.'),
    seed: int = typer.Option(None, "--seed", help="Seed of the start-pose noise (if configured)."),
    robust: int = typer.Option(None, "--robust", min=1, metavar="N",
                               help="Instead: re-evaluate under ground friction 0.7 and 0.9, a "
                                    "10 % heavier torso and N start poses with 0.05 rad of "
                                    "noise, and print speed and fitness per condition."),
) -> None:
    """Score a controller graph with the paper's fitness and print every term."""
    import locomotion_env
    from locomotion_env.report import metrics_json, metrics_rows

    if robust is not None:
        _robustness(graph, config, robust, as_json)
        return

    fitness, metrics = locomotion_env.evaluate(_load_controller(graph), _config_of(graph, config),
                                               seed)
    if as_json:
        typer.echo(metrics_json(fitness, metrics))
        return
    from rich.console import Console
    from rich.table import Table

    table = Table(title=f"{graph}: fitness {fitness:.6g}")
    for column in ("term", "value", "unit", "meaning"):
        table.add_column(column, justify="right" if column == "value" else "left")
    for row in metrics_rows(metrics):
        table.add_row(*row)
    Console(soft_wrap=True).print(table)
    if metrics.failure:
        console.print(f"[yellow]failed:[/yellow] {metrics.failure}", highlight=False, soft_wrap=True)


def _robustness(graph: str, config: Path | None, n_poses: int, as_json: bool) -> None:
    """Print the robustness check of ``graph`` (one row per condition)."""
    import json

    from rich.console import Console
    from rich.table import Table

    from locomotion_env.robustness import default_perturbations, evaluate_robustness, summarise

    rows = evaluate_robustness(_load_controller(graph), _config_of(graph, config),
                               default_perturbations(n_poses))
    summary = summarise(rows)
    if as_json:
        typer.echo(json.dumps({"episodes": rows, "summary": summary}, indent=1))
        return
    table = Table(title=f"{graph}: robustness")
    for column in ("condition", "episodes", "collisions", "speed min / median / max (m/s)",
                   "fitness min / median / max"):
        table.add_column(column)
    for s in summary:
        table.add_row(s["perturbation"], str(s["n"]), str(s["collisions"]),
                      f"{s['speed_min']:.3f} / {s['speed_median']:.3f} / {s['speed_max']:.3f}",
                      f"{s['fitness_min']:.4g} / {s['fitness_median']:.4g} / "
                      f"{s['fitness_max']:.4g}")
    Console(soft_wrap=True).print(table)


@app.command("replay")
def replay_cmd(
    graph: str = typer.Argument(..., help="Controller graph (.yml): a path, a shipped graph name, "
                                          "or a results folder of bolero evolve (its best)."),
    video: Path = typer.Option(None, "--video", help="Write an MP4 video (offscreen rendering)."),
    viewer: bool = typer.Option(False, "--viewer", help="Play in MuJoCo's viewer (needs a display)."),
    seconds: float = typer.Option(None, "--seconds", "-s", min=0.01,
                                  help="Simulated seconds to show [default: the whole episode]."),
    config: Path = typer.Option(None, "--config", "-c", help=_CONFIG_HELP),
    fps: int = typer.Option(30, help="Video frame rate."),
    width: int = typer.Option(640, help="Video width (pixels)."),
    height: int = typer.Option(480, help="Video height (pixels)."),
    seed: int = typer.Option(None, "--seed", help="Seed of the start-pose noise (if configured)."),
) -> None:
    """Simulate a controller graph and show it: an MP4 video (tracking camera) or the viewer."""
    if video is None and not viewer:
        raise typer.BadParameter("give --video OUT.mp4 or --viewer")
    if "mujoco" not in sys.modules:
        os.environ.setdefault("MUJOCO_GL", "egl" if video is not None else "glfw")
    import locomotion_env
    from locomotion_env.evaluation import as_config, simulate_episode
    from locomotion_env.render import view_states, write_video

    cfg = as_config(_config_of(graph, config))
    if seconds is not None and seconds * 1000.0 < cfg.max_time_ms:
        ms = max(cfg.timestep_ms, round(seconds * 1000.0 / cfg.control_period_ms) * cfg.control_period_ms)
        cfg = cfg.replace(MaxTime=ms, EvaluationCountdown=min(cfg.countdown_ms, ms - cfg.control_period_ms)
                          if ms > cfg.control_period_ms else 0.0)
    robot = locomotion_env.load_robot(cfg)
    outcome = simulate_episode(_load_controller(graph), robot, seed, record_states=True)
    metrics = outcome.metrics(robot)
    end = "collision" if metrics.collided else (metrics.failure or "end of episode")
    console.print(f"simulated {metrics.duration_s:.2f} s ({end}); fitness {metrics.fitness:.6g}",
                  highlight=False, soft_wrap=True)
    if video is not None:
        frames = write_video(robot, outcome.states, video, fps=fps, width=width, height=height,
                             seconds=seconds)
        console.print(f"wrote {frames} frames to {video}", highlight=False, soft_wrap=True)
    if viewer:
        view_states(robot, outcome.states, seconds)
