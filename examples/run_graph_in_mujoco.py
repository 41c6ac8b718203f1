"""Drive the EASY4-like robot with a BAGEL graph in a plain MuJoCo loop (mujoco + bagel only).

This is how a controller is used outside the learning stack: load the graph, reset, and at
every 10 ms control step give it the observations by name and write its outputs, matched by
actuator name, to ``data.ctrl``. Observations offered (the graph reads those it has inputs
for, the shipped open-loop CPG reads none): ``time``, ``{joint}_pos``, ``{joint}_vel``,
``roll``, ``pitch``, ``yaw``, ``roll_rate``, ``pitch_rate``, ``yaw_rate`` and
``{leg}_contact`` (1 while the foot touches the ground), the names locomotion_env uses.

Run::

    python examples/run_graph_in_mujoco.py [--graph graphs/easy4_cpg.yml] [--seconds 10]
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import mujoco
import numpy as np

import bagel

ROOT = Path(__file__).resolve().parent.parent
CONTROL_PERIOD = 0.01  # s, the EASY4 controller rate


def torso_angles(quat: np.ndarray) -> tuple[float, float, float]:
    """Roll, pitch, yaw (rad) of a unit quaternion (w, x, y, z), z-y-x convention."""
    w, x, y, z = quat
    roll = math.atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y))
    pitch = math.asin(max(-1.0, min(1.0, 2 * (w * y - z * x))))
    yaw = math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))
    return roll, pitch, yaw


def main(argv: list[str] | None = None) -> dict:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--graph", default=str(ROOT / "graphs" / "easy4_cpg.yml"))
    parser.add_argument("--model", default=str(ROOT / "robots" / "easy4" / "scene.xml"),
                        help="MJCF scene with the robot and a floor")
    parser.add_argument("--seconds", type=float, default=10.0)
    args = parser.parse_args(argv)

    model = mujoco.MjModel.from_xml_path(args.model)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    controller = bagel.GraphController(args.graph)

    # outputs -> actuators by name; joints, feet and torso for the observations
    act = np.array([model.actuator(name).id for name in controller.actuator_names])
    joints = [model.joint(model.actuator_trnid[i, 0]).name for i in range(model.nu)]
    qadr = [model.joint(j).qposadr[0] for j in joints]
    vadr = [model.joint(j).dofadr[0] for j in joints]
    legs = list(dict.fromkeys(j.split("_")[0] for j in joints))  # fl, fr, rl, rr
    feet = {leg: model.geom(f"{leg}_foot").id for leg in legs}
    foot_ids = set(feet.values())
    torso = model.body("torso").id
    floor_body = 0  # the world body holds the floor
    n_sub = max(1, round(CONTROL_PERIOD / model.opt.timestep))

    controller.reset()
    x0 = data.qpos[:3].copy()
    n_steps = int(round(args.seconds / CONTROL_PERIOD))
    body_contact_at = None
    t_wall = time.perf_counter()
    for _ in range(n_steps):
        contacts = {leg: 0.0 for leg in legs}
        for c in data.contact[: data.ncon]:
            g1, g2 = int(c.geom1), int(c.geom2)
            if floor_body not in (model.geom_bodyid[g1], model.geom_bodyid[g2]):
                continue
            other = g2 if model.geom_bodyid[g1] == floor_body else g1
            if other in foot_ids:
                contacts[next(leg for leg, g in feet.items() if g == other)] = 1.0
            elif body_contact_at is None:
                body_contact_at = data.time
        roll, pitch, yaw = torso_angles(data.xquat[torso])
        rates = data.qvel[3:6]  # free joint angular velocity, body frame
        obs = {"time": data.time, "roll": roll, "pitch": pitch, "yaw": yaw,
               "roll_rate": rates[0], "pitch_rate": rates[1], "yaw_rate": rates[2]}
        obs.update({f"{j}_pos": data.qpos[a] for j, a in zip(joints, qadr, strict=True)})
        obs.update({f"{j}_vel": data.qvel[a] for j, a in zip(joints, vadr, strict=True)})
        obs.update({f"{leg}_contact": v for leg, v in contacts.items()})
        data.ctrl[act] = controller.step_array(obs)
        for _ in range(n_sub):
            mujoco.mj_step(model, data)
    wall = time.perf_counter() - t_wall

    dx, dy = data.qpos[0] - x0[0], data.qpos[1] - x0[1]
    result = {
        "seconds": n_steps * CONTROL_PERIOD,
        "forward_m": float(dx),
        "lateral_m": float(dy),
        "mean_speed_m_s": float(dx / (n_steps * CONTROL_PERIOD)),
        "torso_contact_s": body_contact_at,
        "controller_us_per_step": 1e6 * controller.step_seconds_,
        "real_time_factor": n_steps * CONTROL_PERIOD / wall,
    }
    for key, value in result.items():
        print(f"{key:>24}: {value if value is None else round(value, 4)}")
    return result


if __name__ == "__main__":
    main()
