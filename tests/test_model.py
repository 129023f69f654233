"""The compiled MuJoCo model: structure, collision filtering, fields equal to parameters, committed assets."""

import itertools

import mujoco
import numpy as np
import pytest

from nsamt_mj import geometry as G
from nsamt_mj.model import MODEL_XML, compile_model, mesh_assets, write_assets
from nsamt_mj.params import Params
from nsamt_mj.resources import assets_dir
from nsamt_mj.state import make_state
from nsamt_mj.validation import round_trip_errors

ASSETS = assets_dir()


@pytest.fixture(scope="module")
def model():
    return compile_model()


def test_one_convex_mesh_geom_per_tooth(model):
    n = Params().teeth.tooth_count
    for body in ("sleeve", "ring1", "ring2"):
        teeth = [i for i in range(model.ngeom) if model.geom_bodyid[i] == model.body(body).id
                 and model.geom_type[i] == mujoco.mjtGeom.mjGEOM_MESH]
        assert len(teeth) == n


def test_only_sleeve_teeth_and_ring_teeth_can_collide(model):
    bodies = {model.body(b).id: b for b in ("sleeve", "ring1", "ring2")}
    for g1, g2 in itertools.combinations(range(model.ngeom), 2):
        can = (model.geom_contype[g1] & model.geom_conaffinity[g2]) or (
            model.geom_contype[g2] & model.geom_conaffinity[g1])
        if not can:
            continue
        names = {bodies.get(model.geom_bodyid[g1]), bodies.get(model.geom_bodyid[g2])}
        assert names in ({"sleeve", "ring1"}, {"sleeve", "ring2"}), (model.geom(g1).name, model.geom(g2).name)


@pytest.mark.parametrize("override", [{}, {"teeth": {"tooth_count": 18}, "sleeve": {"mass_kg": 0.8},
                                           "contact": {"tooth_stiffness_n_per_m": 2e7, "damping_ratio": 0.3},
                                           "driveline": {"gear1_ratio": 3.0}},
                                      {"sleeve": {"fork_rigid": True}}])
def test_compiled_fields_equal_parameters(override):
    p = Params().replace(**override)
    errors = round_trip_errors(p)
    assert max(errors.values()) < 1e-12, errors


def test_rigid_fork_ties_sleeve_to_shift_shaft():
    p = Params().replace(sleeve={"fork_rigid": True})
    m = compile_model(p)
    d = mujoco.MjData(m)
    make_state(m, p, sleeve_position_m=-G.axial_layout(p.teeth).engaged_m, output_speed_rad_per_s=0.0,
               motor_speed_rad_per_s=0.0).load(m, d)
    d.ctrl[m.actuator("shift_motor").id] = 6.0
    for _ in range(2000):
        mujoco.mj_step(m, d)
    x = d.qpos[m.joint("sleeve").qposadr[0]]
    theta = d.qpos[m.joint("shift_shaft").qposadr[0]]
    assert abs(x - p.shift_actuator.finger_length_m * theta) < 1e-6
    assert x > -G.axial_layout(p.teeth).engaged_m + 1e-4


def test_gear_meshes_hold_the_ratios(model):
    p = Params()
    d = mujoco.MjData(model)
    make_state(model, p, sleeve_position_m=0.0, output_speed_rad_per_s=100.0, motor_speed_rad_per_s=250.0
               ).load(model, d)
    d.ctrl[model.actuator("drive_motor").id] = 100.0
    for _ in range(5000):
        mujoco.mj_step(model, d)
    wm = d.qvel[model.joint("drive_motor").dofadr[0]]
    for k, ratio in ((1, p.driveline.gear1_ratio), (2, p.driveline.gear2_ratio)):
        assert d.qvel[model.joint(f"ring{k}").dofadr[0]] == pytest.approx(wm / ratio, rel=1e-4)
    assert wm > 250.0  # the drive torque accelerated the rotor


def test_committed_assets_are_what_the_generator_makes(tmp_path):
    write_assets(tmp_path)
    for name in [MODEL_XML, *mesh_assets(Params())]:
        assert (tmp_path / name).read_bytes() == (ASSETS / name).read_bytes(), name


def test_committed_assets_load_and_match_the_compiled_model(model):
    loaded = mujoco.MjModel.from_xml_path(str(ASSETS / MODEL_XML))
    assert max(round_trip_errors(Params(), loaded).values()) < 1e-12
    for field in ("geom_pos", "geom_quat", "mesh_vert", "body_inertia", "geom_solref", "eq_data"):
        np.testing.assert_array_equal(getattr(loaded, field), getattr(model, field), err_msg=field)
