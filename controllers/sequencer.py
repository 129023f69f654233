"""The shift sequence (Sec. 2.1, 3.1) of a batch: phases, the sleeve plan, the drive-motor strategy.

Phases (:class:`ShiftPhase`) of a 1→2 upshift (and mirrored, a 2→1 downshift):

1. DRIVE — in the old gear, the motor drives the vehicle, until the shift command;
2. TORQUE_REDUCTION — the drive torque ramps to zero so the flanks unload;
3. DISENGAGE — the sleeve leaves the old ring; the drive motor stays torque-free until the sleeve's tips are past
   the old ring's tips (plus a margin);
4. SYNCHRONIZE — the drive motor removes the speed difference to the target ring: *active*: speed and angle
   (time-optimal dual target, :class:`~nsamt_mj.controllers.alignment.AlignmentController`), timed to the
   sleeve's arrival at B; *conventional*: speed only, with a proportional speed loop, while the sleeve waits in neutral;
5. ENGAGE — from the tips meeting (active) or from |Δω| < threshold (conventional) to the flanks overlapping
   enough to carry torque; active: the motor holds Δω = 0 and the angle, then, once the full-width flanks overlap,
   takes up the backlash (turns the ring gently onto the driving flank); conventional: the motor is released
   (zero torque) before the tips meet, so the chamfers can turn the ring;
6. TORQUE_RECOVERY — the drive torque ramps up in the new gear; the shift ends when the delivered torque is
   there, and the simulation goes on for a settling time so the take-up of the backlash is measured;
7. DONE, or FAILED (refused, blocked) with the reason in :attr:`ShiftSequencer.failure`.

Everything is an array over the simulations; the phase is an int array of :class:`ShiftPhase` values.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np

from nsamt_mj import disturbance, geometry
from nsamt_mj.checks import batch_array
from nsamt_mj.controllers.alignment import AlignmentController
from nsamt_mj.controllers.shift_plan import EngagementPlanner
from nsamt_mj.controllers.tracking import ShiftActuatorTracker, TrackingLaw, merge_trajectories
from nsamt_mj.controllers.trajectory import SleeveTrajectory, plan_move
from nsamt_mj.driveline import ShiftDirection, gear_ratios, input_inertia_kg_m2, output_inertia_kg_m2, sleeve_travel_m
from nsamt_mj.errors import InfeasibleRequestError, ParameterError
from nsamt_mj.interfaces import Commands, Measurements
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


class ShiftPhase(enum.IntEnum):
    """Phases of a shift, in order."""

    DRIVE = 0
    TORQUE_REDUCTION = 1
    DISENGAGE = 2
    SYNCHRONIZE = 3
    ENGAGE = 4
    TORQUE_RECOVERY = 5
    DONE = 6
    FAILED = 7


class Strategy(enum.Enum):
    """How the drive motor synchronises the target ring."""

    ACTIVE = "active"
    """speed and angle, arriving exactly when the sleeve's tips reach the ring (the paper's method)."""
    CONVENTIONAL = "conventional"
    """speed only, below a threshold, then the sleeve is pushed in without angle control (Fig. 2)."""


def parse_enum(kind: type[enum.Enum], name: str, value: object) -> enum.Enum:
    """``kind(value)`` or a ParameterError naming the argument and the valid values."""
    try:
        return kind(value)
    except ValueError:
        valid = ", ".join(repr(m.value) for m in kind)
        raise ParameterError(f"{name} = {value!r} is invalid; valid: {valid}") from None


@dataclass
class ShiftEvent:
    """Something a user must know about one simulation's shift (a stretched plan, a refusal, a late alignment)."""

    sim: int
    time_s: float
    message: str


@dataclass
class ShiftTimes:
    """Event times of each simulation [s], NaN where it did not happen; each (nsim,)."""

    phase_start_s: np.ndarray  # (nsim, len(ShiftPhase))
    neutral_s: np.ndarray
    tips_meet_s: np.ndarray
    engaged_s: np.ndarray
    planned_arrival_s: np.ndarray
    tips_delta_omega_rad_per_s: np.ndarray
    """Δω when the tips meet [rad/s]."""
    tips_delta_theta_rad: np.ndarray
    """Δθ wrapped into one pitch when the tips meet [rad] (0 = aligned)."""
    flanks_s: np.ndarray
    """when the sleeve reached H_l, where the full-width flanks start to overlap [s]."""
    tips_delta_f_rad_per_s2: np.ndarray
    """Δf (the sleeve's deceleration by the road load) when the tips meet [rad/s²]."""
    torque_recovered_s: np.ndarray
    """when the delivered drive torque reached the new gear's torque (within 5 %) [s]: the end of the shift."""
    events: list[ShiftEvent] = field(default_factory=list)


class ShiftSequencer:
    """The complete shift controller for the closed loop (:class:`~nsamt_mj.sim.Controller`).

    Args:
      params: parameters.
      nsim: batch size.
      strategy: active alignment or the conventional speed-threshold strategy.
      direction: up (1→2) or down (2→1).
      law: tracking law of the shift actuator.
      road_load_n_m: per-simulation road load at the output shaft (nsim,) [N·m]; None: ``driveline.road_load_n_m``.
    """

    def __init__(self, params: Params, nsim: int, strategy: Strategy | str = Strategy.ACTIVE,
                 direction: ShiftDirection | str = ShiftDirection.UP,
                 law: TrackingLaw | str = TrackingLaw.BACKSTEPPING, *,
                 road_load_n_m: np.ndarray | None = None) -> None:
        self.params = params
        self.nsim = nsim
        load = params.driveline.road_load_n_m if road_load_n_m is None else road_load_n_m
        self.road_load_n_m = batch_array("road_load_n_m", np.broadcast_to(load, (nsim,)), (nsim,))
        self.strategy = parse_enum(Strategy, "strategy", strategy)
        self.direction = parse_enum(ShiftDirection, "direction", direction)
        t = params.teeth
        sp = params.shift
        self.layout = geometry.axial_layout(t)
        self.pitch = geometry.pitch_rad(t)
        self.dt = params.simulation.control_period_s
        self.i_old, self.i_new = gear_ratios(params.driveline, self.direction)
        self.j_in = input_inertia_kg_m2(params)
        self.j_out = output_inertia_kg_m2(params)
        self.accel_gain = 1.0 / (self.i_new * self.j_in)
        self.tracker = ShiftActuatorTracker(params, nsim, law)
        self.alignment = AlignmentController(self.accel_gain, params.drive_motor.torque_limit_n_m,
                                             params.drive_motor.torque_time_constant_s, self.pitch,
                                             geometry.ALIGNED_RELATIVE_ANGLE_RAD, self.dt, nsim)
        self.xi_clear = -self.layout.tips_meet_m + sp.clear_margin_m
        self.xi_b = self.layout.tips_meet_m
        self.xi_end = self.layout.engaged_m
        # Torque can be carried once the flanks overlap by half the design overlap.
        self.xi_engaged = self.layout.flanks_overlap_m + 0.5 * t.engagement_overlap_m
        self.planner = EngagementPlanner(self.tracker.limits, clear_m=self.xi_clear, point_b_m=self.xi_b,
                                         end_m=self.xi_end)
        self.drive_torque_old = params.drive_motor.drive_torque_n_m
        self.drive_torque_new = min(sp.recovery_torque_n_m, params.drive_motor.torque_limit_n_m)
        # Conventional speed loop: P on Δω with the same bandwidth as the alignment's hold regulator.
        self.speed_gain_per_s = 80.0
        self.phase = np.full(nsim, ShiftPhase.DRIVE, dtype=np.int64)
        self.times = ShiftTimes(np.full((nsim, len(ShiftPhase)), np.nan), *(np.full(nsim, np.nan) for _ in range(9)))
        self.failure = [""] * nsim
        self._ramp_start = np.zeros(nsim)
        self._ramp_from = np.zeros(nsim)
        self._last_demand = np.zeros(nsim)
        self._started = False
        self._late_noted = np.zeros(nsim, bool)
        # Backlash take-up (active): a second alignment controller whose "aligned" angle is the driving flank.
        half = geometry.engagement_half_window_rad(t)
        self.takeup = AlignmentController(self.accel_gain, params.drive_motor.torque_limit_n_m,
                                          params.drive_motor.torque_time_constant_s, self.pitch,
                                          -half - TAKEUP_PRELOAD_RAD, self.dt, nsim)
        self._taking_up = np.zeros(nsim, bool)
        self._takeup_done = np.zeros(nsim, bool)
        self._takeup_start = np.full(nsim, np.nan)

    # ------------------------------------------------------------------------------------------ bookkeeping
    @property
    def done(self) -> np.ndarray:
        return (self.phase == ShiftPhase.DONE) | (self.phase == ShiftPhase.FAILED)

    def _enter(self, mask: np.ndarray, phase: ShiftPhase, t: np.ndarray) -> None:
        self.phase[mask] = phase
        self.times.phase_start_s[mask, phase] = t[mask]

    def _fail(self, mask: np.ndarray, t: np.ndarray, reason: str) -> None:
        for i in np.flatnonzero(mask):
            self.failure[i] = reason
            self.times.events.append(ShiftEvent(int(i), float(t[i]), reason))
        self._enter(mask, ShiftPhase.FAILED, t)

    def _note(self, mask: np.ndarray, t: np.ndarray, messages: list[str]) -> None:
        for i, msg in zip(np.flatnonzero(mask), messages, strict=True):
            self.times.events.append(ShiftEvent(int(i), float(t[i]), msg))

    # ------------------------------------------------------------------------------------------ the tick
    def step(self, meas: Measurements) -> Commands:
        p, sp = self.params, self.params.shift
        t = meas.time_s
        s = self.direction.sign
        if not self._started:
            self.tracker.reset(meas.shift_shaft_angle_rad, float(t[0]))
            self._started = True
            self.times.phase_start_s[:, ShiftPhase.DRIVE] = t
        xi = s * sleeve_travel_m(p.shift_actuator, meas.shift_shaft_angle_rad)  # measured, directed
        omega_gr = meas.motor_speed_rad_per_s / self.i_new
        d_omega = meas.output_speed_rad_per_s - omega_gr
        d_theta = meas.output_angle_rad - meas.motor_angle_rad / self.i_new
        road = -self.road_load_n_m * np.sign(meas.output_speed_rad_per_s)
        d_f = road / self.j_out  # Eq. 20's Δf: the sleeve decelerates under the road load
        ph = self.phase

        # DRIVE → TORQUE_REDUCTION at the command
        go = (ph == ShiftPhase.DRIVE) & (t >= sp.command_time_s - 1e-12)
        self._ramp_start[go] = t[go]
        self._ramp_from[go] = self.drive_torque_old
        self._enter(go, ShiftPhase.TORQUE_REDUCTION, t)

        # TORQUE_REDUCTION → DISENGAGE when the ramp is over: plan the sleeve
        ramp = np.clip((t - self._ramp_start) / sp.torque_ramp_time_s, 0.0, 1.0)
        off = (self.phase == ShiftPhase.TORQUE_REDUCTION) & (ramp >= 1.0)
        if off.any():
            self._start_disengage(off, t, xi, d_omega, d_theta, d_f)

        # neutral crossing (for the engagement time)
        cross = np.isnan(self.times.neutral_s) & (xi >= 0.0) & (self.phase >= ShiftPhase.DISENGAGE)
        self.times.neutral_s[cross] = t[cross]

        # DISENGAGE → SYNCHRONIZE once the old ring is cleared
        clear = (self.phase == ShiftPhase.DISENGAGE) & (xi >= self.xi_clear)
        if clear.any():
            self._enter(clear, ShiftPhase.SYNCHRONIZE, t)
            if self.strategy is Strategy.ACTIVE:
                self.alignment.plan(t, np.where(clear, self.times.planned_arrival_s, t),
                                    initial_torque_n_m=np.clip(meas.drive_torque_n_m,
                                                               -p.drive_motor.torque_limit_n_m,
                                                               p.drive_motor.torque_limit_n_m), sims=clear)

        demand = np.zeros(self.nsim)
        ph = self.phase
        drive = ph == ShiftPhase.DRIVE
        demand[drive] = self.drive_torque_old
        red = ph == ShiftPhase.TORQUE_REDUCTION
        demand[red] = self._ramp_from[red] * (1.0 - ramp[red])

        if self.strategy is Strategy.ACTIVE:
            demand = self._active(t, xi, d_omega, d_theta, d_f, demand, meas.drive_torque_n_m)
        else:
            demand = self._conventional(t, xi, d_omega, d_f, demand)

        newly = ~np.isnan(self.times.tips_meet_s) & np.isnan(self.times.tips_delta_omega_rad_per_s)
        self.times.tips_delta_omega_rad_per_s[newly] = d_omega[newly]
        self.times.tips_delta_theta_rad[newly] = geometry.wrap_relative_angle(d_theta[newly], p.teeth)
        self.times.tips_delta_f_rad_per_s2[newly] = d_f[newly]
        flanks = np.isnan(self.times.flanks_s) & (xi >= self.layout.flanks_overlap_m)
        self.times.flanks_s[flanks] = t[flanks]

        # ENGAGE → TORQUE_RECOVERY once the flanks carry torque; blocked after the timeout
        ph = self.phase
        reached = (ph == ShiftPhase.ENGAGE) & (xi >= self.xi_engaged) & np.isnan(self.times.engaged_s)
        self.times.engaged_s[reached] = t[reached]
        eng = (ph == ShiftPhase.ENGAGE) & ~np.isnan(self.times.engaged_s)
        if self.strategy is Strategy.ACTIVE:
            eng &= self._takeup_done
        if eng.any():
            self._ramp_start[eng] = t[eng]
            self._ramp_from[eng] = np.clip(self._last_demand[eng], 0.0, None)
            self._enter(eng, ShiftPhase.TORQUE_RECOVERY, t)
            if self.strategy is Strategy.ACTIVE:
                self.alignment.release(eng)
                self.takeup.release(eng)
        start_engage = self.times.phase_start_s[:, ShiftPhase.ENGAGE]
        blocked = (self.phase == ShiftPhase.ENGAGE) & (t - start_engage > sp.engage_timeout_s)
        if blocked.any():
            self._fail(blocked, t, f"blocked: the sleeve did not reach engagement within {sp.engage_timeout_s} s "
                                   f"(tooth butt on the tip lands or the chamfers)")
        rec = self.phase == ShiftPhase.TORQUE_RECOVERY
        up = np.clip((t - self._ramp_start) / sp.torque_ramp_time_s, 0.0, 1.0)
        demand[rec] = self._ramp_from[rec] + (self.drive_torque_new - self._ramp_from[rec]) * up[rec]
        recovered = rec & (up >= 1.0) & np.isnan(self.times.torque_recovered_s) & (
            np.abs(meas.drive_torque_n_m - self.drive_torque_new) <= 0.05 * max(self.drive_torque_new, 1.0))
        self.times.torque_recovered_s[recovered] = t[recovered]
        finished = rec & (t - self.times.torque_recovered_s >= sp.settle_time_s - 1e-12)
        self._enter(finished, ShiftPhase.DONE, t)
        demand[self.phase == ShiftPhase.DONE] = self.drive_torque_new
        demand = np.clip(demand, -p.drive_motor.torque_limit_n_m, p.drive_motor.torque_limit_n_m)
        self._last_demand = demand

        u = self.tracker.step(t, meas.shift_shaft_angle_rad)
        force = disturbance.sleeve_force_n(t, p.disturbance)
        sig = self.tracker.signals()
        sig.update({
            "phase": self.phase.astype(float),
            "tracking_active": ((self.phase >= ShiftPhase.DISENGAGE) & (self.phase <= ShiftPhase.TORQUE_RECOVERY)
                                ).astype(float),
            "delta_omega_rad_per_s": d_omega,
            "delta_theta_rad": geometry.wrap_relative_angle(d_theta, p.teeth),
            "planned_arrival_s": self.times.planned_arrival_s.copy(),
            "drive_torque_demand_n_m": demand,
        })
        return Commands(shift_voltage_v=u, drive_torque_demand_n_m=demand, road_load_n_m=road,
                        sleeve_disturbance_n=force, signals=sig)

    # ------------------------------------------------------------------------------------------ strategies
    def _start_disengage(self, mask: np.ndarray, t: np.ndarray, xi: np.ndarray, d_omega: np.ndarray,
                         d_theta: np.ndarray, d_f: np.ndarray) -> None:
        sp = self.params.shift
        s = self.direction.sign
        ids = np.flatnonzero(mask)
        n = len(ids)
        start_xi = np.stack([np.minimum(xi[ids], self.xi_clear - 1e-6), np.zeros(n), np.zeros(n)], axis=1)
        t0 = t[ids]
        direction = np.full(n, s)
        if self.strategy is Strategy.CONVENTIONAL:
            traj = plan_move(s * start_xi[:, 0], np.zeros(n), limits=self.tracker.limits, start_time_s=t0)
            full = np.zeros(self.nsim, bool)
            full[ids] = True
            self.tracker.follow(_expand(traj, ids, self.nsim, self.tracker.trajectory), full)
            self._enter(mask, ShiftPhase.DISENGAGE, t)
            return
        # Active: fastest plan first; the drive motor can start once the old ring is cleared, so its earliest
        # alignment is predicted from the state at that time (coasting until then) and the sleeve is slowed in
        # neutral where the motor needs longer. Two rounds settle the clearing time of the stretched plan.
        arrival = self.planner.earliest_arrival_s(start_xi, t0)
        fastest = arrival.copy()
        plan = self.planner.plan(start_xi, t0, arrival, direction)
        for _ in range(3):
            tc = plan.clear_time_s
            tau = tc - t0
            w_c = d_omega[ids] + d_f[ids] * tau
            th_c = d_theta[ids] + d_omega[ids] * tau + 0.5 * d_f[ids] * tau**2
            sync = _earliest_alignment(self.alignment, tc, w_c, th_c, d_f[ids], ids, self.nsim)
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
            self._fail(bad, t, f"refused: the drive motor needs {1e3 * sync_time[j]:.0f} ms > "
                               f"{1e3 * sp.max_sync_time_s:.0f} ms to synchronise Δω = {float(d_omega[ids[j]]):.1f} "
                               f"rad/s; the sleeve stays in gear")
        ok = ~refuse
        keep = np.zeros(self.nsim, bool)
        keep[ids[ok]] = True
        self.tracker.follow(_expand(plan.trajectory, ids, self.nsim, self.tracker.trajectory), keep)
        self.times.planned_arrival_s[ids] = np.where(ok, plan.arrival_time_s, np.nan)
        stretch = (plan.arrival_time_s - fastest) > 1e-6
        msgs = [f"plan stretched by {1e3 * (a - f):.1f} ms (crossing neutral at {1e3 * v:.1f} mm/s) so the drive "
                f"motor can synchronise Δω = {w:.1f} rad/s and align"
                for a, f, v, w in zip(plan.arrival_time_s[stretch & ok], fastest[stretch & ok],
                                      plan.crossing_speed_m_per_s[stretch & ok], d_omega[ids][stretch & ok],
                                      strict=True)]
        note = np.zeros(self.nsim, bool)
        note[ids[stretch & ok]] = True
        self._note(note, t, msgs)
        self._enter(keep, ShiftPhase.DISENGAGE, t)

    def _active(self, t: np.ndarray, xi: np.ndarray, d_omega: np.ndarray, d_theta: np.ndarray, d_f: np.ndarray,
                demand: np.ndarray, delivered: np.ndarray) -> np.ndarray:
        ph = self.phase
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
        start = (ph == ShiftPhase.ENGAGE) & ~self._taking_up & (xi >= self.layout.flanks_overlap_m)
        if start.any():
            self.alignment.release(start)
            lim = self.params.drive_motor.torque_limit_n_m
            self.takeup.plan(t, t, initial_torque_n_m=np.clip(delivered, -lim, lim), sims=start)
            earliest = self.takeup.earliest_arrival(t, d_omega, d_theta, d_f)
            arrival = np.maximum(earliest + 0.002, t + TAKEUP_TIME_S)
            self.takeup.plan(t, arrival, sims=start)
            self._taking_up |= start
            self._takeup_start[start] = t[start]
        taking = self._taking_up & (ph == ShiftPhase.ENGAGE)
        if taking.any():
            cmd = self.takeup.command(t, d_omega, d_theta, d_f)
            demand = np.where(taking, cmd, demand)
            st = self.takeup.status
            landed = (st.mode == 3) & (np.abs(st.target_delta_theta_rad - d_theta) < TAKEUP_TOLERANCE_RAD) & (
                np.abs(d_omega) < TAKEUP_SPEED_TOLERANCE_RAD_PER_S)
            self._takeup_done |= taking & (landed | (t - self._takeup_start > TAKEUP_TIMEOUT_S))
        tips = (ph == ShiftPhase.SYNCHRONIZE) & (xi >= self.xi_b)
        self.times.tips_meet_s[tips] = t[tips]
        self._enter(tips, ShiftPhase.ENGAGE, t)
        return demand

    def _stretch_online(self, late: np.ndarray, t: np.ndarray, earliest: np.ndarray) -> None:
        """Re-plan the sleeve of the ``late`` simulations to arrive when the drive motor can be ready.

        Possible while the planned sleeve is still before neutral (it then crosses neutral slower); after that
        the late arrival is recorded as an event (the teeth may then touch: never silently).
        """
        s = self.direction.sign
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
            self._note(cannot, t, [f"alignment late after the sleeve left neutral: earliest {1e3 * e:.1f} ms vs "
                                   f"planned {1e3 * a:.1f} ms" for e, a in
                                   zip(earliest[cannot], self.times.planned_arrival_s[cannot], strict=True)])
        if not can.any():
            return
        ids = np.flatnonzero(can)
        arrival = earliest[ids] + self.params.shift.alignment_margin_s
        arrival = np.maximum(arrival, self.planner.earliest_arrival_s(ref[ids], t[ids]))
        plan = self.planner.plan(ref[ids], t[ids], arrival, np.full(len(ids), s))
        self.tracker.follow(_expand(plan.trajectory, ids, self.nsim, self.tracker.trajectory), can)
        old = self.times.planned_arrival_s[ids].copy()
        self.times.planned_arrival_s[ids] = plan.arrival_time_s
        self.alignment.plan(t, np.where(can, self.times.planned_arrival_s, t), sims=can)
        self._note(can, t, [f"plan stretched online by {1e3 * (a - o):.1f} ms: the drive motor is late "
                            f"(disturbance or model error)" for a, o in zip(plan.arrival_time_s, old, strict=True)])

    def _conventional(self, t: np.ndarray, xi: np.ndarray, d_omega: np.ndarray, d_f: np.ndarray,
                      demand: np.ndarray) -> np.ndarray:
        sp = self.params.shift
        ph = self.phase
        # Speed loop: Δω' = −g·T + Δf, so T = (Δf + k·Δω)/g makes Δω decay at rate k (saturated: time-optimal).
        speed = (d_f + self.speed_gain_per_s * d_omega) / self.accel_gain
        sync = ph == ShiftPhase.SYNCHRONIZE
        demand = np.where(sync, speed, demand)
        at_neutral = xi >= -0.05e-3
        ready = sync & (np.abs(d_omega) < sp.conventional_speed_threshold_rad_per_s) & at_neutral
        if ready.any():
            ids = np.flatnonzero(ready)
            s = self.direction.sign
            traj = plan_move(s * xi[ids], np.full(len(ids), s * self.xi_end), limits=self.tracker.limits,
                             start_time_s=t[ids])
            self.tracker.follow(_expand(traj, ids, self.nsim, self.tracker.trajectory), ready)
            self._enter(ready, ShiftPhase.ENGAGE, t)
        eng = self.phase == ShiftPhase.ENGAGE
        # Keep the speed until shortly before the tips meet, then release the motor so the chamfers can turn it.
        approach = eng & (xi < self.xi_b - 0.2e-3)
        demand = np.where(approach, speed, np.where(eng, 0.0, demand))
        tips = eng & (xi >= self.xi_b) & np.isnan(self.times.tips_meet_s)
        self.times.tips_meet_s[tips] = t[tips]
        return demand


def _earliest_alignment(ctrl: AlignmentController, t: np.ndarray, omega: np.ndarray, theta: np.ndarray,
                        d_f: np.ndarray, ids: np.ndarray, nsim: int) -> np.ndarray:
    """AlignmentController.earliest_arrival for a subset ``ids`` of its simulations (others padded)."""
    def full(a: np.ndarray, fill: float = 0.0) -> np.ndarray:
        out = np.full(nsim, fill)
        out[ids] = a
        return out
    return ctrl.earliest_arrival(full(t), full(omega), full(theta), full(d_f))[ids]


def _expand(traj: SleeveTrajectory, ids: np.ndarray, nsim: int, base: SleeveTrajectory) -> SleeveTrajectory:
    """A batch trajectory for all ``nsim`` simulations with the rows ``ids`` from ``traj`` and the others from
    ``base`` (their current trajectories)."""
    nseg = traj.durations_s.shape[1]
    t0 = base.start_time_s.copy()
    st = base.start_state.copy()
    dur = np.zeros((nsim, nseg))
    jerk = np.zeros((nsim, nseg))
    t0[ids], st[ids], dur[ids], jerk[ids] = traj.start_time_s, traj.start_state, traj.durations_s, traj.jerks_m_per_s3
    mask = np.zeros(nsim, bool)
    mask[ids] = True
    return merge_trajectories(base, SleeveTrajectory(t0, st, dur, jerk), mask)

