"""The plant process: MuJoCo (the offline closed loop's :class:`~nsamt_mj.sim.ClosedLoop`, a batch of one) paced in
wall-clock time, talking to the controller process over the bench link.

At each tick k, due at ``epoch + k·T/rtf``, the plant sends what its controller would read at t_k (the loop's sensor
models' readings; the exact sensors in a loop without them), applies the newest command it has (on time:
the answer to the measurement of tick k−1, computed by the controller during tick k−1; late: the one before, held
as a DAC holds its output) and advances T of simulated time. So the control path has the one-tick delay of a bench
whose controller samples, computes and writes its outputs within its own tick. The road load and the sleeve's
interference are the plant's environment (:class:`~nsamt_mj.environment.Environment`, not delayed).

The step log (:class:`~nsamt_mj.hil.trace_log.StepLog`) takes every tick as it is stepped; the controller's logged
signals (the reference it tracked at a tick, its phase) are added to it after the run. Observers that need them
during the run (a shift's contact metrics) see each tick once its command's signals have arrived, one tick later.
"""

from __future__ import annotations

import contextlib
import dataclasses
import time
from dataclasses import dataclass

import numpy as np

from nsamt_mj.hil.clock import CpuMeter, TickClock, quantiles, real_time_process
from nsamt_mj.hil.job import HilJob, Plant, plant_loop
from nsamt_mj.hil.protocol import (
    CONTROL_FIELDS,
    FLAG_DONE,
    MEAS_FIELDS,
    HilError,
    Kind,
    Link,
    Packet,
    StopReason,
    readings_body,
    unpack_signals,
)
from nsamt_mj.hil.settings import LinkSettings
from nsamt_mj.hil.trace_log import StepLog
from nsamt_mj.interfaces import Commands, Measurements, Observer, Readings, RunResult, TickRecord
from nsamt_mj.params import Params

_NCONTROL = len(CONTROL_FIELDS)

START_LEAD_S = 0.2
"""Time from the handshake to the first tick [s]: both sides are ready (the controller built before its hello)."""
WARM_UP_S = 0.015
"""The last part of the lead before the first tick in which the plant steps a twin of its loop [s] (see
:class:`_WarmUp`)."""
WARM_UP_MARGIN_S = 1e-3
"""The warm-up ends this long before the first tick [s], for the run's own preparations (its loop's reset)."""


class _WarmUp:
    """The controller of the plant's warm-up: holds the initial commands until ``until_ns`` (perf_counter_ns), less
    the longest tick so far (so that the last one ends before it; before the first, ``first_tick_ns``).

    A run's first tick took 1.0-1.9 ms of work where the others take 0.4-0.7 (``--job track``, every run of a series
    missed its deadline at tick 0): the process has idled through the lead, and the loop's code, MuJoCo's and
    numpy's have not run yet (their caches and the interpreter's specialised code are cold). Stepping a twin of the
    loop (its own batch, sensor models and environment; the run's loop is not touched, so the run's states are the
    offline run's bit for bit) in the last part of the lead runs that code right before the first tick.
    ``ticks`` counts the twin's ticks stepped.
    """

    def __init__(self, until_ns: int, hold_drive_torque_n_m: float, *, first_tick_ns: int) -> None:
        self.until_ns = until_ns
        self.done = np.zeros(1, bool)
        self.ticks = 0
        self._last_ns: int | None = None
        self._longest_ns = first_tick_ns
        self._commands = Commands(np.zeros(1), np.array([hold_drive_torque_n_m]), {})

    def step(self, meas: Measurements | Readings) -> Commands:
        now = time.perf_counter_ns()
        if self._last_ns is not None:
            tick = now - self._last_ns
            self._longest_ns = tick if self.ticks == 1 else max(self._longest_ns, tick)
        self._last_ns = now
        self.done[0] = now + self._longest_ns >= self.until_ns
        if not self.done[0]:
            self.ticks += 1  # the loop steps the tick this answers (it stops at once where done)
        return self._commands


@dataclass
class PlantOutcome:
    """What the plant process measured (picklable)."""

    real_time_factor: float
    period_s: float
    timing: dict
    counters: dict
    round_trip_ms: dict
    command_latency_us: dict
    run: RunResult
    ticks: int
    cpu: dict
    """this process's CPU time and the machine's busy share during the ticks (:class:`CpuMeter`)."""
    warm_up_ticks: int = 0
    """ticks the plant's twin stepped right before the first tick (:class:`_WarmUp`)."""


def await_controller(link: Link, fingerprint: int, settings: LinkSettings) -> None:
    """Wait for the controller's hello (it repeats it until answered); HilError after the peer timeout."""
    deadline = time.perf_counter() + settings.peer_timeout_s
    while time.perf_counter() < deadline:
        for pkt in link.wait(0.05):
            if pkt.kind is Kind.HELLO:
                if pkt.payload[0] != fingerprint:
                    raise HilError("the controller runs a different job (fingerprints differ): give both sides the "
                                   "same --job, --strategy, --shift, --initial-angle-deg and --config")
                return
            if pkt.kind is Kind.STOP:
                raise HilError("the controller stopped before the run started")
    raise HilError(f"no controller appeared on {link.peer[0]}:{link.peer[1]} within {settings.peer_timeout_s:g} s "
                   f"(plant listening on port {link.port}); start it with `nsamt-mj hil --role controller` and the "
                   f"same options, or use --role both")


class BenchPlantSide:
    """The controller as the plant sees it: a :class:`~nsamt_mj.interfaces.Controller` for the closed loop that
    paces the ticks, sends measurements and applies the commands received; also the loop's only observer, logging
    each tick into ``log`` and passing it on to ``observers`` with its command's signals.

    Args:
      hold_drive_torque_n_m: the drive motor's command before the first answer (its torque in the initial state).
    """

    def __init__(self, job: HilJob, params: Params, link: Link, clock: TickClock, log: StepLog,
                 observers: list[Observer], settings: LinkSettings, *, hold_drive_torque_n_m: float) -> None:
        self.job, self.params, self.link, self.clock = job, params, link, clock
        self.log = log
        self.observers = observers
        self.settings = settings
        self.hold_drive_torque_n_m = hold_drive_torque_n_m
        self.k = 0
        self._done = np.zeros(1, bool)
        self._drop = settings.faults.drop_measurements
        self._applied: Packet | None = None  # newest answer applied
        self._answers: dict[int, Packet] = {}
        self._sent_ns: dict[int, int] = {}
        self._pending: list[tuple[int, TickRecord]] = []
        self._held_signals: dict[str, np.ndarray] = {}
        self._last_heard = time.perf_counter()
        self.rtt_ns: list[int] = []
        self.latency_ns: list[int] = []
        self._answered: dict[int, tuple] = {}  # the payload of every answer, by the tick it answers
        self.counters = {"measurements_sent": 0, "measurements_dropped_injected": 0, "commands_received": 0,
                         "commands_late": 0, "commands_lost": 0, "commands_superseded": 0,
                         "commands_applied_1_tick_old": 0, "commands_applied_older": 0,
                         "commands_applied_ahead_of_the_plant": 0, "edges_dropped": 0,
                         "malformed_packets": 0, "send_errors": 0}

    @property
    def done(self) -> np.ndarray:
        return self._done

    def _receive(self) -> None:
        counters, heard = self.counters, None
        for pkt in self.link.poll():
            if pkt.kind is not Kind.CMD:
                if pkt.kind is Kind.STOP:
                    why = StopReason(pkt.payload[0]).name.lower() if pkt.payload[0] in StopReason._value2member_map_ \
                        else "unknown reason"
                    raise HilError(f"the controller stopped the run at plant tick {self.k} ({why})")
                continue
            heard = time.perf_counter()
            counters["commands_received"] += 1
            seq, payload = pkt.seq, pkt.payload
            self.latency_ns.append(pkt.recv_ns - pkt.sent_ns)
            self._answered[seq] = payload
            sent = self._sent_ns.get(seq)
            if sent is not None:
                self.rtt_ns.append(pkt.recv_ns - sent)
            if self._applied is not None and seq <= self._applied.seq:
                # Arrived after a newer answer was applied: too late to be used.
                counters["commands_superseded"] += 1
                continue
            self._answers[seq] = pkt
        if heard is not None:
            self._last_heard = heard

    def step(self, meas: Measurements | Readings) -> Commands:
        k = self.k
        self.clock.wait(k)
        counters = self.counters
        if k in self._drop:
            counters["measurements_dropped_injected"] += 1
        elif isinstance(meas, Readings):
            body, dropped = readings_body(meas)
            if dropped:
                counters["edges_dropped"] += dropped
            self._sent_ns[k] = self.link.send(Kind.READINGS, k, meas.time_s, body)
            counters["measurements_sent"] += 1
        else:
            values = tuple(float(getattr(meas, name)[0]) for name in MEAS_FIELDS)
            self._sent_ns[k] = self.link.send(Kind.MEAS, k, float(meas.time_s[0]), values)
            counters["measurements_sent"] += 1
        self._receive()
        if k > 0 and time.perf_counter() - self._last_heard > self.settings.lost_timeout_s:
            t = k * self.params.simulation.control_period_s
            raise HilError(f"the controller stopped answering: nothing for {self.settings.lost_timeout_s:g} s "
                           f"(plant tick {k}, t = {t:.3f} s)")
        answers = self._answers
        newest = max(answers) if answers else None
        if k > 0 and (newest is None or newest < k - 1):
            counters["commands_late"] += 1  # the answer to the last tick is not there: the older one is held
        if self._pending:
            self._forward()
        applied = self._applied
        if newest is not None and (applied is None or newest > applied.seq):
            applied = self._applied = answers[newest]
        # Keep the answers a pending record or the next tick may still need (from the oldest pending tick, else
        # from the last tick on).
        keep = min(self._pending[0][0], k - 1) if self._pending else k - 1
        if answers and min(answers) < keep:
            self._answers = {s: p for s, p in answers.items() if s >= keep}
        if applied is not None:
            age = k - applied.seq
            counters["commands_applied_1_tick_old" if age == 1 else (
                "commands_applied_older" if age > 1 else "commands_applied_ahead_of_the_plant")] += 1
            volt, torque = applied.payload[:_NCONTROL]
            self._done[0] = bool(applied.flags & FLAG_DONE)
        else:
            # Before the first answer the bench's outputs hold the state they start in: no shift voltage, the
            # drive motor's present torque.
            volt, torque = 0.0, self.hold_drive_torque_n_m
        return Commands(shift_voltage_v=np.array([volt]), drive_torque_demand_n_m=np.array([torque]), signals={})

    def on_tick(self, record: TickRecord) -> None:
        self.log.on_tick(record)
        if self.observers:
            # The loop reuses its record buffers: keep copies until the tick is passed on with its signals.
            self._pending.append((self.k, dataclasses.replace(record, **{
                f.name: getattr(record, f.name).copy() for f in dataclasses.fields(record)
                if isinstance(getattr(record, f.name), np.ndarray)})))
        self.k += 1

    def _forward(self, final: bool = False) -> None:
        """Pass the pending records on, in order, each with the signals of its measurement's answer: once that has
        arrived, or a newer one (then the last signals are held; before any, the first answer's are used)."""
        n = _NCONTROL
        while self._pending:
            tick, rec = self._pending[0]
            answer = self._answers.get(tick)
            if answer is None:
                later = [s for s in self._answers if s > tick]
                if not later and not final:
                    return
                if not self._held_signals and later:
                    answer = self._answers[min(later)]
            if answer is not None:
                self._held_signals = unpack_signals(answer.payload[n], answer.payload[n + 1:])
            rec.commands = Commands(rec.commands.shift_voltage_v, rec.commands.drive_torque_demand_n_m,
                                    dict(self._held_signals))
            for obs in self.observers:
                obs.on_tick(rec)
            self._pending.pop(0)

    def flush(self) -> None:
        """After the loop: wait briefly for the last answer and pass the last tick on."""
        end = time.perf_counter() + 3 * self.clock.period_ns * 1e-9
        last = self.k - 1
        while last not in self._answers and time.perf_counter() < end:
            self.link.wait(self.clock.period_ns * 1e-9)
            self._receive_quietly()
        self._forward(final=True)
        self.counters["commands_lost"] = len(self._sent_ns.keys() - self._answered.keys())
        self._log_signals()

    def _log_signals(self) -> None:
        """Each logged tick's signals: those of the answer to its measurement, else the last tick's (what the
        controller had when the plant was at that tick); before the first answer, the first answer's."""

        n = _NCONTROL

        def values(tick: int) -> dict[str, float]:
            payload = self._answered[tick]
            return {name: float(v[0]) for name, v in unpack_signals(payload[n], payload[n + 1:]).items()}

        held = values(min(self._answered)) if self._answered else {}
        for tick in range(self.log.ticks):
            if tick in self._answered:
                held = values(tick)
            self.log.set_signals(tick, held)

    def _receive_quietly(self) -> None:
        try:
            self._receive()
        except HilError:
            pass


def run_plant(job: HilJob, params: Params, plant: Plant, settings: LinkSettings, *, real_time_factor: float,
              fingerprint: int) -> PlantOutcome:
    """Wait for the controller, run the job's closed loop in real time (paced at ``real_time_factor``), stop it."""
    period_sim = params.simulation.control_period_s
    period = period_sim / real_time_factor
    link = Link(settings.plant_port, settings.controller_port)
    stopped = False
    process = contextlib.ExitStack()
    try:
        granted = process.enter_context(real_time_process(settings.rt_priority))
        twin = plant_loop(job, params, plant.loop.model, nthread=plant.loop.batch.nthread)
        await_controller(link, fingerprint, settings)
        nticks = round(plant.duration_s / period_sim)
        if plant.loop.sensors is not None:
            plant.loop.sensors.draw_noise_ahead(nticks)  # the loop reads once a tick
        clock = TickClock(period, spin_s=settings.plant_busy_wait_s(period), rest_s=settings.plant_rest_s(period))
        epoch = time.perf_counter_ns() + round(START_LEAD_S * 1e9)
        bench = BenchPlantSide(job, params, link, clock, plant.log, plant.observers, settings,
                               hold_drive_torque_n_m=plant.initial_drive_torque_n_m)
        clock.start(epoch)
        link.send(Kind.START, 0, 0.0, (fingerprint, epoch - time.perf_counter_ns(), clock.period_ns, nticks))
        warm_from = epoch - round(WARM_UP_S * 1e9)
        while (left := warm_from - time.perf_counter_ns()) > 0:
            # A repeated hello: the start was not received yet; answer it again.
            if any(p.kind is Kind.HELLO for p in link.wait(min(0.01, left * 1e-9))):
                link.send(Kind.START, 0, 0.0, (fingerprint, epoch - time.perf_counter_ns(), clock.period_ns, nticks))
        # The first twin tick needs a period left (a tick of the run's pace fits one), at most half the warm-up's
        # time: a slow pace's period is longer than the warm-up.
        warm = _WarmUp(epoch - round(WARM_UP_MARGIN_S * 1e9), plant.initial_drive_torque_n_m,
                       first_tick_ns=min(clock.period_ns, round((WARM_UP_S - WARM_UP_MARGIN_S) * 1e9) // 2))
        twin.run(warm, plant.initial, plant.duration_s)
        bench._last_heard = time.perf_counter()
        meter = CpuMeter()
        meter.start()
        result = plant.loop.run(bench, plant.initial, plant.duration_s, [bench])
        clock.finish()
        meter.stop()
        process.close()
        meter.result["scheduling"] = granted
        bench.flush()
        for _ in range(3):
            link.send(Kind.STOP, bench.k, 0.0, (StopReason.FINISHED,))
        stopped = True
    except KeyboardInterrupt:
        link.send(Kind.STOP, 0, 0.0, (StopReason.INTERRUPTED,))
        stopped = True
        raise
    finally:
        process.close()
        if not stopped:
            link.send(Kind.STOP, 0, 0.0, (StopReason.ERROR,))
        link.close()
    bench.counters["malformed_packets"] = link.malformed
    bench.counters["send_errors"] = link.send_errors
    return PlantOutcome(real_time_factor, period, clock.stats(), bench.counters,
                        quantiles(np.asarray(bench.rtt_ns) * 1e-6), quantiles(np.asarray(bench.latency_ns) * 1e-3),
                        result, bench.k, meter.result, warm.ticks)
