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
from nsamt_mj.controllers.alignment import AlignmentController
from nsamt_mj.controllers.phases import PhaseMachine, ShiftPhase
from nsamt_mj.controllers.shift_plan import EngagementPlanner
from nsamt_mj.controllers.shift_times import ShiftTimes
from nsamt_mj.controllers.strategy import ShiftGeometry, ShiftTick
from nsamt_mj.controllers.takeup import BacklashTakeup
from nsamt_mj.controllers.tracking import ShiftActuatorTracker
from nsamt_mj.errors import InfeasibleRequestError
from nsamt_mj.params import Params

ALIGNMENT_PLAN_TORQUE_FRACTION = 0.85
"""The alignment plans with this fraction of the motor's torque limit: a motor up to ~15 % weaker than nominal
(measured: −5 % with a 2× lag at 160 rad/s clashed in 8 of 8 with full-torque plans) still meets the plan."""
TAKEUP_TORQUE_LIMIT_N_M = 60.0
"""The backlash take-up's torque bound [N·m]: a quarter of the motor's, so the ring speeds up gently."""
TAKEUP_OVERREACH_RAD = 1.5e-3
"""The take-up aims this far past the geometric flank [rad]: the flanks touch up to 0.8 mrad beyond the half
window (measured), and aiming past them keeps the ring creeping at the contact speed until they do."""
TAKEUP_TOLERANCE_RAD = 3e-4
"""Take-up counts as landed within this angle of the driving flank [rad] (0.017°) ..."""
TAKEUP_NEAR_RAD = 3.5e-3
"""... or after creeping for TAKEUP_CREEP_S within this angle of it [rad] (the estimate's noise hides contact)"""
TAKEUP_CREEP_S = 0.012
"""[s]: the contact speed closes TAKEUP_NEAR_RAD in 10 ms."""
TAKEUP_SPEED_TOLERANCE_RAD_PER_S = 0.3
"""... at a relative speed below this [rad/s] (not bouncing off it)."""
TIPS_STALL_M = 0.05e-3
"""In the engagement, a sleeve this far behind its plan [m] ..."""
TIPS_STALL_SPEED_FRACTION = 0.3
"""... and moving at less than this fraction of the planned speed ..."""
TIPS_STALL_TICKS = 2
"""... for this many ticks has met the ring's tips: the hold lets go so the chamfers can finish the alignment."""
TAKEUP_TIMEOUT_S = 0.13
"""The torque recovery starts at the latest this long after the take-up began [s]: the closing-speed take-up
crosses the whole backlash (0.11 rad) in 90-120 ms (lag 2-8 ms, tests/test_takeup.py)."""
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
                                             torque_time_constant_s=dm.torque_time_constant_s,
                                             plan_torque_fraction=ALIGNMENT_PLAN_TORQUE_FRACTION)
        # Backlash take-up: a closing-speed loop onto the driving flank.
        half = geometry.engagement_half_window_rad(params.teeth)
        self.takeup = BacklashTakeup(g.accel_gain, TAKEUP_TORQUE_LIMIT_N_M, -half - TAKEUP_OVERREACH_RAD)
        self._let_go = np.zeros(nsim, bool)
        self._near_since = np.full(nsim, np.nan)
        self._xi_prev = np.zeros(nsim)
        self._stalled_ticks = np.zeros(nsim, int)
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
        # The sleeve can clear the old ring later than planned (it lagged its plan): the arrival is then in the
        # past, the alignment runs late from the start and the online stretch re-times the sleeve.
        self.alignment.plan(tick.t, np.where(mask, np.fmax(self.arrival_s, tick.t), tick.t),
                            initial_torque_n_m=np.clip(tick.delivered_torque_n_m, -lim, lim), sims=mask)

    def drive_torque(self, tick: ShiftTick, demand: np.ndarray) -> np.ndarray:
        t, xi, d_omega, d_theta, d_f = tick.t, tick.xi, tick.d_omega, tick.d_theta, tick.d_f
        lim = self.params.drive_motor.torque_limit_n_m
        delivered = np.clip(tick.delivered_torque_n_m, -lim, lim)
        ph = self.machine.phase
        on = (ph == ShiftPhase.SYNCHRONIZE) | ((ph == ShiftPhase.ENGAGE) & ~self._taking_up)
        if on.any():
            cmd = self.alignment.command(t, d_omega, d_theta, d_f, delivered_torque_n_m=delivered)
            demand = np.where(on, cmd, demand)
            st = self.alignment.status
            late = on & ~st.feasible & (ph == ShiftPhase.SYNCHRONIZE)
            if late.any():
                self._stretch_online(late, t, st.earliest_arrival_s)
                demand = np.where(late, self.alignment.command(t, d_omega, d_theta, d_f,
                                                               delivered_torque_n_m=delivered), demand)
        # Backlash take-up: once the full-width flanks overlap, the drive motor turns the ring onto the sleeve's
        # driving flank (Δθ = −half window) and lands there with zero relative speed, so the torque recovery
        # loads closed flanks instead of slamming the ring through the backlash (a clunk of kN·m).
        # Once the tips touch (the sleeve stalls behind its plan) the hold lets go: the chamfers finish the
        # alignment on a free ring instead of the motor holding it against them.
        engaging = (ph == ShiftPhase.ENGAGE) & ~self._taking_up
        if engaging.any():
            ref = self.geo.direction.sign * self.tracker.trajectory.sample(t)[:, :2]
            speed = (xi - self._xi_prev) / self.params.simulation.control_period_s
            stalled = engaging & (ref[:, 0] - xi > TIPS_STALL_M) & (speed < TIPS_STALL_SPEED_FRACTION * ref[:, 1])
            self._stalled_ticks = np.where(stalled, self._stalled_ticks + 1, 0)
            self._let_go |= self._stalled_ticks >= TIPS_STALL_TICKS
            demand = np.where(engaging & self._let_go, 0.0, demand)
        self._xi_prev = xi.copy()
        start = (ph == ShiftPhase.ENGAGE) & ~self._taking_up & (xi >= self.geo.flanks_m)
        if start.any():
            self.alignment.release(start)
            self.takeup.start(start, d_omega)
            self._taking_up |= start
            self._takeup_start[start] = t[start]
        taking = self._taking_up & (ph == ShiftPhase.ENGAGE)
        if taking.any():
            wrapped = geometry.wrap_relative_angle(d_theta, self.params.teeth)
            dt = self.params.simulation.control_period_s
            lead = self.alignment.torque_lag_s + dt
            demand = np.where(taking, self.takeup.command(d_omega, wrapped, d_f, dt=dt, lead_s=lead), demand)
            gap = self.takeup.gap_rad(wrapped)
            near = taking & (gap < TAKEUP_NEAR_RAD) & (np.abs(d_omega) < TAKEUP_SPEED_TOLERANCE_RAD_PER_S)
            self._near_since = np.where(near, np.fmin(self._near_since, t), np.nan)
            landed = near & ((gap < TAKEUP_TOLERANCE_RAD) | (t - self._near_since >= TAKEUP_CREEP_S))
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
        # A request the planner cannot meet fails that simulation with its reason, never the batch.
        bad = np.zeros(len(ids), bool)
        for j in range(len(ids)):
            try:
                self.planner.plan(ref[ids[j]:ids[j] + 1], t[ids[j]:ids[j] + 1], arrival[j:j + 1], np.full(1, s))
            except InfeasibleRequestError as exc:
                bad[j] = True
                fail = np.zeros(self.nsim, bool)
                fail[ids[j]] = True
                self.machine.fail(fail, t, f"the drive motor is late and the sleeve cannot be re-timed: {exc}")
        if bad.all():
            return
        can[ids[bad]] = False
        ids, arrival = ids[~bad], arrival[~bad]
        plan = self.planner.plan(ref[ids], t[ids], arrival, np.full(len(ids), s))
        self.tracker.follow_rows(plan.trajectory, ids)
        old = self.arrival_s[ids].copy()
        self._plan_arrival(ids, plan.arrival_time_s)
        self.alignment.plan(t, np.where(can, self.arrival_s, t), sims=can)
        self.machine.note(can, t, [f"plan stretched online by {1e3 * (a - o):.1f} ms: the drive motor is late "
                                   f"(disturbance or model error)" for a, o in zip(plan.arrival_time_s, old,
                                                                                     strict=True)])

    def set_motor_lag(self, tau_s: np.ndarray) -> None:
        """Plan with the drive motor's torque lag τ [s] (nsim,) as the TCU has measured it (how late the real
        motor runs), not the nominal one."""
        self.alignment.set_torque_time_constant(tau_s)

    def ready_to_recover(self) -> np.ndarray:
        return self._takeup_done

    def release(self, mask: np.ndarray) -> None:
        self.alignment.release(mask)
