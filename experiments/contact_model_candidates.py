"""Which MuJoCo contact model carries a held load, a step load and an impact with the physical stiffness.

    python experiments/contact_model_candidates.py [--out DIR] [--json]

A toy of the dog clutch: the 0.5 kg sleeve on a slide with the project's 24 sleeve-tooth meshes against a ring of 24
ring-tooth meshes (fixed, or on a hinge turning at a set speed), K = 5e7 N/m for the ring's axial path, dt = 2e-5 s.
Candidates:

- ``direct``: solref (−K/m, −2ζ√(K/m)) per unit mass, impedance 0.99, multiccd on (the previous model);
- ``penalty d=…``: impedance d0 = dwidth = d ≪ 1/N, solref = (−K_c·(1−d)·Â, −C_c·(1−d)·Â) per contact with
  Â = ``body_invweight0`` (:mod:`nsamt_mj.tooth_contact`), multiccd off (one point per tooth pair);
- ``joint``: the compliance in a joint, a 1 kg tooth rim on an axial slide with spring K, the contact 10·K
  (direct, impedance 0.99).

Measured: the static penetration under 80 N vs F/K, the peak of a suddenly applied 80 N undamped vs 2F, the undamped
impact peak at 0.05 m/s vs v·√(K·m), and a chamfer slide (80 N, the ring retreating at 10 mm/s axially): single-step
contact losses (force > 20 N on both neighbours, < 1 N between) and the force std/mean after 5 ms; the wall time per
step. Then the hub friction (f_s = 5 N) as frictionloss with MuJoCo's default friction reference, tuned
(solreffriction (2·dt, 1), impedance 0.9999), and with noslip: creep under 0.6·f_s in 0.2 s, the stopping distance
from 0.1 m/s against −10 N vs v²/(2·a), and the largest friction force along the motion.

Writes ``contact_candidates.json`` into ``--out`` (default ``<repo>/out/contact/``) and prints the tables.
"""

from __future__ import annotations

import argparse
import json
import math
import time
from pathlib import Path

import mujoco
import numpy as np
import trimesh

from nsamt_mj import geometry
from nsamt_mj.contact_checks import single_step_losses
from nsamt_mj.params import Params
from nsamt_mj.tables import table

DEFAULT_OUT = Path(__file__).resolve().parent.parent / "out" / "contact"
STIFFNESS_N_PER_M = 5.0e7
SLEEVE_MASS_KG = 0.5
TIMESTEP_S = 2.0e-5
LOAD_N = 80.0
SPEED_M_PER_S = 0.05
CANDIDATES = ("direct", "penalty d=1e-2", "penalty d=1e-3", "penalty d=1e-4", "joint")


def _quat_z(angle: float) -> list[float]:
    return [math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)]


def build(candidate: str, *, damping_ratio: float, ring_angle_rad: float, ring_hinge: bool = False,
          hub_friction: str = "none") -> mujoco.MjModel:
    """The toy of one candidate; the sleeve's slide is joint 0, the ring's hinge (if any) joint 1."""
    t = Params().teeth
    layout = geometry.axial_layout(t)
    spec = mujoco.MjSpec()
    spec.compiler.degree = False
    spec.option.timestep = TIMESTEP_S
    spec.option.gravity = [0.0, 0.0, 0.0]
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    if candidate.startswith("penalty"):
        spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_MULTICCD
    spec.assets = {"s.stl": trimesh.exchange.stl.export_stl(geometry.sleeve_tooth_mesh(t)),
                   "r.stl": trimesh.exchange.stl.export_stl(geometry.ring_tooth_mesh(t))}
    spec.add_mesh(name="s", file="s.stl")
    spec.add_mesh(name="r", file="r.stl")
    sleeve = spec.worldbody.add_body(name="sleeve", mass=SLEEVE_MASS_KG, ipos=[0, 0, 0], inertia=[1e-3] * 3,
                                     explicitinertial=True)
    joint = sleeve.add_joint(name="sleeve", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1])
    if hub_friction != "none":
        joint.frictionloss = 5.0
    if hub_friction == "tuned":
        joint.solref_friction = [2 * TIMESTEP_S, 1.0]
        joint.solimp_friction = [0.9999, 0.9999, 0.001, 0.5, 2.0]
    rim_mass = 1.0 if candidate == "joint" else 2.0
    ring = spec.worldbody.add_body(name="ring", quat=_quat_z(ring_angle_rad), mass=rim_mass, ipos=[0, 0, 0],
                                   inertia=[500.0, 500.0, 1000.0], explicitinertial=True)
    if ring_hinge:
        ring.add_joint(name="ring", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1])
    if candidate == "joint":
        ring.add_joint(name="rim", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1], stiffness=STIFFNESS_N_PER_M,
                       damping=2 * damping_ratio * math.sqrt(STIFFNESS_N_PER_M * rim_mass))
    geoms = [sleeve.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname="s", quat=_quat_z(float(a)), contype=1,
                             conaffinity=0, condim=3, friction=[0, 0, 0], density=0)
             for a in geometry.sleeve_tooth_angles_rad(t)]
    for a in geometry.ring_tooth_angles_rad(t):
        q = np.zeros(4)
        mujoco.mju_mulQuat(q, np.array(_quat_z(float(a))), np.array([0.0, 1.0, 0.0, 0.0]))
        geoms.append(ring.add_geom(type=mujoco.mjtGeom.mjGEOM_MESH, meshname="r", quat=q.tolist(),
                                   pos=[0, 0, layout.ring_tip_z_m + t.ring_tooth_length_m], contype=0,
                                   conaffinity=1, condim=3, friction=[0, 0, 0], density=0))
    spec.add_actuator(name="push", target="sleeve", trntype=mujoco.mjtTrn.mjTRN_JOINT).set_to_motor()
    spec.add_sensor(name="contact", type=mujoco.mjtSensor.mjSENS_CONTACT, objtype=mujoco.mjtObj.mjOBJ_BODY,
                    objname="ring", reftype=mujoco.mjtObj.mjOBJ_BODY, refname="sleeve", intprm=[1 | 2, 3, 1])
    n = t.tooth_count
    if candidate.startswith("penalty"):
        d = float(candidate.split("=")[1])
        model = spec.compile()
        inv_weight = model.body_invweight0[model.body("sleeve").id, 0] + model.body_invweight0[model.body("ring").id, 0]
        k_c = STIFFNESS_N_PER_M / n
        c_c = 2 * damping_ratio * math.sqrt(STIFFNESS_N_PER_M * SLEEVE_MASS_KG) / n
        solref, solimp = [-k_c * (1 - d) * inv_weight, -c_c * (1 - d) * inv_weight], [d, d, 0.001, 0.5, 2.0]
    else:
        m_eff = SLEEVE_MASS_KG * rim_mass / (SLEEVE_MASS_KG + rim_mass) if candidate == "joint" else SLEEVE_MASS_KG
        k = (10.0 if candidate == "joint" else 1.0) * STIFFNESS_N_PER_M / m_eff
        z = 0.5 if candidate == "joint" else damping_ratio
        solref, solimp = [-k, -2 * z * math.sqrt(k)], [0.99, 0.99, 0.001, 0.5, 2.0]
    for g in geoms:
        g.solref, g.solimp = solref, solimp
    model = spec.compile()
    if hub_friction == "noslip":
        model.opt.noslip_iterations = 3
    return model


def _axial(data: mujoco.MjData) -> float:
    return -float(data.sensordata[3])  # the ring sits on +z: its push on the sleeve is along −z


def _run(model: mujoco.MjModel, data: mujoco.MjData, nstep: int) -> tuple[np.ndarray, float]:
    force = np.empty(nstep)
    t0 = time.perf_counter()
    for i in range(nstep):
        mujoco.mj_step(model, data)
        force[i] = _axial(data)
    return force, (time.perf_counter() - t0) / nstep


def measure_contact(candidate: str) -> dict[str, float]:
    t = Params().teeth
    layout = geometry.axial_layout(t)
    p = geometry.pitch_rad(t)
    row: dict[str, float | str] = {"candidate": candidate}
    for zeta, key in ((0.5, "static"), (0.0, "step")):
        model = build(candidate, damping_ratio=zeta, ring_angle_rad=p / 2)
        data = mujoco.MjData(model)
        data.qpos[0] = layout.tips_meet_m
        data.ctrl[0] = LOAD_N
        force, _ = _run(model, data, int((0.03 if key == "static" else 0.003) / TIMESTEP_S))
        if key == "static":
            row["static_um"] = (data.qpos[0] - layout.tips_meet_m) * 1e6
            row["static_ref_um"] = LOAD_N / STIFFNESS_N_PER_M * 1e6
            row["contacts"] = data.ncon
        else:
            row["step_peak_n"] = float(np.max(force))
            data = mujoco.MjData(model)
            data.qpos[0] = layout.tips_meet_m - 2e-6
            data.qvel[0] = SPEED_M_PER_S
            force, _ = _run(model, data, 150)
            row["impact_peak_n"] = float(np.max(force))
    row["impact_ref_n"] = SPEED_M_PER_S * math.sqrt(STIFFNESS_N_PER_M * SLEEVE_MASS_KG)
    # Chamfer slide: half way up a chamfer, the ring turning away so the face recedes at 10 mm/s axially.
    half_window = geometry.engagement_half_window_rad(t)
    d2 = 0.5 * (half_window + p / 2) + 0.25 * (p / 2 - half_window)
    model = build(candidate, damping_ratio=0.5, ring_angle_rad=-d2, ring_hinge=True)
    data = mujoco.MjData(model)
    data.qpos[0] = layout.tips_meet_m + 0.05e-3
    mujoco.mj_forward(model, data)
    while data.ncon > 0:
        data.qpos[0] -= 1e-6
        mujoco.mj_forward(model, data)
    ring_dof = model.joint("ring").dofadr[0]
    data.qvel[ring_dof] = 0.01 * math.tan(t.chamfer_angle_rad) / 0.042
    data.ctrl[0] = LOAD_N
    force, per_step = _run(model, data, int(0.03 / TIMESTEP_S))
    tail = force[int(0.005 / TIMESTEP_S):]
    row["slide_losses"] = single_step_losses(tail)
    row["slide_std_over_mean"] = float(np.std(tail) / np.mean(tail))
    row["us_per_step"] = per_step * 1e6
    return row


def measure_friction(variant: str) -> dict[str, float]:
    model = build("penalty d=1e-4", damping_ratio=0.5, ring_angle_rad=0.0, hub_friction=variant)
    data = mujoco.MjData(model)
    data.qpos[0] = -0.005
    data.ctrl[0] = 0.6 * 5.0
    for _ in range(int(0.2 / TIMESTEP_S)):
        mujoco.mj_step(model, data)
    creep = abs(data.qpos[0] + 0.005)
    data = mujoco.MjData(model)
    data.qpos[0], data.qvel[0], data.ctrl[0] = -0.005, 0.1, -10.0
    x_max, push = -0.005, -math.inf
    for _ in range(int(0.01 / TIMESTEP_S)):
        mujoco.mj_step(model, data)
        x_max = max(x_max, data.qpos[0])
        if data.qvel[0] > 1e-4:
            push = max(push, float(data.qfrc_constraint[0]))
    return {"variant": variant, "creep_mm": creep * 1e3, "stop_mm": (x_max + 0.005) * 1e3,
            "stop_ref_mm": 0.1**2 / (2 * 15.0 / SLEEVE_MASS_KG) * 1e3, "push_with_motion_n": push}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT)
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    args = parser.parse_args(argv)
    contact = [measure_contact(c) for c in CANDIDATES]
    friction = [measure_friction(v) for v in ("frictionloss", "tuned", "noslip")]
    result = {"stiffness_n_per_m": STIFFNESS_N_PER_M, "timestep_s": TIMESTEP_S, "contact": contact,
              "hub_friction": friction}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "contact_candidates.json").write_text(json.dumps(result, indent=2))
    if args.json:
        print(json.dumps(result, indent=2))
        return
    print(table([[r["candidate"], f"{r['static_um']:.3f}", f"{r['step_peak_n']:.1f}", f"{r['impact_peak_n']:.1f}",
                  r["contacts"], r["slide_losses"], f"{r['slide_std_over_mean']:.2e}", f"{r['us_per_step']:.0f}"]
                 for r in contact],
                ["candidate", "static [µm] (F/K 1.6)", "step [N] (2F 160)", "impact [N] (v√(Km) 250)", "contacts",
                 "slide losses", "slide std/mean", "µs/step"]))
    print(table([[r["variant"], f"{r['creep_mm']:.2e}", f"{r['stop_mm']:.4f}", f"{r['push_with_motion_n']:.2f}"]
                 for r in friction],
                ["hub friction", "creep 0.2 s [mm]", "stop [mm] (v²/2a 0.167)", "max push with motion [N]"]))
    print(f"wrote {args.out / 'contact_candidates.json'}")


if __name__ == "__main__":
    main()
