"""Validation of the MuJoCo model against analytic references (``nsamt-mj validate``).

Each check simulates the real default model (or the model of the given parameters) and compares one number with an
analytic reference that does not depend on the simulation code:

1. head-on tip-land impact: peak axial force vs the linear Kelvin-Voigt contact, v·√(K·m_eff)·f(ζ);
2. chamfer on chamfer, quasi-static push: F_circ/F_axial vs cot β_dog (frictionless) and
   (cot β − μ)/(1 + μ·cot β) with friction;
3. clash / no clash at ≥ 90 relative angles over one pitch vs the geometric predicate;
4. the shift actuator without contact: shaft speed step response vs the nominal linear model (a, b, c);
5. timestep convergence: dt vs dt/2 of the axial and the flank impact and the axial static deflection, and of the
   shift table's headline metrics over a few default shifts of each strategy (``shift_timestep``);
6. round trip of the parameters into the compiled MjModel (and the committed assets);
7. one second of shifting-like motion with zero MuJoCo warnings;
8. engaged flanks transmitting torque: the mean equals the rigid-body value, the ripple is small;
9. the contact under load, hub friction and the half-shaft (:mod:`nsamt_mj.contact_checks`): static deflection
   axial and at the flanks vs F/K, an undamped step load vs 2F, the flank impact vs v·√(K·m_eff), a chamfer slide
   without contact losses, a sleeve sliding along loaded flanks meeting no flank-piece face steeper than the
   lead-in, torque steps on the flanks settling, Coulomb stick and stopping distance, the half-shaft's natural
   frequency.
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

from nsamt_mj import contact_checks, geometry, tooth_contact
from nsamt_mj.model import Index, compile_model, flank_effective_mass_kg
from nsamt_mj.params import Params
from nsamt_mj.resources import assets_dir
from nsamt_mj.sim import contact_points, contact_wrench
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

    Contact only (:func:`~nsamt_mj.contact_checks.contact_only`): no hub friction, the fork a 1 N/m spring, so
    m_eff is the sleeve's mass. (With the real fork the shift shaft's reflected inertia, J_m·i_s²/L² ≈ 800 kg,
    keeps pushing through it during the contact and lowers the rebound by ~15 %.)
    """
    params = contact_checks.contact_only(params)
    if timestep_s is not None:
        params = params.replace(simulation={"timestep_s": timestep_s, "control_period_s": timestep_s})
    model = compile_model(params)
    layout = geometry.axial_layout(params.teeth)
    gap = 0.02e-3
    state = make_state(model, params, sleeve_position_m=layout.tips_meet_m - gap, output_speed_rad_per_s=0.0,
                       motor_speed_rad_per_s=0.0, relative_angle_ring2_rad=geometry.pitch_rad(params.teeth) / 2,
                       relative_angle_ring1_rad=0.0, sleeve_speed_m_per_s=speed_m_per_s)
    period = 2 * math.pi / math.sqrt(params.contact.axial_stiffness_n_per_m / params.sleeve.mass_kg)
    n = int((gap / speed_m_per_s + period) / model.opt.timestep)
    rec = contact_checks.rollout(model, state, n, {}, ("sensordata",))
    axial, _ = contact_wrench(rec["sensordata"][0], Index.of(model), 2)
    return float(np.max(axial))


def impact_reference(params: Params, speed_m_per_s: float = 0.05) -> float:
    """v·√(K·m_eff)·f(ζ): m_eff = m_slv (the rings are axially fixed; the fork is 100x softer than the tooth)."""
    k, m = params.contact.axial_stiffness_n_per_m, params.sleeve.mass_kg
    return speed_m_per_s * math.sqrt(k * m) * kelvin_voigt_peak_factor(params.contact.damping_ratio)


def check_impact(params: Params) -> list[Check]:
    """The stiffness calibration undamped (the literal v·√(K·m_eff)), axial and at the flanks, and the restitution
    at the configured damping ratio."""
    k, m = params.contact.axial_stiffness_n_per_m, params.sleeve.mass_kg
    peak, ref = contact_checks.axial_impact(params)
    checks = [_relative_check("tip impact peak axial force, ζ = 0 [N]", ref, peak, 0.10,
                              f"v ≈ 0.05 m/s at the touch, K_ax = {k:g} N/m, m_eff = {m} kg: v·√(K·m)")]
    peak, ref = contact_checks.flank_impact(params)
    m_fl = flank_effective_mass_kg(compile_model(params), params, 1)
    checks.append(_relative_check(
        "flank impact peak force, ζ = 0 [N]", ref, peak, 0.10,
        f"ring 1's side closing on the engaged flanks at 0.05 m/s: v·√(N·K_fl·m_eff), N·K_fl = "
        f"{params.teeth.tooth_count * params.contact.flank_stiffness_n_per_m:g} N/m, m_eff = {m_fl:.2f} kg"))
    z = params.contact.damping_ratio
    if 0.0 < z < 1.0:
        # With damping the linear damper's force jumps at the touch, so its peak depends on where within a step the
        # touch falls (up to ω·dt/2ζ); the restitution, the damping's integral effect, does not. The penalty
        # contact's damping is explicit, a first-order error in ω·dt: at ζ = 0.5 the restitution is 14 % low at
        # dt = 2e-5 s (31 steps per period) and 3 % low at 5e-6 s, hence 20 %.
        checks.append(_relative_check(
            f"tip impact restitution, ζ = {z:g}", kelvin_voigt_restitution(z), impact_restitution(params), 0.20,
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
    params = contact_checks.contact_only(params)
    model = compile_model(params)
    layout = geometry.axial_layout(params.teeth)
    vel = Index.of(model).qvel["sleeve"]
    state = make_state(model, params, sleeve_position_m=layout.tips_meet_m - 0.02e-3, output_speed_rad_per_s=0.0,
                       motor_speed_rad_per_s=0.0, relative_angle_ring2_rad=geometry.pitch_rad(params.teeth) / 2,
                       sleeve_speed_m_per_s=speed_m_per_s)
    # 2 ms: the contact lasts ~0.3 ms, and with the fork a 1 N/m spring the sleeve does not come back.
    rec = contact_checks.rollout(model, state, int(0.002 / model.opt.timestep), {}, ("sensordata", "qvel"))
    axial, _ = contact_wrench(rec["sensordata"][0], Index.of(model), 2)
    v = rec["qvel"][0, :, vel]
    touching = np.flatnonzero(axial > 0.0)
    if len(touching) == 0 or touching[0] == 0 or touching[-1] + 1 >= len(v):
        return float("nan")
    return -float(v[touching[-1] + 1]) / float(v[touching[0] - 1])


def check_timestep_convergence(params: Params) -> list[Check]:
    """Halving dt changes the undamped axial and flank impact peaks and the axial static deflection by < 5 %.

    (With damping the linear damper's force jumps at the touch, so its peak depends on where within a step the
    touch falls; the undamped peak is the calibration's own convergence.)
    """
    undamped = params.replace(contact={"damping_ratio": 0.0})
    dt = params.simulation.timestep_s
    half = params.replace(simulation={"timestep_s": dt / 2, "control_period_s": params.simulation.control_period_s})
    f1 = impact_peak_force(undamped, timestep_s=dt)
    f2 = impact_peak_force(undamped, timestep_s=dt / 2)
    g1, g2 = contact_checks.flank_impact(params)[0], contact_checks.flank_impact(params, timestep_s=dt / 2)[0]
    s1, s2 = contact_checks.axial_load(params)[0], contact_checks.axial_load(half)[0]
    return [_relative_check("tip impact peak (ζ = 0): dt vs dt/2 [N]", f2, f1, 0.05,
                            f"dt = {dt:g} s: {f1:.2f} N, dt/2: {f2:.2f} N"),
            _relative_check("flank impact peak (ζ = 0): dt vs dt/2 [N]", g2, g1, 0.05,
                            f"dt: {g1:.1f} N, dt/2: {g2:.1f} N"),
            _relative_check("axial static deflection: dt vs dt/2 [µm]", s2 * 1e6, s1 * 1e6, 0.05,
                            f"80 N on the tip lands: dt {s1 * 1e6:.4f} µm, dt/2 {s2 * 1e6:.4f} µm")]


def chamfer_force_ratio(params: Params, *, friction: float) -> float:
    """F_circ/F_axial of a slow chamfer-on-chamfer push of the sleeve into ring 2, median over the sliding phase.

    The sleeve is pushed by the shift motor at low voltage; once the chamfers touch, ring 2 (with the rotor and
    ring 1 on the gear meshes) is held back by a constant drive-motor torque and slides away as the chamfers pass
    each other. Forces per contact from the contact sensors' largest contacts (all N teeth carry the same force),
    circumferential as |f·e_φ|, in a ``mujoco.batch.Batch`` rollout of 1 ms chunks until the ring turns.
    """
    # The sleeve's side as heavy as the vehicle (as if the half-shaft were rigid), so that the chamfer turns the
    # ring and not the sleeve: the slip is then steady and the friction sliding.
    params = params.replace(contact={"friction_coefficient": friction},
                            driveline={"output_shaft_inertia_kg_m2": params.driveline.output_inertia_kg_m2})
    model = compile_model(params)
    idx = Index.of(model)
    t = params.teeth
    layout = geometry.axial_layout(t)
    half_window = geometry.engagement_half_window_rad(t)
    p = geometry.pitch_rad(t)
    # A sleeve tooth meeting a ring chamfer half way up the face: its flank pushes the ring's face towards -Δθ.
    d2 = 0.5 * (half_window + p / 2) + 0.25 * (p / 2 - half_window)
    state = make_state(model, params, sleeve_position_m=layout.tips_meet_m - 0.05e-3, output_speed_rad_per_s=0.0,
                       motor_speed_rad_per_s=0.0, relative_angle_ring2_rad=d2, sleeve_speed_m_per_s=0.02)
    b = mjbatch.Batch(model, 1, nthread=1)
    b.qpos[:], b.qvel[:], b.act[:] = state.qpos, state.qvel, state.act
    b.ctrl[:] = 0.0
    b.ctrl[:, idx.ctrl["shift_motor"]] = 4.0
    b.forward()
    chunk = int(1e-3 / model.opt.timestep)
    records = []
    for _ in range(int(0.2 / 1e-3)):
        rec = b.rollout(chunk, record=("sensordata", "qpos", "qvel"))
        records.append(rec)
        w_ring = rec["qvel"][0, -1, idx.qvel["ring2"]]
        if abs(w_ring) > 1e-3:
            # The chamfer has started to turn the ring: from now on hold it back with a constant torque on the
            # rotor against that motion, so the sleeve slides the ring away steadily.
            b.ctrl[:, idx.ctrl["drive_motor"]] = -3.0 * math.copysign(1.0, w_ring)
            break
    rest = int((0.2 - len(records) * 1e-3) / model.opt.timestep)
    records.append(b.rollout(rest, record=("sensordata", "qpos", "qvel")))
    sd = np.concatenate([r["sensordata"][0] for r in records])
    x = np.concatenate([r["qpos"][0, :, idx.qpos["sleeve"]] for r in records])
    found, pos, force = contact_points(sd, idx, 2)
    e_phi = np.stack([-pos[..., 1], pos[..., 0], np.zeros_like(pos[..., 0])], axis=-1)
    e_phi /= np.maximum(np.linalg.norm(e_phi, axis=-1, keepdims=True), 1e-300)
    axial = np.sum(np.where(found, -force[..., 2], 0.0), axis=-1)
    circ = np.sum(np.where(found, np.abs(np.sum(force * e_phi, axis=-1)), 0.0), axis=-1)
    held = np.arange(len(x)) >= len(records[:-1]) * chunk
    sliding = held & (axial > 5.0) & (x < layout.flanks_overlap_m)
    r = circ[sliding] / axial[sliding]
    if len(r) < 20:
        return float("nan")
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
    falls on the window edge by construction of the grid. The sleeve's side is as heavy as the vehicle (a rigid
    half-shaft), as the predicate assumes a straight push without the sleeve turning.
    """
    params = params.replace(driveline={"output_shaft_inertia_kg_m2": params.driveline.output_inertia_kg_m2})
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
    roof, flank = m.geom("ring2_tooth00_roof"), m.geom("ring2_tooth00_flank")
    inv_weight = float(m.body_invweight0[m.body("sleeve").id, 0] + m.body_invweight0[m.body("ring2").id, 0])
    scale = (1.0 - ct.impedance) * inv_weight
    axial = tooth_contact.axial_spring(params)
    flank_spring = tooth_contact.flank_spring(params, flank_effective_mass_kg(m, params, 2))
    n_teeth = params.teeth.tooth_count
    pairs = {
        "sleeve.mass_kg": (m.body("sleeve").mass[0], sl.mass_kg),
        "sleeve.hub_friction_n": (m.dof_frictionloss[m.joint("sleeve").dofadr[0]], sl.hub_friction_n),
        "driveline.output_inertia_kg_m2": (m.body("vehicle").inertia[2], dl.output_inertia_kg_m2),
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
        "contact.axial_stiffness_n_per_m (roof solref, N contacts)": (-roof.solref[0] / scale * n_teeth,
                                                                      ct.axial_stiffness_n_per_m),
        "contact.damping_ratio (roof solref)": (-roof.solref[1] / scale, axial.damping_n_s_per_m),
        "contact.flank_stiffness_n_per_m (flank solref)": (-flank.solref[0] / scale, ct.flank_stiffness_n_per_m),
        "contact.flank_damping_ratio (flank solref)": (-flank.solref[1] / scale, flank_spring.damping_n_s_per_m),
        "contact.friction_coefficient": (roof.friction[0], ct.friction_coefficient),
        "contact.impedance": (roof.solimp[0], ct.impedance),
        "contact.friction_impedance_ratio (impratio)": (m.opt.impratio, ct.friction_impedance_ratio),
        "flank pairs' friction damping (solreffriction·impratio)": (
            -m.pair_solreffriction[m.npair - 1, 1] / scale * m.opt.impratio,
            tooth_contact.flank_friction_damping(params).damping_n_s_per_m),
        "driveline.output_shaft_inertia_kg_m2": (m.body("output_shaft").inertia[2], dl.output_shaft_inertia_kg_m2),
        "driveline.half_shaft_stiffness_n_m_per_rad": (m.tendon_stiffness[m.tendon("half_shaft").id],
                                                       dl.half_shaft_stiffness_n_m_per_rad),
        "simulation.timestep_s": (m.opt.timestep, params.simulation.timestep_s),
        "teeth.tooth_count": (sum(1 for i in range(m.ngeom) if m.geom(i).name.startswith("ring2_tooth")
                                  and m.geom(i).name.endswith("_roof")),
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
    j_out = output_inertia_kg_m2(params) + params.driveline.output_shaft_inertia_kg_m2
    j_in = input_inertia_kg_m2(params)
    alpha = (drive_torque_n_m * dl.gear1_ratio - dl.road_load_n_m) / (j_out + j_in * dl.gear1_ratio**2)
    return float(np.mean(tail)), float(np.std(tail)), j_out * alpha + dl.road_load_n_m


def check_flanks(params: Params) -> list[Check]:
    mean, std, ref = flank_torque(params)
    return [_relative_check("engaged flanks: transmitted torque vs rigid bodies [N·m]", ref, mean, 0.01,
                            "gear 1, 100 N·m drive torque, 20 N·m road load"),
            Check("engaged flanks: torque ripple std/mean (relative)", 0.0, std / abs(mean), 0.01,
                  std / abs(mean) <= 0.01, f"flank damping ratio ζ_fl = {params.contact.flank_damping_ratio}")]


def check_contact_under_load(params: Params) -> list[Check]:
    """Static deflection axial and at the flanks vs F/K (25 %), an undamped step load vs 2F (10 %)."""
    n = params.teeth.tooth_count
    x, _ = contact_checks.axial_load(params)
    _, peak = contact_checks.axial_load(params, undamped=True, duration_s=0.002)
    out = [_relative_check("axial static deflection, 80 N on the tip lands [µm]",
                           80.0 / params.contact.axial_stiffness_n_per_m * 1e6, x * 1e6, 0.25,
                           f"F/K_ax, K_ax = {params.contact.axial_stiffness_n_per_m:g} N/m over {n} contacts"),
           _relative_check("axial step load 80 N, ζ = 0: peak force [N]", 160.0, peak, 0.10, "2F")]
    for torque in (30.0, 100.0):
        got, ref = contact_checks.flank_static(params, torque)
        out.append(_relative_check(f"flank static compression, {torque:g} N·m drive torque [µm]", ref * 1e6,
                                   got * 1e6, 0.25, f"F/K_fl per tooth at the contact radius, K_fl = "
                                                    f"{params.contact.flank_stiffness_n_per_m:g} N/m"))
    return out


def check_chamfer_slide(params: Params) -> list[Check]:
    """Chamfer slide with the ring retreating at 2 and 10 mm/s axially: contact every step, force std/mean < 1 %."""
    out = []
    for speed in (0.002, 0.01):
        losses, lost, rel_std, mean = contact_checks.chamfer_slide(params, speed)
        out.append(Check(f"chamfer slide at {speed * 1e3:g} mm/s: steps without contact (count)", 0.0,
                         float(lost), 0.0, lost == 0, f"80 N held; single-step losses {losses}"))
        out.append(Check(f"chamfer slide at {speed * 1e3:g} mm/s: axial force std/mean (relative)", 0.0, rel_std,
                         0.01, rel_std <= 0.01, f"mean {mean:.2f} N"))
    return out


def check_flank_pieces(params: Params) -> list[Check]:
    """A sleeve sliding to depth along flanks it presses in by 5 and 20 µm: no contact of a ring tooth's flank piece
    has a normal steeper than the lead-in's incline (a square-edged piece meets the sleeve's chamfer, 0.87 axial)."""
    ref = contact_checks.lead_in_normal_z(params)
    return [_relative_check(f"flank slide, {pen * 1e6:g} µm into the flanks: steepest flank-piece normal |n_z|",
                            ref, got, 0.01, "the lead-in's incline; every edge depth from the chamfer base to full "
                                            "engagement in 2 µm steps")
            for pen, got in contact_checks.flank_piece_normals(params).items()]


def check_flank_slide(params: Params) -> list[Check]:
    """The sleeve sliding to depth at 0.15 and 0.3 m/s along flanks carrying a 5 N·m drive torque (≈ 13 N per tooth,
    a conventional shift's last millimetre while the torque returns): the flanks carry the load in every step; at
    0.15 m/s (the conventional shifts slide at 0.14-0.19 m/s) their compression is F/K_fl within 25 %."""
    out = []
    for speed in (0.15, 0.3):
        lost, compression, ref, got_speed = contact_checks.flank_slide(params, 5.0, speed)
        detail = (f"mean slide {abs(got_speed):.3f} m/s; compression {compression * 1e6:.3f} µm, "
                  f"F/K_fl {ref * 1e6:.3f} µm")
        out.append(Check(f"flank slide at {speed:g} m/s under 5 N·m: steps without flank contact (count)", 0.0,
                         float(lost), 0.0, lost == 0, detail))
        if speed == 0.15:
            out.append(_relative_check(f"flank slide at {speed:g} m/s under 5 N·m: flank compression [µm]",
                                       ref * 1e6, compression * 1e6, 0.25,
                                       "F/K_fl per tooth; a sliding contact's normal force gains μ·C_f·v/impratio "
                                       "beside its spring"))
    return out


def check_torque_steps(params: Params) -> list[Check]:
    """Drive-torque steps of 30 and 200 N·m on engaged flanks landing from 1e-4, 0.1 and 0.5 of the backlash:
    ripple < 1 % from 5 ms after the landing."""
    return [Check(f"torque step {r['drive_torque_n_m']:g} N·m, gap {r['gap_fraction']:g} backlash: ripple "
                  f"(relative)", 0.0, r["ripple"], 0.01, r["ripple"] <= 0.01,
                  f"landing at {r['landing_s'] * 1e3:.2f} ms, peak {r['peak_flank_torque_n_m']:.0f} N·m, mean "
                  f"{r['mean_flank_torque_n_m']:.1f} N·m 5-20 ms after it")
            for r in contact_checks.torque_steps(params)]


def check_hub_friction(params: Params) -> list[Check]:
    """Coulomb hub friction: stick under 0.6·f_s, stopping distance, never along the motion."""
    r = contact_checks.hub_friction(params)
    return [Check("hub friction: creep under 0.6·f_s in 0.2 s [mm]", 0.0, r["creep_m"] * 1e3, 0.01,
                  r["creep_m"] * 1e3 < 0.01, "limit 0.01 mm"),
            _relative_check("hub friction: stopping distance from 0.1 m/s against −10 N [mm]",
                            r["stop_reference_m"] * 1e3, r["stop_m"] * 1e3, 0.05, "v²/(2·(10 N + f_s)/m)"),
            Check("hub friction: largest force along the motion [N]", 0.0, r["push_with_motion_n"], 0.0,
                  r["push_with_motion_n"] <= 0.0, "> 0 would push with the motion")]


SHIFT_CONVERGENCE_METRICS = ("shift_time_s", "engagement_time_s", "peak_axial_force_n", "peak_loaded_axial_force_n",
                             "peak_circumferential_torque_n_m", "clunk_torque_n_m", "peak_jerk_m_per_s3",
                             "vehicle_acceleration_min_m_per_s2", "vehicle_acceleration_max_m_per_s2",
                             "torque_interruption_s")
"""The shift table's headline metrics whose timestep convergence :func:`shift_timestep_convergence` measures."""

SHIFT_CONVERGENCE_ANGLES_DEG = (2.0, 5.0, 9.0)
"""Initial relative angles of the convergence shifts [°]: near aligned, the default, near a tooth's edge."""
CHECK_CONVERGENCE_ANGLES_DEG = (-3.0, 2.0, 5.0, 9.0)
"""The angles of ``validate``'s check: the default, one near the edge and two more clashing ones, so that the
conventional engagement peak's median is over three clashes, not one (a clash's peak moves by up to 12 % with dt
where the ring's ratcheting lands the sleeve a fraction of a millisecond apart); ~20 s."""


def shift_timestep_convergence(params: Params, angles_deg=SHIFT_CONVERGENCE_ANGLES_DEG,
                               strategies=("active", "conventional"), *, colliding_sleeve_teeth: int = 3,
                               nthread: int = 0) -> dict[str, dict[str, np.ndarray]]:
    """Default shifts at dt and at dt/2 (same control period): the relative change of each headline metric.

    Returns {strategy: {metric: |m(dt) − m(dt/2)|/|m(dt/2)| per angle}}, NaN where the dt/2 value is 0 or not
    finite (e.g. no axial contact before the flanks) or the shift failed at either step. The shifts run the fixed
    settle time, as the shift table's and a study's do (the settle criterion would cut the acceleration's and jerk's
    peaks, which come with the half-shafts' wind-up), and collide ``colliding_sleeve_teeth`` sleeve teeth, as a
    study's do (the rings' summed forces are the same; tests/test_collision_subset.py), so the check costs seconds,
    with ideal sensors (``sensors.mode``), so that it measures the physics step and not the sensors' sampling of it.
    """
    from nsamt_mj.shift import run_shift  # the application, above this module's checks of the model

    dt = params.simulation.timestep_s
    # The controllers read the exact state: the sensor models find their edges and samples on the physics step, so
    # with them halving dt also changes what the TCU measures (their timing has its own tests).
    base = params.replace(simulation={"colliding_sleeve_teeth": colliding_sleeve_teeth}, sensors={"mode": "ideal"})
    half = base.replace(simulation={"timestep_s": dt / 2})
    angles = np.radians(np.asarray(angles_deg, float))
    out: dict[str, dict[str, np.ndarray]] = {}
    for strategy in strategies:
        m1, m2 = (run_shift(p, strategy, angles, trace_sim=None, nthread=nthread).metrics
                  for p in (base, half))
        ok = ~(m1.failed | m2.failed)
        rows = {}
        for name in SHIFT_CONVERGENCE_METRICS:
            a, b = np.asarray(getattr(m1, name), float), np.asarray(getattr(m2, name), float)
            with np.errstate(divide="ignore", invalid="ignore"):
                rows[name] = np.where(ok & np.isfinite(a) & np.isfinite(b) & (b != 0), np.abs(a - b) / np.abs(b),
                                      np.nan)
        out[strategy] = rows
    return out


def check_shift_convergence(params: Params) -> list[Check]:
    """Halving dt changes every headline shift metric by ≤ 5 % at the median over a few default shifts of each
    strategy (:func:`shift_timestep_convergence`); a metric that is 0 at every angle (no contact) is skipped."""
    changes = shift_timestep_convergence(params, CHECK_CONVERGENCE_ANGLES_DEG)
    checks = []
    for name in SHIFT_CONVERGENCE_METRICS:
        values = np.concatenate([changes[s][name] for s in changes])
        if not np.isfinite(values).any():
            continue
        median = float(np.nanmedian(values))
        detail = ", ".join(f"{s} " + " ".join(f"{100 * v:.1f}" for v in changes[s][name]) for s in changes)
        checks.append(Check(f"shift {name}: median |change| dt → dt/2 [-, tolerance absolute]", 0.0, median, 0.05,
                            bool(median <= 0.05), f"per shift [%]: {detail}"))
    return checks


def check_half_shaft(params: Params) -> Check:
    got, ref = contact_checks.half_shaft_frequency(params)
    return _relative_check("half-shaft natural frequency, sleeve in neutral [rad/s]", ref, got, 0.02,
                           "√(k/J_red)·√(1 − ζ²), J_red: output shaft + sleeve with the vehicle")


CHECKS: dict[str, Callable[[Params], Check | list[Check]]] = {
    "impact": check_impact,
    "chamfer": lambda p: [check_chamfer(p, 0.0), check_chamfer(p, p.contact.friction_coefficient or 0.1)],
    "clash_sweep": check_clash_sweep,
    "actuator": check_actuator,
    "timestep": check_timestep_convergence,
    "round_trip": lambda p: check_round_trip(p, assets_dir()),
    "warnings": check_warnings,
    "flanks": check_flanks,
    "contact_load": check_contact_under_load,
    "chamfer_slide": check_chamfer_slide,
    "flank_pieces": check_flank_pieces,
    "flank_slide": check_flank_slide,
    "torque_steps": check_torque_steps,
    "hub_friction": check_hub_friction,
    "half_shaft": check_half_shaft,
    "shift_timestep": check_shift_convergence,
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

