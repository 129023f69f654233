"""A single simulation's sensor models (the real-time plant's, the single shift's) read exactly what the same
simulation reads in a batch, over many ticks: a batch's shape changes no bit."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from nsamt_mj.errors import ParameterError
from nsamt_mj.params import Params
from nsamt_mj.sensor_models import TICK_NOISE_BLOCK, SensorModels, StepAngles, Truth

P = Params()
DT, S, T = P.simulation.timestep_s, P.simulation.substeps, P.simulation.control_period_s


def _readings(nsim: int, sim_ids: np.ndarray, ticks: int, *, ahead: int | None = None) -> list:
    """Speeds that pass tone-wheel edges, a varying torque and shift angle, through the default (realistic) models
    (``ahead``: their noise of that many ticks drawn before the first read)."""
    w = 40.0 + 30.0 * sim_ids.astype(float)
    sm = SensorModels(P, nsim, sim_ids=sim_ids)
    if ahead is not None:
        sm.draw_noise_ahead(ahead)

    def out_angle(t):
        return 0.013 + w[:, None] * t + 0.01 * np.sin(30.0 * t)

    def truth(t: float) -> Truth:
        return Truth(t, out_angle(np.array([t]))[:, 0], w.copy(), 2.5 * w * t, 2.5 * w, 0.02 * t + 0 * w,
                     30.0 + 5.0 * np.sin(7.0 * t) + 0 * w, np.full(nsim, 1.5))

    sm.reset(truth(0.0))
    out = []
    for k in range(ticks):
        out.append(sm.read(truth(k * T)))
        ts = k * T + DT * np.arange(S)
        sm.observe(StepAngles(ts, out_angle(ts), 2.5 * w[:, None] * ts, 30.0 + 5.0 * np.sin(7.0 * ts) + 0 * w[:, None]))
    return out


def test_a_single_simulation_reads_what_its_row_of_a_batch_reads():
    # A batch of 100 draws its noise 81 ticks at a time (NOISE_BLOCK_SAMPLES // 100), a single simulation 256
    # (TICK_NOISE_BLOCK).
    ids = np.arange(100)
    ticks = 2 * TICK_NOISE_BLOCK + 40
    batch = _readings(len(ids), ids, ticks)
    for row, sim_id in ((r, ids[r]) for r in (0, 3, 7, 99)):
        alone = _readings(1, np.array([sim_id]), ticks)
        for k, (a, b) in enumerate(zip(alone, batch, strict=True)):
            for f in dataclasses.fields(a):
                mine, theirs = getattr(a, f.name), getattr(b, f.name)
                if f.name == "time_s":
                    assert mine == theirs
                    continue
                theirs = np.asarray(theirs)[row]
                mine = np.asarray(mine)[0]
                if mine.ndim:  # tone-wheel edges: the batch pads its rows to the widest
                    theirs = theirs[:mine.shape[0]] if mine.shape[0] <= theirs.shape[0] else theirs
                    assert np.all(np.isnan(np.asarray(getattr(b, f.name))[row, mine.shape[0]:])), (k, f.name)
                np.testing.assert_array_equal(mine, theirs, err_msg=f"tick {k}, {f.name}, sim {sim_id}")


def test_noise_drawn_ahead_for_a_run_reads_the_same_bit_for_bit():
    # The real-time plant draws its run's noise before the first tick; shorter and longer than the run alike.
    ids = np.array([5])
    ticks = TICK_NOISE_BLOCK + 30
    want = _readings(1, ids, ticks)
    for ahead in (ticks, 40):
        got = _readings(1, ids, ticks, ahead=ahead)
        for k, (a, b) in enumerate(zip(got, want, strict=True)):
            for f in dataclasses.fields(a):
                np.testing.assert_array_equal(np.asarray(getattr(a, f.name)), np.asarray(getattr(b, f.name)),
                                              err_msg=f"ahead {ahead}, tick {k}, {f.name}")
    with pytest.raises(ParameterError, match="ticks = 0"):
        SensorModels(P, 1).draw_noise_ahead(0)
