"""The driveline's derived quantities: each agrees with the model built from the same parameters and with its
definition."""

import numpy as np
import pytest

from nsamt_mj import driveline
from nsamt_mj.controllers.nominal import NominalModel
from nsamt_mj.driveline import ShiftDirection
from nsamt_mj.model import compile_model
from nsamt_mj.params import Params

P = Params()


def test_the_models_sleeve_has_the_driveline_s_polar_inertia():
    model = compile_model(P)
    assert model.body("sleeve").inertia[2] == driveline.sleeve_polar_inertia_kg_m2(P)
    assert driveline.output_inertia_kg_m2(P) == (P.driveline.output_inertia_kg_m2
                                                 + driveline.sleeve_polar_inertia_kg_m2(P))


def test_gear_ratios_swap_with_the_direction():
    up = driveline.gear_ratios(P.driveline, ShiftDirection.UP)
    down = driveline.gear_ratios(P.driveline, ShiftDirection.DOWN)
    assert up == (P.driveline.gear1_ratio, P.driveline.gear2_ratio) == down[::-1]
    assert ShiftDirection.UP.sign == -ShiftDirection.DOWN.sign == 1.0
    assert (ShiftDirection.UP.old_ring, ShiftDirection.UP.target_ring) == (1, 2)


def test_shift_shaft_inertia_is_the_nominal_models():
    sa = P.shift_actuator
    j_eq = driveline.shift_shaft_inertia_kg_m2(sa, P.sleeve.mass_kg)
    assert j_eq == pytest.approx(sa.rotor_inertia_kg_m2 * sa.reduction_ratio**2
                                 + P.sleeve.mass_kg * sa.finger_length_m**2, rel=1e-15)
    m = NominalModel.from_params(sa, P.sleeve.mass_kg)
    assert m.load_rate_gain_rad_per_n_s2 == pytest.approx(sa.finger_length_m / j_eq, rel=1e-15)
    scaled = driveline.shift_shaft_inertia_kg_m2(sa, P.sleeve.mass_kg, rotor_inertia_scale=2.0)
    assert scaled - j_eq == pytest.approx(sa.rotor_inertia_kg_m2 * sa.reduction_ratio**2, rel=1e-12)


def test_tracking_error_is_the_sensor_travel_minus_the_reference():
    theta = np.array([0.0, 0.1, -0.2])
    ref = np.array([0.001, 0.0, -0.004])
    np.testing.assert_array_equal(driveline.tracking_error_m(0.02, theta, ref), 0.02 * theta - ref)
