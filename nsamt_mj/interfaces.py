"""The closed loop's types: what a controller reads, what it returns, what observers receive.

Core of the package: the controllers (``nsamt_mj.controllers``) and the application (shift, metrics, Rerun, studies)
both depend on these, and these depend on nothing but numpy, so the controllers never import the loop that runs
them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np


@dataclass
class Measurements:
    """What the controllers may read at a tick, each (nsim,): the model's sensors (``nsamt_mj.sensors``), nothing
    else. Angles [rad], speeds [rad/s].

    ``shift_shaft_*`` is the shift actuator's angle sensor; ``motor_*`` the drive motor's resolver; ``output_*``
    the output shaft (= sleeve) angle and speed sensor; ``shift_motor_current_a`` the shift motor's current and
    ``drive_torque_n_m`` the drive motor's delivered torque. The truth a TCU cannot see (the sleeve's axial
    position, the rings' angles) is only in :class:`TickRecord`, for metrics.
    """

    time_s: np.ndarray
    shift_shaft_angle_rad: np.ndarray
    shift_shaft_speed_rad_per_s: np.ndarray
    motor_angle_rad: np.ndarray
    motor_speed_rad_per_s: np.ndarray
    output_angle_rad: np.ndarray
    output_speed_rad_per_s: np.ndarray
    shift_motor_current_a: np.ndarray
    drive_torque_n_m: np.ndarray


@dataclass
class Commands:
    """Controls for the next tick, each (nsim,), and named per-simulation signals for logging."""

    shift_voltage_v: np.ndarray
    drive_torque_demand_n_m: np.ndarray
    road_load_n_m: np.ndarray
    sleeve_disturbance_n: np.ndarray
    signals: dict[str, np.ndarray] = field(default_factory=dict)


class Controller(Protocol):
    """Anything with ``step(meas) -> Commands`` and a ``done`` mask (nsim,) that ends a simulation early."""

    def step(self, meas: Measurements) -> Commands: ...

    @property
    def done(self) -> np.ndarray: ...


@dataclass
class TickRecord:
    """The per-step records of one tick for all simulations: arrays (nsim, substeps, ...); the plant's truth, for
    observers (metrics, traces, Rerun), never for controllers.

    ``qpos``, ``qvel``, ``act``, ``ctrl`` are the state after each step. ``sensordata``, ``xpos`` (nsim, substeps,
    nbody, 3) [m] and ``xquat`` (…, nbody, 4) (w, x, y, z) are MuJoCo's derived fields of each step, computed at the
    state the step started from (as ``Batch.rollout`` records them): the contact forces that acted during the step,
    and the body poses they acted at.
    """

    time_s: np.ndarray  # (substeps,) times after each step, shared by all simulations
    qpos: np.ndarray
    qvel: np.ndarray
    act: np.ndarray
    ctrl: np.ndarray
    sensordata: np.ndarray
    xpos: np.ndarray
    xquat: np.ndarray
    commands: Commands
    active: np.ndarray  # (nsim,) simulations that stepped in this tick


class Observer(Protocol):
    def on_tick(self, record: TickRecord) -> None: ...


@dataclass
class RunResult:
    """Outcome of a batch run."""

    nsim: int
    duration_s: float
    steps: int
    failed: np.ndarray  # (nsim,) bool
    failure_reason: list[str]
    end_time_s: np.ndarray  # (nsim,) when each simulation stopped (done, failed or the end)
