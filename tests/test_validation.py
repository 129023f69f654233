"""The model against analytic references: the checks of `nsamt-mj validate`."""

import math

import numpy as np
import pytest

from nsamt_mj import contact_checks as C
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


def test_held_load_deflects_by_force_over_stiffness_axially_and_at_the_flanks():
    x, _ = C.axial_load(P, 80.0)
    assert x == pytest.approx(80.0 / P.contact.axial_stiffness_n_per_m, rel=0.02)
    soft = P.replace(contact={"flank_stiffness_n_per_m": 1e7})
    for p in (P, soft):
        got, ref = C.flank_static(p, 60.0)
        assert got == pytest.approx(ref, rel=0.02)


def test_sudden_load_overshoots_to_twice_the_load_undamped():
    assert C.axial_load(P, 50.0, undamped=True, duration_s=0.002)[1] == pytest.approx(100.0, rel=0.03)


def test_flank_impact_follows_flank_stiffness_and_effective_mass():
    peak, ref = C.flank_impact(P)
    assert peak == pytest.approx(ref, rel=0.05)
    stiff_peak, stiff_ref = C.flank_impact(P.replace(contact={"flank_stiffness_n_per_m": 4e7}))
    assert stiff_ref / ref == pytest.approx(math.sqrt(2.0), rel=1e-9)
    assert stiff_peak / peak == pytest.approx(math.sqrt(2.0), rel=0.05)


def test_chamfer_slide_keeps_contact_every_step():
    losses, lost, rel_std, mean = C.chamfer_slide(P, 0.01)
    assert (losses, lost) == (0, 0)
    assert rel_std < 0.01
    assert mean == pytest.approx(80.0, rel=0.01)


def test_single_step_loss_counter():
    f = np.array([30.0, 30.0, 0.0, 30.0, 30.0, 0.5, 25.0, 0.0, 0.0, 30.0])
    assert C.single_step_losses(f) == 2


def test_hub_friction_is_coulomb():
    r = C.hub_friction(P)
    assert r["creep_m"] < 1e-5
    assert r["stop_m"] == pytest.approx(r["stop_reference_m"], rel=0.05)
    assert r["push_with_motion_n"] <= 0.0


def test_half_shaft_frequency_follows_stiffness():
    got, ref = C.half_shaft_frequency(P)
    assert got == pytest.approx(ref, rel=0.02)
    got4, _ = C.half_shaft_frequency(P.replace(driveline={"half_shaft_stiffness_n_m_per_rad": 4 * 760.0}))
    assert got4 / got == pytest.approx(2.0, rel=0.03)


def test_impact_force_scales_with_speed_and_sqrt_stiffness():
    f1 = V.impact_peak_force(P, speed_m_per_s=0.02)
    f2 = V.impact_peak_force(P, speed_m_per_s=0.04)
    assert f2 / f1 == pytest.approx(2.0, rel=0.03)
    stiff = P.replace(contact={"axial_stiffness_n_per_m": 8e7})
    assert V.impact_peak_force(stiff) / V.impact_peak_force(P) == pytest.approx(math.sqrt(8 / 5), rel=0.03)


def test_timestep_convergence():
    assert all(c.passed for c in V.check_timestep_convergence(P))


@pytest.mark.parametrize("mu", [0.0, 0.1])
def test_chamfer_force_ratio(mu):
    assert V.check_chamfer(P, mu).passed


def test_chamfer_friction_is_viscous_limited_at_slow_slip():
    # A contact's friction is C·v up to μ·f_n (the contact's damping, explicit): at this slow slide μ = 0.2 is
    # not reached. The ratio lies between the Coulomb value and the frictionless one.
    ratio = V.chamfer_force_ratio(P, friction=0.2)
    tan_a = 1 / math.tan(P.teeth.chamfer_angle_rad)
    assert (tan_a - 0.2) / (1 + 0.2 * tan_a) < ratio < tan_a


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


def test_torque_step_landings_settle_and_a_bouncy_flank_does_not():
    # the reason for the default flank damping ratio: the check must be able to fail
    settled = C.torque_steps(P, (200.0,), (1e-4, 0.5))
    assert all(r["ripple"] < 0.01 for r in settled)
    bouncy = C.torque_steps(P.replace(contact={"flank_damping_ratio": 0.15}), (200.0,), (0.5,))
    assert bouncy[0]["ripple"] > 0.05


@pytest.mark.parametrize("zeta", [0.1, 0.3, 0.5])
def test_tip_impact_restitution_matches_linear_contact(zeta):
    # The penalty contact's damping is explicit: first order in ω·dt (14 % low at ζ = 0.5, dt = 2e-5 s).
    p = P.replace(contact={"damping_ratio": zeta})
    assert V.impact_restitution(p) == pytest.approx(V.kelvin_voigt_restitution(zeta), rel=0.16)


def test_tip_impact_restitution_converges_with_the_timestep():
    def error(dt):
        p = P.replace(simulation={"timestep_s": dt, "control_period_s": 1e-3})
        return abs(V.impact_restitution(p) - V.kelvin_voigt_restitution(0.5))
    assert error(5e-6) < 0.3 * error(2e-5)


def test_restitution_reference_limits():
    assert V.kelvin_voigt_restitution(1e-4) == pytest.approx(1.0, abs=1e-3)
    assert V.kelvin_voigt_restitution(0.5) < V.kelvin_voigt_restitution(0.3) < V.kelvin_voigt_restitution(0.1)
