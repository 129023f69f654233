"""The tracking experiment (Sec. 4, Fig. 12): the sleeve follows a planned trajectory from neutral to engaged on the
real plant (dcmotor, fork spring, hub friction, the time-varying disturbance, optional model error), once with
ESO + backstepping and once with PID, from the same state. The target ring is aligned, so no tooth touches.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np
import scipy.signal

from nsamt_mj import disturbance, geometry
from nsamt_mj.controllers.sequencer import parse_enum
from nsamt_mj.controllers.tracking import ShiftActuatorTracker, TrackingLaw
from nsamt_mj.controllers.trajectory import SleeveTrajectory, plan_move
from nsamt_mj.driveline import tracking_error_m
from nsamt_mj.environment import Environment
from nsamt_mj.interfaces import Commands, Measurements, Observer, Readings
from nsamt_mj.model import compile_model
from nsamt_mj.params import Params, controller_view
from nsamt_mj.sensor_models import SensorModels
from nsamt_mj.sim import ClosedLoop, Trace, TraceRecorder
from nsamt_mj.state import make_state

DISTURBANCE_BAND_HZ = 50.0
"""Band of the ESO's disturbance estimate that is compared with the injected disturbance (8 Hz by default) [Hz]."""
SETTLING_BAND_M = 0.05e-3
"""|error| band for the settling time [m]: 50 µm, the RMS error the tracking must beat."""


class TrackingController:
    """Closed-loop controller of the tracking experiment: a trajectory for the shift actuator, zero drive torque.

    It reads the shift-shaft angle and the time of its step's input: the sensor models' :class:`Readings` in
    :func:`run_tracking`, or the exact :class:`Measurements` of a loop without sensor models."""

    def __init__(self, params: Params, nsim: int, law: TrackingLaw | str, trajectory: SleeveTrajectory,
                 theta0_rad: np.ndarray) -> None:
        self.params = params
        self.tracker = ShiftActuatorTracker(params, nsim, law)
        self.tracker.reset(theta0_rad)
        self.tracker.follow(trajectory)
        self.nsim = nsim
        self.done = np.zeros(nsim, bool)

    def step(self, meas: Measurements | Readings) -> Commands:
        t = np.broadcast_to(np.asarray(meas.time_s, float), (self.nsim,))
        u = self.tracker.step(t, meas.shift_shaft_angle_rad)
        sig = self.tracker.signals()
        sig["tracking_active"] = np.ones(self.nsim)
        return Commands(shift_voltage_v=u, drive_torque_demand_n_m=np.zeros(self.nsim), signals=sig)


@dataclass
class TrackingResult:
    """One law's run: the per-step trace and the table's numbers."""

    law: TrackingLaw
    trace: Trace
    rms_error_mm: float
    max_error_mm: float
    rms_true_error_mm: float
    max_true_error_mm: float
    settling_time_ms: float
    max_abs_voltage_v: float
    eso_disturbance_correlation: float
    trajectory_end_s: float

    def as_dict(self) -> dict[str, float]:
        return {"rms_error_mm": self.rms_error_mm, "max_error_mm": self.max_error_mm,
                "rms_true_error_mm": self.rms_true_error_mm, "max_true_error_mm": self.max_true_error_mm,
                "settling_time_ms": self.settling_time_ms, "max_abs_voltage_v": self.max_abs_voltage_v}


def settling_time_s(time_s: np.ndarray, error_m: np.ndarray, t_end: float, band_m: float) -> float:
    """Time after the trajectory's end ``t_end`` from which |error| stays within ``band_m`` for the rest of the
    run [s]; NaN if it is still outside at the end of the run (not settled within the observed hold)."""
    outside = np.flatnonzero(np.abs(error_m) > band_m)
    if outside.size == 0:
        return 0.0
    last = outside[-1]
    if last == len(time_s) - 1:
        return float("nan")
    return max(0.0, float(time_s[last + 1] - t_end))


def tick_times_s(step_times_s: np.ndarray, params: Params) -> np.ndarray:
    """The start of the control tick each physics step (at ``step_times_s``, the times after the steps) belongs to:
    when the controller read the sensors the step's controls came from."""
    period = params.simulation.control_period_s
    return np.floor((step_times_s - 0.5 * params.simulation.timestep_s) / period) * period


def tracking_model(params: Params) -> mujoco.MjModel:
    """The model of the tracking run, with collision detection off.

    The ring is aligned and carries no torque, so no tooth ever touches: the contact pass would only test the
    1 000-odd candidate tooth pairs of every step and find nothing. Switched off (``mjDSBL_CONTACT``) the run is
    bit-identical (tested) at a fraction of the cost per step, which is what lets the real-time run hold 1 kHz.
    """
    model = compile_model(params)
    model.opt.disableflags |= int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    return model


def run_tracking(params: Params, law: TrackingLaw | str, *, hold_s: float = 0.3,
                 observers: Callable[[ClosedLoop], Sequence[Observer]] | None = None) -> TrackingResult:
    """Track the neutral → engaged trajectory with ``law``; ``hold_s`` of holding afterwards for settling."""
    law = parse_enum(TrackingLaw, "law", law)
    model = tracking_model(params)
    layout = geometry.axial_layout(params.teeth)
    # The sleeve interference of Sec. 4 is the environment's (no drive torque, no road load in this run); the
    # controller reads the shift-shaft angle sensor of params.sensors (realistic by default) and knows only the
    # controller's view of the parameters.
    loop = ClosedLoop(model, params, 1, environment=Environment(params, 1, road_load_n_m=0.0),
                      sensors=SensorModels(params, 1))
    initial = make_state(model, params, sleeve_position_m=0.0, output_speed_rad_per_s=0.0,
                         motor_speed_rad_per_s=0.0)
    t_start = 0.01  # a few ticks of holding first: the observer starts from rest, as the plant does
    traj = plan_move(np.zeros(1), np.full(1, layout.engaged_m), limits=ShiftActuatorTracker(params, 1).limits,
                     start_time_s=np.full(1, t_start))
    ctrl = TrackingController(controller_view(params), 1, law, traj, np.zeros(1))
    recorder = TraceRecorder(loop, 0)
    t_end = float(traj.end_time_s[0])
    extra = list(observers(loop)) if observers else []
    loop.run(ctrl, initial, t_end + hold_s, [recorder, *extra])
    tr = recorder.trace()
    ref = tr["signal/sleeve_reference_m"]
    err = tracking_error_m(params.shift_actuator.finger_length_m, tr["shift_shaft_position_rad"], ref)
    err_true = tr["sleeve_position_m"] - ref
    # The ESO's disturbance estimate against the injected one, both as d [rad/s³], at the control ticks (the
    # estimate is held between ticks) while the disturbance acts.
    # The estimate is compared in the disturbance's band: the sensor's quantisation and noise put broadband noise on
    # it that the plant filters anyway (zero-phase, so the band limit adds no lag of its own).
    b, a = scipy.signal.butter(2, DISTURBANCE_BAND_HZ, fs=1.0 / params.simulation.timestep_s)
    d_hat = scipy.signal.filtfilt(b, a, tr["signal/eso_disturbance_rad_per_s3"])
    d_true = disturbance.lumped_disturbance_rad_per_s3(tick_times_s(tr["time_s"], params), params)
    on = tr["time_s"] >= max(params.disturbance.onset_s, t_start)
    corr = float(np.corrcoef(d_hat[on], d_true[on])[0, 1]) if np.std(d_true[on]) > 0 else float("nan")
    return TrackingResult(
        law=law, trace=tr,
        rms_error_mm=float(np.sqrt(np.mean(err**2)) * 1e3), max_error_mm=float(np.max(np.abs(err)) * 1e3),
        rms_true_error_mm=float(np.sqrt(np.mean(err_true**2)) * 1e3),
        max_true_error_mm=float(np.max(np.abs(err_true)) * 1e3),
        settling_time_ms=settling_time_s(tr["time_s"], err, t_end, SETTLING_BAND_M) * 1e3,
        max_abs_voltage_v=float(np.max(np.abs(tr["shift_voltage_v"]))),
        eso_disturbance_correlation=corr, trajectory_end_s=t_end)
