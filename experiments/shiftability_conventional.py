"""Shiftability from one study: clash and failed/blocked probability of the conventional strategy (and the active
one) against the speed difference at the tips, the tooth count and the backlash, beside the analytic references of
:mod:`nsamt_mj.shiftability` and the published low-mismatch-speed trend (Bóka et al. 2010).

    python experiments/shiftability_conventional.py [--samples N] [--quick] [--config FILE] [--seed S]
        [--out DIR] [--json]

One study (:mod:`nsamt_mj.study`), both strategies over the same grid: the conventional speed threshold
(``shift.conventional_speed_threshold_rad_per_s``), ``teeth.tooth_count`` and ``teeth.sleeve_tooth_width_m``
(which sets the backlash), ``N`` random shifts per grid point (initial angle uniform over the pitch, output speed
60–160 rad/s, road load 0–60 N·m). The drive motor is limited to 60 N·m for the study: the speed loop runs on
during the slow blind push (≈ 47 ms through the chamfer zone alone), and with the default 250 N·m the tips met at
|Δω| < 0.2 rad/s at thresholds up to 12 rad/s (at 60 N·m up to 24 rad/s); a motor still synchronising when the
sleeve arrives (threshold 1000 rad/s: push at once) gives the tips 0.2–44 rad/s, set by the sampled output speed.
The speed-difference axis is the measured |Δω| when the tips meet (column ``tips_delta_omega_rad_per_s``), binned.

A clash is ``clash_events > 0`` (axial tooth force above the clash threshold before the flanks overlap); a failed or
blocked engagement is a row that did not reach full depth (``engaged`` false: blocked on the tips, refused, or
failed). Rates have 95 % Wilson intervals; each reference point is the mean of the reference over the same rows
(their own geometry and measured |Δω|).

Writes into ``--out`` (default ``<repo>/out/shiftability/``): the study (``chunks/``, ``study.parquet``,
``study_spec.json``, ``params.toml``), ``shiftability.json`` (the binned rates and references) and
``shiftability.png``. ``--quick`` runs a smaller grid with one shift per point (< 1 min). Run again with the same
options, it reuses the finished chunks (an interrupted run continues, a finished one only redraws).
"""

from __future__ import annotations

import argparse
import itertools
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from nsamt_mj import geometry, shiftability, study
from nsamt_mj import params as params_mod
from nsamt_mj.cli import EXIT_FAILED, EXIT_INTERRUPTED, EXIT_OK, PROG, guard
from nsamt_mj.outputs import check_out_dir
from nsamt_mj.tables import table as text_table

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "shiftability"
THRESHOLD = "shift.conventional_speed_threshold_rad_per_s"
TEETH = "teeth.tooth_count"
WIDTH = "teeth.sleeve_tooth_width_m"
STUDY_TORQUE_LIMIT_N_M = 60.0
"""Drive-motor torque limit of the study [N·m]: slow enough that the speed threshold decides the tips' |Δω|."""
GRID = {THRESHOLD: (20.0, 1000.0), TEETH: (18, 24, 30), WIDTH: (2.4e-3, 3.6e-3)}
QUICK_GRID = {THRESHOLD: (20.0, 1000.0), TEETH: (18, 30), WIDTH: (3.0e-3,)}
SPEED_BIN_EDGES_RAD_PER_S = (0.0, 0.2, 0.5, 1.0, 2.0, 4.0, 8.0, 50.0)
BOKA_2010 = ("Bóka, Márialigeti, Lovas, Trencséni (2010), Face dog clutch engagement at low mismatch speed, "
             "Periodica Polytechnica Transp. Eng. 38(1) 29-35")
BOKA_TREND = ("engagement uncertain at low mismatch speed (tips butt and stay); success probability rises with the "
              "initial mismatch speed (model validated with measurements; trend only, no numbers taken)")


def main(argv: list[str] | None = None) -> int:
    return guard(lambda: _main(argv))


def _main(argv: list[str] | None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", type=Path, default=None, help="partial TOML file overriding the defaults")
    parser.add_argument("--samples", type=int, default=None, help="shifts per strategy and grid point (default 4, "
                                                                   "1 with --quick)")
    parser.add_argument("--quick", action="store_true", help="a smaller grid, one shift per point (< 1 min)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    parser.add_argument("--json", action="store_true", help="print the binned rates as JSON")
    args = parser.parse_args(argv)
    grid = QUICK_GRID if args.quick else GRID
    samples = args.samples if args.samples is not None else (1 if args.quick else 4)
    base = params_mod.load(args.config)
    spec = study.StudySpec(
        samples=samples, seed=args.seed, strategies=("conventional", "active"), direction="up",
        parameters={"drive_motor.torque_limit_n_m": study.Distribution("fixed", (STUDY_TORQUE_LIMIT_N_M,)),
                    **{name: study.Distribution("grid", values) for name, values in grid.items()}})
    out = check_out_dir(args.out)
    # The same study again (e.g. to redraw) reuses the finished chunks; another spec or parameter set starts afresh.
    spec_file, params_file = out / "study_spec.json", out / "params.toml"
    resume = (spec_file.is_file() and params_file.is_file() and json.loads(spec_file.read_text()) == spec.to_dict()
              and params_file.read_text() == params_mod.dumps(base))
    try:
        result = study.run_study(base, spec, out_dir=out, resume=resume, progress="auto")
    except study.StudyInterrupted as exc:
        print(f"{PROG}: {exc}", file=sys.stderr)
        return EXIT_INTERRUPTED if exc.by_user else EXIT_FAILED
    tab = result.table
    report = analyse(tab, base.replace(drive_motor={"torque_limit_n_m": STUDY_TORQUE_LIMIT_N_M}))
    report["totals"] = study.totals(result)
    report["published"] = {"source": BOKA_2010, "trend": BOKA_TREND}
    (out / "shiftability.json").write_text(json.dumps(report, indent=2))
    plot(report, out / "shiftability.png")
    print(json.dumps(report, indent=2) if args.json else render(report))
    return EXIT_OK


def _col(tab, name: str) -> np.ndarray:
    return np.array([np.nan if v is None else float(v) for v in tab[name].to_pylist()])


def references(tab, base) -> tuple[np.ndarray, np.ndarray]:
    """Per row: the analytic clash and blocked probability at its geometry and its measured |Δω| at the tips."""
    teeth, width = _col(tab, TEETH), _col(tab, WIDTH)
    d_omega = np.nan_to_num(np.abs(_col(tab, "tips_delta_omega_rad_per_s")))
    clash, blocked = np.empty(len(teeth)), np.empty(len(teeth))
    for n, w in set(zip(teeth.tolist(), width.tolist(), strict=True)):
        rows = (teeth == n) & (width == w)
        p = base.replace(teeth={"tooth_count": int(n), "sleeve_tooth_width_m": w})
        pitch = geometry.pitch_rad(p.teeth)
        clash[rows] = shiftability.clash_probability(
            d_omega[rows], pitch_rad=pitch, free_window_rad=geometry.backlash_rad(p.teeth),
            crossing_time_s=shiftability.push_crossing_time_s(p))
        blocked[rows] = shiftability.blocked_probability(
            d_omega[rows], pitch_rad=pitch, land_zone_rad=shiftability.land_zone_rad(p.teeth),
            decel_rad_per_s2=shiftability.land_friction_decel_rad_per_s2(p), timeout_s=p.shift.engage_timeout_s)
    return clash, blocked


def _rates(key: np.ndarray, levels, hit: np.ndarray, ref: np.ndarray) -> list[dict]:
    out = []
    for lo, hi, label in levels:
        rows = (key >= lo) & (key < hi)
        n, k = int(rows.sum()), int(hit[rows].sum())
        low, high = shiftability.wilson_interval(k, n)
        out.append({"level": label, "n": n, "hits": k, "rate": k / n if n else None,
                    "ci95": [float(low), float(high)] if n else None,
                    "reference": float(ref[rows].mean()) if n else None})
    return out


def analyse(tab, base) -> dict:
    """Rates and references per strategy against |Δω| at the tips (binned), tooth count and backlash."""
    ref_clash, ref_blocked = references(tab, base)
    strategy = np.array(tab["strategy"].to_pylist())
    clash = np.nan_to_num(_col(tab, "clash_events")) > 0
    not_engaged = ~(_col(tab, "engaged") > 0)
    reasons = [r or "" for r in tab["failure_reason"].to_pylist()]
    blocked_reason = np.array([r.startswith("blocked") for r in reasons])
    d_omega = np.nan_to_num(np.abs(_col(tab, "tips_delta_omega_rad_per_s")))
    teeth = _col(tab, TEETH)
    backlash = np.round(_col(tab, study.BACKLASH), 6)
    edges = SPEED_BIN_EDGES_RAD_PER_S
    axes = {
        "speed": (d_omega, [(lo, hi, f"{lo:g}-{hi:g}") for lo, hi in itertools.pairwise(edges)]),
        "tooth_count": (teeth, [(v - 0.5, v + 0.5, int(v)) for v in sorted(set(teeth.tolist()))]),
        "backlash_rad": (backlash, [(v - 5e-7, v + 5e-7, float(v)) for v in sorted(set(backlash.tolist()))]),
    }
    report: dict = {"strategies": {}}
    for s in sorted(set(strategy.tolist())):
        sel = strategy == s
        entry = {"shifts": int(sel.sum()), "clash_rate": float(clash[sel].mean()),
                 "not_engaged": int(not_engaged[sel].sum()), "blocked_on_tips": int(blocked_reason[sel].sum()),
                 "reference_clash": float(ref_clash[sel].mean()), "reference_blocked": float(ref_blocked[sel].mean()),
                 "tips_abs_delta_omega_rad_per_s": {"median": float(np.median(d_omega[sel])),
                                                    "max": float(d_omega[sel].max())}}
        for axis, (key, levels) in axes.items():
            entry[axis] = {"clash": _rates(key[sel], levels, clash[sel], ref_clash[sel]),
                           "failed_or_blocked": _rates(key[sel], levels, not_engaged[sel], ref_blocked[sel])}
        report["strategies"][s] = entry
    p = base
    report["curves"] = curves(p)
    report["reference_constants"] = {
        "push_crossing_time_s": shiftability.push_crossing_time_s(p),
        "chamfer_zone_depth_m": shiftability.chamfer_zone_depth_m(p.teeth),
        "land_zone_rad": shiftability.land_zone_rad(p.teeth),
        "land_friction_decel_rad_per_s2": shiftability.land_friction_decel_rad_per_s2(p),
        "blocking_vanishes_above_rad_per_s": float(np.sqrt(2 * shiftability.land_friction_decel_rad_per_s2(p)
                                                           * shiftability.land_zone_rad(p.teeth))),
        "default_geometry": {"pitch_rad": geometry.pitch_rad(p.teeth), "backlash_rad": geometry.backlash_rad(p.teeth),
                             "blocked_fraction": 1 - geometry.backlash_rad(p.teeth) / geometry.pitch_rad(p.teeth)}}
    return report


def curves(p) -> dict:
    """The references as curves: against |Δω| at the default geometry, against N and the backlash at Δω = 0."""
    def both(teeth, d_omega):
        q = p.replace(teeth=teeth)
        pitch = geometry.pitch_rad(q.teeth)
        return (shiftability.clash_probability(d_omega, pitch_rad=pitch, free_window_rad=geometry.backlash_rad(q.teeth),
                                               crossing_time_s=shiftability.push_crossing_time_s(q)),
                shiftability.blocked_probability(d_omega, pitch_rad=pitch,
                                                 land_zone_rad=shiftability.land_zone_rad(q.teeth),
                                                 decel_rad_per_s2=shiftability.land_friction_decel_rad_per_s2(q),
                                                 timeout_s=q.shift.engage_timeout_s))

    w = np.geomspace(0.05, 30.0, 200)
    c, b = both({}, w)
    out = {"speed": {"clash": (w.tolist(), c.tolist()), "failed_or_blocked": (w.tolist(), b.tolist()),
                     "label": f"reference, N = {p.teeth.tooth_count}, default width"}}
    ns = np.arange(14, 35)
    cb = np.array([[float(v) for v in both({"tooth_count": int(n)}, 0.0)] for n in ns])
    out["tooth_count"] = {"clash": (ns.tolist(), cb[:, 0].tolist()),
                          "failed_or_blocked": (ns.tolist(), cb[:, 1].tolist()),
                          "label": "reference at Δω = 0, default width"}
    widths = np.linspace(2.0e-3, 4.0e-3, 41)
    bl, cw = [], []
    for wd in widths:
        q = p.replace(teeth={"sleeve_tooth_width_m": float(wd)})
        bl.append(float(np.degrees(geometry.backlash_rad(q.teeth))))
        cw.append([float(v) for v in both({"sleeve_tooth_width_m": float(wd)}, 0.0)])
    cw = np.array(cw)
    out["backlash_rad"] = {"clash": (bl, cw[:, 0].tolist()), "failed_or_blocked": (bl, cw[:, 1].tolist()),
                           "label": f"reference at Δω = 0, N = {p.teeth.tooth_count}, sleeve width 2–4 mm"}
    return out


_STYLE = {"conventional": ("C0", "o"), "active": ("C1", "s")}
_AXES = (("speed", "|Δω| when the tips meet [rad/s]"), ("tooth_count", "tooth count N"),
         ("backlash_rad", "backlash (free window) [°]"))


def _x(axis: str, level) -> float:
    if axis == "speed":
        lo, hi = (float(v) for v in str(level).split("-"))
        return np.sqrt(max(lo, 0.05) * hi)
    return float(np.degrees(level)) if axis == "backlash_rad" else float(level)


def plot(report: dict, path: Path) -> Path:
    fig, axs = plt.subplots(2, 3, figsize=(15, 8.5), constrained_layout=True)
    for row, (metric, title) in enumerate((("clash", "P(clash)"), ("failed_or_blocked", "P(failed or blocked)"))):
        for col, (axis, xlabel) in enumerate(_AXES):
            ax = axs[row, col]
            for j, (s, entry) in enumerate(report["strategies"].items()):
                colour, marker = _STYLE.get(s, ("C2", "^"))
                pts = [r for r in entry[axis][metric] if r["n"]]
                x = np.array([_x(axis, r["level"]) for r in pts]) * (1 + 0.03 * (j - 0.5) if axis == "speed" else 1)
                if axis != "speed":
                    x = x + (j - 0.5) * (0.3 if axis == "tooth_count" else 0.05)
                rate = np.array([r["rate"] for r in pts])
                ci = np.array([r["ci95"] for r in pts]).reshape(-1, 2)
                yerr = np.maximum([rate - ci[:, 0], ci[:, 1] - rate], 0.0)  # Wilson bounds round past the rate
                ax.errorbar(x, rate, yerr=yerr, fmt=marker, color=colour, capsize=3, label=f"{s}: simulated (95 % CI)")
                if s == "conventional":  # the references are those of a blind push
                    ax.plot(x, [r["reference"] for r in pts], "--", marker=marker, mfc="none", color=colour,
                            alpha=0.7, label="analytic reference, mean over the same rows")
            cx, cy = report["curves"][axis][metric]
            ax.plot(cx, cy, "-", color="0.5", lw=1, label=report["curves"][axis]["label"])
            if axis == "speed":
                ax.set_xscale("log")
            ax.set_xlabel(xlabel)
            ax.set_ylabel(title)
            ax.set_ylim(-0.03, 1.03)
            ax.grid(alpha=0.3)
    axs[1, 0].text(0.02, 0.97, "Bóka et al. (2010): engagement uncertain at low\nmismatch speed (tips butt and stay); "
                   "success\nprobability rises with the mismatch speed", transform=axs[1, 0].transAxes, va="top",
                   fontsize=8, bbox={"fc": "w", "ec": "0.6"})
    for ax in axs[0]:
        ax.legend(fontsize=7, loc="lower right")
    fig.suptitle("Shiftability of the blind push: one study, 1→2 upshift, drive motor limited to "
                 f"{STUDY_TORQUE_LIMIT_N_M:g} N·m")
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def render(report: dict) -> str:
    rows = []
    for s, entry in report["strategies"].items():
        for axis, _ in _AXES:
            for c, b in zip(entry[axis]["clash"], entry[axis]["failed_or_blocked"], strict=True):
                if not c["n"]:
                    continue
                level = f"{np.degrees(c['level']):.2f}°" if axis == "backlash_rad" else str(c["level"])
                rows.append([s, axis, level, c["n"], f"{c['rate']:.2f} [{c['ci95'][0]:.2f}, {c['ci95'][1]:.2f}]",
                             f"{c['reference']:.2f}", f"{b['rate']:.2f} [{b['ci95'][0]:.2f}, {b['ci95'][1]:.2f}]",
                             f"{b['reference']:.3f}"])
    lines = [text_table(rows, ["strategy", "axis", "level", "n", "P(clash) sim [95 % CI]", "P(clash) ref",
                               "P(failed/blocked) sim [95 % CI]", "P(blocked) ref"])]
    for s, entry in report["strategies"].items():
        lines.append(f"{s}: {entry['shifts']} shifts, clash rate {entry['clash_rate']:.2f} (reference "
                     f"{entry['reference_clash']:.2f}), {entry['not_engaged']} not engaged ({entry['blocked_on_tips']} "
                     f"blocked on the tips; reference {entry['reference_blocked']:.3f}), |Δω| at the tips median "
                     f"{entry['tips_abs_delta_omega_rad_per_s']['median']:.2f} rad/s")
    t = report["totals"]
    lines.append(f"{t['shifts']} shifts from {t['models']} models; {t['chunks_run']} of {t['chunks']} chunks simulated "
                 f"in {t['wall_time_s']:.0f} s (the others reused from the output folder)")
    return "\n".join(lines)


if __name__ == "__main__":
    raise SystemExit(main())
