r"""Linear extended state observer (ESO, Eq. 24-26) of the shift actuator.

The nominal model (Eq. 13) is extended by the lumped disturbance as a 4th state, modelled as constant between
samples (Eq. 14, with +1 in the disturbance column, see :mod:`controllers.nominal`):

.. math::
    z = [\theta_s, \dot\theta_s, \ddot\theta_s, d]^T,\quad \dot z = A z + B u,\quad y = C z = \theta_s.

Only the shaft angle is measured. Gains follow the bandwidth parametrisation: all four observer poles at
:math:`-\omega_o`. Repeated poles are what ``scipy.signal.place_poles`` rejects, so the gains are computed in closed
form: :func:`continuous_gain` matches :math:`\det(sI - (A - LC))` to :math:`(s + \omega_o)^4`, and
:func:`discrete_gain` places the poles of the sampled error dynamics at :math:`e^{-\omega_o\,dt}` with Ackermann's
formula. The observer runs on the exact zero-order-hold discretisation of the model, so on the nominal plant with a
constant disturbance the estimation error is a pure geometric decay.

Timing, per control tick k at :math:`t_k = k\,dt`:

1. :math:`y_k = \theta_s(t_k)` is measured at the tick; :math:`u_{k-1}` is the voltage that was held over
   :math:`[t_{k-1}, t_k)`.
2. ``update(y_k, u_{k-1})`` predicts :math:`\bar z_k = \Phi \hat z_{k-1} + \Gamma u_{k-1}` and corrects
   :math:`\hat z_k = \bar z_k + L (y_k - C \bar z_k)` (a "current" estimator): the returned estimate already uses
   the measurement of the same tick, so the controller computes :math:`u_k` from :math:`\hat z_k` with no extra
   sample of delay and holds it over :math:`[t_k, t_{k+1})`, which is exactly MuJoCo's ``ctrl`` held over the
   physics substeps.
3. The estimation error obeys :math:`\tilde z_k = (I - L C)\,\Phi\,\tilde z_{k-1}`.

``reset(theta0)`` sets the estimate at the reset tick to :math:`[\theta_0, 0, 0, 0]`; the first ``update`` is the
next tick, with the voltage applied since the reset.
"""

from __future__ import annotations

import math

import numpy as np

from nsamt_mj.checks import batch_array
from nsamt_mj.controllers.nominal import NominalModel, check_dt, zoh
from nsamt_mj.errors import ParameterError

# Observability is decided on singular values of the state-scaled observability matrix (below); a relative floor of
# 1e-9 leaves six orders of magnitude to the rounding of a well-conditioned 4x4 matrix.
_RANK_RTOL = 1e-9


def continuous_gain(model: NominalModel, bandwidth_rad_per_s: float) -> np.ndarray:
    r"""Continuous-time ESO gain L (4,) with all poles of A - L C at :math:`-\omega_o`.

    With :math:`C = [1, 0, 0, 0]`,
    :math:`\det(sI - (A - LC)) = s^4 + (l_1 - b)s^3 + (l_2 - b l_1 - a)s^2 + (l_3 - b l_2 - a l_1)s + l_4`,
    and matching :math:`(s + \omega_o)^4` gives

    .. math:: l_1 = 4\omega_o + b,\ l_2 = 6\omega_o^2 + a + b l_1,\ l_3 = 4\omega_o^3 + a l_1 + b l_2,\
              l_4 = \omega_o^4.

    Units of L: [1/s, 1/s², 1/s³, 1/s⁴].
    """
    w = _check_bandwidth(bandwidth_rad_per_s)
    a, b = model.a_per_s2, model.b_per_s
    l1 = 4 * w + b
    l2 = 6 * w**2 + a + b * l1
    l3 = 4 * w**3 + a * l1 + b * l2
    return np.array([l1, l2, l3, w**4])


def observability_matrix(a_matrix: np.ndarray, c_row: np.ndarray) -> np.ndarray:
    """[C; C A; C A²; ...; C A^(n-1)] (n, n) of a single-output pair: A (n, n), C (n,)."""
    rows = [c_row]
    for _ in range(a_matrix.shape[0] - 1):
        rows.append(rows[-1] @ a_matrix)
    return np.stack(rows)


def _check_observable(obs: np.ndarray, what: str, model: NominalModel, dt: float | None) -> None:
    sv = np.linalg.svd(obs, compute_uv=False)
    rank = int(np.sum(sv > _RANK_RTOL * sv[0]))
    if rank < obs.shape[0]:
        at = "" if dt is None else f" sampled at dt = {dt!r} s"
        raise ParameterError(
            f"model = (a_per_s2={model.a_per_s2!r}, b_per_s={model.b_per_s!r}){at}: the {what} pair is not "
            f"observable from the shaft angle (rank {rank} of {obs.shape[0]}, singular values {sv}); valid: full "
            f"rank. Sampling makes it unobservable when the actuator's oscillatory pole pair has an imaginary "
            f"part that is a multiple of pi/dt: change dt")


def _check_bandwidth(bandwidth_rad_per_s: float) -> float:
    w = bandwidth_rad_per_s
    if not (isinstance(w, int | float) and math.isfinite(w) and w > 0):
        raise ParameterError(f"bandwidth_rad_per_s = {w!r} is invalid; valid range (0, inf)")
    return float(w)


def _scaled(matrix: np.ndarray, time_s: float) -> np.ndarray:
    """S M S⁻¹ with S = diag(1, τ, τ², τ³): the states [θ, θ', θ'', d] expressed in rad, rad per τ, ..."""
    scale = time_s ** np.arange(matrix.shape[0])
    return matrix * scale[:, None] / scale[None, :]


def discrete_gain(phi: np.ndarray, bandwidth_rad_per_s: float, dt: float) -> np.ndarray:
    r"""Corrector gain L (4,) of the current estimator with all poles of :math:`(I - LC)\Phi` at
    :math:`p = e^{-\omega_o dt}`.

    The error dynamics :math:`\Phi - L (C\Phi)` are an observer problem for the pair :math:`(\Phi, C\Phi)`, so
    Ackermann's formula gives :math:`L = (\Phi - pI)^4\,[C\Phi; C\Phi^2; C\Phi^3; C\Phi^4]^{-1} e_4`. The states are
    first scaled by :math:`S = \mathrm{diag}(1, dt, dt^2, dt^3)` (angle, angle per sample, ...): unscaled, the
    sampled observability matrix has a condition number of order :math:`dt^{-3}` (≈ 1e10 at 1 ms); scaled, it is
    close to the binomial (Pascal) matrix, condition ≈ 300 independent of dt, and the solve loses no accuracy.

    Args:
        phi: (4, 4) sampled state matrix exp(A dt) of the extended model.
        bandwidth_rad_per_s: ω_o [rad/s].
        dt: sampling period in [s].
    """
    scale = dt ** np.arange(4)
    phi_s = _scaled(phi, dt)
    c = np.array([1.0, 0.0, 0.0, 0.0])
    obs = observability_matrix(phi_s, c @ phi_s)
    p = math.exp(-bandwidth_rad_per_s * dt)
    alpha = np.linalg.matrix_power(phi_s - p * np.eye(4), 4)
    gain_s = alpha @ np.linalg.solve(obs, np.array([0.0, 0.0, 0.0, 1.0]))
    return gain_s / scale


class ExtendedStateObserver:
    """Batch ESO: estimates z = [θ_s, θ_s', θ_s'', d] (nsim, 4) in [rad, rad/s, rad/s², rad/s³].

    See the module docstring for the sampling convention of :meth:`update`.
    """

    def __init__(self, model: NominalModel, bandwidth_rad_per_s: float, dt: float, nsim: int) -> None:
        """Check the design and discretise it.

        Args:
            model: nominal model the observer is built on.
            bandwidth_rad_per_s: ω_o [rad/s], all four poles at -ω_o. ω_o·dt must lie in (0, 1): the sampled poles
                e^(-ω_o·dt) then stay in (0.37, 1), well inside the unit circle, and ω_o stays well below the
                Nyquist rate π/dt, so the sampled observer still behaves like the continuous design; towards the
                deadbeat limit (poles at 0) it becomes a four-sample differentiator of the measured angle that
                passes every bit of measurement noise into the estimates of θ_s'' and d.
            dt: control period in [s].
            nsim: number of simulations in the batch.
        """
        w = _check_bandwidth(bandwidth_rad_per_s)
        dt = check_dt(dt)
        if not w * dt < 1.0:
            raise ParameterError(
                f"bandwidth_rad_per_s · dt = {w!r} · {dt!r} = {w * dt:.6g} is out of range; valid range (0, 1), "
                f"i.e. bandwidth_rad_per_s < {1.0 / dt:.6g} at this dt")
        if isinstance(nsim, bool) or not isinstance(nsim, int) or nsim < 1:
            raise ParameterError(f"nsim = {nsim!r} is invalid; valid: an int in [1, inf)")
        ss = model.extended_state_space()
        # Both checks on states scaled to one unit (time scale 1/ω_o resp. dt), so that the singular values compare
        # like with like: unscaled, a = -1e5 s⁻² alone would look like a rank loss.
        _check_observable(observability_matrix(_scaled(ss.A, 1.0 / w) / w, ss.C), "continuous", model, None)
        phi, gamma = zoh(ss.A, ss.B[:, None], dt)
        _check_observable(observability_matrix(_scaled(phi, dt), ss.C), "sampled", model, dt)
        self.model = model
        self.bandwidth_rad_per_s = w
        self.dt = dt
        self.nsim = nsim
        self.phi = phi
        """(4, 4) exp(A dt)."""
        self.gamma = gamma[:, 0]
        """(4,) ZOH input vector of the voltage."""
        self.gain = discrete_gain(phi, w, dt)
        """(4,) corrector gain L."""
        self._z = np.zeros((nsim, 4))

    @property
    def error_dynamics(self) -> np.ndarray:
        """(4, 4) (I - L C) Φ, the map of the estimation error from one tick to the next."""
        c = np.array([1.0, 0.0, 0.0, 0.0])
        return (np.eye(4) - np.outer(self.gain, c)) @ self.phi

    @property
    def state(self) -> np.ndarray:
        """(nsim, 4) current estimate [θ_s, θ_s', θ_s'', d]."""
        return self._z.copy()

    def reset(self, theta0: np.ndarray) -> None:
        """Estimate [θ0, 0, 0, 0] at the reset tick; theta0 (nsim,) [rad]: the actuator is assumed at rest."""
        theta0 = batch_array("theta0", theta0, (self.nsim,))
        self._z = np.zeros((self.nsim, 4))
        self._z[:, 0] = theta0

    def update(self, y: np.ndarray, u: np.ndarray) -> np.ndarray:
        """One tick: y (nsim,) shaft angle measured now [rad], u (nsim,) voltage held since the previous tick [V].

        Returns the corrected estimate z (nsim, 4).
        """
        y = np.asarray(y, dtype=float)
        u = np.asarray(u, dtype=float)
        if y.shape != (self.nsim,) or u.shape != (self.nsim,):
            y, u = batch_array("y", y, (self.nsim,)), batch_array("u", u, (self.nsim,))  # the error
        # Row by row, not a matrix product: BLAS picks different kernels (and roundings) for one row and for many,
        # and a clash amplifies a 1e-16 difference, so a simulation must not depend on the size of its batch.
        z_pred = (self._z[:, None, :] * self.phi[None, :, :]).sum(axis=2) + u[:, None] * self.gamma
        z = z_pred + (y - z_pred[:, 0])[:, None] * self.gain
        # A non-finite y or u makes z non-finite (each reaches every state): check the inputs only then.
        if np.count_nonzero(np.isfinite(z)) != z.size:
            batch_array("y", y, (self.nsim,))
            batch_array("u", u, (self.nsim,))
        self._z = z
        return z.copy()

