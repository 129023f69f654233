"""The bench's one tick of command delay, offline: how the shift reacts when each command acts one tick later.

    python experiments/hil_command_delay.py [--angles-deg 0 2.5 5 7.5 10] [--delays 0 1] [--shift up|down]
        [--told] [--config FILE] [--out DIR] [--json]

The real-time run (``nsamt-mj hil``) applies the command computed from the measurement of tick k at tick k+1: its
controller samples, computes and writes within its own tick, as on the paper's bench. This script runs the same
plant and TCU as ``nsamt-mj hil --job shift`` (:func:`nsamt_mj.hil.job.make_plant`, :func:`make_controller`) in the
offline closed loop, with the commands held back by 0, 1, … ticks and nothing else changed, so the effect of the
delay alone is measured, free of the wall clock: the speed and angle difference at the tips (point B), the clash
events, the peak axial force, the shift time. With 0 ticks it is the offline run of ``nsamt-mj shift`` (checked).
``--told`` adds, for every delay, the TCU told it (``nsamt-mj hil --tcu-delay-ticks``, ``Tcu(command_delay_ticks)``).
Writes ``<out>/hil_command_delay.json`` (default ``<repo>/out/hil/``).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from pathlib import Path

import numpy as np

from nsamt_mj import params as params_mod
from nsamt_mj.cli import guard
from nsamt_mj.hil.cli import format_value
from nsamt_mj.hil.job import HilJob, make_controller, make_plant, sequencer_summary, shift_summary
from nsamt_mj.interfaces import Commands, Controller
from nsamt_mj.shift import run_shift
from nsamt_mj.tables import table

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "hil"
KEYS = ("tips_delta_omega_rad_per_s", "tips_delta_theta_deg", "clash_events", "peak_axial_force_n",
        "shift_time_s", "torque_recovered")


class DelayedCommands:
    """A controller whose shift voltage and torque demand act ``ticks`` ticks after they are computed; before the
    first ones the outputs hold the initial state (no voltage, the drive motor's initial torque), as on the bench.
    The logged signals stay those of the tick (what the controller had then)."""

    def __init__(self, controller: Controller, ticks: int, *, hold_drive_torque_n_m: float) -> None:
        self.controller, self.ticks = controller, ticks
        self._queue = [(np.zeros(1), np.full(1, hold_drive_torque_n_m))] * ticks

    @property
    def done(self) -> np.ndarray:
        return self.controller.done

    def step(self, meas) -> Commands:
        cmd = self.controller.step(meas)
        self._queue.append((cmd.shift_voltage_v.copy(), cmd.drive_torque_demand_n_m.copy()))
        volt, torque = self._queue.pop(0)
        return Commands(shift_voltage_v=volt, drive_torque_demand_n_m=torque, signals=cmd.signals)


def run_delayed(job: HilJob, params, ticks: int) -> dict:
    """One shift of ``job`` offline with its commands ``ticks`` ticks late (its TCU told ``job.tcu_delay_ticks``);
    its metrics as the real-time run's."""
    plant = make_plant(job, params)
    tcu = make_controller(job, params)
    ctrl = DelayedCommands(tcu, ticks, hold_drive_torque_n_m=plant.initial_drive_torque_n_m)
    result = plant.loop.run(ctrl, plant.initial, plant.duration_s, [plant.contact])
    return shift_summary(job, params, plant.contact.result(), sequencer_summary(tcu), result.duration_s,
                         bool(result.failed[0]), result.failure_reason[0])


def run(args: argparse.Namespace) -> int:
    p = params_mod.load(args.config)
    rows, results = [], []
    for strategy in ("active", "conventional"):
        for angle in args.angles_deg:
            job = HilJob("shift", strategy=strategy, direction=args.shift, initial_angle_rad=math.radians(angle))
            by_delay = {str(d): run_delayed(job, p, d) for d in args.delays}
            if args.told:
                by_delay |= {f"{d}, told": run_delayed(dataclasses.replace(job, tcu_delay_ticks=d), p, d)
                             for d in args.delays if d > 0}
            if "0" in by_delay:
                offline = run_shift(p, strategy, [job.initial_angle_rad], direction=args.shift).metrics.summary(0)
                same = all(by_delay["0"][k] == offline[k] for k in KEYS)
                if not same:
                    raise SystemExit(f"{strategy} {angle}°: 0 ticks of delay differs from `nsamt-mj shift`: "
                                     f"{[(k, by_delay['0'][k], offline[k]) for k in KEYS]}")
            results.append({"strategy": strategy, "initial_angle_deg": angle,
                            "by_delay_ticks": by_delay})
            for d, m in by_delay.items():
                rows.append([strategy, f"{angle:g}", d] + [format_value(m[k]) for k in KEYS])
            print(f"{strategy} {angle:g}° done", file=sys.stderr, flush=True)
    out = {"shift": args.shift, "control_period_s": p.simulation.control_period_s, "runs": results}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "hil_command_delay.json").write_text(json.dumps(out, indent=2))
    if args.json:
        json.dump(out, sys.stdout, indent=2)
        print()
    else:
        print(table(rows, ["strategy", "angle [°]", "delay [ticks]", "Δω tips [rad/s]", "Δθ tips [°]", "clashes",
                           "peak axial [N]", "shift time [s]", "recovered"]))
        print(f"results: {args.out / 'hil_command_delay.json'}")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--angles-deg", type=float, nargs="+", default=[0.0, 2.5, 5.0, 7.5, 10.0])
    parser.add_argument("--delays", type=int, nargs="+", default=[0, 1])
    parser.add_argument("--shift", choices=("up", "down"), default="up")
    parser.add_argument("--told", action="store_true", help="also the TCU told each delay")
    parser.add_argument("--config", type=Path, default=None)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    return guard(lambda: run(args))


if __name__ == "__main__":
    raise SystemExit(main())
