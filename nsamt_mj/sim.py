"""The one closed loop: a batch of simulations on ``mujoco.batch.Batch``, numpy control at every tick.

Every simulation is a batch; a single shift is a batch of one. At each control tick (period T = substeps·dt) the
controller reads the model's sensors (:class:`Measurements`, exact) or, where the loop has sensor models, what they
deliver (:class:`Readings`: quantised, noisy, late, as a TCU receives them), and returns :class:`Commands` (the
shift motor's voltage, the drive motor's torque demand); the loop's :class:`~nsamt_mj.environment.Environment`
writes what else acts on the plant (road load, sleeve interference). Then ``Batch.rollout`` advances all
simulations ``substeps`` physics steps in C with the controls held (zero-order hold, as a real controller's DAC),
recording the state after every physics step. Observers (metrics, the per-step trace of one simulation, Rerun)
receive those per-step records; nothing in the physics or control code knows about them.

A simulation whose MuJoCo warning counters rise or which MuJoCo reports as failed is marked failed with the reason
and frozen; the others run on.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np
from mujoco import batch as mjbatch

from nsamt_mj import geometry, sensors
from nsamt_mj.driveline import JerkFilter, VehicleCoefficients, sleeve_travel_m
from nsamt_mj.environment import Environment
from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import Controller, Measurements, Observer, RunResult, TickRecord
from nsamt_mj.model import JOINTS, Index
from nsamt_mj.params import Params
from nsamt_mj.sensor_models import SensorModels, StepAngles, Truth
from nsamt_mj.sensors import CONTACT_POINTS, NET_CONTACT, SHIFT_MOTOR_FORCE
from nsamt_mj.state import InitialState

STATE_RECORD = ("qpos", "qvel", "act", "ctrl", "sensordata")
"""What the loop records at every physics step for its observers (the metrics' inputs)."""
POSE_RECORD = ("xpos", "xquat")
"""Recorded besides with ``ClosedLoop.record_poses`` (traces, Rerun): MuJoCo's body poses."""


_DIRECT_ROLLOUT = [True]
"""Whether ``ClosedLoop`` may call ``Batch.rollout``'s C call directly (False once this MuJoCo's internals differ)."""


def _warning_names() -> list[str]:
    return [mujoco.mjtWarning(i).name for i in range(mujoco.mjtWarning.mjNWARNING.value)]


CONTACT_GATE_GUARD_M = 0.1e-3
"""Axial distance [m] the sleeve's tooth tips must keep from a ring's tips, at the start of a tick, beyond the reach
of their speed (:data:`CONTACT_GATE_REACH`), for :class:`ContactGate` to switch that ring off."""
CONTACT_GATE_GUARD_RAD = 2e-3
"""Angle [rad] a sleeve tooth must keep from the edge of a ring's clash-free window (its teeth inside the gaps),
beyond the reach of the relative speed, for :class:`ContactGate` to switch that ring off (a drive motor at its torque
limit moves Δθ by < 1 mrad more in a tick than Δω alone)."""
CONTACT_GATE_REACH = 3.0
"""Travel counted over a tick: this many times the travel at the speed and acceleration at its start,
|v|·T + |a|·T²/2 (a sleeve at rest against a compressed fork, or thrown back off a tooth, moves by its
acceleration alone)."""


class ContactGate:
    """MuJoCo's collision detection off, per simulation and tick, while no sleeve tooth can touch a ring tooth.

    The only contacts of the model are sleeve tooth on ring tooth (:mod:`nsamt_mj.model`), and a sleeve tooth can
    touch ring k only if it reaches that ring axially (s·x_slv ≥ h_ca, ring 1 on the negative side) and is outside
    the ring's clash-free window, |wrap(Δθ_k)| > :func:`~nsamt_mj.geometry.engagement_half_window_rad` (the full-
    width tooth sections overlap seen along the axis; the chamfers only narrow them). Where neither ring can be
    touched over the coming tick (the state at its start with :data:`CONTACT_GATE_GUARD_M`,
    :data:`CONTACT_GATE_GUARD_RAD` and :data:`CONTACT_GATE_REACH` times the travel at the speeds and accelerations of
    the previous tick's last step), ``mjDSBL_CONTACT`` is set for
    that simulation: its collision detection would find nothing, so the step is the same bit for bit, without the
    broad- and narrowphase of the tooth pairs (≈ half of a free step). Every recorded step of a gated tick is
    checked afterwards without the guards (:meth:`verify`); a simulation that came nearer is reported, so a gate
    never passes silently over a contact.

    Args:
      model, params, index: the model, the parameters it was built from and its addresses.
    """

    def __init__(self, model: mujoco.MjModel, params: Params, index: Index) -> None:
        self.index, self.teeth = index, params.teeth
        margin = max(float(np.max(model.geom_margin, initial=0.0)), float(np.max(model.pair_margin, initial=0.0)))
        self.tips_m = geometry.axial_layout(params.teeth).tips_meet_m - margin
        self.half_window_rad = geometry.engagement_half_window_rad(params.teeth)

    @staticmethod
    def applies_to(model: mujoco.MjModel) -> bool:
        """Whether every colliding geom of ``model`` is a tooth of the sleeve or a ring (what the gate assumes)."""
        names = {model.body(i).name: i for i in range(model.nbody)}
        if not {"sleeve", "ring1", "ring2"} <= set(names):
            return False
        bodies = {names["sleeve"], names["ring1"], names["ring2"]}
        colliding = {int(g) for g in np.flatnonzero((model.geom_contype != 0) | (model.geom_conaffinity != 0))}
        colliding |= {int(g) for g in (*model.pair_geom1, *model.pair_geom2)}
        return all(int(model.geom_bodyid[g]) in bodies for g in colliding)

    def free(self, qpos: np.ndarray, qvel: np.ndarray | None = None, *, reach_s: float = 0.0,
             qacc: np.ndarray | None = None) -> np.ndarray:
        """Can no sleeve tooth touch a ring tooth? qpos (..., nq), optionally qvel and qacc (..., nv) → (...) bool.

        With ``qvel`` the guards and the travel over ``reach_s`` [s] at those speeds (and accelerations, with
        ``qacc``; NaN: unknown, never free) are kept.
        """
        q = self.index.qpos
        x, theta = qpos[..., q["sleeve"]], qpos[..., q["output_shaft"]]
        axial_m, angle_rad = self.tips_m, self.half_window_rad
        if qvel is not None:
            v = self.index.qvel
            acc = np.zeros_like(qvel) if qacc is None else qacc

            def reach(dof: np.ndarray, dof_acc: np.ndarray) -> np.ndarray:
                return CONTACT_GATE_REACH * (reach_s * np.abs(dof) + 0.5 * reach_s**2 * np.abs(dof_acc))

            axial_m = axial_m - CONTACT_GATE_GUARD_M - reach(qvel[..., v["sleeve"]], acc[..., v["sleeve"]])
            angle_rad = angle_rad - CONTACT_GATE_GUARD_RAD
        free = None
        for ring, side in ((1, -1.0), (2, 1.0)):
            apart = side * x < axial_m
            if apart.all():
                continue  # no simulation reaches the ring axially: where its teeth are does not matter
            lim = angle_rad
            if qvel is not None:
                o, r = v["output_shaft"], v[f"ring{ring}"]
                lim = lim - reach(qvel[..., o] - qvel[..., r], acc[..., o] - acc[..., r])
            inside = np.abs(geometry.wrap_relative_angle(theta - qpos[..., q[f"ring{ring}"]], self.teeth)) < lim
            free = apart | inside if free is None else free & (apart | inside)
        return np.ones(x.shape, bool) if free is None else free

    def verify(self, qpos: np.ndarray, gated: np.ndarray) -> np.ndarray:
        """Gated simulations whose recorded steps qpos (n, substeps, nq) came where a tooth can touch: (n,) bool."""
        # Only the simulations that came axially within reach of a ring (s·x < tips missed at some step, NaN
        # included) need the full check; the others are free whatever their angles.
        if not gated.any():
            return np.zeros(len(gated), bool)
        # max |x| < tips: short of both rings' tips at every step, out of either ring's reach (a NaN maximum is not).
        near = gated & ~(np.abs(qpos[..., self.index.qpos["sleeve"]]).max(axis=1) < self.tips_m)
        if near.any():
            near[near] = ~self.free(qpos[near]).all(axis=1)
        return near


class ClosedLoop:
    """nsim simulations of one model, stepped in control ticks on a thread pool.

    Args:
      model: the compiled NSAMT model.
      params: the parameters it was built from (timestep, control period).
      nsim: number of simulations.
      nthread: batch threads, 0 for all CPUs.
      environment: the plant's environment (:class:`~nsamt_mj.environment.Environment`; default: the base road
        load of ``params.driveline`` with ``params.environment``'s variation and ``params.disturbance``'s sleeve
        interference): the loop writes its road load and sleeve interference into the plant at every tick.
      sensors: sensor models (:class:`~nsamt_mj.sensor_models.SensorModels`) on the plant's side of the loop: the
        controller then receives their :class:`~nsamt_mj.interfaces.Readings` instead of the exact sensors.
      contact_gate: run the ticks in which no tooth can touch without MuJoCo's collision detection
        (:class:`ContactGate`; the same steps bit for bit). Default ``params.simulation.contact_gate``.

    The body poses (``TickRecord.xpos``, ``xquat``) are recorded only with ``record_poses`` (set by every
    :class:`TraceRecorder` of the loop: traces, Rerun); otherwise they are None.
    """

    def __init__(self, model: mujoco.MjModel, params: Params, nsim: int, *, nthread: int = 0,
                 environment: Environment | None = None, sensors: SensorModels | None = None,
                 contact_gate: bool | None = None) -> None:
        if nsim < 1:
            raise ParameterError(f"nsim = {nsim} must be ≥ 1")
        self.model = model
        self.params = params
        self.nsim = nsim
        self.index = Index.of(model)
        self.environment = environment if environment is not None else Environment(params, nsim)
        if self.environment.nsim != nsim or (sensors is not None and sensors.nsim != nsim):
            raise ParameterError(f"the environment and the sensor models must be for nsim = {nsim} simulations")
        self.sensors = sensors
        self.substeps = params.simulation.substeps
        self.batch = mjbatch.Batch(model, nsim, nthread=nthread)
        self._warn_names = _warning_names()
        n, s = nsim, self.substeps
        self._buffers = {"qpos": np.zeros((n, s, model.nq)), "qvel": np.zeros((n, s, model.nv)),
                     "act": np.zeros((n, s, model.na)), "ctrl": np.zeros((n, s, model.nu)),
                     "sensordata": np.zeros((n, s, model.nsensordata)), "xpos": np.zeros((n, s, model.nbody, 3)),
                     "xquat": np.zeros((n, s, model.nbody, 4))}
        # Where a call on n < nsim simulations records: the first n rows of these (each allocated at its field's first
        # such call, then kept; C-contiguous).
        self._scratch: dict[str, np.ndarray] = {}
        # Live view, refreshed by every batch call on a simulation (the forward after each tick's rollout).
        self._sensordata = self.batch.bind("sensordata")
        # Live views of the state and the inputs, bound once (each Batch attribute access is a bind() lookup).
        self._qpos, self._qvel, self._act, self._ctrl = (self.batch.bind(f) for f in ("qpos", "qvel", "act", "ctrl"))
        # MuJoCo's warning counters of every simulation (nsim, nwarning), live.
        self._warnings = self.batch.warning[:, :, 1]
        q, v = self.index.qpos, self.index.qvel
        self._meas_qpos = [q[j] for j in ("shift_shaft", "drive_motor", "output_shaft")]
        self._meas_qvel = [v[j] for j in ("shift_shaft", "drive_motor", "output_shaft")]
        # Each step's end after the tick's start, dt·(1 … substeps) [s].
        self._step_offsets_s = model.opt.timestep * np.arange(1, self.substeps + 1)
        self._observed_columns = [self.index.sensor[name].start
                                  for name in ("output_shaft_pos", "drive_motor_pos", "drive_motor_torque")]
        self._records: list | None = None
        # Every simulation active: the common tick's mask and ids, read-only.
        self._everyone, self._all_ids = np.ones(nsim, bool), np.arange(nsim)
        for a in (self._everyone, self._all_ids):
            a.setflags(write=False)
        # The controllers' sensors are joint positions and speeds (the state), the drive motor's torque (gain·act
        # for a plain filter actuator) and the shift motor's current (force/K of dcmotor, which integrates the
        # current before it computes the force: the force recorded for the tick's last step is the current at the
        # tick's end). Read from the state and the records, they need no forward after each tick.
        a = model.actuator("drive_motor").id
        plain = (model.actuator_gaintype[a] == mujoco.mjtGain.mjGAIN_FIXED
                 and model.actuator_biastype[a] == mujoco.mjtBias.mjBIAS_NONE
                 and not model.actuator_forcelimited[a] and not model.actuator_actearly[a])
        self._drive_gain = float(model.actuator_gainprm[a, 0]) if plain else None
        self._force_column = self.index.sensor[SHIFT_MOTOR_FORCE].start
        self._shift_force = np.zeros(nsim)
        # MuJoCo's collision detection, per simulation: off in gated ticks. A batch with a per-simulation option
        # steps on one thread, so the option is made per-simulation only with the gate on.
        self._detect_on = int(model.opt.disableflags)
        self._detect_off = self._detect_on | int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
        gate = params.simulation.contact_gate if contact_gate is None else contact_gate
        self.contact_gate = ContactGate(model, params, self.index) if gate and ContactGate.applies_to(model) \
            else None
        self._flags = self.batch.expand("opt.disableflags") if self.contact_gate is not None else None
        self.detection_off = np.zeros(nsim, bool)
        """(nsim,) the simulations that stepped without collision detection in the last tick (the gate's)."""
        self.record_poses = False
        """Record the body poses too (:data:`POSE_RECORD`; a :class:`TraceRecorder` of this loop sets it)."""
        self.recorded: tuple[str, ...] = STATE_RECORD
        """The fields recorded at every step in the last run."""
        self.gated_steps = 0
        """Simulation steps of the last run stepped without collision detection (the contact gate's)."""

    def measurements(self, time_s: float) -> Measurements:
        """The sensors of every simulation at its current state: what MuJoCo's sensors show after a forward."""
        k = self.params.shift_actuator.motor_constant
        if self._drive_gain is None:
            return sensors.measurements(time_s, self._sensordata, self.index.sensor, motor_constant=k)
        # One gather per state vector, (3, nsim) rows of fresh memory: each field a copy, not a view of the state.
        angle = np.ascontiguousarray(self._qpos[:, self._meas_qpos].T)
        speed = np.ascontiguousarray(self._qvel[:, self._meas_qvel].T)
        return Measurements(
            time_s=np.full(self.nsim, time_s),
            shift_shaft_angle_rad=angle[0], shift_shaft_speed_rad_per_s=speed[0],
            motor_angle_rad=angle[1], motor_speed_rad_per_s=speed[1],
            output_angle_rad=angle[2], output_speed_rad_per_s=speed[2],
            shift_motor_current_a=self._shift_force / k,
            drive_torque_n_m=self._drive_gain * self._act[:, self.index.act["drive_motor"]])

    def run(self, controller: Controller, initial: InitialState, duration_s: float,
            observers: Sequence[Observer] = ()) -> RunResult:
        """Run all simulations from ``initial`` for ``duration_s`` or until the controller says done."""
        if initial.nsim != self.nsim:
            raise ParameterError(f"initial state has {initial.nsim} simulations, the loop {self.nsim}")
        if not (duration_s > 0 and math.isfinite(duration_s)):
            raise ParameterError(f"duration_s = {duration_s!r} must be positive and finite")
        b, idx = self.batch, self.index
        b.reset()
        b.qpos[:] = initial.qpos
        b.qvel[:] = initial.qvel
        b.act[:] = initial.act
        b.ctrl[:] = 0.0
        if self._flags is not None:
            self._flags[:] = self._detect_on
        self.detection_off[:] = False
        b.forward()
        self._shift_force = self._sensordata[:, self._force_column].copy()
        self.recorded = STATE_RECORD + POSE_RECORD if self.record_poses else STATE_RECORD
        self._out = {k: self._buffers[k] for k in self.recorded}
        self._records = None
        self.gated_steps = 0
        dt = self.model.opt.timestep
        period = dt * self.substeps
        nticks = round(duration_s / period)
        failed = np.zeros(self.nsim, bool)
        reasons = [""] * self.nsim
        end_time = np.full(self.nsim, nticks * period)
        steps = 0
        warn_before = self._warnings.copy()
        # The gate's accelerations: each simulation's last step of the previous tick (none before the first tick).
        gate_acc = np.full((self.nsim, self.model.nv), np.nan) if self.contact_gate is not None else None
        for k in range(nticks):
            t0 = k * period
            meas = self.measurements(t0)
            cmd = controller.step(meas if self.sensors is None else self.sensors.read(self._truth(meas)))
            done = controller.done
            if failed.any() or done.any():
                active = ~(failed | done)
                end_time[~active & (end_time > t0)] = t0
                if not active.any():
                    break
                ids = np.flatnonzero(active)
            else:
                active, ids = self._everyone, self._all_ids
            ctrl = self._ctrl
            ctrl[:, idx.ctrl["shift_motor"]] = cmd.shift_voltage_v
            ctrl[:, idx.ctrl["drive_motor"]] = cmd.drive_torque_demand_n_m
            env = self.environment.controls(t0, meas.output_speed_rad_per_s)
            ctrl[:, idx.ctrl["road_load"]] = env.road_load_n_m
            ctrl[:, idx.ctrl["sleeve_disturbance"]] = env.sleeve_disturbance_n
            everyone = len(ids) == self.nsim
            out = self._out if everyone else self._subset_out(len(ids))
            gate = self.contact_gate
            if gate is not None:  # (without a gate detection_off stays as run() set it: all False)
                if everyone:
                    gated = gate.free(self._qpos, self._qvel, reach_s=period, qacc=gate_acc)
                    self._flags[:] = np.where(gated, self._detect_off, self._detect_on)
                    self.detection_off[:] = gated
                else:
                    gated = gate.free(self._qpos[ids], self._qvel[ids], reach_s=period, qacc=gate_acc[ids])
                    self._flags[ids] = np.where(gated, self._detect_off, self._detect_on)
                    self.detection_off[:] = False
                    self.detection_off[ids] = gated
                self.gated_steps += np.count_nonzero(gated) * self.substeps
            try:
                rec = self._rollout(None if everyone else ids, out)
            except mjbatch.SimulationError as exc:
                # The others ran to completion into ``out``; the failed ones keep their state and stop here.
                for i in exc.ids:
                    failed[i] = True
                    reasons[i] = f"MuJoCo error in the tick starting at t = {t0:.6f} s: {b.error(int(i))}"
                    end_time[i] = t0
                rec = out
            warn_now = self._warnings
            # The full checks only where a counter changed or a state is not finite (never, in a healthy tick).
            if (warn_now != warn_before).any():
                rising = np.any(warn_now > warn_before, axis=1) & active
                for i in np.flatnonzero(rising):
                    names = [self._warn_names[w] for w in np.flatnonzero(warn_now[i] > warn_before[i])]
                    failed[i] = True
                    reasons[i] = f"MuJoCo warning {', '.join(names)} in the tick starting at t = {t0:.6f} s"
                    end_time[i] = t0
                warn_before = warn_now.copy()
            last_qpos, last_qvel = rec["qpos"][:, -1], rec["qvel"][:, -1]
            # A sum of finite numbers is finite unless it overflows (then the full check finds them all finite).
            if not math.isfinite(last_qpos.sum() + last_qvel.sum()):
                finite = np.all(np.isfinite(last_qpos), axis=1) & np.all(np.isfinite(last_qvel), axis=1)
                for j in np.flatnonzero(~finite):
                    i = ids[j]
                    failed[i] = True
                    reasons[i] = reasons[i] or f"state not finite at t = {t0 + period:.6f} s"
            if gate is not None:
                for j in np.flatnonzero(gate.verify(rec["qpos"], gated)):
                    i = ids[j]
                    failed[i] = True
                    reasons[i] = reasons[i] or (f"contact gate: a tooth came within reach with the collision detection "
                                                f"off in the tick starting at t = {t0:.6f} s")
            full = rec if everyone else self._expand(rec, ids)
            self._shift_force[ids] = rec["sensordata"][:, -1, self._force_column]
            if self._drive_gain is None:
                # The sensors at the state after the tick (rollout's derived fields are one step behind it):
                # mj_forward changes no state, and the sensors read depend on no contact (no collision detection).
                fwd = ids[~failed[ids]]
                if self._flags is not None:
                    self._flags[fwd] = self._detect_off
                try:
                    b.forward(fwd)
                except mjbatch.SimulationError as exc:
                    for i in exc.ids:
                        failed[i] = True
                        reasons[i] = reasons[i] or f"MuJoCo error at t = {t0 + period:.6f} s: {b.error(int(i))}"
            times = t0 + self._step_offsets_s
            record = TickRecord(times, full["qpos"], full["qvel"], full["act"], full["ctrl"], full["sensordata"],
                                full.get("xpos"), full.get("xquat"), cmd, active & ~failed)
            steps += self.substeps
            if self.sensors is not None:
                self._observe_sensors(times, full["sensordata"])
            for obs in observers:
                obs.on_tick(record)
            if gate is not None and self.substeps > 1:
                # The next tick's gate: each simulation's acceleration at its last step (after the observers, which
                # have read these records). One physics step a tick has no last-step difference: the accelerations
                # stay NaN (never gated).
                qv = rec["qvel"]
                if everyone:
                    np.divide(np.subtract(qv[:, -1], qv[:, -2], out=gate_acc), dt, out=gate_acc)
                else:
                    gate_acc[ids] = (qv[:, -1] - qv[:, -2]) / dt
        return RunResult(self.nsim, nticks * period, steps, failed, reasons, end_time)

    def _truth(self, meas: Measurements) -> Truth:
        """The exact sensors at the tick, what the sensor models turn into readings."""
        return Truth(float(meas.time_s[0]), meas.output_angle_rad, meas.output_speed_rad_per_s, meas.motor_angle_rad,
                     meas.motor_speed_rad_per_s, meas.shift_shaft_angle_rad, meas.drive_torque_n_m,
                     meas.shift_motor_current_a)

    def _observe_sensors(self, times: np.ndarray, sensordata: np.ndarray) -> None:
        """Feed the sensor models the tick's per-step samples (each computed at the state its step started from)."""
        output, motor, torque = self._observed_columns
        self.sensors.observe(StepAngles(times - self.model.opt.timestep, sensordata[:, :, output],
                                        sensordata[:, :, motor], sensordata[:, :, torque]))

    def _rollout(self, ids: np.ndarray | None, out: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """One tick's ``Batch.rollout`` of the simulations ``ids`` (None: all) into ``out``.

        For the whole batch, after a first call through ``Batch.rollout`` (which checks the buffers), later calls
        go to its C call with the same list of records: the wrapper makes a template of every recorded field from
        an MjData on every call (≈ 15 µs a tick, most of a batch of one's Python per tick). The C call, its inputs
        and its failure report (``SimulationError``) are the wrapper's.
        """
        b = self.batch
        if ids is not None or self._records is None:
            rec = b.rollout(self.substeps, record=self.recorded, ids=ids, out=out)
            if ids is None and _DIRECT_ROLLOUT[0]:
                self._records = [(item, 0, rec[item]) for item in self.recorded]
            return rec
        try:
            status = b._b.rollout(None, self.substeps, None, int(mujoco.mjtState.mjSTATE_CTRL), self._records)
        except (AttributeError, TypeError):
            # A MuJoCo whose batch internals differ: the public call from now on (it raised before stepping).
            _DIRECT_ROLLOUT[0] = False
            self._records = None
            return b.rollout(self.substeps, record=self.recorded, ids=ids, out=out)
        b._check(None, status)
        return out

    def _subset_out(self, n: int) -> dict[str, np.ndarray]:
        """Where a rollout of n < nsim simulations records: the first n rows of the scratch buffers."""
        scratch = self._scratch
        for k in self._out:
            if k not in scratch:
                scratch[k] = np.zeros_like(self._buffers[k])
        return {k: scratch[k][:n] for k in self._out}

    def _expand(self, rec: dict, ids: np.ndarray) -> dict[str, np.ndarray]:
        """Records of a subset of simulations (``ids``, fewer than nsim) placed into the full (nsim, ...) buffers."""
        for name, arr in rec.items():
            self._out[name][ids] = arr
        return self._out


@dataclass
class Trace:
    """Per-physics-step columns of one simulation of a run, each (nstep, ...), SI units in the names."""

    columns: dict[str, np.ndarray]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.columns[name]

    def __contains__(self, name: str) -> bool:
        return name in self.columns

    @property
    def nstep(self) -> int:
        return len(self.columns["time_s"])


def contact_wrench(sensordata: np.ndarray, index: Index, ring: int) -> tuple[np.ndarray, np.ndarray]:
    """(axial force [N], circumferential torque [N·m]) of ring ``ring`` on the sleeve, from the netforce sensor.

    sensordata (..., nsensordata) → two (...) arrays. Axial is positive pushing the sleeve away from the ring
    (compressive); the torque is about the shaft axis, on the sleeve.
    """
    return net_contact_wrench(sensordata[..., index.sensor[f"contact_ring{ring}"]], ring)


def net_contact_wrench(block: np.ndarray, ring: int) -> tuple[np.ndarray, np.ndarray]:
    """:func:`contact_wrench` from the ring's netforce sensor block (..., width) alone."""
    force, torque, pos = (NET_CONTACT.field(block, f) for f in ("force", "torque", "pos"))
    axial = force[..., 2] if ring == 1 else -force[..., 2]
    torque_axis = pos[..., 0] * force[..., 1] - pos[..., 1] * force[..., 0] + torque[..., 2]
    return axial, torque_axis


def contact_points(sensordata: np.ndarray, index: Index, ring: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The largest individual contacts of ``ring`` on the sleeve: (found (..., K) bool, pos (..., K, 3) [m],
    force on the sleeve (..., K, 3) [N], world frame)."""
    name = f"contacts_ring{ring}"
    if name not in index.sensor:
        raise ParameterError(f"the model has no sensor {name!r}: it was built with "
                             f"simulation.contact_point_sensors = false (a study's batches)")
    s = CONTACT_POINTS.slots(sensordata[..., index.sensor[name]])
    found = CONTACT_POINTS.field(s, "found")[..., 0] > 0
    f, pos, normal, tangent = (CONTACT_POINTS.field(s, n) for n in ("force", "pos", "normal", "tangent"))
    bitangent = np.cross(normal, tangent)
    force = f[..., 0:1] * normal + f[..., 1:2] * tangent + f[..., 2:3] * bitangent
    return found, pos, force


class TraceRecorder:
    """Observer keeping every physics step of one simulation (chosen by index) as a :class:`Trace`, body poses
    included (it makes its loop record them)."""

    def __init__(self, loop: ClosedLoop, sim: int = 0) -> None:
        if not 0 <= sim < loop.nsim:
            raise ParameterError(f"sim = {sim} is not a simulation of this batch; valid range [0, {loop.nsim - 1}]")
        self.loop, self.sim = loop, sim
        loop.record_poses = True
        self._chunks: list[dict[str, np.ndarray]] = []
        self.vehicle = VehicleCoefficients(loop.model, loop.params)
        # The jerk filter has memory: it lives here, not in trace_columns, so a trace sent in blocks is the same.
        self._jerk = JerkFilter(1, loop.model.opt.timestep)

    def on_tick(self, record: TickRecord) -> None:
        if not record.active[self.sim]:
            return
        s = self.sim
        n = len(record.time_s)
        tick_start = record.time_s[0] - (record.time_s[1] - record.time_s[0] if n > 1 else 0.0)
        chunk = {"time_s": record.time_s.copy(), "tick_start_s": np.full(n, tick_start),
                 "qpos": record.qpos[s].copy(), "qvel": record.qvel[s].copy(),
                 "act": record.act[s].copy(), "ctrl": record.ctrl[s].copy(),
                 "sensordata": record.sensordata[s].copy(), "xpos": record.xpos[s].copy(),
                 "xquat": record.xquat[s].copy()}
        vehicle = vehicle_columns(self.vehicle, self._jerk, self.loop.index, record.qpos[s:s + 1],
                                  record.qvel[s:s + 1], record.ctrl[s:s + 1])
        chunk.update({k: v[0] for k, v in vehicle.items()})
        for name, values in record.commands.signals.items():
            chunk[f"signal/{name}"] = np.repeat(np.asarray(values)[s:s + 1], n, axis=0)
        self._chunks.append(chunk)

    def raw_chunks(self, start: int = 0) -> list[dict[str, np.ndarray]]:
        """The per-tick raw records kept so far, from chunk ``start`` on (for streaming observers)."""
        return self._chunks[start:]

    def take_chunks(self) -> list[dict[str, np.ndarray]]:
        """The per-tick raw records kept so far, forgotten here (a streaming observer's block; the jerk filter's
        state carries on)."""
        chunks, self._chunks = self._chunks, []
        return chunks

    def trace(self) -> Trace:
        """All recorded steps as named columns."""
        return Trace(trace_columns(self._chunks, self.loop.index, step0=0,
                                   finger_length_m=self.loop.params.shift_actuator.finger_length_m))


def trace_columns(chunks: Sequence[dict[str, np.ndarray]], index: Index, *, step0: int = 0,
                  finger_length_m: float | None = None) -> dict[str, np.ndarray]:
    """Named per-step columns (SI units in the names) from raw per-tick records of one simulation.

    ``step0`` is the number of physics steps before the first chunk (the step counter starts at 1). With
    ``finger_length_m`` the column ``sleeve_travel_sensor_m`` = L·θ_s is added: the sleeve position as the
    shift-shaft angle sensor sees it.
    """
    if not chunks:
        return {"time_s": np.zeros(0), "step": np.zeros(0, int)}
    raw = {k: np.concatenate([c[k] for c in chunks]) for k in chunks[0]}
    idx = index
    cols: dict[str, np.ndarray] = {"time_s": raw["time_s"], "step": step0 + np.arange(1, len(raw["time_s"]) + 1)}
    for j in JOINTS:
        unit = "m" if j == "sleeve" else "rad"
        cols[f"{j}_position_{unit}"] = raw["qpos"][:, idx.qpos[j]]
        cols[f"{j}_velocity_{unit}_per_s"] = raw["qvel"][:, idx.qvel[j]]
    cols["shift_voltage_v"] = raw["ctrl"][:, idx.ctrl["shift_motor"]]
    cols["shift_current_a"] = raw["act"][:, idx.act["shift_motor"]]
    cols["drive_torque_demand_n_m"] = raw["ctrl"][:, idx.ctrl["drive_motor"]]
    cols["drive_torque_n_m"] = raw["act"][:, idx.act["drive_motor"]]
    cols["road_load_n_m"] = raw["ctrl"][:, idx.ctrl["road_load"]]
    cols["sleeve_disturbance_n"] = raw["ctrl"][:, idx.ctrl["sleeve_disturbance"]]
    for ring in (1, 2):
        axial, torque = contact_wrench(raw["sensordata"], idx, ring)
        cols[f"axial_force_ring{ring}_n"] = axial
        cols[f"circumferential_torque_ring{ring}_n_m"] = torque
        found, pos, force = contact_points(raw["sensordata"], idx, ring)
        cols[f"contact_found_ring{ring}"] = found
        cols[f"contact_pos_ring{ring}_m"] = pos
        cols[f"contact_force_ring{ring}_n"] = force
    if finger_length_m is not None:
        cols["sleeve_travel_sensor_m"] = sleeve_travel_m(finger_length_m, cols["shift_shaft_position_rad"])
    if "xpos" in raw:
        # MuJoCo's body poses, at the state each step started from (as the contact sensors): (nstep, nbody, ...).
        cols["body_position_m"] = raw["xpos"]
        cols["body_quaternion_wxyz"] = raw["xquat"]
    for name in VEHICLE_COLUMNS:
        if name in raw:
            cols[name] = raw[name]
    if "fork_deflection" in idx.sensor:
        cols["fork_deflection_m"] = raw["sensordata"][:, idx.sensor["fork_deflection"]][:, 0]
    for k, v in raw.items():
        if k.startswith("signal/"):
            cols[k] = v
    if all(f"signal/{name}" in cols for name in REFERENCE_SIGNALS):
        # The controller samples its trajectory at the tick; between ticks it is exactly the cubic of the tick's
        # state and jerk (piecewise-constant jerk), so the per-step reference has no zero-order-hold sawtooth.
        cols["signal/sleeve_reference_m"] = reference_between_ticks(
            *(cols[f"signal/{name}"] for name in REFERENCE_SIGNALS), raw["time_s"] - raw["tick_start_s"])
    return cols


VEHICLE_COLUMNS = ("vehicle_speed_m_per_s", "half_shaft_torque_n_m", "vehicle_acceleration_m_per_s2",
                   "vehicle_acceleration_filtered_m_per_s2", "vehicle_jerk_m_per_s3")
"""The vehicle's per-step columns (:func:`vehicle_columns`)."""


def vehicle_columns(vehicle: VehicleCoefficients, jerk: JerkFilter, index: Index, qpos: np.ndarray,
                    qvel: np.ndarray, ctrl: np.ndarray, active: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """The vehicle's longitudinal motion at every recorded state, (nsim, nstep) each (:data:`VEHICLE_COLUMNS`).

    qpos, qvel, ctrl (nsim, nstep, ·) as the rollout records them; ``jerk`` is advanced by the block (its rows
    not ``active`` (nsim,) keep their state, and their filtered acceleration and jerk columns are NaN). The
    acceleration is computed from the state (:class:`~nsamt_mj.driveline.VehicleCoefficients`), not differenced;
    the filtered acceleration and the jerk are :class:`~nsamt_mj.driveline.JerkFilter`'s.
    """
    torque, acc = vehicle_motion(vehicle, index, qpos, qvel, ctrl)
    filtered, jerk_m_per_s3 = jerk.step(acc, active)
    return {"vehicle_speed_m_per_s": qvel[..., index.qvel["vehicle"]] * vehicle.metres_per_rad,
            "half_shaft_torque_n_m": torque, "vehicle_acceleration_m_per_s2": acc,
            "vehicle_acceleration_filtered_m_per_s2": filtered, "vehicle_jerk_m_per_s3": jerk_m_per_s3}


def vehicle_motion(vehicle: VehicleCoefficients, index: Index, qpos: np.ndarray, qvel: np.ndarray,
                   ctrl: np.ndarray, rows: np.ndarray | slice = slice(None)) -> tuple[np.ndarray, np.ndarray]:
    """(half-shaft torque [N·m], vehicle acceleration [m/s²]) at every recorded state of the simulations ``rows``,
    (len(rows), nstep) each, from qpos, qvel, ctrl (nsim, nstep, ·) (:func:`vehicle_columns`)."""
    out, veh = index.qpos["output_shaft"], index.qpos["vehicle"]
    twist = qpos[rows, :, out] - qpos[rows, :, veh]
    rate = qvel[rows, :, index.qvel["output_shaft"]] - qvel[rows, :, index.qvel["vehicle"]]
    torque = vehicle.half_shaft_torque_n_m(twist, rate)
    return torque, vehicle.acceleration_m_per_s2(torque, ctrl[rows, :, index.ctrl["road_load"]])


REFERENCE_SIGNALS = ("sleeve_reference_m", "sleeve_reference_velocity_m_per_s",
                     "sleeve_reference_acceleration_m_per_s2", "sleeve_reference_jerk_m_per_s3")
"""Tick signals of a sleeve reference with its derivatives, from which the per-step reference is rebuilt."""


def reference_between_ticks(x: np.ndarray, v: np.ndarray, a: np.ndarray, j: np.ndarray, tau: np.ndarray
                            ) -> np.ndarray:
    """x + v·τ + a·τ²/2 + j·τ³/6: a tick's reference state carried τ [s] into the tick (broadcasting)."""
    return x + tau * (v + tau * (a / 2 + tau * j / 6))
