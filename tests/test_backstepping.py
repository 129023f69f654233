"""Corrected backstepping law: the Lyapunov identity (symbolic), decay on the nominal plant, saturation bound."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays
from nominal_plant import NominalPlant
from scipy.integrate import solve_ivp

from nsamt_mj.controllers.backstepping import BacksteppingGains, backstepping_voltage
from nsamt_mj.controllers.eso import ExtendedStateObserver
from nsamt_mj.controllers.nominal import NominalModel
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import ControlParams, ShiftActuatorParams

MODEL = NominalModel.from_params(ShiftActuatorParams(), 0.5)
GAINS = BacksteppingGains(*ControlParams().backstepping_lambda)

# Symbols of the symbolic checks: plant states, reference and its derivatives, disturbance, parameters.
X1, X2, X3, R0, R1, R2, R3, R4, D, U = sp.symbols("x1 x2 x3 r0 r1 r2 r3 r4 d u")
A, B, C = sp.symbols("a b c")
L1, L2, L3 = sp.symbols("lambda1 lambda2 lambda3", positive=True)


def _time_derivative(expr: sp.Expr, u: sp.Expr) -> sp.Expr:
    """d/dt along x1' = x2, x2' = x3, x3' = a x2 + b x3 + c u + d (Eq. 13), r_k' = r_{k+1}, d constant."""
    rates = {X1: X2, X2: X3, X3: A * X2 + B * X3 + C * u + D, R0: R1, R1: R2, R2: R3, R3: R4}
    return sum(sp.diff(expr, s) * rate for s, rate in rates.items())


def _errors() -> tuple[sp.Expr, sp.Expr, sp.Expr, sp.Expr, sp.Expr]:
    e, e_dot, e_ddot = R0 - X1, R1 - X2, R2 - X3
    delta = L1 * e + e_dot
    eta = e + L1 * e_dot + L2 * delta + e_ddot
    return e, e_dot, e_ddot, delta, eta


def _lyapunov_residual(u: sp.Expr) -> sp.Expr:
    """V3' + λ1 e² + λ2 δ² + λ3 η² for the law u: zero iff the law achieves the designed decay."""
    e, _, _, delta, eta = _errors()
    v3 = (e**2 + delta**2 + eta**2) / 2
    return sp.expand(_time_derivative(v3, u) + L1 * e**2 + L2 * delta**2 + L3 * eta**2)


def _corrected_law() -> sp.Expr:
    """DESIGN.md §1.1's law, the one controllers.backstepping implements."""
    _, e_dot, e_ddot, delta, eta = _errors()
    return (R3 + (1 + L1 * L2) * e_dot + (L1 + L2) * e_ddot + delta + L3 * eta - A * X2 - B * X3 - D) / C


def test_corrected_law_gives_the_designed_lyapunov_derivative() -> None:
    assert _lyapunov_residual(_corrected_law()) == 0


def test_paper_eq44_as_printed_does_not() -> None:
    """Eq. 44 as printed: no reference jerk r3 (r2 appears twice where r3 belongs) and mismatched e, ė terms.

    Its residual is not zero; in particular it keeps the term η·r3, so V3' depends on the reference jerk and is not
    negative definite in (e, δ, η).
    """
    e, e_dot, _, _, eta = _errors()
    u_paper = (R2 + (L2 + L3) * R2 + (L2 * L3 + 1) * R1 + L1 * e_dot + (L1 * L3 + L1 * L2 + 1) * e_dot
               + (L1 * L2 * L3 + L3 + L1) * e - (L2 * L3 + A + 1) * X2 - (L3 + B) * X3 - D) / C
    residual = _lyapunov_residual(u_paper)
    assert residual != 0
    assert sp.expand(residual.coeff(R3) - eta) == 0


def test_law_matches_its_symbolic_form_numerically() -> None:
    u_sym = _corrected_law()
    rng = np.random.default_rng(3)
    ref = rng.normal(scale=0.01, size=(5, 4))
    x = ref[:, :3] + rng.normal(scale=1e-4, size=(5, 3))
    d = rng.normal(scale=10.0, size=5)
    u, v3 = backstepping_voltage(ref, x, d, MODEL, GAINS, 1e6)
    f = sp.lambdify((R0, R1, R2, R3, X1, X2, X3, D, A, B, C, L1, L2, L3), u_sym)
    for i in range(5):
        expected = f(*ref[i], *x[i], d[i], MODEL.a_per_s2, MODEL.b_per_s, MODEL.c_rad_per_v_s3,
                     GAINS.lambda1_per_s, GAINS.lambda2_per_s, GAINS.lambda3_per_s)
        assert u[i] == pytest.approx(expected, rel=1e-12)
    assert np.all(v3 >= 0)


def _reference(t: float) -> np.ndarray:
    """A smooth reference with its first three derivatives [rad, rad/s, rad/s², rad/s³]."""
    amp, w = 0.2, 6.0
    return np.array([amp * np.sin(w * t), amp * w * np.cos(w * t), -amp * w**2 * np.sin(w * t),
                     -amp * w**3 * np.cos(w * t)])


def test_lyapunov_function_never_increases_on_the_nominal_plant() -> None:
    d = 40.0  # constant disturbance [rad/s³], known exactly to the law here
    limit = 12.0

    def control(t: float, x: np.ndarray) -> tuple[float, float]:
        u, v3 = backstepping_voltage(_reference(t)[None], x[None], np.array([d]), MODEL, GAINS, limit)
        return float(u[0]), float(v3[0])

    def rhs(t: float, x: np.ndarray) -> np.ndarray:
        u, _ = control(t, x)
        return np.array([x[1], x[2], MODEL.a_per_s2 * x[1] + MODEL.b_per_s * x[2] + MODEL.c_rad_per_v_s3 * u + d])

    x0 = _reference(0.0)[:3] + np.array([0.005, -0.02, 0.3])
    t_eval = np.linspace(0.0, 3.0, 3001)
    sol = solve_ivp(rhs, (0.0, 3.0), x0, method="DOP853", t_eval=t_eval, rtol=1e-11, atol=1e-13)
    assert sol.success
    u, v3 = np.array([control(t, x) for t, x in zip(sol.t, sol.y.T, strict=True)]).T
    assert np.max(np.abs(u)) < limit  # saturation never active: the decay guarantee applies
    assert np.all(np.diff(v3) <= 1e-9 * v3[:-1] + 1e-18)
    e = np.array([_reference(t)[0] for t in sol.t]) - sol.y[0]
    # Slowest closed-loop error mode ≈ -λ3 = -12 s⁻¹: after 3 s the error is e^-36 ≈ 2e-16 of the start.
    assert abs(e[-1]) < 1e-9 * abs(e[0])
    assert v3[-1] < 1e-12 * v3[0]


def test_tracks_with_the_eso_in_the_loop_under_constant_load() -> None:
    """Separation on the sampled nominal plant: ESO estimates feed the law, and the error still vanishes."""
    dt, nsim = 1e-3, 3
    plant = NominalPlant(MODEL, dt, np.zeros((nsim, 3)))
    eso = ExtendedStateObserver(MODEL, ControlParams().eso_bandwidth_rad_per_s, dt, nsim)
    eso.reset(np.zeros(nsim))
    d = MODEL.disturbance_from_load(np.array([0.0, 20.0, -40.0]), np.zeros(nsim))
    u = np.zeros(nsim)
    target, move_s = 0.25, 0.5  # [rad], [s]: a 5 mm sleeve stroke on a quintic (minimum-jerk) profile
    for k in range(3000):
        x = plant.step(u, d)
        z = eso.update(x[:, 0], u)
        s = min((k + 1) * dt / move_s, 1.0)
        ref = target * np.array([10 * s**3 - 15 * s**4 + 6 * s**5, (30 * s**2 - 60 * s**3 + 30 * s**4) / move_s,
                                 (60 * s - 180 * s**2 + 120 * s**3) / move_s**2,
                                 (60 - 360 * s + 360 * s**2) / move_s**3 * (s < 1)])
        u, _ = backstepping_voltage(np.tile(ref, (nsim, 1)), z[:, :3], z[:, 3], MODEL, GAINS, 12.0)
    np.testing.assert_allclose(plant.state[:, 0], target, atol=1e-9)
    np.testing.assert_allclose(eso.state[:, 3], d, rtol=1e-6, atol=1e-6)  # d ≈ 27·F/20 N [rad/s³]


def test_saturates_to_the_voltage_limit() -> None:
    u, _ = backstepping_voltage(np.array([[1.0, 0, 0, 0], [-1.0, 0, 0, 0]]), np.zeros((2, 3)), np.zeros(2),
                                MODEL, GAINS, 12.0)
    np.testing.assert_array_equal(u, [12.0, -12.0])


_finite = st.floats(min_value=-1e3, max_value=1e3, allow_nan=False)


@settings(max_examples=200, deadline=None, derandomize=True)
@given(ref=arrays(float, (6, 4), elements=_finite), state=arrays(float, (6, 3), elements=_finite),
       d=arrays(float, (6,), elements=st.floats(min_value=-1e5, max_value=1e5)),
       lambdas=st.tuples(*[st.floats(min_value=1e-3, max_value=1e3)] * 3),
       limit=st.floats(min_value=0.1, max_value=100.0))
def test_output_is_finite_and_within_saturation(ref: np.ndarray, state: np.ndarray, d: np.ndarray,
                                                lambdas: tuple[float, float, float], limit: float) -> None:
    u, v3 = backstepping_voltage(ref, state, d, MODEL, BacksteppingGains(*lambdas), limit)
    assert u.shape == (6,) and v3.shape == (6,)
    assert np.all(np.isfinite(u)) and np.all(np.isfinite(v3))
    assert np.all(np.abs(u) <= limit)


def test_bad_input_raises() -> None:
    with pytest.raises(ParameterError, match="lambda2_per_s"):
        BacksteppingGains(1.0, 0.0, 1.0)
    with pytest.raises(ParameterError, match="reference"):
        backstepping_voltage(np.zeros((2, 3)), np.zeros((2, 3)), np.zeros(2), MODEL, GAINS, 12.0)
    with pytest.raises(ParameterError, match="state"):
        backstepping_voltage(np.zeros((2, 4)), np.zeros((1, 3)), np.zeros(2), MODEL, GAINS, 12.0)
    with pytest.raises(ParameterError, match="voltage_limit_v"):
        backstepping_voltage(np.zeros((2, 4)), np.zeros((2, 3)), np.zeros(2), MODEL, GAINS, 0.0)
    with pytest.raises(ParameterError, match="disturbance"):
        backstepping_voltage(np.zeros((2, 4)), np.zeros((2, 3)), np.array([0.0, np.inf]), MODEL, GAINS, 12.0)
