"""The studies' tooth-subset collision mode (``simulation.colliding_sleeve_teeth``): only every (N/n)-th sleeve tooth
collides, each of its contacts N/n times stiffer and more damped, so a ring's summed force and torque, and the metrics,
are those of the full model."""

import mujoco
import numpy as np
import pytest

from nsamt_mj import contact_checks
from nsamt_mj.model import colliding_sleeve_teeth, compile_model
from nsamt_mj.params import Params
from nsamt_mj.shift import run_shift

FULL = Params().replace(sensors={"mode": "ideal"})  # the contact, not the sensing, is under test
SUBSET = FULL.replace(simulation={"colliding_sleeve_teeth": 3})


def test_the_colliding_count_is_a_divisor_of_the_tooth_count():
    def count(n: int, want: int) -> int:
        p = FULL.replace(teeth={"tooth_count": n}, simulation={"colliding_sleeve_teeth": want})
        return colliding_sleeve_teeth(p)
    assert [count(24, w) for w in (0, 1, 3, 5, 7, 24, 100)] == [24, 1, 3, 6, 8, 24, 24]
    assert count(23, 3) == 23  # a prime tooth count collides with all


def test_subset_model_collides_evenly_spaced_teeth_with_scaled_springs():
    full, sub = compile_model(FULL), compile_model(SUBSET)
    n = FULL.teeth.tooth_count
    sleeve = [i for i in range(sub.ngeom) if sub.geom_bodyid[i] == sub.body("sleeve").id
              and sub.geom_type[i] == mujoco.mjtGeom.mjGEOM_MESH]
    colliding = [mujoco.mj_id2name(sub, mujoco.mjtObj.mjOBJ_GEOM, i) for i in sleeve if sub.geom_contype[i]]
    assert colliding == ["sleeve_tooth00", "sleeve_tooth08", "sleeve_tooth16"]
    assert sub.ngeom == full.ngeom  # the others are still drawn
    assert sub.npair == 2 * 3 * n
    share = n / 3
    roof = sub.geom("ring2_tooth00_roof").id
    np.testing.assert_allclose(sub.geom_solref[roof], share * full.geom_solref[roof], rtol=1e-12)
    np.testing.assert_allclose(sub.pair_solref[0], share * full.pair_solref[0], rtol=1e-12)
    np.testing.assert_allclose(sub.pair_solreffriction[0], share * full.pair_solreffriction[0], rtol=1e-12)


@pytest.mark.parametrize("check", [
    lambda p: contact_checks.axial_impact(p)[0],
    lambda p: contact_checks.axial_load(p, 80.0, duration_s=0.01)[0],
    lambda p: contact_checks.flank_impact(p)[0],
    lambda p: contact_checks.chamfer_slide(p, duration_s=0.01)[3],
], ids=["tip impact peak", "tip land penetration", "flank impact peak", "chamfer slide force"])
def test_summed_contact_force_does_not_depend_on_the_contact_count(check):
    # Each contact is an independent spring (penalty limit) and every tooth pair touches alike; what is left is the
    # limit's coupling of parallel contacts, of the order d·N (2.4e-3 at the defaults; measured ≤ 3e-3).
    assert check(SUBSET) == pytest.approx(check(FULL), rel=5e-3)


def test_conventional_shift_metrics_equal_the_full_models():
    # A clashing conventional shift: the impact peaks (sensitive to the contact instant) within 3 %, the rest tight.
    kw = dict(trace_sim=None, nthread=1, output_speed_rad_per_s=[120.0], road_load_n_m=[30.0])
    full, sub = (run_shift(p, "conventional", [0.05], **kw).metrics for p in (FULL, SUBSET))
    assert full.clash_events[0] > 0 and sub.clash_events[0] == full.clash_events[0]
    for name, rel in (("peak_axial_force_n", 0.03), ("peak_circumferential_torque_n_m", 0.03),
                      ("final_teeth_torque_n_m", 1e-3), ("shift_time_s", 1e-9), ("engagement_time_s", 1e-9)):
        assert getattr(sub, name)[0] == pytest.approx(getattr(full, name)[0], rel=rel), name
