"""The time-varying interference on the sleeve (Sec. 4) and its image in the nominal model's lumped disturbance."""

from __future__ import annotations

import math

import numpy as np

from nsamt_mj.driveline import shift_shaft_inertia_kg_m2
from nsamt_mj.params import DisturbanceParams, Params


def sleeve_force_n(time_s: np.ndarray, p: DisturbanceParams) -> np.ndarray:
    """F_d(t) = F_0 + A·sin(2π f (t − t_on)) for t ≥ t_on, else 0 [N]; positive pushes the sleeve towards ring 2."""
    t = np.asarray(time_s, float)
    phase = 2 * math.pi * p.frequency_hz * (t - p.onset_s)
    return np.where(t >= p.onset_s, p.constant_force_n + p.amplitude_n * np.sin(phase), 0.0)


def sleeve_force_rate_n_per_s(time_s: np.ndarray, p: DisturbanceParams) -> np.ndarray:
    """dF_d/dt [N/s] (the step at the onset excluded)."""
    t = np.asarray(time_s, float)
    w = 2 * math.pi * p.frequency_hz
    return np.where(t >= p.onset_s, p.amplitude_n * w * np.cos(w * (t - p.onset_s)), 0.0)


def lumped_disturbance_rad_per_s3(time_s: np.ndarray, params: Params) -> np.ndarray:
    """The injected force as the nominal model's d: the force on the sleeve is a load F_L = −F_d, so
    d = −L(R_a F_L + L_a F_L')/(L_a J_eq) = L(R_a F_d + L_a F_d')/(L_a J_eq) (DESIGN.md §1.1) [rad/s³]."""
    sa = params.shift_actuator
    j_eq = shift_shaft_inertia_kg_m2(sa, params.sleeve.mass_kg)
    f = sleeve_force_n(time_s, params.disturbance)
    fd = sleeve_force_rate_n_per_s(time_s, params.disturbance)
    return sa.finger_length_m * (sa.resistance_ohm * f + sa.inductance_h * fd) / (sa.inductance_h * j_eq)
