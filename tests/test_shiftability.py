"""The analytic shiftability references: their limits, their monotonicity in the geometry, and agreement with the
geometric straight-push predicate."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from nsamt_mj import geometry, shiftability
from nsamt_mj.params import Params

P = Params()


def _clash(p: Params, d_omega, t_c: float = 0.05):
    return shiftability.clash_probability(d_omega, pitch_rad=geometry.pitch_rad(p.teeth),
                                          free_window_rad=geometry.backlash_rad(p.teeth), crossing_time_s=t_c)


def _blocked(p: Params, d_omega, *, decel: float = 20.0, timeout: float = 0.2):
    return shiftability.blocked_probability(d_omega, pitch_rad=geometry.pitch_rad(p.teeth),
                                            land_zone_rad=shiftability.land_zone_rad(p.teeth),
                                            decel_rad_per_s2=decel, timeout_s=timeout)


def test_clash_at_zero_speed_is_the_blocked_fraction_and_saturates_at_one():
    pitch, window = geometry.pitch_rad(P.teeth), geometry.backlash_rad(P.teeth)
    assert _clash(P, 0.0) == pytest.approx(1 - window / pitch)
    assert _clash(P, 0.0) == pytest.approx(1 - geometry.engagement_probability(P.teeth))
    # the free window is swept shut exactly at |Δω|·t_c = w_f, and stays at 1 beyond
    w_shut = window / 0.05
    assert _clash(P, w_shut) == pytest.approx(1.0)
    assert np.all(_clash(P, np.array([2, 10, 1e3]) * w_shut) == 1.0)
    d = np.linspace(0, w_shut, 50)
    assert np.all(np.diff(_clash(P, d)) > 0)
    assert np.array_equal(_clash(P, -d), _clash(P, d))  # the sign of Δω does not matter


def test_clash_grows_with_tooth_count_and_falls_with_backlash():
    counts = [12, 18, 24, 30]
    rates = [float(_clash(P.replace(teeth={"tooth_count": n}), 0.5)) for n in counts]
    assert all(b > a for a, b in itertools.pairwise(rates))
    widths = [2.2e-3, 2.6e-3, 3.0e-3, 3.4e-3]  # wider sleeve teeth, less backlash
    teeth = [P.replace(teeth={"sleeve_tooth_width_m": w}) for w in widths]
    backlash = [geometry.backlash_rad(p.teeth) for p in teeth]
    assert all(b < a for a, b in itertools.pairwise(backlash))
    rates = [float(_clash(p, 0.5)) for p in teeth]
    assert all(b > a for a, b in itertools.pairwise(rates))


def test_clash_at_zero_speed_agrees_with_the_geometric_predicate_over_the_pitch():
    for n in (12, 24, 36):
        p = P.replace(teeth={"tooth_count": n})
        pitch = geometry.pitch_rad(p.teeth)
        angles = (np.arange(20000) + 0.5) / 20000 * pitch - pitch / 2
        assert np.mean(geometry.clashes(angles, p.teeth)) == pytest.approx(float(_clash(p, 0.0)), abs=2e-4)


def test_blocked_limits():
    zone, pitch = shiftability.land_zone_rad(P.teeth), geometry.pitch_rad(P.teeth)
    assert 0 < zone < geometry.backlash_rad(P.teeth) and zone < pitch - geometry.backlash_rad(P.teeth)
    assert _blocked(P, 0.0) == pytest.approx(zone / pitch)
    d = np.linspace(0.0, 2.0, 200)
    assert np.all(np.diff(_blocked(P, d)) <= 0)
    # Coulomb stop: blocking vanishes once Δω²/2α reaches the land zone
    vanish = math.sqrt(2 * 20.0 * zone)
    assert _blocked(P, 0.999 * vanish) > 0 and _blocked(P, vanish) == pytest.approx(0.0, abs=1e-12)
    # without friction the lands slide at |Δω| for the whole timeout
    assert _blocked(P, 0.01, decel=1e-9, timeout=0.2) == pytest.approx((zone - 0.01 * 0.2) / pitch)


def test_land_sweep_is_the_stopping_distance_or_the_timeout():
    s = shiftability.land_sweep_rad(np.array([1.0, 10.0]), decel_rad_per_s2=10.0, timeout_s=0.5)
    assert s == pytest.approx([1.0 / 20.0, 10.0 * 0.5 - 0.5 * 10.0 * 0.25])


def test_reference_constants_of_the_default_model():
    # the chamfer zone of Eq. 23 and a push that crosses it slower than its mean speed allows
    zone = shiftability.chamfer_zone_depth_m(P.teeth)
    assert zone == pytest.approx(2 * (3e-3 - 0.4e-3) / (2 * math.tan(math.radians(60))))
    assert 0 < shiftability.push_crossing_time_s(P) < 1.0
    alpha = shiftability.land_friction_decel_rad_per_s2(P)
    assert alpha == pytest.approx(0.1 * shiftability.actuator_stall_force_n(P) * 0.042
                                  / shiftability.ring_side_inertia_kg_m2(P))


def test_wilson_interval():
    low, high = shiftability.wilson_interval(np.array([0, 5, 10]), np.array([10, 10, 10]))
    assert low[0] == 0 and 0 < high[0] < 0.35
    assert low[1] < 0.5 < high[1] and low[1] == pytest.approx(1 - high[1])
    assert high[2] == 1 and 0.65 < low[2] < 1
    low, high = shiftability.wilson_interval(0, 0)
    assert np.isnan(low) and np.isnan(high)
