"""The jerk filter on a subset of its rows, through scipy's C loop: the numbers of lfilter on the whole batch."""

import numpy as np
import pytest

from nsamt_mj import driveline
from nsamt_mj.driveline import JerkFilter


def _blocks(seed: int, nsim: int = 7, nblocks: int = 8):
    rng = np.random.default_rng(seed)
    for k in range(nblocks):
        rows = np.flatnonzero(rng.random(nsim) < 0.7) if k % 3 else np.arange(nsim)
        yield rows, rng.normal(scale=3.0, size=(nsim, 50)) + k


@pytest.mark.parametrize("direct", [True, False])
def test_filtering_some_rows_is_filtering_all_with_the_others_paused(monkeypatch, direct):
    if not direct:
        monkeypatch.setattr(driveline, "_linear_filter", None)
    whole, some = JerkFilter(7, 2e-5), JerkFilter(7, 2e-5)
    for rows, block in _blocks(4):
        active = np.zeros(7, bool)
        active[rows] = True
        acc, jerk = whole.step(block, active)
        sel = slice(None) if len(rows) == 7 else rows
        acc_rows, jerk_rows = some.step_rows(block[sel], sel)
        assert acc_rows.tobytes() == acc[rows].tobytes() and jerk_rows.tobytes() == jerk[rows].tobytes()
    for a, b in zip(whole._zi, some._zi, strict=True):
        assert a.tobytes() == b.tobytes()


def test_a_c_loop_taking_other_arguments_falls_back_to_lfilter(monkeypatch):
    def other(*args):
        raise TypeError("takes 4 arguments")

    reference = JerkFilter(3, 2e-5)
    monkeypatch.setattr(driveline, "_linear_filter", other)
    filt = JerkFilter(3, 2e-5)
    block = np.random.default_rng(1).normal(size=(3, 50))
    acc, jerk = filt.step_rows(block, slice(None))
    ref_acc, ref_jerk = reference.step(block)
    assert driveline._linear_filter is None
    assert acc.tobytes() == ref_acc.tobytes() and jerk.tobytes() == ref_jerk.tobytes()
