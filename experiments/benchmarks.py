"""Benchmarks, measured in one run so the numbers are comparable as ratios.

    python experiments/benchmarks.py [--json] [--only NAME ...]

Rows:
- ``mj_step_*``: µs per ``mj_step`` of the default model with the teeth apart, with the flanks engaged under load,
  and with the tips blocked (sleeve pressed head-on onto ring 2).
- ``control_tick_*``: µs per control tick of ESO + backstepping + trajectory sample, for 1 simulation and per
  simulation for 1024.
- ``shift_vs_replay``: wall time of one default shift through the closed loop vs MuJoCo alone replaying the same
  controls (ratio).
- ``rerun_save_vs_off``: wall time of the default shift with Rerun saving every step to a file vs Rerun off (ratio).
- ``batch_throughput``: physics steps per second of a batch of 64 active shifts (initial angles spread over a
  pitch) through the closed loop on all CPUs vs one thread (ratio); for reference the same for MuJoCo alone,
  open-loop ``mujoco.rollout`` of the shifts' initial states (flanks engaged) for 2000 steps.
- ``study_throughput``: physics steps per second of the default study's first chunk of each strategy as a worker
  of ``nsamt-mj study`` runs it (its samples, chunk size and model, one thread, the contact gate on) through the
  closed loop
  vs ``Batch.rollout`` alone replaying the controls it recorded, tick by tick on the same simulations, from the same
  initial states, with the same model, batch size and threads, recording the same per-step fields and with MuJoCo's
  collision detection off in the same simulation ticks as the loop's contact gate had it (ratio; the closed loop
  includes its set-up; each measured twice, interleaved, the fastest of each kept: ``STUDY_REPEATS``);
  ``*_qpos_only`` rows: the replay recording qpos only; ``*_gated_steps`` the share of
  physics steps the contact gate ran without collision detection; ``*_closed_loop_rollout_share`` the share of the
  closed loop's time in its rollout calls, ``*_closed_loop_rollout_over_replay`` their time over the replay's (the
  same physics: above 1 where the loop's Python leaves MuJoCo's data out of the caches). ``study_throughput_1000``
  (rows ``study1000_*``):
  the same for the first chunks of the 1000-shift study (``nsamt-mj study --samples 500``: 128 shifts per chunk).

"The default shift" is the active 1→2 upshift from the default initial angle, as ``nsamt-mj shift`` runs it
(``run_shift`` with the per-step trace of simulation 0; the model compile, ≈10 ms, is included).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import mujoco
import numpy as np
from mujoco import batch as mjbatch
from mujoco import rollout

from nsamt_mj import geometry
from nsamt_mj.cli import DEFAULT_INITIAL_ANGLE_DEG
from nsamt_mj.controllers.sequencer import ShiftDirection, ShiftPhase, Strategy
from nsamt_mj.controllers.tracking import ShiftActuatorTracker, TrackingLaw
from nsamt_mj.controllers.trajectory import plan_move
from nsamt_mj.model import Index, compile_model
from nsamt_mj.params import Params
from nsamt_mj.rerun import Recordings, RerunObserver
from nsamt_mj.shift import run_shift, shift_initial_state
from nsamt_mj.sim import ClosedLoop
from nsamt_mj.state import make_state
from nsamt_mj.study import StudySpec, plan_study, worker_params

DEFAULT_ANGLE_RAD = math.radians(DEFAULT_INITIAL_ANGLE_DEG)
OPEN_LOOP_STEPS = 2000
"""Steps per simulation of the open-loop reference rollout in ``batch_throughput`` (40 ms, flanks engaged)."""
THOUSAND_SHIFT_SAMPLES = 500
"""Samples per strategy of the 1000-shift study (``nsamt-mj study --samples 500``): its chunks are the default 128."""


def _time_steps(model: mujoco.MjModel, data: mujoco.MjData, n: int, before: Callable[[], None] | None = None
                ) -> float:
    for _ in range(200):  # settle into the regime
        mujoco.mj_step(model, data)
    t = time.perf_counter()
    for _ in range(n):
        mujoco.mj_step(model, data)
    return (time.perf_counter() - t) / n * 1e6


def bench_mj_step(n: int = 5000) -> dict[str, float]:
    """µs per mj_step in the three contact regimes, and the contact counts seen."""
    p = Params()
    model = compile_model(p)
    idx = Index.of(model)
    layout = geometry.axial_layout(p.teeth)
    data = mujoco.MjData(model)
    out: dict[str, float] = {}

    make_state(model, p, sleeve_position_m=0.0, output_speed_rad_per_s=150.0, motor_speed_rad_per_s=300.0
               ).load(model, data)
    out["mj_step_teeth_apart_us"] = _time_steps(model, data, n)
    out["contacts_teeth_apart"] = float(data.ncon)

    # Engaged in gear 1, the drive motor pulling the vehicle: torque through the flanks.
    make_state(model, p, sleeve_position_m=-layout.engaged_m, output_speed_rad_per_s=150.0,
               motor_speed_rad_per_s=150.0 * p.driveline.gear1_ratio, drive_torque_n_m=100.0).load(model, data)
    data.ctrl[idx.ctrl["drive_motor"]] = 100.0
    data.ctrl[idx.ctrl["road_load"]] = -p.driveline.road_load_n_m
    out["mj_step_flanks_engaged_us"] = _time_steps(model, data, n)
    out["contacts_flanks_engaged"] = float(data.ncon)

    # Tips blocked: head-on, pressed by the shift motor.
    make_state(model, p, sleeve_position_m=layout.tips_meet_m, output_speed_rad_per_s=0.0,
               motor_speed_rad_per_s=0.0, relative_angle_ring2_rad=geometry.pitch_rad(p.teeth) / 2
               ).load(model, data)
    data.ctrl[idx.ctrl["shift_motor"]] = 6.0
    out["mj_step_tips_blocked_us"] = _time_steps(model, data, n)
    out["contacts_tips_blocked"] = float(data.ncon)
    return out


def _time_ticks(nsim: int, nticks: int) -> float:
    """µs per ``ShiftActuatorTracker.step`` (ESO update, trajectory sample, backstepping law) for nsim sims."""
    p = Params()
    dt = p.simulation.control_period_s
    tracker = ShiftActuatorTracker(p, nsim, TrackingLaw.BACKSTEPPING)
    tracker.reset(np.zeros(nsim))
    stroke = geometry.axial_layout(p.teeth).engaged_m
    traj = plan_move(np.zeros(nsim), np.full(nsim, stroke), limits=tracker.limits, start_time_s=np.full(nsim, 0.01))
    tracker.follow(traj)
    # Tick times cycle through the move, the measured angles follow the reference; both made before timing.
    move_ticks = max(1, math.ceil(float(np.max(traj.end_time_s)) / dt))
    times = [np.full(nsim, (k % move_ticks) * dt) for k in range(nticks)]
    angles = [traj.sample(t)[:, 0] / p.shift_actuator.finger_length_m + 1e-4 for t in times]
    for k in range(min(50, nticks)):  # warm up
        tracker.step(times[k], angles[k])
    t0 = time.perf_counter()
    for k in range(nticks):
        tracker.step(times[k], angles[k])
    return (time.perf_counter() - t0) / nticks * 1e6


def bench_control_tick() -> dict[str, float]:
    """µs per control tick for 1 simulation, and per simulation for a batch of 1024."""
    t1 = _time_ticks(1, 5000)
    t1024 = _time_ticks(1024, 1000)
    return {"control_tick_1sim_us": t1, "control_tick_1024sim_us": t1024,
            "control_tick_1024sim_per_sim_us": t1024 / 1024}


def _default_shift(**kw):
    return run_shift(Params(), Strategy.ACTIVE, [DEFAULT_ANGLE_RAD], trace_sim=0, **kw)


def bench_shift_vs_replay() -> dict[str, float]:
    """One default shift through the closed loop vs ``mujoco.rollout.rollout`` replaying its per-step controls from
    the same initial state (1 thread, no Python between steps); the replay's sleeve position must equal the
    closed loop's at every step (the deviation row, 0 when bit-identical)."""
    _default_shift()  # warm up (imports, ruckig, caches)
    t0 = time.perf_counter()
    run = _default_shift()
    closed = time.perf_counter() - t0
    tr = run.trace
    p = Params()
    model = compile_model(p)
    idx = Index.of(model)
    nstep = tr.nstep
    ctrl = np.zeros((1, nstep, model.nu))
    for act, col in (("shift_motor", "shift_voltage_v"), ("drive_motor", "drive_torque_demand_n_m"),
                     ("road_load", "road_load_n_m"), ("sleeve_disturbance", "sleeve_disturbance_n")):
        ctrl[0, :, idx.ctrl[act]] = tr[col]
    data = mujoco.MjData(model)
    shift_initial_state(p, ShiftDirection.UP, np.array([DEFAULT_ANGLE_RAD]), model).load(model, data)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    state0 = np.empty((1, mujoco.mj_stateSize(model, spec)))
    mujoco.mj_getState(model, data, state0[0], spec)
    rollout.rollout(model, data, state0, ctrl[:, :100])  # warm up
    t0 = time.perf_counter()
    state, _ = rollout.rollout(model, data, state0, ctrl)
    replay = time.perf_counter() - t0
    # qpos follows time in the full-physics state: the replay must retrace the closed loop's sleeve exactly.
    sleeve = state[0, :, 1 + idx.qpos["sleeve"]]
    return {"shift_closed_loop_s": closed, "shift_replay_rollout_s": replay,
            "shift_closed_loop_over_replay": closed / replay, "shift_physics_steps": float(nstep),
            "shift_replay_max_sleeve_deviation_m": float(np.max(np.abs(sleeve - tr["sleeve_position_m"])))}


def bench_rerun_save_vs_off(reps: int = 5) -> dict[str, float]:
    """The default shift with a RerunObserver saving to a temporary .rrd vs Rerun off, interleaved, medians."""
    _default_shift()  # warm up
    off, on = [], []
    sizes = []
    steps = 0
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(reps):
            t0 = time.perf_counter()
            steps = _default_shift().trace.nstep
            off.append(time.perf_counter() - t0)

            path = Path(tmp) / f"shift_{k}.rrd"
            t0 = time.perf_counter()
            recordings = Recordings.to_file(path, application_id="nsamt_mj_bench")
            rec = recordings.start("default shift")
            observers: list[RerunObserver] = []

            def make(loop, rec=rec, observers=observers):
                observers.append(RerunObserver(loop, 0, recording=rec, phase_names=ShiftPhase))
                return observers

            _default_shift(observers=make)
            for obs in observers:
                obs.close()
            recordings.finish()
            on.append(time.perf_counter() - t0)
            sizes.append(path.stat().st_size)
    t_off, t_on = statistics.median(off), statistics.median(on)
    return {"rerun_off_s": t_off, "rerun_save_s": t_on, "rerun_save_over_off": t_on / t_off,
            "rerun_save_us_per_step": (t_on - t_off) / steps * 1e6, "rerun_file_mb": statistics.median(sizes) / 1e6}


def bench_batch_throughput(nsim: int = 64) -> dict[str, float]:
    """Physics steps per second of nsim active shifts (angles spread over a pitch) on all CPUs vs one thread."""
    p = Params()
    pitch = geometry.pitch_rad(p.teeth)
    angles = geometry.ALIGNED_RELATIVE_ANGLE_RAD - pitch / 2 + pitch * np.arange(nsim) / nsim
    ncpu = os.cpu_count() or 1
    out: dict[str, float] = {"batch_nsim": float(nsim), "batch_ncpu": float(ncpu)}
    rates = {}
    for label, nthread in (("all_cpus", ncpu), ("1thread", 1)):
        t0 = time.perf_counter()
        run = run_shift(p, Strategy.ACTIVE, angles, trace_sim=None, nthread=nthread)
        wall = time.perf_counter() - t0
        steps = float(np.sum(np.rint(run.run.end_time_s / p.simulation.timestep_s)))
        rates[label] = steps / wall
        out[f"batch_{label}_steps_per_s"] = rates[label]
        out[f"batch_{label}_s"] = wall
    out["batch_physics_steps"] = steps
    out["batch_all_cpus_over_1thread"] = rates["all_cpus"] / rates["1thread"]
    # MuJoCo alone for reference: open-loop rollouts of the same initial states (engaged in gear 1, drive torque
    # on the flanks, controls held at zero), which is the scaling the closed loop could at best reach.
    model = compile_model(p)
    initial = shift_initial_state(p, ShiftDirection.UP, angles, model)
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    data = mujoco.MjData(model)
    states = np.empty((nsim, mujoco.mj_stateSize(model, spec)))
    for i in range(nsim):
        initial.load(model, data, i)
        mujoco.mj_getState(model, data, states[i], spec)
    control = np.zeros((1, 1, model.nu))
    open_rates = {}
    for label, nthread in (("all_cpus", ncpu), ("1thread", 1)):
        datas = [mujoco.MjData(model) for _ in range(nthread)]
        t0 = time.perf_counter()
        rollout.rollout(model, datas, states, control, nstep=OPEN_LOOP_STEPS)
        open_rates[label] = nsim * OPEN_LOOP_STEPS / (time.perf_counter() - t0)
        out[f"batch_open_loop_rollout_{label}_steps_per_s"] = open_rates[label]
    out["batch_open_loop_rollout_all_cpus_over_1thread"] = open_rates["all_cpus"] / open_rates["1thread"]
    return out


class _ControlRecorder:
    """Observer keeping each tick's controls (held over the tick), the simulations that stepped in it and which of
    them stepped without collision detection (the loop's contact gate)."""

    def __init__(self, loop) -> None:
        self.loop = loop
        self.ticks: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []

    def on_tick(self, record) -> None:
        ids = np.flatnonzero(record.active)
        self.ticks.append((ids, record.ctrl[ids, 0].copy(), self.loop.detection_off[ids].copy()))
        self.last_qpos = record.qpos[:, -1].copy()  # of every simulation, at its last tick


STUDY_REPEATS = 2
"""Runs of each study chunk, closed loop and replay interleaved; the fastest of each is reported: the host's speed
changes by several per cent from one minute to the next, and the fastest run is the least disturbed."""


def _closed_chunk(p: Params, strategy: str, direction: str, angles: np.ndarray, speeds: np.ndarray,
                  loads: np.ndarray) -> tuple[float, float, float, _ControlRecorder]:
    """One chunk through the closed loop: (wall s, CPU s, wall s inside its rollout calls, its recorded controls)."""
    recs: list[_ControlRecorder] = []

    def recorder(loop):
        recs.append(_ControlRecorder(loop))
        return recs

    # The loop's own rollout calls timed (one clock read around each, ≈ 400 a chunk): the physics inside the closed
    # loop, against the replay's.
    in_loop = [0.0]
    rollout_of = ClosedLoop._rollout

    def timed_rollout(loop, ids, out):
        t = time.perf_counter()
        try:
            return rollout_of(loop, ids, out)
        finally:
            in_loop[0] += time.perf_counter() - t

    ClosedLoop._rollout = timed_rollout
    try:
        t0, c0 = time.perf_counter(), time.process_time()
        run_shift(p, strategy, angles, direction=direction, trace_sim=None, output_speed_rad_per_s=speeds,
                  road_load_n_m=loads, observers=recorder, nthread=1)
        return time.perf_counter() - t0, time.process_time() - c0, in_loop[0], recs[0]
    finally:
        ClosedLoop._rollout = rollout_of


def _replay(p: Params, direction: str, angles: np.ndarray, speeds: np.ndarray, rec: _ControlRecorder,
            record: tuple[str, ...]) -> tuple[float, float, float]:
    """``Batch.rollout`` replaying a closed loop's recorded controls tick by tick, with the same simulations, gating
    and records: (wall s, CPU s, max |sleeve position at the end − the loop's| [m])."""
    model = compile_model(p)
    substeps = p.simulation.substeps
    batch = mjbatch.Batch(model, len(angles), nthread=1)
    gated = any(off.any() for _, _, off in rec.ticks)  # per-simulation options step a batch on one thread
    flags = batch.expand("opt.disableflags") if gated else None
    detect_on = int(model.opt.disableflags)
    detect_off = detect_on | int(mujoco.mjtDisableBit.mjDSBL_CONTACT)
    initial = shift_initial_state(p, ShiftDirection(direction), angles, model, output_speed_rad_per_s=speeds)
    batch.reset()
    batch.qpos[:], batch.qvel[:], batch.act[:] = initial.qpos, initial.qvel, initial.act
    batch.ctrl[:] = 0.0
    batch.forward()
    # One set of record buffers for the whole batch; a tick of fewer simulations records into their first rows
    # (views), as the closed loop does.
    full: dict[str, np.ndarray] | None = None
    t0, c0 = time.perf_counter(), time.process_time()
    for ids, ctrl, off in rec.ticks:
        batch.ctrl[ids] = ctrl
        if flags is not None:
            flags[ids] = np.where(off, detect_off, detect_on)
        if full is None or len(ids) == len(angles):
            rec_out = batch.rollout(substeps, record=record, ids=ids, out=full)
            full = rec_out if len(ids) == len(angles) else full
        else:
            batch.rollout(substeps, record=record, ids=ids, out={k: v[:len(ids)] for k, v in full.items()})
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    sleeve = Index.of(model).qpos["sleeve"]  # does the replay retrace the loop? (chaotic impacts may let it drift)
    return wall, cpu, float(np.max(np.abs(batch.qpos[:, sleeve] - rec.last_qpos[:, sleeve])))


def bench_study_throughput(samples: int | None = None, prefix: str = "study",
                           repeats: int = STUDY_REPEATS) -> dict[str, float]:
    """Closed-loop study chunks vs open-loop ``Batch.rollout`` replaying their controls: physics steps/s.

    ``samples``: per strategy, as ``nsamt-mj study --samples`` (None: the default study's); the first chunk of each
    strategy is measured (its size the study's chunk size, or all the samples if fewer), ``repeats`` times, closed
    loop and replay interleaved, the fastest of each kept. Row names start with ``prefix``.
    """
    spec = StudySpec() if samples is None else StudySpec(samples=samples)
    base = Params()
    plan = plan_study(base, spec)
    p = worker_params(base, nthread=1)  # as a study's worker process runs a chunk (study.run_chunk)
    out: dict[str, float] = {f"{prefix}_ncpu": float(os.cpu_count() or 1), f"{prefix}_nthread": 1.0,
                             f"{prefix}_repeats": float(repeats)}
    totals = {"closed": [0.0, 0.0], "open": [0.0, 0.0], "open_qpos_only": [0.0, 0.0]}
    for strategy in spec.strategies:
        chunk = next(c for c in plan.chunks if c.strategy == strategy)
        rows = {k: np.asarray(v) for k, v in chunk.rows.items()}
        args = (spec.direction, rows["initial_angle_rad"], rows["output_speed_rad_per_s"])
        closed_runs, replays = [], []
        for _ in range(repeats):
            closed_runs.append(_closed_chunk(p, strategy, *args, rows["road_load_n_m"]))
            rec = closed_runs[0][3]  # every run records the same controls (bit for bit); the replays use the first
            replays.append(_replay(p, *args, rec, rec.loop.recorded))
        closed, closed_cpu, in_loop, _ = min(closed_runs, key=lambda r: r[0])
        replay, replay_cpu, deviation = min(replays, key=lambda r: r[0])
        qpos_only = _replay(p, *args, rec, ("qpos",))[0]  # for reference, once: the replay recording qpos only
        steps = float(sum(len(ids) for ids, _, _ in rec.ticks) * p.simulation.substeps)
        key = f"{prefix}_{strategy}"
        out[f"{key}_chunk_size"] = float(len(rows["initial_angle_rad"]))
        gated_steps = float(sum(int(off.sum()) for _, _, off in rec.ticks)) * p.simulation.substeps
        out[f"{key}_gated_steps"] = gated_steps / steps
        out[f"{key}_physics_steps_per_shift"] = steps / len(rows["initial_angle_rad"])
        out[f"{key}_closed_loop_steps_per_s"] = steps / closed
        out[f"{key}_open_loop_rollout_steps_per_s"] = steps / replay
        out[f"{key}_replay_max_end_sleeve_deviation_m"] = deviation
        out[f"{key}_closed_loop_rollout_share"] = in_loop / closed
        out[f"{key}_closed_loop_rollout_over_replay"] = in_loop / replay
        out[f"{key}_closed_over_open"] = replay / closed
        # CPU time (all threads) is what a busy machine does not distort: the same ratio per CPU-second.
        out[f"{key}_closed_over_open_cpu"] = replay_cpu / closed_cpu
        out[f"{key}_closed_over_open_qpos_only"] = qpos_only / closed
        for name, t in (("closed", closed), ("open", replay), ("open_qpos_only", qpos_only)):
            totals[name][0] += steps
            totals[name][1] += t
    out[f"{prefix}_closed_loop_steps_per_s"] = totals["closed"][0] / totals["closed"][1]
    for label in ("", "_qpos_only"):
        rate = totals[f"open{label}"][0] / totals[f"open{label}"][1]
        out[f"{prefix}_open_loop_rollout{label}_steps_per_s"] = rate
        out[f"{prefix}_closed_over_open{label}"] = out[f"{prefix}_closed_loop_steps_per_s"] / rate
    return out


BENCHES: dict[str, Callable[[], dict[str, float]]] = {
    "mj_step": bench_mj_step, "control_tick": bench_control_tick, "shift_vs_replay": bench_shift_vs_replay,
    "rerun_save_vs_off": bench_rerun_save_vs_off, "batch_throughput": bench_batch_throughput,
    "study_throughput": bench_study_throughput,
    "study_throughput_1000": lambda: bench_study_throughput(THOUSAND_SHIFT_SAMPLES, "study1000")}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", action="store_true", help="print the rows as one JSON object")
    parser.add_argument("--only", nargs="*", default=None, choices=sorted(BENCHES), help="run only these")
    args = parser.parse_args(argv)
    rows: dict[str, float] = {}
    for name, fn in BENCHES.items():
        if args.only and name not in args.only:
            continue
        rows.update(fn())
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        width = max(len(k) for k in rows)
        for k, v in rows.items():
            print(f"{k.ljust(width)}  {v:12.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
