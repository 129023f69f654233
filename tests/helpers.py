"""Helpers shared by several test files: the experiment scripts as modules, and the obvious interpolation the sensor
models' fast history is checked against."""

from __future__ import annotations

import importlib.util
from pathlib import Path
from types import ModuleType

import numpy as np

EXPERIMENTS = Path(__file__).resolve().parents[1] / "experiments"


def load_experiment(name: str) -> ModuleType:
    """``experiments/<name>.py`` imported as a module (the scripts are not a package)."""
    spec = importlib.util.spec_from_file_location(name, EXPERIMENTS / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def interpolate_held(times: np.ndarray, values: np.ndarray, t: float) -> np.ndarray:
    """``values`` (..., n) sampled at ``times`` (n,) (ascending) at the time ``t``: linear between the last sample at
    or before ``t`` and the next one (that sample where the two share a time), the first sample before them all and
    the last after them all."""
    j = int(np.searchsorted(times, t, side="right"))
    if j == 0:
        return values[..., 0]
    if j == len(times):
        return values[..., -1]
    t0, t1 = times[j - 1], times[j]
    w = 0.0 if t1 <= t0 else (t - t0) / (t1 - t0)
    return values[..., j - 1] + w * (values[..., j] - values[..., j - 1])
