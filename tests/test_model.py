"""The compiled MuJoCo model: structure, collision filtering, fields equal to parameters, committed assets."""

import itertools

import mujoco
import numpy as np
import pytest

from nsamt_mj import contact_checks
from nsamt_mj import geometry as G
from nsamt_mj.model import MODEL_XML, compile_model, mesh_assets, write_assets
from nsamt_mj.params import Params
from nsamt_mj.resources import assets_dir
from nsamt_mj.state import make_state
from nsamt_mj.tooth_contact import ring_tooth_pieces
from nsamt_mj.validation import round_trip_errors

ASSETS = assets_dir()


@pytest.fixture(scope="module")
def model():
    return compile_model()


def test_one_convex_mesh_geom_per_sleeve_tooth_and_two_per_ring_tooth(model):
    n = Params().teeth.tooth_count
    for body, pieces in (("sleeve", 1), ("ring1", 2), ("ring2", 2)):
        teeth = [i for i in range(model.ngeom) if model.geom_bodyid[i] == model.body(body).id
                 and model.geom_type[i] == mujoco.mjtGeom.mjGEOM_MESH]
        assert len(teeth) == pieces * n


def test_ring_tooth_pieces_are_convex_and_span_the_tooth():
    t = Params().teeth
    roof, flank = ring_tooth_pieces(t)
    whole = G.ring_tooth_mesh(t)
    assert roof.is_convex and flank.is_convex
    assert roof.bounds[1][2] == pytest.approx(whole.bounds[1][2])
    assert flank.bounds[0][2] == pytest.approx(whole.bounds[0][2])
    # The flank piece ends below the chamfer, under the roof's full-width band: it has no edge on the chamfer
    # (tests/test_contact_pieces.py: the union is the tooth, the lead-in).
    chamfer_base = t.ring_tooth_length_m - G.chamfer_height_m(t.ring_tooth_width_m, t)
    assert flank.bounds[1][2] < chamfer_base - 5e-5


def test_one_contact_point_per_tooth_pair_and_the_ring_pieces_set_the_contact(model):
    assert model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_MULTICCD
    for k in (1, 2):
        assert model.geom(f"ring{k}_tooth00_roof").priority[0] > model.geom("sleeve_tooth00").priority[0]
        flank = model.geom(f"ring{k}_tooth00_flank")
        assert flank.contype[0] == flank.conaffinity[0] == 0  # collides through its explicit pairs only
    p = Params()
    assert model.geom("ring2_tooth00_roof").solimp[0] == p.contact.impedance
    assert model.npair == 2 * p.teeth.tooth_count**2
    np.testing.assert_array_equal(model.pair_friction[:, 0], p.contact.friction_coefficient)
    np.testing.assert_array_equal(model.pair_solref, model.geom_solref[model.pair_geom2])


def test_penalty_contact_stiffness_is_per_contact_in_newtons_per_metre():
    # Static load on the tip lands: F/K_ax whatever the impedance below 1/N (the statics are exact at any d).
    for d in (1e-4, 1e-3):
        x, _ = contact_checks.axial_load(Params().replace(contact={"impedance": d}), 40.0, duration_s=0.01)
        assert x == pytest.approx(40.0 / Params().contact.axial_stiffness_n_per_m, rel=0.01)


def test_half_shaft_joins_output_shaft_and_vehicle(model):
    p = Params()
    tendon = model.tendon("half_shaft")
    assert model.tendon_stiffness[tendon.id] == p.driveline.half_shaft_stiffness_n_m_per_rad
    assert model.actuator_trnid[model.actuator("road_load").id, 0] == model.joint("vehicle").id
    assert model.body("vehicle").inertia[2] == p.driveline.output_inertia_kg_m2


def test_engaged_start_is_twisted_for_steady_acceleration():
    # Started engaged under drive torque, the half-shaft does not ring: the twist stays within 1 % of its start.
    p = Params()
    m = compile_model(p)
    d = mujoco.MjData(m)
    layout = G.axial_layout(p.teeth)
    state = make_state(m, p, sleeve_position_m=-layout.engaged_m, output_speed_rad_per_s=100.0,
                       motor_speed_rad_per_s=100.0 * p.driveline.gear1_ratio, drive_torque_n_m=40.0,
                       relative_angle_ring1_rad=-G.engagement_half_window_rad(p.teeth))
    state.load(m, d)
    d.ctrl[m.actuator("drive_motor").id] = 40.0
    d.ctrl[m.actuator("road_load").id] = -p.driveline.road_load_n_m
    twist0 = d.sensor("half_shaft_twist").data[0]
    assert twist0 > 0.0
    for _ in range(2500):
        mujoco.mj_step(m, d)
        assert d.sensor("half_shaft_twist").data[0] == pytest.approx(twist0, rel=0.01)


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
                                           "contact": {"axial_stiffness_n_per_m": 2e7, "damping_ratio": 0.3,
                                                       "flank_stiffness_n_per_m": 5e7},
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
