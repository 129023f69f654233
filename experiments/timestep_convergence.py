"""Timestep convergence of the shift table's headline metrics: default shifts at dt and at dt/2.

    python experiments/timestep_convergence.py [--config FILE] [--angles-deg A ...] [--out DIR] [--json]

Both strategies shift 1→2 from each initial relative angle (default 8 angles over one pitch's clash-free and
clashing range) at the model's timestep dt and at dt/2, the control period unchanged, with the fixed settle time
and 3 colliding sleeve teeth as a study does, the controllers reading the exact state (``sensors.mode = "ideal"``:
the sensor models sample on the physics step, so with them dt would also change what the TCU measures). For every
headline metric (shift and engagement time, peak axial force during the engagement and under load, peak
circumferential torque, clunk torque, peak jerk, vehicle acceleration min/max, torque interruption) it reports the
relative change |m(dt) − m(dt/2)|/|m(dt/2)|: median, p90 and max over the shifts of each strategy and over both
(the issue's criterion: ≤ 5 % at the median).
:func:`nsamt_mj.validation.shift_timestep_convergence` does the work; ``nsamt-mj validate --only shift_timestep``
runs four of them (−3°, 2°, 5°, 9°).

Prints a table (``--json``: the result as JSON) and writes ``timestep_convergence.json`` into ``--out`` (default
``<repo>/out/convergence/``).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from nsamt_mj import params as params_mod
from nsamt_mj.tables import table
from nsamt_mj.validation import SHIFT_CONVERGENCE_METRICS, shift_timestep_convergence

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "convergence"
ANGLES_DEG = (-9.0, -6.0, -3.0, 0.5, 2.0, 5.0, 7.0, 9.0)
"""Initial relative angles [°] (the pitch is 15° at 24 teeth): aligned, the default 5°, and towards both edges."""


def _stats(values: np.ndarray) -> dict[str, float | int | None]:
    finite = values[np.isfinite(values)]
    if len(finite) == 0:
        return {"median": None, "p90": None, "max": None, "n": 0}
    return {"median": float(np.median(finite)), "p90": float(np.percentile(finite, 90)), "max": float(finite.max()),
            "n": len(finite)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", type=Path, default=None, help="partial TOML file overriding the defaults")
    parser.add_argument("--angles-deg", type=float, nargs="+", default=list(ANGLES_DEG),
                        help="initial relative angles [°]")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    args = parser.parse_args(argv)
    params = params_mod.load(args.config)
    start = time.perf_counter()
    changes = shift_timestep_convergence(params, args.angles_deg)
    wall = time.perf_counter() - start
    result: dict = {"timestep_s": params.simulation.timestep_s, "angles_deg": list(args.angles_deg),
                    "wall_s": wall, "metrics": {}}
    for name in SHIFT_CONVERGENCE_METRICS:
        both = np.concatenate([changes[s][name] for s in changes])
        result["metrics"][name] = {**{s: _stats(changes[s][name]) for s in changes}, "both": _stats(both),
                                   "per_shift": {s: [None if not np.isfinite(v) else float(v)
                                                     for v in changes[s][name]] for s in changes}}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "timestep_convergence.json").write_text(json.dumps(result, indent=2))
    if args.json:
        print(json.dumps(result, indent=2))
        return 0

    def pct(x: float | None) -> str:
        return "—" if x is None else f"{100 * x:.2f}"

    strategies = list(changes)
    rows = [[name, *(pct(result["metrics"][name][s]["median"]) for s in strategies),
             pct(result["metrics"][name]["both"]["median"]), pct(result["metrics"][name]["both"]["p90"]),
             pct(result["metrics"][name]["both"]["max"])] for name in SHIFT_CONVERGENCE_METRICS]
    print(f"dt = {params.simulation.timestep_s:g} s vs dt/2, {len(args.angles_deg)} angles per strategy, "
          f"{wall:.0f} s wall; relative change [%]")
    print(table(rows, ["metric", *(f"median {s}" for s in strategies), "median both", "p90 both", "max both"]))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
