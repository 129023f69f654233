r"""Active angle alignment: the online controller of the drive motor torque that brings the target ring to the
sleeve's speed and angle at the planned arrival (Sec. 3.1, the paper's dual target, Eq. 18-22; DESIGN.md §1.2).

The conventions (Δω, Δθ, the aligned angle, the plant Δω' = −g·T_m + Δf) and the bang-bang profiles it plans with
are those of :mod:`nsamt_mj.controllers.bang_bang`.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike

from nsamt_mj.controllers.bang_bang import (
    _FEASIBLE_RTOL,
    BangBangProfile,
    FixedTimeSolution,
    _best_gap,
    _fixed_time,
    _floats,
    _least_peak,
    _least_peak_gap,
    _mean_accel,
    _min_time,
    _nonneg,
    _positive,
    wrap_angle,
)
from nsamt_mj.errors import NsamtError, ParameterError


class AlignmentMode(enum.IntEnum):
    """What :class:`AlignmentController` did for a simulation at its last tick."""

    IDLE = 0
    """no plan (never planned, or released): zero torque."""
    FIXED_TIME = 1
    """on schedule: least-peak profile to the locked gap at the planned arrival."""
    LATE = 2
    """the arrival will be missed by more than one control period (torque limit): time-optimal profile to the locked
    gap; in HOLD, the regulator would saturate."""
    HOLD = 3
    """after the planned arrival: PD regulation at Δω = 0 and the locked gap."""


IDLE_I, FIXED_TIME_I, LATE_I, HOLD_I = (int(m) for m in AlignmentMode)
"""The modes as plain ints, for the per-tick arrays (an Enum member costs an attribute lookup each time)."""


@dataclass(frozen=True)
class AlignmentStatus:
    """The last tick of :class:`AlignmentController`, for logging. Every field has shape (nsim,)."""

    mode: np.ndarray
    """:class:`AlignmentMode` values (int8)."""
    remaining_time_s: np.ndarray
    """time to the planned arrival t_arrival − t_now [s] (negative in HOLD; NaN when IDLE)."""
    gap_index: np.ndarray
    """locked gap k (int64) in the controller's continuous Δθ frame."""
    target_delta_theta_rad: np.ndarray
    """locked aligned angle θ_aligned + k·pitch [rad], continuous frame."""
    peak_accel_rad_per_s2: np.ndarray
    """amplitude of the current profile (or |u| of the regulator) [rad/s²]."""
    feasible: np.ndarray
    """on schedule (bool), i.e. not LATE and not IDLE."""
    earliest_arrival_s: np.ndarray
    """earliest absolute arrival time any gap allows from this tick's state [s]."""
    predicted_omega_rad_per_s: np.ndarray
    """Δω predicted for t_now + dt through the lag model [rad/s]."""
    predicted_delta_theta_rad: np.ndarray
    """Δθ predicted for t_now + dt [rad], continuous frame."""
    torque_estimate_n_m: np.ndarray
    """delivered torque at t_now according to the lag model [N·m]."""
    torque_demand_n_m: np.ndarray
    """the command output [N·m]."""


_ALL = slice(None)
"""Rows of all simulations."""


def _lag_decay(elapsed: np.ndarray, tau: np.ndarray | float) -> np.ndarray:
    """exp(−elapsed/τ), 0 where τ = 0 (τ a scalar or per simulation)."""
    tau = np.asarray(tau, float)
    with np.errstate(over="ignore", divide="ignore", invalid="ignore"):  # a tiny τ: the decay is exactly 0
        e = np.exp(-np.maximum(elapsed, 0.0) / tau)
    return np.where(tau > 0.0, e, 0.0)


class AlignmentController:
    r"""Online dual-target controller of the drive motor torque, for a batch of ``nsim`` simulations.

    Every tick it re-plans from the measured state (the feedback that rejects disturbances and model error):

    1. **Lag-free coordinates.** With the delivered torque :math:`T_a` lagging the demand :math:`T_d`,
       :math:`\dot T_a = (T_d - T_a)/\tau_T`, the state one lag ahead
       :math:`y = \Delta\theta + \tau_T\Delta\omega - \text{target}` and
       :math:`z = \Delta\omega - g\tau_T T_a + \tau_T\Delta f` obey exactly :math:`\dot y = z`,
       :math:`\dot z = -g T_d + \Delta f` (constant Δf): a double integrator in the *demand*, without lag.
       :math:`T_a` is the inverter's delivered-torque estimate where the caller passes it (``delivered_torque_n_m``
       of :meth:`command`); otherwise an internal model of the lag, driven by the controller's own demands,
       supplies it (``initial_torque_n_m`` of :meth:`plan` when the motor was torqued before). (y, z) = (0, 0) with
       :math:`T_a` at its equilibrium :math:`\Delta f/g` is (Δω, Δθ) = (0, target); the plan therefore ends
       ``lag_settle_time_constants``·τ_T before the arrival and the regulator lets :math:`T_a` settle meanwhile
       (4 time constants leave e^-4 = 1.8 % of the last arc's τ_T·A in Δω: ≤ 0.1 rad/s at A = 2.6e3 rad/s²).
    2. **Disturbance.** The planned acceleration u is bounded by g·T_max − |Δf| and the demand is
       :math:`T_d = (\Delta f - u)/g`, so the known Δf is cancelled and :math:`|T_d| \le T_{max}` always holds.
    3. **Plan.** Least-peak fixed-time profile (:func:`fixed_time_to_target`) to the locked gap, applied as its mean
       over the coming tick (zero-order hold that gives the planned z exactly at the next tick). From the last tick
       before the plan's end on the hold regulator (5.) takes over, without a deadbeat step. If no profile meets the
       arrival within the limit, the time-optimal profile is applied instead; when that misses the arrival by more
       than one tick the mode is LATE (the status says so and gives the earliest arrival, so the caller can stretch
       the sleeve trajectory).
    4. **Gap lock (hysteresis).** The gap is chosen once, at the first tick after :meth:`plan` (least peak; the
       earliest gap if none is feasible) and then kept; it is changed only if it has become infeasible while
       another gap is still feasible, so a near-tie never makes it flip between ticks.
    5. **Hold.** After the plan's end a saturated PD regulator on (y, z) with both poles at −ω_b
       (:math:`u = -\omega_b^2 y - 2\omega_b z`) holds Δω = 0 at the gap while the sleeve goes to full depth; where it
       would saturate (large error, e.g. after a late arrival) the time-optimal profile is applied instead.

    Δθ may be passed wrapped (Eq. 18) or continuous: it is unwrapped internally with the trapezoidal increment of
    the measured Δω (valid while that prediction is within half a pitch per tick). Targets and predictions are in
    this continuous frame, which is the caller's when the caller passes a continuous Δθ.

    Args:
        accel_gain: g = 1/(i·J) [1/(kg·m²)] > 0 (Eq. 20).
        torque_limit_n_m: T_max [N·m] > 0.
        dt: control period [s] > 0; the demand is held for dt.
        nsim: number of simulations ≥ 1.
        pitch_rad: tooth pitch 2π/N [rad] in (0, 2π].
        theta_aligned_rad: aligned Δθ [rad] (:mod:`~nsamt_mj.controllers.bang_bang`).
        torque_time_constant_s: τ_T of the delivered torque's first-order lag [s] ≥ 0.
        hold_bandwidth_rad_per_s: ω_b of the hold regulator [rad/s], in (0, 0.2/dt] (≥ 30 ticks per natural period).
            The default 80 rad/s is 0.4 of that bound at 1 kHz (200 rad/s) and a sixth of the lag corner 1/τ_T =
            500 rad/s at 2 ms, which the lag-free coordinates compensate only as well as τ_T is known.
        lag_settle_time_constants: the plan ends this many τ_T before the arrival, ≥ 0.
        plan_torque_fraction: plans use this fraction of T_max, in (0, 1]; the rest is left for the feedback to
            correct a motor weaker or later than its model without the plan running late.
        gain_reserve: once the motor's real torque gain κ̂ is set (:meth:`set_torque_gain`), plans use at most
            this fraction of what that motor delivers, κ̂·T_max, in (0, 1].

    The motor's real torque gain κ̂ (delivered / reported torque; 1 until :meth:`set_torque_gain`) scales the plant:
    Δω' = −g·κ̂·T_m + Δf, with T_m the inverter's delivered-torque estimate (which has the nominal torque constant).
    Every use of g above is g·κ̂, so a weaker or stronger motor than nominal is planned for and commanded as it is.
    """

    def __init__(self, accel_gain: float, torque_limit_n_m: float, dt: float, nsim: int, *, pitch_rad: float,
                 theta_aligned_rad: float, torque_time_constant_s: float, hold_bandwidth_rad_per_s: float = 80.0,
                 lag_settle_time_constants: float = 4.0, plan_torque_fraction: float = 1.0,
                 gain_reserve: float = 1.0) -> None:
        self.accel_gain = float(_positive("accel_gain", accel_gain))
        self.torque_limit_n_m = float(_positive("torque_limit_n_m", torque_limit_n_m))
        self.torque_time_constant_s = float(_nonneg("torque_time_constant_s", torque_time_constant_s))
        self.pitch_rad = float(_positive("pitch_rad", pitch_rad, 2 * math.pi))
        self.theta_aligned_rad = float(_floats("theta_aligned_rad", theta_aligned_rad))
        self.dt = float(_positive("dt", dt))
        if isinstance(nsim, bool) or not isinstance(nsim, int | np.integer) or nsim < 1:
            raise ParameterError(f"nsim = {nsim!r} is invalid; valid: an int in [1, inf)")
        self.nsim = int(nsim)
        self.hold_bandwidth_rad_per_s = float(_positive("hold_bandwidth_rad_per_s", hold_bandwidth_rad_per_s,
                                                        0.2 / self.dt))
        self.lag_settle_time_constants = float(_nonneg("lag_settle_time_constants", lag_settle_time_constants))
        self.plan_torque_fraction = float(_positive("plan_torque_fraction", plan_torque_fraction, 1.0))
        self.gain_reserve = float(_positive("gain_reserve", gain_reserve, 1.0))
        self.settle_time_s = self.lag_settle_time_constants * self.torque_time_constant_s
        n = self.nsim
        # The lag the controller works with, per simulation: τ_T until an estimate of the real one is set.
        self._tau = np.full(n, self.torque_time_constant_s)
        self._gain = np.ones(n)
        self._profile_accel = np.zeros(n)
        self._planned = np.zeros(n, dtype=bool)
        self._t_arrival = np.full(n, np.nan)
        self._locked = np.zeros(n, dtype=bool)
        self._k = np.zeros(n, dtype=np.int64)
        # Unwrapping: previous raw measurement and its continuous value; _fresh restarts it.
        self._fresh = np.ones(n, dtype=bool)
        self._t_meas = np.zeros(n)
        self._raw = np.zeros(n)
        self._omega = np.zeros(n)
        self._theta = np.zeros(n)
        # Lag model: delivered torque _torque at time _t_model, demand _demand held since then.
        self._t_model = np.zeros(n)
        self._torque = np.zeros(n)
        self._demand = np.zeros(n)
        self.status: AlignmentStatus | None = None
        """the last tick's :class:`AlignmentStatus` (None before the first :meth:`command`)."""

    # ---------------------------------------------------------------------------------------------------------
    @property
    def accel_limit_rad_per_s2(self) -> np.ndarray:
        """U = g·κ̂·T_max [rad/s²] (nsim,): what the real motor can do."""
        return self.accel_gain * self._gain * self.torque_limit_n_m

    def set_torque_gain(self, gain: ArrayLike, sims: ArrayLike | None = None) -> None:
        """Work with the motor's real torque gain κ̂ (() or (nsim,), > 0) for ``sims`` from now on: an estimate
        of how much more or less torque the motor delivers than its inverter reports."""
        k = self._sim_array("gain", gain)
        if (~(k > 0)).any():
            raise ParameterError(f"gain = {float(np.min(k))!r} is out of range; valid range (0, inf)")
        self._gain = k if sims is None else np.where(self._mask(sims), k, self._gain)

    @property
    def torque_gain(self) -> np.ndarray:
        """The torque gain κ̂ the controller works with (nsim,)."""
        return self._gain.copy()

    def _sim_array(self, name: str, value: ArrayLike, n: int | None = None, *, copy: bool = True) -> np.ndarray:
        """``value`` as a float array of the n simulations (n: nsim unless given); not copied where it is one and
        ``copy`` is false (the caller neither keeps nor changes it)."""
        n = self.nsim if n is None else n
        a = _floats(name, value)
        if a.shape == (n,):
            return a.astype(float) if copy else a
        if a.ndim > 1 or (a.ndim == 1 and a.shape[0] != 1):
            raise ParameterError(f"{name} has shape {a.shape}; expected () or ({n},)"
                                 + (" (nsim)" if n == self.nsim else " (one per simulation of sims)"))
        return np.broadcast_to(a, (n,)).astype(float)

    def _mask(self, sims: ArrayLike | None) -> np.ndarray:
        if sims is None:
            return np.ones(self.nsim, dtype=bool)
        m = np.asarray(sims)
        if m.dtype != bool or m.shape != (self.nsim,):
            raise ParameterError(f"sims has dtype {m.dtype} and shape {m.shape}; expected bool ({self.nsim},)")
        return m

    def set_torque_time_constant(self, tau_s: ArrayLike, sims: ArrayLike | None = None) -> None:
        """Work with the lag τ [s] (() or (nsim,), ≥ 0) for ``sims`` from now on: an estimate of how late the
        real motor is, in place of ``torque_time_constant_s``."""
        tau = self._sim_array("tau_s", tau_s)
        if (tau < 0).any():
            raise ParameterError(f"tau_s = {float(tau.min())!r} is out of range; valid range [0, inf)")
        self._tau = tau if sims is None else np.where(self._mask(sims), tau, self._tau)

    @property
    def torque_lag_s(self) -> np.ndarray:
        """The lag the controller works with, per simulation [s] (nsim,)."""
        return self._tau.copy()

    @property
    def _settle(self) -> np.ndarray:
        """The plan ends this long before the arrival, per simulation [s]."""
        return self.lag_settle_time_constants * self._tau

    def _torque_at(self, t: np.ndarray, rows: slice | np.ndarray = _ALL) -> np.ndarray:
        """Delivered torque of the lag model at times t [s] of the simulations ``rows`` (default all)."""
        demand = self._demand[rows]
        e = _lag_decay(t - self._t_model[rows], self._tau[rows])
        return demand + (self._torque[rows] - demand) * e

    def _effective_limit(self, disturbance: np.ndarray, rows: slice | np.ndarray = _ALL) -> np.ndarray:
        # u = −g·T_d + Δf with |T_d| ≤ T_max: |u| ≤ U − |Δf| is reachable in both directions. A disturbance the motor
        # cannot overcome leaves a token bound (every plan then reports infeasible and the demand saturates).
        nominal = self.accel_gain * self.torque_limit_n_m
        u = np.minimum(self.plan_torque_fraction, self.gain_reserve * self._gain[rows]) * nominal
        return np.maximum(u - np.abs(disturbance), 1e-9 * u)

    def _lag_free(self, omega: np.ndarray, theta: np.ndarray, torque: np.ndarray, disturbance: np.ndarray,
                  rows: slice | np.ndarray = _ALL) -> tuple[np.ndarray, np.ndarray]:
        tau = self._tau[rows]
        return theta + tau * omega, omega - self.accel_gain * self._gain[rows] * tau * torque + tau * disturbance

    # ---------------------------------------------------------------------------------------------------------
    def plan(self, t_now: ArrayLike, t_arrival: ArrayLike, *, initial_torque_n_m: ArrayLike | None = None,
             sims: ArrayLike | None = None) -> None:
        """Start (or restart) alignment with the sleeve arriving at the ring's tooth tips at ``t_arrival``.

        The gap is locked at the next :meth:`command`. Check first with :meth:`earliest_arrival` that the arrival
        is feasible; an infeasible one is not refused but runs LATE (and says so in :attr:`status`).

        Args:
            t_now: current time [s], () or (nsim,).
            t_arrival: arrival time t_B [s] ≥ t_now, () or (nsim,).
            initial_torque_n_m: delivered drive torque now [N·m], () or (nsim,), |·| ≤ T_max; None keeps the lag
                model's estimate (right when this controller has been commanding the motor).
            sims: bool (nsim,) mask of the simulations to plan; None: all.
        """
        t_now = self._sim_array("t_now", t_now)
        t_arr = self._sim_array("t_arrival", t_arrival)
        m = self._mask(sims)
        if np.any(m & (t_arr < t_now)):
            i = int(np.flatnonzero(m & (t_arr < t_now))[0])
            raise ParameterError(f"t_arrival = {float(t_arr[i])!r} (sim {i}) is out of range; valid range "
                                 f"[t_now, inf) = [{float(t_now[i])!r}, inf)")
        if initial_torque_n_m is not None:
            torque = self._sim_array("initial_torque_n_m", initial_torque_n_m)
            too_big = np.abs(torque) > self.torque_limit_n_m * (1 + _FEASIBLE_RTOL)
            if np.any(too_big):
                raise ParameterError(
                    f"initial_torque_n_m = {float(torque[too_big][0])!r} is out of range; "
                    f"valid range [-{self.torque_limit_n_m:g}, {self.torque_limit_n_m:g}]")
            self._t_model = np.where(m, t_now, self._t_model)
            self._torque = np.where(m, torque, self._torque)
            self._demand = np.where(m, torque, self._demand)
        self._planned |= m
        self._t_arrival = np.where(m, t_arr, self._t_arrival)
        self._locked &= ~m
        self._fresh |= m

    def release(self, sims: ArrayLike | None = None) -> None:
        """End alignment for ``sims`` (bool (nsim,) mask; None: all): they output zero torque until planned again."""
        m = self._mask(sims)
        self._planned &= ~m
        self._locked &= ~m

    def earliest_arrival(self, t_now: ArrayLike, omega: ArrayLike, delta_theta: ArrayLike,
                         disturbance_accel: ArrayLike, *, sims: ArrayLike | None = None) -> np.ndarray:
        """Earliest arrival time [s] (absolute, (nsim,)) the controller can meet from this state.

        Time-optimal time to the best gap in lag-free coordinates with the disturbance-reduced limit, plus the
        settle time of the lag. Arguments as :meth:`command`; with ``sims`` (n,) (indices of simulations) they and
        the result are those simulations' (n,), the same numbers as theirs of all (each simulation on its own).
        """
        rows = _ALL if sims is None else np.asarray(sims, np.intp)
        n = self.nsim if sims is None else len(rows)
        t_now = self._sim_array("t_now", t_now, n, copy=False)
        omega = self._sim_array("omega", omega, n, copy=False)
        theta = self._sim_array("delta_theta", delta_theta, n, copy=False)
        df = self._sim_array("disturbance_accel", disturbance_accel, n, copy=False)
        y, z = self._lag_free(omega, theta, self._torque_at(t_now, rows), df, rows)
        p = np.full(n, self.pitch_rad)
        best = _best_gap(z, y, np.full(n, self.theta_aligned_rad), p, self._effective_limit(df, rows))
        return t_now + best.time_s + self.lag_settle_time_constants * self._tau[rows]

    def command(self, t_now: ArrayLike, omega: ArrayLike, delta_theta: ArrayLike,
                disturbance_accel: ArrayLike, *, delivered_torque_n_m: ArrayLike | None = None) -> np.ndarray:
        """Drive-motor torque demand for the tick starting at ``t_now``, held for dt.

        Args:
            t_now: current time [s], () or (nsim,); must not decrease between calls.
            omega: measured Δω = ω_slv − ω_gr [rad/s], () or (nsim,).
            delta_theta: measured Δθ = θ_slv − θ_gr [rad], wrapped or continuous, () or (nsim,).
            disturbance_accel: estimate of Δf [rad/s²], () or (nsim,); e.g. −T_load/J_out (the road load
                decelerates the output shaft and with it the sleeve).
            delivered_torque_n_m: the delivered torque at ``t_now`` as measured (the inverter's estimate, brought
                to t_now) [N·m], () or (nsim,); it replaces the internal lag model in the lag-free coordinates,
                so a lag that differs from τ_T is seen instead of assumed. None: the lag model.

        Returns:
            torque demand T_d [N·m], (nsim,), within ±T_max (positive T_d decelerates Δω, Eq. 20); 0 where IDLE.
        """
        if not self._planned.any():
            raise NsamtError("AlignmentController.command() before plan(): no simulation has an arrival time")
        t_now = self._sim_array("t_now", t_now)
        omega = self._sim_array("omega", omega)
        raw = self._sim_array("delta_theta", delta_theta)
        df = self._sim_array("disturbance_accel", disturbance_accel)
        back = ~self._fresh & (t_now < self._t_meas)
        if back.any():
            i = int(np.flatnonzero(back)[0])
            raise ParameterError(f"t_now = {float(t_now[i])!r} (sim {i}) is out of range; valid range "
                                 f"[{float(self._t_meas[i])!r}, inf): time must not decrease")
        n, h, g = self.nsim, self.dt, self.accel_gain * self._gain
        p = np.full(n, self.pitch_rad)
        th = np.full(n, self.theta_aligned_rad)

        increment = 0.5 * (omega + self._omega) * (t_now - self._t_meas)
        unwrapped = self._theta + increment + wrap_angle(raw - self._raw - increment, p)
        theta = np.where(self._fresh, raw, unwrapped)
        torque = self._torque_at(t_now) if delivered_torque_n_m is None else np.clip(
            self._sim_array("delivered_torque_n_m", delivered_torque_n_m), -self.torque_limit_n_m,
            self.torque_limit_n_m)
        limit = self._effective_limit(df)
        y_abs, z = self._lag_free(omega, theta, torque, df)

        active = self._planned
        remaining = np.where(active, self._t_arrival - t_now, np.nan)
        tau_plan = np.where(active, self._t_arrival - self._settle - t_now, 0.0)
        pre = active & (tau_plan > h)
        term = active & (tau_plan > 0) & ~pre
        post = active & ~pre & ~term

        best = _best_gap(z, y_abs, th, p, limit)
        lock_now = active & ~self._locked
        # Where no simulation applies a fixed-time plan (all hold or end theirs, as through the engagement) every
        # where(pre, …) below takes its other side: the least-peak and fixed-time profiles are not made.
        planning = pre.any()
        if planning:
            tau_fixed = np.where(pre, tau_plan, h)  # a dummy horizon where no fixed-time plan is applied
            least_gap = _least_peak_gap(z, y_abs, th, p, tau_fixed)  # (plan_fixed_time's gap)
            least_k = least_gap.astype(np.int64)
            # Of the two gaps either side of where a constant deceleration would end, the least-peak one may start with
            # a short arc that speeds the rings apart (a torque reversal at the start of the synchronisation); the
            # other one, when it is also feasible, brakes from the first tick: prefer it.
            k_other = np.where(least_k * p + th > y_abs + 0.5 * z * tau_fixed, least_k - 1, least_k + 1)
            gaps = np.empty((2, n))  # the least-peak gap and the other one, their profiles in one pass
            gaps[0], gaps[1] = least_gap, k_other
            pair, pair_feasible = _least_peak(z, y_abs - (th + gaps * p), tau_fixed, limit)
            least = BangBangProfile(pair.first_sign[0], pair.accel[0], pair.switch_time_s[0], tau_fixed)
            other = BangBangProfile(pair.first_sign[1], pair.accel[1], pair.switch_time_s[1], tau_fixed)
            least_feasible, other_feasible = pair_feasible
            k_new = np.where(pre & least_feasible, least_k, best.k)
            # Only while synchronising (the rings move apart by more than a pitch over the horizon): near rest every
            # gap but the nearest lies beyond a tooth, which must not be crossed once the teeth overlap.
            reverses = (least.first_sign * z > 0) & (least.switch_time_s > 0) & (np.abs(z) * tau_fixed > p)
            brakes = (other.first_sign * z <= 0) & other_feasible
            k_new = np.where(pre & least_feasible & reverses & brakes, k_other, k_new)
            k = np.where(lock_now, k_new, self._k)
            fixed = _fixed_time(z, y_abs - (th + k * p), tau_fixed, limit)
            relock = pre & self._locked & ~fixed.feasible & least_feasible
            k = np.where(relock, least_k, k)
            fixed = FixedTimeSolution(
                BangBangProfile(*(np.where(relock, a, b) for a, b in zip(least, fixed.profile, strict=True))),
                fixed.feasible | relock, fixed.min_time_s)
        else:
            k = np.where(lock_now, best.k, self._k)
        target = th + k * p
        y = y_abs - target

        # Late (no profile within the planning limit meets the arrival): the time-optimal profile at the motor's
        # full torque, the reserve the plans leave included.
        full = np.maximum(self.accel_limit_rad_per_s2 - np.abs(df), 1e-9 * self.accel_limit_rad_per_s2)
        optimal = _min_time(z, y, full).profile(full)
        w = self.hold_bandwidth_rad_per_s
        u_hold = -w * w * y - 2.0 * w * z
        # The last tick of the plan ends it (−z/dt), but no harder than the profile it ends: an unbounded deadbeat
        # step would turn any error of the lag-free state (a lag or torque unlike the model) into a kick of Δω at
        # the tips.
        u_term = np.clip(-z / h, -self._profile_accel, self._profile_accel)
        u = np.where(term, u_term, u_hold)
        within = np.abs(u) <= limit
        on_time = within
        if planning:
            u = np.where(pre, _mean_accel(fixed.profile, h), u)
            within = np.where(pre, fixed.feasible, within)
            # Less than one tick late counts as on schedule: the zero-order hold resolves no finer, and the settle
            # time absorbs it.
            on_time = np.where(pre, fixed.feasible | (fixed.min_time_s <= tau_plan + h), within)
        u = np.where(within, u, _mean_accel(optimal, h))
        demand = np.clip((df - u) / g, -self.torque_limit_n_m, self.torque_limit_n_m)
        demand = np.where(active, demand, 0.0)

        mode = np.where(~on_time, LATE_I, np.where(post, HOLD_I, FIXED_TIME_I))
        mode = np.where(active, mode, IDLE_I).astype(np.int8)
        peak = np.where(~within, limit, np.where(pre, fixed.profile.accel, np.abs(u)) if planning else np.abs(u))

        # One-step prediction through the exact lag and zero-order hold: the integrals of the delivered torque.
        tau = self._tau
        e = _lag_decay(np.full(n, h), tau)
        gap = torque - demand
        i1 = demand * h + gap * tau * (1.0 - e)
        i2 = demand * h * h / 2.0 + gap * tau * (h - tau * (1.0 - e))
        omega_next = omega + df * h - g * i1
        theta_next = theta + omega * h + 0.5 * df * h * h - g * i2

        self.status = AlignmentStatus(
            mode=mode, remaining_time_s=remaining, gap_index=k, target_delta_theta_rad=target,
            peak_accel_rad_per_s2=np.where(active, peak, 0.0), feasible=active & on_time,
            earliest_arrival_s=t_now + best.time_s + self._settle, predicted_omega_rad_per_s=omega_next,
            predicted_delta_theta_rad=theta_next, torque_estimate_n_m=torque, torque_demand_n_m=demand)

        self._k = np.where(active, k, self._k)
        held = np.where(active, self._profile_accel, 0.0)
        self._profile_accel = np.where(pre, fixed.profile.accel, held) if planning else held
        self._locked |= active
        self._fresh[:] = False
        self._t_meas, self._raw, self._omega, self._theta = t_now, raw, omega, theta
        self._t_model, self._torque, self._demand = t_now, torque, demand
        return demand
