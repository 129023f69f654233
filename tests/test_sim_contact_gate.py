"""The contact gate: collision detection off while no tooth can touch changes no step, and a gate that would pass
over a contact is reported, never silent."""

import numpy as np
import pytest

from nsamt_mj import geometry
from nsamt_mj.interfaces import Commands
from nsamt_mj.model import compile_model
from nsamt_mj.params import Params
from nsamt_mj.shift import run_shift
from nsamt_mj.sim import ClosedLoop, ContactGate, TraceRecorder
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

    def careless(self, qpos, qvel=None, *, reach_s=0.0):  # gates every tick; the check stays honest
        return np.ones(qpos.shape[:-1], bool) if qvel is not None else real(self, qpos)

    monkeypatch.setattr(ContactGate, "free", careless)
    _, result, _ = _run(True)
    assert result.failed[2] and "contact gate" in result.failure_reason[2]
    assert result.failed[3]  # engaged under load from the start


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
