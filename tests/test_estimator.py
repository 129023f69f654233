"""The state estimator converges on a known trajectory; its filter equals filterpy's on one simulation."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
from filterpy.common import Q_continuous_white_noise
from filterpy.kalman import KalmanFilter

from nsamt_mj import driveline
from nsamt_mj.controllers.estimator import DrivelineEstimator, KinematicFilter, white_jerk_covariance
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import Params
from nsamt_mj.sensor_models import SensorModels, StepAngles, Truth

P = Params()
J_IN, J_OUT = driveline.input_inertia_kg_m2(P), driveline.output_inertia_kg_m2(P)


def _trajectory(p: Params, *, ticks: int, lag_scale: float = 1.0, gain: float = 1.0, load_step_n_m: float = 100.0,
                w_out=(60.0, 100.0, 160.0), free: bool = False):
    """A first-order-lag motor under a ±200 N·m square wave and a decelerating output shaft (road load 20 N·m,
    +load_step at 0.1 s), stepped exactly, through the sensor models into the estimator: per-tick errors.
    ``free``: the TCU tells the estimator the motor turns free (it fits the torque gain)."""
    dt, s_steps, period = p.simulation.timestep_s, p.simulation.substeps, p.simulation.control_period_s
    tau = p.drive_motor.torque_time_constant_s * lag_scale
    n = len(w_out)
    w_o = np.array(w_out, float)
    th_o = np.full(n, 0.3)
    w_m, th_m, torque = 2.5 * w_o, np.full(n, 1.0), np.zeros(n)
    sm = SensorModels(p.replace(drive_motor={"true_torque_gain": gain}), n)
    est = DrivelineEstimator(p, n, initial_output_speed_rad_per_s=w_o + 3.0, initial_motor_speed_rad_per_s=w_m - 5.0)

    def truth(t: float) -> Truth:
        return Truth(t, th_o.copy(), w_o.copy(), th_m.copy(), w_m.copy(), np.zeros(n), gain * torque)

    sm.reset(truth(0.0))
    est.set_motor_free(np.full(n, free))
    rows = []
    for k in range(ticks):
        t = k * period
        est.step(sm.read(truth(t)))
        e = est.at(t)
        load = 20.0 + (load_step_n_m if t >= 0.1 else 0.0)
        rel = e.relative(1.5, J_IN)
        rows.append({"t": t, "theta_m": e.motor[:, 0] - th_m, "omega_m": e.motor[:, 1] - w_m,
                     "theta_o": e.output[:, 0] - th_o, "omega_o": e.output[:, 1] - w_o,
                     "d_theta": rel.delta_theta_rad - (th_o - th_m / 1.5), "d_theta_std": rel.delta_theta_std_rad,
                     "road": e.road_load_n_m() - load, "lag": est.torque_lag_s.copy(),
                     "gain": est.torque_gain.copy()})
        demand = np.full(n, 200.0 * math.copysign(1.0, math.sin(2 * math.pi * t / 0.04)))
        est.command(t, demand)
        ts, o, m, q = [], [], [], []
        for j in range(s_steps):
            ts.append(t + j * dt)
            o.append(th_o.copy())
            m.append(th_m.copy())
            q.append(gain * torque)
            torque = demand + (torque - demand) * math.exp(-dt / tau)
            w_m = w_m + gain * torque / J_IN * dt
            th_m = th_m + w_m * dt
            w_o = w_o - load / J_OUT * dt
            th_o = th_o + w_o * dt
        sm.observe(StepAngles(np.array(ts), np.array(o).T, np.array(m).T, np.array(q).T))
    return {key: np.array([r[key] for r in rows]) for key in rows[0]}


def test_converges_with_realistic_sensors():
    err = _trajectory(P, ticks=200)
    late = slice(30, None)  # after 30 ms from a prior 5 rad/s (motor) and 3 rad/s (output) off
    assert np.abs(err["omega_o"][late]).max() < 0.3
    assert np.abs(err["omega_m"][late]).max() < 2.0
    assert np.sqrt(np.mean(err["omega_m"][late] ** 2)) < 0.5
    assert np.abs(err["d_theta"][late]).max() < 2e-3  # 4 % of the 0.056 rad half window
    # the reported uncertainty is honest: the Δθ error stays within 4σ
    assert np.all(np.abs(err["d_theta"][late]) < 4 * err["d_theta_std"][late] + 2e-4)
    # road load from the output shaft's deceleration: the +100 N·m step at 0.1 s is seen within 40 ms
    road = err["road"][140:]
    assert abs(road.mean()) < 10.0


def test_converges_with_the_plant_off_nominal():
    err = _trajectory(P, ticks=200, lag_scale=2.0, gain=0.95)
    late = slice(30, None)
    assert np.sqrt(np.mean(err["omega_m"][late] ** 2)) < 0.8
    assert np.abs(err["d_theta"][late]).max() < 3e-3


def test_ideal_sensors_give_the_state():
    err = _trajectory(P.replace(sensors={"mode": "ideal"}), ticks=100)
    for key in ("theta_m", "omega_m", "theta_o", "omega_o"):
        assert np.abs(err[key][5:]).max() < 1e-6, key


def test_white_jerk_covariance_is_filterpys():
    for h in (1e-4, 1e-3, 0.02):
        np.testing.assert_allclose(white_jerk_covariance(np.array(h), 3.0),
                                   Q_continuous_white_noise(dim=3, dt=h, spectral_density=3.0), rtol=1e-12)


def test_batch_filter_equals_filterpy_on_one_simulation():
    rng = np.random.default_rng(1)
    q, r = 5e3, 1e-6
    x0, p0 = np.array([0.1, 20.0, 0.0]), np.diag([1e-4, 4.0, 100.0])
    ours = KinematicFilter(2, q, np.stack([x0, x0]), p0, np.zeros(2))
    ref = KalmanFilter(dim_x=3, dim_z=1)
    ref.x, ref.P, ref.R, ref.H = x0.copy(), p0.copy(), np.array([[r]]), np.array([[1.0, 0.0, 0.0]])
    t = 0.0
    for _ in range(50):
        h = rng.uniform(2e-4, 2e-3)
        t += h
        z = 0.1 + 20.0 * t - 3.0 * t * t + rng.normal(0, 1e-3)
        ref.F = np.array([[1, h, h * h / 2], [0, 1, h], [0, 0, 1]])
        ref.Q = Q_continuous_white_noise(dim=3, dt=h, spectral_density=q)
        ref.predict()
        ref.update(np.array([z]))
        ours.predict(np.full(2, t), np.array([True, False]))
        ours.update(0, np.array([z, 0.0]), r, np.array([True, False]))
        np.testing.assert_allclose(ours.x[0], ref.x, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(ours.p[0], ref.P, rtol=1e-7, atol=1e-15)
    np.testing.assert_array_equal(ours.x[1], x0)  # masked out: untouched


def test_at_does_not_change_the_filters():
    err_a = _trajectory(P, ticks=40)
    err_b = _trajectory(P, ticks=40)
    for key in err_a:
        np.testing.assert_array_equal(err_a[key], err_b[key])
    with pytest.raises(Exception, match="before the first step"):
        DrivelineEstimator(P, 1).at(0.0)


@pytest.mark.parametrize("lag_scale", [0.5, 1.0, 2.0, 3.0])
def test_fits_how_late_the_motor_runs(lag_scale):
    """The inverter's delivered-torque reports against the demands sent give the real lag within 10 %."""
    err = _trajectory(P, ticks=120, lag_scale=lag_scale, gain=0.95)
    np.testing.assert_allclose(err["lag"][-1], lag_scale * P.drive_motor.torque_time_constant_s, rtol=0.1)


@pytest.mark.parametrize(("gain", "lag_scale"), [(0.8, 1.0), (1.0, 1.0), (1.2, 1.0), (0.8, 3.0), (1.2, 2.0)])
def test_fits_the_motors_torque_gain(gain, lag_scale):
    """The inverter reports the torque of the nominal torque constant; the resolver's angles against it give the
    real gain within 2 % in 20 ms (a 200 N·m square wave), and the motor's speed estimate stays as good as with
    the nominal gain."""
    err = _trajectory(P, ticks=60, lag_scale=lag_scale, gain=gain, free=True)
    np.testing.assert_allclose(err["gain"][20:], gain, rtol=0.02)
    assert np.sqrt(np.mean(err["omega_m"][30:] ** 2)) < 0.6


def test_no_gain_fit_in_gear():
    """Where the TCU has not said the motor is free (the vehicle on it), the gain stays at its prior 1."""
    err = _trajectory(P, ticks=40, gain=0.8)
    np.testing.assert_array_equal(err["gain"], 1.0)


def _reference_propagate(q: float, x: np.ndarray, p: np.ndarray, h: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The filter's prediction written plainly: F and Q element by element, P = F P Fᵀ + Q with a transposed view."""
    n = len(h)
    f = np.zeros((n, 3, 3))
    f[:, 0, 0] = f[:, 1, 1] = f[:, 2, 2] = 1.0
    f[:, 0, 1] = f[:, 1, 2] = h
    f[:, 0, 2] = 0.5 * h * h
    c = np.zeros((n, 3, 3))
    c[:, 0, 0] = h**5 / 20
    c[:, 0, 1] = c[:, 1, 0] = h**4 / 8
    c[:, 0, 2] = c[:, 2, 0] = h**3 / 6
    c[:, 1, 1] = h**3 / 3
    c[:, 1, 2] = c[:, 2, 1] = h**2 / 2
    c[:, 2, 2] = h
    return np.einsum("nij,nj->ni", f, x), f @ p @ np.swapaxes(f, 1, 2) + q * c


def _random_filter(rng: np.random.Generator, n: int) -> KinematicFilter:
    a = rng.standard_normal((n, 3, 3)) * 10.0 ** rng.uniform(-4, 2, (n, 3, 1))
    x = rng.standard_normal((n, 3)) * 10.0 ** rng.uniform(-2, 3, (n, 3))
    return KinematicFilter(n, 2e7, x, a @ a.swapaxes(1, 2), np.zeros(n))


@pytest.mark.parametrize("n", [1, 7, 64, 128])
def test_prediction_is_bit_for_bit_the_plain_formula(n):
    """The filter builds F, Fᵀ and Q with fewer array operations; the numbers stay those of the plain formula."""
    rng = np.random.default_rng(n)
    for _ in range(20):
        kf = _random_filter(rng, n)
        h = rng.uniform(0.0, 2e-3, n)
        h[::5] = 0.0
        h[1::5] = h[2::5] = rng.uniform(0.0, 2e-3)  # a step several filters share
        want_x, want_p = _reference_propagate(kf.q, kf.x, kf.p, h)
        got_x, got_p = kf.propagate(kf.x, kf.p, h)
        assert np.array_equal(got_x, want_x) and np.array_equal(got_p, want_p)


def test_filters_batched_together_are_bit_for_bit_the_separate_ones():
    """The estimator runs the motor's and the output's filters as one batch (each its own density, the motor's
    input only on its rows, masks per row); each row is the number its own filter would have."""
    rng = np.random.default_rng(8)
    n = 9
    a, b = _random_filter(rng, n), _random_filter(rng, n)
    b.q = 2e4
    both = KinematicFilter(2 * n, np.repeat([a.q, b.q], n), np.concatenate([a.x, b.x]), np.concatenate([a.p, b.p]),
                           np.zeros(2 * n))
    for k in range(12):
        t_a, t_b = 1e-3 * (k + 1), 1e-3 * k + rng.uniform(0, 1e-3, n)
        inc = rng.standard_normal((n, 3)) * 1e-3
        m_b = rng.uniform(size=n) < 0.6
        z_a, z_b = a.x[:, 0] + rng.standard_normal(n), b.x[:, 0] + rng.standard_normal(n)
        v_b = rng.uniform(1e-8, 1e-4, n)
        a.predict(np.full(n, t_a), None, inc)
        a.update(0, z_a, 1e-6, None)
        b.predict(np.where(m_b, t_b, b.t), m_b)
        b.update(0, np.where(m_b, z_b, 0.0), v_b, m_b)
        mask = np.concatenate([np.ones(n, bool), m_b])
        both.predict(np.concatenate([np.full(n, t_a), np.where(m_b, t_b, both.t[n:])]), mask, inc)
        both.update(0, np.concatenate([z_a, np.where(m_b, z_b, 0.0)]), np.concatenate([np.full(n, 1e-6), v_b]), mask)
        for got, want in ((both.x, (a.x, b.x)), (both.p, (a.p, b.p)), (both.t, (a.t, b.t))):
            assert np.array_equal(got, np.concatenate(want))


def test_update_is_bit_for_bit_the_plain_joseph_form():
    rng = np.random.default_rng(5)
    for n in (1, 9, 64):
        for row in (0, 1):
            kf = _random_filter(rng, n)
            x0, p0 = kf.x.copy(), kf.p.copy()
            z = x0[:, row] + rng.standard_normal(n)
            var = rng.uniform(1e-9, 1e-3, n)
            mask = rng.uniform(size=n) < 0.7
            s = p0[:, row, row] + var
            k = p0[:, :, row] / s[:, None]
            innov = np.where(mask, z - x0[:, row], 0.0)
            kh = np.zeros_like(p0)
            kh[:, :, row] = k
            a = np.eye(3) - kh
            want_p = a @ p0 @ np.swapaxes(a, 1, 2) + np.einsum("ni,nj->nij", k, k) * var[:, None, None]
            kf.update(row, z, var, mask)
            assert np.array_equal(kf.x, x0 + np.where(mask[:, None], k * innov[:, None], 0.0))
            assert np.array_equal(kf.p, np.where(mask[:, None, None], want_p, p0))
            every = KinematicFilter(n, 2e7, x0, p0, np.zeros(n))
            every.update(row, z, var, None)
            assert np.array_equal(every.x, x0 + k * (z - x0[:, row])[:, None]) and np.array_equal(every.p, want_p)


def test_a_masked_update_takes_one_measurement_or_variance_for_all():
    """update with a mask takes a scalar z and a scalar or (1,) variance as one for every filter, the same
    numbers as those values given per filter."""
    rng = np.random.default_rng(6)
    n = 4
    mask = np.array([False, True, False, True])
    for z, var in ((0.5, 1e-6), (0.5, np.array([1e-6])), (np.full(n, 0.5), np.array([1e-6]))):
        kf = _random_filter(rng, n)
        full = KinematicFilter(n, 2e7, kf.x, kf.p, kf.t)
        kf.update(0, z, var, mask)
        full.update(0, np.full(n, 0.5), np.full(n, 1e-6), mask)
        assert kf.x.tobytes() == full.x.tobytes() and kf.p.tobytes() == full.p.tobytes()


def _plain_masked_predict(kf: KinematicFilter, time_s: np.ndarray, mask: np.ndarray,
                          input_increment: np.ndarray | None = None) -> tuple[np.ndarray, ...]:
    """The masked prediction written plainly: every row propagated, the known input added to the first rows
    (``input_increment`` (m, 3)), the rows outside the mask kept."""
    h = np.where(mask, np.maximum(time_s - kf.t, 0.0), 0.0)
    x, p = _reference_propagate(kf.q, kf.x, kf.p, h)
    if input_increment is not None:
        x[:len(input_increment)] += input_increment
    return (np.where(mask[:, None], x, kf.x), np.where(mask[:, None, None], p, kf.p),
            np.where(mask, np.maximum(time_s, kf.t), kf.t))


def test_masked_prediction_computes_only_its_rows_bit_for_bit():
    """predict with a mask gathers the rows it selects, and the known input's rows among them (an input of the
    first m filters, m from none to all); their numbers are those of propagating every row."""
    rng = np.random.default_rng(3)
    for n in (1, 5, 64):
        for trial in range(10):
            kf = _random_filter(rng, n)
            kf.t = rng.uniform(0.0, 1e-3, n)
            time_s = rng.uniform(0.0, 2e-3, n)
            mask = rng.uniform(size=n) < 0.4
            inc = None if trial == 0 else rng.standard_normal((int(rng.integers(0, n + 1)), 3)) * 1e-3
            want = _plain_masked_predict(kf, time_s, mask, inc)
            kf.predict(time_s, mask, inc)
            for got, w in zip((kf.x, kf.p, kf.t), want, strict=True):
                assert got.tobytes() == w.tobytes()


def _plain_torque_integrals(est: DrivelineEstimator, t_a: float, t_b: float, torque_a: np.ndarray):
    """The torque integrals written plainly (∫∫ with d·h²/2 taken left to right)."""
    first, second, torque = np.zeros(est.nsim), np.zeros(est.nsim), torque_a.copy()
    for demand, t, seg in est._segments(t_a, t_b):
        tau = est.torque_lag_s
        e = np.exp(-seg / tau)
        gap = torque - demand
        int1 = demand * seg + gap * tau * (1 - e)
        int2 = demand * seg**2 / 2 + gap * tau * (seg - tau * (1 - e))
        second += int2 + int1 * (t_b - (t + seg))
        first += int1
        torque = demand + gap * e
    return first, second, torque


def test_torque_integrals_are_bit_for_bit_the_plain_formula():
    rng = np.random.default_rng(4)
    n = 16
    est = DrivelineEstimator(P, n)
    est.torque_lag_s = rng.uniform(0.5e-3, 20e-3, n)
    for k in range(12):
        est.command(1e-3 * k, rng.uniform(-250.0, 250.0, n) * (rng.uniform(size=n) < 0.8))
    for _ in range(30):
        t_a = rng.uniform(0.0, 10e-3)
        t_b = t_a + rng.uniform(1e-5, 3e-3)
        torque_a = rng.uniform(-250.0, 250.0, n)
        want = _plain_torque_integrals(est, t_a, t_b, torque_a)
        got = est._torque_integrals(t_a, t_b, torque_a)
        assert all(np.array_equal(g, w) for g, w in zip(got, want, strict=True))


def _readings(n: int, ticks: int, p: Params = P) -> list:
    """The sensor models' readings of n motors under a square-wave torque and decelerating output shafts of
    different speeds (so the simulations get their tone-wheel edges at different times, one or two a tick)."""
    dt, s_steps, period = p.simulation.timestep_s, p.simulation.substeps, p.simulation.control_period_s
    tau = p.drive_motor.torque_time_constant_s
    w_o = np.linspace(40.0, 190.0, n)
    th_o, w_m, th_m, torque = np.full(n, 0.3), 2.5 * w_o, np.full(n, 1.0), np.zeros(n)
    sm = SensorModels(p, n)

    def truth(t: float) -> Truth:
        return Truth(t, th_o.copy(), w_o.copy(), th_m.copy(), w_m.copy(), np.zeros(n), torque.copy())

    sm.reset(truth(0.0))
    out = []
    for k in range(ticks):
        t = k * period
        out.append(sm.read(truth(t)))
        demand = np.full(n, 200.0 * math.copysign(1.0, math.sin(2 * math.pi * t / 0.02))) * np.linspace(0.5, 1, n)
        ts, o, m, q = [], [], [], []
        for j in range(s_steps):
            ts.append(t + j * dt)
            o.append(th_o.copy())
            m.append(th_m.copy())
            q.append(torque.copy())
            torque = demand + (torque - demand) * math.exp(-dt / tau)
            w_m = w_m + torque / J_IN * dt
            th_m = th_m + w_m * dt
            w_o = w_o - 30.0 / J_OUT * dt
            th_o = th_o + w_o * dt
        sm.observe(StepAngles(np.array(ts), np.array(o).T, np.array(m).T, np.array(q).T))
    return out


def _one(r, i: int):
    """The readings of simulation i alone."""
    values = {name: (v if np.ndim(v) == 0 or v is None else v[i:i + 1]) for name, v in vars(r).items()}
    return type(r)(**values)


@pytest.mark.parametrize("sensors", [{}, {"mode": "ideal"}, {"can_delay_ticks": 2, "local_delay_ticks": 1}],
                         ids=["realistic", "ideal", "delayed"])
def test_each_simulations_estimate_is_bit_for_bit_its_own_estimators(sensors):
    """The estimator computes only the filters a tick's samples reach, gathered by row: each simulation's
    numbers are those of an estimator of that simulation alone, with realistic sensors, with ideal ones (which
    add the speed updates) and with the inverter's and the TCU's own inputs late."""
    n = 6
    p = P.replace(sensors=sensors)
    readings = _readings(n, 60, p)
    if p.sensors.mode != "ideal":
        assert any(np.count_nonzero(~np.isnan(r.output_time_s[:, -1])) not in (0, n) for r in readings)
    free = np.arange(n) % 2 == 0
    batch = DrivelineEstimator(p, n, initial_output_speed_rad_per_s=np.linspace(40.0, 190.0, n))
    alone = [DrivelineEstimator(p, 1, initial_output_speed_rad_per_s=np.linspace(40.0, 190.0, n)[i:i + 1])
             for i in range(n)]
    for k, r in enumerate(readings):
        batch.set_motor_free(free)
        batch.step(r)
        e = batch.at(r.time_s)
        demand = np.full(n, 150.0 * math.copysign(1.0, math.sin(2 * math.pi * k / 13)))
        batch.command(r.time_s, demand)
        for i, one in enumerate(alone):
            one.set_motor_free(free[i:i + 1])
            one.step(_one(r, i))
            e1 = one.at(r.time_s)
            one.command(r.time_s, demand[i:i + 1])
            for got, want in ((e.motor[i], e1.motor[0]), (e.output[i], e1.output[0]),
                              (e.motor_cov[i], e1.motor_cov[0]), (e.output_cov[i], e1.output_cov[0]),
                              (e.drive_torque_n_m[i], e1.drive_torque_n_m[0]),
                              (batch.torque_lag_s[i], one.torque_lag_s[0]),
                              (batch.torque_gain[i], one.torque_gain[0])):
                assert np.asarray(got).tobytes() == np.asarray(want).tobytes(), (k, i)


@pytest.mark.parametrize("motor_time_s", [[0.0, -1e-4, 0.0], [0.0, np.nan, 0.0]], ids=["unequal", "NaN"])
def test_readings_whose_simulations_have_their_own_resolver_times_are_refused(motor_time_s):
    """The motor's filters share one covariance because the batch shares one resolver clock: readings that give
    the simulations different resolver sample times are an error naming the field, not a silent wrong estimate."""
    r = _readings(3, 1)[0]
    est = DrivelineEstimator(P, 3, initial_output_speed_rad_per_s=np.full(3, 50.0))
    with pytest.raises(ParameterError, match="motor_time_s"):
        est.step(dataclasses.replace(r, motor_time_s=np.asarray(motor_time_s)))
