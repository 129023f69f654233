"""``nsamt-mj hil``: the real-time run's command line (hooked into :mod:`nsamt_mj.cli` by :func:`add_hil_parser`)."""

from __future__ import annotations

import argparse
import json
import math
import sys
import textwrap
from pathlib import Path

from nsamt_mj.errors import ParameterError
from nsamt_mj.hil.clock import DEFAULT_SPIN_S, STALL_S
from nsamt_mj.hil.protocol import DEFAULT_CONTROLLER_PORT, DEFAULT_PLANT_PORT, HilError
from nsamt_mj.hil.settings import DEFAULT_RT_PRIORITY, ROLES, Faults, LinkSettings
from nsamt_mj.tables import table

DEFAULT_OUT = Path("out") / "hil"


DEADLINE_TARGET_PERCENT = 99.0
"""The share of ticks on time that a run of ``--repeat`` counts as met (the Fig. 14 case's target, on both sides)."""


def add_hil_options(p: argparse.ArgumentParser) -> None:
    """The options of ``nsamt-mj hil`` (also used by experiments/hil_realtime_vs_offline.py)."""
    p.add_argument("--config", type=Path, default=None, metavar="FILE",
                   help="partial TOML file overriding the defaults (see `nsamt-mj config dump`)")
    p.add_argument("--role", choices=ROLES, default="both",
                   help="both: start the plant and the controller process; plant/controller: only this side "
                        "(start the other with the same options, in either order)")
    p.add_argument("--job", choices=("track", "shift"), default="track",
                   help="track: the Fig. 14 case (ESO + backstepping follows neutral → engaged, no tooth contact); "
                        "shift: the full shift")
    p.add_argument("--strategy", choices=("active", "conventional", "both"), default="both", help="shift only")
    p.add_argument("--shift", choices=("up", "down"), default="up", help="shift only; up: 1→2, down: 2→1")
    p.add_argument("--initial-angle-deg", type=float, default=5.0,
                   help="shift only: relative angle sleeve − target ring at the start, 0 = aligned")
    p.add_argument("--tcu-delay-ticks", type=int, choices=(0, 1), default=0,
                   help="shift only: the command delay the TCU is told (1: the bench's, compensated; 0: the offline "
                        "run's TCU)")
    p.add_argument("--law", choices=("backstepping", "pid"), default="backstepping", help="tracking law")
    p.add_argument("--hold", type=float, default=0.3, metavar="S",
                   help="track only: holding after the move [s] (0.3: the paper's case); a longer run spreads the "
                        "machine's occasional stalls over more ticks")
    p.add_argument("--rtf", type=float, default=None, metavar="F",
                   help="real-time factor (simulated / wall time, ≤ 1); default: the fastest the plant can hold, "
                        "measured before the run")
    p.add_argument("--duration", type=float, default=None, metavar="S",
                   help="cut the run off after this simulated time [s]")
    p.add_argument("--plant-port", type=int, default=DEFAULT_PLANT_PORT, metavar="PORT",
                   help="UDP port of the plant on 127.0.0.1")
    p.add_argument("--controller-port", type=int, default=DEFAULT_CONTROLLER_PORT, metavar="PORT",
                   help="UDP port of the controller on 127.0.0.1")
    p.add_argument("--peer-timeout", type=float, default=20.0, metavar="S",
                   help="wait this long for the other side [s]")
    p.add_argument("--lost-timeout", type=float, default=2.0, metavar="S",
                   help="report the other side lost after this long without a packet during the run [s]")
    p.add_argument("--phase", type=float, default=0.5, metavar="FRACTION",
                   help="the controller's tick within the plant's period, as a fraction of it")
    p.add_argument("--spin-us", type=float, default=DEFAULT_SPIN_S * 1e6, metavar="US",
                   help="the controller's busy-wait before each of its deadlines [µs]")
    p.add_argument("--plant-spin-us", type=float, default=None, metavar="US",
                   help="the plant's busy-wait before each of its deadlines [µs]; default: the last 2 ms of its "
                        "period (a 1 kHz run's whole period) after a rest of a tenth of the period after each tick's "
                        "work (a sleeping virtual CPU can wake milliseconds late; the rest keeps the plant under the "
                        "kernel's real-time budget); a given value has no rest")
    p.add_argument("--rt-priority", type=int, default=DEFAULT_RT_PRIORITY, metavar="N",
                   help="run both sides under SCHED_FIFO at priority N (1-99; 0: the normal scheduler): where "
                        "granted, the other jobs of a busy machine cannot take the run's deadlines")
    p.add_argument("--pin", action="store_true",
                   help="pin the plant to the first CPU and the controller to the second (best on an idle machine)")
    p.add_argument("--inject-drop", type=int, action="append", default=[], metavar="TICK",
                   help="fault injection: the plant does not send the measurement of this tick (repeatable)")
    p.add_argument("--inject-late", type=int, action="append", default=[], metavar="TICK",
                   help="fault injection: the controller stalls 2.5 periods at this tick (repeatable)")
    p.add_argument("--out", type=Path, default=DEFAULT_OUT, metavar="DIR", help="output folder (created if needed)")
    p.add_argument("--repeat", type=int, default=1, metavar="N",
                   help="run each job N times, one after the other (--role both), and report each run's deadlines "
                        f"and comparison and how many runs met {DEADLINE_TARGET_PERCENT:g} %% on both sides (this "
                        "machine's speed changes from minute to minute: one run says little)")
    p.add_argument("--json", action="store_true", help="print the results as JSON")
    p.add_argument("--no-figures", action="store_true", help="skip the PNG figures")


def add_hil_parser(subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Add ``hil`` to the command line's subparsers."""
    p = subparsers.add_parser(
        "hil", help="real-time run: controller process at 1 kHz, MuJoCo plant process, UDP; vs offline (Fig. 14)",
        description=textwrap.fill(
            "Real-time run (Fig. 14): the offline run's controller in its own process at a fixed rate of "
                    "1 kHz in simulated time, the MuJoCo plant in another, paced at the real-time factor it can hold "
                    "(measured first, or --rtf), talking over UDP on 127.0.0.1; compared with the offline run of the "
                    "same job. Writes into --out: hil_<job>.json and hil_<job>.png (sleeve position, real time vs "
                    "offline). Exit status 2 if the other side does not appear or is lost.", 100))
    add_hil_options(p)
    p.set_defaults(func=cmd_hil)
    return p


def settings_from_args(args: argparse.Namespace) -> LinkSettings:
    for flag, v in (("--spin-us", args.spin_us), ("--plant-spin-us", args.plant_spin_us)):
        if v is not None and not (v >= 0 and math.isfinite(v)):
            raise ParameterError(f"{flag} = {v!r}; valid range [0, ∞) µs")
    return LinkSettings(plant_port=args.plant_port, controller_port=args.controller_port,
                        peer_timeout_s=args.peer_timeout, lost_timeout_s=args.lost_timeout,
                        real_time_factor=args.rtf, controller_phase=args.phase, spin_s=args.spin_us * 1e-6,
                        plant_spin_s=None if args.plant_spin_us is None else args.plant_spin_us * 1e-6,
                        pin_cpus=args.pin, rt_priority=args.rt_priority or None,
                        faults=Faults(drop_measurements=frozenset(args.inject_drop),
                                      late_controller_ticks=frozenset(args.inject_late)))


def jobs_from_args(args: argparse.Namespace) -> list:
    """The :class:`~nsamt_mj.hil.job.HilJob` s of the arguments (a shift per strategy)."""
    from nsamt_mj.hil.job import HilJob

    if args.job == "track":
        return [HilJob("track", law=args.law, hold_s=args.hold, duration_s=args.duration)]
    strategies = ("active", "conventional") if args.strategy == "both" else (args.strategy,)
    return [HilJob("shift", strategy=s, direction=args.shift, initial_angle_rad=math.radians(args.initial_angle_deg),
                   law=args.law, duration_s=args.duration, tcu_delay_ticks=args.tcu_delay_ticks) for s in strategies]


def run_from_args(args: argparse.Namespace) -> dict[str, dict]:
    """Every job of the arguments, one after the other (each ``--repeat`` times); results by job name: the last run
    that finished, with the repeated runs' rows under "repeats" (also written to ``hil_<job>_repeats.json``, also
    when the series is interrupted: then it says so)."""
    from nsamt_mj import params as params_mod
    from nsamt_mj.hil.session import run_job
    from nsamt_mj.outputs import check_out_dir, write_atomic

    if not args.repeat >= 1:
        raise ParameterError(f"--repeat = {args.repeat!r}; valid range: an integer ≥ 1")
    if args.repeat > 1 and args.role != "both":
        raise ParameterError(f"--repeat {args.repeat} needs --role both (it is {args.role}): one command starts "
                             "both sides of each run")
    check_out_dir(args.out)
    p = params_mod.load(args.config)
    settings = settings_from_args(args)
    results = {}
    for job in jobs_from_args(args):
        if args.repeat == 1:
            results[job.name] = run_job(job, p, settings, role=args.role, out_dir=args.out,
                                        figures_on=not args.no_figures)
            continue
        # A run that fails (a side lost, a stall past the timeouts) is a row of the series, not its end; an
        # interruption keeps the rows so far.
        rows: list[dict] = []
        last: dict | None = None
        error: HilError | None = None
        interrupted = True
        path = args.out / f"hil_{job.name}_repeats.json"
        path.unlink(missing_ok=True)  # a file left from an earlier series would read as this one's
        try:
            for _ in range(args.repeat):
                try:
                    last = run_job(job, p, settings, role=args.role, out_dir=args.out, figures_on=not args.no_figures)
                except HilError as exc:
                    error = exc
                    rows.append({"error": str(exc)})
                else:
                    rows.append(repeat_row(last))
            interrupted = False
        finally:
            if rows:
                summary = repeats_summary(rows) | {"planned": args.repeat, "interrupted": interrupted}
                write_atomic(path, json.dumps(summary, indent=2))
        if last is None:
            raise error if error is not None else HilError(f"{job.name}: no run")
        results[job.name] = last | {"repeats": summary}
    return results


def repeat_row(r: dict) -> dict:
    """One run's line of a ``--repeat`` series: its pace, whether the plant failed, each side's deadlines and work,
    the stalls, the comparison."""
    row: dict = {"real_time_factor": r.get("real_time_factor"), "plant_failed": r["plant"].get("failed", False)}
    for side in ("plant", "controller"):
        t = r[side]["timing"]
        row |= {f"{side}_ticks": t.get("ticks"), f"{side}_deadline_misses": t.get("deadline_misses"),
                f"{side}_deadline_hit_percent": t["deadline_hit_percent"], f"{side}_work_ms": t["work_ms"],
                f"{side}_stalls": t["stalls"], f"{side}_misses_after_stalls": t["misses_after_stalls"]}
    c = r["comparison"]["sleeve_position"]
    return row | {"sleeve_max_difference_after_lag_mm": c["max_difference_after_lag_mm"], "lag_ms": c["lag_ms"],
                  "steal_percent": r.get("load", {}).get("steal_percent")}


def repeats_summary(rows: list[dict]) -> dict:
    """The rows of a ``--repeat`` series and how many runs met :data:`DEADLINE_TARGET_PERCENT` on both sides (a run
    that failed, or whose plant failed, did not)."""
    met = ["error" not in row and not row["plant_failed"]
           and min(row["plant_deadline_hit_percent"] or 0.0, row["controller_deadline_hit_percent"] or 0.0)
           >= DEADLINE_TARGET_PERCENT for row in rows]
    # Every tick of the runs that finished (a failed run's ticks were not returned), as one sample; a run whose
    # plant failed in MuJoCo finished: its ticks count.
    finished = [row for row in rows if "error" not in row]
    pooled: dict = {"runs": len(finished)}
    for side in ("plant", "controller"):
        ticks = sum(row[f"{side}_ticks"] or 0 for row in finished)
        misses = sum(row[f"{side}_deadline_misses"] or 0 for row in finished)
        pooled[f"{side}_ticks"] = ticks
        pooled[f"{side}_ticks_on_time_percent"] = 100.0 * (ticks - misses) / ticks if ticks else None
    return {"runs": len(rows), "target_percent": DEADLINE_TARGET_PERCENT, "runs_meeting_target": sum(met),
            "over_finished_runs": pooled, "rows": [row | {"met": m} for row, m in zip(rows, met, strict=True)]}


def repeats_table(summary: dict) -> str:
    """A ``--repeat`` series as a text table, a run a line."""
    def cell(v, fmt: str) -> str:
        return "—" if v is None else fmt.format(v)

    rows = []
    for i, r in enumerate(summary["rows"]):
        if "error" in r:
            rows.append([str(i + 1), "—", "failed", "", "", "", "", "", "", f"no: {r['error']}"])
            continue
        rows.append([str(i + 1), cell(r["real_time_factor"], "{:g}"),
                     cell(r["plant_deadline_hit_percent"], "{:.2f}") + (" (plant failed)" if r["plant_failed"] else ""),
                     _q(r["plant_work_ms"]), cell(r["controller_deadline_hit_percent"], "{:.2f}"),
                     _q(r["controller_work_ms"]), f"{r['plant_stalls']} / {r['controller_stalls']}",
                     cell(r["sleeve_max_difference_after_lag_mm"], "{:.4f}"), cell(r["lag_ms"], "{:.3f}"),
                     "yes" if r["met"] else "no"])
    head = ["run", "real-time factor", "plant on time %", "plant work p50/p99/max [ms]", "controller on time %",
            "controller work p50/p99/max [ms]", "stalls plant / controller", "sleeve Δ after lag [mm]", "lag [ms]",
            f"≥ {summary['target_percent']:g} % both"]
    pooled = summary["over_finished_runs"]
    return (table(rows, head) + f"\n{summary['runs_meeting_target']} of {summary['runs']} runs met "
            f"{summary['target_percent']:g} % of their deadlines on both sides; of the ticks of the "
            f"{pooled['runs']} runs that finished, on time: plant "
            f"{cell(pooled['plant_ticks_on_time_percent'], '{:.2f} %')} of {pooled['plant_ticks']}, controller "
            f"{cell(pooled['controller_ticks_on_time_percent'], '{:.2f} %')} of {pooled['controller_ticks']}")


def cmd_hil(args: argparse.Namespace) -> int:
    try:
        results = run_from_args(args)
    except KeyboardInterrupt:
        print("nsamt-mj hil: interrupted; both sides stopped", file=sys.stderr)
        return 130
    if args.json:
        print(json.dumps(results, indent=2))
    else:
        for r in results.values():
            print(summary_table(r))
            for w in r.get("warnings", []):
                print(f"warning: {w}")
            if "figure" in r:
                print(f"figure: {r['figure']}")
            if "repeats" in r:
                print(f"\n{r['job']}, {r['repeats']['runs']} runs:")
                print(repeats_table(r["repeats"]))
        print(f"results: {args.out}/hil_*.json")
    return 0


def _q(d: dict | None, fmt: str = "{:.3f}") -> str:
    if not d or d.get("p50") is None:
        return "—"
    return "/".join(fmt.format(d[k]) for k in ("p50", "p99", "max"))


def summary_table(r: dict) -> str:
    """The timing and comparison of one job's result as a text table."""
    rows = []
    for side in ("plant", "controller"):
        if side not in r:
            continue
        t = r[side]["timing"]
        rows += [[f"{side}: scheduling", str(r[side].get("cpu", {}).get("scheduling", "—"))],
                 [f"{side}: tick period p50/p99/max [ms]", _q(t["period_ms"])],
                 [f"{side}: jitter |period − nominal| p50/p99/max [µs]", _q(t["jitter_us"], "{:.1f}")],
                 [f"{side}: work per tick p50/p99/max [ms]", _q(t["work_ms"])],
                 [f"{side}: deadline misses / ticks (hit %)",
                  f"{t['deadline_misses']} / {t['ticks']} ({t['deadline_hit_percent']:.2f} %)"
                  if t["ticks"] else "—"],
                 [f"{side}: stalls ≥ max({STALL_S * 1e3:g} ms, a period) [ms] / the misses until on time again",
                  f"{t['stalls']} {t['stall_ms']} / {t['misses_after_stalls']}" if t["ticks"] else "—"]]
        rows += [[f"{side}: {name.replace('_', ' ')}", str(v)] for name, v in r[side]["counters"].items()]
    if "plant" in r:
        rows.append(["round trip, measurement sent → its command received, p50/p99/max [ms]",
                     _q(r["plant"]["round_trip_ms"])])
        rows.append(["one-way latency of a command p50/p99/max [µs]", _q(r["plant"]["command_latency_us"], "{:.1f}")])
    if "controller" in r:
        rows.append(["controller step compute p50/p99/max [µs]", _q(r["controller"]["compute_us"], "{:.0f}")])
    if "comparison" in r:
        c = r["comparison"]["sleeve_position"]
        rows += [["real-time factor", f"{r['real_time_factor']:g}"],
                 ["sleeve position: max |real time − offline| [mm]", f"{c['max_difference_mm']:.4f}"],
                 ["lag (best time shift) [ms]", f"{c['lag_ms']:.3f}"],
                 ["sleeve position: max difference after the lag [mm]", f"{c['max_difference_after_lag_mm']:.4f}"]]
        if "sleeve_position_before_tips" in r["comparison"]:
            c = r["comparison"]["sleeve_position_before_tips"]
            rows += [[f"until the tips meet ({c['until_s'] * 1e3:.0f} ms): lag [ms]", f"{c['lag_ms']:.3f}"],
                     ["until the tips meet: max difference, raw / after the lag [mm]",
                      f"{c['max_difference_mm']:.4f} / {c['max_difference_after_lag_mm']:.4f}"]]
    text = f"{r['job']} ({r['role']}; load average before {r['load_average_before'][0]:.2f}"
    if r.get("load", {}).get("machine_busy_percent") is not None:
        ld = r["load"]
        text += (f"; during the ticks the {ld['cpus']} CPUs were {ld['machine_busy_percent']:.0f} % busy: "
                 f"{ld['this_run_percent']:.0f} % this run (busy-waits included), "
                 f"{ld['other_work_percent']:.0f} % other work")
        if ld.get("steal_percent") is not None:
            text += f"; the host did not run them {ld['steal_percent']:.1f} % of the time (steal)"
    text += ")\n"
    text += table(rows, ["", "value"])
    if "metrics" in r:
        m = r["metrics"]
        keys = [k for k in m["offline"] if not isinstance(m["offline"][k], list | dict)]
        mrows = [[k, format_value(m["offline"].get(k)), format_value(m["real_time"].get(k))] for k in keys]
        text += "\n" + table(mrows, ["metric", "offline", "real time"])
    return text


def format_value(v) -> str:
    """A table cell: floats to 4 significant digits, None as a dash."""
    if v is None:
        return "—"
    if isinstance(v, float):
        return f"{v:.4g}"
    return str(v)
