r"""Backlash take-up that lands gently whatever the sensors and the motor's lag: a closing-speed loop.

Once the full-width flanks overlap, the drive motor turns the target ring onto the sleeve's driving flank
(Δθ = −half window) so that the torque recovery loads closed flanks. A time-optimal landing at zero speed needs a
state known to a fraction of the backlash and a lag known exactly; under noise it either stops short or hits the
flank at the speed its error leaves (measured: 0.6–4 kN·m at the teeth). This law instead tracks a closing speed
that falls with the remaining gap d = Δθ − Δθ_flank,

.. math:: \Delta\omega_{ref}(d) = -\min\bigl(v_{max},\; v_c + \sqrt{2 a\, \max(d, 0)}\bigr),

followed by a reference speed that moves towards it at most at the braking deceleration a, with that rate fed
forward and a proportional speed loop, :math:`T = (\Delta f - \dot{\Delta\omega}_{ref} + k(\Delta\omega -
\Delta\omega_{ref}))/g` (Eq. 20: Δω' = −g·T + Δf). The gap is predicted one motor lag ahead, so braking starts in
time. The flanks meet at about the contact speed v_c whatever the loop's error was on the way, and then stay
pressed together with the small torque k·v_c/g.

A hold h > 0 ends the braking curve h short of the flank with the reference at rest (Δω_ref = 0 for d ≤ h): the ring
waits there, e.g. while the sleeve is still in the ring teeth's lead-in, where a landing's friction and the lead-in's
incline would push the sleeve back; h = 0 is the law above, bit for bit.
"""

from __future__ import annotations

import math

import numpy as np

from nsamt_mj.errors import ParameterError

LEAD_GAIN_PRODUCT = 0.2
"""Largest k·(lag + tick) of the speed loop [-]: a first-order loop behind a delay rings above ≈ 0.3."""


def closing_speed_rad_per_s(gap_rad: np.ndarray, *, max_speed: float, decel: float, contact_speed: float
                            ) -> np.ndarray:
    """|Δω_ref| [rad/s] for the remaining gap [rad] (≤ 0: in contact), the braking curve of ``decel`` [rad/s²]."""
    return np.minimum(max_speed, contact_speed + np.sqrt(2.0 * decel * np.maximum(gap_rad, 0.0)))


class BacklashTakeup:
    """Closing-speed take-up of a batch (module docstring).

    Args:
      accel_gain: g = 1/(i·J_in) [1/(kg·m²)] (Eq. 20).
      torque_limit_n_m: the largest take-up torque [N·m], well below the motor's: it bounds the ring's speed-up.
      flank_rad: Δθ of the driving flank in the wrapped frame [rad] (−half window).
      speed_gain_per_s: k of the speed loop [1/s].
      max_speed_rad_per_s: v_max; decel_rad_per_s2: a; contact_speed_rad_per_s: v_c.
    """

    def __init__(self, accel_gain: float, torque_limit_n_m: float, flank_rad: float, *,
                 speed_gain_per_s: float = 60.0, max_speed_rad_per_s: float = 1.5,
                 decel_rad_per_s2: float = 300.0, contact_speed_rad_per_s: float = 0.1) -> None:
        for name, v in (("accel_gain", accel_gain), ("torque_limit_n_m", torque_limit_n_m),
                        ("speed_gain_per_s", speed_gain_per_s), ("max_speed_rad_per_s", max_speed_rad_per_s),
                        ("decel_rad_per_s2", decel_rad_per_s2), ("contact_speed_rad_per_s", contact_speed_rad_per_s)):
            if not (v > 0 and math.isfinite(v)):
                raise ParameterError(f"{name} = {v!r} is out of range; valid range (0, inf)")
        self.g, self.limit, self.flank = accel_gain, torque_limit_n_m, flank_rad
        self.k, self.v_max, self.decel, self.v_c = (speed_gain_per_s, max_speed_rad_per_s, decel_rad_per_s2,
                                                    contact_speed_rad_per_s)
        self._ref: np.ndarray | None = None

    @property
    def reference_speed_rad_per_s(self) -> np.ndarray:
        """The closing speed the loop tracks now, Δω_ref [rad/s] (nsim,) (≤ 0 closing)."""
        if self._ref is None:
            raise ParameterError("BacklashTakeup.reference_speed_rad_per_s before start")
        return self._ref.copy()

    def gap_rad(self, d_theta_wrapped: np.ndarray) -> np.ndarray:
        """Remaining gap to the driving flank [rad] (nsim,)."""
        return d_theta_wrapped - self.flank

    def start(self, mask: np.ndarray, d_omega: np.ndarray) -> None:
        """Begin the take-up of ``mask`` (bool (nsim,)) from the relative speed it has now."""
        if self._ref is None or self._ref.shape != d_omega.shape:
            self._ref = np.zeros(d_omega.shape)
        self._ref = np.where(mask, d_omega, self._ref)

    def command(self, d_omega: np.ndarray, d_theta_wrapped: np.ndarray, d_f: np.ndarray, *, dt: float,
                lead_s: np.ndarray | float = 0.0, torque_gain: np.ndarray | float = 1.0,
                hold_rad: np.ndarray | float = 0.0) -> np.ndarray:
        """Torque demand [N·m] (nsim,), within ±torque_limit_n_m.

        ``lead_s`` [s]: how long a demand takes to act (the motor's lag and a tick); the braking curve is followed
        by the gap predicted that far ahead, so the braking starts in time, and the speed loop's gain is kept
        below LEAD_GAIN_PRODUCT/lead so that a late motor does not make it ring. ``torque_gain``: the motor's real
        torque gain κ̂ (delivered / demanded), Δω' = −g·κ̂·T + Δf. ``hold_rad`` [rad] (≥ 0, scalar or (nsim,)): the
        ring stops this far short of the flank (module docstring); 0 lands.
        """
        if self._ref is None:
            raise ParameterError("BacklashTakeup.command before start")
        gap = self.gap_rad(d_theta_wrapped) + d_omega * lead_s
        k = np.minimum(self.k, LEAD_GAIN_PRODUCT / np.maximum(lead_s, 1e-9))
        target = -closing_speed_rad_per_s(gap, max_speed=self.v_max, decel=self.decel, contact_speed=self.v_c)
        hold = np.asarray(hold_rad, float)
        if np.any(hold > 0.0):
            held = -closing_speed_rad_per_s(gap - hold, max_speed=self.v_max, decel=self.decel, contact_speed=0.0)
            target = np.where(hold > 0.0, held, target)
        # The reference speed moves towards the braking curve at most at ``decel`` speeding up: its rate is fed
        # forward, so the loop only corrects and can stay slow (a late motor)
        # (twice the curve's deceleration, so the reference keeps up with the curve while braking)
        ref_rate = np.clip((target - self._ref) / dt, -self.decel, 2.0 * self.decel)
        self._ref = self._ref + ref_rate * dt
        torque = (d_f - ref_rate + k * (d_omega - self._ref)) / (self.g * np.asarray(torque_gain, float))
        return np.clip(torque, -self.limit, self.limit)
