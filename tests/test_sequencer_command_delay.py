"""A TCU whose commands act one tick after its samples (the real-time bench) and that knows it: it works at the
instant its commands will act (Tcu ``command_delay_ticks``), and the tips meet as aligned as without the delay."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nsamt_mj.controllers.sequencer import ShiftSequencer
from nsamt_mj.controllers.tcu import Tcu
from nsamt_mj.errors import ParameterError
from nsamt_mj.hil.job import HilJob, make_plant
from nsamt_mj.interfaces import Commands
from nsamt_mj.params import Params, controller_view

P = Params()
ANGLE_DEG = 7.5
"""The bench's worst of 0/2.5/5/7.5/10° with the delay unknown (|Δω| 2.7 rad/s at the tips, measured)."""


class _OneTickLate:
    """The TCU's commands act one tick after they are computed; the first tick holds the initial ones."""

    def __init__(self, tcu: Tcu, drive_torque_n_m: float) -> None:
        self.tcu = tcu
        self._held = (np.zeros(1), np.full(1, drive_torque_n_m))

    @property
    def done(self) -> np.ndarray:
        return self.tcu.done

    def step(self, readings) -> Commands:
        cmd = self.tcu.step(readings)
        (volt, torque), self._held = self._held, (cmd.shift_voltage_v.copy(), cmd.drive_torque_demand_n_m.copy())
        return Commands(shift_voltage_v=volt, drive_torque_demand_n_m=torque, signals=cmd.signals)


def _tips(known_ticks: int) -> tuple[float, float]:
    """|Δω| [rad/s] and |Δθ| [rad] when the tips meet (the plant's truth), commands one tick late."""
    job = HilJob("shift", strategy="active", direction="up", initial_angle_rad=math.radians(ANGLE_DEG))
    plant = make_plant(job, P)
    seq = ShiftSequencer(controller_view(P), 1, job.strategy, job.direction, job.law)
    tcu = Tcu.after_driving(seq, np.full(1, P.driveline.output_speed_rad_per_s), command_delay_ticks=known_ticks)
    plant.loop.run(_OneTickLate(tcu, plant.initial_drive_torque_n_m), plant.initial, plant.duration_s,
                   [plant.contact])
    m = plant.contact.result()
    assert np.isfinite(m.engaged_s[0]) and m.clash_events[0] == 0
    return abs(float(m.tips_delta_omega_rad_per_s[0])), abs(float(m.tips_delta_theta_rad[0]))


def test_a_tcu_that_knows_its_command_delay_meets_the_tips_aligned():
    omega_blind, theta_blind = _tips(0)
    omega, theta = _tips(1)
    assert omega_blind > 1.0  # the delay unknown: the plan ends one tick late
    assert omega < 0.3 and theta < math.radians(0.5)
    assert theta < theta_blind


@pytest.mark.parametrize("ticks", [-1, 1.5, True])
def test_the_command_delay_must_be_whole_ticks(ticks):
    seq = ShiftSequencer(controller_view(P), 1)
    with pytest.raises(ParameterError, match="command_delay_ticks"):
        Tcu.after_driving(seq, np.full(1, 100.0), command_delay_ticks=ticks)
