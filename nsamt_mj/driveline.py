r"""The driveline's derived quantities, each computed in one place: reflected inertias, gear ratios of a shift,
the sleeve's body and the shift actuator's kinematics (Eq. 4).

Everything here is a pure function of :class:`~nsamt_mj.params.Params`; the model (``model.py``), the controllers,
the disturbance model and the metrics all read these instead of repeating the formulas.
"""

from __future__ import annotations

import enum

import numpy as np

from nsamt_mj.params import DrivelineParams, Params, ShiftActuatorParams, TeethParams

SLEEVE_RIM_M = 0.012
"""Radial extent of the sleeve's body beyond the teeth's outer radius (the ring carrying the fork groove) [m]; sets
the sleeve's polar inertia."""


class ShiftDirection(enum.Enum):
    """Which shift."""

    UP = "up"
    """1→2: sleeve from ring 1 to ring 2."""
    DOWN = "down"
    """2→1: sleeve from ring 2 to ring 1."""

    @property
    def old_ring(self) -> int:
        return 1 if self is ShiftDirection.UP else 2

    @property
    def target_ring(self) -> int:
        return 2 if self is ShiftDirection.UP else 1

    @property
    def sign(self) -> float:
        """s: +1 when the sleeve moves towards +z (ring 2)."""
        return 1.0 if self is ShiftDirection.UP else -1.0


def gear_ratios(driveline: DrivelineParams, direction: ShiftDirection) -> tuple[float, float]:
    """(i_old, i_new) = ω_m/ω_gr of the old and the target gear of the shift."""
    dl = driveline
    return (dl.gear1_ratio, dl.gear2_ratio) if direction is ShiftDirection.UP else (dl.gear2_ratio, dl.gear1_ratio)


def sleeve_outer_radius_m(teeth: TeethParams) -> float:
    """Outer radius of the sleeve's body [m]: the teeth's outer radius plus :data:`SLEEVE_RIM_M`."""
    return teeth.outer_radius_m + SLEEVE_RIM_M


def sleeve_polar_inertia_kg_m2(params: Params) -> float:
    r"""The sleeve as a thick ring about the shaft axis, :math:`m (r_i^2 + r_o^2)/2` [kg·m²]."""
    t = params.teeth
    return 0.5 * params.sleeve.mass_kg * (t.inner_radius_m**2 + sleeve_outer_radius_m(t) ** 2)


def input_inertia_kg_m2(params: Params) -> float:
    """J_in seen by the drive motor in neutral: rotor plus both idler gears reflected to the rotor [kg·m²]."""
    dl = params.driveline
    return (params.drive_motor.rotor_inertia_kg_m2 + dl.ring_inertia_kg_m2 / dl.gear1_ratio**2
            + dl.ring_inertia_kg_m2 / dl.gear2_ratio**2)


def output_inertia_kg_m2(params: Params) -> float:
    """Inertia turning with the sleeve: vehicle at the output shaft plus the sleeve itself [kg·m²]."""
    return params.driveline.output_inertia_kg_m2 + sleeve_polar_inertia_kg_m2(params)


def shift_shaft_inertia_kg_m2(shift_actuator: ShiftActuatorParams, sleeve_mass_kg: float, *,
                              rotor_inertia_scale: float = 1.0) -> float:
    r""":math:`J_{eq} = J_m i_s^2 + m_{slv} L^2`: rotor and sleeve reflected to the shift shaft (rigid fork) [kg·m²].

    ``rotor_inertia_scale`` scales J_m (a controller's model of it, DESIGN.md §1.1).
    """
    sa = shift_actuator
    return (sa.rotor_inertia_kg_m2 * rotor_inertia_scale * sa.reduction_ratio**2
            + sleeve_mass_kg * sa.finger_length_m**2)


def sleeve_travel_m(finger_length_m: float, shift_shaft_angle_rad: np.ndarray) -> np.ndarray:
    """x = L·θ_s (Eq. 4): the sleeve position the shift-shaft angle implies with the fork unloaded [m]."""
    return finger_length_m * shift_shaft_angle_rad


def tracking_error_m(finger_length_m: float, shift_shaft_angle_rad: np.ndarray, reference_m: np.ndarray
                     ) -> np.ndarray:
    """L·θ_s − x_ref [m]: the tracking error as the paper measures it, on the shift-shaft angle sensor."""
    return sleeve_travel_m(finger_length_m, shift_shaft_angle_rad) - reference_m
