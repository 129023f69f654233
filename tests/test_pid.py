"""PID baseline: tuning meets its specification, output within saturation, anti-windup, zero steady-state error."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from nominal_plant import NominalPlant

from nsamt_mj.controllers.nominal import NominalModel
from nsamt_mj.controllers.pid import PIDController, PIDGains, tune_pid
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import ControlParams, ShiftActuatorParams

MODEL = NominalModel.from_params(ShiftActuatorParams(), 0.5)
DT = 1e-3


def _pid(gains: PIDGains, w: np.ndarray) -> np.ndarray:
    """Frequency response of the continuous PID with filtered derivative."""
    s = 1j * w
    return (gains.kp_v_per_rad + gains.ki_v_per_rad_s / s
            + gains.kd_v_s_per_rad * s / (gains.derivative_filter_s * s + 1))


def _loop(gains: PIDGains, w: np.ndarray) -> np.ndarray:
    """Loop gain L(jw) of the continuous PID on the nominal plant with the hold's delay dt/2."""
    s = 1j * w
    plant = MODEL.c_rad_per_v_s3 / (s * (s**2 - MODEL.b_per_s * s - MODEL.a_per_s2)) * np.exp(-s * DT / 2)
    return plant * _pid(gains, w)


@pytest.mark.parametrize(("wc", "pm_deg"), [(15.0, 45.0), (10.0, 60.0), (18.0, 40.0)])
def test_tuning_meets_crossover_and_phase_margin(wc: float, pm_deg: float) -> None:
    gains = tune_pid(MODEL, crossover_rad_per_s=wc, phase_margin_rad=math.radians(pm_deg), dt=DT)
    loop = _loop(gains, np.array([wc]))[0]
    assert abs(loop) == pytest.approx(1.0, rel=1e-9)
    # Unwrapped loop phase: the plant's (integrator, pole pair, delay; below -180° here) plus the PID's (±90°).
    plant_phase = -math.pi / 2 - math.atan2(-MODEL.b_per_s * wc, -MODEL.a_per_s2 - wc**2) - wc * DT / 2
    pid_phase = float(np.angle(_pid(gains, np.array([wc]))[0]))
    assert math.degrees(math.pi + plant_phase + pid_phase) == pytest.approx(pm_deg, abs=1e-6)
    assert gains.ki_v_per_rad_s * 4 * gains.kd_v_s_per_rad == pytest.approx(gains.kp_v_per_rad**2, rel=1e-9)
    # Closed loop (continuous, no delay) stable: s(T_f s + 1)·s(s² - b s - a) + c·N(s).
    poly = np.polyadd(np.polymul([gains.derivative_filter_s, 1.0, 0.0], [1.0, -MODEL.b_per_s, -MODEL.a_per_s2, 0.0]),
                      MODEL.c_rad_per_v_s3 * np.array([
                          gains.kp_v_per_rad * gains.derivative_filter_s + gains.kd_v_s_per_rad,
                          gains.kp_v_per_rad + gains.ki_v_per_rad_s * gains.derivative_filter_s,
                          gains.ki_v_per_rad_s]))
    assert np.all(np.roots(poly).real < 0)


def test_defaults_are_the_rounded_tuning() -> None:
    tuned = tune_pid(MODEL, dt=DT)
    control = ControlParams()
    assert control.pid_kp_v_per_rad == pytest.approx(tuned.kp_v_per_rad, rel=0.01)
    assert control.pid_ki_v_per_rad_s == pytest.approx(tuned.ki_v_per_rad_s, rel=0.01)
    assert control.pid_kd_v_s_per_rad == pytest.approx(tuned.kd_v_s_per_rad, rel=0.01)
    assert control.pid_derivative_filter_s == pytest.approx(tuned.derivative_filter_s, rel=0.01)
    # Robustness of the defaults: sensitivity peak below 2 (gain margin > 2, phase margin > 29°).
    w = np.logspace(-1, 4, 20000)
    ms = np.max(np.abs(1 / (1 + _loop(PIDGains.from_control_params(control), w))))
    assert ms < 2.0


def test_unattainable_margin_is_refused_with_the_largest_one() -> None:
    with pytest.raises(ParameterError, match=r"phase_margin_rad = .* not attainable .* valid range \(0, 0\.\d+\)"):
        tune_pid(MODEL, crossover_rad_per_s=25.0, phase_margin_rad=math.radians(45.0))
    with pytest.raises(ParameterError, match="phase_margin_rad"):
        tune_pid(MODEL, phase_margin_rad=math.radians(95.0))
    with pytest.raises(ParameterError, match="crossover_rad_per_s"):
        tune_pid(MODEL, crossover_rad_per_s=-1.0)


def _closed_loop(gains: PIDGains, reference: float, load_n: np.ndarray, seconds: float,
                 substeps: int = 10) -> tuple[np.ndarray, np.ndarray, PIDController]:
    """PID at 1 kHz on the exact nominal plant (stepped finer so the angle is also seen between ticks)."""
    nsim = load_n.shape[0]
    plant = NominalPlant(MODEL, DT / substeps, np.zeros((nsim, 3)))
    pid = PIDController(gains, DT, nsim, voltage_limit_v=12.0)
    pid.reset(np.zeros(nsim))
    d = MODEL.disturbance_from_load(load_n, np.zeros(nsim))
    ys, us = [], []
    for _ in range(round(seconds / DT)):
        u = pid.update(np.full(nsim, reference), plant.state[:, 0])
        for _ in range(substeps):
            plant.step(u, d)
        ys.append(plant.state[:, 0])
        us.append(u)
    return np.array(ys), np.array(us), pid


def test_step_has_zero_steady_state_error_under_constant_load() -> None:
    loads = np.array([0.0, 40.0, -40.0])  # [N] on the sleeve
    ys, us, _ = _closed_loop(PIDGains.from_control_params(ControlParams()), 0.2, loads, 6.0)
    np.testing.assert_allclose(ys[-1], 0.2, atol=1e-7)
    # The integrator carries the load: u_ss = -d/c, as the steady state θ' = θ'' = θ''' = 0 requires.
    d = MODEL.disturbance_from_load(loads, np.zeros(3))
    np.testing.assert_allclose(us[-1], -d / MODEL.c_rad_per_v_s3, atol=1e-6)


def test_anti_windup_holds_the_integrator_while_saturated() -> None:
    gains = PIDGains.from_control_params(ControlParams())
    pid = PIDController(gains, DT, 2, voltage_limit_v=12.0)
    pid.reset(np.zeros(2))
    # A blocked sleeve: the angle stays at 0 while the reference is far away (a small error: only I saturates it).
    reference = np.array([0.2, -0.2])
    history = []
    for _ in range(20000):
        u = pid.update(reference, np.zeros(2))
        history.append(pid.integral_v)
    history = np.array(history)
    np.testing.assert_array_equal(u, [12.0, -12.0])
    # Without anti-windup the integrator would reach K_i·e·t = 102·0.2·20 ≈ 408 V; it stops where v hits ±V.
    np.testing.assert_array_equal(history[-1], history[len(history) // 2])
    bound = 12.0 - gains.kp_v_per_rad * 0.2 + gains.ki_v_per_rad_s * 0.2 * DT
    assert np.all(np.abs(history) <= bound + 1e-12)
    # When the error turns, the output leaves saturation on the next tick.
    u = pid.update(-0.1 * np.sign(reference), np.zeros(2))
    assert np.all(np.abs(u) < 12.0)


_angle = st.floats(min_value=-10.0, max_value=10.0, allow_nan=False)


@settings(max_examples=100, deadline=None, derandomize=True)
@given(refs=arrays(float, (40, 3), elements=_angle), ys=arrays(float, (40, 3), elements=_angle),
       kp=st.floats(0.0, 1e3), ki=st.floats(0.0, 1e4), kd=st.floats(0.0, 1e2), tf=st.floats(1e-4, 0.1),
       limit=st.floats(0.1, 100.0))
def test_output_is_finite_and_within_saturation(refs: np.ndarray, ys: np.ndarray, kp: float, ki: float, kd: float,
                                                tf: float, limit: float) -> None:
    pid = PIDController(PIDGains(kp, ki, kd, tf), DT, 3, voltage_limit_v=limit)
    pid.reset(ys[0])
    for r, y in zip(refs, ys, strict=True):
        u = pid.update(r, y)
        assert np.all(np.isfinite(u)) and np.all(np.abs(u) <= limit)


def test_bad_input_raises() -> None:
    with pytest.raises(ParameterError, match="kd_v_s_per_rad"):
        PIDGains(1.0, 1.0, -1.0, 0.01)
    with pytest.raises(ParameterError, match="derivative_filter_s"):
        PIDGains(1.0, 1.0, 1.0, 0.0)
    gains = PIDGains(1.0, 1.0, 1.0, 0.01)
    with pytest.raises(ParameterError, match="voltage_limit_v"):
        PIDController(gains, DT, 1, voltage_limit_v=-12.0)
    with pytest.raises(ParameterError, match="dt"):
        PIDController(gains, math.inf, 1, voltage_limit_v=12.0)
    pid = PIDController(gains, DT, 2, voltage_limit_v=12.0)
    with pytest.raises(ParameterError, match="reference"):
        pid.update(np.zeros(3), np.zeros(2))
