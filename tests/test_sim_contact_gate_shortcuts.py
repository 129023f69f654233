"""The contact gate's shortcuts (a ring no simulation reaches axially is not looked at; verify checks the angles
only of the simulations that came axially near): the same decisions as the full test of every ring."""

import numpy as np
import pytest

from nsamt_mj import geometry
from nsamt_mj.model import compile_model
from nsamt_mj.params import Params
from nsamt_mj.sim import CONTACT_GATE_GUARD_M, CONTACT_GATE_GUARD_RAD, CONTACT_GATE_REACH, ClosedLoop

P = Params().replace(simulation={"colliding_sleeve_teeth": 3, "contact_gate": True})
LOOP = ClosedLoop(compile_model(P), P, 1)
GATE = LOOP.contact_gate


def _full_free(qpos, qvel=None, reach_s=0.0, qacc=None):
    """Both rings tested for every simulation: the gate's definition."""
    q, v = GATE.index.qpos, GATE.index.qvel
    x, theta = qpos[..., q["sleeve"]], qpos[..., q["output_shaft"]]
    axial_m, angle_rad = GATE.tips_m, GATE.half_window_rad
    acc = None if qvel is None else (np.zeros_like(qvel) if qacc is None else qacc)

    def reach(dof, dof_acc):
        return CONTACT_GATE_REACH * (reach_s * np.abs(dof) + 0.5 * reach_s**2 * np.abs(dof_acc))

    if qvel is not None:
        axial_m = axial_m - CONTACT_GATE_GUARD_M - reach(qvel[..., v["sleeve"]], acc[..., v["sleeve"]])
        angle_rad = angle_rad - CONTACT_GATE_GUARD_RAD
    free = np.ones(x.shape, bool)
    for ring, side in ((1, -1.0), (2, 1.0)):
        lim = angle_rad
        if qvel is not None:
            o, r = v["output_shaft"], v[f"ring{ring}"]
            lim = lim - reach(qvel[..., o] - qvel[..., r], acc[..., o] - acc[..., r])
        inside = np.abs(geometry.wrap_relative_angle(theta - qpos[..., q[f"ring{ring}"]], P.teeth)) < lim
        free &= (side * x < axial_m) | inside
    return free


def _states(rng, shape, spread_m):
    m = LOOP.model
    qpos = rng.normal(scale=0.05, size=(*shape, m.nq))
    qpos[..., GATE.index.qpos["sleeve"]] = rng.normal(scale=spread_m, size=shape)
    qvel = rng.normal(scale=2.0, size=(*shape, m.nv))
    qacc = rng.normal(scale=1e3, size=(*shape, m.nv))
    qvel[..., GATE.index.qvel["sleeve"]] *= 1e-2
    if rng.random() < 0.5:
        qacc[rng.random(shape) < 0.1] = np.nan  # unknown: never free
    return qpos, qvel, qacc


@pytest.mark.parametrize("spread", [0.2, 0.6, 1.0, 3.0])
def test_free_is_the_full_test_of_both_rings(spread):
    rng = np.random.default_rng(int(spread * 10))
    for _ in range(20):
        qpos, qvel, qacc = _states(rng, (16,), spread * GATE.tips_m)
        assert np.array_equal(GATE.free(qpos, qvel, reach_s=1e-3, qacc=qacc),
                              _full_free(qpos, qvel, 1e-3, qacc))
        assert np.array_equal(GATE.free(qpos), _full_free(qpos))


@pytest.mark.parametrize("spread", [0.3, 0.9, 2.0])
def test_verify_flags_the_gated_simulations_the_full_test_flags(spread):
    rng = np.random.default_rng(int(spread * 10) + 1)
    for _ in range(20):
        qpos, _, _ = _states(rng, (16, 50), spread * GATE.tips_m)
        qpos[rng.integers(16), rng.integers(50), rng.integers(LOOP.model.nq)] = np.nan
        gated = rng.random(16) < 0.6
        expected = gated & ~_full_free(qpos).all(axis=1)
        assert np.array_equal(GATE.verify(qpos, gated), expected)
