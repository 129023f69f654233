r"""The driveline's derived quantities, each computed in one place: reflected inertias, gear ratios of a shift,
the sleeve's body and the shift actuator's kinematics (Eq. 4).

Everything here is a pure function of :class:`~nsamt_mj.params.Params`; the model (``model.py``), the controllers,
the disturbance model and the metrics all read these instead of repeating the formulas.
"""

from __future__ import annotations

import enum
import math

import numpy as np
from scipy.signal import lfilter

try:
    # The C loop scipy's lfilter runs for a denominator of more than one coefficient, after checks that cost more
    # than the filtering itself at a tick's block size (≈ 45 µs a tick on a cache cold from the physics step).
    from scipy.signal._sigtools import _linear_filter
except ImportError:  # a scipy laid out otherwise: lfilter itself
    _linear_filter = None

from nsamt_mj.errors import ParameterError
from nsamt_mj.params import DrivelineParams, Params, ShiftActuatorParams, TeethParams

SLEEVE_RIM_M = 0.012
"""Radial extent of the sleeve's body beyond the teeth's outer radius (the ring carrying the fork groove) [m]; sets
the sleeve's polar inertia."""


class ShiftDirection(enum.Enum):
    """Which shift."""

    UP = "up"
    """1→2: sleeve from ring 1 to ring 2."""
    DOWN = "down"
    """2→1: sleeve from ring 2 to ring 1."""

    @property
    def old_ring(self) -> int:
        return 1 if self is ShiftDirection.UP else 2

    @property
    def target_ring(self) -> int:
        return 2 if self is ShiftDirection.UP else 1

    @property
    def sign(self) -> float:
        """s: +1 when the sleeve moves towards +z (ring 2)."""
        return 1.0 if self is ShiftDirection.UP else -1.0


def gear_ratios(driveline: DrivelineParams, direction: ShiftDirection) -> tuple[float, float]:
    """(i_old, i_new) = ω_m/ω_gr of the old and the target gear of the shift."""
    dl = driveline
    return (dl.gear1_ratio, dl.gear2_ratio) if direction is ShiftDirection.UP else (dl.gear2_ratio, dl.gear1_ratio)


def sleeve_outer_radius_m(teeth: TeethParams) -> float:
    """Outer radius of the sleeve's body [m]: the teeth's outer radius plus :data:`SLEEVE_RIM_M`."""
    return teeth.outer_radius_m + SLEEVE_RIM_M


def sleeve_polar_inertia_kg_m2(params: Params) -> float:
    r"""The sleeve as a thick ring about the shaft axis, :math:`m (r_i^2 + r_o^2)/2` [kg·m²]."""
    t = params.teeth
    return 0.5 * params.sleeve.mass_kg * (t.inner_radius_m**2 + sleeve_outer_radius_m(t) ** 2)


def input_inertia_kg_m2(params: Params) -> float:
    """J_in seen by the drive motor in neutral: rotor plus both idler gears reflected to the rotor [kg·m²]."""
    dl = params.driveline
    return (params.drive_motor.rotor_inertia_kg_m2 + dl.ring_inertia_kg_m2 / dl.gear1_ratio**2
            + dl.ring_inertia_kg_m2 / dl.gear2_ratio**2)


def output_inertia_kg_m2(params: Params) -> float:
    """Inertia turning with the sleeve: vehicle at the output shaft plus the sleeve itself [kg·m²]."""
    return params.driveline.output_inertia_kg_m2 + sleeve_polar_inertia_kg_m2(params)


def shift_shaft_inertia_kg_m2(shift_actuator: ShiftActuatorParams, sleeve_mass_kg: float, *,
                              rotor_inertia_scale: float = 1.0) -> float:
    r""":math:`J_{eq} = J_m i_s^2 + m_{slv} L^2`: rotor and sleeve reflected to the shift shaft (rigid fork) [kg·m²].

    ``rotor_inertia_scale`` scales J_m (a controller's model of it, DESIGN.md §1.1).
    """
    sa = shift_actuator
    return (sa.rotor_inertia_kg_m2 * rotor_inertia_scale * sa.reduction_ratio**2
            + sleeve_mass_kg * sa.finger_length_m**2)


def sleeve_travel_m(finger_length_m: float, shift_shaft_angle_rad: np.ndarray) -> np.ndarray:
    """x = L·θ_s (Eq. 4): the sleeve position the shift-shaft angle implies with the fork unloaded [m]."""
    return finger_length_m * shift_shaft_angle_rad


def tracking_error_m(finger_length_m: float, shift_shaft_angle_rad: np.ndarray, reference_m: np.ndarray
                     ) -> np.ndarray:
    """L·θ_s − x_ref [m]: the tracking error as the paper measures it, on the shift-shaft angle sensor."""
    return sleeve_travel_m(finger_length_m, shift_shaft_angle_rad) - reference_m


# ------------------------------------------------------------------------------------- the vehicle (shift quality)

JERK_FILTER_CUTOFF_HZ = 20.0
"""Cut-off of the low-pass applied to the vehicle's longitudinal acceleration before the jerk is taken [Hz].

The jerk of the raw acceleration is dominated by the teeth's kHz ringing, which the body, seats and occupants do not
transmit or feel (ISO 2631-1 weights horizontal whole-body vibration down above 2 Hz; shift-quality rating rigs
low-pass the seat-rail acceleration at 10-30 Hz). 20 Hz keeps the half-shaft (shuffle) mode, the 2-10 Hz surge the
occupants feel as the clunk, within 1 dB."""

JERK_FILTER_DAMPING_RATIO = 1.0 / np.sqrt(2.0)
"""ζ of the 2nd-order low-pass: Butterworth, flat pass band and no overshoot of its own beyond 4 %."""


class VehicleCoefficients:
    r"""What turns the vehicle joint's state into the vehicle's longitudinal acceleration, read from the compiled
    model (the half-shaft tendon's stiffness and damping, the vehicle body's inertia) so the metric uses exactly the
    forces MuJoCo integrates, and the wheel radius and final drive from ``params.driveline``.

    :math:`a = \frac{r_w}{i_{fd}}\,\frac{T_{hs} + T_{road}}{J_v}`, :math:`T_{hs} = k\,Δθ + c\,Δω` with
    :math:`Δθ = θ_{out} − θ_v` the half-shaft twist and :math:`T_{road}` the road-load actuator's (signed) torque
    on the vehicle joint; the same as :math:`F/m` with the vehicle mass :math:`m = J_v i_{fd}^2/r_w^2`.
    """

    def __init__(self, model, params: Params) -> None:
        tendon = model.tendon("half_shaft").id
        self.stiffness_n_m_per_rad = float(model.tendon_stiffness[tendon])
        self.damping_n_m_s_per_rad = float(model.tendon_damping[tendon])
        self.vehicle_inertia_kg_m2 = float(model.body_inertia[model.body("vehicle").id, 2])
        dl = params.driveline
        self.metres_per_rad = dl.wheel_radius_m / dl.final_drive_ratio
        """vehicle travel per radian of the vehicle joint (the output shaft's side of the final drive) [m/rad]."""

    def half_shaft_torque_n_m(self, twist_rad: np.ndarray, twist_rate_rad_per_s: np.ndarray) -> np.ndarray:
        """T_hs = k·Δθ + c·Δω, the torque the half-shafts carry from the output shaft to the vehicle [N·m]."""
        return self.stiffness_n_m_per_rad * twist_rad + self.damping_n_m_s_per_rad * twist_rate_rad_per_s

    def acceleration_m_per_s2(self, half_shaft_torque_n_m: np.ndarray, road_torque_n_m: np.ndarray) -> np.ndarray:
        """Longitudinal acceleration of the vehicle at the state [m/s²] (any shape, broadcasting)."""
        return self.metres_per_rad * (half_shaft_torque_n_m + road_torque_n_m) / self.vehicle_inertia_kg_m2


class JerkFilter:
    r"""The 2nd-order low-pass of the acceleration and its exact derivative, the jerk, for a batch, step by step.

    :math:`\ddot y + 2ζω_c\dot y + ω_c^2 y = ω_c^2 a` with :math:`a` held over each step (zero-order hold, the
    exact discretisation): the filtered acceleration is :math:`y` and the jerk :math:`\dot y`, a state of the filter,
    so no differencing adds noise. Initialised at rest on the first sample (:math:`y = a_0`, :math:`\dot y = 0`):
    a run that starts in steady driving shows no start-up jerk.

    Args:
      nsim: simulations (rows of every block).
      dt: sampling period (the physics step) in [s]; the cut-off must be below Nyquist.
      cutoff_hz: ω_c/2π [Hz].
      damping_ratio: ζ in (0, 1).
    """

    def __init__(self, nsim: int, dt: float, *, cutoff_hz: float = JERK_FILTER_CUTOFF_HZ,
                 damping_ratio: float = JERK_FILTER_DAMPING_RATIO) -> None:
        if not 0.0 < cutoff_hz < 0.5 / dt:
            raise ParameterError(f"cutoff_hz = {cutoff_hz!r} must lie in (0, Nyquist = {0.5 / dt:g}) Hz")
        if not 0.0 < damping_ratio < 1.0:
            raise ParameterError(f"damping_ratio = {damping_ratio!r} is invalid; valid range (0, 1)")
        # e^{A·dt} of A = [[0, 1], [−ω², −2ζω]] in closed form (underdamped), and the held input's integral
        # A⁻¹(e^{A·dt} − I)·B, B = [0, ω²]: plain floats, the same bits in every process.
        w = 2.0 * math.pi * cutoff_hz
        sigma, wd = damping_ratio * w, w * math.sqrt(1.0 - damping_ratio**2)
        decay, c, s = math.exp(-sigma * dt), math.cos(wd * dt), math.sin(wd * dt)
        a01 = decay * s / wd
        self._ad = ((decay * (c + sigma / wd * s), a01), (-w * w * a01, decay * (c - sigma / wd * s)))
        self._bd = (1.0 - self._ad[1][1] - 2.0 * sigma * a01, w * w * a01)
        # The same recursion as two 2nd-order transfer functions (one per output) for scipy's C loop: the state
        # x_{n+1} = A_d x_n + B_d a_n read after each update, y = x_0, ẏ = x_1, denominator z² − tr A_d z + det A_d.
        (a00, a01), (a10, a11) = self._ad
        b0, b1 = self._bd
        self._den = np.array([1.0, -(a00 + a11), a00 * a11 - a01 * a10])
        self._num = (np.array([b0, a01 * b1 - a11 * b0]), np.array([b1, a10 * b0 - a00 * b1]))
        # Direct form II transposed at rest under a constant input 1: z = [b_1 − (a_1 + a_2)·G, −a_2·G] with the
        # DC gains G = 1 (acceleration) and 0 (jerk).
        a1, a2 = self._den[1:]
        self._rest = (np.array([self._num[0][1] - (a1 + a2), -a2]), np.array([self._num[1][1], 0.0]))
        self._zi = (np.zeros((nsim, 2)), np.zeros((nsim, 2)))
        self._started = np.zeros(nsim, bool)

    def step(self, acceleration: np.ndarray, active: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Filter one block of samples (nsim, nstep); rows not ``active`` (nsim,) keep their state.

        Returns (filtered acceleration, jerk), each (nsim, nstep), the filter's state after each sample (NaN in the
        rows not ``active``): :meth:`step_rows` of the active rows.
        """
        acc = np.asarray(acceleration, float)
        if active is None:
            return self.step_rows(acc, slice(None))
        rows = np.flatnonzero(active)
        filtered, jerk = np.full(acc.shape, np.nan), np.full(acc.shape, np.nan)
        filtered[rows], jerk[rows] = self.step_rows(acc[rows], rows)
        return filtered, jerk

    def step_rows(self, acceleration: np.ndarray, rows: np.ndarray | slice) -> tuple[np.ndarray, np.ndarray]:
        """Filter one block of samples of the rows ``rows`` alone (an index array or a slice of the batch),
        acceleration (len(rows), nstep); the other rows keep their state. Each row is filtered on its own, so a
        row's numbers do not depend on the rows filtered with it.

        Returns (filtered acceleration, jerk), each (len(rows), nstep), the filter's state after each sample.
        """
        acc = np.asarray(acceleration, float)
        started = self._started[rows]
        if not started.all():
            first = ~started
            ids = np.arange(len(self._started))[rows][first]
            for zi, rest in zip(self._zi, self._rest, strict=True):
                zi[ids] = acc[first, :1] * rest
            self._started[ids] = True
        out = []
        for zi, num in zip(self._zi, self._num, strict=True):
            y, zi[rows] = _filter(num, self._den, acc, zi[rows])
            out.append(y)
        return out[0], out[1]


def _filter(num: np.ndarray, den: np.ndarray, x: np.ndarray, zi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``lfilter(num, den, x, axis=1, zi=zi)`` for float arrays (y, zf), through its C loop where this scipy has
    it under the name lfilter calls (the same numbers: lfilter only checks and converts before it)."""
    global _linear_filter
    if _linear_filter is not None:
        try:
            return _linear_filter(num, den, x, 1, zi)
        except TypeError:  # a scipy whose C loop takes other arguments: lfilter from now on
            _linear_filter = None
    return lfilter(num, den, x, axis=1, zi=zi)
