r"""The plant's environment: everything that acts on the gearbox that no controller commands or knows.

- **Road load** at the output shaft: each simulation's base load (``driveline.road_load_n_m`` or per simulation),
  an unannounced step (``environment.road_load_step_n_m`` at ``road_load_step_time_s``) and a sinusoidal variation;
  it opposes the output shaft's motion.
- **Sleeve interference** (Sec. 4): the axial force :math:`F_0 + A \sin(2\pi f (t - t_{on}))` on the sleeve
  (``disturbance``; :mod:`nsamt_mj.disturbance`).
- **The real drive motor**: its torque lag and gain differ from the nominal ones the planners assume
  (``drive_motor.true_torque_lag_scale``, ``true_torque_gain``); :func:`plant_model` puts them into the model the
  closed loop steps.

The closed loop owns an :class:`Environment` and writes its controls; the controllers never see it and estimate
what they need (road load from the output shaft's deceleration, Δf from the estimator).
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass

import mujoco
import numpy as np

from nsamt_mj import disturbance
from nsamt_mj.checks import batch_array
from nsamt_mj.params import Params


@dataclass
class EnvironmentControls:
    """The environment's controls of the plant at one tick, (nsim,) each."""

    road_load_n_m: np.ndarray
    """torque of the road on the output shaft [N·m], signed (it opposes the shaft's rotation)."""
    sleeve_disturbance_n: np.ndarray
    """axial interference force on the sleeve [N], positive towards ring 2."""


class Environment:
    """The road load and the sleeve interference of a batch.

    Args:
      params: ``driveline.road_load_n_m``, ``environment`` and ``disturbance``.
      nsim: batch size.
      road_load_n_m: per-simulation base road load (nsim,) [N·m] (≥ 0); None: ``driveline.road_load_n_m``.
    """

    def __init__(self, params: Params, nsim: int, *, road_load_n_m: np.ndarray | float | None = None) -> None:
        self.params = params
        self.nsim = nsim
        base = params.driveline.road_load_n_m if road_load_n_m is None else road_load_n_m
        self.base_road_load_n_m = batch_array("road_load_n_m", np.broadcast_to(base, (nsim,)), (nsim,), copy=True)

    def road_load_magnitude_n_m(self, time_s: np.ndarray | float) -> np.ndarray:
        """The road load's magnitude at ``time_s`` [N·m] (nsim,): base + step + variation."""
        e = self.params.environment
        t = np.broadcast_to(np.asarray(time_s, float), (self.nsim,))
        step = np.where(t >= e.road_load_step_time_s, e.road_load_step_n_m, 0.0)
        ripple = e.road_load_ripple_n_m * np.sin(2.0 * math.pi * e.road_load_ripple_frequency_hz * t)
        return self.base_road_load_n_m + step + ripple

    def controls(self, time_s: np.ndarray | float, output_speed_rad_per_s: np.ndarray) -> EnvironmentControls:
        """The controls for the tick starting at ``time_s``, from the plant's true output speed (nsim,)."""
        t = np.broadcast_to(np.asarray(time_s, float), (self.nsim,))
        load = -self.road_load_magnitude_n_m(t) * np.sign(output_speed_rad_per_s)
        return EnvironmentControls(road_load_n_m=load,
                                   sleeve_disturbance_n=disturbance.sleeve_force_n(t, self.params.disturbance))


def plant_model(model: mujoco.MjModel, params: Params) -> mujoco.MjModel:
    """A copy of ``model`` whose drive motor has the plant's true torque lag and gain (``drive_motor.true_*``).

    The activation stays the lagged demand (what the inverter believes it delivers); the torque on the rotor is
    ``true_torque_gain`` times it. With both at 1 the copy equals the model.
    """
    dm = params.drive_motor
    plant = copy.copy(model)
    a = model.actuator("drive_motor").id
    plant.actuator_dynprm[a, 0] = dm.torque_time_constant_s * dm.true_torque_lag_scale
    plant.actuator_gainprm[a, 0] = model.actuator_gainprm[a, 0] * dm.true_torque_gain
    return plant
