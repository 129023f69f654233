"""Active angle alignment: analytic references for the bang-bang time-optimal and fixed-time plans, and the
controller in closed loop."""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import OptimizeResult, linprog

from nsamt_mj.controllers import bang_bang
from nsamt_mj.controllers.alignment import AlignmentController, AlignmentMode
from nsamt_mj.controllers.bang_bang import (
    BangBangProfile,
    alignment_error,
    best_gap,
    earliest_arrival,
    fixed_time_to_target,
    min_time_to_target,
    plan_fixed_time,
    profile_accel,
    profile_state,
    wrap_angle,
)
from nsamt_mj.errors import NsamtError, ParameterError

PITCH = 2 * math.pi / 24  # N = 24 teeth: 15°
GAIN = 1.0 / (1.5 * 0.051)  # g = 1/(i·J) [1/(kg·m²)]
T_MAX = 200.0  # [N·m]
U = GAIN * T_MAX  # [rad/s²]
LAG = 0.002  # [s]
DT = 1e-3  # [s]
DISTURBANCE = -20.0 / 8.4  # road load on the vehicle inertia [rad/s²]


def _random_states(seed: int, n: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return rng.uniform(-120.0, 120.0, n), rng.uniform(-0.5, 0.5, n)


def _rk4_profile(profile: BangBangProfile, v0: float, x0: float, t_end: float, n: int = 2000) -> tuple[float, float]:
    """Independent RK4 integration of the double integrator, split at the switch (u is smooth on each piece)."""
    v, x = v0, x0
    edges = [0.0, float(profile.switch_time_s), float(profile.end_time_s), t_end]
    for a, b in itertools.pairwise(edges):
        if b <= a:
            continue
        u = float(profile_accel(profile, 0.5 * (a + b)))
        h = (b - a) / n
        for _ in range(n):
            k1 = (u, v)
            k2 = (u, v + 0.5 * h * k1[0])
            k3 = (u, v + 0.5 * h * k2[0])
            k4 = (u, v + h * k3[0])
            v, x = (v + h * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]) / 6,
                    x + h * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]) / 6)
    return v, x


def _lp(v0: float, x0: float, horizon: float, n: int, accel: float | None) -> OptimizeResult:
    """Zero-order-hold transfer to (0, 0) in ``horizon`` with n steps, exactly discretised, as a linear program.

    accel given: feasibility with |u| ≤ accel. accel None: minimise the peak |u| (``fun``, [rad/s²]). Variables are
    u/U and the rows are scaled to the state's size, so the program is well conditioned.
    """
    h = horizon / n
    k = np.arange(n)
    a_eq = np.vstack([np.full(n, h * U / 100.0), h * h * (n - k - 0.5) * U])
    b_eq = np.array([-v0 / 100.0, -x0 - v0 * horizon])
    if accel is not None:
        return linprog(np.zeros(n), A_eq=a_eq, b_eq=b_eq, bounds=[(-accel / U, accel / U)] * n, method="highs")
    eye = np.eye(n)
    a_ub = np.block([[eye, -np.ones((n, 1))], [-eye, -np.ones((n, 1))]])
    c = np.zeros(n + 1)
    c[-1] = U
    return linprog(c, A_ub=a_ub, b_ub=np.zeros(2 * n), A_eq=np.hstack([a_eq, np.zeros((2, 1))]), b_eq=b_eq,
                   bounds=[(None, None)] * n + [(0, None)], method="highs")


# ------------------------------------------------------------------------------------------------------------------
# wrapping


def test_wrap_angle_pitch_boundaries():
    half = PITCH / 2
    assert wrap_angle(half, PITCH) == -half  # the interval is [−p/2, p/2)
    assert wrap_angle(-half, PITCH) == -half
    below = np.nextafter(half, 0.0)
    assert wrap_angle(below, PITCH) == below
    above = np.nextafter(half, 1.0)
    assert wrap_angle(above, PITCH) == above - PITCH
    assert wrap_angle(above, PITCH) >= -half
    under = np.nextafter(-half, -1.0)
    assert wrap_angle(under, PITCH) == under + PITCH
    assert wrap_angle(under, PITCH) < half
    assert wrap_angle(0.0, PITCH) == 0.0
    assert wrap_angle(-0.3 * PITCH, PITCH) == pytest.approx(-0.3 * PITCH, abs=1e-16)
    assert wrap_angle(-0.7 * PITCH, PITCH) == pytest.approx(0.3 * PITCH, abs=1e-15)
    multiples = np.arange(-30, 31) * PITCH
    np.testing.assert_allclose(wrap_angle(multiples, PITCH), 0.0, atol=1e-13)
    odd_halves = (np.arange(-30, 31) + 0.5) * PITCH
    np.testing.assert_allclose(np.abs(wrap_angle(odd_halves, PITCH)), half, atol=1e-13)


@given(st.floats(-1e3, 1e3), st.floats(1e-3, 2 * math.pi))
def test_wrap_angle_is_an_exact_representative(d, p):
    w = float(wrap_angle(d, p))
    assert -p / 2 <= w < p / 2
    turns = (Fraction(d) - Fraction(w)) / Fraction(p)
    assert turns.denominator == 1


def test_alignment_error_counts_from_the_gap_centre():
    aligned = PITCH / 2
    np.testing.assert_allclose(alignment_error(aligned + np.arange(-5, 6) * PITCH, aligned, PITCH), 0.0, atol=1e-13)
    assert alignment_error(aligned + 0.25 * PITCH, aligned, PITCH) == pytest.approx(0.25 * PITCH)
    assert alignment_error(aligned - 0.25 * PITCH - 7 * PITCH, aligned, PITCH) == pytest.approx(-0.25 * PITCH)
    assert alignment_error(aligned + 0.5 * PITCH, aligned, PITCH) == pytest.approx(-0.5 * PITCH)
    assert alignment_error(-1.0, aligned, PITCH) == pytest.approx(float(wrap_angle(-1.0 - aligned, PITCH)))


# ------------------------------------------------------------------------------------------------------------------
# time-optimal synchronisation


def test_min_time_analytic_cases():
    v0 = 80.0
    sol = min_time_to_target(v0, 0.0, U)  # overshoot and come back
    assert sol.time_s == pytest.approx((1 + math.sqrt(2)) * v0 / U)
    assert sol.switch_time_s == pytest.approx((1 + 1 / math.sqrt(2)) * v0 / U)
    assert sol.first_sign == -1
    sol = min_time_to_target(0.0, -0.1, U)  # from rest: accelerate half way, brake half way
    assert sol.time_s == pytest.approx(2 * math.sqrt(0.1 / U))
    assert sol.switch_time_s == pytest.approx(sol.time_s / 2)
    assert sol.first_sign == 1
    sol = min_time_to_target(-v0, v0**2 / (2 * U), U)  # on the switching curve: one arc
    assert sol.time_s == pytest.approx(v0 / U)
    assert sol.switch_time_s == pytest.approx(0.0, abs=1e-12) or sol.switch_time_s == pytest.approx(sol.time_s)
    sol = min_time_to_target(0.0, 0.0, U)
    assert sol.time_s == 0.0
    assert sol.first_sign == 0


def test_min_time_plan_is_bang_bang_with_one_switch_and_lands():
    v0, x0 = _random_states(1, 40)
    sol = min_time_to_target(v0, x0, U)
    prof = sol.profile(U)
    t = np.linspace(0.0, 1.0, 4001)[:, None] * sol.time_s
    u = profile_accel(prof, t[1:-1])
    np.testing.assert_allclose(np.abs(u), U)
    switches = np.count_nonzero(np.diff(np.sign(u), axis=0), axis=0)
    np.testing.assert_array_equal(switches, 1)
    assert np.all((sol.switch_time_s > 0) & (sol.switch_time_s < sol.time_s))
    v_end, x_end = profile_state(prof, v0, x0, sol.time_s)
    np.testing.assert_allclose(v_end, 0.0, atol=1e-9)
    np.testing.assert_allclose(x_end, 0.0, atol=1e-12)
    for i in range(3):
        one = BangBangProfile(*(f[i] for f in prof))
        v_rk, x_rk = _rk4_profile(one, v0[i], x0[i], float(sol.time_s[i]) * 1.1)
        assert abs(v_rk) < 1e-9
        assert abs(x_rk) < 1e-10


def test_min_time_matches_linear_programming():
    # A zero-order-hold control is a special measurable control, so no discrete transfer beats the continuous
    # minimum time; with 300 steps one reaches within 2 %.
    v0, x0 = _random_states(2, 6)
    sol = min_time_to_target(v0, x0, U)
    for v, x, t in zip(v0, x0, sol.time_s, strict=True):
        assert _lp(v, x, 0.999 * t, 300, U).status == 2
        assert _lp(v, x, 1.02 * t, 300, U).status == 0


def test_best_gap_matches_brute_force():
    v0, d0 = _random_states(3, 200)
    d0 = d0 * 20.0
    aligned = 0.3 * PITCH
    choice = best_gap(v0, d0, aligned, PITCH, U)
    ks = np.arange(-400, 401)[:, None]
    times = min_time_to_target(v0, d0 - (aligned + ks * PITCH), U).time_s
    np.testing.assert_allclose(choice.time_s, times.min(axis=0), rtol=1e-12)
    np.testing.assert_array_equal(choice.k, ks[times.argmin(axis=0), 0])
    np.testing.assert_allclose(choice.target_rad, aligned + choice.k * PITCH)
    np.testing.assert_array_equal(earliest_arrival(v0, d0, aligned, PITCH, U), choice.time_s)


def test_best_gap_at_the_pitch_boundaries():
    aligned = PITCH / 2
    for v in (60.0, -60.0):
        stop = v * abs(v) / (2 * U)
        # Stopping point exactly on a gap: a single braking arc.
        choice = best_gap(v, aligned + 3 * PITCH - stop, aligned, PITCH, U)
        assert choice.k == 3
        assert choice.time_s == pytest.approx(abs(v) / U)
        # Stopping point exactly between two gaps: the tie goes to the gap beyond it (no reversal).
        choice = best_gap(v, aligned + 3.5 * PITCH - stop, aligned, PITCH, U)
        assert choice.k == (4 if v > 0 else 3)
    # At rest the nearest gap wins, whichever side of ±p/2 the angle is.
    assert best_gap(0.0, aligned + 0.49 * PITCH, aligned, PITCH, U).k == 0
    assert best_gap(0.0, aligned + 0.51 * PITCH, aligned, PITCH, U).k == 1
    assert best_gap(0.0, aligned - 0.51 * PITCH, aligned, PITCH, U).k == -1
    assert best_gap(0.0, aligned - 5 * PITCH, aligned, PITCH, U).k == -5


# ------------------------------------------------------------------------------------------------------------------
# fixed arrival time


def test_fixed_time_plan_lands_exactly_at_the_requested_time():
    v0, x0 = _random_states(4, 300)
    t_min = min_time_to_target(v0, x0, U).time_s
    tau = t_min * np.random.default_rng(5).uniform(1.0, 4.0, v0.shape)
    sol = fixed_time_to_target(v0, x0, tau, U)
    assert np.all(sol.feasible)
    np.testing.assert_allclose(sol.min_time_s, t_min)
    assert np.all(sol.profile.accel <= U * (1 + 1e-9))
    assert np.all((sol.profile.switch_time_s >= 0) & (sol.profile.switch_time_s <= tau))
    v_end, x_end = profile_state(sol.profile, v0, x0, tau)
    np.testing.assert_allclose(v_end, 0.0, atol=1e-9)
    np.testing.assert_allclose(x_end, 0.0, atol=1e-12)
    # The least peak A* is the amplitude whose minimum time is exactly τ ...
    np.testing.assert_allclose(min_time_to_target(v0, x0, sol.profile.accel).time_s, tau, rtol=1e-9)
    # ... so any smaller amplitude arrives late.
    assert np.all(min_time_to_target(v0, x0, 0.999 * sol.profile.accel).time_s > tau)
    one = BangBangProfile(*(f[0] for f in sol.profile))
    v_rk, x_rk = _rk4_profile(one, v0[0], x0[0], float(tau[0]))
    assert abs(v_rk) < 1e-9
    assert abs(x_rk) < 1e-10


def test_fixed_time_peak_matches_linear_programming():
    v0, x0 = _random_states(6, 5)
    tau = 2.0 * min_time_to_target(v0, x0, U).time_s
    sol = fixed_time_to_target(v0, x0, tau, U)
    for v, x, t, peak in zip(v0, x0, tau, sol.profile.accel, strict=True):
        lp = _lp(v, x, t, 400, None)
        assert lp.status == 0
        assert peak * (1 - 1e-6) <= lp.fun <= peak * 1.02


def test_fixed_time_reports_infeasible_requests():
    v0, x0 = _random_states(7, 50)
    t_min = min_time_to_target(v0, x0, U).time_s
    sol = fixed_time_to_target(v0, x0, 0.99 * t_min, U)
    assert not np.any(sol.feasible)
    assert np.all(sol.profile.accel > U)
    np.testing.assert_allclose(sol.min_time_s, t_min)
    assert np.all(fixed_time_to_target(v0, x0, t_min, U).feasible)  # the boundary itself is feasible
    zero = fixed_time_to_target([0.0, 1.0, 0.0], [0.0, 0.0, 1e-3], 0.0, U)
    np.testing.assert_array_equal(zero.feasible, [True, False, False])
    assert zero.profile.accel[0] == 0.0


def test_fixed_time_plan_is_continuous_in_the_state():
    # Across b = 2x + vτ = 0 the first sign flips, but then the first (or second) arc has vanishing length.
    v0, tau = 30.0, 0.05
    x0 = -v0 * tau / 2 + np.array([-1e-9, 0.0, 1e-9])
    sol = fixed_time_to_target(v0, x0, tau, U)
    np.testing.assert_allclose(sol.profile.accel, abs(v0) / tau, rtol=1e-6)
    assert sol.profile.first_sign[0] != sol.profile.first_sign[2]
    traj = np.array(profile_state(sol.profile, v0, x0, np.linspace(0, tau, 501)[:, None]))  # (2, 501, 3)
    np.testing.assert_allclose(traj[..., 0], traj[..., 1], atol=1e-6)
    np.testing.assert_allclose(traj[..., 2], traj[..., 1], atol=1e-6)


def test_plan_fixed_time_chooses_the_least_peak_gap():
    v0, d0 = _random_states(8, 200)
    d0 = d0 * 20.0
    aligned = 0.3 * PITCH
    tau = np.random.default_rng(9).uniform(0.0, 0.15, v0.shape)
    plan = plan_fixed_time(v0, d0, aligned, PITCH, tau, U)
    ks = np.arange(-400, 401)[:, None]
    peaks = fixed_time_to_target(v0, d0 - (aligned + ks * PITCH), tau, U).profile.accel
    np.testing.assert_allclose(plan.profile.accel, peaks.min(axis=0), rtol=1e-12)
    np.testing.assert_array_equal(plan.feasible, plan.profile.accel <= U * (1 + 1e-9))
    np.testing.assert_allclose(plan.earliest_time_s, earliest_arrival(v0, d0, aligned, PITCH, U))
    # Feasible exactly from the earliest arrival on, and never silently clipped below it.
    assert not np.any(plan_fixed_time(v0, d0, aligned, PITCH, plan.earliest_time_s * (1 - 1e-6), U).feasible)
    at = plan_fixed_time(v0, d0, aligned, PITCH, plan.earliest_time_s * (1 + 1e-6), U)
    assert np.all(at.feasible)
    v_end, x_end = profile_state(at.profile, v0, d0 - at.target_rad, plan.earliest_time_s * (1 + 1e-6))
    np.testing.assert_allclose(v_end, 0.0, atol=1e-8)
    np.testing.assert_allclose(x_end, 0.0, atol=1e-11)
    np.testing.assert_allclose(alignment_error(at.target_rad, aligned, PITCH), 0.0, atol=1e-12)


# ------------------------------------------------------------------------------------------------------------------
# online controller in closed loop


def _closed_loop(seed: int, nsim: int = 48, *, estimate: float = DISTURBANCE, wrap: bool = False,
                 slack_s: float = 0.05, early_fraction: float = 0.0, after_s: float = 0.06,
                 plant_gain: float = 1.0, known_gain: float = 1.0) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Double integrator with the torque lag and a constant disturbance, RK4 at 10 substeps per tick.

    Arrival: the controller's earliest arrival plus 0..slack_s (none for the first 4 simulations),
    shortened by early_fraction. The plant's torque is ``plant_gain`` times the delivered one, the controller is
    told ``known_gain``.
    """
    rng = np.random.default_rng(seed)
    v = rng.uniform(-120.0, 120.0, nsim)
    x = rng.uniform(0.0, 2 * math.pi, nsim)
    ctl = AlignmentController(GAIN, T_MAX, DT, nsim, pitch_rad=PITCH, theta_aligned_rad=PITCH / 2,
                              torque_time_constant_s=LAG)
    ctl.set_torque_gain(known_gain)
    slack = rng.uniform(0.0, slack_s, nsim)
    slack[:4] = 0.0
    t_arr = (ctl.earliest_arrival(0.0, v, x, estimate) + slack) * (1.0 - early_fraction)
    ctl.plan(0.0, t_arr)

    def rate(s, demand):
        return np.array([-GAIN * plant_gain * s[2] + DISTURBANCE, s[0], (demand - s[2]) / LAG])

    s = np.array([v, x, np.zeros(nsim)])
    h = DT / 10
    log: dict[str, list] = {k: [] for k in ("t", "omega", "theta", "error", "demand", "mode", "gap", "feasible",
                                            "earliest", "pred_omega", "pred_theta")}
    for i in range(round((t_arr.max() + after_s) / DT)):
        t = i * DT
        demand = ctl.command(t, s[0], wrap_angle(s[1], PITCH) if wrap else s[1], estimate)
        st_ = ctl.status
        for key, val in (("t", t), ("omega", s[0]), ("theta", s[1]), ("error", alignment_error(s[1], PITCH / 2, PITCH)),
                         ("demand", demand), ("mode", st_.mode), ("gap", st_.gap_index), ("feasible", st_.feasible),
                         ("earliest", st_.earliest_arrival_s), ("pred_omega", st_.predicted_omega_rad_per_s),
                         ("pred_theta", st_.predicted_delta_theta_rad)):
            log[key].append(np.array(val, copy=True))
        for _ in range(10):
            k1 = rate(s, demand)
            k2 = rate(s + 0.5 * h * k1, demand)
            k3 = rate(s + 0.5 * h * k2, demand)
            k4 = rate(s + h * k3, demand)
            s = s + h * (k1 + 2 * k2 + 2 * k3 + k4) / 6
    return t_arr, {k: np.array(v) for k, v in log.items()}


def _at_and_after_arrival(t_arr: np.ndarray, log: dict) -> np.ndarray:
    return log["t"][:, None] >= t_arr[None, :]


def test_closed_loop_arrives_aligned_and_holds():
    t_arr, log = _closed_loop(10)
    after = _at_and_after_arrival(t_arr, log)
    assert np.all(np.abs(log["omega"][after]) < 0.5)
    assert np.all(np.degrees(np.abs(log["error"][after])) < 0.2)
    assert np.all(np.abs(log["demand"]) <= T_MAX)
    assert not np.any(log["mode"] == AlignmentMode.LATE)
    assert np.all(log["mode"][after] == AlignmentMode.HOLD)
    assert np.all(log["gap"] == log["gap"][0])  # locked from the first tick
    # The one-step prediction through the lag model is exact for this plant (up to RK4 error).
    np.testing.assert_allclose(log["pred_omega"][:-1], log["omega"][1:], atol=1e-6)
    np.testing.assert_allclose(log["pred_theta"][:-1], log["theta"][1:], atol=1e-9)


def test_closed_loop_rejects_a_wrong_disturbance_estimate():
    t_arr, log = _closed_loop(11, estimate=0.0)
    after = _at_and_after_arrival(t_arr, log)
    assert np.all(np.abs(log["omega"][after]) < 0.5)
    assert np.all(np.degrees(np.abs(log["error"][after])) < 0.2)


def test_wrapped_and_continuous_angle_measurements_give_the_same_commands():
    _, cont = _closed_loop(12, nsim=8)
    _, wrapped = _closed_loop(12, nsim=8, wrap=True)
    np.testing.assert_allclose(wrapped["demand"], cont["demand"], atol=1e-6)


def test_late_arrival_is_reported_and_still_converges():
    t_arr, log = _closed_loop(13, nsim=8, slack_s=0.0, early_fraction=0.5, after_s=0.25)
    assert np.all(log["mode"][0] == AlignmentMode.LATE)
    assert not np.any(log["feasible"][0])
    assert np.all(log["earliest"][0] > t_arr)  # the caller is told how far to stretch the sleeve trajectory
    assert np.all(np.abs(log["demand"]) <= T_MAX)
    assert np.all(np.abs(log["omega"][-1]) < 0.5)
    assert np.all(np.degrees(np.abs(log["error"][-1])) < 0.2)
    assert np.all(log["mode"][-1] == AlignmentMode.HOLD)


@pytest.mark.parametrize("gain", [0.8, 1.25])
def test_closed_loop_with_the_motors_real_torque_gain(gain):
    """Told the motor's real gain, the controller plans for what that motor can do and meets the arrival on a
    plant 20 % weaker or 25 % stronger than nominal as on the nominal one; its one-step prediction stays exact."""
    t_arr, log = _closed_loop(14, nsim=16, plant_gain=gain, known_gain=gain)
    after = _at_and_after_arrival(t_arr, log)
    assert np.all(np.abs(log["omega"][after]) < 0.5)
    assert np.all(np.degrees(np.abs(log["error"][after])) < 0.2)
    # (the first four are planned at exactly their earliest arrival, where rounding may flip feasibility)
    assert not np.any(log["mode"][:, 4:] == AlignmentMode.LATE)
    assert np.all(np.abs(log["demand"]) <= T_MAX)
    np.testing.assert_allclose(log["pred_omega"][:-1], log["omega"][1:], atol=1e-6)


def test_a_weaker_motor_than_believed_runs_late():
    """Planned at the earliest arrival of a nominal motor, a motor 20 % weaker cannot meet it: the controller says
    so (LATE), as the shift's plan must then have left that reserve."""
    _, log = _closed_loop(14, nsim=16, slack_s=0.0, plant_gain=0.8)
    assert np.any(log["mode"][:, :4] == AlignmentMode.LATE)


def test_torque_gain_must_be_positive():
    ctl = AlignmentController(GAIN, T_MAX, DT, 2, pitch_rad=PITCH, theta_aligned_rad=0.0, torque_time_constant_s=LAG)
    with pytest.raises(ParameterError, match="gain"):
        ctl.set_torque_gain(np.array([1.0, 0.0]))


def test_gap_lock_does_not_flip_near_a_tie():
    nsim = 16
    ctl = AlignmentController(GAIN, T_MAX, DT, nsim, pitch_rad=PITCH, theta_aligned_rad=0.0,
                              torque_time_constant_s=LAG)
    tau = 0.1
    v = 40.0
    # Lag-free landing point d + vτ/2 exactly half way between gaps 10 and 11; the state is jittered every tick.
    t_end = tau + ctl.settle_time_s
    d = (10.5 * PITCH - v * tau / 2) - LAG * v
    ctl.plan(0.0, t_end)
    rng = np.random.default_rng(14)
    gaps = []
    for i in range(20):
        noise = rng.normal(0.0, 1e-4, nsim)
        ctl.command(i * 1e-6, v, d + noise + v * i * 1e-6, 0.0)
        gaps.append(ctl.status.gap_index.copy())
    gaps = np.array(gaps)
    assert set(np.unique(gaps)) <= {10, 11}
    assert np.all(gaps == gaps[0])
    # At a tie both gaps have the same peak; the controller prefers the one it reaches by braking from the first
    # tick (gap 10, short of the constant-deceleration landing point), so the jitter does not split the choice.
    assert set(np.unique(gaps[0])) == {10}


def test_first_command_brakes_when_a_braking_gap_is_feasible():
    # With time to spare, a synchronisation (the rings sweep several pitches before they meet) never starts with a
    # counter-torque spike that speeds the rings apart.
    rng = np.random.default_rng(3)
    nsim = 200
    ctl = AlignmentController(GAIN, T_MAX, DT, nsim, pitch_rad=PITCH, theta_aligned_rad=0.0,
                              torque_time_constant_s=LAG)
    omega = rng.choice([-1.0, 1.0], nsim) * rng.uniform(60.0, 120.0, nsim)
    theta = rng.uniform(-math.pi, math.pi, nsim)
    earliest = ctl.earliest_arrival(0.0, omega, theta, 0.0)
    ctl.plan(0.0, earliest + 0.01)
    torque = ctl.command(0.0, omega, theta, 0.0)
    assert np.all(torque * omega >= -1e-9)  # u = −g·T opposes Δω: |Δω| falls from the first tick


@settings(max_examples=60, deadline=None)
@given(
    gain=st.floats(1.0, 100.0), t_max=st.floats(1.0, 500.0), lag=st.floats(0.0, 0.01),
    teeth=st.integers(4, 60), aligned=st.floats(-10.0, 10.0), dt=st.floats(1e-4, 1e-2),
    seed=st.integers(0, 2**32 - 1), arrival=st.floats(0.0, 0.5), disturbance=st.floats(-1e4, 1e4),
)
def test_commands_are_finite_and_bounded(gain, t_max, lag, teeth, aligned, dt, seed, arrival, disturbance):
    nsim = 5
    rng = np.random.default_rng(seed)
    ctl = AlignmentController(gain, t_max, dt, nsim, pitch_rad=2 * math.pi / teeth, theta_aligned_rad=aligned,
                              torque_time_constant_s=lag, hold_bandwidth_rad_per_s=0.1 / dt)
    ctl.plan(0.0, arrival, initial_torque_n_m=rng.uniform(-t_max, t_max, nsim))
    t = 0.0
    for _ in range(12):
        omega = rng.uniform(-500, 500, nsim) * rng.choice([0.0, 1e-9, 1.0], nsim)
        theta = rng.uniform(-100, 100, nsim) * rng.choice([0.0, 1.0], nsim)
        df = disturbance * rng.choice([0.0, 1.0], nsim)
        demand = ctl.command(t, omega, theta, df)
        assert demand.shape == (nsim,)
        assert np.all(np.isfinite(demand))
        assert np.all(np.abs(demand) <= t_max)
        for field in ("predicted_omega_rad_per_s", "predicted_delta_theta_rad", "earliest_arrival_s",
                      "peak_accel_rad_per_s2"):
            assert np.all(np.isfinite(getattr(ctl.status, field)))
        t += rng.uniform(0.0, 3 * dt)


# ------------------------------------------------------------------------------------------------------------------
# bad input


@pytest.mark.parametrize(("kwargs", "name"), [
    ({"accel_gain": 0.0}, "accel_gain"), ({"torque_limit_n_m": -1.0}, "torque_limit_n_m"),
    ({"torque_time_constant_s": -1e-3}, "torque_time_constant_s"), ({"pitch_rad": 7.0}, "pitch_rad"),
    ({"theta_aligned_rad": math.nan}, "theta_aligned_rad"), ({"dt": 0.0}, "dt"), ({"nsim": 0}, "nsim"),
    ({"nsim": 2.0}, "nsim"), ({"hold_bandwidth_rad_per_s": 1e4}, "hold_bandwidth_rad_per_s"),
])
def test_bad_controller_parameters_name_the_argument(kwargs, name):
    args = {"accel_gain": GAIN, "torque_limit_n_m": T_MAX, "torque_time_constant_s": LAG, "pitch_rad": PITCH,
            "theta_aligned_rad": 0.0, "dt": DT, "nsim": 3} | kwargs
    with pytest.raises(ParameterError, match=name):
        AlignmentController(**args)


def test_bad_calls_raise():
    with pytest.raises(ParameterError, match="pitch"):
        wrap_angle(1.0, 0.0)
    with pytest.raises(ParameterError, match="accel_limit"):
        min_time_to_target(1.0, 1.0, -1.0)
    with pytest.raises(ParameterError, match="remaining_time"):
        fixed_time_to_target(1.0, 1.0, -0.1, U)
    with pytest.raises(ParameterError, match="omega0"):
        best_gap(math.inf, 0.0, 0.0, PITCH, U)
    ctl = AlignmentController(GAIN, T_MAX, DT, 3, pitch_rad=PITCH, theta_aligned_rad=0.0,
                              torque_time_constant_s=LAG)
    with pytest.raises(NsamtError, match="before plan"):
        ctl.command(0.0, 0.0, 0.0, 0.0)
    with pytest.raises(ParameterError, match="t_arrival"):
        ctl.plan(1.0, 0.5)
    with pytest.raises(ParameterError, match="shape"):
        ctl.plan(0.0, np.ones(4))
    with pytest.raises(ParameterError, match="initial_torque_n_m"):
        ctl.plan(0.0, 1.0, initial_torque_n_m=2 * T_MAX)
    ctl.plan(0.0, 1.0)
    with pytest.raises(ParameterError, match="omega"):
        ctl.command(0.0, [0.0, math.nan, 0.0], 0.0, 0.0)
    ctl.command(0.5, 0.0, 0.0, 0.0)
    with pytest.raises(ParameterError, match="t_now"):
        ctl.command(0.4, 0.0, 0.0, 0.0)


def test_release_and_partial_plans():
    ctl = AlignmentController(GAIN, T_MAX, DT, 3, pitch_rad=PITCH, theta_aligned_rad=0.0,
                              torque_time_constant_s=LAG)
    ctl.plan(0.0, 0.2, sims=np.array([True, False, True]))
    demand = ctl.command(0.0, 50.0, 0.1, 0.0)
    assert demand[1] == 0.0
    assert ctl.status.mode[1] == AlignmentMode.IDLE
    assert np.isnan(ctl.status.remaining_time_s[1])
    assert np.all(ctl.status.mode[[0, 2]] == AlignmentMode.FIXED_TIME)
    ctl.release(np.array([True, False, False]))
    ctl.command(DT, 50.0, 0.15, 0.0)
    np.testing.assert_array_equal(ctl.status.mode, [AlignmentMode.IDLE, AlignmentMode.IDLE,
                                                    AlignmentMode.FIXED_TIME])


def test_earliest_arrival_of_some_simulations_is_theirs_of_all_bit_for_bit():
    # A planner asks for the simulations it re-plans only; each is computed on its own, so the same bits as in the
    # whole batch: with lags, gains and a torque history (the lag model's decay) that differ per simulation.
    n = 64
    rng = np.random.default_rng(11)
    ctl = AlignmentController(GAIN, T_MAX, DT, n, pitch_rad=PITCH, theta_aligned_rad=PITCH / 2,
                              torque_time_constant_s=LAG, plan_torque_fraction=0.75, gain_reserve=0.95)
    ctl.set_torque_time_constant(rng.uniform(0.0, 4e-3, n))
    ctl.set_torque_gain(rng.uniform(0.7, 1.3, n))
    ctl.plan(0.0, 0.1, initial_torque_n_m=rng.uniform(-T_MAX, T_MAX, n))
    v, x = _random_states(12, n)
    ctl.command(0.0, v, x, DISTURBANCE, delivered_torque_n_m=rng.uniform(-T_MAX, T_MAX, n))
    t = rng.uniform(0.0, 0.02, n)
    v, x = _random_states(13, n)
    df = rng.uniform(-50.0, 50.0, n)
    whole = ctl.earliest_arrival(t, v, x, df)
    for ids in (np.arange(n), np.array([5]), np.array([63, 0, 17]), rng.permutation(n)[:40]):
        np.testing.assert_array_equal(ctl.earliest_arrival(t[ids], v[ids], x[ids], df[ids], sims=ids), whole[ids])
    assert ctl.earliest_arrival(t[:1], v[:1], x[:1], df[:1], sims=np.array([0])).shape == (1,)


def _plain_min_time_s(v, x, a):
    """The minimum time as first written (Eq. 20-22, its switch left out): the reference of the shared parts."""
    s = x + v * np.abs(v) / (2.0 * a)
    sign = -bang_bang._signed_sign(s, v)
    r = np.sqrt(np.maximum(0.5 * v * v - sign * a * x, 0.0))
    return np.maximum((2.0 * r - sign * v) / a, 0.0)


def _plain_best_gap(v, d, th, p, a):
    """The best gap as first written: each candidate gap's minimum time by its own call (the reference)."""
    q = d + v * np.abs(v) / (2.0 * a)
    k_lo = np.floor((q - th) / p)
    t_lo = _plain_min_time_s(v, d - (th + k_lo * p), a)
    t_hi = _plain_min_time_s(v, d - (th + (k_lo + 1) * p), a)
    hi = (t_hi < t_lo) | ((t_hi == t_lo) & (v >= 0))
    k = np.where(hi, k_lo + 1, k_lo)
    return k.astype(np.int64), th + k * p, np.where(hi, t_hi, t_lo)


def test_both_gaps_and_profiles_made_in_one_pass_are_the_plain_formulas_bit_for_bit():
    # The best gap's two candidates, a fixed-time solution's minimum time and the command's two least-peak profiles
    # are made in one pass over stacked arrays: the same operations on every element as one call each, so the same
    # bits, on random states, states at rest, on the switching curve, at gap centres and half a pitch off (ties),
    # with signed zeros.
    rng = np.random.default_rng(21)
    n = 400
    v, x = _random_states(22, n)
    v[:40], x[40:80] = 0.0, 0.0
    v[80:90], x[90:100] = -0.0, -0.0
    a = rng.uniform(10.0, 3e3, n)
    x[100:140] = -v[100:140] * np.abs(v[100:140]) / (2.0 * a[100:140])  # on the switching curve
    x[140:160] = PITCH / 2 + rng.integers(-3, 3, 20) * PITCH  # half a pitch from the gap centres at 0
    for th in (0.0, -0.0, PITCH / 2):
        th_a, p = np.full(n, th), np.full(n, PITCH)
        got = bang_bang._best_gap(v, x, th_a, p, a)
        for g, w in zip(got, _plain_best_gap(v, x, th_a, p, a), strict=True):
            assert g.dtype == w.dtype and g.tobytes() == w.tobytes()
    tau = rng.uniform(0.0, 0.05, n)
    tau[:20] = 0.0
    fixed = bang_bang._fixed_time(v, x, tau, a)
    assert fixed.min_time_s.tobytes() == _plain_min_time_s(v, x, a).tobytes()
    assert bang_bang._min_time(v, x, a).time_s.tobytes() == _plain_min_time_s(v, x, a).tobytes()
    targets = np.stack([x - PITCH, x + 0.3 * PITCH])
    pair, pair_feasible = bang_bang._least_peak(v, targets, tau, a)
    for row in range(2):
        one, feasible = bang_bang._least_peak(v, targets[row], tau, a)
        assert pair_feasible[row].tobytes() == feasible.tobytes()
        for field in ("first_sign", "accel", "switch_time_s"):
            assert getattr(pair, field)[row].tobytes() == getattr(one, field).tobytes()


@pytest.mark.parametrize("later", [False, True], ids=["none plans", "some plan a few ticks"])
def test_a_batch_without_fixed_time_plans_commands_its_rows_as_a_batch_with_them_bit_for_bit(later, monkeypatch):
    # Where no simulation applies a fixed-time plan (all at or past their plan's end, or idle) the command skips the
    # least-peak and fixed-time profiles, whose values only the rows before their plan's end use: the rows holding
    # in such a batch get the same bits as in a batch where other rows still plan, tick after tick (locked gaps,
    # the last tick of a plan, holding, late, idle). The least-peak gap's calls are counted: the holding batch
    # skips them in some commands (the branch under test) and the full batch makes them in every command.
    from nsamt_mj.controllers import alignment

    calls = [0]
    least_peak_gap = alignment._least_peak_gap

    def counted(*args, **kwargs):
        calls[0] += 1
        return least_peak_gap(*args, **kwargs)

    monkeypatch.setattr(alignment, "_least_peak_gap", counted)
    n = 24
    rng = np.random.default_rng(31)
    v, x = _random_states(32, n)
    v[::3] *= 0.01  # near rest: on schedule
    torque, lag = rng.uniform(-T_MAX, T_MAX, n), rng.uniform(0.0, 4e-3, n)
    # The first half plans for long; the others end their plans within the first tick (4 lags settle), hold, or
    # end them a few ticks later.
    arrival = np.where(np.arange(n) < n // 2, 0.5, np.maximum(4.0 * lag + rng.uniform(-2e-3, 0.9 * DT, n), 0.0))
    if later:
        arrival[n // 2:n // 2 + 3] = 4.0 * lag[n // 2:n // 2 + 3] + np.array([3.2e-3, 5.5e-3, 8.3e-3])
    idle = np.zeros(n, bool)
    idle[-2:] = True

    def controller(rows: np.ndarray) -> AlignmentController:
        ctl = AlignmentController(GAIN, T_MAX, DT, len(rows), pitch_rad=PITCH, theta_aligned_rad=PITCH / 2,
                                  torque_time_constant_s=LAG, plan_torque_fraction=0.75, gain_reserve=0.95)
        ctl.set_torque_time_constant(lag[rows])
        ctl.plan(0.0, arrival[rows], initial_torque_n_m=torque[rows], sims=~idle[rows])
        return ctl

    rows = np.arange(n // 2, n)
    both, holding = controller(np.arange(n)), controller(rows)
    skipped = planned = 0
    for k in range(30):
        t = k * DT
        w, th = v * (1.0 - k / 40), x + v * t
        before = calls[0]
        got = holding.command(t, w[rows], th[rows], DISTURBANCE)
        skipped += calls[0] == before
        before = calls[0]
        want = both.command(t, w, th, DISTURBANCE)
        planned += calls[0] > before
        assert got.tobytes() == want[rows].tobytes()
        for field in ("mode", "gap_index", "peak_accel_rad_per_s2", "feasible", "earliest_arrival_s",
                      "predicted_omega_rad_per_s", "predicted_delta_theta_rad", "torque_estimate_n_m"):
            assert getattr(holding.status, field).tobytes() == getattr(both.status, field)[rows].tobytes(), field
    assert (both.status.mode[: n // 2] == AlignmentMode.FIXED_TIME).any()
    assert {int(m) for m in holding.status.mode} >= {int(AlignmentMode.HOLD), int(AlignmentMode.IDLE)}
    assert skipped >= (15 if later else 25) and planned == 30, (skipped, planned)
