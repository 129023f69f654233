"""The model against analytic references: the checks of `nsamt-mj validate`."""

import math

import numpy as np
import pytest

from nsamt_mj import validation as V
from nsamt_mj.params import Params

P = Params()


def test_kelvin_voigt_factor_limits():
    assert V.kelvin_voigt_peak_factor(0.0) == pytest.approx(1.0, abs=1e-6)
    assert 0.85 < V.kelvin_voigt_peak_factor(0.1) < 1.0


@pytest.mark.parametrize("zeta", [0.02, 0.1, 0.3])
def test_tip_impact_peak_matches_linear_contact(zeta):
    p = P.replace(contact={"damping_ratio": zeta})
    sim = V.impact_peak_force(p)
    assert sim == pytest.approx(V.impact_reference(p), rel=0.08)
    if zeta <= 0.02:  # the undamped formula v·√(K·m) itself
        assert sim == pytest.approx(0.05 * math.sqrt(5e7 * 0.5), rel=0.06)


def test_impact_force_scales_with_speed_and_sqrt_stiffness():
    f1 = V.impact_peak_force(P, speed_m_per_s=0.02)
    f2 = V.impact_peak_force(P, speed_m_per_s=0.04)
    assert f2 / f1 == pytest.approx(2.0, rel=0.03)
    stiff = P.replace(contact={"tooth_stiffness_n_per_m": 8e7})
    assert V.impact_peak_force(stiff) / V.impact_peak_force(P) == pytest.approx(math.sqrt(8 / 5), rel=0.03)


def test_timestep_convergence():
    assert V.check_timestep_convergence(P).passed


@pytest.mark.parametrize("mu", [0.0, 0.1, 0.2])
def test_chamfer_force_ratio(mu):
    assert V.check_chamfer(P, mu).passed


def test_chamfer_ratio_follows_the_chamfer_angle():
    p = P.replace(teeth={"chamfer_angle_rad": math.radians(50.0)})
    assert V.chamfer_force_ratio(p, friction=0.0) == pytest.approx(1 / math.tan(math.radians(50.0)), rel=0.02)


def test_clash_sweep_agrees_with_geometric_predicate():
    angles, sim, pred = V.clash_sweep(P, n_angles=32)
    np.testing.assert_array_equal(sim, pred)
    assert 0 < np.sum(~pred) < len(angles)  # both outcomes occur


def test_actuator_step_matches_nominal_model():
    assert V.check_actuator(P).passed


def test_shifting_motion_has_no_warnings():
    n, max_con = V.shifting_motion_warnings(P, duration_s=0.5)
    assert n == 0
    assert max_con > 0  # the teeth really met


def test_engaged_flanks_transmit_the_rigid_body_torque_without_chatter():
    mean, std, ref = V.flank_torque(P)
    assert mean == pytest.approx(ref, rel=0.01)
    assert std / mean < 0.01


def test_low_contact_damping_chatters_on_engaged_flanks():
    # the reason for the default damping ratio: the check above must be able to fail
    mean, std, _ = V.flank_torque(P.replace(contact={"damping_ratio": 0.05}))
    assert std / mean > 0.05


@pytest.mark.parametrize("zeta", [0.1, 0.3, 0.5, 0.7])
def test_tip_impact_restitution_matches_linear_contact(zeta):
    p = P.replace(contact={"damping_ratio": zeta})
    assert V.impact_restitution(p) == pytest.approx(V.kelvin_voigt_restitution(zeta), rel=0.08)


def test_restitution_reference_limits():
    assert V.kelvin_voigt_restitution(1e-4) == pytest.approx(1.0, abs=1e-3)
    assert V.kelvin_voigt_restitution(0.5) < V.kelvin_voigt_restitution(0.3) < V.kelvin_voigt_restitution(0.1)
