"""The contact metrics' per-tick shortcuts (every simulation's rows as views, the active rows gathered, the skips of
what cannot change a metric) give the numbers of the plain per-tick computation bit for bit: on a real batch whose
simulations end at different ticks, and on synthetic ticks that reach every branch."""

import dataclasses

import numpy as np
import pytest

from nsamt_mj import geometry
from nsamt_mj.driveline import tracking_error_m
from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import Commands, TickRecord
from nsamt_mj.metrics import INTERRUPTION_TORQUE_FRACTION, ContactMetricsRecorder
from nsamt_mj.model import compile_model
from nsamt_mj.params import Params
from nsamt_mj.sensors import NET_CONTACT
from nsamt_mj.shift import run_shift
from nsamt_mj.sim import REFERENCE_SIGNALS, ClosedLoop, contact_wrench, reference_between_ticks, vehicle_columns

P = Params().replace(simulation={"colliding_sleeve_teeth": 3, "contact_gate": True, "visual_geoms": False})


class PlainRecorder(ContactMetricsRecorder):
    """The reference: every quantity computed for every simulation at every tick, inactive rows masked out."""

    def on_tick(self, record: TickRecord) -> None:
        idx = self.loop.index
        act = record.active
        axial, torque = contact_wrench(record.sensordata, idx, self.ring)
        axial = np.where(act[:, None], axial, 0.0)
        torque = np.where(act[:, None], torque, 0.0)
        x = record.qpos[:, :, idx.qpos["sleeve"]]
        xi = self.sign * x
        engaging = (xi >= 0.0) & (xi < self.engaged_m)
        for level, store in ((0.0, self._neutral), (self.engaged_m, self._engaged), (self.tips_m, self._tips_t),
                             (self.flanks_overlap_m, self._flanks_t)):
            crossed = (xi >= level) & act[:, None]
            new = crossed.any(axis=1) & np.isnan(store)
            step = crossed[new].argmax(axis=1)
            if store is self._tips_t and new.any():
                rows = np.flatnonzero(new)
                qo, qr = idx.qpos["output_shaft"], idx.qpos[f"ring{self.ring}"]
                self._tips_dtheta[rows] = geometry.wrap_relative_angle(
                    record.qpos[rows, step, qo] - record.qpos[rows, step, qr], self.teeth)
                vo, vr = idx.qvel["output_shaft"], idx.qvel[f"ring{self.ring}"]
                self._tips_domega[rows] = record.qvel[rows, step, vo] - record.qvel[rows, step, vr]
                self._tips_df[rows] = record.ctrl[rows, step, idx.ctrl["road_load"]] / self.output_inertia_kg_m2
            store[new] = record.time_s[step]
        self._peak_f = np.maximum(self._peak_f, np.maximum(np.where(engaging, axial, 0.0).max(axis=1), 0.0))
        self._peak_loaded = np.maximum(self._peak_loaded, np.maximum(axial.max(axis=1), 0.0))
        self._peak_t = np.maximum(self._peak_t, np.abs(torque).max(axis=1))
        self._final_t = np.where(act, np.abs(torque).mean(axis=1), self._final_t)
        self._clunk = np.maximum(self._clunk, np.where(xi >= self.engaged_m, np.abs(torque), 0.0).max(axis=1))
        cols = vehicle_columns(self.vehicle, self._jerk, idx, record.qpos, record.qvel, record.ctrl, act)
        shifting = (record.time_s >= self.command_s)[None, :] & act[:, None]
        acc = cols["vehicle_acceleration_filtered_m_per_s2"]
        self._acc_min = np.minimum(self._acc_min, np.where(shifting, acc, np.inf).min(axis=1))
        self._acc_max = np.maximum(self._acc_max, np.where(shifting, acc, -np.inf).max(axis=1))
        self._peak_jerk = np.maximum(self._peak_jerk,
                                     np.where(shifting, np.abs(cols["vehicle_jerk_m_per_s3"]), 0.0).max(axis=1))
        hs = cols["half_shaft_torque_n_m"]
        new_ref = shifting.any(axis=1) & np.isnan(self._torque_ref)
        self._torque_ref[new_ref] = hs[new_ref, shifting[new_ref].argmax(axis=1)]
        below = shifting & (hs < INTERRUPTION_TORQUE_FRACTION * self._torque_ref[:, None])
        any_below = below.any(axis=1)
        first = any_below & np.isnan(self._below_first)
        self._below_first[first] = record.time_s[below[first].argmax(axis=1)] - self.dt
        last_step = below.shape[1] - 1 - below[:, ::-1].argmax(axis=1)
        self._below_last = np.where(any_below, record.time_s[last_step], self._below_last)
        self._below_now = np.where(act, below[:, -1], self._below_now)
        clash = (axial > self.threshold) & (xi < self.flanks_overlap_m)
        nsub = clash.shape[1]
        steps = self._step + np.arange(nsub)
        last = np.maximum.accumulate(np.where(clash, steps, -(10**12)), axis=1)
        carried = self._last_clash_step[:, None]
        previous = np.concatenate([carried, np.maximum(last[:, :-1], carried)], axis=1)
        starts = clash & (steps - previous > self._quiet_steps)
        self._events += starts.sum(axis=1)
        first_step = np.where(starts.any(axis=1), starts.argmax(axis=1), -1)
        new_first = (first_step >= 0) & np.isnan(self._first)
        self._first[new_first] = record.time_s[first_step[new_first]]
        self._last_clash_step = np.maximum(self._last_clash_step, last[:, -1])
        self._step += nsub
        volt, cur = record.ctrl[:, :, idx.ctrl["shift_motor"]], record.act[:, :, idx.act["shift_motor"]]
        self._energy += np.where(act, (volt * cur).sum(axis=1) * self.dt, 0.0)
        sig = record.commands.signals
        if all(name in sig for name in REFERENCE_SIGNALS):
            w = ((np.asarray(sig.get("tracking_active", np.ones(self.loop.nsim))) > 0) & act)[:, None]
            tau = (record.time_s - (record.time_s[0] - self.dt))[None, :]
            ref = reference_between_ticks(*(np.asarray(sig[name])[:, None] for name in REFERENCE_SIGNALS), tau)
            err = tracking_error_m(self.finger_m, record.qpos[:, :, idx.qpos["shift_shaft"]], ref)
            self._sq += np.where(w, err**2, 0.0).sum(axis=1)
            self._sq_true += np.where(w, (x - ref) ** 2, 0.0).sum(axis=1)
            self._max = np.maximum(self._max, np.where(w, np.abs(err), 0.0).max(axis=1))
            self._count += np.where(w[:, 0], err.shape[1], 0)


def _assert_same(a, b) -> None:
    for f in dataclasses.fields(a):
        x, y = getattr(a, f.name), getattr(b, f.name)
        assert (x is None) == (y is None), f.name
        if x is not None:
            x, y = np.asarray(x), np.asarray(y)
            assert x.dtype == y.dtype and x.shape == y.shape and x.tobytes() == y.tobytes(), f.name


def _pair(loop, params, **kw):
    kw.setdefault("clash_threshold_n", params.shift.clash_force_threshold_n)
    return ContactMetricsRecorder(loop, params, 2, **kw), PlainRecorder(loop, params, 2, **kw)


def test_a_study_batch_gives_the_plain_computations_numbers():
    """Shifts that end at different ticks (the active rows gathered), through contact, clash and engagement."""
    made, gated = [], []

    class Gated:
        """Whether the loop stepped every active simulation of a tick without collision detection."""

        def __init__(self, loop):
            self.loop = loop

        def on_tick(self, record):
            gated.append(bool(self.loop.detection_off[record.active].all()))

    def observers(loop):
        made.extend(_pair(loop, P))
        return [*made, Gated(loop)]

    run_shift(P, "conventional", np.radians([-9.0, -2.0, 4.0, 11.0]), trace_sim=None, nthread=1,
              observers=observers, output_speed_rad_per_s=[60.0, 90.0, 120.0, 150.0])
    assert any(gated) and not all(gated)
    fast, plain = made
    _assert_same(fast.result(), plain.result())
    m = fast.result()
    assert np.isfinite(m.tips_meet_s).all() and m.peak_axial_force_n.min() > 0.0 and m.tracking_rms_mm.min() > 0.0


@pytest.fixture(scope="module")
def loop():
    return ClosedLoop(compile_model(P), P, 6, nthread=1, contact_gate=False)


def _synthetic_ticks(loop, seed: int, nticks: int = 60):
    """Ticks of a sleeve moving from ring 1 to ring 2 with random contact blocks (zero where the sensor found none,
    as MuJoCo writes it), simulations dropping out, tracking switching on and off, and exact ties."""
    rng = np.random.default_rng(seed)
    m, idx, n, s = loop.model, loop.index, loop.nsim, loop.substeps
    layout = geometry.axial_layout(P.teeth)
    dt = m.opt.timestep
    speed = rng.uniform(0.5, 1.5, n) * 2.2 * layout.engaged_m / (nticks * s * dt)
    active = np.ones(n, bool)
    for k in range(nticks):
        time_s = k * s * dt + dt * np.arange(1, s + 1)
        qpos = rng.normal(size=(n, s, m.nq))
        qpos[:, :, idx.qpos["sleeve"]] = -layout.engaged_m + speed[:, None] * time_s[None, :]
        if k % 7 == 3:
            qpos[:, :, idx.qpos["sleeve"]] = np.round(qpos[:, :, idx.qpos["sleeve"]] / layout.tips_meet_m) * \
                layout.tips_meet_m  # exactly on the levels
        if k % 11 == 6:  # a few positions not finite: they reach no level
            qpos[rng.integers(n), rng.integers(s, size=5), idx.qpos["sleeve"]] = np.nan
        qvel = rng.normal(size=(n, s, m.nv))
        if k % 6 >= 4:  # the half-shafts untwisted (every step below the interruption level) or wound far up (none)
            qpos[:, :, idx.qpos["output_shaft"]] = qpos[:, :, idx.qpos["vehicle"]] + (k % 6 - 4) * 1e3
            qvel[:, :, idx.qvel["output_shaft"]] = qvel[:, :, idx.qvel["vehicle"]]
        ctrl = rng.normal(size=(n, s, m.nu))
        act = rng.normal(size=(n, s, m.na))
        sd = np.zeros((n, s, m.nsensordata))
        block = idx.sensor["contact_ring2"]
        touching = (rng.random((n, s)) < (0.0 if k % 3 == 0 else 0.4)) & (rng.random((n, 1)) < [0.5, 1.0][k % 2])
        values = rng.normal(scale=200.0, size=(n, s, block.stop - block.start))
        if k % 5 == 1:
            values = np.where(rng.random(values.shape) < 0.5, -0.0, 0.0)  # found, wrench exactly ±0
        values[..., NET_CONTACT.field(np.arange(NET_CONTACT.width), "found")[0]] = 1.0
        sd[:, :, block] = np.where(touching[:, :, None], values, 0.0)
        if k > nticks // 2:
            active &= rng.random(n) > 0.08
        sig = {name: rng.normal(scale=1e-3, size=n) for name in REFERENCE_SIGNALS}
        sig["tracking_active"] = (rng.random(n) < [0.0, 1.0, 0.5][k % 3]).astype(float)
        yield TickRecord(time_s, qpos, qvel, act, ctrl, sd, None, None, Commands(np.zeros(n), np.zeros(n), sig),
                         active.copy())


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_synthetic_ticks_give_the_plain_computations_numbers(loop, seed):
    fast, plain = _pair(loop, P, clash_threshold_n=50.0)
    for record in _synthetic_ticks(loop, seed):
        fast.on_tick(record)
        plain.on_tick(record)
    a, b = fast.result(), plain.result()
    _assert_same(a, b)
    assert np.isfinite(a.tips_meet_s).any() and (a.clash_events > 0).any() and np.isfinite(a.first_clash_time_s).any()


def test_a_tick_with_no_simulation_active_only_counts_its_steps(loop):
    fast, plain = _pair(loop, P)
    for k, record in enumerate(_synthetic_ticks(loop, 3, 20)):
        if k % 4 == 2:
            record.active[:] = False
        fast.on_tick(record)
        plain.on_tick(record)
    _assert_same(fast.result(), plain.result())


def test_a_clash_threshold_below_zero_is_refused(loop):
    with pytest.raises(ParameterError, match="clash_threshold_n"):
        ContactMetricsRecorder(loop, P, 2, clash_threshold_n=-1.0)


def test_records_observed_late_give_the_numbers_of_records_observed_on_time():
    """A recorder fed copies of the ticks' records after the run (as the real-time plant passes them on once their
    commands' answers arrive), with the loop's collision-detection flags left as the last tick set them, gives the
    on-time recorder's numbers: what it skips it decides from the record, not from the loop's present state."""
    kept, gated, made = [], [], []

    class Keep:
        def __init__(self, loop):
            self.loop = loop

        def on_tick(self, record):
            if record.active.any():
                gated.append(bool(self.loop.detection_off[record.active].all()))
            kept.append(dataclasses.replace(record, **{
                f.name: getattr(record, f.name).copy() for f in dataclasses.fields(record)
                if isinstance(getattr(record, f.name), np.ndarray)}))

    def observers(loop):
        made.append(ContactMetricsRecorder(loop, P, 2, clash_threshold_n=P.shift.clash_force_threshold_n))
        made.append(ContactMetricsRecorder(loop, P, 2, clash_threshold_n=P.shift.clash_force_threshold_n))
        return [made[0], Keep(loop)]

    run_shift(P, "conventional", np.radians([-9.0, 4.0]), trace_sim=None, nthread=1, observers=observers,
              output_speed_rad_per_s=[60.0, 120.0])
    on_time, late = made
    assert any(gated) and not all(gated)
    late.loop.detection_off[:] = True  # the loop's flags now say nothing about the kept ticks
    for record in kept:
        late.on_tick(record)
    _assert_same(late.result(), on_time.result())
    assert np.all(on_time.result().peak_axial_force_n > 0.0)
