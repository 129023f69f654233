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
from nsamt_mj.interfaces import TickRecord
from nsamt_mj.params import Params
from nsamt_mj.sim import REFERENCE_SIGNALS, ClosedLoop, contact_wrench, reference_between_ticks, vehicle_columns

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


class ContactMetricsRecorder:
    """Observer accumulating :class:`ContactMetrics` of ring ``target_ring`` at every physics step.

    The tracking error uses the tick signals of the sleeve reference and its derivatives where the controller
    provides them (the reference between ticks is their cubic) and the signal ``tracking_active`` (1 where a
    trajectory is tracked).
    """

    def __init__(self, loop: ClosedLoop, params: Params, target_ring: int, *, clash_threshold_n: float,
                 engaged_m: float | None = None) -> None:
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

    def on_tick(self, record: TickRecord) -> None:
        idx = self.loop.index
        act = record.active
        axial, torque = contact_wrench(record.sensordata, idx, self.ring)  # (nsim, substeps)
        axial = np.where(act[:, None], axial, 0.0)
        torque = np.where(act[:, None], torque, 0.0)
        x = record.qpos[:, :, idx.qpos["sleeve"]]
        xi = self.sign * x
        engaging = (xi >= 0.0) & (xi < self.engaged_m)
        # The truth, not the shift-shaft sensor: with the teeth butting, the fork winds up and L·θ_s runs ahead.
        for crossed, store in (((xi >= 0.0) & act[:, None], self._neutral),
                               ((xi >= self.engaged_m) & act[:, None], self._engaged)):
            new = crossed.any(axis=1) & np.isnan(store)
            store[new] = record.time_s[crossed[new].argmax(axis=1)]
        self._tips(record, xi, act)
        self._peak_f = np.maximum(self._peak_f, np.maximum(np.where(engaging, axial, 0.0).max(axis=1), 0.0))
        self._peak_loaded = np.maximum(self._peak_loaded, np.maximum(axial.max(axis=1), 0.0))
        self._peak_t = np.maximum(self._peak_t, np.abs(torque).max(axis=1))
        self._final_t = np.where(act, np.abs(torque).mean(axis=1), self._final_t)
        self._clunk = np.maximum(self._clunk, np.where(xi >= self.engaged_m, np.abs(torque), 0.0).max(axis=1))
        self._vehicle(record, act)
        before_flanks = self.sign * x < self.flanks_overlap_m
        clash = (axial > self.threshold) & before_flanks
        nsub = clash.shape[1]
        steps = self._step + np.arange(nsub)
        last = np.maximum.accumulate(np.where(clash, steps, -(10**12)), axis=1)
        carried = self._last_clash_step[:, None]
        previous = np.concatenate([carried, np.maximum(last[:, :-1], carried)], axis=1)
        starts = clash & (steps - previous > self._quiet_steps)
        self._events += starts.sum(axis=1)
        first_step = np.where(starts.any(axis=1), starts.argmax(axis=1), -1)
        new_first = (first_step >= 0) & np.isnan(self._first)
        self._first[new_first] = record.time_s[first_step[new_first]]
        self._last_clash_step = np.maximum(self._last_clash_step, last[:, -1])
        self._step += nsub
        volt = record.ctrl[:, :, idx.ctrl["shift_motor"]]
        cur = record.act[:, :, idx.act["shift_motor"]]
        self._energy += np.where(act, (volt * cur).sum(axis=1) * self.dt, 0.0)
        sig = record.commands.signals
        if all(name in sig for name in REFERENCE_SIGNALS):
            tracking = np.asarray(sig.get("tracking_active", np.ones(self.loop.nsim))) > 0
            w = (tracking & act)[:, None]
            tau = (record.time_s - (record.time_s[0] - self.dt))[None, :]
            ref = reference_between_ticks(*(np.asarray(sig[name])[:, None] for name in REFERENCE_SIGNALS), tau)
            err = tracking_error_m(self.finger_m, record.qpos[:, :, idx.qpos["shift_shaft"]], ref)
            err_true = x - ref
            self._sq += np.where(w, err**2, 0.0).sum(axis=1)
            self._sq_true += np.where(w, err_true**2, 0.0).sum(axis=1)
            self._max = np.maximum(self._max, np.where(w, np.abs(err), 0.0).max(axis=1))
            self._count += np.where(w[:, 0], err.shape[1], 0)

    def _tips(self, record: TickRecord, xi: np.ndarray, act: np.ndarray) -> None:
        """The plant's relative state when the tips met (the truth, whatever the TCU estimated)."""
        idx = self.loop.index
        crossed = (xi >= self.tips_m) & act[:, None]
        new = crossed.any(axis=1) & np.isnan(self._tips_t)
        if new.any():
            rows = np.flatnonzero(new)
            step = crossed[rows].argmax(axis=1)
            qo, qr = idx.qpos["output_shaft"], idx.qpos[f"ring{self.ring}"]
            dtheta = record.qpos[rows, step, qo] - record.qpos[rows, step, qr]
            t = record.time_s[step]
            self._tips_t[rows] = t
            self._tips_dtheta[rows] = geometry.wrap_relative_angle(dtheta, self.teeth)
            out, ring = idx.qvel["output_shaft"], idx.qvel[f"ring{self.ring}"]
            self._tips_domega[rows] = record.qvel[rows, step, out] - record.qvel[rows, step, ring]
            road = record.ctrl[rows, step, idx.ctrl["road_load"]]
            self._tips_df[rows] = road / self.output_inertia_kg_m2
        crossed = (xi >= self.flanks_overlap_m) & act[:, None]
        new = crossed.any(axis=1) & np.isnan(self._flanks_t)
        self._flanks_t[new] = record.time_s[crossed[new].argmax(axis=1)]

    def _vehicle(self, record: TickRecord, act: np.ndarray) -> None:
        cols = vehicle_columns(self.vehicle, self._jerk, self.loop.index, record.qpos, record.qvel, record.ctrl, act)
        shifting = (record.time_s >= self.command_s)[None, :] & act[:, None]
        acc = cols["vehicle_acceleration_filtered_m_per_s2"]
        self._acc_min = np.minimum(self._acc_min, np.where(shifting, acc, np.inf).min(axis=1))
        self._acc_max = np.maximum(self._acc_max, np.where(shifting, acc, -np.inf).max(axis=1))
        self._peak_jerk = np.maximum(self._peak_jerk,
                                     np.where(shifting, np.abs(cols["vehicle_jerk_m_per_s3"]), 0.0).max(axis=1))
        torque = cols["half_shaft_torque_n_m"]
        new_ref = shifting.any(axis=1) & np.isnan(self._torque_ref)
        self._torque_ref[new_ref] = torque[new_ref, shifting[new_ref].argmax(axis=1)]
        below = shifting & (torque < INTERRUPTION_TORQUE_FRACTION * self._torque_ref[:, None])  # False while NaN
        any_below = below.any(axis=1)
        first = any_below & np.isnan(self._below_first)
        self._below_first[first] = record.time_s[below[first].argmax(axis=1)] - self.dt
        last_step = below.shape[1] - 1 - below[:, ::-1].argmax(axis=1)
        self._below_last = np.where(any_below, record.time_s[last_step], self._below_last)
        self._below_now = np.where(act, below[:, -1], self._below_now)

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
