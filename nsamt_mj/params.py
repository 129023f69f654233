"""All parameters of the NSAMT simulation: frozen, validated dataclasses with SI units in every name.

Defaults: the shift actuator is the paper's Table 1 verbatim. Everything the paper does not give is chosen here and
each choice carries its source or reason beside the field (see also the README, "Parameters").

A configuration is a (partial) TOML file whose tables are the groups below::

    [teeth]
    tooth_count = 18

Unknown keys, wrong types and out-of-range values raise :class:`~nsamt_mj.errors.ParameterError` naming the key, the
value and the valid range.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import tomllib
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import tomli_w

from nsamt_mj.errors import ParameterError, PlantOnlyError

_INF = math.inf


def _p(default: Any, doc: str, lo: float = -_INF, hi: float = _INF, *, lo_open: bool = False,
       hi_open: bool = False, choices: tuple[str, ...] | None = None) -> Any:
    """A dataclass field with a documented valid range ``lo .. hi`` (open or closed ends) or a set of choices."""
    return field(default=default, metadata={"doc": doc, "lo": lo, "hi": hi, "lo_open": lo_open,
                                            "hi_open": hi_open, "choices": choices})


def _positive(default: float, doc: str) -> Any:
    return _p(default, doc, 0.0, _INF, lo_open=True)


def _nonneg(default: float, doc: str) -> Any:
    return _p(default, doc, 0.0, _INF)


def _range_text(md: dict) -> str:
    if md.get("choices"):
        return "one of " + ", ".join(repr(c) for c in md["choices"])
    lo, hi = md["lo"], md["hi"]
    left = "(" if md["lo_open"] or lo == -_INF else "["
    right = ")" if md["hi_open"] or hi == _INF else "]"
    return f"{left}{lo:g}, {hi:g}{right}"


def _check_value(key: str, value: Any, md: dict) -> None:
    if md.get("choices"):
        if value not in md["choices"]:
            raise ParameterError(f"{key} = {value!r} is invalid; valid: {_range_text(md)}")
        return
    values = value if isinstance(value, tuple) else (value,)
    for v in values:
        if not math.isfinite(v):
            raise ParameterError(f"{key} = {value!r} is not finite; valid range {_range_text(md)}")
        lo, hi = md["lo"], md["hi"]
        bad_lo = v <= lo if md["lo_open"] else v < lo
        bad_hi = v >= hi if md["hi_open"] else v > hi
        if bad_lo or bad_hi:
            raise ParameterError(f"{key} = {value!r} is out of range; valid range {_range_text(md)}")


class _Group:
    """Mixin: type and range validation of every field on construction."""

    _group_name: typing.ClassVar[str] = ""

    def __post_init__(self) -> None:
        hints = typing.get_type_hints(type(self))
        for f in dataclasses.fields(self):  # type: ignore[arg-type]
            key = f"{self._group_name}.{f.name}"
            value = getattr(self, f.name)
            value = _coerce(key, value, hints[f.name])
            object.__setattr__(self, f.name, value)
            _check_value(key, value, f.metadata)
        self._check()

    def _check(self) -> None:
        """Cross-field checks of one group; overridden where needed."""


def _coerce(key: str, value: Any, hint: Any) -> Any:
    """Accept ints for floats and lists for tuples (TOML has no tuples); reject everything else that mismatches."""
    origin = typing.get_origin(hint)
    if hint is bool:
        if not isinstance(value, bool):
            raise ParameterError(f"{key} = {value!r} has type {type(value).__name__}; expected bool")
        return value
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ParameterError(f"{key} = {value!r} has type {type(value).__name__}; expected int")
        return value
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise ParameterError(f"{key} = {value!r} has type {type(value).__name__}; expected float")
        return float(value)
    if hint is str:
        if not isinstance(value, str):
            raise ParameterError(f"{key} = {value!r} has type {type(value).__name__}; expected str")
        return value
    if origin is tuple:
        args = typing.get_args(hint)
        if not isinstance(value, list | tuple) or len(value) != len(args):
            raise ParameterError(f"{key} = {value!r}; expected a list of {len(args)} numbers")
        return tuple(_coerce(key, v, a) for v, a in zip(value, args, strict=True))
    if origin is types.UnionType:
        raise ParameterError(f"{key}: union types are not supported")
    return value


@dataclass(frozen=True)
class ShiftActuatorParams(_Group):
    """DC-motor shift actuator, the paper's Table 1 (Eq. 3-4)."""

    _group_name: typing.ClassVar[str] = "shift_actuator"

    supply_voltage_v: float = _positive(12.0, "V_bat, also the voltage bound of every controller [V] (Table 1)")
    torque_constant_n_m_per_a: float = _positive(0.02, "K_T [N·m/A] (Table 1)")
    back_emf_constant_v_s_per_rad: float = _positive(
        0.12, "K_e [V·s/rad] (Table 1; differs from K_T, see README: MuJoCo uses K = sqrt(K_T·K_e) for both)")
    resistance_ohm: float = _positive(0.47, "R_a armature resistance [Ω] (Table 1)")
    inductance_h: float = _positive(0.0216, "L_a armature inductance [H] (Table 1)")
    rotor_inertia_kg_m2: float = _positive(0.0008, "J_m [kg·m²] (Table 1 prints kg/m², a typo)")
    reduction_ratio: float = _positive(20.0, "i_s, two-stage reduction motor → shift shaft [-] (Table 1)")
    finger_length_m: float = _positive(0.02, "L, shift finger length: x_slv = L·θ_s [m] (Table 1)")
    damping_n_m_s_per_rad: float = _nonneg(0.005, "b_m motor viscous damping [N·m·s/rad] (Table 1 prints N·m/rad)")

    @property
    def motor_constant(self) -> float:
        """K = sqrt(K_T·K_e) [N·m/A = V·s/rad]: the single constant MuJoCo's dcmotor uses for torque and back-EMF."""
        return math.sqrt(self.torque_constant_n_m_per_a * self.back_emf_constant_v_s_per_rad)


@dataclass(frozen=True)
class SleeveParams(_Group):
    """Engaging sleeve and shift fork."""

    _group_name: typing.ClassVar[str] = "sleeve"

    mass_kg: float = _positive(
        0.5, "m_slv; not in the paper. A steel sleeve of ~100 mm outer diameter and ~20 mm width weighs 0.4-0.6 kg")
    hub_friction_n: float = _nonneg(
        5.0, "f_s, Coulomb sliding friction of the sleeve on the hub splines (Eq. 1); oiled splines, a few N. "
             "Modelled as MuJoCo frictionloss with a friction reference decay of 1/dt (solreffriction = (2·dt, 1)) "
             "and impedance 0.9999, so it sticks below f_s and never pushes with the motion (README, Contact)")
    fork_stiffness_n_per_m: float = _positive(
        5.0e5, "k_fork, shift fork + finger compliance; cast/steel forks measure 1e5-1e6 N/m at the pads")
    fork_damping_ratio: float = _nonneg(0.05, "structural damping ratio of the fork mode (sleeve on fork spring)")
    fork_rigid: bool = _p(False, "True: sleeve and shift shaft are tied by an equality (rigid fork limit case)")

    @property
    def fork_damping_n_s_per_m(self) -> float:
        """Viscous damping of the fork spring from its damping ratio [N·s/m]."""
        return 2.0 * self.fork_damping_ratio * math.sqrt(self.fork_stiffness_n_per_m * self.mass_kg)


@dataclass(frozen=True)
class TeethParams(_Group):
    """Dog teeth of the sleeve and of both gear rings (identical rings for gear 1 and gear 2).

    Teeth are straight-sided prisms (constant tangential width, like straight dog teeth), radial extent
    ``inner_radius_m .. outer_radius_m``, with a roof chamfer at the tip of angle β_dog measured from the shaft axis
    (Eq. 23) and an optional flat tip land.
    """

    _group_name: typing.ClassVar[str] = "teeth"

    tooth_count: int = _p(24, "N teeth on the sleeve and on each ring; DESIGN's 2x24-tooth reference model", 2, 200)
    inner_radius_m: float = _positive(0.040, "inner (root-side) radius of the tooth band [m]")
    outer_radius_m: float = _positive(0.044, "outer radius of the tooth band [m]")
    sleeve_tooth_width_m: float = _positive(
        0.003, "W of a sleeve tooth, tangential [m]; with the ring teeth 43 % of the pitch stays free (backlash)")
    ring_tooth_width_m: float = _positive(0.003, "W_dog of a ring tooth, tangential [m] (Eq. 23)")
    chamfer_angle_rad: float = _p(
        math.radians(60.0),
        "β_dog, chamfer face angle from the shaft axis (Eq. 23); 60° gives F_circ/F_axial = cot β = 0.577",
        0.0, math.pi / 2, lo_open=True, hi_open=True)
    tip_land_width_m: float = _nonneg(0.0004, "flat land left at the tooth tip, tangential [m]; 0 = pointed roof")
    axial_clearance_m: float = _positive(
        0.0005, "h_ca, axial tip-to-tip gap between sleeve teeth and each ring's teeth in neutral [m] (Eq. 23); "
                "small, as in compact dog clutches, because the Table 1 actuator is slow (J_m·i_s² = 0.32 kg·m²)")
    engagement_overlap_m: float = _positive(
        0.0015, "full-width flank overlap at full engagement [m]; the sleeve's full stroke follows from it")
    sleeve_tooth_length_m: float = _positive(0.012, "axial length of a (double-ended) sleeve tooth, tip to tip [m]")
    ring_tooth_length_m: float = _positive(0.008, "axial length of a ring tooth, tip to root [m]")

    def _check(self) -> None:
        if self.outer_radius_m <= self.inner_radius_m:
            raise ParameterError(
                f"teeth.outer_radius_m = {self.outer_radius_m!r} must exceed teeth.inner_radius_m = "
                f"{self.inner_radius_m!r}")
        for name in ("sleeve_tooth_width_m", "ring_tooth_width_m"):
            w = getattr(self, name)
            if self.tip_land_width_m >= w:
                raise ParameterError(
                    f"teeth.tip_land_width_m = {self.tip_land_width_m!r} must be smaller than teeth.{name} = {w!r}")
            if w >= self.inner_radius_m:
                raise ParameterError(f"teeth.{name} = {w!r} must be smaller than teeth.inner_radius_m")
        pitch = 2 * math.pi / self.tooth_count
        occupied = (2 * math.atan(self.sleeve_tooth_width_m / (2 * self.inner_radius_m))
                    + 2 * math.atan(self.ring_tooth_width_m / (2 * self.inner_radius_m)))
        if occupied >= pitch:
            raise ParameterError(
                f"teeth do not fit the pitch: teeth.tooth_count = {self.tooth_count} gives a pitch of "
                f"{math.degrees(pitch):.3f}° but a sleeve and a ring tooth occupy {math.degrees(occupied):.3f}° at "
                f"teeth.inner_radius_m = {self.inner_radius_m}; use fewer or narrower teeth (valid: occupied < pitch)")
        h_fd = (max(self.sleeve_tooth_width_m, self.ring_tooth_width_m) - self.tip_land_width_m) / (
            2 * math.tan(self.chamfer_angle_rad))
        if self.ring_tooth_length_m <= h_fd + self.engagement_overlap_m:
            raise ParameterError(
                f"teeth.ring_tooth_length_m = {self.ring_tooth_length_m!r} must exceed chamfer height + "
                f"engagement overlap = {h_fd + self.engagement_overlap_m:.6g} m")
        if self.sleeve_tooth_length_m / 2 <= h_fd + self.engagement_overlap_m:
            raise ParameterError(
                f"teeth.sleeve_tooth_length_m = {self.sleeve_tooth_length_m!r} must exceed 2·(chamfer height + "
                f"engagement overlap) = {2 * (h_fd + self.engagement_overlap_m):.6g} m")


@dataclass(frozen=True)
class DrivelineParams(_Group):
    """Gear rings, drive-motor shaft coupling and the vehicle seen at the output shaft."""

    _group_name: typing.ClassVar[str] = "driveline"

    gear1_ratio: float = _positive(2.5, "i_1 = ω_m/ω_gr1; a 2-speed EV gearbox step of 1.67 (before the final drive)")
    gear2_ratio: float = _positive(1.5, "i_2 = ω_m/ω_gr2")
    ring_inertia_kg_m2: float = _positive(0.004, "inertia of each idler gear with its dog ring [kg·m²]")
    output_inertia_kg_m2: float = _positive(
        8.4, "J_out, vehicle at the output shaft: 1500 kg, 0.30 m wheels, final drive 4: 1500·0.3²/4² [kg·m²]; "
             "behind the half-shafts (half_shaft_stiffness_n_m_per_rad)")
    output_shaft_inertia_kg_m2: float = _positive(
        0.02, "gearbox side of the half-shafts at the output shaft: output shaft and final-drive pinion (~0.005) "
              "plus crown wheel and differential (~0.2 kg·m² at the wheels)/4² [kg·m²]; estimate from steel parts")
    half_shaft_stiffness_n_m_per_rad: float = _positive(
        760.0, "k_hs, torsional stiffness of both half-shafts seen at the output shaft: solid steel shafts "
               "Ø 25 mm × 0.5 m, k = G·π·d⁴/(32·L) = 6.1 kN·m/rad each (G = 79.3 GPa, Roark's Formulas for Stress "
               "and Strain, Table 10.1 case 1), two in parallel at the wheels, /(final drive 4)² [N·m/rad]")
    half_shaft_damping_ratio: float = _nonneg(
        0.1, "ζ of the half-shaft (shuffle) mode in gear 1; tyres and bushings make it lightly damped, 0.05-0.2")
    road_load_n_m: float = _nonneg(
        20.0, "T_load at the output shaft: ~270 N rolling + aero at 40 km/h · 0.30 m / 4 [N·m]")
    output_speed_rad_per_s: float = _positive(
        100.0, "output shaft speed when the shift starts: 29 km/h with the wheels and final drive above [rad/s]")
    wheel_radius_m: float = _positive(
        0.30, "r_w, dynamic rolling radius of the driven wheels (a 205/55 R16 tyre: 0.30 m) [m]; with "
              "final_drive_ratio turns the vehicle joint's motion into the vehicle's longitudinal motion")
    final_drive_ratio: float = _positive(
        4.0, "i_fd = ω_output/ω_wheel, the final drive between the output shaft and the wheels (EV reducers 3.5-4.5)")


@dataclass(frozen=True)
class DriveMotorParams(_Group):
    """Traction motor that synchronises the target gear (torque-controlled)."""

    _group_name: typing.ClassVar[str] = "drive_motor"

    rotor_inertia_kg_m2: float = _positive(0.045, "J of a ~80 kW PMSM rotor with its input shaft [kg·m²]")
    torque_limit_n_m: float = _positive(250.0, "T_max, peak torque of the same class of motor [N·m] (Eq. 22)")
    torque_time_constant_s: float = _positive(
        0.002, "first-order lag of delivered vs demanded torque: current loop + inverter, 1-3 ms [s]")
    drive_torque_n_m: float = _nonneg(
        40.0, "motor torque in gear 1 before the shift; reduced to zero in the torque-reduction phase [N·m]")
    true_torque_lag_scale: float = _p(
        1.0, "the plant's torque lag / torque_time_constant_s: the real inverter's lag differs from the nominal one "
             "the planners assume (temperature, DC-link voltage, flux weakening) [-]", 0.0, 20.0, lo_open=True)
    true_torque_gain: float = _p(
        1.0, "the plant's delivered / demanded torque: torque-constant error of the real motor (magnet temperature, "
             "±5-10 % over the range); the inverter's delivered-torque estimate does not see it [-]", 0.2, 2.0)


@dataclass(frozen=True)
class ContactParams(_Group):
    """Tooth contact: every tooth contact is a spring-damper with a physical stiffness in N/m.

    MuJoCo's soft contact is run in its penalty limit (impedance d ≪ 1/N, one contact point per tooth pair, README
    "Contact model"): each contact then carries f = K_c·penetration + C_c·rate independently of the effective mass
    and of the other contacts, under a held load as at an impact. The ring teeth are two convex pieces each: the
    roof (tip land and chamfer) with the axial stiffness and the flank with the flank stiffness.
    """

    _group_name: typing.ClassVar[str] = "contact"

    axial_stiffness_n_per_m: float = _positive(
        5.0e7, "K_ax, axial stiffness of a ring's tooth roofs with all N teeth touching (tip lands, chamfers) [N/m], "
               "shared equally by the N contacts. Tooth compression E·A/L of one 3 × 4 × 8 mm steel tooth is "
               "3e8 N/m (×N in parallel), so the axial path is set by the gear's axial support in series: deep-groove "
               "ball bearings under light axial load are of the order of 1e7-1e8 N/m (Harris & Kotzalas, "
               "Rolling Bearing Analysis, 5th ed. 2007). At most 1.2e8 N/m is resolved at dt = 2e-5 s on "
               "the 0.5 kg sleeve (20 steps per contact period)")
    flank_stiffness_n_per_m: float = _positive(
        2.0e7, "K_fl, circumferential stiffness of one engaged tooth pair at its flanks [N/m]: the single-tooth "
               "stiffness of solid steel spur gears, c' ≈ 14 N/(mm·µm) per unit face width (ISO 6336-1, basic "
               "rack profile), times the 1.5 mm engaged flank length; the N flanks act in parallel")
    damping_ratio: float = _p(
        0.5, "ζ of the axial contact mode (the sleeve on K_ax): restitution 0.30 (a spring-damper separating at zero "
             "force), oil-damped steel", 0.0, 2.0)
    flank_damping_ratio: float = _p(
        0.5, "ζ of the flank mode (the ring's side of the gear meshes against the output shaft on N·K_fl, ~1 kHz): "
             "restitution 0.30 as the axial contact; at 0.15 (restitution 0.65) a landing after a torque step "
             "rattles for tens of ms, at 0.3 it settles to 1.4 % in 5 ms, at 0.5 to 0.02 %", 0.0, 2.0)
    friction_coefficient: float = _nonneg(
        0.1, "μ, lubricated hardened steel on steel. Coulomb above a slip of μ·f_n/C, viscous below: C is the "
             "contact damping times friction_impedance_ratio at the tip lands and chamfers, m_slv/(N·40 µs) on the "
             "flanks (tooth_contact)")
    impedance: float = _p(
        1.0e-4, "solimp d0 = dwidth of the tooth contacts: ≪ 1/N so that each contact is an independent spring "
                "(penalty limit: the undamped tip impact is 0.4 % off v·√(K·m) at 1e-4, 2.6 % at 1e-3, 10 % at "
                "1e-2)", 0.0, 0.01, lo_open=True)
    friction_impedance_ratio: float = _p(
        4.0, "MuJoCo impratio: a tooth contact's friction rows are regularised this many times less than its normal "
             "row. A sliding contact is on its friction cone's surface, where MuJoCo's elliptic cone adds "
             "μ·(friction wanted beyond the cone)/impratio to the normal force, a force that does not depend on the "
             "penetration: at 1, 7 of the 10 N a loaded flank carried while the sleeve slid along it at 0.14 m/s "
             "(μ·C·v), the spring 0.1 N, and the contact was lost for single steps. The flank pairs' friction damping "
             "is divided by it (the same friction below the cone, tooth_contact). The roofs' friction rows use their "
             "contact damping C_ax/N, which it multiplies: 4 keeps N·impratio·C_ax/N·dt/m_slv ≤ 1 at dt = 2e-5 s "
             "(their friction explicit and monotone)", 1.0, 100.0)
    margin_m: float = _nonneg(0.0, "collision margin [m]; 0 so contact starts at geometric touch")


@dataclass(frozen=True)
class SimulationParams(_Group):
    """Time stepping."""

    _group_name: typing.ClassVar[str] = "simulation"

    timestep_s: float = _p(2.0e-5, "physics step [s]; must resolve the contact period (≥ 20 steps per period)",
                           1e-7, 1e-3)
    control_period_s: float = _p(1.0e-3, "controller tick [s]: the paper's 1 kHz HIL rate", 1e-5, 0.1)
    integrator: str = _p("implicitfast", "MuJoCo integrator", choices=("implicitfast", "Euler", "RK4", "implicit"))
    colliding_sleeve_teeth: int = _p(
        0, "sleeve teeth that collide, evenly spaced (the others are drawn only, or not built with visual_geoms "
           "off), with each contact's spring scaled so the ring's summed force and torque are unchanged; rounded "
           "up to a divisor of teeth.tooth_count. "
           "0: all teeth for single shifts and recordings, 1 in studies (only the axial force and the torque "
           "about the axis act on the joints, and they sum alike over any number of teeth); "
           "≥ tooth_count: all", 0, 1000)
    contact_gate: bool = _p(
        False, "run the control ticks in which no sleeve tooth can touch a ring tooth (axially apart, or inside the "
               "gaps' clash-free window, with a guard) without MuJoCo's collision detection: the same steps bit for "
               "bit, at about half the cost of a free step; but a batch with this per-simulation option steps on one "
               "thread, so it is on only where a batch runs on one thread anyway (a study's worker processes)")
    visual_geoms: bool = _p(
        True, "build the geoms that are only drawn (the bodies' shapes, the sleeve teeth that do not collide); off "
              "in a study's batches, which nobody draws: the same steps bit for bit (the bodies' inertials are "
              "explicit, so geoms carry no mass) without those geoms' kinematics")
    contact_point_sensors: bool = _p(
        True, "the sensors of each ring's largest individual contacts (8 slots of 13 values a ring: 208 of the 246 "
              "sensor values, recorded at every step), read by traces, recordings and validation only; off in a "
              "study's batches: the same steps bit for bit, with a sixth of the records to write and read per tick")

    @property
    def substeps(self) -> int:
        """Physics steps per control tick."""
        return round(self.control_period_s / self.timestep_s)

    def _check(self) -> None:
        n = self.control_period_s / self.timestep_s
        if abs(n - round(n)) > 1e-6 * n or round(n) < 1:
            raise ParameterError(
                f"simulation.control_period_s = {self.control_period_s!r} must be a whole multiple of "
                f"simulation.timestep_s = {self.timestep_s!r}")


@dataclass(frozen=True)
class ControlParams(_Group):
    """Shift-actuator tracking control: ESO + backstepping (Sec. 3.2-3.3) and the PID baseline."""

    _group_name: typing.ClassVar[str] = "control"

    backstepping_lambda: tuple[float, float, float] = _p(
        (80.0, 90.0, 12.0), "λ1, λ2, λ3 of the backstepping law (the paper's Sec. 4 values)", 0.0, _INF, lo_open=True)
    eso_bandwidth_rad_per_s: float = _positive(
        400.0, "ω_o: all four ESO poles at -ω_o (bandwidth parametrisation). 400: the smallest tracking error on the "
               "default shift-shaft sensor (18 bit, noise; nsamt-mj track: RMS 0.0023 mm; 700: 0.028 mm, the "
               "observer's ω_o⁴ gain on the quantisation makes the law chatter at the voltage limits; 300: 0.0032 "
               "mm); with an exact sensor 700 gives 0.0012 mm. 4·atan(ω/ω_o) = 28° of lag on the 8 Hz default "
               "disturbance, ω_o·dt = 0.4 at 1 kHz")
    pid_kp_v_per_rad: float = _nonneg(
        31.0, "PID proportional gain on the shift-shaft angle [V/rad]. All four PID defaults are "
              "nsamt_mj.controllers.pid.tune_pid on the nominal model of the default actuator and sleeve "
              "(loop shaping: gain "
              "crossover 15 rad/s, phase margin 45°, T_i = 4·T_d, T_f = T_d/10, the 1 ms hold delay included), "
              "rounded")
    pid_ki_v_per_rad_s: float = _nonneg(102.0, "PID integral gain [V/(rad·s)] (tune_pid, see pid_kp_v_per_rad)")
    pid_kd_v_s_per_rad: float = _nonneg(2.35, "PID derivative gain [V·s/rad] (tune_pid, see pid_kp_v_per_rad)")
    pid_derivative_filter_s: float = _positive(
        0.0076, "time constant of the PID's derivative filter, T_d/10 [s] (tune_pid, see pid_kp_v_per_rad)")
    nominal_inertia_scale: float = _positive(
        1.0, "controller's nominal J_m / plant's J_m: parameter uncertainty of the nominal model (Sec. 3.3)")
    nominal_resistance_scale: float = _positive(1.0, "controller's nominal R_a / plant's R_a")


@dataclass(frozen=True)
class DisturbanceParams(_Group):
    """Time-varying interference force on the sleeve (Sec. 4): F_d(t) = F_0 + A·sin(2π f t) from onset on."""

    _group_name: typing.ClassVar[str] = "disturbance"

    constant_force_n: float = _p(10.0, "F_0, e.g. drag of the oil and detent spring [N]")
    amplitude_n: float = _nonneg(30.0, "A, amplitude of the oscillating part, e.g. driveline vibration [N]")
    frequency_hz: float = _nonneg(8.0, "f of the oscillating part [Hz]")
    onset_s: float = _nonneg(0.0, "time the disturbance starts [s]")


@dataclass(frozen=True)
class ShiftParams(_Group):
    """The shift sequence (Sec. 2.1, 3.1) and its metrics."""

    _group_name: typing.ClassVar[str] = "shift"

    command_time_s: float = _nonneg(0.01, "time of the shift command; before it the motor drives in the old gear [s]")
    torque_ramp_time_s: float = _positive(
        0.01, "duration of the torque-reduction and torque-recovery ramps of the drive motor [s]")
    conventional_speed_threshold_rad_per_s: float = _positive(
        3.0, "conventional strategy: push the sleeve in once |Δω| is below this (≈ 30 rpm) [rad/s]")
    clear_margin_m: float = _nonneg(
        0.1e-3, "axial distance past the old ring's tooth tips before the drive motor may apply torque [m]")
    alignment_margin_s: float = _nonneg(
        0.005, "spare time planned between the drive motor's earliest alignment and the sleeve's arrival [s]; "
               "covers a change of the best tooth gap between planning and start (up to pitch/|Δω| = 4 ms)")
    max_sync_time_s: float = _positive(
        0.3, "a shift whose synchronisation would take longer is refused before the sleeve leaves the gear [s]")
    engage_timeout_s: float = _positive(
        0.2, "engagement counts as blocked if full depth is not reached this long after the tips meet [s]")
    clash_force_threshold_n: float = _positive(
        20.0, "axial tooth force above which a contact before the flanks overlap counts as a clash event [N]; "
              "above the friction-only level (< 5 N) and far below a clash (hundreds of N)")
    recovery_torque_n_m: float = _nonneg(
        40.0, "drive torque restored in the new gear (same motor torque as before the shift) [N·m]")
    settle_time_s: float = _nonneg(
        0.04, "simulated after the torque is recovered, so the flanks' take-up of the backlash is in the metrics [s]")
    end_when_settled: bool = _p(
        False, "True: a recovered shift ends once its contact metrics have settled (torque peak behind, the teeth "
               "carrying the torque, ring and sleeve turning together), at the latest settle_time_s after the "
               "recovery: 2-7 % fewer physics steps, the same contact peaks and times, but the vehicle's "
               "acceleration and jerk peaks of the half-shafts' wind-up come later and are cut")


@dataclass(frozen=True)
class SensorParams(_Group):
    """What the controllers read: sensor models between MuJoCo's exact state and the TCU (``nsamt_mj.sensors``).

    The drive motor's resolver and delivered-torque estimate come from the inverter over CAN; the tone wheel on the
    output shaft and the shift-shaft angle sensor are the TCU's own inputs. Every sample carries the time it
    describes. ``mode = "ideal"`` gives the controllers the exact state at the tick instead (for comparison).
    """

    _group_name: typing.ClassVar[str] = "sensors"

    mode: str = _p("realistic", "realistic: the models below; ideal: the exact state at the tick, no delay",
                   choices=("realistic", "ideal"))
    seed: int = _p(0, "seed of every sensor's noise and of the tone wheel's pitch errors; each simulation's streams "
                      "depend only on it and the simulation's id", 0, 2**31 - 1)
    resolver_bits_per_electrical_rev: int = _p(
        12, "resolution of the resolver-to-digital converter per electrical revolution: 10/12/14/16 bit "
            "(Analog Devices AD2S1210 data sheet); 12 bit is the usual setting for traction motors", 4, 16)
    resolver_pole_pairs: int = _p(
        4, "resolver pole pairs (electrical revolutions per mechanical one); matches the motor's, 4 on common "
           "EV PMSMs", 1, 16)
    resolver_noise_electrical_rad: float = _nonneg(
        4.0e-4, "rms angle noise of the converted resolver angle [electrical rad]: about half the AD2S1210's "
                "±2.5 arcmin (7.3e-4 rad) accuracy band")
    resolver_latency_s: float = _p(
        1.0e-4, "age of the resolver angle when the inverter sends it: sampled at the 10 kHz PWM rate and "
                "converted one period before the message [s]", 0.0, 0.01)
    tone_wheel_tooth_count: int = _p(
        60, "teeth of the output shaft's tone wheel (Hall sensor, one edge per tooth); park-lock and tone "
            "wheels of transmissions have 30-60", 4, 500)
    tone_wheel_timer_resolution_s: float = _p(
        1.0e-6, "resolution of the TCU's input-capture timer that timestamps the edges (1 MHz) [s]; 0 = exact",
        0.0, 1.0e-3)
    tone_wheel_pitch_error_rad: float = _nonneg(
        1.0e-4, "rms error of each tooth edge's angle on the wheel (a fixed pattern per wheel): 0.1 % of a "
                "60-tooth pitch, sintered tone wheels [rad]")
    tone_wheel_latency_s: float = _p(
        0.0, "edges reach the TCU this long after they happen (their timestamps are exact): the output-to-motor "
             "sample skew of the robustness study [s]", 0.0, 0.01)
    shift_angle_bits_per_rev: int = _p(
        18, "resolution of the shift shaft's angle sensor per revolution [bit]: an absolute magnetic encoder "
            "(17-20 bit). The ESO + backstepping law at its default gains needs it: with 14 bit (7.7 µm of sleeve "
            "per step) it chatters between the voltage limits and the sleeve falls 20 ms behind its plan, with 16 "
            "bit it lags 0.2-0.3 mm (robustness study)", 8, 24)
    shift_angle_noise_rad: float = _nonneg(5.0e-6, "rms noise of the shift-shaft angle [rad] (0.0003°)")
    torque_estimate_noise_n_m: float = _nonneg(
        1.0, "rms noise of the inverter's delivered-torque estimate (from the measured currents) [N·m]")
    can_delay_ticks: int = _p(
        1, "whole control ticks a message from the inverter (resolver angle, delivered torque) takes to reach "
           "the TCU: one 1 ms CAN cycle", 0, 20)
    local_delay_ticks: int = _p(
        0, "whole control ticks of delay on the TCU's own inputs (tone wheel, shift-shaft angle)", 0, 20)

    @property
    def resolver_step_rad(self) -> float:
        r"""The resolver's mechanical quantisation step :math:`2\pi/(2^b\,p)` [rad] (its data sheet's figure)."""
        return 2.0 * math.pi / (2**self.resolver_bits_per_electrical_rev * self.resolver_pole_pairs)


@dataclass(frozen=True)
class EnvironmentParams(_Group):
    """What acts on the plant that no controller commands or knows (``nsamt_mj.environment``): the road load's
    variation on top of ``driveline.road_load_n_m``. The sleeve's interference force is ``disturbance``."""

    _group_name: typing.ClassVar[str] = "environment"

    road_load_step_n_m: float = _p(
        0.0, "unannounced step of the road load at road_load_step_time_s (a kerb, a gradient, a trailer) [N·m]",
        -1000.0, 1000.0)
    road_load_step_time_s: float = _nonneg(
        0.18, "time of the road-load step [s]; the default falls into the synchronisation of a default shift")
    road_load_ripple_n_m: float = _nonneg(0.0, "amplitude of a sinusoidal road-load variation (rough road) [N·m]")
    road_load_ripple_frequency_hz: float = _nonneg(12.0, "frequency of the road-load variation [Hz]")


@dataclass(frozen=True)
class Params:
    """The complete parameter set; ``Params()`` is the documented default configuration."""

    shift_actuator: ShiftActuatorParams = field(default_factory=ShiftActuatorParams)
    sleeve: SleeveParams = field(default_factory=SleeveParams)
    teeth: TeethParams = field(default_factory=TeethParams)
    driveline: DrivelineParams = field(default_factory=DrivelineParams)
    drive_motor: DriveMotorParams = field(default_factory=DriveMotorParams)
    contact: ContactParams = field(default_factory=ContactParams)
    simulation: SimulationParams = field(default_factory=SimulationParams)
    control: ControlParams = field(default_factory=ControlParams)
    disturbance: DisturbanceParams = field(default_factory=DisturbanceParams)
    shift: ShiftParams = field(default_factory=ShiftParams)
    sensors: SensorParams = field(default_factory=SensorParams)
    environment: EnvironmentParams = field(default_factory=EnvironmentParams)

    def __post_init__(self) -> None:
        # The contact must be resolved in time: at least 20 steps per period of the axial contact (the sleeve on
        # K_ax; the flank contacts sit on the far larger driveline inertias).
        omega = math.sqrt(self.contact.axial_stiffness_n_per_m / self.sleeve.mass_kg)
        dt_max = 2 * math.pi / omega / 20
        if self.simulation.timestep_s > dt_max:
            dt_floor = SimulationParams.__dataclass_fields__["timestep_s"].metadata["lo"]
            stiffness, mass = self.contact.axial_stiffness_n_per_m, self.sleeve.mass_kg
            if dt_max < dt_floor:
                # No valid timestep resolves this contact: name the masses and stiffnesses that can be resolved.
                resolved = (20 * dt_floor / (2 * math.pi)) ** 2  # m/K at which 20 steps of dt_floor fit a period
                here = (20 * self.simulation.timestep_s / (2 * math.pi)) ** 2  # the same at this timestep
                raise ParameterError(
                    f"sleeve.mass_kg = {mass!r} cannot be resolved with "
                    f"contact.axial_stiffness_n_per_m = {stiffness!r}: "
                    f"its contact period needs a timestep ≤ {dt_max:.3g} s, below the floor of "
                    f"simulation.timestep_s ({dt_floor:g} s); valid: sleeve.mass_kg ≥ "
                    f"{stiffness * here * 1.001:.3g} kg at this stiffness and timestep "
                    f"({stiffness * resolved * 1.001:.3g} kg at the floor), or "
                    f"contact.axial_stiffness_n_per_m ≤ {mass / resolved / 1.001:.3g} N/m at this mass")
            raise ParameterError(
                f"simulation.timestep_s = {self.simulation.timestep_s!r} is too large for "
                f"contact.axial_stiffness_n_per_m = {stiffness!r} on sleeve.mass_kg = {mass!r}: "
                f"valid range [{dt_floor:g}, {dt_max:.3g}] s (20 steps per contact period)")
        if self.contact.impedance * self.teeth.tooth_count > 0.1:
            raise ParameterError(
                f"contact.impedance = {self.contact.impedance!r} is too large for teeth.tooth_count = "
                f"{self.teeth.tooth_count}: valid range (0, {0.1 / self.teeth.tooth_count:.3g}] (d·N ≤ 0.1, so the N "
                f"parallel tooth contacts stay independent springs)")
        if self.driveline.gear2_ratio >= self.driveline.gear1_ratio:
            raise ParameterError(
                f"driveline.gear2_ratio = {self.driveline.gear2_ratio!r} must be smaller than "
                f"driveline.gear1_ratio = {self.driveline.gear1_ratio!r} (gear 2 is the higher gear)")

    def replace(self, **groups: dict[str, Any]) -> Params:
        """A copy with some fields of some groups replaced: ``p.replace(teeth={"tooth_count": 18})``."""
        return from_dict(_merge(to_dict(self), groups))


PLANT_ONLY: tuple[str, ...] = ("environment", "disturbance", "drive_motor.true_torque_lag_scale",
                                "drive_motor.true_torque_gain", "sensors.seed")
"""What only the plant knows: the road load's variation, the sleeve interference, the drive motor's true lag and
gain, the sensors' noise realisation. :func:`controller_view` hides them from the controllers."""


class _PlantOnly:
    """Stands in for a plant-only parameter in :func:`controller_view`: reading it in any way raises."""

    __slots__ = ("_name",)

    def __init__(self, name: str) -> None:
        object.__setattr__(self, "_name", name)

    def _refuse(self, *_args: object, **_kwargs: object) -> typing.NoReturn:
        raise PlantOnlyError(f"{self._name} is the plant's, not the controller's: a transmission controller cannot "
                             f"know it (params.PLANT_ONLY); estimate it from the sensors instead")

    def __getattr__(self, name: str) -> typing.NoReturn:
        if name.startswith("__"):
            raise AttributeError(name)
        self._refuse()

    __setattr__ = __float__ = __int__ = __index__ = __bool__ = __array__ = __neg__ = __abs__ = _refuse
    __add__ = __radd__ = __sub__ = __rsub__ = __mul__ = __rmul__ = __truediv__ = __rtruediv__ = _refuse
    __pow__ = __rpow__ = __lt__ = __le__ = __gt__ = __ge__ = __format__ = __iter__ = __len__ = _refuse
    __hash__ = object.__hash__

    def __repr__(self) -> str:
        return f"<plant-only {self._name}>"


def controller_view(params: Params) -> Params:
    """The parameters as a controller may know them: ``params`` with every :data:`PLANT_ONLY` field replaced by a
    stand-in that raises :class:`~nsamt_mj.errors.PlantOnlyError` when a controller uses it.

    Every controller of a shift (sequencer, planners, estimator) is built from this view, so a controller that
    reads the plant's environment or its true drive motor fails at once instead of quietly knowing too much.
    """
    view = copy.copy(params)
    for name in PLANT_ONLY:
        group, _, key = name.partition(".")
        if not key:
            object.__setattr__(view, group, _PlantOnly(name))
            continue
        hidden = copy.copy(getattr(view, group))
        object.__setattr__(hidden, key, _PlantOnly(name))
        object.__setattr__(view, group, hidden)
    return view


GROUPS: dict[str, type] = {f.name: f.type for f in dataclasses.fields(Params)}  # type: ignore[misc]
_GROUP_TYPES = {
    "shift_actuator": ShiftActuatorParams, "sleeve": SleeveParams, "teeth": TeethParams,
    "driveline": DrivelineParams, "drive_motor": DriveMotorParams, "contact": ContactParams,
    "simulation": SimulationParams, "control": ControlParams, "disturbance": DisturbanceParams,
    "shift": ShiftParams, "sensors": SensorParams, "environment": EnvironmentParams,
}


def _merge(base: dict, over: dict) -> dict:
    out = {k: dict(v) for k, v in base.items()}
    for group, values in over.items():
        if group not in out:
            raise ParameterError(f"unknown parameter group {group!r}; groups are: {', '.join(out)}")
        if not isinstance(values, dict):
            raise ParameterError(f"{group} must be a table of parameters, got {values!r}")
        for k, v in values.items():
            if k not in out[group]:
                raise ParameterError(
                    f"unknown parameter {group}.{k}; parameters of {group} are: {', '.join(out[group])}")
            out[group][k] = v
    return out


def to_dict(params: Params) -> dict[str, dict[str, Any]]:
    """Nested plain dict, TOML-ready (tuples as lists)."""
    out: dict[str, dict[str, Any]] = {}
    for g in dataclasses.fields(params):
        grp = getattr(params, g.name)
        out[g.name] = {f.name: (list(v) if isinstance(v := getattr(grp, f.name), tuple) else v)
                       for f in dataclasses.fields(grp)}
    return out


def from_dict(data: dict[str, Any]) -> Params:
    """Params from a (partial) nested dict; missing keys keep their defaults."""
    merged = _merge(to_dict(Params()), data)
    return Params(**{name: _GROUP_TYPES[name](**values) for name, values in merged.items()})


def load(path: str | Path | None) -> Params:
    """Defaults overridden by a partial TOML file (``None``: the defaults).

    Raises:
      ParameterError: the file is missing, a folder, unreadable, not UTF-8 text or not TOML, or a value in it is
        unknown, of the wrong type or out of range; one line naming the file (and the key).
    """
    if path is None:
        return Params()
    p = Path(path)
    try:
        raw = p.read_bytes()
    except FileNotFoundError:
        raise ParameterError(f"config file {str(p)!r} does not exist") from None
    except IsADirectoryError:
        raise ParameterError(f"config file {str(p)!r} is a folder; valid: a TOML file") from None
    except OSError as exc:
        raise ParameterError(f"config file {str(p)!r} cannot be read ({exc.strerror or type(exc).__name__})"
                             ) from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise ParameterError(f"config file {str(p)!r} is not UTF-8 text (byte {raw[exc.start]:#04x} at offset "
                             f"{exc.start}); valid: a TOML file") from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise ParameterError(f"config file {str(p)!r} is not valid TOML: {exc}") from None
    return from_dict(data)


def dumps(params: Params) -> str:
    """The complete parameter set as TOML, each field preceded by its documentation and valid range."""
    lines = ["# nsamt_mj parameters (SI units; the field name carries the unit)"]
    for g in dataclasses.fields(params):
        grp = getattr(params, g.name)
        lines.append("")
        lines.append(f"[{g.name}]")
        for f in dataclasses.fields(grp):
            lines.append(f"# {f.metadata['doc']}; valid: {_range_text(f.metadata)}")
            value = getattr(grp, f.name)
            lines.append(tomli_w.dumps({f.name: list(value) if isinstance(value, tuple) else value}).strip())
    return "\n".join(lines) + "\n"


def documentation() -> list[tuple[str, Any, str, str]]:
    """(key, default, valid range, doc) of every parameter, for the README and ``config dump``."""
    rows = []
    defaults = Params()
    for g in dataclasses.fields(defaults):
        grp = getattr(defaults, g.name)
        for f in dataclasses.fields(grp):
            rows.append((f"{g.name}.{f.name}", getattr(grp, f.name), _range_text(f.metadata), f.metadata["doc"]))
    return rows
