"""The user-facing jobs behind ``nsamt-mj shift`` and ``nsamt-mj track`` and their experiment scripts: run, print a
table, write JSON, figures and the Rerun recordings into an output folder."""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from nsamt_mj import figures
from nsamt_mj.controllers.sequencer import ShiftDirection, ShiftPhase, Strategy, parse_enum
from nsamt_mj.controllers.tracking import TrackingLaw
from nsamt_mj.driveline import JERK_FILTER_CUTOFF_HZ
from nsamt_mj.outputs import check_out_dir, staging_dir, write_atomic
from nsamt_mj.params import Params, dumps
from nsamt_mj.rerun import Recordings, RerunObserver
from nsamt_mj.shift import ShiftRun, run_shift
from nsamt_mj.sim import ClosedLoop
from nsamt_mj.tables import table
from nsamt_mj.track import TrackingResult, run_tracking


def _fmt(x: float | None, scale: float = 1.0, digits: int = 1) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    return f"{x * scale:.{digits}f}"


def _observers(recordings: Recordings | None, name: str):
    """(observer factory for :func:`~nsamt_mj.shift.run_shift`/:func:`~nsamt_mj.track.run_tracking`, close) of one
    recording named ``name``, or (None, no-op) when nothing is recorded."""
    rec = recordings.start(name) if recordings is not None else None
    if rec is None:
        return None, lambda: None
    holder: list[RerunObserver] = []

    def make(loop: ClosedLoop) -> list[RerunObserver]:
        obs = RerunObserver(loop, 0, recording=rec, phase_names=ShiftPhase)
        holder.append(obs)
        return [obs]

    def close() -> None:
        for obs in holder:
            obs.close()

    return make, close


def _figures(out_dir: Path, draw: Callable[[Path], list[Path]]) -> list[str]:
    """Draw into a staging folder and move the PNGs into ``out_dir`` whole (none half-written on Ctrl-C)."""
    with staging_dir(out_dir) as tmp:
        names = [p.name for p in draw(tmp)]
    return [str(out_dir / n) for n in names]


def _finish(recordings: Recordings | None) -> list[str]:
    return [str(p) for p in recordings.finish()] if recordings is not None else []


def shift_job(params: Params, *, strategies: Sequence[Strategy | str], direction: ShiftDirection | str,
              initial_angle_rad: float, out_dir: Path, law: TrackingLaw | str = TrackingLaw.BACKSTEPPING,
              recordings: Recordings | None = None, figures_on: bool = True) -> dict:
    """One shift per strategy from the same initial state; returns the JSON-able result (also written).

    ``recordings`` gets one recording per strategy (named "upshift active", …) and is finished here.
    """
    direction = parse_enum(ShiftDirection, "shift", direction)
    strategies = [parse_enum(Strategy, "strategy", s) for s in strategies]
    check_out_dir(out_dir)
    runs: dict[str, ShiftRun] = {}
    for strat in strategies:
        make, close = _observers(recordings, f"{direction.value}shift {strat.value}")
        runs[strat.value] = run_shift(params, strat, [initial_angle_rad], direction=direction, law=law,
                                      observers=make)
        close()
    result = {name: run.metrics.summary(0) for name, run in runs.items()}
    for name, run in runs.items():
        result[name]["events"] = [f"{1e3 * e.time_s:.1f} ms: {e.message}" for e in run.events]
        result[name]["phase_start_ms"] = {p.name.lower(): round(1e3 * float(run.phase_start_s[0, p]), 3)
                                          for p in ShiftPhase if np.isfinite(run.phase_start_s[0, p])}
    if figures_on:
        result["figures"] = _figures(out_dir, lambda d: figures.shift_panels(
            runs, d, params=params, prefix=f"fig11_{direction.value}"))
    result["recordings"] = _finish(recordings)
    write_atomic(out_dir / f"shift_{direction.value}_metrics.json", json.dumps(result, indent=2))
    write_atomic(out_dir / "params.toml", dumps(params))
    return result


def shift_table(result: dict) -> str:
    """The metrics table of :func:`shift_job`'s result."""
    names = [k for k in result if k not in ("figures", "recordings")]
    rows = [
        ["shift time (command → torque recovered) [ms]", *(_fmt(result[n]["shift_time_s"], 1e3) for n in names)],
        ["engagement time (neutral → engaged) [ms]", *(_fmt(result[n]["engagement_time_s"], 1e3) for n in names)],
        ["peak axial tooth force, engagement [N]", *(_fmt(result[n]["peak_axial_force_n"]) for n in names)],
        ["peak axial tooth force incl. friction under load [N]",
         *(_fmt(result[n]["peak_loaded_axial_force_n"]) for n in names)],
        ["peak circumferential tooth torque [N·m]",
         *(_fmt(result[n]["peak_circumferential_torque_n_m"], 1, 2) for n in names)],
        ["clunk torque at the teeth, engaged [N·m]", *(_fmt(result[n].get("clunk_torque_n_m"), 1, 1) for n in names)],
        ["torque interruption, half-shaft < ½ its torque at the command [ms]",
         *(_fmt(result[n].get("torque_interruption_s"), 1e3) for n in names)],
        [f"vehicle acceleration min / max, {JERK_FILTER_CUTOFF_HZ:g} Hz low-pass [m/s²]",
         *(f"{_fmt(result[n].get('vehicle_acceleration_min_m_per_s2'), 1, 2)} / "
           f"{_fmt(result[n].get('vehicle_acceleration_max_m_per_s2'), 1, 2)}" for n in names)],
        [f"peak vehicle jerk, {JERK_FILTER_CUTOFF_HZ:g} Hz low-pass [m/s³]",
         *(_fmt(result[n].get("peak_jerk_m_per_s3"), 1, 1) for n in names)],
        ["clash events", *(str(result[n]["clash_events"]) for n in names)],
        ["engaged", *("yes" if result[n]["engaged"] else "NO" for n in names)],
        ["torque recovered through the teeth", *("yes" if result[n].get("torque_recovered") else "NO" for n in names)],
        ["final torque at the target ring's teeth [N·m]",
         *(_fmt(result[n].get("final_teeth_torque_n_m"), 1, 1) for n in names)],
        ["Δω when the tips meet [rad/s]", *(_fmt(result[n]["tips_delta_omega_rad_per_s"], 1, 3) for n in names)],
        ["Δθ when the tips meet [°] (0 = aligned)", *(_fmt(result[n]["tips_delta_theta_deg"], 1, 2) for n in names)],
        ["tracking RMS error, L·θ_s − x_ref [mm]", *(_fmt(result[n]["tracking_rms_mm"], 1, 4) for n in names)],
        ["shift actuator electrical energy [J]", *(_fmt(result[n]["shift_energy_j"], 1, 2) for n in names)],
    ]
    text = table(rows, ["metric", *names])
    for n in names:
        if result[n].get("failure"):
            text += f"\n{n}: {result[n]['failure']}"
        for e in result[n].get("events", []):
            text += f"\n{n}: {e}"
    return text


def track_job(params: Params, *, out_dir: Path, recordings: Recordings | None = None,
              figures_on: bool = True) -> dict:
    """The tracking experiment with both laws; returns the JSON-able result (also written).

    ``recordings`` gets one recording per law (named "tracking backstepping", …) and is finished here.
    """
    check_out_dir(out_dir)
    results: dict[str, TrackingResult] = {}
    for law in (TrackingLaw.BACKSTEPPING, TrackingLaw.PID):
        make, close = _observers(recordings, f"tracking {law.value}")
        results[law.value] = run_tracking(params, law, observers=make)
        close()
    out: dict = {name: {k: (v if math.isfinite(v) else None) for k, v in r.as_dict().items()}
                 for name, r in results.items()}
    out["eso_disturbance_correlation"] = results["backstepping"].eso_disturbance_correlation
    if figures_on:
        out["figures"] = _figures(out_dir, lambda d: figures.tracking_panels(
            {k: r.trace for k, r in results.items()}, d, finger_length_m=params.shift_actuator.finger_length_m))
    out["recordings"] = _finish(recordings)
    write_atomic(out_dir / "tracking_metrics.json", json.dumps(out, indent=2))
    return out


def track_table(result: dict) -> str:
    """The table of :func:`track_job`'s result."""
    names = ["backstepping", "pid"]
    keys = [("rms_error_mm", "RMS tracking error, L·θ_s − x_ref [mm]", 4),
            ("max_error_mm", "max tracking error [mm]", 4),
            ("rms_true_error_mm", "RMS error of the true sleeve position (fork deflection) [mm]", 4),
            ("settling_time_ms", "settling time into ±0.05 mm after the trajectory's end [ms]", 1),
            ("max_abs_voltage_v", "max |u| [V]", 2)]
    rows = [[label, *(_fmt(result[n][k], 1, d) for n in names)] for k, label, d in keys]
    text = table(rows, ["metric", "ESO + backstepping", "PID"])
    corr = result["eso_disturbance_correlation"]
    text += f"\nESO disturbance estimate (≤ 50 Hz) vs injected disturbance: correlation {corr:.3f}"
    return text
