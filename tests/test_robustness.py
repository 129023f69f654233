"""The shift as a TCU runs it: the controllers see only their sensors, never the plant, its environment or its true
parameters; ideal sensors give what the exact sensors give."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

from nsamt_mj import geometry
from nsamt_mj.errors import PlantOnlyError
from nsamt_mj.params import PLANT_ONLY, Params, controller_view
from nsamt_mj.robustness import run_sensed_shift
from nsamt_mj.shift import run_shift

CONTROLLERS = Path(__file__).resolve().parents[1] / "controllers"


PLANT = ("nsamt_mj.environment", "nsamt_mj.disturbance", "nsamt_mj.sim", "nsamt_mj.model", "nsamt_mj.state",
         "nsamt_mj.sensor_models", "mujoco")
"""What the controllers may not import: the plant's environment and interference, the loop and its model and state,
the sensor models (which read the truth), MuJoCo itself (also an import-linter contract in pyproject.toml)."""


def test_no_controller_imports_the_plant():
    for path in sorted(CONTROLLERS.glob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            names = []
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            for plant in PLANT:
                assert not any(n == plant or n.startswith(plant + ".") for n in names), f"{path.name} imports {plant}"


def test_the_controller_view_hides_every_plant_only_parameter():
    view = controller_view(Params())
    for name in PLANT_ONLY:
        group, _, key = name.partition(".")
        hidden = getattr(view, group) if not key else getattr(getattr(view, group), key)
        with pytest.raises(PlantOnlyError, match=name.replace(".", r"\.")):
            float(hidden) if key else hidden.road_load_step_n_m
    # What a TCU is calibrated with stays readable: the nominal lag, the sensors' data sheet, the inertias.
    assert view.drive_motor.torque_time_constant_s == Params().drive_motor.torque_time_constant_s
    assert view.sensors.resolver_step_rad == Params().sensors.resolver_step_rad


def test_a_shift_s_tcu_reads_only_its_sensors_and_the_controller_view(monkeypatch):
    """In the main job's shift the TCU receives :class:`Readings` at every tick (never the plant's sensors or
    state), and the sequencer and the estimator hold the controller's view of the parameters."""
    from nsamt_mj.controllers.tcu import Tcu
    from nsamt_mj.interfaces import Readings

    seen = []
    step = Tcu.step

    def spy(self, readings):
        seen.append(type(readings))
        return step(self, readings)

    monkeypatch.setattr(Tcu, "step", spy)
    run = run_shift(Params(), "active", [0.05], trace_sim=None, duration_s=0.02)
    assert seen and set(seen) == {Readings}
    for holder in (run.tcu.sequencer, run.tcu.estimator, run.tcu):
        with pytest.raises(PlantOnlyError):
            holder.params.environment.road_load_step_n_m  # noqa: B018
        with pytest.raises(PlantOnlyError):
            float(holder.params.drive_motor.true_torque_gain)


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


def test_ideal_sensors_equal_the_direct_loop():
    """Ideal sensors through the estimator against the sequencer reading the model's sensors exactly (the loop
    before the TCU had sensor models; the environment writes the road load it used to command): the same clash count
    and peak axial force within 5 N, the shift time within 8 ms (the estimated Δf can pick the neighbouring tooth
    gap's timing)."""
    from nsamt_mj.controllers.sequencer import ShiftSequencer
    from nsamt_mj.metrics import ContactMetricsRecorder
    from nsamt_mj.model import compile_model
    from nsamt_mj.shift import ShiftDirection, shift_initial_state, shift_metrics
    from nsamt_mj.sim import ClosedLoop

    p = Params().replace(sensors={"mode": "ideal"})
    pitch = geometry.pitch_rad(p.teeth)
    angles = np.array([0.1, 0.6]) * pitch
    ours = run_sensed_shift(p, "active", angles)
    model = compile_model(p)
    loop = ClosedLoop(model, p, 2)
    seq = ShiftSequencer(controller_view(p), 2, "active")
    contact = ContactMetricsRecorder(loop, p, 2, clash_threshold_n=p.shift.clash_force_threshold_n,
                                     engaged_m=seq.xi_engaged)
    result = loop.run(seq, shift_initial_state(p, ShiftDirection.UP, angles, model), 1.0, [contact])
    direct = shift_metrics(p, ShiftDirection.UP, angles, contact.result(), times=seq.times, phase=seq.phase,
                           failure_reason=result.failure_reason, failed=result.failed, duration_s=1.0)
    np.testing.assert_array_equal(ours.clash_events, direct.clash_events)
    np.testing.assert_allclose(ours.peak_axial_force_n, direct.peak_axial_force_n, atol=5.0)
    np.testing.assert_allclose(ours.shift_time_s, direct.shift_time_s, atol=8e-3)
