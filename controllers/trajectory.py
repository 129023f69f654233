r"""Jerk-limited axial trajectories of the engaging sleeve, planned with ruckig, sampled in batch with numpy.

Coordinates: sleeve position x [m] (x_slv = L·θ_s, Eq. 4); the shaft-angle reference of a controller is
``sample(t) / finger_length_m``.

Limits: :mod:`nsamt_mj.controllers.sleeve_limits`.

Trajectories (:class:`SleeveTrajectory`) are piecewise-constant-jerk segments in (nsim, nseg) arrays, taken from
ruckig's profiles (durations and jerks) and integrated exactly, so sampling is a vectorized polynomial evaluation.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from ruckig import InputParameter, Profile, Result, Ruckig, RuckigError, Trajectory

from nsamt_mj.checks import batch_array
from nsamt_mj.errors import InfeasibleRequestError, ParameterError

if TYPE_CHECKING:  # the limits module plans with this one
    from nsamt_mj.controllers.nominal import NominalModel
    from nsamt_mj.controllers.sleeve_limits import SleeveLimits

_SEGMENT_COLUMNS = 6
"""x, ẋ, ẍ and ẍ/2 at a segment's start, its start time and its jerk."""

# Planning tolerance on times [s]: ruckig solves its profiles to ~1e-12 s; a microsecond is far below the 1 ms tick.
_TIME_TOL_S = 1e-9


def _integrate(state: np.ndarray, jerk: np.ndarray, tau: np.ndarray) -> np.ndarray:
    """Exact constant-jerk motion: state (..., 3) [x, v, a], jerk (...), tau (...) -> state (..., 3)."""
    x, v, a = state[..., 0], state[..., 1], state[..., 2]
    return np.stack([x + tau * (v + tau * (a / 2 + tau * jerk / 6)), v + tau * (a + tau * jerk / 2),
                     a + tau * jerk], axis=-1)


class SleeveTrajectory:
    """A batch of piecewise-constant-jerk trajectories.

    Before its start a trajectory returns its start state, after its end its end state, both with zero jerk; for the
    rest-to-rest plans of this module that is the sleeve holding still.
    """

    def __init__(self, start_time_s: np.ndarray, start_state: np.ndarray, durations_s: np.ndarray,
                 jerks_m_per_s3: np.ndarray) -> None:
        """start_time_s (nsim,) [s]; start_state (nsim, 3) [m, m/s, m/s²]; durations_s (nsim, nseg) ≥ 0 [s];
        jerks_m_per_s3 (nsim, nseg) [m/s³] held over each segment."""
        dur = np.asarray(durations_s, dtype=float)
        if dur.ndim != 2 or dur.shape[1] < 1:
            raise ParameterError(f"durations_s has shape {dur.shape}; expected (nsim, nseg) with nseg ≥ 1")
        nsim, nseg = dur.shape
        t0 = batch_array("start_time_s", start_time_s, (nsim,), copy=True)
        s0 = batch_array("start_state", start_state, (nsim, 3), copy=True)
        dur = batch_array("durations_s", dur, (nsim, nseg), copy=True)
        jerk = batch_array("jerks_m_per_s3", jerks_m_per_s3, (nsim, nseg), copy=True)
        if np.any(dur < 0):
            raise ParameterError("durations_s has negative entries; valid range [0, inf)")
        states = np.empty((nsim, nseg + 1, 3))
        states[:, 0] = s0
        for k in range(nseg):  # a loop over segments, each step vectorized over the batch: _integrate term for term
            (x, v, a), tau = states[:, k].T, dur[:, k]
            tau_jerk = tau * jerk[:, k]
            nxt = states[:, k + 1]
            nxt[:, 0] = x + tau * (v + tau * (a / 2 + tau_jerk / 6))
            nxt[:, 1] = v + tau * (a + tau_jerk / 2)
            nxt[:, 2] = a + tau_jerk
        self._t0 = t0
        self._dur = dur
        self._ends = np.cumsum(dur, axis=1)
        self._jerk = jerk
        self._states = states
        self._end = self._ends[:, -1].copy()
        # What sample() reads of a segment, in one row: its start state, a/2, its start time and its jerk.
        table = np.empty((nsim, nseg, _SEGMENT_COLUMNS))
        table[:, :, :3] = states[:, :-1]
        table[:, :, 3] = states[:, :-1, 2] / 2
        table[:, :, 4] = self._ends - dur
        table[:, :, 5] = jerk
        self._segments = table
        self._rows = np.arange(nsim)
        self._sampled_at: bytes | None = None
        """the times of the last :meth:`sample` (their bytes) ..."""
        self._sampled = np.empty((nsim, 4))
        """... and its result."""
        for arr in (self._t0, self._dur, self._ends, self._jerk, self._states, self._end, self._segments):
            arr.setflags(write=False)

    @property
    def nsim(self) -> int:
        """Number of trajectories."""
        return self._dur.shape[0]

    @property
    def start_time_s(self) -> np.ndarray:
        """(nsim,) start times [s]."""
        return self._t0

    @property
    def duration_s(self) -> np.ndarray:
        """(nsim,) durations [s]."""
        return self._ends[:, -1]

    @property
    def end_time_s(self) -> np.ndarray:
        """(nsim,) end times [s]."""
        return self._t0 + self._ends[:, -1]

    @property
    def start_state(self) -> np.ndarray:
        """(nsim, 3) [x, ẋ, ẍ] at the start."""
        return self._states[:, 0]

    @property
    def end_state(self) -> np.ndarray:
        """(nsim, 3) [x, ẋ, ẍ] at the end."""
        return self._states[:, -1]

    @property
    def durations_s(self) -> np.ndarray:
        """(nsim, nseg) segment durations [s]."""
        return self._dur

    @property
    def jerks_m_per_s3(self) -> np.ndarray:
        """(nsim, nseg) segment jerks [m/s³]."""
        return self._jerk

    def sample(self, t: np.ndarray) -> np.ndarray:
        """[x, ẋ, ẍ, x'''] (nsim, 4) [m, m/s, m/s², m/s³] of each trajectory at its own time t (nsim,) [s]."""
        t = np.array(t, dtype=float)
        key = t.tobytes()
        # The TCU's strategy and its tracker sample one trajectory at one tick's times.
        if t.shape == (self.nsim,) and key == self._sampled_at:
            return self._sampled.copy()
        if t.shape != (self.nsim,) or np.count_nonzero(np.isfinite(t)) != self.nsim:
            t = batch_array("t", t, (self.nsim,))  # the error
        tau = t - self._t0
        # The active segment is the first one ending after tau; zero-length segments are skipped by construction.
        idx = np.minimum((self._ends <= tau[:, None]).sum(axis=1), self._dur.shape[1] - 1)
        seg = self._segments[self._rows, idx]
        x, v, a, half_a, start, jerk = seg.T
        # _integrate's polynomials, term for term
        local = tau - start
        local_jerk = local * jerk
        out = np.empty((self.nsim, 4))
        out[:, 0] = x + local * (v + local * (half_a + local_jerk / 6))
        out[:, 1] = v + local * (a + local_jerk / 2)
        out[:, 2] = a + local_jerk
        out[:, 3] = jerk
        before = tau < 0
        if np.count_nonzero(before):
            out[before, :3] = self._states[before, 0]
            out[before, 3] = 0.0
        after = tau >= self._end
        if np.count_nonzero(after):
            out[after, :3] = self._states[after, -1]
            out[after, 3] = 0.0
        self._sampled_at, self._sampled = key, out.copy()
        return out




def _broadcast(**arrays: np.ndarray | float) -> tuple[np.ndarray, ...]:
    """The inputs as float arrays broadcast to one (nsim,) shape."""
    try:
        out = np.broadcast_arrays(*(np.atleast_1d(np.asarray(v, dtype=float)) for v in arrays.values()))
    except ValueError:
        shapes = ", ".join(f"{k} {np.shape(v)}" for k, v in arrays.items())
        raise ParameterError(f"inputs do not broadcast to one (nsim,) shape: {shapes}") from None
    if out[0].ndim != 1:
        raise ParameterError(f"inputs must be scalars or (nsim,) arrays; got shape {out[0].shape}")
    for name, arr in zip(arrays, out, strict=True):
        if not np.all(np.isfinite(arr)):
            raise ParameterError(f"{name} has non-finite entries; valid: finite values")
    return tuple(np.array(a) for a in out)


class SegmentPlanner:
    """One ruckig instance for a single degree of freedom, reused over the batch: profiles between two states."""

    def __init__(self, limits: SleeveLimits) -> None:
        self._otg = Ruckig(1)
        self._inp = InputParameter(1)
        self._traj = Trajectory(1)
        self._inp.max_velocity = [limits.max_velocity_m_per_s]
        self._inp.max_acceleration = [limits.max_acceleration_m_per_s2]
        self._inp.max_jerk = [limits.max_jerk_m_per_s3]

    def segments(self, start: tuple[float, float, float], target: tuple[float, float, float],
                 minimum_duration: float | None = None) -> tuple[np.ndarray, np.ndarray, float]:
        """Durations (11,) and jerks (11,) of ruckig's profile (2 brake + 7 main + 2 accel phases) and its
        duration [s]."""
        durations, jerks, total = self.segment_lists(start, target, minimum_duration)
        return np.array(durations), np.array(jerks), total

    def segment_lists(self, start: tuple[float, float, float], target: tuple[float, float, float],
                      minimum_duration: float | None = None) -> tuple[list[float], list[float], float]:
        """:meth:`segments` as Python lists of floats (the same values): a planner's search asks for thousands of
        profiles and reads them in Python, where arrays only cost."""
        inp = self._inp
        inp.current_position, inp.current_velocity, inp.current_acceleration = [start[0]], [start[1]], [start[2]]
        inp.target_position, inp.target_velocity, inp.target_acceleration = [target[0]], [target[1]], [target[2]]
        inp.minimum_duration = minimum_duration
        prof = ruckig_solve(self._otg, inp, self._traj, start, target)
        return prof.brake.t + prof.t + prof.accel.t, prof.brake.j + prof.j + prof.accel.j, self._traj.duration


_SOLVED = (Result.Working, Result.Finished)


def ruckig_solve(otg: Ruckig, inp: InputParameter, traj: Trajectory, start: tuple[float, float, float],
                 target: tuple[float, float, float]) -> Profile:
    """ruckig's profile for ``inp`` (one degree of freedom), its duration in ``traj``; ``start`` and ``target`` only
    name the request in an error."""
    try:
        result = otg.calculate(inp, traj)
    except RuckigError as exc:
        raise ParameterError(f"ruckig rejected the request {start} -> {target}: {exc}") from None
    if result not in _SOLVED:
        raise InfeasibleRequestError(f"ruckig found no trajectory {start} -> {target}: {result}")
    return traj.profiles[0][0]


def plan_move(x0: np.ndarray | float, x1: np.ndarray | float, *, limits: SleeveLimits,
              duration: np.ndarray | float | None = None,
              start_time_s: np.ndarray | float = 0.0) -> SleeveTrajectory:
    """Rest-to-rest moves x0 -> x1 (nsim,) [m], time-optimal or stretched to ``duration`` (nsim,) [s].

    A stretched move is ruckig's profile for ``minimum_duration``: the same jerk limits, lower peaks.

    Raises:
        InfeasibleRequestError: a requested duration is shorter than the time-optimal one (given in the message).
    """
    req: np.ndarray | None = None
    if duration is None:
        x0, x1, t0 = _broadcast(x0=x0, x1=x1, start_time_s=start_time_s)
    else:
        x0, x1, t0, req = _broadcast(x0=x0, x1=x1, start_time_s=start_time_s, duration=duration)
    planner = SegmentPlanner(limits)
    nsim = x0.shape[0]
    durations, jerks = np.zeros((nsim, 11)), np.zeros((nsim, 11))
    too_short = []
    for i in range(nsim):  # planning is once per shift; only sampling runs every tick
        if req is not None and req[i] < 0:
            raise ParameterError(f"duration[{i}] = {req[i]!r} is invalid; valid range [0, inf)")
        want = None if req is None else float(req[i])
        durations[i], jerks[i], got = planner.segments((x0[i], 0.0, 0.0), (x1[i], 0.0, 0.0), want)
        if want is not None and abs(got - want) > _TIME_TOL_S:
            optimal = planner.segments((x0[i], 0.0, 0.0), (x1[i], 0.0, 0.0))[2]
            too_short.append(f"duration[{i}] = {want:.6g} s < time-optimal {optimal:.6g} s")
    if too_short:
        raise InfeasibleRequestError("requested move durations are infeasible: " + "; ".join(too_short[:5])
                                     + (f" (and {len(too_short) - 5} more)" if len(too_short) > 5 else ""))
    start = np.stack([x0, np.zeros(nsim), np.zeros(nsim)], axis=1)
    return SleeveTrajectory(t0, start, durations, jerks)


def reachable_velocity(distance_m: np.ndarray, limits: SleeveLimits) -> np.ndarray:
    r"""Largest speed [m/s] reachable from rest over ``distance_m`` (nsim,) ≥ 0, ending with zero acceleration.

    By time reversal it is also the largest speed from which the sleeve stops within that distance. The symmetric
    acceleration pulse from 0 to v lasts :math:`T = 2\sqrt{v/j}` (v ≤ a²/j) or :math:`v/a + a/j` and its velocity
    is point-symmetric about v/2, so it covers D = v·T/2; inverted: :math:`v = (D^2 j)^{1/3}` for
    :math:`D \le a^3/j^2`, else :math:`v = (\sqrt{a^4/j^2 + 8aD} - a^2/j)/2`; capped at v_max.
    """
    d = np.abs(np.asarray(distance_m, dtype=float))
    a, j = limits.max_acceleration_m_per_s2, limits.max_jerk_m_per_s3
    short = np.cbrt(d * d * j)
    long = (np.sqrt(a**4 / j**2 + 8 * a * d) - a * a / j) / 2
    return np.minimum(np.where(d <= a**3 / j**2, short, long), limits.max_velocity_m_per_s)


def peak_nominal_voltage(trajectory: SleeveTrajectory, model: NominalModel, finger_length_m: float) -> np.ndarray:
    r"""Largest |u| [V] (nsim,) the nominal inverse model needs along each trajectory, exactly.

    Within a constant-jerk segment :math:`u = (j - a\dot\theta - b\ddot\theta)/c` with :math:`\dot\theta` quadratic
    and :math:`\ddot\theta` linear in time, so u is a quadratic whose extremes lie at the segment ends or its
    vertex; no sampling is needed.
    """
    dur, jerk = trajectory.durations_s, trajectory.jerks_m_per_s3
    nsim, nseg = dur.shape
    a, b, c = model.a_per_s2, model.b_per_s, model.c_rad_per_v_s3
    state = trajectory.start_state
    peak = np.zeros(nsim)
    for k in range(nseg):  # a loop over segments, vectorized over the batch
        v0, acc0, j = state[:, 1], state[:, 2], jerk[:, k]
        # u(τ) = (j - a(v0 + acc0 τ + j τ²/2) - b(acc0 + j τ)) / (c L): coefficients of τ², τ, 1
        q2, q1, q0 = -a * j / 2, -a * acc0 - b * j, j - a * v0 - b * acc0
        end = dur[:, k]
        with np.errstate(divide="ignore", invalid="ignore"):
            vertex = np.where(q2 != 0, -q1 / (2 * q2), 0.0)
        vertex = np.clip(vertex, 0.0, end)
        for tau in (np.zeros(nsim), end, vertex):
            u = (q0 + tau * (q1 + tau * q2)) / (c * finger_length_m)
            peak = np.maximum(peak, np.where(end > 0, np.abs(u), 0.0))
        state = _integrate(state, j, end)
    return peak
