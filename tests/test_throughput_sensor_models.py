"""The sensor models' fast paths (noise streams hashed once, the history appended without shifting) equal the
obvious implementations bit for bit."""

import math

import numpy as np

from nsamt_mj.sensor_models import NoiseStream, _History, _splitmix64, standard_normal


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
    fast, slow = _History(nsim, keep), _ShiftingHistory(nsim, keep)
    t = 0.0
    for h in (fast, slow):  # filled, as after SensorModels.reset
        h.append(np.arange(-keep + 1, 1) * 1e-3, np.zeros((nsim, keep)))
    for n in [1, 5, 1, 1, 10, 3, 11, 12, 1, 7, 7, 7, 2, 1, 1, 1, 9] * 3:
        times = t + np.arange(1, n + 1) * 1e-3
        t = float(times[-1])
        values = rng.normal(size=(nsim, n))
        fast.append(times, values)
        slow.append(times, values)
        np.testing.assert_array_equal(fast.times, slow.times)
        np.testing.assert_array_equal(fast.values, slow.values)
        for q in (t - 0.02, t - 4.5e-3, t - 1e-3, t, t + 1.0):
            j = int(np.searchsorted(slow.times, q, side="right"))
            if 0 < j < keep:
                t0, t1 = slow.times[j - 1], slow.times[j]
                w = 0.0 if t1 <= t0 else (q - t0) / (t1 - t0)
                want = slow.values[:, j - 1] + w * (slow.values[:, j] - slow.values[:, j - 1])
            else:
                want = slow.values[:, min(max(j, 1), keep) - 1] if j > 0 else slow.values[:, 0]
            np.testing.assert_array_equal(fast.at(q), want)
