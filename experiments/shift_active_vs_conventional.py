"""The full shift (Sec. 3.1, Fig. 11): active speed-and-angle alignment vs the conventional speed threshold.

    python experiments/shift_active_vs_conventional.py [--config FILE] [--shift {up,down}] [--initial-angle-deg DEG]
        [--law {backstepping,pid}] [--strategy {active,conventional,both}] [--out DIR] [--json] [--no-figures]
        [--rerun {save,spawn,serve,connect,off}] [--rerun-file PATH]

One shift per strategy from the same initial state (the options of ``nsamt-mj shift``). Prints the table of
:func:`nsamt_mj.jobs.shift_table`; writes into ``--out`` (default ``<repo>/out/shift/``):
``shift_<up|down>_metrics.json``, ``params.toml``, ``fig11_<up|down>_*.png`` and one Rerun recording per strategy
(``shift_<up|down>_active.rrd``, ``shift_<up|down>_conventional.rrd``; the file follows ``--out`` unless
``--rerun-file`` is given). Exit status 1 if a strategy did not engage.
"""

from __future__ import annotations

import argparse
import json
import math
from pathlib import Path

from nsamt_mj import params as params_mod
from nsamt_mj.cli import DEFAULT_INITIAL_ANGLE_DEG
from nsamt_mj.jobs import shift_job, shift_table
from nsamt_mj.rerun_log import add_rerun_args

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "shift"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", type=Path, default=None, help="partial TOML file overriding the defaults")
    parser.add_argument("--strategy", choices=("active", "conventional", "both"), default="both")
    parser.add_argument("--shift", choices=("up", "down"), default="up", help="up: 1→2, down: 2→1")
    parser.add_argument("--initial-angle-deg", type=float, default=DEFAULT_INITIAL_ANGLE_DEG,
                        help="relative angle sleeve − target ring at the start, 0 = aligned "
                             f"(default {DEFAULT_INITIAL_ANGLE_DEG}°: a clash for the conventional strategy)")
    parser.add_argument("--law", choices=("backstepping", "pid"), default="backstepping",
                        help="shift-actuator tracking law")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    parser.add_argument("--json", action="store_true", help="print the metrics as JSON")
    parser.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    add_rerun_args(parser, DEFAULT_OUT / "shift_<up|down>.rrd")
    args = parser.parse_args(argv)
    args.rerun_default_save = args.out / f"shift_{args.shift}.rrd"
    params = params_mod.load(args.config)
    strategies = ["active", "conventional"] if args.strategy == "both" else [args.strategy]
    result = shift_job(params, strategies=strategies, direction=args.shift,
                       initial_angle_rad=math.radians(args.initial_angle_deg), out_dir=args.out, law=args.law,
                       rerun_args=args, figures_on=not args.no_figures)
    if args.json:
        print(json.dumps({k: result[k] for k in strategies}, indent=2))
    else:
        print(shift_table(result))
        for path in result.get("recordings", []):
            print(f"rerun recording: {path}  (open with: rerun {path})")
        if result.get("figures"):
            print(f"figures: {args.out}/fig11_{args.shift}_*.png")
    return 0 if all(result[k]["engaged"] for k in strategies) else 1


if __name__ == "__main__":
    raise SystemExit(main())
