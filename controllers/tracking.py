"""Shift-actuator tracking: a sleeve trajectory followed by ESO + backstepping, or by the PID baseline.

The controlled output is the shift-shaft angle θ_s (the actuator's only sensor); the reference is the planned
sleeve trajectory divided by the finger length, θ_ref = x_ref/L (Eq. 4), with its first three derivatives.
One tick: ESO update with the angle measured now and the voltage held over the last period, then the law.
"""

from __future__ import annotations

import enum
import functools

import numpy as np

from nsamt_mj import geometry
from nsamt_mj.controllers.backstepping import BacksteppingGains, backstepping_voltage
from nsamt_mj.controllers.eso import ExtendedStateObserver
from nsamt_mj.controllers.nominal import NominalModel
from nsamt_mj.controllers.pid import PIDController, PIDGains
from nsamt_mj.controllers.sleeve_limits import SleeveLimits, trackable_limits
from nsamt_mj.controllers.trajectory import SleeveTrajectory
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import Params


class TrackingLaw(enum.Enum):
    """Which feedback law drives the shift motor."""

    BACKSTEPPING = "backstepping"
    PID = "pid"


_BACKSTEPPING = TrackingLaw.BACKSTEPPING  # a module constant: an Enum member's lookup costs a microsecond a tick


def nominal_model(params: Params) -> NominalModel:
    """The controller's nominal model: the plant's constants times the configured parameter uncertainty."""
    c = params.control
    return NominalModel.from_params(params.shift_actuator, params.sleeve.mass_kg,
                                    inertia_scale=c.nominal_inertia_scale,
                                    resistance_scale=c.nominal_resistance_scale)


TRAJECTORY_HEADROOM = 0.85
"""Share of V the planned trajectories may need on the nominal model; the rest (1.8 V of 12 V, 1.6x what the
default disturbance needs) is left to the feedback for disturbances, friction and model error."""


def sleeve_limits(params: Params) -> SleeveLimits:
    """Kinematic limits of planned sleeve trajectories, trackable within 85 % of V on the nominal model for the
    strokes of a shift (one full stroke, and gear to gear)."""
    stroke = geometry.axial_layout(params.teeth).engaged_m
    return _limits(nominal_model(params), params.shift_actuator.finger_length_m,
                   params.shift_actuator.supply_voltage_v, (stroke, 2 * stroke))


@functools.lru_cache(maxsize=64)
def _limits(model: NominalModel, finger_m: float, volt: float, strokes: tuple[float, ...]) -> SleeveLimits:
    return trackable_limits(model, finger_m, volt, strokes_m=strokes, headroom=TRAJECTORY_HEADROOM)


def hold_trajectory(position_m: np.ndarray, time_s: np.ndarray) -> SleeveTrajectory:
    """Trajectories that hold ``position_m`` (nsim,) from ``time_s`` (nsim,) on."""
    n = len(position_m)
    start = np.stack([position_m, np.zeros(n), np.zeros(n)], axis=1)
    return SleeveTrajectory(time_s, start, np.zeros((n, 1)), np.zeros((n, 1)))


def merge_trajectories(old: SleeveTrajectory, new: SleeveTrajectory, mask: np.ndarray) -> SleeveTrajectory:
    """Rows of ``new`` where ``mask`` (nsim,) is set, of ``old`` elsewhere (segments padded with empty ones)."""
    return _merge(old, new.start_time_s, new.start_state, new.durations_s, new.jerks_m_per_s3, mask)


def _merge(old: SleeveTrajectory, start_time_s: np.ndarray, start_state: np.ndarray, durations_s: np.ndarray,
           jerks_m_per_s3: np.ndarray, mask: np.ndarray) -> SleeveTrajectory:
    """:func:`merge_trajectories` with the new rows' arrays (nsim, ...) as they are, not made a trajectory first."""
    nseg = max(old.durations_s.shape[1], durations_s.shape[1])

    def pad(a: np.ndarray) -> np.ndarray:
        return np.pad(a, ((0, 0), (0, nseg - a.shape[1])))

    m = np.asarray(mask, bool)
    pick = lambda a, b: np.where(m.reshape(-1, *([1] * (a.ndim - 1))), b, a)  # noqa: E731
    return SleeveTrajectory(pick(old.start_time_s, start_time_s), pick(old.start_state, start_state),
                            pick(pad(old.durations_s), pad(durations_s)),
                            pick(pad(old.jerks_m_per_s3), pad(jerks_m_per_s3)))


class ShiftActuatorTracker:
    """Batch tracking controller of the shift motor voltage.

    Args:
      params: parameters (control gains, actuator, nominal-model uncertainty).
      nsim: batch size.
      law: backstepping (with the ESO's state and disturbance estimates) or PID.
    """

    def __init__(self, params: Params, nsim: int, law: TrackingLaw | str = TrackingLaw.BACKSTEPPING) -> None:
        try:
            self.law = TrackingLaw(law)
        except ValueError:
            raise ParameterError(f"law = {law!r} is invalid; valid: "
                                 f"{', '.join(repr(x.value) for x in TrackingLaw)}") from None
        c = params.control
        self.dt = params.simulation.control_period_s
        self.finger_m = params.shift_actuator.finger_length_m
        self.voltage_limit_v = params.shift_actuator.supply_voltage_v
        self.model = nominal_model(params)
        self.limits = sleeve_limits(params)
        self.nsim = nsim
        self.eso = ExtendedStateObserver(self.model, c.eso_bandwidth_rad_per_s, self.dt, nsim)
        self.gains = BacksteppingGains(*c.backstepping_lambda)
        self.pid = PIDController(PIDGains.from_control_params(c), self.dt, nsim,
                                 voltage_limit_v=self.voltage_limit_v)
        self.trajectory = hold_trajectory(np.zeros(nsim), np.zeros(nsim))
        self._u = np.zeros(nsim)
        self.estimate = np.zeros((nsim, 4))
        self.reference = np.zeros((nsim, 4))

    def reset(self, theta0_rad: np.ndarray, time_s: float = 0.0) -> None:
        """Start at rest at shaft angle ``theta0_rad`` (nsim,), holding it."""
        self.eso.reset(theta0_rad)
        self.pid.reset(theta0_rad)
        self._u = np.zeros(self.nsim)
        self.trajectory = hold_trajectory(theta0_rad * self.finger_m, np.full(self.nsim, time_s))

    def follow(self, trajectory: SleeveTrajectory, mask: np.ndarray | None = None) -> None:
        """Follow ``trajectory`` in the simulations of ``mask`` (nsim,) bool (all if None)."""
        m = np.ones(self.nsim, bool) if mask is None else np.asarray(mask, bool)
        self.trajectory = merge_trajectories(self.trajectory, trajectory, m)

    def follow_rows(self, trajectory: SleeveTrajectory, ids: np.ndarray, mask: np.ndarray | None = None) -> None:
        """Follow ``trajectory``, one row per simulation of ``ids`` (n,), in those of them that ``mask`` (nsim,)
        bool selects (all of ``ids`` if None); the others keep their trajectories."""
        self.follow_segments((trajectory.start_time_s, trajectory.start_state, trajectory.durations_s,
                              trajectory.jerks_m_per_s3), ids, mask)

    def follow_segments(self, segments: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray], ids: np.ndarray,
                        mask: np.ndarray | None = None) -> None:
        """:meth:`follow_rows` of the trajectory ``SleeveTrajectory(*segments)`` without making it: (start times
        (n,), start states (n, 3), durations (n, nseg), jerks (n, nseg)), as a plan holds them; the merged
        trajectory checks them."""
        start_time_s, start_state, durations_s, jerks = segments
        nseg = durations_s.shape[1]
        base = self.trajectory
        t0, st = base.start_time_s.copy(), base.start_state.copy()
        dur, jerk = np.zeros((self.nsim, nseg)), np.zeros((self.nsim, nseg))
        t0[ids], st[ids] = start_time_s, start_state
        dur[ids], jerk[ids] = durations_s, jerks
        if mask is None:
            mask = np.zeros(self.nsim, bool)
            mask[ids] = True
        self.trajectory = _merge(base, t0, st, dur, jerk, np.asarray(mask, bool))

    def step(self, time_s: np.ndarray, shaft_angle_rad: np.ndarray) -> np.ndarray:
        """Voltage (nsim,) [V] for the tick starting at ``time_s`` (nsim,) from the measured shaft angle."""
        ref_x = self.trajectory.sample(time_s)
        ref = ref_x / self.finger_m
        z = self.eso.update(shaft_angle_rad, self._u)
        if self.law is _BACKSTEPPING:
            u, _ = backstepping_voltage(ref, z[:, :3], z[:, 3], self.model, self.gains, self.voltage_limit_v,
                                        lyapunov=False)
        else:
            u = self.pid.update(ref[:, 0], shaft_angle_rad)
        self._u = u
        self.estimate = z
        self.reference = ref_x
        return u

    def signals(self) -> dict[str, np.ndarray]:
        """Named per-simulation signals of the last tick, for logging."""
        return {"sleeve_reference_m": self.reference[:, 0].copy(),
                "sleeve_reference_velocity_m_per_s": self.reference[:, 1].copy(),
                "sleeve_reference_acceleration_m_per_s2": self.reference[:, 2].copy(),
                "sleeve_reference_jerk_m_per_s3": self.reference[:, 3].copy(),
                "eso_disturbance_rad_per_s3": self.estimate[:, 3].copy(),
                "eso_shaft_speed_rad_per_s": self.estimate[:, 1].copy(),
                "shift_voltage_command_v": self._u.copy()}
