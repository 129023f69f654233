"""The full shift on the MuJoCo plant (ShiftSequencer through run_shift): active alignment engages without clash at
every initial angle, faster than the conventional strategy, whose clashes follow the geometric predicate; the phases
run in order; shifts the drive motor cannot synchronise in time are stretched or refused; the driveline invariants
hold in the traces; bad input is rejected.

Each strategy runs its 24 angles in one batch (one ``run_shift`` call), shared by the tests through module fixtures.
The TCU reads ideal sensors here (the exact state at each tick, through the estimator): these tests are about the
strategies; what realistic sensors change is ``tests/test_robustness.py``'s.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from nsamt_mj import geometry
from nsamt_mj.controllers.sequencer import ShiftDirection, ShiftPhase, ShiftSequencer, Strategy
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import Params
from nsamt_mj.shift import ShiftRun, run_shift
from nsamt_mj.sim import contact_wrench

P = Params().replace(sensors={"mode": "ideal"})
PITCH = geometry.pitch_rad(P.teeth)
LAYOUT = geometry.axial_layout(P.teeth)
N_ANGLES = 24
ANGLES = -PITCH / 2 + (np.arange(N_ANGLES) + 0.5) * PITCH / N_ANGLES
"""Initial relative angles sleeve − target ring, evenly over one tooth pitch (cell midpoints) [rad]."""
TICK_S = P.simulation.control_period_s
DT_S = P.simulation.timestep_s
SETTLE_S = 0.005
"""The initial state ties the rings rigidly to the rotor while the drive torque loads the old gear's flanks; the
soft gear-mesh equality then deflects under that load in the first ~3 ms, which is not a shift effect."""


@pytest.fixture(scope="module")
def active() -> ShiftRun:
    return run_shift(P, Strategy.ACTIVE, ANGLES)


class _TipsAndChamfers:
    """Observer: the largest axial force of ring 2 on the sleeve before the full-width flanks overlap, where only the
    tip lands and chamfers can touch (what a clash is made of) [N] (nsim,)."""

    def __init__(self, loop) -> None:
        self.index = loop.index
        self.peak_n = np.zeros(loop.nsim)

    def on_tick(self, record) -> None:
        axial, _ = contact_wrench(record.sensordata, self.index, 2)
        xi = record.qpos[:, :, self.index.qpos["sleeve"]]
        before = (xi >= 0.0) & (xi < LAYOUT.flanks_overlap_m) & record.active[:, None]
        self.peak_n = np.maximum(self.peak_n, np.where(before, axial, 0.0).max(axis=1))


@pytest.fixture(scope="module")
def conventional_observed() -> tuple[ShiftRun, _TipsAndChamfers]:
    made: list[_TipsAndChamfers] = []
    run = run_shift(P, Strategy.CONVENTIONAL, ANGLES,
                    observers=lambda loop: made.append(_TipsAndChamfers(loop)) or made)
    return run, made[0]


@pytest.fixture(scope="module")
def conventional(conventional_observed) -> ShiftRun:
    return conventional_observed[0]


# ----------------------------------------------------------------------------------------------- active vs conventional


def test_active_engages_every_angle_without_clash(active):
    m = active.metrics
    assert m.engaged.all(), m.failure_reason
    assert not m.failed.any(), m.failure_reason
    np.testing.assert_array_equal(m.clash_events, 0)
    assert not m.predicted_clash.any()
    assert np.all(m.shift_time_s <= 0.350), m.shift_time_s


def test_active_aligned_speed_and_angle_when_the_tips_met(active):
    m = active.metrics
    assert np.all(np.abs(m.tips_delta_omega_rad_per_s) < 0.5), m.tips_delta_omega_rad_per_s
    assert np.all(np.abs(np.degrees(m.tips_delta_theta_rad)) < 0.2), np.degrees(m.tips_delta_theta_rad)


def test_active_beats_conventional_on_force_and_time(active, conventional):
    a, c = active.metrics, conventional.metrics
    median = float(np.median(c.peak_axial_force_n))
    assert median > 100.0, "the conventional strategy must clash at most angles for the comparison to mean much"
    assert np.all(a.peak_axial_force_n <= 0.05 * median), (a.peak_axial_force_n, median)
    assert c.engaged.all()
    assert np.all(a.shift_time_s <= c.shift_time_s), (a.shift_time_s, c.shift_time_s)


def test_conventional_clashes_where_the_geometry_predicts(conventional_observed):
    conventional, tips = conventional_observed
    m = conventional.metrics
    clashed = m.clash_events > 0
    np.testing.assert_array_equal(clashed, m.predicted_clash)
    rate = clashed.mean()
    expected = 1.0 - geometry.engagement_probability(P.teeth)
    assert abs(rate - expected) <= 1 / N_ANGLES + 0.05, (rate, expected)
    # Speed was synchronised below the threshold (only the angle is left to chance).
    assert np.all(np.abs(m.tips_delta_omega_rad_per_s) < P.shift.conventional_speed_threshold_rad_per_s)
    # Clash-free pushes do not touch the tips and chamfers; every clash is far above the threshold. Below the
    # chamfers a clash-free push can still carry force inside the engagement window: with no drive torque the
    # relative drift may land the ring on a flank while the sleeve slides through the ring teeth's lead-in, and the
    # flanks' friction and the lead-in's incline push it back (at 2.81°, Δθ −2.71° at the tips, 0.5° inside the
    # window: nothing until 2.60 mm, then 29 N·m in one step and 102 N axially, 0.146 of the flank force). That is
    # a landing, not a clash, so the window's peak is not what this asserts on.
    assert np.all(tips.peak_n[~clashed] < 1.0), tips.peak_n
    assert np.all(m.peak_axial_force_n[clashed] > P.shift.clash_force_threshold_n)


# --------------------------------------------------------------------------------------------------------------- phases


def test_phases_in_order_with_plausible_durations(active):
    starts = active.phase_start_s
    ordered = starts[:, ShiftPhase.DRIVE:ShiftPhase.DONE + 1]
    assert np.all(np.isfinite(ordered))
    assert np.all(np.diff(ordered, axis=1) >= 0)
    assert np.all(np.isnan(starts[:, ShiftPhase.FAILED]))
    np.testing.assert_allclose(starts[:, ShiftPhase.DRIVE], 0.0)
    np.testing.assert_allclose(starts[:, ShiftPhase.TORQUE_REDUCTION], P.shift.command_time_s, atol=TICK_S)
    reduction = starts[:, ShiftPhase.DISENGAGE] - starts[:, ShiftPhase.TORQUE_REDUCTION]
    np.testing.assert_allclose(reduction, P.shift.torque_ramp_time_s, atol=TICK_S + 1e-12)
    disengage = starts[:, ShiftPhase.SYNCHRONIZE] - starts[:, ShiftPhase.DISENGAGE]
    assert np.all((disengage > 0) & (disengage < 0.3))
    # The shift ends with the recovered torque; DONE follows after the settling time.
    recovered = P.shift.command_time_s + active.metrics.shift_time_s
    np.testing.assert_allclose(starts[:, ShiftPhase.DONE] - recovered, P.shift.settle_time_s, atol=TICK_S + 1e-12)
    assert np.all(starts[:, ShiftPhase.TORQUE_RECOVERY] <= recovered)


def test_the_sleeve_leaves_with_the_torque_ramp(active):
    """The sleeve's plan starts at the command, with the torque ramp: by the ramp's end the reference has moved a
    few µm (the jerk-limited start) while the demand fell linearly to zero as before."""
    tr = active.trace
    t = tr["time_s"] - DT_S  # a tick's signals are held over its substeps; the trace time is after each step
    sp = P.shift
    during = (t > sp.command_time_s + 1e-9) & (t < sp.command_time_s + sp.torque_ramp_time_s - 1e-9)
    moved = np.abs(tr["signal/sleeve_reference_m"][during] + LAYOUT.engaged_m)
    assert moved.max() > 0.0 and moved.max() < 1e-5
    ramp = P.drive_motor.drive_torque_n_m * (1.0 - (t[during] - sp.command_time_s) / sp.torque_ramp_time_s)
    np.testing.assert_allclose(tr["drive_torque_demand_n_m"][during], ramp, atol=P.drive_motor.drive_torque_n_m
                               * TICK_S / sp.torque_ramp_time_s + 1e-9)


def test_traced_phase_signal_rises_and_matches_the_phase_starts(active):
    tr = active.trace
    phase = tr["signal/phase"]
    assert np.all(np.diff(phase) >= 0)
    seen = np.unique(phase).astype(int)
    # The run stops at the tick DONE is entered, so the last stepped phase is the torque recovery.
    np.testing.assert_array_equal(seen, np.arange(ShiftPhase.DRIVE, ShiftPhase.TORQUE_RECOVERY + 1))
    for p in seen:
        first = int(np.argmax(phase == p))
        # A tick's signal is held over its substeps, and the trace time is after each step.
        assert tr["time_s"][first] - DT_S == pytest.approx(active.phase_start_s[0, p], abs=1e-9), ShiftPhase(p)


def test_active_ends_at_full_depth_in_the_target_ring(active):
    final = active.trace["sleeve_position_m"][-1]
    assert LAYOUT.flanks_overlap_m < final <= LAYOUT.stop_m
    assert active.trace["sleeve_position_m"][0] == pytest.approx(-LAYOUT.engaged_m, abs=1e-6)


# ------------------------------------------------------------------------------------------------------------ downshift


def test_downshift_active_engages_ring1_without_clash():
    angles = np.array([-0.4, -0.1, 0.2, 0.45]) * PITCH
    run = run_shift(P, "active", angles, direction="down")
    assert run.direction is ShiftDirection.DOWN and run.direction.target_ring == 1
    m = run.metrics
    assert m.engaged.all() and not m.failed.any(), m.failure_reason
    np.testing.assert_array_equal(m.clash_events, 0)
    assert np.all(m.peak_axial_force_n < P.shift.clash_force_threshold_n)
    assert np.all(m.shift_time_s <= 0.350)
    assert np.all(np.abs(m.tips_delta_omega_rad_per_s) < 0.5)
    assert np.all(np.abs(np.degrees(m.tips_delta_theta_rad)) < 0.2)
    tr = run.trace
    assert tr["sleeve_position_m"][0] == pytest.approx(LAYOUT.engaged_m, abs=1e-6)  # from gear 2 ...
    assert -LAYOUT.stop_m <= tr["sleeve_position_m"][-1] < -LAYOUT.flanks_overlap_m  # ... into gear 1
    # The recorder measures the target ring: its whole-run axial peak is ring 1's (flanks under load).
    assert m.peak_loaded_axial_force_n[0] == max(tr["axial_force_ring1_n"].max(), 0.0)
    assert np.all(np.diff(tr["signal/phase"]) >= 0)


# ------------------------------------------------------------------------------------------ speed differences too large


def test_large_speed_difference_stretches_the_plan(active):
    """At 400 rad/s output speed Δω = 400·(1 − i_1/i_2) = −267 rad/s: the sleeve waits in neutral for the motor."""
    params = P.replace(driveline={"output_speed_rad_per_s": 400.0})
    run = run_shift(params, "active", ANGLES[:2])
    m = run.metrics
    for sim in range(2):
        notes = [e.message for e in run.events if e.sim == sim]
        assert any("stretched" in msg for msg in notes), notes
    assert m.engaged.all() and not m.failed.any(), m.failure_reason
    np.testing.assert_array_equal(m.clash_events, 0)
    # By the TCU's measure the speeds were matched when the tips met. In truth the sleeve interference pushes the
    # sleeve ~70 µm ahead of L·θ_s on the fork spring, so its tips meet ~9 ms before the TCU believes, with
    # |Δω| ≈ 6 rad/s still to go (README, Limitations); the chamfers take it without a clash.
    times = run.tcu.sequencer.times
    assert np.all(np.abs(times.tips_delta_omega_rad_per_s) < 0.5)
    # Stretched = crossing neutral slower: a longer engagement than at the default speed, same angles.
    assert np.all(m.engagement_time_s > active.metrics.engagement_time_s[:2])


def test_unsynchronisable_shift_is_refused_in_gear():
    params = P.replace(shift={"max_sync_time_s": 0.02})
    run = run_shift(params, "active", ANGLES[:2])
    m = run.metrics
    assert m.failed.all() and not m.engaged.any()
    assert all(r.startswith("refused") for r in m.failure_reason), m.failure_reason
    assert all("> 20 ms" in r for r in m.failure_reason)
    np.testing.assert_array_equal(m.clash_events, 0)
    assert np.isnan(m.shift_time_s).all()
    starts = run.phase_start_s
    assert np.all(np.isnan(starts[:, ShiftPhase.DISENGAGE]))  # the sleeve never started to move
    # refused at the command, before the torque is reduced: the motor keeps driving in the old gear
    np.testing.assert_allclose(starts[:, ShiftPhase.FAILED], P.shift.command_time_s, atol=TICK_S)
    tr = run.trace
    np.testing.assert_array_equal(tr["drive_torque_demand_n_m"], P.drive_motor.drive_torque_n_m)
    # in gear: the sleeve moves only by the fork's deflection under the interference force (< 0.1 mm of 3.5 mm)
    np.testing.assert_allclose(tr["sleeve_position_m"], -LAYOUT.engaged_m, rtol=0, atol=1e-4)
    np.testing.assert_allclose(tr["signal/sleeve_reference_m"], -LAYOUT.engaged_m, rtol=0, atol=1e-6)
    assert np.abs(tr["axial_force_ring2_n"]).max() == 0.0


# ----------------------------------------------------------------------------------------------------------- invariants


@pytest.mark.parametrize("strategy", ["active", "conventional"])
def test_gear_mesh_angles_hold_to_a_fraction_of_the_engagement_window(strategy, request):
    """θ_gr,k = θ_m/i_k: the (soft) equality's angle error stays below 5 % of the half window, so it cannot change
    whether teeth clash."""
    tr = request.getfixturevalue(strategy).trace
    bound = 0.05 * geometry.engagement_half_window_rad(P.teeth)
    for k, ratio in ((1, P.driveline.gear1_ratio), (2, P.driveline.gear2_ratio)):
        err = tr[f"ring{k}_position_rad"] - tr["drive_motor_position_rad"] / ratio
        assert np.abs(err).max() < bound, (k, np.abs(err).max(), bound)


def test_gear_meshes_hold_the_speed_ratios_in_the_active_shift(active):
    tr = active.trace
    late = tr["time_s"] >= SETTLE_S
    motor = tr["drive_motor_velocity_rad_per_s"]
    for k, ratio in ((1, P.driveline.gear1_ratio), (2, P.driveline.gear2_ratio)):
        np.testing.assert_allclose(tr[f"ring{k}_velocity_rad_per_s"][late], motor[late] / ratio, rtol=1e-3)


@pytest.mark.parametrize("strategy", ["active", "conventional"])
def test_energy_positive_and_drive_torque_within_its_limit(strategy, request):
    run = request.getfixturevalue(strategy)
    m, tr = run.metrics, run.trace
    assert np.all(m.shift_energy_j > 0)
    # The metric is ∫V·i dt of the shift motor: the same sum over the traced simulation's steps.
    assert m.shift_energy_j[0] == pytest.approx(float(np.sum(tr["shift_voltage_v"] * tr["shift_current_a"]) * DT_S),
                                                rel=1e-12)
    limit = P.drive_motor.torque_limit_n_m * (1 + 1e-12)
    assert np.abs(tr["drive_torque_demand_n_m"]).max() <= limit
    assert np.abs(tr["signal/drive_torque_demand_n_m"]).max() <= limit
    assert np.abs(tr["drive_torque_n_m"]).max() <= limit  # the first-order lag of bounded demands stays bounded
    # The whole-run axial peak is the traced maximum of the target ring's force.
    assert m.peak_loaded_axial_force_n[0] == max(tr["axial_force_ring2_n"].max(), 0.0)


# ------------------------------------------------------------------------------------------------------------ bad input


def test_bad_strategy_names_the_valid_values():
    with pytest.raises(ParameterError, match=r"strategy = 'foo'.*'active', 'conventional'"):
        run_shift(P, "foo", [0.0])
    with pytest.raises(ParameterError, match=r"direction = 'sideways'.*'up', 'down'"):
        run_shift(P, "active", [0.0], direction="sideways")


@pytest.mark.parametrize("trace_sim", [2, -1])
def test_trace_sim_out_of_range(trace_sim):
    with pytest.raises(ParameterError, match=r"trace_sim = .*valid range \[0, 1\]"):
        run_shift(P, "active", [0.0, 0.1], trace_sim=trace_sim)


@pytest.mark.parametrize("angles", [[math.nan], [[0.0, 0.1]]])
def test_bad_angles(angles):
    with pytest.raises(ParameterError, match="initial_angle_rad"):
        run_shift(P, "active", angles)


def test_a_simulation_does_not_depend_on_its_batch():
    # The same shift alone and inside a batch of three is bit-identical (the clash amplifies any rounding).
    angle = ANGLES[20]
    alone = run_shift(P, "conventional", [angle], trace_sim=None).metrics
    batch = run_shift(P, "conventional", [ANGLES[3], angle, ANGLES[11]], trace_sim=None).metrics
    assert alone.peak_axial_force_n[0] == batch.peak_axial_force_n[1]
    assert alone.shift_time_s[0] == batch.shift_time_s[1]
    assert alone.shift_energy_j[0] == batch.shift_energy_j[1]


# ----------------------------------------------------------------------------------------------- structure


def test_phase_machine_tells_its_observers_and_keeps_the_reasons():
    from nsamt_mj.controllers.phases import PhaseMachine
    from nsamt_mj.controllers.shift_times import ShiftTimes

    times = ShiftTimes.empty(3)
    machine = PhaseMachine(3, [times])
    t = np.array([0.1, 0.2, 0.3])
    machine.enter(np.array([True, False, True]), ShiftPhase.DISENGAGE, t)
    machine.fail(np.array([False, True, False]), t, "refused")
    machine.note(np.array([True, False, False]), t, ["stretched"])
    assert machine.phase.tolist() == [ShiftPhase.DISENGAGE, ShiftPhase.FAILED, ShiftPhase.DISENGAGE]
    assert machine.failure == ["", "refused", ""]
    assert machine.done.tolist() == [False, True, False]
    np.testing.assert_array_equal(machine.entered_s, [0.1, 0.2, 0.3])
    assert times.phase_start_s[:, ShiftPhase.DISENGAGE].tolist()[::2] == [0.1, 0.3]
    assert times.phase_start_s[1, ShiftPhase.FAILED] == 0.2
    assert [(e.sim, e.message) for e in times.events] == [(1, "refused"), (0, "stretched")]
    times.mark("neutral_s", np.array([True, True, False]), t)
    times.mark("neutral_s", np.array([True, True, True]), t + 1.0)  # recorded once
    np.testing.assert_array_equal(times.neutral_s, [0.1, 0.2, 1.3])


def test_both_strategies_implement_the_strategy_protocol():
    import inspect

    from nsamt_mj.controllers.active import ActiveStrategy
    from nsamt_mj.controllers.conventional import ConventionalStrategy
    from nsamt_mj.controllers.strategy import ShiftStrategy

    wanted = {n: inspect.signature(f) for n, f in vars(ShiftStrategy).items() if not n.startswith("_")}
    for cls in (ActiveStrategy, ConventionalStrategy):
        for name, sig in wanted.items():
            assert list(inspect.signature(getattr(cls, name)).parameters) == list(sig.parameters), (cls, name)


def test_the_control_does_not_read_its_event_record():
    """A sequencer whose phase entries and events are not recorded commands exactly the same shift as the
    recorded one."""
    from nsamt_mj.controllers.sequencer import ShiftSequencer
    from nsamt_mj.controllers.tcu import Tcu
    from nsamt_mj.environment import plant_model
    from nsamt_mj.model import compile_model
    from nsamt_mj.params import controller_view
    from nsamt_mj.sensor_models import SensorModels
    from nsamt_mj.shift import shift_initial_state
    from nsamt_mj.sim import ClosedLoop, TraceRecorder

    model = compile_model(P)
    loop = ClosedLoop(plant_model(model, P), P, 1, sensors=SensorModels(P, 1))
    seq = ShiftSequencer(controller_view(P), 1, Strategy.ACTIVE)
    seq.machine.observers.clear()
    tcu = Tcu.after_driving(seq, np.array([P.driveline.output_speed_rad_per_s]))
    tracer = TraceRecorder(loop, 0)
    loop.run(tcu, shift_initial_state(P, ShiftDirection.UP, ANGLES[:1], model), 0.25, [tracer])
    recorded = run_shift(P, Strategy.ACTIVE, ANGLES[:1], duration_s=0.25)
    assert np.isnan(seq.times.phase_start_s[0, ShiftPhase.ENGAGE])
    assert recorded.phase_start_s[0, ShiftPhase.ENGAGE] < 0.25
    demand = tracer.trace()["drive_torque_demand_n_m"]
    np.testing.assert_array_equal(demand, recorded.trace["drive_torque_demand_n_m"])


def test_the_engagement_planner_plans_a_row_as_it_would_alone():
    """The closed-form plans from rest find each row's crossing speed by its own iterations: a row's plan is
    bit-identical alone and in a batch whose other rows converge slower or faster."""
    planner = ShiftSequencer(P, 4, "active").strategy_impl.planner
    start = np.array([[-3.5e-3, 0.0, 0.0], [-3.5e-3, 0.0, 0.0], [-3.2e-3, 0.0, 0.0], [-3.5e-3, 0.0, 0.0]])
    t0 = np.full(4, 0.02)
    arrival = np.array([0.2031, 0.2452, 0.2177, 0.3011])
    both = planner.plan(start, t0, arrival, np.ones(4))
    for i in range(4):
        one = planner.plan(start[i:i + 1], t0[i:i + 1], arrival[i:i + 1], np.ones(1))
        np.testing.assert_array_equal(one.trajectory.durations_s[0], both.trajectory.durations_s[i])
        assert one.crossing_speed_m_per_s[0] == both.crossing_speed_m_per_s[i]


def test_an_active_simulation_does_not_depend_on_its_batch():
    angle = ANGLES[20]
    alone = run_shift(P, "active", [angle], trace_sim=0)
    batch = run_shift(P, "active", [ANGLES[3], angle, ANGLES[11]], trace_sim=1)
    np.testing.assert_array_equal(alone.trace["signal/sleeve_reference_m"], batch.trace["signal/sleeve_reference_m"])
    assert alone.metrics.shift_time_s[0] == batch.metrics.shift_time_s[1]
    assert alone.metrics.peak_circumferential_torque_n_m[0] == batch.metrics.peak_circumferential_torque_n_m[1]


def test_phase_counts_and_pending_marks_follow_every_change():
    """The phase machine's counts (which let a tick skip the work of empty phases) are those of the phase array
    after every entry, and a mark stops being pending once every simulation has it."""
    from nsamt_mj.controllers.phases import PhaseMachine
    from nsamt_mj.controllers.shift_times import ShiftTimes

    rng = np.random.default_rng(2)
    times = ShiftTimes.empty(6)
    machine = PhaseMachine(6, [times])
    t = np.zeros(6)
    for step in range(30):
        phase = ShiftPhase(min(7, step // 4 + int(rng.integers(0, 2))))
        machine.enter(rng.uniform(size=6) < 0.4, phase, t + step)
        assert [machine.count(p) for p in ShiftPhase] == np.bincount(machine.phase, minlength=8).tolist()
        times.mark("engaged_s", rng.uniform(size=6) < 0.3, t + step)
        assert times.pending("engaged_s") == bool(np.isnan(times.engaged_s).any())
    machine.phase[:] = ShiftPhase.DONE  # written directly: counted again when asked to
    machine.recount()
    assert machine.count(ShiftPhase.DONE) == 6


def test_the_tcu_gives_a_directly_written_neutral_phase_the_measured_road_load(monkeypatch):
    """The TCU plans with the measured road load wherever the sleeve is in neutral. It reads that from the phase
    array, so a phase written directly (as above, without ``recount``) gets the measured load on the next tick,
    the same as after a recount, and not the nominal one the phase machine's stale counts would give."""
    from nsamt_mj.controllers.phases import SYNCHRONIZE_I
    from nsamt_mj.controllers.tcu import Tcu
    from nsamt_mj.interfaces import Commands
    from nsamt_mj.params import controller_view
    from nsamt_mj.sensor_models import SensorModels, Truth

    n, w, decel = 2, P.driveline.output_speed_rad_per_s, 40.0

    def truth(t):
        return Truth(t, np.full(n, w * t - 0.5 * decel * t * t), np.full(n, w - decel * t), np.zeros(n),
                     np.zeros(n), np.zeros(n), np.zeros(n))

    def road_load_after_write(recount):
        seq = ShiftSequencer(controller_view(P), n, "active")
        tcu = Tcu.after_driving(seq, np.full(n, w))
        sensors = SensorModels(P, n)
        sensors.reset(truth(0.0))
        period = P.simulation.control_period_s
        for k in range(5):
            tcu.step(sensors.read(truth(k * period)))
        seen = []
        monkeypatch.setattr(seq, "step", lambda meas: (seen.append(seq.road_load_n_m.copy()),
                                                       Commands(np.zeros(n), np.zeros(n)))[1])
        seq.machine.phase[:] = SYNCHRONIZE_I  # written directly
        if recount:
            seq.machine.recount()
        tcu.step(sensors.read(truth(5 * period)))
        return seen[0]

    direct, recounted = road_load_after_write(False), road_load_after_write(True)
    assert direct.tobytes() == recounted.tobytes()
    assert np.all(np.abs(direct - P.driveline.road_load_n_m) > 1.0), direct  # measured, not the nominal load
