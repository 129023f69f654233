"""Validation of the MuJoCo model against analytic references (``nsamt-mj validate``).

Each check simulates the real default model (or the model of the given parameters) and compares one number with an
analytic reference that does not depend on the simulation code:

1. head-on tip-land impact: peak axial force vs the linear Kelvin-Voigt contact, v·√(K·m_eff)·f(ζ);
2. chamfer on chamfer, quasi-static push: F_circ/F_axial vs cot β_dog (frictionless) and
   (cot β − μ)/(1 + μ·cot β) with friction;
3. clash / no clash at ≥ 90 relative angles over one pitch vs the geometric predicate;
4. the shift actuator without contact: shaft speed step response vs the nominal linear model (a, b, c);
5. timestep convergence of check 1;
6. round trip of the parameters into the compiled MjModel (and the committed assets);
7. one second of shifting-like motion with zero MuJoCo warnings;
8. engaged flanks transmitting torque: the mean equals the rigid-body value, the ripple is small.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
from mujoco import batch as mjbatch

from nsamt_mj import geometry
from nsamt_mj.model import Index, compile_model
from nsamt_mj.params import Params
from nsamt_mj.resources import assets_dir
from nsamt_mj.sim import contact_wrench
from nsamt_mj.state import make_state


@dataclass(frozen=True)
class Check:
    """One validation result; ``tolerance`` is relative unless the name says otherwise."""

    name: str
    reference: float
    simulated: float
    tolerance: float
    passed: bool
    detail: str = ""

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)


def _relative_check(name: str, reference: float, simulated: float, tolerance: float, detail: str = "") -> Check:
    ok = bool(np.isfinite(simulated) and abs(simulated - reference) <= tolerance * abs(reference))
    return Check(name, float(reference), float(simulated), tolerance, ok, detail)


# --------------------------------------------------------------------------------------------------- contact forces


def sleeve_ring_contact_forces(model: mujoco.MjModel, data: mujoco.MjData, ring: int) -> tuple[float, float]:
    """(axial, circumferential) force of ``ring`` on the sleeve's teeth [N], summed over the individual contacts.

    Axial is positive pushing the sleeve away from the ring; circumferential is the sum of |f·e_φ| taken at each
    contact point (the quasi-static chamfer reference is about magnitudes per tooth).
    """
    sleeve_id = model.body("sleeve").id
    ring_id = model.body(f"ring{ring}").id
    sign = -1.0 if ring == 2 else 1.0
    axial = circ = 0.0
    f6 = np.zeros(6)
    for i in range(data.ncon):
        c = data.contact[i]
        b1, b2 = model.geom_bodyid[c.geom1], model.geom_bodyid[c.geom2]
        if {b1, b2} != {sleeve_id, ring_id}:
            continue
        mujoco.mj_contactForce(model, data, i, f6)
        frame = c.frame.reshape(3, 3)
        f_world = frame.T @ f6[:3]  # force on geom2 from geom1, world frame
        if b2 != sleeve_id:
            f_world = -f_world
        e_phi = np.array([-c.pos[1], c.pos[0], 0.0]) / math.hypot(c.pos[0], c.pos[1])
        axial += sign * f_world[2]
        circ += abs(float(f_world @ e_phi))
    return axial, circ


def kelvin_voigt_peak_factor(damping_ratio: float) -> float:
    r"""max_t F(t)/(m·v·ω) of a linear spring-damper contact hit at speed v (ζ < 1), from its closed-form response.

    x(t) = v/ω_d·e^{−ζωt}·sin(ω_d t), F = m(ω² x + 2ζω ẋ); the contact ends when F returns to 0. f(0) = 1.
    """
    z = damping_ratio
    if z >= 1.0:
        raise ValueError(f"damping_ratio = {z} must be < 1 for the underdamped reference")
    wd = math.sqrt(1 - z * z)
    t = np.linspace(0.0, math.pi / wd, 200_001)  # ω = 1
    x = np.exp(-z * t) * np.sin(wd * t) / wd
    v = np.exp(-z * t) * (np.cos(wd * t) - z / wd * np.sin(wd * t))
    return float(np.max(x + 2 * z * v))


def impact_peak_force(params: Params, speed_m_per_s: float = 0.05, timestep_s: float | None = None) -> float:
    """Simulated first peak of the axial force in a head-on tip-land impact of the sleeve on ring 2 [N].

    The shift shaft moves with the sleeve, so the fork is unloaded at the touch. The first peak is the tooth
    impact; afterwards the shift shaft's large reflected inertia (J_m·i_s²/L² ≈ 800 kg) keeps pushing through the
    fork spring, a slower, quasi-static force that is not part of this check.
    """
    if timestep_s is not None:
        params = params.replace(simulation={"timestep_s": timestep_s, "control_period_s": timestep_s})
    model = compile_model(params)
    data = mujoco.MjData(model)
    layout = geometry.axial_layout(params.teeth)
    gap = 0.02e-3
    state = make_state(model, params, sleeve_position_m=layout.tips_meet_m - gap, output_speed_rad_per_s=0.0,
                       motor_speed_rad_per_s=0.0, relative_angle_ring2_rad=geometry.pitch_rad(params.teeth) / 2,
                       relative_angle_ring1_rad=0.0, sleeve_speed_m_per_s=speed_m_per_s)
    state.load(model, data)
    period = 2 * math.pi / math.sqrt(params.contact.tooth_stiffness_n_per_m / params.sleeve.mass_kg)
    n = int((gap / speed_m_per_s + 2 * period) / model.opt.timestep)
    peak = 0.0
    for _ in range(n):
        mujoco.mj_step(model, data)
        force = sleeve_ring_contact_forces(model, data, 2)[0]
        if force < peak:  # past the first maximum
            break
        peak = force
    return peak


def impact_reference(params: Params, speed_m_per_s: float = 0.05) -> float:
    """v·√(K·m_eff)·f(ζ): m_eff = m_slv (the rings are axially fixed; the fork is 100x softer than the tooth)."""
    k, m = params.contact.tooth_stiffness_n_per_m, params.sleeve.mass_kg
    return speed_m_per_s * math.sqrt(k * m) * kelvin_voigt_peak_factor(params.contact.damping_ratio)


def check_impact(params: Params) -> list[Check]:
    """The stiffness calibration undamped (the literal v·√(K·m_eff)) and at the configured damping ratio."""
    k, m = params.contact.tooth_stiffness_n_per_m, params.sleeve.mass_kg
    undamped = params.replace(contact={"damping_ratio": 0.0})
    checks = [_relative_check("tip impact peak axial force, ζ = 0 [N]", impact_reference(undamped),
                              impact_peak_force(undamped), 0.10,
                              f"v = 0.05 m/s, K = {k:g} N/m, m_eff = {m} kg: "
                              f"v·√(K·m) = {0.05 * math.sqrt(k * m):.1f} N")]
    z = params.contact.damping_ratio
    if 0.0 < z < 1.0:
        # With damping the linear damper's force jumps at the touch, so its peak depends on where within a step the
        # touch falls (up to ω·dt/2ζ); the restitution, the damping's integral effect, does not.
        checks.append(_relative_check(
            f"tip impact restitution, ζ = {z:g}", kelvin_voigt_restitution(z), impact_restitution(params), 0.10,
            "linear spring-damper contact separating when its force returns to zero"))
    return checks


def kelvin_voigt_restitution(damping_ratio: float) -> float:
    """Exit/entry speed of a linear spring-damper contact that separates when its force returns to zero (ζ < 1).

    Less damped than the textbook exp(−πζ/√(1−ζ²)), which assumes separation at zero penetration.
    """
    z = damping_ratio
    wd = math.sqrt(1 - z * z)
    t = np.linspace(0.0, 1.2 * math.pi / wd, 400_001)  # ω = 1
    x = np.exp(-z * t) * np.sin(wd * t) / wd
    v = np.exp(-z * t) * (np.cos(wd * t) - z / wd * np.sin(wd * t))
    end = int(np.argmax((x + 2 * z * v < 0) & (t > 0)))
    return float(-v[end])


def impact_restitution(params: Params, speed_m_per_s: float = 0.05) -> float:
    """Simulated exit/entry speed of the sleeve in the head-on tip-land impact of :func:`impact_peak_force`."""
    model = compile_model(params)
    data = mujoco.MjData(model)
    layout = geometry.axial_layout(params.teeth)
    vel = Index.of(model).qvel["sleeve"]
    make_state(model, params, sleeve_position_m=layout.tips_meet_m - 0.02e-3, output_speed_rad_per_s=0.0,
               motor_speed_rad_per_s=0.0, relative_angle_ring2_rad=geometry.pitch_rad(params.teeth) / 2,
               sleeve_speed_m_per_s=speed_m_per_s).load(model, data)
    entry, before = None, float(data.qvel[vel])
    for _ in range(int(0.01 / model.opt.timestep)):
        mujoco.mj_step(model, data)
        force = sleeve_ring_contact_forces(model, data, 2)[0]
        if entry is None and force > 0.0:
            entry = before
        elif entry is not None and force <= 0.0:
            return -float(data.qvel[vel]) / entry
        before = float(data.qvel[vel])
    return float("nan")


def check_timestep_convergence(params: Params) -> Check:
    """Halving dt changes the undamped impact peak by < 5 %: the contact period is resolved.

    (With damping the linear damper's force jumps at the touch, so its peak depends on where within a step the
    touch falls; the undamped peak is the calibration's own convergence.)
    """
    undamped = params.replace(contact={"damping_ratio": 0.0})
    dt = params.simulation.timestep_s
    f1 = impact_peak_force(undamped, timestep_s=dt)
    f2 = impact_peak_force(undamped, timestep_s=dt / 2)
    return _relative_check("impact peak (ζ = 0): dt vs dt/2 [N]", f2, f1, 0.05, f"dt = {dt:g} s: {f1:.2f} N, "
                           f"dt/2: {f2:.2f} N")


def chamfer_force_ratio(params: Params, *, friction: float) -> float:
    """F_circ/F_axial of a slow chamfer-on-chamfer push of the sleeve into ring 2, median over the sliding phase.

    The sleeve is pushed by the shift motor at low voltage; once the chamfers touch, ring 2 (with the rotor and
    ring 1 on the gear meshes) is held back by a constant drive-motor torque and slides away as the chamfers pass
    each other; the vehicle inertia keeps the sleeve from turning.
    """
    params = params.replace(contact={"friction_coefficient": friction})
    model = compile_model(params)
    data = mujoco.MjData(model)
    idx = Index.of(model)
    t = params.teeth
    layout = geometry.axial_layout(t)
    half_window = geometry.engagement_half_window_rad(t)
    p = geometry.pitch_rad(t)
    # A sleeve tooth meeting a ring chamfer half way up the face: its flank pushes the ring's face towards -Δθ.
    d2 = 0.5 * (half_window + p / 2) + 0.25 * (p / 2 - half_window)
    v0 = 0.02
    state = make_state(model, params, sleeve_position_m=layout.tips_meet_m - 0.05e-3, output_speed_rad_per_s=0.0,
                       motor_speed_rad_per_s=0.0, relative_angle_ring2_rad=d2, sleeve_speed_m_per_s=v0)
    state.load(model, data)
    data.ctrl[idx.ctrl["shift_motor"]] = 4.0
    ring_vel = idx.qvel["ring2"]
    held = False
    ratios = []
    x_end = layout.flanks_overlap_m
    for _ in range(int(0.2 / model.opt.timestep)):
        mujoco.mj_step(model, data)
        axial, circ = sleeve_ring_contact_forces(model, data, 2)
        if not held and axial > 1.0 and abs(data.qvel[ring_vel]) > 1e-3:
            # The chamfer has started to turn the ring: from now on hold it back with a constant torque on the
            # rotor against that motion, so the sleeve slides the ring away steadily.
            data.ctrl[idx.ctrl["drive_motor"]] = -3.0 * math.copysign(1.0, data.qvel[ring_vel])
            held = True
        if held and axial > 5.0:
            ratios.append(circ / axial)
        if data.qpos[idx.qpos["sleeve"]] >= x_end:
            break
    if len(ratios) < 20:
        return float("nan")
    r = np.asarray(ratios)
    mid = r[len(r) // 5: -len(r) // 5]  # the sliding phase, without the first touch and the run-out
    return float(np.median(mid))


def check_chamfer(params: Params, friction: float) -> Check:
    beta = params.teeth.chamfer_angle_rad
    tan_alpha = 1.0 / math.tan(beta)
    ref = (tan_alpha - friction) / (1 + friction * tan_alpha)
    sim = chamfer_force_ratio(params, friction=friction)
    return _relative_check(f"chamfer F_circ/F_axial, μ = {friction:g}", ref, sim, 0.02,
                           f"β_dog = {math.degrees(beta):.1f}° from the shaft axis")


# --------------------------------------------------------------------------------------------------- clash sweep


def clash_sweep(params: Params, n_angles: int = 96, *, nthread: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Push the sleeve straight into ring 2 at ``n_angles`` relative angles over one pitch, all in one batch.

    Returns (angles (n,), simulated clash (n,), predicted clash (n,)). A simulated clash is any sleeve-ring
    contact force above 1 N before the full-width flanks overlap. The angles are offset by half a step so none
    falls on the window edge by construction of the grid.
    """
    model = compile_model(params)
    p = geometry.pitch_rad(params.teeth)
    layout = geometry.axial_layout(params.teeth)
    angles = -p / 2 + (np.arange(n_angles) + 0.5) * p / n_angles
    v0 = 0.05
    start = layout.tips_meet_m - 0.1e-3
    state = make_state(model, params, sleeve_position_m=start, output_speed_rad_per_s=0.0,
                       motor_speed_rad_per_s=0.0, relative_angle_ring2_rad=angles, sleeve_speed_m_per_s=v0)
    b = mjbatch.Batch(model, n_angles, nthread=nthread)
    b.qpos[:] = state.qpos
    b.qvel[:] = state.qvel
    b.act[:] = state.act
    b.ctrl[:] = 0.0
    b.ctrl[:, Index.of(model).ctrl["shift_motor"]] = 6.0
    b.forward()
    idx = Index.of(model)
    nstep = int((layout.flanks_overlap_m - start) / v0 * 1.3 / model.opt.timestep)
    rec = b.rollout(nstep, record=("sensordata", "qpos"))
    sd, qpos = rec["sensordata"], rec["qpos"]
    axial = contact_wrench(sd, idx, 2)[0]  # compressive: ring 2 pushes the sleeve along -z
    before = qpos[:, :, idx.qpos["sleeve"]] < layout.flanks_overlap_m
    simulated = np.any((np.abs(axial) > 1.0) & before, axis=1)
    predicted = geometry.clashes(angles, params.teeth)
    return angles, simulated, predicted


def check_clash_sweep(params: Params) -> Check:
    angles, sim, pred = clash_sweep(params)
    agree = int(np.sum(sim == pred))
    n = len(angles)
    return Check("clash sweep: angles agreeing with the predicate (count)", float(n), float(agree), 0.0,
                 agree == n, f"{n} angles over one pitch; predicted clash-free {int(np.sum(~pred))}, "
                 f"simulated clash-free {int(np.sum(~sim))}")


# --------------------------------------------------------------------------------------------------- actuator step


def actuator_step_response(params: Params, voltage_v: float = 4.0, duration_s: float = 0.15
                           ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Shift-shaft speed after a voltage step, simulated and from the nominal linear model: (t, sim, nominal).

    The sleeve starts engaged in ring 1 at the aligned angle and travels towards ring 2 without touching a tooth.
    """
    from nsamt_mj.controllers.nominal import NominalModel

    model = compile_model(params)
    data = mujoco.MjData(model)
    idx = Index.of(model)
    layout = geometry.axial_layout(params.teeth)
    state = make_state(model, params, sleeve_position_m=-layout.engaged_m, output_speed_rad_per_s=0.0,
                       motor_speed_rad_per_s=0.0)
    state.load(model, data)
    data.ctrl[idx.ctrl["shift_motor"]] = voltage_v
    n = int(duration_s / model.opt.timestep)
    t = np.empty(n)
    w = np.empty(n)
    for i in range(n):
        mujoco.mj_step(model, data)
        t[i] = data.time
        w[i] = data.qvel[idx.qvel["shift_shaft"]]
    nominal = NominalModel.from_params(params.shift_actuator, params.sleeve.mass_kg)
    return t, w, nominal_speed_step(nominal.a_per_s2, nominal.b_per_s, nominal.c_rad_per_v_s3, voltage_v, t)


def nominal_speed_step(a: float, b: float, c: float, voltage_v: float, t: np.ndarray) -> np.ndarray:
    """θ_s'(t) of θ''' = a·θ' + b·θ'' + c·u from rest for a step u, exactly (matrix exponential)."""
    from scipy.linalg import expm

    # Augment the constant input as a third state so one matrix exponential gives the forced response.
    m = np.array([[0.0, 1.0, 0.0], [a, b, c * voltage_v], [0.0, 0.0, 0.0]])
    return np.array([(expm(m * ti) @ np.array([0.0, 0.0, 1.0]))[0] for ti in t])


def check_actuator(params: Params) -> Check:
    _, w, w_nom = actuator_step_response(params)
    err = float(np.max(np.abs(w - w_nom)) / np.max(np.abs(w_nom)))
    return Check("actuator step: max |ω_sim − ω_nominal| / max ω (relative)", 0.0, err, 0.02, err <= 0.02,
                 f"4 V step, 150 ms; final speed {w[-1]:.4f} vs nominal {w_nom[-1]:.4f} rad/s")


# --------------------------------------------------------------------------------------------------- round trip


def round_trip_errors(params: Params, model: mujoco.MjModel | None = None) -> dict[str, float]:
    """Relative error of each parameter as found in the compiled model, by name (all should be ~0)."""
    m = model if model is not None else compile_model(params)
    sa, sl, dl, dm, ct = (params.shift_actuator, params.sleeve, params.driveline, params.drive_motor,
                          params.contact)
    motor, drive = m.actuator("shift_motor"), m.actuator("drive_motor")
    tooth = m.geom("ring2_tooth00")
    k = ct.tooth_stiffness_n_per_m / sl.mass_kg
    pairs = {
        "sleeve.mass_kg": (m.body("sleeve").mass[0], sl.mass_kg),
        "sleeve.hub_friction_n": (m.dof_frictionloss[m.joint("sleeve").dofadr[0]], sl.hub_friction_n),
        "driveline.output_inertia_kg_m2": (m.body("output_shaft").inertia[2], dl.output_inertia_kg_m2),
        "driveline.ring_inertia_kg_m2": (m.body("ring1").inertia[2], dl.ring_inertia_kg_m2),
        "driveline.gear1_ratio": (1.0 / m.equality("gear1_mesh").data[1], dl.gear1_ratio),
        "driveline.gear2_ratio": (1.0 / m.equality("gear2_mesh").data[1], dl.gear2_ratio),
        "drive_motor.rotor_inertia_kg_m2": (m.body("drive_motor").inertia[2], dm.rotor_inertia_kg_m2),
        "drive_motor.torque_limit_n_m": (drive.ctrlrange[1], dm.torque_limit_n_m),
        "drive_motor.torque_time_constant_s": (drive.dynprm[0], dm.torque_time_constant_s),
        "shift_actuator.reduction_ratio": (motor.gear[0], sa.reduction_ratio),
        "shift_actuator.rotor_inertia_kg_m2": (m.actuator_armature[motor.id], sa.rotor_inertia_kg_m2),
        "shift_actuator.damping_n_m_s_per_rad": (m.actuator_damping[motor.id], sa.damping_n_m_s_per_rad),
        "shift_actuator.resistance_ohm": (motor.gainprm[0], sa.resistance_ohm),
        "shift_actuator.motor_constant (sqrt(K_T·K_e))": (motor.gainprm[1], sa.motor_constant),
        "shift_actuator.inductance_h (L/R)": (motor.dynprm[0], sa.inductance_h / sa.resistance_ohm),
        "shift_actuator.supply_voltage_v": (motor.ctrlrange[1], sa.supply_voltage_v),
        "contact.tooth_stiffness (solref k)": (-tooth.solref[0], k),
        "contact.damping_ratio (solref b)": (-tooth.solref[1], 2 * ct.damping_ratio * math.sqrt(k)),
        "contact.friction_coefficient": (tooth.friction[0], ct.friction_coefficient),
        "contact.impedance": (tooth.solimp[0], ct.impedance),
        "simulation.timestep_s": (m.opt.timestep, params.simulation.timestep_s),
        "teeth.tooth_count": (sum(1 for i in range(m.ngeom) if m.geom(i).name.startswith("ring2_tooth")),
                              params.teeth.tooth_count),
    }
    if not sl.fork_rigid:
        pairs["sleeve.fork_stiffness_n_per_m"] = (m.tendon_stiffness[m.tendon("fork").id], sl.fork_stiffness_n_per_m)
        pairs["sleeve.fork_damping_n_s_per_m"] = (m.tendon_damping[m.tendon("fork").id], sl.fork_damping_n_s_per_m)
    return {name: abs(float(got) - want) / max(abs(want), 1e-300) for name, (got, want) in pairs.items()}


def check_round_trip(params: Params, assets_dir: Path | None = None) -> Check:
    errors = round_trip_errors(params)
    detail = f"{len(errors)} parameters"
    if assets_dir is not None and (assets_dir / "nsamt.xml").exists() and params == Params():
        loaded = mujoco.MjModel.from_xml_path(str(assets_dir / "nsamt.xml"))
        errors.update({f"assets: {k}": v for k, v in round_trip_errors(params, loaded).items()})
        detail += f", also from {assets_dir / 'nsamt.xml'}"
    worst = max(errors, key=errors.get)
    return Check("round trip: worst relative parameter error", 0.0, errors[worst], 1e-12,
                 errors[worst] <= 1e-12, f"{detail}; worst: {worst}")


# --------------------------------------------------------------------------------------------------- warnings


def shifting_motion_warnings(params: Params, duration_s: float = 1.0) -> tuple[int, int]:
    """Step ``duration_s`` of shifting-like motion; return (total MuJoCo warnings, max contacts seen).

    The shift motor drives the sleeve back and forth between the rings with a 2 Hz square-wave voltage while the
    rings turn against the sleeve, so the teeth clash, slide on the chamfers and engage.
    """
    model = compile_model(params)
    data = mujoco.MjData(model)
    idx = Index.of(model)
    state = make_state(model, params, sleeve_position_m=0.0, output_speed_rad_per_s=50.0,
                       motor_speed_rad_per_s=50.0 * params.driveline.gear1_ratio * 1.02,
                       relative_angle_ring2_rad=0.3)
    state.load(model, data)
    max_con = 0
    for _ in range(int(duration_s / model.opt.timestep)):
        data.ctrl[idx.ctrl["shift_motor"]] = 8.0 if math.sin(2 * math.pi * 2.0 * data.time) >= 0 else -8.0
        data.ctrl[idx.ctrl["road_load"]] = -params.driveline.road_load_n_m
        mujoco.mj_step(model, data)
        max_con = max(max_con, data.ncon)
    return int(np.sum(data.warning.number)), max_con


def check_warnings(params: Params) -> Check:
    n, max_con = shifting_motion_warnings(params)
    return Check("1 s of shifting-like motion: MuJoCo warnings (count)", 0.0, float(n), 0.0, n == 0,
                 f"up to {max_con} simultaneous contacts")


# --------------------------------------------------------------------------------------------------- engaged flanks


def flank_torque(params: Params, drive_torque_n_m: float = 100.0, duration_s: float = 0.06
                 ) -> tuple[float, float, float]:
    """Engaged in gear 1, the drive motor accelerating the vehicle: (mean, std, reference) of the torque the
    flanks transmit to the sleeve over the second half of the run [N·m].

    Reference, rigid bodies: α = (T_m·i_1 − T_load)/(J_out + J_in·i_1²), τ_flank = J_out·α + T_load, with J_in the
    rotor and both idler gears reflected to the rotor and J_out the vehicle plus the sleeve.
    """
    from nsamt_mj.driveline import input_inertia_kg_m2, output_inertia_kg_m2

    model = compile_model(params)
    data = mujoco.MjData(model)
    idx = Index.of(model)
    layout = geometry.axial_layout(params.teeth)
    dl = params.driveline
    half = geometry.engagement_half_window_rad(params.teeth)
    make_state(model, params, sleeve_position_m=-layout.engaged_m, output_speed_rad_per_s=100.0,
               motor_speed_rad_per_s=100.0 * dl.gear1_ratio, relative_angle_ring1_rad=-half * (1 - 1e-4),
               drive_torque_n_m=drive_torque_n_m).load(model, data)
    data.ctrl[idx.ctrl["drive_motor"]] = drive_torque_n_m
    data.ctrl[idx.ctrl["road_load"]] = -dl.road_load_n_m
    n = int(duration_s / model.opt.timestep)
    torque = np.empty(n)
    for i in range(n):
        mujoco.mj_step(model, data)
        torque[i] = contact_wrench(data.sensordata, idx, 1)[1]
    tail = torque[n // 2:]
    j_out, j_in = output_inertia_kg_m2(params), input_inertia_kg_m2(params)
    alpha = (drive_torque_n_m * dl.gear1_ratio - dl.road_load_n_m) / (j_out + j_in * dl.gear1_ratio**2)
    return float(np.mean(tail)), float(np.std(tail)), j_out * alpha + dl.road_load_n_m


def check_flanks(params: Params) -> list[Check]:
    mean, std, ref = flank_torque(params)
    return [_relative_check("engaged flanks: transmitted torque vs rigid bodies [N·m]", ref, mean, 0.01,
                            "gear 1, 100 N·m drive torque, 20 N·m road load"),
            Check("engaged flanks: torque ripple std/mean (relative)", 0.0, std / abs(mean), 0.01,
                  std / abs(mean) <= 0.01, f"contact damping ratio ζ = {params.contact.damping_ratio}; contact "
                                           f"chatter below ζ = 0.5 at this dt (experiments/contact_damping_ripple.py)")]


CHECKS: dict[str, Callable[[Params], Check | list[Check]]] = {
    "impact": check_impact,
    "chamfer": lambda p: [check_chamfer(p, 0.0), check_chamfer(p, p.contact.friction_coefficient or 0.1)],
    "clash_sweep": check_clash_sweep,
    "actuator": check_actuator,
    "timestep": check_timestep_convergence,
    "round_trip": lambda p: check_round_trip(p, assets_dir()),
    "warnings": check_warnings,
    "flanks": check_flanks,
}


def run_all(params: Params | None = None, only: list[str] | None = None) -> list[Check]:
    """Run the named checks (all by default) in order."""
    p = params or Params()
    out: list[Check] = []
    for name, fn in CHECKS.items():
        if only and name not in only:
            continue
        res = fn(p)
        out.extend(res if isinstance(res, list) else [res])
    return out

