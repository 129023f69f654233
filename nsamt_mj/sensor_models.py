r"""Sensor models between MuJoCo's exact sensors and the controllers: what a TCU actually receives.

MuJoCo's joint sensors give the exact angles at every physics step. A TCU sees less, later and with timestamps:

- **drive-motor resolver** (in the inverter): the mechanical angle sampled ``resolver_latency_s`` before the
  message, with noise, quantised to :math:`q = 2\pi / (2^b\,p)` (b bits per electrical revolution, p pole pairs),
  sent over CAN;
- **delivered-torque estimate** (in the inverter, from its currents): the true delivered torque divided by the
  plant's torque gain (the inverter's torque model has the nominal torque constant) plus noise, sent over CAN;
- **tone wheel** on the output shaft: an edge each time a tooth passes the Hall sensor. The angle is known only at
  the edges (the nominal angle of that tooth), the edge *time* is captured by a timer of finite resolution. Edges
  are found in the per-physics-step angles of the tick, so their times are exact to within a step before the timer
  quantises them; each tooth's true position carries a fixed manufacturing error;
- **shift-shaft angle sensor**: quantised to :math:`2\pi / 2^b`, with noise;
- **transport delay**: the inverter's messages reach the TCU ``can_delay_ticks`` ticks late, the TCU's own inputs
  ``local_delay_ticks`` late. Every sample keeps the time it describes, so a controller can bring samples to a
  common instant.

Everything is batch-first numpy, (nsim, …). Noise is a counter-based hash of (seed, simulation id, channel,
sample counter), so a simulation's readings depend only on its id and the seed, not on the batch it runs in.
``sensors.mode = "ideal"`` delivers the exact state at the tick, without delay, for comparison.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import Readings
from nsamt_mj.params import Params, SensorParams

_MASK64 = np.uint64(0xFFFFFFFFFFFFFFFF)
_CHANNELS = {"resolver": 1, "torque": 2, "shift_angle": 3, "tone_pitch": 4}
_TICK_CHANNELS = ("resolver", "torque", "shift_angle")
"""The channels drawn every tick, in the order of the rows of :class:`_TickNoise`."""


def _splitmix64(x: np.ndarray) -> np.ndarray:
    """The splitmix64 finaliser on uint64 arrays (wrapping arithmetic): a counter → 64 random bits."""
    with np.errstate(over="ignore"):
        z = x + np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


def standard_normal(seed: int, sim_ids: np.ndarray, channel: int, counter: np.ndarray | int) -> np.ndarray:
    """Deterministic N(0, 1) samples, one per (simulation id, counter), broadcasting ``sim_ids`` against ``counter``.

    A pure function of its arguments (Box–Muller on two splitmix64 streams), so any simulation's noise is the same
    in any batch.
    """
    return NoiseStream(seed, sim_ids, channel).draw(counter)


class NoiseStream:
    """:func:`standard_normal` of one seed, channel and set of simulation ids, their stream keys hashed once (the
    samplers draw every tick): ``NoiseStream(seed, ids, channel).draw(k)`` is ``standard_normal(seed, ids,
    channel, k)`` bit for bit. ``channel`` may be an array broadcast against ``sim_ids`` (several channels' streams
    at once)."""

    def __init__(self, seed: int, sim_ids: np.ndarray, channel: int | np.ndarray) -> None:
        ids = np.asarray(sim_ids, dtype=np.uint64)
        with np.errstate(over="ignore"):
            key = _splitmix64(np.uint64(seed) * np.uint64(0x100000001B3) + np.asarray(channel, dtype=np.uint64))
            self._base = _splitmix64(key ^ (ids * np.uint64(0xD1B54A32D192ED03)))

    def draw(self, counter: np.ndarray | int) -> np.ndarray:
        cnt = np.asarray(counter, dtype=np.uint64)
        with np.errstate(over="ignore"):
            a = _splitmix64(self._base + cnt * np.uint64(2))
            b = _splitmix64(self._base + cnt * np.uint64(2) + np.uint64(1))
        u1 = ((a >> np.uint64(11)).astype(np.float64) + 0.5) / 2.0**53
        u2 = (b >> np.uint64(11)).astype(np.float64) / 2.0**53
        return np.sqrt(-2.0 * np.log(u1)) * np.cos(2.0 * math.pi * u2)


TICK_NOISE_BLOCK = 256
"""The most ticks of noise the sensor models draw at once [ticks]: one draw costs about as much for 256 counters as
for one (the hashes' per-call overhead), and the models read every channel every 1 ms tick."""

NOISE_BLOCK_SAMPLES = 8192
"""Samples a batch draws at once per channel, at most: a batch of n simulations draws 8192 // n ticks (at least one,
at most :data:`TICK_NOISE_BLOCK`), so that a draw's (ticks, 3, n) arrays of its three channels stay in the core's
cache (192 kB each) and a short run draws little that it never reads."""


class _TickNoise:
    """The noise of some channels at the tick counters 0, 1, 2, … read in order: ``at(k)`` (channels, nsim), its row
    c ``NoiseStream(seed, ids, channels[c]).draw(k)`` bit for bit (tested).

    ``block`` ticks are drawn ahead in one call, the same elementwise operations on a (block, channels, nsim) array,
    so that a tick's samples are contiguous.
    """

    def __init__(self, seed: int, sim_ids: np.ndarray, channels: tuple[int, ...], *, block: int) -> None:
        self.block = block
        self._stream = NoiseStream(seed, sim_ids[None, None, :], np.asarray(channels)[None, :, None])
        self._k0 = 0
        self._values: np.ndarray | None = None

    def _draw(self, k0: int, ticks: int) -> None:
        self._k0 = k0
        self._values = self._stream.draw(np.arange(k0, k0 + ticks)[:, None, None])

    def draw_ahead(self, ticks: int) -> None:
        """Draw the ticks 0 … ``ticks`` − 1 now, in one call (a run of known length then draws none)."""
        self._draw(0, ticks)

    def at(self, k: int) -> np.ndarray:
        if self._values is None or not self._k0 <= k < self._k0 + len(self._values):
            self._draw(k, self.block)
        return self._values[k - self._k0]


def _filled(shape: int | tuple[int, ...], value: float) -> np.ndarray:
    """``np.full(shape, value)`` without its Python wrapper (a read makes six each tick)."""
    out = np.empty(shape)
    out.fill(value)
    return out


def quantise(value: np.ndarray, step: float) -> np.ndarray:
    """``value`` rounded to the nearest multiple of ``step`` (> 0), as a tracking converter settles on its LSB."""
    # np.rint is what np.round does for 0 decimals (half to even), without its dispatch (tested).
    return np.rint(np.asarray(value) / step) * step


def resolver_step_rad(p: SensorParams) -> float:
    """The resolver's mechanical quantisation step [rad] (:attr:`SensorParams.resolver_step_rad`)."""
    return p.resolver_step_rad


def shift_angle_step_rad(p: SensorParams) -> float:
    """The shift-shaft angle sensor's quantisation step 2π/2^b [rad]."""
    return 2.0 * math.pi / 2**p.shift_angle_bits_per_rev


def tone_wheel_pitch_rad(p: SensorParams) -> float:
    """Angle between two tone-wheel edges, 2π/N [rad]."""
    return 2.0 * math.pi / p.tone_wheel_tooth_count


@dataclass
class StepAngles:
    """Exact per-physics-step samples of one tick, from MuJoCo's joint sensors.

    ``time_s`` (S,) are the instants the samples describe (shared by all simulations); the others (nsim, S):
    output shaft and drive-motor angle [rad], delivered drive torque [N·m].
    """

    time_s: np.ndarray
    output_angle_rad: np.ndarray
    motor_angle_rad: np.ndarray
    drive_torque_n_m: np.ndarray


@dataclass
class Truth:
    """The exact state at the tick (nsim,) each, the input of the ideal mode and of the tick's newest sample."""

    time_s: float
    output_angle_rad: np.ndarray
    output_speed_rad_per_s: np.ndarray
    motor_angle_rad: np.ndarray
    motor_speed_rad_per_s: np.ndarray
    shift_shaft_angle_rad: np.ndarray
    drive_torque_n_m: np.ndarray
    shift_motor_current_a: np.ndarray | None = None
    """the shift motor driver's current sense, passed on as measured (an analogue loop inside the driver)."""


class _History:
    """The last ``keep`` per-step samples of ``channels`` channels, (channels, nsim, keep) values at shared times,
    linearly interpolated.

    The samples live in a buffer of four times that length, appended at its end and moved back to its start only when
    it is full, so an append copies the new samples, not the whole history. The buffer is time-major, (time,
    channels, nsim): the two samples an interpolation reads are two contiguous rows.
    """

    def __init__(self, channels: int, nsim: int, keep: int) -> None:
        self.keep = keep
        self._times = np.full(4 * keep, -np.inf)
        self._values = np.zeros((4 * keep, channels, nsim))
        self._end = keep

    @property
    def times(self) -> np.ndarray:
        return self._times[self._end - self.keep:self._end]

    @property
    def values(self) -> np.ndarray:
        return self._values[self._end - self.keep:self._end].transpose(1, 2, 0)

    def reset(self, time_s: float, value: np.ndarray, rate: np.ndarray, step_s: float) -> None:
        """A history of ``value`` changing at ``rate`` (channels, nsim) up to ``time_s``, one sample per ``step_s``."""
        self._end = self.keep
        self.times[:] = time_s - np.arange(self.keep)[::-1] * step_s
        self.values[:] = value[:, :, None] + rate[:, :, None] * (self.times - time_s)[None, None, :]

    def append(self, times: np.ndarray, *values: np.ndarray) -> None:
        """Samples at ``times`` (n,), one (nsim, n) array per channel; of more than ``keep`` only the last ``keep``
        are taken (the others would leave the history at once)."""
        n, keep = len(times), self.keep
        if n > keep:
            times, values, n = times[n - keep:], tuple(v[:, n - keep:] for v in values), keep
        if self._end + n > len(self._times):
            self._times[:keep - n] = self._times[self._end - keep + n:self._end]
            self._values[:keep - n] = self._values[self._end - keep + n:self._end]
            self._end = keep - n
        end = self._end
        self._times[end:end + n] = times
        for c, v in enumerate(values):
            self._values[end:end + n, c] = v.T
        self._end = end + n

    def push(self, time_s: float, values: np.ndarray) -> None:
        """One sample of every channel, (channels, nsim), at ``time_s``."""
        if self._end == len(self._times):
            keep = self.keep
            self._times[:keep - 1] = self._times[self._end - keep + 1:]
            self._values[:keep - 1] = self._values[self._end - keep + 1:]
            self._end = keep - 1
        self._times[self._end] = time_s
        self._values[self._end] = values
        self._end += 1

    def at(self, t: float) -> np.ndarray:
        """Values at time t (clamped to the kept span) (channels, nsim)."""
        start, end = self._end - self.keep, self._end
        j = int(self._times[start:end].searchsorted(t, side="right"))
        if j <= 0:
            return self._values[start].copy()
        if j >= self.keep:
            return self._values[end - 1].copy()
        t0, t1 = self._times[start + j - 1], self._times[start + j]
        w = 0.0 if t1 <= t0 else (t - t0) / (t1 - t0)
        v0, v1 = self._values[start + j - 1], self._values[start + j]
        return v0 + w * (v1 - v0)


class SensorModels:
    """All sensor models of a batch: feed the tick's per-step samples and the tick's truth, get :class:`Readings`.

    Args:
      params: ``params.sensors`` configures the models, ``params.simulation`` the tick, ``drive_motor`` the plant's
        torque gain (which the inverter's torque estimate does not see).
      nsim: batch size.
      sim_ids: (nsim,) ids of the simulations for their noise streams (default 0 … nsim−1); a study passes its
        sample numbers so that a simulation's readings do not depend on its batch.
    """

    def __init__(self, params: Params, nsim: int, *, sim_ids: np.ndarray | None = None) -> None:
        if not (isinstance(nsim, int | np.integer) and nsim >= 1):
            raise ParameterError(f"nsim = {nsim!r}; valid range: an integer of at least 1")
        self.p = params.sensors
        self.nsim = nsim
        self.period_s = params.simulation.control_period_s
        self.dt = params.simulation.timestep_s
        self.torque_gain = params.drive_motor.true_torque_gain
        ids = np.arange(nsim) if sim_ids is None else np.asarray(sim_ids)
        if ids.shape != (nsim,) or ids.dtype.kind not in "iu" or np.any(ids < 0):
            raise ParameterError(f"sim_ids must be {nsim} non-negative integers; got {sim_ids!r}")
        self.sim_ids = ids.astype(np.uint64)
        self.ideal = self.p.mode == "ideal"
        p = self.p
        steps_per_tick = params.simulation.substeps
        ticks = math.ceil(max(p.resolver_latency_s, p.tone_wheel_latency_s) / self.period_s) + 2
        self._keep = steps_per_tick * ticks + 1
        self._inverter = _History(2, nsim, self._keep)  # drive-motor angle, delivered torque
        self._pitch = tone_wheel_pitch_rad(p)
        n = p.tone_wheel_tooth_count
        self._tooth_error = p.tone_wheel_pitch_error_rad * standard_normal(
            p.seed, self.sim_ids[:, None], _CHANNELS["tone_pitch"], np.arange(n)[None, :])
        block = min(TICK_NOISE_BLOCK, max(1, NOISE_BLOCK_SAMPLES // nsim))
        self._noise = _TickNoise(p.seed, self.sim_ids, tuple(_CHANNELS[c] for c in _TICK_CHANNELS), block=block)
        # The inverter's two channels in one expression, value / gain + noise: the resolver angle's gain is 1, which
        # leaves it exactly as it is.
        self._inverter_gain = np.array([[1.0], [self.torque_gain]])
        self._inverter_noise = np.array([[p.resolver_noise_electrical_rad / p.resolver_pole_pairs],
                                         [p.torque_estimate_noise_n_m]])
        self._edges = _NO_EDGES
        self._last_out = np.zeros(nsim)
        self._last_out_t = 0.0
        # Buffers of _add_edges, made for the tick's number of samples: a tick's samples, their times, and the
        # simulation and step of each flat sample (looked up: cheaper than a division).
        self._tick_samples = np.empty((2, nsim, 0))
        self._tick_times = np.empty(0)
        self._sample_sim = self._sample_step = np.zeros(0, np.intp)
        self._tick = 0
        self._can: deque[tuple[np.ndarray, ...]] = deque()
        self._local: deque[tuple[np.ndarray, ...]] = deque()
        self._started = False
        self._last_sample_s = -math.inf

    def draw_noise_ahead(self, ticks: int) -> None:
        """Draw the per-tick noise of the reads 0 … ``ticks`` − 1 now (the same numbers, bit for bit), so that no
        read of a run that long draws any: a real-time run's reads draw none in its deadlines (a simulation's block
        of 256 ticks costs ≈ 0.2-0.4 ms, a fifth of a 1 ms tick, at its first read and every 256th). Reads past
        them, and a run after a jump back (a restart), draw in blocks again, the same numbers."""
        if not (isinstance(ticks, int | np.integer) and not isinstance(ticks, bool) and ticks >= 1):
            raise ParameterError(f"ticks = {ticks!r}; valid range: an integer of at least 1")
        self._noise.draw_ahead(int(ticks))

    # ------------------------------------------------------------------------------------------ feeding
    def reset(self, truth: Truth) -> None:
        """Start from the exact state at ``truth.time_s`` (the sensors have been running before)."""
        self._inverter.reset(truth.time_s, np.stack([truth.motor_angle_rad, truth.drive_torque_n_m]),
                             np.stack([truth.motor_speed_rad_per_s, np.zeros(self.nsim)]), self.dt)
        self._last_out = truth.output_angle_rad.astype(float).copy()
        self._last_out_t = truth.time_s
        self._edges = _NO_EDGES
        self._tick = 0
        self._can.clear()
        self._local.clear()
        self._last_sample_s = -math.inf
        self._started = True

    def observe(self, steps: StepAngles) -> None:
        """Take in the per-step samples of the tick that just ran (times increasing, after the last ones; the next
        read is at or after the last of them)."""
        if not self._started:
            raise ParameterError("SensorModels.observe before reset: call reset with the initial truth first")
        times = steps.time_s
        # A read comes at or after the last sample (checked in read, to half a step) and interpolates
        # resolver_latency_s before it: of this tick's samples it can use only the last one at or before
        # (last − latency) and those after it; one more is kept so that a read up to a step early (a sample time
        # an ulp after the read's) interpolates the same neighbours as with every sample kept.
        # (A tick has fewer samples than the history keeps; of a longer block the history takes only its last ones.)
        first = max(int(times.searchsorted(times[-1] - self.p.resolver_latency_s, side="right")) - 2, 0)
        self._inverter.append(times[first:], steps.motor_angle_rad[:, first:], steps.drive_torque_n_m[:, first:])
        self._last_sample_s = float(times[-1])
        self._add_edges(times, steps.output_angle_rad)

    def _add_edges(self, times: np.ndarray, angles: np.ndarray) -> None:
        """Tone-wheel edges between the last sample and ``angles`` (nsim, S) at ``times`` (S,)."""
        s = angles.shape[1]
        w = s + 1
        if self._tick_samples.shape[2] != w:
            self._tick_samples = np.empty((2, self.nsim, w))
            self._tick_times = np.empty(w)
            self._sample_sim = np.repeat(np.arange(self.nsim), w)
            self._sample_step = np.tile(np.arange(w), self.nsim)
        # The last sample of the previous tick, then this tick's, one row per simulation, and their tooth numbers:
        # an edge lies between neighbouring samples of a row whose tooth numbers differ.
        samples, t = self._tick_samples, self._tick_times
        samples[0, :, 0] = self._last_out
        samples[0, :, 1:] = angles
        t[0] = self._last_out_t
        t[1:] = times
        self._last_out = samples[0, :, s]  # read before the next tick overwrites it
        self._last_out_t = float(times[-1])
        flat = samples.reshape(2, -1)  # (angle, tooth number) of each sample
        k = np.floor(np.divide(flat[0], self._pitch, out=flat[1]), out=flat[1])
        # Neighbours compared in the flat array (one contiguous pass), the pairs across two rows taken out.
        cross = k[1:] != k[:-1]
        cross[s::w] = False
        first = cross.nonzero()[0]  # flat index of each crossing's earlier sample, in (simulation, step) order
        if len(first) == 0:
            return
        sims, steps = self._sample_sim[first], self._sample_step[first]
        (a0, k0), (a1, k1) = flat.take(first, axis=1), flat.take(first + 1, axis=1)  # take: 5x faster than [:, i]
        tooth = np.add(k0, 1.0, out=k0, where=k1 > k0)  # the tooth ahead when turning forward, else its own
        edges = np.empty((2, len(first)))  # (time, nominal angle) of each edge
        edge_angle = np.multiply(tooth, self._pitch, out=edges[1])
        da = a1 - a0
        ta = t[steps]
        span_s = np.subtract(t[1:], t[:-1])[steps]
        frac = (edge_angle - a0) / da
        speed = da / span_s
        # The tooth's real edge is off its nominal angle by its manufacturing error: it passes the sensor that much
        # later (at the local speed); the TCU still believes the nominal angle.
        err = self._tooth_error[sims, np.mod(tooth, self.p.tone_wheel_tooth_count).astype(int)]
        t_edge = ta + frac * span_s + err / speed
        res = self.p.tone_wheel_timer_resolution_s
        if res > 0:
            np.multiply(np.floor(t_edge / res + 1e-9), res, out=edges[0])
        else:
            edges[0] = t_edge
        self._edges = self._edges.add(sims, edges)

    # ------------------------------------------------------------------------------------------ reading
    def read(self, truth: Truth) -> Readings:
        """The readings the TCU has at ``truth.time_s`` (the end of the samples observed so far)."""
        if not self._started:
            self.reset(truth)
        t = truth.time_s
        n = self.nsim
        full = _filled(n, t)
        if self.ideal:
            return Readings(t, truth.motor_angle_rad.copy(), truth.motor_speed_rad_per_s.copy(), full.copy(),
                            truth.drive_torque_n_m / self.torque_gain, full.copy(),
                            truth.output_angle_rad[:, None].copy(), truth.output_speed_rad_per_s[:, None].copy(),
                            full[:, None].copy(), truth.shift_shaft_angle_rad.copy(), full.copy(),
                            truth.shift_motor_current_a)
        p = self.p
        if t < self._last_sample_s - 0.5 * self.dt:
            # The history keeps only what a read at or after the last sample can interpolate (observe).
            raise ParameterError(f"SensorModels.read at t = {t!r} s, before the last observed sample at "
                                 f"{self._last_sample_s!r} s: a read comes at or after the samples it follows")
        k = self._tick
        self._tick += 1
        self._inverter.push(t, (truth.motor_angle_rad, truth.drive_torque_n_m))
        # Inverter: resolver and torque estimate, sampled resolver_latency_s before the message.
        t_res = t - p.resolver_latency_s
        noise = self._noise.at(k)
        estimate = self._inverter.at(t_res) / self._inverter_gain + self._inverter_noise * noise[:2]
        theta_m = quantise(estimate[0], resolver_step_rad(p))
        inverter = (theta_m, _filled(n, t_res), estimate[1], _filled(n, t_res))
        # TCU inputs: the edges that have reached it, the shift-shaft angle now.
        delivered, self._edges = self._edges.split(t - p.tone_wheel_latency_s + 1e-12)
        edge_t, edge_a = delivered.dense(n)
        shift = quantise(truth.shift_shaft_angle_rad + p.shift_angle_noise_rad * noise[2], shift_angle_step_rad(p))
        local = (edge_a, edge_t, shift, full)
        theta_m, t_m, torque, t_tq = _delay(self._can, inverter, p.can_delay_ticks)
        edge_a, edge_t, shift, t_s = _delay(self._local, local, p.local_delay_ticks, edges=(0, 1))
        return Readings(t, theta_m, _filled(n, np.nan), t_m, torque, t_tq, edge_a, _filled(edge_a.shape, np.nan),
                        edge_t, shift, t_s, truth.shift_motor_current_a)


@dataclass(frozen=True)
class _Edges:
    """Tone-wheel edges waiting for the TCU, flat: simulation (m,) and (time [s], nominal angle [rad]) (2, m), in the
    order (simulation, time), equal times in the order they were found."""

    sims: np.ndarray
    values: np.ndarray

    def add(self, sims: np.ndarray, values: np.ndarray) -> _Edges:
        """These edges and new ones (simulations non-decreasing, each simulation's in the order found)."""
        if len(self.sims):
            sims = np.concatenate([self.sims, sims])
            values = np.concatenate([self.values, values], axis=1)
        elif not np.count_nonzero((values[0, 1:] < values[0, :-1]) & (sims[1:] == sims[:-1])):
            # Already in order (the common tick: nothing waiting, each simulation's edge times increasing), as the
            # stable sort below would leave them (a NaN edge time, from a NaN angle at a tick's last sample, waits
            # for ever; the next observe raises at the tooth lookup).
            return _Edges(sims, values)
        # lexsort is stable: a tie keeps the waiting edge first, then the order found.
        order = np.lexsort((values[0], sims))
        return _Edges(sims[order], values.take(order, axis=1))

    def split(self, time_s: float) -> tuple[_Edges, _Edges]:
        """(the edges at or before ``time_s``, the others), each in the same order."""
        if not len(self.sims) or self.values[0].max() <= time_s:  # all of them (a NaN time never is)
            return self, _NO_EDGES
        ready = self.values[0] <= time_s
        wait = ~ready
        return _Edges(self.sims[ready], self.values[:, ready]), _Edges(self.sims[wait], self.values[:, wait])

    def dense(self, nsim: int) -> tuple[np.ndarray, np.ndarray]:
        """(times, angles) (nsim, E): each simulation's edges from the left in order, NaN after them; E is the most
        any simulation has, at least 1."""
        m = len(self.sims)
        if m == 0:
            return _filled((nsim, 1), np.nan), _filled((nsim, 1), np.nan)
        cols = np.arange(m) - self.sims.searchsorted(self.sims)  # place in its simulation's row
        out = _filled((2, nsim, int(cols.max()) + 1), np.nan)
        out[:, self.sims, cols] = self.values
        return out[0], out[1]


_NO_EDGES = _Edges(np.zeros(0, np.intp), np.zeros((2, 0)))
"""No edge waiting (shared: an _Edges is never changed in place)."""


def _delay(queue: deque, sample: tuple[np.ndarray, ...], ticks: int, *, edges: tuple[int, ...] = ()
           ) -> tuple[np.ndarray, ...]:
    """The sample put in ``ticks`` ticks ago (the oldest one while the queue fills).

    Scalar channels are held: until the first message arrives the TCU has its last value, the first sample. Edge
    channels (indices ``edges``) deliver nothing until their first message arrives.
    """
    queue.append(sample)
    if len(queue) > ticks:
        return queue.popleft()
    first = queue[0]
    return tuple(np.full_like(v, np.nan) if i in edges else v for i, v in enumerate(first))
