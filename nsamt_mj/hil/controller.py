"""The controller process: the offline run's controller object, stepped at a fixed wall-clock rate on the
measurements that arrive over the bench link.

At each of its ticks (absolute deadlines, phase-locked to the plant's by the start packet and offset by
``controller_phase`` of a period) tick k reads the measurement of the plant's tick k, steps the controller once at
t_k = k·T and sends the command. A measurement that is not there in time is replaced by the newest older one (a
stale sensor value) and counted; so are measurements that arrive late or never, and ticks whose work overruns the
next deadline (a late controller catches up, tick by tick: its commands then arrive too late to be used).

A shift's TCU reads the sensor models' readings (READINGS packets): a late packet is still delivered, with the
next one (its tone-wheel edges are the TCU's own captures; the inverter's values are the newest), and a tick
without any new packet gets the last values with their own timestamps and no edge.
"""

from __future__ import annotations

import contextlib
import time
from dataclasses import dataclass

import numpy as np

from nsamt_mj.hil.clock import CpuMeter, TickClock, quantiles, real_time_process
from nsamt_mj.hil.job import HilJob, make_controller, sequencer_summary
from nsamt_mj.hil.protocol import (
    CONTROL_FIELDS,
    FLAG_DONE,
    MEAS_FIELDS,
    HilError,
    Kind,
    Link,
    Packet,
    StopReason,
    merged_readings,
    pack_signals,
    stale_readings,
)
from nsamt_mj.hil.settings import LinkSettings
from nsamt_mj.interfaces import Measurements, Readings
from nsamt_mj.params import Params


@dataclass
class ControllerOutcome:
    """What the controller process measured (picklable)."""

    timing: dict
    counters: dict
    compute_us: dict
    measurement_latency_us: dict
    response_us: dict
    sequencer: dict | None
    steps: int
    cpu: dict
    """this process's CPU time and the machine's busy share during the ticks (:class:`CpuMeter`)."""


def await_plant(link: Link, fingerprint: int, settings: LinkSettings) -> tuple[int, int]:
    """Say hello until the plant answers with the start; returns (the plant's tick 0 as perf_counter_ns, period ns).
    HilError after the peer timeout."""
    deadline = time.perf_counter() + settings.peer_timeout_s
    while time.perf_counter() < deadline:
        link.send(Kind.HELLO, 0, 0.0, (fingerprint,))
        for pkt in link.wait(0.05):
            if pkt.kind is Kind.START:
                fp, first_in_ns, period_ns, _ = pkt.payload
                if fp != fingerprint:
                    raise HilError("the plant runs a different job (fingerprints differ): give both sides the same "
                                   "--job, --strategy, --shift, --initial-angle-deg and --config")
                age_ns = time.time_ns() - pkt.recv_ns
                return time.perf_counter_ns() - age_ns + first_in_ns, period_ns
            if pkt.kind is Kind.STOP:
                raise HilError("the plant stopped before the run started")
    raise HilError(f"no plant appeared on {link.peer[0]}:{link.peer[1]} within {settings.peer_timeout_s:g} s "
                   f"(controller on port {link.port}); start it with `nsamt-mj hil --role plant` and the same "
                   f"options, or use --role both")


def _measurements(values: tuple[float, ...], time_s: float) -> Measurements:
    fields = {name: np.array([v]) for name, v in zip(MEAS_FIELDS, values, strict=True)}
    return Measurements(time_s=np.array([time_s]), **fields)


def _sensor_input(new: list[Packet], held: Packet | None, last: Measurements | Readings | None, time_s: float
                  ) -> Measurements | Readings | None:
    """What the controller reads at ``time_s``: from the packets not yet delivered (oldest first), else from the
    last one delivered (``held``, read as ``last``); None before the first packet."""
    if new:
        if new[-1].kind is Kind.READINGS:
            return merged_readings(time_s, [p.payload for p in new if p.kind is Kind.READINGS])
        return _measurements(new[-1].payload, time_s)
    if held is None:
        return None
    if held.kind is Kind.MEAS:
        return _measurements(held.payload, time_s)
    return stale_readings(last, time_s)


def run_controller(job: HilJob, params: Params, settings: LinkSettings, *, fingerprint: int) -> ControllerOutcome:
    """Build the job's controller, wait for the plant, run until the plant's stop."""
    controller = make_controller(job, params)
    link = Link(settings.controller_port, settings.plant_port)
    faults = settings.faults
    counters = {"steps": 0, "ticks_before_first_measurement": 0, "stale_ticks": 0, "measurements_received": 0,
                "measurements_late": 0, "measurements_lost": 0, "late_ticks_injected": 0,
                "malformed_packets": 0, "send_errors": 0}
    compute_ns: list[int] = []
    latency_ns: list[int] = []
    response_ns: list[int] = []
    received: set[int] = set()
    stale: list[int] = []
    period_sim = params.simulation.control_period_s
    stopped = False
    priority = contextlib.ExitStack()
    try:
        granted = priority.enter_context(real_time_process(settings.rt_priority))
        epoch, period_ns = await_plant(link, fingerprint, settings)
        clock = TickClock(period_ns * 1e-9, spin_s=settings.spin_s)
        clock.start(epoch + round(settings.controller_phase * period_ns))
        meter = CpuMeter()
        meter.start()
        waiting: dict[int, Packet] = {}
        held: Packet | None = None
        sensed: Measurements | Readings | None = None
        last_heard = time.perf_counter() + 0.5
        k = 0
        stop = None
        while stop is None:
            clock.wait(k)
            if k in faults.late_controller_ticks:
                counters["late_ticks_injected"] += 1
                end = time.perf_counter() + faults.late_by_s
                while time.perf_counter() < end:
                    pass
            for pkt in link.poll():
                if pkt.kind is Kind.STOP:
                    stop = pkt.payload[0]
                elif pkt.kind in (Kind.MEAS, Kind.READINGS):
                    last_heard = time.perf_counter()
                    counters["measurements_received"] += 1
                    received.add(pkt.seq)
                    latency_ns.append(pkt.recv_ns - pkt.sent_ns)
                    if pkt.seq < k:
                        counters["measurements_late"] += 1
                    waiting[pkt.seq] = pkt
            if stop is not None:
                break
            # Tick k reads the measurement of the plant's tick k; when it is not there (late, lost) the newest
            # older one, as a controller reads a sensor that has not been updated. Every tick steps once, at its
            # own time, so the controller's observer and planners keep their time base.
            new = [waiting[s] for s in sorted(waiting) if s <= k]
            if k not in waiting and sensed is not None:
                stale.append(k)
            waiting = {s: p for s, p in waiting.items() if s > k}
            sensed = _sensor_input(new, held, sensed, k * period_sim)
            if new:
                held = new[-1]
            if sensed is None:
                counters["ticks_before_first_measurement"] += 1
            else:
                t0 = time.perf_counter_ns()
                cmd = controller.step(sensed)
                compute_ns.append(time.perf_counter_ns() - t0)
                mask, values = pack_signals(cmd.signals)
                controls = tuple(float(np.asarray(getattr(cmd, name))[0]) for name in CONTROL_FIELDS)
                flags = FLAG_DONE if bool(np.all(controller.done)) else 0
                sent = link.send(Kind.CMD, k, k * period_sim, (*controls, mask, *values), flags)
                if held.seq == k:
                    response_ns.append(sent - held.recv_ns)
                counters["steps"] += 1
            if time.perf_counter() - last_heard > settings.lost_timeout_s:
                raise HilError(f"the plant stopped sending: nothing for {settings.lost_timeout_s:g} s "
                               f"(controller tick {k})")
            k += 1
        clock.finish()
        meter.stop()
        meter.result["scheduling"] = granted
        priority.close()
        stopped = True
        if stop != StopReason.FINISHED:
            why = StopReason(stop).name.lower() if stop in StopReason._value2member_map_ else "unknown reason"
            raise HilError(f"the plant stopped the run ({why}) after {counters['steps']} controller steps")
    except KeyboardInterrupt:
        link.send(Kind.STOP, 0, 0.0, (StopReason.INTERRUPTED,))
        stopped = True
        raise
    finally:
        priority.close()
        if not stopped:
            link.send(Kind.STOP, 0, 0.0, (StopReason.ERROR,))
        link.close()
    last = max(received, default=-1)
    counters["measurements_lost"] = last + 1 - len(received)
    # The ticks after the plant's last one (its stop on the way) are not stale samples.
    counters["stale_ticks"] = sum(1 for s in stale if s <= last)
    counters["malformed_packets"] = link.malformed
    counters["send_errors"] = link.send_errors
    return ControllerOutcome(clock.stats(), counters, quantiles(np.asarray(compute_ns) * 1e-3),
                             quantiles(np.asarray(latency_ns) * 1e-3), quantiles(np.asarray(response_ns) * 1e-3),
                             sequencer_summary(controller), counters["steps"], meter.result)
