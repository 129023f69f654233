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
class Readings:
    """What reaches the TCU at one tick through the sensor models (``nsamt_mj.sensor_models``). Every value has
    the time it describes beside it (absolute [s]).

    Scalars per simulation are (nsim,); the tone wheel's edges delivered in this tick are (nsim, E), E ≥ 1, padded
    with NaN (``output_time_s`` NaN where there is no edge). Speeds are NaN where the sensor does not measure
    speed (everything but the ideal mode). ``shift_motor_current_a`` is the shift motor driver's current sense.
    """

    time_s: float
    motor_angle_rad: np.ndarray
    motor_speed_rad_per_s: np.ndarray
    motor_time_s: np.ndarray
    drive_torque_n_m: np.ndarray
    drive_torque_time_s: np.ndarray
    output_angle_rad: np.ndarray
    output_speed_rad_per_s: np.ndarray
    output_time_s: np.ndarray
    shift_shaft_angle_rad: np.ndarray
    shift_shaft_time_s: np.ndarray
    shift_motor_current_a: np.ndarray | None = None


@dataclass
class Commands:
    """What a controller commands for the next tick, each (nsim,): the shift motor's voltage and the drive motor's
    torque demand, nothing else (what else acts on the plant is its environment's, ``nsamt_mj.environment``), and
    named per-simulation signals for logging."""

    shift_voltage_v: np.ndarray
    drive_torque_demand_n_m: np.ndarray
    signals: dict[str, np.ndarray] = field(default_factory=dict)


class Controller(Protocol):
    """Anything with ``step(meas) -> Commands`` and a ``done`` mask (nsim,) that ends a simulation early.

    ``meas`` is :class:`Measurements` (the model's sensors, exact) or, where the loop has sensor models,
    :class:`Readings` (what a TCU receives)."""

    def step(self, meas: Measurements | Readings) -> Commands: ...

    @property
    def done(self) -> np.ndarray: ...


@dataclass
class TickRecord:
    """The per-step records of one tick for all simulations: arrays (nsim, substeps, ...); the plant's truth, for
    observers (metrics, traces, Rerun), never for controllers.

    ``qpos``, ``qvel``, ``act``, ``ctrl`` are the state after each step. ``sensordata``, ``xpos`` (nsim, substeps,
    nbody, 3) [m] and ``xquat`` (…, nbody, 4) (w, x, y, z) are MuJoCo's derived fields of each step, computed at the
    state the step started from (as ``Batch.rollout`` records them): the contact forces that acted during the step,
    and the body poses they acted at (None unless the loop records poses: traces, Rerun).
    Records are read-only for observers: the loop reuses their buffers and reads them after the observers.
    """

    time_s: np.ndarray  # (substeps,) times after each step, shared by all simulations
    qpos: np.ndarray
    qvel: np.ndarray
    act: np.ndarray
    ctrl: np.ndarray
    sensordata: np.ndarray
    xpos: np.ndarray | None
    xquat: np.ndarray | None
    commands: Commands
    active: np.ndarray  # (nsim,) simulations that stepped in this tick


class Observer(Protocol):
    """Told every tick's :class:`TickRecord`. The record is read-only: its arrays are the loop's buffers, reused
    for the next tick and read by the loop after the observers (the next tick's contact gate reads ``qvel``), so an
    observer that keeps values copies them and never writes into them."""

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
