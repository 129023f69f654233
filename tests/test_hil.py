"""The real-time run: the two sides exchange and stop, faults are counted, a missing peer is an error, not a hang.

Timing assertions are lenient (a shared 2-core machine): counts of injected faults, not deadline percentages.
"""

from __future__ import annotations

import dataclasses
import json
import os
import socket
import struct
import threading
import time

import numpy as np
import pytest

from nsamt_mj import params as params_mod
from nsamt_mj.errors import ParameterError
from nsamt_mj.hil import protocol
from nsamt_mj.hil.clock import DEFAULT_SPIN_S, TickClock, realtime_priority, stalls
from nsamt_mj.hil.compare import best_shift_s, compare
from nsamt_mj.hil.controller import run_controller
from nsamt_mj.hil.job import HilJob, make_controller, make_plant, plant_loop
from nsamt_mj.hil.plant import _WarmUp, await_controller, run_plant
from nsamt_mj.hil.protocol import HilError, job_fingerprint
from nsamt_mj.hil.session import choose_real_time_factor, run_job
from nsamt_mj.hil.settings import PLANT_BUSY_WAIT_MAX_S, PLANT_REST_SHARE, Faults, LinkSettings
from nsamt_mj.hil.trace_log import COLUMNS, StepLog
from nsamt_mj.interfaces import Readings
from nsamt_mj.track import run_tracking


def _free_ports(n: int = 2) -> list[int]:
    socks = [socket.socket(socket.AF_INET, socket.SOCK_DGRAM) for _ in range(n)]
    for s in socks:
        s.bind(("127.0.0.1", 0))
    ports = [s.getsockname()[1] for s in socks]
    for s in socks:
        s.close()
    return ports


@pytest.fixture(scope="module")
def params():
    return params_mod.load(None)


def _settings(**kw) -> LinkSettings:
    plant, ctrl = _free_ports()
    # The normal scheduler: several tests run both sides as threads of this process, and realtime_priority acts on
    # every thread of it. For the same reason the plant busy-waits only the controller's tail, not its whole period
    # (a thread spinning in Python holds the interpreter's lock from the other).
    base = {"plant_port": plant, "controller_port": ctrl, "peer_timeout_s": 15.0, "lost_timeout_s": 2.0,
            "pin_cpus": False, "rt_priority": None, "plant_spin_s": DEFAULT_SPIN_S}
    return LinkSettings(**(base | kw))


def test_packets_round_trip_with_a_fixed_layout():
    values = tuple(float(i) for i in range(len(protocol.MEAS_FIELDS)))
    data = protocol.encode(protocol.Kind.MEAS, 7, 0.125, values)
    pkt = protocol.decode(data, recv_ns=0)
    assert (pkt.kind, pkt.seq, pkt.sim_time_s, pkt.payload) == (protocol.Kind.MEAS, 7, 0.125, values)
    assert protocol.decode(data[:-1], 0) is None
    assert protocol.decode(b"XXXX" + data[4:], 0) is None
    mask, vals = protocol.pack_signals({"phase": np.array([3.0]), "not_a_logged_signal": np.array([1.0])})
    assert protocol.unpack_signals(mask, tuple(vals)) == {"phase": np.array([3.0])}


def _readings(edges: int) -> Readings:
    one = np.array([0.5])
    t = 0.25 - 1e-3 + 1e-4 * np.arange(edges)[None, :]
    return Readings(0.25, one * 1.0, one * np.nan, one * 0.2499, one * 40.0, one * 0.2499, 0.1 * t, t * np.nan, t,
                    one * 0.01, one * 0.25, one * 2.0)


def _pack_readings(readings: Readings) -> tuple[tuple, int]:
    """(payload, edges dropped) of simulation 0's readings for a READINGS packet, field by field: the reference
    the plant's ``readings_body`` packs byte for byte."""
    values = [float("nan") if getattr(readings, n) is None else float(getattr(readings, n)[0])
              for n in protocol.READING_FIELDS]
    width = readings.output_time_s.shape[1]
    kept = min(width, protocol.MAX_EDGES)
    dropped = int(np.count_nonzero(~np.isnan(readings.output_time_s[0, kept:])))
    edges = np.full((len(protocol.EDGE_FIELDS), protocol.MAX_EDGES), np.nan)
    for i, n in enumerate(protocol.EDGE_FIELDS):
        edges[i, :kept] = getattr(readings, n)[0, :kept]
    return (*values, kept, *edges.reshape(-1).tolist()), dropped


def test_readings_cross_the_link_as_they_left_and_extra_edges_are_counted():
    r = _readings(3)
    payload, dropped = _pack_readings(r)
    data = protocol.encode(protocol.Kind.READINGS, 250, r.time_s, payload)
    back = protocol.unpack_readings(r.time_s, protocol.decode(data, 0).payload)
    assert dropped == 0
    for f in dataclasses.fields(Readings):
        np.testing.assert_array_equal(getattr(back, f.name), getattr(r, f.name), err_msg=f.name)
    _, dropped = _pack_readings(_readings(protocol.MAX_EDGES + 2))
    assert dropped == 2
    # A late packet delivered with the next: the newest values, every edge once, in order.
    later = dataclasses.replace(_readings(1), motor_angle_rad=np.array([2.0]))
    merged = protocol.merged_readings(0.251, [_pack_readings(r)[0], _pack_readings(later)[0]])
    assert merged.motor_angle_rad[0] == 2.0
    np.testing.assert_array_equal(merged.output_time_s[0], np.concatenate([r.output_time_s[0], later.output_time_s[0]]))
    stale = protocol.stale_readings(r, 0.251)
    assert stale.time_s == 0.251 and stale.motor_time_s[0] == r.motor_time_s[0] and np.isnan(stale.output_time_s).all()


def test_the_plants_readings_body_is_the_packed_payload_byte_for_byte():
    no_current = dataclasses.replace(_readings(2), shift_motor_current_a=None)
    single = dataclasses.replace(_readings(3), output_angle_rad=_readings(3).output_angle_rad.astype(np.float32))
    for r in (_readings(0), _readings(1), _readings(protocol.MAX_EDGES), _readings(protocol.MAX_EDGES + 3), no_current,
              single):
        payload, dropped = _pack_readings(r)
        body, dropped_too = protocol.readings_body(r)
        assert dropped_too == dropped
        assert protocol.encode(protocol.Kind.READINGS, 9, r.time_s, body, sent_ns=1) == protocol.encode(
            protocol.Kind.READINGS, 9, r.time_s, payload, sent_ns=1)


def _unpack_readings_reference(time_s, payload):
    # One array per field, each edge column copied out of the edge slots.
    n = len(protocol.READING_FIELDS)
    scalars = {name: np.array([payload[i]]) for i, name in enumerate(protocol.READING_FIELDS)}
    edges = np.asarray(payload[n + 1:]).reshape(len(protocol.EDGE_FIELDS), protocol.MAX_EDGES)[:, :payload[n]]
    return Readings(time_s=time_s, **scalars,
                    **{name: edges[i][None, :].copy() for i, name in enumerate(protocol.EDGE_FIELDS)})


def test_unpacked_readings_are_the_reference_unpacking_exactly():
    rng = np.random.default_rng(3)
    cases = [_readings(0), _readings(1), _readings(5), _readings(protocol.MAX_EDGES),
             dataclasses.replace(_readings(2), shift_motor_current_a=None)]
    for r in cases:
        # Varied values: every scalar different, negative zero and NaN among them.
        r = dataclasses.replace(r, motor_angle_rad=rng.normal(size=1), drive_torque_n_m=np.array([-0.0]),
                                shift_shaft_angle_rad=rng.normal(size=1))
        payload = protocol.decode(protocol.encode(protocol.Kind.READINGS, 3, r.time_s, _pack_readings(r)[0]),
                                  0).payload
        got, want = protocol.unpack_readings(r.time_s, payload), _unpack_readings_reference(r.time_s, payload)
        for f in dataclasses.fields(Readings):
            a, b = getattr(got, f.name), getattr(want, f.name)
            if f.name == "time_s":
                assert a == b
                continue
            assert a.shape == b.shape and a.dtype == b.dtype, f.name
            assert a.tobytes() == b.tobytes(), f.name


def _pack_signals_reference(signals):
    mask, values = 0, []
    for i, name in enumerate(protocol.SIGNALS):
        if name in signals:
            mask |= 1 << i
            values.append(float(np.asarray(signals[name]).reshape(-1)[0]))
        else:
            values.append(float("nan"))
    return mask, values


def test_packed_signals_are_the_reference_packing_exactly():
    rng = np.random.default_rng(5)
    names = list(protocol.SIGNALS)
    for trial in range(40):
        chosen = rng.choice(names, size=rng.integers(0, len(names) + 1), replace=False)
        signals = {str(n): rng.normal(size=1) for n in chosen}
        if trial % 4 == 1:
            signals["not_a_logged_signal"] = np.array([7.0])
        if trial % 4 == 2 and chosen.size:
            signals[str(chosen[0])] = float(rng.normal())  # a Python float, as a controller may log it
        if trial % 4 == 3 and chosen.size:
            signals[str(chosen[-1])] = rng.normal(size=(1, 1))
        mask, values = protocol.pack_signals(signals)
        ref_mask, ref_values = _pack_signals_reference(signals)
        assert mask == ref_mask
        assert struct.pack(f"<{len(values)}d", *values) == struct.pack(f"<{len(ref_values)}d", *ref_values)


def test_the_link_delivers_every_waiting_packet_in_order_as_it_was_sent():
    """Every field of a sent packet arrives as sent (a measurement, a command with a flag, a stop), oldest first;
    a datagram that is no packet is counted, not delivered; the receive time is not before the send time."""
    a, b = protocol.Link(0, 0), protocol.Link(0, 0)
    a.peer, b.peer = (protocol.HOST, b.port), (protocol.HOST, a.port)
    try:
        assert b.poll() == []
        meas = tuple(0.5 * i - 1.0 for i in range(len(protocol.MEAS_FIELDS)))
        mask, values = protocol.pack_signals({"sleeve_reference_m": np.array([1.25e-3])})
        cmd = (3.5, -12.0, mask, *values)
        sent = [(protocol.Kind.MEAS, 0, 0.0, meas, 0), (protocol.Kind.MEAS, 1, 0.001, meas[::-1], 0),
                (protocol.Kind.CMD, 1, 0.001, cmd, protocol.FLAG_DONE), (protocol.Kind.STOP, 7, 0.25, (2,), 0)]
        stamps = [a.send(kind, seq, t, payload, flags) for kind, seq, t, payload, flags in sent]
        b.sock.sendto(b"garbage", (protocol.HOST, b.port))
        time.sleep(0.05)
        got = b.poll()
        assert b.malformed == 1 and len(got) == len(sent)
        for p, (kind, seq, t, payload, flags), sent_ns in zip(got, sent, stamps, strict=True):
            assert (p.kind, p.seq, p.sim_time_s, p.flags, p.sent_ns) == (kind, seq, t, flags, sent_ns)
            assert struct.pack(f"<{len(p.payload)}d", *map(float, p.payload)) == \
                struct.pack(f"<{len(payload)}d", *map(float, payload))
            assert p.recv_ns >= p.sent_ns
        assert b.poll() == []
    finally:
        a.close()
        b.close()


def test_clock_counts_a_late_tick_as_a_deadline_miss():
    clock = TickClock(2e-3)
    clock.start(time.perf_counter_ns() + 1_000_000)
    for k in range(6):
        clock.wait(k)
        if k == 3:
            time.sleep(5e-3)
    clock.finish()
    st = clock.stats()
    assert st["ticks"] == 6
    assert st["deadline_misses"] >= 1
    assert st["period_ms"]["max"] > 4.0


def test_a_tick_misses_its_deadline_when_its_work_ends_after_the_next_tick_is_due():
    # Synthetic stamps [ns] of a 1 ms clock: work of 0.9 ms (on time), 1.1 ms (a miss), a wake-up 0.5 ms late with
    # 0.4 ms of work (on time: done within the period), then a tick that starts late after the miss.
    clock = TickClock(1e-3)
    ms = 1_000_000
    clock._due = [0, ms, 2 * ms, 3 * ms, 4 * ms]
    clock._wake = [0, ms, 2 * ms + ms // 2, 3 * ms, 4 * ms]
    clock._done = [9 * ms // 10, 2 * ms + ms // 10, 2 * ms + 9 * ms // 10, 4 * ms + 1, 4 * ms + ms // 2]
    st = clock.stats()
    assert st["ticks"] == 5 and st["deadline_misses"] == 2
    assert st["deadline_hit_percent"] == pytest.approx(60.0)


def test_a_stall_and_the_misses_it_causes_are_told_apart_from_the_others():
    # Synthetic ticks [ns] of a 1 ms clock, 0.4 ms of work each: a 6 ms stall in the work of tick 10, caught up at
    # 0.6 ms per tick; one overrun of its own at tick 40; a sleep that ends 3 ms late at tick 60.
    period, n = 1_000_000, 80
    due = np.arange(n, dtype=np.int64) * period
    wake, done = np.zeros(n, np.int64), np.zeros(n, np.int64)
    end = 0
    for k in range(n):
        wake[k] = max(due[k], end) + (3 * period if k == 60 else 0)
        end = done[k] = wake[k] + 400_000 + (6 * period if k == 10 else 0) + (800_000 if k == 40 else 0)
    missed = done > due + period
    st = stalls(due, wake, done, missed, period)
    assert st["stalls"] == 2 and st["stall_ms"] == [6.0, 3.0]
    assert missed[40] and 0 < st["misses_after_stalls"] == missed.sum() - 1


def test_real_time_scheduling_is_opt_in_and_undone():
    with realtime_priority(None) as granted:
        assert granted == "not requested"
    before = os.sched_getscheduler(0)
    with realtime_priority(1) as granted:
        assert granted.startswith(("SCHED_FIFO 1", "refused"))
    assert os.sched_getscheduler(0) == before


def test_lag_of_a_delayed_copy_is_found():
    t = np.arange(2000) * 2e-5
    x = np.tanh((t - 0.02) / 0.005)
    delayed = np.interp(t - 3.3e-4, t, x)
    assert best_shift_s(t, x, delayed) == pytest.approx(3.3e-4, abs=2e-6)
    c = compare({"time_s": t, "sleeve_position_m": x}, {"time_s": t, "sleeve_position_m": delayed})
    assert c["max_difference_after_lag_mm"] < 1e-2 * c["max_difference_mm"]


def test_the_plants_step_log_is_the_offline_trace_bit_for_bit(params):
    logs = []

    def log(loop):
        logs.append(StepLog(loop.index, finger_length_m=params.shift_actuator.finger_length_m, nticks=2000,
                            substeps=loop.substeps))
        return logs

    res = run_tracking(params, "backstepping", hold_s=0.02, observers=log)
    cols = logs[0].columns()
    assert set(COLUMNS) <= set(cols)
    for name, values in cols.items():
        assert np.array_equal(values, res.trace[name]), name


def test_the_real_time_runs_objects_run_offline_as_the_offline_tracking(params):
    job = HilJob("track", hold_s=0.02)
    plant = make_plant(job, params)
    plant.loop.run(make_controller(job, params), plant.initial, plant.duration_s, [plant.log])
    offline = run_tracking(params, "backstepping", hold_s=0.02).trace
    for name, values in plant.log.columns().items():
        assert np.array_equal(values, offline[name]), name


class _FakeTime:
    """A clock for the time module's place: ``perf_counter_ns`` advances ``step_ns`` a read, ``sleep`` by what it is
    asked (recorded)."""

    def __init__(self, step_ns: int) -> None:
        self.now, self.step_ns, self.naps = 0, step_ns, []

    def perf_counter_ns(self) -> int:
        self.now += self.step_ns
        return self.now

    def sleep(self, seconds: float) -> None:
        self.naps.append(seconds)
        self.now += round(seconds * 1e9)


def test_the_plants_warm_up_steps_a_twin_and_leaves_the_run_the_offline_one(params, monkeypatch):
    from nsamt_mj.hil import plant as plant_mod

    job = HilJob("track", hold_s=0.02)
    plant = make_plant(job, params)
    twin = plant_loop(job, params, plant.loop.model)
    assert twin.batch is not plant.loop.batch and twin.sensors is not plant.loop.sensors
    fake = _FakeTime(step_ns=500_000)  # every twin tick takes 0.5 ms of this clock
    monkeypatch.setattr(plant_mod, "time", fake)
    # Until 10 ms: the first tick is guarded by a whole period, the later ones by the longest tick so far; the tick
    # that would end past it is not stepped.
    warm = _WarmUp(10_000_000, plant.initial_drive_torque_n_m, first_tick_ns=1_000_000)
    run = twin.run(warm, plant.initial, plant.duration_s)
    assert warm.ticks == 18
    assert run.end_time_s[0] == pytest.approx(18 * params.simulation.control_period_s)
    late = _WarmUp(fake.now + 800_000, plant.initial_drive_torque_n_m, first_tick_ns=1_000_000)
    plant_loop(job, params, plant.loop.model).run(late, plant.initial, plant.duration_s)  # a loop runs once
    assert late.ticks == 0  # less than a period left: none
    plant.loop.run(make_controller(job, params), plant.initial, plant.duration_s, [plant.log])
    offline = run_tracking(params, "backstepping", hold_s=0.02).trace
    for name, values in plant.log.columns().items():
        assert np.array_equal(values, offline[name]), name


def test_a_shift_tcu_can_be_told_the_benchs_command_delay(params):
    told = HilJob("shift", tcu_delay_ticks=1)
    assert make_controller(told, params).command_delay_s == params.simulation.control_period_s
    assert make_controller(HilJob("shift"), params).command_delay_s == 0.0
    assert told.name.endswith("_tcu_delay_1") and told.description(params) != HilJob("shift").description(params)
    with pytest.raises(ParameterError, match="tcu_delay_ticks"):
        HilJob("shift", tcu_delay_ticks=-1)


def test_the_plants_default_busy_wait_and_rest_and_bad_waits_are_refused():
    assert LinkSettings().plant_busy_wait_s(1e-3) == 1e-3
    assert LinkSettings().plant_busy_wait_s(4e-3) == PLANT_BUSY_WAIT_MAX_S == 2e-3  # a paced run sleeps the rest
    assert LinkSettings().plant_rest_s(4e-3) == pytest.approx(PLANT_REST_SHARE * 4e-3)
    assert LinkSettings(plant_spin_s=5e-5).plant_busy_wait_s(1e-3) == 5e-5
    assert LinkSettings(plant_spin_s=5e-5).plant_rest_s(1e-3) == 0.0
    for name in ("spin_s", "plant_spin_s"):
        for bad in (-1e-6, float("nan"), float("inf")):
            with pytest.raises(ParameterError, match=name):
                LinkSettings(**{name: bad})


def test_a_clock_that_busy_waits_its_whole_period_still_rests_after_each_tick(monkeypatch):
    # Under SCHED_FIFO a clock busy-waiting its whole period would exceed the kernel's real-time budget (95 % of
    # each second) in a run longer than a second and be stopped for 50 ms: the rest keeps it below.
    from nsamt_mj.hil import clock as clock_mod

    for rest_s in (0.0, 0.5e-3, 1.95e-3):
        fake = _FakeTime(step_ns=10_000)
        monkeypatch.setattr(clock_mod, "time", fake)
        c = TickClock(2e-3, spin_s=2e-3, rest_s=rest_s)
        c.start(fake.perf_counter_ns())
        for k in range(6):
            c.wait(k)
        assert c.stats()["rest_us"] == pytest.approx(rest_s * 1e6)
        assert c.stats()["deadline_misses"] == 0
        if rest_s == 0.0:
            assert fake.naps == []  # busy-waits the whole period
        elif rest_s == 0.5e-3:
            assert fake.naps == pytest.approx([0.5e-3] * 5, abs=1e-12)  # after each tick but the first (due at once)
        else:
            # Longer than the deadline leaves room for: as much of it as ends REST_GUARD_NS before the deadline.
            assert len(fake.naps) == 5
            assert all(1.8e-3 < nap <= 2e-3 - clock_mod.REST_GUARD_NS * 1e-9 for nap in fake.naps)


def test_real_time_factor_is_the_fastest_the_plant_holds():
    assert choose_real_time_factor(np.full(100, 0.3e-3), 1e-3) == 1.0
    assert choose_real_time_factor(np.full(100, 3.5e-3), 1e-3) == 0.2


def test_both_processes_exchange_finish_and_stop(params, tmp_path):
    job = HilJob("track", duration_s=0.06)
    # Two processes: the plant busy-waits its default (2 ms of the 4 ms period at 0.25×), the controller its tail.
    settings = dataclasses.replace(_settings(real_time_factor=0.25), plant_spin_s=None)
    r = run_job(job, params, settings, role="both", out_dir=tmp_path, figures_on=True)
    plant, ctrl = r["plant"], r["controller"]
    assert plant["timing"]["busy_wait_us"] == pytest.approx(2000.0)  # of a period of 4 ms (1 ms at 0.25×)
    assert plant["timing"]["rest_us"] == pytest.approx(400.0)
    assert plant["warm_up_ticks"] >= 1
    assert ctrl["timing"]["busy_wait_us"] == pytest.approx(DEFAULT_SPIN_S * 1e6)
    assert plant["ticks"] == 60
    assert plant["counters"]["measurements_sent"] == 60
    # Lenient: on a loaded machine either side may fall behind (that is measured, not asserted).
    assert ctrl["counters"]["measurements_received"] + ctrl["counters"]["measurements_lost"] <= 60
    assert 1 <= plant["counters"]["commands_received"] <= ctrl["steps"]
    assert plant["round_trip_ms"]["p50"] is not None
    assert np.isfinite(r["comparison"]["sleeve_position"]["max_difference_mm"])
    saved = json.loads((tmp_path / "hil_track.json").read_text())
    assert saved["real_time_factor"] == 0.25
    assert (tmp_path / "hil_track.png").stat().st_size > 0


def _run_in_two_threads(job, params, settings, *, join_timeout_s):
    """(plant outcome, controller outcome, plant) of ``job`` with the plant in a thread and the controller here."""
    fp = job_fingerprint(job.description(params))
    plant = make_plant(job, params)
    out = {}

    def plant_side():
        out["plant"] = run_plant(job, params, plant, settings, real_time_factor=settings.real_time_factor,
                                  fingerprint=fp)

    th = threading.Thread(target=plant_side)
    th.start()
    ctrl = run_controller(job, params, settings, fingerprint=fp)
    th.join(timeout=join_timeout_s)
    return out["plant"], ctrl, plant


def test_dropped_packet_and_late_tick_are_counted(params):
    job = HilJob("track", duration_s=0.06)
    settings = _settings(real_time_factor=0.25, faults=Faults(drop_measurements=frozenset({20}),
                                                              late_controller_ticks=frozenset({40}),
                                                              late_by_s=10e-3))
    p, ctrl, _ = _run_in_two_threads(job, params, settings, join_timeout_s=20)
    assert p.counters["measurements_dropped_injected"] == 1
    assert ctrl.counters["measurements_lost"] == 1
    assert ctrl.counters["stale_ticks"] >= 1
    assert ctrl.counters["late_ticks_injected"] == 1
    assert ctrl.timing["deadline_misses"] >= 1
    # While the controller stalled its commands came too late, unless the plant was itself behind its deadlines.
    assert p.counters["commands_late"] >= 1 or p.timing["deadline_misses"] >= 1
    assert p.ticks == 60
    assert p.warm_up_ticks >= 1


def test_a_shift_runs_the_tcu_on_the_plants_sensor_readings(params):
    # Both sides in one process here (threads sharing the interpreter): slow enough that neither starves the other.
    job = HilJob("shift", duration_s=0.02)
    settings = _settings(real_time_factor=0.02)
    p, ctrl, plant = _run_in_two_threads(job, params, settings, join_timeout_s=30)
    assert p.ticks == 20 and p.counters["measurements_sent"] == 20 and p.counters["edges_dropped"] == 0
    assert 1 <= ctrl.counters["measurements_received"] <= 20
    assert ctrl.sequencer is not None and p.counters["commands_received"] >= 1
    assert np.isfinite(plant.log.columns()["sleeve_position_m"]).all()


def test_a_missing_peer_is_a_clear_error_not_a_hang(params):
    job = HilJob("track", duration_s=0.01)
    fp = job_fingerprint(job.description(params))
    t0 = time.perf_counter()
    with pytest.raises(HilError, match=r"no plant appeared .* within 0\.5 s"):
        run_controller(job, params, _settings(peer_timeout_s=0.5), fingerprint=fp)
    settings = _settings(peer_timeout_s=0.5)
    link = protocol.Link(settings.plant_port, settings.controller_port)
    try:
        with pytest.raises(HilError, match="no controller appeared"):
            await_controller(link, fp, settings)
    finally:
        link.close()
    assert time.perf_counter() - t0 < 5.0


def test_a_different_job_on_the_other_side_is_refused(params):
    settings = _settings(peer_timeout_s=3.0)
    link = protocol.Link(settings.plant_port, settings.controller_port)
    errors = []

    def plant_side():
        try:
            await_controller(link, 1234, settings)
        except HilError as exc:
            errors.append(str(exc))

    th = threading.Thread(target=plant_side)
    th.start()
    ctrl = protocol.Link(settings.controller_port, settings.plant_port)
    try:
        for _ in range(20):
            ctrl.send(protocol.Kind.HELLO, 0, 0.0, (4321,))
            time.sleep(0.02)
            if not th.is_alive():
                break
    finally:
        th.join(timeout=5)
        ctrl.close()
        link.close()
    assert errors and "different job" in errors[0]


def test_the_command_reports_a_missing_peer_in_one_line(capsys):
    from nsamt_mj.cli import main

    plant, ctrl = _free_ports()
    code = main(["hil", "--role", "controller", "--peer-timeout", "0.5", "--plant-port", str(plant),
                 "--controller-port", str(ctrl)])
    err = capsys.readouterr().err
    assert code == 2
    assert "no plant appeared" in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


def _plant_reports_controller_hangs(role, job, params, settings, rtf, q) -> None:
    """A process body for the test below: the plant reports at once, the controller never does."""
    if role == "plant":
        q.put((role, "error", "no controller appeared (test)"))
        return
    time.sleep(600.0)


def test_a_side_that_never_reports_is_stopped_not_waited_for(params):
    from nsamt_mj.hil.session import _run_both

    t0 = time.perf_counter()
    with pytest.raises(HilError) as err:
        _run_both(HilJob("track", duration_s=0.01), params, _settings(), 1.0,
                  target=_plant_reports_controller_hangs, grace_s=1.0)
    assert "the controller process gave no result within 1 s after the plant process reported" in str(err.value)
    assert "plant: no controller appeared (test)" in str(err.value)
    assert time.perf_counter() - t0 < 30.0  # two spawned interpreters and the grace, not the controller's 600 s


def test_the_command_lines_busy_waits_reach_the_settings():
    from nsamt_mj.cli import build_parser
    from nsamt_mj.hil.cli import settings_from_args

    default = settings_from_args(build_parser().parse_args(["hil"]))
    assert default.plant_spin_s is None and default.spin_s == pytest.approx(DEFAULT_SPIN_S)
    told = settings_from_args(build_parser().parse_args(["hil", "--plant-spin-us", "50", "--spin-us", "200"]))
    assert told.plant_spin_s == pytest.approx(50e-6) and told.spin_s == pytest.approx(200e-6)
    for flag in ("--plant-spin-us", "--spin-us"):
        with pytest.raises(ParameterError, match=flag):
            settings_from_args(build_parser().parse_args(["hil", flag, "-5"]))


def _run_result(plant_percent: float | None, controller_percent: float | None, ticks: int = 1000) -> dict:
    timing = {"work_ms": {"p50": 0.3, "p99": 0.6, "max": 0.9}, "stalls": 0, "misses_after_stalls": 0}

    def side(percent):
        if percent is None:
            return {"ticks": 0, "deadline_misses": 0, "deadline_hit_percent": None}
        return {"ticks": ticks, "deadline_misses": round(ticks * (1 - percent / 100)), "deadline_hit_percent": percent}

    return {"plant": {"timing": timing | side(plant_percent)},
            "controller": {"timing": timing | side(controller_percent)},
            "comparison": {"sleeve_position": {"max_difference_after_lag_mm": 0.002, "lag_ms": -0.01}},
            "load": {"steal_percent": 0.0}}


def test_a_repeated_series_counts_the_runs_that_met_the_target_on_both_sides():
    from nsamt_mj.hil.cli import DEADLINE_TARGET_PERCENT, repeat_row, repeats_summary, repeats_table

    runs = [_run_result(100.0, 99.5), _run_result(98.9, 100.0, ticks=2000), _run_result(99.0, 98.99),
            _run_result(99.0, 99.0, ticks=500), _run_result(100.0, 100.0), _run_result(None, None)]
    runs[4]["plant"]["failed"] = True  # on time, but MuJoCo failed: not met
    rows = [repeat_row(r) for r in runs] + [{"error": "the controller stopped answering"}]
    s = repeats_summary(rows)
    assert DEADLINE_TARGET_PERCENT == 99.0
    assert (s["runs"], s["runs_meeting_target"]) == (7, 2)
    assert [r["met"] for r in s["rows"]] == [True, False, False, True, False, False, False]
    text = repeats_table(s)
    assert "2 of 7 runs met 99 %" in text and "(plant failed)" in text and "no: the controller stopped" in text
    assert "—" in text  # a run without ticks: no percentage
    # Over all the ticks of the six runs that finished (1000, 2000, 1000, 500, 1000 and 0 ticks): the plant missed
    # 0 + 22 + 10 + 5 + 0, the controller 5 + 0 + 10 + 5 + 0 of 5500 (the mean of the percentages would differ).
    pooled = s["over_finished_runs"]
    assert (pooled["runs"], pooled["plant_ticks"], pooled["controller_ticks"]) == (6, 5500, 5500)
    assert pooled["plant_ticks_on_time_percent"] == pytest.approx(100 * (5500 - 37) / 5500)
    assert pooled["controller_ticks_on_time_percent"] == pytest.approx(100 * (5500 - 20) / 5500)
    assert ("of the ticks of the 6 runs that finished, on time: plant 99.33 % of 5500, controller 99.64 % of 5500"
            in text)


def test_a_repeated_series_runs_each_time_and_writes_its_rows(tmp_path):
    from nsamt_mj.cli import build_parser
    from nsamt_mj.hil.cli import run_from_args

    plant, ctrl = _free_ports()
    args = build_parser().parse_args(["hil", "--job", "track", "--duration", "0.02", "--rtf", "0.25", "--repeat", "2",
                                      "--rt-priority", "0", "--no-figures", "--out", str(tmp_path),
                                      "--plant-port", str(plant), "--controller-port", str(ctrl)])
    r = run_from_args(args)["track"]
    saved = json.loads((tmp_path / "hil_track_repeats.json").read_text())
    assert saved == r["repeats"] and saved["runs"] == 2 and len(saved["rows"]) == 2
    assert all(row["plant_work_ms"]["p50"] is not None for row in saved["rows"])
    for bad in (["--repeat", "0"], ["--repeat", "2", "--role", "plant"]):
        with pytest.raises(ParameterError, match="--repeat"):
            run_from_args(build_parser().parse_args(["hil", "--out", str(tmp_path), *bad]))


def test_a_failed_run_of_a_repeated_series_is_a_row_and_the_series_goes_on(tmp_path, monkeypatch):
    from nsamt_mj.cli import build_parser
    from nsamt_mj.hil import session
    from nsamt_mj.hil.cli import run_from_args
    from nsamt_mj.hil.protocol import HilError

    outcomes = iter([_run_result(100.0, 100.0), HilError("the plant stopped sending"), _run_result(98.0, 100.0)])

    def fake_run_job(*args, **kwargs):
        r = next(outcomes)
        if isinstance(r, BaseException):
            raise r
        return r

    monkeypatch.setattr(session, "run_job", fake_run_job)
    args = build_parser().parse_args(["hil", "--repeat", "3", "--out", str(tmp_path)])
    r = run_from_args(args)["track"]
    saved = json.loads((tmp_path / "hil_track_repeats.json").read_text())
    assert saved == r["repeats"]
    assert [row.get("error") for row in saved["rows"]] == [None, "the plant stopped sending", None]
    assert [row["met"] for row in saved["rows"]] == [True, False, False] and saved["runs_meeting_target"] == 1
    assert (saved["planned"], saved["interrupted"]) == (3, False)
    # Every run failing: the error, with the rows written.
    outcomes = iter([HilError("lost"), HilError("lost again")])
    with pytest.raises(HilError, match="lost again"):
        run_from_args(build_parser().parse_args(["hil", "--repeat", "2", "--out", str(tmp_path)]))
    assert len(json.loads((tmp_path / "hil_track_repeats.json").read_text())["rows"]) == 2
    # Ctrl-C in the second run: it goes on up, and the file holds the first run, marked interrupted.
    outcomes = iter([_run_result(100.0, 100.0), KeyboardInterrupt()])
    with pytest.raises(KeyboardInterrupt):
        run_from_args(build_parser().parse_args(["hil", "--repeat", "3", "--out", str(tmp_path)]))
    saved = json.loads((tmp_path / "hil_track_repeats.json").read_text())
    assert (len(saved["rows"]), saved["planned"], saved["interrupted"]) == (1, 3, True)
    # Ctrl-C before the first row: no file from the earlier series is left to be read as this one's.
    outcomes = iter([KeyboardInterrupt()])
    with pytest.raises(KeyboardInterrupt):
        run_from_args(build_parser().parse_args(["hil", "--repeat", "2", "--out", str(tmp_path)]))
    assert not (tmp_path / "hil_track_repeats.json").exists()
