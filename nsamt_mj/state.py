"""Consistent initial states of the NSAMT model (qpos, qvel, act) for a batch of simulations.

The gear meshes are equalities θ_gr,k = θ_m / i_k, so a state is fixed by the rotor angle and speed, the output
shaft (sleeve) angle and speed, the sleeve's axial position and the shift shaft angle (x_slv = L·θ_s with the fork
unloaded).
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from nsamt_mj import geometry
from nsamt_mj.model import Index, half_shaft_twist_rad
from nsamt_mj.params import Params


def relative_angle_rad(qpos: np.ndarray, index: Index, ring: int) -> np.ndarray:
    """θ_slv − θ_gr of ``ring`` (1 or 2), unwrapped, from qpos (nsim, nq) → (nsim,) [rad]."""
    return qpos[:, index.qpos["output_shaft"]] - qpos[:, index.qpos[f"ring{ring}"]]


def make_state(model: mujoco.MjModel, params: Params, *, sleeve_position_m: np.ndarray | float,
               output_speed_rad_per_s: np.ndarray | float, motor_speed_rad_per_s: np.ndarray | float,
               relative_angle_ring2_rad: np.ndarray | float = 0.0, relative_angle_ring1_rad: np.ndarray | float = 0.0,
               sleeve_speed_m_per_s: np.ndarray | float = 0.0, drive_torque_n_m: np.ndarray | float = 0.0,
               nsim: int | None = None) -> InitialState:
    """Initial states of ``nsim`` simulations with the given relative angles θ_slv − θ_gr,k to both rings.

    The two relative angles fix the rotor angle θ_m and the output angle: θ_out − θ_m/i_1 = Δθ_1 and
    θ_out − θ_m/i_2 = Δθ_2. Every argument broadcasts over the simulations.
    """
    index = Index.of(model)
    dl, sa = params.driveline, params.shift_actuator
    args = np.broadcast_arrays(*(np.atleast_1d(np.asarray(a, float)) for a in (
        sleeve_position_m, output_speed_rad_per_s, motor_speed_rad_per_s, relative_angle_ring2_rad,
        relative_angle_ring1_rad, sleeve_speed_m_per_s, drive_torque_n_m)))
    n = nsim if nsim is not None else args[0].shape[0]
    x, w_out, w_m, d2, d1, v, torque = (np.broadcast_to(a, (n,)) for a in args)
    theta_m = (d2 - d1) / (1.0 / dl.gear1_ratio - 1.0 / dl.gear2_ratio)
    theta_out = d1 + theta_m / dl.gear1_ratio
    qpos = np.zeros((n, model.nq))
    qvel = np.zeros((n, model.nv))
    act = np.zeros((n, model.na))
    qpos[:, index.qpos["output_shaft"]] = theta_out
    qpos[:, index.qpos["drive_motor"]] = theta_m
    qpos[:, index.qpos["ring1"]] = theta_m / dl.gear1_ratio
    qpos[:, index.qpos["ring2"]] = theta_m / dl.gear2_ratio
    qpos[:, index.qpos["sleeve"]] = x
    qpos[:, index.qpos["shift_shaft"]] = x / sa.finger_length_m
    qvel[:, index.qvel["output_shaft"]] = w_out
    qvel[:, index.qvel["drive_motor"]] = w_m
    qvel[:, index.qvel["ring1"]] = w_m / dl.gear1_ratio
    qvel[:, index.qvel["ring2"]] = w_m / dl.gear2_ratio
    qvel[:, index.qvel["sleeve"]] = v
    # The vehicle behind the half-shaft, twisted as in steady acceleration so the start does not ring the shuffle.
    layout = geometry.axial_layout(params.teeth)
    ring = np.where(x >= layout.flanks_overlap_m, 2, np.where(x <= -layout.flanks_overlap_m, 1, 0))
    qpos[:, index.qpos["vehicle"]] = theta_out - half_shaft_twist_rad(model, params, torque, ring)
    qvel[:, index.qvel["vehicle"]] = w_out
    qvel[:, index.qvel["shift_shaft"]] = v / sa.finger_length_m
    act[:, index.act["drive_motor"]] = torque
    return InitialState(qpos=qpos, qvel=qvel, act=act)


@dataclass(frozen=True)
class InitialState:
    """Positions, velocities and actuator activations of a batch, (nsim, nq), (nsim, nv), (nsim, na)."""

    qpos: np.ndarray
    qvel: np.ndarray
    act: np.ndarray

    @property
    def nsim(self) -> int:
        return self.qpos.shape[0]

    def load(self, model: mujoco.MjModel, data: mujoco.MjData, sim: int = 0) -> None:
        """Write simulation ``sim``'s row into one MjData (time 0) and run mj_forward."""
        mujoco.mj_resetData(model, data)
        data.qpos[:] = self.qpos[sim]
        data.qvel[:] = self.qvel[sim]
        data.act[:] = self.act[sim]
        mujoco.mj_forward(model, data)
