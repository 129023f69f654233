"""The studies' tooth-subset collision mode (``simulation.colliding_sleeve_teeth``): only every (N/n)-th sleeve tooth
collides, each of its contacts N/n times stiffer and more damped, so a ring's summed force and torque, and the metrics,
are those of the full model. Also with one tooth (the studies' choice): every joint is a slide along or a hinge about
the common axis, so what a lone tooth leaves unbalanced off the axis acts on nothing."""

import dataclasses
import functools

import mujoco
import numpy as np
import pytest

from nsamt_mj import contact_checks
from nsamt_mj.errors import ParameterError
from nsamt_mj.model import Index, colliding_sleeve_teeth, compile_model
from nsamt_mj.params import Params
from nsamt_mj.shift import run_shift
from nsamt_mj.sim import contact_points

FULL = Params().replace(sensors={"mode": "ideal"})  # the contact, not the sensing, is under test
SUBSET = FULL.replace(simulation={"colliding_sleeve_teeth": 3})
SUBSETS = [pytest.param(FULL.replace(simulation={"colliding_sleeve_teeth": k}), id=f"{k} of 24") for k in (1, 3)]


def test_the_colliding_count_is_a_divisor_of_the_tooth_count():
    def count(n: int, want: int) -> int:
        p = FULL.replace(teeth={"tooth_count": n}, simulation={"colliding_sleeve_teeth": want})
        return colliding_sleeve_teeth(p)
    assert [count(24, w) for w in (0, 1, 3, 5, 7, 24, 100)] == [24, 1, 3, 6, 8, 24, 24]
    assert count(23, 3) == 23  # a prime tooth count collides with all


def test_subset_model_collides_evenly_spaced_teeth_with_scaled_springs():
    full, sub = compile_model(FULL), compile_model(SUBSET)
    n = FULL.teeth.tooth_count
    sleeve = [i for i in range(sub.ngeom) if sub.geom_bodyid[i] == sub.body("sleeve").id
              and sub.geom_type[i] == mujoco.mjtGeom.mjGEOM_MESH]
    colliding = [mujoco.mj_id2name(sub, mujoco.mjtObj.mjOBJ_GEOM, i) for i in sleeve if sub.geom_contype[i]]
    assert colliding == ["sleeve_tooth00", "sleeve_tooth08", "sleeve_tooth16"]
    assert sub.ngeom == full.ngeom  # the others are still drawn
    assert sub.npair == 2 * 3 * n
    share = n / 3
    roof = sub.geom("ring2_tooth00_roof").id
    np.testing.assert_allclose(sub.geom_solref[roof], share * full.geom_solref[roof], rtol=1e-12)
    np.testing.assert_allclose(sub.pair_solref[0], share * full.pair_solref[0], rtol=1e-12)
    np.testing.assert_allclose(sub.pair_solreffriction[0], share * full.pair_solreffriction[0], rtol=1e-12)


def test_every_joint_moves_along_or_about_the_common_axis():
    # The premise of one colliding tooth: a contact acts on the joints only through its axial force and its torque
    # about the axis, which add up alike over any number of identical, evenly spaced teeth.
    model = compile_model(SUBSETS[0].values[0])
    assert {int(t) for t in model.jnt_type} <= {int(mujoco.mjtJoint.mjJNT_SLIDE), int(mujoco.mjtJoint.mjJNT_HINGE)}
    toothed = {model.body(name).id for name in ("sleeve", "ring1", "ring2", "output_shaft")}
    for j in range(model.njnt):
        if model.jnt_bodyid[j] in toothed:
            np.testing.assert_array_equal(model.jnt_axis[j], [0.0, 0.0, 1.0])
    for name in ("sleeve", "ring1", "ring2"):  # the toothed bodies sit on the axis
        np.testing.assert_allclose(model.body(name).pos[:2], 0.0, atol=1e-15)
    assert model.npair == 2 * FULL.teeth.tooth_count  # one sleeve tooth against every tooth of both rings


_CHECKS = {
    "tip impact peak": lambda p: contact_checks.axial_impact(p)[0],
    "tip land penetration": lambda p: contact_checks.axial_load(p, 80.0, duration_s=0.01)[0],
    "flank impact peak": lambda p: contact_checks.flank_impact(p)[0],
    "chamfer slide force": lambda p: contact_checks.chamfer_slide(p, duration_s=0.01)[3],
}


@functools.cache
def _full_check(name: str) -> float:
    return _CHECKS[name](FULL)


@pytest.mark.parametrize("subset", SUBSETS)
@pytest.mark.parametrize("name", list(_CHECKS))
def test_summed_contact_force_does_not_depend_on_the_contact_count(name, subset):
    # Each contact is an independent spring (penalty limit) and every tooth pair touches alike; what is left is the
    # limit's coupling of parallel contacts, of the order d·N (2.4e-3 at the defaults; measured ≤ 3e-3).
    assert _CHECKS[name](subset) == pytest.approx(_full_check(name), rel=5e-3)


RATCHETING = dict(drive_motor={"torque_limit_n_m": 60.0}, shift={"conventional_speed_threshold_rad_per_s": 60.0})
"""A push at Δω ≈ 10 rad/s (a weak drive motor, a high threshold): the sleeve's tips ratchet over 2-3 ring teeth."""
CASES = {"push at low Δω": ({}, (0.03, 0.12, 0.21), 120.0), "ratcheting": (RATCHETING, (0.12,), 160.0)}
"""(changes, initial angles [rad] spread over the 0.26 rad pitch, output speed [rad/s])."""


@functools.cache
def _conventional(params: Params, case: str):
    changes, angles, speed = CASES[case]
    p = params.replace(**changes) if changes else params
    n = len(angles)
    kw = dict(trace_sim=None, nthread=1, output_speed_rad_per_s=[speed] * n, road_load_n_m=[30.0] * n)
    return run_shift(p, "conventional", list(angles), **kw).metrics


@pytest.mark.parametrize("subset", SUBSETS)
@pytest.mark.parametrize("case", list(CASES))
def test_conventional_shift_metrics_equal_the_full_models(case, subset):
    # Clashing conventional shifts: the impact peaks (sensitive to the contact instant) within 7 %, the rest tight.
    full, sub = _conventional(FULL, case), _conventional(subset, case)
    assert full.clash_events.max() > 0
    np.testing.assert_array_equal(sub.clash_events, full.clash_events)
    assert (full.clash_events.max() > 1) == (case == "ratcheting")
    for name, rel in (("peak_axial_force_n", 0.07), ("peak_circumferential_torque_n_m", 0.03),
                      ("final_teeth_torque_n_m", 1e-3), ("shift_time_s", 1e-9), ("engagement_time_s", 1e-3)):
        np.testing.assert_allclose(getattr(sub, name), getattr(full, name), rtol=rel, atol=1e-9, err_msg=name)


def test_a_model_without_drawn_only_geoms_steps_the_same_bit_for_bit():
    # Studies build their batches' model without the geoms that are only drawn (simulation.visual_geoms): the
    # colliding ones and every body's inertial stay, so a clashing conventional shift is the same bit for bit.
    p = SUBSETS[0].values[0]
    drawn, bare = (compile_model(p.replace(simulation={"visual_geoms": v})) for v in (True, False))
    colliding = (drawn.geom_contype != 0) | (drawn.geom_conaffinity != 0)
    colliding[[*drawn.pair_geom1, *drawn.pair_geom2]] = True  # the flank pieces collide in explicit pairs only
    assert bare.ngeom == int(colliding.sum()) < drawn.ngeom and bare.npair == drawn.npair
    np.testing.assert_array_equal(bare.body_mass, drawn.body_mass)
    kw = dict(trace_sim=None, nthread=1, output_speed_rad_per_s=[120.0] * 2, road_load_n_m=[30.0] * 2)
    a, b = (run_shift(p.replace(simulation={"visual_geoms": v}), "conventional", [0.03, 0.12], **kw)
            for v in (True, False))
    np.testing.assert_array_equal(a.run.end_time_s, b.run.end_time_s)
    for name in ("peak_axial_force_n", "peak_circumferential_torque_n_m", "clash_events", "shift_time_s",
                 "final_teeth_torque_n_m", "vehicle_acceleration_max_m_per_s2"):
        np.testing.assert_array_equal(getattr(a.metrics, name), getattr(b.metrics, name), err_msg=name)


def test_a_model_without_the_individual_contact_sensors_steps_the_same_bit_for_bit():
    # Studies build their batches without the sensors of the individual contacts (simulation.contact_point_sensors):
    # sensors change no state, and the metrics read the net contact sensors, so a clashing shift is the same.
    p = SUBSETS[0].values[0]
    full, bare = (compile_model(p.replace(simulation={"contact_point_sensors": v})) for v in (True, False))
    assert bare.nsensordata < full.nsensordata and "contacts_ring2" not in Index.of(bare).sensor
    kw = dict(trace_sim=None, nthread=1, output_speed_rad_per_s=[120.0] * 2, road_load_n_m=[30.0] * 2)
    a, b = (run_shift(p.replace(simulation={"contact_point_sensors": v}), "conventional", [0.03, 0.12], **kw)
            for v in (True, False))
    assert a.metrics.clash_events.max() > 0
    np.testing.assert_array_equal(a.run.end_time_s, b.run.end_time_s)
    for f in dataclasses.fields(a.metrics):
        np.testing.assert_array_equal(getattr(a.metrics, f.name), getattr(b.metrics, f.name), err_msg=f.name)
    with pytest.raises(ParameterError, match="contact_point_sensors"):
        contact_points(np.zeros((1, bare.nsensordata)), Index.of(bare), 2)
