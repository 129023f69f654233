"""The user-facing jobs behind ``nsamt-mj shift`` and ``nsamt-mj track`` and their experiment scripts: run, print a
table, write JSON, figures and the Rerun recordings into an output folder."""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from nsamt_mj import figures, rerun_log
from nsamt_mj.controllers.sequencer import ShiftDirection, ShiftPhase, Strategy, parse_enum
from nsamt_mj.controllers.tracking import TrackingLaw
from nsamt_mj.params import Params, dumps
from nsamt_mj.shift import ShiftRun, run_shift
from nsamt_mj.sim import ClosedLoop
from nsamt_mj.tables import table
from nsamt_mj.track import TrackingResult, run_tracking


def _fmt(x: float | None, scale: float = 1.0, digits: int = 1) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    return f"{x * scale:.{digits}f}"


def _recorder(args: argparse.Namespace | None, name: str, suffix: str, last: bool):
    """(observer factory, finish) for one Rerun recording, or (None, no-op) when Rerun is off."""
    rec = rerun_log.start_recording(args, "nsamt_mj", name, file_suffix=suffix) if args is not None else None
    if rec is None:
        return None, lambda: None
    holder: list[rerun_log.RerunObserver] = []

    def make(loop: ClosedLoop) -> list[rerun_log.RerunObserver]:
        obs = rerun_log.RerunObserver(loop, 0, recording=rec, phase_names=ShiftPhase)
        holder.append(obs)
        return [obs]

    def finish() -> None:
        for obs in holder:
            obs.close()
        rerun_log.stop_recording(rec, args, last=last)

    return make, finish


def shift_job(params: Params, *, strategies: Sequence[Strategy | str], direction: ShiftDirection | str,
              initial_angle_rad: float, out_dir: Path, law: TrackingLaw | str = TrackingLaw.BACKSTEPPING,
              rerun_args: argparse.Namespace | None = None, figures_on: bool = True) -> dict:
    """One shift per strategy from the same initial state; returns the JSON-able result (also written)."""
    direction = parse_enum(ShiftDirection, "shift", direction)
    strategies = [parse_enum(Strategy, "strategy", s) for s in strategies]
    out_dir.mkdir(parents=True, exist_ok=True)
    runs: dict[str, ShiftRun] = {}
    for k, strat in enumerate(strategies):
        make, finish = _recorder(rerun_args, f"{direction.value}shift {strat.value}", f"_{strat.value}",
                                 last=k == len(strategies) - 1)
        runs[strat.value] = run_shift(params, strat, [initial_angle_rad], direction=direction, law=law,
                                      observers=make)
        finish()
    result = {name: run.metrics.summary(0) for name, run in runs.items()}
    for name, run in runs.items():
        result[name]["events"] = [f"{1e3 * e.time_s:.1f} ms: {e.message}" for e in run.events]
        result[name]["phase_start_ms"] = {p.name.lower(): _fmt(float(run.phase_start_s[0, p]), 1e3, 1)
                                          for p in ShiftPhase if np.isfinite(run.phase_start_s[0, p])}
    if figures_on:
        paths = figures.shift_panels(runs, out_dir, params=params, prefix=f"fig11_{direction.value}")
        result["figures"] = [str(p) for p in paths]
    result["recordings"] = [str(p) for p in getattr(rerun_args, "rerun_saved", [])] if rerun_args else []
    (out_dir / f"shift_{direction.value}_metrics.json").write_text(json.dumps(result, indent=2))
    (out_dir / "params.toml").write_text(dumps(params))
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
        ["clash events", *(str(result[n]["clash_events"]) for n in names)],
        ["engaged", *("yes" if result[n]["engaged"] else "NO" for n in names)],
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


def track_job(params: Params, *, out_dir: Path, rerun_args: argparse.Namespace | None = None,
              figures_on: bool = True) -> dict:
    """The tracking experiment with both laws; returns the JSON-able result (also written)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    results: dict[str, TrackingResult] = {}
    laws = [TrackingLaw.BACKSTEPPING, TrackingLaw.PID]
    for k, law in enumerate(laws):
        make, finish = _recorder(rerun_args, f"tracking {law.value}", f"_{law.value}", last=k == len(laws) - 1)
        results[law.value] = run_tracking(params, law, observers=make)
        finish()
    out: dict = {name: {k: (v if math.isfinite(v) else None) for k, v in r.as_dict().items()}
                 for name, r in results.items()}
    out["eso_disturbance_correlation"] = results["backstepping"].eso_disturbance_correlation
    if figures_on:
        out["figures"] = [str(p) for p in figures.tracking_panels(
            {k: r.trace for k, r in results.items()}, out_dir, finger_length_m=params.shift_actuator.finger_length_m)]
    out["recordings"] = [str(p) for p in getattr(rerun_args, "rerun_saved", [])] if rerun_args else []
    (out_dir / "tracking_metrics.json").write_text(json.dumps(out, indent=2))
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
    text += f"\nESO disturbance estimate vs injected disturbance: correlation {corr:.3f}"
    return text
