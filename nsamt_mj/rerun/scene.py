"""The static scene of a recording, logged once: view coordinates, every body's tooth meshes and visual geoms as
MuJoCo collides and draws them, contact styles, a units note; and the default blueprint (the viewer's layout)."""

from __future__ import annotations

import mujoco
import numpy as np
import rerun as rr
import rerun.blueprint as rrb

from nsamt_mj.rerun.entities import (
    ARROW_SCALE_M_PER_N,
    BODIES,
    NOTES_ENTITY,
    PHASE_ENTITY,
    RING_COLORS,
    RINGS,
    SERIES,
    body_entity,
    contact_entity,
    series_entity,
)


def quat_rotate(q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """v rotated by the unit wxyz quaternions q: v (3,) or (n, 3), q (4,) or (n, 4)."""
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    vx, vy, vz = v[..., 0], v[..., 1], v[..., 2]
    # t = 2 u × v, v' = v + w t + u × t (u the vector part)
    tx, ty, tz = 2.0 * (y * vz - z * vy), 2.0 * (z * vx - x * vz), 2.0 * (x * vy - y * vx)
    return np.stack([vx + w * tx + y * tz - z * ty, vy + w * ty + z * tx - x * tz,
                     vz + w * tz + x * ty - y * tx], axis=-1)


def xyzw(quat_wxyz: np.ndarray) -> np.ndarray:
    """Rerun's quaternion order (x, y, z, w) of MuJoCo's (w, x, y, z), (..., 4)."""
    return quat_wxyz[..., [1, 2, 3, 0]]


_CONTACT_POINT_RADIUS_M = 4.0e-4
_ARROW_RADIUS_M = 2.0e-4
_DEFAULT_RGBA = (0.5, 0.5, 0.5, 1.0)  # MuJoCo's default geom rgba: the material's colour applies instead
_ARROW_COLOR = (230, 60, 40)
_PLAYBACK_SPEED = 0.05


def _rgba(model: mujoco.MjModel, geom: int) -> np.ndarray:
    """Display colour of a geom as MuJoCo picks it, (4,) uint8."""
    rgba = model.geom_rgba[geom]
    mat = model.geom_matid[geom]
    if mat >= 0 and np.array_equal(rgba, _DEFAULT_RGBA):
        rgba = model.mat_rgba[mat]
    return np.round(np.clip(rgba, 0.0, 1.0) * 255).astype(np.uint8)


def _teeth_mesh(model: mujoco.MjModel, geoms: list[int]) -> rr.Mesh3D:
    """All mesh geoms of one body as one flat-shaded mesh in the body frame, in geom order: the collision vertices
    and faces (mesh_vert/mesh_face) placed by geom_pos/geom_quat, triangles unshared so each face gets its own
    normal."""
    tris, colors, order = [], [], []
    for mesh in dict.fromkeys(int(model.geom_dataid[g]) for g in geoms):  # many teeth share one mesh: vectorise
        same = [g for g in geoms if model.geom_dataid[g] == mesh]
        v0, nv = model.mesh_vertadr[mesh], model.mesh_vertnum[mesh]
        f0, nf = model.mesh_faceadr[mesh], model.mesh_facenum[mesh]
        verts = model.mesh_vert[v0:v0 + nv].astype(float)
        placed = model.geom_pos[same][:, None] + quat_rotate(model.geom_quat[same][:, None], verts)  # (G, nv, 3)
        tris.append(placed[:, model.mesh_face[f0:f0 + nf]].reshape(-1, 3, 3))  # (G·nf, 3 corners, 3)
        colors.append(np.repeat(np.stack([_rgba(model, g) for g in same]), nf, axis=0))  # per triangle
        order.append(np.repeat(same, nf))
    sort = np.argsort(np.concatenate(order), kind="stable")
    tri = np.concatenate(tris)[sort]
    normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    return rr.Mesh3D(vertex_positions=tri.reshape(-1, 3), vertex_normals=np.repeat(normal, 3, axis=0),
                     vertex_colors=np.repeat(np.concatenate(colors)[sort], 3, axis=0),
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
        return rr.Cylinders3D(lengths=[2 * size[1]], radii=[size[0]], centers=[pos], quaternions=[xyzw(quat)],
                              colors=[rgba], fill_mode=fill)
    if kind == mujoco.mjtGeom.mjGEOM_BOX:
        return rr.Boxes3D(half_sizes=[size], centers=[pos], quaternions=[xyzw(quat)], colors=[rgba], fill_mode=fill)
    if kind == mujoco.mjtGeom.mjGEOM_CAPSULE:  # Rerun's capsule starts at its translation and runs along +z
        start = pos + quat_rotate(quat, np.array([0.0, 0.0, -size[1]]))
        return rr.Capsules3D(lengths=[2 * size[1]], radii=[size[0]], translations=[start],
                             quaternions=[xyzw(quat)], colors=[rgba])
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
        "- Tracking error: L·θ_s − x_ref, the shift-shaft sensor as sleeve travel (as the paper measures it), and "
        "x_slv − x_ref, the true sleeve position (including the fork's deflection).\n"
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
    for ring in RINGS:
        color = RING_COLORS[ring]
        rec.log(contact_entity(ring), rr.Points3D.from_fields(colors=[color], radii=[_CONTACT_POINT_RADIUS_M]),
                rr.Arrows3D.from_fields(colors=[_ARROW_COLOR], radii=[_ARROW_RADIUS_M]), static=True, strict=True)
    rec.log(NOTES_ENTITY, rr.TextDocument(_units_note(arrow_scale_m_per_n), media_type=rr.MediaType.MARKDOWN),
            static=True, strict=True)


def default_blueprint() -> rrb.Blueprint:
    """The 3D view with the phase log beside the actuator, synchronisation, contact and vehicle plots."""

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
            rrb.Vertical(*plots("vehicle"), name="vehicle"),
            column_shares=[2, 1, 1, 1, 1]),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
        # A shift lasts a few hundred milliseconds: play it back 20 times slower than real time.
        rrb.TimePanel(state="expanded", timeline="sim_time", playback_speed=_PLAYBACK_SPEED),
    )
