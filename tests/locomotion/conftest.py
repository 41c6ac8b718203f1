"""Fixtures of the locomotion tests: short episodes keep the default run fast."""

from __future__ import annotations

import pytest

import locomotion_env as le


@pytest.fixture(scope="session")
def short_config() -> le.EnvConfig:
    """The EASY4 benchmark cut to 3 s (1 s unscored)."""
    return le.EnvConfig.from_mapping({"MaxTime": 3000})


@pytest.fixture(scope="session")
def robot(short_config) -> le.RobotModel:
    return le.load_robot(short_config)
