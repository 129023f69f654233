"""The full shift (Sec. 3.1, Fig. 11): active speed-and-angle alignment vs the conventional speed threshold.

    python experiments/shift_active_vs_conventional.py [--config FILE] [--shift {up,down}] [--initial-angle-deg DEG]
        [--law {backstepping,pid}] [--strategy {active,conventional,both}] [--out DIR] [--json] [--no-figures]
        [--save PATH | --stdout | --connect [--url URL] | --serve | --spawn | --headless]

One shift per strategy from the same initial state (the options of ``nsamt-mj shift``). Prints the table of
:func:`nsamt_mj.jobs.shift_table`; writes into ``--out`` (default ``<repo>/out/shift/``):
``shift_<up|down>_metrics.json``, ``params.toml``, ``fig11_<up|down>_*.png`` and ``shift_<up|down>.rrd``, one Rerun
file with a recording per strategy (``--save PATH`` writes it elsewhere, ``--stdout`` pipes it into ``rerun -``).
Exit status 1 if a strategy did not engage and recover the torque through the teeth.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from nsamt_mj.cli import add_shift_options, cmd_shift, guard

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "shift"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_shift_options(parser, DEFAULT_OUT)
    args = parser.parse_args(argv)
    return guard(lambda: cmd_shift(args))


if __name__ == "__main__":
    raise SystemExit(main())
