"""The transmission control unit (TCU) of a shift: what runs on the controller, fed only by its sensors.

:class:`Tcu` is the closed loop's controller for a shift. It receives the :class:`~nsamt_mj.interfaces.Readings`
the loop's sensor models deliver (``nsamt_mj.sensor_models``, on the plant's side of the loop) and at each tick

1. steps the state estimator (:class:`~nsamt_mj.controllers.estimator.DrivelineEstimator`) on them and predicts
   both sides of the dog clutch to the tick's instant (telling it when the drive motor turns free, where it fits
   the motor's real torque gain);
2. gives the :class:`~nsamt_mj.controllers.sequencer.ShiftSequencer` those estimates as its measurements,
   Eq. 20's Δf from the output shaft's estimated deceleration, the motor's fitted lag and gain and the estimate's
   uncertainty;
3. tells the estimator the torque demand it sent.

It is built from :func:`nsamt_mj.params.controller_view`: the plant's environment (road load and its variation,
the sleeve interference) and the drive motor's true lag and gain are unreadable to it. It never sees the plant's
state either: this package does not import the simulation (an import-linter contract).
"""

from __future__ import annotations

import numpy as np

from nsamt_mj import driveline
from nsamt_mj.controllers.estimator import DrivelineEstimator
from nsamt_mj.controllers.phases import ENGAGE_I, SYNCHRONIZE_I
from nsamt_mj.controllers.sequencer import ShiftSequencer
from nsamt_mj.driveline import gear_ratios
from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import Commands, Measurements, Readings


class Tcu:
    """A shift sequencer behind the state estimator (module docstring).

    Args:
      sequencer: the shift's sequencer, built from the controller's view of the parameters.
      initial_output_speed_rad_per_s, initial_motor_speed_rad_per_s: (nsim,) the estimator's prior: the speeds the
        TCU's sensors showed while it was driving before the shift.
      command_delay_ticks: whole ticks between reading a tick's samples and its commands acting (a bench whose
        controller writes its outputs at the next tick: 1). The TCU then works at the instant its commands will act:
        the estimate is predicted there under the demands already sent (a Smith predictor; the estimator knows when
        each demand acts), the shift-shaft angle extrapolated there at its measured speed, and the sequencer's
        clock is that instant.
    """

    def __init__(self, sequencer: ShiftSequencer, *, initial_output_speed_rad_per_s: np.ndarray,
                 initial_motor_speed_rad_per_s: np.ndarray, command_delay_ticks: int = 0) -> None:
        if isinstance(command_delay_ticks, bool) or not isinstance(command_delay_ticks, int | np.integer) or (
                command_delay_ticks < 0):
            raise ParameterError(f"command_delay_ticks = {command_delay_ticks!r} is invalid; valid: an int in "
                                 f"[0, inf)")
        self.sequencer = sequencer
        params = self.params = sequencer.params
        self.nsim = sequencer.nsim
        self.command_delay_s = int(command_delay_ticks) * params.simulation.control_period_s
        self.estimator = DrivelineEstimator(params, self.nsim,
                                            initial_output_speed_rad_per_s=initial_output_speed_rad_per_s,
                                            initial_motor_speed_rad_per_s=initial_motor_speed_rad_per_s)
        self.i_old, self.i_new = gear_ratios(params.driveline, sequencer.direction)
        self._prev_shift = None
        self.delta_theta_std_rad = np.zeros(self.nsim)
        self.output_inertia_kg_m2 = driveline.output_inertia_kg_m2(params)

    @classmethod
    def after_driving(cls, sequencer: ShiftSequencer, output_speed_rad_per_s: np.ndarray, *,
                      command_delay_ticks: int = 0) -> Tcu:
        """The TCU of a shift that starts from driving in the old gear at ``output_speed_rad_per_s`` (nsim,): its
        estimator's prior is the speeds its sensors showed then (the motor at i_old times the output)."""
        w_out = np.asarray(output_speed_rad_per_s, float)
        i_old, _ = gear_ratios(sequencer.params.driveline, sequencer.direction)
        return cls(sequencer, initial_output_speed_rad_per_s=w_out, initial_motor_speed_rad_per_s=i_old * w_out,
                   command_delay_ticks=command_delay_ticks)

    @property
    def done(self) -> np.ndarray:
        return self.sequencer.done

    def step(self, readings: Readings) -> Commands:
        t = float(readings.time_s) + self.command_delay_s  # when this tick's commands act
        # The drive motor turns free (only the idlers on it) while the sleeve is in neutral: there its acceleration
        # shows the motor's real torque gain (the estimator fits it).
        ph = self.sequencer.phase
        synchronizing = ph == SYNCHRONIZE_I
        self.estimator.set_motor_free(synchronizing)
        self.estimator.step(readings)
        est = self.estimator.at(t)
        shift_read = readings.shift_shaft_angle_rad
        period = self.params.simulation.control_period_s
        shift_speed = np.zeros(self.nsim) if self._prev_shift is None else (shift_read - self._prev_shift) / period
        self._prev_shift = shift_read.copy()
        shift_angle = shift_read + shift_speed * self.command_delay_s
        current = readings.shift_motor_current_a
        seen = Measurements(
            time_s=np.full(self.nsim, t), shift_shaft_angle_rad=shift_angle, shift_shaft_speed_rad_per_s=shift_speed,
            motor_angle_rad=est.motor[:, 0], motor_speed_rad_per_s=est.motor[:, 1],
            output_angle_rad=est.output[:, 0], output_speed_rad_per_s=est.output[:, 1],
            shift_motor_current_a=np.full(self.nsim, np.nan) if current is None else current,
            drive_torque_n_m=est.drive_torque_n_m)
        rel = est.relative(self.i_new, self.estimator.j_in)
        # The sequencer takes Eq. 20's Δf as a road load on the output inertia: give it the output's estimated
        # lumped deceleration as that load. The motor side's unmodelled acceleration stays out: it flips with the
        # bang-bang torque faster than the filter follows, and the alignment's feedback handles it as before.
        # In gear the output's acceleration is the drive torque's and the driveline's doing, so until the sleeve is
        # in neutral the TCU plans with its calibrated nominal road load (``driveline.road_load_n_m``).
        neutral = synchronizing | (ph == ENGAGE_I)
        if neutral.any():
            measured = -est.output[:, 2] * self.output_inertia_kg_m2 * np.sign(est.output[:, 1])
            self.sequencer.road_load_n_m = np.where(neutral, measured, self.params.driveline.road_load_n_m)
        else:
            self.sequencer.road_load_n_m = np.full(self.nsim, self.params.driveline.road_load_n_m)
        self.delta_theta_std_rad = rel.delta_theta_std_rad
        self.sequencer.set_motor_model(self.estimator.torque_lag_s, self.estimator.torque_gain)
        self.sequencer.set_estimate_uncertainty(rel.delta_theta_std_rad, rel.delta_omega_std_rad_per_s)
        cmd = self.sequencer.step(seen)
        self.estimator.command(t, cmd.drive_torque_demand_n_m)
        return cmd
