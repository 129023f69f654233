"""Benchmarks, measured in one run so the numbers are comparable as ratios.

    python experiments/benchmarks.py [--json] [--only NAME ...]

Rows:
- ``mj_step_*``: µs per ``mj_step`` of the default model with the teeth apart, with the flanks engaged under load,
  and with the tips blocked (sleeve pressed head-on onto ring 2).
- ``control_tick_*``: µs per control tick of ESO + backstepping + trajectory sample, for 1 simulation and per
  simulation for 1024.
- ``shift_vs_replay``: wall time of one default shift through the closed loop vs MuJoCo alone replaying the same
  controls (ratio).
- ``rerun_save_vs_off``: wall time of the default shift with Rerun saving every step to a file vs Rerun off (ratio).
"""

from __future__ import annotations

import argparse
import json
import time
from collections.abc import Callable

import mujoco

from nsamt_mj import geometry
from nsamt_mj.model import Index, compile_model
from nsamt_mj.params import Params
from nsamt_mj.state import make_state


def _time_steps(model: mujoco.MjModel, data: mujoco.MjData, n: int, before: Callable[[], None] | None = None
                ) -> float:
    for _ in range(200):  # settle into the regime
        mujoco.mj_step(model, data)
    t = time.perf_counter()
    for _ in range(n):
        mujoco.mj_step(model, data)
    return (time.perf_counter() - t) / n * 1e6


def bench_mj_step(n: int = 5000) -> dict[str, float]:
    """µs per mj_step in the three contact regimes, and the contact counts seen."""
    p = Params()
    model = compile_model(p)
    idx = Index.of(model)
    layout = geometry.axial_layout(p.teeth)
    data = mujoco.MjData(model)
    out: dict[str, float] = {}

    make_state(model, p, sleeve_position_m=0.0, output_speed_rad_per_s=150.0, motor_speed_rad_per_s=300.0
               ).load(model, data)
    out["mj_step_teeth_apart_us"] = _time_steps(model, data, n)
    out["contacts_teeth_apart"] = float(data.ncon)

    # Engaged in gear 1, the drive motor pulling the vehicle: torque through the flanks.
    make_state(model, p, sleeve_position_m=-layout.engaged_m, output_speed_rad_per_s=150.0,
               motor_speed_rad_per_s=150.0 * p.driveline.gear1_ratio, drive_torque_n_m=100.0).load(model, data)
    data.ctrl[idx.ctrl["drive_motor"]] = 100.0
    data.ctrl[idx.ctrl["road_load"]] = -p.driveline.road_load_n_m
    out["mj_step_flanks_engaged_us"] = _time_steps(model, data, n)
    out["contacts_flanks_engaged"] = float(data.ncon)

    # Tips blocked: head-on, pressed by the shift motor.
    make_state(model, p, sleeve_position_m=layout.tips_meet_m, output_speed_rad_per_s=0.0,
               motor_speed_rad_per_s=0.0, relative_angle_ring2_rad=geometry.pitch_rad(p.teeth) / 2
               ).load(model, data)
    data.ctrl[idx.ctrl["shift_motor"]] = 6.0
    out["mj_step_tips_blocked_us"] = _time_steps(model, data, n)
    out["contacts_tips_blocked"] = float(data.ncon)
    return out


BENCHES: dict[str, Callable[[], dict[str, float]]] = {"mj_step": bench_mj_step}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--json", action="store_true", help="print the rows as one JSON object")
    parser.add_argument("--only", nargs="*", default=None, choices=sorted(BENCHES), help="run only these")
    args = parser.parse_args(argv)
    rows: dict[str, float] = {}
    for name, fn in BENCHES.items():
        if args.only and name not in args.only:
            continue
        rows.update(fn())
    if args.json:
        print(json.dumps(rows, indent=2))
    else:
        width = max(len(k) for k in rows)
        for k, v in rows.items():
            print(f"{k.ljust(width)}  {v:12.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
