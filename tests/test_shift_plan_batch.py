"""The engagement planner's closed form from rest, all simulations at once, against its scalar ruckig path (the
reference): the same plans within BATCH_TOLERANCE_S, the same refusals."""

import math

import numpy as np
import pytest
import scipy.optimize

from nsamt_mj import geometry
from nsamt_mj.controllers import shift_plan
from nsamt_mj.controllers.shift_plan import BATCH_TOLERANCE_S, EngagementPlanner
from nsamt_mj.controllers.tracking import sleeve_limits
from nsamt_mj.controllers.trajectory import SegmentPlanner
from nsamt_mj.errors import InfeasibleRequestError
from nsamt_mj.params import Params

P = Params()
LAYOUT = geometry.axial_layout(P.teeth)


def _planner(params: Params = P) -> EngagementPlanner:
    layout = geometry.axial_layout(params.teeth)
    return EngagementPlanner(sleeve_limits(params), clear_m=-layout.tips_meet_m + params.shift.clear_margin_m,
                             point_b_m=layout.tips_meet_m, end_m=layout.engaged_m)


def _scalar(monkeypatch):
    """Every row through ruckig, one by one (the reference)."""
    monkeypatch.setattr(shift_plan, "_at_rest", lambda s: np.zeros(len(s), bool))


SLOW = P.replace(shift_actuator={"resistance_ohm": 10 * P.shift_actuator.resistance_ohm})
"""A sleeve so slow (10x the shift motor's resistance) that other limits bind."""


@pytest.mark.parametrize("params", [P, SLOW], ids=["default", "slow sleeve"])
def test_plans_from_rest_equal_the_scalar_planner(params, monkeypatch):
    planner = _planner(params)
    rng = np.random.default_rng(3)
    n = 12
    end = geometry.axial_layout(params.teeth).engaged_m
    start = np.stack([-end + rng.uniform(-3e-5, 3e-5, n), np.zeros(n), np.zeros(n)], axis=1)
    t0 = rng.uniform(0.01, 0.02, n)
    later = np.array([0.0, 1e-6, 1e-3, 0.01, 0.05, 0.3] * 2)

    def plans():
        earliest = planner.earliest_arrival_s(start, t0)
        return earliest, planner.plan(start, t0, earliest + later, np.where(np.arange(n) % 2, 1.0, -1.0))

    e_batch, batch = plans()
    _scalar(monkeypatch)
    e_ref, ref = plans()
    tol = BATCH_TOLERANCE_S
    np.testing.assert_allclose(e_batch, e_ref, rtol=0, atol=tol)
    np.testing.assert_allclose(batch.arrival_time_s, ref.arrival_time_s, rtol=0, atol=tol)
    np.testing.assert_allclose(batch.clear_time_s, ref.clear_time_s, rtol=0, atol=tol)
    np.testing.assert_allclose(batch.crossing_speed_m_per_s, ref.crossing_speed_m_per_s, rtol=tol)
    np.testing.assert_array_equal(batch.stretched, ref.stretched)
    assert batch.stretched.sum() == n - 2  # all but the earliest arrivals
    v_max = planner.limits.max_velocity_m_per_s
    for t in np.linspace(0.0, float(np.max(ref.trajectory.end_time_s)) + 0.01, 400):
        a, b = (p.trajectory.sample(np.full(n, t))[:, :2] for p in (batch, ref))
        np.testing.assert_allclose(a[:, 0], b[:, 0], rtol=0, atol=tol * v_max)
        np.testing.assert_allclose(a[:, 1], b[:, 1], rtol=0, atol=tol * planner.limits.max_acceleration_m_per_s2)


def test_refusals_are_the_scalar_planners(monkeypatch):
    planner = _planner()
    start = np.tile([-LAYOUT.engaged_m, 0.0, 0.0], (3, 1))
    t0 = np.zeros(3)
    earliest = planner.earliest_arrival_s(start, t0)
    arrival = earliest + np.array([0.0, -1e-3, 10.0])
    with pytest.raises(InfeasibleRequestError) as batch:
        planner.plan(start, t0, arrival, np.ones(3))
    _scalar(monkeypatch)
    with pytest.raises(InfeasibleRequestError) as ref:
        planner.plan(start, t0, arrival, np.ones(3))
    assert str(batch.value) == str(ref.value)
    assert "arrival_s[1]" in str(ref.value) and "arrival_s[2]" in str(ref.value)


def _min_velocity(start, durations, jerks) -> float:
    """Smallest velocity along a constant-jerk profile: every segment's end and vertex (the reference)."""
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


def test_forward_only_is_the_smallest_velocity_at_or_above_the_tolerance():
    # The admissibility of a run-up is decided at its first velocity below −1e-9 m/s: the same answer as its
    # smallest velocity, on ruckig's run-ups from real re-plan states to every crossing speed, both answers many times.
    segments = SegmentPlanner(_planner().limits)
    answers = []
    for x in [(-2.0e-3, 0.02, 0.0), (-1.5e-3, 0.01, 0.3), (-3.0e-3, 0.03, -0.5), (-1.8e-3, 0.0308, 0.0122),
              (-1.3e-3, 0.0297, -0.148), (-7.0e-4, 0.0307, -0.243), (-3.5e-3, 0.0, 0.0)]:
        for v in np.geomspace(1e-4, 0.05, 300):
            d1, j1, _ = segments.segment_lists(x, (0.0, float(v), 0.0))
            want = _min_velocity(x, d1, j1) >= -1e-9
            assert shift_plan._forward_only(x, d1, j1) == want
            answers.append(want)
    assert 100 < sum(answers) < len(answers) - 100


def test_a_run_up_is_its_profiles_duration_and_admissibility():
    # The planner's run-ups read only the 7 main phases of ruckig's profile where its brake and accel phases are
    # empty (which the admissibility test skips): the same duration and answer as the whole profile, also from
    # states beyond the limits (where ruckig brakes first) and with the start changed between requests.
    planner = _planner()
    lim = planner.limits
    segments = SegmentPlanner(lim)
    solver = shift_plan._RunUpSolver(lim)
    vmax, amax = lim.max_velocity_m_per_s, lim.max_acceleration_m_per_s2
    braking = 0
    for x in [(-2.0e-3, 0.02, 0.0), (-1.5e-3, 0.01, 0.3), (-3.0e-3, 0.03, -0.5), (-1.3e-3, 0.0297, -0.148),
              (-3.5e-3, 0.0, 0.0), (-3.0e-3, 1.3 * vmax, 0.0), (-3.0e-3, 0.5 * vmax, 1.5 * amax),
              (-2.0e-3, 0.9 * vmax, -1.4 * amax)]:
        for v in np.geomspace(1e-4, 0.05, 120):
            d1, j1, t1 = segments.segment_lists(x, (0.0, float(v), 0.0))
            braking += any(d > 0 for d in d1[:2] + d1[-2:])
            assert solver.run_up(x, float(v)) == (t1, _min_velocity(x, d1, j1) >= -1e-9)
    assert braking > 0


def _outcome(planner: EngagementPlanner, start: np.ndarray, t0: np.ndarray, arrival: np.ndarray):
    """Everything a plan request gives: the plan's arrays, or the refusal's message."""
    try:
        plan = planner.plan(start, t0, arrival, np.ones(len(t0)))
    except InfeasibleRequestError as exc:
        return str(exc)
    traj = plan.trajectory
    return [plan.arrival_time_s, plan.crossing_speed_m_per_s, plan.clear_time_s, plan.stretched, traj.durations_s,
            traj.jerks_m_per_s3]


def test_moving_starts_equal_the_plans_with_every_profile_made_afresh(monkeypatch):
    # A moving start's run-up profile per crossing speed is made once (by ruckig with only the crossing speed set
    # anew) and reused by the admissibility test, the arrival and the searches, and kept with the searches for the
    # next request from that start; a request later than the slowest crossing is refused without searching for the
    # earliest. Against ruckig called anew for every question by a new planner (the reference), the same plans and
    # refusals bit for bit, asked once and again:
    # sleeve states along real re-plans (running, accelerating, braking, beyond the clear point, the one that
    # cannot reach neutral forward), arrivals from before the earliest to after the latest.
    starts = [(-2.0e-3, 0.02, 0.0), (-1.5e-3, 0.01, 0.3), (-3.0e-3, 0.03, -0.5), (-0.2e-3, 0.005, 0.0),
              (-7.9e-4, 0.0274, -0.298)]
    later = np.array([-1e-3, 0.0, 1e-4, 2e-3, 0.02, 10.0])

    def outcomes(planner: EngagementPlanner):
        got = []
        for x in starts:
            start = np.tile(np.array(x), (len(later), 1))
            t0 = np.full(len(later), 0.01)
            try:
                earliest = planner.earliest_arrival_s(start[:1], t0[:1])
            except InfeasibleRequestError as exc:
                got.append(str(exc))
                earliest = np.full(1, 0.02)
            got.append(earliest)
            for k in range(len(later)):  # one by one (as re-plans are made) and all at once
                got.append(_outcome(planner, start[k:k + 1], t0[k:k + 1], earliest + later[k:k + 1]))
            got.append(_outcome(planner, start, t0, earliest + later))
        return got

    planner = _planner()
    fast = outcomes(planner)
    again = outcomes(planner)

    segments = SegmentPlanner(planner.limits)

    def afresh(self, v):
        d1, j1, t1 = segments.segments(tuple(self.start), (0.0, v, 0.0))
        return t1, _min_velocity(self.start, d1, j1) >= -1e-9

    monkeypatch.setattr(shift_plan._RunUps, "_profile", afresh)
    monkeypatch.setattr(EngagementPlanner, "_moving",
                        lambda self, start: shift_plan._RunUps(self._solver, start, self.point_b_m))
    ref = outcomes(_planner())
    assert any(isinstance(o, str) and "latest" in o for o in ref) and any(isinstance(o, list) for o in ref)
    assert any(isinstance(o, str) and "no crossing speed reaches neutral" in o for o in ref)
    for a, b in zip(fast + again, ref + ref, strict=True):
        if isinstance(b, list):
            for x, y in zip(a, b, strict=True):
                np.testing.assert_array_equal(x, y)
        elif isinstance(b, str):
            assert a == b
        else:
            np.testing.assert_array_equal(a, b)


def test_one_rows_float_path_equals_the_array_path_bit_for_bit():
    # A re-plan from rest is one row: its stretched speed is found in Python floats (numpy's per-call cost is most
    # of a one-row root), by the same operations as the array path, so the same bits: every branch of the peak
    # (v_max fits, no room to rise, found), and whole plans alone and in a batch.
    planner = _planner()
    lim = planner.limits
    rng = np.random.default_rng(5)
    dist = np.concatenate([rng.uniform(1e-5, 6e-3, 400), [LAYOUT.engaged_m, 1e-2, 0.5]])
    v = np.concatenate([np.geomspace(1e-4, planner.max_crossing_speed_m_per_s, 400), [1e-4, 0.01, 0.02]])
    rng.shuffle(v)
    phases, _, want = shift_plan._rest_to_speed(dist, v, lim)
    got = np.array([shift_plan._rest_duration_1(float(d), float(x), lim) for d, x in zip(dist, v, strict=True)])
    one = np.concatenate([shift_plan._rest_to_speed(dist[i:i + 1], v[i:i + 1], lim)[0] for i in range(len(v))])
    np.testing.assert_array_equal(one, phases)
    ok = shift_plan._rest_feasible(dist, v, lim)
    assert ok.sum() > 100 and (~ok).sum() > 10  # the infeasible ones too: the callers mask them, alike
    np.testing.assert_array_equal(got, want)
    arrival = np.array([planner._rest_arrival(dist[i:i + 1], v[i:i + 1])[0] for i in range(len(v))])
    np.testing.assert_array_equal(arrival, planner._rest_arrival(dist, v))
    n = 7
    start = np.stack([-LAYOUT.engaged_m + rng.uniform(-3e-5, 3e-5, n), np.zeros(n), np.zeros(n)], axis=1)
    t0 = rng.uniform(0.01, 0.02, n)
    arrival = planner.earliest_arrival_s(start, t0) + np.array([0.0, 1e-6, 1e-4, 1e-3, 0.01, 0.05, 0.3])
    together = _outcome(planner, start, t0, arrival)
    for i in range(n):
        alone = _outcome(planner, start[i:i + 1], t0[i:i + 1], arrival[i:i + 1])
        for a, b in zip(alone, together, strict=True):
            np.testing.assert_array_equal(a[0], b[i])


def test_the_searched_arrivals_from_rest_are_the_arrivals_at_their_speeds_bit_for_bit():
    # A plan from rest reads its arrivals at the slowest and the earliest crossing speed from the search (which made
    # them on a grid of speeds or in the refinement): they are the arrivals computed afresh at those speeds, for the
    # rows alone and in batches of any size.
    planner = _planner()
    rng = np.random.default_rng(9)
    for n in (1, 2, 7, 77, 128):
        dist = rng.uniform(1e-4, 4e-3, n)
        v_lo, t_lo, v_best, t_best = planner._search_rest(dist)
        np.testing.assert_array_equal(planner._rest_arrival(dist, v_lo), t_lo)
        np.testing.assert_array_equal(planner._rest_arrival(dist, v_best), t_best)
        for i in range(min(n, 3)):
            np.testing.assert_array_equal(planner._rest_arrival(dist[i:i + 1], v_best[i:i + 1]), t_best[i:i + 1])
            np.testing.assert_array_equal(planner._rest_arrival(dist[i:i + 1], v_lo[i:i + 1]), t_lo[i:i + 1])


def test_one_rows_crossing_time_equals_the_array_path_bit_for_bit():
    planner = _planner()
    rng = np.random.default_rng(7)
    n = 40
    dist = rng.uniform(5e-4, LAYOUT.engaged_m, n)
    v = rng.uniform(0.05, 1.0, n) * np.array([float(shift_plan.reachable_velocity(np.array([d]), planner.limits)[0])
                                              for d in dist])
    durations, jerks, _, _ = planner._rest_plans(dist, v)
    start = np.stack([-dist, np.zeros(n), np.zeros(n)], axis=1)
    start[0, 0] = planner.clear_m + 1e-5  # already past: crossed at once
    cut = durations[:, :shift_plan._CRUISE].copy()
    cut[1, :] = 0.0  # never gets there: inf
    batch = shift_plan._crossing_times(start, cut, jerks[:, :shift_plan._CRUISE], planner.clear_m)
    one = [shift_plan._crossing_times(start[i:i + 1], cut[i:i + 1], jerks[i:i + 1, :shift_plan._CRUISE],
                                      planner.clear_m)[0] for i in range(n)]
    assert batch[0] == 0.0 and batch[1] == np.inf and np.isfinite(batch[2:]).all()
    np.testing.assert_array_equal(one, batch)


def test_a_start_asked_again_gives_a_new_planners_plan_bit_for_bit():
    # A planner keeps the searches of the starts it was asked from (a re-plan asks two or three times from one, and
    # re-plans from rest share theirs): asked again, from rest and moving, it gives what a new planner gives.
    planner = _planner()
    starts = [(-LAYOUT.engaged_m, 0.0, 0.0), (-LAYOUT.engaged_m - 4.8e-7, 0.0, 0.0), (-2.0e-3, 0.02, 0.0),
              (-1.8e-3, 0.0308, 0.0122)]
    for x in starts:
        start, t0 = np.array([x]), np.full(1, 0.01)
        earliest = _planner().earliest_arrival_s(start, t0)
        for later in (0.0, 1e-4, 5e-3, 0.03, 0.04, 10.0):
            for _ in range(2):
                got, ref = (_outcome(p, start, t0, earliest + later) for p in (planner, _planner()))
                if isinstance(ref, str):
                    assert got == ref
                else:
                    for a, b in zip(got, ref, strict=True):
                        np.testing.assert_array_equal(a, b)
            np.testing.assert_array_equal(planner.earliest_arrival_s(start, t0), earliest)


def test_bounded_minimum_is_scipys_bit_for_bit():
    # The earliest arrival of a moving start is refined by scipy's bounded Brent iteration written out in Python
    # floats: the same minimum, its value and its number of evaluations, on the planner's own arrival functions
    # (with the penalty of infeasible speeds) and on smooth, kinked, flat and piecewise-constant ones.
    planner = _planner()
    cases = []
    for x in [(-2.0e-3, 0.02, 0.0), (-1.5e-3, 0.01, 0.3), (-3.0e-3, 0.03, -0.5), (-1.8e-3, 0.0308, 0.0122),
              (-1.3e-3, 0.0297, -0.148)]:
        run_ups = planner._moving(np.array(x))
        grid = np.geomspace(1e-4, planner.max_crossing_speed_m_per_s, 48)
        for k in range(1, 47, 3):
            penalty = 1.0 + max(run_ups.arrival(v) for v in grid[k - 1:k + 2])
            cases.append((lambda v, r=run_ups, pen=penalty: r.arrival(v) if r.feasible(v) else pen,
                          float(grid[k - 1]), float(grid[k + 1]), shift_plan._SPEED_XTOL_REL * float(grid[k + 1])))
    rng = np.random.default_rng(9)
    for _ in range(40):
        c, lo = rng.uniform(-2.0, 2.0), rng.uniform(-3.0, 0.0)
        hi, tol = lo + rng.uniform(1e-6, 5.0), 10.0 ** rng.uniform(-14, -2)
        cases += [(lambda v, c=c: (v - c) ** 2, lo, hi, tol), (lambda v, c=c: abs(v - c) + 0.1 * v, lo, hi, tol),
                  (lambda v, c=c: math.floor(8 * (v - c)) ** 2, lo, hi, tol), (lambda v: 1.0, lo, hi, tol),
                  (lambda v, c=c: math.cos(3 * v + c), lo, hi, tol)]
    evaluations = []
    for f, lo, hi, tol in cases:
        calls = []

        def counted(v, f=f, calls=calls):
            calls.append(v)
            return f(v)

        ref = scipy.optimize.minimize_scalar(counted, bounds=(lo, hi), method="bounded", options={"xatol": tol})
        n_ref = len(calls)
        got = shift_plan._bounded_minimum(counted, lo, hi, tol)
        assert got == (ref.x, ref.fun)
        assert calls[n_ref:] == calls[:n_ref]  # the same points, in the same order
        evaluations.append(n_ref)
    assert max(evaluations) > 20
