"""The model's MuJoCo sensors as the closed loop reads them: named field layouts of the sensor rows, and the decoder
from ``sensordata`` to the controllers' :class:`~nsamt_mj.interfaces.Measurements`.

Sensors are addressed by name (:attr:`nsamt_mj.model.Index.sensor`); the rows of a contact sensor by the fields it
was built with (:class:`ContactRow`), so nothing decodes sensordata by position. The model builds its contact
sensors from the same :class:`ContactRow` constants, so the layout has one source.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from nsamt_mj.interfaces import Measurements

_CONTACT_FIELD_DIM = {"found": 1, "force": 3, "torque": 3, "dist": 1, "pos": 3, "normal": 3, "tangent": 3,
                      "linvel": 3, "angvel": 3}
"""Width of each field of MuJoCo's contact sensor (mjtConDataField), in the order it writes them."""


@dataclass(frozen=True)
class ContactRow:
    """The fields one contact slot of a contact sensor reports, in MuJoCo's order (mjtConDataField).

    ``dataspec`` is the bit set for the sensor's ``intprm[0]``; a sensor of ``slots`` slots writes ``slots``
    consecutive rows of ``width`` numbers.
    """

    fields: tuple[str, ...]

    def __post_init__(self) -> None:
        order = [f for f in _CONTACT_FIELD_DIM if f in self.fields]
        if list(self.fields) != order:
            raise ValueError(f"contact fields {self.fields} must be distinct and in MuJoCo's order; valid: "
                             f"{', '.join(_CONTACT_FIELD_DIM)}")

    @property
    def dataspec(self) -> int:
        return sum(1 << int(getattr(mujoco.mjtConDataField, f"mjCONDATA_{f.upper()}")) for f in self.fields)

    @property
    def width(self) -> int:
        return sum(_CONTACT_FIELD_DIM[f] for f in self.fields)

    def field(self, rows: np.ndarray, name: str) -> np.ndarray:
        """Field ``name`` of contact rows (..., width) → (..., dim)."""
        start = 0
        for f in self.fields:
            if f == name:
                return rows[..., start:start + _CONTACT_FIELD_DIM[f]]
            start += _CONTACT_FIELD_DIM[f]
        raise KeyError(f"contact field {name!r} is not reported; reported: {', '.join(self.fields)}")

    def slots(self, block: np.ndarray) -> np.ndarray:
        """A sensor's data (..., slots·width) as rows (..., slots, width)."""
        return block.reshape(*block.shape[:-1], -1, self.width)


NET_CONTACT = ContactRow(("found", "force", "torque", "pos"))
"""Net contact wrench of a ring on the sleeve (one slot, reduced to the net force and its point)."""
CONTACT_POINTS = ContactRow(("found", "force", "pos", "normal", "tangent"))
"""Individual contacts (largest force first), force in the contact frame (normal, tangent, bitangent)."""

JOINT_POSITION = "{joint}_pos"
JOINT_VELOCITY = "{joint}_vel"
SHIFT_MOTOR_FORCE = "shift_motor_force"
"""Actuator force of the shift motor: K·i [N·m] at the motor (before the reduction). MuJoCo has no sensor of an
actuator's activation (the current); dcmotor integrates the current before it computes the force (``actearly``), so
force/K is the current at the end of the coming physics step under the held voltage, one step (20 µs) ahead."""
DRIVE_MOTOR_TORQUE = "drive_motor_torque"
"""Delivered drive-motor torque [N·m]."""


def measurements(time_s: float, sensordata: np.ndarray, sensor: dict[str, slice], *,
                 motor_constant: float) -> Measurements:
    """What the controllers read, from the sensor rows (nsim, nsensordata) of a batch.

    Args:
      time_s: the tick's time [s].
      sensordata: (nsim, nsensordata), computed at the state of the tick.
      sensor: sensor name → slice (``Index.sensor``).
      motor_constant: K [N·m/A] of the shift motor: its current is the actuator force / K.
    """
    def read(name: str) -> np.ndarray:
        return sensordata[:, sensor[name]][:, 0].copy()

    return Measurements(
        time_s=np.full(sensordata.shape[0], time_s),
        shift_shaft_angle_rad=read(JOINT_POSITION.format(joint="shift_shaft")),
        shift_shaft_speed_rad_per_s=read(JOINT_VELOCITY.format(joint="shift_shaft")),
        motor_angle_rad=read(JOINT_POSITION.format(joint="drive_motor")),
        motor_speed_rad_per_s=read(JOINT_VELOCITY.format(joint="drive_motor")),
        output_angle_rad=read(JOINT_POSITION.format(joint="output_shaft")),
        output_speed_rad_per_s=read(JOINT_VELOCITY.format(joint="output_shaft")),
        shift_motor_current_a=read(SHIFT_MOTOR_FORCE) / motor_constant,
        drive_torque_n_m=read(DRIVE_MOTOR_TORQUE),
    )
