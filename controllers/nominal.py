r"""Nominal linear model of the shift actuator: the model every shift-actuator controller is designed on.

With a rigid fork the DC motor (Eq. 3), the reduction and the finger (Eq. 4) and the sleeve form one third-order
system in the shift-shaft angle :math:`\theta_s` (Eq. 13)

.. math:: \dddot\theta_s = a\,\dot\theta_s + b\,\ddot\theta_s + c\,u + d,

with :math:`J_{eq} = J_m i_s^2 + m_{slv} L^2` and :math:`B_{eq} = b_m i_s^2` reflected to the shift shaft,

.. math::
    a = -\frac{R_a B_{eq} + K^2 i_s^2}{L_a J_{eq}},\quad
    b = -\Big(\frac{R_a}{L_a} + \frac{B_{eq}}{J_{eq}}\Big),\quad
    c = \frac{K i_s}{L_a J_{eq}},\quad
    d = -\frac{L\,(R_a F_L + L_a \dot F_L)}{L_a J_{eq}},

for an axial load force :math:`F_L` on the sleeve that opposes the push (Eq. 9).

Corrections to the paper (DESIGN.md §1.1):

- Eq. 12-13 divide by :math:`m L^2` where the whole inertia reflected to the shift shaft, :math:`J_{eq}`, belongs.
  With Table 1 the rotor term :math:`J_m i_s^2 = 0.32` kg·m² is 1600 times the sleeve term :math:`m L^2`, so the
  paper's a, b, c are off by orders of magnitude; the corrected model is derived in ``tests/test_nominal.py``.
- The plant is MuJoCo's ``dcmotor``, which uses one constant :math:`K = \sqrt{K_T K_e}`
  (:attr:`~nsamt_mj.params.ShiftActuatorParams.motor_constant`) for torque and back-EMF. The controller's model must
  use the constants the plant really uses, otherwise a model-based law (ESO, backstepping, trajectory limits) is
  biased by construction: with Table 1's :math:`K_T \ne K_e`, c would be 2.45 times too small while a is the same
  (it depends on :math:`K_T K_e = K^2` only).
- Eq. 14 writes the disturbance column of A as -1; with Eq. 13's :math:`+d` and the disturbance as 4th state
  :math:`x_4 = d` it is +1, which is what :meth:`NominalModel.extended_state_space` uses.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import scipy.linalg

from nsamt_mj.driveline import shift_shaft_inertia_kg_m2
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import ShiftActuatorParams


class StateSpace(NamedTuple):
    """Continuous-time :math:`\\dot x = A x + B u + E w`, :math:`y = C x`."""

    A: np.ndarray
    """(n, n) state matrix."""
    B: np.ndarray
    """(n,) input vector for the voltage u [V]."""
    E: np.ndarray
    """(n,) input vector for the disturbance channel w (d in the 3-state model, its rate ḋ in the 4-state one)."""
    C: np.ndarray
    """(n,) output row: the measured shift-shaft angle."""


def _positive(name: str, value: float) -> float:
    if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
        raise ParameterError(f"{name} = {value!r} is invalid; valid range (0, inf)")
    return float(value)


@dataclass(frozen=True)
class NominalModel:
    r"""Third-order nominal model :math:`\dddot\theta_s = a\dot\theta_s + b\ddot\theta_s + c u + d` (Eq. 13).

    a, b < 0 (back-EMF and damping only dissipate) and c > 0 are checked on construction.
    """

    a_per_s2: float
    """a [1/s²]: back-EMF and viscous damping, coefficient of the shaft speed."""
    b_per_s: float
    """b [1/s]: electrical and mechanical time constants, coefficient of the shaft acceleration."""
    c_rad_per_v_s3: float
    """c [rad/(V·s³)]: voltage gain."""
    load_gain_rad_per_n_s3: float = 0.0
    """L·R_a/(L_a·J_eq) [rad/(N·s³)]: d per newton of axial load force on the sleeve."""
    load_rate_gain_rad_per_n_s2: float = 0.0
    """L/J_eq [rad/(N·s²)]: d per N/s of load-force rate."""

    def __post_init__(self) -> None:
        checks = (("a_per_s2", self.a_per_s2 < 0, "(-inf, 0)"), ("b_per_s", self.b_per_s < 0, "(-inf, 0)"),
                  ("c_rad_per_v_s3", self.c_rad_per_v_s3 > 0, "(0, inf)"),
                  ("load_gain_rad_per_n_s3", self.load_gain_rad_per_n_s3 >= 0, "[0, inf)"),
                  ("load_rate_gain_rad_per_n_s2", self.load_rate_gain_rad_per_n_s2 >= 0, "[0, inf)"))
        for name, ok, valid in checks:
            value = getattr(self, name)
            if not (math.isfinite(value) and ok):
                raise ParameterError(f"NominalModel.{name} = {value!r} is invalid; valid range {valid}")

    @classmethod
    def from_params(cls, shift_actuator: ShiftActuatorParams, sleeve_mass_kg: float, *,
                    inertia_scale: float = 1.0, resistance_scale: float = 1.0) -> NominalModel:
        """The model of a rigid-fork actuator, with the controller's view of J_m and R_a scaled.

        Args:
            shift_actuator: the plant's actuator parameters (Table 1).
            sleeve_mass_kg: m_slv [kg].
            inertia_scale: nominal J_m / plant J_m (parameter uncertainty, ControlParams.nominal_inertia_scale).
            resistance_scale: nominal R_a / plant R_a (ControlParams.nominal_resistance_scale).
        """
        m = _positive("sleeve_mass_kg", sleeve_mass_kg)
        j_scale = _positive("inertia_scale", inertia_scale)
        r_scale = _positive("resistance_scale", resistance_scale)
        p = shift_actuator
        i_s, length = p.reduction_ratio, p.finger_length_m
        k = p.motor_constant  # the one constant dcmotor uses for torque and back-EMF
        r_a = p.resistance_ohm * r_scale
        l_a = p.inductance_h
        j_eq = shift_shaft_inertia_kg_m2(p, m, rotor_inertia_scale=j_scale)
        b_eq = p.damping_n_m_s_per_rad * i_s**2
        return cls(a_per_s2=-(r_a * b_eq + k**2 * i_s**2) / (l_a * j_eq),
                   b_per_s=-(r_a / l_a + b_eq / j_eq),
                   c_rad_per_v_s3=k * i_s / (l_a * j_eq),
                   load_gain_rad_per_n_s3=length * r_a / (l_a * j_eq),
                   load_rate_gain_rad_per_n_s2=length / j_eq)

    def disturbance_from_load(self, force_n: np.ndarray, force_rate_n_per_s: np.ndarray) -> np.ndarray:
        """Lumped disturbance d [rad/s³] of an axial load force F_L opposing the push, (nsim,) -> (nsim,).

        d = -L·(R_a·F_L + L_a·F_L')/(L_a·J_eq).
        """
        return -(self.load_gain_rad_per_n_s3 * np.asarray(force_n, dtype=float)
                 + self.load_rate_gain_rad_per_n_s2 * np.asarray(force_rate_n_per_s, dtype=float))

    def inverse_voltage(self, reference: np.ndarray, disturbance: np.ndarray | float = 0.0) -> np.ndarray:
        """Voltage (nsim,) [V] that makes the nominal plant follow a reference exactly (the inverse model).

        reference: (nsim, 4) [θ, θ', θ'', θ'''] [rad, rad/s, rad/s², rad/s³]; disturbance: d (nsim,) [rad/s³].
        u = (θ''' - a θ' - b θ'' - d)/c.
        """
        ref = np.asarray(reference, dtype=float)
        if ref.ndim != 2 or ref.shape[1] != 4:
            raise ParameterError(f"reference has shape {ref.shape}; expected (nsim, 4)")
        return (ref[:, 3] - self.a_per_s2 * ref[:, 1] - self.b_per_s * ref[:, 2]
                - np.asarray(disturbance, dtype=float)) / self.c_rad_per_v_s3

    @property
    def steady_speed_rad_per_s_per_v(self) -> float:
        """Steady-state shaft speed per volt, -c/a [rad/(s·V)] (set θ''' = θ'' = 0, d = 0)."""
        return -self.c_rad_per_v_s3 / self.a_per_s2

    def state_space(self) -> StateSpace:
        """x = [θ_s, θ_s', θ_s''] (Eq. 13): A (3, 3), B (3,), E (3,) for d, C (3,)."""
        a, b = self.a_per_s2, self.b_per_s
        return StateSpace(A=np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, a, b]]),
                          B=np.array([0.0, 0.0, self.c_rad_per_v_s3]),
                          E=np.array([0.0, 0.0, 1.0]),
                          C=np.array([1.0, 0.0, 0.0]))

    def extended_state_space(self) -> StateSpace:
        """x = [θ_s, θ_s', θ_s'', d] (Eq. 14, with +1 in the disturbance column): A (4, 4), B (4,), E (4,) for
        ḋ, C (4,)."""
        a, b = self.a_per_s2, self.b_per_s
        return StateSpace(A=np.array([[0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, a, b, 1.0],
                                      [0.0, 0.0, 0.0, 0.0]]),
                          B=np.array([0.0, 0.0, self.c_rad_per_v_s3, 0.0]),
                          E=np.array([0.0, 0.0, 0.0, 1.0]),
                          C=np.array([1.0, 0.0, 0.0, 0.0]))


def check_dt(dt: float) -> float:
    """dt: sampling period [s]; finite and positive."""
    return _positive("dt", dt)


def zoh(a_matrix: np.ndarray, b_matrix: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Exact zero-order-hold discretisation: x_{k+1} = Φ x_k + Γ w_k for w held constant over each period.

    Args:
        a_matrix: (n, n) continuous state matrix.
        b_matrix: (n, m) continuous input matrix.
        dt: sampling period in [s].

    Returns:
        Φ = exp(A dt) (n, n) and Γ = ∫_0^dt exp(A s) ds B (n, m), from one matrix exponential of the augmented
        matrix [[A, B], [0, 0]]·dt (Van Loan), which needs no inverse of A (singular here: an integrator).
    """
    dt = check_dt(dt)
    n, m = b_matrix.shape
    aug = np.zeros((n + m, n + m))
    aug[:n, :n] = a_matrix
    aug[:n, n:] = b_matrix
    ex = scipy.linalg.expm(aug * dt)
    return ex[:n, :n], ex[:n, n:]
