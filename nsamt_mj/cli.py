"""nsamt-mj: gear shifting in a non-synchronizer AMT on MuJoCo contact physics.

Active speed-and-angle alignment against the conventional speed threshold, the shift actuator's tracking control
(ESO + backstepping vs PID), Monte Carlo studies and the model's validation against analytic references.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import sys
import textwrap
import traceback
from collections.abc import Callable, Sequence
from pathlib import Path

from nsamt_mj import params as params_mod
from nsamt_mj.errors import NsamtError, ParameterError
from nsamt_mj.hil.cli import add_hil_parser
from nsamt_mj.outputs import check_out_dir, staging_dir
from nsamt_mj.tables import table

PROG = "nsamt-mj"
# Relative to the working directory: an installed command writes where the user runs it, never into site-packages.
DEFAULT_ASSETS = Path("assets")
DEFAULT_OUT = Path("out")
DEFAULT_INITIAL_ANGLE_DEG = 5.0

EXIT_OK, EXIT_FAILED, EXIT_USAGE, EXIT_INTERNAL, EXIT_INTERRUPTED = 0, 1, 2, 3, 130
"""Exit status: success; a check failed or a shift did not engage; bad input (one line naming it); a bug (one line
and a hint; ``--debug`` shows the traceback); Ctrl-C."""

EXAMPLES = """\
examples:
  nsamt-mj shift                         the main job: 1→2 upshift, both strategies, table, JSON, figures, Rerun
  nsamt-mj shift --shift down --json     the 2→1 downshift, metrics as JSON
  rerun out/shift/shift_up.rrd           open both strategies' recordings in one viewer
  nsamt-mj shift --stdout | rerun -      stream the recordings straight into a viewer
  nsamt-mj track                         sleeve tracking: ESO + backstepping vs PID (Fig. 12)
  nsamt-mj study --samples 200           Monte Carlo: random angle, speed difference and road load
  nsamt-mj validate --only impact flanks two of the analytic checks
  nsamt-mj config dump > my.toml         every parameter with its meaning and range; edit, then --config my.toml

exit status: 0 ok, 1 a check failed or a shift did not engage and recover, 2 bad input, 3 internal error,
130 interrupted (Ctrl-C). NSAMT_MJ_DEBUG=1 (or --debug) shows the traceback of an internal error.
"""


class _Formatter(argparse.RawDescriptionHelpFormatter, argparse.ArgumentDefaultsHelpFormatter):
    """Descriptions as written, and each option's default where it has a meaningful one (not for flags)."""

    def _get_help_string(self, action: argparse.Action) -> str:
        if any(action.default is d for d in (None, False, argparse.SUPPRESS)) or "default" in (action.help or ""):
            return action.help or ""
        return super()._get_help_string(action)


class _Parser(argparse.ArgumentParser):
    """Usage errors as one line naming what is wrong (and where to find help), exit status 2."""

    def __init__(self, *args, **kwargs) -> None:
        kwargs.setdefault("formatter_class", _Formatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message} (see {self.prog} --help)\n")


def _wrap(text: str) -> str:
    return textwrap.fill(text, 100)


def _int_at_least(low: int):
    def parse(text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not an integer") from None
        if value < low:
            raise argparse.ArgumentTypeError(f"{value} is out of range; valid: an integer ≥ {low}")
        return value

    parse.__name__ = f"integer ≥ {low}"
    return parse


def _finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not finite")
    return value


def _add_config(p: argparse.ArgumentParser) -> None:
    p.add_argument("--config", type=Path, default=None, metavar="FILE",
                   help="partial TOML file overriding the defaults (see `nsamt-mj config dump`; default: none)")


def cmd_config(args: argparse.Namespace) -> int:
    p = params_mod.load(args.config)
    sys.stdout.write(params_mod.dumps(p))
    return 0


def cmd_config_doc(args: argparse.Namespace) -> int:
    print("| parameter | default | valid | meaning and source |")
    print("|---|---|---|---|")
    for key, default, valid, doc in params_mod.documentation():
        value = f"{default:.6g}" if isinstance(default, float) else str(default)
        print(f"| `{key}` | {value} | {valid} | {doc} |")
    return 0


def cmd_model(args: argparse.Namespace) -> int:
    from nsamt_mj.model import write_assets

    p = params_mod.load(args.config)
    check_out_dir(args.out)
    with staging_dir(args.out) as tmp:  # every file moved in whole: an interrupted export leaves no half a mesh
        name = write_assets(tmp, p).name
    path = args.out / name
    print(f"wrote {path} and its meshes; view it with: python -m mujoco.viewer --mjcf={path}")
    return 0


def cmd_validate(args: argparse.Namespace) -> int:
    from nsamt_mj.validation import CHECKS, run_all

    unknown = [name for name in args.only or () if name not in CHECKS]
    if unknown:
        raise ParameterError(f"--only {' '.join(unknown)}: no such check; valid: {', '.join(CHECKS)}")
    p = params_mod.load(args.config)
    checks = run_all(p, args.only)
    if args.json:
        print(json.dumps([{k: c.as_dict()[k] for k in ("name", "reference", "simulated", "tolerance", "passed")}
                          | {"detail": c.detail} for c in checks], indent=2))
    else:
        rows = [[c.name, f"{c.reference:.6g}", f"{c.simulated:.6g}", f"{c.tolerance:g}",
                 "PASS" if c.passed else "FAIL"] for c in checks]
        print(table(rows, ["check", "reference", "simulated", "tolerance", "pass"]))
        for c in checks:
            if c.detail:
                print(f"  {c.name}: {c.detail}")
    return 0 if all(c.passed for c in checks) else 1


def add_shift_options(p: argparse.ArgumentParser, out_dir: Path) -> None:
    """The options of ``nsamt-mj shift`` (also used by experiments/shift_active_vs_conventional.py)."""
    from nsamt_mj.rerun import add_rerun_args

    _add_config(p)
    p.add_argument("--strategy", choices=("active", "conventional", "both"), default="both",
                   help="which strategies to run, from the same initial state")
    p.add_argument("--shift", choices=("up", "down"), default="up", help="up: 1→2, down: 2→1")
    p.add_argument("--initial-angle-deg", type=_finite_float, default=DEFAULT_INITIAL_ANGLE_DEG, metavar="DEG",
                   help="relative angle sleeve − target ring at the start, 0 = aligned [°]; the half-shafts' "
                        "wind-up springs back when the torque is reduced, so at 5° the conventional strategy meets "
                        "the ring at −0.2° (no clash) and at −5.5° it clashes")
    p.add_argument("--law", choices=("backstepping", "pid"), default="backstepping",
                   help="shift-actuator tracking law")
    p.add_argument("--sensors", choices=("realistic", "ideal"), default=None,
                   help="what the TCU reads (sensors.mode; default: the configuration's, realistic): realistic: "
                        "resolver, tone wheel, shift-shaft angle and torque estimate with their quantisation, noise "
                        "and delays ([sensors]); ideal: the exact state at the tick. Either way the TCU sees only "
                        "its sensors, never the road load, its step or the motor's true lag and gain")
    p.add_argument("--out", type=Path, default=out_dir, metavar="DIR", help="output folder (created if needed)")
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")
    p.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    add_rerun_args(p, default_save="<--out>/shift_<up|down>.rrd")


def add_track_options(p: argparse.ArgumentParser, out_dir: Path) -> None:
    """The options of ``nsamt-mj track`` (also used by experiments/tracking_backstepping_vs_pid.py)."""
    from nsamt_mj.rerun import add_rerun_args

    _add_config(p)
    p.add_argument("--out", type=Path, default=out_dir, metavar="DIR", help="output folder (created if needed)")
    p.add_argument("--json", action="store_true", help="print the metrics as JSON")
    p.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    add_rerun_args(p, default_save="<--out>/track.rrd")


def _recordings(args: argparse.Namespace, default_name: str):
    """The command's Rerun recordings, checked before anything is simulated; a recording without a flag goes with
    the other results into --out."""
    from nsamt_mj.rerun import Recordings

    check_out_dir(args.out)
    return Recordings(args, default_save=args.out / default_name)


def _print_outputs(result: dict, figures_glob: str) -> None:
    """Where a job's Rerun recordings and figures went."""
    for path in result.get("recordings", []):
        print(f"rerun recording: {path}  (open with: rerun {path})")
    if result.get("figures"):
        print(f"figures: {figures_glob}")


def cmd_shift(args: argparse.Namespace) -> int:
    import math

    from nsamt_mj.jobs import shift_job, shift_table

    p = params_mod.load(args.config)
    if args.sensors is not None:
        p = p.replace(sensors={"mode": args.sensors})
    recordings = _recordings(args, f"shift_{args.shift}.rrd")
    strategies = ["active", "conventional"] if args.strategy == "both" else [args.strategy]
    try:
        with recordings.text_out():
            result = shift_job(p, strategies=strategies, direction=args.shift,
                               initial_angle_rad=math.radians(args.initial_angle_deg), out_dir=args.out,
                               law=args.law, recordings=recordings, figures_on=not args.no_figures)
            if args.json:
                print(json.dumps({k: result[k] for k in strategies}, indent=2))
            else:
                print(shift_table(result))
                _print_outputs(result, f"{args.out}/fig11_{args.shift}_*.png")
        recordings.wait()
    finally:
        recordings.close()
    ok = all(result[k]["engaged"] and result[k]["torque_recovered"] for k in strategies)
    return 0 if ok else 1


def cmd_track(args: argparse.Namespace) -> int:
    from nsamt_mj.jobs import track_job, track_table

    p = params_mod.load(args.config)
    recordings = _recordings(args, "track.rrd")
    try:
        with recordings.text_out():
            result = track_job(p, out_dir=args.out, recordings=recordings, figures_on=not args.no_figures)
            if args.json:
                print(json.dumps({k: result[k] for k in ("backstepping", "pid", "eso_disturbance_correlation")},
                                 indent=2))
            else:
                print(track_table(result))
                _print_outputs(result, f"{args.out}/fig12_*.png")
        recordings.wait()
    finally:
        recordings.close()
    return 0


def cmd_study(args: argparse.Namespace) -> int:
    from nsamt_mj import study

    strategies = None if args.strategy is None else \
        (["active", "conventional"] if args.strategy == "both" else [args.strategy])
    given = {"samples": args.samples, "seed": args.seed, "strategies": strategies, "direction": args.shift,
             "chunk_size": args.chunk_size, "output_speed_range_rad_per_s": args.speed_range,
             "road_load_range_n_m": args.load_range}
    given = {k: list(v) if isinstance(v, tuple) else v for k, v in given.items() if v is not None}
    if args.resume is not None:
        if given or args.spec or args.config:
            raise ParameterError(f"--resume {args.resume} takes the spec and parameters stored there; drop "
                                 f"{', '.join(['--spec'] * bool(args.spec) + ['--config'] * bool(args.config))}"
                                 f"{' and the shortcut options' if given else ''}")
        p, spec = study.resume_inputs(args.resume)
        out = args.resume
    else:
        p = params_mod.load(args.config)
        spec = study.load_spec(args.spec, **given) if args.spec else study.StudySpec.from_dict(given)
        out = args.out
    # The outputs are checked before anything is simulated: a study can take hours.
    check_out_dir(out)
    for path in (out / "study.parquet", out / "study_summary.json", out / "chunks"):
        if path.exists() and path.is_dir() != (path.name == "chunks"):
            raise ParameterError(f"--out {out}: {path} is in the way of the study's outputs")
    close = None
    if args.executor == "dask":
        executor, close, name = study.dask_executor(args.scheduler)  # refused after 3 s
    else:
        executor, name = study.local_executor, study.LOCAL_EXECUTOR_NAME
    try:
        _, summ = study.study_job(p, spec, out_dir=out, executor=executor, executor_name=name,
                                  resume=args.resume is not None, progress=args.progress,
                                  figures_on=not args.no_figures)
    except study.StudyInterrupted as exc:
        print(f"{PROG}: {exc}", file=sys.stderr)
        return EXIT_INTERRUPTED if exc.by_user else EXIT_FAILED
    finally:
        if close is not None:
            close()
    print(json.dumps(summ, indent=2) if args.json else
          study.summary_table(summ, spec.strategies) + f"\ntable: {summ['table']}")
    return EXIT_OK if summ["totals"]["failed"] == 0 else EXIT_FAILED


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("nsamt_mj")
    except PackageNotFoundError:
        return "unknown (not installed)"


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=PROG, description=__doc__, epilog=EXAMPLES)
    parser.add_argument("--version", action="version", version=f"%(prog)s {_version()}")
    parser.add_argument("--debug", action="store_true",
                        help="show the traceback of an internal error (also NSAMT_MJ_DEBUG=1)")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("config", help="the parameters: dump as TOML, or document as Markdown",
                       description=_wrap("The parameters: dump as TOML, or document as Markdown."))
    csub = p.add_subparsers(dest="action", required=True, metavar="ACTION")
    dump = csub.add_parser("dump", help="print the complete parameter set as TOML (defaults + --config)",
                           description=_wrap("Print the complete parameter set as TOML (the defaults, overridden by "
                                       "--config), each field with its meaning and valid range."))
    _add_config(dump)
    dump.set_defaults(func=cmd_config)
    doc = csub.add_parser("doc", help="print every parameter with its default, range and source as a Markdown table",
                          description=_wrap("Print every parameter with its default, range and source as a Markdown "
                                      "table (always the defaults)."))
    doc.set_defaults(func=cmd_config_doc)

    p = sub.add_parser("model", help="write the MJCF model and tooth meshes",
                       description=_wrap("Write the MJCF model and its tooth meshes (the committed assets/ are exactly "
                                   "the defaults' output)."))
    _add_config(p)
    p.add_argument("--out", type=Path, default=DEFAULT_ASSETS, metavar="DIR", help="output folder (created if needed)")
    p.set_defaults(func=cmd_model)

    p = sub.add_parser("validate", help="check the model against analytic references",
                       description=_wrap("Check the model against analytic references; exit status 1 if a check "
                                   "fails."))
    _add_config(p)
    p.add_argument("--json", action="store_true", help="print the checks as JSON")
    p.add_argument("--only", nargs="+", default=None, metavar="NAME",
                   help="run only these checks: impact, chamfer, clash_sweep, actuator, timestep, round_trip, "
                        "warnings, flanks (default: all)")
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser("shift", help="the full shift, active alignment vs the conventional strategy (main job)",
                       description=_wrap("The full shift (Fig. 11): active speed-and-angle alignment vs the "
                                   "conventional speed threshold, from the same initial state. Writes into --out: "
                                   "shift_<up|down>_metrics.json, params.toml, fig11_<up|down>_*.png and one "
                                   "Rerun file with a recording per strategy. Exit status 1 if a strategy did not "
                                   "engage and recover the torque through the teeth."))
    add_shift_options(p, DEFAULT_OUT / "shift")
    p.set_defaults(func=cmd_shift)

    p = sub.add_parser("track", help="sleeve trajectory tracking: ESO + backstepping vs PID (Fig. 12)",
                       description=_wrap("Sleeve trajectory tracking (Fig. 12): ESO + backstepping vs PID under the "
                                   "interference force. Writes into --out: tracking_metrics.json, fig12_*.png and "
                                   "one Rerun file with a recording per law."))
    add_track_options(p, DEFAULT_OUT / "track")
    p.set_defaults(func=cmd_track)

    p = sub.add_parser("study", help="Monte Carlo shift study: random angle, speed difference and road load",
                       description=_wrap("Monte Carlo shift study: random initial angle, shift speed and road load per "
                                   "sample (or a --spec over any parameter), every strategy on the same samples. "
                                   "Writes into --out: chunks/ (each finished chunk), study.parquet, "
                                   "study_summary.json and the study_*.png figures."))
    _add_config(p)
    p.add_argument("--spec", type=Path, default=None, metavar="FILE",
                   help="study spec (TOML): strategies, direction, samples, seed and distributions over the inputs "
                        "and any parameter by dotted name; the options below override its values")
    p.add_argument("--resume", type=Path, default=None, metavar="DIR",
                   help="continue the study in DIR: run only its missing chunks (same table as an uninterrupted run)")
    p.add_argument("--samples", type=_int_at_least(1), default=None, metavar="N",
                   help="shifts per strategy (default 64)")
    p.add_argument("--seed", type=_int_at_least(0), default=None, metavar="S",
                   help="seed of the random inputs (default 0)")
    p.add_argument("--strategy", choices=("active", "conventional", "both"), default=None,
                   help="which strategies to run (default both)")
    p.add_argument("--shift", choices=("up", "down"), default=None, help="up: 1→2, down: 2→1 (default up)")
    p.add_argument("--speed-range", type=_finite_float, nargs=2, default=None, metavar=("LOW", "HIGH"),
                   help="output shaft speed at the shift [rad/s] (default 60 160)")
    p.add_argument("--load-range", type=_finite_float, nargs=2, default=None, metavar=("LOW", "HIGH"),
                   help="road load at the output shaft [N·m] (default 0 60)")
    p.add_argument("--chunk-size", type=_int_at_least(1), default=None, metavar="N",
                   help="samples per batch (default 128)")
    p.add_argument("--progress", choices=("auto", "bar", "lines", "off"), default="auto",
                   help="progress on stderr: a bar on a terminal, periodic lines otherwise (default auto)")
    p.add_argument("--no-figures", action="store_true", help="skip the PNG figures")
    p.add_argument("--executor", choices=("local", "dask"), default="local",
                   help="local: chunks one after the other, each batch on all cores; dask: chunks on a cluster")
    p.add_argument("--scheduler", default=None, metavar="ADDR",
                   help="Dask scheduler address (tcp://host:8786; refused after 3 s if unreachable); default: a "
                        "local cluster of processes")
    p.add_argument("--out", type=Path, default=DEFAULT_OUT / "study", metavar="DIR",
                   help="output folder (created if needed)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.set_defaults(func=cmd_study)

    add_hil_parser(sub)
    return parser


def _one_line(exc: BaseException) -> str:
    return " ".join(str(exc).split()) or type(exc).__name__


def guard(command: Callable[[], int | None], *, debug: bool = False) -> int:
    """Run ``command`` and return its exit status; never a traceback: bad input is one line naming it (status 2),
    Ctrl-C one line (130), anything else one line with a hint (3; ``debug`` or ``NSAMT_MJ_DEBUG=1`` prints the
    traceback). The experiments' scripts run their commands through it too."""
    debug = debug or os.environ.get("NSAMT_MJ_DEBUG", "").strip() not in ("", "0")
    try:
        return int(command() or 0)
    except KeyboardInterrupt:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except NsamtError as exc:
        if debug:
            traceback.print_exc()
        print(f"{PROG}: error: {_one_line(exc)}", file=sys.stderr)
        return EXIT_USAGE
    except BrokenPipeError:  # e.g. `nsamt-mj config dump | head`: the reader left; nothing more to say
        with contextlib.suppress(OSError, ValueError):
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return EXIT_FAILED
    except Exception as exc:
        if debug:
            traceback.print_exc()
        print(f"{PROG}: internal error: {type(exc).__name__}: {_one_line(exc)} (a bug: please report it; "
              f"--debug or NSAMT_MJ_DEBUG=1 shows the traceback)", file=sys.stderr)
        return EXIT_INTERNAL


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line ``argv`` (default ``sys.argv[1:]``); returns the exit status (see :func:`guard`)."""
    debug = "--debug" in (sys.argv[1:] if argv is None else argv)

    def command() -> int | None:
        args = build_parser().parse_args(argv)
        return args.func(args)

    return guard(command, debug=debug)


if __name__ == "__main__":
    raise SystemExit(main())
