"""Sleeve trajectory tracking (Sec. 4, Fig. 12): ESO + backstepping vs PID on the MuJoCo plant.

    python experiments/tracking_backstepping_vs_pid.py [--config FILE] [--out DIR] [--json] [--no-figures]
                                                       [--rerun {save,spawn,serve,connect,off}] [--rerun-file PATH]

The sleeve follows the planned neutral → engaged trajectory under the time-varying disturbance (target ring
aligned, so no tooth touches), once per law from the same state. Prints the table of
:func:`nsamt_mj.jobs.track_table`; writes into ``--out`` (default ``<repo>/out/tracking/``):
``tracking_metrics.json``, ``fig12_*.png`` and one Rerun recording per law (``tracking_backstepping.rrd``,
``tracking_pid.rrd``; the file follows ``--out`` unless ``--rerun-file`` is given).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from nsamt_mj import params as params_mod
from nsamt_mj.jobs import track_job, track_table
from nsamt_mj.rerun_log import add_rerun_args

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "tracking"
RECORDING_NAME = "tracking.rrd"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", type=Path, default=None, help="partial TOML file overriding the defaults")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    parser.add_argument("--json", action="store_true", help="print the metrics as JSON")
    parser.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    add_rerun_args(parser, DEFAULT_OUT / RECORDING_NAME)
    args = parser.parse_args(argv)
    args.rerun_default_save = args.out / RECORDING_NAME  # the recording goes with the other results
    params = params_mod.load(args.config)
    result = track_job(params, out_dir=args.out, rerun_args=args, figures_on=not args.no_figures)
    if args.json:
        print(json.dumps({k: result[k] for k in ("backstepping", "pid", "eso_disturbance_correlation")}, indent=2))
    else:
        print(track_table(result))
        for path in result.get("recordings", []):
            print(f"rerun recording: {path}  (open with: rerun {path})")
        for path in result.get("figures", []):
            print(f"figure: {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
