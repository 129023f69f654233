"""Robustness of both strategies to what a TCU cannot know: sensor resolution, skew and delay, and actuator error.

Each imperfection is swept over its levels, one at a time on top of ideal sensors (and the realistic combination),
each level one batch per strategy over evenly spaced initial angles (and output speeds). The shifts run through
the sensor models and the state estimator with the environment apart (``nsamt_mj.robustness``). Writes
``out/robustness/robustness_sensing.{json,md,png}``: clash rate and peak axial force (before the flanks overlap)
per level and strategy, and for each imperfection the largest level at which the active strategy has no clash.

    python experiments/robustness_sensing.py --angles 32 --speeds 100
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from nsamt_mj import geometry
from nsamt_mj.params import Params
from nsamt_mj.robustness import run_sensed_shift

IDEAL = {"mode": "realistic", "resolver_bits_per_electrical_rev": 16, "resolver_pole_pairs": 16,
         "resolver_noise_electrical_rad": 0.0, "resolver_latency_s": 0.0, "tone_wheel_tooth_count": 500,
         "tone_wheel_timer_resolution_s": 0.0, "tone_wheel_pitch_error_rad": 0.0, "tone_wheel_latency_s": 0.0,
         "shift_angle_bits_per_rev": 24, "shift_angle_noise_rad": 0.0, "torque_estimate_noise_n_m": 0.0,
         "can_delay_ticks": 0, "local_delay_ticks": 0}
"""Near-ideal sensors through the same models: each sweep changes one thing from here."""

SWEEPS: dict[str, list[tuple[str, dict]]] = {
    "output/motor sample skew [ms]": [
        (f"{s:g}", {"sensors": {**IDEAL, "tone_wheel_latency_s": s * 1e-3}}) for s in (0.0, 2.0, 4.0)],
    "latency on all sensors [ticks]": [
        (f"{k}", {"sensors": {**IDEAL, "can_delay_ticks": k, "local_delay_ticks": k}}) for k in (1, 3, 5)],
    "drive-motor torque lag [× nominal]": [
        (f"{x:g}", {"sensors": IDEAL, "drive_motor": {"true_torque_lag_scale": x}}) for x in (2.0, 3.0, 4.0)],
    "drive-motor torque below demand [%]": [
        (f"{e:g}", {"sensors": IDEAL, "drive_motor": {"true_torque_gain": 1 - e / 100}}) for e in (20.0, 30.0)],
    "drive-motor torque above demand [%]": [
        (f"{e:g}", {"sensors": IDEAL, "drive_motor": {"true_torque_gain": 1 + e / 100}}) for e in (20.0, 30.0)],
    "resolver [bit per mech. rev.]": [
        (f"{b}", {"sensors": {**IDEAL, "resolver_bits_per_electrical_rev": b, "resolver_pole_pairs": 1,
                              "resolver_noise_electrical_rad": 4e-4}}) for b in (10, 8)],
    "realistic combination": [
        ("default sensors, lag 2×, torque −5 %, +100 N·m step", {
            "drive_motor": {"true_torque_lag_scale": 2.0, "true_torque_gain": 0.95},
            "environment": {"road_load_step_n_m": 100.0}})],
}


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--angles", type=int, default=32, help="initial angles per level, evenly over one pitch")
    ap.add_argument("--speeds", type=float, nargs="+", default=[100.0], help="output speeds [rad/s]")
    ap.add_argument("--only", nargs="*", default=None, help="sweeps to run (prefix of their names)")
    ap.add_argument("--out", type=Path, default=Path("out/robustness"))
    args = ap.parse_args(argv)
    base = Params()
    pitch = geometry.pitch_rad(base.teeth)
    angles = np.arange(args.angles) * pitch / args.angles
    all_angles = np.tile(angles, len(args.speeds))
    speeds = np.repeat(args.speeds, args.angles)
    rows = []
    t_start = time.time()
    for sweep, levels in SWEEPS.items():
        if args.only is not None and not any(sweep.startswith(o) for o in args.only):
            continue
        for label, over in levels:
            p = base.replace(**over)
            for strategy in ("active", "conventional"):
                r = run_sensed_shift(p, strategy, all_angles, output_speed_rad_per_s=speeds)
                clash = r.clash_events > 0
                row = {"sweep": sweep, "level": label, "strategy": strategy, "n": len(all_angles),
                       "clashes": int(clash.sum()), "failed": int(r.failed.sum()),
                       "peak_axial_force_median_n": float(np.median(r.peak_axial_force_n)),
                       "peak_axial_force_max_n": float(np.max(r.peak_axial_force_n)),
                       "takeup_torque_max_n_m": float(np.max(r.peak_circumferential_torque_n_m)),
                       "shift_time_max_ms": float(np.nanmax(r.shift_time_s) * 1e3) if np.any(
                           np.isfinite(r.shift_time_s)) else None,
                       "failures": sorted({f for f in r.failure_reason if f})[:3]}
                rows.append(row)
                print(f"{sweep:38s} {label:10.10s} {strategy:12s} clashes {row['clashes']:3d}/{row['n']} "
                      f"failed {row['failed']:3d} F med/max {row['peak_axial_force_median_n']:6.0f}/"
                      f"{row['peak_axial_force_max_n']:6.0f} N take-up {row['takeup_torque_max_n_m']:6.0f} N·m "
                      f"T max {row['shift_time_max_ms']} ms  ({time.time() - t_start:.0f} s)", flush=True)
    thresholds = {}
    for sweep in dict.fromkeys(r["sweep"] for r in rows):
        ok = None
        for r in rows:
            if r["sweep"] == sweep and r["strategy"] == "active":
                if r["clashes"] or r["failed"]:
                    break
                ok = r["level"]
        thresholds[sweep] = ok
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "robustness_sensing.json").write_text(json.dumps(
        {"angles": args.angles, "speeds_rad_per_s": args.speeds, "rows": rows,
         "largest_level_without_active_clash": thresholds}, indent=1))
    lines = ["| imperfection | level | strategy | clashes | failed | peak axial force med/max [N] | take-up max "
             "[N·m] | shift time max [ms] |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['sweep']} | {r['level']} | {r['strategy']} | {r['clashes']}/{r['n']} | {r['failed']} "
                     f"| {r['peak_axial_force_median_n']:.0f} / {r['peak_axial_force_max_n']:.0f} | "
                     f"{r['takeup_torque_max_n_m']:.0f} | {r['shift_time_max_ms']} |")
    lines += ["", "| imperfection | largest level with 0 active clashes |", "|---|---|"]
    lines += [f"| {k} | {v} |" for k, v in thresholds.items()]
    (args.out / "robustness_sensing.md").write_text("\n".join(lines) + "\n")
    sweeps = [s for s in thresholds if len(SWEEPS[s]) > 1]
    if sweeps:
        fig, axes = plt.subplots(2, len(sweeps), figsize=(3.2 * len(sweeps), 5.5), squeeze=False,
                                 constrained_layout=True)
        for j, sweep in enumerate(sweeps):
            for strategy, style in (("active", "o-"), ("conventional", "s--")):
                rs = [r for r in rows if r["sweep"] == sweep and r["strategy"] == strategy]
                x = [r["level"] for r in rs]
                axes[0, j].plot(x, [100 * r["clashes"] / r["n"] for r in rs], style, label=strategy)
                axes[1, j].plot(x, [r["peak_axial_force_max_n"] for r in rs], style, label=strategy)
            axes[0, j].set_title(sweep, fontsize=8)
            axes[1, j].set_xlabel(sweep, fontsize=7)
        axes[0, 0].set_ylabel("shifts with a clash [%]")
        axes[1, 0].set_ylabel("peak axial force, max [N]")
        axes[0, 0].legend(fontsize=7)
        fig.savefig(args.out / "robustness_sensing.png", dpi=120)
    print(json.dumps(thresholds, indent=1, ensure_ascii=False))


if __name__ == "__main__":
    main()
