"""``LocomotionEnvironment``: the benchmark behind bolero_core's Environment interface.

Registered as ``locomotion_environment`` (the ``type:`` of the paper's Listing 2).
Per step the behaviour reads the observation vector (``observation_names``) and writes
one joint target (rad) per actuator (``action_names``). The feedback of an episode is
minus the paper's fitness (bolero_core maximises rewards); the fitness and every term
are in ``metrics_`` after the episode.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from bolero_core.environment import Environment

from .config import EnvConfig
from .errors import EnvConfigError
from .evaluation import as_config
from .fitness import EpisodeMetrics
from .robot import RobotModel, load_robot
from .simulation import StepSimulator

__all__ = ["LocomotionEnvironment"]


class LocomotionEnvironment(Environment):
    """Quadruped locomotion scored with the paper's fitness (equations 1 to 3).

    Parameters
    ----------
    config : EnvConfig, mapping, YAML path, optional
        Environment configuration; or give its CamelCase keys as keyword arguments
        (``MaxTime=30000, EvaluationCountdown=1000, ...``), as a config file's
        ``Environment:`` section does.
    seed : int, optional
        Seed of the sequence of start-pose noise seeds (one per episode; the noise is
        off unless ``StartPoseNoise`` > 0).
    config_dir : str, optional
        Folder that relative file names of the keys are looked up in first (the config
        runner passes the configuration file's folder).
    **keys
        Configuration keys (see :mod:`locomotion_env.config`).

    Attributes
    ----------
    metrics_ : EpisodeMetrics or None
        Metrics of the last finished episode.
    """

    def __init__(self, config: EnvConfig | Mapping | str | Path | None = None,
                 seed: int | None = None, config_dir: str | None = None, **keys: Any) -> None:
        if config is not None and keys:
            raise EnvConfigError("give either config or configuration keys, not both")
        self.config = (as_config(config) if config is not None
                       else EnvConfig.from_mapping(keys, base_dir=config_dir))
        self.seed = seed
        self.robot: RobotModel | None = None
        self.metrics_: EpisodeMetrics | None = None
        self._sim: StepSimulator | None = None
        self._targets: np.ndarray | None = None
        self._rng = np.random.default_rng(seed)

    # ---- pickling: the MuJoCo objects are rebuilt, not pickled ----------------------------
    def __getstate__(self) -> dict:
        state = self.__dict__.copy()
        state["_initialised"] = self._sim is not None
        state["robot"] = state["_sim"] = state["_targets"] = None
        return state

    def __setstate__(self, state: dict) -> None:
        initialised = state.pop("_initialised", False)
        self.__dict__.update(state)
        if initialised:  # a fresh simulator: call reset() before stepping
            self.init()

    # ---- bolero_core.Environment -------------------------------------------------------
    def init(self) -> None:
        """Load the model (once per process) and allocate the simulator."""
        self.robot = load_robot(self.config)
        self._sim = StepSimulator(self.robot)
        self._targets = np.zeros(self.robot.n_act)

    def _require(self) -> StepSimulator:
        if self._sim is None:
            raise RuntimeError("call init() before using the environment")
        return self._sim

    def reset(self) -> None:
        """Start a new episode at the home pose (plus start-pose noise if configured)."""
        sim = self._require()
        sim.reset(int(self._rng.integers(2**31)))
        self._targets[:] = 0.0
        self.metrics_ = None

    def get_num_inputs(self) -> int:
        """Number of actuators: one joint target (rad) each."""
        self._require()
        return self.robot.n_act

    def get_num_outputs(self) -> int:
        """Length of the observation vector."""
        self._require()
        return len(self.robot.observation_names)

    def get_outputs(self, values: np.ndarray) -> None:
        """Write the observation, shape (n_outputs,), into ``values``."""
        self._require().observe(values)

    def set_inputs(self, values: np.ndarray) -> None:
        """Take joint targets, shape (n_inputs,), in actuator order (rad)."""
        self._require()
        self._targets[:] = values

    def step_action(self) -> None:
        """Simulate one control period with the last targets."""
        sim = self._require()
        if not sim.done:
            sim.step(self._targets)

    def is_evaluation_done(self) -> bool:
        """True after MaxTime, a collision, or a failure."""
        return self._require().done

    def get_feedback(self) -> np.ndarray:
        """Minus the paper's fitness of the finished episode, shape (1,)."""
        sim = self._require()
        if not sim.done:
            sim.fail("episode stopped before its end")
        self.metrics_ = sim.outcome().metrics(self.robot)
        return np.array([-self.metrics_.fitness])

    def is_behavior_learning_done(self) -> bool:
        """Never: the benchmark has no solved threshold."""
        return False

    def get_maximum_feedback(self) -> float:
        """0: the fitness is never negative."""
        return 0.0

    # ---- names ------------------------------------------------------------------------
    @property
    def observation_names(self) -> tuple[str, ...]:
        """Names of the observation vector's entries."""
        self._require()
        return self.robot.observation_names

    @property
    def action_names(self) -> tuple[str, ...]:
        """Actuator names, the order of the action vector."""
        self._require()
        return self.robot.actuator_names
