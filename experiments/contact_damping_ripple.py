"""Torque ripple of engaged flanks vs the contact damping ratio and the timestep.

    python experiments/contact_damping_ripple.py [--config FILE] [--damping-ratios Z ...] [--timesteps DT ...]
        [--initial-gaps G ...] [--out DIR] [--json]

Engaged in gear 1, the sleeve's flanks pressed on ring 1's driving flanks, the drive motor delivering a steady
100 N·m against the road load: a rigid driveline would carry a constant circumferential contact torque. A
contact too lightly damped for the timestep can fall into a chatter limit cycle instead. Measured: the ripple
std/|mean| of ring 1's circumferential contact torque on the sleeve (:func:`nsamt_mj.sim.contact_wrench`) over the
last 0.03 s of 0.06 s, for each damping ratio ζ and timestep dt (plain ``mj_step``, no controller).

The chatter coexists with the steady contact: which one a run ends in depends on how the flanks land at the start.
So each (ζ, dt) starts from several initial flank gaps, the sleeve at (1 − g) of the backlash half window from the
driving flank (g = 1e-4: touching; g = 1e-2, 1e-1: a landing impact as the drive torque closes the gap). A ζ counts
as chatter-free for a dt when no gap gives a ripple above 1 %.

Prints a table (``--json``: the result as JSON) and writes into ``--out`` (default ``<repo>/out/contact/``):
``damping_ripple.json`` and ``damping_ripple.png`` (ripple vs ζ, one line per dt and initial gap).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only: works without a display

import matplotlib.pyplot as plt
import mujoco
import numpy as np

from nsamt_mj import geometry
from nsamt_mj import params as params_mod
from nsamt_mj.figures import save
from nsamt_mj.model import Index, compile_model
from nsamt_mj.params import Params
from nsamt_mj.sim import contact_wrench
from nsamt_mj.state import make_state
from nsamt_mj.tables import table

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "contact"
DAMPING_RATIOS = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.65, 0.7, 0.8, 0.9, 1.0)
TIMESTEPS_S = (2e-5, 1e-5)
DRIVE_TORQUE_N_M = 100.0
"""Steady drive-motor torque in gear 1 [N·m]."""
ROAD_LOAD_N_M = -20.0
"""Road load on the output shaft [N·m] (the default driveline.road_load_n_m, opposing the motion)."""
OUTPUT_SPEED_RAD_PER_S = 100.0
MOTOR_SPEED_RAD_PER_S = 250.0
"""i_1 · ω_out: the rings turn with the sleeve."""
INITIAL_GAPS = (1e-4, 1e-2, 1e-1)
"""Initial flank gaps as fractions of the backlash half window [-]."""
CHATTER_RIPPLE = 0.01
"""Ripple above which a run counts as chattering [-]."""
DURATION_S = 0.06
MEASURE_S = 0.03
"""The ripple is measured over the last MEASURE_S of DURATION_S, after the start-up transient [s]."""


def measure(base: Params, damping_ratio: float, timestep_s: float, initial_gap: float) -> dict[str, float]:
    """Ripple and mean of ring 1's circumferential contact torque for one (ζ, dt, initial gap)."""
    params = base.replace(contact={"damping_ratio": damping_ratio},
                          simulation={"timestep_s": timestep_s, "control_period_s": 1e-3})
    model = compile_model(params)
    data = mujoco.MjData(model)
    idx = Index.of(model)
    teeth = params.teeth
    make_state(model, params, sleeve_position_m=-geometry.axial_layout(teeth).engaged_m,
               output_speed_rad_per_s=OUTPUT_SPEED_RAD_PER_S, motor_speed_rad_per_s=MOTOR_SPEED_RAD_PER_S,
               relative_angle_ring1_rad=-geometry.engagement_half_window_rad(teeth) * (1 - initial_gap),
               drive_torque_n_m=DRIVE_TORQUE_N_M).load(model, data)
    data.ctrl[idx.ctrl["drive_motor"]] = DRIVE_TORQUE_N_M
    data.ctrl[idx.ctrl["road_load"]] = ROAD_LOAD_N_M
    nstep = round(DURATION_S / timestep_s)
    nmeasure = round(MEASURE_S / timestep_s)
    torque = np.empty(nmeasure)
    contacts = np.empty(nmeasure)
    t0 = time.perf_counter()
    for k in range(nstep):
        mujoco.mj_step(model, data)
        j = k - (nstep - nmeasure)
        if j >= 0:
            torque[j] = contact_wrench(data.sensordata[None], idx, 1)[1][0]
            contacts[j] = data.ncon
    wall = time.perf_counter() - t0
    mean = float(np.mean(torque))
    warnings = int(sum(w.number for w in data.warning))
    return {"damping_ratio": damping_ratio, "timestep_s": timestep_s, "initial_gap": initial_gap,
            "ripple": float(np.std(torque) / abs(mean)) if mean != 0 else float("nan"),
            "mean_torque_n_m": mean, "std_torque_n_m": float(np.std(torque)),
            "min_torque_n_m": float(np.min(torque)), "max_torque_n_m": float(np.max(torque)),
            "mean_contacts": float(np.mean(contacts)), "mujoco_warnings": warnings,
            "us_per_step": wall / nstep * 1e6}


def chatter_free_from(rows: list[dict]) -> dict[str, float | None]:
    """Per dt: the smallest measured ζ from which on no larger measured ζ chatters at any initial gap."""
    out: dict[str, float | None] = {}
    for dt in sorted({r["timestep_s"] for r in rows}, reverse=True):
        zetas = sorted({r["damping_ratio"] for r in rows if r["timestep_s"] == dt})
        bad = [z for z in zetas if any(r["ripple"] > CHATTER_RIPPLE or not np.isfinite(r["ripple"])
                                       for r in rows if r["timestep_s"] == dt and r["damping_ratio"] == z)]
        clean = [z for z in zetas if not bad or z > max(bad)]
        out[f"{dt:g}"] = clean[0] if clean else None
    return out


def figure(rows: list[dict], default_zeta: float, path: Path) -> Path:
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    styles = ["-", "--", ":", "-."]
    gaps = sorted({r["initial_gap"] for r in rows})
    for c, dt in enumerate(sorted({r["timestep_s"] for r in rows}, reverse=True)):
        for g, gap in enumerate(gaps):
            sel = [r for r in rows if r["timestep_s"] == dt and r["initial_gap"] == gap]
            ax.plot([r["damping_ratio"] for r in sel], [100 * r["ripple"] for r in sel], marker="o", ms=4,
                    ls=styles[g % len(styles)], color=f"C{c}", label=f"dt = {dt:g} s, initial gap {gap:g}")
    ax.axvline(default_zeta, color="0.5", ls="--", label=f"default ζ = {default_zeta:g}")
    ax.set(title=f"engaged-flank torque ripple, {DRIVE_TORQUE_N_M:g} N·m drive torque in gear 1",
           xlabel="contact damping ratio ζ", ylabel="std / |mean| of ring-1 contact torque [%]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    return save(fig, path)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--config", type=Path, default=None, help="partial TOML file overriding the defaults")
    parser.add_argument("--damping-ratios", type=float, nargs="+", default=list(DAMPING_RATIOS),
                        help="contact damping ratios ζ to measure")
    parser.add_argument("--timesteps", type=float, nargs="+", default=list(TIMESTEPS_S),
                        help="physics timesteps [s] to measure")
    parser.add_argument("--initial-gaps", type=float, nargs="+", default=list(INITIAL_GAPS),
                        help="initial flank gaps, fractions of the backlash half window in (0, 1)")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT, help=f"output folder (default {DEFAULT_OUT})")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    args = parser.parse_args(argv)
    if any(not 0 < g < 1 for g in args.initial_gaps):
        parser.error(f"--initial-gaps {args.initial_gaps}: each must be in (0, 1)")
    base = params_mod.load(args.config)
    rows = [measure(base, z, dt, g) for dt in args.timesteps for z in args.damping_ratios for g in args.initial_gaps]
    args.out.mkdir(parents=True, exist_ok=True)
    fig_path = figure(rows, base.contact.damping_ratio, args.out / "damping_ripple.png")
    clean = chatter_free_from(rows)
    result = {"rows": rows, "default_damping_ratio": base.contact.damping_ratio,
              "chatter_threshold_ripple": CHATTER_RIPPLE, "chatter_free_from_damping_ratio": clean,
              "figure": str(fig_path)}
    (args.out / "damping_ripple.json").write_text(json.dumps(result, indent=2))
    if args.json:
        print(json.dumps(result, indent=2))
    else:
        gaps = sorted(set(args.initial_gaps))
        keyed = {(r["timestep_s"], r["damping_ratio"], r["initial_gap"]): r for r in rows}
        body = []
        for dt in args.timesteps:
            for z in args.damping_ratios:
                rs = [keyed[dt, z, g] for g in gaps]
                body.append([f"{dt:g}", f"{z:g}", *(f"{100 * r['ripple']:.3g}" for r in rs),
                             f"{np.mean([r['mean_torque_n_m'] for r in rs]):.1f}",
                             f"{min(r['min_torque_n_m'] for r in rs):.1f}",
                             f"{max(r['max_torque_n_m'] for r in rs):.1f}",
                             str(sum(r["mujoco_warnings"] for r in rs))])
        print(table(body, ["dt [s]", "ζ", *(f"ripple [%], gap {g:g}" for g in gaps), "mean torque [N·m]",
                           "min [N·m]", "max [N·m]", "warnings"]))
        for dt, z in clean.items():
            print(f"dt = {dt} s: chatter-free (ripple ≤ {100 * CHATTER_RIPPLE:g} % at every initial gap) from "
                  f"ζ = {z}" if z is not None else f"dt = {dt} s: chatters at the largest ζ measured")
        print(f"figure: {fig_path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
