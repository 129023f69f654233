"""The plant's per-step log of a real-time run: only the columns the comparison with the offline run needs, written
into arrays allocated once, so a tick costs a few copies instead of the offline trace's full records.

The columns are named and computed as :class:`~nsamt_mj.sim.TraceRecorder`'s (:func:`~nsamt_mj.sim.trace_columns`),
so the two can be compared column by column (tested bit for bit on the same run).
"""

from __future__ import annotations

import operator

import numpy as np

from nsamt_mj.driveline import sleeve_travel_m
from nsamt_mj.hil.protocol import SIGNALS
from nsamt_mj.interfaces import TickRecord
from nsamt_mj.model import Index
from nsamt_mj.sim import REFERENCE_SIGNALS, reference_between_ticks

COLUMNS = ("time_s", "sleeve_position_m", "sleeve_travel_sensor_m", "shift_shaft_position_rad",
           "shift_shaft_velocity_rad_per_s", "sleeve_velocity_m_per_s", "shift_voltage_v", "shift_current_a",
           "drive_torque_demand_n_m", "drive_torque_n_m", "drive_motor_velocity_rad_per_s",
           "output_shaft_velocity_rad_per_s", "road_load_n_m", "sleeve_disturbance_n", "signal/sleeve_reference_m")
"""The columns of :meth:`StepLog.columns` (where the run has them: the reference only where it was sent)."""

_QPOS = {"sleeve_position_m": "sleeve", "shift_shaft_position_rad": "shift_shaft"}
_QVEL = {"shift_shaft_velocity_rad_per_s": "shift_shaft", "sleeve_velocity_m_per_s": "sleeve",
         "drive_motor_velocity_rad_per_s": "drive_motor", "output_shaft_velocity_rad_per_s": "output_shaft"}
_CTRL = {"shift_voltage_v": "shift_motor", "drive_torque_demand_n_m": "drive_motor", "road_load_n_m": "road_load",
         "sleeve_disturbance_n": "sleeve_disturbance"}
_ACT = {"shift_current_a": "shift_motor", "drive_torque_n_m": "drive_motor"}
_record_fields = operator.attrgetter("qpos", "qvel", "ctrl", "act")
"""The record fields the log gathers from, in the order of ``StepLog._fields``."""


class StepLog:
    """Observer of simulation 0 of a closed loop keeping the :data:`COLUMNS` of every physics step.

    The tick signals of :data:`~nsamt_mj.hil.protocol.SIGNALS` come either with the record (offline) or later,
    per tick, through :meth:`set_signals` (the real-time plant: a command's signals arrive a tick after its state).

    Args:
      index: the model's addresses.
      finger_length_m: the shift finger's length L (``sleeve_travel_sensor_m`` = L·θ_s) [m].
      nticks: ticks to keep room for (the run's length).
      substeps: physics steps per tick.
    """

    def __init__(self, index: Index, *, finger_length_m: float, nticks: int, substeps: int) -> None:
        self.finger_length_m = finger_length_m
        self.substeps = substeps
        self.ticks = 0

        def columns(n: int) -> np.ndarray:
            # Written here, so that every page is touched before the run: np.zeros maps a large array lazily, and
            # the first write to each page during the run would take a page fault (≈ 10 µs a tick in all).
            return np.full((nticks, substeps, n), 0.0)

        self._time = np.full((nticks, substeps), 0.0)
        # Per record field: the log's column names, their addresses in the field, and a (nticks, substeps, n) log
        # of them, written with one gather a tick (into the log: ``take`` with ``out``; the addresses are valid, so
        # "clip" never clips and saves the buffered copy of "raise").
        self._fields = [(names, np.array([addr[key] for key in keys], np.intp), columns(len(names)))
                        for names, keys, addr in ((tuple(_QPOS), _QPOS.values(), index.qpos),
                                                  (tuple(_QVEL), _QVEL.values(), index.qvel),
                                                  (tuple(_CTRL), _CTRL.values(), index.ctrl),
                                                  (tuple(_ACT), _ACT.values(), index.act))]
        self._signals = np.full((nticks, len(SIGNALS)), np.nan)
        self._has_signal = np.zeros(len(SIGNALS), bool)

    def on_tick(self, record: TickRecord) -> None:
        if not record.active[0]:
            return
        k = self.ticks
        self._time[k] = record.time_s
        for source, (_, addresses, out) in zip(_record_fields(record), self._fields, strict=True):
            source[0].take(addresses, 1, out[k], "clip")
        if record.commands.signals:
            self.set_signals(k, {n: float(np.asarray(v).reshape(-1)[0]) for n, v in record.commands.signals.items()})
        self.ticks += 1

    def set_signals(self, tick: int, signals: dict[str, float]) -> None:
        """The controller's logged signals for tick ``tick`` (names outside :data:`SIGNALS` are not kept)."""
        for i, name in enumerate(SIGNALS):
            if name in signals:
                self._signals[tick, i] = signals[name]
                self._has_signal[i] = True

    def columns(self) -> dict[str, np.ndarray]:
        """The logged steps as named per-step columns (nstep,), with the signals as ``signal/<name>``."""
        n = self.ticks
        cols = {"time_s": self._time[:n].reshape(-1)}
        for names, _, out in self._fields:
            cols |= {c: out[:n, :, j].reshape(-1) for j, c in enumerate(names)}
        cols["sleeve_travel_sensor_m"] = sleeve_travel_m(self.finger_length_m, cols["shift_shaft_position_rad"])
        for i, name in enumerate(SIGNALS):
            if self._has_signal[i]:
                cols[f"signal/{name}"] = np.repeat(self._signals[:n, i], self.substeps)
        if all(f"signal/{name}" in cols for name in REFERENCE_SIGNALS):
            t = self._time[:n]
            # The tick's start as TraceRecorder takes it: its first step's time less one step.
            start = t[:, :1] - (t[:, 1:2] - t[:, :1] if self.substeps > 1 else 0.0)
            tau = (t - start).reshape(-1)
            cols["signal/sleeve_reference_m"] = reference_between_ticks(
                *(cols[f"signal/{name}"] for name in REFERENCE_SIGNALS), tau)
        return cols
