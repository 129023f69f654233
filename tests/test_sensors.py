"""The sensor layout: the model's contact sensors report exactly the fields the decoders read."""

import mujoco
import pytest

from nsamt_mj.model import compile_model
from nsamt_mj.params import Params
from nsamt_mj.sensors import CONTACT_POINTS, NET_CONTACT, ContactRow

MODEL = compile_model(Params())


@pytest.mark.parametrize(("name", "row"), [("contact_ring1", NET_CONTACT), ("contacts_ring2", CONTACT_POINTS)])
def test_contact_sensors_are_built_from_the_layouts(name, row):
    i = MODEL.sensor(name).id
    assert int(MODEL.sensor_intprm[i, 0]) == row.dataspec
    assert int(MODEL.sensor_dim[i]) == row.width * int(MODEL.sensor_intprm[i, 2])


def test_mujoco_field_order_and_widths():
    assert NET_CONTACT.width == 10 and CONTACT_POINTS.width == 13
    assert NET_CONTACT.dataspec == sum(1 << int(f) for f in (
        mujoco.mjtConDataField.mjCONDATA_FOUND, mujoco.mjtConDataField.mjCONDATA_FORCE,
        mujoco.mjtConDataField.mjCONDATA_TORQUE, mujoco.mjtConDataField.mjCONDATA_POS))


def test_bad_layouts_and_fields_are_named():
    with pytest.raises(ValueError, match="MuJoCo's order"):
        ContactRow(("pos", "force"))
    import numpy as np
    with pytest.raises(KeyError, match="reported: found, force, torque, pos"):
        NET_CONTACT.field(np.zeros(10), "normal")
