"""Figures: Fig. 11 marks what the metrics measure (the engagement window, the final phase); the study figures draw
any table of the study's schema, also one with failed rows and a varied parameter."""

import math

import numpy as np
import pyarrow as pa
import pytest

from nsamt_mj import figures
from nsamt_mj.controllers.sequencer import ShiftPhase
from nsamt_mj.params import Params
from nsamt_mj.shift import run_shift

P = Params()


@pytest.fixture(scope="module")
def active_run():
    return run_shift(P, "active", [math.radians(5.0)])


def test_fig11_marks_the_engagement_window_and_the_final_phase(active_run, tmp_path):
    run = active_run
    t = run.trace["time_s"]
    t0, t1 = figures.engagement_window_s(run)
    assert t[0] < t0 < t1 <= t[-1] + 1e-9
    assert t1 - t0 == pytest.approx(run.metrics.engagement_time_s[0])
    inside = (t >= t0) & (t <= t1)
    # the window is the metric's: the peak force inside it is the reported engagement peak
    peak = max(float(run.trace[f"axial_force_ring{run.direction.target_ring}_n"][inside].max()), 0.0)
    assert peak == pytest.approx(float(run.metrics.peak_axial_force_n[0]), abs=1e-6)
    phase, when = figures.final_state(run)
    assert phase is ShiftPhase.DONE and when >= t[-1] - 1e-3
    paths = figures.shift_panels({"active": run}, tmp_path, params=P, prefix="fig11_up")
    assert len(paths) == 8 and all(p.stat().st_size > 0 for p in paths)


def test_wrapped_angles_break_at_the_wrap():
    p = 0.26
    a = np.array([0.1, 0.12, -0.12, -0.1])  # one wrap between the 2nd and 3rd sample
    out = figures._break_wraps(a, p)
    assert np.isnan(out[2]) and np.isfinite(out[[0, 1, 3]]).all()


def test_study_figures_draw_a_table_with_failures_and_a_varied_parameter(tmp_path):
    rng = np.random.default_rng(0)
    n = 40
    strategy = ["active"] * 20 + ["conventional"] * 20
    failed = [False] * 38 + [True] * 2
    table = pa.table({
        "strategy": strategy, "failed": failed, "engaged": [not f for f in failed],
        "clash_events": [0] * 20 + rng.integers(0, 2, 20).tolist(),
        "peak_axial_force_n": [None if f else float(x) for f, x in zip(failed, rng.uniform(0, 500, n), strict=True)],
        "initial_angle_rad": rng.uniform(-0.13, 0.13, n).tolist(),
        "output_speed_rad_per_s": rng.uniform(60, 160, n).tolist(),
        "engagement_time_s": rng.uniform(0.08, 0.15, n).tolist(), "shift_time_s": rng.uniform(0.28, 0.38, n).tolist(),
        "teeth.tooth_count": ([18, 24] * 20), "contact.friction_coefficient": rng.uniform(0.05, 0.2, n).tolist(),
        "blocked_fraction": ([0.4, 0.57] * 20), "predicted_clash": rng.integers(0, 2, n).astype(bool).tolist(),
    })
    paths = figures.study_figures(table, tmp_path, params=P, direction="up",
                                  varied=["teeth.tooth_count", "contact.friction_coefficient"])
    names = sorted(p.name for p in paths)
    assert names == ["study_clash_vs_contact_friction_coefficient.png", "study_clash_vs_teeth_tooth_count.png",
                     "study_peak_axial_force.png", "study_robustness_vs_contact_friction_coefficient.png",
                     "study_robustness_vs_teeth_tooth_count.png", "study_shiftability_map.png",
                     "study_time_cdfs.png"]
    assert all(p.stat().st_size > 0 for p in paths)
