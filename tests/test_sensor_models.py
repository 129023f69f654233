"""Sensor models against their definitions: quantisation, tone-wheel edge timing, whole-tick delays, noise."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nsamt_mj.errors import ParameterError
from nsamt_mj.params import Params
from nsamt_mj.sensor_models import (
    SensorModels,
    StepAngles,
    Truth,
    resolver_step_rad,
    shift_angle_step_rad,
    standard_normal,
    tone_wheel_pitch_rad,
)

P = Params()
DT, S, T = P.simulation.timestep_s, P.simulation.substeps, P.simulation.control_period_s
QUIET = {"resolver_noise_electrical_rad": 0.0, "shift_angle_noise_rad": 0.0, "torque_estimate_noise_n_m": 0.0,
         "tone_wheel_pitch_error_rad": 0.0, "tone_wheel_timer_resolution_s": 0.0, "resolver_latency_s": 0.0,
         "can_delay_ticks": 0, "local_delay_ticks": 0}


def _run(sensors: dict, *, ticks: int = 30, w_out=(60.0, 100.0, 160.0), gear: float = 2.5, theta0: float = 0.013,
         sim_ids=None):
    """Constant speeds through the models; the readings of every tick and the exact trajectory."""
    p = P.replace(sensors=sensors)
    w = np.asarray(w_out, float)
    n = len(w)
    sm = SensorModels(p, n, sim_ids=sim_ids)

    def truth(t: float) -> Truth:
        return Truth(t, theta0 + w * t, w.copy(), gear * w * t, gear * w, 0.02 * t + np.zeros(n), np.full(n, 30.0))

    sm.reset(truth(0.0))
    out = []
    for k in range(ticks):
        out.append(sm.read(truth(k * T)))
        ts = k * T + DT * np.arange(S)
        sm.observe(StepAngles(ts, theta0 + w[:, None] * ts, gear * w[:, None] * ts, np.full((n, S), 30.0)))
    return out, w


def test_resolver_quantises_to_its_step():
    q = resolver_step_rad(P.replace(sensors={"resolver_bits_per_electrical_rev": 10,
                                             "resolver_pole_pairs": 1}).sensors)
    assert q == pytest.approx(2 * math.pi / 1024)
    readings, w = _run({**QUIET, "resolver_bits_per_electrical_rev": 10, "resolver_pole_pairs": 1})
    for r in readings:
        codes = r.motor_angle_rad / q
        np.testing.assert_allclose(codes, np.round(codes), atol=1e-9)
        assert np.all(np.abs(r.motor_angle_rad - 2.5 * w * r.motor_time_s) <= q / 2 + 1e-12)
    q4 = resolver_step_rad(P.sensors)  # 12 bit per electrical revolution, 4 pole pairs
    assert q4 == pytest.approx(2 * math.pi / (4096 * 4))


def test_shift_angle_quantises_to_its_step():
    readings, _ = _run({**QUIET, "shift_angle_bits_per_rev": 12})
    q = shift_angle_step_rad(P.replace(sensors={"shift_angle_bits_per_rev": 12}).sensors)
    for k, r in enumerate(readings):
        assert np.all(np.abs(r.shift_shaft_angle_rad - 0.02 * k * T) <= q / 2 + 1e-15)
        np.testing.assert_allclose(r.shift_shaft_angle_rad / q, np.round(r.shift_shaft_angle_rad / q), atol=1e-9)


def test_tone_wheel_edges_are_the_teeth_crossings():
    theta0 = 0.013
    readings, w = _run(QUIET, theta0=theta0)
    pitch = tone_wheel_pitch_rad(P.sensors)
    for i in range(len(w)):
        t = np.concatenate([r.output_time_s[i] for r in readings])
        a = np.concatenate([r.output_angle_rad[i] for r in readings])
        t, a = t[~np.isnan(t)], a[~np.isnan(a)]
        teeth = np.arange(1, int((theta0 + w[i] * (len(readings) - 1) * T) / pitch) + 1)
        # every tooth passed by the last tick (one step of edges may still be in flight) is reported once
        assert len(t) in (len(teeth), len(teeth) - 1)
        np.testing.assert_allclose(a, teeth[:len(a)] * pitch, atol=1e-12)
        np.testing.assert_allclose(t, (teeth[:len(t)] * pitch - theta0) / w[i], atol=1e-12)
        assert np.all(np.diff(t) > 0)


def test_tone_wheel_timer_truncates_edge_times():
    res = 1e-5
    readings, _ = _run({**QUIET, "tone_wheel_timer_resolution_s": res})
    exact, _ = _run(QUIET)
    for r, e in zip(readings, exact, strict=True):
        ok = ~np.isnan(e.output_time_s)
        diff = r.output_time_s[ok] - e.output_time_s[ok]
        assert np.all((diff <= 1e-12) & (diff > -res - 1e-12))
        np.testing.assert_allclose(r.output_time_s[ok] / res, np.round(r.output_time_s[ok] / res), atol=1e-6)


def test_tone_wheel_latency_delays_delivery_not_timestamps():
    late, _ = _run({**QUIET, "tone_wheel_latency_s": 2e-3})
    exact, _ = _run(QUIET)
    for k, r in enumerate(late):
        ok = ~np.isnan(r.output_time_s)
        assert np.all(r.output_time_s[ok] <= k * T - 2e-3 + 1e-12)
    cat = lambda rs: np.sort(np.concatenate([r.output_time_s[1] for r in rs])[  # noqa: E731
        ~np.isnan(np.concatenate([r.output_time_s[1] for r in rs]))])
    got, ref = cat(late), cat(exact)
    np.testing.assert_allclose(got, ref[:len(got)], atol=0)


@pytest.mark.parametrize("k", [1, 2, 3])
def test_transport_delay_is_exactly_k_ticks(k):
    delayed, _ = _run({**QUIET, "can_delay_ticks": k, "local_delay_ticks": k, "resolver_latency_s": 1e-4})
    direct, _ = _run({**QUIET, "resolver_latency_s": 1e-4})
    for j in range(k, len(direct)):
        d, r = delayed[j], direct[j - k]
        np.testing.assert_array_equal(d.motor_angle_rad, r.motor_angle_rad)
        np.testing.assert_array_equal(d.motor_time_s, r.motor_time_s)
        np.testing.assert_array_equal(d.drive_torque_time_s, r.drive_torque_time_s)
        np.testing.assert_array_equal(d.shift_shaft_angle_rad, r.shift_shaft_angle_rad)
        np.testing.assert_array_equal(d.output_time_s, r.output_time_s)
        assert np.all(d.motor_time_s == (j - k) * T - 1e-4)
    for j in range(k):  # before the first message the TCU holds the first sample and has no edges
        np.testing.assert_array_equal(delayed[j].motor_time_s, direct[0].motor_time_s)
        assert np.all(np.isnan(delayed[j].output_time_s))


def test_noise_statistics_and_determinism():
    sigma = 2e-3
    sens = {**QUIET, "resolver_bits_per_electrical_rev": 16, "resolver_pole_pairs": 1,
            "resolver_noise_electrical_rad": sigma, "seed": 7}
    readings, w = _run(sens, ticks=2000, w_out=(50.0,) * 4)
    err = np.array([r.motor_angle_rad - 2.5 * w * r.motor_time_s for r in readings])
    q = resolver_step_rad(P.replace(sensors=sens).sensors)
    expected = math.sqrt(sigma**2 + q**2 / 12)
    assert abs(err.mean()) < 4 * expected / math.sqrt(err.size)
    assert err.std() == pytest.approx(expected, rel=0.05)
    # independent streams per simulation, the same for the same seed and simulation id in any batch
    assert abs(np.corrcoef(err[:, 0], err[:, 1])[0, 1]) < 0.1
    again, _ = _run(sens, ticks=50, w_out=(50.0,) * 4)
    np.testing.assert_array_equal(err[:50], [r.motor_angle_rad - 2.5 * w * r.motor_time_s for r in again])
    alone, _ = _run(sens, ticks=50, w_out=(50.0,), sim_ids=np.array([2]))
    np.testing.assert_array_equal(err[:50, 2], [r.motor_angle_rad[0] - 125.0 * r.motor_time_s[0] for r in alone])
    other, _ = _run({**sens, "seed": 8}, ticks=50, w_out=(50.0,) * 4)
    assert not np.array_equal(err[:50], [r.motor_angle_rad - 2.5 * w * r.motor_time_s for r in other])


def test_standard_normal_is_standard():
    z = standard_normal(3, np.arange(100)[:, None], 1, np.arange(1000)[None, :])
    assert abs(z.mean()) < 0.01 and z.std() == pytest.approx(1.0, abs=0.01)
    assert abs(np.mean(z**3)) < 0.03 and np.mean(z**4) == pytest.approx(3.0, abs=0.06)


def test_ideal_mode_is_the_truth_at_the_tick():
    readings, w = _run({"mode": "ideal"})
    for k, r in enumerate(readings):
        np.testing.assert_array_equal(r.motor_time_s, k * T)
        np.testing.assert_allclose(r.motor_angle_rad, 2.5 * w * k * T)
        np.testing.assert_allclose(r.output_angle_rad[:, 0], 0.013 + w * k * T)
        np.testing.assert_allclose(r.output_speed_rad_per_s[:, 0], w)
        np.testing.assert_allclose(r.drive_torque_n_m, 30.0)


def test_torque_estimate_does_not_see_the_plant_gain():
    p = P.replace(sensors={**QUIET}, drive_motor={"true_torque_gain": 0.8})
    sm = SensorModels(p, 1)
    truth = Truth(0.0, np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1), np.zeros(1), np.array([80.0]))
    sm.reset(truth)
    assert sm.read(truth).drive_torque_n_m[0] == pytest.approx(100.0)


def test_bad_sim_ids_are_rejected():
    with pytest.raises(ParameterError, match="sim_ids"):
        SensorModels(P, 2, sim_ids=np.array([0.5, 1.0]))


@pytest.mark.parametrize("ticks", [4, 9])
def test_a_block_longer_than_the_history_reads_as_the_same_samples_tick_by_tick(ticks):
    """observe takes one block of several ticks' samples, more than the inverter's history keeps: the history takes
    its last samples, and the readings after it equal those after the same samples observed a tick at a time."""
    w, n = np.array([60.0, 100.0, 160.0]), 3
    p = P.replace(sensors={"can_delay_ticks": 0})  # the one read shows the inverter's samples, not the reset's
    assert ticks * S > SensorModels(p, n)._keep

    def truth(t: float) -> Truth:
        return Truth(t, 0.013 + w * t, w.copy(), 2.5 * w * t, 2.5 * w, 0.02 * t + np.zeros(n), 30.0 + 100.0 * t * w)

    ts = DT * np.arange(ticks * S)
    steps = StepAngles(ts, 0.013 + w[:, None] * ts, 2.5 * w[:, None] * ts, 30.0 + 100.0 * w[:, None] * ts)
    block, pieces = SensorModels(p, n), SensorModels(p, n)
    for sm in (block, pieces):
        sm.reset(truth(0.0))
    block.observe(steps)
    for k in range(ticks):
        part = slice(k * S, (k + 1) * S)
        pieces.observe(StepAngles(ts[part], steps.output_angle_rad[:, part], steps.motor_angle_rad[:, part],
                                  steps.drive_torque_n_m[:, part]))
    got, want = block.read(truth(ticks * T)), pieces.read(truth(ticks * T))
    t_res = ticks * T - p.sensors.resolver_latency_s
    assert np.abs(got.motor_angle_rad - 2.5 * w * t_res).max() < 1e-3 and not np.isnan(got.output_time_s).all()
    for name, value in vars(want).items():
        assert np.asarray(getattr(got, name)).tobytes() == np.asarray(value).tobytes(), name
