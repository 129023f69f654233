"""Rerun recording of one simulation: the 3D gearbox, contact forces and the control signals at every physics step.

One code path, two feeds:

- :class:`RerunObserver` is a :class:`~nsamt_mj.sim.Observer` that buffers the raw per-step records of one
  simulation of a batch (chosen by index) and sends them every ``flush_every_ticks`` control ticks and at
  :meth:`RerunObserver.close`;
- :func:`log_trace` sends a finished :class:`~nsamt_mj.sim.Trace` (e.g. the worst simulation of a study, re-run
  with a :class:`~nsamt_mj.sim.TraceRecorder` after the fact).

Both turn the records into columns with :func:`nsamt_mj.sim.trace_columns` (nothing is computed twice) and send
them with ``send_columns`` in blocks of thousands of physics steps: ``rr.log`` per step costs ~1 ms/step, 17 times
the physics (DESIGN.md §4). Static data (tooth meshes, shafts, view coordinates, series names, a units note) is
logged once with ``static=True``; the default blueprint goes with the sink (:func:`start_recording`).

Entity tree (SI units: metres, newtons, newton-metres, seconds, volts, amperes; shaft axis = world z):

- ``world``: ``ViewCoordinates.RIGHT_HAND_Z_UP``;
- ``world/{body}`` for ``output_shaft, sleeve, ring1, ring2, drive_motor, shift_shaft``: the body's world pose per
  step (``Transform3D`` from the joint positions by MuJoCo's kinematics, :func:`body_poses`: a rotation, and a
  translation for the bodies off the origin, the sleeve, drive motor and shift shaft);
  ``world/{body}/teeth`` the body's tooth meshes exactly as MuJoCo collides them, ``world/{body}/visual/{k}`` its
  visual geoms (static);
- ``world/contacts/ring{k}``: the found contact slots of ring k on the sleeve per step, ``Points3D`` at the contact
  points and ``Arrows3D`` of the force on the sleeve scaled by ``arrow_scale_m_per_n``;
- ``plots/actuator/*``, ``plots/sync/*``, ``plots/contact/*``: the time series (:data:`SERIES`);
- ``log/phase``: a ``TextLog`` entry whenever the shift phase (signal ``phase``) changes;
- ``notes/units``: a markdown note with the units and conventions.

Timelines: ``sim_time`` (duration, the simulation time after the step [s]) and ``step`` (sequence, the physics step,
starting at 1).
"""

from __future__ import annotations

import argparse
import enum
import sys
import threading
import uuid
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import quote

import mujoco
import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import TickRecord
from nsamt_mj.model import JOINTS
from nsamt_mj.sim import ClosedLoop, Trace, TraceRecorder, trace_columns

BODIES = JOINTS
"""Bodies whose pose is logged per step; each carries the joint of the same name."""

ARROW_SCALE_M_PER_N = 4.0e-5
"""Default arrow length per newton of contact force [m/N]: 500 N is drawn 2 cm long (teeth are 4 mm wide)."""

RERUN_MODES = ("save", "spawn", "serve", "connect", "off")

_RINGS = (1, 2)
_CONTACT_POINT_RADIUS_M = 4.0e-4
_ARROW_RADIUS_M = 2.0e-4
_DEFAULT_RGBA = (0.5, 0.5, 0.5, 1.0)  # MuJoCo's default geom rgba: the material's colour applies instead
# RGB colours: the rings' as in the model's materials, so plots and 3D view match.
_RING_COLORS = {1: (64, 115, 217), 2: (51, 179, 89)}
_ARROW_COLOR = (230, 60, 40)
_REFERENCE_COLOR = (150, 150, 150)
_ACTUAL_COLOR = (230, 120, 30)
_PLAYBACK_SPEED = 0.05


@dataclass(frozen=True)
class Series:
    """One time-series entity ``plots/{path}``: per series (trace column or derived name, legend, RGB colour)."""

    path: str
    members: tuple[tuple[str, str, tuple[int, int, int]], ...]
    unit: str


SERIES: tuple[Series, ...] = (
    Series("actuator/sleeve_position_m", (("sleeve_position_m", "x_slv", _ACTUAL_COLOR),
                                          ("signal/sleeve_reference_m", "x_ref", _REFERENCE_COLOR)), "m"),
    Series("actuator/tracking_error_m", (("tracking_error_m", "L·θ_s − x_ref", _ACTUAL_COLOR),
                                         ("tracking_error_true_m", "x_slv − x_ref", _REFERENCE_COLOR)), "m"),
    Series("actuator/shift_voltage_v", (("shift_voltage_v", "u", _ACTUAL_COLOR),), "V"),
    Series("actuator/shift_current_a", (("shift_current_a", "i", _ACTUAL_COLOR),), "A"),
    Series("sync/delta_omega_rad_per_s", (("signal/delta_omega_rad_per_s", "Δω", _ACTUAL_COLOR),), "rad/s"),
    Series("sync/delta_theta_rad", (("signal/delta_theta_rad", "Δθ wrapped", _ACTUAL_COLOR),), "rad"),
    Series("sync/drive_torque_n_m", (("drive_torque_demand_n_m", "demand", _REFERENCE_COLOR),
                                     ("drive_torque_n_m", "actual", _ACTUAL_COLOR)), "N·m"),
    Series("contact/axial_force_n", (("axial_force_ring1_n", "ring 1", _RING_COLORS[1]),
                                     ("axial_force_ring2_n", "ring 2", _RING_COLORS[2])), "N"),
    Series("contact/circumferential_torque_n_m", (("circumferential_torque_ring1_n_m", "ring 1", _RING_COLORS[1]),
                                                  ("circumferential_torque_ring2_n_m", "ring 2", _RING_COLORS[2])),
           "N·m"),
)
"""The time series: entity ``plots/{path}`` holds one scalar per present member per step. A member whose column is
absent (a controller without that signal) is left out; an entity with no member present is not logged."""

PHASE_ENTITY = "log/phase"
NOTES_ENTITY = "notes/units"


def body_entity(body: str) -> str:
    """Entity path of a body's pose."""
    return f"world/{body}"


def contact_entity(ring: int) -> str:
    """Entity path of ring ``ring``'s contact points and force arrows on the sleeve."""
    return f"world/contacts/ring{ring}"


def series_entity(series: Series) -> str:
    """Entity path of a time series."""
    return f"plots/{series.path}"


PER_STEP_ENTITIES: tuple[str, ...] = (*(body_entity(b) for b in BODIES), *(contact_entity(k) for k in _RINGS),
                                      *(series_entity(s) for s in SERIES))
"""Entities with one row per recorded physics step (a series only where one of its columns is present)."""


# --------------------------------------------------------------------------------------------------- kinematics


def _quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Hamilton product of wxyz quaternions, (4,) or (n, 4) each; component-wise (np.cross and moveaxis cost
    more than the arithmetic at these sizes)."""
    aw, ax, ay, az = a[..., 0], a[..., 1], a[..., 2], a[..., 3]
    bw, bx, by, bz = b[..., 0], b[..., 1], b[..., 2], b[..., 3]
    return np.stack([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw], axis=-1)


def _quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """v rotated by the unit wxyz quaternions q: v (3,) or (n, 3), q (4,) or (n, 4)."""
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    vx, vy, vz = v[..., 0], v[..., 1], v[..., 2]
    # t = 2 u × v, v' = v + w t + u × t (u the vector part)
    tx, ty, tz = 2.0 * (y * vz - z * vy), 2.0 * (z * vx - x * vz), 2.0 * (x * vy - y * vx)
    return np.stack([vx + w * tx + y * tz - z * ty, vy + w * ty + z * tx - x * tz,
                     vz + w * tz + x * ty - y * tx], axis=-1)


_IDENTITY = np.array([1.0, 0.0, 0.0, 0.0])


def body_poses(model: mujoco.MjModel, joint_positions: Mapping[str, np.ndarray],
               bodies: tuple[str, ...] = BODIES) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """World poses of ``bodies`` from their joints' positions, vectorised over steps: MuJoCo's forward kinematics.

    Args:
      model: the compiled model (body and joint offsets, axes).
      joint_positions: position of every hinge [rad] and slide [m] joint on the bodies' chains, by joint name,
        each (n,).
      bodies: body names.

    Returns:
      ``{body: (translation (n, 3) [m], quaternion (n, 4) wxyz)}``, equal to ``MjData.xpos``/``xquat``.

    Raises:
      ParameterError: a body does not exist, has a joint other than a hinge or slide, or a joint position is
        missing.
    """
    n = len(next(iter(joint_positions.values())))
    # Poses stay (3,)/(4,) while they are constant and broadcast once a joint makes them per-step: most bodies hang
    # off the world with an identity frame, and skipping their constant products halves the cost.
    cache: dict[int, tuple[np.ndarray, np.ndarray]] = {0: (np.zeros(3), _IDENTITY)}

    def pose(b: int) -> tuple[np.ndarray, np.ndarray]:
        if b in cache:
            return cache[b]
        pos, quat = pose(int(model.body_parentid[b]))
        if np.any(model.body_pos[b]):
            pos = pos + _quat_rotate(quat, model.body_pos[b])
        if not np.array_equal(model.body_quat[b], _IDENTITY):
            quat = _quat_mul(quat, model.body_quat[b])
        for j in range(model.body_jntadr[b], model.body_jntadr[b] + model.body_jntnum[b]):
            name = model.joint(j).name
            if name not in joint_positions:
                raise ParameterError(f"joint position of {name!r} missing; given: {', '.join(joint_positions)}")
            q = np.asarray(joint_positions[name], float)
            axis, anchor = model.jnt_axis[j], model.jnt_pos[j]
            if model.jnt_type[j] == mujoco.mjtJoint.mjJNT_HINGE:
                # Rotation about the anchor (jnt_pos, body frame), as mj_kinematics: the anchor stays in place.
                xanchor = pos + _quat_rotate(quat, anchor)
                turn = np.empty((n, 4))
                turn[:, 0] = np.cos(0.5 * q)
                turn[:, 1:] = np.sin(0.5 * q)[:, None] * axis
                quat = turn if np.array_equal(quat, _IDENTITY) else _quat_mul(quat, turn)
                pos = xanchor - _quat_rotate(quat, anchor) if np.any(anchor) else xanchor
            elif model.jnt_type[j] == mujoco.mjtJoint.mjJNT_SLIDE:
                pos = pos + _quat_rotate(quat, axis) * q[:, None]
            else:
                raise ParameterError(f"joint {name!r} is a {mujoco.mjtJoint(model.jnt_type[j]).name}; "
                                     "valid: hinge or slide joints")
        cache[b] = (pos, quat)
        return cache[b]

    out = {}
    for name in bodies:
        bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, name)
        if bid < 0:
            names = [model.body(i).name for i in range(1, model.nbody)]
            raise ParameterError(f"no body {name!r}; bodies are: {', '.join(names)}")
        pos, quat = pose(bid)
        out[name] = (np.broadcast_to(pos, (n, 3)), np.broadcast_to(quat, (n, 4)))
    return out


def _joint_column(model: mujoco.MjModel, joint: str) -> str:
    unit = "m" if model.jnt_type[model.joint(joint).id] == mujoco.mjtJoint.mjJNT_SLIDE else "rad"
    return f"{joint}_position_{unit}"


# --------------------------------------------------------------------------------------------------- static data


def _rgba(model: mujoco.MjModel, geom: int) -> np.ndarray:
    """Display colour of a geom as MuJoCo picks it, (4,) uint8."""
    rgba = model.geom_rgba[geom]
    mat = model.geom_matid[geom]
    if mat >= 0 and np.array_equal(rgba, _DEFAULT_RGBA):
        rgba = model.mat_rgba[mat]
    return np.round(np.clip(rgba, 0.0, 1.0) * 255).astype(np.uint8)


def _xyzw(quat_wxyz: np.ndarray) -> np.ndarray:
    return quat_wxyz[..., [1, 2, 3, 0]]


def _teeth_mesh(model: mujoco.MjModel, geoms: list[int]) -> rr.Mesh3D:
    """All mesh geoms of one body as one flat-shaded mesh in the body frame: the collision vertices and faces
    (mesh_vert/mesh_face) placed by geom_pos/geom_quat, triangles unshared so each face gets its own normal."""
    tris, colors = [], []
    for mesh in dict.fromkeys(int(model.geom_dataid[g]) for g in geoms):  # the teeth of a body share one mesh
        same = [g for g in geoms if model.geom_dataid[g] == mesh]
        v0, nv = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        f0, nf = model.mesh_faceadr[mesh], model.mesh_facenum[mesh]
        verts = model.mesh_vert[v0:v0 + nv].astype(float)
        placed = model.geom_pos[same][:, None] + _quat_rotate(model.geom_quat[same][:, None], verts)  # (G, nv, 3)
        tris.append(placed[:, model.mesh_face[f0:f0 + nf]].reshape(-1, 3, 3))  # (G·nf, 3 corners, 3)
        colors.append(np.repeat(np.stack([_rgba(model, g) for g in same]), 3 * nf, axis=0))
    tri = np.concatenate(tris)
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    return rr.Mesh3D(vertex_positions=tri.reshape(-1, 3), vertex_normals=np.repeat(normal, 3, axis=0),
                     vertex_colors=np.concatenate(colors),
                     triangle_indices=np.arange(3 * len(tri), dtype=np.uint32).reshape(-1, 3))


def _primitive(model: mujoco.MjModel, g: int) -> rr.Cylinders3D | rr.Boxes3D | rr.Capsules3D | None:
    """A visual geom in its body frame (cylinders, boxes and capsules, the kinds the model uses; None for others);
    translucent MuJoCo geoms (alpha < 1) are drawn as wireframes."""
    kind, size = model.geom_type[g], model.geom_size[g]
    pos, quat = model.geom_pos[g], model.geom_quat[g]
    rgba = _rgba(model, g)
    fill = rr.components.FillMode.Solid if rgba[3] == 255 else rr.components.FillMode.MajorWireframe
    rgba[3] = 255
    if kind == mujoco.mjtGeom.mjGEOM_CYLINDER:  # MuJoCo: size = (radius, half length), centred, along local z
        return rr.Cylinders3D(lengths=[2 * size[1]], radii=[size[0]], centers=[pos], quaternions=[_xyzw(quat)],
                              colors=[rgba], fill_mode=fill)
    if kind == mujoco.mjtGeom.mjGEOM_BOX:
        return rr.Boxes3D(half_sizes=[size], centers=[pos], quaternions=[_xyzw(quat)], colors=[rgba], fill_mode=fill)
    if kind == mujoco.mjtGeom.mjGEOM_CAPSULE:  # Rerun's capsule starts at its translation and runs along +z
        start = pos + _quat_rotate(quat, np.array([0.0, 0.0, -size[1]]))
        return rr.Capsules3D(lengths=[2 * size[1]], radii=[size[0]], translations=[start],
                             quaternions=[_xyzw(quat)], colors=[rgba])
    return None


def _units_note(arrow_scale_m_per_n: float) -> str:
    return (
        "# NSAMT shift simulation\n\n"
        "Units: SI throughout — metres, newtons, newton-metres, seconds, volts, amperes, radians; "
        "each plot's entity name ends in its unit.\n\n"
        "- World z is the shaft axis; the sleeve moves towards +z to engage gear ring 2, −z for ring 1.\n"
        "- Poses are logged every physics step (timelines `sim_time` [s] and `step`).\n"
        f"- Contact arrows: force of the ring on the sleeve at each contact point, {arrow_scale_m_per_n * 1e3:g} mm "
        f"per newton ({500 * arrow_scale_m_per_n * 100:g} cm for 500 N).\n"
        "- Axial contact force: positive pushes the sleeve away from the ring; circumferential torque: about +z, "
        "on the sleeve.\n"
        "- Tracking error: true sleeve position − reference.\n"
    )


def log_static(recording: rr.RecordingStream, model: mujoco.MjModel, *,
               arrow_scale_m_per_n: float = ARROW_SCALE_M_PER_N) -> None:
    """Log the time-invariant scene once (``static=True``): view coordinates, every body's tooth meshes and visual
    geoms in its body frame, contact styles and the units note."""
    rec = recording
    rec.log("world", rr.ViewCoordinates.RIGHT_HAND_Z_UP, static=True, strict=True)
    for body in BODIES:
        b = model.body(body).id
        geoms = [g for g in range(model.ngeom) if model.geom_bodyid[g] == b]
        meshes = [g for g in geoms if model.geom_type[g] == mujoco.mjtGeom.mjGEOM_MESH]
        if meshes:
            rec.log(f"{body_entity(body)}/teeth", _teeth_mesh(model, meshes), static=True, strict=True)
        for k, g in enumerate(g for g in geoms if g not in meshes):
            prim = _primitive(model, g)
            if prim is not None:
                rec.log(f"{body_entity(body)}/visual/{k}", prim, static=True, strict=True)
    for ring in _RINGS:
        color = _RING_COLORS[ring]
        rec.log(contact_entity(ring), rr.Points3D.from_fields(colors=[color], radii=[_CONTACT_POINT_RADIUS_M]),
                rr.Arrows3D.from_fields(colors=[_ARROW_COLOR], radii=[_ARROW_RADIUS_M]), static=True, strict=True)
    rec.log(NOTES_ENTITY, rr.TextDocument(_units_note(arrow_scale_m_per_n), media_type=rr.MediaType.MARKDOWN),
            static=True, strict=True)


def default_blueprint() -> rrb.Blueprint:
    """The 3D view with the phase log beside the actuator, synchronisation and contact plots."""

    def plots(group: str) -> list[rrb.TimeSeriesView]:
        return [rrb.TimeSeriesView(origin=series_entity(s), name=f"{s.path.split('/', 1)[1]} [{s.unit}]")
                for s in SERIES if s.path.startswith(group + "/")]

    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial3DView(origin="world", name="gearbox (contact arrows: force on the sleeve)"),
                rrb.Tabs(rrb.TextLogView(origin=PHASE_ENTITY, name="shift phase"),
                         rrb.TextDocumentView(origin=NOTES_ENTITY, name="units")),
                row_shares=[3, 1]),
            rrb.Vertical(*plots("actuator"), name="actuator"),
            rrb.Vertical(*plots("sync"), name="synchronisation"),
            rrb.Vertical(*plots("contact"), name="contact"),
            column_shares=[2, 1, 1, 1]),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        # A shift lasts a few hundred milliseconds: play it back 20 times slower than real time.
        rrb.TimePanel(state="expanded", timeline="sim_time", playback_speed=_PLAYBACK_SPEED),
    )


# --------------------------------------------------------------------------------------------------- per-step data


def _phase_names(phase_names: Mapping[int, str] | type[enum.IntEnum] | None) -> dict[int, str]:
    if phase_names is None:
        return {}
    if isinstance(phase_names, type) and issubclass(phase_names, enum.IntEnum):
        return {int(p): p.name for p in phase_names}
    return {int(k): str(v) for k, v in phase_names.items()}


class ColumnLogger:
    """Sends blocks of trace columns of one simulation to a recording; remembers what spans blocks (the last
    phase, which series names were logged).

    Args:
      recording: the stream to send to.
      model: the compiled model the columns come from (kinematics).
      phase_names: names of the ``phase`` signal's values (an ``IntEnum`` class or a mapping); unknown values are
        shown as numbers.
      arrow_scale_m_per_n: drawn arrow length per newton of contact force [m/N].
    """

    def __init__(self, recording: rr.RecordingStream, model: mujoco.MjModel, *,
                 phase_names: Mapping[int, str] | type[enum.IntEnum] | None = None,
                 arrow_scale_m_per_n: float = ARROW_SCALE_M_PER_N) -> None:
        if not (np.isfinite(arrow_scale_m_per_n) and arrow_scale_m_per_n > 0):
            raise ParameterError(f"arrow_scale_m_per_n = {arrow_scale_m_per_n!r} is invalid; valid range (0, inf)")
        self.recording, self.model = recording, model
        self.phase_names = _phase_names(phase_names)
        self.arrow_scale_m_per_n = float(arrow_scale_m_per_n)
        self._joint_columns = {j: _joint_column(model, j) for j in JOINTS}
        # Bodies that stay at the origin (the shafts and rings) get rotation-only transforms: every byte per step
        # counts (DESIGN.md §4). Probed at two joint configurations, so a body moved by any joint keeps it.
        probe = body_poses(model, {j: np.array([0.7, -1.3]) for j in JOINTS})
        self._translated = {b: bool(np.any(pos)) for b, (pos, _) in probe.items()}
        self._last_phase: int | None = None
        self._named: set[str] = set()

    def send(self, columns: Mapping[str, np.ndarray]) -> int:
        """Send one block of per-step columns (as :func:`~nsamt_mj.sim.trace_columns` makes them, each (n, ...)).

        Returns the number of steps sent.
        """
        n = len(columns["time_s"])
        if n == 0:
            return 0
        rec = self.recording
        nanos = np.rint(np.asarray(columns["time_s"]) * 1e9).astype(np.int64)
        times = [rr.TimeColumn("sim_time", duration=nanos.astype("timedelta64[ns]")),
                 rr.TimeColumn("step", sequence=np.asarray(columns["step"], np.int64))]

        poses = body_poses(self.model, {j: columns[c] for j, c in self._joint_columns.items()})
        for body, (pos, quat) in poses.items():
            tf = rr.Transform3D.columns(translation=pos if self._translated[body] else None, quaternion=_xyzw(quat))
            rec.send_columns(body_entity(body), times, tf, strict=True)

        for ring in _RINGS:
            found = np.asarray(columns[f"contact_found_ring{ring}"], bool)
            counts = found.sum(axis=1)
            pos = columns[f"contact_pos_ring{ring}_m"][found]
            vec = columns[f"contact_force_ring{ring}_n"][found] * self.arrow_scale_m_per_n
            # Points and arrows in one chunk: every row carries its row id, so one entity costs half of two.
            rec.send_columns(contact_entity(ring), times,
                             [*rr.Points3D.columns(positions=pos).partition(counts),
                              *rr.Arrows3D.columns(origins=pos, vectors=vec).partition(counts)], strict=True)

        derived = dict(columns)
        if "signal/sleeve_reference_m" in columns:
            # As the paper measures it, on the controlled output (the shift-shaft sensor), and the true one beside
            # it, which includes the fork's deflection.
            ref = columns["signal/sleeve_reference_m"]
            if "sleeve_travel_sensor_m" in columns:
                derived["tracking_error_m"] = columns["sleeve_travel_sensor_m"] - ref
            derived["tracking_error_true_m"] = columns["sleeve_position_m"] - ref
        for s in SERIES:
            present = [m for m in s.members if m[0] in derived]
            if not present:
                continue
            path = series_entity(s)
            if path not in self._named:  # the legend depends on which signals the controller provides
                rec.log(path, rr.SeriesLines(names=[m[1] for m in present], colors=[m[2] for m in present]),
                        static=True, strict=True)
                self._named.add(path)
            # (n, k): Scalars.columns partitions by the second dimension, k scalars (series) per step.
            values = np.stack([derived[m[0]] for m in present], axis=1).astype(float, copy=False)
            rec.send_columns(path, times, rr.Scalars.columns(scalars=values), strict=True)

        if "signal/phase" in columns:
            self._send_phases(np.asarray(columns["signal/phase"]).astype(np.int64), nanos, columns["step"])
        return n

    def _send_phases(self, phase: np.ndarray, nanos: np.ndarray, step: np.ndarray) -> None:
        """One TextLog row at each step whose phase differs from the step before (the first step of a recording
        always gets one)."""
        changed = np.empty(len(phase), bool)
        changed[0] = self._last_phase is None or phase[0] != self._last_phase
        changed[1:] = phase[1:] != phase[:-1]
        at = np.flatnonzero(changed)
        self._last_phase = int(phase[-1])
        if len(at) == 0:
            return
        text = [f"{self.phase_names.get(int(v), 'phase')} ({int(v)})" for v in phase[at]]
        self.recording.send_columns(
            PHASE_ENTITY, [rr.TimeColumn("sim_time", duration=nanos[at].astype("timedelta64[ns]")),
                           rr.TimeColumn("step", sequence=np.asarray(step, np.int64)[at])],
            rr.TextLog.columns(text=text, level=["INFO"] * len(at)), strict=True)


# --------------------------------------------------------------------------------------------------- the two feeds


class RerunObserver:
    """Observer sending every physics step of simulation ``sim`` of a :class:`~nsamt_mj.sim.ClosedLoop` to Rerun.

    The static scene is logged on construction; per-step records are buffered and sent every
    ``flush_every_ticks`` ticks (``flush_every_ticks · substeps`` steps per block) and by :meth:`close`, which must
    be called after the run. Steps in which the simulation is not active (done or failed) are not recorded, as in
    :class:`~nsamt_mj.sim.TraceRecorder`.

    Cost, measured on the 2-core development machine saving to a file: ≈5 µs per physics step, about half of it
    :func:`~nsamt_mj.sim.trace_columns` (the contact slots); per-block overhead ≈2 ms, hence blocks of thousands
    of steps.

    Args:
      loop: the closed loop whose ``run`` this observes.
      sim: index of the simulation to record, in ``[0, loop.nsim − 1]``.
      recording: the stream (see :func:`start_recording`).
      flush_every_ticks: control ticks per block sent (≥ 1).
      phase_names, arrow_scale_m_per_n: as :class:`ColumnLogger`.
    """

    def __init__(self, loop: ClosedLoop, sim: int = 0, *, recording: rr.RecordingStream,
                 flush_every_ticks: int = 100, phase_names: Mapping[int, str] | type[enum.IntEnum] | None = None,
                 arrow_scale_m_per_n: float = ARROW_SCALE_M_PER_N) -> None:
        if isinstance(sim, bool) or not isinstance(sim, int | np.integer) or not 0 <= sim < loop.nsim:
            raise ParameterError(f"RerunObserver sim = {sim!r} is not a simulation of this batch; valid range "
                                 f"[0, {loop.nsim - 1}]")
        if isinstance(flush_every_ticks, bool) or not isinstance(flush_every_ticks, int) or flush_every_ticks < 1:
            raise ParameterError(f"flush_every_ticks = {flush_every_ticks!r} is invalid; valid range [1, inf)")
        self.loop, self.sim = loop, int(sim)
        self.flush_every_ticks = flush_every_ticks
        self.logger = ColumnLogger(recording, loop.model, phase_names=phase_names,
                                   arrow_scale_m_per_n=arrow_scale_m_per_n)
        log_static(recording, loop.model, arrow_scale_m_per_n=arrow_scale_m_per_n)
        # A fresh TraceRecorder per block keeps the raw record format in one place (sim.py) and frees sent steps.
        self._buffer = TraceRecorder(loop, self.sim)
        self._ticks = 0
        self.steps_sent = 0

    def on_tick(self, record: TickRecord) -> None:
        self._buffer.on_tick(record)
        self._ticks += 1
        if self._ticks >= self.flush_every_ticks:
            self.flush()

    def flush(self) -> None:
        """Send the buffered steps now."""
        chunks = self._buffer.raw_chunks()
        self._buffer = TraceRecorder(self.loop, self.sim)
        self._ticks = 0
        if chunks:
            cols = trace_columns(chunks, self.loop.index, step0=self.steps_sent,
                                 finger_length_m=self.loop.params.shift_actuator.finger_length_m)
            self.steps_sent += self.logger.send(cols)

    def close(self) -> None:
        """Send what is left; call after the run. Finishing the recording (file footer) is
        :func:`stop_recording`'s."""
        self.flush()


def log_trace(trace: Trace, *, model: mujoco.MjModel, recording: rr.RecordingStream,
              phase_names: Mapping[int, str] | type[enum.IntEnum] | None = None,
              arrow_scale_m_per_n: float = ARROW_SCALE_M_PER_N, block_steps: int = 5000,
              static: bool = True) -> int:
    """Send a finished trace: the static scene (unless ``static`` is False) and all its steps in blocks.

    Args:
      trace: per-step columns of one simulation (:meth:`~nsamt_mj.sim.TraceRecorder.trace`).
      model: the model it was simulated with.
      recording: the stream.
      block_steps: steps per ``send_columns`` block (≥ 1).

    Returns the number of steps sent.
    """
    if isinstance(block_steps, bool) or not isinstance(block_steps, int) or block_steps < 1:
        raise ParameterError(f"block_steps = {block_steps!r} is invalid; valid range [1, inf)")
    logger = ColumnLogger(recording, model, phase_names=phase_names, arrow_scale_m_per_n=arrow_scale_m_per_n)
    if static:
        log_static(recording, model, arrow_scale_m_per_n=arrow_scale_m_per_n)
    sent = 0
    for start in range(0, trace.nstep, block_steps):
        sent += logger.send({k: v[start:start + block_steps] for k, v in trace.columns.items()})
    return sent


# --------------------------------------------------------------------------------------------------- command line


def add_rerun_args(parser: argparse.ArgumentParser, default_save: Path | None) -> None:
    """Add ``--rerun {save,spawn,serve,connect,off}``, ``--rerun-file PATH`` and ``--rerun-url URL``.

    Without ``--rerun`` the recording is saved to ``--rerun-file`` or ``default_save`` (works without a display),
    or is off when neither is given.
    """
    g = parser.add_argument_group("Rerun recording")
    g.add_argument("--rerun", choices=RERUN_MODES, default=None,
                   help="save to an .rrd file (default), spawn a viewer, serve a web viewer, connect to a running "
                        "viewer, or off" + (f"; default save to {default_save}" if default_save else
                                            "; default off unless --rerun-file is given"))
    g.add_argument("--rerun-file", type=Path, default=None,
                   help=f"the .rrd file for --rerun save (default {default_save})")
    g.add_argument("--rerun-url", default=None,
                   help="viewer URL for --rerun connect (default rerun+http://127.0.0.1:9876/proxy)")
    parser.set_defaults(rerun_default_save=default_save)


def rerun_mode(args: argparse.Namespace) -> str:
    """The mode ``--rerun`` resolves to (one of :data:`RERUN_MODES`)."""
    if args.rerun is not None:
        return args.rerun
    return "save" if (args.rerun_file or getattr(args, "rerun_default_save", None)) else "off"


def start_recording(args: argparse.Namespace, application_id: str, recording_name: str, *,
                    file_suffix: str = "") -> rr.RecordingStream | None:
    """A new recording stream (its own, not the global one) with the sink ``args`` chose and the default
    blueprint, or None when off.

    ``save`` creates the file's folder and writes ``<stem><file_suffix>.rrd`` (one file per recording of a command
    that records several runs); ``serve`` hosts a gRPC server and a web viewer on it (port 9090, the address is
    printed), and further recordings of the same command join that server; ``spawn`` needs a display and the
    ``rerun`` viewer.
    """
    mode = rerun_mode(args)
    if mode == "off":
        return None
    rec = rr.RecordingStream(application_id, recording_id=uuid.uuid4())
    blueprint = default_blueprint()
    if mode == "save":
        path = args.rerun_file or getattr(args, "rerun_default_save", None)
        if path is None:
            raise ParameterError("--rerun save needs --rerun-file PATH (this command has no default file)")
        path = Path(path)
        path = path.with_name(path.stem + file_suffix + (path.suffix or ".rrd"))
        path.parent.mkdir(parents=True, exist_ok=True)
        rec.save(path, default_blueprint=blueprint)
        args.rerun_saved = [*getattr(args, "rerun_saved", []), path]
    elif mode == "spawn":
        rec.spawn(default_blueprint=blueprint)
    elif mode == "serve":
        served = getattr(args, "rerun_served_uri", None)
        if served:
            rec.connect_grpc(served, default_blueprint=blueprint)
        else:
            uri = rec.serve_grpc(default_blueprint=blueprint)
            rr.serve_web_viewer(open_browser=False, connect_to=uri)
            args.rerun_served_uri = uri
            print(f"rerun: web viewer at http://localhost:9090/?url={quote(uri, safe='')} (gRPC server {uri})",
                  file=sys.stderr)
    else:
        rec.connect_grpc(args.rerun_url, default_blueprint=blueprint)
    rec.send_recording_name(recording_name)
    return rec


def stop_recording(recording: rr.RecordingStream | None, args: argparse.Namespace, *, last: bool = True) -> None:
    """Flush and close the recording (a saved file gets its footer); with ``--rerun serve`` and ``last`` keep
    serving until Ctrl-C so the viewer can still load the data."""
    if recording is None:
        return
    try:
        recording.flush()
    except RuntimeError as exc:  # e.g. --rerun connect without a viewer: the simulation's results still stand
        print(f"rerun: recording not delivered: {exc}", file=sys.stderr)
    if rerun_mode(args) == "serve" and not last:
        return  # the server lives in the first stream; it keeps serving until the last one is stopped
    if rerun_mode(args) == "serve":
        print("rerun: serving; press Ctrl-C to stop", file=sys.stderr)
        try:
            threading.Event().wait()  # the server lives in this process: block until Ctrl-C
        except KeyboardInterrupt:
            pass
    recording.disconnect()
