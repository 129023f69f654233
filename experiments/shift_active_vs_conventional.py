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
from pathlib import Path

from nsamt_mj.cli import add_shift_options, cmd_shift

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "shift"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_shift_options(parser, DEFAULT_OUT)
    return cmd_shift(parser.parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
