"""The vehicle's longitudinal acceleration and jerk and the shift-quality metrics built on them."""

import json

import numpy as np
import pytest
from scipy.linalg import expm

from nsamt_mj.driveline import JerkFilter, ShiftDirection
from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import Commands
from nsamt_mj.metrics import ContactMetricsRecorder
from nsamt_mj.model import compile_model
from nsamt_mj.params import Params
from nsamt_mj.shift import VEHICLE_METRICS, run_shift, shift_initial_state
from nsamt_mj.sim import ClosedLoop, TraceRecorder

P = Params()


class Hold:
    """The drive motor's torque held in gear 1 with the road load on: the vehicle accelerates steadily."""

    def __init__(self, nsim: int) -> None:
        self.nsim, self.done = nsim, np.zeros(nsim, bool)

    def step(self, meas):
        # The road load is the loop's environment's (driveline.road_load_n_m, opposing the motion).
        return Commands(np.zeros(self.nsim), np.full(self.nsim, P.drive_motor.drive_torque_n_m))


@pytest.fixture(scope="module")
def held():
    model = compile_model(P)
    loop = ClosedLoop(model, P, 2, nthread=1)
    initial = shift_initial_state(P, ShiftDirection.UP, np.radians([5.0, -3.0]), model)
    tracer = TraceRecorder(loop, 1)
    contact = ContactMetricsRecorder(loop, P, 2, clash_threshold_n=P.shift.clash_force_threshold_n)
    loop.run(Hold(2), initial, 0.06, [tracer, contact])
    return model, tracer.trace(), contact.result()


@pytest.fixture(scope="module")
def default_shift():
    return run_shift(P, "active", [np.radians(5.0)])


def test_the_acceleration_is_the_derivative_of_the_vehicle_speed(default_shift):
    """From the state (half-shaft torque on the vehicle inertia) against a central difference of the speed
    MuJoCo integrated, over a whole shift: the clunk, the shuffle and the torque hole."""
    tr = default_shift.trace
    t, v, a = tr["time_s"], tr["vehicle_speed_m_per_s"], tr["vehicle_acceleration_m_per_s2"]
    # (v[k+1] − v[k])/dt is the acceleration of step k+1, which starts at state k: compare with a at the midpoint.
    diff = np.diff(v) / np.diff(t)
    mid = 0.5 * (a[:-1] + a[1:])
    assert np.max(np.abs(diff[1:] - mid[:-1])) < 0.02 * np.max(np.abs(a))
    assert np.ptp(a) > 0.5  # the shift does move it


def test_a_held_torque_gives_the_rigid_body_acceleration_and_no_jerk(held):
    r"""a = (r_w/i_fd)·(T_m·i_1 − T_load)/ΣJ·i², the inertias read from the compiled bodies (rotor, rings, shafts,
    sleeve, vehicle) reflected to the output shaft; the jerk of a steady state started steady is ~0."""
    model, tr, metrics = held
    dl = P.driveline
    ratio = {"output_shaft": 1.0, "sleeve": 1.0, "vehicle": 1.0, "ring1": 1.0,
             "ring2": dl.gear1_ratio / dl.gear2_ratio, "drive_motor": dl.gear1_ratio}
    inertia = sum((model.body_inertia[model.body(b).id, 2] + model.dof_armature[model.joint(b).dofadr[0]]) * r**2
                  for b, r in ratio.items())
    rigid = dl.wheel_radius_m / dl.final_drive_ratio * (
        P.drive_motor.drive_torque_n_m * dl.gear1_ratio - dl.road_load_n_m) / inertia
    # The first 2 ms: the flanks, started touching, take up the load (a 2 % jolt through the half-shaft's damping).
    a = tr["vehicle_acceleration_m_per_s2"][tr["time_s"] > 0.002]
    assert np.allclose(a, rigid, rtol=0.005)
    assert np.allclose(tr["vehicle_acceleration_filtered_m_per_s2"], rigid, rtol=0.005)
    # What is left, the initial twist's 0.4 % mismatch ringing in the shuffle mode: 0.3 % of a shift's peak jerk.
    assert np.max(np.abs(tr["vehicle_jerk_m_per_s3"])) < 0.2
    assert np.all(metrics.peak_jerk_m_per_s3 < 0.2)
    assert np.all(metrics.torque_interruption_s == 0.0)
    assert np.all(metrics.clunk_torque_n_m == 0.0)  # never reached ring 2


def test_the_jerk_filter_is_the_exact_discretisation():
    """The closed-form step matrices against the matrix exponential of the augmented system (Van Loan)."""
    dt, w, zeta = 2e-5, 2 * np.pi * 20.0, 1 / np.sqrt(2)
    aug = np.zeros((3, 3))
    aug[:2, :2] = np.array([[0.0, 1.0], [-w * w, -2 * zeta * w]]) * dt
    aug[1, 2] = w * w * dt
    e = expm(aug)
    filt = JerkFilter(1, dt)
    np.testing.assert_allclose(np.array(filt._ad), e[:2, :2], rtol=0, atol=1e-12 * np.abs(e[:2, :2]).max())
    np.testing.assert_allclose(np.array(filt._bd), e[:2, 2], rtol=1e-9)


def test_the_jerk_filter_is_its_state_recursion_over_blocks():
    """scipy's transfer functions, block by block with rows paused, against x ← A_d x + B_d a step by step."""
    rng = np.random.default_rng(3)
    filt = JerkFilter(3, 2e-5)
    ad, bd = np.array(filt._ad), np.array(filt._bd)
    x, started = np.zeros((3, 2)), np.zeros(3, bool)
    for k in range(6):
        block = rng.normal(size=(3, 50))
        active = np.array([True, k % 2 == 0, k > 1])
        acc, jerk = filt.step(block, active)
        for i in np.flatnonzero(active):
            if not started[i]:
                x[i], started[i] = (block[i, 0], 0.0), True
            ref = np.empty((50, 2))
            for j in range(50):
                x[i] = ad @ x[i] + bd * block[i, j]
                ref[j] = x[i]
            np.testing.assert_allclose(acc[i], ref[:, 0], rtol=1e-9, atol=1e-9)
            np.testing.assert_allclose(jerk[i], ref[:, 1], rtol=1e-9, atol=1e-6)
    steady = JerkFilter(1, 2e-5)
    acc, jerk = steady.step(np.full((1, 500), 0.7))
    np.testing.assert_allclose(acc, 0.7, rtol=1e-12)
    assert np.abs(jerk).max() < 1e-9


def test_the_jerk_filter_passes_a_ramp_and_its_slope():
    """A ramp of acceleration through the filter: after its settling, the jerk is the ramp's slope and the filtered
    acceleration lags it by 2ζ/ω_c (a 2nd-order low-pass's ramp error)."""
    dt, slope = 1e-4, 30.0
    filt = JerkFilter(1, dt)
    t = dt * np.arange(1, 5001)
    acc, jerk = filt.step(slope * t[None, :])
    w = 2 * np.pi * 20.0
    assert jerk[0, -1] == pytest.approx(slope, rel=1e-3)
    assert slope * t[-1] - acc[0, -1] == pytest.approx(slope * np.sqrt(2) / w, rel=0.02)
    with pytest.raises(ParameterError, match="Nyquist"):
        JerkFilter(1, 0.05)


def test_the_torque_interruption_lies_between_the_reduction_and_the_recovery(default_shift):
    phase = default_shift.phase_start_s[0]
    m = default_shift.metrics
    reduction, recovery_end = phase[1], phase[6]  # TORQUE_REDUCTION starts, DONE
    start = m.torque_interruption_s[0]
    assert 0.0 < start < recovery_end - reduction
    tr = default_shift.trace
    torque = tr["half_shaft_torque_n_m"]
    ref = torque[np.searchsorted(tr["time_s"], P.shift.command_time_s)]
    below = tr["time_s"][torque < 0.5 * ref]
    assert below[0] > reduction and below[-1] < recovery_end
    assert start == pytest.approx(below[-1] - below[0], abs=2 * P.simulation.timestep_s)
    assert m.clunk_torque_n_m[0] >= m.final_teeth_torque_n_m[0]


def test_the_summary_has_numbers_for_the_vehicle_metrics(default_shift):
    summary = json.loads(json.dumps(default_shift.metrics.summary(0)))
    for name in VEHICLE_METRICS:
        assert isinstance(summary[name], float) and np.isfinite(summary[name]), name
    assert summary["vehicle_acceleration_min_m_per_s2"] < 0 < summary["vehicle_acceleration_max_m_per_s2"]
    assert summary["peak_jerk_m_per_s3"] > 1.0
