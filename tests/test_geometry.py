"""Tooth geometry against analytic values and an independent 2-D polygon computation (shapely)."""

import math

import numpy as np
import pytest
from shapely.geometry import Polygon

from nsamt_mj import geometry as G
from nsamt_mj.params import Params, TeethParams

TEETH = Params().teeth


@pytest.mark.parametrize("land", [0.0, 0.0006])
def test_tooth_meshes_are_convex_watertight_with_analytic_volume(land):
    t = TeethParams(tip_land_width_m=land)
    for mesh, w, length, ends in ((G.ring_tooth_mesh(t), t.ring_tooth_width_m, t.ring_tooth_length_m, 1),
                                  (G.sleeve_tooth_mesh(t), t.sleeve_tooth_width_m, t.sleeve_tooth_length_m, 2)):
        assert mesh.is_watertight and mesh.is_convex
        h = G.chamfer_height_m(w, t)
        area = w * (length - ends * h) + ends * (w + land) / 2 * h
        assert mesh.volume == pytest.approx(area * (t.outer_radius_m - t.inner_radius_m), rel=1e-9)


def test_chamfer_face_angle_is_beta_from_the_axis():
    t = TEETH
    mesh = G.ring_tooth_mesh(t)
    alpha = math.pi / 2 - t.chamfer_angle_rad
    normals = mesh.face_normals
    # chamfer faces: neither axial (end face / tip land) nor tangential (flank) nor radial
    chamfer = [n for n in normals if abs(n[0]) < 1e-9 and 1e-6 < abs(n[2]) < 1 - 1e-6]
    assert len(chamfer) >= 2
    for n in chamfer:
        assert math.acos(abs(n[2])) == pytest.approx(alpha, abs=1e-9)


def test_eq23_chamfer_height_and_lead():
    t = TeethParams(tip_land_width_m=0.0)
    assert G.chamfer_height_m(t.ring_tooth_width_m, t) == pytest.approx(
        t.ring_tooth_width_m / (2 * math.tan(t.chamfer_angle_rad)))
    lay = G.axial_layout(t)
    assert lay.flanks_overlap_m == pytest.approx(t.axial_clearance_m + 2 * t.ring_tooth_width_m / (
        2 * math.tan(t.chamfer_angle_rad)))
    assert lay.tips_meet_m < lay.flanks_overlap_m < lay.engaged_m < lay.stop_m


def _clash_by_polygons(delta, t):
    """Independent predicate: do the axial projections of a sleeve tooth and its two ring neighbours overlap?"""
    p = G.pitch_rad(t)
    sleeve = Polygon(G.tooth_world_section(delta + p / 2, t.sleeve_tooth_width_m, t))
    nearest = round((delta + p / 2) / p)
    rings = [Polygon(G.tooth_world_section(k * p, t.ring_tooth_width_m, t)) for k in range(nearest - 2, nearest + 3)]
    return any(sleeve.intersection(r).area > 1e-16 for r in rings)


@pytest.mark.parametrize("widths", [(0.004, 0.004), (0.0045, 0.0035), (0.003, 0.005)])
def test_clash_predicate_matches_polygon_overlap(widths):
    t = TeethParams(sleeve_tooth_width_m=widths[0], ring_tooth_width_m=widths[1])
    rng = np.random.default_rng(0)
    deltas = rng.uniform(-2 * math.pi, 2 * math.pi, 400)
    w = G.engagement_half_window_rad(t)
    deltas = deltas[np.abs(np.abs(G.wrap_relative_angle(deltas, t)) - w) > 1e-6]
    for d in deltas:
        assert bool(G.clashes(d, t)) == _clash_by_polygons(d, t), d


def test_window_edge_is_exactly_touching():
    t = TEETH
    w = G.engagement_half_window_rad(t)
    p = G.pitch_rad(t)
    sleeve = Polygon(G.tooth_world_section(w + p / 2, t.sleeve_tooth_width_m, t))
    ring = Polygon(G.tooth_world_section(p, t.ring_tooth_width_m, t))
    assert sleeve.distance(ring) < 1e-12
    assert sleeve.intersection(ring).area < 1e-14


def test_wrapping_at_pitch_boundaries():
    t = TEETH
    p = G.pitch_rad(t)
    assert G.wrap_relative_angle(p / 2, t) == pytest.approx(-p / 2)
    assert G.wrap_relative_angle(-p / 2, t) == pytest.approx(-p / 2)
    assert G.wrap_relative_angle(p / 2 - 1e-9, t) == pytest.approx(p / 2 - 1e-9)
    for k in (-3, -1, 0, 1, 7):
        assert G.wrap_relative_angle(k * p + 0.01, t) == pytest.approx(0.01)
    x = np.linspace(-10, 10, 1001)
    wrapped = G.wrap_relative_angle(x, t)
    assert np.all((wrapped >= -p / 2) & (wrapped < p / 2))
    assert np.allclose(np.mod(x - wrapped, p) % p, 0, atol=1e-9) or np.allclose(
        np.minimum(np.mod(x - wrapped, p), p - np.mod(x - wrapped, p)), 0, atol=1e-9)


def test_engagement_probability_grows_with_backlash():
    narrow = TeethParams(sleeve_tooth_width_m=0.0045, ring_tooth_width_m=0.0045)
    assert G.engagement_probability(narrow) < G.engagement_probability(TEETH) < 1
    assert G.backlash_rad(TEETH) == pytest.approx(2 * G.engagement_half_window_rad(TEETH))
