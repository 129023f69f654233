"""Shifts ended by the settle criterion (``shift.end_when_settled``, e.g. ``--config`` of any command or a study
spec's ``[parameters]``): fewer physics steps, the same events and peaks as the fixed settle time."""

import numpy as np

from nsamt_mj.controllers.phases import ShiftPhase
from nsamt_mj.params import Params
from nsamt_mj.shift import run_shift

P = Params().replace(simulation={"colliding_sleeve_teeth": 3}, sensors={"mode": "ideal"})


def test_settled_shifts_end_early_with_the_same_peaks_and_times():
    # A clashing conventional shift: its circumferential peak is the clunk of the flanks, well before the end.
    kw = dict(trace_sim=None, nthread=1, output_speed_rad_per_s=[120.0], road_load_n_m=[30.0])
    fixed = run_shift(P, "conventional", [0.05], **kw)  # shift.end_when_settled defaults to False
    early = run_shift(P.replace(shift={"end_when_settled": True}), "conventional", [0.05], **kw)
    for name in ("peak_axial_force_n", "peak_loaded_axial_force_n", "peak_circumferential_torque_n_m",
                 "clash_events", "shift_time_s", "engagement_time_s", "torque_recovered"):
        np.testing.assert_array_equal(getattr(early.metrics, name), getattr(fixed.metrics, name), err_msg=name)
    assert np.all(early.metrics.torque_recovered)
    # The settle criterion ends the simulation, not the shift: the TCU never hears of it.
    assert np.all(early.finished & early.settled) and np.all(np.isnan(early.phase_start_s[:, ShiftPhase.DONE]))
    settle = early.run.end_time_s - early.phase_start_s[:, ShiftPhase.TORQUE_RECOVERY]
    fixed_settle = fixed.phase_start_s[:, ShiftPhase.DONE] - fixed.phase_start_s[:, ShiftPhase.TORQUE_RECOVERY]
    assert np.all(settle < fixed_settle - 0.005)
    assert np.all(early.run.end_time_s < fixed.run.end_time_s)
