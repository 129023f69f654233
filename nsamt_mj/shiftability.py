r"""Shiftability of a blind push: analytic clash and blocking probabilities of the dog clutch, the references that
a study's simulated rates are set beside (``experiments/shiftability_conventional.py``).

**Clash** (a tooth contact before the full-width flanks overlap). The relative angle Δθ at which the tips meet is
uniform over one pitch :math:`p = 2\pi/N`. Pushed straight in at Δω = 0, the sleeve passes without contact only if
Δθ lies in the free window of width :math:`w_f` (the backlash, :func:`~nsamt_mj.geometry.backlash_rad`), so

.. math:: P_\text{clash}(0) = b = 1 - w_f/p

(the blocked fraction of the pitch). With a speed difference Δω the teeth turn by :math:`|\Delta\omega|\,t_c`
while the sleeve crosses the tip-and-chamfer zone, from the tips meeting (:math:`x = h_{ca}`) to the flanks
overlapping (:math:`x = H_l`), a depth :math:`h_{fd,s} + h_{fd,r}` (Eq. 23) crossed at the axial speed
:math:`v_{ax}` in :math:`t_c = (h_{fd,s} + h_{fd,r})/v_{ax}`. Δθ must stay in the window during the whole
crossing, which leaves a set of starting angles of width :math:`w_f - |\Delta\omega| t_c`:

.. math:: P_\text{clash} = \min\!\left(1,\; b + \frac{|\Delta\omega|\, t_c}{p}\right).

The window is taken at its narrowest (the full-width flanks); the chamfers widen it towards the tips, so the
reference is an upper bound for a sleeve that is not slowed by the contact.

**Blocked** (the tips butt and stay: the sleeve does not reach full depth). A chamfer face at β from the shaft axis
turns an axial push F into a circumferential force F·cot β on the free ring (the drive motor is released), and the
ring slides off into the gap whenever :math:`\cot\beta > \mu` (60° and μ = 0.1: 0.58 > 0.1): a chamfer contact
never blocks. Only the flat tip lands (width :math:`w_l`) can hold the sleeve: lands overlap when Δθ is within
:math:`\delta_l = \arctan(w_{l}/2r_i) + \arctan(w_{l}/2r_i)` of head-on, a zone of width :math:`2\delta_l` per pitch.
On the lands only the speed difference moves the teeth sideways, against the land friction
:math:`\mu F r_m` that decelerates the free ring side (:math:`J_r`, the drive motor and both idlers reflected to the
target ring) at :math:`\alpha = \mu F r_m / J_r`. Within the engagement timeout T the lands slide by

.. math:: s = |\Delta\omega|\,\tau - \tfrac12 \alpha \tau^2, \qquad \tau = \min(T, |\Delta\omega|/\alpha),

and the sleeve escapes onto a chamfer if the distance to the land's edge in the sliding direction, uniform in
:math:`[0, 2\delta_l]`, is shorter than s. Hence

.. math:: P_\text{blocked} = \frac{\max(0,\; 2\delta_l - s)}{p},

largest (:math:`2\delta_l/p`) at Δω → 0 and zero once :math:`\Delta\omega^2/2\alpha \ge 2\delta_l` (Coulomb
friction; F the shift actuator's stall force at the sleeve, the most the fork can press). This is the published
trend of Bóka, Márialigeti, Lovas and Trencséni (2010), "Face dog clutch engagement at low mismatch speed",
Periodica Polytechnica Transportation Engineering 38(1), 29–35: engagement becomes uncertain at low mismatch speed
because the tips butt and stay, and its success probability rises with the initial mismatch speed.

All functions take numpy arrays (broadcast together) and return arrays; angles [rad], speeds [rad/s], times [s].
"""

from __future__ import annotations

import math

import numpy as np

from nsamt_mj import geometry
from nsamt_mj.controllers.tracking import sleeve_limits
from nsamt_mj.controllers.trajectory import plan_move
from nsamt_mj.driveline import ShiftDirection, gear_ratios, input_inertia_kg_m2
from nsamt_mj.params import Params, TeethParams


def clash_probability(delta_omega_rad_per_s: np.ndarray | float, *, pitch_rad: np.ndarray | float,
                      free_window_rad: np.ndarray | float, crossing_time_s: np.ndarray | float) -> np.ndarray:
    r""":math:`\min(1, 1 - w_f/p + |\Delta\omega|\,t_c/p)`: probability of a clash of a blind push at a uniformly
    random relative angle [-]; ``free_window_rad`` w_f is the backlash, ``crossing_time_s`` t_c the time the sleeve
    takes through the tip-and-chamfer zone."""
    p = np.asarray(pitch_rad, float)
    sweep = np.abs(np.asarray(delta_omega_rad_per_s, float)) * np.asarray(crossing_time_s, float)
    return np.clip(1.0 - np.asarray(free_window_rad, float) / p + sweep / p, 0.0, 1.0)


def land_sweep_rad(delta_omega_rad_per_s: np.ndarray | float, *, decel_rad_per_s2: np.ndarray | float,
                   timeout_s: np.ndarray | float) -> np.ndarray:
    r"""How far butting tip lands slide over each other [rad]: :math:`|\Delta\omega|\tau - \alpha\tau^2/2`,
    :math:`\tau = \min(T, |\Delta\omega|/\alpha)` (the ring side stopped by the land friction, or the timeout)."""
    w = np.abs(np.asarray(delta_omega_rad_per_s, float))
    a = np.asarray(decel_rad_per_s2, float)
    tau = np.minimum(np.asarray(timeout_s, float), w / a)
    return w * tau - 0.5 * a * tau**2


def blocked_probability(delta_omega_rad_per_s: np.ndarray | float, *, pitch_rad: np.ndarray | float,
                        land_zone_rad: np.ndarray | float, decel_rad_per_s2: np.ndarray | float,
                        timeout_s: np.ndarray | float) -> np.ndarray:
    r""":math:`\max(0, 2\delta_l - s)/p`: probability that the tips butt on their lands and stay [-];
    ``land_zone_rad`` is 2δ_l (:func:`land_zone_rad`), s the :func:`land_sweep_rad`."""
    s = land_sweep_rad(delta_omega_rad_per_s, decel_rad_per_s2=decel_rad_per_s2, timeout_s=timeout_s)
    return np.maximum(0.0, np.asarray(land_zone_rad, float) - s) / np.asarray(pitch_rad, float)


# --- the constants of the references from a parameter set ------------------------------------------------------

def land_zone_rad(teeth: TeethParams) -> float:
    r"""2δ_l: width of the band of Δθ around head-on in which the tip lands overlap [rad] (at the inner radius,
    where the angular widths are largest, as :func:`~nsamt_mj.geometry.clash_half_angle_rad`)."""
    half = math.atan(teeth.tip_land_width_m / (2 * teeth.inner_radius_m))
    return 2 * (half + half)


def chamfer_zone_depth_m(teeth: TeethParams) -> float:
    """h_fd,s + h_fd,r: axial depth from the tips meeting to the flanks overlapping [m] (Eq. 23)."""
    layout = geometry.axial_layout(teeth)
    return layout.flanks_overlap_m - layout.tips_meet_m


def push_crossing_time_s(params: Params, direction: ShiftDirection | str = ShiftDirection.UP) -> float:
    """t_c of the conventional push: the time its planned move (from the old ring's clearing point to full depth)
    spends between the tips meeting and the flanks overlapping [s]; the sleeve unhindered by contact."""
    layout = geometry.axial_layout(params.teeth)
    start = -layout.tips_meet_m + params.shift.clear_margin_m
    traj = plan_move(np.array([start]), np.array([layout.engaged_m]), limits=sleeve_limits(params))

    def reaches(x_m: float) -> float:  # a rest-to-rest move is monotone: bisection on its position
        lo, hi = 0.0, float(traj.durations_s.sum())
        while hi - lo > 1e-7:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if traj.sample(np.array([mid]))[0, 0] < x_m else (lo, mid)
        return 0.5 * (lo + hi)

    return reaches(layout.flanks_overlap_m) - reaches(layout.tips_meet_m)


def ring_side_inertia_kg_m2(params: Params, direction: ShiftDirection | str = ShiftDirection.UP) -> float:
    """J_r: drive motor and both idler gears reflected to the target ring, J_in·i_new² [kg·m²]."""
    _, i_new = gear_ratios(params.driveline, ShiftDirection(direction))
    return input_inertia_kg_m2(params) * i_new**2


def actuator_stall_force_n(params: Params) -> float:
    """The most the shift actuator presses the sleeve: K_T·V/R_a·i_s/L [N] (the motor stalled at full voltage)."""
    sa = params.shift_actuator
    return sa.torque_constant_n_m_per_a * sa.supply_voltage_v / sa.resistance_ohm * sa.reduction_ratio \
        / sa.finger_length_m


def land_friction_decel_rad_per_s2(params: Params, direction: ShiftDirection | str = ShiftDirection.UP) -> float:
    """α = μ·F·r_m/J_r: deceleration of the free ring side by the friction of butting tip lands [rad/s²]."""
    t = params.teeth
    r_m = 0.5 * (t.inner_radius_m + t.outer_radius_m)
    return (params.contact.friction_coefficient * actuator_stall_force_n(params) * r_m
            / ring_side_inertia_kg_m2(params, direction))


def wilson_interval(hits: np.ndarray | int, trials: np.ndarray | int, *, z: float = 1.96
                    ) -> tuple[np.ndarray, np.ndarray]:
    """(low, high) Wilson score interval of a binomial rate hits/trials [-], 95 % for z = 1.96; NaN where there
    are no trials. Unlike the normal approximation it stays within [0, 1] and is not empty at 0 or n hits."""
    k, n = np.asarray(hits, float), np.asarray(trials, float)
    with np.errstate(invalid="ignore", divide="ignore"):
        phat = k / n
        denom = 1 + z**2 / n
        centre = (phat + z**2 / (2 * n)) / denom
        half = z * np.sqrt(phat * (1 - phat) / n + z**2 / (4 * n**2)) / denom
    return np.clip(centre - half, 0.0, 1.0), np.clip(centre + half, 0.0, 1.0)
