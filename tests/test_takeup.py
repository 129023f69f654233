"""Backlash take-up (closing-speed loop) and the active strategy's robustness pieces: the fitted motor lag in the
alignment, and a re-timing the planner cannot meet failing only its own simulation."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nsamt_mj import geometry, tooth_contact
from nsamt_mj.controllers.alignment import AlignmentController
from nsamt_mj.controllers.bang_bang import alignment_error
from nsamt_mj.controllers.sequencer import ShiftDirection, ShiftPhase, ShiftSequencer
from nsamt_mj.controllers.strategy import ShiftGeometry
from nsamt_mj.controllers.takeup import BacklashTakeup, closing_speed_rad_per_s
from nsamt_mj.errors import InfeasibleRequestError, ParameterError
from nsamt_mj.params import Params

GAIN = 1.0 / (1.5 * 0.0457)  # g = 1/(i·J_in) [1/(kg·m²)]
DT = 1e-3
FLANK = -0.056


def test_closing_speed_is_the_braking_curve():
    gap = np.array([-1e-3, 0.0, 1e-3, 0.002, 1.0])
    v = closing_speed_rad_per_s(gap, max_speed=1.5, decel=300.0, contact_speed=0.1)
    np.testing.assert_allclose(v[:2], 0.1)
    np.testing.assert_allclose(v[2:4], 0.1 + np.sqrt(2 * 300.0 * gap[2:4]))
    assert v[4] == 1.5
    assert np.all(np.diff(v) >= 0)


def _take_up(lag_s: float, lead_s: float, gap0: float, omega0: float = 0.0, d_f: float = -2.0):
    """The take-up on a ring with a first-order torque lag (exact per step), until contact: its speed then."""
    tu = BacklashTakeup(GAIN, 60.0, FLANK)
    theta, omega, torque = np.array([FLANK + gap0]), np.array([omega0]), np.zeros(1)
    tu.start(np.ones(1, bool), omega)
    h = 1e-5
    for k in range(int(0.3 / DT)):
        demand = tu.command(omega, theta, np.full(1, d_f), dt=DT, lead_s=lead_s)
        assert np.all(np.abs(demand) <= 60.0 + 1e-9)
        for _ in range(int(DT / h)):
            torque = demand + (torque - demand) * math.exp(-h / lag_s)
            omega = omega + (-GAIN * torque + d_f) * h
            theta = theta + omega * h
            if theta[0] <= FLANK:
                return float(omega[0]), k * DT
    raise AssertionError("the take-up never reached the flank")


@pytest.mark.parametrize("lag_s", [0.002, 0.004, 0.006, 0.008])
@pytest.mark.parametrize("gap0", [0.003, 0.05, 0.112])
def test_take_up_meets_the_flank_slowly_whatever_the_lag(lag_s, gap0):
    """Told the lag (the estimator's fit), the ring meets the flank at about the contact speed, within 125 ms."""
    speed, t = _take_up(lag_s, lag_s + DT, gap0)
    assert -0.35 < speed < 0.0
    assert t < 0.125


@pytest.mark.parametrize("lag_s", [0.002, 0.008])
def test_a_hold_stops_the_ring_short_of_the_flank(lag_s):
    """With a hold the ring comes to rest between the flank and the hold, never touching the flank; let go, it lands
    at about the contact speed as before."""
    hold = 1e-3
    tu = BacklashTakeup(GAIN, 60.0, FLANK)
    theta, omega, torque = np.array([FLANK + 0.05]), np.zeros(1), np.zeros(1)
    tu.start(np.ones(1, bool), omega)
    h = 1e-5
    for k in range(int(0.3 / DT)):
        held = k * DT < 0.2
        demand = tu.command(omega, theta, np.full(1, -2.0), dt=DT, lead_s=lag_s + DT, hold_rad=hold if held else 0.0)
        for _ in range(int(DT / h)):
            torque = demand + (torque - demand) * math.exp(-h / lag_s)
            omega = omega + (-GAIN * torque - 2.0) * h
            theta = theta + omega * h
            if theta[0] <= FLANK:
                assert not held, "the held ring touched the flank"
                assert -0.35 < omega[0] < 0.0
                return
        if k * DT > 0.15 and held:
            assert FLANK < theta[0] <= FLANK + hold + 1e-4 and abs(omega[0]) < 0.05, (theta[0] - FLANK, omega[0])
    raise AssertionError("the let-go take-up never reached the flank")


def test_a_zero_hold_is_the_law_bit_for_bit():
    """Rows without a hold follow the law bit for bit, also in a batch whose other rows are held (as the active
    strategy holds only the sleeves still in the lead-in); a held row follows the law's braking curve ended h short
    of the flank with the reference at rest there (the law with the flank moved by h and no contact speed)."""
    rng = np.random.default_rng(3)
    n, lead, hold = 64, 0.004, 1e-3
    d_omega, d_f = rng.normal(0, 2, n), rng.normal(0, 5, n)
    # predicted gaps from inside the hold to the curve's top speed (1.5 rad/s at 3.75 mrad) and beyond
    gap = np.concatenate([rng.uniform(-2e-3, 3e-3, n // 2), rng.uniform(-0.01, 0.1, n - n // 2)])
    theta = FLANK + gap - d_omega * lead
    held = np.arange(n) % 2 == 1
    assert np.any(held & (gap < hold)) and np.any(held & (gap > hold)) and np.any(~held & (gap < 0.0))
    law, zero, mixed = (BacklashTakeup(GAIN, 60.0, FLANK) for _ in range(3))
    moved = BacklashTakeup(GAIN, 60.0, FLANK + hold, contact_speed_rad_per_s=1e-300)  # > 0 as it must be; adds 0
    for tu in (law, zero, mixed, moved):
        tu.start(np.ones(n, bool), d_omega)
    for _ in range(5):
        want = law.command(d_omega, theta, d_f, dt=DT, lead_s=lead)
        np.testing.assert_array_equal(zero.command(d_omega, theta, d_f, dt=DT, lead_s=lead, hold_rad=np.zeros(n)),
                                      want)
        got = mixed.command(d_omega, theta, d_f, dt=DT, lead_s=lead, hold_rad=np.where(held, hold, 0.0))
        np.testing.assert_array_equal(got[~held], want[~held])
        np.testing.assert_allclose(got[held], moved.command(d_omega, theta, d_f, dt=DT, lead_s=lead)[held],
                                   rtol=1e-12, atol=1e-9)
        assert np.any(got[held] != want[held])  # the hold acts (where the reference's rate is not at its bound)
        ref = mixed.reference_speed_rad_per_s
        np.testing.assert_array_equal(ref[~held], law.reference_speed_rad_per_s[~held])


def _engage_through_the_lead_in(lead_in_ticks: int):
    """An active sequencer's take-up from 30 mrad short of the flank on an exact lagged ring (the motor's nominal
    lag) while the sleeve moves at an even speed from the flanks' overlap to ``engaged_m`` in ``lead_in_ticks``
    ticks and then stays there: per tick, whether the sleeve is past the lead-in, the gap to the flank [rad] and
    Δω [rad/s] at the tick's end, and whether the take-up is done (the torque recovery may start)."""
    from nsamt_mj.controllers.strategy import ShiftTick

    p = Params()
    seq = ShiftSequencer(p, 1, "active")
    seq.tracker.reset(np.full(1, -3.5e-3 / p.shift_actuator.finger_length_m), 0.0)
    strategy, geo = seq.strategy_impl, seq.strategy_impl.geo
    flank = -geometry.engagement_half_window_rad(p.teeth)
    g, lag = geo.accel_gain, p.drive_motor.torque_time_constant_s
    dt, h, d_f = p.simulation.control_period_s, 1e-5, -2.4
    theta, omega, torque, t0 = flank + 0.03, 0.0, 0.0, 0.2

    def tick(t, xi):
        return ShiftTick(t=np.full(1, t), xi=np.full(1, xi), d_omega=np.full(1, omega), d_theta=np.full(1, theta),
                         d_f=np.full(1, d_f), delivered_torque_n_m=np.full(1, torque))

    strategy.start_synchronize(np.ones(1, bool), tick(t0, geo.flanks_m))
    seq.machine.enter(np.ones(1, bool), ShiftPhase.ENGAGE, np.full(1, t0))
    rows = []
    for k in range(lead_in_ticks + 30):
        xi = geo.engaged_m if k >= lead_in_ticks else geo.flanks_m + (geo.engaged_m - geo.flanks_m) * k / lead_in_ticks
        demand = float(strategy.drive_torque(tick(t0 + k * dt, xi), np.zeros(1))[0])
        done = bool(strategy.ready_to_recover()[0])
        for _ in range(round(dt / h)):
            torque = demand + (torque - demand) * math.exp(-h / lag)
            omega += (-g * torque + d_f) * h
            theta += omega * h
        rows.append((xi >= geo.engaged_m, theta - flank, omega, done))
    return rows


def test_the_take_up_lands_once_the_sleeve_is_past_the_lead_in():
    """The active strategy holds the take-up short of the flank until the sleeve reaches ``engaged_m`` (the ring at
    rest there, the take-up not done), then lets it land at about the contact speed: ``engaged_m`` is where the ring
    teeth's lead-in runs out to the flanks (its depth below the chamfer's base, travelled from the flanks'
    overlap)."""
    from nsamt_mj.controllers.active import TAKEUP_LEAD_IN_HOLD_RAD

    p = Params()
    z_lead, _, z_base = tooth_contact.lead_in_levels_m(p.teeth)
    lead_in_end_m = geometry.axial_layout(p.teeth).flanks_overlap_m + (z_base - z_lead)
    for direction in ShiftDirection:
        assert ShiftGeometry.of(p, direction).engaged_m == pytest.approx(lead_in_end_m, abs=1e-12)
    lead_in_ticks = 60  # longer than the take-up needs to cross 30 mrad (≈ 25 ms), shorter than its time-out
    rows = _engage_through_the_lead_in(lead_in_ticks)
    in_lead_in = [r for r in rows if not r[0]]
    assert len(in_lead_in) == lead_in_ticks
    assert all(gap > 0.0 and not done for _, gap, _, done in in_lead_in), "landed in the lead-in"
    _, gap, omega, _ = in_lead_in[-1]
    assert 0.0 < gap <= TAKEUP_LEAD_IN_HOLD_RAD + 1e-4 and abs(omega) < 0.05  # at rest at the hold
    past = rows[lead_in_ticks:]
    assert past[0][3], "the take-up is not done as the sleeve leaves the lead-in"
    landing = next((r for r in past if r[1] <= 0.0), None)
    assert landing is not None, "the take-up never landed past the lead-in"
    assert -0.35 < landing[2] < 0.0  # meets the flank at about the contact speed


def test_take_up_rejects_bad_parameters():
    with pytest.raises(ParameterError, match="torque_limit_n_m"):
        BacklashTakeup(GAIN, 0.0, FLANK)
    with pytest.raises(ParameterError, match="before start"):
        BacklashTakeup(GAIN, 10.0, FLANK).command(np.zeros(1), np.zeros(1), np.zeros(1), dt=DT)


def _aligned_arrival(plant_lag_s: float, told_lag_s: float | None, measured_torque: bool) -> tuple[float, float]:
    """Closed loop of the alignment on an exact lagged plant: |Δω| and |alignment error| at the planned arrival."""
    pitch = 2 * math.pi / 24
    ctl = AlignmentController(GAIN, 250.0, DT, 1, pitch_rad=pitch, theta_aligned_rad=0.0,
                              torque_time_constant_s=0.002)
    if told_lag_s is not None:
        ctl.set_torque_time_constant(told_lag_s)
    omega, theta, torque = np.array([-60.0]), np.array([0.3]), np.zeros(1)
    t_arr = float(ctl.earliest_arrival(0.0, omega, theta, 0.0)[0]) + 0.03
    ctl.plan(0.0, t_arr)
    h = 1e-5
    for k in range(round(t_arr / DT)):
        demand = ctl.command(k * DT, omega, theta, 0.0, delivered_torque_n_m=torque if measured_torque else None)
        for _ in range(int(DT / h)):
            torque = demand + (torque - demand) * math.exp(-h / plant_lag_s)
            omega = omega - GAIN * torque * h
            theta = theta + omega * h
    return abs(float(omega[0])), abs(float(alignment_error(theta, 0.0, pitch)[0]))


def test_alignment_with_the_measured_torque_and_fitted_lag_arrives_on_a_late_motor():
    """A motor 3× later than nominal: the open-loop lag model arrives with Δω of rad/s, the measured torque with
    the fitted lag at rest and in the gap's centre."""
    blind_omega, _ = _aligned_arrival(0.006, None, False)
    omega, error = _aligned_arrival(0.006, 0.006, True)
    assert blind_omega > 1.0
    assert omega < 0.3 and error < 0.005


def test_set_torque_time_constant_checks_its_argument():
    ctl = AlignmentController(GAIN, 250.0, DT, 2, pitch_rad=0.26, theta_aligned_rad=0.0, torque_time_constant_s=0.002)
    with pytest.raises(ParameterError, match="tau_s"):
        ctl.set_torque_time_constant(np.array([0.002, -1.0]))
    ctl.set_torque_time_constant(np.array([0.002, 0.004]))
    np.testing.assert_allclose(ctl.torque_lag_s, [0.002, 0.004])


def test_a_retiming_the_planner_cannot_meet_fails_only_its_simulation():
    p = Params()
    seq = ShiftSequencer(p, 3, "active")
    seq.tracker.reset(np.full(3, -3.5e-3 / p.shift_actuator.finger_length_m), 0.0)  # still in the old gear
    strategy = seq.strategy_impl
    strategy.arrival_s[:] = 0.2
    original = strategy.planner.plan

    def plan(start, t0, arrival, direction):
        if np.any(arrival > 100.0):
            raise InfeasibleRequestError("arrival_s = 123 s is out of reach")
        return original(start, t0, arrival, direction)

    strategy.planner.plan = plan
    t = np.full(3, 0.05)
    late = np.ones(3, bool)
    strategy._stretch_online(late, t, np.array([0.25, 123.0, 0.26]))
    assert seq.phase[1] == ShiftPhase.FAILED and "cannot be re-timed" in seq.failure[1]
    assert seq.phase[0] != ShiftPhase.FAILED and seq.phase[2] != ShiftPhase.FAILED
    assert strategy.arrival_s[0] > 0.25 and strategy.arrival_s[2] > 0.26


def _disengaging(nsim: int, *, d_omega: float = -65.0, theta_std_rad: float = 3e-4):
    """An active sequencer whose sleeves have just been planned out of the old gear (1→2 at the defaults)."""
    from nsamt_mj.controllers.strategy import ShiftTick

    p = Params()
    seq = ShiftSequencer(p, nsim, "active")
    x0 = -3.5e-3
    seq.tracker.reset(np.full(nsim, x0 / p.shift_actuator.finger_length_m), 0.0)
    strategy = seq.strategy_impl
    strategy.set_estimate_uncertainty(np.full(nsim, theta_std_rad), np.full(nsim, 0.25))

    def tick(t: float, w: float) -> ShiftTick:
        return ShiftTick(t=np.full(nsim, t), xi=np.full(nsim, x0), d_omega=np.full(nsim, w),
                         d_theta=np.linspace(0.0, 0.25, nsim), d_f=np.full(nsim, -2.4),
                         delivered_torque_n_m=np.zeros(nsim))

    # as the sequencer at the shift command: the torque ramp starts and the sleeve is planned with it
    seq.machine.enter(np.ones(nsim, bool), ShiftPhase.TORQUE_REDUCTION, np.full(nsim, 0.02))
    strategy.start_disengage(np.ones(nsim, bool), tick(0.02, d_omega))
    return seq, strategy, tick


def test_the_plan_is_stretched_while_the_sleeve_is_in_the_old_gear_when_the_motor_needs_more():
    """Δω swings while the sleeve is still in the old gear: a plan made for −65 rad/s is made again, before the old
    ring is cleared, for the −75 rad/s seen 5 ms later, and then leaves the motor its earliest alignment plus the
    margin."""
    seq, strategy, tick = _disengaging(3)
    first = strategy.arrival_s.copy()
    later = tick(0.025, -75.0)
    strategy._recheck_disengage(later)
    assert np.all(strategy.arrival_s > first + 1e-3)
    need = strategy._need_s(later, np.arange(3), strategy._clear_s)
    assert np.all(strategy.arrival_s >= need - 1e-9)
    assert np.all(seq.phase == ShiftPhase.TORQUE_REDUCTION)


def test_the_arrival_margin_grows_with_the_estimates_uncertainty():
    _, sure, _ = _disengaging(1, theta_std_rad=1e-4)
    _, unsure, _ = _disengaging(1, theta_std_rad=5e-3)
    ids = np.arange(1)
    assert unsure._margin_s(ids)[0] > sure._margin_s(ids)[0] + 1e-3


def test_a_shift_whose_angle_estimate_is_too_uncertain_is_refused_in_gear():
    """3σ of Δθ beyond half of the half window: refused before the sleeve leaves the gear, with the reason."""
    seq, _, _ = _disengaging(1, theta_std_rad=0.02)
    assert seq.phase[0] == ShiftPhase.FAILED
    assert "angle estimate" in seq.failure[0] and "stays in gear" in seq.failure[0]


def test_a_sleeve_in_neutral_waits_before_the_tips_when_the_angle_estimate_degrades():
    """The estimate's 3σ Δθ band grows past the window while the motor synchronises: the sleeve stops short of the
    tips instead of pushing into a tooth it cannot locate, and the shift fails (the sleeve in neutral) when the
    estimate does not come back."""
    from nsamt_mj.controllers.active import WAIT_BEFORE_TIPS_M, WAIT_TIMEOUT_S

    seq, strategy, tick = _disengaging(2)
    t_sync = 0.16  # the sleeve moves towards neutral, still far enough from the tips to stop
    seq.machine.enter(np.ones(2, bool), ShiftPhase.SYNCHRONIZE, np.full(2, t_sync))
    strategy.set_estimate_uncertainty(np.array([3e-4, 0.02]), np.full(2, 0.25))
    strategy._wait_for_the_estimate(tick(t_sync, -10.0))
    assert np.isnan(strategy._waiting_since[0]) and strategy._waiting_since[1] == t_sync
    s = strategy.geo.direction.sign
    late = t_sync + 0.5  # after the stop (the trajectory holds its end)
    xi = s * seq.tracker.trajectory.sample(np.full(2, late))[1, 0]
    assert xi == pytest.approx(strategy.geo.tips_m - WAIT_BEFORE_TIPS_M, abs=1e-7)  # stopped short of the tips
    strategy._wait_for_the_estimate(tick(t_sync + WAIT_TIMEOUT_S + 0.002, 0.0))
    assert seq.phase[1] == ShiftPhase.FAILED and "stayed too uncertain" in seq.failure[1]
    assert seq.phase[0] == ShiftPhase.SYNCHRONIZE
