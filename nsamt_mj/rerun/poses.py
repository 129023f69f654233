"""Body poses from joint positions, vectorised over steps: MuJoCo's forward kinematics for hinge and slide chains."""

from __future__ import annotations

from collections.abc import Mapping

import mujoco
import numpy as np

from nsamt_mj.errors import ParameterError
from nsamt_mj.rerun.entities import BODIES


def _quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product of wxyz quaternions, (4,) or (n, 4) each; component-wise (np.cross and moveaxis cost
    more than the arithmetic at these sizes)."""
    aw, ax, ay, az = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    bw, bx, by, bz = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    return np.stack([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw], axis=-1)


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """v rotated by the unit wxyz quaternions q: v (3,) or (n, 3), q (4,) or (n, 4)."""
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    vx, vy, vz = v[..., 0], v[..., 1], v[..., 2]
    # t = 2 u × v, v' = v + w t + u × t (u the vector part)
    tx, ty, tz = 2.0 * (y * vz - z * vy), 2.0 * (z * vx - x * vz), 2.0 * (x * vy - y * vx)
    return np.stack([vx + w * tx + y * tz - z * ty, vy + w * ty + z * tx - x * tz,
                     vz + w * tz + x * ty - y * tx], axis=-1)


_IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])


def body_poses(model: mujoco.MjModel, joint_positions: Mapping[str, np.ndarray],
               bodies: tuple[str, ...] = BODIES) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """World poses of ``bodies`` from their joints' positions, vectorised over steps: MuJoCo's forward kinematics.

    Args:
      model: the compiled model (body and joint offsets, axes).
      joint_positions: position of every hinge [rad] and slide [m] joint on the bodies' chains, by joint name,
        each (n,).
      bodies: body names.

    Returns:
      ``{body: (translation (n, 3) [m], quaternion (n, 4) wxyz)}``, equal to ``MjData.xpos``/``xquat``.

    Raises:
      ParameterError: a body does not exist, has a joint other than a hinge or slide, or a joint position is
        missing.
    """
    n = len(next(iter(joint_positions.values())))
    # Poses stay (3,)/(4,) while they are constant and broadcast once a joint makes them per-step: most bodies hang
    # off the world with an identity frame, and skipping their constant products halves the cost.
    cache: dict[int, tuple[np.ndarray, np.ndarray]] = {0: (np.zeros(3), _IDENTITY)}

    def pose(b: int) -> tuple[np.ndarray, np.ndarray]:
        if b in cache:
            return cache[b]
        pos, quat = pose(int(model.body_parentid[b]))
        if np.any(model.body_pos[b]):
            pos = pos + quat_rotate(quat, model.body_pos[b])
        if not np.array_equal(model.body_quat[b], _IDENTITY):
            quat = _quat_mul(quat, model.body_quat[b])
        for j in range(model.body_jntadr[b], model.body_jntadr[b] + model.body_jntnum[b]):
            name = model.joint(j).name
            if name not in joint_positions:
                raise ParameterError(f"joint position of {name!r} missing; given: {', '.join(joint_positions)}")
            q = np.asarray(joint_positions[name], float)
            axis, anchor = model.jnt_axis[j], model.jnt_pos[j]
            if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE:
                # Rotation about the anchor (jnt_pos, body frame), as mj_kinematics: the anchor stays in place.
                xanchor = pos + quat_rotate(quat, anchor)
                turn = np.empty((n, 4))
                turn[:, 0] = np.cos(0.5 * q)
                turn[:, 1:] = np.sin(0.5 * q)[:, None] * axis
                quat = turn if np.array_equal(quat, _IDENTITY) else _quat_mul(quat, turn)
                pos = xanchor - quat_rotate(quat, anchor) if np.any(anchor) else xanchor
            elif model.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE:
                pos = pos + quat_rotate(quat, axis) * q[:, None]
            else:
                raise ParameterError(f"joint {name!r} is a {mujoco.mjtJoint(model.jnt_type[j]).name}; "
                                     "valid: hinge or slide joints")
        cache[b] = (pos, quat)
        return cache[b]

    out = {}
    for name in bodies:
        bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)
        if bid < 0:
            names = [model.body(i).name for i in range(1, model.nbody)]
            raise ParameterError(f"no body {name!r}; bodies are: {', '.join(names)}")
        pos, quat = pose(bid)
        out[name] = (np.broadcast_to(pos, (n, 3)), np.broadcast_to(quat, (n, 4)))
    return out


def joint_column(model: mujoco.MjModel, joint: str) -> str:
    """The trace column holding the position of ``joint`` (``{joint}_position_{m|rad}``)."""
    unit = "m" if model.jnt_type[model.joint(joint).id] == mujoco.mjtJoint.mjJNT_SLIDE else "rad"
    return f"{joint}_position_{unit}"


def xyzw(quat_wxyz: np.ndarray) -> np.ndarray:
    """Rerun's quaternion order (x, y, z, w) of MuJoCo's (w, x, y, z), (..., 4)."""
    return quat_wxyz[..., [1, 2, 3, 0]]
