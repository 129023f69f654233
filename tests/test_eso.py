"""Extended state observer: poles where requested, exact convergence on the nominal plant, observability check."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from nominal_plant import NominalPlant

from nsamt_mj.controllers.eso import ExtendedStateObserver, continuous_gain
from nsamt_mj.controllers.nominal import NominalModel
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import ShiftActuatorParams

MODEL = NominalModel.from_params(ShiftActuatorParams(), 0.5)


def test_continuous_gain_closed_form_is_symbolically_exact() -> None:
    s, w, a, b = sp.symbols("s omega a b")
    l1 = 4 * w + b
    l2 = 6 * w**2 + a + b * l1
    l3 = 4 * w**3 + a * l1 + b * l2
    gain = sp.Matrix([l1, l2, l3, w**4])
    a_mat = sp.Matrix([[0, 1, 0, 0], [0, 0, 1, 0], [0, a, b, 1], [0, 0, 0, 0]])
    c_row = sp.Matrix([[1, 0, 0, 0]])
    char = (s * sp.eye(4) - (a_mat - gain * c_row)).det()
    assert sp.expand(char - (s + w) ** 4) == 0


@pytest.mark.parametrize("bandwidth", [50.0, 300.0, 900.0])
def test_continuous_poles_all_at_minus_bandwidth(bandwidth: float) -> None:
    ss = MODEL.extended_state_space()
    closed = ss.A - np.outer(continuous_gain(MODEL, bandwidth), ss.C)
    np.testing.assert_allclose(np.poly(closed), np.poly(np.full(4, -bandwidth)), rtol=1e-9)


@pytest.mark.parametrize(("bandwidth", "dt"), [(300.0, 1e-3), (50.0, 1e-3), (900.0, 1e-3), (300.0, 2e-4)])
def test_discrete_poles_fourfold_at_exp_minus_bandwidth_dt(bandwidth: float, dt: float) -> None:
    eso = ExtendedStateObserver(MODEL, bandwidth, dt, nsim=1)
    p = math.exp(-bandwidth * dt)
    m = eso.error_dynamics
    np.testing.assert_allclose(np.poly(m), np.poly(np.full(4, p)), atol=1e-10)
    # Cayley-Hamilton: (z - p)^4 is the characteristic polynomial iff (M - pI)^4 = 0 (a single Jordan block).
    assert np.linalg.norm(np.linalg.matrix_power(m - p * np.eye(4), 4)) < 1e-9 * np.linalg.norm(m) ** 4
    # A fourfold eigenvalue is perturbed by ~(rounding)^(1/4): 1e-3 is generous, and it still pins the pole.
    np.testing.assert_allclose(np.linalg.eigvals(m), np.full(4, p), atol=1e-3)


def _run_plant_and_observer(nsim: int, nstep: int, dt: float, seed: int) -> tuple[np.ndarray, np.ndarray,
                                                                                  ExtendedStateObserver]:
    rng = np.random.default_rng(seed)
    x0 = rng.normal(scale=[0.2, 1.0, 10.0], size=(nsim, 3))
    d = rng.normal(scale=100.0, size=nsim)  # constant disturbance [rad/s³]
    plant = NominalPlant(MODEL, dt, x0)
    eso = ExtendedStateObserver(MODEL, 300.0, dt, nsim)
    eso.reset(x0[:, 0] + 0.01)  # wrong angle, and rest assumed while the plant moves
    u_prev = np.zeros(nsim)
    truth, est = [], []
    for _ in range(nstep):
        x = plant.step(u_prev, d)  # u_prev held over the period that ends at this tick
        z = eso.update(x[:, 0], u_prev)  # angle measured at the tick, voltage of the past period
        truth.append(np.concatenate([x, d[:, None]], axis=1))
        est.append(z)
        u_prev = rng.uniform(-12, 12, size=nsim)
    return np.array(truth), np.array(est), eso


def test_estimation_error_follows_the_designed_error_dynamics_exactly() -> None:
    """ZOH plant and ZOH observer model agree, so z̃_k = (I - LC)Φ z̃_{k-1} to rounding."""
    truth, est, eso = _run_plant_and_observer(nsim=4, nstep=30, dt=1e-3, seed=1)
    err = truth - est
    predicted = err[:-1] @ eso.error_dynamics.T
    scale = np.abs(err).max(axis=(0, 1))
    np.testing.assert_allclose(err[1:] / scale, predicted / scale, atol=1e-9)


def test_estimation_error_vanishes_for_all_four_states() -> None:
    truth, est, _ = _run_plant_and_observer(nsim=8, nstep=200, dt=1e-3, seed=2)
    err0 = np.abs(truth[0] - est[0]).max(axis=0)
    err = np.abs(truth[-1] - est[-1]).max(axis=0)
    # 200 ticks at |p| = e^-0.3 with a fourfold pole: p^200·200³ ≈ 7e-20 relative; rounding dominates.
    assert np.all(err < 1e-8 * np.maximum(err0, 1.0))
    assert np.all(err0 > 1e-3)  # the start really was wrong in every state


def test_observability_check_rejects_pathological_sampling() -> None:
    """With the oscillatory pole pair at σ ± jπ/dt, sampling folds both onto one real eigenvalue (two Jordan blocks):
    the angle samples cannot tell them apart."""
    dt, sigma = 0.01, -10.0
    omega = math.pi / dt
    degenerate = NominalModel(a_per_s2=-(sigma**2 + omega**2), b_per_s=2 * sigma, c_rad_per_v_s3=1.0)
    with pytest.raises(ParameterError, match="sampled pair is not observable"):
        ExtendedStateObserver(degenerate, 50.0, dt, nsim=1)
    # Away from the pathological period the same model is fine.
    ExtendedStateObserver(degenerate, 50.0, 0.009, nsim=1)


@pytest.mark.parametrize(("bandwidth", "dt", "match"), [
    (1000.0, 1e-3, "bandwidth_rad_per_s · dt"),
    (2000.0, 1e-3, "valid range \\(0, 1\\)"),
    (0.0, 1e-3, "bandwidth_rad_per_s"),
    (300.0, -1e-3, "dt"),
])
def test_bad_design_raises(bandwidth: float, dt: float, match: str) -> None:
    with pytest.raises(ParameterError, match=match):
        ExtendedStateObserver(MODEL, bandwidth, dt, nsim=1)


def test_bad_batch_input_raises() -> None:
    eso = ExtendedStateObserver(MODEL, 300.0, 1e-3, nsim=2)
    with pytest.raises(ParameterError, match="nsim"):
        ExtendedStateObserver(MODEL, 300.0, 1e-3, nsim=0)
    with pytest.raises(ParameterError, match="theta0"):
        eso.reset(np.zeros(3))
    eso.reset(np.zeros(2))
    with pytest.raises(ParameterError, match="y"):
        eso.update(np.array([0.0, np.nan]), np.zeros(2))
    assert eso.state.shape == (2, 4)


def test_a_non_finite_input_is_refused_before_the_estimate_changes() -> None:
    """The inputs are checked from the estimate they make (one check a tick); a refused tick changes nothing."""
    eso = ExtendedStateObserver(MODEL, 300.0, 1e-3, nsim=3)
    eso.reset(np.array([0.1, 0.2, 0.3]))
    eso.update(np.array([0.1, 0.21, 0.3]), np.array([1.0, -2.0, 0.5]))
    before = eso.state
    for y, u, name in ((np.array([0.1, np.inf, 0.3]), np.zeros(3), "y"), (np.zeros(3), np.array([np.nan, 0, 0]), "u")):
        with pytest.raises(ParameterError, match=name):
            eso.update(y, u)
        np.testing.assert_array_equal(eso.state, before)
