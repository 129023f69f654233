"""Per-step data of one simulation, sent as whole columns (``send_columns``) in blocks of thousands of physics steps.

Two feeds, one code path:

- :class:`RerunObserver` is an :class:`~nsamt_mj.interfaces.Observer` that buffers the raw per-step records of one
  simulation of a batch (chosen by index) and sends them every ``flush_every_ticks`` control ticks and at
  :meth:`RerunObserver.close`;
- :func:`log_trace` sends a finished :class:`~nsamt_mj.sim.Trace` (e.g. the worst simulation of a study, re-run
  with a :class:`~nsamt_mj.sim.TraceRecorder` after the fact).

Both turn the records into columns with :func:`nsamt_mj.sim.trace_columns` (nothing is computed twice) and send
them with :class:`ColumnLogger`: ``rr.log`` per step costs ~1 ms/step, 17 times the physics (DESIGN.md §4).
"""

from __future__ import annotations

import enum
from collections.abc import Mapping

import mujoco
import numpy as np
import rerun as rr

from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import TickRecord
from nsamt_mj.rerun.entities import (
    ARROW_SCALE_M_PER_N,
    BODIES,
    PHASE_ENTITY,
    RINGS,
    SERIES,
    body_entity,
    contact_entity,
    series_entity,
)
from nsamt_mj.rerun.scene import log_static, xyzw
from nsamt_mj.sim import ClosedLoop, Trace, TraceRecorder, trace_columns


def _phase_names(phase_names: Mapping[int, str] | type[enum.IntEnum] | None) -> dict[int, str]:
    if phase_names is None:
        return {}
    if isinstance(phase_names, type) and issubclass(phase_names, enum.IntEnum):
        return {int(p): p.name for p in phase_names}
    return {int(k): str(v) for k, v in phase_names.items()}


class ColumnLogger:
    """Sends blocks of trace columns of one simulation to a recording; remembers what spans blocks (the last
    phase, which series names were logged).

    Args:
      recording: the stream to send to.
      model: the compiled model the columns come from (body ids).
      phase_names: names of the ``phase`` signal's values (an ``IntEnum`` class or a mapping); unknown values are
        shown as numbers.
      arrow_scale_m_per_n: drawn arrow length per newton of contact force [m/N].
    """

    def __init__(self, recording: rr.RecordingStream, model: mujoco.MjModel, *,
                 phase_names: Mapping[int, str] | type[enum.IntEnum] | None = None,
                 arrow_scale_m_per_n: float = ARROW_SCALE_M_PER_N) -> None:
        if not (np.isfinite(arrow_scale_m_per_n) and arrow_scale_m_per_n > 0):
            raise ParameterError(f"arrow_scale_m_per_n = {arrow_scale_m_per_n!r} is invalid; valid range (0, inf)")
        self.recording, self.model = recording, model
        self.phase_names = _phase_names(phase_names)
        self.arrow_scale_m_per_n = float(arrow_scale_m_per_n)
        self._body_ids = {b: model.body(b).id for b in BODIES}
        # Bodies that stay at the origin (the shafts and rings) get rotation-only transforms: every byte per step
        # counts (DESIGN.md §4). Probed by MuJoCo's kinematics at two joint configurations, so a body moved by any
        # joint keeps its translation.
        data = mujoco.MjData(model)
        moved = np.zeros(model.nbody, bool)
        for q in (0.7, -1.3):
            data.qpos[:] = q
            mujoco.mj_kinematics(model, data)
            moved |= np.any(data.xpos != 0.0, axis=1)
        self._translated = {b: bool(moved[i]) for b, i in self._body_ids.items()}
        self._last_phase: int | None = None
        self._named: set[str] = set()

    def send(self, columns: Mapping[str, np.ndarray]) -> int:
        """Send one block of per-step columns (as :func:`~nsamt_mj.sim.trace_columns` makes them, each (n, ...)).

        Returns the number of steps sent.
        """
        n = len(columns["time_s"])
        if n == 0:
            return 0
        rec = self.recording
        nanos = np.rint(np.asarray(columns["time_s"]) * 1e9).astype(np.int64)
        times = [rr.TimeColumn("sim_time", duration=nanos.astype("timedelta64[ns]")),
                 rr.TimeColumn("step", sequence=np.asarray(columns["step"], np.int64))]

        # MuJoCo's own body poses, recorded by the rollout at the state each step starts from, like the contacts.
        positions, quaternions = columns["body_position_m"], columns["body_quaternion_wxyz"]  # (n, nbody, 3 | 4)
        for body, b in self._body_ids.items():
            tf = rr.Transform3D.columns(translation=positions[:, b] if self._translated[body] else None,
                                        quaternion=xyzw(quaternions[:, b]))
            rec.send_columns(body_entity(body), times, tf, strict=True)

        for ring in RINGS:
            found = np.asarray(columns[f"contact_found_ring{ring}"], bool)
            counts = found.sum(axis=1)
            pos = columns[f"contact_pos_ring{ring}_m"][found]
            vec = columns[f"contact_force_ring{ring}_n"][found] * self.arrow_scale_m_per_n
            # Points and arrows in one chunk: every row carries its row id, so one entity costs half of two.
            rec.send_columns(contact_entity(ring), times,
                             [*rr.Points3D.columns(positions=pos).partition(counts),
                              *rr.Arrows3D.columns(origins=pos, vectors=vec).partition(counts)], strict=True)

        derived = dict(columns)
        if "signal/sleeve_reference_m" in columns:
            # As the paper measures it, on the controlled output (the shift-shaft sensor), and the true one beside
            # it, which includes the fork's deflection.
            ref = columns["signal/sleeve_reference_m"]
            if "sleeve_travel_sensor_m" in columns:
                derived["tracking_error_m"] = columns["sleeve_travel_sensor_m"] - ref
            derived["tracking_error_true_m"] = columns["sleeve_position_m"] - ref
        for s in SERIES:
            present = [m for m in s.members if m[0] in derived]
            if not present:
                continue
            path = series_entity(s)
            if path not in self._named:  # the legend depends on which signals the controller provides
                rec.log(path, rr.SeriesLines(names=[m[1] for m in present], colors=[m[2] for m in present]),
                        static=True, strict=True)
                self._named.add(path)
            # (n, k): Scalars.columns partitions by the second dimension, k scalars (series) per step.
            values = np.stack([derived[m[0]] for m in present], axis=1).astype(float, copy=False)
            rec.send_columns(path, times, rr.Scalars.columns(scalars=values), strict=True)

        if "signal/phase" in columns:
            self._send_phases(np.asarray(columns["signal/phase"]).astype(np.int64), nanos, columns["step"])
        return n

    def _send_phases(self, phase: np.ndarray, nanos: np.ndarray, step: np.ndarray) -> None:
        """One TextLog row at each step whose phase differs from the step before (the first step of a recording
        always gets one)."""
        changed = np.empty(len(phase), bool)
        changed[0] = self._last_phase is None or phase[0] != self._last_phase
        changed[1:] = phase[1:] != phase[:-1]
        at = np.flatnonzero(changed)
        self._last_phase = int(phase[-1])
        if len(at) == 0:
            return
        text = [f"{self.phase_names.get(int(v), 'phase')} ({int(v)})" for v in phase[at]]
        self.recording.send_columns(
            PHASE_ENTITY, [rr.TimeColumn("sim_time", duration=nanos[at].astype("timedelta64[ns]")),
                           rr.TimeColumn("step", sequence=np.asarray(step, np.int64)[at])],
            rr.TextLog.columns(text=text, level=["INFO"] * len(at)), strict=True)


# --------------------------------------------------------------------------------------------------- the two feeds


class RerunObserver:
    """Observer sending every physics step of simulation ``sim`` of a :class:`~nsamt_mj.sim.ClosedLoop` to Rerun.

    The static scene is logged on construction; per-step records are buffered and sent every
    ``flush_every_ticks`` ticks (``flush_every_ticks · substeps`` steps per block) and by :meth:`close`, which must
    be called after the run. Steps in which the simulation is not active (done or failed) are not recorded, as in
    :class:`~nsamt_mj.sim.TraceRecorder`.

    Cost, measured on the 2-core development machine saving to a file: ≈5 µs per physics step, about half of it
    :func:`~nsamt_mj.sim.trace_columns` (the contact slots); per-block overhead ≈2 ms, hence blocks of thousands
    of steps.

    Args:
      loop: the closed loop whose ``run`` this observes.
      sim: index of the simulation to record, in ``[0, loop.nsim − 1]``.
      recording: the stream (see :meth:`~nsamt_mj.rerun.sinks.Recordings.start`).
      flush_every_ticks: control ticks per block sent (≥ 1).
      phase_names, arrow_scale_m_per_n: as :class:`ColumnLogger`.
    """

    def __init__(self, loop: ClosedLoop, sim: int = 0, *, recording: rr.RecordingStream,
                 flush_every_ticks: int = 100, phase_names: Mapping[int, str] | type[enum.IntEnum] | None = None,
                 arrow_scale_m_per_n: float = ARROW_SCALE_M_PER_N) -> None:
        if isinstance(sim, bool) or not isinstance(sim, int | np.integer) or not 0 <= sim < loop.nsim:
            raise ParameterError(f"RerunObserver sim = {sim!r} is not a simulation of this batch; valid range "
                                 f"[0, {loop.nsim - 1}]")
        if isinstance(flush_every_ticks, bool) or not isinstance(flush_every_ticks, int) or flush_every_ticks < 1:
            raise ParameterError(f"flush_every_ticks = {flush_every_ticks!r} is invalid; valid range [1, inf)")
        self.loop, self.sim = loop, int(sim)
        self.flush_every_ticks = flush_every_ticks
        self.logger = ColumnLogger(recording, loop.model, phase_names=phase_names,
                                   arrow_scale_m_per_n=arrow_scale_m_per_n)
        log_static(recording, loop.model, arrow_scale_m_per_n=arrow_scale_m_per_n)
        # One TraceRecorder, emptied per block, keeps the raw record format in one place (sim.py), frees sent steps
        # and carries the jerk filter's state across blocks.
        self._buffer = TraceRecorder(loop, self.sim)
        self._ticks = 0
        self.steps_sent = 0

    def on_tick(self, record: TickRecord) -> None:
        self._buffer.on_tick(record)
        self._ticks += 1
        if self._ticks >= self.flush_every_ticks:
            self.flush()

    def flush(self) -> None:
        """Send the buffered steps now."""
        chunks = self._buffer.take_chunks()
        self._ticks = 0
        if chunks:
            cols = trace_columns(chunks, self.loop.index, step0=self.steps_sent,
                                 finger_length_m=self.loop.params.shift_actuator.finger_length_m)
            self.steps_sent += self.logger.send(cols)

    def close(self) -> None:
        """Send what is left; call after the run. Finishing the recording (file footer) is
        :meth:`~nsamt_mj.rerun.sinks.Recordings.finish`'s."""
        self.flush()


def log_trace(trace: Trace, *, model: mujoco.MjModel, recording: rr.RecordingStream,
              phase_names: Mapping[int, str] | type[enum.IntEnum] | None = None,
              arrow_scale_m_per_n: float = ARROW_SCALE_M_PER_N, block_steps: int = 5000,
              static: bool = True) -> int:
    """Send a finished trace: the static scene (unless ``static`` is False) and all its steps in blocks.

    Args:
      trace: per-step columns of one simulation (:meth:`~nsamt_mj.sim.TraceRecorder.trace`).
      model: the model it was simulated with.
      recording: the stream.
      block_steps: steps per ``send_columns`` block (≥ 1).

    Returns the number of steps sent.
    """
    if isinstance(block_steps, bool) or not isinstance(block_steps, int) or block_steps < 1:
        raise ParameterError(f"block_steps = {block_steps!r} is invalid; valid range [1, inf)")
    logger = ColumnLogger(recording, model, phase_names=phase_names, arrow_scale_m_per_n=arrow_scale_m_per_n)
    if static:
        log_static(recording, model, arrow_scale_m_per_n=arrow_scale_m_per_n)
    sent = 0
    for start in range(0, trace.nstep, block_steps):
        sent += logger.send({k: v[start:start + block_steps] for k, v in trace.columns.items()})
    return sent
