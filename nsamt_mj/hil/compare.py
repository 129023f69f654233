"""The real-time run against the offline one: the lag (best time shift), the differences with and without it, and
the overlay figure (the paper's Fig. 14: sleeve position, real-time vs offline)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from nsamt_mj import figures  # sets the Agg backend before pyplot is imported
from nsamt_mj.figures import plt

MAX_LAG_S = 5e-3
"""Largest time shift searched [s]: five control ticks."""


def best_shift_s(time_s: np.ndarray, offline: np.ndarray, realtime: np.ndarray, max_lag_s: float = MAX_LAG_S
                 ) -> float:
    """The lag τ [s] (positive: real time behind) minimising the RMS of realtime(t) − offline(t − τ).

    Searched on the common sample grid (uniform, ``time_s`` (n,)), refined between samples by a parabola through
    the best three.
    """
    dt = float(time_s[1] - time_s[0])
    n = len(offline)
    smax = min(round(max_lag_s / dt), n // 4)
    shifts = np.arange(-smax, smax + 1)
    cost = np.empty(len(shifts))
    for i, s in enumerate(shifts):
        d = realtime[s:] - offline[:n - s] if s >= 0 else realtime[:n + s] - offline[-s:]
        cost[i] = np.mean(d**2)
    j = int(np.argmin(cost))
    frac = 0.0
    if 0 < j < len(shifts) - 1:
        c0, c1, c2 = cost[j - 1], cost[j], cost[j + 1]
        den = c0 - 2 * c1 + c2
        frac = 0.5 * (c0 - c2) / den if den > 0 else 0.0
    return float((shifts[j] + frac) * dt)


def compare(offline: dict[str, np.ndarray], realtime: dict[str, np.ndarray], column: str = "sleeve_position_m", *,
            until_s: float | None = None) -> dict[str, float]:
    """Max difference of ``column`` [mm] (same simulated time), the lag [ms] and the max difference once the
    real-time curve is moved back by the lag [mm], over the time both runs cover (up to ``until_s``)."""
    n = min(len(offline["time_s"]), len(realtime["time_s"]))
    if until_s is not None:
        n = min(n, int(np.searchsorted(offline["time_s"], until_s)) + 1)
    t = offline["time_s"][:n]
    a, b = offline[column][:n], realtime[column][:n]
    lag = best_shift_s(t, a, b)
    shifted = np.interp(t - lag, t, a)
    valid = (t - lag >= t[0]) & (t - lag <= t[-1])
    return {"max_difference_mm": float(np.max(np.abs(b - a)) * 1e3),
            "lag_ms": lag * 1e3,
            "max_difference_after_lag_mm": float(np.max(np.abs(b[valid] - shifted[valid])) * 1e3),
            "rms_difference_after_lag_mm": float(np.sqrt(np.mean((b[valid] - shifted[valid]) ** 2)) * 1e3),
            "compared_time_s": float(t[-1] - t[0])}


def overlay_figure(offline: dict[str, np.ndarray], realtime: dict[str, np.ndarray], lag_s: float, path: Path, *,
                   title: str, real_time_factor: float) -> Path:
    """Sleeve position real-time vs offline, and their difference with and without the lag."""
    n = min(len(offline["time_s"]), len(realtime["time_s"]))
    t = offline["time_s"][:n]
    a, b = offline["sleeve_position_m"][:n], realtime["sleeve_position_m"][:n]
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 6), sharex=True, gridspec_kw={"height_ratios": [2, 1]})
    ax1.plot(t * 1e3, a * 1e3, color="0.2", lw=1.6, label="offline closed loop")
    ax1.plot(realtime["time_s"] * 1e3, realtime["sleeve_position_m"] * 1e3, color="tab:red", lw=1.0, ls="--",
             label=f"real time: controller process ticking every 1 ms of simulated time, plant at "
                   f"{real_time_factor:g}× real time")
    if "signal/sleeve_reference_m" in offline:
        ax1.plot(t * 1e3, offline["signal/sleeve_reference_m"][:n] * 1e3, color="tab:blue", lw=0.8, alpha=0.6,
                 label="reference (offline)")
    ax1.set_ylabel("sleeve position [mm]")
    ax1.set_title(title)
    ax1.legend(loc="best", fontsize=8)
    ax1.grid(alpha=0.3)
    shifted = np.interp(t - lag_s, t, a)
    ax2.plot(t * 1e3, (b - a) * 1e6, color="tab:red", lw=0.8,
             label=f"real time − offline (max {np.max(np.abs(b - a)) * 1e6:.1f} µm)")
    ax2.plot(t * 1e3, (b - shifted) * 1e6, color="tab:green", lw=0.8,
             label=f"the same, offline delayed by the lag {lag_s * 1e3:.3f} ms")
    ax2.set_xlabel("time [ms]")
    ax2.set_ylabel("difference [µm]")
    ax2.legend(loc="best", fontsize=8)
    ax2.grid(alpha=0.3)
    return figures.save(fig, path)
