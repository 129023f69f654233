"""The full shift (Sec. 3.1, Fig. 11) on the MuJoCo plant: one or many simulations, one strategy per batch.

:func:`run_shift` builds the model, the initial state (engaged in the old gear with the drive torque on the flanks,
the vehicle coasting at the shift speed, a given relative angle to the target ring), runs the TCU
(:class:`~nsamt_mj.controllers.tcu.Tcu`: the state estimator and the
:class:`~nsamt_mj.controllers.sequencer.ShiftSequencer`) behind the sensor models in the batch closed loop and
returns per-simulation metrics (:class:`ShiftMetrics`), the sequencer's event times and, for one chosen
simulation, the per-step trace.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from nsamt_mj import geometry
from nsamt_mj.controllers.phases import ShiftPhase
from nsamt_mj.controllers.sequencer import ShiftSequencer, Strategy, parse_enum
from nsamt_mj.controllers.shift_times import ShiftEvent, ShiftTimes
from nsamt_mj.controllers.tcu import Tcu
from nsamt_mj.controllers.tracking import TrackingLaw
from nsamt_mj.driveline import ShiftDirection, gear_ratios
from nsamt_mj.environment import Environment, plant_model
from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import Observer, RunResult
from nsamt_mj.metrics import ContactMetrics, ContactMetricsRecorder
from nsamt_mj.model import compile_model
from nsamt_mj.params import Params, controller_view
from nsamt_mj.sensor_models import SensorModels
from nsamt_mj.sim import ClosedLoop, Trace, TraceRecorder, contact_wrench
from nsamt_mj.state import InitialState, make_state

MAX_SHIFT_DURATION_S = 1.0
"""Simulated time after which a shift that has not finished is cut off (and counted as not done) [s]."""

RECOVERED_TORQUE_FRACTION = 0.5
"""A shift has recovered the torque only if, at the end of the settle time, the target ring's teeth carry at least
this fraction of :func:`expected_teeth_torque_n_m`: "recovered" means through the teeth, not the motor's demand."""


def expected_teeth_torque_n_m(params: Params, direction: ShiftDirection) -> float:
    r"""The torque the target ring's teeth carry onto the sleeve once the new gear's torque is back [N·m].

    The drive motor's recovered torque :math:`T_\text{new}` reaches the target ring through its gear mesh,
    :math:`T_\text{ring} = T_\text{new}\,i_\text{new}` (θ_gr = θ_m/i). While the vehicle accelerates, the motor
    side's own inertia keeps :math:`J_m i^2/(J_m i^2 + J_\text{out})` of it (≈ 1 % at the defaults) and the road
    load adds as much of :math:`T_\text{load}`: both far inside :data:`RECOVERED_TORQUE_FRACTION`.
    """
    torque = min(params.shift.recovery_torque_n_m, params.drive_motor.torque_limit_n_m)
    dl = params.driveline
    return torque * (dl.gear2_ratio if direction is ShiftDirection.UP else dl.gear1_ratio)


SETTLE_QUIET_RAD_PER_S = 0.05
"""Settle criterion: the target ring and the sleeve turn together within this [rad/s] over two ticks (no flank
rattle) ..."""
SETTLE_LEVEL = 0.75
"""... the teeth carry at least this fraction of :func:`expected_teeth_torque_n_m` (well above
:data:`RECOVERED_TORQUE_FRACTION`) ..."""
SETTLE_CLUNK = 2.0
"""... and their peak is behind: either it exceeds this multiple of the expected torque (above any overshoot of the
half-shafts' wind-up, a damped response to a torque ramp that overshoots by less than 100 %), or the torque is
falling and :data:`SETTLE_FALL` of the expected torque below its peak (past the wind-up's overshoot)."""
SETTLE_FALL = 0.01


class SettleMonitor:
    """Observer of the plant that ends recovered shifts once their metrics are settled (:attr:`settled`), at the latest
    after ``shift.settle_time_s``: the peak circumferential torque is behind, the teeth carry the torque, nothing
    rattles. It ends the simulation (the run's business), not the shift: the TCU never hears of it. The contact
    peaks (axial, circumferential, clunk) and the event times stay those of the fixed settle time; the vehicle's
    low-passed acceleration and jerk peak later, with the half-shafts' wind-up (measured on conventional shifts:
    their max 12 % and 25 % lower at the median), and the run integrals (energy, tracking RMS) cover the shorter
    run. Hence off by default, studies included."""

    def __init__(self, loop: ClosedLoop, params: Params, seq: ShiftSequencer, ring: int) -> None:
        self.seq, self.ring, self.index = seq, ring, loop.index
        self.expected = expected_teeth_torque_n_m(params, seq.direction)
        n = loop.nsim
        self.peak, self.last_mean, self.last_quiet = np.zeros(n), np.full(n, np.inf), np.zeros(n, bool)
        self.settled = np.zeros(n, bool)
        """the recovered shifts whose metrics cannot change any more."""
        self._dt = params.simulation.timestep_s

    def on_tick(self, record) -> None:
        on = record.active
        _, torque = contact_wrench(record.sensordata, self.index, self.ring)
        torque = np.abs(torque)
        qv = record.qvel
        slip = qv[..., self.index.qvel["output_shaft"]] - qv[..., self.index.qvel[f"ring{self.ring}"]]
        quiet = np.all(np.abs(slip) < SETTLE_QUIET_RAD_PER_S, axis=1)
        mean = torque.mean(axis=1)
        self.peak = np.where(on, np.maximum(self.peak, torque.max(axis=1)), self.peak)
        after = record.time_s[0] - self._dt >= self.seq.times.torque_recovered_s  # False while NaN
        e = self.expected
        behind = (self.peak >= SETTLE_CLUNK * e) | ((mean < self.last_mean) & (mean <= self.peak - SETTLE_FALL * e))
        self.settled |= on & after & quiet & self.last_quiet & (mean >= SETTLE_LEVEL * e) & behind
        self.last_mean = np.where(on, mean, self.last_mean)
        self.last_quiet = np.where(on, quiet, self.last_quiet)


def shift_initial_state(params: Params, direction: ShiftDirection, initial_angle_rad: np.ndarray,
                        model=None, *, output_speed_rad_per_s: np.ndarray | None = None) -> InitialState:
    """Engaged in the old gear, flanks in contact under the drive torque, Δθ to the target ring as given (nsim,).

    ``output_speed_rad_per_s`` (nsim,) varies the shift speed per simulation (default ``driveline``'s).
    """
    model = model if model is not None else compile_model(params)
    layout = geometry.axial_layout(params.teeth)
    half = geometry.engagement_half_window_rad(params.teeth)
    s = direction.sign
    w_out = params.driveline.output_speed_rad_per_s if output_speed_rad_per_s is None else np.asarray(
        output_speed_rad_per_s, float)
    i_old, _ = gear_ratios(params.driveline, direction)
    # The driving ring is ahead of the sleeve by the backlash: θ_slv − θ_old = −half window (flanks touching).
    old_rel = -half * (1.0 - 1e-4)
    angles = np.asarray(initial_angle_rad, float)
    kw = {"relative_angle_ring2_rad": angles, "relative_angle_ring1_rad": old_rel} if direction is \
        ShiftDirection.UP else {"relative_angle_ring1_rad": angles, "relative_angle_ring2_rad": old_rel}
    return make_state(model, params, sleeve_position_m=-s * layout.engaged_m, output_speed_rad_per_s=w_out,
                      motor_speed_rad_per_s=i_old * w_out, drive_torque_n_m=params.drive_motor.drive_torque_n_m,
                      nsim=len(angles), **kw)


@dataclass
class ShiftMetrics:
    """Per-simulation results of a shift batch, each (nsim,)."""

    initial_angle_rad: np.ndarray
    shift_time_s: np.ndarray
    """command → torque recovered (NaN if the shift did not finish)."""
    engagement_time_s: np.ndarray
    """true sleeve position crossing neutral → reaching the engaged point (flanks carrying torque)."""
    peak_axial_force_n: np.ndarray
    """during the engagement: neutral → flanks carrying torque (the paper's axial impact force)."""
    peak_loaded_axial_force_n: np.ndarray
    """over the whole run, including the flanks' friction under load."""
    peak_circumferential_torque_n_m: np.ndarray
    clash_events: np.ndarray
    engaged: np.ndarray
    failed: np.ndarray
    failure_reason: list[str]
    tracking_rms_mm: np.ndarray
    tracking_rms_true_mm: np.ndarray
    shift_energy_j: np.ndarray
    tips_delta_omega_rad_per_s: np.ndarray
    """the plant's true speed difference sleeve − target ring when the true sleeve reached the tips [rad/s]."""
    tips_delta_theta_rad: np.ndarray
    """the plant's true relative angle then, wrapped to the pitch [rad] (what the TCU estimated is its own)."""
    predicted_clash: np.ndarray
    """the geometric predicate (straight push) at the relative angle the teeth would have when the sleeve reaches
    H_l: the true angle when the tips met, carried forward with the true Δω and the relative acceleration of the
    tick before (the ring coasts)."""
    torque_recovered: np.ndarray | None = None
    """the shift finished and the target ring's teeth carry the new gear's torque (:data:`RECOVERED_TORQUE_FRACTION`
    of :func:`expected_teeth_torque_n_m`) at its end."""
    final_teeth_torque_n_m: np.ndarray | None = None
    """|torque| of the target ring's teeth on the sleeve over the last control tick [N·m]."""
    peak_jerk_m_per_s3: np.ndarray | None = None
    """max |jerk| of the vehicle's low-passed longitudinal acceleration from the command on
    (:mod:`nsamt_mj.metrics`) [m/s³]."""
    vehicle_acceleration_min_m_per_s2: np.ndarray | None = None
    """min of the vehicle's low-passed longitudinal acceleration from the command on [m/s²]."""
    vehicle_acceleration_max_m_per_s2: np.ndarray | None = None
    """max of the vehicle's low-passed longitudinal acceleration from the command on [m/s²]."""
    torque_interruption_s: np.ndarray | None = None
    """time the half-shaft torque is below half its value at the command (:mod:`nsamt_mj.metrics`) [s]."""
    clunk_torque_n_m: np.ndarray | None = None
    """max |torque| of the target ring's teeth on the sleeve once engaged [N·m]."""

    def summary(self, i: int = 0) -> dict[str, float | int | bool]:
        """The main job's JSON fields of simulation ``i``."""
        return {"shift_time_s": _num(self.shift_time_s[i]), "engagement_time_s": _num(self.engagement_time_s[i]),
                "peak_axial_force_n": _num(self.peak_axial_force_n[i]),
                "peak_loaded_axial_force_n": _num(self.peak_loaded_axial_force_n[i]),
                "peak_circumferential_torque_n_m": _num(self.peak_circumferential_torque_n_m[i]),
                "clash_events": int(self.clash_events[i]), "engaged": bool(self.engaged[i]),
                "torque_recovered": None if self.torque_recovered is None else bool(self.torque_recovered[i]),
                "final_teeth_torque_n_m": None if self.final_teeth_torque_n_m is None
                else _num(self.final_teeth_torque_n_m[i]),
                "tracking_rms_mm": _num(self.tracking_rms_mm[i]),
                "shift_energy_j": _num(self.shift_energy_j[i]),
                "tips_delta_omega_rad_per_s": _num(self.tips_delta_omega_rad_per_s[i]),
                "tips_delta_theta_deg": _num(math.degrees(self.tips_delta_theta_rad[i]))
                if np.isfinite(self.tips_delta_theta_rad[i]) else None,
                **{name: None if getattr(self, name) is None else _num(getattr(self, name)[i])
                   for name in VEHICLE_METRICS},
                "failure": self.failure_reason[i] or None}


VEHICLE_METRICS = ("peak_jerk_m_per_s3", "vehicle_acceleration_min_m_per_s2", "vehicle_acceleration_max_m_per_s2",
                   "torque_interruption_s", "clunk_torque_n_m")
"""The shift-quality metrics of the vehicle and the teeth's clunk, fields of :class:`ShiftMetrics`."""


def _num(x: float) -> float | None:
    return float(x) if np.isfinite(x) else None


def _predicted_clash(cm: ContactMetrics, params: Params) -> np.ndarray:
    """The straight-push predicate at Δθ(t_H) = Δθ_tips + Δω_tips·τ + Δf·τ²/2, τ = t_H − t_tips, from the plant's
    true relative state when the tips met (the ring coasting on from there, as without the teeth's contact)."""
    tau = np.nan_to_num(cm.flanks_s - cm.tips_meet_s)
    angle = (cm.tips_delta_theta_rad + cm.tips_delta_omega_rad_per_s * tau
             + 0.5 * np.nan_to_num(cm.tips_delta_f_rad_per_s2) * tau**2)
    return np.where(np.isfinite(angle), geometry.clashes(np.nan_to_num(angle), params.teeth), False)


@dataclass
class ShiftRun:
    """A shift batch: what was run, its metrics, the sequencer's times and events, one simulation's trace."""

    strategy: Strategy
    direction: ShiftDirection
    metrics: ShiftMetrics
    phase_start_s: np.ndarray
    events: list[ShiftEvent]
    run: RunResult
    trace: Trace | None
    trace_sim: int | None
    torque_recovered_s: np.ndarray | None = None
    """when the delivered drive torque reached the new gear's (the sequencer's view), (nsim,) [s], NaN if never."""
    tcu: Tcu | None = None
    """the batch's TCU after the run (its estimator's last state, for diagnostics)."""
    settled: np.ndarray | None = None
    """(nsim,) the simulations the settle criterion ended (``shift.end_when_settled``), None without it."""

    @property
    def finished(self) -> np.ndarray:
        """(nsim,) the sequencer finished the shift, or the settle criterion ended it after the torque was back."""
        done = np.isfinite(self.phase_start_s[:, ShiftPhase.DONE])
        if self.settled is not None and self.torque_recovered_s is not None:
            done |= self.settled & np.isfinite(self.torque_recovered_s)
        return done


class _EndWhenSettled:
    """The TCU as the loop's controller, with simulations also ended when the plant's metrics have settled."""

    def __init__(self, tcu: Tcu, monitor: SettleMonitor) -> None:
        self.tcu, self.monitor = tcu, monitor

    def step(self, readings):
        return self.tcu.step(readings)

    @property
    def done(self) -> np.ndarray:
        return self.tcu.done | self.monitor.settled


def run_shift(params: Params, strategy: Strategy | str, initial_angle_rad: Sequence[float] | np.ndarray, *,
              direction: ShiftDirection | str = ShiftDirection.UP, law: TrackingLaw | str = TrackingLaw.BACKSTEPPING,
              trace_sim: int | None = 0, observers: Callable[[ClosedLoop], Sequence[Observer]] | None = None,
              nthread: int = 0, duration_s: float = MAX_SHIFT_DURATION_S,
              output_speed_rad_per_s: Sequence[float] | np.ndarray | None = None,
              road_load_n_m: Sequence[float] | np.ndarray | None = None,
              sim_ids: Sequence[int] | np.ndarray | None = None) -> ShiftRun:
    """Run ``len(initial_angle_rad)`` shifts with one strategy in one batch, as a TCU runs them.

    The plant is the model with the drive motor's true torque lag and gain (:func:`~nsamt_mj.environment.plant_model`)
    in its environment (road load with its step and variation, sleeve interference:
    :class:`~nsamt_mj.environment.Environment`); the TCU (:class:`~nsamt_mj.controllers.tcu.Tcu`: estimator and
    sequencer, built from :func:`~nsamt_mj.params.controller_view`) reads only the sensor models of
    ``params.sensors`` (``mode = "realistic"`` by default, ``"ideal"`` for the exact state at the tick).

    With ``shift.end_when_settled`` each simulation ends once its contact metrics have settled (:class:`SettleMonitor`:
    not the vehicle acceleration and jerk) instead of always ``shift.settle_time_s`` after the torque is recovered.

    ``observers`` makes extra observers (e.g. a Rerun recorder) for the batch's closed loop.
    ``output_speed_rad_per_s`` and ``road_load_n_m`` (nsim,) vary the shift speed (hence the speed difference the
    drive motor must remove) and the plant's road load per simulation; by default all use ``params.driveline``'s.
    ``sim_ids`` (nsim,) name the simulations' sensor-noise streams (default 0 … nsim−1; a study passes its sample
    numbers, so that a shift's result does not depend on the batch it ran in).
    """
    strategy = parse_enum(Strategy, "strategy", strategy)
    direction = parse_enum(ShiftDirection, "direction", direction)
    angles = np.atleast_1d(np.asarray(initial_angle_rad, float))
    if angles.ndim != 1 or not np.all(np.isfinite(angles)):
        raise ParameterError(f"initial_angle_rad = {initial_angle_rad!r} must be a finite 1-D sequence of angles")
    nsim = len(angles)
    if trace_sim is not None and not 0 <= trace_sim < nsim:
        raise ParameterError(f"trace_sim = {trace_sim} is not a simulation of this batch; valid range "
                             f"[0, {nsim - 1}]")
    for name, values in (("output_speed_rad_per_s", output_speed_rad_per_s), ("road_load_n_m", road_load_n_m)):
        if values is not None and np.shape(values) != (nsim,):
            raise ParameterError(f"{name} has shape {np.shape(values)}; expected ({nsim},), one per initial angle")
    if output_speed_rad_per_s is not None and np.any(np.asarray(output_speed_rad_per_s) <= 0):
        raise ParameterError(f"output_speed_rad_per_s = {output_speed_rad_per_s!r}; valid range (0, inf)")
    if road_load_n_m is not None and np.any(np.asarray(road_load_n_m) < 0):
        raise ParameterError(f"road_load_n_m = {road_load_n_m!r}; valid range [0, inf)")
    model = compile_model(params)
    environment = Environment(params, nsim, road_load_n_m=road_load_n_m)
    sensors = SensorModels(params, nsim, sim_ids=None if sim_ids is None else np.asarray(sim_ids))
    loop = ClosedLoop(plant_model(model, params), params, nsim, nthread=nthread, environment=environment,
                      sensors=sensors)
    initial = shift_initial_state(params, direction, angles, model, output_speed_rad_per_s=output_speed_rad_per_s)
    seq = ShiftSequencer(controller_view(params), nsim, strategy, direction, law)
    # The TCU's prior is the shift speed the scenario drives at (what its sensors showed while driving), taken from
    # the scenario, not from the plant's initial state (the same numbers: the state is built from it).
    w_drive = params.driveline.output_speed_rad_per_s if output_speed_rad_per_s is None else output_speed_rad_per_s
    tcu = Tcu.after_driving(seq, np.broadcast_to(np.asarray(w_drive, float), (nsim,)).copy())
    contact = ContactMetricsRecorder(loop, params, direction.target_ring,
                                     clash_threshold_n=params.shift.clash_force_threshold_n,
                                     engaged_m=seq.xi_engaged)
    recorders: list[Observer] = [contact]
    controller: Tcu | _EndWhenSettled = tcu
    settle = None
    if params.shift.end_when_settled:
        settle = SettleMonitor(loop, params, seq, direction.target_ring)
        recorders.append(settle)
        controller = _EndWhenSettled(tcu, settle)
    tracer = None
    if trace_sim is not None:
        tracer = TraceRecorder(loop, trace_sim)
        recorders.append(tracer)
    extra = list(observers(loop)) if observers else []
    result = loop.run(controller, initial, duration_s, [*recorders, *extra])
    times = seq.times
    reasons = [r or f for r, f in zip(result.failure_reason, seq.failure, strict=True)]
    metrics = shift_metrics(params, direction, angles, contact.result(), times=times, phase=seq.phase,
                            failure_reason=reasons, failed=result.failed | (seq.phase == ShiftPhase.FAILED),
                            duration_s=duration_s, settled=None if settle is None else settle.settled)
    return ShiftRun(strategy, direction, metrics, times.phase_start_s, times.events, result,
                    tracer.trace() if tracer else None, trace_sim, times.torque_recovered_s.copy(), tcu,
                    None if settle is None else settle.settled.copy())


def shift_metrics(params: Params, direction: ShiftDirection, angles: np.ndarray, cm: ContactMetrics, *,
                  times: ShiftTimes | None, phase: np.ndarray | None, failure_reason: list[str], failed: np.ndarray,
                  duration_s: float, settled: np.ndarray | None = None) -> ShiftMetrics:
    """The metrics of a shift batch from the plant's contact metrics ``cm`` and the sequencer's bookkeeping.

    ``times`` and ``phase`` are the sequencer's (None when it ran elsewhere: the real-time run's plant side, then
    the shift time and the state at the tips are unknown); ``failure_reason`` and ``failed`` are the loop's and the
    sequencer's merged; ``settled`` (nsim,) the simulations a :class:`SettleMonitor` ended after the torque was
    recovered (finished too). A shift counts as done only if it finished and the target ring's teeth carry the torque.
    """
    reasons = list(failure_reason)
    teeth = cm.final_circumferential_torque_n_m
    nan = np.full(len(angles), np.nan)
    tips_w, tips_th, predicted = cm.tips_delta_omega_rad_per_s, cm.tips_delta_theta_rad, _predicted_clash(cm, params)
    if times is None:
        shift_time, recovered = nan, None
    else:
        finished = ~np.isnan(times.phase_start_s[:, ShiftPhase.DONE])
        if settled is not None:
            finished |= settled & ~np.isnan(times.torque_recovered_s)
        done_t = np.where(finished, times.torque_recovered_s, np.nan)
        not_done = np.isnan(done_t)
        for i in np.flatnonzero(not_done):
            if not reasons[i]:
                reasons[i] = f"not finished within {duration_s} s (phase {ShiftPhase(int(phase[i])).name})"
        expected = expected_teeth_torque_n_m(params, direction)
        recovered = ~not_done & (teeth >= RECOVERED_TORQUE_FRACTION * expected)
        for i in np.flatnonzero(~not_done & ~recovered):
            reasons[i] = reasons[i] or (f"torque not recovered: the target ring's teeth carry {teeth[i]:.1f} N·m at "
                                        f"the end, expected {expected:.1f} N·m (T_new·i_new)")
        shift_time = np.where(recovered, done_t, np.nan) - params.shift.command_time_s
    return ShiftMetrics(
        initial_angle_rad=angles, shift_time_s=shift_time,
        engagement_time_s=cm.engaged_s - cm.neutral_s, peak_axial_force_n=cm.peak_axial_force_n,
        peak_loaded_axial_force_n=cm.peak_loaded_axial_force_n,
        peak_circumferential_torque_n_m=cm.peak_circumferential_torque_n_m, clash_events=cm.clash_events,
        engaged=~np.isnan(cm.engaged_s), failed=failed, failure_reason=reasons, tracking_rms_mm=cm.tracking_rms_mm,
        tracking_rms_true_mm=cm.tracking_rms_true_mm, shift_energy_j=cm.shift_energy_j,
        tips_delta_omega_rad_per_s=tips_w, tips_delta_theta_rad=tips_th, predicted_clash=predicted,
        torque_recovered=recovered, final_teeth_torque_n_m=teeth,
        **{name: getattr(cm, name) for name in VEHICLE_METRICS})
