"""Parameters: defaults, validation errors that name key/value/range, TOML round trip."""

import math

import pytest

from nsamt_mj import params as P
from nsamt_mj.errors import ParameterError


def test_defaults_are_table1():
    sa = P.Params().shift_actuator
    assert (sa.supply_voltage_v, sa.torque_constant_n_m_per_a, sa.back_emf_constant_v_s_per_rad) == (12.0, 0.02, 0.12)
    assert (sa.resistance_ohm, sa.inductance_h, sa.rotor_inertia_kg_m2) == (0.47, 0.0216, 0.0008)
    assert (sa.reduction_ratio, sa.finger_length_m, sa.damping_n_m_s_per_rad) == (20.0, 0.02, 0.005)
    assert sa.motor_constant == pytest.approx(math.sqrt(0.02 * 0.12))


def test_toml_round_trip(tmp_path):
    p = P.Params().replace(teeth={"tooth_count": 18}, contact={"friction_coefficient": 0.05},
                           control={"backstepping_lambda": [70.0, 80.0, 10.0]})
    f = tmp_path / "c.toml"
    f.write_text(P.dumps(p))
    assert P.load(f) == p


def test_partial_config_overrides_only_given_keys(tmp_path):
    f = tmp_path / "c.toml"
    f.write_text("[sleeve]\nmass_kg = 0.7\n")
    p = P.load(f)
    assert p.sleeve.mass_kg == 0.7
    assert p.teeth == P.Params().teeth


@pytest.mark.parametrize(("override", "words"), [
    ({"sleeve": {"mass_kg": -1.0}}, ["sleeve.mass_kg", "-1.0", "(0, inf)"]),
    ({"sleeve": {"mass_kg": 0.0}}, ["sleeve.mass_kg", "(0, inf)"]),
    ({"teeth": {"chamfer_angle_rad": 1.6}}, ["teeth.chamfer_angle_rad", "1.6", "(0, 1.5708)"]),
    ({"teeth": {"chamfer_angle_rad": 0.0}}, ["teeth.chamfer_angle_rad"]),
    ({"teeth": {"tooth_count": 1}}, ["teeth.tooth_count", "1", "[2, 200]"]),
    ({"teeth": {"tooth_count": 60}}, ["do not fit the pitch", "teeth.tooth_count = 60"]),
    ({"teeth": {"tooth_count": 24.0}}, ["teeth.tooth_count", "expected int"]),
    ({"teeth": {"foo": 1}}, ["unknown parameter teeth.foo", "tooth_count"]),
    ({"gears": {}}, ["unknown parameter group 'gears'"]),
    ({"sleeve": {"mass_kg": "heavy"}}, ["sleeve.mass_kg", "expected float"]),
    ({"simulation": {"timestep_s": 1e-4, "control_period_s": 1e-3}}, ["simulation.timestep_s", "too large"]),
    ({"simulation": {"timestep_s": 3e-6, "control_period_s": 1e-3}}, ["whole multiple"]),
    ({"contact": {"damping_ratio": float("nan")}}, ["contact.damping_ratio", "not finite"]),
    ({"control": {"backstepping_lambda": [1.0, 2.0]}}, ["control.backstepping_lambda", "3 numbers"]),
    ({"driveline": {"gear2_ratio": 3.0}}, ["driveline.gear2_ratio", "smaller than"]),
    ({"teeth": {"tip_land_width_m": 0.005}}, ["teeth.tip_land_width_m"]),
])
def test_bad_values_are_rejected_with_key_value_and_range(override, words):
    with pytest.raises(ParameterError) as exc:
        P.from_dict(override)
    for w in words:
        assert w in str(exc.value)


def test_bad_toml_file_is_a_parameter_error(tmp_path):
    f = tmp_path / "bad.toml"
    f.write_text("[teeth\n")
    with pytest.raises(ParameterError, match="not valid TOML"):
        P.load(f)
    with pytest.raises(ParameterError, match="does not exist"):
        P.load(tmp_path / "missing.toml")


def test_every_parameter_is_documented():
    rows = P.documentation()
    assert len(rows) > 50
    for key, _default, valid, doc in rows:
        assert doc and valid, key
