"""Monte Carlo shift studies: many shifts with random initial angle, speed difference and road load, in batches,
on all cores of one machine or on a Dask cluster, with every failure recorded and the results in one Parquet table.

A study is split into chunks of samples; a chunk is one :func:`~nsamt_mj.shift.run_shift` batch per strategy (the
batch's threads use all cores of the machine that runs it). Chunks are independent and reproducible: the samples
are drawn once from the seed, and a simulation's result does not depend on the batch it runs in, so a study gives
the same table locally and on a cluster. A chunk that raises is recorded as failed rows with the error; a simulation
that MuJoCo reports failed is recorded with its reason; the other rows are kept.
"""

from __future__ import annotations

import math
import time
import traceback
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass, field

import numpy as np
import pyarrow as pa

from nsamt_mj import geometry
from nsamt_mj import params as params_mod
from nsamt_mj.controllers.sequencer import ShiftDirection, Strategy, parse_enum
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import Params
from nsamt_mj.shift import run_shift

METRIC_COLUMNS = ("shift_time_s", "engagement_time_s", "peak_axial_force_n", "peak_loaded_axial_force_n",
                  "peak_circumferential_torque_n_m", "clash_events", "engaged", "failed", "tracking_rms_mm",
                  "shift_energy_j", "tips_delta_omega_rad_per_s", "tips_delta_theta_rad", "predicted_clash")


@dataclass(frozen=True)
class StudySpec:
    """What to sample. Angles are uniform over one tooth pitch; speed and load uniform over their ranges."""

    samples: int = 64
    seed: int = 0
    strategies: tuple[str, ...] = ("active", "conventional")
    direction: str = "up"
    output_speed_range_rad_per_s: tuple[float, float] = (60.0, 160.0)
    """shift speed at the output shaft: sets the speed difference Δω = ω_out·(1 − i_old/i_new)."""
    road_load_range_n_m: tuple[float, float] = (0.0, 60.0)
    chunk_size: int = 64
    """samples per batch: more use the cores better, fewer keep a failure's blast radius and memory small."""

    def __post_init__(self) -> None:
        if not (isinstance(self.samples, int) and self.samples >= 1):
            raise ParameterError(f"samples = {self.samples!r}; valid: an int in [1, inf)")
        if not (isinstance(self.chunk_size, int) and self.chunk_size >= 1):
            raise ParameterError(f"chunk_size = {self.chunk_size!r}; valid: an int in [1, inf)")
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


def draw_samples(spec: StudySpec, params: Params) -> dict[str, np.ndarray]:
    """The study's inputs, (samples,) each, from ``spec.seed`` (the same for every strategy)."""
    rng = np.random.default_rng(spec.seed)
    p = geometry.pitch_rad(params.teeth)
    n = spec.samples
    return {"sample": np.arange(n), "initial_angle_rad": rng.uniform(-p / 2, p / 2, n),
            "output_speed_rad_per_s": rng.uniform(*spec.output_speed_range_rad_per_s, n),
            "road_load_n_m": rng.uniform(*spec.road_load_range_n_m, n)}


def run_chunk(params_toml: str, strategy: str, direction: str, inputs: dict[str, list]) -> dict[str, list]:
    """One batch of a study: plain data in and out (picklable, for a process pool or a Dask worker).

    Never raises: a chunk that fails is returned as failed rows with the error.
    """
    n = len(inputs["sample"])
    rows: dict[str, list] = {k: list(v) for k, v in inputs.items()}
    rows["strategy"] = [strategy] * n
    rows["direction"] = [direction] * n
    t0 = time.perf_counter()
    try:
        params = params_mod.from_dict(_toml_loads(params_toml))
        run = run_shift(params, strategy, np.asarray(inputs["initial_angle_rad"]), direction=direction,
                        trace_sim=None, output_speed_rad_per_s=np.asarray(inputs["output_speed_rad_per_s"]),
                        road_load_n_m=np.asarray(inputs["road_load_n_m"]))
        m = run.metrics
        for col in METRIC_COLUMNS:
            values = np.asarray(getattr(m, col))
            rows[col] = [v.item() if np.isfinite(v) else None for v in values.astype(float)] \
                if values.dtype.kind == "f" else values.tolist()
        rows["failure_reason"] = [r or None for r in m.failure_reason]
        rows["events"] = [" | ".join(e.message for e in run.events if e.sim == i) or None for i in range(n)]
    except Exception as exc:
        reason = f"chunk error: {type(exc).__name__}: {exc}"
        for col in METRIC_COLUMNS:
            rows[col] = [None] * n
        rows["failed"] = [True] * n
        rows["engaged"] = [False] * n
        rows["failure_reason"] = [reason] * n
        rows["events"] = [traceback.format_exc(limit=3)] * n
    rows["chunk_wall_time_s"] = [time.perf_counter() - t0] * n
    return rows


def _toml_loads(text: str) -> dict:
    import tomllib

    return tomllib.loads(text)


@dataclass
class StudyResult:
    """The table (one row per strategy × sample) and how it was made."""

    table: pa.Table
    spec: StudySpec
    wall_time_s: float
    executor: str
    chunks: int
    notes: list[str] = field(default_factory=list)

    def write_parquet(self, path) -> None:
        """The table with the spec, the executor and the wall time in the file's metadata."""
        import json

        import pyarrow.parquet as pq

        meta = {b"nsamt_mj.spec": json.dumps(asdict(self.spec)).encode(),
                b"nsamt_mj.executor": self.executor.encode(),
                b"nsamt_mj.wall_time_s": str(self.wall_time_s).encode()}
        pq.write_table(self.table.replace_schema_metadata({**(self.table.schema.metadata or {}), **meta}), path)


Executor = Callable[[list[tuple]], list[dict[str, list]]]


def local_executor(tasks: list[tuple]) -> list[dict[str, list]]:
    """Run the chunks one after the other in this process; each batch uses all cores."""
    return [run_chunk(*task) for task in tasks]


def dask_executor(scheduler: str | None) -> tuple[Executor, Callable[[], None], str]:
    """(executor, close, description) on a Dask cluster at ``scheduler`` ("tcp://host:8786"), or on a local
    cluster of worker processes when ``scheduler`` is None."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise ParameterError("the Dask executor needs the 'distributed' package: pip install 'nsamt_mj[cluster]'"
                             ) from None
    if scheduler:
        client = Client(scheduler)
        cluster = None
    else:
        cluster = LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)

    def run(tasks: list[tuple]) -> list[dict[str, list]]:
        futures = [client.submit(run_chunk, *task, pure=False) for task in tasks]
        return client.gather(futures)

    def close() -> None:
        client.close()
        if cluster is not None:
            cluster.close()

    return run, close, f"dask ({scheduler or 'local cluster'})"


def run_study(params: Params, spec: StudySpec, *, executor: Executor | None = None,
              executor_name: str = "local") -> StudyResult:
    """Run every chunk of every strategy with ``executor`` (default: locally) and collect one table."""
    inputs = draw_samples(spec, params)
    toml = params_mod.dumps(params)
    tasks = []
    for strategy in spec.strategies:
        for start in range(0, spec.samples, spec.chunk_size):
            chunk = {k: v[start:start + spec.chunk_size].tolist() for k, v in inputs.items()}
            tasks.append((toml, strategy, spec.direction, chunk))
    t0 = time.perf_counter()
    results = (executor or local_executor)(tasks)
    wall = time.perf_counter() - t0
    columns: dict[str, list] = {}
    for rows in results:
        for k, v in rows.items():
            columns.setdefault(k, []).extend(v)
    return StudyResult(pa.table(columns), spec, wall, executor_name, len(tasks))


def summary(result: StudyResult) -> dict[str, dict]:
    """Per strategy: counts, rates and quantiles of the main metrics (failed rows excluded from the quantiles)."""
    t = result.table.to_pydict()
    out: dict[str, dict] = {}
    for strategy in result.spec.strategies:
        idx = [i for i, s in enumerate(t["strategy"]) if s == strategy]
        ok = [i for i in idx if not t["failed"][i]]

        def q(col: str, ids: Sequence[int] = ok) -> dict[str, float | None]:
            vals = np.array([t[col][i] for i in ids if t[col][i] is not None], float)
            if vals.size == 0:
                return {"median": None, "p95": None, "max": None}
            return {"median": float(np.median(vals)), "p95": float(np.percentile(vals, 95)),
                    "max": float(vals.max())}

        reasons: dict[str, int] = {}
        for i in idx:
            if t["failure_reason"][i]:
                key = t["failure_reason"][i].split(":")[0]
                reasons[key] = reasons.get(key, 0) + 1
        out[strategy] = {
            "samples": len(idx), "failed": len(idx) - len(ok),
            "engaged": sum(1 for i in idx if t["engaged"][i]),
            "clashes": sum(1 for i in ok if (t["clash_events"][i] or 0) > 0),
            "peak_axial_force_n": q("peak_axial_force_n"), "shift_time_s": q("shift_time_s"),
            "peak_circumferential_torque_n_m": q("peak_circumferential_torque_n_m"),
            "failure_reasons": reasons,
        }
    return out
