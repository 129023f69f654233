"""The shift as a TCU runs it: the environment stays apart from the controllers; ideal sensors change nothing."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np

from nsamt_mj import geometry
from nsamt_mj.params import Params
from nsamt_mj.robustness import run_sensed_shift
from nsamt_mj.shift import run_shift

CONTROLLERS = Path(__file__).resolve().parents[1] / "controllers"


def test_no_controller_imports_the_environment():
    """The controllers may not read the plant's environment (road load, its step, the true motor)."""
    for path in sorted(CONTROLLERS.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            assert not any(n == "nsamt_mj.environment" or n.startswith("nsamt_mj.environment.") for n in names), \
                f"{path.name} imports the environment"


def test_the_plant_gets_the_environment_not_the_sequencer_s_guess():
    """A +300 N·m road-load step the sequencer cannot know still reaches the plant: the sensed run of the same
    shifts differs from the one without the step, and the shift is still seen through (the batch finishes)."""
    p = Params().replace(sensors={"mode": "ideal"})
    pitch = geometry.pitch_rad(p.teeth)
    angles = np.array([0.25, 0.75]) * pitch
    calm = run_sensed_shift(p, "active", angles)
    step = run_sensed_shift(p.replace(environment={"road_load_step_n_m": 300.0, "road_load_step_time_s": 0.18}),
                            "active", angles)
    assert not np.array_equal(calm.shift_time_s, step.shift_time_s) or not np.array_equal(
        calm.peak_circumferential_torque_n_m, step.peak_circumferential_torque_n_m)
    assert len(step.failed) == 2


def test_ideal_sensors_equal_todays_results():
    """Ideal sensors and no mismatch: the same clash count and peak axial force as the closed loop without
    sensor models, the shift time within 8 ms (the estimated Δf can pick the neighbouring tooth gap's timing)."""
    p = Params().replace(sensors={"mode": "ideal"})
    pitch = geometry.pitch_rad(p.teeth)
    angles = np.array([0.1, 0.6]) * pitch
    ours = run_sensed_shift(p, "active", angles)
    today = run_shift(p, "active", angles, trace_sim=None).metrics
    np.testing.assert_array_equal(ours.clash_events, today.clash_events)
    np.testing.assert_allclose(ours.peak_axial_force_n, today.peak_axial_force_n, atol=5.0)
    np.testing.assert_allclose(ours.shift_time_s, today.shift_time_s, atol=8e-3)


def test_the_main_job_s_tcu_sensing_is_the_sensed_shift():
    """``run_shift(sensing=True)`` (``nsamt-mj shift --sensing tcu``) runs exactly the sensed shift: the same clashes,
    forces and times, bit for bit, with the metrics of the main job."""
    p = Params()
    angles = np.array([0.09, -0.05])
    sensed = run_sensed_shift(p, "conventional", angles)
    main = run_shift(p, "conventional", angles, trace_sim=None, sensing=True).metrics
    np.testing.assert_array_equal(main.clash_events, sensed.clash_events)
    np.testing.assert_array_equal(main.peak_axial_force_n, sensed.peak_axial_force_n)
    np.testing.assert_array_equal(main.peak_circumferential_torque_n_m, sensed.peak_circumferential_torque_n_m)
    np.testing.assert_array_equal(main.shift_time_s, sensed.shift_time_s)
