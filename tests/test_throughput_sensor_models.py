"""The sensor models' fast paths (noise streams hashed once and drawn in blocks, the history appended without
shifting, the waiting tone-wheel edges kept flat, quantisation by rint) equal the obvious implementations bit for
bit."""

import math

import numpy as np
import pytest
from helpers import interpolate_held

from nsamt_mj.errors import ParameterError
from nsamt_mj.params import Params
from nsamt_mj.sensor_models import (
    _NO_EDGES,
    NoiseStream,
    SensorModels,
    StepAngles,
    Truth,
    _History,
    _splitmix64,
    _TickNoise,
    quantise,
    standard_normal,
    tone_wheel_pitch_rad,
)


def _reference_normal(seed, sim_ids, channel, counter):
    ids = np.asarray(sim_ids, dtype=np.uint64)
    cnt = np.asarray(counter, dtype=np.uint64)
    with np.errstate(over="ignore"):
        key = _splitmix64(np.uint64(seed) * np.uint64(0x100000001B3) + np.uint64(channel))
        base = _splitmix64(key ^ (ids * np.uint64(0xD1B54A32D192ED03)))
        a = _splitmix64(base + cnt * np.uint64(2))
        b = _splitmix64(base + cnt * np.uint64(2) + np.uint64(1))
    u1 = ((a >> np.uint64(11)).astype(np.float64) + 0.5) / 2.0**53
    u2 = (b >> np.uint64(11)).astype(np.float64) / 2.0**53
    return np.sqrt(-2.0 * np.log(u1)) * np.cos(2.0 * math.pi * u2)


class _ShiftingHistory:
    """The history as a window shifted by every append."""

    def __init__(self, nsim, keep):
        self.times = np.full(keep, -np.inf)
        self.values = np.zeros((nsim, keep))

    def append(self, times, values):
        n = len(times)
        if n >= len(self.times):
            self.times[:] = times[-len(self.times):]
            self.values[:] = values[:, -len(self.times):]
            return
        self.times[:-n] = self.times[n:]
        self.values[:, :-n] = self.values[:, n:]
        self.times[-n:] = times
        self.values[:, -n:] = values


def test_a_noise_stream_draws_standard_normal_bit_for_bit():
    ids = np.array([0, 7, 123456789, 2**40])
    for seed, channel in ((0, 1), (12345, 3), (2**62, 4)):
        stream = NoiseStream(seed, ids, channel)
        for k in (0, 1, 999, 2**33):
            np.testing.assert_array_equal(stream.draw(k), _reference_normal(seed, ids, channel, k))
            np.testing.assert_array_equal(standard_normal(seed, ids, channel, k), stream.draw(k))
    grid = NoiseStream(5, ids[:, None], 2).draw(np.arange(10)[None, :])
    np.testing.assert_array_equal(grid, _reference_normal(5, ids[:, None], 2, np.arange(10)[None, :]))


def test_the_history_keeps_the_last_samples_as_a_shifted_window_would():
    rng = np.random.default_rng(1)
    nsim, keep = 3, 11
    fast, slow = _History(2, nsim, keep), [_ShiftingHistory(nsim, keep) for _ in range(2)]
    t = 0.0
    fast.append(np.arange(-keep + 1, 1) * 1e-3, np.zeros((nsim, keep)), np.zeros((nsim, keep)))
    for h in slow:  # filled, as after SensorModels.reset
        h.append(np.arange(-keep + 1, 1) * 1e-3, np.zeros((nsim, keep)))
    # Appends of up to and of more than keep samples (12, 30: only their last keep are kept); the last 5 * keep are
    # single samples pushed in a row: the buffer fills by pushes alone and moves back.
    sizes = [1, 5, 1, 1, 10, 3, 11, 11, 1, 7, 7, 7, 2, 1, 1, 1, 9, 12, 30] * 3
    for i, n in enumerate(sizes + [1] * (5 * keep)):
        times = t + np.arange(1, n + 1) * 1e-3
        t = float(times[-1])
        values = rng.normal(size=(2, nsim, n))
        if n == 1 and (i % 2 or i >= len(sizes)):
            fast.push(t, values[:, :, 0])
        else:
            fast.append(times, *values)
        for h, v in zip(slow, values, strict=True):
            h.append(times, v)
        for c, h in enumerate(slow):
            np.testing.assert_array_equal(fast.times, h.times)
            np.testing.assert_array_equal(fast.values[c], h.values)
        for q in (t - 0.02, t - 4.5e-3, t - 1e-3, t, t + 1.0):
            got = fast.at(q)
            for c, h in enumerate(slow):
                np.testing.assert_array_equal(got[c], interpolate_held(h.times, h.values, q))


@pytest.mark.parametrize("ids", [[4], [0, 3, 7, 2**40]])
def test_tick_noise_drawn_in_blocks_is_the_streams_draw_bit_for_bit(ids):
    ids = np.array(ids, np.uint64)
    channels = (1, 3, 2)
    streams = [NoiseStream(11, ids, c) for c in channels]
    block = _TickNoise(11, ids, channels, block=16)
    for k in [*range(40), 0, 1, 100]:  # in order, then a restart and a jump
        got = block.at(k)
        for row, stream in zip(got, streams, strict=True):
            np.testing.assert_array_equal(row, stream.draw(k))
    ahead = _TickNoise(11, ids, channels, block=16)
    ahead.draw_ahead(50)  # one draw for a run of 50 ticks: none in it, and after it blocks again
    drawn = ahead._values
    for i, k in enumerate([*range(50), 50, 70, 3]):
        got = ahead.at(k)
        if i < 50:
            assert ahead._values is drawn, k
        for row, stream in zip(got, streams, strict=True):
            np.testing.assert_array_equal(row, stream.draw(k))


def test_quantise_rounds_as_np_round_does():
    rng = np.random.default_rng(2)
    step = 2 * math.pi / 2**14
    values = np.concatenate([rng.normal(scale=50.0, size=2000), (np.arange(-40, 40) + 0.5) * step,
                             np.arange(-40, 40) * step, [0.0, -0.0, 1e-300, -1e-300]])
    got, want = quantise(values, step), np.round(values / step) * step
    np.testing.assert_array_equal(got.view(np.uint64), want.view(np.uint64))


class _PerSimulationEdges:
    """The waiting edges as one list per simulation, each kept in time order by a stable sort."""

    def __init__(self, nsim):
        self.rows = [[] for _ in range(nsim)]

    def add(self, sims, times, angles):
        for s, t, a in zip(sims, times, angles, strict=True):
            self.rows[s].append((t, a))
        self.rows = [sorted(r, key=lambda e: e[0]) for r in self.rows]

    def take(self, time_s):
        out = [[e for e in r if e[0] <= time_s] for r in self.rows]
        self.rows = [[e for e in r if not e[0] <= time_s] for r in self.rows]
        width = max(1, max(len(r) for r in out))
        t = np.full((len(out), width), np.nan)
        a = np.full((len(out), width), np.nan)
        for i, r in enumerate(out):
            for j, (te, ae) in enumerate(r):
                t[i, j], a[i, j] = te, ae
        return t, a


def test_waiting_edges_are_delivered_as_per_simulation_sorted_lists_would():
    rng = np.random.default_rng(3)
    nsim = 5
    fast, slow = _NO_EDGES, _PerSimulationEdges(nsim)
    for tick in range(200):
        m = int(rng.integers(0, 12))
        sims = np.sort(rng.integers(0, nsim, m))
        # times around the tick, some late (a slow shaft's tooth error), some equal (ties keep their order)
        times = np.round(tick * 1e-3 + rng.normal(scale=1e-3, size=m), 4)
        angles = rng.normal(size=m)
        if m:
            fast = fast.add(sims, np.stack([times, angles]))
            slow.add(sims, times, angles)
        delivered, fast = fast.split(tick * 1e-3 - 0.5e-3)
        got, want = delivered.dense(nsim), slow.take(tick * 1e-3 - 0.5e-3)
        for g, w in zip(got, want, strict=True):
            np.testing.assert_array_equal(g, w)


def _reference_edges(last, last_t, times, angles, pitch, tooth_error, res):
    """The tick's edges as found on the (nsim, S) arrays with a shifted copy of the samples."""
    prev = np.concatenate([last[:, None], angles[:, :-1]], axis=1)
    t_prev = np.concatenate([[last_t], times[:-1]])
    k0, k1 = np.floor(prev / pitch), np.floor(angles / pitch)
    sims, steps = np.nonzero(k0 != k1)
    forward = k1[sims, steps] > k0[sims, steps]
    tooth = np.where(forward, k0[sims, steps] + 1, k0[sims, steps])
    edge_angle = tooth * pitch
    a0, a1 = prev[sims, steps], angles[sims, steps]
    ta, tb = t_prev[steps], times[steps]
    frac = (edge_angle - a0) / (a1 - a0)
    speed = (a1 - a0) / (tb - ta)
    err = tooth_error[sims, np.mod(tooth, tooth_error.shape[1]).astype(int)]
    t_edge = np.floor((ta + frac * (tb - ta) + err / speed) / res + 1e-9) * res
    return sims, t_edge, edge_angle


def test_tone_wheel_edges_are_found_as_on_shifted_sample_arrays():
    p = Params()
    dt, s = p.simulation.timestep_s, p.simulation.substeps
    pitch = tone_wheel_pitch_rad(p.sensors)
    rng = np.random.default_rng(4)
    nsim = 8
    sm = SensorModels(p, nsim)
    z = np.zeros(nsim)
    start = np.array([-0.0, 0.0, 3 * pitch, -2 * pitch, 0.5, 1.0, -1.0, -0.0])
    sm.reset(Truth(0.0, start, z, z, z, z, z))
    last, last_t = start.copy(), 0.0
    for tick in range(25):
        times = tick * s * dt + dt * np.arange(1, s + 1)
        j = np.arange(1, s + 1) + tick * s
        angles = np.stack([
            start[0] + 0 * j * dt,                                   # standing at -0.0
            120.0 * j * dt,                                          # forward, about one edge per tick
            start[2] - 90.0 * j * dt,                                # backward
            start[3] + 2e-3 * np.sin(0.3 * j),                       # shaking around an edge
            np.round(start[4] + 4000.0 * j * dt, 1) + 0 * j,         # several teeth in one step, held values
            start[5] + np.cumsum(rng.normal(scale=0.05, size=s)) + 0.05 * tick,  # random walk
            np.floor((start[6] + 60.0 * j * dt) / pitch) * pitch,    # exactly on tooth angles
            start[7] - 30.0 * j * dt,                                # backward from -0.0: the tooth -0.0
        ])
        want = _reference_edges(last, last_t, times, angles, pitch, sm._tooth_error,
                                p.sensors.tone_wheel_timer_resolution_s)
        order = np.lexsort((want[1], want[0]))
        sm.observe(StepAngles(times, angles, np.zeros((nsim, s)), np.zeros((nsim, s))))
        got, sm._edges = sm._edges.split(np.inf)
        for g, w in zip((got.sims, *got.values), want, strict=True):
            np.testing.assert_array_equal(np.asarray(g).view(np.uint64), np.asarray(w)[order].view(np.uint64))
        last, last_t = angles[:, -1], float(times[-1])


@pytest.mark.parametrize("latency_s", [0.0, 1e-4, 3.3e-4, 2.5e-3])
@pytest.mark.parametrize("first_step", [0, 1])
def test_the_inverter_reads_its_formulas_on_every_sample(latency_s, first_step):
    """The resolver angle and torque estimate: the exact samples (every step's and every tick's truth) interpolated
    resolver_latency_s back, noise of their channels' streams, quantised / divided by the plant's gain; the history
    keeping only the samples a read can use changes no bit. The steps' samples at their starts (as the closed loop
    gives them) or at their ends (the last one at the next read's time)."""
    p = Params().replace(sensors={"resolver_latency_s": latency_s, "can_delay_ticks": 0, "seed": 9},
                         drive_motor={"true_torque_gain": 0.9})
    dt, s, period = p.simulation.timestep_s, p.simulation.substeps, p.simulation.control_period_s
    nsim = 3
    ids = np.array([5, 0, 17])
    sm = SensorModels(p, nsim, sim_ids=ids)
    w = np.array([300.0, -120.0, 40.0])

    def motor(t):
        return w[:, None] * t + 0.3 * np.sin(200.0 * t + np.arange(nsim)[:, None])

    def torque(t):
        return 50.0 * np.cos(90.0 * t + np.arange(nsim)[:, None])

    z = np.zeros(nsim)
    sm.reset(Truth(0.0, z, z, motor(np.zeros(1))[:, 0], w.copy(), z, torque(np.zeros(1))[:, 0]))
    all_t, all_m, all_q = [], [], []
    for k in range(12):
        t = k * period
        now = np.array([t])
        truth = Truth(t, z, z, motor(now)[:, 0], w.copy(), z, torque(now)[:, 0])
        all_t.append(now)
        all_m.append(motor(now))
        all_q.append(torque(now))
        r = sm.read(truth)
        times = np.concatenate(all_t)
        t_res = t - latency_s
        if k >= 4:
            m_ref = interpolate_held(times, np.concatenate(all_m, axis=1), t_res)
            q_ref = interpolate_held(times, np.concatenate(all_q, axis=1), t_res)
            sp = p.sensors
            theta = quantise(m_ref + sp.resolver_noise_electrical_rad / sp.resolver_pole_pairs
                             * standard_normal(sp.seed, ids, 1, k), sp.resolver_step_rad)
            tq = q_ref / 0.9 + sp.torque_estimate_noise_n_m * standard_normal(sp.seed, ids, 2, k)
            np.testing.assert_array_equal(r.motor_angle_rad, theta)
            np.testing.assert_array_equal(r.drive_torque_n_m, tq)
            np.testing.assert_array_equal(r.motor_time_s, np.full(nsim, t_res))
        ts = t + dt * np.arange(first_step, s + first_step)
        if first_step:
            ts[-1] = (k + 1) * period  # the next read's time exactly, not an ulp after it
        sm.observe(StepAngles(ts, np.zeros((nsim, s)), motor(ts), torque(ts)))
        all_t.append(ts)
        all_m.append(motor(ts))
        all_q.append(torque(ts))


def test_a_read_before_the_samples_it_follows_is_refused():
    P = Params()
    nsim, dt = 2, P.simulation.timestep_s
    z = np.zeros(nsim)
    sm = SensorModels(P, nsim)
    sm.reset(Truth(0.0, z, z, z, z, z, z))
    sm.read(Truth(0.0, z, z, z, z, z, z))
    ts = dt * np.arange(1, P.simulation.substeps + 1)
    sm.observe(StepAngles(ts, np.zeros((nsim, len(ts))), np.zeros((nsim, len(ts))), np.zeros((nsim, len(ts)))))
    with pytest.raises(ParameterError, match="before the last observed sample"):
        sm.read(Truth(float(ts[-3]), z, z, z, z, z, z))
    sm.read(Truth(float(np.nextafter(ts[-1], 0.0)), z, z, z, z, z, z))  # an ulp early is the same tick


@pytest.mark.parametrize("nsim", [0, -1, 2.0])
def test_a_batch_of_no_simulations_is_refused(nsim):
    with pytest.raises(ParameterError, match="nsim"):
        SensorModels(Params(), nsim)
