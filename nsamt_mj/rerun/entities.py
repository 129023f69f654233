"""Entity paths and the time series of a recording: the names the scene, the per-step columns and the blueprint
share.

Entity tree (SI units: metres, newtons, newton-metres, seconds, volts, amperes; shaft axis = world z):

- ``world``: ``ViewCoordinates.RIGHT_HAND_Z_UP``;
- ``world/{body}`` for ``output_shaft, sleeve, ring1, ring2, drive_motor, shift_shaft``: the body's world pose per
  step (``Transform3D`` of MuJoCo's ``xpos``/``xquat`` as the rollout records them: a rotation, and a translation
  for the bodies off the origin, the sleeve, drive motor and shift shaft); ``world/{body}/teeth`` the body's tooth
  meshes exactly as MuJoCo collides them, ``world/{body}/visual/{k}`` its visual geoms (static);
- ``world/contacts/ring{k}``: the found contact slots of ring k on the sleeve per step, ``Points3D`` at the contact
  points and ``Arrows3D`` of the force on the sleeve scaled by ``arrow_scale_m_per_n``;
- ``plots/actuator/*``, ``plots/sync/*``, ``plots/contact/*``, ``plots/vehicle/*``: the time series
  (:data:`SERIES`);
- ``log/phase``: a ``TextLog`` entry whenever the shift phase (signal ``phase``) changes;
- ``notes/units``: a markdown note with the units and conventions.

Timelines: ``sim_time`` (duration, the simulation time after the step [s]) and ``step`` (sequence, the physics step,
starting at 1).
"""

from __future__ import annotations

from dataclasses import dataclass

from nsamt_mj.model import JOINTS

BODIES = JOINTS
"""Bodies whose pose is logged per step; each carries the joint of the same name."""

ARROW_SCALE_M_PER_N = 4.0e-5
"""Default arrow length per newton of contact force [m/N]: 500 N is drawn 2 cm long (teeth are 4 mm wide)."""

RINGS = (1, 2)
"""The gear rings whose contacts on the sleeve are logged."""

RING_COLORS = {1: (64, 115, 217), 2: (51, 179, 89)}
"""RGB colours of the rings, as in the model's materials, so plots and 3D view match."""

_REFERENCE_COLOR = (150, 150, 150)
_ACTUAL_COLOR = (230, 120, 30)


@dataclass(frozen=True)
class Series:
    """One time-series entity ``plots/{path}``: per series (trace column or derived name, legend, RGB colour)."""

    path: str
    members: tuple[tuple[str, str, tuple[int, int, int]], ...]
    unit: str


SERIES: tuple[Series, ...] = (
    Series("actuator/sleeve_position_m", (("sleeve_position_m", "x_slv", _ACTUAL_COLOR),
                                          ("signal/sleeve_reference_m", "x_ref", _REFERENCE_COLOR)), "m"),
    Series("actuator/tracking_error_m", (("tracking_error_m", "L·θ_s − x_ref", _ACTUAL_COLOR),
                                         ("tracking_error_true_m", "x_slv − x_ref", _REFERENCE_COLOR)), "m"),
    Series("actuator/shift_voltage_v", (("shift_voltage_v", "u", _ACTUAL_COLOR),), "V"),
    Series("actuator/shift_current_a", (("shift_current_a", "i", _ACTUAL_COLOR),), "A"),
    Series("sync/delta_omega_rad_per_s", (("signal/delta_omega_rad_per_s", "Δω", _ACTUAL_COLOR),), "rad/s"),
    Series("sync/delta_theta_rad", (("signal/delta_theta_rad", "Δθ wrapped", _ACTUAL_COLOR),), "rad"),
    Series("sync/drive_torque_n_m", (("drive_torque_demand_n_m", "demand", _REFERENCE_COLOR),
                                     ("drive_torque_n_m", "actual", _ACTUAL_COLOR)), "N·m"),
    Series("contact/axial_force_n", (("axial_force_ring1_n", "ring 1", RING_COLORS[1]),
                                     ("axial_force_ring2_n", "ring 2", RING_COLORS[2])), "N"),
    Series("contact/circumferential_torque_n_m", (("circumferential_torque_ring1_n_m", "ring 1", RING_COLORS[1]),
                                                  ("circumferential_torque_ring2_n_m", "ring 2", RING_COLORS[2])),
           "N·m"),
    Series("vehicle/acceleration_m_per_s2", (("vehicle_acceleration_m_per_s2", "a", _REFERENCE_COLOR),
                                             ("vehicle_acceleration_filtered_m_per_s2", "a low-passed",
                                              _ACTUAL_COLOR)), "m/s²"),
    Series("vehicle/jerk_m_per_s3", (("vehicle_jerk_m_per_s3", "jerk", _ACTUAL_COLOR),), "m/s³"),
    Series("vehicle/half_shaft_torque_n_m", (("half_shaft_torque_n_m", "T_hs", _ACTUAL_COLOR),), "N·m"),
)
"""The time series: entity ``plots/{path}`` holds one scalar per present member per step. A member whose column is
absent (a controller without that signal) is left out; an entity with no member present is not logged."""

PHASE_ENTITY = "log/phase"
NOTES_ENTITY = "notes/units"


def body_entity(body: str) -> str:
    """Entity path of a body's pose."""
    return f"world/{body}"


def contact_entity(ring: int) -> str:
    """Entity path of ring ``ring``'s contact points and force arrows on the sleeve."""
    return f"world/contacts/ring{ring}"


def series_entity(series: Series) -> str:
    """Entity path of a time series."""
    return f"plots/{series.path}"


PER_STEP_ENTITIES: tuple[str, ...] = (*(body_entity(b) for b in BODIES), *(contact_entity(k) for k in RINGS),
                                      *(series_entity(s) for s in SERIES))
"""Entities with one row per recorded physics step (a series only where one of its columns is present)."""
