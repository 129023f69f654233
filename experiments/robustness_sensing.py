"""Robustness of both strategies to what a TCU cannot know: sensor resolution, skew and delay, and actuator error.

Each imperfection is swept over its levels, one at a time on top of ideal sensors (and the realistic combination),
each level one batch per strategy over evenly spaced initial angles (and output speeds). The shifts run through
the sensor models and the state estimator with the environment apart (``nsamt_mj.robustness``). Writes
``out/robustness/robustness_sensing.{json,md,png}``: clash rate and peak axial force (before the flanks carry
torque) per level and strategy, drawn against the level, one line per strategy; and the robustness table: for each
imperfection the largest level at which every active shift engaged without a clash, the level before the sensed TCU
(:data:`BEFORE`), and both strategies' clashes per level.

    python experiments/robustness_sensing.py --angles 8 --speeds 60 100 160 --only o l d r
    python experiments/robustness_sensing.py --must-show          # the issue's acceptance run (long: ~1 h of CPU)
    python experiments/robustness_sensing.py --from-json a/robustness_sensing.json b/robustness_sensing.json

``--strategies`` runs one half of a long run; ``--from-json`` joins the halves' rows and writes the table and the
figure from them without running anything.

``--must-show`` runs the realistic combination at 200 angles × 60/100/160 rad/s for both strategies and checks it
(0 active clashes, the active peak axial force ≤ 5 % of the conventional median, take-up ≤ 0.5 kN·m, shift time
≤ 350 ms), and each imperfection alone at the issue's levels (``--single-angles`` per speed).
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

def _skew(s: float) -> dict:
    return {"sensors": {**IDEAL, "tone_wheel_latency_s": s * 1e-3}}


def _latency(k: int) -> dict:
    return {"sensors": {**IDEAL, "can_delay_ticks": k, "local_delay_ticks": k}}


def _lag(x: float) -> dict:
    return {"sensors": IDEAL, "drive_motor": {"true_torque_lag_scale": x}}


def _gain(g: float) -> dict:
    return {"sensors": IDEAL, "drive_motor": {"true_torque_gain": g}}


def _resolver(b: int) -> dict:
    return {"sensors": {**IDEAL, "resolver_bits_per_electrical_rev": b, "resolver_pole_pairs": 1,
                        "resolver_noise_electrical_rad": 4e-4}}


COMBINATION = {"drive_motor": {"true_torque_lag_scale": 2.0, "true_torque_gain": 0.95},
               "environment": {"road_load_step_n_m": 100.0}}
"""The issue's realistic combination: default sensors (1 CAN tick), the motor's true lag 2× and torque −5 % off
nominal, an unannounced +100 N·m road-load step during the synchronisation."""

SWEEPS: dict[str, list[tuple[str, dict]]] = {
    "output/motor sample skew [ms]": [(f"{s:g}", _skew(s)) for s in (2.0, 8.0)],
    "latency on all sensors [ticks]": [(f"{k}", _latency(k)) for k in (3, 6)],
    "drive-motor torque lag [× nominal]": [(f"{x:g}", _lag(x)) for x in (3.0, 5.0)],
    "drive-motor torque below demand [%]": [(f"{e:g}", _gain(1 - e / 100)) for e in (20.0, 40.0)],
    "drive-motor torque above demand [%]": [(f"{e:g}", _gain(1 + e / 100)) for e in (20.0, 40.0)],
    "resolver [bit per mech. rev.]": [(f"{b}", _resolver(b)) for b in (10, 8)],
    "realistic combination": [("default sensors, lag 2×, torque −5 %, +100 N·m step", COMBINATION)],
}
"""Each imperfection at the issue's level (the first) and far beyond it, one at a time on near-ideal sensors."""

BEFORE: dict[str, str] = {
    "output/motor sample skew [ms]": "< 1 (1 ms: 32/32)",
    "latency on all sensors [ticks]": "1 (2: 1/32, 3: 17/32)",
    "drive-motor torque lag [× nominal]": "2 (2.5: 10/32, 3: 29/32)",
    "drive-motor torque below demand [%]": "15 (20: 27/32)",
    "drive-motor torque above demand [%]": "—",
    "resolver [bit per mech. rev.]": "10 (8: 7/32)",
}
"""The largest level without an active clash before the sensed TCU (32 angles at 100 rad/s, the issue's table)."""

MUST_SHOW: dict[str, list[tuple[str, dict]]] = {
    "output/motor sample skew [ms]": [("2", _skew(2.0))],
    "latency on all sensors [ticks]": [("3", _latency(3))],
    "drive-motor torque lag [× nominal]": [("3", _lag(3.0))],
    "drive-motor torque below demand [%]": [("20", _gain(0.8))],
    "drive-motor torque above demand [%]": [("20", _gain(1.2))],
    "resolver [bit per mech. rev.]": [("10", _resolver(10))],
}
"""Each imperfection alone at the level the issue asks 0 active clashes up to."""
STRATEGIES = ("active", "conventional")


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--angles", type=int, default=32, help="initial angles per level, evenly over one pitch")
    ap.add_argument("--speeds", type=float, nargs="+", default=[100.0], help="output speeds [rad/s]")
    ap.add_argument("--only", nargs="*", default=None, help="sweeps to run (prefix of their names)")
    ap.add_argument("--strategies", nargs="+", choices=STRATEGIES, default=list(STRATEGIES),
                    help="strategies to run (the halves of a long run can run apart and be joined by --from-json)")
    ap.add_argument("--out", type=Path, default=Path("out/robustness"))
    ap.add_argument("--must-show", action="store_true",
                    help="the issue's acceptance run: the combination at --combination-angles × 60/100/160 rad/s, "
                         "each imperfection alone at its level with --single-angles per speed")
    ap.add_argument("--combination-angles", type=int, default=200)
    ap.add_argument("--single-angles", type=int, default=16)
    ap.add_argument("--from-json", type=Path, nargs="+", default=None,
                    help="run nothing: write the table and figure from these earlier runs' JSON files, rows joined")
    args = ap.parse_args(argv)
    if args.from_json is not None:
        runs = [json.loads(f.read_text()) for f in args.from_json]
        rows = [r for run in runs for r in run["rows"]]
        meta = {k: v for k, v in runs[0].items() if k not in ("rows", "largest_level_without_active_clash",
                                                                 "must_show")}
        meta["joined_from"] = [str(f) for f in args.from_json]
        _write(rows, meta, args.out, must_show=args.must_show)
        return
    base = Params()
    pitch = geometry.pitch_rad(base.teeth)
    rows = []
    t_start = time.time()
    if args.must_show:
        plan = [(s, lv, args.single_angles, [60.0, 100.0, 160.0]) for s, lv in MUST_SHOW.items()]
        plan.insert(0, ("realistic combination", SWEEPS["realistic combination"], args.combination_angles,
                        [60.0, 100.0, 160.0]))
    else:
        plan = [(s, lv, args.angles, args.speeds) for s, lv in SWEEPS.items()]
    for sweep, levels, n_angles, speed_list in plan:
        if args.only is not None and not any(sweep.startswith(o) for o in args.only):
            continue
        angles = np.arange(n_angles) * pitch / n_angles
        all_angles = np.tile(angles, len(speed_list))
        speeds = np.repeat(speed_list, n_angles)
        for label, over in levels:
            p = base.replace(**over)
            for strategy in args.strategies:
                r = run_sensed_shift(p, strategy, all_angles, output_speed_rad_per_s=speeds)
                for row in _rows(sweep, label, strategy, r, speeds, speed_list):
                    rows.append(row)
                    print(f"{sweep:38s} {label:10.10s} {strategy:12s} {row['speeds']:>12s} clashes "
                          f"{row['clashes']:3d}/{row['n']} failed {row['failed']:3d} F med/max "
                          f"{row['peak_axial_force_median_n']:6.0f}/{row['peak_axial_force_max_n']:6.0f} N take-up "
                          f"{row['takeup_torque_max_n_m']:6.0f} N·m T max {row['shift_time_max_ms']} ms  "
                          f"({time.time() - t_start:.0f} s)", flush=True)
    meta = {"angles": args.combination_angles if args.must_show else args.angles,
            "single_angles": args.single_angles if args.must_show else None,
            "speeds_rad_per_s": [60.0, 100.0, 160.0] if args.must_show else args.speeds,
            "strategies": args.strategies, "wall_time_s": round(time.time() - t_start)}
    _write(rows, meta, args.out, must_show=args.must_show)


def _thresholds(rows_all: list[dict]) -> dict[str, str | None]:
    """For each imperfection, the largest level (in the order run) up to which every active shift engaged without a
    clash; None if the first level already had a clash or a failure."""
    thresholds = {}
    for sweep in dict.fromkeys(r["sweep"] for r in rows_all):
        ok = None
        for r in rows_all:
            if r["sweep"] == sweep and r["strategy"] == "active":
                if r["clashes"] or r["failed"]:
                    break
                ok = r["level"]
        thresholds[sweep] = ok
    return thresholds


def _summary(rows_all: list[dict], thresholds: dict[str, str | None]) -> list[str]:
    """The README's robustness table: per imperfection the largest level with 0 active clashes, the level before
    the sensed TCU, and both strategies' clashes at every level run."""
    def per_level(sweep: str, strategy: str) -> str:
        return ", ".join(f"{r['level']}: {r['clashes']}/{r['n']}" + (f" ({r['failed']} failed)" if r["failed"] else "")
                         for r in rows_all if r["sweep"] == sweep and r["strategy"] == strategy)

    lines = ["| imperfection | level before | largest level with 0 active clashes (of those run) | active clashes | "
             "conventional clashes |", "|---|---|---|---|---|"]
    for sweep, ok in thresholds.items():
        lines.append(f"| {sweep} | {BEFORE.get(sweep, '—')} | {ok if ok is not None else 'below the first level'} | "
                     f"{per_level(sweep, 'active')} | {per_level(sweep, 'conventional')} |")
    return lines


def _write(rows: list[dict], meta: dict, out: Path, *, must_show: bool) -> None:
    """The JSON, the Markdown tables and the figure of a run's rows."""
    rows_all = [r for r in rows if r["speeds"] == "all"]
    thresholds = _thresholds(rows_all)
    out.mkdir(parents=True, exist_ok=True)
    strategies = {r["strategy"] for r in rows_all if r["sweep"] == "realistic combination"}
    checks = _must_show_checks(rows_all) if must_show and strategies == set(STRATEGIES) else {}
    name = "robustness_must_show" if must_show else "robustness_sensing"
    (out / f"{name}.json").write_text(json.dumps(
        {**meta, "rows": rows, "largest_level_without_active_clash": thresholds, "must_show": checks}, indent=1,
        ensure_ascii=False))
    lines = ["| imperfection | level | strategy | speeds [rad/s] | clashes | failed | peak axial force med/max [N] | "
             "take-up max [N·m] | shift time median/max [ms] |", "|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        lines.append(f"| {r['sweep']} | {r['level']} | {r['strategy']} | {r['speeds']} | {r['clashes']}/{r['n']} | "
                     f"{r['failed']} | {r['peak_axial_force_median_n']:.0f} / {r['peak_axial_force_max_n']:.0f} | "
                     f"{r['takeup_torque_max_n_m']:.0f} | {r['shift_time_median_ms']} / {r['shift_time_max_ms']} |")
    lines += ["", *_summary(rows_all, thresholds)]
    if checks:
        lines += ["", "| Must show (combination) | value | limit | met |", "|---|---|---|---|"]
        lines += [f"| {k} | {v['value']} | {v['limit']} | {v['met']} |" for k, v in checks.items()]
    (out / f"{name}.md").write_text("\n".join(lines) + "\n")
    sweeps = [s for s in thresholds if len({r["level"] for r in rows_all if r["sweep"] == s}) > 1]
    if sweeps:
        _lines(rows_all, sweeps, out / f"{name}.png")
    elif thresholds:
        _bars(rows_all, list(thresholds), out / f"{name}.png")
    print(json.dumps(thresholds, indent=1, ensure_ascii=False))


def _lines(rows: list[dict], sweeps: list[str], path: Path) -> None:
    """Clash rate and peak axial force (before the flanks carry torque; the largest of the level's shifts) against
    each imperfection's level, one line per strategy; the issue's level (the first run) dashed."""
    fig, axes = plt.subplots(2, len(sweeps), figsize=(2.7 * len(sweeps), 5.2), squeeze=False,
                             constrained_layout=True)
    for j, sweep in enumerate(sweeps):
        for strategy, style in (("active", "o-"), ("conventional", "s--")):
            rs = [r for r in rows if r["sweep"] == sweep and r["strategy"] == strategy]
            x = [float(r["level"]) for r in rs]
            axes[0, j].plot(x, [100 * r["clashes"] / r["n"] for r in rs], style, label=strategy)
            axes[1, j].plot(x, [r["peak_axial_force_max_n"] for r in rs], style, label=strategy)
        levels = [float(r["level"]) for r in rows if r["sweep"] == sweep]
        for ax in axes[:, j]:
            ax.axvline(levels[0], color="0.6", ls=":", lw=1)
            ax.tick_params(labelsize=7)
            if levels[-1] < levels[0]:  # worse towards the right (fewer resolver bits)
                ax.invert_xaxis()
        axes[0, j].set_ylim(-5, 105)
        axes[1, j].set_ylim(bottom=0)
        axes[1, j].set_xlabel(sweep, fontsize=7)
    axes[0, 0].set_ylabel("shifts with a clash [%]", fontsize=8)
    axes[1, 0].set_ylabel("peak axial force, largest [N]", fontsize=8)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle("each imperfection alone (dotted: the level the issue asks 0 active clashes up to)", fontsize=8)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _bars(rows: list[dict], sweeps: list[str], path: Path) -> None:
    """One level per imperfection (the Must-show run): clash rate and peak axial force per strategy as bars."""
    fig, axes = plt.subplots(2, 1, figsize=(1.6 * len(sweeps) + 2.0, 6.0), constrained_layout=True)
    x = np.arange(len(sweeps))
    for k, (strategy, color) in enumerate((("active", "tab:blue"), ("conventional", "tab:orange"))):
        rs = [next((r for r in rows if r["sweep"] == s and r["strategy"] == strategy), None) for s in sweeps]
        if None in rs:  # a half of a run (--strategies)
            continue
        axes[0].bar(x + (k - 0.5) * 0.4, [100 * r["clashes"] / r["n"] for r in rs], 0.4, color=color,
                    label=strategy)
        axes[1].bar(x + (k - 0.5) * 0.4, [r["peak_axial_force_max_n"] for r in rs], 0.4, color=color)
    labels = [f"{s}\n{next(r['level'] for r in rows if r['sweep'] == s)[:24]}" for s in sweeps]
    for ax in axes:
        ax.set_xticks(x, labels, fontsize=6)
    axes[0].set_ylabel("shifts with a clash [%]")
    axes[1].set_ylabel("peak axial force, max [N]")
    axes[0].legend(fontsize=7)
    fig.savefig(path, dpi=120)


def _rows(sweep: str, label: str, strategy: str, r, speeds: np.ndarray, speed_list: list[float]) -> list[dict]:
    """The batch's row over all its speeds ("all"), and one per speed where it has several."""
    out = []
    groups = [("all", np.ones(len(speeds), bool))]
    if len(speed_list) > 1:
        groups += [(f"{w:g}", speeds == w) for w in speed_list]
    for key, m in groups:
        t = r.shift_time_s[m]
        done = np.isfinite(t)
        out.append({"sweep": sweep, "level": label, "strategy": strategy, "speeds": key, "n": int(m.sum()),
                    "clashes": int((r.clash_events[m] > 0).sum()), "failed": int(r.failed[m].sum()),
                    "peak_axial_force_median_n": float(np.median(r.peak_axial_force_n[m])),
                    "peak_axial_force_max_n": float(np.max(r.peak_axial_force_n[m])),
                    "takeup_torque_max_n_m": float(np.max(r.peak_circumferential_torque_n_m[m])),
                    "shift_time_median_ms": round(float(np.median(t[done]) * 1e3), 1) if done.any() else None,
                    "shift_time_max_ms": round(float(np.max(t[done]) * 1e3), 1) if done.any() else None,
                    "failures": sorted({f for f, x in zip(r.failure_reason, m, strict=True) if x and f})[:3]})
    return out


def _must_show(rows: list[dict], strategy: str) -> dict:
    return next(r for r in rows if r["sweep"] == "realistic combination" and r["strategy"] == strategy)


def _must_show_checks(rows: list[dict]) -> dict:
    """The issue's Must-show points for the combination, from the rows over all speeds."""
    act, conv = _must_show(rows, "active"), _must_show(rows, "conventional")
    limit_n = 0.05 * conv["peak_axial_force_median_n"]
    return {
        "active clashes": {"value": f"{act['clashes']}/{act['n']}", "limit": "0", "met": act["clashes"] == 0},
        "active failed": {"value": act["failed"], "limit": "0", "met": act["failed"] == 0},
        "active peak axial force max [N]": {"value": round(act["peak_axial_force_max_n"], 1),
                                            "limit": f"5 % of conventional median = {limit_n:.1f}",
                                            "met": act["peak_axial_force_max_n"] <= limit_n},
        "active take-up max [N·m]": {"value": round(act["takeup_torque_max_n_m"], 1), "limit": "500",
                                     "met": act["takeup_torque_max_n_m"] <= 500.0},
        "active shift time max [ms]": {"value": act["shift_time_max_ms"], "limit": "350",
                                       "met": act["shift_time_max_ms"] is not None and act["shift_time_max_ms"] <= 350},
    }


if __name__ == "__main__":
    main()
