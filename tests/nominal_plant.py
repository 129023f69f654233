"""The nominal linear plant stepped exactly (zero-order hold), the reference the controller tests run against."""

from __future__ import annotations

import numpy as np

from nsamt_mj.checks import batch_array
from nsamt_mj.controllers.nominal import NominalModel, zoh
from nsamt_mj.errors import ParameterError


class NominalPlant:
    """The nominal linear plant stepped exactly (ZOH on the voltage u and the disturbance d).

    State x = [θ_s, θ_s', θ_s''] (nsim, 3) in [rad, rad/s, rad/s²].
    """

    def __init__(self, model: NominalModel, dt: float, x0: np.ndarray) -> None:
        """model: the plant; dt: period in [s]; x0: (nsim, 3) initial state."""
        x0 = np.asarray(x0, dtype=float)
        if x0.ndim != 2 or x0.shape[1] != 3:
            raise ParameterError(f"x0 has shape {x0.shape}; expected (nsim, 3)")
        self._x = batch_array("x0", x0, x0.shape).copy()
        ss = model.state_space()
        self._phi, gamma = zoh(ss.A, np.stack([ss.B, ss.E], axis=1), dt)
        self._gamma_u, self._gamma_d = gamma[:, 0], gamma[:, 1]
        self.dt = dt

    @property
    def state(self) -> np.ndarray:
        """(nsim, 3) current state [θ_s, θ_s', θ_s'']."""
        return self._x.copy()

    def step(self, u_v: np.ndarray, d_rad_per_s3: np.ndarray) -> np.ndarray:
        """Advance one period with u (nsim,) [V] and d (nsim,) [rad/s³] held; returns the new state (nsim, 3)."""
        nsim = self._x.shape[0]
        u = batch_array("u_v", u_v, (nsim,))
        d = batch_array("d_rad_per_s3", d_rad_per_s3, (nsim,))
        self._x = self._x @ self._phi.T + u[:, None] * self._gamma_u + d[:, None] * self._gamma_d
        return self.state


def simulate(model: NominalModel, x0: np.ndarray, u_v: np.ndarray, d_rad_per_s3: np.ndarray,
             dt: float) -> np.ndarray:
    """Open-loop response of the nominal plant to ZOH sequences.

    Args:
        model: the plant.
        x0: (nsim, 3) initial state [rad, rad/s, rad/s²].
        u_v: (nsim, nstep) voltage held over each period [V].
        d_rad_per_s3: (nsim, nstep) disturbance held over each period [rad/s³].
        dt: period in [s].

    Returns:
        (nsim, nstep + 1, 3) states at t = 0, dt, ..., nstep·dt.
    """
    u = np.asarray(u_v, dtype=float)
    if u.ndim != 2:
        raise ParameterError(f"u_v has shape {u.shape}; expected (nsim, nstep)")
    d = batch_array("d_rad_per_s3", d_rad_per_s3, u.shape)
    plant = NominalPlant(model, dt, x0)
    out = [plant.state]
    for k in range(u.shape[1]):
        out.append(plant.step(u[:, k], d[:, k]))
    return np.stack(out, axis=1)
