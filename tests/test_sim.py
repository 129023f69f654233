"""The batch closed loop: a failing simulation is frozen with its reason while the others run on."""

import numpy as np
import pytest

from nsamt_mj import geometry
from nsamt_mj.errors import ParameterError
from nsamt_mj.interfaces import Commands
from nsamt_mj.model import compile_model
from nsamt_mj.params import Params
from nsamt_mj.sim import ClosedLoop, TraceRecorder
from nsamt_mj.state import make_state

P = Params()
MODEL = compile_model(P)


class Push:
    """Constant shift voltage; simulation ``bad`` gets a NaN control from ``t_bad`` on."""

    def __init__(self, nsim: int, bad: int, t_bad: float) -> None:
        self.nsim, self.bad, self.t_bad = nsim, bad, t_bad
        self.done = np.zeros(nsim, bool)

    def step(self, meas):
        u = np.full(self.nsim, 6.0)
        if meas.time_s[0] >= self.t_bad:
            u[self.bad] = np.nan
        z = np.zeros(self.nsim)
        return Commands(u, z, z, z, {"u": u})


def test_a_failing_simulation_is_frozen_with_its_reason_and_the_others_run_on():
    loop = ClosedLoop(MODEL, P, 3)
    init = make_state(MODEL, P, sleeve_position_m=-geometry.axial_layout(P.teeth).engaged_m,
                      output_speed_rad_per_s=0.0, motor_speed_rad_per_s=0.0, nsim=3)
    good, bad = TraceRecorder(loop, 0), TraceRecorder(loop, 1)
    result = loop.run(Push(3, bad=1, t_bad=0.005), init, 0.02, [good, bad])
    assert result.failed.tolist() == [False, True, False]
    assert "MuJoCo" in result.failure_reason[1] and "t = 0.005" in result.failure_reason[1]
    assert result.failure_reason[0] == result.failure_reason[2] == ""
    assert result.end_time_s[1] == pytest.approx(0.005)
    assert good.trace().nstep == result.steps  # the others finished
    assert bad.trace().nstep < good.trace().nstep
    assert np.all(np.isfinite(good.trace()["sleeve_position_m"]))


def test_bad_inputs_are_rejected():
    loop = ClosedLoop(MODEL, P, 2)
    init = make_state(MODEL, P, sleeve_position_m=0.0, output_speed_rad_per_s=0.0, motor_speed_rad_per_s=0.0,
                      nsim=3)
    with pytest.raises(ParameterError, match="3 simulations"):
        loop.run(Push(2, 0, 1.0), init, 0.01)
    with pytest.raises(ParameterError, match="nsim"):
        ClosedLoop(MODEL, P, 0)
    with pytest.raises(ParameterError, match="valid range"):
        TraceRecorder(loop, 2)
