"""Nominal actuator model: Table 1 numbers by hand, the ODE derived symbolically, the exact ZOH simulation."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from nominal_plant import NominalPlant, simulate

from nsamt_mj.controllers.nominal import NominalModel, zoh
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import ShiftActuatorParams

TABLE1 = ShiftActuatorParams()


def test_table1_coefficients_by_hand() -> None:
    # J_eq = 0.0008·20² + 0.5·0.02² = 0.3202 kg·m², B_eq = 0.005·20² = 2 N·m·s/rad, K² = 0.02·0.12.
    j_eq, b_eq, k = 0.3202, 2.0, math.sqrt(0.0024)
    m = NominalModel.from_params(TABLE1, 0.5)
    assert m.a_per_s2 == pytest.approx(-(0.47 * b_eq + 0.0024 * 400) / (0.0216 * j_eq), rel=1e-12)
    assert m.b_per_s == pytest.approx(-(0.47 / 0.0216 + b_eq / j_eq), rel=1e-12)
    assert m.c_rad_per_v_s3 == pytest.approx(k * 20 / (0.0216 * j_eq), rel=1e-12)
    assert m.a_per_s2 == pytest.approx(-275, abs=1)
    assert m.b_per_s == pytest.approx(-28, abs=0.5)
    assert m.c_rad_per_v_s3 == pytest.approx(142, abs=1)
    # DESIGN's c ≈ 58 uses K_T as printed: the geometric mean makes it sqrt(K_e/K_T) = 2.45 times larger.
    c_kt = TABLE1.torque_constant_n_m_per_a * 20 / (0.0216 * j_eq)
    assert c_kt == pytest.approx(58, abs=0.5)
    assert m.c_rad_per_v_s3 / c_kt == pytest.approx(math.sqrt(6.0), rel=1e-12)


def test_steady_state_speed() -> None:
    m = NominalModel.from_params(TABLE1, 0.5)
    # θ''' = θ'' = 0 ⇒ a·ω + c·V = 0 ⇒ ω/V = K·i_s/(R_a·B_eq + K²·i_s²), independent of L_a and J_eq.
    k = TABLE1.motor_constant
    expected = k * 20 / (0.47 * 2.0 + k**2 * 400)
    assert m.steady_speed_rad_per_s_per_v == pytest.approx(expected, rel=1e-12)
    # Sleeve top speed at 12 V: 2.45 times the DESIGN's ≈ 50 mm/s with K_T as printed.
    assert 12 * m.steady_speed_rad_per_s_per_v * TABLE1.finger_length_m == pytest.approx(0.124, abs=0.001)
    # The exact simulation of a 12 V step settles there (slowest mode ≈ 14 s⁻¹: 2 s is ~28 time constants).
    x = simulate(m, np.zeros((1, 3)), np.full((1, 2000), 12.0), np.zeros((1, 2000)), 1e-3)
    assert x[0, -1, 1] == pytest.approx(12 * m.steady_speed_rad_per_s_per_v, rel=1e-9)
    assert x[0, -1, 2] == pytest.approx(0.0, abs=1e-9)


def test_third_order_ode_follows_from_motor_and_sleeve_equations() -> None:
    """Eq. 3 (motor) + Eq. 4 (θ_m = i_s θ_s, T_s = T_m i_s, x = L θ_s) + rigid fork + sleeve (Eq. 9) ⇒ Eq. 13."""
    t = sp.symbols("t")
    v, r, la, kt, ke, jm, bm, i_s, length, m = sp.symbols("V R_a L_a K_T K_e J_m b_m i_s L m", positive=True)
    th = sp.Function("theta")(t)
    f_l = sp.Function("F_L")(t)
    i_a = sp.Function("i_a")(t)
    theta_m = i_s * th
    # Sleeve: m x'' = F_s - F_L with F_s = T_s/L and the motor's load torque T_L = T_s/i_s.
    t_load = length * (m * length * sp.diff(th, t, 2) + f_l) / i_s
    mech = sp.Eq(kt * i_a, jm * sp.diff(theta_m, t, 2) + bm * sp.diff(theta_m, t) + t_load)
    elec = sp.Eq(v, la * sp.diff(i_a, t) + r * i_a + ke * sp.diff(theta_m, t))
    current = sp.solve(mech, i_a)[0]
    ode = elec.subs(sp.Derivative(i_a, t), sp.diff(current, t)).subs(i_a, current)
    jerk = sp.solve(ode, sp.diff(th, t, 3))[0]
    j_eq = jm * i_s**2 + m * length**2
    b_eq = bm * i_s**2
    a = -(r * b_eq + kt * ke * i_s**2) / (la * j_eq)
    b = -(r / la + b_eq / j_eq)
    c = kt * i_s / (la * j_eq)
    d = -length * (r * f_l + la * sp.diff(f_l, t)) / (la * j_eq)
    model = a * sp.diff(th, t) + b * sp.diff(th, t, 2) + c * v + d
    assert sp.simplify(jerk - model) == 0
    # The plant (dcmotor) has K_T = K_e = K: c = K i_s/(L_a J_eq), a with K² = K_T K_e.
    k = sp.symbols("K", positive=True)
    assert sp.simplify((c - k * i_s / (la * j_eq)).subs(kt, k)) == 0


def test_load_disturbance_matches_symbolic_d() -> None:
    m = NominalModel.from_params(TABLE1, 0.5)
    j_eq = 0.3202
    d = m.disturbance_from_load(np.array([40.0, -10.0]), np.array([1500.0, 0.0]))
    expected = -0.02 * (0.47 * np.array([40.0, -10.0]) + 0.0216 * np.array([1500.0, 0.0])) / (0.0216 * j_eq)
    np.testing.assert_allclose(d, expected, rtol=1e-12)


def test_scales_change_inertia_and_resistance() -> None:
    base = NominalModel.from_params(TABLE1, 0.5)
    heavy = NominalModel.from_params(TABLE1, 0.5, inertia_scale=2.0)
    # c ∝ 1/J_eq; J_eq = 0.32·2 + 0.0002.
    assert heavy.c_rad_per_v_s3 / base.c_rad_per_v_s3 == pytest.approx(0.3202 / 0.6402, rel=1e-12)
    hot = NominalModel.from_params(TABLE1, 0.5, resistance_scale=1.5)
    assert hot.b_per_s == pytest.approx(-(1.5 * 0.47 / 0.0216 + 2.0 / 0.3202), rel=1e-12)


def test_state_space_matrices() -> None:
    m = NominalModel.from_params(TABLE1, 0.5)
    ss3 = m.state_space()
    ss4 = m.extended_state_space()
    np.testing.assert_array_equal(ss4.A[:3, :3], ss3.A)
    assert ss4.A[2, 3] == 1.0  # x4 = d enters θ''' with +1 (Eq. 13), not Eq. 14's -1
    # Eigenvalues: 0 (shaft integrator), 0 (constant disturbance) and the roots of s² - b s - a.
    roots = np.roots([1, -m.b_per_s, -m.a_per_s2])
    eig = np.sort_complex(np.linalg.eigvals(ss4.A))
    np.testing.assert_allclose(eig, np.sort_complex(np.r_[roots, 0, 0]), atol=1e-9)


def test_zoh_matches_integrated_response() -> None:
    """Φ and Γ against a fine RK4 integration of the same ZOH input."""
    m = NominalModel.from_params(TABLE1, 0.5)
    ss = m.state_space()
    dt = 0.01
    phi, gamma = zoh(ss.A, ss.B[:, None], dt)
    x0 = np.array([0.1, -0.5, 3.0])
    u = 7.0

    def f(x: np.ndarray) -> np.ndarray:
        return ss.A @ x + ss.B * u

    x = x0.copy()
    h = dt / 1000
    for _ in range(1000):
        k1 = f(x)
        k2 = f(x + h / 2 * k1)
        k3 = f(x + h / 2 * k2)
        k4 = f(x + h * k3)
        x = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    np.testing.assert_allclose(phi @ x0 + gamma[:, 0] * u, x, rtol=1e-10, atol=1e-12)


def test_plant_batch_equals_single_runs() -> None:
    m = NominalModel.from_params(TABLE1, 0.5)
    rng = np.random.default_rng(0)
    x0 = rng.normal(size=(3, 3))
    u = rng.uniform(-12, 12, size=(3, 50))
    d = rng.normal(scale=50, size=(3, 50))
    batch = simulate(m, x0, u, d, 1e-3)
    for i in range(3):
        np.testing.assert_allclose(batch[i], simulate(m, x0[i:i + 1], u[i:i + 1], d[i:i + 1], 1e-3)[0],
                                   rtol=1e-13, atol=1e-13)


def test_inverse_voltage_drives_the_plant_along_the_reference() -> None:
    m = NominalModel.from_params(TABLE1, 0.5)
    ref = np.array([[0.0, 1.0, -2.0, 40.0]])
    u = m.inverse_voltage(ref, np.array([5.0]))
    # θ''' = a θ' + b θ'' + c u + d reproduces the reference jerk.
    assert m.a_per_s2 * 1.0 + m.b_per_s * -2.0 + m.c_rad_per_v_s3 * u[0] + 5.0 == pytest.approx(40.0, rel=1e-12)


@pytest.mark.parametrize(("kwargs", "name"), [
    ({"sleeve_mass_kg": 0.0}, "sleeve_mass_kg"),
    ({"sleeve_mass_kg": 0.5, "inertia_scale": -1.0}, "inertia_scale"),
    ({"sleeve_mass_kg": 0.5, "resistance_scale": math.nan}, "resistance_scale"),
])
def test_bad_input_names_the_argument(kwargs: dict, name: str) -> None:
    with pytest.raises(ParameterError, match=name):
        NominalModel.from_params(TABLE1, **kwargs)


def test_invalid_model_and_plant_inputs() -> None:
    with pytest.raises(ParameterError, match="c_rad_per_v_s3"):
        NominalModel(a_per_s2=-1.0, b_per_s=-1.0, c_rad_per_v_s3=0.0)
    with pytest.raises(ParameterError, match="a_per_s2"):
        NominalModel(a_per_s2=1.0, b_per_s=-1.0, c_rad_per_v_s3=1.0)
    m = NominalModel.from_params(TABLE1, 0.5)
    with pytest.raises(ParameterError, match="x0"):
        NominalPlant(m, 1e-3, np.zeros(3))
    with pytest.raises(ParameterError, match="dt"):
        NominalPlant(m, 0.0, np.zeros((1, 3)))
    plant = NominalPlant(m, 1e-3, np.zeros((2, 3)))
    with pytest.raises(ParameterError, match="u_v"):
        plant.step(np.zeros(3), np.zeros(2))
