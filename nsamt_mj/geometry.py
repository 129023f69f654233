r"""Dog-tooth geometry: pure functions of :class:`~nsamt_mj.params.TeethParams`.

Frames and conventions (used by the model and every controller):

- The shaft axis is the world z axis. The sleeve's axial position ``x_slv`` is 0 in neutral and positive towards
  gear ring 2; gear ring 1 sits on the negative side.
- A tooth is a straight-sided prism in its local frame: radial ``x' ∈ [r_i, r_o]``, tangential
  ``y' ∈ [-W/2, W/2]``, axial ``z``, with a roof chamfer at its tip(s) of angle β_dog from the shaft axis, ending in a
  flat tip land of width ``W_land``. Straight sides (rather than radial ones) make every chamfer face an exact plane,
  so the chamfer angle is the same at every radius and the chamfer force ratio is exactly cot β_dog.
- Ring teeth are centred at angles ``k·p`` (p = 2π/N) in their ring's frame; sleeve teeth at ``k·p + p/2`` in the
  sleeve's frame. The relative angle ``Δθ = θ_slv − θ_gr`` wrapped into [−p/2, p/2) is therefore 0 when each sleeve
  tooth faces the middle of a ring tooth gap (aligned), and ±p/2 when tooth faces tooth (head-on).
- Sleeve teeth are double-ended (chamfered towards both rings).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import trimesh

from nsamt_mj.params import TeethParams

ALIGNED_RELATIVE_ANGLE_RAD = 0.0
"""Δθ = θ_slv − θ_gr (mod pitch) at which a sleeve tooth is centred on a ring tooth gap, by the placement above."""


def pitch_rad(teeth: TeethParams) -> float:
    """Angular tooth pitch 2π/N [rad]."""
    return 2.0 * math.pi / teeth.tooth_count


def chamfer_height_m(tooth_width_m: float, teeth: TeethParams) -> float:
    r"""Axial height of a roof chamfer [m]: h_fd = (W − W_land)/(2 tan β_dog); Eq. 23 for W_land = 0."""
    return (tooth_width_m - teeth.tip_land_width_m) / (2.0 * math.tan(teeth.chamfer_angle_rad))


@dataclass(frozen=True)
class AxialLayout:
    """Axial positions of the sleeve [m] at which the tooth interaction changes (x_slv, positive towards ring 2).

    The same distances hold mirrored for ring 1 (negative x_slv).
    """

    tips_meet_m: float
    """x_slv at which sleeve tooth tips reach ring tooth tips: h_ca. Clash is possible from here on."""
    flanks_overlap_m: float
    """x_slv at which the full-width flanks start to overlap: H_l = h_ca + h_fd,slv + h_fd,ring (Eq. 23)."""
    engaged_m: float
    """x_slv at full engagement: H_l + engagement overlap."""
    stop_m: float
    """End stop of the sleeve slide (a little past full engagement)."""
    sleeve_tip_z_m: float
    """z of the sleeve's tooth tips in the sleeve frame (half the sleeve tooth length)."""
    ring_tip_z_m: float
    """|z| of the ring teeth tips in the world frame with the sleeve in neutral."""


def axial_layout(teeth: TeethParams) -> AxialLayout:
    """The sleeve positions of :class:`AxialLayout` from the tooth parameters."""
    h_s = chamfer_height_m(teeth.sleeve_tooth_width_m, teeth)
    h_r = chamfer_height_m(teeth.ring_tooth_width_m, teeth)
    h_l = teeth.axial_clearance_m + h_s + h_r
    engaged = h_l + teeth.engagement_overlap_m
    return AxialLayout(
        tips_meet_m=teeth.axial_clearance_m,
        flanks_overlap_m=h_l,
        engaged_m=engaged,
        stop_m=engaged + 0.5e-3,
        sleeve_tip_z_m=teeth.sleeve_tooth_length_m / 2,
        ring_tip_z_m=teeth.sleeve_tooth_length_m / 2 + teeth.axial_clearance_m,
    )


def _roof_section(width_m: float, teeth: TeethParams, z_tip: float, direction: float) -> list[tuple[float, float]]:
    """(y', z) corners of one chamfered end: full width ``h_fd`` back from the tip, tip land at the tip."""
    h = chamfer_height_m(width_m, teeth)
    half, land = width_m / 2, teeth.tip_land_width_m / 2
    z_base = z_tip - direction * h
    pts = [(-half, z_base), (half, z_base), (-land, z_tip), (land, z_tip)]
    return pts


def _prism_hull(section: list[tuple[float, float]], teeth: TeethParams) -> trimesh.Trimesh:
    """Convex hull of a (y', z) section extruded along x' from the inner to the outer radius."""
    pts = np.array([(x, y, z) for x in (teeth.inner_radius_m, teeth.outer_radius_m) for (y, z) in section])
    hull = trimesh.convex.convex_hull(pts)
    assert hull.is_watertight and hull.is_convex
    return hull


def ring_tooth_mesh(teeth: TeethParams) -> trimesh.Trimesh:
    """One ring tooth in its local frame, root at z = 0 and chamfered tip at z = +L_ring (pointing +z) [m]."""
    w, length = teeth.ring_tooth_width_m, teeth.ring_tooth_length_m
    section = [(-w / 2, 0.0), (w / 2, 0.0), *_roof_section(w, teeth, length, +1.0)]
    return _prism_hull(section, teeth)


def sleeve_tooth_mesh(teeth: TeethParams) -> trimesh.Trimesh:
    """One double-ended sleeve tooth in its local frame, tips at z = ±L_sleeve/2 [m]."""
    w, half_len = teeth.sleeve_tooth_width_m, teeth.sleeve_tooth_length_m / 2
    section = [*_roof_section(w, teeth, +half_len, +1.0), *_roof_section(w, teeth, -half_len, -1.0)]
    return _prism_hull(section, teeth)


def sleeve_tooth_angles_rad(teeth: TeethParams) -> np.ndarray:
    """Centre angles of the sleeve teeth in the sleeve frame, (N,) [rad]."""
    p = pitch_rad(teeth)
    return np.arange(teeth.tooth_count) * p + p / 2


def ring_tooth_angles_rad(teeth: TeethParams) -> np.ndarray:
    """Centre angles of a ring's teeth in the ring frame, (N,) [rad]."""
    return np.arange(teeth.tooth_count) * pitch_rad(teeth)


def wrap_relative_angle(delta_theta_rad: np.ndarray | float, teeth: TeethParams) -> np.ndarray:
    """Eq. 18: Δθ = θ_slv − θ_gr wrapped into one pitch, [−p/2, p/2) [rad]; 0 is aligned."""
    p = pitch_rad(teeth)
    return np.mod(np.asarray(delta_theta_rad) - ALIGNED_RELATIVE_ANGLE_RAD + p / 2, p) - p / 2


def clash_half_angle_rad(teeth: TeethParams) -> float:
    r"""Smallest centre-to-centre angle between a sleeve and a ring tooth at which they do not overlap [rad].

    Seen along the shaft axis each tooth is a rectangle; two neighbours first touch with the inner corner of one on
    the side face of the other (the side faces diverge outwards). A corner of tooth s sits at angle
    atan(W_s/2r_i) from its centre and radius ρ_s = sqrt(r_i² + W_s²/4); the side face of tooth r reaches that
    radius at angle asin(W_r/2ρ_s) from its own centre. The binding corner is the one of the wider tooth.
    """
    r_i = teeth.inner_radius_m
    w_s, w_r = teeth.sleeve_tooth_width_m, teeth.ring_tooth_width_m
    w_big, w_small = max(w_s, w_r), min(w_s, w_r)
    rho = math.hypot(r_i, w_big / 2)
    return math.atan(w_big / (2 * r_i)) + math.asin(w_small / (2 * rho))


def engagement_half_window_rad(teeth: TeethParams) -> float:
    """Half-width of the clash-free window of |Δθ| around the aligned angle, pushing straight in [rad].

    A sleeve tooth at Δθ has its centre p/2 − |Δθ| away from the nearest ring tooth centre, so it passes if
    p/2 − |Δθ| ≥ clash half-angle.
    """
    return pitch_rad(teeth) / 2 - clash_half_angle_rad(teeth)


def backlash_rad(teeth: TeethParams) -> float:
    """Free angular play of the engaged sleeve in a ring's gaps (twice the half window) [rad]."""
    return 2 * engagement_half_window_rad(teeth)


def clashes(delta_theta_rad: np.ndarray | float, teeth: TeethParams) -> np.ndarray:
    """Do sleeve and ring teeth clash when the sleeve is pushed straight in at relative angle Δθ? (...) bool.

    Touching exactly at the window edge is not a clash.
    """
    return np.abs(wrap_relative_angle(delta_theta_rad, teeth)) > engagement_half_window_rad(teeth)


def engagement_probability(teeth: TeethParams) -> float:
    """Fraction of uniformly random relative angles that pass without clash (straight push, Δω = 0)."""
    return 2 * engagement_half_window_rad(teeth) / pitch_rad(teeth)


def tooth_world_section(angle_rad: float, width_m: float, teeth: TeethParams) -> np.ndarray:
    """(4, 2) corners of a tooth's rectangle seen along the shaft axis, centred at ``angle_rad`` [m]."""
    corners = np.array([(teeth.inner_radius_m, -width_m / 2), (teeth.outer_radius_m, -width_m / 2),
                        (teeth.outer_radius_m, width_m / 2), (teeth.inner_radius_m, width_m / 2)])
    c, s = math.cos(angle_rad), math.sin(angle_rad)
    return corners @ np.array([[c, s], [-s, c]])
