"""The real-time tracking plant's model (the tracking model without tooth geoms, pairs and contact sensors) steps the
offline tracking run bit for bit."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from nsamt_mj import params as params_mod
from nsamt_mj.hil.job import HilJob, make_controller, make_plant
from nsamt_mj.hil.tracking_plant import tracking_plant_model
from nsamt_mj.model import ACTUATORS, JOINTS
from nsamt_mj.track import run_tracking, tracking_model


@pytest.fixture(scope="module")
def params():
    return params_mod.load(None)


def test_the_reduced_model_keeps_every_body_joint_and_actuator_and_drops_only_contact(params):
    full, reduced = tracking_model(params), tracking_plant_model(params)
    assert (reduced.ngeom, reduced.npair, reduced.nmesh) == (0, 0, 0)
    assert not np.any(reduced.sensor_type == mujoco.mjtSensor.mjSENS_CONTACT)
    assert (reduced.nbody, reduced.nq, reduced.nv, reduced.nu, reduced.na, reduced.neq, reduced.ntendon) == (
        full.nbody, full.nq, full.nv, full.nu, full.na, full.neq, full.ntendon)
    assert reduced.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT
    for name in JOINTS:
        assert reduced.joint(name).id == full.joint(name).id
    for name in ACTUATORS:
        assert reduced.actuator(name).id == full.actuator(name).id
    for field in ("body_mass", "body_inertia", "body_ipos", "body_pos", "body_quat", "dof_armature", "dof_damping",
                  "dof_frictionloss", "jnt_range", "jnt_solref", "tendon_stiffness", "tendon_damping", "eq_data",
                  "eq_solref", "eq_solimp", "actuator_gainprm", "actuator_biasprm", "actuator_dynprm",
                  "actuator_gear", "dof_invweight0", "body_invweight0", "tendon_invweight0"):
        assert np.array_equal(getattr(reduced, field), getattr(full, field)), field
    # The sensors the loop and the sensor models read are all there.
    kept = {reduced.sensor(i).name for i in range(reduced.nsensor)}
    assert kept == {full.sensor(i).name for i in range(full.nsensor)
                    if full.sensor_type[i] != mujoco.mjtSensor.mjSENS_CONTACT}


def test_the_offline_tracking_run_on_the_reduced_model_is_the_full_models_bit_for_bit(params):
    # The whole Fig. 14 run (move and hold), both through the real-time plant's closed loop and log, and against
    # run_tracking's own trace of the full model.
    job = HilJob("track")
    logs = {}
    for name, model in (("full", tracking_model(params)), ("reduced", None)):
        plant = make_plant(job, params, model=model)
        result = plant.loop.run(make_controller(job, params), plant.initial, plant.duration_s, [plant.log])
        assert not result.failed.any()
        logs[name] = plant.log.columns()
    assert make_plant(job, params).loop.model.ngeom == 0
    offline = run_tracking(params, "backstepping").trace
    assert logs["reduced"]["time_s"].shape == offline["time_s"].shape
    for name, values in logs["reduced"].items():
        assert np.array_equal(values, logs["full"][name]), name
        assert np.array_equal(values, offline[name]), name
