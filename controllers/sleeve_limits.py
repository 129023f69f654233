r"""Kinematic limits of the sleeve that the shift actuator can track.

Limits (:func:`actuator_limits`): a trajectory is trackable at ±V when the nominal inverse model
:math:`u = (\dddot\theta - a\dot\theta - b\ddot\theta)/c` stays inside the voltage range. For any point of the box
:math:`|\dot x| \le v_{max},\ |\ddot x| \le a_{max},\ |\dddot x| \le j_{max}` the triangle inequality bounds it by
its worst corner, :math:`|u| \le (|a| v_{max} + |b| a_{max} + j_{max}) / (c L)`. The limits spend a fraction h
(``headroom``) of V on that bound, so every trajectory within them needs at most h·V on the nominal plant, and the
rest is left for feedback: rejecting the load (the default disturbance, 40 N peak with a 1.5 kN/s rate, needs
≈ 1.05 V through d = -L(R_a F_L + L_a F_L')/(L_a J_eq)), hub friction and model error. The bound is a guarantee,
not a typical demand: the three maxima never occur at the same instant of a jerk-limited profile.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from nsamt_mj.controllers.nominal import NominalModel
from nsamt_mj.controllers.trajectory import peak_nominal_voltage, plan_move
from nsamt_mj.errors import InfeasibleRequestError, ParameterError


@dataclass(frozen=True)
class SleeveLimits:
    """Symmetric kinematic limits of the sleeve."""

    max_velocity_m_per_s: float
    max_acceleration_m_per_s2: float
    max_jerk_m_per_s3: float

    def __post_init__(self) -> None:
        for name in ("max_velocity_m_per_s", "max_acceleration_m_per_s2", "max_jerk_m_per_s3"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
                raise ParameterError(f"SleeveLimits.{name} = {value!r} is invalid; valid range (0, inf)")


def actuator_limits(model: NominalModel, finger_length_m: float, voltage_limit_v: float, *, headroom: float = 0.75,
                    budget_shares: tuple[float, float, float] = (1 / 3, 1 / 3, 1 / 3)) -> SleeveLimits:
    r"""Sleeve limits whose worst corner needs at most ``headroom``·V on the nominal model.

    The voltage budget h·V·c·L [m/s³] is split between the three terms of the bound:
    :math:`v_{max} = s_v h V c L/|a|`, :math:`a_{max} = s_a h V c L/|b|`, :math:`j_{max} = s_j h V c L`.

    Args:
        model: nominal actuator model.
        finger_length_m: L [m].
        voltage_limit_v: V [V].
        headroom: h in (0, 1]; 0.75 leaves 3 V of 12 V for feedback, ≈ 2.9 times what the default load
            disturbance needs.
        budget_shares: (s_v, s_a, s_j), positive, summing to 1. Equal shares come within 2 % of the shortest
            rest-to-rest time of 4-6 mm strokes (the engagement stroke), found by optimising the shares for the
            Table 1 actuator with ruckig; short strokes would favour jerk, long ones velocity.
    """
    for name, value in (("finger_length_m", finger_length_m), ("voltage_limit_v", voltage_limit_v)):
        if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
            raise ParameterError(f"{name} = {value!r} is invalid; valid range (0, inf)")
    if not (isinstance(headroom, int | float) and 0 < headroom <= 1):
        raise ParameterError(f"headroom = {headroom!r} is out of range; valid range (0, 1]")
    shares = np.asarray(budget_shares, dtype=float)
    if shares.shape != (3,) or not np.all(shares > 0) or abs(shares.sum() - 1) > 1e-9:
        raise ParameterError(f"budget_shares = {budget_shares!r} is invalid; valid: three positive numbers "
                             f"summing to 1")
    budget = headroom * voltage_limit_v * model.c_rad_per_v_s3 * finger_length_m
    return SleeveLimits(max_velocity_m_per_s=float(shares[0] * budget / abs(model.a_per_s2)),
                        max_acceleration_m_per_s2=float(shares[1] * budget / abs(model.b_per_s)),
                        max_jerk_m_per_s3=float(shares[2] * budget))


def trackable_limits(model: NominalModel, finger_length_m: float, voltage_limit_v: float, *,
                     strokes_m: tuple[float, ...], headroom: float = 0.85,
                     budget_shares: tuple[float, float, float] = (0.5, 0.3, 0.2)) -> SleeveLimits:
    """The fastest scaling of :func:`actuator_limits`' shape whose rest-to-rest moves need at most headroom·V.

    :func:`actuator_limits` guarantees the bound at the box's worst corner, which a jerk-limited profile never
    visits (its speed peaks when its acceleration is zero): for the slow Table 1 actuator that costs a third of the
    shift time. Here the limits keep the corner bound's proportions and are scaled up, by bisection, until the
    exact peak voltage (:func:`peak_nominal_voltage`) of the time-optimal moves over ``strokes_m`` — the planned
    moves of a shift — reaches headroom·V. Moves through a point at a given speed combine such profiles.
    """
    if not (isinstance(headroom, int | float) and 0 < headroom <= 1):
        raise ParameterError(f"headroom = {headroom!r} is out of range; valid range (0, 1]")
    if not strokes_m or any(not (s > 0 and math.isfinite(s)) for s in strokes_m):
        raise ParameterError(f"strokes_m = {strokes_m!r} is invalid; valid: positive finite lengths [m]")
    base = actuator_limits(model, finger_length_m, voltage_limit_v, headroom=1.0, budget_shares=budget_shares)
    strokes = np.asarray(strokes_m, float)

    def limits(scale: float) -> SleeveLimits:
        return SleeveLimits(base.max_velocity_m_per_s * scale, base.max_acceleration_m_per_s2 * scale,
                            base.max_jerk_m_per_s3 * scale)

    def ok(scale: float) -> bool:
        moves = plan_move(np.zeros_like(strokes), strokes, limits=limits(scale))
        return bool(np.all(peak_nominal_voltage(moves, model, finger_length_m) <= headroom * voltage_limit_v))

    lo, hi = 0.0, 1.0
    while ok(hi):  # the corner bound at headroom 1 is safe for scale ≤ 1/headroom·...; grow until it fails
        lo, hi = hi, 2 * hi
        if hi > 1e3:
            break
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ok(mid) else (lo, mid)
    if lo == 0.0:
        raise InfeasibleRequestError(f"no positive limits keep the strokes {strokes_m} within "
                                     f"{headroom * voltage_limit_v:g} V")
    return limits(lo)
