"""Fixed-rate wall-clock ticks: absolute deadlines on ``time.perf_counter_ns``, and their statistics.

Tick k is due at ``epoch + k·period``. Waiting for it sleeps until ``spin`` before the deadline and busy-waits the
rest, because ``time.sleep`` wakes 50–100 µs late on Linux (timer slack, scheduling) and later under load. Because
the deadlines are absolute, a late tick does not shift the ones after it (no drift); a tick whose work ends after
the next deadline is a deadline miss, and the next tick starts at once (it is already due).
"""

from __future__ import annotations

import contextlib
import ctypes
import gc
import os
import sys
import time
from collections.abc import Iterator

import numpy as np

DEFAULT_SPIN_S = 100e-6
"""Busy-wait before each deadline [s]: longer than a sleep's usual lateness with the timer slack at 1 ns
(:func:`real_time_process`; p90 ≈ 30 µs, against ≈ 85 µs at Linux's default slack of 50 µs, on this project's
2-core machine under load)."""
STALL_S = 2e-3
"""A tick stalled when the process lost at least this much wall time in it [s], and at least a period: woke that
much later than it could have (after its deadline and the previous tick's end), or worked that much longer than the
run's median tick. Two periods of the 1 kHz run, whose own work varies by a fraction of a period while a stall of
the machine takes several; a paced run's work varies by milliseconds (tooth contact), so there it is a period."""
REST_GUARD_NS = 100_000
"""A rest (``TickClock(rest_s=…)``) ends at least this long before the deadline [ns]: a sleep usually wakes up to
≈ 85 µs late (a sleeping virtual CPU now and then milliseconds late: that is what the busy-wait after it avoids)."""
TIMER_SLACK_NS = 1
"""The process's timer slack while it ticks [ns]: Linux lets a normal task's sleep end up to its slack (default
50 µs) late, to batch wake-ups; a tick wants the wake-up it asked for."""
_PR_SET_TIMERSLACK, _PR_GET_TIMERSLACK = 29, 30


class TickClock:
    """Absolute-deadline tick scheduler and recorder.

    Args:
      period_s: tick period in wall-clock time [s].
      spin_s: busy-wait tail before each deadline [s].
      rest_s: sleep at least this long after each tick's work [s] (then busy-wait), as far as the deadline
        leaves room, less :data:`REST_GUARD_NS`: a clock that busy-waits its whole period under SCHED_FIFO would
        exceed the kernel's real-time budget (``/proc/sys/kernel/sched_rt_runtime_us``, 95 % of each second) in a
        run longer than a second and be stopped for the rest of that second.
    """

    def __init__(self, period_s: float, *, spin_s: float = DEFAULT_SPIN_S, rest_s: float = 0.0) -> None:
        self.period_ns = round(period_s * 1e9)
        self.spin_ns = round(spin_s * 1e9)
        self.rest_ns = round(rest_s * 1e9)
        self.epoch_ns = time.perf_counter_ns()
        self._due: list[int] = []
        self._wake: list[int] = []
        self._done: list[int] = []

    def start(self, epoch_ns: int) -> None:
        """Tick 0 is due at ``epoch_ns`` (perf_counter_ns); forget earlier ticks."""
        self.epoch_ns = epoch_ns
        self._due, self._wake, self._done = [], [], []

    def deadline_ns(self, k: int) -> int:
        return self.epoch_ns + k * self.period_ns

    def wait(self, k: int) -> int:
        """Wait until tick k is due; returns the wake time (perf_counter_ns). Closes the previous tick."""
        now = time.perf_counter_ns()
        if self._wake and len(self._done) < len(self._wake):
            self._done.append(now)
        due = self.deadline_ns(k)
        remaining = due - now - self.spin_ns
        if self.rest_ns:
            # As much of the rest as the deadline leaves room for.
            remaining = max(remaining, min(self.rest_ns, due - now - REST_GUARD_NS))
        if remaining > 0:
            time.sleep(remaining * 1e-9)
        now = time.perf_counter_ns()
        while now < due:
            now = time.perf_counter_ns()
        self._due.append(due)
        self._wake.append(now)
        return now

    def finish(self) -> None:
        """The current tick's work is done (call after the last tick)."""
        if self._wake and len(self._done) < len(self._wake):
            self._done.append(time.perf_counter_ns())

    def stats(self) -> dict:
        """Period, jitter, wake latency and work time (p50/p99/max) and the deadline misses of the ticks so far."""
        n = len(self._done)
        due = np.asarray(self._due[:n], np.int64)
        wake = np.asarray(self._wake[:n], np.int64)
        done = np.asarray(self._done[:n], np.int64)
        period = np.diff(wake) * 1e-6
        nominal = self.period_ns * 1e-6
        missed = done > due + self.period_ns
        misses = int(np.sum(missed))
        return {
            "ticks": n,
            "nominal_period_ms": nominal,
            "period_ms": quantiles(period),
            "jitter_us": quantiles(np.abs(period - nominal) * 1e3),
            "wake_latency_us": quantiles((wake - due) * 1e-3),
            "work_ms": quantiles((done - wake) * 1e-6),
            "deadline_misses": misses,
            "deadline_hit_percent": 100.0 * (n - misses) / n if n else None,
            "busy_wait_us": self.spin_ns * 1e-3,
            "rest_us": self.rest_ns * 1e-3,
        } | stalls(due, wake, done, missed, self.period_ns)


def stalls(due: np.ndarray, wake: np.ndarray, done: np.ndarray, missed: np.ndarray, period_ns: int) -> dict:
    """The ticks in which the process stalled (:data:`STALL_S`) and the deadline misses that followed each until a
    tick was on time again (a stalled clock catches up tick by tick), from the ticks' deadlines, wake-ups and ends
    [ns] and their misses (n,) each, at a period of ``period_ns``. The misses are counted either way; this says
    which ones a stall explains."""
    n = len(done)
    if n == 0:
        return {"stalls": 0, "stall_ms": [], "misses_after_stalls": 0}
    previous_end = np.concatenate([due[:1], done[:-1]])
    late_wake = wake - np.maximum(due, previous_end)
    work = done - wake
    lost = late_wake + np.maximum(work - np.median(work), 0)
    stalled = np.flatnonzero(lost >= max(STALL_S * 1e9, period_ns))
    after = np.zeros(n, bool)
    for k in stalled:
        on_time = np.flatnonzero(~missed[k:])
        after[k:k + (on_time[0] if on_time.size else n - k)] = True
    return {"stalls": int(stalled.size), "stall_ms": [round(float(lost[k]) * 1e-6, 2) for k in stalled],
            "misses_after_stalls": int(np.sum(missed & after))}


def quantiles(x: np.ndarray) -> dict[str, float | None]:
    """p50, p99 and max of ``x`` (None for an empty sample)."""
    x = np.asarray(x, float)
    if x.size == 0:
        return {"p50": None, "p99": None, "max": None}
    return {"p50": float(np.percentile(x, 50)), "p99": float(np.percentile(x, 99)), "max": float(np.max(x))}


class CpuMeter:
    """This process's CPU time and the whole machine's busy share between :meth:`start` and :meth:`stop`.

    The machine's share comes from ``/proc/stat`` (all CPUs; None where it does not exist), so what others ran
    during the run is the machine's share minus this run's processes'. Its steal share is the time a virtual
    machine's CPUs were ready but not run by the host: then every process stalls at once, real-time or not
    (counted in the kernel's 10 ms ticks, so a short run sees it coarsely).
    """

    def __init__(self) -> None:
        self._t0 = self._c0 = 0.0
        self._m0: tuple[int, int, int] | None = None
        self.result: dict = {}

    @staticmethod
    def _machine() -> tuple[int, int, int] | None:
        """(busy, steal, total) jiffies of all CPUs since boot."""
        try:
            with open("/proc/stat") as f:
                values = [int(v) for v in f.readline().split()[1:]]
        except (OSError, ValueError):
            return None
        idle = values[3] + (values[4] if len(values) > 4 else 0)
        steal = values[7] if len(values) > 7 else 0
        return sum(values) - idle, steal, sum(values)

    def start(self) -> None:
        self._t0, self._c0, self._m0 = time.perf_counter(), time.process_time(), self._machine()

    def stop(self) -> dict:
        wall = time.perf_counter() - self._t0
        cpu = time.process_time() - self._c0
        m1 = self._machine()
        busy = steal = None
        if self._m0 is not None and m1 is not None and m1[2] > self._m0[2]:
            total = m1[2] - self._m0[2]
            busy = 100.0 * (m1[0] - self._m0[0]) / total
            steal = 100.0 * (m1[1] - self._m0[1]) / total
        self.result = {"wall_time_s": wall, "cpu_time_s": cpu, "cpu_percent_of_one_core": 100.0 * cpu / wall
                       if wall > 0 else None, "machine_busy_percent": busy, "machine_steal_percent": steal,
                       "cpus": os.cpu_count()}
        return self.result


def _threads() -> list[int]:
    """This process's thread ids (the scheduling policy is per thread: MuJoCo's batch workers too)."""
    try:
        return [int(t) for t in os.listdir("/proc/self/task")]
    except OSError:
        return [0]


@contextlib.contextmanager
def realtime_priority(priority: int | None) -> Iterator[str]:
    """Run the block with every thread of this process under ``SCHED_FIFO`` at ``priority`` (1–99; None:
    unchanged), then restore each thread's policy.

    Yields what was granted ("SCHED_FIFO 10", "not requested", or why not). The kernel's real-time throttling
    (``/proc/sys/kernel/sched_rt_runtime_us``) still leaves other work a share of each CPU.
    """
    if priority is None:
        yield "not requested"
        return
    if not hasattr(os, "sched_setscheduler"):
        yield "not available on this system"
        return
    old = {}
    try:
        for tid in _threads():
            old[tid] = (os.sched_getscheduler(tid), os.sched_getparam(tid))
            os.sched_setscheduler(tid, os.SCHED_FIFO, os.sched_param(priority))
    except OSError as exc:
        _restore(old)
        yield f"refused: {exc.strerror}"
        return
    try:
        yield f"SCHED_FIFO {priority} ({len(old)} threads)"
    finally:
        _restore(old)


def _restore(old: dict[int, tuple[int, os.sched_param]]) -> None:
    for tid, (policy, param) in old.items():
        with contextlib.suppress(OSError):  # a thread that has ended
            os.sched_setscheduler(tid, policy, param)


@contextlib.contextmanager
def real_time_process(priority: int | None) -> Iterator[str]:
    """Prepare this process to tick: the garbage collector paused, the timer slack at :data:`TIMER_SLACK_NS` and,
    with ``priority``, ``SCHED_FIFO`` (:func:`realtime_priority`); all undone afterwards.

    Enter it before the handshake: the collection that pauses the collector (``gc.collect``, then ``gc.freeze``
    so that nothing allocated before is scanned again) takes tens of milliseconds, and during the ticks a
    collection of the older generations would cost a deadline. A run of a few thousand ticks allocates far too
    little in reference cycles to need one. Yields what the scheduler granted.
    """
    gc.collect()
    gc.freeze()
    was_enabled = gc.isenabled()
    gc.disable()
    old_slack = _timer_slack(TIMER_SLACK_NS)
    try:
        with realtime_priority(priority) as granted:
            yield granted
    finally:
        if old_slack is not None:
            _timer_slack(old_slack)
        if was_enabled:
            gc.enable()
        gc.unfreeze()


def _timer_slack(ns: int) -> int | None:
    """Set this thread's timer slack [ns] (Linux ``prctl``); returns the previous one, None where unsupported."""
    if not sys.platform.startswith("linux"):
        return None
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        old = libc.prctl(_PR_GET_TIMERSLACK, 0, 0, 0, 0)
        if old < 0 or libc.prctl(_PR_SET_TIMERSLACK, ns, 0, 0, 0) != 0:
            return None
    except (OSError, AttributeError):
        return None
    return int(old)
