"""What a synchronisation strategy is: the drive motor's part of a shift, behind one small interface.

The phase machine (:class:`~nsamt_mj.controllers.sequencer.ShiftSequencer`) runs the phases every strategy shares
(torque reduction, leaving the old gear, engagement check, torque recovery); a strategy plans the sleeve out of the
old gear and commands the drive motor while it synchronises and engages the target ring.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from nsamt_mj import geometry
from nsamt_mj.driveline import ShiftDirection, gear_ratios, input_inertia_kg_m2, output_inertia_kg_m2
from nsamt_mj.params import Params


class Strategy(enum.Enum):
    """How the drive motor synchronises the target ring."""

    ACTIVE = "active"
    """speed and angle, arriving exactly when the sleeve's tips reach the ring (the paper's method)."""
    CONVENTIONAL = "conventional"
    """speed only, below a threshold, then the sleeve is pushed in without angle control (Fig. 2)."""


@dataclass(frozen=True)
class ShiftGeometry:
    """The fixed numbers of one shift; positions in the directed coordinate ξ = s·x_slv [m] (s = +1 upshift)."""

    direction: ShiftDirection
    i_old: float
    i_new: float
    j_in_kg_m2: float
    """drive-motor side inertia in neutral (:func:`~nsamt_mj.driveline.input_inertia_kg_m2`)."""
    j_out_kg_m2: float
    """inertia turning with the sleeve (:func:`~nsamt_mj.driveline.output_inertia_kg_m2`)."""
    accel_gain: float
    """g = 1/(i_new·J_in) [1/(kg·m²)]: Δω' = −g·T + Δf (Eq. 20)."""
    pitch_rad: float
    clear_m: float
    """ξ at which the old ring is cleared (its tips plus the margin)."""
    tips_m: float
    """ξ_B: the sleeve's tips reach the target ring's tips."""
    flanks_m: float
    """ξ where the full-width flanks start to overlap (H_l)."""
    engaged_m: float
    """ξ from which the flanks carry torque (half the design overlap)."""
    end_m: float
    """full depth."""

    @classmethod
    def of(cls, params: Params, direction: ShiftDirection) -> ShiftGeometry:
        t = params.teeth
        layout = geometry.axial_layout(t)
        i_old, i_new = gear_ratios(params.driveline, direction)
        j_in = input_inertia_kg_m2(params)
        return cls(direction=direction, i_old=i_old, i_new=i_new, j_in_kg_m2=j_in,
                   j_out_kg_m2=output_inertia_kg_m2(params), accel_gain=1.0 / (i_new * j_in),
                   pitch_rad=geometry.pitch_rad(t), clear_m=-layout.tips_meet_m + params.shift.clear_margin_m,
                   tips_m=layout.tips_meet_m, flanks_m=layout.flanks_overlap_m,
                   engaged_m=layout.flanks_overlap_m + 0.5 * t.engagement_overlap_m, end_m=layout.engaged_m)


@dataclass(frozen=True)
class ShiftTick:
    """One tick's time and measured relative state, each (nsim,)."""

    t: np.ndarray
    xi: np.ndarray
    """measured directed sleeve position s·L·θ_s [m]."""
    d_omega: np.ndarray
    """Δω = ω_slv − ω_gr of the target ring [rad/s]."""
    d_theta: np.ndarray
    """Δθ = θ_slv − θ_gr of the target ring, continuous [rad]."""
    d_f: np.ndarray
    """Δf: the sleeve's deceleration by the road load [rad/s²]."""
    delivered_torque_n_m: np.ndarray


class ShiftStrategy(Protocol):
    """The drive motor's part of a shift, for a batch; every mask is (nsim,) bool."""

    def start_disengage(self, mask: np.ndarray, tick: ShiftTick) -> None:
        """Plan the sleeve of ``mask`` out of the old gear, from the shift command on (or fail those it refuses)."""

    def start_synchronize(self, mask: np.ndarray, tick: ShiftTick) -> None:
        """The old ring is cleared in ``mask``: start synchronising."""

    def drive_torque(self, tick: ShiftTick, demand: np.ndarray) -> np.ndarray:
        """The demand (nsim,) [N·m] with the SYNCHRONIZE and ENGAGE simulations' filled in; enters ENGAGE."""

    def ready_to_recover(self) -> np.ndarray:
        """Which engaged simulations may start the torque recovery."""

    def release(self, mask: np.ndarray) -> None:
        """The torque recovery starts in ``mask``: the strategy stops commanding the motor there."""
