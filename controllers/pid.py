r"""PID baseline on the shift-shaft angle, the comparison of Sec. 4 (Fig. 12).

Control law (parallel form, derivative on the measurement so that a reference step gives no derivative kick):

.. math:: v = K_p (r - y) + I + D,\quad T_f \dot D = -D - K_d \dot y,\quad u = \mathrm{sat}_{\pm V}(v),

with anti-windup by **conditional integration** (clamping; Åström & Hägglund, *Advanced PID Control*, 2006, §3.5):
the integrator stops while the output is saturated and the error would drive it further into saturation, and runs
again as soon as the error turns. Back-calculation was not chosen: it pulls the integrator towards :math:`V - K_p e`,
which for a large error (a sleeve blocked on a tooth tip while its reference moves on) is far on the *other* side
and makes the output swing to the opposite bound once the error shrinks.

Discretisation for the control period dt (their §3.6): the integrator by forward Euler, updated after the output
is computed (so :math:`u_k` needs no iteration with the saturation), the derivative filter by backward Euler,
:math:`D_k = \frac{T_f}{T_f + dt} D_{k-1} - \frac{K_d}{T_f + dt}(y_k - y_{k-1})`, which is stable for every
:math:`T_f \ge 0` and dt.

Tuning (:func:`tune_pid`): loop shaping at a specified gain crossover :math:`\omega_c` and phase margin
:math:`\varphi_m` on the nominal model. Why not pole placement: the closed loop of the third-order plant and an ideal
PID has the characteristic polynomial
:math:`s^4 - b s^3 + (c K_d - a) s^2 + c K_p s + c K_i`; its :math:`s^3` coefficient does not depend on any gain, so
the four poles always sum to b ≈ -28 s⁻¹, at most three can be placed, and no tuning makes every mode decay faster
than :math:`e^{bt/4} = e^{-7t}` (with the derivative filter the fifth pole does not lift that bound). The PID
can only trade speed against damping around that constraint, which is exactly what a crossover and phase-margin
specification does, and it states the robustness directly.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize_scalar

from nsamt_mj.checks import batch_array
from nsamt_mj.controllers.nominal import NominalModel, check_dt
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import ControlParams


def _check(name: str, value: float, *, positive: bool) -> float:
    ok = isinstance(value, int | float) and math.isfinite(value) and (value > 0 if positive else value >= 0)
    if not ok:
        raise ParameterError(f"{name} = {value!r} is invalid; valid range {'(0' if positive else '[0'}, inf)")
    return float(value)


@dataclass(frozen=True)
class PIDGains:
    """Gains of the PID on the shaft angle."""

    kp_v_per_rad: float
    """K_p [V/rad]."""
    ki_v_per_rad_s: float
    """K_i [V/(rad·s)]; 0 disables the integrator."""
    kd_v_s_per_rad: float
    """K_d [V·s/rad]; 0 disables the derivative."""
    derivative_filter_s: float
    """T_f, time constant of the first-order derivative filter [s]."""

    def __post_init__(self) -> None:
        for name in ("kp_v_per_rad", "ki_v_per_rad_s", "kd_v_s_per_rad"):
            _check(f"PIDGains.{name}", getattr(self, name), positive=False)
        _check("PIDGains.derivative_filter_s", self.derivative_filter_s, positive=True)

    @classmethod
    def from_control_params(cls, control: ControlParams) -> PIDGains:
        """The gains of a ControlParams group."""
        return cls(kp_v_per_rad=control.pid_kp_v_per_rad, ki_v_per_rad_s=control.pid_ki_v_per_rad_s,
                   kd_v_s_per_rad=control.pid_kd_v_s_per_rad, derivative_filter_s=control.pid_derivative_filter_s)


def _plant_phase(model: NominalModel, w: float, dt: float) -> float:
    """Unwrapped phase [rad] of c/(s(s² - b s - a)) at s = jw, with the zero-order hold's delay dt/2."""
    return -math.pi / 2 - math.atan2(-model.b_per_s * w, -model.a_per_s2 - w**2) - w * dt / 2


def _pid_shape(x: float, ti_over_td: float, n: float) -> complex:
    """C(jw)/K_p as a function of x = T_d·w: 1 + 1/(j·α·x) + j·x/(1 + j·x/N)."""
    return 1 + 1 / (1j * ti_over_td * x) + 1j * x / (1 + 1j * x / n)


def tune_pid(model: NominalModel, *, crossover_rad_per_s: float = 15.0,
             phase_margin_rad: float = math.radians(45.0), dt: float = 1e-3, ti_over_td: float = 4.0,
             derivative_filter_ratio: float = 10.0) -> PIDGains:
    r"""PID gains giving the loop gain crossover ω_c and phase margin φ_m on the nominal model.

    The PID :math:`K_p(1 + 1/(T_i s) + T_d s/(1 + s T_d/N))` has :math:`T_i = \alpha T_d` (α = 4: a double real
    zero at :math:`1/(2T_d)`, the classical ratio) and :math:`T_f = T_d/N`. The loop phase at ω_c, including the
    hold's delay dt/2, fixes :math:`T_d` (the root on the rising branch of the PID's phase, i.e. the smallest
    derivative action that gives the margin); :math:`|L(j\omega_c)| = 1` then fixes :math:`K_p`.

    Defaults, for Table 1: φ_m = 45° is the usual speed/robustness compromise (sensitivity peak Ms ≈ 1.8); with
    α = 4 and N = 10 that margin cannot be had above ω_c ≈ 19 rad/s, where the plant's phase (-90° from the shaft
    integrator, up to -180° more from the electrical/mechanical pole pair near 16.6 rad/s) outruns the PID's lead;
    ω_c = 15 rad/s keeps a margin to that limit. A numerical search over all three gains for the smallest RMS
    error on a 0.3 rad stroke in 0.3 s under the default disturbance, with Ms ≤ 2, found only ≈ 20 % less error than
    this design: the plant, not the tuning, limits the PID.

    Args:
        model: nominal model.
        crossover_rad_per_s: ω_c [rad/s].
        phase_margin_rad: φ_m [rad], in (0, π/2).
        dt: control period in [s] (its hold delay is part of the loop).
        ti_over_td: α = T_i/T_d > 0.
        derivative_filter_ratio: N = T_d/T_f > 0.

    Raises:
        ParameterError: if the margin is not attainable at that crossover (the message gives the largest one).
    """
    wc = _check("crossover_rad_per_s", crossover_rad_per_s, positive=True)
    pm = _check("phase_margin_rad", phase_margin_rad, positive=True)
    if pm >= math.pi / 2:
        raise ParameterError(f"phase_margin_rad = {pm!r} is out of range; valid range (0, {math.pi / 2:.6g})")
    dt = check_dt(dt)
    alpha = _check("ti_over_td", ti_over_td, positive=True)
    n = _check("derivative_filter_ratio", derivative_filter_ratio, positive=True)
    plant_phase = _plant_phase(model, wc, dt)
    need = -math.pi + pm - plant_phase  # phase the PID must add at ω_c

    def pid_phase(log_x: float) -> float:
        return float(np.angle(_pid_shape(math.exp(log_x), alpha, n)))

    # The PID's phase rises from -90° (integral action) to a peak, then falls to 0 (filtered derivative).
    peak = minimize_scalar(lambda lx: -pid_phase(lx), bounds=(-12.0, 12.0), method="bounded",
                           options={"xatol": 1e-10})
    if pid_phase(peak.x) < need:
        best = pid_phase(peak.x) + math.pi + plant_phase
        raise ParameterError(
            f"phase_margin_rad = {pm!r} ({math.degrees(pm):.1f}°) is not attainable at crossover_rad_per_s = {wc!r} "
            f"with ti_over_td = {alpha!r}, derivative_filter_ratio = {n!r}; valid range (0, {max(best, 0.0):.4g}) "
            f"rad at this crossover (a lower crossover allows more margin)")
    # The plant's phase is below -90°, so the need exceeds -90° + φ_m > pid_phase(-12): the root is bracketed.
    x = math.exp(brentq(lambda lx: pid_phase(lx) - need, -12.0, peak.x, xtol=1e-14))
    td = x / wc
    s = 1j * wc
    plant = model.c_rad_per_v_s3 / (s * (s**2 - model.b_per_s * s - model.a_per_s2))
    kp = 1.0 / abs(plant * _pid_shape(x, alpha, n))
    return PIDGains(kp_v_per_rad=kp, ki_v_per_rad_s=kp / (alpha * td), kd_v_s_per_rad=kp * td,
                    derivative_filter_s=td / n)


class PIDController:
    """Batch PID with conditional-integration anti-windup; state (nsim,) per simulation."""

    def __init__(self, gains: PIDGains, dt: float, nsim: int, *, voltage_limit_v: float) -> None:
        """gains; dt: control period in [s]; nsim: batch size; voltage_limit_v: V, output within ±V [V]."""
        dt = check_dt(dt)
        if isinstance(nsim, bool) or not isinstance(nsim, int) or nsim < 1:
            raise ParameterError(f"nsim = {nsim!r} is invalid; valid: an int in [1, inf)")
        self.gains = gains
        self.dt = dt
        self.nsim = nsim
        self.voltage_limit_v = _check("voltage_limit_v", voltage_limit_v, positive=True)
        self._integral = np.zeros(nsim)
        self._derivative = np.zeros(nsim)
        self._y_prev = np.zeros(nsim)

    @property
    def integral_v(self) -> np.ndarray:
        """(nsim,) integrator state I [V]."""
        return self._integral.copy()

    def reset(self, y0: np.ndarray) -> None:
        """Zero integrator and derivative; y0 (nsim,) [rad] is the previous measurement (no kick on the first
        tick)."""
        self._y_prev = batch_array("y0", y0, (self.nsim,)).copy()
        self._integral = np.zeros(self.nsim)
        self._derivative = np.zeros(self.nsim)

    def update(self, reference: np.ndarray, y: np.ndarray) -> np.ndarray:
        """One tick: reference (nsim,) and measured shaft angle y (nsim,) [rad] -> voltage u (nsim,) within ±V."""
        r = batch_array("reference", reference, (self.nsim,))
        y = batch_array("y", y, (self.nsim,))
        g, dt = self.gains, self.dt
        err = r - y
        tf = g.derivative_filter_s
        self._derivative = (tf * self._derivative - g.kd_v_s_per_rad * (y - self._y_prev)) / (tf + dt)
        self._y_prev = y
        v = g.kp_v_per_rad * err + self._integral + self._derivative
        u = np.clip(v, -self.voltage_limit_v, self.voltage_limit_v)
        # K_i ≥ 0, so an error of the sign of v pushes v further out: hold the integrator then.
        winding_up = (u != v) & (np.sign(err) == np.sign(v))
        self._integral = np.where(winding_up, self._integral, self._integral + dt * g.ki_v_per_rad_s * err)
        return u

