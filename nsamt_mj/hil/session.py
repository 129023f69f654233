"""One real-time run of a job: the offline run, the real-time factor the plant can hold, the two processes (or one
side of them), and the comparison written to JSON and a PNG."""

from __future__ import annotations

import json
import multiprocessing as mp
import os
import queue
import sys
import time
import traceback
from pathlib import Path

import numpy as np

from nsamt_mj import geometry
from nsamt_mj.driveline import ShiftDirection
from nsamt_mj.errors import NsamtError
from nsamt_mj.hil.clock import quantiles, real_time_process
from nsamt_mj.hil.compare import compare, overlay_figure
from nsamt_mj.hil.controller import ControllerOutcome, run_controller
from nsamt_mj.hil.job import (
    HilJob,
    OfflineRun,
    TickTimer,
    make_plant,
    run_offline,
    shift_summary,
    trace_columns,
    tracking_metrics,
    trajectory_end_s,
)
from nsamt_mj.hil.plant import PlantOutcome, run_plant
from nsamt_mj.hil.protocol import HilError, job_fingerprint
from nsamt_mj.hil.settings import ROLES, LinkSettings
from nsamt_mj.interfaces import Commands, Measurements
from nsamt_mj.params import Params

REAL_TIME_FACTORS = (1.0, 0.5, 0.25, 0.2, 0.1, 0.05, 0.02, 0.01)
"""The paces offered, fastest first; the plant takes the fastest it can hold."""
TICK_BUDGET = 0.8
"""Share of a wall-clock period the plant's work may take at the quantile below (the rest: wake-up latency)."""
TICK_COST_QUANTILE = 99.0
"""Quantile of the plant's per-tick work [%] that must fit the budget: the 99 % of ticks that must meet their
deadline."""


class _Replay:
    """Replays an offline trace's controls tick by tick (for timing the plant alone)."""

    def __init__(self, trace: dict[str, np.ndarray], substeps: int) -> None:
        self.cols = {k: trace[k][::substeps] for k in ("shift_voltage_v", "drive_torque_demand_n_m")}
        self.n = len(self.cols["shift_voltage_v"])
        self.k = 0
        self.done = np.zeros(1, bool)

    def step(self, meas: Measurements) -> Commands:
        k = min(self.k, self.n - 1)
        self.k += 1
        self.done[:] = self.k > self.n
        c = {name: np.array([v[k]]) for name, v in self.cols.items()}
        return Commands(**c)


def plant_tick_cost_s(job: HilJob, params: Params, offline: OfflineRun) -> np.ndarray:
    """Wall time of each tick of the plant alone (physics + observers), replaying the offline run's controls [s]."""
    plant = make_plant(job, params)
    timer = TickTimer()
    plant.loop.run(_Replay(offline.trace.columns, plant.loop.substeps), plant.initial, plant.duration_s,
                   [plant.log, *plant.observers, timer])
    return timer.costs_s()[1:]


def choose_real_time_factor(cost_s: np.ndarray, period_s: float) -> float:
    """The fastest of :data:`REAL_TIME_FACTORS` at which the plant's work fits :data:`TICK_BUDGET` of a period
    in :data:`TICK_COST_QUANTILE` % of the ticks."""
    need = float(np.percentile(cost_s, TICK_COST_QUANTILE))
    for f in REAL_TIME_FACTORS:
        if need <= TICK_BUDGET * period_s / f:
            return f
    return REAL_TIME_FACTORS[-1]


def tips_meet_time_s(job: HilJob, params: Params, cols: dict[str, np.ndarray]) -> float | None:
    """When the sleeve's tips reach the target ring's (point B) in a shift trace [s], None if never."""
    sign = ShiftDirection(job.direction).sign
    reached = np.flatnonzero(sign * cols["sleeve_position_m"] >= geometry.axial_layout(params.teeth).tips_meet_m)
    return float(cols["time_s"][reached[0]]) if reached.size else None


def _pin(role: str) -> bool:
    if not hasattr(os, "sched_setaffinity"):
        return False
    cpus = sorted(os.sched_getaffinity(0))
    if len(cpus) < 2:
        return False
    os.sched_setaffinity(0, {cpus[0] if role == "plant" else cpus[1]})
    return True


def _side(role: str, job: HilJob, params: Params, settings: LinkSettings, rtf: float | None):
    """Run one side in this process; the plant's result carries its trace columns and contact metrics."""
    fp = job_fingerprint(job.description(params))
    if role == "controller":
        return run_controller(job, params, settings, fingerprint=fp)
    plant = make_plant(job, params)
    out = run_plant(job, params, plant, settings, real_time_factor=rtf, fingerprint=fp)
    return out, plant.log.columns(), plant.contact.result() if plant.contact else None


def _child(role: str, job: HilJob, params: Params, settings: LinkSettings, rtf: float | None, q) -> None:
    """A spawned process's body: one side, its result (or its error) into the queue."""
    try:
        pinned = settings.pin_cpus and _pin(role)
        q.put((role, "ok", (_side(role, job, params, settings, rtf), pinned)))
    except KeyboardInterrupt:
        q.put((role, "interrupted", None))
    except NsamtError as exc:
        q.put((role, "error", str(exc)))
    except Exception as exc:
        traceback.print_exc(file=sys.stderr)
        q.put((role, "error", f"internal error in the {role} process: {exc!r}"))


def _run_both(job: HilJob, params: Params, settings: LinkSettings, rtf: float, *, target=None,
              grace_s: float | None = None) -> dict:
    """Both sides in spawned processes; their results by role. HilError if either failed.

    Once one side has reported, the other has ``grace_s`` (default: the peer and lost timeouts plus 5 s, within
    which a healthy side notices that its peer is gone and reports) to report too; a side that does not is stopped
    and reported, so a hung process never hangs the run. ``target``: the processes' body (tests only).
    """
    ctx = mp.get_context("spawn")
    q = ctx.Queue()
    body = _child if target is None else target
    procs = {r: ctx.Process(target=body, args=(r, job, params, settings, rtf, q), name=f"nsamt-mj-hil-{r}")
             for r in ("plant", "controller")}
    grace = settings.peer_timeout_s + settings.lost_timeout_s + 5.0 if grace_s is None else grace_s
    for p in procs.values():
        p.start()
    results: dict[str, tuple] = {}
    interrupted = False
    first_at: float | None = None
    hung: set[str] = set()
    try:
        while len(results) < len(procs):
            try:
                role, status, payload = q.get(timeout=0.5)
                results[role] = (status, payload)
            except queue.Empty:
                for r, p in procs.items():
                    if r not in results and p.exitcode is not None:
                        results[r] = ("error", f"the {r} process ended with exit code {p.exitcode} without a result")
            if results and first_at is None:
                first_at = time.monotonic()
            if first_at is not None and time.monotonic() - first_at > grace:
                for r in procs:
                    if r not in results:
                        hung.add(r)
                        other = next(iter(results))
                        results[r] = ("error", f"the {r} process gave no result within {grace:g} s after the "
                                               f"{other} process reported; it was stopped")
    except KeyboardInterrupt:
        interrupted = True
    finally:
        for r, p in procs.items():
            p.join(timeout=0.5 if r in hung else 5.0)
            if p.is_alive():
                p.terminate()
                p.join()
    if interrupted or any(s == "interrupted" for s, _ in results.values()):
        raise KeyboardInterrupt
    errors = [f"{r}: {payload}" for r, (s, payload) in results.items() if s == "error"]
    if errors:
        raise HilError("; ".join(errors))
    return {r: payload for r, (_, payload) in results.items()}


def warnings(result: dict) -> list[str]:
    """What makes a run's comparison meaningless or weak, in words."""
    out = []
    t = result["plant"]["timing"]
    if t["ticks"] and t["deadline_misses"] > 0.01 * t["ticks"]:
        out.append(f"the plant missed {t['deadline_misses']} of {t['ticks']} deadlines at "
                   f"{result['real_time_factor']:g}× real time: it could not hold this pace (the controller ran "
                   f"on without it); a lower --rtf, or the measured pace (no --rtf), compares timing instead")
    c = result.get("controller", {}).get("timing")
    if c and c["ticks"] and c["deadline_misses"] > 0.01 * c["ticks"]:
        out.append(f"the controller missed {c['deadline_misses']} of {c['ticks']} deadlines")
    return out


def load_summary(plant_cpu: dict, controller_cpu: dict | None) -> dict:
    """How busy the machine was during the ticks [% of all CPUs]: in all, by this run, by other work."""
    ncpu = plant_cpu.get("cpus") or 1
    ours = plant_cpu["cpu_percent_of_one_core"] or 0.0
    if controller_cpu is not None:
        ours += controller_cpu["cpu_percent_of_one_core"] or 0.0
    busy = plant_cpu["machine_busy_percent"]
    ours_share = ours / ncpu
    return {"cpus": ncpu, "machine_busy_percent": busy, "this_run_percent": ours_share,
            "other_work_percent": None if busy is None else max(0.0, busy - ours_share),
            "steal_percent": plant_cpu.get("machine_steal_percent")}


def _outcome_dict(o: PlantOutcome | ControllerOutcome) -> dict:
    if isinstance(o, PlantOutcome):
        return {"timing": o.timing, "counters": o.counters, "round_trip_ms": o.round_trip_ms,
                "command_latency_us": o.command_latency_us, "ticks": o.ticks, "cpu": o.cpu,
                "warm_up_ticks": o.warm_up_ticks, "failed": bool(o.run.failed[0]),
                "failure": o.run.failure_reason[0] or None}
    return {"timing": o.timing, "counters": o.counters, "compute_us": o.compute_us,
            "measurement_latency_us": o.measurement_latency_us, "response_us": o.response_us, "steps": o.steps,
            "cpu": o.cpu}


def run_job(job: HilJob, params: Params, settings: LinkSettings, *, role: str = "both", out_dir: Path,
            figures_on: bool = True) -> dict:
    """One job in real time on ``role``'s side(s); returns the JSON-able result (also written into ``out_dir``)."""
    if role not in ROLES:
        raise HilError(f"role = {role!r} is invalid; valid: {', '.join(map(repr, ROLES))}")
    out_dir.mkdir(parents=True, exist_ok=True)
    result: dict = {"job": job.name, "role": role, "cpus": os.cpu_count(),
                    "load_average_before": list(os.getloadavg())}
    if role == "controller":
        pinned = settings.pin_cpus and _pin("controller")
        outcome = _side("controller", job, params, settings, None)
        result["controller"] = _outcome_dict(outcome) | {"pinned_cpu": pinned}
        result["load_average_after"] = list(os.getloadavg())
        (out_dir / f"hil_{job.name}_controller.json").write_text(json.dumps(result, indent=2))
        return result
    offline = run_offline(job, params)
    period = params.simulation.control_period_s
    basis: dict = {"offline_wall_time_s": offline.wall_time_s}
    if settings.real_time_factor is not None:
        rtf = settings.real_time_factor
        basis["chosen"] = "given"
    else:
        # Timed as the plant will run: under the run's scheduling (on a busy machine the normal scheduler's
        # preemptions, not the plant's work, would set the pace).
        with real_time_process(settings.rt_priority) as granted:
            cost = plant_tick_cost_s(job, params, offline)
        rtf = choose_real_time_factor(cost, period)
        basis |= {"chosen": "measured: the fastest pace at which the plant's work per tick (physics and observers, "
                            "replaying the offline run's controls) fits the budget share of a period at the quantile",
                  "scheduling": granted,
                  "plant_tick_work_ms": quantiles(cost * 1e3) | {
                      f"p{TICK_COST_QUANTILE:g}": float(np.percentile(cost, TICK_COST_QUANTILE) * 1e3)},
                  "budget_share_of_period": TICK_BUDGET, "quantile_percent": TICK_COST_QUANTILE}
    result["real_time_factor"] = rtf
    result["real_time_factor_basis"] = basis
    result["load_average_before"] = list(os.getloadavg())
    if role == "both":
        sides = _run_both(job, params, settings, rtf)
        (plant_out, cols, cm), plant_pinned = sides["plant"]
        ctrl_out, ctrl_pinned = sides["controller"]
        result["controller"] = _outcome_dict(ctrl_out) | {"pinned_cpu": ctrl_pinned}
    else:
        plant_pinned = settings.pin_cpus and _pin("plant")
        plant_out, cols, cm = _side("plant", job, params, settings, rtf)
        ctrl_out = None
    result["load_average_after"] = list(os.getloadavg())
    result["plant"] = _outcome_dict(plant_out) | {"pinned_cpu": plant_pinned}
    result["load"] = load_summary(plant_out.cpu, ctrl_out.cpu if ctrl_out is not None else None)
    result["warnings"] = warnings(result)
    off_cols = trace_columns(offline.trace)
    result["comparison"] = {"sleeve_position": compare(off_cols, cols, "sleeve_position_m"),
                            "sleeve_travel_sensor": compare(off_cols, cols, "sleeve_travel_sensor_m")}
    if job.job == "shift":
        # From the tips meeting on the contact decides, and a small difference in the relative angle there changes
        # the engagement: the lag is clearest in the travel before.
        tips = tips_meet_time_s(job, params, off_cols)
        if tips is not None:
            result["comparison"]["sleeve_position_before_tips"] = compare(off_cols, cols, "sleeve_position_m",
                                                                          until_s=tips) | {"until_s": tips}
    if job.job == "track":
        rt_metrics = tracking_metrics(params, cols, trajectory_end_s(params))
    else:
        seq = ctrl_out.sequencer if ctrl_out is not None else None
        rt_metrics = shift_summary(job, params, cm, seq, plant_out.run.duration_s, bool(plant_out.run.failed[0]),
                                   plant_out.run.failure_reason[0])
    result["metrics"] = {"offline": offline.metrics, "real_time": rt_metrics}
    if figures_on:
        lag = result["comparison"]["sleeve_position"]["lag_ms"] * 1e-3
        title = f"{job.name}: sleeve position, real time vs offline"
        result["figure"] = str(overlay_figure(off_cols, cols, lag, out_dir / f"hil_{job.name}.png", title=title,
                                              real_time_factor=rtf))
    (out_dir / f"hil_{job.name}.json").write_text(json.dumps(result, indent=2))
    return result

