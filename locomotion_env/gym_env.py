"""Gymnasium adapter ``bolero/Easy4-v0`` (registered when ``locomotion_env`` is imported).

One ``step`` is one control period (10 ms by default). The per-step reward follows the
paper's terms, computed from the physics steps of the control period:

``r = dx - 0.01 * (theta + rho) * dt - 0.1 * slip * dt - 0.1 * (|roll| + |pitch|) * dt``

with ``dx`` the forward progress of the torso (m), ``theta`` and ``rho`` the mean motor
torque and joint load (Nm), ``slip`` the summed horizontal speed of feet that touch the
ground (m/s), roll and pitch in rad and ``dt`` the control period (s): progress is
rewarded, effort, sliding and tilt are penalised, as in f_t1, f_s and f_t2. Steps in the
unscored first ``EvaluationCountdown`` ms give 0. A collision (a non-foot geom touches
the ground) or a failure terminates the episode with reward -1; ``MaxTime`` truncates
it. The ``info`` of the last step holds ``metrics`` (every term) and ``paper_fitness``.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import gymnasium
import numpy as np

from .config import EnvConfig
from .evaluation import as_config
from .robot import load_robot
from .simulation import StepSimulator

__all__ = ["Easy4Env", "ENV_ID", "register_gym"]

ENV_ID = "bolero/Easy4-v0"
EFFORT_WEIGHT = 0.01
SLIP_WEIGHT = 0.1
TILT_WEIGHT = 0.1
COLLISION_REWARD = -1.0


class Easy4Env(gymnasium.Env):
    """The locomotion benchmark as a Gymnasium environment.

    Parameters
    ----------
    config : EnvConfig, mapping or YAML path, optional
        Environment configuration (default: the EASY4-like robot).
    render_mode : {"rgb_array", None}
        ``"rgb_array"`` renders the tracking camera offscreen.
    width, height : int
        Image size of ``render``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(self, config: EnvConfig | Mapping | str | Path | None = None,
                 render_mode: str | None = None, width: int = 640, height: int = 480) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.config = as_config(config)
        self.robot = load_robot(self.config)
        self._sim = StepSimulator(self.robot)
        self.render_mode = render_mode
        self._size = (width, height)
        self._renderer = None
        self._x = 0.0
        n_obs = len(self.robot.observation_names)
        self.observation_space = gymnasium.spaces.Box(-np.inf, np.inf, (n_obs,), np.float64)
        lo, hi = self.robot.ctrl_range[:, 0], self.robot.ctrl_range[:, 1]
        self.action_space = gymnasium.spaces.Box(lo, hi, (self.robot.n_act,), np.float64)

    @property
    def observation_names(self) -> tuple[str, ...]:
        """Names of the observation entries."""
        return self.robot.observation_names

    @property
    def action_names(self) -> tuple[str, ...]:
        """Actuator names, the order of the action."""
        return self.robot.actuator_names

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        self._sim.reset(int(self.np_random.integers(2**31)))
        self._x = float(self.robot.init_state[1 + self.robot.root_qpos_adr])
        return self._sim.observe().copy(), {}

    def step(self, action):
        sim = self._sim
        if sim.done:
            raise RuntimeError("the episode has ended; call reset()")
        dt = self.robot.config.control_period
        scored_from = self.robot.config.countdown_ms / 1000.0
        t0 = sim.time
        sim.step(np.asarray(action, dtype=float))
        outcome = None
        reward = 0.0
        sig = sim.last_signals()
        x = float(sim.state[1 + self.robot.root_qpos_adr])
        if sig is not None and len(sig) and t0 >= scored_from - 1e-9:
            reward = ((x - self._x)
                      - EFFORT_WEIGHT * float(np.mean(sig.torque_mean + sig.load_mean)) * dt
                      - SLIP_WEIGHT * float(np.mean(sig.slip_num)) * dt
                      - TILT_WEIGHT * float(np.mean(np.abs(sig.roll) + np.abs(sig.pitch))) * dt)
        self._x = x
        terminated = truncated = False
        info: dict[str, Any] = {}
        if sim.done:
            outcome = sim.outcome()
            metrics = outcome.metrics(self.robot)
            info["metrics"] = metrics.as_dict()
            info["paper_fitness"] = metrics.fitness
            if outcome.collision_step is not None or outcome.failure:
                terminated = True
                reward = COLLISION_REWARD
            else:
                truncated = True
        return sim.observe().copy(), float(reward), terminated, truncated, info

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        from .render import make_renderer, render_state

        if self._renderer is None:
            self._renderer = make_renderer(self.robot, *self._size)
        return render_state(self._renderer, self.robot, self._sim.state)

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None


def register_gym() -> None:
    """Register ``bolero/Easy4-v0`` with Gymnasium (once)."""
    if ENV_ID not in gymnasium.registry:
        gymnasium.register(id=ENV_ID, entry_point="locomotion_env.gym_env:Easy4Env",
                           disable_env_checker=False)
