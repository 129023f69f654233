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
        return Commands(u, np.zeros(self.nsim), {"u": u})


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


class Log(Push):
    """Push, keeping every tick's measurements."""

    def __init__(self, nsim: int) -> None:
        super().__init__(nsim, bad=-1, t_bad=np.inf)
        self.meas = []

    def step(self, meas):
        self.meas.append(meas)
        return super().step(meas)


def test_the_controller_reads_the_sensors_at_the_state_after_each_tick():
    """Measurements come from sensordata (not qpos), and equal the state the tick ended in; no truth field."""
    loop = ClosedLoop(MODEL, P, 2)
    init = make_state(MODEL, P, sleeve_position_m=0.0, output_speed_rad_per_s=[50.0, 80.0],
                      motor_speed_rad_per_s=[100.0, 120.0], drive_torque_n_m=[10.0, -5.0], nsim=2)
    ctrl, tracer = Log(2), TraceRecorder(loop, 1)
    loop.run(ctrl, init, 0.005, [tracer])
    idx = loop.index
    for meas, chunk in zip(ctrl.meas[1:], tracer.raw_chunks(), strict=False):  # tick k's last step → tick k+1
        qpos, qvel, act = chunk["qpos"][-1], chunk["qvel"][-1], chunk["act"][-1]
        assert meas.shift_shaft_angle_rad[1] == qpos[idx.qpos["shift_shaft"]]
        assert meas.shift_shaft_speed_rad_per_s[1] == qvel[idx.qvel["shift_shaft"]]
        assert meas.motor_angle_rad[1] == qpos[idx.qpos["drive_motor"]]
        assert meas.motor_speed_rad_per_s[1] == qvel[idx.qvel["drive_motor"]]
        assert meas.output_angle_rad[1] == qpos[idx.qpos["output_shaft"]]
        assert meas.output_speed_rad_per_s[1] == qvel[idx.qvel["output_shaft"]]
        assert meas.drive_torque_n_m[1] == act[idx.act["drive_motor"]]
        # dcmotor's force uses the current one physics step ahead (actearly): the sensor leads by that step.
        assert meas.shift_motor_current_a[1] == pytest.approx(act[idx.act["shift_motor"]], rel=0.05)
    assert not hasattr(ctrl.meas[0], "sleeve_position_m")


def test_recorded_body_poses_are_mujocos_at_the_start_of_each_step():
    import mujoco

    loop = ClosedLoop(MODEL, P, 1)
    init = make_state(MODEL, P, sleeve_position_m=-0.5e-3, output_speed_rad_per_s=30.0,
                      motor_speed_rad_per_s=60.0, relative_angle_ring2_rad=0.1)
    tracer = TraceRecorder(loop, 0)
    loop.run(Push(1, bad=-1, t_bad=np.inf), init, 0.002, [tracer])
    raw = tracer.raw_chunks()
    qpos = np.concatenate([c["qpos"] for c in raw])
    tr = tracer.trace()
    data = mujoco.MjData(MODEL)
    for k in (1, 37, len(qpos) - 1):
        data.qpos[:] = qpos[k - 1]
        mujoco.mj_kinematics(MODEL, data)
        np.testing.assert_allclose(tr["body_position_m"][k], data.xpos, atol=1e-15)
        np.testing.assert_allclose(tr["body_quaternion_wxyz"][k], data.xquat, atol=1e-15)


class ThroughBatchRollout(ClosedLoop):
    """The loop with every tick through ``Batch.rollout`` (its public wrapper: the reference)."""

    def _rollout(self, ids, out):
        return self.batch.rollout(self.substeps, record=self.recorded, ids=ids, out=out)


class CountedCalls:
    """A batch's C object (``Batch._b``) that counts its rollout calls."""

    def __init__(self, inner):
        self._inner, self.rollouts = inner, 0

    def rollout(self, *args):
        self.rollouts += 1
        return self._inner.rollout(*args)

    def __getattr__(self, name):
        return getattr(self._inner, name)


def _counted_run(cls, init):
    """Runs ``cls`` for 10 ticks with two tracers: the records, and how many ticks went through ``Batch.rollout``
    and how many straight to its C call."""
    loop = cls(MODEL, P, 2)
    c_calls, public, public_rollout = CountedCalls(loop.batch._b), [0], loop.batch.rollout

    def counted_public(*args, **kwargs):
        public[0] += 1
        return public_rollout(*args, **kwargs)

    loop.batch._b, loop.batch.rollout = c_calls, counted_public
    tracers = [TraceRecorder(loop, i) for i in range(2)]
    loop.run(Push(2, bad=-1, t_bad=np.inf), init, 0.01, tracers)
    return [c for t in tracers for c in t.raw_chunks()], public[0], c_calls.rollouts - public[0]


def test_the_loops_rollout_records_what_batch_rollout_records(monkeypatch):
    """After its first tick the loop calls the batch's C rollout directly: the same records, bit for bit, as the
    loop whose every tick goes through ``Batch.rollout``."""
    import nsamt_mj.sim as sim_mod

    monkeypatch.setattr(sim_mod, "_DIRECT_ROLLOUT", [True])
    init = make_state(MODEL, P, sleeve_position_m=-0.5e-3, output_speed_rad_per_s=[30.0, 60.0],
                      motor_speed_rad_per_s=[60.0, 90.0], nsim=2)
    ours, public, direct = _counted_run(ClosedLoop, init)
    assert (public, direct) == (1, 9)  # the first tick through the wrapper, the other nine straight to C
    reference, public, direct = _counted_run(ThroughBatchRollout, init)
    assert (public, direct) == (10, 0)
    assert sim_mod._DIRECT_ROLLOUT == [True]
    assert len(ours) == len(reference) == 20
    for a, b in zip(ours, reference, strict=True):
        assert a.keys() == b.keys()
        for k in a:
            assert a[k].dtype == b[k].dtype and a[k].shape == b[k].shape and a[k].tobytes() == b[k].tobytes(), k


def test_a_mujoco_whose_batch_internals_differ_takes_the_public_rollout(monkeypatch):
    """The direct C call is an optimisation on MuJoCo's private batch API: where that is not there the loop falls
    back to ``Batch.rollout`` and records the same, bit for bit."""
    import nsamt_mj.sim as sim_mod

    class PublicOnly:
        """A batch without the private names the direct call uses."""

        def __init__(self, batch):
            self._batch = batch

        def __getattr__(self, name):
            if name in ("_b", "_check"):
                raise AttributeError(name)
            return getattr(self._batch, name)

    monkeypatch.setattr(sim_mod, "_DIRECT_ROLLOUT", [True])
    init = make_state(MODEL, P, sleeve_position_m=-0.5e-3, output_speed_rad_per_s=[30.0, 60.0],
                      motor_speed_rad_per_s=[60.0, 90.0], nsim=2)
    chunks = []
    for public_only in (False, True):
        loop = ClosedLoop(MODEL, P, 2)
        if public_only:
            loop.batch = PublicOnly(loop.batch)
        tracers = [TraceRecorder(loop, i) for i in range(2)]
        loop.run(Push(2, bad=-1, t_bad=np.inf), init, 0.01, tracers)
        chunks.append([c for t in tracers for c in t.raw_chunks()])
    assert sim_mod._DIRECT_ROLLOUT == [False]
    assert len(chunks[0]) == len(chunks[1]) == 20
    for ours, reference in zip(*chunks, strict=True):
        assert all(np.array_equal(ours[k], reference[k]) for k in ours)


def test_a_batch_of_one_fails_with_its_reason():
    loop = ClosedLoop(MODEL, P, 1)
    init = make_state(MODEL, P, sleeve_position_m=0.0, output_speed_rad_per_s=0.0, motor_speed_rad_per_s=0.0)
    result = loop.run(Push(1, bad=0, t_bad=0.005), init, 0.02)
    assert result.failed.tolist() == [True]
    assert "MuJoCo" in result.failure_reason[0] and "t = 0.005" in result.failure_reason[0]
    assert result.end_time_s[0] == pytest.approx(0.005)
