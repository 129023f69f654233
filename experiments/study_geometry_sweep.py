"""Clash rate against the dog-clutch geometry: a Monte Carlo study over tooth count and chamfer angle.

    python experiments/study_geometry_sweep.py [--config FILE] [--samples N] [--tooth-counts 18 24 30]
        [--chamfer-angles-deg 50 60] [--strategy {active,conventional,both}] [--shift {up,down}] [--seed S]
        [--out DIR | --resume DIR] [--json]

Every (tooth count, chamfer angle) pair is a grid point with its own model; each grid point gets the same ``N``
random shifts (initial angle uniform over its own pitch, output speed 60–160 rad/s, road load 0–60 N·m). The
teeth keep their width, so fewer teeth leave more backlash (the table's ``backlash_rad``). Writes into ``--out``
(default ``<repo>/out/study_geometry/``) what ``nsamt-mj study`` writes: ``chunks/``, ``study.parquet``,
``study_summary.json`` and the figures, among them ``study_clash_vs_teeth_tooth_count.png``,
``study_clash_vs_teeth_chamfer_angle_rad.png`` and ``study_clash_vs_backlash_rad.png``. An interrupted sweep
continues with ``--resume DIR``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from nsamt_mj import params as params_mod
from nsamt_mj import study
from nsamt_mj.cli import EXIT_FAILED, EXIT_INTERRUPTED, EXIT_OK, PROG, guard
from nsamt_mj.outputs import check_out_dir

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "study_geometry"


def main(argv: list[str] | None = None) -> int:
    return guard(lambda: _main(argv))


def _main(argv: list[str] | None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", type=Path, default=None, help="partial TOML file overriding the defaults")
    parser.add_argument("--samples", type=int, default=8, help="shifts per strategy and grid point (default 8)")
    parser.add_argument("--tooth-counts", type=int, nargs="+", default=[18, 24, 30], help="default 18 24 30")
    parser.add_argument("--chamfer-angles-deg", type=float, nargs="+", default=[60.0],
                        help="β_dog from the shaft axis [°] (default 60)")
    parser.add_argument("--strategy", choices=("active", "conventional", "both"), default="both")
    parser.add_argument("--shift", choices=("up", "down"), default="up", help="up: 1→2, down: 2→1")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    parser.add_argument("--resume", type=Path, default=None, metavar="DIR", help="continue the sweep in DIR")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    args = parser.parse_args(argv)
    if args.resume is not None:
        params, spec = study.resume_inputs(args.resume)
        out = args.resume
    else:
        params = params_mod.load(args.config)
        spec = study.StudySpec(
            samples=args.samples, seed=args.seed, direction=args.shift,
            strategies=("active", "conventional") if args.strategy == "both" else (args.strategy,),
            parameters={"teeth.tooth_count": study.Distribution("grid", tuple(args.tooth_counts)),
                        "teeth.chamfer_angle_rad": study.Distribution(
                            "grid", tuple(math.radians(a) for a in args.chamfer_angles_deg))})
        out = args.out
    check_out_dir(out)
    try:
        _, summ = study.study_job(params, spec, out_dir=out, resume=args.resume is not None)
    except study.StudyInterrupted as exc:
        print(f"{PROG}: {exc}", file=sys.stderr)
        return EXIT_INTERRUPTED if exc.by_user else EXIT_FAILED
    print(json.dumps(summ, indent=2) if args.json else study.summary_table(summ, spec.strategies))
    return EXIT_OK if summ["totals"]["failed"] == 0 else EXIT_FAILED


if __name__ == "__main__":
    raise SystemExit(main())
