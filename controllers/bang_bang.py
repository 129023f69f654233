r"""The bang-bang mathematics of the alignment (Sec. 3.1, Eq. 18-22): wrapping, profiles, the time-optimal and
the fixed-time transfer of the double integrator to a tooth gap; pure functions of arrays.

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

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import ArrayLike

from nsamt_mj.errors import ParameterError

_FEASIBLE_RTOL = 1e-9  # relative slack on the acceleration limit: A*(T_min(U)) = U only to rounding


# --------------------------------------------------------------------------------------------------------------
# argument checks


def _floats(name: str, value: ArrayLike) -> np.ndarray:
    a = np.asarray(value, dtype=float)
    if not np.isfinite(a).all():  # (the method: np.all's wrappers cost more than the test)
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
    sign, r, time = _min_time_parts(v, x, a, v * np.abs(v) / (2.0 * a))
    switch = np.clip((r - sign * v) / a, 0.0, time)
    return MinTimeSolution(time, switch, sign)


def _min_time_parts(v: np.ndarray, x: np.ndarray, a: np.ndarray, stop: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`_min_time`'s first sign, switch speed r and minimum time, from ``stop`` = v·|v|/(2a) (broadcasting:
    x may hold several targets for one state)."""
    # s: where the state would stop under full braking, relative to the target. s > 0 (beyond the target) needs
    # u = −A first, s < 0 needs +A first; on the switching curve (s = 0) a single arc against v remains.
    s = x + stop
    sign = -_signed_sign(s, v)
    # Speed at the switch: v_sw² = v²/2 − sign·A·x (energy balance of the two arcs), never negative for this sign.
    r = np.sqrt(np.maximum(0.5 * v * v - sign * a * x, 0.0))
    return sign, r, np.maximum((2.0 * r - sign * v) / a, 0.0)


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
    stop = v * np.abs(v) / (2.0 * a)
    q = d + stop
    k = np.empty((2, *np.shape(q)))  # the two gaps, their minimum times in one pass
    k[0] = np.floor((q - th) / p)
    k[1] = k[0] + 1
    target = th + k * p
    t_lo, t_hi = _min_time_parts(v, d - target, a, stop)[2]
    # A tie goes to the gap beyond the stop point: no reversal of Δω.
    hi = (t_hi < t_lo) | ((t_hi == t_lo) & (v >= 0))
    return GapChoice(np.where(hi, k[1], k[0]).astype(np.int64), np.where(hi, target[1], target[0]),
                     np.where(hi, t_hi, t_lo))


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
    profile, feasible = _least_peak(v, x, tau, a)
    return FixedTimeSolution(profile, feasible, _min_time_parts(v, x, a, v * np.abs(v) / (2.0 * a))[2])


def _least_peak(v: np.ndarray, x: np.ndarray, tau: np.ndarray, a: np.ndarray) -> tuple[BangBangProfile, np.ndarray]:
    """:func:`_fixed_time`'s profile and feasibility, without the minimum time."""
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
    return BangBangProfile(sign, peak, switch, tau), peak <= a * (1.0 + _FEASIBLE_RTOL)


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


def _least_peak_gap(v: np.ndarray, d: np.ndarray, th: np.ndarray, p: np.ndarray, tau: np.ndarray) -> np.ndarray:
    """The index (float) of the gap reached at τ with the least peak (:func:`plan_fixed_time`)."""
    # A* rises strictly with |b| = 2|d + vτ/2 − target|, so the least-peak gap is the one nearest to d + vτ/2 (where
    # a constant deceleration to Δω = 0 in τ would end); ties (exactly half a pitch) go to the upper gap.
    return np.floor((d + 0.5 * v * tau - th) / p + 0.5)


def _plan_fixed_time(v: np.ndarray, d: np.ndarray, th: np.ndarray, p: np.ndarray, tau: np.ndarray,
                     a: np.ndarray) -> GapPlan:
    k = _least_peak_gap(v, d, th, p, tau)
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


