"""Settings of a real-time run shared by both processes: ports, timeouts, pacing, and the test hooks for faults."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from nsamt_mj.errors import ParameterError
from nsamt_mj.hil.clock import DEFAULT_SPIN_S
from nsamt_mj.hil.protocol import DEFAULT_CONTROLLER_PORT, DEFAULT_PLANT_PORT

DEFAULT_RT_PRIORITY = 10
"""SCHED_FIFO priority of both sides by default: any; no other real-time task runs on the machine."""
PLANT_BUSY_WAIT_MAX_S = 2e-3
"""The plant's default busy-wait before each deadline at most [s]: the whole period of a 1 kHz run; a paced run's
period (10-20 ms for a shift) sleeps the rest (a paced shift met 100 % of its deadlines either way)."""
PLANT_REST_SHARE = 0.1
"""The share of each period the plant sleeps at least after its tick's work with its default busy-wait
(:class:`LinkSettings`), so that at 1 kHz, where that busy-wait is the whole period, its CPU stays below the kernel's
real-time budget of 95 %."""
ROLES = ("both", "plant", "controller")
"""Which side(s) a command runs: both (two spawned processes), or one of them (the other started separately)."""


@dataclass(frozen=True)
class Faults:
    """Faults injected on purpose (tests, demonstrations), each counted by the side that suffers it.

    Args:
      drop_measurements: plant ticks whose measurement packet is not sent.
      late_controller_ticks: controller ticks that stall for ``late_by_s`` before their work.
      late_by_s: the stall [s] (more than a period makes a deadline miss).
    """

    drop_measurements: frozenset[int] = frozenset()
    late_controller_ticks: frozenset[int] = frozenset()
    late_by_s: float = 2.5e-3


@dataclass(frozen=True)
class LinkSettings:
    """How the two processes find and pace each other.

    Args:
      plant_port, controller_port: UDP ports on 127.0.0.1.
      peer_timeout_s: how long a side waits for the other to appear [s].
      lost_timeout_s: silence of the peer during the run after which it is reported lost [s].
      real_time_factor: simulated time per wall time; None: the plant measures what it can hold.
      controller_phase: the controller's tick within the plant's, as a fraction of the period: the measurement
        sent at the plant's tick is read that much later, its command applied at the plant's next tick.
      spin_s: the controller's busy-wait before each of its deadlines [s].
      plant_spin_s: the plant's busy-wait before each of its deadlines [s]; None: the last
        :data:`PLANT_BUSY_WAIT_MAX_S` of its period, at most the whole period, after a rest of
        :data:`PLANT_REST_SHARE` of it after each tick's work. A sleeping virtual CPU of this project's 2-core
        machine wakes late now and then (0.6-11 ms, the wake-ups of most of the controller's missed deadlines),
        and the plant's work per tick is 0.4-0.7 ms of the 1 ms tick where the controller's is 0.15-0.3, so the
        plant busy-waits; the rest keeps it under the kernel's real-time budget (95 % of each second) in runs
        longer than a second. A given value has no rest (busy-waiting a whole period then runs into that
        budget). Not both sides: with both busy-waiting the host took the machine's CPUs away for 2-35 ms at a
        time (README, Real-time run).
      rt_priority: run each side under SCHED_FIFO at this priority (1–99; None: the normal scheduler). Where it
        is refused (no CAP_SYS_NICE) the run goes on under the normal scheduler and says so. On by default: on a
        2-core machine shared with other jobs the normal scheduler leaves a 1 kHz run next to no deadlines
        (README, Real-time run); the CPU it takes from the rest is the run's own work and busy-waits, for the
        seconds the run lasts (the kernel keeps 5 % of every second for the others).
      pin_cpus: run the plant on the first CPU and the controller on the second (when there are two); off by
        default: on a machine shared with other work a pinned process cannot escape a busy CPU.
    """

    plant_port: int = DEFAULT_PLANT_PORT
    controller_port: int = DEFAULT_CONTROLLER_PORT
    peer_timeout_s: float = 20.0
    lost_timeout_s: float = 2.0
    real_time_factor: float | None = None
    controller_phase: float = 0.5
    spin_s: float = DEFAULT_SPIN_S
    plant_spin_s: float | None = None
    pin_cpus: bool = False
    rt_priority: int | None = DEFAULT_RT_PRIORITY
    faults: Faults = field(default_factory=Faults)

    def plant_busy_wait_s(self, period_s: float) -> float:
        """The plant's busy-wait before each deadline at a tick period of ``period_s`` [s]."""
        return min(period_s, PLANT_BUSY_WAIT_MAX_S) if self.plant_spin_s is None else self.plant_spin_s

    def plant_rest_s(self, period_s: float) -> float:
        """The plant's least sleep after each tick's work at a tick period of ``period_s`` [s] (with its default
        busy-wait; none with a given one)."""
        return PLANT_REST_SHARE * period_s if self.plant_spin_s is None else 0.0

    def __post_init__(self) -> None:
        for name in ("peer_timeout_s", "lost_timeout_s"):
            v = getattr(self, name)
            if not (v > 0 and math.isfinite(v)):
                raise ParameterError(f"{name} = {v!r} must be positive and finite")
        if self.real_time_factor is not None and not (0 < self.real_time_factor <= 1):
            raise ParameterError(f"real_time_factor = {self.real_time_factor!r}; valid range (0, 1]")
        for name in ("spin_s", "plant_spin_s"):
            v = getattr(self, name)
            if v is not None and not (v >= 0 and math.isfinite(v)):
                raise ParameterError(f"{name} = {v!r} must be non-negative and finite [s]")
        if not 0.05 <= self.controller_phase <= 0.95:
            raise ParameterError(f"controller_phase = {self.controller_phase!r}; valid range [0.05, 0.95]")
        if self.rt_priority is not None and not 1 <= self.rt_priority <= 99:
            raise ParameterError(f"rt_priority = {self.rt_priority!r}; valid range [1, 99]")
        for name in ("plant_port", "controller_port"):
            v = getattr(self, name)
            if not 0 <= v <= 65535:
                raise ParameterError(f"{name} = {v!r}; valid range [0, 65535]")
