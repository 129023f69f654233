"""Rerun recordings of the simulations: the 3D gearbox, contact forces and the control signals at every physics step.

- :mod:`~nsamt_mj.rerun.entities`: entity paths and the time series (the names everything else shares);
- :mod:`~nsamt_mj.rerun.scene`: the static scene, logged once, and the default blueprint;
- :mod:`~nsamt_mj.rerun.columns`: per-step data sent as whole columns (an observer of the closed loop, or a trace);
- :mod:`~nsamt_mj.rerun.sinks`: Rerun's command-line flags and where the recordings go.
"""

from nsamt_mj.rerun.columns import ColumnLogger, RerunObserver, log_trace
from nsamt_mj.rerun.entities import ARROW_SCALE_M_PER_N, BODIES, PER_STEP_ENTITIES, SERIES, Series
from nsamt_mj.rerun.scene import default_blueprint, log_static
from nsamt_mj.rerun.sinks import APPLICATION_ID, Recordings, Sink, add_rerun_args

__all__ = [
    "APPLICATION_ID", "ARROW_SCALE_M_PER_N", "BODIES", "PER_STEP_ENTITIES", "SERIES", "ColumnLogger", "Recordings",
    "RerunObserver", "Series", "Sink", "add_rerun_args", "default_blueprint", "log_static", "log_trace",
]
