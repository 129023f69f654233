"""The contact gate: collision detection off while no tooth can touch changes no step, and a gate that would pass
over a contact is reported, never silent."""

import numpy as np
import pytest

from nsamt_mj import geometry
from nsamt_mj.interfaces import Commands
from nsamt_mj.model import Index, compile_model
from nsamt_mj.params import Params
from nsamt_mj.shift import run_shift
from nsamt_mj.sim import CONTACT_GATE_GUARD_M, ClosedLoop, ContactGate, TraceRecorder
from nsamt_mj.state import make_state

P = Params().replace(simulation={"colliding_sleeve_teeth": 3, "contact_gate": True})
MODEL = compile_model(P)
LAYOUT = geometry.axial_layout(P.teeth)
HALF = geometry.engagement_half_window_rad(P.teeth)


class Push:
    """The shift motor at a constant voltage per simulation, the drive motor at a constant torque."""

    def __init__(self, volts, torque=0.0) -> None:
        self.volts = np.asarray(volts, float)
        self.torque = np.broadcast_to(np.asarray(torque, float), self.volts.shape)
        self.done = np.zeros(len(self.volts), bool)

    def step(self, meas):
        return Commands(self.volts.copy(), self.torque.copy(), {})


def _states(n_rel):
    """From neutral towards ring 2: aligned (passes inside the gaps), at the window's edge, head-on (clash), and
    engaged in ring 1 under drive torque."""
    return make_state(MODEL, P, sleeve_position_m=[0.0, 0.0, 0.0, -LAYOUT.engaged_m],
                      output_speed_rad_per_s=[80.0, 80.0, 80.0, 80.0],
                      motor_speed_rad_per_s=[80.0 * P.driveline.gear1_ratio] * 4,
                      relative_angle_ring2_rad=n_rel, drive_torque_n_m=[0.0, 0.0, 0.0, 40.0], nsim=4)


def _run(gate: bool, monkeypatch=None):
    loop = ClosedLoop(MODEL, P, 4, contact_gate=gate)
    tracers = [TraceRecorder(loop, i) for i in range(4)]
    init = _states([0.0, 0.9 * HALF, geometry.pitch_rad(P.teeth) / 2, 0.0])
    result = loop.run(Push([8.0, 8.0, 8.0, 0.0], [0.0, 0.0, 0.0, 40.0]), init, 0.06, tracers)
    return loop, result, [t.trace() for t in tracers]


def test_gated_steps_are_the_steps_with_detection_on_bit_for_bit():
    gated_loop, gated, traces = _run(True)
    _, plain, reference = _run(False)
    assert not gated.failed.any() and not plain.failed.any()
    for tr, ref in zip(traces, reference, strict=True):
        assert tr.nstep == ref.nstep
        for name in ref.columns:
            np.testing.assert_array_equal(tr[name], ref[name], err_msg=name)
    # Some teeth did touch (the head-on push and the loaded flanks), and the gate still took a share of the steps.
    assert traces[2]["axial_force_ring2_n"].max() > 100.0
    assert np.abs(traces[3]["circumferential_torque_ring1_n_m"]).max() > 50.0
    assert 0 < gated_loop.gated_steps < 4 * plain.steps


def test_a_gate_that_would_pass_over_a_contact_fails_the_simulation(monkeypatch):
    real = ContactGate.free

    def careless(self, qpos, qvel=None, *, reach_s=0.0, qacc=None):  # gates every tick; the check stays honest
        return np.ones(qpos.shape[:-1], bool) if qvel is not None else real(self, qpos)

    monkeypatch.setattr(ContactGate, "free", careless)
    _, result, _ = _run(True)
    assert result.failed[2] and "contact gate" in result.failure_reason[2]
    assert result.failed[3]  # engaged under load from the start


def test_an_accelerating_sleeve_is_not_gated():
    """A sleeve at rest in front of the tips moves by its acceleration alone (against a compressed fork, or thrown
    back off a tooth): the gate counts |a|·T²/2 of travel, and an unknown acceleration (NaN) is never free."""
    tick = P.simulation.timestep_s * P.simulation.substeps
    init = _states([0.0, 0.9 * HALF, geometry.pitch_rad(P.teeth) / 2, 0.0])
    gate = ContactGate(MODEL, P, Index.of(MODEL))
    qpos, qvel = init.qpos[2].copy(), np.zeros(MODEL.nv)  # head-on, outside the window, at rest
    qpos[Index.of(MODEL).qpos["sleeve"]] = gate.tips_m - 2 * CONTACT_GATE_GUARD_M
    acc = np.zeros(MODEL.nv)
    assert gate.free(qpos, qvel, reach_s=tick, qacc=acc)
    # 800 m/s² (500 N of fork on the 0.6 kg sleeve) covers 0.4 mm in a tick: within reach.
    acc[Index.of(MODEL).qvel["sleeve"]] = 800.0
    assert not gate.free(qpos, qvel, reach_s=tick, qacc=acc)
    assert gate.free(qpos, qvel, reach_s=tick)  # the speed alone would have let it pass
    assert not gate.free(qpos, qvel, reach_s=tick, qacc=np.full(MODEL.nv, np.nan))


def test_a_ratcheting_blind_push_is_the_same_with_and_without_the_gate():
    """A blind push at 36 rad/s of speed difference ratchets the ring and throws the sleeve back off the teeth; the
    gate used to miss the fork's acceleration pushing it in again and failed the shift (a study's sample)."""
    p = Params().replace(teeth={"tooth_count": 18, "sleeve_tooth_width_m": 0.0024},
                         drive_motor={"torque_limit_n_m": 60.0},
                         shift={"conventional_speed_threshold_rad_per_s": 1000.0},
                         simulation={"colliding_sleeve_teeth": 1, "visual_geoms": False})
    runs = [run_shift(p.replace(simulation={"contact_gate": gate}), "conventional", [0.11611471228083921],
                      output_speed_rad_per_s=[150.9958961662297], road_load_n_m=[57.78114840745604],
                      trace_sim=None, sim_ids=[49], nthread=1) for gate in (True, False)]
    on, off = (r.metrics for r in runs)
    assert not on.failed[0], on.failure_reason[0]
    assert on.clash_events[0] >= 2 and on.engaged[0]
    for name in ("peak_axial_force_n", "peak_circumferential_torque_n_m", "clash_events", "engagement_time_s"):
        np.testing.assert_array_equal(getattr(on, name), getattr(off, name), err_msg=name)


def test_the_gate_applies_only_to_a_model_whose_only_contacts_are_teeth():
    import mujoco

    assert ContactGate.applies_to(MODEL)
    other = mujoco.MjModel.from_xml_string("<mujoco><worldbody><geom size='1'/></worldbody></mujoco>")
    assert not ContactGate.applies_to(other)


@pytest.mark.parametrize("strategy", ["conventional", "active"])
def test_a_shift_is_the_same_with_and_without_the_gate(strategy):
    angles = [0.02, -0.11]
    off = run_shift(P.replace(simulation={"contact_gate": False}), strategy, angles, trace_sim=1)
    on = run_shift(P, strategy, angles, trace_sim=1)
    for name in ("peak_axial_force_n", "peak_circumferential_torque_n_m", "shift_time_s", "peak_jerk_m_per_s3",
                 "tips_delta_theta_rad", "clash_events"):
        np.testing.assert_array_equal(getattr(on.metrics, name), getattr(off.metrics, name), err_msg=name)
    np.testing.assert_array_equal(on.trace["sleeve_position_m"], off.trace["sleeve_position_m"])
