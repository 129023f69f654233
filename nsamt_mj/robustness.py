"""Robustness sweeps: one batch of shifts as the main job runs them (:func:`nsamt_mj.shift.run_shift`: the TCU
behind the sensor models, the plant in its environment with the drive motor's true lag and gain), reduced to what a
robustness table asks (clashes, forces, times) per simulation."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from nsamt_mj.controllers.tracking import TrackingLaw
from nsamt_mj.driveline import ShiftDirection
from nsamt_mj.params import Params
from nsamt_mj.shift import run_shift
from nsamt_mj.sim import Trace


@dataclass
class RobustnessResult:
    """Per-simulation outcome of a sensed shift batch, each (nsim,)."""

    clash_events: np.ndarray
    peak_axial_force_n: np.ndarray
    """during the engagement, before the flanks carry torque [N]."""
    peak_circumferential_torque_n_m: np.ndarray
    """at the target ring's teeth over the whole run: the backlash take-up and the torque recovery [N·m]."""
    shift_time_s: np.ndarray
    """command → torque recovered (NaN if not finished)."""
    failed: np.ndarray
    failure_reason: list[str]
    trace: Trace | None = None
    """the per-step trace of simulation ``trace_sim`` (None if not asked for)."""


def run_sensed_shift(params: Params, strategy: str, initial_angle_rad: Sequence[float] | np.ndarray, *,
                     direction: ShiftDirection | str = ShiftDirection.UP,
                     output_speed_rad_per_s: np.ndarray | float | None = None,
                     road_load_n_m: np.ndarray | float | None = None, nthread: int = 0,
                     duration_s: float = 1.0, trace_sim: int | None = None) -> RobustnessResult:
    """One batch of shifts, one per initial angle, as the main job's ``run_shift``, with the shift counted done when
    the sequencer finished it (whatever the teeth carry: a robustness sweep asks about clashes and times), and scalar
    speeds and loads broadcast."""
    angles = np.atleast_1d(np.asarray(initial_angle_rad, float))
    nsim = len(angles)
    w_out = np.broadcast_to(np.asarray(params.driveline.output_speed_rad_per_s if output_speed_rad_per_s is None
                                       else output_speed_rad_per_s, float), (nsim,)).copy()
    load = None if road_load_n_m is None else np.broadcast_to(np.asarray(road_load_n_m, float), (nsim,)).copy()
    run = run_shift(params, strategy, angles, direction=direction, law=TrackingLaw.BACKSTEPPING, trace_sim=trace_sim,
                    nthread=nthread, duration_s=duration_s, output_speed_rad_per_s=w_out, road_load_n_m=load)
    m = run.metrics
    done = run.finished
    shift_time = np.where(done, run.torque_recovered_s - params.shift.command_time_s, np.nan)
    return RobustnessResult(m.clash_events, m.peak_axial_force_n, m.peak_circumferential_torque_n_m, shift_time,
                            ~done, list(m.failure_reason), run.trace)
