"""Shifts as a TCU runs them: the plant's environment apart, sensor models and the state estimator in between.

:class:`SensedShiftController` wraps a :class:`~nsamt_mj.controllers.sequencer.ShiftSequencer` for the closed
loop. At each tick it

1. feeds the sensor models (:mod:`nsamt_mj.sensor_models`) the per-physics-step joint sensors of the tick that
   ran (it is also the loop's observer) and reads what reaches the TCU, with timestamps and delays;
2. steps the estimator (:class:`~nsamt_mj.controllers.estimator.DrivelineEstimator`) and predicts both sides of
   the dog clutch to the tick's instant;
3. gives the sequencer those estimates as its measurements and Eq. 20's Δf from the output shaft's estimated
   deceleration — never the true road load;
4. tells the estimator the torque demand it sent. The closed loop owns the environment and writes its road load
   and sleeve interference into the plant (the sequencer's guesses of them go nowhere).

:func:`run_sensed_shift` runs one batch of shifts like that on the plant with the true drive-motor lag and gain
(:func:`~nsamt_mj.environment.plant_model`) and returns the robustness metrics per simulation.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from nsamt_mj import driveline
from nsamt_mj.controllers.estimator import DrivelineEstimator
from nsamt_mj.controllers.sequencer import ShiftPhase, ShiftSequencer
from nsamt_mj.controllers.tracking import TrackingLaw
from nsamt_mj.driveline import ShiftDirection, gear_ratios
from nsamt_mj.interfaces import Commands, Measurements, TickRecord
from nsamt_mj.model import Index
from nsamt_mj.params import Params
from nsamt_mj.sensor_models import SensorModels, StepAngles, Truth
from nsamt_mj.shift import run_shift
from nsamt_mj.sim import Trace


class SensedShiftController:
    """A shift sequencer behind sensor models and an estimator, with the environment apart (module docstring).

    It is both the loop's controller and an observer of its per-step records (pass it in both roles).
    """

    def __init__(self, sequencer: ShiftSequencer, params: Params, index: Index, direction: ShiftDirection, *,
                 initial_output_speed_rad_per_s: np.ndarray,
                 initial_motor_speed_rad_per_s: np.ndarray, sim_ids: np.ndarray | None = None) -> None:
        self.sequencer = sequencer
        self.params = params
        self.nsim = sequencer.nsim
        self.sensors = SensorModels(params, self.nsim, sim_ids=sim_ids)
        self.estimator = DrivelineEstimator(params, self.nsim,
                                            initial_output_speed_rad_per_s=initial_output_speed_rad_per_s,
                                            initial_motor_speed_rad_per_s=initial_motor_speed_rad_per_s)
        self.i_old, self.i_new = gear_ratios(params.driveline, direction)
        self.dt = params.simulation.timestep_s
        s = index.sensor
        self._out, self._motor = s["output_shaft_pos"], s["drive_motor_pos"]
        self._torque = s["drive_motor_torque"]
        self._prev_shift = None
        self.delta_theta_std_rad = np.zeros(self.nsim)
        self.road_load_estimate_n_m = np.zeros(self.nsim)
        self.sequencer_output_inertia = driveline.output_inertia_kg_m2(params)

    @property
    def done(self) -> np.ndarray:
        return self.sequencer.done

    def on_tick(self, record: TickRecord) -> None:
        """The tick's per-step sensors (each computed at the state its step started from)."""
        sd = record.sensordata
        self.sensors.observe(StepAngles(record.time_s - self.dt, sd[:, :, self._out][..., 0],
                                        sd[:, :, self._motor][..., 0], sd[:, :, self._torque][..., 0]))

    def _coupled_ratio(self) -> np.ndarray:
        """The gear the TCU knows to be engaged, from the sequencer's phase (0 in neutral)."""
        ph = self.sequencer.phase
        return np.where(ph <= ShiftPhase.DISENGAGE, self.i_old,
                        np.where(ph >= ShiftPhase.TORQUE_RECOVERY, self.i_new, 0.0))

    def step(self, meas: Measurements) -> Commands:
        t = float(meas.time_s[0])
        truth = Truth(t, meas.output_angle_rad, meas.output_speed_rad_per_s, meas.motor_angle_rad,
                      meas.motor_speed_rad_per_s, meas.shift_shaft_angle_rad, meas.drive_torque_n_m)
        readings = self.sensors.read(truth)
        self.estimator.step(readings)
        est = self.estimator.at(t)
        shift_angle = readings.shift_shaft_angle_rad
        period = self.params.simulation.control_period_s
        shift_speed = np.zeros(self.nsim) if self._prev_shift is None else (shift_angle - self._prev_shift) / period
        self._prev_shift = shift_angle.copy()
        seen = Measurements(
            time_s=meas.time_s, shift_shaft_angle_rad=shift_angle, shift_shaft_speed_rad_per_s=shift_speed,
            motor_angle_rad=est.motor[:, 0], motor_speed_rad_per_s=est.motor[:, 1],
            output_angle_rad=est.output[:, 0], output_speed_rad_per_s=est.output[:, 1],
            shift_motor_current_a=meas.shift_motor_current_a, drive_torque_n_m=est.drive_torque_n_m)
        rel = est.relative(self.i_new, self.estimator.j_in)
        # The sequencer takes Eq. 20's Δf as a road load on the output inertia: give it the output's estimated
        # lumped deceleration as that load. The motor side's unmodelled acceleration stays out: it flips with the
        # bang-bang torque faster than the filter follows, and the alignment's feedback handles it as before.
        # In gear the output's acceleration is the drive torque's and the driveline's doing, so until the sleeve is
        # in neutral the TCU plans with its calibrated nominal road load (not the simulation's, not its step).
        ph = self.sequencer.phase
        neutral = (ph == ShiftPhase.SYNCHRONIZE) | (ph == ShiftPhase.ENGAGE)
        measured = -est.output[:, 2] * self.sequencer_output_inertia * np.sign(est.output[:, 1])
        self.sequencer.road_load_n_m = np.where(neutral, measured, self.params.driveline.road_load_n_m)
        self.road_load_estimate_n_m = est.road_load_n_m(self._coupled_ratio())
        self.delta_theta_std_rad = rel.delta_theta_std_rad
        lag = getattr(self.sequencer.strategy_impl, "set_motor_lag", None)
        if lag is not None:
            lag(self.estimator.torque_lag_s)
        cmd = self.sequencer.step(seen)
        self.estimator.command(t, cmd.drive_torque_demand_n_m)
        return cmd


@dataclass
class RobustnessResult:
    """Per-simulation outcome of a sensed shift batch, each (nsim,)."""

    clash_events: np.ndarray
    peak_axial_force_n: np.ndarray
    """during the engagement, before the flanks carry torque [N]."""
    peak_circumferential_torque_n_m: np.ndarray
    """at the target ring's teeth over the whole run: the backlash take-up and the torque recovery [N·m]."""
    shift_time_s: np.ndarray
    """command → torque recovered (NaN if not finished)."""
    failed: np.ndarray
    failure_reason: list[str]
    trace: Trace | None = None
    """the per-step trace of simulation ``trace_sim`` (None if not asked for)."""


def run_sensed_shift(params: Params, strategy: str, initial_angle_rad: Sequence[float] | np.ndarray, *,
                     direction: ShiftDirection | str = ShiftDirection.UP,
                     output_speed_rad_per_s: np.ndarray | float | None = None,
                     road_load_n_m: np.ndarray | float | None = None, nthread: int = 0,
                     duration_s: float = 1.0, trace_sim: int | None = None) -> RobustnessResult:
    """One batch of shifts, one per initial angle, through sensors and estimator on the true plant: the main job's
    ``run_shift(sensing=True)``, with the shift counted done when the sequencer finished it (whatever the teeth
    carry: a robustness sweep asks about clashes and times), and scalar speeds and loads broadcast."""
    angles = np.atleast_1d(np.asarray(initial_angle_rad, float))
    nsim = len(angles)
    w_out = np.broadcast_to(np.asarray(params.driveline.output_speed_rad_per_s if output_speed_rad_per_s is None
                                       else output_speed_rad_per_s, float), (nsim,)).copy()
    load = None if road_load_n_m is None else np.broadcast_to(np.asarray(road_load_n_m, float), (nsim,)).copy()
    run = run_shift(params, strategy, angles, direction=direction, law=TrackingLaw.BACKSTEPPING, trace_sim=trace_sim,
                    nthread=nthread, duration_s=duration_s, output_speed_rad_per_s=w_out, road_load_n_m=load,
                    sensing=True)
    m = run.metrics
    done = np.isfinite(run.phase_start_s[:, ShiftPhase.DONE])
    shift_time = np.where(done, run.torque_recovered_s - params.shift.command_time_s, np.nan)
    return RobustnessResult(m.clash_events, m.peak_axial_force_n, m.peak_circumferential_torque_n_m, shift_time,
                            ~done, list(m.failure_reason), run.trace)
