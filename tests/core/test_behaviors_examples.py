"""The examples of the behaviour family run, and Listing 1 learns what the paper shows."""

from __future__ import annotations

import importlib.util
from pathlib import Path

import numpy as np
import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"


def load(name: str):
    spec = importlib.util.spec_from_file_location(f"example_{name}", EXAMPLES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_obstacle_avoidance_listing_1_learns(tmp_path):
    """500 episodes: the final path is at least 4 times cheaper than the first episode's.

    Measured with seed 0: first episode -4213, final path -684 (6.2 times cheaper).
    """
    example = load("obstacle_avoidance")
    rewards, paths, env, final = example.listing_1(n_episodes=500, random_state=0)
    assert len(rewards) == 500
    final_path = paths[-1]
    assert final > rewards[0] / 4.0, f"first {rewards[0]:.0f}, final {final:.0f}"
    assert final > -1000.0
    # the final path reaches the goal and stays outside the obstacles (radius 0.1; measured
    # closest distance 0.133)
    assert np.linalg.norm(final_path[-1, :2] - 1.0) < 0.05
    distances = np.linalg.norm(final_path[:, np.newaxis, :2] - np.array(example.OBSTACLES), axis=2)
    assert distances.min() > 0.1
    example.plot(rewards, paths, env, tmp_path / "figure3.png")
    assert (tmp_path / "figure3.png").stat().st_size > 10_000


@pytest.mark.parametrize("name", ["dmp_imitation", "promp_conditioning"])
def test_quick_examples_write_their_figure(tmp_path, name):
    load(name).main(tmp_path)
    assert (tmp_path / f"{name}.png").exists()
