"""The phases of a shift and the batch phase machine that moves simulations between them.

Phases (:class:`ShiftPhase`) of a 1→2 upshift (and mirrored, a 2→1 downshift):

1. DRIVE — in the old gear, the motor drives the vehicle, until the shift command;
2. TORQUE_REDUCTION — the drive torque ramps to zero so the flanks unload; the sleeve's plan starts with it (a
   strategy refuses a shift here, before the sleeve moves, and the motor then keeps driving in the old gear);
3. DISENGAGE — the sleeve leaves the old ring; the drive motor stays torque-free until the sleeve's tips are past
   the old ring's tips (plus a margin);
4. SYNCHRONIZE — the drive motor removes the speed difference to the target ring (how: the strategy);
5. ENGAGE — from the tips meeting (active) or from |Δω| < threshold (conventional) to the flanks overlapping
   enough to carry torque;
6. TORQUE_RECOVERY — the drive torque ramps up in the new gear; the shift ends when the delivered torque is
   there, and the simulation goes on for a settling time so the take-up of the backlash is measured;
7. DONE, or FAILED (refused, blocked) with the reason in :attr:`PhaseMachine.failure`.

The phase of each simulation is an element of an int array holding :class:`ShiftPhase` values (ordered: a
simulation only moves forward).
"""

from __future__ import annotations

import enum
from collections.abc import Sequence
from typing import Protocol

import numpy as np


class ShiftPhase(enum.IntEnum):
    """Phases of a shift, in order."""

    DRIVE = 0
    TORQUE_REDUCTION = 1
    DISENGAGE = 2
    SYNCHRONIZE = 3
    ENGAGE = 4
    TORQUE_RECOVERY = 5
    DONE = 6
    FAILED = 7


DRIVE_I, TORQUE_REDUCTION_I, DISENGAGE_I, SYNCHRONIZE_I = (int(ShiftPhase.DRIVE), int(ShiftPhase.TORQUE_REDUCTION),
                                                           int(ShiftPhase.DISENGAGE), int(ShiftPhase.SYNCHRONIZE))
ENGAGE_I, TORQUE_RECOVERY_I, DONE_I, FAILED_I = (int(ShiftPhase.ENGAGE), int(ShiftPhase.TORQUE_RECOVERY),
                                                 int(ShiftPhase.DONE), int(ShiftPhase.FAILED))
"""The phases as ints, for the per-tick comparisons with a phase array (an Enum member's lookup costs about a
microsecond each time)."""


class PhaseObserver(Protocol):
    """Told every phase entry and every event of a :class:`PhaseMachine` (e.g. ``ShiftTimes``)."""

    def on_phase(self, mask: np.ndarray, phase: ShiftPhase, t: np.ndarray) -> None: ...

    def on_event(self, sim: int, time_s: float, message: str) -> None: ...


class PhaseMachine:
    """The phase of each of ``nsim`` simulations, the reason of each failure, and the observers of both."""

    def __init__(self, nsim: int, observers: Sequence[PhaseObserver] = ()) -> None:
        self.phase = np.full(nsim, ShiftPhase.DRIVE, dtype=np.int64)
        self.entered_s = np.zeros(nsim)
        """when each simulation entered its current phase [s]."""
        self.failure = [""] * nsim
        self.observers = list(observers)
        self._counts: list[int] | None = None

    def count(self, phase: ShiftPhase | int) -> int:
        """How many simulations are in ``phase`` (counted once after each change, for the phase machine's work that
        only simulations in one phase can need)."""
        if self._counts is None:
            self._counts = np.bincount(self.phase, minlength=len(ShiftPhase)).tolist()
        return self._counts[phase]

    def recount(self) -> None:
        """Count again at the next :meth:`count` (after ``phase`` was written other than by :meth:`enter`)."""
        self._counts = None

    @property
    def done(self) -> np.ndarray:
        """(nsim,) bool: finished or failed."""
        return (self.phase == ShiftPhase.DONE) | (self.phase == ShiftPhase.FAILED)

    def in_phase(self, phase: ShiftPhase) -> np.ndarray:
        return self.phase == phase

    def enter(self, mask: np.ndarray, phase: ShiftPhase, t: np.ndarray) -> None:
        """Move the simulations of ``mask`` (nsim,) into ``phase`` at times ``t`` (nsim,)."""
        self.phase[mask] = phase
        self._counts = None
        self.entered_s[mask] = t[mask]
        for obs in self.observers:
            obs.on_phase(mask, phase, t)

    def fail(self, mask: np.ndarray, t: np.ndarray, reason: str) -> None:
        for i in np.flatnonzero(mask):
            self.failure[i] = reason
            self._event(int(i), float(t[i]), reason)
        self.enter(mask, ShiftPhase.FAILED, t)

    def note(self, mask: np.ndarray, t: np.ndarray, messages: list[str]) -> None:
        """An event per simulation of ``mask``, one message each (in the order of the simulations)."""
        for i, msg in zip(np.flatnonzero(mask), messages, strict=True):
            self._event(int(i), float(t[i]), msg)

    def _event(self, sim: int, time_s: float, message: str) -> None:
        for obs in self.observers:
            obs.on_event(sim, time_s, message)
