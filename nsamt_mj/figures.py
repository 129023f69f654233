"""Figures as PNG files (matplotlib, no display needed): the paper's Fig. 11 (shift) and Fig. 12 (tracking) panels.

Every function takes per-step traces (:class:`~nsamt_mj.sim.Trace`) and writes files into ``out_dir``; it returns
the paths written.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only: works without a display

import matplotlib.pyplot as plt
import numpy as np

from nsamt_mj.controllers.sequencer import ShiftPhase
from nsamt_mj.sim import Trace

_COLORS = {"active": "tab:green", "conventional": "tab:red", "backstepping": "tab:blue", "pid": "tab:orange"}


def save(fig: plt.Figure, path: Path) -> Path:
    """Lay out, write as a 130 dpi PNG, close; returns the path."""
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)
    return path


def _ms(trace: Trace) -> np.ndarray:
    return trace["time_s"] * 1e3


def shift_panels(traces: Mapping[str, Trace], out_dir: Path, *, target_ring: int, old_ring: int,
                 finger_length_m: float, prefix: str = "fig11") -> list[Path]:
    """Fig. 11 (a)-(f) for the strategies in ``traces`` (name → trace), one PNG per panel and one overview."""
    out_dir.mkdir(parents=True, exist_ok=True)
    names = list(traces)
    panels = []

    def each(ax: plt.Axes, fn) -> None:
        for name in names:
            fn(ax, name, traces[name], _COLORS.get(name, None))
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)

    def a(ax: plt.Axes) -> None:
        def f(ax, name, tr, c):
            ax.plot(_ms(tr), tr["output_shaft_velocity_rad_per_s"], color=c, label=f"sleeve ({name})")
            ax.plot(_ms(tr), tr[f"ring{target_ring}_velocity_rad_per_s"], color=c, ls="--",
                    label=f"ring {target_ring} ({name})")
            ax.plot(_ms(tr), tr[f"ring{old_ring}_velocity_rad_per_s"], color=c, ls=":", label=f"ring {old_ring}")
        each(ax, f)
        ax.set(title="(a) gear speeds", xlabel="t [ms]", ylabel="ω [rad/s]")

    def b(ax: plt.Axes) -> None:
        ax2 = ax.twinx()
        for name in names:
            tr, c = traces[name], _COLORS.get(name)
            ax.plot(_ms(tr), tr["signal/delta_omega_rad_per_s"], color=c, label=f"Δω ({name})")
            ax2.plot(_ms(tr), np.degrees(tr["signal/delta_theta_rad"]), color=c, ls=":", lw=0.8,
                     label=f"Δθ ({name})")
        ax.set(title="(b) speed and angle difference to the target ring", xlabel="t [ms]", ylabel="Δω [rad/s]")
        ax2.set_ylabel("Δθ wrapped [°] (dotted)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="lower right")

    def c(ax: plt.Axes) -> None:
        def f(ax, name, tr, col):
            ax.step(_ms(tr), tr["signal/phase"], where="post", color=col, label=name)
        each(ax, f)
        ax.set_yticks([p.value for p in ShiftPhase], [p.name.lower() for p in ShiftPhase], fontsize=7)
        ax.set(title="(c) gear state / shift phase", xlabel="t [ms]")

    def d(ax: plt.Axes) -> None:
        def f(ax, name, tr, col):
            ax.plot(_ms(tr), tr[f"axial_force_ring{target_ring}_n"], color=col, label=name)
        each(ax, f)
        ax.set(title=f"(d) axial tooth force, ring {target_ring} on the sleeve", xlabel="t [ms]", ylabel="F [N]")

    def e(ax: plt.Axes) -> None:
        def f(ax, name, tr, col):
            ax.plot(_ms(tr), tr["drive_torque_demand_n_m"], color=col, ls="--", label=f"demanded ({name})")
            ax.plot(_ms(tr), tr["drive_torque_n_m"], color=col, label=f"actual ({name})")
        each(ax, f)
        ax.set(title="(e) drive motor torque", xlabel="t [ms]", ylabel="T_m [N·m]")

    def g(ax: plt.Axes) -> None:
        def f(ax, name, tr, col):
            ax.plot(_ms(tr), tr["signal/sleeve_reference_m"] * 1e3, color=col, ls="--", label=f"planned ({name})")
            ax.plot(_ms(tr), tr["shift_shaft_position_rad"] * finger_length_m * 1e3, color=col,
                    label=f"L·θ_s ({name})")
        each(ax, f)
        ax.set(title="(f) planned and actual sleeve trajectory", xlabel="t [ms]", ylabel="x_slv [mm]")

    drawers = {"a_gear_speeds": a, "b_speed_angle_difference": b, "c_phase": c, "d_axial_force": d,
               "e_drive_torque": e, "f_sleeve_trajectory": g}
    for key, draw in drawers.items():
        fig, ax = plt.subplots(figsize=(7, 3.6))
        draw(ax)
        panels.append(save(fig, out_dir / f"{prefix}_{key}.png"))
    fig, axes = plt.subplots(3, 2, figsize=(13, 11))
    for ax, draw in zip(axes.flat, drawers.values(), strict=True):
        draw(ax)
    panels.append(save(fig, out_dir / f"{prefix}_overview.png"))
    return panels


def tracking_panels(traces: Mapping[str, Trace], out_dir: Path, *, finger_length_m: float,
                    prefix: str = "fig12") -> list[Path]:
    """Fig. 12 (a)-(d): trajectory, voltage, tracking error, convergence (|error| on a log scale)."""
    out_dir.mkdir(parents=True, exist_ok=True)
    paths = []

    def err(tr: Trace) -> np.ndarray:
        return finger_length_m * tr["shift_shaft_position_rad"] - tr["signal/sleeve_reference_m"]

    def a(ax: plt.Axes) -> None:
        first = next(iter(traces.values()))
        ax.plot(_ms(first), first["signal/sleeve_reference_m"] * 1e3, color="k", ls="--", label="planned")
        for name, tr in traces.items():
            ax.plot(_ms(tr), finger_length_m * tr["shift_shaft_position_rad"] * 1e3, color=_COLORS.get(name),
                    label=name)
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
