"""Sleeve trajectories: limits from the nominal model, boundary conditions, feasibility, consistent sampling."""

from __future__ import annotations

import numpy as np
import pytest
from ruckig import InputParameter, Ruckig, Trajectory

from nsamt_mj.controllers.nominal import NominalModel
from nsamt_mj.controllers.sleeve_limits import SleeveLimits, actuator_limits
from nsamt_mj.controllers.trajectory import SegmentPlanner, SleeveTrajectory, _integrate, plan_move, reachable_velocity
from nsamt_mj.errors import InfeasibleRequestError, ParameterError
from nsamt_mj.params import ShiftActuatorParams

ACTUATOR = ShiftActuatorParams()
MODEL = NominalModel.from_params(ACTUATOR, 0.5)
L_M = ACTUATOR.finger_length_m
V = ACTUATOR.supply_voltage_v
HEADROOM = 0.75
LIMITS = actuator_limits(MODEL, L_M, V, headroom=HEADROOM)
# Full engagement depth of the default teeth.
X_END = 0.0057


def _dense(traj: SleeveTrajectory, n: int = 4001) -> tuple[np.ndarray, np.ndarray]:
    """Times (n, nsim) spanning each trajectory with margins, and samples (n, nsim, 4)."""
    times = np.linspace(traj.start_time_s - 0.05, traj.end_time_s + 0.05, n)
    return times, np.array([traj.sample(t) for t in times])


def _check_within_limits(samples: np.ndarray) -> None:
    tol = 1 + 1e-9
    assert np.all(np.abs(samples[..., 1]) <= LIMITS.max_velocity_m_per_s * tol)
    assert np.all(np.abs(samples[..., 2]) <= LIMITS.max_acceleration_m_per_s2 * tol)
    assert np.all(np.abs(samples[..., 3]) <= LIMITS.max_jerk_m_per_s3 * tol)


def _inverse_voltage(samples: np.ndarray) -> np.ndarray:
    """Nominal inverse-model voltage [V] of sleeve samples (..., 4), in shaft coordinates θ = x/L."""
    flat = samples.reshape(-1, 4) / L_M
    return MODEL.inverse_voltage(flat).reshape(samples.shape[:-1])


def test_limits_spend_exactly_the_headroom_at_the_worst_corner() -> None:
    corner = (abs(MODEL.a_per_s2) * LIMITS.max_velocity_m_per_s + abs(MODEL.b_per_s) * LIMITS.max_acceleration_m_per_s2
              + LIMITS.max_jerk_m_per_s3) / (MODEL.c_rad_per_v_s3 * L_M)
    assert corner == pytest.approx(HEADROOM * V, rel=1e-12)
    # The velocity limit is the share of the steady-state top speed at 12 V: 1/3 · 0.75 · 124 mm/s.
    top = V * MODEL.steady_speed_rad_per_s_per_v * L_M
    assert LIMITS.max_velocity_m_per_s == pytest.approx(HEADROOM / 3 * top, rel=1e-12)
    with pytest.raises(ParameterError, match="headroom"):
        actuator_limits(MODEL, L_M, V, headroom=1.5)
    with pytest.raises(ParameterError, match="budget_shares"):
        actuator_limits(MODEL, L_M, V, budget_shares=(0.5, 0.5, 0.5))
    with pytest.raises(ParameterError, match="max_jerk_m_per_s3"):
        SleeveLimits(0.1, 1.0, 0.0)


def test_move_boundary_conditions_limits_and_voltage() -> None:
    x0 = np.array([0.0, 0.0057, -0.002, 0.001])
    x1 = np.array([0.0057, 0.0, 0.004, 0.001])
    traj = plan_move(x0, x1, limits=LIMITS, start_time_s=np.array([0.0, 0.1, 0.2, 0.0]))
    start = traj.sample(traj.start_time_s)
    end = traj.sample(traj.end_time_s)
    # Jerk is right-continuous: at the start it is already the first segment's; the state is the rest state.
    np.testing.assert_allclose(start[:, :3], np.stack([x0, 0 * x0, 0 * x0], axis=1), atol=1e-15)
    np.testing.assert_allclose(end, np.stack([x1, 0 * x1, 0 * x1, 0 * x1], axis=1), atol=1e-12)
    _, samples = _dense(traj)
    _check_within_limits(samples)
    assert np.max(np.abs(_inverse_voltage(samples))) <= HEADROOM * V * (1 + 1e-9)
    assert traj.duration_s[3] == 0.0


def test_stretched_move_takes_the_requested_duration() -> None:
    optimal = plan_move(0.0, 0.004, limits=LIMITS).duration_s[0]
    traj = plan_move(np.zeros(2), np.full(2, 0.004), limits=LIMITS, duration=np.array([optimal, 2 * optimal]))
    np.testing.assert_allclose(traj.duration_s, [optimal, 2 * optimal], rtol=1e-9)
    _, samples = _dense(traj)
    _check_within_limits(samples)
    # Stretched, the peak speed is lower than the time-optimal one.
    assert np.max(np.abs(samples[:, 1, 1])) < np.max(np.abs(samples[:, 0, 1]))
    with pytest.raises(InfeasibleRequestError, match=rf"time-optimal {optimal:.6g} s"):
        plan_move(0.0, 0.004, limits=LIMITS, duration=0.5 * optimal)


def test_sampling_matches_ruckig_itself() -> None:
    traj = plan_move(0.0, 0.005, limits=LIMITS)
    inp = InputParameter(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [0.0], [0.0], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [0.005], [0.0], [0.0]
    inp.max_velocity = [LIMITS.max_velocity_m_per_s]
    inp.max_acceleration = [LIMITS.max_acceleration_m_per_s2]
    inp.max_jerk = [LIMITS.max_jerk_m_per_s3]
    reference = Trajectory(1)
    Ruckig(1).calculate(inp, reference)
    assert traj.duration_s[0] == pytest.approx(reference.duration, rel=1e-12)
    for t in np.linspace(0.0, reference.duration, 97):
        p, v, a = (q[0] for q in reference.at_time(t))
        np.testing.assert_allclose(traj.sample(np.array([t]))[0, :3], [p, v, a], rtol=1e-9, atol=1e-13)


def test_sampled_derivatives_are_consistent() -> None:
    optimal = plan_move(0.0, X_END, limits=LIMITS).duration_s[0]
    traj = plan_move(np.zeros(3), np.full(3, X_END), limits=LIMITS, duration=optimal * np.array([1.0, 1.3, 2.0]),
                     start_time_s=np.array([0.0, 0.05, 0.1]))
    h = 1e-5
    breaks = traj.start_time_s[:, None] + np.concatenate([np.zeros((3, 1)), np.cumsum(traj.durations_s, 1)], 1)
    times = np.linspace(traj.start_time_s, traj.end_time_s, 1500)[1:-1]
    for t in times:
        # Away from segment boundaries every sample lies on one cubic: central differences are exact to O(h²).
        ok = np.min(np.abs(breaks - t[:, None]), axis=1) > 2 * h
        lo, mid, hi = traj.sample(t - h), traj.sample(t), traj.sample(t + h)
        fd = (hi[:, :3] - lo[:, :3]) / (2 * h)
        np.testing.assert_allclose(fd[:, 0], mid[:, 1], atol=1e-9)  # x is C²: fine everywhere
        np.testing.assert_allclose(fd[ok, 1], mid[ok, 2], atol=1e-8)
        np.testing.assert_allclose(fd[ok, 2], mid[ok, 3], atol=1e-6)


def test_reachable_velocity_inverts_the_acceleration_pulse() -> None:
    a, j = LIMITS.max_acceleration_m_per_s2, LIMITS.max_jerk_m_per_s3
    wide = SleeveLimits(10.0, a, j)  # velocity cap out of the way
    v = np.array([0.2 * a * a / j, a * a / j, 3 * a * a / j])
    pulse_time = np.where(v <= a * a / j, 2 * np.sqrt(v / j), v / a + a / j)
    np.testing.assert_allclose(reachable_velocity(v * pulse_time / 2, wide), v, rtol=1e-12)
    # Over that distance the time-optimal profile to (D, v, 0) is a pure acceleration pulse: no overshoot.
    d = v[2] * pulse_time[2] / 2
    durations, jerks, _ = SegmentPlanner(wide).segments((0.0, 0.0, 0.0), (d, v[2], 0.0))
    traj = SleeveTrajectory(np.zeros(1), np.zeros((1, 3)), durations[None], jerks[None])
    np.testing.assert_allclose(traj.sample(traj.end_time_s)[0, :3], [d, v[2], 0.0], rtol=1e-9, atol=1e-12)
    _, samples = _dense(traj)
    assert np.max(samples[:, 0, 1]) <= v[2] * (1 + 1e-9)


def test_vectorized_sampling_equals_per_sim_sampling() -> None:
    rng = np.random.default_rng(4)
    n = 6
    x0 = rng.uniform(-0.002, 0.0, n)
    x_end = x0 + rng.uniform(0.001, 0.007, n)
    start = rng.uniform(0.0, 0.1, n)
    duration = plan_move(x0, x_end, limits=LIMITS).duration_s * rng.uniform(1.0, 2.0, n)
    batch = plan_move(x0, x_end, limits=LIMITS, duration=duration, start_time_s=start)
    singles = [plan_move(x0[i], x_end[i], limits=LIMITS, duration=duration[i], start_time_s=start[i])
               for i in range(n)]
    for _ in range(50):
        t = rng.uniform(-0.1, 1.0, n)  # each simulation at its own time, before, during and after its motion
        expected = np.concatenate([s.sample(t[i:i + 1]) for i, s in enumerate(singles)])
        np.testing.assert_array_equal(batch.sample(t), expected)


def test_holds_boundary_states_outside_its_time_span() -> None:
    traj = plan_move(np.array([0.001]), np.array([0.004]), limits=LIMITS, start_time_s=np.array([1.0]))
    np.testing.assert_array_equal(traj.sample(np.array([0.0]))[0], [0.001, 0.0, 0.0, 0.0])
    after = traj.sample(traj.end_time_s + 5.0)[0]
    np.testing.assert_allclose(after, [0.004, 0.0, 0.0, 0.0], atol=1e-12)
    assert after[3] == 0.0


def test_bad_trajectory_input_raises() -> None:
    with pytest.raises(ParameterError, match="x1"):
        plan_move(0.0, np.nan, limits=LIMITS)
    with pytest.raises(ParameterError, match="broadcast"):
        plan_move(np.zeros(2), np.zeros(3), limits=LIMITS)
    with pytest.raises(ParameterError, match="durations_s"):
        SleeveTrajectory(np.zeros(1), np.zeros((1, 3)), -np.ones((1, 2)), np.zeros((1, 2)))
    traj = plan_move(np.zeros(2), np.ones(2) * 0.001, limits=LIMITS)
    with pytest.raises(ParameterError, match="t has shape"):
        traj.sample(np.zeros(3))


def _reference_sample(traj: SleeveTrajectory, t: np.ndarray) -> np.ndarray:
    """Sampling written plainly: the active segment's start state integrated with _integrate, held before and
    after."""
    ends = np.cumsum(traj.durations_s, axis=1)
    states = np.empty((traj.nsim, ends.shape[1] + 1, 3))
    states[:, 0] = traj.start_state
    for k in range(ends.shape[1]):
        states[:, k + 1] = _integrate(states[:, k], traj.jerks_m_per_s3[:, k], traj.durations_s[:, k])
    tau = t - traj.start_time_s
    rows = np.arange(traj.nsim)
    idx = np.minimum(np.sum(ends <= tau[:, None], axis=1), ends.shape[1] - 1)
    local = tau - (ends[rows, idx] - traj.durations_s[rows, idx])
    out = np.empty((traj.nsim, 4))
    out[:, :3] = _integrate(states[rows, idx], traj.jerks_m_per_s3[rows, idx], local)
    out[:, 3] = traj.jerks_m_per_s3[rows, idx]
    before, after = tau < 0, tau >= ends[:, -1]
    out[before, :3] = states[before, 0]
    out[after, :3] = states[after, -1]
    out[before | after, 3] = 0.0
    return out


def test_sampling_is_bit_for_bit_the_plain_formula():
    """sample() reads a segment's start state, start time and jerk from one precomputed row; the numbers stay
    those of integrating the segment's start state, before, inside and after every trajectory."""
    rng = np.random.default_rng(11)
    n = 40
    x0 = rng.uniform(-X_END, X_END, n)
    x0[::7] = -0.0
    traj = plan_move(x0, rng.uniform(-X_END, X_END, n), limits=LIMITS, start_time_s=rng.uniform(0, 0.05, n))
    end = traj.end_time_s.max()
    for t in [*np.linspace(-0.01, end + 0.01, 200), *traj.end_time_s[:5], *traj.start_time_s[:5]]:
        times = np.full(n, t) + rng.uniform(-1e-3, 1e-3, n) * (rng.uniform(size=n) < 0.5)
        assert np.array_equal(traj.sample(times), _reference_sample(traj, times))


def test_sampling_again_at_the_same_times_gives_the_same_numbers():
    """sample() keeps its last result for a second request at the same times (the strategy and the tracker ask in
    one tick); a caller changing the array it got changes neither that nor the next answer."""
    rng = np.random.default_rng(12)
    n = 16
    traj = plan_move(rng.uniform(-X_END, X_END, n), rng.uniform(-X_END, X_END, n), limits=LIMITS,
                     start_time_s=rng.uniform(0, 0.05, n))
    for t in np.linspace(-0.01, traj.end_time_s.max() + 0.01, 30):
        times = np.full(n, t) + rng.uniform(-1e-3, 1e-3, n)
        first = traj.sample(times)
        want = first.copy()
        first[:] = np.nan
        again = traj.sample(times.copy())
        assert np.array_equal(again, want) and np.array_equal(want, _reference_sample(traj, times))
        again[:] = np.nan
        assert np.array_equal(traj.sample(times), want)


def test_a_kept_sample_does_not_answer_times_of_another_shape():
    """The last result is reused only for times of the batch's shape: a scalar or a (2, 2) array with the same
    bytes is refused, as on a fresh trajectory."""
    one = plan_move(np.zeros(1), np.full(1, X_END), limits=LIMITS)
    one.sample(np.array([0.003]))
    with pytest.raises(ParameterError, match="shape"):
        one.sample(0.003)
    four = plan_move(np.zeros(4), np.full(4, X_END), limits=LIMITS)
    four.sample(np.full(4, 0.003))
    for t in (np.full((2, 2), 0.003), np.full((4, 1), 0.003)):
        with pytest.raises(ParameterError, match="shape"):
            four.sample(t)
