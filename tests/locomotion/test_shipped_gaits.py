"""The shipped gaits walk as their file headers say (30 s episodes, the paper's fitness).

Each file states its fitness, its terms and its speed, and the MuJoCo version they were
measured under. The walking claims (at least 0.25 m/s, no collision, nominal and in 5 of 5
noisy starts) hold on any version; the exact figures only under the version that measured
them, which must be the one pyproject.toml pins (one episode is chaotic: a MuJoCo release
moves a gait's fitness by several per cent). A change of the robot, the physics settings
or the graph engine that breaks a shipped gait should fail here, not on a user's machine.
"""

from __future__ import annotations

import re
import tomllib
from pathlib import Path

import mujoco
import pytest

import bagel
import locomotion_env as le
from bolero_data import graphs_dir
from locomotion_env.robustness import Perturbation, evaluate_robustness

SHIPPED = ["easy4_evolved.yml", "easy4_fast.yml"]
PYPROJECT = Path(__file__).resolve().parents[2] / "pyproject.toml"
WALKING_SPEED = 0.25  # m/s, the paper's target
NOISY_STARTS = Perturbation("start noise 0.05 rad", start_pose_noise=0.05, seeds=(1, 2, 3, 4, 5))
# header figure -> (metric, absolute tolerance: half a unit of the header's last digit)
FIGURES = {"fitness": ("fitness", 5e-4), "f_s": ("f_s", 5e-4), "f_t1": ("f_t1", 5e-4),
           "f_t2": ("f_t2", 5e-4), "speed": ("mean_speed", 5e-4), "p_x": ("p_x", 5e-3)}


def _header(path: Path) -> str:
    return path.read_text(encoding="utf-8").split("\nnodes:", 1)[0]


def _stated(path: Path) -> tuple[str, dict[str, float]]:
    """The MuJoCo version and the figures written in the file's header comment."""
    head = " ".join(line.lstrip("# ") for line in _header(path).splitlines())
    version = re.search(r"measured under mujoco ([0-9][0-9.]*[0-9])", head)
    fitness = re.search(r"30 s episode: paper fitness ([0-9.]+) \(f_s ([0-9.]+), "
                        r"f_t1 ([0-9.]+), f_t2 ([0-9.]+)", head)
    speed = re.search(r"mean forward speed ([0-9.]+) m/s, ([0-9.]+) m in 30 s", head)
    assert version and fitness and speed, (
        f"{path.name}: the header must state 'measured under mujoco X', '30 s episode: paper "
        f"fitness F (f_s A, f_t1 B, f_t2 C' and 'mean forward speed V m/s, D m in 30 s'")
    values = [float(v) for v in (*fitness.groups(), *speed.groups())]
    return version.group(1), dict(zip(FIGURES, values, strict=True))


def _pinned_mujoco() -> str:
    """The version of ``mujoco==X`` in pyproject.toml's dependencies."""
    deps = tomllib.loads(PYPROJECT.read_text(encoding="utf-8"))["project"]["dependencies"]
    pins = [m.group(1) for d in deps if (m := re.fullmatch(r"mujoco\s*==\s*([0-9.]+)", d))]
    assert len(pins) == 1, f"pyproject.toml must pin mujoco exactly (mujoco==X), has {deps}"
    return pins[0]


@pytest.mark.parametrize("name", SHIPPED)
def test_header_figures_were_measured_under_the_pinned_mujoco(name):
    measured, _ = _stated(graphs_dir() / name)
    assert measured == _pinned_mujoco(), (
        f"{name}: figures measured under mujoco {measured}, but pyproject.toml pins "
        f"{_pinned_mujoco()}: re-measure the header (bolero eval {name}, --robust N)")


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_gait_walks_nominally_and_in_5_of_5_noisy_starts(name):
    graph = bagel.load_graph(graphs_dir() / name)
    _, metrics = le.evaluate(graph, {"MaxTime": 30000}, seed=0)
    m = metrics.as_dict()
    rows = [{"perturbation": "nominal", "seed": 0, "mean_speed": m["mean_speed"],
             "collided": bool(m["collided"]), "failed": bool(m["failed"])}]
    rows += evaluate_robustness(graph, None, [NOISY_STARTS])
    assert len(rows) == 6
    for r in rows:
        where = f"{name}, {r['perturbation']}, seed {r['seed']}"
        assert not r["collided"] and not r["failed"], f"{where}: collided or failed"
        assert r["mean_speed"] >= WALKING_SPEED, f"{where}: {r['mean_speed']:.3f} m/s"


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_gait_scores_exactly_as_stated_under_the_pinned_mujoco(name):
    path = graphs_dir() / name
    measured, stated = _stated(path)
    here = mujoco.__version__
    if here != _pinned_mujoco():
        pytest.skip(f"{name}: figures measured under mujoco {measured}, this is mujoco {here} "
                    f"(not the pinned {_pinned_mujoco()}): the exact figures apply to the pin only")
    _, metrics = le.evaluate(bagel.load_graph(path), {"MaxTime": 30000}, seed=0)
    m = metrics.as_dict()
    wrong = [f"{key} {m[metric]:.6g} where the header states {stated[key]:g}"
             for key, (metric, tol) in FIGURES.items() if abs(m[metric] - stated[key]) > tol]
    assert not wrong, (f"{name}: " + "; ".join(wrong) +
                       f" (figures measured under mujoco {measured}; this is mujoco {here})")
