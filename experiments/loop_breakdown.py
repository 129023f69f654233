"""Where a study chunk's time goes: the wall time of each part of ``ClosedLoop.run``, per chunk.

    python experiments/loop_breakdown.py [--samples 64] [--strategies active conventional] [--json]

Runs the first chunk of each strategy of the study ``nsamt-mj study --samples N`` as a study's worker runs it (one
thread, the contact gate on, one colliding sleeve tooth, no drawn-only geoms; as ``benchmarks.py study_throughput``)
with a timer around each part of the loop's tick: MuJoCo's rollout, the controller (the TCU), each observer (the
contact metrics), the sensor models' read and observe, the contact gate, the measurements, the environment's controls
and the subset expansion; "loop, the rest" is the loop's own statements. The Python is everything but the rollout;
"rollout / run" is the share of the loop that is physics, the number the study-throughput ratio approaches. The
timers cost ≈ 1 µs a call (≈ 10 a tick). Run it on a quiet machine: a busy one slows the rollout and the Python
alike, but not evenly.
"""

from __future__ import annotations

import argparse
import collections
import json
import time

import numpy as np

from nsamt_mj import sim as sim_mod
from nsamt_mj.params import Params
from nsamt_mj.shift import run_shift
from nsamt_mj.study import StudySpec, plan_study, worker_params

_TIMED_LOOP_METHODS = {"_rollout": "rollout", "measurements": "measurements", "_expand": "expand"}


def _timed(obj, name: str, label: str, acc: dict[str, float]) -> None:
    """Replace ``obj.name`` by itself with a wall-time accumulator under ``label``."""
    f = getattr(obj, name)

    def timed(*a, **k):
        t = time.perf_counter()
        try:
            return f(*a, **k)
        finally:
            acc[label] += time.perf_counter() - t

    setattr(obj, name, timed)


def breakdown(strategy: str, samples: int) -> dict[str, float]:
    """Seconds per part of the first chunk of ``strategy`` in the study of ``samples`` per strategy."""
    spec = StudySpec(samples=samples)
    chunk = next(c for c in plan_study(Params(), spec).chunks if c.strategy == strategy)
    rows = {k: np.asarray(v) for k, v in chunk.rows.items()}
    p = worker_params(Params(), nthread=1)
    acc: dict[str, float] = collections.defaultdict(float)
    init, run = sim_mod.ClosedLoop.__init__, sim_mod.ClosedLoop.run

    def timed_init(loop, *a, **k):
        init(loop, *a, **k)
        for name, label in _TIMED_LOOP_METHODS.items():
            _timed(loop, name, label, acc)
        if loop.sensors is not None:
            _timed(loop.sensors, "read", "sensor models: read", acc)
            _timed(loop.sensors, "observe", "sensor models: observe", acc)
        _timed(loop.environment, "controls", "environment controls", acc)
        if loop.contact_gate is not None:
            _timed(loop.contact_gate, "free", "contact gate: free", acc)
            _timed(loop.contact_gate, "verify", "contact gate: verify", acc)

    def timed_run(loop, controller, initial, duration_s, observers=()):
        _timed(controller, "step", "controller (TCU)", acc)
        for obs in observers:
            _timed(obs, "on_tick", f"observer {type(obs).__name__}", acc)
        t = time.perf_counter()
        try:
            return run(loop, controller, initial, duration_s, observers)
        finally:
            acc["run"] += time.perf_counter() - t

    sim_mod.ClosedLoop.__init__, sim_mod.ClosedLoop.run = timed_init, timed_run
    try:
        t0 = time.perf_counter()
        run_shift(p, strategy, rows["initial_angle_rad"], direction=spec.direction, trace_sim=None,
                  output_speed_rad_per_s=rows["output_speed_rad_per_s"], road_load_n_m=rows["road_load_n_m"],
                  sim_ids=np.asarray(rows["sample"], np.int64), nthread=1)
        total = time.perf_counter() - t0
    finally:
        sim_mod.ClosedLoop.__init__, sim_mod.ClosedLoop.run = init, run
    parts = {k: v for k, v in acc.items() if k != "run"}
    out = {"chunk_size": float(len(rows["sample"])), "run_shift_s": total, "set_up_and_results_s": total - acc["run"],
           "run_s": acc["run"]}
    out.update({f"{k}_s": v for k, v in sorted(parts.items(), key=lambda kv: -kv[1])})
    out["loop, the rest_s"] = acc["run"] - sum(parts.values())
    out["python_s"] = acc["run"] - acc["rollout"]
    out["rollout_over_run"] = acc["rollout"] / acc["run"]
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--samples", type=int, default=StudySpec().samples,
                        help="samples per strategy of the study whose first chunks are timed (500: the 1000-shift "
                             "study, 128 per chunk)")
    parser.add_argument("--strategies", nargs="+", default=list(StudySpec().strategies),
                        choices=list(StudySpec().strategies))
    parser.add_argument("--json", action="store_true", help="print the rows as one JSON object")
    args = parser.parse_args(argv)
    if args.samples < 1:
        parser.error(f"--samples = {args.samples}; valid range: at least 1")
    try:
        rows = {s: breakdown(s, args.samples) for s in args.strategies}
    except KeyboardInterrupt:
        print("interrupted")
        return 130
    if args.json:
        print(json.dumps(rows, indent=2))
        return 0
    names = list(dict.fromkeys(k for r in rows.values() for k in r))
    width = max(len(n) for n in names)
    print(" " * width + "".join(f"{s:>14s}" for s in rows))
    for n in names:
        print(n.ljust(width) + "".join(f"{r.get(n, float('nan')):14.3f}" for r in rows.values()))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
