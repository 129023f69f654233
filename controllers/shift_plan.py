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

From rest (every plan the sequencer makes when the shift starts) the profiles have a closed form, evaluated for all
simulations at once (:func:`_rest_profiles`): a jerk-limited pulse up to a peak speed, a cruise at it, a pulse down
to v. Moving starts (re-plans of a sleeve on its way) go through ruckig one by one, each crossing speed's
profile made once per start (:class:`_RunUps`), and a request later than the slowest crossing is refused
without searching for the earliest (which is never later). Both give the same plans to
:data:`BATCH_TOLERANCE_S` (tests/test_shift_plan_batch.py).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import scipy.optimize

from nsamt_mj.controllers.sleeve_limits import SleeveLimits
from nsamt_mj.controllers.trajectory import SegmentPlanner, SleeveTrajectory, reachable_velocity, ruckig_solve
from nsamt_mj.errors import InfeasibleRequestError, ParameterError

_MIN_CROSSING_SPEED_M_PER_S = 1e-4
"""Slowest cruise considered [m/s]: 0.1 mm/s crosses a 0.5 mm clearance in 5 s, longer than any shift."""
_SPEED_XTOL_REL = 1e-12
"""Relative tolerance of the crossing speeds found [-]."""
BATCH_TOLERANCE_S = 1e-9
"""The closed-form plans from rest equal ruckig's within this [s] in every time, and within it times the speed [m]
in every position (ruckig solves its profiles to ~1e-12 s)."""
_MOVING_GRID = 64
"""Crossing speeds tried (geometrically spaced) to bracket a stretched plan's speed from a moving start."""
_MOVING_TOLERANCE_S = 1e-7
"""A stretched plan from a moving start must reach B within this of the requested time before its cruise closes the
rest [s] (a longer cruise at the same speed would pass B early)."""
_BISECTIONS = 100
"""Bisection steps of the closed-form planner: enough to reach float resolution from any bracket."""
_PEAK_RTOL = 1e-13
"""Relative tolerance of the closed-form profiles' peak speed (1e-14 s in their durations)."""
_GOLDEN_STEPS = 80
"""Golden-section steps refining the earliest arrival between grid speeds (0.618^80 ≈ 2e-17 of the bracket)."""
_MEMO_STARTS = 512
"""Starts whose searches a planner keeps (:meth:`EngagementPlanner._moving`); more are forgotten at once."""


@dataclass(frozen=True)
class EngagementPlan:
    """A batch of engagement plans: the trajectories (in x_slv, not ξ) and their timing, each (nsim,)."""

    arrival_time_s: np.ndarray
    """t_B: when the tips reach B."""
    crossing_speed_m_per_s: np.ndarray
    """cruise speed from neutral to B [m/s] (the sleeve's axial speed when the tips meet)."""
    clear_time_s: np.ndarray
    """when the sleeve's tips leave the old ring's tips behind (ξ = ξ_clear) [s]."""
    stretched: np.ndarray
    """bool: slower than the fastest plan, to wait for the drive motor."""
    segments: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray] = field(repr=False)
    """the trajectories' start times (nsim,), start states (nsim, 3), durations and jerks (nsim, nseg)."""

    def row(self, k: int) -> EngagementPlan:
        """The plan of row ``k`` alone, a batch of one."""
        one = slice(k, k + 1)
        return EngagementPlan(self.arrival_time_s[one], self.crossing_speed_m_per_s[one], self.clear_time_s[one],
                              self.stretched[one], tuple(a[one] for a in self.segments))

    @cached_property
    def trajectory(self) -> SleeveTrajectory:
        """The plans' trajectories, made when first asked for: a re-plan's first rounds only need the timing."""
        return SleeveTrajectory(*self.segments)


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
        self._solver = _RunUpSolver(limits)
        self.max_crossing_speed_m_per_s = float(reachable_velocity(np.array([end_m - point_b_m]), limits)[0])
        self._speed_grid = np.geomspace(_MIN_CROSSING_SPEED_M_PER_S, self.max_crossing_speed_m_per_s, 48)
        """the crossing speeds the searches for the slowest and the earliest start from."""
        self._speed_grid.setflags(write=False)
        # The searches of the starts planned from lately, by the start's bytes: a re-plan asks two or three times
        # from one start, and re-plans from rest share theirs. They are functions of the start alone, so a search
        # kept is the search made again, bit for bit.
        self._run_ups: dict[bytes, _RunUps] = {}
        self._rest: dict[bytes, np.ndarray] = {}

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

    def _moving(self, start: np.ndarray) -> _RunUps:
        """The run-ups to neutral from the moving ξ-state ``start`` (3,), each speed's ruckig profile made once,
        kept with the searches made on them for the next request from the same start."""
        key = np.asarray(start, float).tobytes()
        run_ups = self._run_ups.get(key)
        if run_ups is None:
            if len(self._run_ups) >= _MEMO_STARTS:
                self._run_ups.clear()
            run_ups = self._run_ups[key] = _RunUps(self._solver, start, self.point_b_m)
        return run_ups

    def _slowest(self, run_ups: _RunUps) -> tuple[np.ndarray, int]:
        """The crossing-speed grid and the index of its slowest admissible speed (the run-up moves forward only),
        tried from the slowest up: a request later than that speed's arrival is refused without the others.

        Raises:
          InfeasibleRequestError: no grid speed is admissible.
        """
        if run_ups.slowest is not None:
            return run_ups.slowest
        grid = self._speed_grid
        for k, v in enumerate(grid):
            if run_ups.feasible(v):
                run_ups.slowest = grid, k
                return grid, k
        raise InfeasibleRequestError(f"no crossing speed reaches neutral from the sleeve state "
                                     f"{tuple(run_ups.start)} moving forward only")

    def _grid(self, run_ups: _RunUps, grid: np.ndarray, first: int) -> np.ndarray:
        """The arrivals t_B − t0 at every grid speed (inf where not admissible; none below ``first``)."""
        return np.array([run_ups.arrival_or(v, np.inf) if k >= first else np.inf
                         for k, v in enumerate(grid)])

    def _earliest(self, run_ups: _RunUps) -> tuple[float, float]:
        """(v_best, t_best): the speed of the earliest arrival and that arrival [s after the start].

        From a moving start the arrival is not monotone in v over the whole range (a fast crossing may need a
        longer run-up), so the earliest is searched on the grid and refined between its neighbours; between v_lo
        and v_best it falls monotonically, which the root finding of :meth:`plan` uses.
        """
        if run_ups.earliest is None:
            run_ups.earliest = self._search_earliest(run_ups)
        return run_ups.earliest

    def _search_earliest(self, run_ups: _RunUps) -> tuple[float, float]:
        """:meth:`_earliest`, searched."""
        grid, first = self._slowest(run_ups)
        times = self._grid(run_ups, grid, first)
        best = int(np.argmin(times))
        lo_v, hi_v = grid[max(best - 1, 0)], grid[min(best + 1, len(grid) - 1)]
        v_best, t_best = float(grid[best]), float(times[best])
        penalty = t_best + 1.0  # infeasible speeds: never the minimum

        def arrival(v: float) -> float:
            return run_ups.arrival_or(v, penalty)

        # Refine the minimum between the grid neighbours (bounded Brent); keep the grid point if it is better.
        x, fx = _bounded_minimum(arrival, float(lo_v), float(hi_v), _SPEED_XTOL_REL * float(hi_v))
        if fx < t_best:
            v_best, t_best = x, fx
        return v_best, t_best

    def _speeds(self, start: np.ndarray) -> tuple[float, float, float, float]:
        """(v_lo, t_lo, v_best, t_best) from the moving ξ-state ``start``: the slowest admissible crossing speed
        and its arrival, and the speed of the earliest arrival and that arrival [s after the start]."""
        run_ups = self._moving(start)
        grid, first = self._slowest(run_ups)
        v_lo = float(grid[first])
        return v_lo, run_ups.arrival(v_lo), *self._earliest(run_ups)

    def _speeds_all(self, start_xi: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`_speeds` of every row (nsim, 3): the rows at rest in closed form at once, the others one by one."""
        n = len(start_xi)
        rest = _at_rest(start_xi)
        out = np.zeros((4, n))
        if rest.any():
            out[:, rest] = self._speeds_rest(-start_xi[rest, 0])
        for i in np.flatnonzero(~rest):
            out[:, i] = self._speeds(start_xi[i])
        return out[0], out[1], out[2], out[3]

    def _speeds_rest(self, dist: np.ndarray) -> np.ndarray:
        """:meth:`_speeds` from rest ``dist`` (n,) before neutral, all rows at once: (4, n), kept for the next
        request from there."""
        key = np.asarray(dist, float).tobytes()
        out = self._rest.get(key)
        if out is None:
            if len(self._rest) >= _MEMO_STARTS:
                self._rest.clear()
            out = self._rest[key] = self._search_rest(dist)
        return out.copy()

    def _search_rest(self, dist: np.ndarray) -> np.ndarray:
        """:meth:`_speeds_rest`, searched."""
        grid = self._speed_grid
        d = dist[:, None]
        ok = _rest_feasible(d, grid[None, :], self.limits)
        none = ~ok.any(axis=1)
        if none.any():
            i = int(np.argmax(none))
            raise InfeasibleRequestError(f"no crossing speed reaches neutral from the sleeve state "
                                         f"{(-float(dist[i]), 0.0, 0.0)} moving forward only")
        times = np.where(ok, self._rest_arrival(d, grid[None, :]), np.inf)
        best = np.argmin(times, axis=1)
        rows = np.arange(len(dist))
        lo_v, hi_v = grid[np.maximum(best - 1, 0)], grid[np.minimum(best + 1, len(grid) - 1)]
        v_best, t_best = grid[best], times[rows, best]
        # Refine interior minima between the grid neighbours (infeasible speeds: never the minimum); a minimum at
        # the fastest grid speed (from rest the arrival falls all the way) cannot be beaten between it and its
        # neighbour, as in the scalar search.
        inner = best < len(grid) - 1
        if inner.any():
            d_in, penalty = dist[inner], t_best[inner] + 1.0

            def arrival(v: np.ndarray) -> np.ndarray:
                return np.where(_rest_feasible(d_in, v, self.limits), self._rest_arrival(d_in, v), penalty)

            found_v = _golden_minimum(arrival, lo_v[inner], hi_v[inner])
            found_t = arrival(found_v)
            better = found_t < t_best[inner]
            v_best[inner] = np.where(better, found_v, v_best[inner])
            t_best[inner] = np.where(better, found_t, t_best[inner])
        first = np.argmax(ok, axis=1)
        return np.stack([grid[first], times[rows, first], v_best, t_best])

    def _rest_arrival(self, dist: np.ndarray, v: np.ndarray) -> np.ndarray:
        """t_B − t0 from rest ``dist`` before neutral at crossing speed v (broadcasting), closed form; one row in
        Python floats (:func:`_rest_duration_1`, the same bits)."""
        if np.size(dist) == 1 and np.size(v) == 1:
            x = float(np.ravel(v)[0])
            t_b = _rest_duration_1(float(np.ravel(dist)[0]), x, self.limits) + self.point_b_m / x
            return np.full(np.broadcast_shapes(np.shape(dist), np.shape(v)), t_b)
        return _rest_to_speed(dist, v, self.limits)[2] + self.point_b_m / v

    def _rest_plans(self, dist: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`_one` for rows (n,) at rest ``dist`` before neutral, at once: durations and jerks (n, 23) in
        ruckig's layout (2 brake, 7 main, 2 accel phases; the cruise; the stop likewise), t_B − t0, t_clear − t0."""
        n = len(dist)
        lim = self.limits
        d1, j1, t1 = _rest_to_speed(dist, v, lim)
        # The stop from (B, v) to rest at full depth is the time reverse of rest → v over the same distance.
        d3, j3, _ = _rest_to_speed(np.full(n, self.end_m - self.point_b_m), v, lim)
        cruise = self.point_b_m / v
        z = np.zeros((n, 2))
        durations = np.concatenate([z, d1, z, cruise[:, None], z, d3[:, ::-1], z], axis=1)
        jerks = np.concatenate([z, j1, z, np.zeros((n, 1)), z, j3[:, ::-1], z], axis=1)
        start = np.stack([-dist, np.zeros(n), np.zeros(n)], axis=1)
        clear = _crossing_times(start, durations[:, :_CRUISE], jerks[:, :_CRUISE], self.clear_m)
        return durations, jerks, t1 + cruise, clear

    def _moving_speed(self, run_ups: _RunUps, v_lo: float, v_hi: float, want: float, row: int) -> float:
        """The crossing speed in [v_lo, v_hi] at which a plan from the moving start of ``run_ups`` reaches B
        ``want`` after its start [s].

        From a moving start the arrival is not monotone in the crossing speed, and some speeds in between are not
        admissible (the run-up would back up): the root is bracketed on a grid of admissible speeds first (the
        fastest bracket: the least stretch), then found by Brent's method, and checked.

        Raises:
          InfeasibleRequestError: no admissible speed gives that arrival.
        """
        def late_by(v: float) -> float:
            return run_ups.arrival_or(v, math.nan) - want  # NaN where no admissible run-up

        if late_by(v_lo) <= 0:
            return v_lo
        grid, arrivals = run_ups.on_grid(v_lo, v_hi)
        late = arrivals - want
        brackets = np.flatnonzero((late[:-1] >= 0) & (late[1:] <= 0))
        for k in brackets[::-1]:
            v = scipy.optimize.brentq(late_by, grid[k], grid[k + 1], xtol=_SPEED_XTOL_REL * grid[k],
                                      rtol=4 * np.finfo(float).eps) if late[k + 1] < 0 else grid[k + 1]
            if abs(late_by(v)) <= _MOVING_TOLERANCE_S:
                return float(v)
        raise InfeasibleRequestError(f"arrival_s[{row}]: no crossing speed from the sleeve state "
                                     f"{tuple(run_ups.start)} reaches B {want:.6g} s after it moving forward only")

    def earliest_arrival_s(self, start_xi: np.ndarray, t0: np.ndarray) -> np.ndarray:
        """Earliest t_B (nsim,) from ξ-states ``start_xi`` (nsim, 3) at times ``t0`` (nsim,)."""
        return np.asarray(t0, float) + self._speeds_all(np.asarray(start_xi, float))[3]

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
        speeds, clears, stretched = np.zeros(n), np.zeros(n), np.zeros(n, bool)
        late = []
        want = arrival_s - t0
        rest = _at_rest(start_xi)
        v_los, t_los, v_his, t_his = np.full((4, n), np.nan)  # the earliest (v_his, t_his) only where needed
        if rest.any():
            v_los[rest], t_los[rest], v_his[rest], t_his[rest] = self._speeds_rest(-start_xi[rest, 0])
        moving = {}
        for i in np.flatnonzero(~rest):
            run_ups = self._moving(start_xi[i])
            grid, first = self._slowest(run_ups)
            v_los[i] = grid[first]
            t_los[i] = run_ups.arrival(v_los[i])
            moving[i] = run_ups
            # An arrival later than the slowest cannot be met whatever the earliest (t_best ≤ t_lo): no search.
            if not want[i] > t_los[i] + 1e-9:
                v_his[i], t_his[i] = self._earliest(run_ups)
        for i in range(n):
            v_lo, t_lo, t_hi = v_los[i], t_los[i], t_his[i]
            if want[i] < t_hi - 1e-9:
                late.append(f"arrival_s[{i}] = {arrival_s[i]:.6g} s < earliest {t0[i] + t_hi:.6g} s")
            elif want[i] > t_lo + 1e-9:
                late.append(f"arrival_s[{i}] = {arrival_s[i]:.6g} s > latest {t0[i] + t_lo:.6g} s (crossing neutral "
                            f"at {1e3 * v_lo:.2g} mm/s; any later the sleeve would have to stop in neutral)")
        if late:
            raise InfeasibleRequestError("engagement arrivals are infeasible: " + "; ".join(late[:5])
                                         + (f" (and {len(late) - 5} more)" if len(late) > 5 else ""))
        durations, jerks = np.zeros((n, 2 * _CRUISE + 1)), np.zeros((n, 2 * _CRUISE + 1))
        for i in np.flatnonzero(~rest):
            v = v_his[i]
            # The earliest's arrival from its run-up (made once), so that only the plan that is kept is made.
            stretch = want[i] > moving[i].arrival(v) + 1e-9
            if stretch:
                v = self._moving_speed(moving[i], v_los[i], v, want[i], i)
            dur, jerk, t_b, clear = self._one(start_xi[i], v)
            if stretch:
                dur[_CRUISE] += want[i] - t_b  # the cruise closes what is left of the root's tolerance: exact arrival
                stretched[i] = True
            durations[i], jerks[i] = dur, jerk
            speeds[i], clears[i] = v, t0[i] + clear
        if rest.any():
            ids = np.flatnonzero(rest)
            dist, w, v = -start_xi[ids, 0], want[ids], v_his[ids].copy()
            # (the arrivals at v_lo and v_best are the searched t_lo and t_best: the same operations on each row in
            # any batch, so the same bits; tests/test_shift_plan_batch.py)
            slow = w > t_his[ids] + 1e-9
            if slow.any():
                # the arrival falls monotonically from v_lo to v_best: bisect all the stretched rows at once
                lo, hi = v_los[ids][slow], v[slow]
                d_s, w_s = dist[slow], w[slow]
                late_lo, late_hi = t_los[ids][slow] - w_s, t_his[ids][slow] - w_s
                at_lo = late_lo <= 0
                if len(d_s) == 1:  # a re-plan: the same root in Python floats, numpy's per-call cost is most of it
                    d1, w1, b = float(d_s[0]), float(w_s[0]), self.point_b_m
                    root = np.array([_falling_root_1(lambda x: _rest_duration_1(d1, x, self.limits) + b / x - w1,
                                                     float(lo[0]), float(hi[0]), _SPEED_XTOL_REL * float(lo[0]),
                                                     float(late_lo[0]), float(late_hi[0]))])
                else:
                    root = _falling_root(lambda x: self._rest_arrival(d_s, x) - w_s, lo, hi, _SPEED_XTOL_REL * lo,
                                         late_lo, late_hi)
                v[slow] = np.where(at_lo, lo, root)
            dur, jerk, t_b, clear = self._rest_plans(dist, v)
            dur[slow, _CRUISE] += w[slow] - t_b[slow]  # the cruise closes the root's tolerance: exact arrival
            durations[ids], jerks[ids] = dur, jerk
            speeds[ids], clears[ids], stretched[ids] = v, t0[ids] + clear, slow
        jerks = jerks * direction[:, None]
        start_x = start_xi * direction[:, None]
        return EngagementPlan(t0 + np.cumsum(durations, axis=1)[:, _CRUISE], speeds, clears, stretched,
                              (np.array(t0, float), start_x, durations, jerks))


_CRUISE = 11
"""Index of the cruise segment: after the 11 phases of ruckig's run-up profile."""


class _RunUpSolver(SegmentPlanner):
    """The run-up from a start to neutral at a crossing speed v (:meth:`run_up`: its duration and whether it moves
    forward only), from ruckig's profile for the request :meth:`~nsamt_mj.controllers.trajectory.SegmentPlanner.
    segment_lists` makes (the same request, so the same profile), with the limits, the target's position and
    acceleration and the start set only when they change: a search asks for hundreds of speeds from one start, and
    setting ruckig's inputs costs more than solving."""

    def __init__(self, limits: SleeveLimits) -> None:
        super().__init__(limits)
        inp = self._inp
        inp.target_position, inp.target_acceleration = [0.0], [0.0]
        inp.minimum_duration = None
        self._start: tuple[float, float, float] | None = None

    def run_up(self, start: tuple[float, float, float], v: float) -> tuple[float, bool]:
        """The duration [s] of the profile from ``start`` to (0, v, 0) and whether it moves forward only
        (:func:`_forward_only` of its 2 brake + 7 main + 2 accel phases: where the brake and accel phases are empty,
        which that test skips, of the 7 main ones alone, without reading the others)."""
        inp = self._inp
        if start is not self._start:  # the very tuple: (0.0, …) == (-0.0, …), which ruckig might tell apart
            inp.current_position, inp.current_velocity, inp.current_acceleration = [start[0]], [start[1]], [start[2]]
            self._start = start
        inp.target_velocity = [v]
        prof = ruckig_solve(self._otg, inp, self._traj, start, (0.0, v, 0.0))
        brake, accel = prof.brake.t, prof.accel.t
        if brake[0] <= 0 and brake[1] <= 0 and accel[0] <= 0 and accel[1] <= 0:
            return self._traj.duration, _forward_only(start, prof.t, prof.j)
        return self._traj.duration, _forward_only(start, brake + prof.t + accel, prof.brake.j + prof.j + prof.accel.j)


class _RunUps:
    """The run-ups from one moving ξ-state to neutral at crossing speeds v, each speed's ruckig profile made once
    (its admissibility and its arrival both need it, and the searches ask for a speed more than once)."""

    def __init__(self, solver: _RunUpSolver, start: np.ndarray, point_b_m: float) -> None:
        self.start = start
        self._start = tuple(float(x) for x in start)  # Python floats: the same arithmetic, without numpy's per-op cost
        self._solver, self._point_b_m = solver, point_b_m
        self._made: dict[float, tuple[float, bool]] = {}
        self._grids: dict[tuple[float, float], tuple[np.ndarray, np.ndarray]] = {}
        self.slowest: tuple[np.ndarray, int] | None = None
        """:meth:`EngagementPlanner._slowest` once searched ..."""
        self.earliest: tuple[float, float] | None = None
        """... and :meth:`EngagementPlanner._earliest`."""

    def _profile(self, v: float) -> tuple[float, bool]:
        """(run-up duration [s], moves forward only) at crossing speed v."""
        made = self._made.get(v)
        if made is None:
            made = self._made[v] = self._solver.run_up(self._start, v)
        return made

    def on_grid(self, v_lo: float, v_hi: float) -> tuple[np.ndarray, np.ndarray]:
        """:data:`_MOVING_GRID` speeds from v_lo to v_hi (geometrically spaced) and the arrivals t_B − t0 there [s]
        (NaN where not admissible), made once (the rounds of a re-plan search the same speeds)."""
        made = self._grids.get((v_lo, v_hi))
        if made is None:
            grid = np.geomspace(v_lo, v_hi, _MOVING_GRID)
            made = self._grids[v_lo, v_hi] = grid, np.array([self.arrival_or(v, math.nan) for v in grid])
        return made

    def feasible(self, v: float) -> bool:
        """Does the run-up to neutral at speed v move forward only (no overshoot past neutral and back)?"""
        return self._profile(v)[1]

    def arrival(self, v: float) -> float:
        """t_B − t0 [s]: the run-up, then the cruise from neutral to B at v."""
        return self._profile(v)[0] + self._point_b_m / v

    def arrival_or(self, v: float, default):
        """:meth:`arrival` where v is :meth:`feasible`, else ``default`` (one look-up of the profile, not two)."""
        t1, forward = self._profile(v)
        return t1 + self._point_b_m / v if forward else default


def _at_rest(start_xi: np.ndarray) -> np.ndarray:
    """(n,) rows of ξ-states (n, 3) at rest (zero speed and acceleration): planned in closed form."""
    return (start_xi[:, 1] == 0.0) & (start_xi[:, 2] == 0.0)


def _pulse(dv: np.ndarray, limits: SleeveLimits) -> tuple[np.ndarray, np.ndarray]:
    """(jerk phase, constant-acceleration phase) [s] of the time-optimal speed change |dv| between zero
    accelerations: jerk up, hold a_max if reached, jerk down; it lasts 2·t_j + t_a."""
    a, j = limits.max_acceleration_m_per_s2, limits.max_jerk_m_per_s3
    dv = np.abs(dv)
    short = dv <= a * a / j
    return np.where(short, np.sqrt(dv / j), a / j), np.where(short, 0.0, dv / a - a / j)


def _pulse_distance(v_from: np.ndarray, v_to: np.ndarray, limits: SleeveLimits) -> np.ndarray:
    """Distance covered by :func:`_pulse` from v_from to v_to (its speed is point-symmetric about the mean)."""
    tj, ta = _pulse(v_to - v_from, limits)
    return 0.5 * (v_from + v_to) * (2 * tj + ta)


def _rest_feasible(dist: np.ndarray, v: np.ndarray, limits: SleeveLimits) -> np.ndarray:
    """From rest, ``dist`` before neutral: can the sleeve reach speed v there moving forward only (broadcasting)?
    Only if one pulse to v fits; otherwise the time-optimal profile overshoots neutral and comes back."""
    return _pulse_distance(np.zeros_like(v), v, limits) <= dist * (1 + 1e-12)


def _rest_to_speed(dist: np.ndarray, v: np.ndarray, limits: SleeveLimits
                   ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The time-optimal profile from rest over ``dist`` to speed v with zero acceleration (broadcasting, where
    :func:`_rest_feasible`): a pulse up to the peak speed v_p ≥ v, a cruise at v_p, a pulse down to v; v_p is v_max
    when the pulses leave room, else where they cover ``dist`` exactly (their distance rises with v_p: false
    position). Durations and jerks (..., 7) in ruckig's order of its 7 main phases,
    and the duration [s]."""
    dist, v = np.broadcast_arrays(np.asarray(dist, float), np.asarray(v, float))
    j, v_max = limits.max_jerk_m_per_s3, limits.max_velocity_m_per_s
    if dist.size == 1:  # one row in Python floats (:func:`_rest_phases_1`, the same bits)
        durations = np.array(_rest_phases_1(float(dist.flat[0]), float(v.flat[0]), limits)).reshape((*dist.shape, 7))
        jerks = np.broadcast_to(np.array([j, 0.0, -j, 0.0, -j, 0.0, j]), durations.shape).copy()
        return durations, jerks, durations.sum(axis=-1)

    # The distance of the pulse up to a peak vp and of the pulse down to v, both in one pass of
    # :func:`_pulse_distance` over speeds (from, to) = [(0, vp), (vp, v)]: the same operations on every element as a
    # call per pulse, half the calls (the peak's search runs this thousands of times per chunk).
    ends = np.empty((2, 2, *v.shape))
    ends[0, 0], ends[1, 1] = 0.0, v

    def cover(vp: np.ndarray) -> np.ndarray:
        ends[1, 0] = ends[0, 1] = vp
        both = _pulse_distance(ends[0], ends[1], limits)
        return both[0] + both[1]

    top = cover(np.full(v.shape, v_max)) <= dist
    # No peak to find where v_max fits or v is infeasible (masked by the callers): brackets that hold no root.
    settled = top | (cover(v) > dist)
    hi = np.where(settled, v, v_max)
    x = _falling_root(lambda vp: np.where(settled, 0.0, dist - cover(vp)), v, hi,
                      _PEAK_RTOL * np.maximum(v, 1e-300))
    vp = np.where(top, v_max, np.where(settled, v, x))  # within 1e-13: the cruise's distance off by < 1e-15 m
    cruise = np.maximum(dist - cover(vp), 0.0) / vp
    tj_up, ta_up = _pulse(vp, limits)
    tj_dn, ta_dn = _pulse(vp - v, limits)
    durations = np.stack([tj_up, ta_up, tj_up, cruise, tj_dn, ta_dn, tj_dn], axis=-1)
    jerks = np.broadcast_to(np.array([j, 0.0, -j, 0.0, -j, 0.0, j]), durations.shape).copy()
    return durations, jerks, durations.sum(axis=-1)


def _golden_minimum(f, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Golden-section search for the minimum of the vectorised f on [lo, hi] (n,), every row at once."""
    g = (math.sqrt(5.0) - 1.0) / 2.0
    a, b = lo.astype(float).copy(), hi.astype(float).copy()
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = f(c), f(d)
    for _ in range(_GOLDEN_STEPS):
        left = fc < fd  # the minimum is in [a, d]: d becomes the new right point, c the new inner one
        a, b = np.where(left, a, c), np.where(left, d, b)
        new = np.where(left, b - g * (b - a), a + g * (b - a))
        f_new = f(new)
        c, d, fc, fd = (np.where(left, new, d), np.where(left, c, new), np.where(left, f_new, fd),
                        np.where(left, fc, f_new))
    return 0.5 * (a + b)


def _falling_root(f, lo: np.ndarray, hi: np.ndarray, xtol: np.ndarray, f_lo: np.ndarray | None = None,
                  f_hi: np.ndarray | None = None) -> np.ndarray:
    """The root of the falling vectorised f between lo and hi (f(lo) ≥ 0 ≥ f(hi)), every row at once: the
    Illinois variant of false position, each row until its estimate moves by no more than ``xtol`` (n,). A row that
    has converged is frozen, so its root does not depend on the other rows of the batch (a simulation's plan is the
    same in any batch). ``f_lo`` and ``f_hi``: f(lo) and f(hi) where the caller has them."""
    f_lo = f(lo) if f_lo is None else f_lo
    f_hi = f(hi) if f_hi is None else f_hi
    x = 0.5 * (lo + hi)
    side = np.zeros(lo.shape, int)
    done = np.zeros(np.shape(x), bool)
    for _ in range(_BISECTIONS):
        with np.errstate(divide="ignore", invalid="ignore"):
            new = hi - f_hi * (hi - lo) / (f_hi - f_lo)
        # (np.clip's value, without its wrappers: the nested searches from rest run this thousands of times)
        new = np.where(np.isfinite(new), np.minimum(np.maximum(new, lo), hi), 0.5 * (lo + hi))
        new = np.where(done, x, new)
        fx = f(new)
        moved = np.abs(new - x)
        x = new
        done |= (moved <= xtol) | (fx == 0)
        if done.all():
            break
        below = fx > 0  # the root is above x
        up, down = below & ~done, ~(below | done)  # the live rows whose root is above x, below it
        f_hi = np.where(up & (side == 1), 0.5 * f_hi, f_hi)  # hi kept twice in a row: halve its weight
        f_lo = np.where(down & (side == -1), 0.5 * f_lo, f_lo)
        lo, f_lo = np.where(up, x, lo), np.where(up, fx, f_lo)
        hi, f_hi = np.where(down, x, hi), np.where(down, fx, f_hi)
        side = np.where(up, 1, np.where(down, -1, side))
    return x


_BOUNDED_MAX_EVALUATIONS = 500
"""Evaluations :func:`_bounded_minimum` makes at most (scipy's default for its bounded method)."""


def _bounded_minimum(f, lo: float, hi: float, xatol: float) -> tuple[float, float]:
    """(x, f(x)): the minimum of the scalar f on [lo, hi] by ``scipy.optimize.minimize_scalar(f, bounds=(lo, hi),
    method="bounded", options={"xatol": xatol})``'s iteration (Brent's parabolic steps safeguarded by golden
    sections), in Python floats: the same operations in the same order, so the same iterates and the same bits
    (tests/test_shift_plan_batch.py), without scipy's per-call and numpy's per-operation cost."""
    sqrt_eps = math.sqrt(2.2e-16)
    golden_mean = 0.5 * (3.0 - math.sqrt(5.0))
    a, b = lo, hi
    fulc = a + golden_mean * (b - a)
    nfc, xf = fulc, fulc
    rat = e = 0.0
    fx = f(xf)
    num = 1
    ffulc = fnfc = fx
    xm = 0.5 * (a + b)
    tol1 = sqrt_eps * abs(xf) + xatol / 3.0
    tol2 = 2.0 * tol1
    while abs(xf - xm) > (tol2 - 0.5 * (b - a)):
        golden = True
        if abs(e) > tol1:  # a parabola through the three best points
            golden = False
            r = (xf - nfc) * (fx - ffulc)
            q = (xf - fulc) * (fx - fnfc)
            p = (xf - fulc) * q - (xf - nfc) * r
            q = 2.0 * (q - r)
            if q > 0.0:
                p = -p
            q = abs(q)
            r = e
            e = rat
            if abs(p) < abs(0.5 * q * r) and p > q * (a - xf) and p < q * (b - xf):
                rat = (p + 0.0) / q
                x = xf + rat
                if (x - a) < tol2 or (b - x) < tol2:
                    rat = tol1 * _sign_or_one(xm - xf)
            else:
                golden = True
        if golden:
            e = a - xf if xf >= xm else b - xf
            rat = golden_mean * e
        step = abs(rat)
        x = xf + _sign_or_one(rat) * (step if step != step or step > tol1 else tol1)  # np.maximum, NaN and all
        fu = f(x)
        num += 1
        if fu <= fx:
            if x >= xf:
                a = xf
            else:
                b = xf
            fulc, ffulc = nfc, fnfc
            nfc, fnfc = xf, fx
            xf, fx = x, fu
        else:
            if x < xf:
                a = x
            else:
                b = x
            if fu <= fnfc or nfc == xf:
                fulc, ffulc = nfc, fnfc
                nfc, fnfc = x, fu
            elif fu <= ffulc or fulc == xf or fulc == nfc:
                fulc, ffulc = x, fu
        xm = 0.5 * (a + b)
        tol1 = sqrt_eps * abs(xf) + xatol / 3.0
        tol2 = 2.0 * tol1
        if num >= _BOUNDED_MAX_EVALUATIONS:
            break
    return xf, fx


def _sign_or_one(x: float) -> float:
    """numpy's ``sign(x) + (x == 0)``: ±1, 1 at zero, NaN at NaN."""
    if x > 0.0 or x == 0.0:
        return 1.0
    return -1.0 if x < 0.0 else math.nan


def _pulse_1(dv: float, a: float, j: float) -> tuple[float, float]:
    """:func:`_pulse` of one speed change, in Python floats (the same operations, so the same bits)."""
    dv = abs(dv)
    if dv <= a * a / j:
        return math.sqrt(dv / j), 0.0
    return a / j, dv / a - a / j


def _rest_phases_1(dist: float, v: float, limits: SleeveLimits) -> tuple[float, ...]:
    """The seven phase durations of :func:`_rest_to_speed` for one row, in Python floats: the same operations in the
    same order (its peak found by :func:`_falling_root_1`), so the same bits (tests/test_shift_plan_batch.py)."""
    a, j, v_max = limits.max_acceleration_m_per_s2, limits.max_jerk_m_per_s3, limits.max_velocity_m_per_s
    short, tj_a = a * a / j, a / j

    def cover(vp: float) -> float:
        # :func:`_pulse_distance` from 0 to vp and from vp to v, its :func:`_pulse_1` written out (the peak's search
        # calls this thousands of times per chunk; the same operations)
        up = abs(vp - 0.0)
        if up <= short:
            tj, ta = math.sqrt(up / j), 0.0
        else:
            tj, ta = tj_a, up / a - tj_a
        down = abs(v - vp)
        if down <= short:
            tj_d, ta_d = math.sqrt(down / j), 0.0
        else:
            tj_d, ta_d = tj_a, down / a - tj_a
        return 0.5 * (0.0 + vp) * (2 * tj + ta) + 0.5 * (vp + v) * (2 * tj_d + ta_d)

    top = cover(v_max) <= dist
    if top:
        vp = v_max
    elif cover(v) > dist:
        vp = v
    else:
        vp = _falling_root_1(lambda x: dist - cover(x), v, v_max, _PEAK_RTOL * max(v, 1e-300))
    cruise = max(dist - cover(vp), 0.0) / vp
    tj_up, ta_up = _pulse_1(vp, a, j)
    tj_dn, ta_dn = _pulse_1(vp - v, a, j)
    return tj_up, ta_up, tj_up, cruise, tj_dn, ta_dn, tj_dn


def _rest_duration_1(dist: float, v: float, limits: SleeveLimits) -> float:
    """The duration of :func:`_rest_to_speed` for one row: its phases summed in order, as numpy sums a row."""
    total = 0.0
    for d in _rest_phases_1(dist, v, limits):
        total += d
    return total


def _falling_root_1(f, lo: float, hi: float, xtol: float, f_lo: float | None = None, f_hi: float | None = None
                    ) -> float:
    """:func:`_falling_root` of one row with a scalar f, in Python floats: the same iterates, so the same bits."""
    f_lo = f(lo) if f_lo is None else f_lo
    f_hi = f(hi) if f_hi is None else f_hi
    x = 0.5 * (lo + hi)
    side = 0
    for _ in range(_BISECTIONS):
        den = f_hi - f_lo
        new = hi - f_hi * (hi - lo) / den if den != 0 else math.inf
        new = min(max(new, lo), hi) if math.isfinite(new) else 0.5 * (lo + hi)
        fx = f(new)
        moved = abs(new - x)
        x = new
        if moved <= xtol or fx == 0:
            break
        below = fx > 0  # the root is above x
        if below and side == 1:
            f_hi = 0.5 * f_hi  # hi kept twice in a row: halve its weight
        if not below and side == -1:
            f_lo = 0.5 * f_lo
        if below:
            lo, f_lo = x, fx
        else:
            hi, f_hi = x, fx
        side = 1 if below else -1
    return x


def _crossing_times(start: np.ndarray, durations: np.ndarray, jerks: np.ndarray, xi: float) -> np.ndarray:
    """:func:`_time_of_crossing` of every row (start (n, 3), segments (n, nseg)), by bisection on each row's
    crossing segment; profiles that move forward only."""
    n, nseg = durations.shape
    if n == 1:
        return np.array([_crossing_time_1(start[0], durations[0], jerks[0], xi)])
    states = np.empty((n, nseg + 1, 3))
    states[:, 0] = start
    for k in range(nseg):
        x, v, a = states[:, k].T
        tau, jk = durations[:, k], jerks[:, k]
        states[:, k + 1] = np.stack([x + tau * (v + tau * (a / 2 + tau * jk / 6)), v + tau * (a + tau * jk / 2),
                                     a + tau * jk], axis=1)
    reached = states[:, 1:, 0] >= xi
    seg = np.argmax(reached, axis=1)
    rows = np.arange(n)
    x, v, a = states[rows, seg].T
    jk, length = jerks[rows, seg], durations[rows, seg]
    lo, hi = np.zeros(n), length.copy()
    for k in range(_BISECTIONS):
        mid = 0.5 * (lo + hi)
        past = _beyond(mid, x - xi, v, a, jk) >= 0
        was = lo, hi
        lo, hi = np.where(past, lo, mid), np.where(past, mid, hi)
        # Once no bracket moves (the halves are neighbouring floats) none ever will: the steps left change nothing.
        if k % 8 == 7 and (lo == was[0]).all() and (hi == was[1]).all():
            break
    t = np.concatenate([np.zeros((n, 1)), np.cumsum(durations, axis=1)], axis=1)[rows, seg] + 0.5 * (lo + hi)
    t = np.where(reached.any(axis=1), t, np.inf)
    return np.where(start[:, 0] >= xi, 0.0, t)


def _crossing_time_1(start: np.ndarray, durations: np.ndarray, jerks: np.ndarray, xi: float) -> float:
    """:func:`_crossing_times` of one row in Python floats: the same operations in the same order, so the same bits."""
    x, v, a = (float(c) for c in start)
    if x >= xi:
        return 0.0
    t = 0.0
    for tau, jk in zip(durations.tolist(), jerks.tolist(), strict=True):
        x1 = x + tau * (v + tau * (a / 2 + tau * jk / 6))
        if x1 >= xi:
            lo, hi = 0.0, tau
            for _ in range(_BISECTIONS):
                mid = 0.5 * (lo + hi)
                if _beyond(mid, x - xi, v, a, jk) >= 0:
                    hi = mid
                else:
                    lo = mid
            return t + 0.5 * (lo + hi)
        x, v, a = x1, v + tau * (a + tau * jk / 2), a + tau * jk
        t += tau
    return math.inf


def _forward_only(start: Sequence[float], durations: Sequence[float], jerks: Sequence[float]) -> bool:
    """Does a constant-jerk profile keep its velocity at or above −1e-9 m/s (ends and vertices of each quadratic)?
    Decided at the first velocity below (lists of Python floats: several times faster than arrays)."""
    _, v, a = start
    if not v >= -1e-9:
        return False
    for dt_seg, j in zip(durations, jerks, strict=True):
        if dt_seg <= 0:
            continue
        if j != 0:
            tv = -a / j
            if 0 < tv < dt_seg and v + tv * (a + tv * j / 2) < -1e-9:
                return False
        v, a = v + dt_seg * (a + dt_seg * j / 2), a + dt_seg * j
        if v < -1e-9:
            return False
    return True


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
