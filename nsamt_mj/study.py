"""Monte Carlo shift studies: many shifts with sampled per-shift inputs (initial angle, output speed, road load) and
sampled parameters (any field by its dotted name), in batches, on all cores of one machine or on a Dask cluster,
with every chunk on disk as it finishes and every failure recorded as a row with its reason.

A study (:class:`StudySpec`, also read from a TOML file by :func:`load_spec`) is expanded into rows once from its
seed (:func:`plan_study`). Rows that share a parameter set share a model: they are grouped and split into chunks,
and a chunk is one :func:`~nsamt_mj.shift.run_shift` batch (one ``Batch`` per model; its threads use all cores of
the machine that runs it). A study gives the same table, bit for bit, on any executor and after any number of
interruptions (:func:`run_study` with ``resume=True`` runs only the chunks whose files are missing); with another
chunking, as far as a simulation's result does not depend on the batch it runs in.

Output folder: ``chunks/<chunk id>.parquet`` (one file per finished chunk, written atomically), ``study.parquet``
(all rows, sorted by strategy and sample; spec, parameters and code version in the file's metadata),
``study_spec.json`` and ``params.toml`` (what a resume must match).
"""

from __future__ import annotations

import itertools
import json
import math
import os
import signal
import sys
import time
import tomllib
import traceback
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc
import pyarrow.parquet as pq

from nsamt_mj import geometry
from nsamt_mj import params as params_mod
from nsamt_mj.controllers.sequencer import ShiftDirection, Strategy, parse_enum
from nsamt_mj.errors import NsamtError, ParameterError
from nsamt_mj.params import Params
from nsamt_mj.shift import VEHICLE_METRICS, run_shift

METRIC_TYPES: dict[str, pa.DataType] = {
    "shift_time_s": pa.float64(), "engagement_time_s": pa.float64(), "peak_axial_force_n": pa.float64(),
    "peak_loaded_axial_force_n": pa.float64(), "peak_circumferential_torque_n_m": pa.float64(),
    "clash_events": pa.int64(), "engaged": pa.bool_(), "failed": pa.bool_(), "tracking_rms_mm": pa.float64(),
    "shift_energy_j": pa.float64(), "tips_delta_omega_rad_per_s": pa.float64(), "tips_delta_theta_rad": pa.float64(),
    "predicted_clash": pa.bool_(), "physics_steps": pa.int64(),
    **{name: pa.float64() for name in VEHICLE_METRICS}}
METRIC_COLUMNS = tuple(METRIC_TYPES)
INPUTS = ("initial_angle_rad", "output_speed_rad_per_s", "road_load_n_m")
"""The per-shift inputs a spec can distribute (``[inputs]``); everything else is a parameter (``[parameters]``)."""
BACKLASH = "backlash_rad"
"""Derived column: the clash-free window of Δθ pushing straight in, 2·(p/2 − clash half-angle) [rad], of each
row's geometry (a geometry sweep's clash rate is plotted against it)."""
BLOCKED = "blocked_fraction"
"""Derived column: 1 − backlash/pitch, the fraction of initial angles at which a straight push at Δω = 0 meets a
tooth (the analytic clash probability of a blind push; a speed difference while the sleeve crosses the tip and
chamfer zone adds |Δω|·t_cross/pitch)."""
CHUNK_ERROR = "chunk error"
SCHEDULER_TIMEOUT_S = 3.0
"""How long the Dask executor waits for a scheduler before it gives up [s]."""
PROGRESS_PERIOD_S = 10.0
"""Interval of the plain progress lines when the output is not a terminal [s]."""
STUDY_COLLIDING_SLEEVE_TEETH = 1
"""Sleeve teeth that collide in a study when the parameters leave ``simulation.colliding_sleeve_teeth`` at 0
(automatic). One tooth carries what all N carry (its contacts N times stiffer and more damped): every degree of
freedom is a slide along or a hinge about the common axis, so only a contact's axial force and its torque about the
axis do work, and those sum alike over any number of identical, evenly spaced teeth; the radial and tangential
components a single tooth leaves unbalanced act on no joint. On the default study's first 64 + 64 samples
(experiments/study_collision_subset.py) its metrics are as close to the full model's as 3 teeth's (no clash
flipped; tests/test_collision_subset.py); a conventional chunk of 16 took 4.1 s instead of 6.8 s with 3 teeth."""


class StudyInterrupted(NsamtError):
    """The study was stopped (Ctrl-C: ``by_user``) or its executor raised; the finished chunks are on disk."""

    def __init__(self, message: str, *, by_user: bool) -> None:
        super().__init__(message)
        self.by_user = by_user


class SchedulerUnreachableError(NsamtError):
    """No Dask scheduler answered at the given address within :data:`SCHEDULER_TIMEOUT_S`."""


# --- distributions ----------------------------------------------------------------------------------------------

_DIST_FIELDS = {"uniform": ("low", "high"), "normal": ("mean", "std"), "list": ("values",), "grid": ("values",)}


@dataclass(frozen=True)
class Distribution:
    """How one input or parameter varies over a study's samples.

    - ``fixed``: one value for every sample (a bare number in the TOML spec);
    - ``uniform``: ``{dist = "uniform", low = a, high = b}``, independent draws in [a, b);
    - ``normal``: ``{dist = "normal", mean = m, std = s}``, independent draws;
    - ``list``: ``{dist = "list", values = [...]}``, the values in order, repeated (sample i gets values[i % n]);
    - ``grid``: ``{dist = "grid", values = [...]}``, every value crossed with every value of the other grids; each
      grid point gets all ``samples`` draws of the random distributions.

    Rows run in one batch only when they share every parameter: a continuous distribution over a parameter gives
    every sample a model of its own (a batch of one); a grid or a list keeps the batches large.
    """

    kind: str
    values: tuple[Any, ...]

    def __post_init__(self) -> None:
        if self.kind == "fixed":
            if len(self.values) != 1:
                raise ParameterError(f"a fixed distribution holds one value, got {self.values!r}")
        elif self.kind in ("uniform", "normal"):
            a, b = self.values
            if not all(isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) for v in (a, b)):
                raise ParameterError(f"{self.kind} needs two finite numbers, got {self.values!r}")
            if self.kind == "uniform" and not a <= b:
                raise ParameterError(f"uniform: low = {a!r} > high = {b!r}")
            if self.kind == "normal" and not b >= 0:
                raise ParameterError(f"normal: std = {b!r}; valid range [0, inf)")
        elif self.kind in ("list", "grid"):
            if not self.values:
                raise ParameterError(f"{self.kind} needs at least one value")
        else:
            raise ParameterError(f"unknown distribution {self.kind!r}; valid: {', '.join(_DIST_FIELDS)}, or a number")

    @classmethod
    def parse(cls, name: str, raw: Any) -> Distribution:
        """From a TOML value: a number/bool/string (fixed) or a table ``{dist = ..., ...}``; errors name ``name``."""
        try:
            if not isinstance(raw, dict):
                if isinstance(raw, list):
                    raise ParameterError("a bare list is ambiguous; write {dist = \"list\"|\"grid\", values = [...]}")
                return cls("fixed", (raw,))
            kind = raw.get("dist")
            if kind not in _DIST_FIELDS:
                raise ParameterError(f"unknown distribution {kind!r}; valid: {', '.join(_DIST_FIELDS)}, or a number")
            expected = _DIST_FIELDS[kind]
            extra = sorted(set(raw) - {"dist", *expected})
            missing = [k for k in expected if k not in raw]
            if extra or missing:
                raise ParameterError(f"{kind} takes {', '.join(expected)}"
                                     + (f"; unknown: {', '.join(extra)}" if extra else "")
                                     + (f"; missing: {', '.join(missing)}" if missing else ""))
            values = tuple(raw["values"]) if kind in ("list", "grid") else tuple(raw[k] for k in expected)
            return cls(kind, values)
        except ParameterError as exc:
            raise ParameterError(f"study spec: {name}: {exc}") from None

    def as_toml(self) -> Any:
        """The TOML value this distribution is written as."""
        if self.kind == "fixed":
            return self.values[0]
        if self.kind in ("list", "grid"):
            return {"dist": self.kind, "values": list(self.values)}
        return {"dist": self.kind, **dict(zip(_DIST_FIELDS[self.kind], self.values, strict=True))}

    def draw(self, rng: np.random.Generator, n: int) -> np.ndarray:
        """(n,) values of a non-grid distribution."""
        if self.kind == "uniform":
            return rng.uniform(*self.values, n)
        if self.kind == "normal":
            return rng.normal(*self.values, n)
        if self.kind == "list":
            return np.resize(np.asarray(self.values), n)
        if self.kind == "fixed":
            return np.full(n, self.values[0])
        raise ParameterError("a grid is expanded, not drawn")


# --- the spec ---------------------------------------------------------------------------------------------------

def _parameter_names() -> dict[str, dict[str, Any]]:
    return params_mod.to_dict(Params())


@dataclass(frozen=True)
class StudySpec:
    """What to sample. By default the initial angle is uniform over one tooth pitch (of each sample's tooth count),
    speed and load uniform over their ranges; ``inputs`` and ``parameters`` override or add distributions."""

    samples: int = 64
    """shifts per strategy (per grid point when a distribution is a grid)."""
    seed: int = 0
    strategies: tuple[str, ...] = ("active", "conventional")
    direction: str = "up"
    output_speed_range_rad_per_s: tuple[float, float] = (60.0, 160.0)
    """shift speed at the output shaft: sets the speed difference Δω = ω_out·(1 − i_old/i_new)."""
    road_load_range_n_m: tuple[float, float] = (0.0, 60.0)
    chunk_size: int = 128
    """samples per batch: more use the cores better (the per-tick Python work is shared by more simulations), fewer
    keep a failure's blast radius and memory small."""
    inputs: Mapping[str, Distribution] = field(default_factory=dict)
    """per-shift inputs by name (:data:`INPUTS`), overriding the defaults above."""
    parameters: Mapping[str, Distribution] = field(default_factory=dict)
    """parameters by dotted name (``teeth.tooth_count``), over the base parameter set."""

    def __post_init__(self) -> None:
        if not (isinstance(self.samples, int) and self.samples >= 1):
            raise ParameterError(f"samples = {self.samples!r}; valid: an int in [1, inf)")
        if not (isinstance(self.seed, int) and not isinstance(self.seed, bool) and 0 <= self.seed < 2**63):
            raise ParameterError(f"seed = {self.seed!r}; valid: an int in [0, 2**63)")
        if not (isinstance(self.chunk_size, int) and self.chunk_size >= 1):
            raise ParameterError(f"chunk_size = {self.chunk_size!r}; valid: an int in [1, inf)")
        if not self.strategies:
            raise ParameterError("strategies is empty; valid: one or more of active, conventional")
        for s in self.strategies:
            parse_enum(Strategy, "strategy", s)
        parse_enum(ShiftDirection, "direction", self.direction)
        lo, hi = self.output_speed_range_rad_per_s
        if not (0 < lo <= hi and math.isfinite(hi)):
            raise ParameterError(f"output_speed_range_rad_per_s = {self.output_speed_range_rad_per_s!r}; valid: "
                                 f"0 < low ≤ high < inf")
        lo, hi = self.road_load_range_n_m
        if not (0 <= lo <= hi and math.isfinite(hi)):
            raise ParameterError(f"road_load_range_n_m = {self.road_load_range_n_m!r}; valid: 0 ≤ low ≤ high < inf")
        for name in self.inputs:
            if name not in INPUTS:
                raise ParameterError(f"study spec: unknown input {name!r}; inputs are: {', '.join(INPUTS)}")
        known = _parameter_names()
        for name in self.parameters:
            group, _, key = name.partition(".")
            if group not in known:
                raise ParameterError(f"study spec: unknown parameter {name!r}: no group {group!r}; groups are: "
                                     f"{', '.join(known)}")
            if key not in known[group]:
                raise ParameterError(f"study spec: unknown parameter {name!r}; parameters of {group} are: "
                                     f"{', '.join(known[group])}")
        for d in (*self.inputs.values(), *self.parameters.values()):
            if not isinstance(d, Distribution):
                raise ParameterError(f"study spec: {d!r} is not a Distribution")

    def to_dict(self) -> dict[str, Any]:
        """The spec as the TOML file would hold it (JSON-able)."""
        return {"samples": self.samples, "seed": self.seed, "strategies": list(self.strategies),
                "direction": self.direction, "chunk_size": self.chunk_size,
                "output_speed_range_rad_per_s": list(self.output_speed_range_rad_per_s),
                "road_load_range_n_m": list(self.road_load_range_n_m),
                "inputs": {k: d.as_toml() for k, d in self.inputs.items()},
                "parameters": {k: d.as_toml() for k, d in self.parameters.items()}}

    @classmethod
    def from_dict(cls, data: Mapping[str, Any]) -> StudySpec:
        """From the TOML file's tables (see :func:`load_spec`); unknown keys are named errors."""
        data = dict(data)
        allowed = {"samples", "seed", "strategies", "direction", "chunk_size", "output_speed_range_rad_per_s",
                   "road_load_range_n_m", "inputs", "parameters"}
        extra = sorted(set(data) - allowed)
        if extra:
            raise ParameterError(f"study spec: unknown key(s) {', '.join(extra)}; keys are: "
                                 f"{', '.join(sorted(allowed))}")
        for key in ("inputs", "parameters"):
            if not isinstance(data.get(key, {}), dict):
                raise ParameterError(f"study spec: {key} must be a table, got {data[key]!r}")
        kw: dict[str, Any] = {k: v for k, v in data.items() if k not in ("inputs", "parameters")}
        for key in ("strategies", "output_speed_range_rad_per_s", "road_load_range_n_m"):
            if key in kw:
                if not isinstance(kw[key], list | tuple):
                    raise ParameterError(f"study spec: {key} must be a list, got {kw[key]!r}")
                kw[key] = tuple(kw[key])
        for key in ("output_speed_range_rad_per_s", "road_load_range_n_m"):
            if key in kw and len(kw[key]) != 2:
                raise ParameterError(f"study spec: {key} = {list(kw[key])!r}; valid: [low, high]")
        return cls(**kw, inputs={k: Distribution.parse(k, v) for k, v in data.get("inputs", {}).items()},
                   parameters={k: Distribution.parse(k, v) for k, v in data.get("parameters", {}).items()})


def load_spec(path: str | Path, **overrides: Any) -> StudySpec:
    """A :class:`StudySpec` from a TOML file::

        samples = 16
        seed = 1
        strategies = ["conventional"]
        direction = "up"
        [inputs]
        output_speed_rad_per_s = {dist = "uniform", low = 60.0, high = 160.0}
        [parameters]
        "teeth.tooth_count" = {dist = "grid", values = [18, 24, 30]}
        "contact.friction_coefficient" = {dist = "normal", mean = 0.1, std = 0.01}

    ``overrides`` (top-level keys, e.g. from command-line options) replace the file's values.
    """
    p = Path(path)
    try:
        data = tomllib.loads(p.read_text())
    except FileNotFoundError:
        raise ParameterError(f"study spec {str(p)!r} does not exist") from None
    except IsADirectoryError:
        raise ParameterError(f"study spec {str(p)!r} is a directory, not a TOML file") from None
    except (UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise ParameterError(f"study spec {str(p)!r} is not a valid TOML file: {exc}") from None
    return StudySpec.from_dict({**data, **overrides})


# --- planning ---------------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Chunk:
    """One batch of a study: plain data (picklable, for a process pool or a Dask worker)."""

    chunk_id: str
    params_toml: str
    strategy: str
    direction: str
    rows: dict[str, list]
    """the chunk's input columns: ``sample``, the varied parameters by dotted name, :data:`INPUTS`."""


@dataclass(frozen=True)
class StudyPlan:
    """A study expanded into chunks, each strategy the same samples; ``schema`` is the result table's."""

    spec: StudySpec
    params: Params
    chunks: list[Chunk]
    schema: pa.Schema
    models: int
    """distinct parameter sets (one model each)."""

    @property
    def shifts(self) -> int:
        return sum(len(c.rows["sample"]) for c in self.chunks)


def _arrow_type(values: np.ndarray) -> pa.DataType:
    return pa.array(values.tolist()).type


def plan_study(params: Params, spec: StudySpec) -> StudyPlan:
    """Draw every sample from ``spec.seed``, build and validate every parameter set, split into chunks.

    Every error a spec can hold (an unknown name, a value outside a parameter's range, an integer parameter given a
    fraction) is raised here, before anything runs.
    """
    rng = np.random.default_rng(spec.seed)
    grids = {k: d for k, d in spec.parameters.items() if d.kind == "grid"}
    points = list(itertools.product(*(d.values for d in grids.values()))) or [()]
    n = spec.samples * len(points)
    cols: dict[str, np.ndarray] = {"sample": np.arange(n)}
    for j, name in enumerate(grids):
        cols[name] = np.repeat(np.asarray([pt[j] for pt in points]), spec.samples)
    # A fixed draw order (angle, speed, load, then the parameters by name): adding a distribution over a parameter
    # does not change the inputs drawn for the same seed.
    angle_fraction = None
    if "initial_angle_rad" in spec.inputs:
        cols["initial_angle_rad"] = spec.inputs["initial_angle_rad"].draw(rng, n).astype(float)
    else:
        angle_fraction = rng.uniform(-0.5, 0.5, n)
    defaults = {"output_speed_rad_per_s": Distribution("uniform", spec.output_speed_range_rad_per_s),
                "road_load_n_m": Distribution("uniform", spec.road_load_range_n_m)}
    for name in ("output_speed_rad_per_s", "road_load_n_m"):
        cols[name] = spec.inputs.get(name, defaults[name]).draw(rng, n).astype(float)
    for name in sorted(set(spec.parameters) - set(grids)):
        cols[name] = spec.parameters[name].draw(rng, n)
    varied = [k for k in spec.parameters if k in grids] + sorted(set(spec.parameters) - set(grids))

    groups: dict[tuple, list[int]] = {}
    for i in range(n):
        groups.setdefault(tuple(cols[k][i].item() for k in varied), []).append(i)
    group_params: dict[tuple, Params] = {}
    for key, members in groups.items():
        over: dict[str, dict[str, Any]] = {}
        for name, value in zip(varied, key, strict=True):
            group, _, field_name = name.partition(".")
            over.setdefault(group, {})[field_name] = value
        try:
            group_params[key] = params.replace(**over)
        except ParameterError as exc:
            values = ", ".join(f"{k} = {v!r}" for k, v in zip(varied, key, strict=True))
            raise ParameterError(f"study spec: sample {members[0]} ({values}): {exc}") from None
    pitch, backlash = np.empty(n), np.empty(n)
    for key, members in groups.items():
        pitch[members] = geometry.pitch_rad(group_params[key].teeth)
        backlash[members] = 2 * geometry.engagement_half_window_rad(group_params[key].teeth)
    if angle_fraction is not None:
        cols["initial_angle_rad"] = angle_fraction * pitch
    cols[BACKLASH] = backlash
    cols[BLOCKED] = 1.0 - backlash / pitch

    for name in INPUTS:
        if not np.all(np.isfinite(cols[name])):
            raise ParameterError(f"study spec: {name} has non-finite samples")
    if np.any(cols["output_speed_rad_per_s"] <= 0):
        raise ParameterError("study spec: output_speed_rad_per_s must be > 0 for every sample; valid range (0, inf)")
    if np.any(cols["road_load_n_m"] < 0):
        raise ParameterError("study spec: road_load_n_m must be ≥ 0 for every sample; valid range [0, inf)")

    chunks = []
    input_names = ["sample", *varied, *INPUTS, BACKLASH, BLOCKED]
    for strategy in spec.strategies:
        k = 0
        for key, members in groups.items():
            toml = params_mod.dumps(group_params[key])
            for start in range(0, len(members), spec.chunk_size):
                ids = members[start:start + spec.chunk_size]
                rows = {c: cols[c][ids].tolist() for c in input_names}
                chunks.append(Chunk(f"{strategy}-{k:05d}", toml, strategy, spec.direction, rows))
                k += 1
    fields = [pa.field("sample", pa.int64()), pa.field("strategy", pa.string()), pa.field("direction", pa.string()),
              pa.field("chunk", pa.string()),
              *(pa.field(c, _arrow_type(cols[c])) for c in varied),
              *(pa.field(c, pa.float64()) for c in (*INPUTS, BACKLASH, BLOCKED)),
              *(pa.field(c, t) for c, t in METRIC_TYPES.items()),
              pa.field("failure_reason", pa.string()), pa.field("events", pa.string())]
    return StudyPlan(spec, params, chunks, pa.schema(fields), len(groups))


# --- one chunk --------------------------------------------------------------------------------------------------

def _chunk_rows(chunk: Chunk) -> dict[str, list]:
    n = len(chunk.rows["sample"])
    rows: dict[str, list] = {k: list(v) for k, v in chunk.rows.items()}
    rows["strategy"] = [chunk.strategy] * n
    rows["direction"] = [chunk.direction] * n
    rows["chunk"] = [chunk.chunk_id] * n
    return rows


def failed_chunk_rows(chunk: Chunk, exc: BaseException, detail: str | None = None) -> dict[str, list]:
    """The rows of a chunk that failed as a whole: every row failed, with the error as its reason."""
    rows = _chunk_rows(chunk)
    n = len(chunk.rows["sample"])
    for col in METRIC_COLUMNS:
        rows[col] = [None] * n
    rows["failed"] = [True] * n
    rows["engaged"] = [False] * n
    rows["failure_reason"] = [f"{CHUNK_ERROR}: {type(exc).__name__}: {exc}"] * n
    rows["events"] = [detail] * n
    return rows


def worker_params(params: Params, nthread: int) -> Params:
    """The parameters a study runs a chunk's batch with (on ``nthread`` threads): one colliding sleeve tooth unless
    the spec sets a count, the contact gate where the batch steps on one thread (it then costs no threads), and
    neither the drawn-only geoms nor the individual contacts' sensors (nobody draws a study's batches or reads them;
    the same steps bit for bit)."""
    if params.simulation.colliding_sleeve_teeth == 0:
        params = params.replace(simulation={"colliding_sleeve_teeth": STUDY_COLLIDING_SLEEVE_TEETH})
    if nthread == 1:
        params = params.replace(simulation={"contact_gate": True})
    return params.replace(simulation={"visual_geoms": False, "contact_point_sensors": False})


def run_chunk(chunk: Chunk, nthread: int = 0) -> dict[str, list]:
    """Simulate one chunk, its batch on ``nthread`` threads (0: all CPUs); never raises: a chunk that fails is
    returned as failed rows with the error."""
    n = len(chunk.rows["sample"])
    rows = _chunk_rows(chunk)
    try:
        params = worker_params(params_mod.from_dict(tomllib.loads(chunk.params_toml)), nthread)
        run = run_shift(params, chunk.strategy, np.asarray(rows["initial_angle_rad"]), direction=chunk.direction,
                        trace_sim=None, output_speed_rad_per_s=np.asarray(rows["output_speed_rad_per_s"]),
                        road_load_n_m=np.asarray(rows["road_load_n_m"]),
                        sim_ids=np.asarray(rows["sample"], np.int64), nthread=nthread)
        m = run.metrics
        steps = np.rint(run.run.end_time_s / params.simulation.timestep_s).astype(np.int64)
        for col in METRIC_COLUMNS:
            values = steps if col == "physics_steps" else np.asarray(getattr(m, col))
            rows[col] = [v.item() if np.isfinite(v) else None for v in values.astype(float)] \
                if values.dtype.kind == "f" else values.tolist()
        rows["failure_reason"] = [r or None for r in m.failure_reason]
        rows["events"] = [" | ".join(e.message for e in run.events if e.sim == i) or None for i in range(n)]
    except Exception as exc:
        return failed_chunk_rows(chunk, exc, traceback.format_exc(limit=3))
    return rows


# --- executors --------------------------------------------------------------------------------------------------

Executor = Callable[[Sequence[Chunk]], Iterator[tuple[int, dict[str, list]]]]
"""Runs chunks and yields (index into the given chunks, rows) as each finishes, in any order."""

LOCAL_EXECUTOR_NAME = "local (a worker process per core)"
"""How :func:`local_executor` runs a study of several chunks (the summary's and the metadata's executor name)."""


def _ignore_sigint() -> None:
    # Ctrl-C reaches the whole process group: the study process reports it once and ends its workers.
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def local_executor(chunks: Sequence[Chunk], *, workers: int | None = None) -> Iterator[tuple[int, dict[str, list]]]:
    """Run the chunks on this machine.

    With more than one chunk and CPU, ``workers`` (default: one per CPU) worker processes run one chunk each at a
    time, its batch on one thread: every core always steps a batch, with no core waiting while the other runs a
    tick's Python or while a batch's last simulations finish. A single chunk (or a single CPU) runs in this process
    on all cores. A simulation's result does not depend on the threads, so the table is the same either way. A
    worker that dies makes the chunks it had failed rows.
    """
    n = min(workers or os.cpu_count() or 1, len(chunks))
    if n <= 1:
        for i, chunk in enumerate(chunks):
            yield i, run_chunk(chunk)
        return
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed
    from concurrent.futures.process import BrokenProcessPool

    pool = ProcessPoolExecutor(n, mp_context=multiprocessing.get_context("fork"), initializer=_ignore_sigint)
    try:
        futures = {pool.submit(run_chunk, c, 1): i for i, c in enumerate(chunks)}
        for fut in as_completed(futures):
            i = futures[fut]
            try:
                rows = fut.result()
            except BrokenProcessPool as exc:
                rows = failed_chunk_rows(chunks[i], exc)
            yield i, rows
    finally:
        for proc in list(getattr(pool, "_processes", {}).values()):  # a chunk still running is not waited for
            proc.terminate()
        pool.shutdown(wait=True, cancel_futures=True)


def dask_executor(scheduler: str | None, *, timeout_s: float = SCHEDULER_TIMEOUT_S
                  ) -> tuple[Executor, Callable[[], None], str]:
    """(executor, close, description) on a Dask cluster at ``scheduler`` ("tcp://host:8786"), or on a local
    cluster of worker processes when ``scheduler`` is None. A scheduler that does not answer within ``timeout_s``
    is a :class:`SchedulerUnreachableError`."""
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise ParameterError("the Dask executor needs the 'distributed' package: pip install 'nsamt_mj[cluster]'"
                             ) from None
    if scheduler:
        try:
            client = Client(scheduler, timeout=timeout_s)
        except (OSError, TimeoutError) as exc:
            raise SchedulerUnreachableError(f"no Dask scheduler answered at {scheduler} within {timeout_s:g} s "
                                            f"({type(exc).__name__})") from None
        except ValueError as exc:
            raise ParameterError(f"--scheduler {scheduler!r} is not a Dask address (tcp://host:port): {exc}"
                                 ) from None
        cluster = None
    else:
        cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)

    def run(chunks: Sequence[Chunk]) -> Iterator[tuple[int, dict[str, list]]]:
        futures = {client.submit(run_chunk, c, pure=False): i for i, c in enumerate(chunks)}
        try:
            for fut in as_completed(futures):
                i = futures[fut]
                try:
                    rows = fut.result()
                except Exception as exc:  # the worker died or the chunk could not be sent: a failed chunk
                    rows = failed_chunk_rows(chunks[i], exc)
                yield i, rows
        finally:
            for fut in futures:
                fut.cancel()

    def close() -> None:
        client.close()
        if cluster is not None:
            cluster.close()

    return run, close, f"dask ({scheduler or 'local cluster'})"


# --- progress ---------------------------------------------------------------------------------------------------

class Progress:
    """Shifts done of a study: a tqdm bar (shifts/s, ETA) on a terminal, plain periodic lines otherwise."""

    def __init__(self, total: int, *, done: int = 0, mode: str = "auto", stream=None,
                 period_s: float = PROGRESS_PERIOD_S) -> None:
        if mode not in ("auto", "bar", "lines", "off"):
            raise ParameterError(f"progress = {mode!r}; valid: auto, bar, lines, off")
        self.stream = stream if stream is not None else sys.stderr
        if mode == "auto":
            mode = "bar" if getattr(self.stream, "isatty", lambda: False)() else "lines"
        self.mode, self.total, self.done, self.period_s = mode, total, done, period_s
        self._start_done = done
        self._t0 = self._last = time.perf_counter()
        self._bar = None
        if mode == "bar":
            from tqdm import tqdm

            self._bar = tqdm(total=total, initial=done, unit="shift", file=self.stream, dynamic_ncols=True,
                             desc="study")

    def update(self, shifts: int, failed: int = 0) -> None:
        self.done += shifts
        if self._bar is not None:
            self._bar.update(shifts)
            if failed:
                self._bar.set_postfix(failed=failed)
        elif self.mode == "lines":
            now = time.perf_counter()
            if now - self._last >= self.period_s or self.done >= self.total:
                self._last = now
                self.stream.write(self.line() + "\n")
                self.stream.flush()

    def line(self) -> str:
        elapsed = time.perf_counter() - self._t0
        rate = (self.done - self._start_done) / elapsed if elapsed > 0 else 0.0
        eta = (self.total - self.done) / rate if rate > 0 else math.inf
        return (f"study: {self.done}/{self.total} shifts ({100 * self.done / max(self.total, 1):.0f} %), "
                f"{rate:.2f} shifts/s, ETA {eta:.0f} s" if math.isfinite(eta) else
                f"study: {self.done}/{self.total} shifts, {rate:.2f} shifts/s")

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()


# --- running ----------------------------------------------------------------------------------------------------

@dataclass
class StudyResult:
    """The table (one row per strategy × sample) and how it was made."""

    table: pa.Table
    spec: StudySpec
    wall_time_s: float
    executor: str
    chunks: int
    chunks_run: int = 0
    """chunks simulated by this call (the others were found on disk when resuming)."""
    shifts_run: int = 0
    """rows of the chunks simulated by this call."""
    steps_run: int = 0
    """physics steps of the chunks simulated by this call."""
    models: int = 1
    out_dir: Path | None = None
    notes: list[str] = field(default_factory=list)

    @property
    def failed_rows(self) -> int:
        return int(pc.sum(self.table["failed"]).as_py() or 0)

    @property
    def failed_chunks(self) -> int:
        reasons = pc.fill_null(self.table["failure_reason"], "")
        errored = self.table.filter(pc.starts_with(reasons, CHUNK_ERROR))
        return len(pc.unique(errored["chunk"]))


def code_version() -> str:
    """The installed package version, and the git commit when running from a checkout."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        v = version("nsamt_mj")
    except PackageNotFoundError:
        v = "unknown"
    head = Path(__file__).resolve().parent.parent / ".git" / "HEAD"
    try:
        ref = head.read_text().strip()
        if ref.startswith("ref: "):
            ref = (head.parent / ref[5:]).read_text().strip()
        v += f"+g{ref[:12]}"
    except OSError:
        pass
    return v


def _metadata(plan: StudyPlan, **extra: str) -> dict[bytes, bytes]:
    meta = {"nsamt_mj.spec": json.dumps(plan.spec.to_dict()), "nsamt_mj.params": params_mod.dumps(plan.params),
            "nsamt_mj.code_version": code_version(), "nsamt_mj.models": str(plan.models), **extra}
    return {k.encode(): v.encode() for k, v in meta.items()}


def _writable_dir(out_dir: Path) -> None:
    try:
        (out_dir / "chunks").mkdir(parents=True, exist_ok=True)
        probe = out_dir / ".write_probe"
        probe.write_bytes(b"")
        probe.unlink()
    except OSError as exc:
        raise ParameterError(f"study output folder {str(out_dir)!r} is not a writable directory: "
                             f"{exc.strerror or exc}") from None


def _check_resume(plan: StudyPlan, out_dir: Path) -> None:
    """A resumed folder must have been made by the same spec and parameters."""
    spec_file, params_file = out_dir / "study_spec.json", out_dir / "params.toml"
    if not spec_file.exists():
        return
    stored = json.loads(spec_file.read_text())
    if stored != plan.spec.to_dict():
        raise ParameterError(f"{str(out_dir)!r} holds a study with another spec; resume it with its own "
                             f"(nsamt-mj study --resume {out_dir}) or choose another --out")
    if params_file.exists() and params_file.read_text() != params_mod.dumps(plan.params):
        raise ParameterError(f"{str(out_dir)!r} holds a study with other parameters")


def resume_inputs(out_dir: str | Path) -> tuple[Params, StudySpec]:
    """The parameters and spec a study folder was made with (for ``--resume DIR``)."""
    d = Path(out_dir)
    spec_file, params_file = d / "study_spec.json", d / "params.toml"
    if not spec_file.is_file() or not params_file.is_file():
        raise ParameterError(f"{str(d)!r} is not a study folder (no study_spec.json and params.toml)")
    return params_mod.from_dict(tomllib.loads(params_file.read_text())), StudySpec.from_dict(
        json.loads(spec_file.read_text()))


def _write_atomic(table: pa.Table, path: Path) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    pq.write_table(table, tmp)
    os.replace(tmp, path)  # a chunk file is whole or absent, also when interrupted


def run_study(params: Params, spec: StudySpec, *, executor: Executor | None = None, executor_name: str = "local",
              out_dir: str | Path | None = None, resume: bool = False, progress: str = "off") -> StudyResult:
    """Run every chunk with ``executor`` (default: locally) and collect one table.

    With ``out_dir``, each finished chunk is written to ``out_dir/chunks/`` as it completes and the whole table to
    ``out_dir/study.parquet``; with ``resume``, chunks whose files exist are read instead of simulated (the table is
    the same, bit for bit, as an uninterrupted run's). An interruption (Ctrl-C or an executor error) raises
    :class:`StudyInterrupted` after the finished chunks are on disk. ``progress``: auto, bar, lines or off.
    """
    plan = plan_study(params, spec)
    out = Path(out_dir) if out_dir is not None else None
    done: dict[int, pa.Table] = {}
    if out is not None:
        _writable_dir(out)
        if resume:
            _check_resume(plan, out)
            for i, c in enumerate(plan.chunks):
                f = out / "chunks" / f"{c.chunk_id}.parquet"
                if f.exists():
                    done[i] = pq.read_table(f, schema=plan.schema)
        else:  # a new study replaces the folder's old one: its chunks must not be resumed into this one
            for f in (out / "chunks").glob("*.parquet"):
                f.unlink()
        (out / "study_spec.json").write_text(json.dumps(plan.spec.to_dict(), indent=2))
        (out / "params.toml").write_text(params_mod.dumps(plan.params))
    todo = [i for i in range(len(plan.chunks)) if i not in done]
    bar = Progress(plan.shifts, done=sum(t.num_rows for t in done.values()), mode=progress)
    failed = sum(int(pc.sum(t["failed"]).as_py() or 0) for t in done.values())
    t0 = time.perf_counter()
    try:
        for j, rows in (executor or local_executor)([plan.chunks[i] for i in todo]):
            i = todo[j]
            table = pa.Table.from_pydict({f.name: rows[f.name] for f in plan.schema}, schema=plan.schema)
            if out is not None:
                _write_atomic(table.replace_schema_metadata(_metadata(plan)),
                              out / "chunks" / f"{plan.chunks[i].chunk_id}.parquet")
            done[i] = table
            failed += int(pc.sum(table["failed"]).as_py() or 0)
            bar.update(table.num_rows, failed)
    except (KeyboardInterrupt, Exception) as exc:
        where = f"; resume with: nsamt-mj study --resume {out}" if out is not None else ""
        what = "interrupted" if isinstance(exc, KeyboardInterrupt) else f"stopped by {type(exc).__name__}: {exc}"
        raise StudyInterrupted(f"study {what} after {len(done)} of {len(plan.chunks)} chunks "
                               f"({sum(t.num_rows for t in done.values())} of {plan.shifts} shifts kept){where}",
                               by_user=isinstance(exc, KeyboardInterrupt)) from exc
    finally:
        bar.close()
    wall = time.perf_counter() - t0
    table = pa.concat_tables([done[i] for i in range(len(plan.chunks))]).sort_by(
        [("strategy", "ascending"), ("sample", "ascending")])
    shifts_run = sum(len(plan.chunks[i].rows["sample"]) for i in todo)
    steps_run = sum(int(pc.sum(done[i]["physics_steps"]).as_py() or 0) for i in todo)
    result = StudyResult(table, spec, wall, executor_name, len(plan.chunks), len(todo), shifts_run, steps_run,
                         plan.models, out)
    if out is not None:
        _write_atomic(table.replace_schema_metadata(_metadata(plan, **{"nsamt_mj.executor": executor_name})),
                      out / "study.parquet")
    return result


# --- summary ----------------------------------------------------------------------------------------------------

def _quantiles(values: pa.ChunkedArray) -> dict[str, float | None]:
    values = pc.drop_null(values)
    if len(values) == 0:
        return {"median": None, "p95": None, "max": None}
    med, p95 = pc.quantile(values, q=[0.5, 0.95]).to_pylist()
    return {"median": med, "p95": p95, "max": pc.max(values).as_py()}


def summary(result: StudyResult) -> dict[str, dict]:
    """Per strategy: counts, rates and quantiles of the main metrics (failed rows excluded from the quantiles)."""
    out: dict[str, dict] = {}
    for strategy in result.spec.strategies:
        rows = result.table.filter(pc.equal(result.table["strategy"], strategy))
        ok = rows.filter(pc.invert(rows["failed"]))
        reasons = pc.drop_null(rows["failure_reason"])
        kinds = pc.value_counts(pc.list_element(pc.split_pattern(reasons, ":", max_splits=1), 0)) \
            if len(reasons) else pa.array([], pa.struct([("values", pa.string()), ("counts", pa.int64())]))
        out[strategy] = {
            "samples": rows.num_rows, "failed": rows.num_rows - ok.num_rows,
            "engaged": int(pc.sum(rows["engaged"]).as_py() or 0),
            "clashes": int(pc.sum(pc.greater(pc.fill_null(ok["clash_events"], 0), 0)).as_py() or 0),
            "peak_axial_force_n": _quantiles(ok["peak_axial_force_n"]),
            "shift_time_s": _quantiles(ok["shift_time_s"]),
            "engagement_time_s": _quantiles(ok["engagement_time_s"]),
            "peak_circumferential_torque_n_m": _quantiles(ok["peak_circumferential_torque_n_m"]),
            "failure_reasons": {d["values"]: d["counts"] for d in kinds.to_pylist()},
        }
    return out


def totals(result: StudyResult) -> dict[str, Any]:
    """What the whole study did: rows, failures, chunks, time, throughput."""
    return {"shifts": result.table.num_rows, "failed": result.failed_rows, "failed_chunks": result.failed_chunks,
            "chunks": result.chunks, "chunks_run": result.chunks_run, "models": result.models,
            "wall_time_s": result.wall_time_s,
            "shifts_run": result.shifts_run, "physics_steps_run": result.steps_run,
            "physics_steps_per_second": result.steps_run / result.wall_time_s if result.wall_time_s > 0 else None,
            "shifts_per_second": result.shifts_run / result.wall_time_s if result.wall_time_s > 0 else None,
            "executor": result.executor}


def summary_table(summ: Mapping[str, Any], strategies: Sequence[str]) -> str:
    """The printed summary: one row per strategy, then failure reasons and totals."""
    from nsamt_mj.tables import table

    def q(d: dict, scale: float = 1.0) -> str:
        return "/".join("—" if d[k] is None else f"{d[k] * scale:.0f}" for k in ("median", "p95", "max"))

    rows = [[s, d["samples"], d["failed"], d["engaged"], d["clashes"], q(d["peak_axial_force_n"]),
             q(d["engagement_time_s"], 1e3), q(d["shift_time_s"], 1e3), q(d["peak_circumferential_torque_n_m"])]
            for s in strategies for d in (summ[s],)]
    lines = [table(rows, ["strategy", "samples", "failed", "engaged", "clashes", "peak axial force [N] med/p95/max",
                          "engagement [ms] med/p95/max", "shift time [ms] med/p95/max",
                          "peak circ. torque [N·m] med/p95/max"])]
    for s in strategies:
        for reason, count in summ[s]["failure_reasons"].items():
            lines.append(f"{s}: {count} × {reason}")
    t = summ["totals"]
    rate = (f" ({t['shifts_per_second']:.2f} shifts/s, {t['physics_steps_per_second'] / 1e3:.1f} k physics "
            f"steps/s)") if t["shifts_per_second"] else ""
    lines.append(f"{t['shifts']} shifts ({t['failed']} failed, {t['failed_chunks']} failed chunks) from "
                 f"{t['models']} model(s); {t['chunks_run']} of {t['chunks']} chunks run in {t['wall_time_s']:.1f} s"
                 f"{rate} on {t['executor']}")
    return "\n".join(lines)


def study_job(params: Params, spec: StudySpec, *, out_dir: str | Path, executor: Executor | None = None,
              executor_name: str = "local", resume: bool = False, progress: str = "auto",
              figures_on: bool = True) -> tuple[StudyResult, dict[str, Any]]:
    """:func:`run_study` into ``out_dir`` plus the summary (``study_summary.json``) and the figures."""
    out = Path(out_dir)
    result = run_study(params, spec, executor=executor, executor_name=executor_name, out_dir=out, resume=resume,
                       progress=progress)
    summ: dict[str, Any] = summary(result)
    summ["totals"] = totals(result)
    summ["table"] = str(out / "study.parquet")
    if figures_on:
        from nsamt_mj import figures

        varied = list(spec.parameters)
        if any(name.startswith("teeth.") for name in varied):
            varied.append(BACKLASH)
        summ["figures"] = [str(p) for p in figures.study_figures(
            result.table, out, params=params, direction=spec.direction, varied=varied)]
    (out / "study_summary.json").write_text(json.dumps(summ, indent=2))
    return result, summ
