"""The plant's environment: road load with its unannounced step, the sleeve interference, the true drive motor."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from nsamt_mj import disturbance
from nsamt_mj.environment import Environment, plant_model
from nsamt_mj.errors import ParameterError
from nsamt_mj.model import compile_model
from nsamt_mj.params import Params


def test_road_load_steps_unannounced_and_opposes_the_motion():
    p = Params().replace(environment={"road_load_step_n_m": 100.0, "road_load_step_time_s": 0.05})
    env = Environment(p, 3, road_load_n_m=np.array([0.0, 20.0, 60.0]))
    before = env.controls(0.049, np.array([100.0, 100.0, -100.0]))
    after = env.controls(0.05, np.array([100.0, 100.0, -100.0]))
    np.testing.assert_allclose(before.road_load_n_m, [0.0, -20.0, 60.0])
    np.testing.assert_allclose(after.road_load_n_m, [-100.0, -120.0, 160.0])
    np.testing.assert_allclose(after.sleeve_disturbance_n, disturbance.sleeve_force_n(np.full(3, 0.05),
                                                                                      p.disturbance))


def test_road_load_default_is_the_driveline_value():
    env = Environment(Params(), 2)
    np.testing.assert_allclose(env.road_load_magnitude_n_m(0.3), Params().driveline.road_load_n_m)
    with pytest.raises(ParameterError, match="road_load_n_m"):
        Environment(Params(), 2, road_load_n_m=np.array([1.0, np.nan]))


def test_ripple_is_a_sine_on_top():
    p = Params().replace(environment={"road_load_ripple_n_m": 5.0, "road_load_ripple_frequency_hz": 10.0})
    env = Environment(p, 1)
    t = np.linspace(0, 0.1, 1001)
    values = np.array([env.road_load_magnitude_n_m(ti)[0] for ti in t])
    assert values.max() == pytest.approx(25.0, abs=1e-3) and values.min() == pytest.approx(15.0, abs=1e-3)


def test_plant_model_has_the_true_lag_and_gain():
    p = Params().replace(drive_motor={"true_torque_lag_scale": 2.0, "true_torque_gain": 0.95})
    model = compile_model(p)
    plant = plant_model(model, p)
    a = model.actuator("drive_motor").id
    assert plant.actuator_dynprm[a, 0] == pytest.approx(2.0 * p.drive_motor.torque_time_constant_s)
    assert plant.actuator_gainprm[a, 0] == pytest.approx(0.95)
    assert model.actuator_dynprm[a, 0] == pytest.approx(p.drive_motor.torque_time_constant_s)  # not touched
    same = plant_model(model, Params())
    np.testing.assert_array_equal(same.actuator_dynprm, model.actuator_dynprm)
    np.testing.assert_array_equal(same.actuator_gainprm, model.actuator_gainprm)


def test_the_closed_loop_writes_the_environment_and_a_controller_only_its_motors():
    """The loop writes its environment's road load and interference; a controller commands only the two motors
    (``Commands`` has no other control), so it cannot decide, or know, what acts on the plant."""
    from nsamt_mj.interfaces import Commands
    from nsamt_mj.sim import ClosedLoop
    from nsamt_mj.state import make_state

    p = Params().replace(environment={"road_load_step_n_m": 100.0, "road_load_step_time_s": 0.002})
    model = compile_model(p)
    env = Environment(p, 2, road_load_n_m=np.array([10.0, 30.0]))
    loop = ClosedLoop(model, p, 2, environment=env)

    assert [f.name for f in dataclasses.fields(Commands)] == ["shift_voltage_v", "drive_torque_demand_n_m", "signals"]

    class Idle:
        done = np.zeros(2, bool)

        def step(self, meas):
            return Commands(np.zeros(2), np.zeros(2))

    class Tape:
        def __init__(self):
            self.road, self.force, self.t = [], [], []

        def on_tick(self, record):
            self.road.append(record.ctrl[:, 0, loop.index.ctrl["road_load"]].copy())
            self.force.append(record.ctrl[:, 0, loop.index.ctrl["sleeve_disturbance"]].copy())
            self.t.append(record.time_s[0] - p.simulation.timestep_s)

    tape = Tape()
    initial = make_state(model, p, sleeve_position_m=0.0, output_speed_rad_per_s=100.0, motor_speed_rad_per_s=200.0,
                         nsim=2)
    loop.run(Idle(), initial, 0.004, [tape])
    for t, road, force in zip(tape.t, tape.road, tape.force, strict=True):
        np.testing.assert_allclose(road, -env.road_load_magnitude_n_m(t))
        np.testing.assert_allclose(force, disturbance.sleeve_force_n(np.full(2, t), p.disturbance))
    assert -tape.road[-1][0] == pytest.approx(110.0)
