r"""Active angle alignment: the drive motor brings the target ring to the sleeve's speed and angle (Sec. 3.1).

The paper's dual target (Eq. 18-22; DESIGN.md §1.2): at the moment the sleeve's tooth tips reach the ring's tooth
tips, the speed difference is zero and each sleeve tooth is centred on a tooth gap of the ring.

Conventions (all functions and the controller):

- :math:`\Delta\omega = \omega_{slv} - \omega_{gr}` [rad/s] and :math:`\Delta\theta = \theta_{slv} - \theta_{gr}`
  [rad], so that :math:`\dot{\Delta\theta} = \Delta\omega` (Eq. 19-20; Eq. 17-18 write the difference the other
  way round, which contradicts Eq. 19-20).
- ``theta_aligned`` [rad] is the value of :math:`\Delta\theta` (modulo the pitch :math:`p = 2\pi/N`) at which a
  sleeve tooth is centred on a ring tooth gap; it is a constant of the tooth geometry and the zero angles of the two
  bodies (e.g. :math:`p/2` when both bodies have a tooth centred at their zero angle, the paper's :math:`-\pi/N` of
  Eq. 18). Aligned positions are :math:`\theta_{aligned} + k\,p`, :math:`k \in \mathbb{Z}`; ``k`` is the gap index.
- Plant (Eq. 20): :math:`\dot{\Delta\omega} = -g\,T_m + \Delta f`, :math:`g = 1/(i J) > 0` [1/(kg·m²)],
  :math:`|T_m| \le T_{max}`. The functions below work on the relative acceleration
  :math:`u = \dot{\Delta\omega}` [rad/s²] bounded by ``accel_limit``; a positive drive torque makes ``u`` negative.
- A state is relative to its target: ``theta_err = Δθ − target`` [rad]; the target is reached at
  ``(omega, theta_err) = (0, 0)``.

Profiles are bang-bang (:class:`BangBangProfile`): ``u = s·A`` on ``[0, t_sw)``, ``−s·A`` on ``[t_sw, t_end)`` and 0
afterwards (the target is an equilibrium). The same family solves both problems here:

- time-optimal (Eq. 21-22) with ``A = accel_limit``: at most one switch, on the switching curve
  :math:`x = -v|v|/(2A)`;
- fixed arrival time :math:`\tau` with the least peak acceleration: the time-optimal profile for the amplitude
  :math:`A^*` whose minimum time is exactly :math:`\tau` (the origin stays reachable once reached, so with
  :math:`|u| \le A` the target can be reached at every :math:`t \ge T_{min}(A)`, and :math:`T_{min}` falls strictly
  with :math:`A`). In closed form, with :math:`b = 2x_0 + v_0\tau`,
  :math:`A^* = (|b| + \sqrt{b^2 + v_0^2\tau^2})/\tau^2`, first sign :math:`-\mathrm{sign}(b)`; it is continuous in the
  state, and the profile is unique.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from nsamt_mj.errors import NsamtError, ParameterError

_FEASIBLE_RTOL = 1e-9  # relative slack on the acceleration limit: A*(T_min(U)) = U only to rounding


# --------------------------------------------------------------------------------------------------------------
# argument checks


def _floats(name: str, value: ArrayLike) -> np.ndarray:
    a = np.asarray(value, dtype=float)
    if not np.all(np.isfinite(a)):
        bad = float(a[~np.isfinite(a)].flat[0])
        raise ParameterError(f"{name} = {bad!r} is not finite; valid range (-inf, inf)")
    return a


def _positive(name: str, value: ArrayLike, hi: float = math.inf) -> np.ndarray:
    a = _floats(name, value)
    bad = (a <= 0) | (a > hi)
    if np.any(bad):
        raise ParameterError(f"{name} = {float(a[bad].flat[0])!r} is out of range; valid range (0, {hi:g}]")
    return a


def _nonneg(name: str, value: ArrayLike) -> np.ndarray:
    a = _floats(name, value)
    if np.any(a < 0):
        raise ParameterError(f"{name} = {float(a[a < 0].flat[0])!r} is out of range; valid range [0, inf)")
    return a


def _pitch(value: ArrayLike) -> np.ndarray:
    return _positive("pitch", value, 2 * math.pi)


def _signed_sign(x: np.ndarray, fallback: np.ndarray) -> np.ndarray:
    """sign(x), with sign(fallback) where x == 0."""
    return np.where(x != 0, np.sign(x), np.sign(fallback))


# --------------------------------------------------------------------------------------------------------------
# angles (Eq. 18)


def wrap_angle(delta_theta: ArrayLike, pitch: ArrayLike) -> np.ndarray:
    r"""The representative of ``delta_theta`` modulo ``pitch`` in :math:`[-p/2, p/2)`.

    Eq. 18 wraps into one pitch; this centres the interval so that 0 is the reference: ``+p/2`` maps to ``−p/2``.
    The result is exactly ``delta_theta − k·pitch`` for an integer ``k`` (``fmod`` and the one correction are exact
    in floating point), so nothing is lost at the boundaries.

    Args:
        delta_theta: angles [rad], any shape.
        pitch: tooth pitch :math:`2\pi/N` [rad] in (0, 2π], broadcastable with ``delta_theta``.

    Returns:
        wrapped angles [rad], the broadcast shape.
    """
    d = _floats("delta_theta", delta_theta)
    p = _pitch(pitch)
    m = np.fmod(d, p)  # exact, in (-p, p), sign of d
    half = 0.5 * p
    return np.where(m >= half, m - p, np.where(m < -half, m + p, m))


def alignment_error(delta_theta: ArrayLike, theta_aligned: ArrayLike, pitch: ArrayLike) -> np.ndarray:
    r"""Signed angle of ``delta_theta`` from the nearest aligned position ``theta_aligned + k·pitch``.

    Args:
        delta_theta: :math:`\Delta\theta = \theta_{slv} - \theta_{gr}` [rad], any shape (wrapped or not).
        theta_aligned: aligned relative angle [rad] (module docstring), broadcastable.
        pitch: tooth pitch [rad] in (0, 2π], broadcastable.

    Returns:
        error [rad] in [−pitch/2, pitch/2), the broadcast shape; positive: the sleeve is ahead of the gap centre.
    """
    return wrap_angle(_floats("delta_theta", delta_theta) - _floats("theta_aligned", theta_aligned), pitch)


# --------------------------------------------------------------------------------------------------------------
# bang-bang profiles


class BangBangProfile(NamedTuple):
    """``u(t) = first_sign·accel`` on [0, switch_time_s), ``−first_sign·accel`` on [switch_time_s, end_time_s),
    0 afterwards; time measured from the plan's start. All fields arrays of one shape."""

    first_sign: np.ndarray
    """sign of the relative acceleration d(Δω)/dt on the first arc: +1, −1, or 0 if there is no motion."""
    accel: np.ndarray
    """amplitude A ≥ 0 [rad/s²]; the drive torque is (Δf − u)/g (Eq. 20)."""
    switch_time_s: np.ndarray
    """time of the switch [s], in [0, end_time_s]."""
    end_time_s: np.ndarray
    """time the target is reached [s]."""


def profile_accel(profile: BangBangProfile, t: ArrayLike) -> np.ndarray:
    """Relative acceleration u(t) [rad/s²] of ``profile`` at times ``t`` [s] (broadcast with its fields)."""
    t = np.asarray(t, dtype=float)
    a = profile.first_sign * profile.accel
    return np.where((t >= 0) & (t < profile.switch_time_s), a,
                    np.where((t >= profile.switch_time_s) & (t < profile.end_time_s), -a, 0.0))


def profile_state(profile: BangBangProfile, omega0: ArrayLike, theta_err0: ArrayLike,
                  t: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Exact state (Δω [rad/s], theta_err [rad]) at times ``t`` [s] ≥ 0 under ``profile`` from (omega0, theta_err0).

    Piecewise-constant acceleration integrated in closed form; after ``end_time_s`` the state coasts.
    """
    t = np.maximum(np.asarray(t, dtype=float), 0.0)
    v = np.asarray(omega0, dtype=float)
    x = np.asarray(theta_err0, dtype=float)
    a = profile.first_sign * profile.accel
    d1 = np.minimum(t, profile.switch_time_s)
    d2 = np.clip(np.minimum(t, profile.end_time_s) - profile.switch_time_s, 0.0, None)
    d3 = np.maximum(t - profile.end_time_s, 0.0)
    x = x + v * d1 + 0.5 * a * d1 * d1
    v = v + a * d1
    x = x + v * d2 - 0.5 * a * d2 * d2
    v = v - a * d2
    return v, x + v * d3


def _mean_accel(profile: BangBangProfile, h: float) -> np.ndarray:
    """Mean of u over [0, h] [rad/s²]: the zero-order-hold value that gives the plan's Δω exactly after h."""
    t1 = np.minimum(profile.switch_time_s, h)
    te = np.minimum(profile.end_time_s, h)
    return profile.first_sign * profile.accel * (2.0 * t1 - te) / h


# --------------------------------------------------------------------------------------------------------------
# time-optimal synchronisation (Eq. 21-22)


class MinTimeSolution(NamedTuple):
    """Time-optimal bang-bang transfer to a target; arrays of the broadcast input shape."""

    time_s: np.ndarray
    """minimum time to (0, 0) [s]."""
    switch_time_s: np.ndarray
    """time of the single switch [s], in [0, time_s] (0 or time_s: the start is on the switching curve)."""
    first_sign: np.ndarray
    """sign of d(Δω)/dt on the first arc (+1/−1; 0 at the target). The drive torque has the opposite sign."""

    def profile(self, accel_limit: ArrayLike) -> BangBangProfile:
        """The solution as a :class:`BangBangProfile` of amplitude ``accel_limit`` [rad/s²]."""
        a = np.broadcast_to(np.asarray(accel_limit, dtype=float), self.time_s.shape)
        return BangBangProfile(self.first_sign, a, self.switch_time_s, self.time_s)


def _min_time(v: np.ndarray, x: np.ndarray, a: np.ndarray) -> MinTimeSolution:
    # s: where the state would stop under full braking, relative to the target. s > 0 (beyond the target) needs
    # u = −A first, s < 0 needs +A first; on the switching curve (s = 0) a single arc against v remains.
    s = x + v * np.abs(v) / (2.0 * a)
    sign = -_signed_sign(s, v)
    # Speed at the switch: v_sw² = v²/2 − sign·A·x (energy balance of the two arcs), never negative for this sign.
    r = np.sqrt(np.maximum(0.5 * v * v - sign * a * x, 0.0))
    time = np.maximum((2.0 * r - sign * v) / a, 0.0)
    switch = np.clip((r - sign * v) / a, 0.0, time)
    return MinTimeSolution(time, switch, sign)


def min_time_to_target(omega0: ArrayLike, theta_err0: ArrayLike, accel_limit: ArrayLike) -> MinTimeSolution:
    r"""Time-optimal transfer of the double integrator to the target (Eq. 20-22), closed form.

    With :math:`|u| \le A`, from :math:`(v_0, x_0)` to (0, 0): the first arc is :math:`u = -\mathrm{sign}(s)A`,
    :math:`s = x_0 + v_0|v_0|/(2A)`, then the opposite arc along the switching curve. With :math:`\sigma` the first
    sign and :math:`r = \sqrt{v_0^2/2 - \sigma A x_0}`: :math:`t_{sw} = (r - \sigma v_0)/A`,
    :math:`T_{min} = (2r - \sigma v_0)/A`.

    Args:
        omega0: Δω at the start [rad/s], any shape.
        theta_err0: Δθ − target at the start [rad], broadcastable.
        accel_limit: A = g·T_max [rad/s²] > 0, broadcastable (subtract |Δf| for a disturbance-proof bound).

    Returns:
        :class:`MinTimeSolution` ``(time_s, switch_time_s, first_sign)``, arrays of the broadcast shape.
    """
    v, x, a = np.broadcast_arrays(_floats("omega0", omega0), _floats("theta_err0", theta_err0),
                                  _positive("accel_limit", accel_limit))
    return _min_time(v, x, a)


class GapChoice(NamedTuple):
    """A chosen tooth gap: target ``target_rad = theta_aligned + k·pitch``; arrays of the broadcast shape."""

    k: np.ndarray
    """gap index (int64), in the frame of the given Δθ."""
    target_rad: np.ndarray
    """aligned Δθ of that gap [rad]."""
    time_s: np.ndarray
    """minimum time to reach it [s]."""


def _best_gap(v: np.ndarray, d: np.ndarray, th: np.ndarray, p: np.ndarray, a: np.ndarray) -> GapChoice:
    # Why two candidates suffice. Let q = d + v|v|/(2A) be where the state stops under full braking and
    # s = q − target. For v ≥ 0 the closed form above gives T = (v + 2√(A·s))/A for s ≥ 0 (target behind the stop
    # point: overshoot and return) and T = (−v + 2√(v² − A·s))/A for s ≤ 0 (target beyond it); both equal v/A at
    # s = 0, the first rises with s, the second with −s. So T is unimodal in the target position with its minimum at
    # q (v < 0 is the mirror image), and over the lattice of gaps the minimum is at one of the two gaps bracketing q:
    # the last gap before the stop point and the first one after it, both in the direction of motion unless the
    # state is slow. Rounding in floor() can shift the pair by one only when q is within rounding of a gap, and that
    # gap, the optimum, is in either pair.
    q = d + v * np.abs(v) / (2.0 * a)
    k_lo = np.floor((q - th) / p)
    t_lo = _min_time(v, d - (th + k_lo * p), a).time_s
    t_hi = _min_time(v, d - (th + (k_lo + 1) * p), a).time_s
    # A tie goes to the gap beyond the stop point: no reversal of Δω.
    hi = (t_hi < t_lo) | ((t_hi == t_lo) & (v >= 0))
    k = np.where(hi, k_lo + 1, k_lo)
    return GapChoice(k.astype(np.int64), th + k * p, np.where(hi, t_hi, t_lo))


def best_gap(omega0: ArrayLike, delta_theta0: ArrayLike, theta_aligned: ArrayLike, pitch: ArrayLike,
             accel_limit: ArrayLike) -> GapChoice:
    """The tooth gap reached first by the time-optimal transfer, and that time.

    Args:
        omega0: Δω [rad/s], any shape.
        delta_theta0: Δθ [rad] (any frame: wrapped or continuous), broadcastable.
        theta_aligned: aligned relative angle [rad], broadcastable.
        pitch: tooth pitch [rad] in (0, 2π], broadcastable.
        accel_limit: A [rad/s²] > 0, broadcastable.

    Returns:
        :class:`GapChoice` ``(k, target_rad, time_s)``; ``target_rad`` in the frame of ``delta_theta0``.
    """
    v, d, th, p, a = np.broadcast_arrays(
        _floats("omega0", omega0), _floats("delta_theta0", delta_theta0), _floats("theta_aligned", theta_aligned),
        _pitch(pitch), _positive("accel_limit", accel_limit))
    return _best_gap(v, d, th, p, a)


def earliest_arrival(omega0: ArrayLike, delta_theta0: ArrayLike, theta_aligned: ArrayLike, pitch: ArrayLike,
                     accel_limit: ArrayLike) -> np.ndarray:
    """Earliest time [s] from now at which any tooth gap can be reached with Δω = 0 (``best_gap(...).time_s``).

    Arguments as :func:`best_gap`; returns the broadcast shape.
    """
    return best_gap(omega0, delta_theta0, theta_aligned, pitch, accel_limit).time_s


# --------------------------------------------------------------------------------------------------------------
# fixed arrival time


class FixedTimeSolution(NamedTuple):
    """Least-peak transfer to the target in exactly the remaining time; arrays of the broadcast shape."""

    profile: BangBangProfile
    """the profile; ``profile.accel`` is the least peak A* [rad/s²]. When infeasible A* > accel_limit: do not apply
    it (the arrival must be moved to ``min_time_s`` or later)."""
    feasible: np.ndarray
    """A* ≤ accel_limit (to a relative 1e-9)."""
    min_time_s: np.ndarray
    """minimum time to this target [s]: the earliest feasible arrival."""


def _fixed_time(v: np.ndarray, x: np.ndarray, tau: np.ndarray, a: np.ndarray) -> FixedTimeSolution:
    # Two arcs ±A of durations t1 + t2 = τ: Δω gives σA(t1 − t2) = −v0, Δθ gives x0 + v0τ/2 + σAτ²/4 − v0²/(4σA) = 0,
    # i.e. τ²(σA)² + 2b(σA) − v0² = 0 with b = 2x0 + v0τ. The roots have opposite signs and |product| = v0²/τ²; only
    # the larger one has |v0|/A ≤ τ (arcs of nonnegative length): A* = (|b| + √(b² + v0²τ²))/τ², σ = −sign(b).
    b = 2.0 * x + v * tau
    sign = -_signed_sign(b, v)
    moving = (b != 0) | (v != 0)
    with np.errstate(divide="ignore", invalid="ignore"):
        peak = np.where(moving, (np.abs(b) + np.hypot(b, v * tau)) / (tau * tau), 0.0)
        peak = np.where(moving & (tau <= 0), np.inf, peak)
        lead = np.where(moving & (tau > 0), v / (sign * peak), 0.0)
    switch = np.clip(0.5 * (tau - lead), 0.0, tau)
    feasible = peak <= a * (1.0 + _FEASIBLE_RTOL)
    return FixedTimeSolution(BangBangProfile(sign, peak, switch, tau), feasible, _min_time(v, x, a).time_s)


def fixed_time_to_target(omega0: ArrayLike, theta_err0: ArrayLike, remaining_time: ArrayLike,
                         accel_limit: ArrayLike) -> FixedTimeSolution:
    r"""Reach the target exactly at ``remaining_time`` with the least peak acceleration (module docstring).

    Args:
        omega0: Δω [rad/s], any shape.
        theta_err0: Δθ − target [rad], broadcastable.
        remaining_time: τ [s] ≥ 0 until the arrival, broadcastable (τ = 0 is feasible only at the target).
        accel_limit: A [rad/s²] > 0, broadcastable.

    Returns:
        :class:`FixedTimeSolution` ``(profile, feasible, min_time_s)``.
    """
    v, x, tau, a = np.broadcast_arrays(
        _floats("omega0", omega0), _floats("theta_err0", theta_err0), _nonneg("remaining_time", remaining_time),
        _positive("accel_limit", accel_limit))
    return _fixed_time(v, x, tau, a)


class GapPlan(NamedTuple):
    """Fixed-arrival-time plan to the least-peak tooth gap; arrays of the broadcast shape."""

    k: np.ndarray
    """gap index (int64) of the least-peak gap, in the frame of the given Δθ."""
    target_rad: np.ndarray
    """aligned Δθ of that gap [rad]."""
    profile: BangBangProfile
    """least-peak profile to it (``profile.accel`` = A* [rad/s²]); apply only where ``feasible``."""
    feasible: np.ndarray
    """some gap can be reached at exactly the remaining time within the limit (false: stretch the arrival)."""
    earliest_time_s: np.ndarray
    """earliest time any gap can be reached [s] (:func:`earliest_arrival`): the least feasible remaining time."""


def _plan_fixed_time(v: np.ndarray, d: np.ndarray, th: np.ndarray, p: np.ndarray, tau: np.ndarray,
                     a: np.ndarray) -> GapPlan:
    # A* rises strictly with |b| = 2|d + vτ/2 − target|, so the least-peak gap is the one nearest to d + vτ/2 (where
    # a constant deceleration to Δω = 0 in τ would end); ties (exactly half a pitch) go to the upper gap.
    k = np.floor((d + 0.5 * v * tau - th) / p + 0.5)
    target = th + k * p
    sol = _fixed_time(v, d - target, tau, a)
    return GapPlan(k.astype(np.int64), target, sol.profile, sol.feasible, _best_gap(v, d, th, p, a).time_s)


def plan_fixed_time(omega0: ArrayLike, delta_theta0: ArrayLike, theta_aligned: ArrayLike, pitch: ArrayLike,
                    remaining_time: ArrayLike, accel_limit: ArrayLike) -> GapPlan:
    """Choose the tooth gap reachable at exactly ``remaining_time`` with the least peak acceleration, and its plan.

    Any gap is feasible iff the least-peak one is, iff ``remaining_time ≥ earliest_time_s``; otherwise the plan is
    flagged infeasible, never clipped.

    Args:
        omega0: Δω [rad/s], any shape.
        delta_theta0: Δθ [rad] (any frame), broadcastable.
        theta_aligned: aligned relative angle [rad], broadcastable.
        pitch: tooth pitch [rad] in (0, 2π], broadcastable.
        remaining_time: τ [s] ≥ 0, broadcastable.
        accel_limit: A [rad/s²] > 0, broadcastable.

    Returns:
        :class:`GapPlan` ``(k, target_rad, profile, feasible, earliest_time_s)``.
    """
    v, d, th, p, tau, a = np.broadcast_arrays(
        _floats("omega0", omega0), _floats("delta_theta0", delta_theta0), _floats("theta_aligned", theta_aligned),
        _pitch(pitch), _nonneg("remaining_time", remaining_time), _positive("accel_limit", accel_limit))
    return _plan_fixed_time(v, d, th, p, tau, a)


# --------------------------------------------------------------------------------------------------------------
# online controller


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


def _lag_decay(elapsed: np.ndarray, tau: float) -> np.ndarray:
    """exp(−elapsed/τ), 0 for τ = 0."""
    if tau == 0.0:
        return np.zeros_like(elapsed)
    with np.errstate(over="ignore"):  # a tiny τ: the ratio overflows to inf and the decay is exactly 0
        return np.exp(-np.maximum(elapsed, 0.0) / tau)


class AlignmentController:
    r"""Online dual-target controller of the drive motor torque, for a batch of ``nsim`` simulations.

    Every tick it re-plans from the measured state (the feedback that rejects disturbances and model error):

    1. **Lag-free coordinates.** With the delivered torque :math:`T_a` lagging the demand :math:`T_d`,
       :math:`\dot T_a = (T_d - T_a)/\tau_T`, the state one lag ahead
       :math:`y = \Delta\theta + \tau_T\Delta\omega - \text{target}` and
       :math:`z = \Delta\omega - g\tau_T T_a + \tau_T\Delta f` obey exactly :math:`\dot y = z`,
       :math:`\dot z = -g T_d + \Delta f` (constant Δf): a double integrator in the *demand*, without lag.
       :math:`T_a` is not measured: an internal model of the lag, driven by the controller's own demands, supplies
       it (``initial_torque_n_m`` of :meth:`plan` when the motor was torqued before). (y, z) = (0, 0) with
       :math:`T_a` at its equilibrium :math:`\Delta f/g` is (Δω, Δθ) = (0, target); the plan therefore ends
       ``lag_settle_time_constants``·τ_T before the arrival and the regulator lets :math:`T_a` settle meanwhile
       (4 time constants leave e^-4 = 1.8 % of the last arc's τ_T·A in Δω: ≤ 0.1 rad/s at A = 2.6e3 rad/s²).
    2. **Disturbance.** The planned acceleration u is bounded by g·T_max − |Δf| and the demand is
       :math:`T_d = (\Delta f - u)/g`, so the known Δf is cancelled and :math:`|T_d| \le T_{max}` always holds.
    3. **Plan.** Least-peak fixed-time profile (:func:`fixed_time_to_target`) to the locked gap, applied as its mean
       over the coming tick (zero-order hold that gives the planned z exactly at the next tick). In the last tick
       before the plan's end every plan that ends within the tick has the same mean, −z/dt. If no profile meets the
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
        torque_time_constant_s: τ_T of the delivered torque's first-order lag [s] ≥ 0.
        pitch_rad: tooth pitch 2π/N [rad] in (0, 2π].
        theta_aligned_rad: aligned Δθ [rad] (module docstring).
        dt: control period [s] > 0; the demand is held for dt.
        nsim: number of simulations ≥ 1.
        hold_bandwidth_rad_per_s: ω_b of the hold regulator [rad/s], in (0, 0.2/dt] (≥ 30 ticks per natural period).
            The default 80 rad/s is 0.4 of that bound at 1 kHz (200 rad/s) and a sixth of the lag corner 1/τ_T =
            500 rad/s at 2 ms, which the lag-free coordinates compensate only as well as τ_T is known.
        lag_settle_time_constants: the plan ends this many τ_T before the arrival, ≥ 0.
    """

    def __init__(self, accel_gain: float, torque_limit_n_m: float, torque_time_constant_s: float, pitch_rad: float,
                 theta_aligned_rad: float, dt: float, nsim: int, *, hold_bandwidth_rad_per_s: float = 80.0,
                 lag_settle_time_constants: float = 4.0) -> None:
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
        self.settle_time_s = self.lag_settle_time_constants * self.torque_time_constant_s
        n = self.nsim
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
    def accel_limit_rad_per_s2(self) -> float:
        """U = g·T_max [rad/s²]."""
        return self.accel_gain * self.torque_limit_n_m

    def _sim_array(self, name: str, value: ArrayLike) -> np.ndarray:
        a = _floats(name, value)
        if a.ndim > 1 or (a.ndim == 1 and a.shape[0] not in (1, self.nsim)):
            raise ParameterError(f"{name} has shape {a.shape}; expected () or ({self.nsim},) (nsim)")
        return np.broadcast_to(a, (self.nsim,)).astype(float)

    def _mask(self, sims: ArrayLike | None) -> np.ndarray:
        if sims is None:
            return np.ones(self.nsim, dtype=bool)
        m = np.asarray(sims)
        if m.dtype != bool or m.shape != (self.nsim,):
            raise ParameterError(f"sims has dtype {m.dtype} and shape {m.shape}; expected bool ({self.nsim},)")
        return m

    def _torque_at(self, t: np.ndarray) -> np.ndarray:
        """Delivered torque of the lag model at times t [s], (nsim,)."""
        e = _lag_decay(t - self._t_model, self.torque_time_constant_s)
        return self._demand + (self._torque - self._demand) * e

    def _effective_limit(self, disturbance: np.ndarray) -> np.ndarray:
        # u = −g·T_d + Δf with |T_d| ≤ T_max: |u| ≤ U − |Δf| is reachable in both directions. A disturbance the motor
        # cannot overcome leaves a token bound (every plan then reports infeasible and the demand saturates).
        return np.maximum(self.accel_limit_rad_per_s2 - np.abs(disturbance), 1e-9 * self.accel_limit_rad_per_s2)

    def _lag_free(self, omega: np.ndarray, theta: np.ndarray, torque: np.ndarray,
                  disturbance: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        tau = self.torque_time_constant_s
        return theta + tau * omega, omega - self.accel_gain * tau * torque + tau * disturbance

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
                         disturbance_accel: ArrayLike) -> np.ndarray:
        """Earliest arrival time [s] (absolute, (nsim,)) the controller can meet from this state.

        Time-optimal time to the best gap in lag-free coordinates with the disturbance-reduced limit, plus the
        settle time of the lag. Arguments as :meth:`command`.
        """
        t_now = self._sim_array("t_now", t_now)
        omega = self._sim_array("omega", omega)
        theta = self._sim_array("delta_theta", delta_theta)
        df = self._sim_array("disturbance_accel", disturbance_accel)
        y, z = self._lag_free(omega, theta, self._torque_at(t_now), df)
        p = np.full(self.nsim, self.pitch_rad)
        best = _best_gap(z, y, np.full(self.nsim, self.theta_aligned_rad), p, self._effective_limit(df))
        return t_now + best.time_s + self.settle_time_s

    def command(self, t_now: ArrayLike, omega: ArrayLike, delta_theta: ArrayLike,
                disturbance_accel: ArrayLike) -> np.ndarray:
        """Drive-motor torque demand for the tick starting at ``t_now``, held for dt.

        Args:
            t_now: current time [s], () or (nsim,); must not decrease between calls.
            omega: measured Δω = ω_slv − ω_gr [rad/s], () or (nsim,).
            delta_theta: measured Δθ = θ_slv − θ_gr [rad], wrapped or continuous, () or (nsim,).
            disturbance_accel: estimate of Δf [rad/s²], () or (nsim,); e.g. −T_load/J_out (the road load
                decelerates the output shaft and with it the sleeve).

        Returns:
            torque demand T_d [N·m], (nsim,), within ±T_max (positive T_d decelerates Δω, Eq. 20); 0 where IDLE.
        """
        if not np.any(self._planned):
            raise NsamtError("AlignmentController.command() before plan(): no simulation has an arrival time")
        t_now = self._sim_array("t_now", t_now)
        omega = self._sim_array("omega", omega)
        raw = self._sim_array("delta_theta", delta_theta)
        df = self._sim_array("disturbance_accel", disturbance_accel)
        back = ~self._fresh & (t_now < self._t_meas)
        if np.any(back):
            i = int(np.flatnonzero(back)[0])
            raise ParameterError(f"t_now = {float(t_now[i])!r} (sim {i}) is out of range; valid range "
                                 f"[{float(self._t_meas[i])!r}, inf): time must not decrease")
        n, h, g = self.nsim, self.dt, self.accel_gain
        p = np.full(n, self.pitch_rad)
        th = np.full(n, self.theta_aligned_rad)

        increment = 0.5 * (omega + self._omega) * (t_now - self._t_meas)
        unwrapped = self._theta + increment + wrap_angle(raw - self._raw - increment, p)
        theta = np.where(self._fresh, raw, unwrapped)
        torque = self._torque_at(t_now)
        limit = self._effective_limit(df)
        y_abs, z = self._lag_free(omega, theta, torque, df)

        active = self._planned
        remaining = np.where(active, self._t_arrival - t_now, np.nan)
        tau_plan = np.where(active, self._t_arrival - self.settle_time_s - t_now, 0.0)
        pre = active & (tau_plan > h)
        term = active & (tau_plan > 0) & ~pre
        post = active & ~pre & ~term

        best = _best_gap(z, y_abs, th, p, limit)
        tau_fixed = np.where(pre, tau_plan, h)  # a dummy horizon where no fixed-time plan is applied
        least = _plan_fixed_time(z, y_abs, th, p, tau_fixed, limit)
        lock_now = active & ~self._locked
        k_new = np.where(pre & least.feasible, least.k, best.k)
        # Of the two gaps either side of where a constant deceleration would end, the least-peak one may start with
        # a short arc that speeds the rings apart (a torque reversal at the start of the synchronisation); the
        # other one, when it is also feasible, brakes from the first tick: prefer it.
        k_other = np.where(least.k * p + th > y_abs + 0.5 * z * tau_fixed, least.k - 1, least.k + 1)
        other = _fixed_time(z, y_abs - (th + k_other * p), tau_fixed, limit)
        least_sol = _fixed_time(z, y_abs - (th + least.k * p), tau_fixed, limit)
        # Only while synchronising (the rings move apart by more than a pitch over the horizon): near rest every
        # gap but the nearest lies beyond a tooth, which must not be crossed once the teeth overlap.
        reverses = (least_sol.profile.first_sign * z > 0) & (least_sol.profile.switch_time_s > 0) & (
            np.abs(z) * tau_fixed > p)
        brakes = (other.profile.first_sign * z <= 0) & other.feasible
        k_new = np.where(pre & least.feasible & reverses & brakes, k_other, k_new)
        k = np.where(lock_now, k_new, self._k)
        fixed = _fixed_time(z, y_abs - (th + k * p), tau_fixed, limit)
        relock = pre & self._locked & ~fixed.feasible & least.feasible
        k = np.where(relock, least.k, k)
        fixed = FixedTimeSolution(
            BangBangProfile(*(np.where(relock, a, b) for a, b in zip(least.profile, fixed.profile, strict=True))),
            fixed.feasible | relock, fixed.min_time_s)
        target = th + k * p
        y = y_abs - target

        optimal = _min_time(z, y, limit).profile(limit)
        u_fixed = _mean_accel(fixed.profile, h)
        u_term = -z / h
        w = self.hold_bandwidth_rad_per_s
        u_hold = -w * w * y - 2.0 * w * z
        u = np.where(pre, u_fixed, np.where(term, u_term, u_hold))
        within = np.where(pre, fixed.feasible, np.abs(u) <= limit)
        u = np.where(within, u, _mean_accel(optimal, h))
        # Less than one tick late counts as on schedule: the zero-order hold resolves no finer, and the settle time
        # absorbs it.
        on_time = np.where(pre, fixed.feasible | (fixed.min_time_s <= tau_plan + h), within)
        demand = np.clip((df - u) / g, -self.torque_limit_n_m, self.torque_limit_n_m)
        demand = np.where(active, demand, 0.0)

        mode = np.where(~on_time, AlignmentMode.LATE,
                        np.where(post, AlignmentMode.HOLD, AlignmentMode.FIXED_TIME)).astype(np.int8)
        mode = np.where(active, mode, AlignmentMode.IDLE).astype(np.int8)
        peak = np.where(~within, limit, np.where(pre, fixed.profile.accel, np.abs(u)))

        # One-step prediction through the exact lag and zero-order hold: the integrals of the delivered torque.
        tau = self.torque_time_constant_s
        e = _lag_decay(np.full(n, h), tau)
        gap = torque - demand
        i1 = demand * h + gap * tau * (1.0 - e)
        i2 = demand * h * h / 2.0 + gap * tau * (h - tau * (1.0 - e))
        omega_next = omega + df * h - g * i1
        theta_next = theta + omega * h + 0.5 * df * h * h - g * i2

        self.status = AlignmentStatus(
            mode=mode, remaining_time_s=remaining, gap_index=k, target_delta_theta_rad=target,
            peak_accel_rad_per_s2=np.where(active, peak, 0.0), feasible=active & on_time,
            earliest_arrival_s=t_now + best.time_s + self.settle_time_s, predicted_omega_rad_per_s=omega_next,
            predicted_delta_theta_rad=theta_next, torque_estimate_n_m=torque, torque_demand_n_m=demand)

        self._k = np.where(active, k, self._k)
        self._locked |= active
        self._fresh[:] = False
        self._t_meas, self._raw, self._omega, self._theta = t_now, raw, omega, theta
        self._t_model, self._torque, self._demand = t_now, torque, demand
        return demand
