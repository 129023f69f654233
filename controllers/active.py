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
from nsamt_mj.controllers.alignment import HOLD_I, AlignmentController
from nsamt_mj.controllers.phases import (
    DISENGAGE_I,
    ENGAGE_I,
    SYNCHRONIZE_I,
    TORQUE_REDUCTION_I,
    PhaseMachine,
    ShiftPhase,
)
from nsamt_mj.controllers.shift_plan import EngagementPlan, EngagementPlanner
from nsamt_mj.controllers.shift_times import ShiftTimes
from nsamt_mj.controllers.strategy import ShiftGeometry, ShiftTick
from nsamt_mj.controllers.takeup import BacklashTakeup
from nsamt_mj.controllers.tracking import ShiftActuatorTracker
from nsamt_mj.controllers.trajectory import SegmentPlanner, SleeveTrajectory, plan_move
from nsamt_mj.errors import InfeasibleRequestError
from nsamt_mj.params import Params

ALIGNMENT_PLAN_TORQUE_FRACTION = 0.75
"""The alignment plans with this fraction of the motor's nominal torque limit. The sleeve's plan is made before the
motor has turned free, so before its real torque gain can be measured, and once the sleeve has cleared the old ring
it cannot be slowed any more: the plan must hold for the weakest motor the TCU is calibrated for, 20 % below
nominal (0.75 leaves that motor a 6 % reserve for the feedback while the gain fit settles)."""
ALIGNMENT_SETTLE_TIME_CONSTANTS = 2.5
"""The alignment's plan ends this many motor lags before the arrival (the hold regulator lets the delivered torque
settle meanwhile): e^-2.5 = 8 % of the last arc's τ·A is left in Δω when the tips meet, ≤ 1 rad/s with a 2× lag,
which the hold removes during the engagement; 4 lags (the controller's default) cost 16 ms of a 2×-lag motor."""
ALIGNMENT_GAIN_RESERVE = 0.95
"""Once the motor's torque gain κ̂ is measured, plans use at most this fraction of κ̂·T_max."""
TAKEUP_TORQUE_LIMIT_N_M = 60.0
"""The backlash take-up's torque bound [N·m]: a quarter of the motor's, so the ring speeds up gently."""
TAKEUP_MAX_SPEED_RAD_PER_S = 4.0
"""The take-up's top closing speed [rad/s]: the half backlash (56 mrad) in ≈ 25 ms (at 1.5 rad/s it took 40 ms and
more, a tenth of the shift) ..."""
TAKEUP_DECEL_RAD_PER_S2 = 300.0
"""... braking at this [rad/s²] from 27 mrad before the flank (13 ms): harder braking under the estimate's noise hits
the flank harder (500 rad/s²: 353 N of axial friction force at 160 rad/s, measured)."""
TAKEUP_TOLERANCE_RAD = 3e-4
"""Take-up counts as landed within this angle of the driving flank [rad] (0.017°) at a relative speed below
TAKEUP_SPEED_TOLERANCE_RAD_PER_S ..."""
TAKEUP_SPEED_TOLERANCE_RAD_PER_S = 0.3
"""[rad/s] (not bouncing off it) ..."""
TAKEUP_NEAR_RAD = 3.5e-3
"""... or within this angle of it [rad] once the ring has stopped against it: the estimated Δθ moved less than
TAKEUP_STILL_RAD over TAKEUP_STILL_TICKS ticks. The estimated Δω is too noisy to show contact (±0.3 rad/s with the
default sensors at 160 rad/s, three times the contact speed); its integral, the angle, is not."""
TAKEUP_HANDOVER_RAD = 1.0e-3
"""... or once its braking is done (the reference at the contact speed) within this angle of the flank [rad]: the
torque recovery's first newton-metres close the rest (≤ 1 mrad: ≤ 0.6 rad/s at the flank) instead of the creep and
the wait for the landing to show. This and the stop above only with the sleeve past the lead-in
(:data:`TAKEUP_LEAD_IN_HOLD_RAD`)."""
TAKEUP_LEAD_IN_HOLD_RAD = 0.7e-3
"""While the sleeve is still in the ring teeth's lead-in (short of ``geo.engaged_m``, where
``tooth_contact.lead_in_levels_m`` runs it out to the flanks) the take-up stops this far short of the flank [rad]
and hands over only once the sleeve is past it: a landing on the lead-in's 1:26 incline pushes
the sleeve back by the flanks' friction and the incline, 0.146 of the landing's force (measured in 2→1 shifts:
70 N·m in one step at 2.72 mm, 160–258 N axially). Inside the handover's angle, so the torque recovery takes over as
the sleeve leaves the lead-in; holding further out cost the 1→2 shifts more (3 mrad: +5–6 ms, 1 mrad: +2–6 ms,
measured on 10 angles)."""
TAKEUP_STILL_TICKS = 6
"""[ticks]: creeping at the contact speed (0.1 rad/s) the ring moves 0.6 mrad in 6 ms ..."""
TAKEUP_STILL_RAD = 0.3e-3
"""... and half of that [rad] counts as stopped."""
TIPS_STALL_M = 0.05e-3
"""In the engagement, a sleeve this far behind its plan [m] ..."""
TIPS_STALL_SPEED_FRACTION = 0.3
"""... and moving at less than this fraction of the planned speed ..."""
TIPS_STALL_TICKS = 2
"""... for this many ticks has met the ring's tips: the hold lets go so the chamfers can finish the alignment."""
TAKEUP_TIMEOUT_S = 0.08
"""The torque recovery starts at the latest this long after the take-up began [s] (the closing-speed take-up
crosses the whole backlash, 0.11 rad, in 35-60 ms; tests/test_takeup.py), and at the latest TAKEUP_BEFORE_BLOCKED_S
before the engagement would count as blocked (``shift.engage_timeout_s`` after the tips met)."""
TAKEUP_BEFORE_BLOCKED_S = 0.01
"""[s]"""
TAKEUP_MIN_LEAD_S = 0.002
"""The take-up arrives at least this long after its earliest possible arrival [s]."""
_PLAN_ROUNDS = 3
"""Rounds of predicting the clearing time of a stretched plan (two settle it)."""
UNCERTAINTY_SIGMAS = 3.0
"""The estimator's Δθ and Δω are trusted to this many of their standard deviations: the arrival margin grows by the
time the motor needs to correct that much error (at the planning torque), and ..."""
ANGLE_WINDOW_SHARE = 0.5
"""... the band of UNCERTAINTY_SIGMAS standard deviations of Δθ must lie within this share of the half engagement
window (the rest is left for the alignment's own error at the tips). Where it does not, a shift is refused before
the sleeve leaves the gear, and a sleeve already in neutral waits before the tips instead of pushing into a tooth."""
WAIT_BEFORE_TIPS_M = 0.1e-3
"""A waiting sleeve stops this far before the point where the tips meet [m] ..."""
WAIT_TIMEOUT_S = 0.1
"""... and the shift fails (refused, the sleeve in neutral) if the estimate has not come back within this [s]."""
REPLAN_SLACK_S = 0.5e-3
"""While the sleeve leaves the old gear, its plan is made again when the drive motor's earliest alignment, predicted
afresh every tick, needs more than this beyond the planned arrival [s]: Δω is not constant while the sleeve is in
the old gear (the half-shafts' wind-up released by the torque reduction swings it by several rad/s), so the first
plan's prediction can be off by several ms of synchronisation ..."""
REPLAN_EXTRA_S = 2.0e-3
"""... and then given this much more time than needed [s], so a drifting prediction does not re-plan every tick.
A re-plan the planner refuses is not asked for again while the sleeve follows the same plan and the need has not
shrunk below the refused one: further along that plan, nearer neutral, the sleeve has less room to slow down, and
in the default 1000-shift study every such repeat was refused again (they were most of the active strategy's
planning time)."""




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
                                             plan_torque_fraction=ALIGNMENT_PLAN_TORQUE_FRACTION,
                                             gain_reserve=ALIGNMENT_GAIN_RESERVE,
                                             lag_settle_time_constants=ALIGNMENT_SETTLE_TIME_CONSTANTS)
        # Backlash take-up: a closing-speed loop onto the driving flank.
        half = geometry.engagement_half_window_rad(params.teeth)
        # Its braking curve ends at the geometric flank (the half window), where the ring has slowed to the contact
        # speed; the flanks touch up to 0.8 mrad beyond it (measured), which the ring creeps at that speed.
        self.takeup = BacklashTakeup(g.accel_gain, TAKEUP_TORQUE_LIMIT_N_M, -half,
                                     max_speed_rad_per_s=TAKEUP_MAX_SPEED_RAD_PER_S,
                                     decel_rad_per_s2=TAKEUP_DECEL_RAD_PER_S2)
        self._let_go = np.zeros(nsim, bool)
        self._theta_hist = np.full((TAKEUP_STILL_TICKS + 1, nsim), np.nan)
        self._tips_s = np.full(nsim, np.nan)
        self._xi_prev = np.zeros(nsim)
        self._stalled_ticks = np.zeros(nsim, int)
        self.arrival_s = np.full(nsim, np.nan)
        """planned arrival of the sleeve's tips at the target ring [s] (NaN: not planned or refused)."""
        self._late_noted = np.zeros(nsim, bool)
        self._taking_up = np.zeros(nsim, bool)
        self._takeup_done = np.zeros(nsim, bool)
        self._takeup_start = np.full(nsim, np.nan)
        self._clear_s = np.full(nsim, np.nan)
        self._theta_std = np.zeros(nsim)
        self._omega_std = np.zeros(nsim)
        self._waiting_since = np.full(nsim, np.nan)
        self._cannot_wait = np.zeros(nsim, bool)
        self._segments = SegmentPlanner(tracker.limits)
        self._half_window = geometry.engagement_half_window_rad(params.teeth)
        self._plan_accel = ALIGNMENT_PLAN_TORQUE_FRACTION * g.accel_gain * dm.torque_limit_n_m
        self._plans = np.zeros(nsim, int)
        """sleeve plans made so far per simulation (a plan's number)."""
        self._refused_plan = np.full(nsim, -1)
        """the plan whose re-plan was last refused (-1: none) ..."""
        self._refused_need = np.full(nsim, np.inf)
        """... and the need [s] that was refused (:data:`REPLAN_EXTRA_S`)."""

    def _plan_arrival(self, ids: np.ndarray, arrival: np.ndarray) -> None:
        self.arrival_s[ids] = arrival
        self.times.planned_arrival_s[ids] = arrival
        self._plans[ids] += 1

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
            sync = self.alignment.earliest_arrival(tc, w_c, th_c, d_f[ids], sims=ids)
            need = sync + self._margin_s(ids)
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
        uncertain = self._angle_too_uncertain()[ids] & ~refuse
        for j in np.flatnonzero(uncertain):
            bad = np.zeros(self.nsim, bool)
            bad[ids[j]] = True
            self.machine.fail(bad, t, f"refused: the angle estimate's {UNCERTAINTY_SIGMAS:g}σ = "
                                      f"{1e3 * UNCERTAINTY_SIGMAS * self._theta_std[ids[j]]:.1f} mrad exceeds "
                                      f"{1e3 * ANGLE_WINDOW_SHARE * self._half_window:.1f} mrad of the engagement "
                                      f"window; the sleeve stays in gear")
        refuse |= uncertain
        ok = ~refuse
        keep = np.zeros(self.nsim, bool)
        keep[ids[ok]] = True
        self.tracker.follow_segments(plan.segments, ids, keep)
        self._plan_arrival(ids, np.where(ok, plan.arrival_time_s, np.nan))
        self._clear_s[ids] = plan.clear_time_s
        stretch = (plan.arrival_time_s - fastest) > 1e-6
        msgs = [f"plan stretched by {1e3 * (a - f):.1f} ms (crossing neutral at {1e3 * v:.1f} mm/s) so the drive "
                f"motor can synchronise Δω = {w:.1f} rad/s and align"
                for a, f, v, w in zip(plan.arrival_time_s[stretch & ok], fastest[stretch & ok],
                                      plan.crossing_speed_m_per_s[stretch & ok], d_omega[ids][stretch & ok],
                                      strict=True)]
        note = np.zeros(self.nsim, bool)
        note[ids[stretch & ok]] = True
        self.machine.note(note, t, msgs)

    def _need_s(self, tick: ShiftTick, ids: np.ndarray, clear_s: np.ndarray) -> np.ndarray:
        """When the sleeve's tips may arrive at the earliest (the motor's earliest alignment plus the margin) if the
        old ring is cleared at ``clear_s`` (n,), for the simulations ``ids``, the motor coasting until then."""
        t = tick.t[ids]
        tc = np.maximum(clear_s, t)
        tau = tc - t
        d_f = tick.d_f[ids]
        w_c = tick.d_omega[ids] + d_f * tau
        th_c = tick.d_theta[ids] + tick.d_omega[ids] * tau + 0.5 * d_f * tau**2
        return self.alignment.earliest_arrival(tc, w_c, th_c, d_f, sims=ids) + self._margin_s(ids)

    def _margin_s(self, ids: np.ndarray) -> np.ndarray:
        """The arrival margin [s] (n,): ``shift.alignment_margin_s`` plus the time to correct the estimate's
        UNCERTAINTY_SIGMAS of Δω (at the planning acceleration A: k·σ_ω/A) and of Δθ (a bang-bang move: 2√(k·σ_θ/A))."""
        k, a = UNCERTAINTY_SIGMAS, self._plan_accel
        return (self.params.shift.alignment_margin_s + k * self._omega_std[ids] / a
                + 2.0 * np.sqrt(k * self._theta_std[ids] / a))

    def _angle_too_uncertain(self) -> np.ndarray:
        """(nsim,) bool: the Δθ band of UNCERTAINTY_SIGMAS standard deviations exceeds ANGLE_WINDOW_SHARE of the
        half window."""
        return UNCERTAINTY_SIGMAS * self._theta_std > ANGLE_WINDOW_SHARE * self._half_window

    def set_estimate_uncertainty(self, delta_theta_std_rad: np.ndarray, delta_omega_std_rad_per_s: np.ndarray
                                 ) -> None:
        """The estimator's standard deviations of Δθ [rad] and Δω [rad/s] towards the target ring (nsim,)."""
        self._theta_std = np.asarray(delta_theta_std_rad, float).copy()
        self._omega_std = np.asarray(delta_omega_std_rad_per_s, float).copy()

    def _recheck_disengage(self, tick: ShiftTick) -> None:
        """Make the plan of a sleeve still in the old gear again where the motor's need has outgrown it
        (:data:`REPLAN_SLACK_S`): the sleeve then crosses neutral slower. Where it can no longer be slowed the
        alignment runs late (and says so) as before."""
        ph = self.machine.phase
        in_gear = (ph == TORQUE_REDUCTION_I) | (ph == DISENGAGE_I)
        dis = in_gear & np.isfinite(self.arrival_s)
        if not dis.any():
            return
        ids = np.flatnonzero(dis)
        need = self._need_s(tick, ids, self._clear_s[ids])
        late = need > self.arrival_s[ids] + REPLAN_SLACK_S
        if not late.any():
            return
        t = tick.t
        refs = None  # the references, sampled once at the first re-plan: a re-plan replaces only its own row
        rows, wants = [], []
        for i, want in zip(ids[late], need[late], strict=True):
            if self._refused_plan[i] == self._plans[i] and want >= self._refused_need[i]:
                continue
            if refs is None:
                refs = self.geo.direction.sign * self.tracker.trajectory.sample(t)[:, :3]
            if refs[i, 0] < self.geo.clear_m:
                rows.append(i)
                wants.append(want)
        if not rows:
            return
        rows, wants = np.array(rows), np.array(wants)
        plans: dict[int, EngagementPlan | None] = {}  # the new plan of each simulation, None where refused
        rest = (refs[rows, 1] == 0.0) & (refs[rows, 2] == 0.0)
        if rest.sum() > 1:  # the planner's closed form from rest, for all of them at once (the same bits)
            try:
                plans = dict(zip(rows[rest].tolist(), self._replan(tick, rows[rest], wants[rest], refs), strict=True))
            except InfeasibleRequestError:
                plans = {}  # one of them is refused: each on its own
        for k, i in enumerate(rows.tolist()):
            if i not in plans:
                try:
                    plans[i] = self._replan(tick, rows[k:k + 1], wants[k:k + 1], refs)[0]
                except InfeasibleRequestError:
                    plans[i] = None
        kept = []
        for i, want in zip(rows.tolist(), wants, strict=True):
            plan = plans[i]
            if plan is None:
                self._refused_plan[i], self._refused_need[i] = self._plans[i], want
                continue
            old = self.arrival_s[i]
            kept.append(i)
            one = np.array([i])
            self._plan_arrival(one, plan.arrival_time_s)
            self._clear_s[i] = plan.clear_time_s[0]
            mask = np.zeros(self.nsim, bool)
            mask[i] = True
            self.machine.note(mask, t, [f"plan stretched by {1e3 * (plan.arrival_time_s[0] - old):.1f} ms before "
                                        f"the old ring was cleared: the drive motor's need grew to "
                                        f"{1e3 * (want - t[i]):.1f} ms from now"])
        if kept:  # the tracker takes the tick's new plans at once
            segments = [plans[i].segments for i in kept]
            self.tracker.follow_segments(tuple(np.concatenate([g[k] for g in segments]) for k in range(4)),
                                         np.array(kept))

    def _replan(self, tick: ShiftTick, rows: np.ndarray, wants: np.ndarray, refs: np.ndarray
                ) -> list[EngagementPlan]:
        """The new plans of the sleeves of the simulations ``rows`` (n,) from their references ``refs`` (nsim, 3)
        (ξ) now, for the needs ``wants`` (n,) [s], each on its own: for the need plus :data:`REPLAN_EXTRA_S`, then
        again for the need its clear time gives, up to :data:`_PLAN_ROUNDS` plans.

        Raises:
          InfeasibleRequestError: a plan is refused.
        """
        s, t = self.geo.direction.sign, tick.t
        arrival = wants + REPLAN_EXTRA_S
        out: list[EngagementPlan | None] = [None] * len(rows)
        todo = np.arange(len(rows))
        for last in range(_PLAN_ROUNDS):
            ids = rows[todo]
            plan = self.planner.plan(refs[ids], t[ids], arrival[todo], np.full(len(ids), s))
            if last == _PLAN_ROUNDS - 1:
                done = np.ones(len(ids), bool)  # the plan for the last need, as it is
            else:
                again = self._need_s(tick, ids, plan.clear_time_s) + REPLAN_EXTRA_S
                done = again <= arrival[todo]  # the plan just made is for this arrival
                arrival[todo] = np.where(done, arrival[todo], again)
            for k in np.flatnonzero(done):
                out[todo[k]] = plan.row(int(k))
            todo = todo[~done]
            if not len(todo):
                break
        return out

    def start_synchronize(self, mask: np.ndarray, tick: ShiftTick) -> None:
        lim = self.params.drive_motor.torque_limit_n_m
        # The sleeve can clear the old ring later than planned (it lagged its plan): the arrival is then in the
        # past, the alignment runs late from the start and the online stretch re-times the sleeve.
        self.alignment.plan(tick.t, np.where(mask, np.fmax(self.arrival_s, tick.t), tick.t),
                            initial_torque_n_m=np.clip(tick.delivered_torque_n_m, -lim, lim), sims=mask)

    def drive_torque(self, tick: ShiftTick, demand: np.ndarray) -> np.ndarray:
        t, xi, d_omega, d_theta, d_f = tick.t, tick.xi, tick.d_omega, tick.d_theta, tick.d_f
        self._recheck_disengage(tick)
        ph = self.machine.phase
        # No simulation enters or leaves ENGAGE before the tips below (the late and the waiting ones fail in
        # SYNCHRONIZE), nor does the take-up start before the flanks below.
        engage = ph == ENGAGE_I
        engaging = engage & ~self._taking_up
        sync = ph == SYNCHRONIZE_I
        on = sync | engaging
        if on.any():
            lim = self.params.drive_motor.torque_limit_n_m
            delivered = np.clip(tick.delivered_torque_n_m, -lim, lim)
            cmd = self.alignment.command(t, d_omega, d_theta, d_f, delivered_torque_n_m=delivered)
            demand = np.where(on, cmd, demand)
            st = self.alignment.status
            late = on & ~st.feasible & sync & np.isnan(self._waiting_since)
            if late.any():
                self._stretch_online(late, t, st.earliest_arrival_s)
                demand = np.where(late, self.alignment.command(t, d_omega, d_theta, d_f,
                                                               delivered_torque_n_m=delivered), demand)
        # Backlash take-up: once the full-width flanks overlap, the drive motor turns the ring onto the sleeve's
        # driving flank (Δθ = −half window) and lands there with zero relative speed, so the torque recovery
        # loads closed flanks instead of slamming the ring through the backlash (a clunk of kN·m).
        # Once the tips touch (the sleeve stalls behind its plan) the hold lets go: the chamfers finish the
        # alignment on a free ring instead of the motor holding it against them.
        if engaging.any():
            ref = self.geo.direction.sign * self.tracker.trajectory.sample(t)[:, :2]
            speed = (xi - self._xi_prev) / self.params.simulation.control_period_s
            stalled = engaging & (ref[:, 0] - xi > TIPS_STALL_M) & (speed < TIPS_STALL_SPEED_FRACTION * ref[:, 1])
            self._stalled_ticks = np.where(stalled, self._stalled_ticks + 1, 0)
            self._let_go |= self._stalled_ticks >= TIPS_STALL_TICKS
            demand = np.where(engaging & self._let_go, 0.0, demand)
        self._xi_prev = xi.copy()
        start = engaging & (xi >= self.geo.flanks_m)
        if start.any():
            self.alignment.release(start)
            self.takeup.start(start, d_omega)
            self._taking_up |= start
            self._takeup_start[start] = t[start]
        taking = self._taking_up & engage
        if taking.any():
            wrapped = geometry.wrap_relative_angle(d_theta, self.params.teeth)
            dt = self.params.simulation.control_period_s
            lead = self.alignment.torque_lag_s + dt
            past_lead_in = xi >= self.geo.engaged_m
            hold = np.where(past_lead_in, 0.0, TAKEUP_LEAD_IN_HOLD_RAD)
            demand = np.where(taking, self.takeup.command(d_omega, wrapped, d_f, dt=dt, lead_s=lead,
                                                          torque_gain=self.alignment.torque_gain, hold_rad=hold),
                              demand)
            gap = self.takeup.gap_rad(wrapped)
            self._theta_hist = np.roll(self._theta_hist, -1, axis=0)
            self._theta_hist[-1] = np.where(taking, wrapped, np.nan)
            moved = np.abs(self._theta_hist[-1] - self._theta_hist[0])  # NaN (not still) until the ticks are in
            on_flank = (gap < TAKEUP_TOLERANCE_RAD) & (np.abs(d_omega) < TAKEUP_SPEED_TOLERANCE_RAD_PER_S)
            stopped = (gap < TAKEUP_NEAR_RAD) & (moved < TAKEUP_STILL_RAD) & past_lead_in
            braked = -self.takeup.reference_speed_rad_per_s <= 1.5 * self.takeup.v_c
            handover = (gap < TAKEUP_HANDOVER_RAD) & braked & past_lead_in
            late = (t - self._takeup_start > TAKEUP_TIMEOUT_S) | (
                t - self._tips_s > self.params.shift.engage_timeout_s - TAKEUP_BEFORE_BLOCKED_S)
            self._takeup_done |= taking & (on_flank | stopped | handover | late)
        self._wait_for_the_estimate(tick)
        tips = (self.machine.phase == SYNCHRONIZE_I) & (xi >= self.geo.tips_m)
        if tips.any():
            self.times.mark("tips_meet_s", tips, t)
            self._tips_s = np.where(tips & np.isnan(self._tips_s), t, self._tips_s)
            self.machine.enter(tips, ShiftPhase.ENGAGE, t)
        return demand

    def _wait_for_the_estimate(self, tick: ShiftTick) -> None:
        """A sleeve in neutral whose angle estimate has become too uncertain (:data:`ANGLE_WINDOW_SHARE`) stops
        before the tips while the alignment holds the gap, and goes on once the estimate is back (or fails after
        WAIT_TIMEOUT_S): it never pushes into a tooth it cannot locate. Where it can no longer stop before the tips
        it goes on (an event says so)."""
        t = tick.t
        uncertain = self._angle_too_uncertain()
        started = np.isfinite(self._waiting_since)
        if not (uncertain.any() or started.any()):
            return  # none starts, resumes or times out
        sync = self.machine.phase == SYNCHRONIZE_I
        waiting = sync & started
        s = self.geo.direction.sign
        start = sync & uncertain & ~waiting & ~self._cannot_wait
        for i in np.flatnonzero(start):
            ref = self.tracker.trajectory.sample(t)[i]
            stop = s * (self.geo.tips_m - WAIT_BEFORE_TIPS_M)
            dur, jerk, total = self._segments.segments((ref[0], ref[1], ref[2]), (stop, 0.0, 0.0))
            traj = SleeveTrajectory(t[i:i + 1], ref[None, :3], dur[None], jerk[None])
            xs = np.array([s * traj.sample(np.full(1, tk))[0, 0] for tk in t[i] + np.linspace(0.0, total, 32)])
            mask = np.zeros(self.nsim, bool)
            mask[i] = True
            if xs.max() >= self.geo.tips_m - 0.5 * WAIT_BEFORE_TIPS_M:
                self._cannot_wait[i] = True
                self.machine.note(mask, t, ["the angle estimate became too uncertain too close to the tips to stop: "
                                            "the sleeve goes on"])
                continue
            self.tracker.follow_rows(traj, np.array([i]))
            self._waiting_since[i] = t[i]
            self.machine.note(mask, t, [f"the sleeve waits before the tips: the angle estimate's "
                                        f"{UNCERTAINTY_SIGMAS:g}σ = {1e3 * UNCERTAINTY_SIGMAS * self._theta_std[i]:.1f}"
                                        f" mrad exceeds {1e3 * ANGLE_WINDOW_SHARE * self._half_window:.1f} mrad"])
        st = self.alignment.status
        holding = np.zeros(self.nsim, bool) if st is None else st.mode == HOLD_I
        resume = waiting & ~uncertain & holding
        if resume.any():
            ids = np.flatnonzero(resume)
            xi_ref = s * self.tracker.trajectory.sample(t)[ids, 0]
            self.tracker.follow_rows(plan_move(s * xi_ref, np.full(len(ids), s * self.geo.end_m),
                                               limits=self.tracker.limits, start_time_s=t[ids]), ids)
            self._waiting_since[ids] = np.nan
        timeout = waiting & ~resume & (t - self._waiting_since > WAIT_TIMEOUT_S)
        if timeout.any():
            self.machine.fail(timeout, t, f"refused: the angle estimate stayed too uncertain for "
                                          f"{1e3 * WAIT_TIMEOUT_S:.0f} ms; the sleeve waits in neutral")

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
        self.tracker.follow_segments(plan.segments, ids)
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

    def set_motor_gain(self, gain: np.ndarray) -> None:
        """Plan and command with the drive motor's real torque gain κ̂ (nsim,) as the TCU has measured it."""
        self.alignment.set_torque_gain(gain)

    def ready_to_recover(self) -> np.ndarray:
        return self._takeup_done

    def release(self, mask: np.ndarray) -> None:
        self.alignment.release(mask)
