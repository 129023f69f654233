"""Sleeve trajectory tracking (Sec. 4, Fig. 12): ESO + backstepping vs PID on the MuJoCo plant.

    python experiments/tracking_backstepping_vs_pid.py [--config FILE] [--out DIR] [--json] [--no-figures]
                                                       [--rerun {save,spawn,serve,connect,off}] [--rerun-file PATH]

The sleeve follows the planned neutral → engaged trajectory under the time-varying disturbance (target ring
aligned, so no tooth touches), once per law from the same state. Prints the table of
:func:`nsamt_mj.jobs.track_table`; writes into ``--out`` (default ``<repo>/out/tracking/``):
``tracking_metrics.json``, ``fig12_*.png`` and one Rerun recording per law (``track_backstepping.rrd``,
``track_pid.rrd``; the file follows ``--out`` unless ``--rerun-file`` is given).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from nsamt_mj.cli import add_track_options, cmd_track

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "tracking"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_track_options(parser, DEFAULT_OUT)
    return cmd_track(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
