"""The ring tooth's two convex pieces: their union is the tooth, and a sleeve sliding along loaded flanks never meets
a flank-piece face steeper than the lead-in (the square-edged split met the sleeve's chamfer: a one-step 22 kN axial
spike in the 2→1 sweep)."""

import numpy as np
import pytest
from scipy.spatial import ConvexHull

from nsamt_mj import contact_checks as C
from nsamt_mj import geometry as G
from nsamt_mj import tooth_contact
from nsamt_mj.params import Params

P = Params()


def _inside(mesh, points: np.ndarray, tol: float = 1e-12) -> np.ndarray:
    eq = ConvexHull(mesh.vertices).equations
    return np.all(points @ eq[:, :3].T + eq[:, 3] <= tol, axis=1)


@pytest.mark.parametrize("teeth", [P.teeth, P.replace(teeth={"ring_tooth_width_m": 0.0025,
                                                             "engagement_overlap_m": 0.002}).teeth])
def test_the_pieces_overlap_and_their_union_is_the_tooth_with_its_lead_in(teeth):
    roof, flank = tooth_contact.ring_tooth_pieces(teeth)
    whole = G.ring_tooth_mesh(teeth)
    lo, hi = whole.bounds
    pts = np.random.default_rng(0).uniform(lo - 1e-4, hi + 1e-4, size=(20000, 3))
    union, tooth = _inside(roof, pts) | _inside(flank, pts), _inside(whole, pts)
    assert not np.any(union & ~tooth)
    # What the union leaves out of the tooth is the lead-in: within its depth of a flank, between the lead-in's bottom
    # and the chamfer.
    z_lead, _, z_base = tooth_contact.lead_in_levels_m(teeth)
    depth = tooth_contact.lead_in_depth_m(teeth)
    missing = pts[tooth & ~union]
    assert len(missing) > 0
    assert np.all(np.abs(missing[:, 1]) > teeth.ring_tooth_width_m / 2 - depth)
    assert np.all((missing[:, 2] > z_lead) & (missing[:, 2] < z_base + depth))
    # They overlap: the roof reaches down to the bottom of the flank piece's lead-in, below its top.
    assert roof.bounds[0][2] < flank.bounds[1][2]


def test_the_flank_piece_runs_in_below_the_band_and_reaches_the_flanks_above_full_engagement():
    t = P.teeth
    _, flank = tooth_contact.ring_tooth_pieces(t)
    v, half = flank.vertices, t.ring_tooth_width_m / 2
    z_base = t.ring_tooth_length_m - G.chamfer_height_m(t.ring_tooth_width_m, t)
    z_top = flank.bounds[1][2]
    assert z_top == pytest.approx(z_base - tooth_contact.ROOF_BAND_M)
    top = v[np.isclose(v[:, 2], z_top)]
    assert np.max(np.abs(top[:, 1])) == pytest.approx(half - tooth_contact.FLANK_LEAD_IN_DEPTH_M)
    z_lead = np.max(v[np.isclose(np.abs(v[:, 1]), half), 2])
    assert z_lead == pytest.approx(z_base - t.engagement_overlap_m / 2)
    # The sleeve's flank edge at full engagement lies below the lead-in: the engaged flanks see the full K_fl there.
    layout = G.axial_layout(t)
    edge_depth = layout.engaged_m - layout.tips_meet_m - G.chamfer_height_m(t.sleeve_tooth_width_m, t)
    assert t.ring_tooth_length_m - edge_depth < z_lead
    assert C.lead_in_normal_z(P) <= tooth_contact.FLANK_LEAD_IN_MAX_SLOPE


def test_a_sleeve_sliding_along_loaded_flanks_meets_no_flank_face_steeper_than_the_lead_in():
    got = C.flank_piece_normals(P, penetrations_m=(5e-6, 20e-6), step_m=4e-6)
    assert all(v == pytest.approx(C.lead_in_normal_z(P), rel=1e-4) for v in got.values())


def test_a_square_edged_flank_piece_meets_the_sleeve_chamfer(monkeypatch):
    # The check can fail: without the lead-in the flank piece's top edge pokes into the sleeve's chamfer face.
    monkeypatch.setattr(tooth_contact, "FLANK_LEAD_IN_DEPTH_M", 0.0)
    got = C.flank_piece_normals(P, penetrations_m=(5e-6,), step_m=1e-6)
    assert got[5e-6] == pytest.approx(np.sin(P.teeth.chamfer_angle_rad), rel=0.01)  # the chamfer face normal


def test_a_sleeve_sliding_along_lightly_loaded_flanks_keeps_the_contact():
    # 13 N per tooth at 0.3 m/s: on its friction cone a contact's normal force gains μ·C_f·v/impratio, which at
    # impratio 1 (and C_f undivided) exceeds the load and loses the contact in single steps.
    assert C.flank_slide(P, 5.0, 0.3)[0] == 0
    lost, compression, ref, _ = C.flank_slide(P, 5.0, 0.15)
    assert lost == 0 and compression == pytest.approx(ref, rel=0.25)
    one = P.replace(contact={"friction_impedance_ratio": 1.0})
    assert C.flank_slide(one, 5.0, 0.3)[0] > 0


def test_the_flank_pairs_friction_reference_is_divided_by_impratio():
    from nsamt_mj.model import compile_model
    m = compile_model(P)
    assert m.opt.impratio == P.contact.friction_impedance_ratio
    one = compile_model(P.replace(contact={"friction_impedance_ratio": 1.0}))
    np.testing.assert_allclose(m.pair_solreffriction, one.pair_solreffriction / P.contact.friction_impedance_ratio,
                               rtol=1e-12)
