"""The tracking experiment (Sec. 4, Fig. 12) on the real MuJoCo plant: ESO + backstepping follows the neutral →
engaged trajectory to within 0.05 mm RMS under the disturbance and with parameter uncertainty, far better than PID,
within the supply voltage; the ESO estimates the injected disturbance; and the settling-time helper.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from nsamt_mj.controllers.tracking import TrackingLaw
from nsamt_mj.driveline import tracking_error_m
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import Params
from nsamt_mj.track import SETTLING_BAND_M, TrackingResult, run_tracking, settling_time_s

P = Params()
RMS_REQUIREMENT_MM = 0.05
UNCERTAIN = P.replace(control={"nominal_inertia_scale": 1.2, "nominal_resistance_scale": 0.9})
QUIET = P.replace(disturbance={"amplitude_n": 0.0, "constant_force_n": 0.0})


@pytest.fixture(scope="module")
def backstepping() -> TrackingResult:
    return run_tracking(P, TrackingLaw.BACKSTEPPING)


@pytest.fixture(scope="module")
def pid() -> TrackingResult:
    return run_tracking(P, TrackingLaw.PID)


def test_backstepping_meets_the_requirement_and_beats_pid(backstepping, pid):
    assert backstepping.rms_error_mm <= RMS_REQUIREMENT_MM
    assert pid.rms_error_mm >= 5 * backstepping.rms_error_mm, (pid.rms_error_mm, backstepping.rms_error_mm)
    assert backstepping.max_error_mm < pid.max_error_mm


@pytest.mark.parametrize("law", ["backstepping", "pid"])
def test_voltage_within_the_supply(law, request):
    result = request.getfixturevalue(law)
    supply = P.shift_actuator.supply_voltage_v
    volts = result.trace["shift_voltage_v"]
    assert result.max_abs_voltage_v == float(np.abs(volts).max())
    assert result.max_abs_voltage_v <= supply
    assert np.all(np.isfinite(volts))


def test_errors_are_what_the_trace_says(backstepping):
    """rms_error_mm is the RMS of L·θ_s − x_ref over the run; the reference ends at full depth and holds."""
    tr = backstepping.trace
    err = tracking_error_m(P.shift_actuator.finger_length_m, tr["shift_shaft_position_rad"],
                           tr["signal/sleeve_reference_m"])
    assert backstepping.rms_error_mm == pytest.approx(math.sqrt(float(np.mean(err**2))) * 1e3, rel=1e-12)
    assert backstepping.max_error_mm == pytest.approx(float(np.abs(err).max()) * 1e3, rel=1e-12)
    assert tr["time_s"][-1] >= backstepping.trajectory_end_s
    # The reference is sampled at each tick's start and held over its steps: held for good one tick after the end.
    held = tr["time_s"] > backstepping.trajectory_end_s + P.simulation.control_period_s
    assert held.any()
    ref = tr["signal/sleeve_reference_m"]
    np.testing.assert_allclose(ref[held], ref[-1])
    assert ref[0] == 0.0 and ref[-1] > 0.003  # neutral to full depth


def test_eso_estimates_the_injected_disturbance(backstepping):
    # Through the default (18-bit, noisy) shift-shaft sensor, in the disturbance's band.
    assert backstepping.eso_disturbance_correlation >= 0.75


def test_with_an_exact_sensor_a_faster_eso_tracks_the_disturbance_closer():
    """The ESO's bandwidth trades disturbance estimation against sensor noise: with the exact angle the paper's
    faster observer follows the disturbance more closely and tracks tighter."""
    exact = P.replace(sensors={"mode": "ideal"}, control={"eso_bandwidth_rad_per_s": 700.0})
    fast = run_tracking(exact, "backstepping")
    default = run_tracking(P.replace(sensors={"mode": "ideal"}), "backstepping")
    assert fast.eso_disturbance_correlation >= 0.9
    assert fast.rms_error_mm < default.rms_error_mm


def test_backstepping_meets_the_requirement_with_parameter_uncertainty():
    result = run_tracking(UNCERTAIN, "backstepping")
    assert result.rms_error_mm <= RMS_REQUIREMENT_MM
    assert result.max_abs_voltage_v <= P.shift_actuator.supply_voltage_v


def test_error_is_smaller_without_the_disturbance(backstepping):
    quiet = run_tracking(QUIET, "backstepping")
    assert quiet.rms_error_mm < backstepping.rms_error_mm
    # The sleeve itself (behind the compliant fork) deflects by F_d/k_fork under the disturbance: the true error
    # rises far more than the measured one, which the ESO keeps small.
    assert quiet.rms_true_error_mm < backstepping.rms_true_error_mm
    peak_force_n = P.disturbance.constant_force_n + P.disturbance.amplitude_n
    deflection_mm = peak_force_n / P.sleeve.fork_stiffness_n_per_m * 1e3
    assert backstepping.max_true_error_mm > 0.5 * deflection_mm
    assert quiet.max_true_error_mm < 0.5 * deflection_mm
    assert math.isnan(quiet.eso_disturbance_correlation)  # nothing injected, nothing to correlate


def test_bad_law_names_the_valid_values():
    with pytest.raises(ParameterError, match="'backstepping', 'pid'"):
        run_tracking(P, "lqr")


# ---------------------------------------------------------------------------------------------- settling_time_s

TIME_S = np.arange(0.0, 1.0, 1e-3)


def test_settling_zero_when_always_in_band():
    err = np.full_like(TIME_S, 0.5 * SETTLING_BAND_M) * np.sin(40 * TIME_S)
    assert settling_time_s(TIME_S, err, 0.2, SETTLING_BAND_M) == 0.0


def test_settling_nan_when_outside_at_the_end():
    err = np.linspace(0.0, 3 * SETTLING_BAND_M, len(TIME_S))
    assert math.isnan(settling_time_s(TIME_S, err, 0.2, SETTLING_BAND_M))
    assert math.isnan(settling_time_s(TIME_S, -err, 0.2, SETTLING_BAND_M))


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_settling_time_of_an_exponential_decay(sign):
    """|e| = e0·exp(−(t − t_end)/τ) leaves the band for good at t_end + τ·ln(e0/band), to within one sample."""
    t_end, tau, e0, band = 0.2, 0.05, 1e-3, 1e-5
    err = sign * e0 * np.exp(-(TIME_S - t_end) / tau)
    expected = tau * math.log(e0 / band)
    got = settling_time_s(TIME_S, err, t_end, band)
    assert expected <= got <= expected + 1e-3 + 1e-12


def test_settling_zero_when_settled_before_the_trajectory_end():
    err = np.where(TIME_S < 0.1, 1.0, 0.0)
    assert settling_time_s(TIME_S, err, 0.2, SETTLING_BAND_M) == 0.0


def test_tracking_without_collision_detection_is_bit_identical():
    """The tracking run switches collision detection off (no tooth ever touches): the same run with it on gives
    the same trace to the bit, and its contact sensors saw no force."""
    import mujoco

    from nsamt_mj import track

    fast = track.run_tracking(P, "backstepping", hold_s=0.02)
    full_model = track.compile_model(P)
    assert not full_model.opt.disableflags & int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    original = track.tracking_model
    try:
        track.tracking_model = track.compile_model
        full = track.run_tracking(P, "backstepping", hold_s=0.02)
    finally:
        track.tracking_model = original
    for column in ("sleeve_position_m", "shift_shaft_position_rad", "shift_voltage_v"):
        np.testing.assert_array_equal(fast.trace[column], full.trace[column], err_msg=column)
    for ring in (1, 2):
        assert np.max(np.abs(full.trace[f"axial_force_ring{ring}_n"])) == 0.0
