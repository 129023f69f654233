"""Shift quality over the initial relative angle: active alignment vs the conventional strategy.

    python experiments/alignment_sweep_angles.py [--config FILE] [--shift {up,down}] [--angles N] [--nthread K]
        [--out DIR] [--json] [--save PATH | --stdout | --connect [--url URL] | --serve | --spawn | --headless]

N initial relative angles sleeve − target ring (default 200), evenly over one tooth pitch starting half a pitch
before the aligned angle, are shifted with each strategy, one batch of N simulations per strategy. The active
strategy should engage without a clash at every angle; the conventional one pushes the sleeve in at whatever
angle the speed synchronisation leaves, so its clash rate should approach the geometric prediction
1 − engagement probability (uniform angle, straight push).

Prints a summary table (``--json``: the summary as JSON) and writes into ``--out`` (default
``<repo>/out/alignment/``):

- ``sweep_<up|down>.parquet``: one row per strategy × angle with every :class:`nsamt_mj.shift.ShiftMetrics` field
  (failure reasons as strings, empty when none) plus ``strategy``, ``direction`` and ``simulated_clash``;
- ``sweep_<up|down>_summary.json``: the summary;
- ``sweep_<up|down>_peak_force.png``: peak axial force vs the initial angle and vs Δθ when the tips meet, the
  geometric engagement window shaded;
- ``sweep_<up|down>_worst_conventional.rrd``: the conventional shift with the highest peak axial force, re-run
  with a Rerun observer (the summary gives the peak of the sweep and of the re-run as the check).

A clash's peak force is sensitive to round-off: numpy's matrix products in the ESO round a batch of one
differently from a batch of many (≈1e-11 V in the first ticks), and the impact amplifies that to several percent
of the peak. The worst shift is therefore re-run in a batch of two (its angle twice), which rounds as the sweep
did and reproduces it, instead of alone.
"""

from __future__ import annotations

import argparse
import contextlib
import dataclasses
import json
import math
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only: works without a display

import matplotlib.pyplot as plt
import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

from nsamt_mj import geometry
from nsamt_mj import params as params_mod
from nsamt_mj.cli import guard
from nsamt_mj.controllers.sequencer import ShiftDirection, ShiftPhase, Strategy
from nsamt_mj.figures import save
from nsamt_mj.outputs import check_out_dir
from nsamt_mj.params import Params
from nsamt_mj.rerun import Recordings, RerunObserver, add_rerun_args
from nsamt_mj.shift import ShiftRun, run_shift
from nsamt_mj.tables import table

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "alignment"
DEFAULT_ANGLES = 200
STRATEGIES = (Strategy.ACTIVE, Strategy.CONVENTIONAL)
_COLORS = {"active": "tab:green", "conventional": "tab:red"}


def sweep_angles_rad(n: int, params: Params) -> np.ndarray:
    """n angles evenly over one pitch, [aligned − p/2, aligned + p/2) [rad]."""
    p = geometry.pitch_rad(params.teeth)
    return geometry.ALIGNED_RELATIVE_ANGLE_RAD - p / 2 + p * np.arange(n) / n


def metrics_table(runs: dict[str, ShiftRun], direction: ShiftDirection) -> pa.Table:
    """One row per strategy × angle: every ShiftMetrics field, the strategy and whether it clashed."""
    cols: dict[str, list] = {"strategy": [], "direction": [], "sim": []}
    for f in dataclasses.fields(next(iter(runs.values())).metrics):
        cols[f.name] = []
    cols["simulated_clash"] = []
    for name, run in runs.items():
        m = run.metrics
        n = len(m.initial_angle_rad)
        cols["strategy"] += [name] * n
        cols["direction"] += [direction.value] * n
        cols["sim"] += list(range(n))
        for f in dataclasses.fields(m):
            value = getattr(m, f.name)
            cols[f.name] += [str(v) for v in value] if f.name == "failure_reason" else np.asarray(value).tolist()
        cols["simulated_clash"] += (m.clash_events > 0).tolist()
    return pa.table(cols)


def _stats(x: np.ndarray) -> tuple[float | None, float | None, float | None]:
    x = x[np.isfinite(x)]
    if x.size == 0:
        return None, None, None
    return float(np.min(x)), float(np.median(x)), float(np.max(x))


def summarize(runs: dict[str, ShiftRun], params: Params, wall_s: dict[str, float]) -> dict:
    """Per-strategy counts and statistics, and the cross-strategy criteria."""
    out: dict = {"strategies": {}}
    for name, run in runs.items():
        m = run.metrics
        n = len(m.initial_angle_rad)
        clash = m.clash_events > 0
        t_min, t_med, t_max = _stats(m.shift_time_s)
        out["strategies"][name] = {
            "simulations": n, "engaged": int(m.engaged.sum()), "failed": int(m.failed.sum()),
            "clashes": int(clash.sum()), "clash_rate": float(clash.mean()),
            "clash_events_total": int(m.clash_events.sum()),
            "peak_axial_force_median_n": float(np.median(m.peak_axial_force_n)),
            "peak_axial_force_max_n": float(np.max(m.peak_axial_force_n)),
            "shift_time_min_ms": t_min * 1e3 if t_min is not None else None,
            "shift_time_median_ms": t_med * 1e3 if t_med is not None else None,
            "shift_time_max_ms": t_max * 1e3 if t_max is not None else None,
            "shift_not_finished": int(np.sum(~np.isfinite(m.shift_time_s))),
            "predicted_clashes": int(m.predicted_clash.sum()),
            "clash_agrees_with_prediction": int(np.sum(clash == m.predicted_clash)),
            "physics_steps": int(np.rint(np.sum(run.run.end_time_s) / params.simulation.timestep_s)),
            "wall_time_s": wall_s[name],
            "failure_reasons": sorted({r for r in m.failure_reason if r}),
        }
    s = out["strategies"]
    if "active" in s and "conventional" in s:
        conv_median = s["conventional"]["peak_axial_force_median_n"]
        out["active_max_over_conventional_median"] = (s["active"]["peak_axial_force_max_n"] / conv_median
                                                      if conv_median > 0 else None)
    out["geometric_clash_probability"] = 1.0 - geometry.engagement_probability(params.teeth)
    out["engagement_half_window_deg"] = math.degrees(geometry.engagement_half_window_rad(params.teeth))
    out["pitch_deg"] = math.degrees(geometry.pitch_rad(params.teeth))
    return out


def summary_text(summary: dict) -> str:
    s = summary["strategies"]
    names = list(s)

    def f(key: str, digits: int = 1) -> list[str]:
        return [("—" if s[n][key] is None else f"{s[n][key]:.{digits}f}") for n in names]

    rows = [
        ["simulations", *(str(s[n]["simulations"]) for n in names)],
        ["engaged", *(str(s[n]["engaged"]) for n in names)],
        ["failed", *(str(s[n]["failed"]) for n in names)],
        ["shifts with a clash (rate)", *(f"{s[n]['clashes']} ({100 * s[n]['clash_rate']:.1f} %)" for n in names)],
        ["peak axial force, engagement: median [N]", *f("peak_axial_force_median_n")],
        ["peak axial force, engagement: max [N]", *f("peak_axial_force_max_n")],
        ["shift time min [ms]", *f("shift_time_min_ms")],
        ["shift time median [ms]", *f("shift_time_median_ms")],
        ["shift time max [ms]", *f("shift_time_max_ms")],
        ["shifts not finished", *(str(s[n]["shift_not_finished"]) for n in names)],
        ["geometric predicate: predicted clashes", *(str(s[n]["predicted_clashes"]) for n in names)],
        ["simulated clash agrees with the predicate", *(f"{s[n]['clash_agrees_with_prediction']} / "
                                                        f"{s[n]['simulations']}" for n in names)],
        ["physics steps", *(str(s[n]["physics_steps"]) for n in names)],
        ["wall time [s]", *f("wall_time_s")],
    ]
    text = table(rows, ["metric", *names])
    ratio = summary.get("active_max_over_conventional_median")
    if ratio is not None:
        text += f"\nmax active peak / median conventional peak = {100 * ratio:.2f} % (criterion ≤ 5 %)"
    if "conventional" in s:
        text += (f"\nconventional clash rate {100 * s['conventional']['clash_rate']:.1f} % vs geometric prediction "
                 f"1 − engagement probability = {100 * summary['geometric_clash_probability']:.1f} % "
                 f"(window ±{summary['engagement_half_window_deg']:.3f}° of a {summary['pitch_deg']:.1f}° pitch)")
    for n in names:
        for r in s[n]["failure_reasons"]:
            text += f"\n{n}: {r}"
    w = summary.get("worst_conventional")
    if w:
        text += (f"\nworst conventional shift: initial angle {w['initial_angle_deg']:.3f}°, peak axial force "
                 f"{w['peak_axial_force_n']:.1f} N in the sweep, {w['rerun_peak_axial_force_n']:.1f} N re-run "
                 f"(recorded)")
    return text


def figure(runs: dict[str, ShiftRun], params: Params, path: Path, direction: ShiftDirection) -> Path:
    """Peak axial force vs initial angle (a) and vs Δθ when the tips meet (b), the clash-free window shaded."""
    half = math.degrees(geometry.engagement_half_window_rad(params.teeth))
    aligned = math.degrees(geometry.ALIGNED_RELATIVE_ANGLE_RAD)
    fig, axes = plt.subplots(1, 2, figsize=(13, 4.6))
    axes[0].axvspan(aligned - half, aligned + half, color="0.85",
                    label="geometric engagement window, were the sleeve pushed in at this angle")
    axes[1].axvspan(aligned - half, aligned + half, color="0.85", label="geometric engagement window (straight push)")
    for name in sorted(runs, key=lambda n: n == "active"):  # active last: on top of the conventional points
        m = runs[name].metrics
        clash = m.clash_events > 0
        deg = np.degrees(geometry.wrap_relative_angle(m.initial_angle_rad, params.teeth)) + aligned
        axes[0].plot(deg, m.peak_axial_force_n, ".", color=_COLORS[name], label=name)
        if clash.any():
            axes[0].plot(deg[clash], m.peak_axial_force_n[clash], "x", color=_COLORS[name], ms=5,
                         label=f"{name}: clash event")
        tips = np.degrees(m.tips_delta_theta_rad) + aligned
        axes[1].plot(tips, m.peak_axial_force_n, ".", color=_COLORS[name], label=name)
    axes[0].set(title=f"(a) {direction.value}shift: peak axial tooth force vs initial relative angle",
                xlabel="initial Δθ, sleeve − target ring [°] (0 = aligned)", ylabel="peak axial force [N]")
    axes[1].set(title="(b) the same vs Δθ when the tips meet", xlabel="Δθ at the tips [°] (0 = aligned)",
                ylabel="peak axial force [N]")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return save(fig, path)


def record_worst(params: Params, run: ShiftRun, direction: ShiftDirection, recordings: Recordings) -> dict:
    """Re-run the conventional shift with the highest peak axial force alone, recorded to Rerun."""
    m = run.metrics
    i = int(np.argmax(m.peak_axial_force_n))
    angle = float(m.initial_angle_rad[i])
    rec = recordings.start(f"{direction.value}shift conventional, worst of the sweep "
                           f"(initial angle {math.degrees(angle):.3f}°)")
    observers: list[RerunObserver] = []

    def make(loop):
        observers.append(RerunObserver(loop, 0, recording=rec, phase_names=ShiftPhase))
        return observers

    # Two copies, not one: a batch of one rounds differently (module docstring) and would not reproduce the sweep.
    again = run_shift(params, Strategy.CONVENTIONAL, [angle, angle], direction=direction, trace_sim=None,
                      observers=make if rec is not None else None)
    for obs in observers:
        obs.close()
    return {"sim": i, "initial_angle_rad": angle, "initial_angle_deg": math.degrees(angle),
            "peak_axial_force_n": float(m.peak_axial_force_n[i]),
            "rerun_peak_axial_force_n": float(again.metrics.peak_axial_force_n[0]),
            "recordings": [str(p) for p in recordings.finish()]}


def main(argv: list[str] | None = None) -> int:
    with contextlib.ExitStack() as stack:
        return guard(lambda: _main(argv, stack))


def _main(argv: list[str] | None, stack: contextlib.ExitStack) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", type=Path, default=None, help="partial TOML file overriding the defaults")
    parser.add_argument("--shift", choices=("up", "down"), default="up", help="up: 1→2, down: 2→1")
    parser.add_argument("--angles", type=int, default=DEFAULT_ANGLES,
                        help=f"number of initial angles over one pitch (default {DEFAULT_ANGLES})")
    parser.add_argument("--nthread", type=int, default=0, help="batch threads, 0 for all CPUs (default)")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    add_rerun_args(parser, default_save="<--out>/sweep_<up|down>_worst_conventional.rrd")
    args = parser.parse_args(argv)
    if args.angles < 1:
        parser.error(f"--angles {args.angles} must be ≥ 1")
    params = params_mod.load(args.config)
    check_out_dir(args.out)
    recordings = Recordings(args, default_save=args.out / f"sweep_{args.shift}_worst_conventional.rrd")
    stack.callback(recordings.close)
    stack.enter_context(recordings.text_out())
    direction = ShiftDirection(args.shift)
    angles = sweep_angles_rad(args.angles, params)
    args.out.mkdir(parents=True, exist_ok=True)

    runs: dict[str, ShiftRun] = {}
    wall: dict[str, float] = {}
    for strategy in STRATEGIES:
        t0 = time.perf_counter()
        runs[strategy.value] = run_shift(params, strategy, angles, direction=direction, trace_sim=None,
                                         nthread=args.nthread)
        wall[strategy.value] = time.perf_counter() - t0

    stem = f"sweep_{direction.value}"
    pq.write_table(metrics_table(runs, direction), args.out / f"{stem}.parquet")
    summary = summarize(runs, params, wall)
    summary["worst_conventional"] = record_worst(params, runs["conventional"], direction, recordings)
    summary["figure"] = str(figure(runs, params, args.out / f"{stem}_peak_force.png", direction))
    summary["parquet"] = str(args.out / f"{stem}.parquet")
    (args.out / f"{stem}_summary.json").write_text(json.dumps(summary, indent=2))
    if args.json:
        print(json.dumps(summary, indent=2))
    else:
        print(summary_text(summary))
        for path in summary["worst_conventional"]["recordings"]:
            print(f"rerun recording: {path}  (open with: rerun {path})")
        print(f"table: {summary['parquet']}\nfigure: {summary['figure']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
