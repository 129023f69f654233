"""Figures as PNG files (matplotlib, no display needed): the paper's Fig. 11 (shift) and Fig. 12 (tracking) panels,
and the distributions and shiftability maps of a Monte Carlo study.

Every function writes files into ``out_dir`` and returns the paths written; Fig. 11 and 12 take per-step traces
(:class:`~nsamt_mj.sim.Trace`; for Fig. 11 the shift runs that hold them), the study figures its table.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")  # files only: works without a display

import matplotlib.pyplot as plt
import numpy as np

from nsamt_mj import geometry
from nsamt_mj.controllers.sequencer import ShiftPhase
from nsamt_mj.driveline import JERK_FILTER_CUTOFF_HZ, sleeve_travel_m, tracking_error_m
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import Params
from nsamt_mj.sim import Trace

if TYPE_CHECKING:
    from nsamt_mj.shift import ShiftRun

_COLORS = {"active": "tab:green", "conventional": "tab:red", "backstepping": "tab:blue", "pid": "tab:orange"}


def save(fig: plt.Figure, path: Path) -> Path:
    """Lay out, write as a 130 dpi PNG, close; returns the path."""
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def _ms(trace: Trace) -> np.ndarray:
    return trace["time_s"] * 1e3


def _strategy_zorder(name: str) -> float:
    """The active strategy is drawn above the conventional one (its lines are the result; the other the baseline)."""
    return 3.0 if name == "active" else 2.0


def _break_wraps(angle: np.ndarray, pitch_rad: float) -> np.ndarray:
    """``angle`` with NaN where a wrapped angle jumps by more than half a pitch (no vertical lines at the wrap)."""
    out = angle.astype(float).copy()
    jump = np.abs(np.diff(out, prepend=out[:1])) > 0.5 * pitch_rad
    out[jump] = np.nan
    return out


def engagement_window_s(run: ShiftRun) -> tuple[float, float]:
    """(neutral, engaged) times [s] of the traced simulation: the true sleeve position crossing neutral towards the
    target ring, and that plus the metrics' engagement time (the metrics' own definition; NaN if not reached)."""
    tr, i = run.trace, run.trace_sim
    x = tr["sleeve_position_m"]
    xi = run.direction.sign * x
    crossed = np.flatnonzero(xi >= 0.0)
    t_neutral = float(tr["time_s"][crossed[0]]) if crossed.size else math.nan
    return t_neutral, t_neutral + float(run.metrics.engagement_time_s[i])


def final_state(run: ShiftRun) -> tuple[ShiftPhase, float]:
    """(last phase the traced simulation entered, when [s]): DONE/FAILED are entered on the tick the run ends, so
    the trace itself never shows them."""
    starts = run.phase_start_s[run.trace_sim]
    reached = [p for p in ShiftPhase if np.isfinite(starts[p])]
    last = max(reached, key=lambda p: (starts[p], p.value))
    return last, float(starts[last])


SLIP_VISIBLE_S = 0.02
"""Δθ is drawn only where the teeth slip by less than one pitch in this time [s], |Δω| < pitch / 20 ms: faster, the
wrapped angle aliases into a hatch (one wrap every ~4 ms at the start of an upshift) and says nothing."""


def shift_panels(runs: Mapping[str, ShiftRun], out_dir: Path, *, params: Params, prefix: str = "fig11") -> list[Path]:
    """Fig. 11 (a)-(f), and (g) the vehicle's acceleration and jerk, of the traced simulation of each run
    (strategy name → run), one PNG per panel and one overview."""
    out_dir.mkdir(parents=True, exist_ok=True)
    names = list(runs)
    for name, run in runs.items():
        if run.trace is None:
            raise ParameterError(f"run {name!r} has no trace; run it with trace_sim set to draw Fig. 11")
    first = next(iter(runs.values()))
    target, old = first.direction.target_ring, first.direction.old_ring
    pitch = geometry.pitch_rad(params.teeth)
    slip_max = pitch / SLIP_VISIBLE_S
    finger = params.shift_actuator.finger_length_m
    panels = []

    def each(ax: plt.Axes, fn, **legend) -> None:
        for name in names:
            fn(ax, name, runs[name].trace, _COLORS.get(name, None), _strategy_zorder(name))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, **legend)

    def a(ax: plt.Axes) -> None:
        def f(ax, name, tr, c, z):
            t = _ms(tr)
            ax.plot(t, tr["output_shaft_velocity_rad_per_s"], color=c, zorder=z,
                    label=f"{name}: sleeve (output shaft)")
            ax.plot(t, tr[f"ring{target}_velocity_rad_per_s"], color=c, ls="--", zorder=z,
                    label=f"{name}: ring {target} (target gear)")
            ax.plot(t, tr[f"ring{old}_velocity_rad_per_s"], color=c, ls=":", zorder=z,
                    label=f"{name}: ring {old} (old gear)")
        each(ax, f)
        ax.set(title="(a) gear speeds", xlabel="t [ms]", ylabel="ω [rad/s]")

    def b(ax: plt.Axes) -> None:
        ax2 = ax.twinx()
        for name in names:
            tr, c, z = runs[name].trace, _COLORS.get(name), _strategy_zorder(name)
            d_omega = tr["signal/delta_omega_rad_per_s"]
            d_theta = np.where(np.abs(d_omega) < slip_max, tr["signal/delta_theta_rad"], np.nan)
            ax.plot(_ms(tr), d_omega, color=c, zorder=z, label=f"{name}: Δω")
            ax2.plot(_ms(tr), np.degrees(_break_wraps(d_theta, pitch)), color=c, ls=":", lw=1.2, zorder=z,
                     label=f"{name}: Δθ (dotted), where |Δω| < {slip_max:.0f} rad/s")
        ax.set(title=f"(b) speed and angle difference to ring {target}", xlabel="t [ms]", ylabel="Δω [rad/s]")
        ax2.set_ylabel("Δθ wrapped to ±p/2 [°], 0 = aligned")
        half_deg = math.degrees(pitch / 2) * 1.05
        ax2.set_ylim(-half_deg, half_deg)
        ax.grid(alpha=0.3)
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = ax2.get_legend_handles_labels()
        ax2.legend(h1 + h2, l1 + l2, fontsize=7, loc="upper left")  # on the twin: drawn above its lines

    def c(ax: plt.Axes) -> None:
        def f(ax, name, tr, col, z):
            phase, t_end = final_state(runs[name])
            t, ph = _ms(tr), tr["signal/phase"]
            # The final phase is entered on the tick the run ends; draw it to the end of the trace.
            ax.step(np.append(t, 1e3 * t_end), np.append(ph, phase.value), where="post", color=col, zorder=z,
                    label=f"{name}: ends {phase.name.lower()} at {1e3 * t_end:.0f} ms")
            ax.plot([1e3 * t_end], [phase.value], "o", color=col, zorder=z)
        each(ax, f, loc="upper left")
        ax.set_yticks([p.value for p in ShiftPhase], [p.name.lower() for p in ShiftPhase], fontsize=7)
        ax.set(title="(c) gear state / shift phase", xlabel="t [ms]", ylabel="phase (gear state)")

    def d(ax: plt.Axes) -> None:
        def f(ax, name, tr, col, z):
            t0, t1 = engagement_window_s(runs[name])
            t = tr["time_s"]
            force = tr[f"axial_force_ring{target}_n"]
            inside = (t >= t0) & (t <= t1)
            peak = max(float(force[inside].max()), 0.0) + 0.0 if inside.any() else math.nan  # + 0.0: no "-0"
            if np.isfinite(t1):
                ax.axvspan(1e3 * t0, 1e3 * t1, color=col, alpha=0.12, zorder=0,
                           label=f"{name}: neutral → engaged (peak {peak:.0f} N)")
            ax.plot(1e3 * t, force, color=col, lw=0.9, zorder=z, label=f"{name}: axial force")
        each(ax, f, loc="center left")
        ax.set(title=f"(d) axial tooth force, ring {target} on the sleeve", xlabel="t [ms]", ylabel="F [N]")

    def e(ax: plt.Axes) -> None:
        def f(ax, name, tr, col, z):
            ax.plot(_ms(tr), tr["drive_torque_demand_n_m"], color=col, ls="--", zorder=z,
                    label=f"{name}: demanded")
            ax.plot(_ms(tr), tr["drive_torque_n_m"], color=col, zorder=z, label=f"{name}: actual")
        each(ax, f)
        ax.set(title="(e) drive motor torque", xlabel="t [ms]", ylabel="T_m [N·m]")

    def g(ax: plt.Axes) -> None:
        def f(ax, name, tr, col, z):
            t = _ms(tr)
            ax.plot(t, tr["signal/sleeve_reference_m"] * 1e3, color=col, ls="--", zorder=z,
                    label=f"{name}: plan x_ref")
            ax.plot(t, sleeve_travel_m(finger, tr["shift_shaft_position_rad"]) * 1e3, color=col, lw=1.6, alpha=0.6,
                    zorder=z, label=f"{name}: L·θ_s (shift-shaft sensor)")
            ax.plot(t, tr["sleeve_position_m"] * 1e3, color="k" if name == "active" else col, ls=":", lw=1.0,
                    zorder=z + 0.5, label=f"{name}: x_slv (true sleeve, incl. fork deflection)")
        each(ax, f, loc="best")
        ax.set(title="(f) planned, measured and true sleeve position", xlabel="t [ms]", ylabel="x [mm]")

    def h(ax: plt.Axes) -> None:
        ax2 = ax.twinx()
        for name in names:
            tr, col, z = runs[name].trace, _COLORS.get(name), _strategy_zorder(name)
            t = _ms(tr)
            # The unfiltered acceleration carries the teeth's kHz ringing through the half-shaft's damping: faint,
            # behind the low-passed one the metrics use.
            ax.plot(t, tr["vehicle_acceleration_m_per_s2"], color=col, lw=0.5, alpha=0.3, zorder=z - 1)
            ax.plot(t, tr["vehicle_acceleration_filtered_m_per_s2"], color=col, lw=1.4, zorder=z,
                    label=f"{name}: a, {JERK_FILTER_CUTOFF_HZ:g} Hz low-pass (faint: unfiltered)")
            jerk = tr["vehicle_jerk_m_per_s3"]
            ax2.plot(t, jerk, color=col, ls=":", lw=1.1, zorder=z,
                     label=f"{name}: jerk (dotted), peak {np.max(np.abs(jerk[tr['time_s'] >= command])):.1f} m/s³")
        ax.set(title="(g) vehicle longitudinal acceleration and jerk", xlabel="t [ms]", ylabel="a [m/s²]")
        ax2.set_ylabel("jerk [m/s³]")
        for axis in (ax, ax2):  # symmetric: both zeros on one line
            top = max(abs(v) for v in axis.get_ylim())
            axis.set_ylim(-top, top)
        ax.grid(alpha=0.3)
        h1, l1 = ax.get_legend_handles_labels()
        h2, l2 = ax2.get_legend_handles_labels()
        ax2.legend(h1 + h2, l1 + l2, fontsize=7, loc="upper center")  # the torque hole is empty above

    command = params.shift.command_time_s
    drawers = {"a_gear_speeds": a, "b_speed_angle_difference": b, "c_phase": c, "d_axial_force": d,
               "e_drive_torque": e, "f_sleeve_trajectory": g, "g_vehicle_acceleration_jerk": h}
    for key, draw in drawers.items():
        fig, ax = plt.subplots(figsize=(7, 3.6))
        draw(ax)
        panels.append(save(fig, out_dir / f"{prefix}_{key}.png"))
    fig, axes = plt.subplots(4, 2, figsize=(13, 14.5))
    for ax, draw in zip(axes.flat, drawers.values(), strict=False):
        draw(ax)
    axes.flat[-1].set_axis_off()
    panels.append(save(fig, out_dir / f"{prefix}_overview.png"))
    return panels


def tracking_panels(traces: Mapping[str, Trace], out_dir: Path, *, finger_length_m: float,
                    prefix: str = "fig12") -> list[Path]:
    """Fig. 12 (a)-(d): trajectory, voltage, tracking error, convergence (|error| on a log scale)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []

    def err(tr: Trace) -> np.ndarray:
        return tracking_error_m(finger_length_m, tr["shift_shaft_position_rad"], tr["signal/sleeve_reference_m"])

    def a(ax: plt.Axes) -> None:
        first = next(iter(traces.values()))
        ax.plot(_ms(first), first["signal/sleeve_reference_m"] * 1e3, color="k", ls="--", label="planned")
        for name, tr in traces.items():
            ax.plot(_ms(tr), sleeve_travel_m(finger_length_m, tr["shift_shaft_position_rad"]) * 1e3,
                    color=_COLORS.get(name), label=name)
        ax.set(title="(a) sleeve trajectory tracking", xlabel="t [ms]", ylabel="L·θ_s [mm]")

    def b(ax: plt.Axes) -> None:
        for name, tr in traces.items():
            ax.plot(_ms(tr), tr["shift_voltage_v"], color=_COLORS.get(name), label=name)
        ax.set(title="(b) shift motor voltage", xlabel="t [ms]", ylabel="u [V]")

    def c(ax: plt.Axes) -> None:
        for name, tr in traces.items():
            ax.plot(_ms(tr), err(tr) * 1e3, color=_COLORS.get(name), label=name)
        ax.set(title="(c) tracking error", xlabel="t [ms]", ylabel="e [mm]")

    def d(ax: plt.Axes) -> None:
        for name, tr in traces.items():
            ax.semilogy(_ms(tr), np.maximum(np.abs(err(tr)) * 1e3, 1e-6), color=_COLORS.get(name), label=name)
        ax.set(title="(d) convergence: |e| on a log scale", xlabel="t [ms]", ylabel="|e| [mm]")

    drawers = {"a_trajectory": a, "b_voltage": b, "c_error": c, "d_convergence": d}
    for key, draw in drawers.items():
        fig, ax = plt.subplots(figsize=(7, 3.6))
        draw(ax)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        paths.append(save(fig, out_dir / f"{prefix}_{key}.png"))
    fig, axes = plt.subplots(2, 2, figsize=(13, 7.5))
    for ax, draw in zip(axes.flat, drawers.values(), strict=True):
        draw(ax)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    paths.append(save(fig, out_dir / f"{prefix}_overview.png"))
    return paths


def _column(table, name: str) -> np.ndarray:
    """A table column as a float array, nulls as NaN (bools as 0/1)."""
    return np.array([np.nan if v is None else float(v) for v in table[name].to_pylist()])


def _rate_with_counts(hit: np.ndarray, groups: np.ndarray, keys: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    counts = np.array([np.sum(groups == k) for k in keys])
    rate = np.array([hit[groups == k].mean() if c else np.nan for k, c in zip(keys, counts, strict=True)])
    return rate, counts


def study_figures(table, out_dir: Path, *, params: Params, direction: str, varied: Sequence[str] = (),
                  prefix: str = "study") -> list[Path]:
    """The figures of a Monte Carlo study table (:mod:`nsamt_mj.study`): peak axial force distributions per
    strategy, the clash rate over (initial angle, Δω) as a shiftability map, engagement- and shift-time CDFs, and
    for each varied parameter in ``varied`` the clash and not-engaged rates against it, beside the analytic
    straight-push reference 1 − backlash/pitch (column ``blocked_fraction``) and the conventional strategy's
    geometric predicate at the measured tip state (column ``predicted_clash``), and its robustness curves: median
    and p95 of the peak axial force and of the shift time against it.

    Δω is the speed difference the drive motor must remove at the shift, ω_out·(1 − i_old/i_new) [rad/s]; failed
    rows are left out of the force, time and clash plots and counted in the not-engaged rate.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    strategies = sorted(set(table["strategy"].to_pylist()))
    i1, i2 = params.driveline.gear1_ratio, params.driveline.gear2_ratio
    i_old, i_new = (i1, i2) if direction == "up" else (i2, i1)
    by = {s: np.array([v == s for v in table["strategy"].to_pylist()]) for s in strategies}
    failed = _column(table, "failed") > 0
    clash = np.nan_to_num(_column(table, "clash_events")) > 0
    engaged = _column(table, "engaged") > 0
    paths = []

    fig, ax = plt.subplots(figsize=(7, 3.6))
    force = _column(table, "peak_axial_force_n")
    finite = force[np.isfinite(force)]
    bins = np.linspace(0.0, max(float(finite.max()) if finite.size else 1.0, 1.0), 31)
    for s in strategies:
        f = force[by[s] & ~failed & np.isfinite(force)]
        ax.hist(f, bins=bins, histtype="step", lw=1.5, color=_COLORS.get(s), zorder=_strategy_zorder(s),
                label=f"{s}: n = {f.size}, {np.sum(f == 0)} at 0 N, median {np.median(f) if f.size else np.nan:.0f} N")
    ax.axvline(params.shift.clash_force_threshold_n, color="k", ls=":", lw=0.8, label="clash threshold")
    ax.set(title="peak axial tooth force during the engagement (neutral → engaged)", xlabel="F [N]",
           ylabel="shifts")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    paths.append(save(fig, out_dir / f"{prefix}_peak_axial_force.png"))

    angle = np.degrees(_column(table, "initial_angle_rad"))
    d_omega = _column(table, "output_speed_rad_per_s") * (1.0 - i_old / i_new)
    fig, axes = plt.subplots(1, len(strategies), figsize=(5.0 * len(strategies) + 1.0, 4.2), squeeze=False,
                             layout="constrained")
    nbin = int(np.clip(np.sqrt(np.sum(~failed) / max(len(strategies), 1) / 3), 2, 12))
    a_edges = np.linspace(np.nanmin(angle), np.nanmax(angle) + 1e-9, nbin + 1)
    w_edges = np.linspace(np.nanmin(d_omega), np.nanmax(d_omega) + 1e-9, nbin + 1)
    for ax, s in zip(axes[0], strategies, strict=True):
        m = by[s] & ~failed
        n, _, _ = np.histogram2d(angle[m], d_omega[m], bins=(a_edges, w_edges))
        k, _, _ = np.histogram2d(angle[m & clash], d_omega[m & clash], bins=(a_edges, w_edges))
        with np.errstate(invalid="ignore", divide="ignore"):
            rate = np.where(n > 0, k / n, np.nan)
        im = ax.pcolormesh(a_edges, w_edges, rate.T, vmin=0.0, vmax=1.0, cmap="RdYlGn_r")
        ax.scatter(angle[m], d_omega[m], s=6, c=np.where(clash[m], "k", "w"), edgecolors="k", linewidths=0.3)
        ax.set(title=f"{s}: {int(k.sum())} clashes in {int(n.sum())} shifts", xlabel="initial angle Δθ₀ [°]",
               ylabel="Δω at the shift [rad/s]")
    fig.suptitle("shiftability: clash rate over (initial angle, speed difference); dots: shifts, black = clash",
                 fontsize=10)
    fig.colorbar(im, ax=axes[0].tolist(), label="clash rate")
    fig.savefig(out_dir / f"{prefix}_shiftability_map.png", dpi=130)
    plt.close(fig)
    paths.append(out_dir / f"{prefix}_shiftability_map.png")

    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
    for ax, col, title in zip(axes, ("engagement_time_s", "shift_time_s"),
                              ("engagement time (neutral → engaged)", "shift time (command → torque recovered)"),
                              strict=True):
        values = _column(table, col)
        for s in strategies:
            v = np.sort(values[by[s] & ~failed & np.isfinite(values)]) * 1e3
            if v.size:
                ax.step(v, np.arange(1, v.size + 1) / v.size, where="post", color=_COLORS.get(s),
                        zorder=_strategy_zorder(s), label=f"{s} (n = {v.size}, median {np.median(v):.0f} ms)")
        ax.set(title=f"CDF of the {title}", xlabel="t [ms]", ylabel="fraction of shifts", ylim=(0, 1.02))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    paths.append(save(fig, out_dir / f"{prefix}_time_cdfs.png"))

    for name in varied:
        raw = table[name].to_pylist()
        x = np.array(raw, dtype=float)
        keys = np.unique(x)
        if keys.size > 12:  # a continuous distribution: quantile bins
            edges = np.unique(np.quantile(x, np.linspace(0, 1, 9)))
            groups = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, edges.size - 2)
            centres = 0.5 * (edges[:-1] + edges[1:])
            keys = np.arange(centres.size)
        else:
            groups, centres = x, keys
        fig, ax = plt.subplots(figsize=(7, 3.6))
        for s in strategies:
            rate, counts = _rate_with_counts(clash[by[s] & ~failed], groups[by[s] & ~failed], keys)
            miss, _ = _rate_with_counts(~engaged[by[s]], groups[by[s]], keys)
            ax.plot(centres, rate, "o-", color=_COLORS.get(s), zorder=_strategy_zorder(s),
                    label=f"{s}: clash rate ({int(counts.sum())} shifts)")
            ax.plot(centres, miss, "s--", color=_COLORS.get(s), zorder=_strategy_zorder(s), alpha=0.7,
                    label=f"{s}: not engaged (failed or blocked)")
        if "blocked_fraction" in table.column_names:
            blocked = _column(table, "blocked_fraction")
            ref = [np.nanmean(blocked[groups == k]) if np.any(groups == k) else np.nan for k in keys]
            ax.plot(centres, ref, "k--", lw=1.0, label="analytic, straight push at Δω = 0: 1 − backlash/pitch")
        if "predicted_clash" in table.column_names and "conventional" in by:
            m = by["conventional"] & ~failed
            pred, _ = _rate_with_counts(_column(table, "predicted_clash")[m] > 0, groups[m], keys)
            ax.plot(centres, pred, "k:", lw=1.0, label="conventional: geometric predicate at the measured tip state")
        ax.set(title=f"clash and not-engaged rate against {name}", xlabel=name, ylabel="fraction of shifts",
               ylim=(-0.03, 1.03))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        paths.append(save(fig, out_dir / f"{prefix}_clash_vs_{name.replace('.', '_')}.png"))

        # Robustness: how the engagement's peak force and the shift time move with the parameter.
        fig, axes = plt.subplots(1, 2, figsize=(11, 3.6))
        for ax, col, scale, label in ((axes[0], "peak_axial_force_n", 1.0, "peak axial force [N]"),
                                      (axes[1], "shift_time_s", 1e3, "shift time [ms]")):
            values = _column(table, col) * scale
            for s in strategies:
                m = by[s] & ~failed & np.isfinite(values)
                qs = np.array([np.percentile(values[m & (groups == k)], (50, 95)) if np.any(m & (groups == k))
                               else (np.nan, np.nan) for k in keys])
                ax.plot(centres, qs[:, 0], "o-", color=_COLORS.get(s), zorder=_strategy_zorder(s),
                        label=f"{s}: median")
                ax.plot(centres, qs[:, 1], "^:", color=_COLORS.get(s), zorder=_strategy_zorder(s), label=f"{s}: p95")
            ax.set(title=f"{label.split(' [')[0]} against {name}", xlabel=name, ylabel=label)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        paths.append(save(fig, out_dir / f"{prefix}_robustness_vs_{name.replace('.', '_')}.png"))
    return paths
