"""The shift sequence (Sec. 2.1, 3.1) of a batch: the phase machine every strategy shares, with the drive motor's
part delegated to a strategy object (:class:`~nsamt_mj.controllers.active.ActiveStrategy`,
:class:`~nsamt_mj.controllers.conventional.ConventionalStrategy`) and the event times recorded by an observer
(:class:`~nsamt_mj.controllers.shift_times.ShiftTimes`). The phases are described in
:mod:`nsamt_mj.controllers.phases`.
"""

from __future__ import annotations

import enum

import numpy as np

from nsamt_mj import geometry
from nsamt_mj.controllers.active import ActiveStrategy
from nsamt_mj.controllers.conventional import ConventionalStrategy
from nsamt_mj.controllers.phases import (
    DISENGAGE_I,
    DONE_I,
    DRIVE_I,
    ENGAGE_I,
    FAILED_I,
    TORQUE_RECOVERY_I,
    TORQUE_REDUCTION_I,
    PhaseMachine,
    ShiftPhase,
)
from nsamt_mj.controllers.shift_times import ShiftTimes
from nsamt_mj.controllers.strategy import ShiftGeometry, ShiftStrategy, ShiftTick, Strategy
from nsamt_mj.controllers.tracking import ShiftActuatorTracker, TrackingLaw
from nsamt_mj.driveline import ShiftDirection, sleeve_travel_m
from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import Commands, Measurements
from nsamt_mj.params import Params

RECOVERED_TOLERANCE = 0.05
"""The torque counts as recovered within this fraction of the new gear's torque (of 1 N·m at least)."""

# Module constants: an Enum member's lookup costs about a microsecond, and a tick compares phases a dozen times.
_DRIVE, _TORQUE_REDUCTION, _DISENGAGE, _SYNCHRONIZE, _ENGAGE, _TORQUE_RECOVERY, _DONE, _FAILED = ShiftPhase

_STRATEGIES: dict[Strategy, type] = {Strategy.ACTIVE: ActiveStrategy, Strategy.CONVENTIONAL: ConventionalStrategy}


def parse_enum(kind: type[enum.Enum], name: str, value: object) -> enum.Enum:
    """``kind(value)`` or a ParameterError naming the argument and the valid values."""
    try:
        return kind(value)
    except ValueError:
        valid = ", ".join(repr(m.value) for m in kind)
        raise ParameterError(f"{name} = {value!r} is invalid; valid: {valid}") from None


class ShiftSequencer:
    """The complete shift controller for the closed loop (:class:`~nsamt_mj.interfaces.Controller`).

    Args:
      params: parameters.
      nsim: batch size.
      strategy: active alignment or the conventional speed-threshold strategy.
      direction: up (1→2) or down (2→1).
      law: tracking law of the shift actuator.

    ``road_load_n_m`` (nsim,) [N·m] is the road load the sequencer plans with (Eq. 20's Δf): the calibrated
    ``driveline.road_load_n_m`` until its owner (:class:`~nsamt_mj.controllers.tcu.Tcu`) sets an estimate. The
    sequencer commands the shift motor and the drive motor only; it never knows the plant's environment.
    """

    def __init__(self, params: Params, nsim: int, strategy: Strategy | str = Strategy.ACTIVE,
                 direction: ShiftDirection | str = ShiftDirection.UP,
                 law: TrackingLaw | str = TrackingLaw.BACKSTEPPING) -> None:
        self.params = params
        self.nsim = nsim
        self.road_load_n_m = np.full(nsim, params.driveline.road_load_n_m)
        self.strategy = parse_enum(Strategy, "strategy", strategy)
        self.direction = parse_enum(ShiftDirection, "direction", direction)
        self.geometry = ShiftGeometry.of(params, self.direction)
        self.tracker = ShiftActuatorTracker(params, nsim, law)
        self.times = ShiftTimes.empty(nsim)
        self.machine = PhaseMachine(nsim, [self.times])
        self.strategy_impl: ShiftStrategy = _STRATEGIES[self.strategy](
            params, nsim, self.geometry, self.machine, self.tracker, self.times)
        sp = params.shift
        self.drive_torque_old = params.drive_motor.drive_torque_n_m
        self.drive_torque_new = min(sp.recovery_torque_n_m, params.drive_motor.torque_limit_n_m)
        self._ramp_start = np.zeros(nsim)
        self._ramp_from = np.zeros(nsim)
        self._last_demand = np.zeros(nsim)
        self._engaged = np.zeros(nsim, bool)
        self._recovered_s = np.full(nsim, np.nan)
        self._started = False
        self._refused_in_gear = np.zeros(nsim, bool)
        """refused at the command: the sleeve stays in the old gear and the motor keeps its torque."""
        self._any_refused = False
        self._hooks = tuple(getattr(self.strategy_impl, name, None)
                            for name in ("set_motor_lag", "set_motor_gain", "set_estimate_uncertainty"))
        """the strategy's optional hooks (looked up once: a missing attribute costs a microsecond)."""
        self.motor_lag_s = np.full(nsim, params.drive_motor.torque_time_constant_s)
        """the drive motor's torque lag the recovery ramp leads by [s] (nsim,): the calibrated nominal one until
        :meth:`set_motor_model` gives the TCU's measurement."""

    def set_motor_model(self, lag_s: np.ndarray, torque_gain: np.ndarray) -> None:
        """The drive motor as the TCU has measured it: its torque lag [s] and real torque gain [-] (nsim,), for the
        recovery ramp and the strategy (where it uses them)."""
        self.motor_lag_s = np.asarray(lag_s, float).copy()
        lag_hook, gain_hook, _ = self._hooks
        if lag_hook is not None:
            lag_hook(lag_s)
        if gain_hook is not None:
            gain_hook(torque_gain)

    def set_estimate_uncertainty(self, delta_theta_std_rad: np.ndarray, delta_omega_std_rad_per_s: np.ndarray
                                 ) -> None:
        """The state estimator's standard deviations of Δθ [rad] and Δω [rad/s] to the target ring (nsim,), for a
        strategy whose margins depend on them."""
        fn = self._hooks[2]
        if fn is not None:
            fn(delta_theta_std_rad, delta_omega_std_rad_per_s)

    @property
    def phase(self) -> np.ndarray:
        """(nsim,) :class:`ShiftPhase` values."""
        return self.machine.phase

    @property
    def failure(self) -> list[str]:
        """Why each simulation failed ("" if it did not)."""
        return self.machine.failure

    @property
    def done(self) -> np.ndarray:
        return self.machine.done

    @property
    def xi_engaged(self) -> float:
        """|x_slv| [m] from which the flanks carry torque (the end of the engagement)."""
        return self.geometry.engaged_m

    def _tick(self, meas: Measurements, road_n_m: np.ndarray) -> ShiftTick:
        """The relative state to the target ring, from the sensors, under the road load ``road_n_m`` (nsim,)."""
        g = self.geometry
        xi = g.direction.sign * sleeve_travel_m(self.params.shift_actuator.finger_length_m, meas.shift_shaft_angle_rad)
        d_omega = meas.output_speed_rad_per_s - meas.motor_speed_rad_per_s / g.i_new
        d_theta = meas.output_angle_rad - meas.motor_angle_rad / g.i_new
        return ShiftTick(t=meas.time_s, xi=xi, d_omega=d_omega, d_theta=d_theta, d_f=road_n_m / g.j_out_kg_m2,
                         delivered_torque_n_m=meas.drive_torque_n_m)

    def step(self, meas: Measurements) -> Commands:
        p, sp, g = self.params, self.params.shift, self.geometry
        machine, times, strategy = self.machine, self.times, self.strategy_impl
        t = meas.time_s
        if not self._started:
            self.tracker.reset(meas.shift_shaft_angle_rad, float(t[0]))
            self._started = True
            times.on_phase(np.ones(self.nsim, bool), _DRIVE, t)
        machine.recount()
        road = -self.road_load_n_m * np.sign(meas.output_speed_rad_per_s)  # what the sequencer believes
        tick = self._tick(meas, road)
        xi = tick.xi
        # Each block below changes only simulations in its phase: it is skipped while that phase is empty.

        # DRIVE → TORQUE_REDUCTION at the command. The sleeve's plan starts with the ramp: its jerk-limited start
        # moves the sleeve 2 µm in the ramp's 10 ms (the flanks' friction under the falling torque at most delays
        # that), and the old ring is cleared 10 ms sooner. A shift the strategy refuses keeps driving in the old gear.
        if machine.count(_DRIVE):
            go = (machine.phase == DRIVE_I) & (t >= sp.command_time_s - 1e-12)
            if np.count_nonzero(go):
                self._ramp_start[go] = t[go]
                self._ramp_from[go] = self.drive_torque_old
                machine.enter(go, _TORQUE_REDUCTION, t)
                strategy.start_disengage(go, tick)
                self._refused_in_gear |= go & (machine.phase == FAILED_I)
                self._any_refused = bool(np.count_nonzero(self._refused_in_gear))

        # TORQUE_REDUCTION → DISENGAGE when the ramp is over (the flanks unloaded)
        ramp = None
        if machine.count(_TORQUE_REDUCTION):
            ramp = ((t - self._ramp_start) / sp.torque_ramp_time_s).clip(0.0, 1.0)
            off = (machine.phase == TORQUE_REDUCTION_I) & (ramp >= 1.0)
            if np.count_nonzero(off):
                machine.enter(off, _DISENGAGE, t)
        if times.pending("neutral_s"):
            times.mark("neutral_s", (xi >= 0.0) & (machine.phase >= DISENGAGE_I), t)

        # DISENGAGE → SYNCHRONIZE once the old ring is cleared
        if machine.count(_DISENGAGE):
            clear = (machine.phase == DISENGAGE_I) & (xi >= g.clear_m)
            if np.count_nonzero(clear):
                machine.enter(clear, _SYNCHRONIZE, t)
                strategy.start_synchronize(clear, tick)

        ph = machine.phase
        if machine.count(_DRIVE):
            demand = np.where(ph == DRIVE_I, self.drive_torque_old, 0.0)
        else:
            demand = np.zeros(self.nsim)
        if machine.count(_TORQUE_REDUCTION):  # (only simulations that were reducing still are: ramp is theirs)
            red = ph == TORQUE_REDUCTION_I
            demand[red] = self._ramp_from[red] * (1.0 - ramp[red])
        demand = strategy.drive_torque(tick, demand)
        times.on_tips(tick.d_omega, tick.d_theta, tick.d_f, p.teeth)
        if times.pending("flanks_s"):
            times.mark("flanks_s", xi >= g.flanks_m, t)

        # ENGAGE → TORQUE_RECOVERY once the flanks carry torque; blocked after the timeout
        if machine.count(_ENGAGE):
            engaging = machine.phase == ENGAGE_I
            reached = engaging & (xi >= g.engaged_m)
            self._engaged |= reached
            times.mark("engaged_s", reached, t)
            eng = engaging & self._engaged & strategy.ready_to_recover()
            if np.count_nonzero(eng):
                self._ramp_start[eng] = t[eng]
                self._ramp_from[eng] = self._last_demand[eng].clip(0.0, None)
                machine.enter(eng, _TORQUE_RECOVERY, t)
                strategy.release(eng)
            blocked = (machine.phase == ENGAGE_I) & (t - machine.entered_s > sp.engage_timeout_s)
            if np.count_nonzero(blocked):
                machine.fail(blocked, t, f"blocked: the sleeve did not reach engagement within "
                                         f"{sp.engage_timeout_s} s (tooth butt on the tip lands or the chamfers)")

        # TORQUE_RECOVERY → DONE a settling time after the delivered torque is there
        if machine.count(_TORQUE_RECOVERY):
            rec = machine.phase == TORQUE_RECOVERY_I
            up = ((t - self._ramp_start) / sp.torque_ramp_time_s).clip(0.0, 1.0)
            # The ramp's demand leads by the motor's lag (a first-order lag follows a ramp plus lag × its rate
            # exactly after a transient of that lag): the delivered torque is there when the ramp ends, not 3 lags
            # later.
            rate = (self.drive_torque_new - self._ramp_from) / sp.torque_ramp_time_s
            lead = np.where(up < 1.0, self.motor_lag_s * rate, 0.0)
            demand[rec] = self._ramp_from[rec] + (self.drive_torque_new - self._ramp_from[rec]) * up[rec] + lead[rec]
            recovered = rec & (up >= 1.0) & np.isnan(self._recovered_s) & (
                np.abs(meas.drive_torque_n_m - self.drive_torque_new)
                <= RECOVERED_TOLERANCE * max(self.drive_torque_new, 1.0))
            self._recovered_s[recovered] = t[recovered]
            times.mark("torque_recovered_s", recovered, t)
            finished = rec & (t - self._recovered_s >= sp.settle_time_s - 1e-12)
            if np.count_nonzero(finished):
                machine.enter(finished, _DONE, t)
        if machine.count(_DONE):
            demand[machine.phase == DONE_I] = self.drive_torque_new
        if self._any_refused:
            demand[self._refused_in_gear] = self.drive_torque_old
        demand = demand.clip(-p.drive_motor.torque_limit_n_m, p.drive_motor.torque_limit_n_m)
        self._last_demand = demand

        u = self.tracker.step(t, meas.shift_shaft_angle_rad)
        sig = self.tracker.signals()
        ph = machine.phase
        sig.update({
            "phase": ph.astype(float),
            "tracking_active": ((ph >= DISENGAGE_I) & (ph <= TORQUE_RECOVERY_I)).astype(float),
            "delta_omega_rad_per_s": tick.d_omega,
            "delta_theta_rad": geometry.wrap_relative_angle(tick.d_theta, p.teeth),
            "planned_arrival_s": times.planned_arrival_s.copy(),
            "drive_torque_demand_n_m": demand,
        })
        return Commands(shift_voltage_v=u, drive_torque_demand_n_m=demand, signals=sig)
