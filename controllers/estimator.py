r"""The TCU's state estimate of both sides of the dog clutch, from timestamped sensor samples.

Two independent Kalman filters per simulation, each on the state :math:`x = (\theta, \omega, a)`:

- **drive-motor side** (resolver angle): :math:`\dot\omega_m = T_m / J_{in} + a_m`, the torque :math:`T_m` a
  known input (the inverter's delivered-torque reports, carried forward between reports through the nominal lag
  from the demands the TCU has sent), :math:`a_m` the lumped acceleration nobody models (torque error, drag);
- **output side** (tone-wheel edges: the tooth's angle at the edge's time): :math:`\dot\omega_o = a_o`, the road
  load and everything else lumped into :math:`a_o`.

The lumped accelerations are random walks (white jerk of spectral density q, the continuous white-noise model,
Bar-Shalom et al., *Estimation with Applications to Tracking and Navigation*, 2001, §6.2.3). Samples are processed
in the order of the times they describe, each filter predicted to that time, so delays and skews between the
channels cost accuracy, not bias. :meth:`DrivelineEstimator.at` predicts both filters to a common instant and gives
the relative state of Eq. 20 (Δθ, Δω, Δf) with its standard deviations.

**The motor's real torque gain** κ (delivered / what the inverter reports: the inverter's torque model has the
nominal torque constant, so its estimate cannot show κ; only the acceleration it causes can). While the motor turns
free (the sleeve in neutral: :meth:`DrivelineEstimator.set_motor_free`) its side obeys :math:`J_{in}\ddot\theta_m =
\kappa T`, T the reported torque carried between reports through the fitted lag. With :math:`\Phi` the double
integral of T, every second divided difference :math:`D` over three resolver samples removes the unknown angle and
speed: :math:`D[\theta_m] = (\kappa/J_{in})\,D[\Phi]` + noise, a linear regression in κ solved by least squares
(weights from the resolver's noise and :data:`GAIN_MODEL_ERROR`, prior :data:`GAIN_PRIOR_STD`). It settles within
a few ticks of a torque step; the motor filter predicts with κ̂·T where the motor is free.

Why a hand-written filter: every simulation of a batch has its own filters and up to a few samples per tick; one
``filterpy.kalman.KalmanFilter`` object per simulation and side would cost a Python call per sample per
simulation (≈ 200 × 2 × 2 per tick in a 200-angle batch), more than the physics. The same equations on (nsim, 3, 3)
arrays cost one call per tick; the tests check them against filterpy on one simulation.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from nsamt_mj import driveline
from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import Readings
from nsamt_mj.params import Params

MOTOR_JERK_DENSITY = 2.0e7
"""q of the motor side's lumped acceleration [rad²/s⁵]: a torque error of 10 % of 250 N·m on J_in ≈ 0.05 kg·m²
(500 rad/s²) appearing within ≈ 10 ms of a torque change. On a 200 N·m square-wave torque through the sensor models
(tests/test_estimator.py) 2e8 gives 0.45 rad/s rms speed error, 2e7 0.25 and 2e6 0.14 with the nominal lag but
1.1 rad/s with a 3× lag and −20 % torque (2e7: 0.8)."""
OUTPUT_JERK_DENSITY = 2.0e4
"""q of the output side's lumped acceleration [rad²/s⁵]: a 100 N·m road-load step on J_out = 8.4 kg·m²
(12 rad/s²) followed within ≈ 10 ms."""
LAG_FORGETTING = 0.95
"""Forgetting factor per report of the torque-lag fit (≈ 20 reports, 20 ms, of memory)."""
LAG_MIN_GAP_N_M = 10.0
"""Reports count for the lag fit only where the delivered torque is this far from the demand [N·m]: above the
estimate's noise."""
LAG_RANGE = (0.25, 8.0)
"""The fitted lag stays within these multiples of the nominal one."""
IDEAL_NOISE = 1e-9
"""Standard deviation given to exact samples (ideal mode) so the filter follows them [rad, rad/s]."""
GAIN_FIT_SPAN_TICKS = 2
"""The torque-gain fit takes second differences of resolver samples this many samples apart: over 2 ms at full
torque the motor turns ≈ 10 resolver steps further than it would coasting (12 bit, 4 pole pairs), over 1 ms 2.5."""
GAIN_PRIOR_STD = 0.2
"""Prior standard deviation of the torque gain around 1 [-]: the torque constant's spread over magnet temperature
and the inverter's current sensing (±5-10 % each)."""
GAIN_RANGE = (0.5, 2.0)
"""The fitted torque gain stays within these bounds [-]."""
GAIN_MODEL_ERROR = 0.02
"""Relative error of the believed torque between two inverter reports (the fitted lag's residual) [-]: it bounds
the weight of one second difference, so exact (ideal) samples do not make the fit overconfident."""


_EYE3 = np.eye(3)
_Q_POWERS = np.array([5.0, 4.0, 3.0])
"""The powers of h in Q(h) that need np.power (h² is h·h exactly), taken in one call."""
_Q_DIVISORS = np.array([20.0, 8.0, 6.0])
_Q_PLACES = np.array([0, 1, 2, 1, 3, 4, 2, 4, 5])
"""Q(h) row by row from its distinct numbers h⁵/20, h⁴/8, h³/6, h³/3, h²/2, h (each times q)."""


def _identity_pair(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Two (n, 3, 3) stacks of identity matrices, each contiguous."""
    a = np.empty((n, 3, 3))
    a[...] = _EYE3
    return a, a.copy()


def _transition(h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """F(h) of (θ, ω, a) over h (n,) [s] and its transpose, each (n, 3, 3) and contiguous (a product with a
    transposed view costs twice as much)."""
    f, ft = _identity_pair(len(h))
    f[:, 0, 1] = f[:, 1, 2] = ft[:, 1, 0] = ft[:, 2, 1] = h
    np.multiply(0.5 * h, h, out=f[:, 0, 2])
    ft[:, 2, 0] = f[:, 0, 2]
    return f, ft


def white_jerk_covariance(h: np.ndarray, q: float | np.ndarray) -> np.ndarray:
    r"""Q(h) of the continuous white-jerk model, :math:`q \int_0^h F(s) G G^T F(s)^T ds` (n, 3, 3); q one density
    or one per step (n,)."""
    h = np.asarray(h, float)
    flat = h.reshape(-1)
    # Q's six distinct numbers, a row each (contiguous rows cost less than the nine strided (…, i, j) columns)
    powers = flat ** _Q_POWERS[:, None]
    distinct = np.empty((6, flat.shape[0]))
    np.divide(powers, _Q_DIVISORS[:, None], out=distinct[:3])
    distinct[3] = powers[2] / 3
    distinct[4] = flat * flat / 2
    distinct[5] = flat
    distinct *= np.asarray(q).reshape(-1)
    return distinct.take(_Q_PLACES, axis=0).T.reshape(*h.shape, 3, 3)


class KinematicFilter:
    """A batch of Kalman filters on (θ, ω, a), each with its own time; shapes (nsim, 3) and (nsim, 3, 3).

    Args:
      nsim: batch size.
      jerk_density: q [rad²/s⁵], one for all or one per filter (nsim,).
      x0: initial states (nsim, 3); p0: initial covariances (nsim, 3, 3) or (3, 3); time_s: their time (nsim,).

    :meth:`predict` and :meth:`update` (through :meth:`set_rows`) work on the filters of a mask: they are the plain
    steps, which the tests hold the estimator's to, and :class:`DrivelineEstimator` does not call them.
    :meth:`rows`, :meth:`propagate` and :func:`joseph_update` are the steps of a caller that predicts and updates
    the same rows at once, only the rows a sample reaches, filters that share a covariance computed once
    (``shared``).
    """

    def __init__(self, nsim: int, jerk_density: float | np.ndarray, x0: np.ndarray, p0: np.ndarray,
                 time_s: np.ndarray) -> None:
        self.q = jerk_density if np.ndim(jerk_density) == 0 else np.asarray(jerk_density, float).reshape(nsim)
        self.nsim = nsim
        self.x = np.array(x0, float).reshape(nsim, 3)
        self.p = np.broadcast_to(np.asarray(p0, float), (nsim, 3, 3)).copy()
        self.t = np.broadcast_to(np.asarray(time_s, float), (nsim,)).copy()

    def rows(self, rows: np.ndarray | None) -> tuple[np.ndarray, np.ndarray, float | np.ndarray]:
        """(x, P, q) of the filters ``rows`` (a sorted index array or a slice; all if None: the arrays themselves)."""
        if rows is None:
            return self.x, self.p, self.q
        return self.x[rows], self.p[rows], self.q if np.ndim(self.q) == 0 else self.q[rows]

    def set_rows(self, rows: np.ndarray | None, x: np.ndarray, p: np.ndarray, t: np.ndarray) -> None:
        """Store (x, P, t) of the filters ``rows`` (all if None)."""
        if rows is None:
            self.x, self.p, self.t = x, p, t
        else:
            self.x[rows], self.p[rows], self.t[rows] = x, p, t

    def propagate(self, x: np.ndarray, p: np.ndarray, h: np.ndarray, input_increment: np.ndarray | None = None,
                  q: float | np.ndarray | None = None, shared: np.ndarray | None = None
                  ) -> tuple[np.ndarray, np.ndarray]:
        """(x, P) carried h (n,) [s] ahead under the jerk density q (the filters': ``self.q``, which then must have
        n rows); ``input_increment`` (m, 3) adds a known input's effect to the first m rows of x.

        ``shared``: filters whose covariances are equal (the same prior, steps and measurement variances) share one
        row of p and h: x then has a row per filter, and ``shared`` gives each its row of p (and h).
        """
        f, ft = _transition(h)
        x = np.einsum("nij,nj->ni", f if shared is None else f[shared], x)
        if input_increment is not None:
            x[:len(input_increment)] += input_increment
        p = f @ p @ ft
        p += white_jerk_covariance(h, self.q if q is None else q)
        return x, p

    def predict(self, time_s: np.ndarray | float, mask: np.ndarray | None,
                input_increment: np.ndarray | None = None) -> None:
        """Advance the filters in ``mask`` (all if None) to ``time_s`` (nsim,) (not backwards); ``input_increment``
        (m, 3) as in :meth:`propagate`, of all filters (the rows outside the mask are not taken)."""
        rows = None if mask is None else np.flatnonzero(mask)
        x, p, q = self.rows(rows)
        t = self.t if rows is None else self.t[rows]
        if rows is not None:
            time_s = np.broadcast_to(time_s, (self.nsim,))[rows]
            if input_increment is not None:
                input_increment = input_increment[rows[:np.searchsorted(rows, len(input_increment))]]
        x, p = self.propagate(x, p, np.maximum(time_s - t, 0.0), input_increment, q)
        self.set_rows(rows, x, p, np.maximum(time_s, t))

    def update(self, row: int, z: np.ndarray, variance: np.ndarray | float, mask: np.ndarray | None) -> None:
        """Measurement z (nsim,) or one for all of state component ``row`` with ``variance`` (one for all, (1,) or
        (nsim,)), for the filters in ``mask`` (all if None)."""
        rows = None if mask is None else np.flatnonzero(mask)
        x, p, _ = self.rows(rows)
        t = self.t if rows is None else self.t[rows]
        if rows is not None:
            z = np.broadcast_to(np.asarray(z, float), (self.nsim,))[rows]
            if np.ndim(variance) != 0:
                variance = np.broadcast_to(np.asarray(variance, float), (self.nsim,))[rows]
        x, p = joseph_update(x, p, row, z, variance)
        self.set_rows(rows, x, p, t)


def joseph_update(x: np.ndarray, p: np.ndarray, row: int, z: np.ndarray, variance: np.ndarray | float,
                  shared: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(x, P) (n, 3), (n, 3, 3) after the measurement z (n,) of state component ``row`` with ``variance``
    (one per row of p); ``shared`` as in :meth:`KinematicFilter.propagate`."""
    s = p[:, row, row] + variance
    k = p[:, :, row] / s[:, None]
    x = x + (k if shared is None else k[shared]) * (z - x[:, row])[:, None]
    # Joseph form: P = (I − K H) P (I − K H)^T + K R K^T stays symmetric and positive.
    a, at = _identity_pair(len(p))
    np.subtract(_EYE3[row], k, out=a[:, :, row])
    at[:, row] = a[:, :, row]
    krk = k[:, :, None] * k[:, None, :]
    krk *= np.asarray(variance)[..., None, None]
    p = a @ p @ at
    p += krk
    return x, p


@dataclass
class Estimate:
    """Both sides' estimated state at one instant ``time_s`` (nsim,), with covariances.

    ``motor``/``output``: (nsim, 3) of (θ [rad], ω [rad/s], a [rad/s²]); ``motor_cov``/``output_cov``: (nsim, 3, 3)
    their covariances; ``motor_std``/``output_std`` (nsim, 3) the standard deviations, computed from those.
    The relative state towards a ring of ratio i follows from :meth:`relative`.

    From :meth:`DrivelineEstimator.at`, ``motor_cov`` is a read-only broadcast view of one (3, 3) matrix, the same
    memory for every row: the batch shares one resolver clock, so every simulation's motor filter has the same
    covariance. Writing into it raises; copy it to change it.
    """

    time_s: np.ndarray
    motor: np.ndarray
    output: np.ndarray
    motor_cov: np.ndarray
    output_cov: np.ndarray
    drive_torque_n_m: np.ndarray
    """the torque the estimator believes the motor delivers at ``time_s`` [N·m]."""
    output_inertia_kg_m2: float
    input_inertia_kg_m2: float

    @property
    def motor_std(self) -> np.ndarray:
        return np.sqrt(self.motor_cov.diagonal(0, 1, 2))

    @property
    def output_std(self) -> np.ndarray:
        return np.sqrt(self.output_cov.diagonal(0, 1, 2))

    def road_load_n_m(self, coupled_ratio: np.ndarray | float = 0.0) -> np.ndarray:
        r"""The road load at the output shaft [N·m] (nsim,), positive opposing the motion, from the output's
        acceleration and the delivered torque: in neutral (``coupled_ratio`` 0) :math:`-J_{out} a_o`, in a gear of
        ratio i (the motor drives the output) :math:`i T_m - (J_{out} + i^2 J_{in}) a_o`."""
        i = np.broadcast_to(np.asarray(coupled_ratio, float), self.time_s.shape)
        a_o = self.output[:, 2]
        load = i * self.drive_torque_n_m - (self.output_inertia_kg_m2 + i**2 * self.input_inertia_kg_m2) * a_o
        return load * np.sign(self.output[:, 1])

    def relative(self, ratio: float, input_inertia_kg_m2: float) -> RelativeState:
        r"""Δθ = θ_o − θ_m/i, Δω, and Eq. 20's :math:`\Delta f = a_o − a_m / i` (what the motor does not command)."""
        d_theta = self.output[:, 0] - self.motor[:, 0] / ratio
        d_omega = self.output[:, 1] - self.motor[:, 1] / ratio
        d_f = self.output[:, 2] - self.motor[:, 2] / ratio
        var_theta = self.output_cov[:, 0, 0] + self.motor_cov[:, 0, 0] / ratio**2
        var_omega = self.output_cov[:, 1, 1] + self.motor_cov[:, 1, 1] / ratio**2
        return RelativeState(d_theta, d_omega, d_f, np.sqrt(var_theta), np.sqrt(var_omega))


@dataclass
class RelativeState:
    """Relative state sleeve − target ring (nsim,) each: Δθ [rad] (unwrapped), Δω [rad/s], Δf [rad/s²], and the
    standard deviations of Δθ and Δω."""

    delta_theta_rad: np.ndarray
    delta_omega_rad_per_s: np.ndarray
    delta_f_rad_per_s2: np.ndarray
    delta_theta_std_rad: np.ndarray
    delta_omega_std_rad_per_s: np.ndarray


class DrivelineEstimator:
    """Angle, speed and lumped acceleration of the drive motor and the output shaft of a batch.

    Args:
      params: the sensors' resolutions give the measurement variances, ``drive_motor`` the nominal lag, the
        driveline the inertias (the controller's nominal model: never the plant's true lag or gain).
      nsim: batch size.
      initial_output_speed_rad_per_s, initial_motor_speed_rad_per_s: the TCU's prior for the speeds (it has been
        running before); their uncertainty is ``initial_speed_std_rad_per_s``.

    Call :meth:`step` once per tick with that tick's :class:`~nsamt_mj.sensor_models.Readings`, and
    :meth:`command` with the torque demand sent at the tick.
    """

    def __init__(self, params: Params, nsim: int, *, initial_output_speed_rad_per_s: np.ndarray | float = 0.0,
                 initial_motor_speed_rad_per_s: np.ndarray | float = 0.0,
                 initial_speed_std_rad_per_s: float = 20.0) -> None:
        if nsim < 1:
            raise ParameterError(f"nsim = {nsim} must be ≥ 1")
        self.nsim = nsim
        self.params = params
        sp = params.sensors
        self.ideal = sp.mode == "ideal"
        self.j_in = driveline.input_inertia_kg_m2(params)
        self.j_out = driveline.output_inertia_kg_m2(params)
        self.tau = params.drive_motor.torque_time_constant_s
        self.period = params.simulation.control_period_s
        q_res = sp.resolver_step_rad
        self.motor_var = q_res**2 / 12 + (sp.resolver_noise_electrical_rad / sp.resolver_pole_pairs) ** 2
        self.edge_var = sp.tone_wheel_pitch_error_rad**2
        self.timer_res = sp.tone_wheel_timer_resolution_s
        if self.ideal:
            self.motor_var = self.edge_var = self.timer_res = 0.0
        self._w0 = (np.broadcast_to(np.asarray(initial_motor_speed_rad_per_s, float), (nsim,)),
                    np.broadcast_to(np.asarray(initial_output_speed_rad_per_s, float), (nsim,)))
        self._w_std = initial_speed_std_rad_per_s
        self._motor_rows = np.arange(nsim)
        self._p_rows = np.arange(nsim - 1, 2 * nsim)
        self._p_rows[0] = 0
        """the rows of the filters' covariances that are computed: the motor's first and the output's."""
        self._shared = np.concatenate([np.zeros(nsim, int), np.arange(1, nsim + 1)])
        """each filter's row among ``_p_rows``."""
        self.filters: KinematicFilter | None = None
        """both sides' filters in one batch (one array operation serves both): rows [0, nsim) the drive motor's,
        [nsim, 2 nsim) the output shaft's. The motor's rows share one covariance, kept in row 0 (``p[1:nsim]`` are
        not kept up: nothing reads them; :class:`Estimate`'s ``motor_cov`` is a read-only view of row 0)."""
        # Torque timeline: demand d_k held from tick time t_k; reports of the delivered torque at their times.
        self._demand_t: list[float] = []
        self._demand: list[np.ndarray] = []
        self._report_t = -math.inf
        self._report = np.zeros(nsim)
        self.torque_lag_s = np.full(nsim, self.tau)
        """the motor's torque lag fitted to the inverter's reports [s] (nsim,): how late the real motor runs."""
        # Least squares of the one-report decay a = exp(−h/τ): sums of x·y and x² (prior: the nominal lag).
        self._lag_sxx = np.full(nsim, LAG_MIN_GAP_N_M**2 * 4)
        self._lag_sxy = self._lag_sxx * math.exp(-self.period / self.tau)
        self._lag_log_a: np.ndarray | None = None
        """log of the fitted one-report decay, kept while no report adds to the sums."""
        self.torque_gain = np.ones(nsim)
        """the motor's real torque gain κ̂ fitted to its acceleration (module docstring) [-] (nsim,)."""
        self._free = np.zeros(nsim, bool)
        # Double integral Φ of the believed torque (and its single integral Ω) at the motor filter's time, and the
        # last resolver samples (t, θ, Φ, free) for the second differences; the least-squares sums of the fit.
        self._phi = np.zeros(nsim)
        self._omega_int = np.zeros(nsim)
        self._gain_samples: list[tuple[float, np.ndarray, np.ndarray, np.ndarray]] = []
        self._gain_sxx = np.full(nsim, 1.0 / GAIN_PRIOR_STD**2)
        self._gain_sxy = self._gain_sxx.copy()

    def set_motor_free(self, free: np.ndarray) -> None:
        """Which simulations' drive motor turns free (nsim,) bool: only the target ring's idler and the other
        gear's are on it (the sleeve in neutral). The torque gain is fitted there only; in gear the vehicle's
        inertia is on the motor."""
        self._free = np.asarray(free, bool).copy()

    # ------------------------------------------------------------------------------------------ torque belief
    def command(self, time_s: float, demand_n_m: np.ndarray) -> None:
        """The torque demand sent at the tick ``time_s``, held until the next one (the inverter's ZOH)."""
        self._demand_t.append(float(time_s))
        self._demand.append(np.asarray(demand_n_m, float).copy())
        keep = 64
        if len(self._demand_t) > keep:
            del self._demand_t[:-keep], self._demand[:-keep]

    def _demand_at(self, t: float) -> tuple[np.ndarray, float]:
        """The demand in force at t and when it ends (the next tick), or the first one."""
        j = bisect.bisect_right(self._demand_t, t) - 1
        if j < 0:
            return (self._demand[0] if self._demand else self._report), (self._demand_t[0] if self._demand_t
                                                                         else math.inf)
        end = self._demand_t[j + 1] if j + 1 < len(self._demand_t) else math.inf
        return self._demand[j], end

    def _segments(self, t_a: float, t_b: float) -> Iterator[tuple[np.ndarray, float, float]]:
        """The pieces of [t_a, t_b] each under one demand: (the demand, its start, its length)."""
        t = t_a
        while t < t_b - 1e-15:
            demand, end = self._demand_at(t)
            seg = min(end, t_b) - t
            if seg <= 0:
                seg = t_b - t
            yield demand, t, seg
            t += seg

    def _torque_integrals(self, t_a: float, t_b: float, torque_a: np.ndarray
                          ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(∫T, ∫(t_b − s)T(s) ds, T(t_b)) over [t_a, t_b] of the torque through the nominal lag from T(t_a)."""
        first = np.zeros(self.nsim)
        second = np.zeros(self.nsim)
        torque = torque_a  # (replaced below, never written in place)
        tau = self.torque_lag_s
        for demand, t, seg in self._segments(t_a, t_b):
            e = np.exp(-seg / tau)
            gap = torque - demand
            rise = 1 - e
            gap_tau = gap * tau
            int1 = demand * seg + gap_tau * rise
            int2 = demand * (seg**2 / 2) + gap_tau * (seg - tau * rise)  # (/2 is exact unless the product is subnormal)
            rest = t_b - (t + seg)
            # rest is 0 in the last segment: int1·0 adds a zero, which leaves the sum's bits as they are
            second += int2 + int1 * rest if rest != 0.0 else int2
            first += int1
            torque = demand + gap * e
        return first, second, torque.copy() if torque is torque_a else torque

    def _torque_at(self, t_a: float, t_b: float, torque_a: np.ndarray) -> np.ndarray:
        """T(t_b) of :meth:`_torque_integrals` alone."""
        torque = torque_a
        for demand, _, seg in self._segments(t_a, t_b):
            torque = demand + (torque - demand) * np.exp(-seg / self.torque_lag_s)
        return torque

    # ------------------------------------------------------------------------------------------ the tick
    def _start(self, r: Readings) -> None:
        n = self.nsim
        t_m = np.asarray(r.motor_time_s, float)
        if not (t_m == t_m.flat[0]).all():
            # The motor's filters share one covariance because they share the resolver's sample times (one
            # resolver clock for the batch, as the sensor models and the bench give): it is the step's t_m too.
            raise ParameterError(f"Readings.motor_time_s = {t_m!r}; valid: one finite resolver sample time for "
                                 f"every simulation of the batch")
        w_m, w_o = self._w0
        m0 = np.stack([r.motor_angle_rad, w_m, np.zeros(n)], axis=1)
        o_angle = np.where(np.isnan(r.output_angle_rad[:, 0]), 0.0, r.output_angle_rad[:, 0])
        o_time = np.where(np.isnan(r.output_time_s[:, 0]), r.time_s, r.output_time_s[:, 0])
        o0 = np.stack([o_angle, w_o, np.zeros(n)], axis=1)
        pm = np.diag([self.motor_var + IDEAL_NOISE**2, self._w_std**2, 2000.0**2])
        has_edge = ~np.isnan(r.output_time_s[:, 0])
        po = np.broadcast_to(np.diag([1.0, self._w_std**2, 20.0**2]), (n, 3, 3)).copy()
        po[has_edge, 0, 0] = self.edge_var + IDEAL_NOISE**2
        self.filters = KinematicFilter(2 * n, np.repeat([MOTOR_JERK_DENSITY, OUTPUT_JERK_DENSITY], n),
                                       np.concatenate([m0, o0]), np.concatenate([np.broadcast_to(pm, (n, 3, 3)), po]),
                                       np.concatenate([np.full(n, t_m.flat[0]), o_time]))
        self._p_q = self.filters.q[self._p_rows]
        self._report_t = float(r.drive_torque_time_s[0])
        self._report = r.drive_torque_n_m.copy()
        if self.ideal:
            self.filters.x[:n, 1] = r.motor_speed_rad_per_s
            self.filters.x[n:, 1] = r.output_speed_rad_per_s[:, 0]
            self.filters.p[:, 1, 1] = IDEAL_NOISE**2

    def step(self, r: Readings) -> None:
        """Take in one tick's readings (their own timestamps; older than the tick when delayed)."""
        if self.filters is None:
            self._start(r)
            return
        n, kf = self.nsim, self.filters
        # Motor side: carry the filter from its time to the new resolver sample with the torque believed delivered
        # over that span: from the last report through the nominal lag under the demands sent (the filter steps
        # with the first edges below).
        t_m = float(r.motor_time_s[0])
        t_f = float(kf.t[0])
        increment = None
        if t_m > t_f:
            torque_f = self._torque_from_report(t_f)
            i1, i2, _ = self._torque_integrals(t_f, t_m, torque_f)
            increment = self._input_increment(i1, i2)
            self._phi = self._phi + self._omega_int * (t_m - t_f) + i2
            self._omega_int = self._omega_int + i1
            self._fit_gain(t_m, r.motor_angle_rad)
        t_q = float(r.drive_torque_time_s[0])
        if t_q > self._report_t:
            if not self.ideal:
                self._fit_lag(t_q, r.drive_torque_n_m)
            self._report_t, self._report = t_q, r.drive_torque_n_m.copy()
        # Output side: every delivered edge in time order (the angle of its tooth at the edge's time); the motor's
        # resolver sample with the first. Only the filters a sample reaches are computed (rows: the motor's
        # [0, n) with the first edges, the output's n + the simulations with an edge).
        # The motor's filters all have one covariance (the same prior, variance and steps: one resolver sample time
        # for the batch, checked at the start): it is computed in their first row alone (P rows: 0 and the
        # output's; ``shared`` maps the state rows onto them).
        motor_z = self.motor_var + IDEAL_NOISE**2
        edge_z = self.edge_var
        for j in range(r.output_time_s.shape[1]):
            motor = increment is not None and j == 0
            tj = r.output_time_s[:, j]
            t_out = kf.t[n:]
            valid = tj >= t_out - 1e-12  # (False where no edge: NaN)
            edges = np.flatnonzero(valid)
            count = len(edges)
            if not (count or motor):
                continue
            if count == n:
                out_rows, t_e = slice(n, None), tj
            else:
                out_rows, t_e = edges + n, tj[edges]
                t_out = t_out[edges]
            shared = None
            if not motor:
                rows = p_rows = out_rows
                x, p, q = kf.rows(rows)
            else:
                shared = self._shared[:n + count]
                if count == n:
                    rows, p_rows = None, self._p_rows
                    x = kf.x
                else:
                    rows = np.concatenate([self._motor_rows, out_rows])
                    p_rows = np.concatenate([self._p_rows[:1], out_rows])
                    x = kf.x[rows]
                p, q = kf.p[p_rows], self._p_q[:1 + count]
            nm, pm = (n, 1) if motor else (0, 0)
            h = np.empty(len(p))
            if motor:
                h[0] = max(t_m - t_f, 0.0)
            np.maximum(t_e - t_out, 0.0, out=h[pm:])
            x, p = kf.propagate(x, p, h, increment if motor else None, q, shared)
            z, variance = np.empty(len(x)), np.empty(len(p))
            if motor:
                z[:n], variance[0] = r.motor_angle_rad, motor_z
            z[nm:] = r.output_angle_rad[:, j] if count == n else r.output_angle_rad[edges, j]
            variance[pm:] = edge_z + (np.abs(x[nm:, 1]) * self.timer_res) ** 2 / 12 + IDEAL_NOISE**2
            x, p = joseph_update(x, p, 0, z, variance, shared)
            if self.ideal:
                speed = np.empty(len(x))
                if motor:
                    speed[:n] = r.motor_speed_rad_per_s
                speed[nm:] = r.output_speed_rad_per_s[:, j] if count == n else r.output_speed_rad_per_s[edges, j]
                x, p = joseph_update(x, p, 1, speed, IDEAL_NOISE**2, shared)
            t_new = np.empty(len(x))
            if motor:
                t_new[:n] = max(t_m, t_f)
            np.maximum(t_e, t_out, out=t_new[nm:])
            if rows is None:
                kf.x, kf.t = x, t_new
            else:
                kf.x[rows], kf.t[rows] = x, t_new
            kf.p[p_rows] = p

    def _fit_lag(self, t_q: float, torque_q: np.ndarray) -> None:
        """Update the lag fit with the report (t_q, torque_q) after the previous one, under the demand sent
        between them."""
        h = t_q - self._report_t
        if not (0 < h < 3 * self.period) or not self._demand:
            return
        demand, _ = self._demand_at(self._report_t + 0.5 * h)
        x = self._report - demand
        y = torque_q - demand
        use = np.abs(x) > LAG_MIN_GAP_N_M
        if self._lag_log_a is None or np.count_nonzero(use):  # (else the sums, hence log a, are as they were)
            lam = LAG_FORGETTING
            self._lag_sxx = np.where(use, lam * self._lag_sxx + x * x, self._lag_sxx)
            self._lag_sxy = np.where(use, lam * self._lag_sxy + x * y, self._lag_sxy)
            self._lag_log_a = np.log((self._lag_sxy / self._lag_sxx).clip(1e-6, 1 - 1e-6))
        lo, hi = LAG_RANGE
        self.torque_lag_s = (-h / self._lag_log_a).clip(lo * self.tau, hi * self.tau)

    def _fit_gain(self, t_m: float, theta: np.ndarray) -> None:
        """Add the second divided difference ending at the resolver sample (t_m, θ) to the torque-gain fit."""
        span = GAIN_FIT_SPAN_TICKS
        # (Φ and the free mask are replaced, never written in place: the samples keep them as they are.)
        self._gain_samples.append((t_m, np.asarray(theta, float).copy(), self._phi, self._free))
        if len(self._gain_samples) > 2 * span + 1:
            del self._gain_samples[0]
        if len(self._gain_samples) < 2 * span + 1:
            return
        (t0, th0, ph0, f0), (t1, th1, ph1, f1), (t2, th2, ph2, f2) = self._gain_samples[::span]
        use = f0 & f1 & f2
        count = np.count_nonzero(use)
        if not count:  # the sums stay, and the gain is already theirs
            return
        w = (1.0 / ((t0 - t1) * (t0 - t2)), 1.0 / ((t1 - t0) * (t1 - t2)), 1.0 / ((t2 - t0) * (t2 - t1)))
        # Angles differenced relative to the middle sample: the large absolute angle cancels before rounding.
        y = w[0] * (th0 - th1) + w[2] * (th2 - th1)
        x = (w[0] * (ph0 - ph1) + w[2] * (ph2 - ph1)) / self.j_in
        var = (self.motor_var + IDEAL_NOISE**2) * sum(wi * wi for wi in w) + (GAIN_MODEL_ERROR * x) ** 2
        if count == self.nsim:
            self._gain_sxx = self._gain_sxx + x * x / var
            self._gain_sxy = self._gain_sxy + x * y / var
        else:
            self._gain_sxx = np.where(use, self._gain_sxx + x * x / var, self._gain_sxx)
            self._gain_sxy = np.where(use, self._gain_sxy + x * y / var, self._gain_sxy)
        self.torque_gain = (self._gain_sxy / self._gain_sxx).clip(*GAIN_RANGE)

    def _torque_from_report(self, t: float) -> np.ndarray:
        """The delivered torque at t ≥ the last report's time, from that report through the nominal lag (the
        report itself at its time: it is replaced by the next one, never written in place)."""
        if t <= self._report_t:
            return self._report
        return self._torque_at(self._report_t, t, self._report)

    def at(self, time_s: float) -> Estimate:
        """Both sides predicted (without changing the filters) to the common instant ``time_s``."""
        if self.filters is None:
            raise ParameterError("DrivelineEstimator.at before the first step")
        n, kf = self.nsim, self.filters
        t_f = float(kf.t[0])
        torque_f = self._torque_from_report(t_f)
        i1, i2, torque_now = self._torque_integrals(t_f, time_s, torque_f) if time_s > t_f else (
            np.zeros(n), np.zeros(n), torque_f.copy())
        h = np.empty(n + 1)
        h[0] = max(time_s - t_f, 0.0)
        np.maximum(time_s - kf.t[n:], 0.0, out=h[1:])
        x, p = kf.propagate(kf.x, kf.p[self._p_rows], h, self._input_increment(i1, i2), self._p_q, self._shared)
        return Estimate(np.full(n, time_s), x[:n], x[n:], np.broadcast_to(p[0], (n, 3, 3)), p[1:], torque_now,
                        self.j_out, self.j_in)

    def _input_increment(self, i1: np.ndarray, i2: np.ndarray) -> np.ndarray:
        """The drive torque's effect (∫∫T, ∫T, 0)·κ̂/J_in (nsim, 3) on the motor's (θ, ω, a), κ̂ where it is free."""
        factor = np.where(self._free, self.torque_gain, 1.0) / self.j_in
        inc = np.empty((self.nsim, 3))
        np.multiply(i2, factor, out=inc[:, 0])
        np.multiply(i1, factor, out=inc[:, 1])
        inc[:, 2] = 0.0  # (0 times the positive factor)
        return inc
