"""EngagementPlanner: the sleeve reaches point B exactly when asked, moving forward only, within the limits, and
stops at full depth; infeasible requests name the earliest arrival; later arrivals cross neutral slower.

Geometry and limits are the sequencer's for the default parameters (ξ_clear = −h_ca + margin, ξ_B = h_ca,
ξ_end = full depth; the trackable sleeve limits).
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from nsamt_mj import geometry
from nsamt_mj.controllers.shift_plan import EngagementPlanner
from nsamt_mj.controllers.tracking import sleeve_limits
from nsamt_mj.controllers.trajectory import SleeveTrajectory, reachable_velocity
from nsamt_mj.errors import InfeasibleRequestError, ParameterError
from nsamt_mj.params import Params

P = Params()
LIMITS = sleeve_limits(P)
LAYOUT = geometry.axial_layout(P.teeth)
CLEAR_M = -LAYOUT.tips_meet_m + P.shift.clear_margin_m
B_M = LAYOUT.tips_meet_m
END_M = LAYOUT.engaged_m
PLANNER = EngagementPlanner(LIMITS, clear_m=CLEAR_M, point_b_m=B_M, end_m=END_M)

# ξ-states (position [m], velocity [m/s], acceleration [m/s²]) before neutral: at rest in the old gear (the
# sequencer's start), and moving forward (re-plans of a sleeve already on its way), one of them decelerating and
# one already past ξ_clear.
STARTS = {
    "rest_in_gear": (-END_M, 0.0, 0.0),
    "moving": (-2.0e-3, 0.02, 0.0),
    "accelerating": (-1.5e-3, 0.01, 0.3),
    "decelerating": (-3.0e-3, 0.03, -0.5),
    "past_clear": (-0.2e-3, 0.005, 0.0),
}
T0_S = 0.02
LATER_S = (0.0, 1e-3, 0.01, 0.05, 0.3)
"""Requested arrivals after the earliest one [s]; 0 is the earliest itself."""
V_TOL_M_PER_S = 1e-9
"""Velocity tolerance of "forward only": the planner's own feasibility test allows −1e-9 m/s."""


def _start(name: str, n: int = 1) -> np.ndarray:
    return np.tile(np.array(STARTS[name], float), (n, 1))


def _plans(name: str, direction: float = 1.0):
    """The plans from start ``name`` for all LATER_S arrivals, in one batch; (plan, earliest arrival)."""
    n = len(LATER_S)
    start = _start(name, n)
    t0 = np.full(n, T0_S)
    earliest = PLANNER.earliest_arrival_s(start, t0)
    arrival = earliest + np.array(LATER_S)
    return PLANNER.plan(start, t0, arrival, np.full(n, direction)), arrival


def _dense(traj: SleeveTrajectory, n: int = 20001) -> np.ndarray:
    """Samples (n, nsim, 4) from each trajectory's start to its end."""
    times = np.linspace(traj.start_time_s, traj.end_time_s, n)
    return np.array([traj.sample(t) for t in times])


@pytest.mark.parametrize("name", list(STARTS))
def test_reaches_b_exactly_at_the_requested_arrival(name):
    plan, arrival = _plans(name)
    np.testing.assert_allclose(plan.arrival_time_s, arrival, rtol=0, atol=1e-12)
    at_b = plan.trajectory.sample(arrival)
    np.testing.assert_allclose(at_b[:, 0], B_M, rtol=0, atol=1e-9)
    # The cruise from neutral to B is at the crossing speed: at τ before the arrival, ξ = ξ_B − v·τ and ξ' = v.
    v = plan.crossing_speed_m_per_s
    for frac in (0.1, 0.5, 0.9):
        tau = frac * B_M / v
        s = plan.trajectory.sample(arrival - tau)
        np.testing.assert_allclose(s[:, 0], B_M - v * tau, rtol=0, atol=1e-9)
        np.testing.assert_allclose(s[:, 1], v, rtol=1e-9)
        np.testing.assert_allclose(s[:, 2], 0.0, atol=1e-9)


@pytest.mark.parametrize("name", list(STARTS))
def test_moves_forward_only_within_the_limits_and_stops_at_full_depth(name):
    plan, _ = _plans(name)
    samples = _dense(plan.trajectory)
    assert samples[..., 1].min() >= -V_TOL_M_PER_S, "the sleeve moves backwards somewhere along the plan"
    assert np.all(np.diff(samples[..., 0], axis=0) >= -1e-12)
    tol = 1 + 1e-9
    assert np.abs(samples[..., 1]).max() <= LIMITS.max_velocity_m_per_s * tol
    assert np.abs(samples[..., 2]).max() <= LIMITS.max_acceleration_m_per_s2 * tol
    assert np.abs(samples[..., 3]).max() <= LIMITS.max_jerk_m_per_s3 * tol
    np.testing.assert_allclose(plan.trajectory.start_state, _start(name, len(LATER_S)), atol=1e-15)
    np.testing.assert_allclose(plan.trajectory.end_state[:, 0], END_M, rtol=0, atol=1e-9)
    np.testing.assert_allclose(plan.trajectory.end_state[:, 1:], 0.0, atol=1e-9)
    assert samples[..., 0].max() <= END_M + 1e-9, "past full depth"


@pytest.mark.parametrize("name", list(STARTS))
def test_clear_time_is_when_the_old_ring_is_left(name):
    plan, _ = _plans(name)
    start = STARTS[name][0]
    at_clear = plan.trajectory.sample(plan.clear_time_s)[:, 0]
    if start < CLEAR_M:
        np.testing.assert_allclose(at_clear, CLEAR_M, rtol=0, atol=1e-9)
        assert np.all(plan.clear_time_s > T0_S)
    else:  # already past: cleared at once
        np.testing.assert_array_equal(plan.clear_time_s, T0_S)
    assert np.all(plan.clear_time_s < plan.arrival_time_s)


@pytest.mark.parametrize("name", list(STARTS))
def test_later_arrival_crosses_slower(name):
    plan, _ = _plans(name)
    v = plan.crossing_speed_m_per_s
    assert np.all(np.diff(v) < 0), v
    assert np.all(v > 0)
    np.testing.assert_array_equal(plan.stretched, np.array(LATER_S) > 0)


def test_fastest_plan_from_rest_crosses_at_the_speed_that_still_stops_by_full_depth():
    """From rest in gear the fastest crossing speed is reachable_velocity(ξ_end − ξ_B), and the stop from B at that
    speed is the time-reversed symmetric acceleration pulse: T = v/a + a/j (long-distance case, D > a³/j²)."""
    plan, arrival = _plans("rest_in_gear")
    a, j = LIMITS.max_acceleration_m_per_s2, LIMITS.max_jerk_m_per_s3
    d = END_M - B_M
    assert d > a**3 / j**2  # the long case of the formula
    v = (math.sqrt(a**4 / j**2 + 8 * a * d) - a * a / j) / 2
    assert plan.crossing_speed_m_per_s[0] == pytest.approx(v, rel=1e-12)
    assert PLANNER.max_crossing_speed_m_per_s == pytest.approx(float(reachable_velocity(np.array([d]), LIMITS)[0]))
    assert plan.trajectory.end_time_s[0] - arrival[0] == pytest.approx(v / a + a / j, rel=1e-9)


@pytest.mark.parametrize("name", ["rest_in_gear", "moving", "accelerating", "past_clear"])
def test_arrival_time_falls_as_the_crossing_speed_rises(name):
    """The planner's bisection premise, on its own internals: t_B(v) decreases from the slowest admissible speed
    to the speed of the earliest arrival."""
    start = np.array(STARTS[name], float)
    lo, _, hi, _ = PLANNER._speeds(start)
    speeds = np.geomspace(lo, hi, 200)
    t_b = np.array([PLANNER._one(start, v)[2] for v in speeds])
    assert np.all(np.diff(t_b) < 0)


def test_earliest_arrival_is_the_earliest_over_the_admissible_speeds():
    # From a decelerating start t_B(v) is not monotone over all speeds (a fast crossing needs a longer run-up): the
    # earliest arrival is the minimum over every admissible speed, not the arrival at the fastest one.
    start = np.array(STARTS["decelerating"], float)
    speeds = np.geomspace(1e-4, PLANNER.max_crossing_speed_m_per_s, 400)
    run_ups = PLANNER._moving(start)
    t_b = np.array([run_ups.arrival(v) for v in speeds if run_ups.feasible(v)])
    earliest = PLANNER.earliest_arrival_s(start[None], np.zeros(1))[0]
    assert earliest <= t_b.min() + 1e-9  # no admissible speed arrives earlier (the refinement may find better)
    plan = PLANNER.plan(start[None], np.zeros(1), np.array([earliest]), np.ones(1))  # and it is reachable
    assert plan.trajectory.sample(np.array([earliest]))[0, 0] == pytest.approx(B_M, abs=1e-9)
    assert _dense(plan.trajectory)[..., 1].min() >= -V_TOL_M_PER_S


@pytest.mark.parametrize("x0_m", [-2.0e-3, -0.5e-3])
def test_moves_forward_only_from_rest_short_of_full_depth(x0_m):
    start = np.array([[x0_m, 0.0, 0.0]])
    earliest = PLANNER.earliest_arrival_s(start, np.zeros(1))
    plan = PLANNER.plan(start, np.zeros(1), earliest, np.ones(1))
    assert _dense(plan.trajectory)[..., 1].min() >= -V_TOL_M_PER_S


def test_arrival_later_than_the_slowest_crossing_is_refused():
    # The cruise cannot be lengthened at a nonzero speed without moving the sleeve past B: refuse, naming the latest.
    start = _start("rest_in_gear")
    arrival = PLANNER.earliest_arrival_s(start, np.zeros(1)) + 10.0
    with pytest.raises(InfeasibleRequestError, match="latest"):
        PLANNER.plan(start, np.zeros(1), arrival, np.ones(1))


@pytest.mark.parametrize("name", ["rest_in_gear", "decelerating"])
def test_direction_minus_one_mirrors_plus_one(name):
    up, _ = _plans(name, +1.0)
    down, _ = _plans(name, -1.0)
    np.testing.assert_array_equal(down.arrival_time_s, up.arrival_time_s)
    np.testing.assert_array_equal(down.crossing_speed_m_per_s, up.crossing_speed_m_per_s)
    np.testing.assert_array_equal(down.clear_time_s, up.clear_time_s)
    np.testing.assert_allclose(_dense(down.trajectory, 2001), -_dense(up.trajectory, 2001), rtol=0, atol=1e-15)
    np.testing.assert_allclose(down.trajectory.sample(down.arrival_time_s)[:, 0], -B_M, rtol=0, atol=1e-9)
    np.testing.assert_allclose(down.trajectory.end_state[:, 0], -END_M, rtol=0, atol=1e-9)


@pytest.mark.parametrize("name", ["rest_in_gear", "moving"])
def test_arrival_before_the_earliest_is_infeasible_and_names_it(name):
    start = _start(name, 2)
    t0 = np.array([T0_S, 0.1])
    earliest = PLANNER.earliest_arrival_s(start, t0)
    arrival = np.array([earliest[0] + 0.01, earliest[1] - 1e-3])  # only the second is too early
    with pytest.raises(InfeasibleRequestError, match=r"arrival_s\[1\]") as info:
        PLANNER.plan(start, t0, arrival, np.ones(2))
    named = re.search(r"earliest ([0-9.eE+-]+) s", str(info.value))
    assert named, str(info.value)
    assert float(named.group(1)) == pytest.approx(earliest[1], rel=1e-5)
    assert "arrival_s[0]" not in str(info.value)


def test_bad_geometry_and_starts_are_rejected():
    with pytest.raises(ParameterError, match="clear_m < 0 < point_b_m < end_m"):
        EngagementPlanner(LIMITS, clear_m=CLEAR_M, point_b_m=END_M, end_m=B_M)
    with pytest.raises(ParameterError, match=r"start_xi\[1\].*before neutral"):
        PLANNER.plan(np.array([[-END_M, 0, 0], [0.1e-3, 0.01, 0]]), np.zeros(2), np.ones(2), np.ones(2))
