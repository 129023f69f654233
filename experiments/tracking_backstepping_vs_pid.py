"""Sleeve trajectory tracking (Sec. 4, Fig. 12): ESO + backstepping vs PID on the MuJoCo plant.

    python experiments/tracking_backstepping_vs_pid.py [--config FILE] [--out DIR] [--json] [--no-figures]
        [--save PATH | --stdout | --connect [--url URL] | --serve | --spawn | --headless]

The sleeve follows the planned neutral → engaged trajectory under the time-varying disturbance (target ring
aligned, so no tooth touches), once per law from the same state. Prints the table of
:func:`nsamt_mj.jobs.track_table`; writes into ``--out`` (default ``<repo>/out/tracking/``):
``tracking_metrics.json``, ``fig12_*.png`` and ``track.rrd``, one Rerun file with a recording per law (``--save PATH``
writes it elsewhere).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from nsamt_mj.cli import add_track_options, cmd_track, guard

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "tracking"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_track_options(parser, DEFAULT_OUT)
    args = parser.parse_args(argv)
    return guard(lambda: cmd_track(args))


if __name__ == "__main__":
    raise SystemExit(main())
