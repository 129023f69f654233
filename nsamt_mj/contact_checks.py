r"""Tooth contact, hub friction and half-shaft under load, each against an analytic reference (``nsamt-mj validate``).

The contact checks isolate the contact: hub friction off and the fork made a 1 N/m spring, so the sleeve's axial
load is the applied force alone (friction has its own checks). All simulations run as ``mujoco.batch.Batch``
rollouts and read the contact sensors.

- static deflection under a held load, axial (tip lands) and at the flanks (engaged, steady drive torque):
  δ vs F/K;
- a suddenly applied axial load, undamped: peak 2F;
- impact in both directions, undamped: axial (sleeve on the tip lands) and circumferential (ring side on the
  engaged flanks): peak v·√(K·m_eff);
- a quasi-static chamfer slide, the ring retreating at a set speed: contact in every step, force std/mean small;
- a sleeve sliding to depth along loaded flanks: no flank-piece contact steeper than the lead-in; sliding at a
  shift's speed under a small torque, contact in every step and the flank compression vs F/K_fl;
- engaged flanks under drive-torque steps landing from gaps across the backlash: ripple after 5 ms;
- hub friction: stick at 0.6·f_s, stopping distance v²/(2·a), never pushing with the motion;
- the half-shaft's torsional natural frequency √(k/J)·√(1 − ζ²);
- dt vs dt/2 of the flank impact and the axial static deflection.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from mujoco import batch as mjbatch

from nsamt_mj import geometry, tooth_contact
from nsamt_mj.model import Index, compile_model, flank_effective_mass_kg
from nsamt_mj.params import Params
from nsamt_mj.sim import contact_points, contact_wrench
from nsamt_mj.state import InitialState, make_state

RIPPLE_WINDOW_S = 0.002
"""High-pass of the torque-step ripple: deviation from a moving mean over this window [s]. Contact limit cycles are
above 1 kHz; the half-shaft's shuffle (~8 Hz) is physics, not ripple."""


def contact_only(params: Params) -> Params:
    """``params`` with hub friction off and the fork a 1 N/m spring: the sleeve's axial load is the applied one."""
    return params.replace(sleeve={"hub_friction_n": 0.0, "fork_stiffness_n_per_m": 1.0})


def rollout(model: mujoco.MjModel, state: InitialState, nstep: int, ctrl: dict[str, np.ndarray | float],
            record: tuple[str, ...] = ("sensordata", "qpos")) -> dict[str, np.ndarray]:
    """All simulations of ``state`` for ``nstep`` steps with the named controls held, (nsim, nstep, ...) records."""
    idx = Index.of(model)
    b = mjbatch.Batch(model, state.nsim, nthread=0)
    b.qpos[:] = state.qpos
    b.qvel[:] = state.qvel
    b.act[:] = state.act
    b.ctrl[:] = 0.0
    for name, value in ctrl.items():
        b.ctrl[:, idx.ctrl[name]] = value
    b.forward()
    return b.rollout(nstep, record=record)


def single_step_losses(force: np.ndarray, high_n: float = 20.0, low_n: float = 1.0) -> int:
    """Steps whose force is below ``low_n`` while both neighbours exceed ``high_n`` (a contact lost for one step)."""
    f = np.asarray(force)
    return int(np.sum((f[:-2] > high_n) & (f[2:] > high_n) & (f[1:-1] < low_n)))


def _head_on(model: mujoco.MjModel, params: Params, *, x_m: float, speed_m_per_s: float = 0.0) -> InitialState:
    return make_state(model, params, sleeve_position_m=x_m, output_speed_rad_per_s=0.0, motor_speed_rad_per_s=0.0,
                      relative_angle_ring2_rad=geometry.pitch_rad(params.teeth) / 2, sleeve_speed_m_per_s=speed_m_per_s)


def axial_load(params: Params, force_n: float = 80.0, *, undamped: bool = False, duration_s: float = 0.02
               ) -> tuple[float, float]:
    """The sleeve at rest touching ring 2's tip lands head-on, ``force_n`` applied from t = 0:
    (final penetration [m], peak axial contact force [N]). Reference F/K_ax and, undamped, 2F."""
    p = contact_only(params)
    if undamped:
        p = p.replace(contact={"damping_ratio": 0.0})
    model = compile_model(p)
    idx = Index.of(model)
    layout = geometry.axial_layout(p.teeth)
    rec = rollout(model, _head_on(model, p, x_m=layout.tips_meet_m), int(duration_s / model.opt.timestep),
                  {"sleeve_disturbance": force_n})
    axial, _ = contact_wrench(rec["sensordata"][0], idx, 2)
    return float(rec["qpos"][0, -1, idx.qpos["sleeve"]] - layout.tips_meet_m), float(np.max(axial))


def axial_impact(params: Params, speed_m_per_s: float = 0.05) -> tuple[float, float]:
    """Undamped head-on tip-land impact: (peak axial force [N], reference v·√(K_ax·m_slv) with v at the touch)."""
    p = contact_only(params).replace(contact={"damping_ratio": 0.0})
    model = compile_model(p)
    idx = Index.of(model)
    layout = geometry.axial_layout(p.teeth)
    gap = 2e-6
    period = 2 * math.pi * math.sqrt(p.sleeve.mass_kg / p.contact.axial_stiffness_n_per_m)
    rec = rollout(model, _head_on(model, p, x_m=layout.tips_meet_m - gap, speed_m_per_s=speed_m_per_s),
                  int((gap / speed_m_per_s + period) / model.opt.timestep), {}, ("sensordata", "qvel"))
    axial, _ = contact_wrench(rec["sensordata"][0], idx, 2)
    touch = int(np.argmax(axial > 0.0))
    v = float(rec["qvel"][0, max(touch - 1, 0), idx.qvel["sleeve"]])
    return float(np.max(axial)), v * math.sqrt(p.contact.axial_stiffness_n_per_m * p.sleeve.mass_kg)


def _engaged(model: mujoco.MjModel, params: Params, *, gap_rad: np.ndarray | float = 0.0,
             relative_speed_rad_per_s: float = 0.0, drive_torque_n_m: np.ndarray | float = 0.0) -> InitialState:
    """Engaged in ring 1, its driving flank ``gap_rad`` from touching the sleeve's, the ring side faster by
    ``relative_speed_rad_per_s``."""
    layout = geometry.axial_layout(params.teeth)
    half = geometry.engagement_half_window_rad(params.teeth)
    i1 = params.driveline.gear1_ratio
    return make_state(model, params, sleeve_position_m=-layout.engaged_m, output_speed_rad_per_s=100.0,
                      motor_speed_rad_per_s=(100.0 + relative_speed_rad_per_s) * i1,
                      relative_angle_ring1_rad=-half + np.asarray(gap_rad, float),
                      drive_torque_n_m=drive_torque_n_m)


def _contact_radius_m(sensordata: np.ndarray, index: Index, ring: int) -> np.ndarray:
    """Force-weighted mean radius of the reported contact points, (...) [m] (the net contact's point is the
    centroid of a ring of contacts, on the axis)."""
    found, pos, force = contact_points(sensordata, index, ring)
    w = np.linalg.norm(force, axis=-1) * found
    r = np.hypot(pos[..., 0], pos[..., 1])
    return np.sum(w * r, axis=-1) / np.maximum(np.sum(w, axis=-1), 1e-300)


def flank_static(params: Params, drive_torque_n_m: float = 100.0, duration_s: float = 0.03) -> tuple[float, float]:
    """Engaged in gear 1 under a steady drive torque: (flank compression [m], reference F/K_fl [m]), both at the
    contact radius, over the second half of the run; F = flank torque/(N·r)."""
    p = contact_only(params)
    model = compile_model(p)
    idx = Index.of(model)
    half = geometry.engagement_half_window_rad(p.teeth)
    rec = rollout(model, _engaged(model, p, drive_torque_n_m=drive_torque_n_m), int(duration_s / model.opt.timestep),
                  {"drive_motor": drive_torque_n_m, "road_load": -p.driveline.road_load_n_m})
    sd, qpos = rec["sensordata"][0], rec["qpos"][0]
    tail = slice(sd.shape[0] // 2, None)
    _, torque = contact_wrench(sd[tail], idx, 1)
    r = _contact_radius_m(sd[tail], idx, 1)
    rel = qpos[tail, idx.qpos["output_shaft"]] - qpos[tail, idx.qpos["ring1"]]
    return _flank_compression(torque, r, rel, half, p)


def _flank_compression(torque: np.ndarray, r: np.ndarray, rel: np.ndarray, half: float, p: Params
                       ) -> tuple[float, float]:
    """Ring 1's mean flank compression at the contact radius [m] and its reference F/K_fl [m], F = flank torque/(N·r),
    from per-step flank torque, contact radius and relative angle output shaft − ring 1 (engaged at −half)."""
    compression = float(np.mean((-half - rel) * r))
    force = float(np.mean(np.abs(torque) / r)) / p.teeth.tooth_count
    return compression, force / p.contact.flank_stiffness_n_per_m


def flank_slide(params: Params, drive_torque_n_m: float = 5.0, sleeve_speed_m_per_s: float = 0.15,
                duration_s: float = 0.006) -> tuple[int, float, float, float]:
    """The sleeve sliding to depth along ring 1's flanks at ``sleeve_speed_m_per_s`` while they carry a steady drive
    torque, pushed with the flanks' Coulomb friction μ·T_fl/r so that it keeps its speed (a conventional shift's
    last millimetre while the torque returns).

    From below the ring teeth's lead-in (where the flank piece carries the flank with K_fl) to 0.1 mm short of full
    depth, from 1 ms on (the flank mode settled):
    (steps in which the flanks carry less than 5 % of their mean torque, flank compression [m], reference
    F/K_fl [m], mean sleeve speed [m/s]). A sliding contact's normal force that does not come from its spring
    (MuJoCo's elliptic cone on its surface, tooth_contact.flank_solreffriction) shows as a compression below F/K_fl;
    where it exceeds the load, as steps without contact.
    """
    p = contact_only(params)
    model = compile_model(p)
    idx = Index.of(model)
    t, layout = p.teeth, geometry.axial_layout(params.teeth)
    half = geometry.engagement_half_window_rad(t)
    i1 = p.driveline.gear1_ratio
    r_m = tooth_contact.mean_tooth_radius_m(t)
    below_lead_in = layout.flanks_overlap_m + tooth_contact.ROOF_BAND_M + 0.5 * t.engagement_overlap_m
    state = make_state(model, p, sleeve_position_m=-below_lead_in, output_speed_rad_per_s=100.0,
                       motor_speed_rad_per_s=100.0 * i1, relative_angle_ring1_rad=-half,
                       sleeve_speed_m_per_s=-sleeve_speed_m_per_s, drive_torque_n_m=drive_torque_n_m)
    push = -p.contact.friction_coefficient * drive_torque_n_m * i1 / r_m
    rec = rollout(model, state, int(duration_s / model.opt.timestep),
                  {"drive_motor": drive_torque_n_m, "road_load": -p.driveline.road_load_n_m,
                   "sleeve_disturbance": push})
    sd, qpos = rec["sensordata"][0], rec["qpos"][0]
    x = -qpos[:, idx.qpos["sleeve"]]
    keep = (np.arange(len(x)) >= int(0.001 / model.opt.timestep)) & (x < layout.engaged_m - 1e-4)
    _, torque = contact_wrench(sd[keep], idx, 1)
    r = _contact_radius_m(sd[keep], idx, 1)
    rel = qpos[keep, idx.qpos["output_shaft"]] - qpos[keep, idx.qpos["ring1"]]
    carried = np.abs(torque) > 0.05 * np.mean(np.abs(torque))
    compression, reference = _flank_compression(torque[carried], r[carried], rel[carried], half, p)
    speed = float(np.mean(np.diff(x[keep])) / model.opt.timestep)
    return int(np.sum(~carried)), compression, reference, speed


def flank_impact(params: Params, tangential_speed_m_per_s: float = 0.05, timestep_s: float | None = None
                 ) -> tuple[float, float]:
    r"""Undamped: the ring side closes the last 2 µm of backlash at v = Δω·r onto the engaged flanks:
    (peak flank force [N], reference :math:`Δω\sqrt{N K_{fl} J}` with J the flank mode's reduced inertia)."""
    p = contact_only(params).replace(contact={"flank_damping_ratio": 0.0})
    if timestep_s is not None:
        p = p.replace(simulation={"timestep_s": timestep_s, "control_period_s": timestep_s})
    model = compile_model(p)
    idx = Index.of(model)
    r_m = tooth_contact.mean_tooth_radius_m(p.teeth)
    d_omega = tangential_speed_m_per_s / r_m
    j_red = flank_effective_mass_kg(model, p, 1) * r_m**2
    period = 2 * math.pi * math.sqrt(j_red / (p.teeth.tooth_count * p.contact.flank_stiffness_n_per_m * r_m**2))
    gap = 2e-6 / r_m
    rec = rollout(model, _engaged(model, p, gap_rad=gap, relative_speed_rad_per_s=d_omega),
                  int((gap / d_omega + period) / model.opt.timestep), {})
    _, torque = contact_wrench(rec["sensordata"][0], idx, 1)
    r = _contact_radius_m(rec["sensordata"][0], idx, 1)
    peak = int(np.argmax(np.abs(torque)))
    # Torsional stiffness N·K_fl·r², so the peak torque is Δω·r·√(N·K_fl·J) and the force at r is Δω·√(N·K_fl·J):
    # v·√(K·m_eff) with v = Δω·r and m_eff = J/r², whatever the radius the contact points sit at.
    return float(abs(torque[peak]) / r[peak]), d_omega * math.sqrt(
        p.teeth.tooth_count * p.contact.flank_stiffness_n_per_m * j_red)


def _chamfer_touch_m(model: mujoco.MjModel, state: InitialState, index: Index, x_lo: float, x_hi: float) -> float:
    """Sleeve position at which the chamfers of ``state`` first touch, by bisection on the collision [m]."""
    data = mujoco.MjData(model)
    for _ in range(40):
        x = 0.5 * (x_lo + x_hi)
        state.load(model, data)
        data.qpos[index.qpos["sleeve"]] = x
        mujoco.mj_forward(model, data)
        x_lo, x_hi = (x_lo, x) if data.ncon > 0 else (x, x_hi)
    return x_lo


def chamfer_slide(params: Params, axial_speed_m_per_s: float = 0.01, force_n: float = 80.0,
                  duration_s: float = 0.03) -> tuple[int, float, float, float]:
    """The sleeve pressed with ``force_n`` onto ring 2's chamfers while the ring turns away so that the chamfer
    recedes axially at ``axial_speed_m_per_s``; a drive torque holds the ring's speed against the chamfer torque.

    Returns, from 5 ms on: (single-step contact losses, steps without contact, axial force std/mean, mean axial
    force [N]).
    """
    p = contact_only(params)
    model = compile_model(p)
    idx = Index.of(model)
    t = p.teeth
    layout = geometry.axial_layout(t)
    half_window, pitch = geometry.engagement_half_window_rad(t), geometry.pitch_rad(t)
    # Half way up a ring chamfer; the chamfer pushes the ring towards alignment (Δθ → 0), i.e. θ_ring2 increasing.
    d2 = 0.5 * (half_window + pitch / 2) + 0.25 * (pitch / 2 - half_window)
    r_m = tooth_contact.mean_tooth_radius_m(t)
    omega = axial_speed_m_per_s * math.tan(t.chamfer_angle_rad) / r_m
    i2 = p.driveline.gear2_ratio
    probe = make_state(model, p, sleeve_position_m=0.0, output_speed_rad_per_s=0.0, motor_speed_rad_per_s=0.0,
                       relative_angle_ring2_rad=d2)
    x0 = _chamfer_touch_m(model, probe, idx, layout.tips_meet_m, layout.flanks_overlap_m)
    state = make_state(model, p, sleeve_position_m=x0, output_speed_rad_per_s=0.0,
                       motor_speed_rad_per_s=omega * i2, relative_angle_ring2_rad=d2)
    mu = p.contact.friction_coefficient
    tan_a = 1.0 / math.tan(t.chamfer_angle_rad)
    hold = -force_n * (tan_a - mu) / (1 + mu * tan_a) * r_m / i2
    rec = rollout(model, state, int(duration_s / model.opt.timestep),
                  {"sleeve_disturbance": force_n, "drive_motor": hold})
    axial, _ = contact_wrench(rec["sensordata"][0], idx, 2)
    a = axial[int(0.005 / model.opt.timestep):]
    return single_step_losses(a), int(np.sum(a <= 0.0)), float(np.std(a) / np.mean(a)), float(np.mean(a))


def flank_piece_normals(params: Params, penetrations_m: tuple[float, ...] = (5e-6, 20e-6), step_m: float = 2e-6
                        ) -> dict[float, float]:
    """A sleeve sliding to depth along ring 1's flanks, pressed ``penetration`` into them: the largest axial
    component |n_z| of any flank-piece contact normal, per penetration [-].

    The sleeve is placed (no dynamics) at every ``step_m`` of its flank edge's depth from the ring's chamfer base
    to half the engagement overlap below the lead-in's bottom, turned against the driving flanks by
    ``penetration``/r_i, and the contacts found by MuJoCo's collision. Reference: the lead-in's incline
    (:data:`~nsamt_mj.tooth_contact.FLANK_LEAD_IN_DEPTH_M`), the steepest face the flank piece has; a square-edged
    flank piece gives the sleeve chamfer's normal (sin β_dog = 0.87 axial).
    """
    model = compile_model(params)
    idx = Index.of(model)
    data = mujoco.MjData(model)
    t = params.teeth
    layout = geometry.axial_layout(t)
    h_s, h_r = geometry.chamfer_height_m(t.sleeve_tooth_width_m, t), geometry.chamfer_height_m(t.ring_tooth_width_m, t)
    flank = np.array([model.geom(g).name.endswith("_flank") for g in range(model.ngeom)])
    depths = np.arange(h_r, h_r + t.engagement_overlap_m, step_m)
    out = {}
    for pen in penetrations_m:
        make_state(model, params, sleeve_position_m=-layout.tips_meet_m, output_speed_rad_per_s=0.0,
                   motor_speed_rad_per_s=0.0,
                   relative_angle_ring1_rad=-geometry.engagement_half_window_rad(t) - pen / t.inner_radius_m
                   ).load(model, data)
        worst = 0.0
        for depth in depths:
            data.qpos[idx.qpos["sleeve"]] = -(layout.tips_meet_m + h_s + depth)
            mujoco.mj_kinematics(model, data)
            mujoco.mj_collision(model, data)
            for c in data.contact[:data.ncon]:
                if flank[c.geom[0]] or flank[c.geom[1]]:
                    worst = max(worst, abs(float(c.frame[2])))
        out[pen] = worst
    return out


def lead_in_normal_z(params: Params) -> float:
    """Axial component of the flank piece's lead-in face normal, the reference of :func:`flank_piece_normals`."""
    _, flank = tooth_contact.ring_tooth_pieces(params.teeth)
    z_top = flank.bounds[1][2]
    v = flank.vertices
    top_half = np.max(np.abs(v[np.isclose(v[:, 2], z_top), 1]))
    full = params.teeth.ring_tooth_width_m / 2
    z_lead = np.max(v[np.isclose(np.abs(v[:, 1]), full), 2])
    slope = (full - top_half) / (z_top - z_lead)
    return slope / math.sqrt(1.0 + slope**2)


def _moving_mean(x: np.ndarray, n: int) -> np.ndarray:
    kernel = np.ones(n) / n
    return np.convolve(x, kernel, mode="same")


def torque_steps(params: Params, drive_torques_n_m: tuple[float, ...] = (30.0, 200.0),
                 gap_fractions: tuple[float, ...] = (1e-4, 0.1, 0.5), duration_s: float = 0.05
                 ) -> list[dict[str, float]]:
    """Engaged in gear 1, a drive-torque step at t = 0 with the driving flanks ``gap_fraction`` of the backlash
    apart; all cases in one batch. Per case: landing time, mean flank torque and ripple (std about the
    :data:`RIPPLE_WINDOW_S` moving mean / mean) over 15 ms from 5 ms after the landing."""
    model = compile_model(params)
    idx = Index.of(model)
    cases = [(tq, g) for tq in drive_torques_n_m for g in gap_fractions]
    torque = np.array([c[0] for c in cases])
    gaps = np.array([c[1] for c in cases]) * geometry.backlash_rad(params.teeth)
    # The half-shaft is not preloaded: the step is a step.
    state = _engaged(model, params, gap_rad=gaps, drive_torque_n_m=torque)
    state.qpos[:, idx.qpos["vehicle"]] = state.qpos[:, idx.qpos["output_shaft"]]
    rec = rollout(model, state, int(duration_s / model.opt.timestep),
                  {"drive_motor": torque, "road_load": 0.0})
    dt = model.opt.timestep
    out = []
    for k, (tq, g) in enumerate(cases):
        _, tau = contact_wrench(rec["sensordata"][k], idx, 1)
        tau = np.abs(tau)
        land = int(np.argmax(tau > 1.0))
        w = slice(land + int(0.005 / dt), land + int(0.020 / dt))
        seg = tau[w]
        hp = seg - _moving_mean(tau, int(RIPPLE_WINDOW_S / dt))[w]
        edge = int(RIPPLE_WINDOW_S / dt) // 2
        out.append({"drive_torque_n_m": tq, "gap_fraction": g, "landing_s": land * dt,
                    "mean_flank_torque_n_m": float(np.mean(seg)),
                    "ripple": float(np.std(hp[edge:-edge]) / np.mean(seg)),
                    "peak_flank_torque_n_m": float(np.max(tau))})
    return out


def hub_friction(params: Params) -> dict[str, float]:
    """The sleeve in neutral (no tooth contact), fork a 1 N/m spring: creep under 0.6·f_s for 0.2 s; stopping
    distance from 0.1 m/s against −10 N; the largest friction force along the velocity (> 0 pushes with the
    motion), from m·Δv/dt − F."""
    p = params.replace(sleeve={"fork_stiffness_n_per_m": 1.0})
    model = compile_model(p)
    idx = Index.of(model)
    f_s, m = p.sleeve.hub_friction_n, p.sleeve.mass_kg
    dt = model.opt.timestep
    states = [make_state(model, p, sleeve_position_m=0.0, output_speed_rad_per_s=0.0, motor_speed_rad_per_s=0.0,
                         sleeve_speed_m_per_s=v) for v in (0.0, 0.1)]
    both = InitialState(*(np.concatenate([getattr(s, f) for s in states]) for f in ("qpos", "qvel", "act")))
    push = np.array([0.6 * f_s, -10.0])
    rec = rollout(model, both, int(0.2 / dt), {"sleeve_disturbance": push}, ("qpos", "qvel"))
    x = rec["qpos"][:, :, idx.qpos["sleeve"]]
    # The stopping case until it has stopped and turned (−10 N > f_s): later it runs into the end stop.
    n_stop = int(np.argmax(rec["qvel"][1, :, idx.qvel["sleeve"]] < -0.01))
    v = rec["qvel"][1, :n_stop, idx.qvel["sleeve"]]
    moving = np.abs(v[1:]) > 1e-4
    friction = m * np.diff(v) / dt - push[1]
    return {"creep_m": float(abs(x[0, -1] - x[0, 0])),
            "stop_m": float(np.max(x[1]) - both.qpos[1, idx.qpos["sleeve"]]),
            "stop_reference_m": 0.1**2 / (2 * (10.0 + f_s) / m),
            "push_with_motion_n": float(np.max(friction[moving] * np.sign(v[1:][moving])))}


def half_shaft_frequency(params: Params) -> tuple[float, float]:
    """Sleeve in neutral, the half-shaft released from a 1 mrad twist: (measured, reference) damped natural
    frequency [rad/s]; reference √(k/J_red)·√(1 − ζ²), J_red = output side (shaft + sleeve) with the vehicle."""
    model = compile_model(params)
    idx = Index.of(model)
    state = make_state(model, params, sleeve_position_m=0.0, output_speed_rad_per_s=0.0, motor_speed_rad_per_s=0.0)
    state.qpos[:, idx.qpos["vehicle"]] = state.qpos[:, idx.qpos["output_shaft"]] - 1e-3
    dt = model.opt.timestep
    rec = rollout(model, state, int(0.15 / dt), {}, ("sensordata",))
    twist = rec["sensordata"][0, :, idx.sensor["half_shaft_twist"]][:, 0]
    crossings = np.flatnonzero(np.diff(np.sign(twist)) != 0)
    t_cross = crossings * dt
    measured = math.pi / float(np.mean(np.diff(t_cross)))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    j_a = full[idx.qvel["output_shaft"], idx.qvel["output_shaft"]]
    j_v = full[idx.qvel["vehicle"], idx.qvel["vehicle"]]
    j_red = j_a * j_v / (j_a + j_v)
    k = params.driveline.half_shaft_stiffness_n_m_per_rad
    c = float(model.tendon_damping[model.tendon("half_shaft").id])
    zeta = c / (2 * math.sqrt(k * j_red))
    return measured, math.sqrt(k / j_red) * math.sqrt(1 - zeta**2)
