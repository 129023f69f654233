r"""Tooth contact as physical springs: the ring tooth's two convex pieces and each contact's solver parameters.

MuJoCo solves every contact row from :math:`(A + R)\,f = a_\text{ref} - a_0` with the regulariser
:math:`R = (1-d)/d \cdot \hat A`, where :math:`\hat A` is the compile-time approximation of the constraint-space
inverse inertia (``body_invweight0`` of the two bodies, a model constant) and, in the direct solref format,
:math:`a_\text{ref} = -(\text{stiffness}\,r + \text{damping}\,\dot r)/d` (``doc/modeling.rst``, "Solver parameters").
With an impedance :math:`d \ll 1/N` for N parallel contacts, R dominates A and each contact becomes an independent
penalty spring-damper

.. math:: f = \frac{\text{stiffness}\cdot r + \text{damping}\cdot \dot r}{(1-d)\,\hat A},

so ``stiffness = K_c·(1−d)·Â`` gives a contact of K_c [N/m] whatever its effective mass, under a held load as at an
impact. The statics hold exactly at any d; the dynamics need d·N ≪ 1 (measured: the undamped impact is 0.7 % short at
d = 1e-3, 10 % at 1e-2). One contact point per tooth pair (multiccd off) makes the count of springs the count of
touching tooth pairs.

The ring tooth is split into a roof piece (tip land and chamfer, axial stiffness) and a flank piece (the straight
flanks); the roof pieces have the higher geom priority, so their parameters set the contact. The
flank pieces collide through explicit pairs with every sleeve tooth, for their own friction damping
(:func:`flank_friction_damping`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import trimesh

from nsamt_mj import geometry
from nsamt_mj.params import Params, TeethParams

ROOF_BAND_M = 1.0e-4
"""The flank piece starts this far below the chamfer's base, under the roof piece's band [m]. The flank piece then has
no edge on the chamfer: a sleeve chamfer sliding off the ring's chamfer touches roof only, and every contact of the
flank piece has a nearly circumferential normal. (A flank-piece contact with an axial normal would put the flank mode's
damping on the 0.5 kg sleeve, explicitly: N·C_fl·dt/m_slv ≈ 9 per step, unstable.)"""

FLANK_LEAD_IN_DEPTH_M = 2.5e-5
r"""The ring tooth's lead-in: how far the flanks are set back at the chamfer's base [m], an edge break that runs out to
the flanks themselves at half the engagement overlap below the chamfer base (from 0.1 to 0.75 mm below it, a 1:26
incline at the defaults; never steeper than 1:20). The flank piece's top edges sit this far inside the flanks and
its lead-in face runs out from there; the roof piece's band below the chamfer is set back by the same depth down to
the lead-in's bottom, so the two pieces overlap there and their union is the tooth with the lead-in
(:func:`ring_tooth_pieces`).

Why the flank piece's lead-in: a sleeve tooth sliding to depth along a loaded flank presses into it by the flank
load's deflection. Were the flank piece's top a square edge of the flank, that edge would poke into the sleeve's
chamfer face just as the sleeve's flank edge crossed it, by less than the deflection, so the contact's shortest way
out, its normal, would be the chamfer's (0.87 axial): the flank mode's damping on the sleeve at 0.4 m/s, a one-step
22 kN axial spike. With the lead-in, a sleeve flank pressed in by less than this depth meets only the inclined face
(≤ 0.05 of the flank piece's force axial, pushing the sleeve out).

Why the band is set back too: a roof contact on a flank would carry the flank's load with the roof's friction, whose
rows use the roof's contact damping; on a sliding flank MuJoCo's elliptic cone then adds μ·C_ax/N·v to its normal
force (3 N per tooth at 0.14 m/s, :func:`flank_solreffriction`), and it doubled the contacts of engaged flanks. Set
back, the band touches a loaded flank only beyond this compression (K_fl·25 µm = 500 N per tooth), where it adds
K_ax/N (a tenth of K_fl) in parallel."""

FLANK_LEAD_IN_MAX_SLOPE = 0.05
"""Steepest lead-in incline (inset per height): the axial share of the flank piece's force on the lead-in."""

SOLIMP_WIDTH_M = 0.001
"""solimp width; with d0 = dwidth the impedance does not depend on the penetration, so it has no effect."""


def _hull(section: list[tuple[float, float]], teeth: TeethParams) -> trimesh.Trimesh:
    pts = np.array([(x, y, z) for x in (teeth.inner_radius_m, teeth.outer_radius_m) for (y, z) in section])
    hull = trimesh.convex.convex_hull(pts)
    assert hull.is_watertight and hull.is_convex
    return hull


def ring_tooth_pieces(teeth: TeethParams) -> tuple[trimesh.Trimesh, trimesh.Trimesh]:
    """(roof, flank): the ring tooth of :func:`~nsamt_mj.geometry.ring_tooth_mesh` with its lead-in
    (:data:`FLANK_LEAD_IN_DEPTH_M`) as two overlapping convex pieces, in its frame (root at z = 0, tip at
    z = +L_ring) [m]: the roof from the tip down to the bottom of the lead-in, set back by the lead-in's depth below the
    chamfer, the flank piece from the root up to :data:`ROOF_BAND_M` below the chamfer with the lead-in's incline."""
    w, length = teeth.ring_tooth_width_m, teeth.ring_tooth_length_m
    z_lead, z_top, z_base = lead_in_levels_m(teeth)
    half, land = w / 2, teeth.tip_land_width_m / 2
    inset = lead_in_depth_m(teeth)
    flank = _hull([(-half, 0.0), (half, 0.0), (half, z_lead), (half - inset, z_top), (-half + inset, z_top),
                   (-half, z_lead)], teeth)
    # The band set back by the lead-in's depth up to where it meets the chamfer.
    z_cut = z_base + inset * (length - z_base) / (half - land)
    roof = _hull([(-half + inset, z_lead), (half - inset, z_lead), (half - inset, z_cut), (-half + inset, z_cut),
                  (-land, length), (land, length)], teeth)
    return roof, flank


def lead_in_levels_m(teeth: TeethParams) -> tuple[float, float, float]:
    """(z_lead, z_top, z_base): where the lead-in reaches the flanks, the flank piece's top and the chamfer's base, in
    the ring tooth's frame (root at 0) [m]."""
    length = teeth.ring_tooth_length_m
    z_base = length - geometry.chamfer_height_m(teeth.ring_tooth_width_m, teeth)
    z_top = z_base - min(ROOF_BAND_M, 0.5 * z_base)
    z_lead = max(z_base - 0.5 * teeth.engagement_overlap_m, 0.5 * z_top)
    return z_lead, z_top, z_base


def lead_in_depth_m(teeth: TeethParams) -> float:
    """How far the flanks are set back at the flank piece's top (:data:`FLANK_LEAD_IN_DEPTH_M`, or less where the
    lead-in would be steeper than :data:`FLANK_LEAD_IN_MAX_SLOPE`) [m]."""
    z_lead, z_top, _ = lead_in_levels_m(teeth)
    return min(FLANK_LEAD_IN_DEPTH_M, FLANK_LEAD_IN_MAX_SLOPE * (z_top - z_lead))


@dataclass(frozen=True)
class ContactSpring:
    """One tooth contact's physical stiffness [N/m] and damping [N·s/m]."""

    stiffness_n_per_m: float
    damping_n_s_per_m: float

    def solref(self, impedance: float, inverse_weight: float) -> list[float]:
        """Direct-format solref that realises this spring with impedance d and Â = ``inverse_weight`` [1/kg]."""
        scale = (1.0 - impedance) * inverse_weight
        return [-self.stiffness_n_per_m * scale, -self.damping_n_s_per_m * scale]


def solimp(impedance: float) -> list[float]:
    """Constant impedance d (d0 = dwidth)."""
    return [impedance, impedance, SOLIMP_WIDTH_M, 0.5, 2.0]


def axial_spring(params: Params) -> ContactSpring:
    r"""Roof contacts: K_ax shared by the N teeth; damping for ζ on the sleeve's axial mode,
    :math:`C = 2ζ\sqrt{K_{ax} m_{slv}}/N`."""
    ct, n = params.contact, params.teeth.tooth_count
    k = ct.axial_stiffness_n_per_m
    return ContactSpring(k / n, 2.0 * ct.damping_ratio * math.sqrt(k * params.sleeve.mass_kg) / n)


def flank_spring(params: Params, effective_mass_kg: float) -> ContactSpring:
    r"""An engaged tooth pair's flank: K_fl; damping for ζ_fl on the flank mode of the N flanks in parallel on the
    circumferential effective mass m at the tooth radius, :math:`C = 2ζ_{fl}\sqrt{N K_{fl} m}/N`."""
    ct, n = params.contact, params.teeth.tooth_count
    k = ct.flank_stiffness_n_per_m
    return ContactSpring(k, 2.0 * ct.flank_damping_ratio * math.sqrt(n * k * effective_mass_kg) / n)


FLANK_SLIP_TIME_CONSTANT_S = 4.0e-5
"""Time constant at which the flanks' friction stops the sleeve's axial slip along loaded flanks below saturation
[s]: C_f = m_slv/(N·τ). In the penalty limit a contact's friction force is C_f·v, explicit, so N·C_f·dt/m_slv =
dt/τ must stay below 1 (0.5 at dt = 2e-5 s; the contact-period check refuses dt above 3.1e-5 s). A time constant,
not a per-step fraction, so the friction does not change with dt; Coulomb above v = μ·f_n/C_f (20 mm/s at 100 N per
tooth), below it a loaded sleeve creeps."""


def flank_friction_damping(params: Params) -> ContactSpring:
    """The flank pairs' friction damping per contact (the stiffness is unused by friction) [N·s/m]."""
    return ContactSpring(1.0, params.sleeve.mass_kg / (params.teeth.tooth_count * FLANK_SLIP_TIME_CONSTANT_S))


def flank_solreffriction(params: Params, inverse_weight: float) -> list[float]:
    r"""Direct-format solreffriction of the flank pairs: :func:`flank_friction_damping` with the friction rows'
    regulariser :math:`R_t = R/\text{impratio}` (``contact.friction_impedance_ratio``).

    Below the cone a friction row's force is :math:`D_t\,|a_\text{ref}|` with :math:`D_t = \text{impratio}/R`,
    so the reference is divided by impratio to keep C_f. On the cone's surface (sliding) MuJoCo's elliptic cone
    gives the normal row :math:`(D\,|j_n| + μ D\,|j_t|)/(1 + μ^2/\text{impratio})`, :math:`j` the rows'
    residuals (``engine_core_constraint.c``, the middle zone): the second term is μ·C_f·v/impratio, a force that
    does not depend on the penetration (μ·C_f·v = 7 N per tooth at 0.14 m/s, the spring of a tooth carrying 10 N
    at 0.6 µm then held 0.1 N of it). Its reference divided by impratio makes it impratio times smaller.
    """
    return flank_friction_damping(params).solref(params.contact.impedance, inverse_weight
                                                 / params.contact.friction_impedance_ratio)


def mean_tooth_radius_m(teeth: TeethParams) -> float:
    """Radius at which a flank force is taken to act for the flank mode's mass and the checks [m]."""
    return 0.5 * (teeth.inner_radius_m + teeth.outer_radius_m)
