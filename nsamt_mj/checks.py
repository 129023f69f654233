"""Argument checks shared by the batch controllers: one error format for every array a user can pass."""

from __future__ import annotations

import numpy as np

from nsamt_mj.errors import ParameterError


def batch_array(name: str, value: object, shape: tuple[int, ...], *, copy: bool = False) -> np.ndarray:
    """``value`` as a finite float array of exactly ``shape``, or a ParameterError naming it and both shapes.

    ``copy`` returns a private copy (for arrays the caller freezes).
    """
    arr = np.array(value, dtype=float) if copy else np.asarray(value, dtype=float)
    if arr.shape != shape:
        raise ParameterError(f"{name} has shape {arr.shape}; expected {shape}")
    if not np.all(np.isfinite(arr)):
        raise ParameterError(f"{name} has non-finite entries; valid: finite values")
    return arr
