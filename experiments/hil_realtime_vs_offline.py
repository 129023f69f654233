"""Real-time 1 kHz run vs the offline closed loop (Sec. 5.1, Fig. 14), for the tracking job and both shifts.

    python experiments/hil_realtime_vs_offline.py [--config FILE] [--out DIR] [--json] [--no-figures]
        [--rtf F] [--initial-angle-deg A] [--shift up|down] [--pin] ...

For each job (``track``, then ``shift`` with the active and the conventional strategy) the controller runs in its own
process at a fixed wall-clock rate and the MuJoCo plant in another, paced at the real-time factor it can hold
(measured first, or ``--rtf``), over loopback UDP; the run is compared with the offline run of the same job. The
options are those of ``nsamt-mj hil`` (``--job`` and ``--strategy`` are ignored: every job runs). Writes into
``--out`` (default ``<repo>/out/hil/``): ``hil_<job>.json`` and ``hil_<job>.png`` per job and
``hil_summary.json`` with all of them.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from nsamt_mj import params as params_mod
from nsamt_mj.cli import guard
from nsamt_mj.hil.cli import add_hil_options, jobs_from_args, settings_from_args, summary_table
from nsamt_mj.hil.session import run_job

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "hil"


def run(args: argparse.Namespace) -> int:
    p = params_mod.load(args.config)
    settings = settings_from_args(args)
    results = {}
    for job_kind in ("track", "shift"):
        args.job, args.strategy = job_kind, "both"
        for job in jobs_from_args(args):
            results[job.name] = run_job(job, p, settings, role="both", out_dir=args.out,
                                        figures_on=not args.no_figures)
            if not args.json:
                print(summary_table(results[job.name]), flush=True)
    (args.out / "hil_summary.json").write_text(json.dumps(results, indent=2))
    if args.json:
        json.dump(results, sys.stdout, indent=2)
        print()
    else:
        print(f"results: {args.out}/hil_summary.json, figures: {args.out}/hil_*.png")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_hil_options(parser)
    parser.set_defaults(out=DEFAULT_OUT)
    args = parser.parse_args(argv)
    return guard(lambda: run(args))


if __name__ == "__main__":
    raise SystemExit(main())
