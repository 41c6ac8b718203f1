"""Per-step signals of an episode, derived from recorded ``sensordata`` in one vectorised pass.

Both simulation paths (the step path and ``mujoco.rollout``) record, for every physics
step k, the ``sensordata`` that ``mj_step`` computed at the start of that step (time
``k * dt``, with the control of that step applied) and the joint speeds after it.
:func:`derive_signals` turns those into the scalar signals the fitness needs.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import mujoco
import numpy as np

from .errors import RobotModelError

__all__ = ["SensorLayout", "Signals", "derive_signals", "quat_to_rpy"]


@dataclass(frozen=True)
class SensorLayout:
    """Addresses of the environment's sensors in ``mjData.sensordata``.

    Attributes
    ----------
    nsensordata : int
        Length of ``sensordata``.
    torque : array of int, shape (n_act,)
        Motor torque of each actuator.
    reaction : array of int, shape (n_act, 3)
        Torque transmitted into each actuated joint's child body (site frame).
    off_axis : array, shape (n_act, 3, 3)
        Projection onto the plane normal to the joint axis (or axes) in the site frame;
        ``|off_axis @ reaction|`` is the joint's load.
    pos, quat, linvel, gyro : array of int, shapes (3,), (4,), (3,), (3,)
        Evaluation body position, orientation (w, x, y, z), linear velocity (world) and
        angular velocity (body frame).
    foot_contact : array of int, shape (n_feet,)
        Number of contacts of each foot with the world body.
    foot_vel : array of int, shape (n_feet, 3)
        Foot centre velocities (world).
    foot_pos : array of int, shape (n_feet, 3), or None
        Foot centre positions (only when ``FootPosZ`` is set).
    ground : int
        Number of contacts of any robot geom with the world body.
    off_axis_idx : array of int, shape (n_act, 2), or None
        When every motor axis is a coordinate axis of its sensor site: the addresses of
        the two other torque components (the load is their norm), a cheaper equivalent
        of ``off_axis``.
    """

    nsensordata: int
    torque: np.ndarray
    reaction: np.ndarray
    off_axis: np.ndarray
    pos: np.ndarray
    quat: np.ndarray
    linvel: np.ndarray
    gyro: np.ndarray
    foot_contact: np.ndarray
    foot_vel: np.ndarray
    foot_pos: np.ndarray | None
    ground: int
    off_axis_idx: np.ndarray | None = None

    @classmethod
    def from_model(cls, model: mujoco.MjModel, actuators, joints, body: str, feet,
                   with_foot_pos: bool = False) -> SensorLayout:
        """Find the sensors by their names (see ``locomotion_env.robot.SENSOR_NAMES``)."""
        S = mujoco.mjtSensor

        def adr(name: str, type_, dim: int) -> np.ndarray:
            sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, name)
            if sid < 0:
                raise RobotModelError(f"sensor {name!r} is missing")
            if int(model.sensor_type[sid]) != int(type_) or model.sensor_dim[sid] != dim:
                raise RobotModelError(f"sensor {name!r} must be a {type_.name[9:].lower()} sensor "
                                      f"with {dim} values")
            start = model.sensor_adr[sid]
            return np.arange(start, start + dim, dtype=np.intp)

        torque = np.array([adr(f"{a}_torque", S.mjSENS_ACTUATORFRC, 1)[0] for a in actuators])
        reaction = np.array([adr(f"{j}_reaction", S.mjSENS_TORQUE, 3) for j in joints])
        off_axis = np.array([_off_axis_projection(model, j) for j in joints])
        foot_contact = np.array([adr(f"{f}_contact", S.mjSENS_CONTACT, 1)[0] for f in feet])
        foot_vel = np.array([adr(f"{f}_vel", S.mjSENS_FRAMELINVEL, 3) for f in feet])
        foot_pos = (np.array([adr(f"{f}_pos", S.mjSENS_FRAMEPOS, 3) for f in feet])
                    if with_foot_pos else None)
        layout = cls(
            nsensordata=int(model.nsensordata), torque=torque, reaction=reaction, off_axis=off_axis,
            off_axis_idx=_aligned_components(reaction, off_axis),
            pos=adr(f"{body}_pos", S.mjSENS_FRAMEPOS, 3), quat=adr(f"{body}_quat", S.mjSENS_FRAMEQUAT, 4),
            linvel=adr(f"{body}_linvel", S.mjSENS_FRAMELINVEL, 3), gyro=adr(f"{body}_gyro", S.mjSENS_GYRO, 3),
            foot_contact=foot_contact, foot_vel=foot_vel, foot_pos=foot_pos,
            ground=int(adr("ground_contacts", S.mjSENS_CONTACT, 1)[0]),
        )
        for value in vars(layout).values():
            if isinstance(value, np.ndarray):
                value.setflags(write=False)
        return layout


def _aligned_components(reaction: np.ndarray, off_axis: np.ndarray) -> np.ndarray | None:
    """Addresses of the two off-axis components if each projection drops one axis exactly."""
    idx = []
    for adr, p in zip(reaction, off_axis, strict=True):
        diag = np.diag(p)
        if not (np.array_equal(p, np.diag(diag)) and sorted(diag.tolist()) == [0.0, 1.0, 1.0]):
            return None
        idx.append(adr[diag == 1.0])
    return np.array(idx, dtype=np.intp)


def _off_axis_projection(model: mujoco.MjModel, joint: str) -> np.ndarray:
    """Projection, in the reaction sensor's site frame, that removes the motor axes of the body."""
    j = model.joint(joint)
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, f"{joint}_frame")
    body = int(j.bodyid[0])
    if sid < 0 or model.site_bodyid[sid] != body:
        raise RobotModelError(f"site {joint}_frame must be in the body of joint {joint!r}")
    site_rot = np.empty(9)
    mujoco.mju_quat2Mat(site_rot, model.site_quat[sid])
    site_rot = site_rot.reshape(3, 3)  # site frame -> body frame
    axes = []
    for k in range(model.body_jntadr[body], model.body_jntadr[body] + model.body_jntnum[body]):
        if int(model.jnt_type[k]) == int(mujoco.mjtJoint.mjJNT_HINGE):
            axes.append(site_rot.T @ model.jnt_axis[k])
    if not axes:  # slide joint: no motor torque axis, the whole torque is load
        return np.eye(3)
    a = np.array(axes).T  # (3, n_axes)
    return np.eye(3) - a @ np.linalg.pinv(a)


@dataclass
class Signals:
    """Scalar signals per recorded physics step, all arrays of shape (n,).

    Attributes
    ----------
    torque_mean : mean absolute motor torque over the actuators (Nm)
    load_mean : mean joint load, the off-axis reaction torque (Nm)
    roll, pitch, yaw : evaluation body attitude, intrinsic z-y-x angles (rad)
    x, y, z : evaluation body position (m)
    vx : forward (world x) velocity (m/s)
    slip_num : summed horizontal speed of the feet that are on the ground (m/s)
    slip_den : summed horizontal speed of all feet (m/s)
    ngc : number of contacts of non-foot robot geoms with the ground
    max_speed : largest absolute actuated joint speed (rad/s)
    max_torque : largest absolute motor torque (Nm)
    contacts : shape (n, n_feet), foot on the ground (bool)
    """

    torque_mean: np.ndarray
    load_mean: np.ndarray
    roll: np.ndarray
    pitch: np.ndarray
    yaw: np.ndarray
    x: np.ndarray
    y: np.ndarray
    z: np.ndarray
    vx: np.ndarray
    slip_num: np.ndarray
    slip_den: np.ndarray
    ngc: np.ndarray
    max_speed: np.ndarray
    max_torque: np.ndarray
    contacts: np.ndarray

    def __len__(self) -> int:
        return int(self.torque_mean.shape[0])

    def head(self, n: int) -> Signals:
        """The first ``n`` samples."""
        return Signals(**{f.name: getattr(self, f.name)[:n] for f in fields(self)})

    @classmethod
    def concatenate(cls, parts: list[Signals]) -> Signals:
        """Join consecutive pieces of one episode."""
        return cls(**{f.name: np.concatenate([getattr(p, f.name) for p in parts])
                      for f in fields(cls)})


def quat_to_rpy(quat: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Roll, pitch, yaw (rad) of unit quaternions (w, x, y, z), shape (..., 4).

    The angles are the intrinsic z-y-x (yaw, then pitch, then roll) decomposition.
    """
    w, x, y, z = (quat[..., i] for i in range(4))
    roll = np.arctan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y))
    pitch = np.arcsin(np.clip(2.0 * (w * y - z * x), -1.0, 1.0))
    yaw = np.arctan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return roll, pitch, yaw


def derive_signals(sensordata: np.ndarray, joint_speed: np.ndarray, layout: SensorLayout,
                   foot_pos_z: float | None = None) -> Signals:
    """Compute the per-step signals from recorded sensor values.

    Only element-wise operations and reductions over contiguous rows are used, so a
    step gives bit-identical signals however the recording was batched.

    Parameters
    ----------
    sensordata : array, shape (n, nsensordata)
        ``mjData.sensordata`` of each physics step.
    joint_speed : array, shape (n, n_act)
        Actuated joint speeds (rad/s) of each physics step.
    layout : SensorLayout
        Sensor addresses.
    foot_pos_z : float, optional
        With a value, a foot is "on the ground" while its centre is below it (m);
        otherwise while MuJoCo reports a contact.

    Returns
    -------
    signals : Signals
        Arrays of length n.
    """
    sd = np.asarray(sensordata, dtype=float)
    torque = np.ascontiguousarray(np.abs(sd[:, layout.torque]))
    if layout.off_axis_idx is not None:  # motor axes along site axes: drop that component
        b = sd[:, layout.off_axis_idx[:, 0]]
        c = sd[:, layout.off_axis_idx[:, 1]]
        load = np.ascontiguousarray(np.sqrt(b * b + c * c))
    else:
        r = [sd[:, layout.reaction[:, i]] for i in range(3)]  # 3 x (n, n_act)
        p = layout.off_axis
        off = [p[:, a, 0] * r[0] + p[:, a, 1] * r[1] + p[:, a, 2] * r[2] for a in range(3)]
        load = np.ascontiguousarray(np.sqrt(off[0] * off[0] + off[1] * off[1] + off[2] * off[2]))
    roll, pitch, yaw = quat_to_rpy(sd[:, layout.quat])
    pos = sd[:, layout.pos]
    n_contacts = np.ascontiguousarray(sd[:, layout.foot_contact])
    if foot_pos_z is None:
        on_ground = n_contacts > 0
    else:
        on_ground = sd[:, layout.foot_pos[:, 2]] < foot_pos_z
    vx_feet = sd[:, layout.foot_vel[:, 0]]
    vy_feet = sd[:, layout.foot_vel[:, 1]]
    speed = np.ascontiguousarray(np.sqrt(vx_feet * vx_feet + vy_feet * vy_feet))
    joint_speed = np.ascontiguousarray(np.abs(joint_speed))
    return Signals(
        torque_mean=torque.mean(axis=1),
        load_mean=load.mean(axis=1),
        roll=roll, pitch=pitch, yaw=yaw,
        x=pos[:, 0].copy(), y=pos[:, 1].copy(), z=pos[:, 2].copy(),
        vx=sd[:, layout.linvel[0]].copy(),
        slip_num=np.ascontiguousarray(speed * on_ground).sum(axis=1),
        slip_den=speed.sum(axis=1),
        ngc=sd[:, layout.ground] - n_contacts.sum(axis=1),
        max_speed=joint_speed.max(axis=1) if joint_speed.shape[1] else np.zeros(len(sd)),
        max_torque=torque.max(axis=1),
        contacts=on_ground,
    )
