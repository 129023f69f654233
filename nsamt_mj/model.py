"""The NSAMT as a MuJoCo model, built procedurally with MjSpec from :class:`~nsamt_mj.params.Params`.

Bodies and joints (DESIGN.md §3), shaft axis = world z:

- ``output_shaft`` (hinge, the gearbox side of the half-shafts) → ``sleeve`` (slide on the hub splines, Coulomb
  friction f_s); ``vehicle`` (hinge, J_out) tied to the output shaft by the ``half_shaft`` tendon, a torsional
  spring-damper whose length is the twist θ_output − θ_vehicle (positive when driving);
- ``ring1``, ``ring2`` (hinges): idler gears with their dog rings, each tied to the ``drive_motor`` rotor hinge by a
  joint equality θ_gr,k = θ_m / i_k (the permanently meshed gear pair, rigid);
- ``shift_shaft`` (hinge) driven by MuJoCo's ``dcmotor`` actuator with Table 1 (R_a, (K_T, K_e), L_a, gear i_s,
  armature J_m, damping b_m, ±V_bat); the fork is a fixed tendon of length x_slv − L·θ_s with stiffness k_fork and
  damping, or (rigid fork) a joint equality x_slv = L·θ_s;
- every sleeve tooth is one convex mesh geom, every ring tooth two (roof and flank, :mod:`nsamt_mj.tooth_contact`);
  sleeve teeth collide only with ring teeth.

Actuators: ``shift_motor`` (dcmotor, ctrl = terminal voltage [V]), ``drive_motor`` (torque demand [N·m] through a
first-order lag, the delivered torque is the activation), ``road_load`` (torque on the output shaft [N·m]) and
``sleeve_disturbance`` (axial force on the sleeve [N], the interference of Sec. 4); ``road_load`` acts on the vehicle.

Contact: every tooth contact is a penalty spring-damper in N/m (:mod:`nsamt_mj.tooth_contact`): the roof pieces
carry K_ax/N each, the flank pieces K_fl each, one contact point per tooth pair (multiccd off). The sleeve's end
stops keep a per-unit-mass calibration (a hard stop, not a tooth).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
import trimesh

from nsamt_mj import driveline, geometry, tooth_contact
from nsamt_mj.params import Params
from nsamt_mj.sensors import CONTACT_POINTS, NET_CONTACT

SLEEVE_TOOTH_MESH = "sleeve_tooth.stl"
RING_ROOF_MESH = "ring_tooth_roof.stl"
RING_FLANK_MESH = "ring_tooth_flank.stl"
MODEL_XML = "nsamt.xml"

# Collision bits: sleeve teeth have contype 1, ring teeth conaffinity 1, nothing else collides.
_SLEEVE_CONTYPE, _SLEEVE_CONAFF = 1, 0
_RING_CONTYPE, _RING_CONAFF = 0, 1

# The gear pair and the rigid fork are stiff joint equalities; their time constant only has to be above 2·dt.
_EQUALITY_TIMECONST_FACTOR = 2.0
# Impedance of the hub friction row: its creep under a load F below f_s is (1 − d)·F/(m·b) with b = 1/dt.
_HUB_FRICTION_IMPEDANCE = 0.9999

JOINTS = ("output_shaft", "sleeve", "ring1", "ring2", "drive_motor", "shift_shaft", "vehicle")
ACTUATORS = ("shift_motor", "drive_motor", "road_load", "sleeve_disturbance")
CONTACT_SLOTS = 8
"""Contacts reported per ring (largest force first) for display."""


def _stl_bytes(mesh: trimesh.Trimesh) -> bytes:
    return trimesh.exchange.stl.export_stl(mesh)


def mesh_assets(params: Params) -> dict[str, bytes]:
    """The tooth meshes as binary STL files, by file name."""
    roof, flank = tooth_contact.ring_tooth_pieces(params.teeth)
    return {SLEEVE_TOOTH_MESH: _stl_bytes(geometry.sleeve_tooth_mesh(params.teeth)),
            RING_ROOF_MESH: _stl_bytes(roof), RING_FLANK_MESH: _stl_bytes(flank)}


def _quat_z(angle: float) -> list[float]:
    return [math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)]


def _quat_mul(a: list[float], b: list[float]) -> list[float]:
    out = np.zeros(4)
    mujoco.mju_mulQuat(out, np.asarray(a, float), np.asarray(b, float))
    return out.tolist()


def _joint_coupling(ratio: float) -> list[float]:
    """eq_data of a joint equality q1 = ratio·q2; index 10 is 1 as the XML parser writes it (round trip)."""
    data = [0.0] * 12
    data[1] = ratio
    data[10] = 1.0
    return data


def _axial_inertia(izz: float) -> list[float]:
    """Principal inertia of a disc-like part turning about z with I_zz = ``izz`` [kg·m²]."""
    return [izz / 2, izz / 2, izz]


def _ring_inertia(mass: float, r_in: float, r_out: float) -> list[float]:
    return _axial_inertia(0.5 * mass * (r_in**2 + r_out**2))


def _inertial_body(parent: mujoco.MjsBody, name: str, *, mass_kg: float, inertia_kg_m2: list[float],
                   pos: list[float] | None = None, ipos: list[float] | None = None) -> mujoco.MjsBody:
    """A body with an explicit inertial. ``ipos`` is always set: without it MjSpec moves the COM and ``to_xml``
    drops the inertial (DESIGN.md §4)."""
    body = parent.add_body(name=name) if pos is None else parent.add_body(name=name, pos=pos)
    body.mass = mass_kg
    body.ipos = ipos if ipos is not None else [0.0, 0.0, 0.0]
    body.inertia = inertia_kg_m2
    body.explicitinertial = True
    return body


def build_spec(params: Params | None = None) -> mujoco.MjSpec:
    """The complete NSAMT model as an MjSpec; :func:`compile_model` compiles it."""
    p = params or Params()
    t, sa, sl, dl, dm, ct, sim = (p.teeth, p.shift_actuator, p.sleeve, p.driveline, p.drive_motor, p.contact,
                                  p.simulation)
    layout = geometry.axial_layout(t)
    spec = mujoco.MjSpec()
    spec.modelname = "nsamt"
    spec.compiler.degree = False
    spec.compiler.autolimits = True
    # Numbers written to the XML must be exactly the compiled ones (round trip), not rounded.
    spec.compiler.savecompiled = False
    spec.option.timestep = sim.timestep_s
    spec.option.integrator = {"implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
                              "Euler": mujoco.mjtIntegrator.mjINT_EULER, "RK4": mujoco.mjtIntegrator.mjINT_RK4,
                              "implicit": mujoco.mjtIntegrator.mjINT_IMPLICIT}[sim.integrator]
    spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
    # A sliding contact's normal force gains μ·(its friction reference)/impratio (tooth_contact.flank_solreffriction).
    spec.option.impratio = ct.friction_impedance_ratio
    # One contact point per tooth pair: each point is one tooth's spring (tooth_contact), so their count must be
    # the count of touching tooth pairs; it also halves the contact count.
    spec.option.disableflags |= mujoco.mjtDisableBit.mjDSBL_MULTICCD
    spec.option.gravity = [0.0, 0.0, 0.0]  # the shaft axis is horizontal in a car; gravity acts on no DOF
    spec.option.o_margin = ct.margin_m
    spec.visual.global_.offwidth = 1280
    spec.visual.global_.offheight = 960
    spec.stat.center = [0.0, 0.0, 0.0]
    spec.stat.extent = 0.25

    assets = mesh_assets(p)
    for name in assets:
        spec.add_mesh(name=name.removesuffix(".stl"), file=name)
    spec.assets = assets

    # The sleeve's end stops: a hard stop calibrated per unit mass on the sleeve (not a tooth contact).
    k_stop = ct.axial_stiffness_n_per_m / sl.mass_kg
    stop_solref = [-k_stop, -2.0 * ct.damping_ratio * math.sqrt(k_stop)]
    stop_solimp = [0.99, 0.99, 0.001, 0.5, 2.0]
    tooth_solimp = tooth_contact.solimp(ct.impedance)
    eq_solref = [_EQUALITY_TIMECONST_FACTOR * 2 * sim.timestep_s, 1.0]
    # MuJoCo's default equality impedance (0.9, 0.95) would leave the gear mesh visibly soft under load.
    eq_solimp = [0.999, 0.999, 0.001, 0.5, 2.0]

    spec.add_material(name="steel", rgba=[0.62, 0.64, 0.68, 1.0])
    spec.add_material(name="sleeve", rgba=[0.85, 0.55, 0.15, 1.0])
    spec.add_material(name="ring1", rgba=[0.25, 0.45, 0.85, 1.0])
    spec.add_material(name="ring2", rgba=[0.20, 0.70, 0.35, 1.0])
    spec.add_material(name="motor", rgba=[0.35, 0.35, 0.40, 1.0])

    def visual(body: mujoco.MjsBody, **kw) -> None:
        body.add_geom(contype=0, conaffinity=0, group=1, density=0.0, **kw)

    def tooth(body: mujoco.MjsBody, name: str, mesh: str, angle: float, flip: bool, z: float, material: str,
              contype: int, conaffinity: int, priority: int) -> mujoco.MjsGeom:
        quat = _quat_z(angle)
        if flip:  # ring 2's teeth point towards -z: the ring tooth turned about its radial axis
            quat = _quat_mul(quat, [0.0, 1.0, 0.0, 0.0])
        # solref is set once the inverse weights are known (_set_tooth_springs).
        return body.add_geom(name=name, type=mujoco.mjtGeom.mjGEOM_MESH, meshname=mesh, pos=[0.0, 0.0, z],
                             quat=quat, material=material, contype=contype, conaffinity=conaffinity, condim=3,
                             friction=[ct.friction_coefficient, 0.0, 0.0], solimp=tooth_solimp,
                             margin=ct.margin_m, density=0.0, group=0, priority=priority)

    r_i, r_o = t.inner_radius_m, t.outer_radius_m
    # Output shaft (the gearbox side of the half-shafts), and the sleeve sliding on it.
    shaft = _inertial_body(spec.worldbody, "output_shaft", mass_kg=5.0,
                           inertia_kg_m2=_axial_inertia(dl.output_shaft_inertia_kg_m2))
    shaft.add_joint(name="output_shaft", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1])
    visual(shaft, type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[0.25 * r_i, 0.09], material="steel")
    visual(shaft, type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.26 * r_i, 0.004, 0.0895], material="steel")

    sleeve = _inertial_body(shaft, "sleeve", mass_kg=sl.mass_kg,
                            inertia_kg_m2=_ring_inertia(sl.mass_kg, r_i, driveline.sleeve_outer_radius_m(t)))
    sleeve.add_joint(name="sleeve", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 0, 1],
                     range=[-layout.stop_m, layout.stop_m], frictionloss=sl.hub_friction_n,
                     solref_limit=stop_solref, solimp_limit=stop_solimp,
                     # Coulomb: the friction row's reference decays the velocity at 1/dt, faster than any real
                     # deceleration, so it never pushes with the motion; d0 = 0.9999 leaves a creep of ~1e-8 m/s
                     # under 0.6·f_s (README, Contact model).
                     solref_friction=[2.0 * sim.timestep_s, 1.0],
                     solimp_friction=[_HUB_FRICTION_IMPEDANCE, _HUB_FRICTION_IMPEDANCE, 0.001, 0.5, 2.0])
    visual(sleeve, type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[r_o + 0.010, t.sleeve_tooth_length_m / 2 * 0.8],
           material="sleeve", rgba=[0.85, 0.55, 0.15, 0.25])
    sleeve_teeth = [tooth(sleeve, f"sleeve_tooth{k:02d}", "sleeve_tooth", float(ang), False, 0.0, "sleeve",
                          _SLEEVE_CONTYPE, _SLEEVE_CONAFF, 0)
                    for k, ang in enumerate(geometry.sleeve_tooth_angles_rad(t))]
    sleeve.add_site(name="sleeve_fork", pos=[0.0, r_o + 0.010, 0.0], size=[0.003, 0, 0])

    # The vehicle behind the half-shafts, on the shaft axis beyond ring 2.
    vehicle = _inertial_body(spec.worldbody, "vehicle", mass_kg=10.0, pos=[0.0, 0.0, 0.12],
                             inertia_kg_m2=_axial_inertia(dl.output_inertia_kg_m2))
    vehicle.add_joint(name="vehicle", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1])
    visual(vehicle, type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[0.25 * r_i, 0.02], material="steel")
    visual(vehicle, type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.26 * r_i, 0.004, 0.0205], material="motor")
    half_shaft = spec.add_tendon(name="half_shaft", stiffness=dl.half_shaft_stiffness_n_m_per_rad,
                                 springlength=[0.0, 0.0])
    half_shaft.wrap_joint("output_shaft", 1.0)
    half_shaft.wrap_joint("vehicle", -1.0)

    # Gear rings: ring 1 on the -z side with teeth pointing +z, ring 2 mirrored.
    roofs: dict[int, list[mujoco.MjsGeom]] = {}
    flanks: dict[int, list[mujoco.MjsGeom]] = {}
    for k_ring, sign in ((1, -1.0), (2, 1.0)):
        ring = _inertial_body(spec.worldbody, f"ring{k_ring}", mass_kg=2.0,
                              ipos=[0.0, 0.0, sign * (layout.ring_tip_z_m + t.ring_tooth_length_m + 0.006)],
                              inertia_kg_m2=_axial_inertia(dl.ring_inertia_kg_m2))
        ring.add_joint(name=f"ring{k_ring}", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1])
        root_z = sign * (layout.ring_tip_z_m + t.ring_tooth_length_m)
        roofs[k_ring], flanks[k_ring] = [], []
        for k, ang in enumerate(geometry.ring_tooth_angles_rad(t)):
            for piece, geoms in (("roof", roofs[k_ring]), ("flank", flanks[k_ring])):
                geoms.append(tooth(ring, f"ring{k_ring}_tooth{k:02d}_{piece}", f"ring_tooth_{piece}", float(ang),
                                   sign > 0, root_z, f"ring{k_ring}", _RING_CONTYPE, _RING_CONAFF, 1))
            # The flank pieces collide through explicit pairs (_set_tooth_springs), which have their own friction
            # reference: a geom's friction rows are damped with its contact damping, explicitly in the penalty
            # limit, and the damping of a physical landing would damp the sleeve's axial slip along the flanks by
            # N·C_fl·dt/m_slv ≈ 9 of its speed per step: unstable.
            flanks[k_ring][-1].contype = 0
            flanks[k_ring][-1].conaffinity = 0
        visual(ring, type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[r_o + 0.020, 0.006],
               pos=[0, 0, root_z + sign * 0.006], material=f"ring{k_ring}")

    # Drive motor rotor: gears it to both rings (the idler gears are always in mesh).
    rotor = _inertial_body(spec.worldbody, "drive_motor", mass_kg=10.0, pos=[0.16, 0.0, 0.0],
                           inertia_kg_m2=_axial_inertia(dm.rotor_inertia_kg_m2))
    rotor.add_joint(name="drive_motor", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1])
    visual(rotor, type=mujoco.mjtGeom.mjGEOM_CYLINDER, size=[0.06, 0.05], material="motor")
    visual(rotor, type=mujoco.mjtGeom.mjGEOM_BOX, size=[0.058, 0.006, 0.0505], material="steel")
    for k_ring, ratio in ((1, dl.gear1_ratio), (2, dl.gear2_ratio)):
        spec.add_equality(name=f"gear{k_ring}_mesh", type=mujoco.mjtEq.mjEQ_JOINT, name1=f"ring{k_ring}",
                          name2="drive_motor", data=_joint_coupling(1.0 / ratio),
                          solref=eq_solref, solimp=eq_solimp)

    # Shift shaft (its axis along world x), with the finger reaching down to the sleeve's fork groove.
    shift = _inertial_body(spec.worldbody, "shift_shaft", mass_kg=0.2, inertia_kg_m2=[1e-5, 1e-5, 1e-5],
                           pos=[0.0, r_o + 0.010 + sa.finger_length_m, 0.0])
    # θ_s > 0 moves the finger tip, and the sleeve, towards +z.
    shift.add_joint(name="shift_shaft", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[-1, 0, 0])
    visual(shift, type=mujoco.mjtGeom.mjGEOM_CAPSULE, fromto=[0, 0, 0, 0, -sa.finger_length_m, 0],
           size=[0.003, 0, 0], material="steel")
    visual(shift, type=mujoco.mjtGeom.mjGEOM_CYLINDER, fromto=[-0.03, 0, 0, 0.03, 0, 0], size=[0.005, 0, 0],
           material="steel")

    if sl.fork_rigid:
        spec.add_equality(name="fork", type=mujoco.mjtEq.mjEQ_JOINT, name1="sleeve", name2="shift_shaft",
                          data=_joint_coupling(sa.finger_length_m), solref=eq_solref, solimp=eq_solimp)
    else:
        fork = spec.add_tendon(name="fork", stiffness=sl.fork_stiffness_n_per_m,
                               damping=sl.fork_damping_n_s_per_m, springlength=[0.0, 0.0])
        fork.wrap_joint("sleeve", 1.0)
        fork.wrap_joint("shift_shaft", -sa.finger_length_m)

    motor = spec.add_actuator(name="shift_motor", target="shift_shaft", trntype=mujoco.mjtTrn.mjTRN_JOINT)
    motor.set_to_dcmotor(motorconst=[sa.torque_constant_n_m_per_a, sa.back_emf_constant_v_s_per_rad],
                         resistance=sa.resistance_ohm, inductance=[sa.inductance_h, 0.0])
    motor.gear = [sa.reduction_ratio, 0, 0, 0, 0, 0]
    motor.armature = sa.rotor_inertia_kg_m2
    motor.damping = [sa.damping_n_m_s_per_rad, 0.0, 0.0]
    motor.ctrllimited = True
    motor.ctrlrange = [-sa.supply_voltage_v, sa.supply_voltage_v]

    drive = spec.add_actuator(name="drive_motor", target="drive_motor", trntype=mujoco.mjtTrn.mjTRN_JOINT)
    drive.dyntype = mujoco.mjtDyn.mjDYN_FILTEREXACT
    drive.dynprm = [dm.torque_time_constant_s] + [0.0] * 9
    drive.gaintype = mujoco.mjtGain.mjGAIN_FIXED
    drive.gainprm = [1.0] + [0.0] * 9
    drive.biastype = mujoco.mjtBias.mjBIAS_NONE
    drive.ctrllimited = True
    drive.ctrlrange = [-dm.torque_limit_n_m, dm.torque_limit_n_m]

    load = spec.add_actuator(name="road_load", target="vehicle", trntype=mujoco.mjtTrn.mjTRN_JOINT)
    load.set_to_motor()
    dist = spec.add_actuator(name="sleeve_disturbance", target="sleeve", trntype=mujoco.mjtTrn.mjTRN_JOINT)
    dist.set_to_motor()

    def sensor(name: str, stype: mujoco.mjtSensor, objtype: mujoco.mjtObj, objname: str) -> None:
        spec.add_sensor(name=name, type=stype, objtype=objtype, objname=objname)

    for j in JOINTS:
        sensor(f"{j}_pos", mujoco.mjtSensor.mjSENS_JOINTPOS, mujoco.mjtObj.mjOBJ_JOINT, j)
        sensor(f"{j}_vel", mujoco.mjtSensor.mjSENS_JOINTVEL, mujoco.mjtObj.mjOBJ_JOINT, j)
    sensor("shift_motor_force", mujoco.mjtSensor.mjSENS_ACTUATORFRC, mujoco.mjtObj.mjOBJ_ACTUATOR, "shift_motor")
    sensor("drive_motor_torque", mujoco.mjtSensor.mjSENS_ACTUATORFRC, mujoco.mjtObj.mjOBJ_ACTUATOR, "drive_motor")
    if not sl.fork_rigid:
        sensor("fork_deflection", mujoco.mjtSensor.mjSENS_TENDONPOS, mujoco.mjtObj.mjOBJ_TENDON, "fork")
    sensor("half_shaft_twist", mujoco.mjtSensor.mjSENS_TENDONPOS, mujoco.mjtObj.mjOBJ_TENDON, "half_shaft")
    # Net contact wrench sleeve <- ring (world frame), and the largest individual contacts for display.
    for k_ring in (1, 2):
        spec.add_sensor(name=f"contact_ring{k_ring}", type=mujoco.mjtSensor.mjSENS_CONTACT,
                        objtype=mujoco.mjtObj.mjOBJ_BODY, objname=f"ring{k_ring}",
                        reftype=mujoco.mjtObj.mjOBJ_BODY, refname="sleeve",
                        intprm=[NET_CONTACT.dataspec, 3, 1])
        if p.simulation.contact_point_sensors:
            spec.add_sensor(name=f"contacts_ring{k_ring}", type=mujoco.mjtSensor.mjSENS_CONTACT,
                            objtype=mujoco.mjtObj.mjOBJ_BODY, objname=f"ring{k_ring}",
                            reftype=mujoco.mjtObj.mjOBJ_BODY, refname="sleeve",
                            intprm=[CONTACT_POINTS.dataspec, 2, CONTACT_SLOTS])
    colliding = _collide_subset(p, sleeve_teeth)
    _set_tooth_springs(spec, p, colliding, roofs, flanks)
    _share_springs(spec, p, [*roofs[1], *roofs[2], *flanks[1], *flanks[2]])
    if not p.simulation.visual_geoms:
        _drop_drawn_only(spec)
    return spec


def _drop_drawn_only(spec: mujoco.MjSpec) -> None:
    """Delete the geoms that only are drawn (no contact type or affinity, in no explicit pair): every body's inertial
    is explicit, so the model steps the same bit for bit without them (``simulation.visual_geoms``)."""
    paired = {pair.geomname1 for pair in spec.pairs} | {pair.geomname2 for pair in spec.pairs}
    for g in list(spec.geoms):
        if g.contype == 0 and g.conaffinity == 0 and g.name not in paired:
            spec.delete(g)


def colliding_sleeve_teeth(params: Params) -> int:
    """How many sleeve teeth collide: ``simulation.colliding_sleeve_teeth`` rounded up to a divisor of the tooth
    count (evenly spaced, each carrying N/n of the ring's contact, :func:`_share_springs`); 0 or ≥ the tooth count:
    all. Any count gives the same summed force because every joint slides along or turns about the common axis:
    only the axial force and the torque about the axis do work, and they add alike over identical teeth (symmetry
    is not needed; ``tests/test_collision_subset.py``)."""
    n, want = params.teeth.tooth_count, params.simulation.colliding_sleeve_teeth
    if want == 0 or want >= n:
        return n
    return next(k for k in range(want, n + 1) if n % k == 0)


def _collide_subset(params: Params, sleeve_teeth: list[mujoco.MjsGeom]) -> list[mujoco.MjsGeom]:
    """Only every (N/n)-th sleeve tooth collides (:func:`colliding_sleeve_teeth`), the others are drawn only;
    returns the colliding ones (only they get flank pairs)."""
    n_all, n = params.teeth.tooth_count, colliding_sleeve_teeth(params)
    step = n_all // n
    for k, g in enumerate(sleeve_teeth):
        if k % step:
            g.contype, g.conaffinity = 0, 0
    return sleeve_teeth[::step]


def _share_springs(spec: mujoco.MjSpec, params: Params, ring_pieces: list[mujoco.MjsGeom]) -> None:
    """With n of the N sleeve teeth colliding, every tooth contact N/n times stiffer and more damped.

    Every tooth contact is an independent spring-damper (penalty limit) and all tooth pairs of a ring touch alike
    (the teeth are identical and evenly spaced), so scaling each contact's stiffness, damping and friction damping
    (the direct solref is linear in both) by N/n keeps the ring's summed force, torque and friction as with all N.
    """
    share = params.teeth.tooth_count / colliding_sleeve_teeth(params)
    if share == 1:
        return
    for pair in spec.pairs:
        pair.solref = [share * v for v in pair.solref]
        pair.solreffriction = [share * v for v in pair.solreffriction]
    for g in ring_pieces:
        g.solref = [share * v for v in g.solref]


def _joint_inertias(model: mujoco.MjModel) -> dict[str, float]:
    """Diagonal of the joint-space inertia at qpos0, by joint name [kg·m² or kg]."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    return {j: float(full[model.joint(j).dofadr[0], model.joint(j).dofadr[0]]) for j in JOINTS}


def _engaged_inertia_kg_m2(inertia: dict[str, float], params: Params, ring: int) -> float:
    """Ring ``ring`` with the rotor and the other ring through the gear meshes (θ_gr,k = θ_m/i_k), at the ring."""
    dl = params.driveline
    ratio = {1: dl.gear1_ratio, 2: dl.gear2_ratio}
    other = 3 - ring
    return (inertia[f"ring{ring}"] + inertia["drive_motor"] * ratio[ring] ** 2
            + inertia[f"ring{other}"] * (ratio[ring] / ratio[other]) ** 2)


def flank_effective_mass_kg(model: mujoco.MjModel, params: Params, ring: int) -> float:
    r"""Circumferential effective mass of ring ``ring``'s engaged flanks at the mean tooth radius [kg].

    From the model's joint-space inertia: the output shaft with the sleeve on one side, the ring's side of the
    gear meshes on the other, in series, :math:`m = J_a J_b / ((J_a + J_b) r^2)`. The vehicle sits behind the
    half-shaft, a spring ~1e5 times softer than the flanks, so it does not take part in the flank mode.
    """
    inertia = _joint_inertias(model)
    j_a, j_b = inertia["output_shaft"], _engaged_inertia_kg_m2(inertia, params, ring)
    r = tooth_contact.mean_tooth_radius_m(params.teeth)
    return j_a * j_b / ((j_a + j_b) * r**2)


def shuffle_inertia_kg_m2(model: mujoco.MjModel, params: Params, ring: int = 1) -> float:
    """Reduced inertia of the half-shaft mode engaged in ``ring``: the vehicle against the output shaft, sleeve and
    the ring's side of the gear meshes [kg·m²]; its natural frequency is √(k_hs/J) [rad/s]."""
    inertia = _joint_inertias(model)
    j_a = inertia["output_shaft"] + _engaged_inertia_kg_m2(inertia, params, ring)
    j_v = inertia["vehicle"]
    return j_a * j_v / (j_a + j_v)


def _set_tooth_springs(spec: mujoco.MjSpec, params: Params, sleeve_teeth: list[mujoco.MjsGeom],
                       roofs: dict[int, list[mujoco.MjsGeom]], flanks: dict[int, list[mujoco.MjsGeom]]) -> None:
    """Give every tooth piece the solref of its physical spring (tooth_contact) and the half-shaft its damping.

    Both need compiled quantities (body_invweight0, the joint-space inertia), hence a first compile.
    """
    ct, dl = params.contact, params.driveline
    model = spec.compile()
    inv_weight = {k: float(model.body_invweight0[model.body("sleeve").id, 0]
                           + model.body_invweight0[model.body(f"ring{k}").id, 0]) for k in (1, 2)}
    axial = tooth_contact.axial_spring(params)
    for k in (1, 2):
        flank = tooth_contact.flank_spring(params, flank_effective_mass_kg(model, params, k))
        for g in roofs[k]:
            g.solref = axial.solref(ct.impedance, inv_weight[k])
        solref = flank.solref(ct.impedance, inv_weight[k])
        friction = tooth_contact.flank_solreffriction(params, inv_weight[k])
        for g in flanks[k]:
            g.solref = solref
        for s_geom in sleeve_teeth:
            for f_geom in flanks[k]:
                spec.add_pair(geomname1=s_geom.name, geomname2=f_geom.name, condim=3,
                              friction=[ct.friction_coefficient, ct.friction_coefficient, 0.0, 0.0, 0.0],
                              solref=solref, solimp=tooth_contact.solimp(ct.impedance), solreffriction=friction,
                              margin=ct.margin_m)
    for g in sleeve_teeth:  # never used (the ring pieces have priority); set so the XML is self-consistent
        g.solref = axial.solref(ct.impedance, inv_weight[2])
    damping = 2.0 * dl.half_shaft_damping_ratio * math.sqrt(
        dl.half_shaft_stiffness_n_m_per_rad * shuffle_inertia_kg_m2(model, params))
    spec.tendon("half_shaft").damping = [damping, 0.0, 0.0]


def compile_model(params: Params | None = None) -> mujoco.MjModel:
    """Compile :func:`build_spec`."""
    return build_spec(params).compile()


def write_assets(out_dir: str | Path, params: Params | None = None) -> Path:
    """Write the MJCF (``nsamt.xml``) and its tooth meshes into ``out_dir``; return the XML path."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    spec = build_spec(params)
    spec.compile()
    xml = spec.to_xml()
    for name, data in mesh_assets(params or Params()).items():
        (out / name).write_bytes(data)
    path = out / MODEL_XML
    path.write_text(xml)
    return path


@dataclass(frozen=True)
class Index:
    """Addresses into a compiled model's qpos, qvel, ctrl, act and sensordata, by name."""

    qpos: dict[str, int]
    qvel: dict[str, int]
    ctrl: dict[str, int]
    act: dict[str, int]
    sensor: dict[str, slice]

    @classmethod
    def of(cls, model: mujoco.MjModel) -> Index:
        qpos = {j: int(model.joint(j).qposadr[0]) for j in JOINTS}
        qvel = {j: int(model.joint(j).dofadr[0]) for j in JOINTS}
        ctrl = {a: model.actuator(a).id for a in ACTUATORS}
        act = {a: int(model.actuator_actadr[model.actuator(a).id]) for a in ACTUATORS
               if model.actuator_actadr[model.actuator(a).id] >= 0}
        sensor = {}
        for i in range(model.nsensor):
            adr, dim = int(model.sensor_adr[i]), int(model.sensor_dim[i])
            sensor[model.sensor(i).name] = slice(adr, adr + dim)
        return cls(qpos, qvel, ctrl, act, sensor)


def half_shaft_twist_rad(model: mujoco.MjModel, params: Params, drive_torque_n_m: np.ndarray,
                         engaged_ring: np.ndarray) -> np.ndarray:
    r"""Twist θ_out − θ_vehicle of the half-shaft accelerating the vehicle steadily, (nsim,) [rad].

    ``engaged_ring`` (nsim,) is 1, 2 or 0 (neutral). Engaged: rigid-body acceleration
    :math:`α = (T_m i_k − T_{load})/(J_a + J_v)` and half-shaft torque :math:`J_v α + T_{load}` with the default road
    load, so a state started with it does not excite the shuffle mode. Neutral: untwisted (the half-shaft then
    carries only J_a/(J_a + J_v) of the road load, 0.2 % of it).
    """
    dl = params.driveline
    inertia = _joint_inertias(model)
    ratio = np.select([engaged_ring == 1, engaged_ring == 2], [dl.gear1_ratio, dl.gear2_ratio], 0.0)
    j_gear = np.select([engaged_ring == 1, engaged_ring == 2],
                       [_engaged_inertia_kg_m2(inertia, params, 1), _engaged_inertia_kg_m2(inertia, params, 2)], 0.0)
    j_a, j_v = inertia["output_shaft"] + j_gear, inertia["vehicle"]
    alpha = (drive_torque_n_m * ratio - dl.road_load_n_m) / (j_a + j_v)
    return np.where(engaged_ring == 0, 0.0, (j_v * alpha + dl.road_load_n_m) / dl.half_shaft_stiffness_n_m_per_rad)
