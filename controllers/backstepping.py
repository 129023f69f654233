r"""Backstepping tracking law of the shift-shaft angle (Sec. 3.3), corrected (DESIGN.md §1.1).

For the plant :math:`\dot x_1 = x_2,\ \dot x_2 = x_3,\ \dot x_3 = a x_2 + b x_3 + c u + d` (Eq. 13) and a
reference :math:`x_{1d}(t)` with three derivatives, the recursive design of Eq. 27-43 gives, with
:math:`e = x_{1d} - x_1`, :math:`\dot e = \dot x_{1d} - x_2`, :math:`\ddot e = \ddot x_{1d} - x_3`,

.. math::
    \delta = \lambda_1 e + \dot e,\qquad
    \eta = e + \lambda_1 \dot e + \lambda_2 \delta + \ddot e,

.. math::
    u = \big[x_{1d}''' + (1 + \lambda_1\lambda_2)\dot e + (\lambda_1 + \lambda_2)\ddot e + \delta + \lambda_3\eta
        - a x_2 - b x_3 - d\big] / c,

which makes :math:`V_3 = (e^2 + \delta^2 + \eta^2)/2` decay as
:math:`\dot V_3 = -\lambda_1 e^2 - \lambda_2 \delta^2 - \lambda_3 \eta^2` (checked symbolically in
``tests/test_backstepping.py``). The paper's Eq. 44 as printed has second derivatives of the reference where
third derivatives belong and a repeated term; it does not give that :math:`\dot V_3` (the same test shows it).

:math:`V_3` adds terms of different units (:math:`e` in rad, :math:`\delta` in rad/s, :math:`\eta` in rad/s²), as
the paper's construction does (the couplings :math:`e\delta`, :math:`\delta\eta` carry an implicit 1/s): it is a
Lyapunov function of the SI numbers. Saturation to :math:`\pm V` is applied last; while it is active the decay
guarantee does not hold.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from nsamt_mj.checks import batch_array
from nsamt_mj.controllers.nominal import NominalModel
from nsamt_mj.errors import ParameterError


@dataclass(frozen=True)
class BacksteppingGains:
    """λ1, λ2, λ3 > 0 [1/s] of the three recursive steps (the paper's Sec. 4 uses 80, 90, 12)."""

    lambda1_per_s: float
    lambda2_per_s: float
    lambda3_per_s: float

    def __post_init__(self) -> None:
        for name in ("lambda1_per_s", "lambda2_per_s", "lambda3_per_s"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
                raise ParameterError(f"BacksteppingGains.{name} = {value!r} is invalid; valid range (0, inf)")




def backstepping_voltage(reference: np.ndarray, state: np.ndarray, disturbance: np.ndarray, model: NominalModel,
                         gains: BacksteppingGains, voltage_limit_v: float, *, lyapunov: bool = True
                         ) -> tuple[np.ndarray, np.ndarray | None]:
    """Corrected backstepping voltage and the Lyapunov function V3 for a batch.

    Args:
        reference: (nsim, 4) [x1d, x1d', x1d'', x1d'''] of the shaft angle [rad, rad/s, rad/s², rad/s³].
        state: (nsim, 3) [x1, x2, x3] = [θ_s, θ_s', θ_s''] (measured or ESO estimate).
        disturbance: (nsim,) lumped disturbance d [rad/s³] (ESO estimate).
        model: nominal model providing a, b, c.
        gains: λ1, λ2, λ3.
        voltage_limit_v: V > 0, the output is saturated to [-V, V] [V].
        lyapunov: whether to compute V3 (None in its place if not).

    Returns:
        u (nsim,) [V] within ±V, and V3 = (e² + δ² + η²)/2 (nsim,) before saturation is taken into account (or
        None if ``lyapunov`` is false).
        Both are finite for any physically meaningful input (magnitudes far below 1e100 in SI units).
    """
    if not (isinstance(voltage_limit_v, int | float) and math.isfinite(voltage_limit_v) and voltage_limit_v > 0):
        raise ParameterError(f"voltage_limit_v = {voltage_limit_v!r} is invalid; valid range (0, inf)")
    ref = np.asarray(reference, dtype=float)
    if ref.ndim != 2 or ref.shape[1] != 4:
        raise ParameterError(f"reference has shape {ref.shape}; expected (nsim, 4)")
    nsim = ref.shape[0]
    x = np.asarray(state, dtype=float)
    d = np.asarray(disturbance, dtype=float)
    if x.shape != (nsim, 3) or d.shape != (nsim,):
        x, d = batch_array("state", x, (nsim, 3)), batch_array("disturbance", d, (nsim,))  # the error
    l1, l2, l3 = gains.lambda1_per_s, gains.lambda2_per_s, gains.lambda3_per_s
    e = ref[:, 0] - x[:, 0]
    e_dot = ref[:, 1] - x[:, 1]
    e_ddot = ref[:, 2] - x[:, 2]
    delta = l1 * e + e_dot
    eta = e + l1 * e_dot + l2 * delta + e_ddot
    u = (ref[:, 3] + (1 + l1 * l2) * e_dot + (l1 + l2) * e_ddot + delta + l3 * eta
         - model.a_per_s2 * x[:, 1] - model.b_per_s * x[:, 2] - d) / model.c_rad_per_v_s3
    # Every input reaches u: a non-finite one makes it non-finite, so the inputs are checked only then.
    if np.count_nonzero(np.isfinite(u)) != nsim:
        batch_array("reference", ref, (nsim, 4))
        batch_array("state", x, (nsim, 3))
        batch_array("disturbance", d, (nsim,))
    v3 = 0.5 * (e**2 + delta**2 + eta**2) if lyapunov else None
    return u.clip(-voltage_limit_v, voltage_limit_v), v3
