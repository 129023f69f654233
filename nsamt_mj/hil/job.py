"""What a real-time run runs: the job (tracking or shift), its controller and its plant, built exactly as the offline
runs of :mod:`nsamt_mj.track` and :mod:`nsamt_mj.shift` build them, and the offline run itself.

The controller objects are the offline ones (:class:`~nsamt_mj.track.TrackingController`; for a shift the
:class:`~nsamt_mj.controllers.tcu.Tcu`, estimator and sequencer, built from the controller's view of the parameters)
made with the same arguments; the plant is the same :class:`~nsamt_mj.sim.ClosedLoop` (a batch of one) with the same
environment (:class:`~nsamt_mj.environment.Environment`) and the same sensor models
(:class:`~nsamt_mj.sensor_models.SensorModels`), from the same initial state. So the controller process receives
what the offline controller receives (the sensor models' readings), and the comparison isolates timing. The tracking
job's plant steps the tracking model without what only tooth contact uses
(:mod:`~nsamt_mj.hil.tracking_plant`): the same steps bit for bit, at a lower cost per step.
"""

from __future__ import annotations

import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from nsamt_mj import geometry
from nsamt_mj.controllers.phases import ShiftPhase
from nsamt_mj.controllers.sequencer import ShiftSequencer, Strategy, parse_enum
from nsamt_mj.controllers.strategy import ShiftGeometry
from nsamt_mj.controllers.tcu import Tcu
from nsamt_mj.controllers.tracking import ShiftActuatorTracker, TrackingLaw
from nsamt_mj.controllers.trajectory import SleeveTrajectory, plan_move
from nsamt_mj.driveline import ShiftDirection, tracking_error_m
from nsamt_mj.environment import Environment, plant_model
from nsamt_mj.errors import ParameterError
from nsamt_mj.hil.trace_log import StepLog
from nsamt_mj.hil.tracking_plant import tracking_plant_model
from nsamt_mj.interfaces import Controller, Observer, TickRecord
from nsamt_mj.metrics import ContactMetrics, ContactMetricsRecorder
from nsamt_mj.model import compile_model
from nsamt_mj.params import Params, controller_view, dumps
from nsamt_mj.sensor_models import SensorModels
from nsamt_mj.shift import MAX_SHIFT_DURATION_S, run_shift, shift_initial_state, shift_metrics
from nsamt_mj.sim import ClosedLoop, Trace
from nsamt_mj.state import InitialState, make_state
from nsamt_mj.track import TrackingController, run_tracking, settling_time_s

JOBS = ("track", "shift")
TRACK_START_S = 0.01
"""Start of the tracked move [s]: the value :func:`nsamt_mj.track.run_tracking` uses (a few ticks of holding)."""


@dataclass(frozen=True)
class HilJob:
    """One real-time job.

    Args:
      job: "track" (the Fig. 14 case: ESO + backstepping follows the neutral → engaged move, no tooth contact) or
        "shift" (the full shift of ``strategy``).
      strategy: "active" or "conventional" (shift only).
      direction: "up" or "down" (shift only).
      initial_angle_rad: relative angle sleeve − target ring at the start (shift only) [rad].
      law: the shift actuator's tracking law.
      hold_s: holding after the tracked move (track only) [s].
      duration_s: cut the run off after this simulated time [s] (None: the offline run's duration).
      tcu_delay_ticks: the command delay the TCU is told (shift only; :class:`~nsamt_mj.controllers.tcu.Tcu`'s
        ``command_delay_ticks``): 0, the offline run's TCU; 1, a TCU that works at the instant its commands act on
        the bench, compared with the same offline run (no delay, a TCU told none): what the compensation is for.
    """

    job: str = "track"
    strategy: str = "active"
    direction: str = "up"
    initial_angle_rad: float = math.radians(5.0)
    law: str = "backstepping"
    hold_s: float = 0.3
    duration_s: float | None = None
    tcu_delay_ticks: int = 0

    def __post_init__(self) -> None:
        if self.job not in JOBS:
            raise ParameterError(f"job = {self.job!r} is invalid; valid: {', '.join(map(repr, JOBS))}")
        parse_enum(Strategy, "strategy", self.strategy)
        parse_enum(ShiftDirection, "direction", self.direction)
        parse_enum(TrackingLaw, "law", self.law)
        if isinstance(self.tcu_delay_ticks, bool) or not isinstance(self.tcu_delay_ticks, int) or (
                self.tcu_delay_ticks < 0):
            raise ParameterError(f"tcu_delay_ticks = {self.tcu_delay_ticks!r} is invalid; valid: an int ≥ 0")
        if not (self.hold_s >= 0 and math.isfinite(self.hold_s)):
            raise ParameterError(f"hold_s = {self.hold_s!r} must be non-negative and finite")
        if self.duration_s is not None and not (self.duration_s > 0 and math.isfinite(self.duration_s)):
            raise ParameterError(f"duration_s = {self.duration_s!r} must be positive and finite")

    @property
    def name(self) -> str:
        if self.job == "track":
            return "track"
        told = f"_tcu_delay_{self.tcu_delay_ticks}" if self.tcu_delay_ticks else ""
        return f"shift_{self.direction}_{self.strategy}{told}"

    def description(self, params: Params) -> str:
        """Everything both processes must agree on, as text (its hash is the link's job fingerprint)."""
        return f"{self!r}\n{dumps(params)}"


def make_controller(job: HilJob, params: Params) -> Controller:
    """The offline run's controller for ``job``, a batch of one: :func:`~nsamt_mj.track.run_tracking`'s
    :class:`~nsamt_mj.track.TrackingController`, or :func:`~nsamt_mj.shift.run_shift`'s TCU."""
    if job.job == "track":
        return TrackingController(controller_view(params), 1, job.law, track_trajectory(params), np.zeros(1))
    seq = ShiftSequencer(controller_view(params), 1, job.strategy, job.direction, job.law)
    # The TCU's prior, as run_shift gives it: driving at the shift speed the initial state is built with.
    return Tcu.after_driving(seq, np.full(1, params.driveline.output_speed_rad_per_s),
                             command_delay_ticks=job.tcu_delay_ticks)


@dataclass
class Plant:
    """The plant side of a job: the closed loop (a batch of one), its initial state, duration and observers."""

    loop: ClosedLoop
    initial: InitialState
    duration_s: float
    log: StepLog
    """the per-step columns of the comparison, logged as each tick is stepped."""
    contact: ContactMetricsRecorder | None

    @property
    def observers(self) -> list[Observer]:
        """The observers that need each tick with its command's logged signals (the shift's contact metrics)."""
        return [] if self.contact is None else [self.contact]

    @property
    def initial_drive_torque_n_m(self) -> float:
        """The drive motor's torque in the initial state [N·m]: what its command holds before the first answer."""
        return float(self.initial.act[0, self.loop.index.act["drive_motor"]])


def make_plant(job: HilJob, params: Params, *, nthread: int = 1, model: mujoco.MjModel | None = None) -> Plant:
    """The plant of ``job`` as the offline run builds it (``nthread`` does not change the result).

    The tracking job's model is :func:`~nsamt_mj.hil.tracking_plant.tracking_plant_model` (the tracking model
    without the tooth geoms and contact sensors, the same steps bit for bit, faster); ``model`` replaces it (the
    model of :func:`~nsamt_mj.track.tracking_model`, for comparison).
    """
    if model is None:
        model = tracking_plant_model(params) if job.job == "track" else compile_model(params)
    loop = plant_loop(job, params, model if job.job == "track" else plant_model(model, params), nthread=nthread)
    if job.job == "track":
        initial = make_state(model, params, sleeve_position_m=0.0, output_speed_rad_per_s=0.0,
                             motor_speed_rad_per_s=0.0)
        duration = trajectory_end_s(params) + job.hold_s
        contact = None
    else:
        direction = parse_enum(ShiftDirection, "direction", job.direction)
        initial = shift_initial_state(params, direction, np.array([job.initial_angle_rad]), model)
        duration = MAX_SHIFT_DURATION_S
        engaged_m = ShiftGeometry.of(params, direction).engaged_m
        contact = ContactMetricsRecorder(loop, params, direction.target_ring,
                                         clash_threshold_n=params.shift.clash_force_threshold_n, engaged_m=engaged_m)
    if job.duration_s is not None:
        duration = min(duration, job.duration_s)
    log = StepLog(loop.index, finger_length_m=params.shift_actuator.finger_length_m,
                  nticks=round(duration / params.simulation.control_period_s), substeps=loop.substeps)
    return Plant(loop, initial, duration, log, contact)


def plant_loop(job: HilJob, params: Params, model: mujoco.MjModel, *, nthread: int = 1) -> ClosedLoop:
    """The closed loop (a batch of one) of ``job``'s plant on ``model`` (the plant's own: with the environment's
    actuators), as :func:`make_plant` builds it."""
    # The road load and the sleeve interference are the plant's environment, as offline; the controller reads the
    # sensor models.
    if job.job == "track":
        # The tracking model has collision detection off already: the contact gate would only test every tick.
        return ClosedLoop(model, params, 1, nthread=nthread, environment=Environment(params, 1, road_load_n_m=0.0),
                          sensors=SensorModels(params, 1), contact_gate=False)
    return ClosedLoop(model, params, 1, nthread=nthread, environment=Environment(params, 1),
                      sensors=SensorModels(params, 1))


class TickTimer:
    """Observer recording the wall time of every tick (controller + physics + observers) [s]."""

    def __init__(self) -> None:
        self.stamps: list[int] = [time.perf_counter_ns()]

    def on_tick(self, record: TickRecord) -> None:
        self.stamps.append(time.perf_counter_ns())

    def costs_s(self) -> np.ndarray:
        return np.diff(np.asarray(self.stamps, np.int64)) * 1e-9


@dataclass
class OfflineRun:
    """The offline closed loop of a job: its trace, metrics and the wall time of every tick."""

    trace: Trace
    metrics: dict
    tick_cost_s: np.ndarray
    wall_time_s: float


def run_offline(job: HilJob, params: Params) -> OfflineRun:
    """The job's offline run, through :func:`~nsamt_mj.track.run_tracking` or :func:`~nsamt_mj.shift.run_shift`."""
    timer = TickTimer()
    t0 = time.perf_counter()
    if job.job == "track":
        res = run_tracking(params, job.law, hold_s=job.hold_s, observers=lambda loop: [timer])
        trace = res.trace
        metrics = tracking_metrics(params, trace, res.trajectory_end_s)
    else:
        kw = {} if job.duration_s is None else {"duration_s": job.duration_s}
        run = run_shift(params, job.strategy, [job.initial_angle_rad], direction=job.direction, law=job.law,
                        observers=lambda loop: [timer], **kw)
        trace, metrics = run.trace, run.metrics.summary(0)
    return OfflineRun(trace, metrics, timer.costs_s(), time.perf_counter() - t0)


def tracking_metrics(params: Params, trace: Trace | Mapping[str, np.ndarray], trajectory_end_s: float) -> dict:
    """The tracking table's numbers from a trace or its columns (as :func:`~nsamt_mj.track.run_tracking` computes
    them)."""
    ref = trace["signal/sleeve_reference_m"]
    err = tracking_error_m(params.shift_actuator.finger_length_m, trace["shift_shaft_position_rad"], ref)
    err_true = trace["sleeve_position_m"] - ref
    settle = settling_time_s(trace["time_s"], err, trajectory_end_s, 0.05e-3)

    def num(x: float) -> float | None:
        return float(x) if math.isfinite(x) else None

    return {"rms_error_mm": num(np.sqrt(np.mean(err**2)) * 1e3), "max_error_mm": num(np.max(np.abs(err)) * 1e3),
            "rms_true_error_mm": num(np.sqrt(np.mean(err_true**2)) * 1e3),
            "max_true_error_mm": num(np.max(np.abs(err_true)) * 1e3),
            "settling_time_ms": num(settle * 1e3),
            "max_abs_voltage_v": num(float(np.max(np.abs(trace["shift_voltage_v"]))))}


def track_trajectory(params: Params) -> SleeveTrajectory:
    """The tracking job's planned move, neutral → engaged, as :func:`~nsamt_mj.track.run_tracking` plans it."""
    layout = geometry.axial_layout(params.teeth)
    return plan_move(np.zeros(1), np.full(1, layout.engaged_m), limits=ShiftActuatorTracker(params, 1).limits,
                     start_time_s=np.full(1, TRACK_START_S))


def trajectory_end_s(params: Params) -> float:
    """End of the tracking job's planned move [s]."""
    return float(track_trajectory(params).end_time_s[0])


def shift_summary(job: HilJob, params: Params, cm: ContactMetrics, sequencer: dict | None, duration_s: float,
                  failed: bool, failure: str) -> dict:
    """The shift metrics of a real-time run, as :func:`~nsamt_mj.shift.run_shift` assembles them offline.

    The contact metrics ``cm`` are the plant's; the shift time and the relative state at the tips come from the
    controller's sequencer (``sequencer``: its ``times``, ``phase`` and ``failure``; None when the controller ran
    elsewhere, then those fields are None).
    """
    direction = parse_enum(ShiftDirection, "direction", job.direction)
    times = phase = None
    if sequencer is not None:
        times, phase = sequencer["times"], sequencer["phase"]
        failed = failed or bool(phase[0] == ShiftPhase.FAILED)
        failure = failure or sequencer["failure"][0]
    metrics = shift_metrics(params, direction, np.array([job.initial_angle_rad]), cm, times=times, phase=phase,
                            failure_reason=[failure], failed=np.array([failed]), duration_s=duration_s)
    return metrics.summary(0)


def sequencer_summary(controller: Controller) -> dict | None:
    """What the plant side needs of a shift controller's bookkeeping after the run (picklable)."""
    if not isinstance(controller, Tcu):
        return None
    seq = controller.sequencer
    return {"times": seq.times, "phase": seq.phase.copy(), "failure": list(seq.failure)}


def trace_columns(trace: Trace, names: Sequence[str] = ("time_s", "sleeve_position_m", "sleeve_travel_sensor_m",
                                                      "shift_shaft_position_rad",
                                                      "shift_voltage_v", "drive_torque_n_m",
                                                      "drive_motor_velocity_rad_per_s",
                                                      "output_shaft_velocity_rad_per_s",
                                                      "signal/sleeve_reference_m")) -> dict[str, np.ndarray]:
    """The columns of a trace the comparison needs (small enough to pass between processes)."""
    return {n: np.asarray(trace[n]).copy() for n in names if n in trace}
