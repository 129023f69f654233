"""The conventional strategy (Fig. 2): synchronise the speed only, below a threshold, with the sleeve waiting in
neutral; then push the sleeve in with the drive motor released, so the chamfers can turn the ring into a gap."""

from __future__ import annotations

import numpy as np

from nsamt_mj.controllers.phases import ENGAGE_I, SYNCHRONIZE_I, PhaseMachine, ShiftPhase
from nsamt_mj.controllers.shift_times import ShiftTimes
from nsamt_mj.controllers.strategy import ShiftGeometry, ShiftTick
from nsamt_mj.controllers.tracking import ShiftActuatorTracker
from nsamt_mj.controllers.trajectory import plan_move
from nsamt_mj.params import Params

SPEED_GAIN_PER_S = 80.0
"""Bandwidth k of the speed loop [1/s]: that of the active strategy's hold regulator."""
NEUTRAL_TOLERANCE_M = 0.05e-3
"""The sleeve counts as waiting in neutral from this far before it [m]."""
RELEASE_BEFORE_TIPS_M = 0.2e-3
"""The drive motor is released this far before the tips meet [m]."""


class ConventionalStrategy:
    """Speed threshold, then push (:class:`~nsamt_mj.controllers.strategy.ShiftStrategy`)."""

    def __init__(self, params: Params, nsim: int, geo: ShiftGeometry, machine: PhaseMachine,
                 tracker: ShiftActuatorTracker, times: ShiftTimes) -> None:
        self.params, self.nsim, self.geo = params, nsim, geo
        self.machine, self.tracker, self.times = machine, tracker, times

    def start_disengage(self, mask: np.ndarray, tick: ShiftTick) -> None:
        """Straight to the clearing point and stop there: the sleeve waits in neutral for the speed."""
        ids = np.flatnonzero(mask)
        n = len(ids)
        s = self.geo.direction.sign
        start_xi = np.minimum(tick.xi[ids], self.geo.clear_m - 1e-6)
        traj = plan_move(s * start_xi, np.zeros(n), limits=self.tracker.limits, start_time_s=tick.t[ids])
        self.tracker.follow_rows(traj, ids)

    def start_synchronize(self, mask: np.ndarray, tick: ShiftTick) -> None:
        pass

    def drive_torque(self, tick: ShiftTick, demand: np.ndarray) -> np.ndarray:
        machine = self.machine
        if not (machine.count(SYNCHRONIZE_I) or machine.count(ENGAGE_I)):
            return demand  # (nothing of the others changes)
        sp = self.params.shift
        t, xi, d_omega = tick.t, tick.xi, tick.d_omega
        # Speed loop: Δω' = −g·T + Δf, so T = (Δf + k·Δω)/g makes Δω decay at rate k (saturated: time-optimal).
        speed = (tick.d_f + SPEED_GAIN_PER_S * d_omega) / self.geo.accel_gain
        if machine.count(SYNCHRONIZE_I):
            sync = machine.phase == SYNCHRONIZE_I
            demand = np.where(sync, speed, demand)
            at_neutral = xi >= -NEUTRAL_TOLERANCE_M
            ready = sync & (np.abs(d_omega) < sp.conventional_speed_threshold_rad_per_s) & at_neutral
            if np.count_nonzero(ready):
                ids = np.flatnonzero(ready)
                s = self.geo.direction.sign
                traj = plan_move(s * xi[ids], np.full(len(ids), s * self.geo.end_m), limits=self.tracker.limits,
                                 start_time_s=t[ids])
                self.tracker.follow_rows(traj, ids)
                machine.enter(ready, ShiftPhase.ENGAGE, t)
        if machine.count(ENGAGE_I):
            eng = machine.phase == ENGAGE_I
            # Keep the speed until shortly before the tips meet, then release the motor so the chamfers can turn
            # it.
            approach = eng & (xi < self.geo.tips_m - RELEASE_BEFORE_TIPS_M)
            demand = np.where(approach, speed, np.where(eng, 0.0, demand))
            self.times.mark("tips_meet_s", eng & (xi >= self.geo.tips_m), t)
        return demand

    def ready_to_recover(self) -> np.ndarray:
        return np.ones(self.nsim, bool)

    def release(self, mask: np.ndarray) -> None:
        pass
