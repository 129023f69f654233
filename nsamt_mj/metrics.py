"""Shift quality metrics, accumulated at every physics step for all simulations of a batch (arrays (nsim,)).

Definitions (the README repeats them):

- peak axial contact force [N]: max of the axial force of the target ring on the sleeve during the engagement,
  from the sleeve leaving neutral until the flanks carry torque (the paper's axial impact force, Fig. 11d);
- peak loaded axial force [N]: the same max over the whole run, including the flanks' friction when the sleeve
  still slides while torque is transmitted;
- peak circumferential contact torque [N·m]: max |torque about the shaft axis| of the target ring on the sleeve;
- final circumferential contact torque [N·m]: mean |torque about the shaft axis| of the target ring on the sleeve
  over the last control tick a simulation ran (what the teeth carry when the shift is over);
- clash event: an episode in which the target ring's axial contact force exceeds the clash threshold while the
  full-width flanks do not yet overlap (|x_slv| < H_l on the target side); an episode ends when the force has
  stayed below the threshold for 2 ms, so one clash that chatters counts once;
- shift actuator electrical energy [J]: ∫ V·i dt, the energy the driver supplies to the shift motor (negative
  while the motor brakes regeneratively);
- engagement (time and whether it happened): from the true sleeve position crossing neutral to it reaching the
  engaged point — the sequencer decides on the shift-shaft sensor, which runs ahead when the fork winds up;
- tracking RMS error [mm]: RMS of L·θ_s − x_ref over the steps where a sleeve trajectory is being tracked, and
  the same with the true sleeve position (including the fork's deflection);
- vehicle longitudinal acceleration a [m/s²]: from the state at every physics step, the half-shaft torque
  k·Δθ + c·Δω plus the road load on the vehicle inertia, times r_w/i_fd
  (:class:`~nsamt_mj.driveline.VehicleCoefficients`); its min and max from the shift command on are those of the
  low-passed acceleration (:class:`~nsamt_mj.driveline.JerkFilter`, 2nd-order Butterworth at
  :data:`~nsamt_mj.driveline.JERK_FILTER_CUTOFF_HZ`), what the occupants feel;
- peak jerk [m/s³]: max |d/dt of the low-passed acceleration| from the shift command on (the filter's own
  derivative state, not a difference);
- torque interruption time [s]: from the half-shaft torque first falling below :data:`INTERRUPTION_TORQUE_FRACTION`
  of its value at the shift command to its last rise back above it (NaN if it is still below at the end, or if
  there was no driving torque at the command);
- clunk torque at the teeth [N·m]: max |circumferential torque| of the target ring on the sleeve once the sleeve
  has reached the engaged point, i.e. while the torque is recovered and the backlash taken up.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nsamt_mj import geometry
from nsamt_mj.driveline import JerkFilter, VehicleCoefficients, output_inertia_kg_m2, tracking_error_m
from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import TickRecord
from nsamt_mj.params import Params
from nsamt_mj.sensors import NET_CONTACT
from nsamt_mj.sim import REFERENCE_SIGNALS, ClosedLoop, net_contact_wrench, reference_between_ticks, vehicle_motion

CLASH_QUIET_S = 0.002
"""Time below the clash threshold that ends a clash episode [s]."""

INTERRUPTION_TORQUE_FRACTION = 0.5
"""The torque counts as interrupted while the half-shafts carry less than this fraction of their torque at the shift
command: half the driving torque is where the occupants notice the loss of pull (the "torque hole")."""


@dataclass
class ContactMetrics:
    """Per-simulation contact and energy metrics, each (nsim,)."""

    peak_axial_force_n: np.ndarray
    peak_loaded_axial_force_n: np.ndarray
    peak_circumferential_torque_n_m: np.ndarray
    clash_events: np.ndarray
    first_clash_time_s: np.ndarray
    shift_energy_j: np.ndarray
    tracking_rms_mm: np.ndarray
    tracking_rms_true_mm: np.ndarray
    tracking_max_mm: np.ndarray
    neutral_s: np.ndarray
    """first time the true sleeve position crosses neutral towards the target ring [s]."""
    engaged_s: np.ndarray
    """first time the true sleeve position reaches the engaged point (flanks carrying torque) [s]."""
    final_circumferential_torque_n_m: np.ndarray
    """mean |torque| of the target ring's teeth on the sleeve over the last control tick the simulation ran [N·m]."""
    vehicle_acceleration_min_m_per_s2: np.ndarray
    """min of the low-passed longitudinal acceleration from the shift command on [m/s²]."""
    vehicle_acceleration_max_m_per_s2: np.ndarray
    """max of the low-passed longitudinal acceleration from the shift command on [m/s²]."""
    peak_jerk_m_per_s3: np.ndarray
    """max |jerk| of the low-passed acceleration from the shift command on [m/s³]."""
    torque_interruption_s: np.ndarray
    """half-shaft torque below :data:`INTERRUPTION_TORQUE_FRACTION` of its value at the command [s]."""
    torque_interruption_start_s: np.ndarray
    """when the half-shaft torque first fell below that level [s]."""
    clunk_torque_n_m: np.ndarray
    """max |torque| of the target ring's teeth on the sleeve once it is engaged [N·m]."""
    tips_meet_s: np.ndarray | None = None
    """first time the true sleeve position reaches the target ring's tips (ξ_B) [s]."""
    flanks_s: np.ndarray | None = None
    """first time the true sleeve position reaches H_l, where the full-width flanks overlap [s]."""
    tips_delta_theta_rad: np.ndarray | None = None
    """true relative angle sleeve − target ring when the tips met, wrapped to the pitch [rad]."""
    tips_delta_omega_rad_per_s: np.ndarray | None = None
    """true speed difference sleeve − target ring when the tips met [rad/s]."""
    tips_delta_f_rad_per_s2: np.ndarray | None = None
    """the relative acceleration the road load alone gives then, road load / J_out [rad/s²]: what the ring does
    coasting, the drive motor's own torque left out (Eq. 20's Δf)."""


def _update(ufunc: np.ufunc, state: np.ndarray, rows: np.ndarray | slice, values: np.ndarray | float) -> None:
    """state[rows] = ufunc(state[rows], values)."""
    state[rows] = ufunc(state[rows], values)


def _batch_rows(r: np.ndarray | slice, sel: np.ndarray) -> np.ndarray:
    """The batch's rows of ``sel`` (indices or a mask of the rows ``r`` a tick computes: all of them as a slice, or
    an index array)."""
    return sel if isinstance(r, slice) else r[sel]


class ContactMetricsRecorder:
    """Observer accumulating :class:`ContactMetrics` of ring ``target_ring`` at every physics step.

    The tracking error uses the tick signals of the sleeve reference and its derivatives where the controller
    provides them (the reference between ticks is their cubic) and the signal ``tracking_active`` (1 where a
    trajectory is tracked).
    """

    def __init__(self, loop: ClosedLoop, params: Params, target_ring: int, *, clash_threshold_n: float,
                 engaged_m: float | None = None) -> None:
        if not clash_threshold_n >= 0.0:
            raise ParameterError(f"clash_threshold_n = {clash_threshold_n!r} is invalid; valid range [0, inf) [N]")
        n = loop.nsim
        self.loop, self.ring = loop, target_ring
        self.sign = 1.0 if target_ring == 2 else -1.0
        layout = geometry.axial_layout(params.teeth)
        self.teeth = params.teeth
        self.tips_m = layout.tips_meet_m
        self.flanks_overlap_m = layout.flanks_overlap_m
        self.engaged_m = layout.engaged_m if engaged_m is None else engaged_m
        self._peak_loaded = np.zeros(n)
        self._neutral = np.full(n, np.nan)
        self._engaged = np.full(n, np.nan)
        self.finger_m = params.shift_actuator.finger_length_m
        self.threshold = clash_threshold_n
        self.dt = loop.model.opt.timestep
        self._peak_f = np.zeros(n)
        self._peak_t = np.zeros(n)
        self._final_t = np.zeros(n)
        self._events = np.zeros(n, int)
        self._first = np.full(n, np.nan)
        self._last_clash_step = np.full(n, -(10**12))
        self._quiet_steps = round(CLASH_QUIET_S / self.dt)
        self._step = 0
        self._energy = np.zeros(n)
        self._sq = np.zeros(n)
        self._sq_true = np.zeros(n)
        self._max = np.zeros(n)
        self._count = np.zeros(n)
        self.command_s = params.shift.command_time_s
        self.vehicle = VehicleCoefficients(loop.model, params)
        self._jerk = JerkFilter(n, self.dt)
        self._acc_min, self._acc_max = np.full(n, np.inf), np.full(n, -np.inf)
        self._peak_jerk = np.zeros(n)
        self._torque_ref = np.full(n, np.nan)
        self._below_first, self._below_last = np.full(n, np.nan), np.full(n, np.nan)
        self._below_now = np.zeros(n, bool)
        self._clunk = np.zeros(n)
        self._tips_t, self._flanks_t = np.full(n, np.nan), np.full(n, np.nan)
        self._tips_dtheta, self._tips_domega, self._tips_df = (np.full(n, np.nan) for _ in range(3))
        self.output_inertia_kg_m2 = output_inertia_kg_m2(params)
        # The first crossings of s·x (the time NaN until it happens) and whether a simulation is still without it.
        self._crossings = {"neutral": (self._neutral, 0.0), "engaged": (self._engaged, self.engaged_m),
                           "tips": (self._tips_t, self.tips_m), "flanks": (self._flanks_t, self.flanks_overlap_m)}
        self._open = dict.fromkeys(self._crossings, True)
        self._open_torque_ref = self._open_below = True
        self._ones = np.ones(n)
        idx = loop.index
        self._sleeve, self._shift_shaft = idx.qpos["sleeve"], idx.qpos["shift_shaft"]
        self._output, self._ring_qpos = idx.qpos["output_shaft"], idx.qpos[f"ring{target_ring}"]
        self._output_dof, self._ring_dof = idx.qvel["output_shaft"], idx.qvel[f"ring{target_ring}"]
        self._volt, self._road, self._current = idx.ctrl["shift_motor"], idx.ctrl["road_load"], idx.act["shift_motor"]
        self._wrench = idx.sensor[f"contact_ring{target_ring}"]
        self._found = self._wrench.start + int(NET_CONTACT.field(np.arange(NET_CONTACT.width), "found")[0])

    def on_tick(self, record: TickRecord) -> None:
        # Only the simulations that stepped are updated (the others' records are stale), so only they are read: every
        # row while all step (views, the state updated in place), else the active rows gathered. What cannot change
        # a metric in this tick is skipped: the contacts while the target ring's sensor reads zero, the
        # first-crossing searches once every simulation has crossed or while none is near, the tracking error
        # outside tracking. Each skip leaves the numbers as the full computation would, bit for bit.
        act = record.active
        if act.all():
            r: np.ndarray | slice = slice(None)
        else:
            r = np.flatnonzero(act)
            if not len(r):
                self._step += len(record.time_s)
                return
        x = record.qpos[r, :, self._sleeve]
        xi = x if self.sign > 0 else -x
        # Each simulation's largest s·x in the tick, NaN ignored (a NaN reaches no level), and the batch's.
        xi_rows = np.fmax.reduce(xi, axis=1)
        xi_max = xi_rows.max()
        time_s = record.time_s
        # The truth, not the shift-shaft sensor: with the teeth butting, the fork winds up and L·θ_s runs ahead.
        for name in ("neutral", "engaged", "flanks"):
            self._first_crossing(name, xi, xi_rows, xi_max, time_s, r)
        self._tips(record, xi, xi_rows, xi_max, r)
        # A simulation whose target-ring sensor found no contact in the tick has force and torque ±0 at every step
        # (MuJoCo's contact sensor clears its outputs before it sums the contacts it finds): its peaks and clash
        # episodes stay, its tick's mean |torque| is 0. Only the others' wrench is read.
        touching = record.sensordata[r, :, self._found].any(axis=1)
        if not touching.all():
            quiet = np.flatnonzero(~touching)
            self._final_t[_batch_rows(r, quiet)] = 0.0
        if touching.any():
            if touching.all():
                c, xc = r, xi
            else:
                local = np.flatnonzero(touching)
                c, xc = _batch_rows(r, local), xi[local]
            axial, torque = net_contact_wrench(record.sensordata[c, :, self._wrench], self.ring)
            self._contacts(axial, np.abs(torque), xc, xi_max, time_s, c)
        self._step += len(time_s)
        self._vehicle(record, r)
        _update(np.add, self._energy, r,
                (record.ctrl[r, :, self._volt] * record.act[r, :, self._current]).sum(axis=1) * self.dt)
        sig = record.commands.signals
        if all(name in sig for name in REFERENCE_SIGNALS):
            self._tracking(record, sig, x, r)

    def _first_crossing(self, name: str, xi: np.ndarray, xi_rows: np.ndarray, xi_max: float, time_s: np.ndarray,
                        r: np.ndarray | slice) -> tuple[np.ndarray, np.ndarray] | None:
        """The first step at which s·x reaches the level of crossing ``name``, of the simulations ``r`` whose time
        of it is still NaN, written there (xi: s·x of the rows ``r``, xi_rows each row's max and xi_max theirs, NaN
        ignored).

        Returns (their rows in the batch, the steps), or None if none crossed now."""
        store, level = self._crossings[name]
        if not self._open[name] or xi_max < level:
            return None
        local = np.flatnonzero(np.isnan(store[r]) & (xi_rows >= level))
        if not len(local):
            return None
        step = (xi[local] >= level).argmax(axis=1)
        rows = _batch_rows(r, local)
        store[rows] = time_s[step]
        self._open[name] = bool(np.isnan(store).any())
        return rows, step

    def _contacts(self, axial: np.ndarray, torque_abs: np.ndarray, xi: np.ndarray, xi_max: float,
                  time_s: np.ndarray, r: np.ndarray | slice) -> None:
        """The peaks, the final torque and the clash episodes of the simulations ``r`` from the target ring's axial
        force and |torque| and s·x, (len(r), nstep) each (xi_max: at least the largest s·x of these rows)."""
        axial_max = axial.max()
        if not axial_max <= 0.0:
            engaging = (xi >= 0.0) & (xi < self.engaged_m)
            _update(np.maximum, self._peak_f, r, np.maximum(np.where(engaging, axial, 0.0).max(axis=1), 0.0))
            _update(np.maximum, self._peak_loaded, r, np.maximum(axial.max(axis=1), 0.0))
        _update(np.maximum, self._peak_t, r, torque_abs.max(axis=1))
        self._final_t[r] = torque_abs.mean(axis=1)
        if not xi_max < self.engaged_m:
            _update(np.maximum, self._clunk, r, np.where(xi >= self.engaged_m, torque_abs, 0.0).max(axis=1))
        if axial_max <= self.threshold:
            return
        clash = (axial > self.threshold) & (xi < self.flanks_overlap_m)
        steps = self._step + np.arange(len(time_s))
        last = np.maximum.accumulate(np.where(clash, steps, -(10**12)), axis=1)
        carried = self._last_clash_step[r][:, None]
        previous = np.concatenate([carried, np.maximum(last[:, :-1], carried)], axis=1)
        starts = clash & (steps - previous > self._quiet_steps)
        self._events[r] += starts.sum(axis=1)
        first_step = np.where(starts.any(axis=1), starts.argmax(axis=1), -1)
        new_first = (first_step >= 0) & np.isnan(self._first[r])
        rows = _batch_rows(r, new_first)
        self._first[rows] = time_s[first_step[new_first]]
        self._last_clash_step[r] = np.maximum(self._last_clash_step[r], last[:, -1])

    def _tracking(self, record: TickRecord, sig: dict[str, np.ndarray], x: np.ndarray, r: np.ndarray | slice
                  ) -> None:
        """The tracking error's sums over the steps of the simulations tracking a trajectory."""
        tracking = np.asarray(sig.get("tracking_active", self._ones)) > 0
        w = tracking[r]
        if not w.any():
            return
        if not w.all():
            x = x[w]
            r = np.flatnonzero(w) if isinstance(r, slice) else r[w]
        tau = record.time_s - (record.time_s[0] - self.dt)
        ref = reference_between_ticks(*(np.asarray(sig[name])[r, None] for name in REFERENCE_SIGNALS), tau)
        err = tracking_error_m(self.finger_m, record.qpos[r, :, self._shift_shaft], ref)
        err_true = x - ref
        _update(np.add, self._sq, r, (err**2).sum(axis=1))
        _update(np.add, self._sq_true, r, (err_true**2).sum(axis=1))
        _update(np.maximum, self._max, r, np.abs(err).max(axis=1))
        _update(np.add, self._count, r, err.shape[1])

    def _tips(self, record: TickRecord, xi: np.ndarray, xi_rows: np.ndarray, xi_max: float, r: np.ndarray | slice
              ) -> None:
        """The plant's relative state when the tips met (the truth, whatever the TCU estimated)."""
        crossed = self._first_crossing("tips", xi, xi_rows, xi_max, record.time_s, r)
        if crossed is None:
            return
        rows, step = crossed
        dtheta = record.qpos[rows, step, self._output] - record.qpos[rows, step, self._ring_qpos]
        self._tips_dtheta[rows] = geometry.wrap_relative_angle(dtheta, self.teeth)
        self._tips_domega[rows] = record.qvel[rows, step, self._output_dof] - record.qvel[rows, step, self._ring_dof]
        self._tips_df[rows] = record.ctrl[rows, step, self._road] / self.output_inertia_kg_m2

    def _vehicle(self, record: TickRecord, r: np.ndarray | slice) -> None:
        """The low-passed acceleration's extremes, the jerk's peak and the torque interruption, from the command on."""
        torque, acc = vehicle_motion(self.vehicle, self.loop.index, record.qpos, record.qvel, record.ctrl, r)
        filtered, jerk = self._jerk.step_rows(acc, r)
        shifting = record.time_s >= self.command_s  # (nstep,), the same for every simulation
        if not shifting.any():
            self._below_now[r] = False
            return
        every = shifting.all()
        _update(np.minimum, self._acc_min, r,
                (filtered if every else np.where(shifting, filtered, np.inf)).min(axis=1))
        _update(np.maximum, self._acc_max, r,
                (filtered if every else np.where(shifting, filtered, -np.inf)).max(axis=1))
        jerk_abs = np.abs(jerk)
        _update(np.maximum, self._peak_jerk, r, (jerk_abs if every else np.where(shifting, jerk_abs, 0.0)).max(axis=1))
        if self._open_torque_ref:
            ref = self._torque_ref[r]
            new_ref = np.isnan(ref)
            if new_ref.any():
                rows = _batch_rows(r, new_ref)
                self._torque_ref[rows] = torque[new_ref, shifting.argmax()]
                self._open_torque_ref = bool(np.isnan(self._torque_ref).any())
        below = torque < INTERRUPTION_TORQUE_FRACTION * self._torque_ref[r][:, None]  # False while NaN
        if not every:
            below &= shifting
        every_below = below.all()  # the common case while the torque is interrupted
        if not every_below and not below.any():
            self._below_now[r] = False
            return
        any_below = None if every_below else below.any(axis=1)
        if self._open_below:
            first = np.isnan(self._below_first[r])
            if not every_below:
                first &= any_below
            if first.any():
                rows = _batch_rows(r, first)
                self._below_first[rows] = record.time_s[below[first].argmax(axis=1)] - self.dt
                self._open_below = bool(np.isnan(self._below_first).any())
        if every_below:
            self._below_last[r] = record.time_s[-1]
            self._below_now[r] = True
            return
        last_step = below.shape[1] - 1 - below[:, ::-1].argmax(axis=1)
        self._below_last[r] = np.where(any_below, record.time_s[last_step], self._below_last[r])
        self._below_now[r] = below[:, -1]

    def result(self) -> ContactMetrics:
        cnt = np.maximum(self._count, 1)
        rms = np.where(self._count > 0, np.sqrt(self._sq / cnt) * 1e3, np.nan)
        rms_true = np.where(self._count > 0, np.sqrt(self._sq_true / cnt) * 1e3, np.nan)
        return ContactMetrics(self._peak_f.copy(), self._peak_loaded.copy(), self._peak_t.copy(),
                              self._events.copy(), self._first.copy(), self._energy.copy(), rms, rms_true,
                              self._max * 1e3, self._neutral.copy(), self._engaged.copy(), self._final_t.copy(),
                              np.where(np.isfinite(self._acc_min), self._acc_min, np.nan),
                              np.where(np.isfinite(self._acc_max), self._acc_max, np.nan), self._peak_jerk.copy(),
                              self._interruption(), self._below_first.copy(), self._clunk.copy(),
                              self._tips_t.copy(), self._flanks_t.copy(), self._tips_dtheta.copy(),
                              self._tips_domega.copy(), self._tips_df.copy())

    def _interruption(self) -> np.ndarray:
        """From the first sample below the level to the last one (each sample stands for the step that ended at
        it); 0 if it never fell below, NaN if still below at the end or without driving torque at the command."""
        span = np.where(np.isnan(self._below_first), 0.0, self._below_last - self._below_first)
        return np.where(self._below_now | ~(self._torque_ref > 0), np.nan, span)
