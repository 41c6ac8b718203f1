"""Replaying episodes: offscreen video (``MUJOCO_GL=egl``) and the interactive viewer.

Frames come from the states recorded on the step path; rendering never changes the
simulation. The camera is the model's ``track`` camera when it has one, otherwise a
tracking camera on the evaluation body. Shadows and reflections are off for speed.
"""

from __future__ import annotations

import os
import time
from pathlib import Path

import mujoco
import numpy as np

from .errors import LocomotionError
from .robot import RobotModel

__all__ = ["make_renderer", "render_state", "write_video", "view_states", "frame_indices"]

_FULL = mujoco.mjtState.mjSTATE_FULLPHYSICS


class _Renderer:
    """A mujoco.Renderer with its data, camera and scene options."""

    def __init__(self, robot: RobotModel, width: int, height: int) -> None:
        m = robot.model
        if width > m.vis.global_.offwidth or height > m.vis.global_.offheight:
            raise LocomotionError(f"image {width}x{height} is larger than the model's offscreen "
                                  f"buffer {m.vis.global_.offwidth}x{m.vis.global_.offheight} "
                                  "(<visual><global offwidth offheight>)")
        try:
            self.renderer = mujoco.Renderer(m, height=height, width=width)
        except Exception as exc:  # noqa: BLE001 - GL setup errors come in many types
            raise LocomotionError(f"cannot create an offscreen renderer ({exc}); set MUJOCO_GL=egl "
                                  "(or osmesa) before Python imports mujoco") from None
        self.data = mujoco.MjData(m)
        cam_id = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_CAMERA, "track")
        self.camera: int | mujoco.MjvCamera
        if cam_id >= 0:
            self.camera = cam_id
        else:
            cam = mujoco.MjvCamera()
            cam.type = mujoco.mjtCamera.mjCAMERA_TRACKING
            cam.trackbodyid = robot.body_id
            cam.distance, cam.azimuth, cam.elevation = 1.6, 120.0, -20.0
            self.camera = cam
        self.model = m

    def close(self) -> None:
        self.renderer.close()


def make_renderer(robot: RobotModel, width: int = 640, height: int = 480) -> _Renderer:
    """An offscreen renderer for ``robot`` (close it when done)."""
    return _Renderer(robot, width, height)


def render_state(r: _Renderer, robot: RobotModel, state: np.ndarray) -> np.ndarray:
    """Render a full-physics state; returns an RGB image, shape (height, width, 3)."""
    mujoco.mj_setState(r.model, r.data, state, _FULL)
    mujoco.mj_forward(r.model, r.data)
    r.renderer.update_scene(r.data, camera=r.camera)
    r.renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
    r.renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
    return r.renderer.render()


def frame_indices(n_states: int, dt: float, fps: float, seconds: float | None = None) -> np.ndarray:
    """Indices of the recorded physics steps shown at ``fps`` frames per second."""
    if n_states == 0:
        return np.zeros(0, dtype=int)
    duration = n_states * dt if seconds is None else min(seconds, n_states * dt)
    times = np.arange(0.0, duration, 1.0 / fps)
    return np.minimum(np.round(times / dt).astype(int), n_states - 1)


def write_video(robot: RobotModel, states: np.ndarray, path: str | Path, *, fps: int = 30,
                width: int = 640, height: int = 480, seconds: float | None = None) -> int:
    """Write the recorded states as an MP4 video; returns the number of frames.

    Parameters
    ----------
    robot : RobotModel
    states : array, shape (n, n_state)
        Full-physics states of consecutive physics steps.
    path : path
        Output file (``.mp4``).
    fps, width, height : int
        Frame rate and image size.
    seconds : float, optional
        Only the first ``seconds`` of simulated time.
    """
    import imageio.v2 as imageio

    idx = frame_indices(states.shape[0], robot.model.opt.timestep, fps, seconds)
    r = make_renderer(robot, width, height)
    try:
        with imageio.get_writer(str(path), fps=fps, codec="libx264", macro_block_size=8) as writer:
            for i in idx:
                writer.append_data(render_state(r, robot, states[i]))
    finally:
        r.close()
    return int(idx.shape[0])


def view_states(robot: RobotModel, states: np.ndarray, seconds: float | None = None) -> None:
    """Play recorded states in real time in MuJoCo's interactive viewer (needs a display)."""
    if not os.environ.get("DISPLAY") and not os.environ.get("WAYLAND_DISPLAY"):
        raise LocomotionError("--viewer needs a display (DISPLAY is not set); use --video instead")
    import mujoco.viewer

    m = robot.model
    d = mujoco.MjData(m)
    idx = frame_indices(states.shape[0], m.opt.timestep, 60.0, seconds)
    with mujoco.viewer.launch_passive(m, d) as viewer:
        start = time.perf_counter()
        for i in idx:
            if not viewer.is_running():
                break
            mujoco.mj_setState(m, d, states[i], _FULL)
            mujoco.mj_forward(m, d)
            viewer.sync()
            delay = (i + 1) * m.opt.timestep - (time.perf_counter() - start)
            if delay > 0:
                time.sleep(delay)
