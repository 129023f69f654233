r"""The sleeve's axial plan of an active shift (Sec. 3.1, Fig. 8): leave the old gear at once, cross neutral at the
speed that makes the tooth tips reach point B exactly at the alignment time t_B, continue to full depth.

Directed coordinate ξ = s·x_slv, s = +1 towards ring 2 (upshift), −1 towards ring 1 (downshift); ξ = −x_eng is the
old gear, ξ = 0 neutral, ξ_B = +h_ca the point where the sleeve's tooth tips reach the target ring's tooth tips
(the first point at which teeth could touch, so the relative state must be reached there), ξ_end = +x_eng full
depth.

The plan has three parts: the time-optimal jerk-limited move from the current state to neutral arriving with speed
v, a cruise at v from neutral to B, and the time-optimal stop at full depth. Admissible speeds keep the run-up
moving forward (never backing into the old gear or overshooting neutral) and let the sleeve stop by full depth.
From rest the arrival at B falls monotonically as v rises; from a moving start it does down to the speed of the
earliest arrival, which is searched for. Every t_B between the earliest and the latest arrival (the slowest
cruise) is met by exactly one v on that branch, found by Brent's method (scipy): a late drive motor slows the
sleeve down in neutral rather than letting it arrive early.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.optimize

from nsamt_mj.controllers.sleeve_limits import SleeveLimits
from nsamt_mj.controllers.trajectory import SegmentPlanner, SleeveTrajectory, reachable_velocity
from nsamt_mj.errors import InfeasibleRequestError, ParameterError

_MIN_CROSSING_SPEED_M_PER_S = 1e-4
"""Slowest cruise considered [m/s]: 0.1 mm/s crosses a 0.5 mm clearance in 5 s, longer than any shift."""
_SPEED_XTOL_REL = 1e-12
"""Relative tolerance of the crossing speeds found [-]."""


@dataclass(frozen=True)
class EngagementPlan:
    """A batch of engagement plans: the trajectories (in x_slv, not ξ) and their timing, each (nsim,)."""

    trajectory: SleeveTrajectory
    arrival_time_s: np.ndarray
    """t_B: when the tips reach B."""
    crossing_speed_m_per_s: np.ndarray
    """cruise speed from neutral to B [m/s] (the sleeve's axial speed when the tips meet)."""
    clear_time_s: np.ndarray
    """when the sleeve's tips leave the old ring's tips behind (ξ = ξ_clear) [s]."""
    stretched: np.ndarray
    """bool: slower than the fastest plan, to wait for the drive motor."""


class EngagementPlanner:
    """Plans :class:`EngagementPlan` for a fixed geometry.

    Args:
      limits: sleeve limits (trackable on the actuator).
      clear_m: ξ at which the old ring is cleared (> −h_ca) [m].
      point_b_m: ξ_B = h_ca [m].
      end_m: ξ_end, full depth [m].
    """

    def __init__(self, limits: SleeveLimits, *, clear_m: float, point_b_m: float, end_m: float) -> None:
        if not (clear_m < 0.0 < point_b_m < end_m):
            raise ParameterError(f"need clear_m < 0 < point_b_m < end_m; got {clear_m}, {point_b_m}, {end_m}")
        self.limits = limits
        self.clear_m, self.point_b_m, self.end_m = clear_m, point_b_m, end_m
        self._planner = SegmentPlanner(limits)
        self.max_crossing_speed_m_per_s = float(reachable_velocity(np.array([end_m - point_b_m]), limits)[0])

    def _one(self, start: np.ndarray, v: float) -> tuple[np.ndarray, np.ndarray, float, float]:
        """Segments (durations, jerks) of the plan from ξ-state ``start`` with crossing speed v, then
        t_B − t0 and t_clear − t0."""
        d1, j1, t1 = self._planner.segments(tuple(start), (0.0, v, 0.0))
        cruise = self.point_b_m / v
        d3, j3, _ = self._planner.segments((self.point_b_m, v, 0.0), (self.end_m, 0.0, 0.0))
        durations = np.concatenate([d1, [cruise], d3])
        jerks = np.concatenate([j1, [0.0], j3])
        clear = _time_of_crossing(start, d1, j1, self.clear_m)
        return durations, jerks, t1 + cruise, clear

    def _feasible(self, start: np.ndarray, v: float) -> bool:
        """Does the run-up to neutral at speed v move forward only (no overshoot past neutral and back)?"""
        d1, j1, _ = self._planner.segments(tuple(start), (0.0, v, 0.0))
        return _min_velocity(start, d1, j1) >= -1e-9

    def _speeds(self, start: np.ndarray) -> tuple[float, float, float, float]:
        """(v_lo, t_lo, v_best, t_best): the slowest admissible crossing speed and its arrival, and the speed of
        the earliest arrival and that arrival [s after the start].

        Admissible: the run-up to neutral moves forward only (no backing into the old gear, no overshoot past
        neutral). From a moving start the arrival is not monotone in v over the whole range (a fast crossing may
        need a longer run-up), so the earliest is searched on a grid and refined; between v_lo and v_best it
        falls monotonically, which the root finding of :meth:`plan` uses.
        """
        grid = np.geomspace(_MIN_CROSSING_SPEED_M_PER_S, self.max_crossing_speed_m_per_s, 48)
        ok = np.array([self._feasible(start, v) for v in grid])
        if not ok.any():
            raise InfeasibleRequestError(f"no crossing speed reaches neutral from the sleeve state {tuple(start)} "
                                         f"moving forward only")
        times = np.array([self._one(start, v)[2] if good else np.inf for v, good in zip(grid, ok, strict=True)])
        best = int(np.argmin(times))
        lo_v, hi_v = grid[max(best - 1, 0)], grid[min(best + 1, len(grid) - 1)]
        v_best, t_best = float(grid[best]), float(times[best])
        penalty = t_best + 1.0  # infeasible speeds: never the minimum

        def arrival(v: float) -> float:
            return self._one(start, v)[2] if self._feasible(start, v) else penalty

        # Refine the minimum between the grid neighbours (bounded Brent); keep the grid point if it is better.
        found = scipy.optimize.minimize_scalar(arrival, bounds=(lo_v, hi_v), method="bounded",
                                               options={"xatol": _SPEED_XTOL_REL * hi_v})
        if found.fun < t_best:
            v_best, t_best = float(found.x), float(found.fun)
        v_lo = float(grid[int(np.argmax(ok))])
        return v_lo, float(times[int(np.argmax(ok))]), v_best, t_best

    def earliest_arrival_s(self, start_xi: np.ndarray, t0: np.ndarray) -> np.ndarray:
        """Earliest t_B (nsim,) from ξ-states ``start_xi`` (nsim, 3) at times ``t0`` (nsim,)."""
        return np.array([t0[i] + self._speeds(start_xi[i])[3] for i in range(len(t0))])

    def plan(self, start_xi: np.ndarray, t0: np.ndarray, arrival_s: np.ndarray, direction: np.ndarray
             ) -> EngagementPlan:
        """Plans from ξ-states ``start_xi`` (nsim, 3) at ``t0`` reaching B at ``arrival_s`` (nsim,).

        ``start_xi`` must lie before neutral (ξ < 0). ``direction`` (nsim,) is s = ±1.

        Raises:
          InfeasibleRequestError: an arrival earlier than :meth:`earliest_arrival_s` (given in the message).
        """
        n = len(t0)
        if np.any(start_xi[:, 0] >= 0.0):
            i = int(np.argmax(start_xi[:, 0] >= 0.0))
            raise ParameterError(f"start_xi[{i}] = {start_xi[i, 0]!r} m is out of range; valid: (-inf, 0) (before "
                                 f"neutral)")
        rows = []
        speeds, clears, stretched = np.zeros(n), np.zeros(n), np.zeros(n, bool)
        late = []
        for i in range(n):
            v_lo, t_lo, v_hi, t_hi = self._speeds(start_xi[i])
            want = arrival_s[i] - t0[i]
            if want < t_hi - 1e-9:
                late.append(f"arrival_s[{i}] = {arrival_s[i]:.6g} s < earliest {t0[i] + t_hi:.6g} s")
                continue
            if want > t_lo + 1e-9:
                late.append(f"arrival_s[{i}] = {arrival_s[i]:.6g} s > latest {t0[i] + t_lo:.6g} s (crossing neutral "
                            f"at {1e3 * v_lo:.2g} mm/s; any later the sleeve would have to stop in neutral)")
                continue
            v = v_hi
            dur, jerk, t_b, clear = self._one(start_xi[i], v)
            if want > t_b + 1e-9:
                late_by = lambda v, i=i, want=want: self._one(start_xi[i], v)[2] - want  # noqa: E731
                # the arrival falls monotonically from v_lo to v_best: one root between them
                v = v_lo if late_by(v_lo) <= 0 else scipy.optimize.brentq(
                    late_by, v_lo, v_hi, xtol=_SPEED_XTOL_REL * v_lo, rtol=4 * np.finfo(float).eps)
                dur, jerk, t_b, clear = self._one(start_xi[i], v)
                dur[_CRUISE] += want - t_b  # the cruise closes what is left of the root's tolerance: exact arrival
                stretched[i] = True
            rows.append((dur, jerk))
            speeds[i], clears[i] = v, t0[i] + clear
        if late:
            raise InfeasibleRequestError("engagement arrivals are infeasible: " + "; ".join(late[:5])
                                         + (f" (and {len(late) - 5} more)" if len(late) > 5 else ""))
        durations = np.stack([r[0] for r in rows])
        jerks = np.stack([r[1] for r in rows]) * direction[:, None]
        start_x = start_xi * direction[:, None]
        traj = SleeveTrajectory(t0, start_x, durations, jerks)
        return EngagementPlan(traj, t0 + np.cumsum(durations, axis=1)[:, _CRUISE], speeds, clears, stretched)


_CRUISE = 11
"""Index of the cruise segment: after the 11 phases of ruckig's run-up profile."""


def _min_velocity(start: np.ndarray, durations: np.ndarray, jerks: np.ndarray) -> float:
    """Smallest velocity along a constant-jerk profile (ends and vertices of each quadratic)."""
    _, v, a = start
    lowest = v
    for dt_seg, j in zip(durations, jerks, strict=True):
        if dt_seg <= 0:
            continue
        if j != 0:
            tv = -a / j
            if 0 < tv < dt_seg:
                lowest = min(lowest, v + tv * (a + tv * j / 2))
        v, a = v + dt_seg * (a + dt_seg * j / 2), a + dt_seg * j
        lowest = min(lowest, v)
    return lowest


def _beyond(tau: float, dx: float, v: float, a: float, j: float) -> float:
    """Position past the target after τ [s] of constant jerk from (x − target, v, a) [m]."""
    return dx + tau * (v + tau * (a / 2 + tau * j / 6))


def _time_of_crossing(start: np.ndarray, durations: np.ndarray, jerks: np.ndarray, xi: float) -> float:
    """First time [s after the start] a constant-jerk profile crosses position ξ (moving forward); inf if never."""
    x, v, a = start
    if x >= xi:
        return 0.0
    t = 0.0
    for dt_seg, j in zip(durations, jerks, strict=True):
        if dt_seg <= 0:
            continue
        x1 = x + dt_seg * (v + dt_seg * (a / 2 + dt_seg * j / 6))
        if x1 >= xi:
            # the cubic is monotone here (forward motion): its one root in the segment
            tau = scipy.optimize.brentq(_beyond, 0.0, dt_seg, args=(x - xi, v, a, j), xtol=1e-15,
                                        rtol=4 * np.finfo(float).eps)
            return t + tau
        v, a = v + dt_seg * (a + dt_seg * j / 2), a + dt_seg * j
        x, t = x1, t + dt_seg
    return float("inf")
