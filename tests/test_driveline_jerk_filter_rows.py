"""The jerk filter on a subset of its rows, through scipy's C loop: the numbers of lfilter on the whole batch."""

import numpy as np
import pytest
from scipy.signal import lfilter

from nsamt_mj import driveline
from nsamt_mj.driveline import JerkFilter


class LfilterJerkFilter(JerkFilter):
    """The reference: every row filtered by scipy's lfilter, the rows not active keeping their state."""

    def step(self, acceleration, active=None):
        acc = np.asarray(acceleration, float)
        act = np.ones(len(acc), bool) if active is None else np.asarray(active, bool)
        first = act & ~self._started
        for zi, rest in zip(self._zi, self._rest, strict=True):
            zi[first] = acc[first, :1] * rest
        self._started |= act
        out = []
        for zi, num in zip(self._zi, self._num, strict=True):
            y, zf = lfilter(num, self._den, acc, axis=1, zi=zi)
            zi[act] = zf[act]
            out.append(y)
        return out[0], out[1]


def _blocks(seed: int, nsim: int = 7, nblocks: int = 8):
    rng = np.random.default_rng(seed)
    for k in range(nblocks):
        rows = np.flatnonzero(rng.random(nsim) < 0.7) if k % 3 else np.arange(nsim)
        yield rows, rng.normal(scale=3.0, size=(nsim, 50)) + k


@pytest.mark.parametrize("direct", [True, False])
def test_filtering_some_rows_is_filtering_all_with_the_others_paused(monkeypatch, direct):
    if not direct:
        monkeypatch.setattr(driveline, "_linear_filter", None)
    whole, some, masked = LfilterJerkFilter(7, 2e-5), JerkFilter(7, 2e-5), JerkFilter(7, 2e-5)
    for rows, block in _blocks(4):
        active = np.zeros(7, bool)
        active[rows] = True
        acc, jerk = whole.step(block, active)
        sel = slice(None) if len(rows) == 7 else rows
        acc_rows, jerk_rows = some.step_rows(block[sel], sel)
        assert acc_rows.tobytes() == acc[rows].tobytes() and jerk_rows.tobytes() == jerk[rows].tobytes()
        acc_all, jerk_all = masked.step(block, active)
        assert acc_all[rows].tobytes() == acc[rows].tobytes() and jerk_all[rows].tobytes() == jerk[rows].tobytes()
        assert np.isnan(acc_all[~active]).all() and np.isnan(jerk_all[~active]).all()
    for a, b, c in zip(whole._zi, some._zi, masked._zi, strict=True):
        assert a.tobytes() == b.tobytes() == c.tobytes()


def test_a_c_loop_taking_other_arguments_falls_back_to_lfilter(monkeypatch):
    def other(*args):
        raise TypeError("takes 4 arguments")

    reference = LfilterJerkFilter(3, 2e-5)
    monkeypatch.setattr(driveline, "_linear_filter", other)
    filt = JerkFilter(3, 2e-5)
    block = np.random.default_rng(1).normal(size=(3, 50))
    acc, jerk = filt.step_rows(block, slice(None))
    ref_acc, ref_jerk = reference.step(block)
    assert driveline._linear_filter is None
    assert acc.tobytes() == ref_acc.tobytes() and jerk.tobytes() == ref_jerk.tobytes()
