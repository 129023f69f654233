"""The active strategy (Sec. 3.1, the paper's method): the drive motor brings the target ring to the sleeve's speed
*and* angle exactly when the sleeve's tips arrive, so the teeth meet aligned and at rest relative to each other.

The sleeve's plan leaves the old gear at once and is slowed in neutral where the motor needs longer
(:class:`~nsamt_mj.controllers.shift_plan.EngagementPlanner`); the motor follows a time-optimal dual-target plan
(:class:`~nsamt_mj.controllers.alignment.AlignmentController`) timed to that arrival, holds Δω = 0 and the angle
while the sleeve goes in, then, once the full-width flanks overlap, takes up the backlash (turns the ring gently onto
the driving flank) before the torque recovery.
"""

from __future__ import annotations

import numpy as np

from nsamt_mj import geometry
from nsamt_mj.controllers.alignment import AlignmentController, AlignmentMode
from nsamt_mj.controllers.phases import PhaseMachine, ShiftPhase
from nsamt_mj.controllers.shift_plan import EngagementPlanner
from nsamt_mj.controllers.shift_times import ShiftTimes
from nsamt_mj.controllers.strategy import ShiftGeometry, ShiftTick
from nsamt_mj.controllers.tracking import ShiftActuatorTracker
from nsamt_mj.errors import InfeasibleRequestError
from nsamt_mj.params import Params

TAKEUP_TIME_S = 0.025
"""Planned duration of the backlash take-up after the flanks overlap [s]."""
TAKEUP_PRELOAD_RAD = 0.0
"""The take-up target relative to the flank contact [rad]: exactly on it, which the hold regulator approaches
exponentially (a target past it is hit at the plan's final speed, one short of it is closed by the torque ramp:
both measured to double the circumferential peak)."""
TAKEUP_TOLERANCE_RAD = 1e-3
"""Take-up counts as landed within this angle of its target [rad] (0.06°)."""
TAKEUP_SPEED_TOLERANCE_RAD_PER_S = 0.3
"""... and below this relative speed [rad/s]."""
TAKEUP_TIMEOUT_S = 0.06
"""The torque recovery starts at the latest this long after the take-up began [s]."""
TAKEUP_MIN_LEAD_S = 0.002
"""The take-up arrives at least this long after its earliest possible arrival [s]."""
_PLAN_ROUNDS = 3
"""Rounds of predicting the clearing time of a stretched plan (two settle it)."""


class ActiveStrategy:
    """Speed and angle alignment timed to the sleeve (:class:`~nsamt_mj.controllers.strategy.ShiftStrategy`)."""

    def __init__(self, params: Params, nsim: int, geo: ShiftGeometry, machine: PhaseMachine,
                 tracker: ShiftActuatorTracker, times: ShiftTimes) -> None:
        self.params, self.nsim, self.geo = params, nsim, geo
        self.machine, self.tracker, self.times = machine, tracker, times
        g = geo
        dm, dt = params.drive_motor, params.simulation.control_period_s
        self.planner = EngagementPlanner(tracker.limits, clear_m=g.clear_m, point_b_m=g.tips_m, end_m=g.end_m)
        self.alignment = AlignmentController(g.accel_gain, dm.torque_limit_n_m, dt, nsim, pitch_rad=g.pitch_rad,
                                             theta_aligned_rad=geometry.ALIGNED_RELATIVE_ANGLE_RAD,
                                             torque_time_constant_s=dm.torque_time_constant_s)
        # Backlash take-up: a second alignment controller whose "aligned" angle is the driving flank.
        half = geometry.engagement_half_window_rad(params.teeth)
        self.takeup = AlignmentController(g.accel_gain, dm.torque_limit_n_m, dt, nsim, pitch_rad=g.pitch_rad,
                                          theta_aligned_rad=-half - TAKEUP_PRELOAD_RAD,
                                          torque_time_constant_s=dm.torque_time_constant_s)
        self.arrival_s = np.full(nsim, np.nan)
        """planned arrival of the sleeve's tips at the target ring [s] (NaN: not planned or refused)."""
        self._late_noted = np.zeros(nsim, bool)
        self._taking_up = np.zeros(nsim, bool)
        self._takeup_done = np.zeros(nsim, bool)
        self._takeup_start = np.full(nsim, np.nan)

    def _plan_arrival(self, ids: np.ndarray, arrival: np.ndarray) -> None:
        self.arrival_s[ids] = arrival
        self.times.planned_arrival_s[ids] = arrival

    def start_disengage(self, mask: np.ndarray, tick: ShiftTick) -> None:
        """The fastest plan first; the drive motor can start once the old ring is cleared, so its earliest
        alignment is predicted from the state at that time (coasting until then) and the sleeve is slowed in
        neutral where the motor needs longer. Refused where the motor would need longer than allowed."""
        sp = self.params.shift
        t, d_omega, d_theta, d_f = tick.t, tick.d_omega, tick.d_theta, tick.d_f
        ids = np.flatnonzero(mask)
        n = len(ids)
        start_xi = np.stack([np.minimum(tick.xi[ids], self.geo.clear_m - 1e-6), np.zeros(n), np.zeros(n)], axis=1)
        t0 = t[ids]
        direction = np.full(n, self.geo.direction.sign)
        arrival = self.planner.earliest_arrival_s(start_xi, t0)
        fastest = arrival.copy()
        plan = self.planner.plan(start_xi, t0, arrival, direction)
        for _ in range(_PLAN_ROUNDS):
            tc = plan.clear_time_s
            tau = tc - t0
            w_c = d_omega[ids] + d_f[ids] * tau
            th_c = d_theta[ids] + d_omega[ids] * tau + 0.5 * d_f[ids] * tau**2
            sync = self._earliest_alignment(tc, w_c, th_c, d_f[ids], ids)
            need = sync + sp.alignment_margin_s
            if np.all(need <= arrival + 1e-9):
                break
            arrival = np.maximum(arrival, need)
            plan = self.planner.plan(start_xi, t0, arrival, direction)
        sync_time = sync - tc
        refuse = sync_time > sp.max_sync_time_s
        for j in np.flatnonzero(refuse):
            bad = np.zeros(self.nsim, bool)
            bad[ids[j]] = True
            self.machine.fail(bad, t, f"refused: the drive motor needs {1e3 * sync_time[j]:.0f} ms > "
                                      f"{1e3 * sp.max_sync_time_s:.0f} ms to synchronise Δω = "
                                      f"{float(d_omega[ids[j]]):.1f} rad/s; the sleeve stays in gear")
        ok = ~refuse
        keep = np.zeros(self.nsim, bool)
        keep[ids[ok]] = True
        self.tracker.follow_rows(plan.trajectory, ids, keep)
        self._plan_arrival(ids, np.where(ok, plan.arrival_time_s, np.nan))
        stretch = (plan.arrival_time_s - fastest) > 1e-6
        msgs = [f"plan stretched by {1e3 * (a - f):.1f} ms (crossing neutral at {1e3 * v:.1f} mm/s) so the drive "
                f"motor can synchronise Δω = {w:.1f} rad/s and align"
                for a, f, v, w in zip(plan.arrival_time_s[stretch & ok], fastest[stretch & ok],
                                      plan.crossing_speed_m_per_s[stretch & ok], d_omega[ids][stretch & ok],
                                      strict=True)]
        note = np.zeros(self.nsim, bool)
        note[ids[stretch & ok]] = True
        self.machine.note(note, t, msgs)
        self.machine.enter(keep, ShiftPhase.DISENGAGE, t)

    def _earliest_alignment(self, t: np.ndarray, omega: np.ndarray, theta: np.ndarray, d_f: np.ndarray,
                            ids: np.ndarray) -> np.ndarray:
        """AlignmentController.earliest_arrival for a subset ``ids`` of its simulations (others padded)."""
        def full(a: np.ndarray) -> np.ndarray:
            out = np.zeros(self.nsim)
            out[ids] = a
            return out
        return self.alignment.earliest_arrival(full(t), full(omega), full(theta), full(d_f))[ids]

    def start_synchronize(self, mask: np.ndarray, tick: ShiftTick) -> None:
        lim = self.params.drive_motor.torque_limit_n_m
        self.alignment.plan(tick.t, np.where(mask, self.arrival_s, tick.t),
                            initial_torque_n_m=np.clip(tick.delivered_torque_n_m, -lim, lim), sims=mask)

    def drive_torque(self, tick: ShiftTick, demand: np.ndarray) -> np.ndarray:
        t, xi, d_omega, d_theta, d_f = tick.t, tick.xi, tick.d_omega, tick.d_theta, tick.d_f
        ph = self.machine.phase
        on = (ph == ShiftPhase.SYNCHRONIZE) | ((ph == ShiftPhase.ENGAGE) & ~self._taking_up)
        if on.any():
            cmd = self.alignment.command(t, d_omega, d_theta, d_f)
            demand = np.where(on, cmd, demand)
            st = self.alignment.status
            late = on & ~st.feasible & (ph == ShiftPhase.SYNCHRONIZE)
            if late.any():
                self._stretch_online(late, t, st.earliest_arrival_s)
                demand = np.where(late, self.alignment.command(t, d_omega, d_theta, d_f), demand)
        # Backlash take-up: once the full-width flanks overlap, the drive motor turns the ring onto the sleeve's
        # driving flank (Δθ = −half window) and lands there with zero relative speed, so the torque recovery
        # loads closed flanks instead of slamming the ring through the backlash (a clunk of kN·m).
        start = (ph == ShiftPhase.ENGAGE) & ~self._taking_up & (xi >= self.geo.flanks_m)
        if start.any():
            self.alignment.release(start)
            lim = self.params.drive_motor.torque_limit_n_m
            self.takeup.plan(t, t, initial_torque_n_m=np.clip(tick.delivered_torque_n_m, -lim, lim), sims=start)
            earliest = self.takeup.earliest_arrival(t, d_omega, d_theta, d_f)
            arrival = np.maximum(earliest + TAKEUP_MIN_LEAD_S, t + TAKEUP_TIME_S)
            self.takeup.plan(t, arrival, sims=start)
            self._taking_up |= start
            self._takeup_start[start] = t[start]
        taking = self._taking_up & (ph == ShiftPhase.ENGAGE)
        if taking.any():
            cmd = self.takeup.command(t, d_omega, d_theta, d_f)
            demand = np.where(taking, cmd, demand)
            st = self.takeup.status
            landed = (st.mode == AlignmentMode.HOLD) & (
                np.abs(st.target_delta_theta_rad - d_theta) < TAKEUP_TOLERANCE_RAD) & (
                np.abs(d_omega) < TAKEUP_SPEED_TOLERANCE_RAD_PER_S)
            self._takeup_done |= taking & (landed | (t - self._takeup_start > TAKEUP_TIMEOUT_S))
        tips = (ph == ShiftPhase.SYNCHRONIZE) & (xi >= self.geo.tips_m)
        self.times.mark("tips_meet_s", tips, t)
        self.machine.enter(tips, ShiftPhase.ENGAGE, t)
        return demand

    def _stretch_online(self, late: np.ndarray, t: np.ndarray, earliest: np.ndarray) -> None:
        """Re-plan the sleeve of the ``late`` simulations to arrive when the drive motor can be ready.

        Possible while the planned sleeve is still before neutral (it then crosses neutral slower); after that
        the late arrival is recorded as an event (the teeth may then touch: never silently).
        """
        s = self.geo.direction.sign
        ref = s * self.tracker.trajectory.sample(t)[:, :3]
        can = late & (ref[:, 0] < -1e-6)
        for i in np.flatnonzero(can):  # room to slow down before neutral?
            try:
                self.planner.earliest_arrival_s(ref[i:i + 1], t[i:i + 1])
            except InfeasibleRequestError:
                can[i] = False
        cannot = late & ~can & ~self._late_noted
        if cannot.any():
            self._late_noted |= cannot
            self.machine.note(cannot, t, [f"alignment late after the sleeve left neutral: earliest {1e3 * e:.1f} ms "
                                          f"vs planned {1e3 * a:.1f} ms" for e, a in
                                          zip(earliest[cannot], self.arrival_s[cannot], strict=True)])
        if not can.any():
            return
        ids = np.flatnonzero(can)
        arrival = earliest[ids] + self.params.shift.alignment_margin_s
        arrival = np.maximum(arrival, self.planner.earliest_arrival_s(ref[ids], t[ids]))
        plan = self.planner.plan(ref[ids], t[ids], arrival, np.full(len(ids), s))
        self.tracker.follow_rows(plan.trajectory, ids)
        old = self.arrival_s[ids].copy()
        self._plan_arrival(ids, plan.arrival_time_s)
        self.alignment.plan(t, np.where(can, self.arrival_s, t), sims=can)
        self.machine.note(can, t, [f"plan stretched online by {1e3 * (a - o):.1f} ms: the drive motor is late "
                                   f"(disturbance or model error)" for a, o in zip(plan.arrival_time_s, old,
                                                                                     strict=True)])

    def ready_to_recover(self) -> np.ndarray:
        return self._takeup_done

    def release(self, mask: np.ndarray) -> None:
        self.alignment.release(mask)
        self.takeup.release(mask)
