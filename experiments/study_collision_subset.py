"""A study's metrics with 1 and 3 colliding sleeve teeth against the full model's (all 24): the check behind
``study.STUDY_COLLIDING_SLEEVE_TEETH``.

    python experiments/study_collision_subset.py [--samples 64] [--teeth 1 3] [--seed 0] [--out DIR] [--json]

Runs the default study (both strategies, 1→2, the default per-shift inputs) once per colliding count, the same
samples each time, and compares them row by row with the full model: clash and engagement classifications that
flip, and per metric the median, p90 and maximum of |x_n − x_full| / |x_full| over the rows. Writes each study into
``--out`` (default ``<repo>/out/study_collision_subset/teeth_<n>/``) and the comparison as
``comparison.json``. 64 samples: ≈ 3-4 min on 2 cores, most of it the full model.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq

from nsamt_mj import study
from nsamt_mj.params import Params

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "study_collision_subset"
METRICS = ("peak_axial_force_n", "peak_loaded_axial_force_n", "peak_circumferential_torque_n_m",
           "clunk_torque_n_m", "shift_time_s", "engagement_time_s", "torque_interruption_s", "shift_energy_j",
           "vehicle_acceleration_min_m_per_s2", "vehicle_acceleration_max_m_per_s2", "physics_steps")
FORCE_FLOOR = {"peak_axial_force_n": 1.0, "peak_loaded_axial_force_n": 1.0}
"""Smallest |x_full| a relative difference is taken of [N]: an active shift's axial peak is 0 without a clash."""


def _table(path: Path) -> dict[str, np.ndarray]:
    data = pq.read_table(path).to_pydict()
    order = np.lexsort((np.asarray(data["sample"]), np.asarray(data["strategy"])))
    return {k: np.asarray(v, dtype=object)[order] for k, v in data.items()}


def compare(full: dict[str, np.ndarray], sub: dict[str, np.ndarray]) -> dict[str, dict]:
    """Per strategy: flips and the relative differences of every metric (row by row, the same samples)."""
    out: dict[str, dict] = {}
    for strategy in sorted(set(full["strategy"])):
        a, b = (full["strategy"] == strategy), (sub["strategy"] == strategy)
        assert np.array_equal(full["sample"][a], sub["sample"][b])
        ca, cb = full["clash_events"][a].astype(float), sub["clash_events"][b].astype(float)
        row: dict = {"shifts": int(a.sum()), "clashes_full": int((ca > 0).sum()), "clashes": int((cb > 0).sum()),
                     "clash_flips": int(((ca > 0) != (cb > 0)).sum()), "clash_count_changes": int((ca != cb).sum()),
                     "engaged_flips": int((full["engaged"][a] != sub["engaged"][b]).sum())}
        for name in METRICS:
            x, y = full[name][a].astype(float), sub[name][b].astype(float)
            scale = np.maximum(np.abs(x), FORCE_FLOOR.get(name, 0.0))
            with np.errstate(divide="ignore", invalid="ignore"):
                rel = np.abs(y - x) / scale
            rel = rel[np.isfinite(rel)]
            row[name] = {"median": float(np.median(rel)), "p90": float(np.quantile(rel, 0.9)), "max": float(rel.max()),
                         "median_full": float(np.median(x)), "median_subset": float(np.median(y))}
        out[strategy] = row
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--samples", type=int, default=64, help="shifts per strategy (default 64)")
    parser.add_argument("--teeth", type=int, nargs="+", default=[1, 3], help="colliding counts (default 1 3)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--json", action="store_true", help="print the comparison as JSON")
    args = parser.parse_args(argv)
    base = Params()
    full_count = base.teeth.tooth_count
    tables = {}
    for n in sorted({full_count, *args.teeth}):
        spec = study.StudySpec(samples=args.samples, seed=args.seed, chunk_size=max(1, args.samples // 2),
                               parameters={"simulation.colliding_sleeve_teeth": study.Distribution("fixed", (n,))})
        study.study_job(base, spec, out_dir=args.out / f"teeth_{n}", executor=study.local_executor,
                                    executor_name=study.LOCAL_EXECUTOR_NAME, figures_on=False, progress="off")
        tables[n] = _table(args.out / f"teeth_{n}" / "study.parquet")
    report = {f"{n}_of_{full_count}": compare(tables[full_count], tables[n]) for n in args.teeth}
    (args.out / "comparison.json").write_text(json.dumps(report, indent=2))
    if args.json:
        print(json.dumps(report, indent=2))
        return 0
    for label, per in report.items():
        for strategy, row in per.items():
            print(f"{label} {strategy}: {row['shifts']} shifts, clashes {row['clashes_full']} → {row['clashes']}, "
                  f"{row['clash_flips']} clash and {row['engaged_flips']} engagement flips")
            for name in METRICS:
                m = row[name]
                print(f"    {name:36s} |Δ|/|x| median {m['median']:.1e}  p90 {m['p90']:.1e}  max {m['max']:.1e}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
