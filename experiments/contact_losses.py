"""Single-step contact losses and single-step force spikes over a sweep of conventional shifts, from every step.

    python experiments/contact_losses.py [--config FILE] [--shift {up,down}] [--angles N] [--strategy S]
        [--out DIR] [--json]

N initial relative angles (default 64) evenly over one tooth pitch, starting half a pitch before the aligned angle
(as ``alignment_sweep_angles.py``), are shifted in one batch; an observer keeps the target ring's axial tooth force
of every simulation at every physics step. Counted per shift:

- single-step contact losses: a step below 1 N with both neighbours above 20 N
  (:func:`nsamt_mj.contact_checks.single_step_losses`, the issue's definition);
- single-step spikes: a step above 1 kN and more than 5× both neighbours (what an edge of one convex piece meeting a
  sliding tooth gives, a force no impact builds up in one 20 µs step);

with the largest ratio of a step's force to its neighbours', the peak axial force and where the sleeve was then.

Prints a table (``--json``: the result as JSON) and writes ``contact_losses_<up|down>.json`` into ``--out`` (default
``<repo>/out/contact/``).
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import numpy as np

from nsamt_mj import geometry
from nsamt_mj import params as params_mod
from nsamt_mj.contact_checks import single_step_losses
from nsamt_mj.driveline import ShiftDirection
from nsamt_mj.params import Params
from nsamt_mj.shift import run_shift
from nsamt_mj.sim import contact_wrench
from nsamt_mj.tables import table

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "contact"
DEFAULT_ANGLES = 64
SPIKE_FORCE_N = 1000.0
SPIKE_RATIO = 5.0


class AxialForceRecorder:
    """Observer: the axial force of ``ring`` on the sleeve at every step of every simulation while it runs."""

    def __init__(self, loop, ring: int) -> None:
        self.index, self.ring = loop.index, ring
        self.force: list[list[np.ndarray]] = [[] for _ in range(loop.nsim)]
        self.sleeve: list[list[np.ndarray]] = [[] for _ in range(loop.nsim)]

    def on_tick(self, record) -> None:
        axial, _ = contact_wrench(record.sensordata, self.index, self.ring)
        x = record.qpos[..., self.index.qpos["sleeve"]]
        for i in np.flatnonzero(record.active):
            self.force[i].append(axial[i].copy())
            self.sleeve[i].append(x[i].copy())


def spikes(force: np.ndarray) -> tuple[int, float]:
    """(steps above :data:`SPIKE_FORCE_N` and :data:`SPIKE_RATIO` × both neighbours, the largest ratio of a step above
    20 N to its larger neighbour)."""
    f = np.asarray(force)
    mid, nb = f[1:-1], np.maximum(np.abs(f[:-2]), np.abs(f[2:]))
    count = int(np.sum((mid > SPIKE_FORCE_N) & (mid > SPIKE_RATIO * nb)))
    ratio = np.where(mid > 20.0, mid / np.maximum(nb, 1.0), 0.0)
    return count, float(ratio.max()) if ratio.size else 0.0


def sweep(params: Params, direction: ShiftDirection, n_angles: int, strategy: str = "conventional") -> dict:
    p = geometry.pitch_rad(params.teeth)
    angles = geometry.ALIGNED_RELATIVE_ANGLE_RAD - p / 2 + p * np.arange(n_angles) / n_angles
    ring = 2 if direction is ShiftDirection.UP else 1
    recorders: list[AxialForceRecorder] = []

    def make(loop):
        recorders.append(AxialForceRecorder(loop, ring))
        return recorders

    t0 = time.perf_counter()
    run = run_shift(params, strategy, angles, direction=direction, trace_sim=None, observers=make)
    wall = time.perf_counter() - t0
    rows = []
    for i, angle in enumerate(angles):
        f = np.concatenate(recorders[0].force[i])
        x = np.concatenate(recorders[0].sleeve[i])
        n_spikes, ratio = spikes(f)
        k = int(np.argmax(f))
        rows.append({"initial_angle_deg": math.degrees(angle), "losses": single_step_losses(f), "spikes": n_spikes,
                     "max_step_ratio": ratio, "peak_axial_force_n": float(f[k]),
                     "sleeve_at_peak_mm": float(abs(x[k]) * 1e3),
                     "torque_recovered": bool(run.metrics.torque_recovered[i])})
    losses = np.array([r["losses"] for r in rows])
    n_spikes = np.array([r["spikes"] for r in rows])
    return {"direction": direction.value, "strategy": strategy, "angles": n_angles, "ring": ring,
            "shifts_with_losses": int(np.sum(losses > 0)), "losses_total": int(losses.sum()),
            "shifts_with_spikes": int(np.sum(n_spikes > 0)), "spikes_total": int(n_spikes.sum()),
            "max_step_ratio": max(r["max_step_ratio"] for r in rows),
            "peak_axial_force_max_n": max(r["peak_axial_force_n"] for r in rows),
            "wall_time_s": wall, "shifts": rows}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", type=Path, default=None, help="partial TOML file overriding the defaults")
    parser.add_argument("--shift", choices=("up", "down"), default="up", help="up: 1→2, down: 2→1")
    parser.add_argument("--angles", type=int, default=DEFAULT_ANGLES,
                        help=f"number of initial angles over one pitch (default {DEFAULT_ANGLES})")
    parser.add_argument("--strategy", choices=("conventional", "active"), default="conventional")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    args = parser.parse_args(argv)
    if args.angles < 1:
        parser.error(f"--angles {args.angles} must be ≥ 1")
    result = sweep(params_mod.load(args.config), ShiftDirection(args.shift), args.angles, args.strategy)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / f"contact_losses_{args.shift}.json").write_text(json.dumps(result, indent=2))
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    flagged = [r for r in result["shifts"] if r["losses"] or r["spikes"]]
    print(table([[f"{r['initial_angle_deg']:.3f}", str(r["losses"]), str(r["spikes"]), f"{r['max_step_ratio']:.1f}",
                  f"{r['peak_axial_force_n']:.1f}", f"{r['sleeve_at_peak_mm']:.3f}"] for r in flagged],
                ["initial angle [°]", "losses", "spikes", "max step ratio", "peak axial [N]", "|x| at peak [mm]"])
          if flagged else "no shift with a single-step loss or spike")
    print(f"{args.strategy} {args.shift}shift, {args.angles} angles, ring {result['ring']}: "
          f"{result['shifts_with_losses']} shifts with single-step losses ({result['losses_total']} in all), "
          f"{result['shifts_with_spikes']} with single-step spikes ({result['spikes_total']}); largest step ratio "
          f"{result['max_step_ratio']:.1f}; peak axial force max {result['peak_axial_force_max_n']:.1f} N "
          f"({result['wall_time_s']:.0f} s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
