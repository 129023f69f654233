"""The real-time tracking run's plant model: the tracking model (:func:`~nsamt_mj.track.tracking_model`) without
what only tooth contact uses.

The tracking run never brings a tooth into contact (the ring is aligned, collision detection is off), yet every
physics step of the full model still places the tooth geoms (MuJoCo computes every geom's pose in its kinematics)
and fills the contact sensors' slots. Built from the same :class:`mujoco.MjSpec`
(:func:`~nsamt_mj.model.build_spec`) with the geoms, the explicit flank pairs, the meshes and the contact sensors
deleted, the model has the same bodies, inertias, joints, tendons, equalities and actuators, compiled from the same
numbers, so it steps the same states bit for bit (tests/test_hil_tracking_plant.py: the offline tracking run on
both) at about two thirds of the cost per step. Its sensordata has only the joint, actuator and tendon sensors
(the addresses differ: read them by name, :class:`~nsamt_mj.model.Index`).
"""

from __future__ import annotations

import mujoco

from nsamt_mj.model import build_spec
from nsamt_mj.params import Params


def tracking_plant_spec(params: Params) -> mujoco.MjSpec:
    """:func:`~nsamt_mj.model.build_spec` without geoms, contact pairs, meshes and contact sensors, with collision
    detection off (as :func:`~nsamt_mj.track.tracking_model`)."""
    spec = build_spec(params)
    # Every geom of the model is a tooth or a drawing: the inertias are explicit (density 0 everywhere), so
    # no body's mass or inertia comes from a geom.
    for element in [*spec.pairs, *spec.geoms, *spec.meshes,
                    *(s for s in spec.sensors if s.type == mujoco.mjtSensor.mjSENS_CONTACT)]:
        spec.delete(element)
    spec.assets = {}
    spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    return spec


def tracking_plant_model(params: Params) -> mujoco.MjModel:
    """The compiled :func:`tracking_plant_spec`."""
    return tracking_plant_spec(params).compile()
