"""What happened when in a batch of shifts: the observer of the phase machine that records event times and events.

The shift's control never reads these records (it keeps its own state), so they can be dropped or replaced without
changing a shift.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from nsamt_mj import geometry
from nsamt_mj.controllers.phases import ShiftPhase
from nsamt_mj.params import TeethParams


@dataclass
class ShiftEvent:
    """Something a user must know about one simulation's shift (a stretched plan, a refusal, a late alignment)."""

    sim: int
    time_s: float
    message: str


def _nan(nsim: int) -> np.ndarray:
    return np.full(nsim, np.nan)


@dataclass
class ShiftTimes:
    """Event times of each simulation [s], NaN where it did not happen; each (nsim,)."""

    phase_start_s: np.ndarray  # (nsim, len(ShiftPhase))
    neutral_s: np.ndarray
    """when the measured sleeve position crossed neutral."""
    tips_meet_s: np.ndarray
    engaged_s: np.ndarray
    """when the measured sleeve position reached the point where the flanks carry torque."""
    planned_arrival_s: np.ndarray
    """the sleeve plan's arrival of the tips at the target ring (active strategy; NaN if refused)."""
    tips_delta_omega_rad_per_s: np.ndarray
    """Δω when the tips meet [rad/s]."""
    tips_delta_theta_rad: np.ndarray
    """Δθ wrapped into one pitch when the tips meet [rad] (0 = aligned)."""
    flanks_s: np.ndarray
    """when the sleeve reached H_l, where the full-width flanks start to overlap [s]."""
    tips_delta_f_rad_per_s2: np.ndarray
    """Δf (the sleeve's deceleration by the road load) when the tips meet [rad/s²]."""
    torque_recovered_s: np.ndarray
    """when the delivered drive torque reached the new gear's torque (within 5 %) [s]: the end of the shift."""
    events: list[ShiftEvent] = field(default_factory=list)

    def __post_init__(self) -> None:
        self._complete: set[str] = set()
        """the events :meth:`mark` has recorded for every simulation."""

    @classmethod
    def empty(cls, nsim: int) -> ShiftTimes:
        return cls(np.full((nsim, len(ShiftPhase)), np.nan), *(_nan(nsim) for _ in range(9)))

    # Observer of the phase machine ---------------------------------------------------------------------------
    def on_phase(self, mask: np.ndarray, phase: ShiftPhase, t: np.ndarray) -> None:
        """The simulations of ``mask`` entered ``phase`` at ``t`` (nsim,)."""
        self.phase_start_s[mask, phase] = t[mask]

    def on_event(self, sim: int, time_s: float, message: str) -> None:
        self.events.append(ShiftEvent(sim, time_s, message))

    def mark(self, name: str, mask: np.ndarray, t: np.ndarray) -> None:
        """Record the first time of event ``name`` (a field of this class) for the simulations of ``mask``."""
        if not np.count_nonzero(mask):
            return
        times = getattr(self, name)
        first = mask & np.isnan(times)
        if np.count_nonzero(first):
            times[first] = t[first]
            if not np.count_nonzero(np.isnan(times)):
                self._complete.add(name)

    def pending(self, name: str) -> bool:
        """Whether some simulation has not had event ``name`` recorded by :meth:`mark` (a mark can change nothing
        once every simulation has had it)."""
        return name not in self._complete

    def on_tips(self, d_omega: np.ndarray, d_theta: np.ndarray, d_f: np.ndarray, teeth: TeethParams) -> None:
        """The relative state of the simulations whose tips met at this tick (recorded once)."""
        newly = ~np.isnan(self.tips_meet_s) & np.isnan(self.tips_delta_omega_rad_per_s)
        if not np.count_nonzero(newly):
            return
        self.tips_delta_omega_rad_per_s[newly] = d_omega[newly]
        self.tips_delta_theta_rad[newly] = geometry.wrap_relative_angle(d_theta[newly], teeth)
        self.tips_delta_f_rad_per_s2[newly] = d_f[newly]
