"""The timing scripts measure what they say: the loop breakdown's parts add up and leave the loop as it was, and
the study-throughput benchmark's replay retraces the closed loop exactly."""

from __future__ import annotations

from helpers import load_experiment

from nsamt_mj.sim import ClosedLoop


def test_the_loop_breakdown_parts_add_up_and_the_loop_is_left_as_it_was():
    lb = load_experiment("loop_breakdown")
    init, run, rollout = ClosedLoop.__init__, ClosedLoop.run, ClosedLoop._rollout
    r = lb.breakdown("conventional", 2)
    assert (ClosedLoop.__init__, ClosedLoop.run, ClosedLoop._rollout) == (init, run, rollout)
    assert r["chunk_size"] == 2.0
    parts = {k: v for k, v in r.items() if k.endswith("_s") and k not in
             ("run_shift_s", "set_up_and_results_s", "run_s", "python_s", "loop, the rest_s")}
    assert {"rollout_s", "controller (TCU)_s", "observer ContactMetricsRecorder_s"} <= set(parts)
    assert all(v > 0 for v in parts.values())
    assert r["loop, the rest_s"] > 0  # the timed parts do not overlap: together they take less than the loop
    assert 0 < r["rollout_over_run"] < 1 and r["run_s"] < r["run_shift_s"]


def test_the_study_throughput_replay_retraces_the_closed_loop():
    bench = load_experiment("benchmarks")
    rollout = ClosedLoop._rollout
    r = bench.bench_study_throughput(2, "t", repeats=1)
    assert ClosedLoop._rollout is rollout
    for strategy in ("active", "conventional"):
        assert r[f"t_{strategy}_replay_max_end_sleeve_deviation_m"] == 0.0  # the same physics, step for step
        assert 0 < r[f"t_{strategy}_closed_loop_rollout_share"] < 1
        assert 0 < r[f"t_{strategy}_gated_steps"] < 1
        assert r[f"t_{strategy}_physics_steps_per_shift"] > 1e4


def test_hil_timing_settings_set_the_busy_waits_they_name():
    from nsamt_mj.hil.clock import DEFAULT_SPIN_S

    ht = load_experiment("hil_timing")
    period = 1e-3  # the Fig. 14 case at a real-time factor of 1
    rt, sleeps, both = (ht.link_settings(name, 10) for name in ("rt", "rt-plant-sleeps", "rt-both-spin"))
    assert (rt.plant_busy_wait_s(period), rt.plant_rest_s(period), rt.spin_s) == (period, 0.1 * period, DEFAULT_SPIN_S)
    assert (sleeps.plant_busy_wait_s(period), sleeps.plant_rest_s(period)) == (DEFAULT_SPIN_S, 0.0)
    assert both.spin_s == period and both.plant_busy_wait_s(period) == period
    assert ht.link_settings("normal", 10).rt_priority is None and ht.link_settings("rt-pin", 10).pin_cpus
    assert set(ht.DEFAULT_SETTINGS) == {"normal", "rt", "rt-pin"}
