"""How often the real-time tracking run (Fig. 14) holds a true 1 kHz, per scheduling setting, on this machine now.

    python experiments/hil_timing.py [--repeats 3] [--settings normal rt rt-pin] [--rt-priority 10] [--hold 0.3]
        [--config FILE] [--out DIR] [--json]

Runs ``nsamt-mj hil --job track --rtf 1`` ``--repeats`` times per setting, the settings interleaved (so that they
share the machine's load as it comes and goes), and reports per run: the plant's and the controller's share of
ticks that met their deadline, the plant's work per tick (p50/p99/max), its worst wake-up latency, the machine's
load average and busy share during the ticks, the stalls (≥ 2 ms lost at once) and the misses that followed them,
and the sleeve against the offline run (lag, difference after it). ``--hold`` lengthens the run's holding (0.3 s: the
paper's case).
Settings: ``normal`` (the normal scheduler, ``--rt-priority 0``), ``rt`` (SCHED_FIFO, the default), ``rt-pin``
(also ``--pin``), ``rt-plant-sleeps`` (the plant busy-waits only the controller's 100 µs before each tick instead of
its whole period, ``--plant-spin-us 100``: the previous default), ``rt-both-spin`` (the controller too busy-waits its
whole period, ``--spin-us 1000``). The default runs the first three. Writes
``<out>/hil_timing.json`` (default ``<repo>/out/hil/``).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
from pathlib import Path

from nsamt_mj import params as params_mod
from nsamt_mj.cli import guard
from nsamt_mj.hil.clock import DEFAULT_SPIN_S
from nsamt_mj.hil.job import HilJob
from nsamt_mj.hil.session import run_job
from nsamt_mj.hil.settings import LinkSettings
from nsamt_mj.tables import table

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "hil"
SETTINGS = ("normal", "rt", "rt-pin", "rt-plant-sleeps", "rt-both-spin")
DEFAULT_SETTINGS = SETTINGS[:3]


def link_settings(name: str, priority: int) -> LinkSettings:
    # At a real-time factor of 1 the period is the control period, 1 ms.
    busy_waits = {"rt-plant-sleeps": {"plant_spin_s": DEFAULT_SPIN_S}, "rt-both-spin": {"spin_s": 1e-3}}
    return LinkSettings(real_time_factor=1.0, rt_priority=None if name == "normal" else priority,
                        pin_cpus=name == "rt-pin", **busy_waits.get(name, {}))


def one_run(name: str, params, priority: int, scratch: Path, hold_s: float) -> dict:
    r = run_job(HilJob("track", hold_s=hold_s), params, link_settings(name, priority), role="both", out_dir=scratch,
                figures_on=False)
    plant, ctrl = r["plant"]["timing"], r["controller"]["timing"]
    c = r["comparison"]["sleeve_position"]
    return {"setting": name, "load_average_1min": os.getloadavg()[0], "machine_busy_percent":
            r["load"]["machine_busy_percent"], "other_work_percent": r["load"]["other_work_percent"],
            "steal_percent": r["load"].get("steal_percent"),
            "scheduling": r["plant"]["cpu"].get("scheduling"),
            "plant_ticks": plant["ticks"], "plant_hit_percent": plant["deadline_hit_percent"],
            "plant_work_ms": plant["work_ms"], "plant_stalls_ms": plant["stall_ms"],
            "plant_misses_after_stalls": plant["misses_after_stalls"],
            "plant_wake_latency_max_us": plant["wake_latency_us"]["max"],
            "controller_hit_percent": ctrl["deadline_hit_percent"], "controller_work_ms": ctrl["work_ms"],
            "lag_ms": c["lag_ms"], "max_difference_mm": c["max_difference_mm"],
            "max_difference_after_lag_mm": c["max_difference_after_lag_mm"]}


def run(args: argparse.Namespace) -> int:
    p = params_mod.load(args.config)
    runs = []
    with tempfile.TemporaryDirectory() as scratch:
        for i in range(args.repeats):
            for name in args.settings:
                runs.append(one_run(name, p, args.rt_priority, Path(scratch), args.hold) | {"repeat": i})
                print(f"{name} #{i}: plant {runs[-1]['plant_hit_percent']:.1f} % on time", file=sys.stderr,
                      flush=True)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "hil_timing.json").write_text(json.dumps({"runs": runs, "cpus": os.cpu_count()}, indent=2))
    if args.json:
        json.dump(runs, sys.stdout, indent=2)
        print()
        return 0
    rows = [[r["setting"], f"{r['load_average_1min']:.1f}", f"{r['other_work_percent']:.0f}",
             "—" if r["steal_percent"] is None else f"{r['steal_percent']:.1f}",
             f"{r['plant_ticks']}", f"{r['plant_hit_percent']:.1f}",
             f"{len(r['plant_stalls_ms'])} / {r['plant_misses_after_stalls']}",
             "/".join(f"{r['plant_work_ms'][k]:.2f}" for k in ("p50", "p99", "max")),
             f"{r['plant_wake_latency_max_us'] / 1e3:.1f}", f"{r['controller_hit_percent']:.1f}",
             f"{r['lag_ms']:.3f}", f"{r['max_difference_after_lag_mm']:.4f}"] for r in runs]
    print(table(rows, ["setting", "load", "other work [%]", "steal [%]", "plant ticks", "plant on time [%]",
                       "stalls / misses after them",
                       "plant work p50/p99/max [ms]", "worst wake [ms]", "controller on time [%]", "lag [ms]",
                       "after lag [mm]"]))
    print(f"results: {args.out / 'hil_timing.json'}")
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--settings", nargs="+", choices=SETTINGS, default=list(DEFAULT_SETTINGS))
    parser.add_argument("--rt-priority", type=int, default=10)
    parser.add_argument("--hold", type=float, default=0.3)
    parser.add_argument("--config", type=Path, default=None)
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    return guard(lambda: run(args))


if __name__ == "__main__":
    raise SystemExit(main())
