"""Evolve, inspect and reuse a controller from Python (a tiny run; docs/evolve.md).

Runs two generations of six individuals on 2 s episodes into a temporary results folder,
then plots the learning curve and the gait, exports the best graph for c_bagel and drives
it with ``bagel.GraphController``. Takes well under a minute.

    python examples/evolve_python_api.py [--keep DIR]
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import yaml

import bagel
from bolero_app.evolution import EvolutionRun, export_c_bagel, load_evolve_config
from bolero_app.evolution.episode_plots import plot_gait
from bolero_app.evolution.plots import plot_learning_curve
from locomotion_env.episode_record import record_episode

TINY = {
    "BehaviorSearch": {"type": "sabre_behavior_search", "population_size": 6,
                       "perturbation": {"sigma_init": 0.02, "indpb": 0.3}},
    "Environment": {"type": "locomotion_environment", "MaxTime": 2000,
                    "EvaluationCountdown": 500},
    "Controller": {"MaxEvaluations": 100},
}


def main(folder: Path) -> None:
    config_file = folder / "tiny.yml"
    config_file.write_text(yaml.safe_dump(TINY))
    cfg = load_evolve_config(config_file).with_overrides(max_generations=2)
    run = EvolutionRun.create(cfg, folder / "run", workers=1)
    summary = run.run(progress=lambda info: print(
        f"generation {info.generation}: best fitness {info.best_fitness:.4g}, "
        f"speed {info.best_metrics['mean_speed']:.3f} m/s"))
    print(f"{summary['stop_reason']}; best fitness {summary['best_fitness']:.4g} after "
          f"{summary['evaluations']} evaluations")

    plot_learning_curve(run.layout.root, folder / "learning_curve.png")
    record = record_episode(bagel.load_graph(run.layout.best), cfg.env, label="best")
    plot_gait(record, folder / "gait.png")
    export_c_bagel(run.layout.root, folder / "controller_c_bagel.yml")

    controller = bagel.GraphController(run.layout.best)
    controller.reset()
    targets = controller.step({})
    print(f"first joint targets: fl_knee {targets['fl_knee']:.3f} rad, "
          f"{controller.step_seconds_ * 1e3:.2f} ms per step")
    print(f"wrote {', '.join(sorted(p.name for p in folder.iterdir()))} in {folder}")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--keep", type=Path, help="write into this folder instead of a temporary one")
    args = parser.parse_args()
    if args.keep is not None:
        args.keep.mkdir(parents=True, exist_ok=True)
        main(args.keep)
    else:
        with tempfile.TemporaryDirectory() as tmp:
            main(Path(tmp))
