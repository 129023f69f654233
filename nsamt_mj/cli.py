"""Command line: ``nsamt-mj {config,model,validate,track,shift,study}``."""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence
from pathlib import Path

from nsamt_mj import params as params_mod
from nsamt_mj.errors import NsamtError
from nsamt_mj.tables import table

# Relative to the working directory: an installed command writes where the user runs it, never into site-packages.
DEFAULT_ASSETS = Path("assets")
DEFAULT_OUT = Path("out")
DEFAULT_INITIAL_ANGLE_DEG = 5.0


def _add_config(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", type=Path, default=None,
                   help="partial TOML file overriding the defaults (see `nsamt-mj config dump`)")


def cmd_config(args: argparse.Namespace) -> int:
    p = params_mod.load(args.config)
    sys.stdout.write(params_mod.dumps(p))
    return 0


def cmd_config_doc(args: argparse.Namespace) -> int:
    print("| parameter | default | valid | meaning and source |")
    print("|---|---|---|---|")
    for key, default, valid, doc in params_mod.documentation():
        value = f"{default:.6g}" if isinstance(default, float) else str(default)
        print(f"| `{key}` | {value} | {valid} | {doc} |")
    return 0


def cmd_model(args: argparse.Namespace) -> int:
    from nsamt_mj.model import write_assets

    p = params_mod.load(args.config)
    path = write_assets(args.out, p)
    print(f"wrote {path} and its meshes; view it with: python -m mujoco.viewer --mjcf={path}")
    return 0


def cmd_validate(args: argparse.Namespace) -> int:
    from nsamt_mj.validation import run_all

    p = params_mod.load(args.config)
    checks = run_all(p, args.only)
    if args.json:
        print(json.dumps([{k: c.as_dict()[k] for k in ("name", "reference", "simulated", "tolerance", "passed")}
                          | {"detail": c.detail} for c in checks], indent=2))
    else:
        rows = [[c.name, f"{c.reference:.6g}", f"{c.simulated:.6g}", f"{c.tolerance:g}",
                 "PASS" if c.passed else "FAIL"] for c in checks]
        print(table(rows, ["check", "reference", "simulated", "tolerance", "pass"]))
        for c in checks:
            if c.detail:
                print(f"  {c.name}: {c.detail}")
    return 0 if all(c.passed for c in checks) else 1


def add_shift_options(p: argparse.ArgumentParser, out_dir: Path) -> None:
    """The options of ``nsamt-mj shift`` (also used by experiments/shift_active_vs_conventional.py)."""
    from nsamt_mj.rerun_log import add_rerun_args

    _add_config(p)
    p.add_argument("--strategy", choices=("active", "conventional", "both"), default="both")
    p.add_argument("--shift", choices=("up", "down"), default="up", help="up: 1→2, down: 2→1")
    p.add_argument("--initial-angle-deg", type=float, default=DEFAULT_INITIAL_ANGLE_DEG,
                   help="relative angle sleeve − target ring at the start, 0 = aligned "
                        f"(default {DEFAULT_INITIAL_ANGLE_DEG}°: a clash for the conventional strategy)")
    p.add_argument("--law", choices=("backstepping", "pid"), default="backstepping",
                   help="shift-actuator tracking law")
    p.add_argument("--out", type=Path, default=out_dir, help=f"output folder (default {out_dir})")
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")
    p.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    add_rerun_args(p, out_dir / "shift.rrd")


def add_track_options(p: argparse.ArgumentParser, out_dir: Path) -> None:
    """The options of ``nsamt-mj track`` (also used by experiments/tracking_backstepping_vs_pid.py)."""
    from nsamt_mj.rerun_log import add_rerun_args

    _add_config(p)
    p.add_argument("--out", type=Path, default=out_dir, help=f"output folder (default {out_dir})")
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")
    p.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    add_rerun_args(p, out_dir / "track.rrd")


def _follow_out(args: argparse.Namespace, name: str) -> None:
    """A recording without --rerun-file goes with the other results into --out."""
    if args.rerun_file is None:
        args.rerun_default_save = args.out / name


def _print_outputs(result: dict, figures_glob: str) -> None:
    """Where a job's Rerun recordings and figures went."""
    for path in result.get("recordings", []):
        print(f"rerun recording: {path}  (open with: rerun {path})")
    if result.get("figures"):
        print(f"figures: {figures_glob}")


def cmd_shift(args: argparse.Namespace) -> int:
    import math

    from nsamt_mj.jobs import shift_job, shift_table

    _follow_out(args, f"shift_{args.shift}.rrd")
    p = params_mod.load(args.config)
    strategies = ["active", "conventional"] if args.strategy == "both" else [args.strategy]
    result = shift_job(p, strategies=strategies, direction=args.shift,
                       initial_angle_rad=math.radians(args.initial_angle_deg), out_dir=args.out, law=args.law,
                       rerun_args=args, figures_on=not args.no_figures)
    if args.json:
        print(json.dumps({k: result[k] for k in strategies}, indent=2))
    else:
        print(shift_table(result))
        _print_outputs(result, f"{args.out}/fig11_{args.shift}_*.png")
    ok = all(result[k]["engaged"] for k in strategies)
    return 0 if ok else 1


def cmd_track(args: argparse.Namespace) -> int:
    from nsamt_mj.jobs import track_job, track_table

    _follow_out(args, "track.rrd")
    p = params_mod.load(args.config)
    result = track_job(p, out_dir=args.out, rerun_args=args, figures_on=not args.no_figures)
    if args.json:
        print(json.dumps({k: result[k] for k in ("backstepping", "pid", "eso_disturbance_correlation")}, indent=2))
    else:
        print(track_table(result))
        _print_outputs(result, f"{args.out}/fig12_*.png")
    return 0


def cmd_study(args: argparse.Namespace) -> int:
    from nsamt_mj import study

    p = params_mod.load(args.config)
    strategies = ("active", "conventional") if args.strategy == "both" else (args.strategy,)
    spec = study.StudySpec(samples=args.samples, seed=args.seed, strategies=strategies, direction=args.shift,
                           output_speed_range_rad_per_s=tuple(args.speed_range),
                           road_load_range_n_m=tuple(args.load_range), chunk_size=args.chunk_size)
    close = None
    if args.executor == "dask":
        executor, close, name = study.dask_executor(args.scheduler)
    else:
        executor, name = study.local_executor, "local (all cores per batch)"
    try:
        result = study.run_study(p, spec, executor=executor, executor_name=name)
    finally:
        if close is not None:
            close()
    args.out.mkdir(parents=True, exist_ok=True)
    result.write_parquet(args.out / "study.parquet")
    summ = study.summary(result)
    summ["wall_time_s"] = result.wall_time_s
    summ["shifts_per_second"] = result.table.num_rows / result.wall_time_s
    summ["executor"] = result.executor
    (args.out / "study_summary.json").write_text(json.dumps(summ, indent=2))
    if args.json:
        print(json.dumps(summ, indent=2))
    else:
        rows = []
        for s in strategies:
            d = summ[s]
            rows.append([s, d["samples"], d["failed"], d["engaged"], d["clashes"],
                         _q(d["peak_axial_force_n"]), _q(d["shift_time_s"], 1e3),
                         _q(d["peak_circumferential_torque_n_m"])])
        print(table(rows, ["strategy", "samples", "failed", "engaged", "clashes",
                            "peak axial force [N] med/p95/max", "shift time [ms] med/p95/max",
                            "peak circ. torque [N·m] med/p95/max"]))
        for s in strategies:
            for reason, count in summ[s]["failure_reasons"].items():
                print(f"{s}: {count} × {reason}")
        print(f"{result.table.num_rows} shifts in {result.wall_time_s:.1f} s ({summ['shifts_per_second']:.1f} /s) "
              f"on {result.executor}; table: {args.out / 'study.parquet'}")
    return 0


def _q(d: dict, scale: float = 1.0) -> str:
    return "/".join("—" if d[k] is None else f"{d[k] * scale:.0f}" for k in ("median", "p95", "max"))


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="nsamt-mj", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("config", help="parameters")
    csub = p.add_subparsers(dest="action", required=True)
    dump = csub.add_parser("dump", help="print the complete parameter set as TOML (defaults + --config)")
    _add_config(dump)
    dump.set_defaults(func=cmd_config)
    doc = csub.add_parser("doc", help="print every parameter with its default, range and source as a Markdown table")
    doc.set_defaults(func=cmd_config_doc)

    p = sub.add_parser("model", help="write the MJCF model and tooth meshes")
    _add_config(p)
    p.add_argument("--out", type=Path, default=DEFAULT_ASSETS, help=f"output folder (default {DEFAULT_ASSETS})")
    p.set_defaults(func=cmd_model)

    p = sub.add_parser("validate", help="check the model against analytic references")
    _add_config(p)
    p.add_argument("--json", action="store_true", help="print the checks as JSON")
    p.add_argument("--only", nargs="*", default=None, help="run only these checks")
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("shift", help="the full shift, active alignment vs the conventional strategy (main job)")
    add_shift_options(p, DEFAULT_OUT / "shift")
    p.set_defaults(func=cmd_shift)

    p = sub.add_parser("track", help="sleeve trajectory tracking: ESO + backstepping vs PID (Fig. 12)")
    add_track_options(p, DEFAULT_OUT / "track")
    p.set_defaults(func=cmd_track)

    p = sub.add_parser("study", help="Monte Carlo shift study: random angle, speed difference and road load")
    _add_config(p)
    p.add_argument("--samples", type=int, default=64, help="shifts per strategy")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--strategy", choices=("active", "conventional", "both"), default="both")
    p.add_argument("--shift", choices=("up", "down"), default="up")
    p.add_argument("--speed-range", type=float, nargs=2, default=(60.0, 160.0), metavar=("LOW", "HIGH"),
                   help="output shaft speed at the shift [rad/s]")
    p.add_argument("--load-range", type=float, nargs=2, default=(0.0, 60.0), metavar=("LOW", "HIGH"),
                   help="road load at the output shaft [N·m]")
    p.add_argument("--chunk-size", type=int, default=64, help="samples per batch")
    p.add_argument("--executor", choices=("local", "dask"), default="local",
                   help="local: chunks one after the other, each batch on all cores; dask: chunks on a cluster")
    p.add_argument("--scheduler", default=None,
                   help="Dask scheduler address (tcp://host:8786); default: a local cluster of processes")
    p.add_argument("--out", type=Path, default=DEFAULT_OUT / "study", help="output folder")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(func=cmd_study)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except NsamtError as exc:
        print(f"nsamt-mj: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    raise SystemExit(main())
