"""Monte Carlo studies: reproducible from the seed, the same on any executor and chunking, failures recorded."""

import json

import numpy as np
import pyarrow.parquet as pq
import pytest

from nsamt_mj import geometry
from nsamt_mj import params as params_mod
from nsamt_mj.cli import main
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import Params
from nsamt_mj.study import StudySpec, dask_executor, draw_samples, local_executor, run_chunk, run_study, summary

P = Params()
SPEC = StudySpec(samples=4, seed=7, strategies=("active",), chunk_size=4)


def test_samples_are_reproducible_and_within_their_ranges():
    a, b = draw_samples(SPEC, P), draw_samples(SPEC, P)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k])
    pitch = geometry.pitch_rad(P.teeth)
    assert np.all(np.abs(a["initial_angle_rad"]) <= pitch / 2)
    lo, hi = SPEC.output_speed_range_rad_per_s
    assert np.all((a["output_speed_rad_per_s"] >= lo) & (a["output_speed_rad_per_s"] <= hi))
    other = draw_samples(StudySpec(samples=4, seed=8), P)
    assert not np.array_equal(other["initial_angle_rad"], a["initial_angle_rad"])


@pytest.fixture(scope="module")
def local():
    return run_study(P, SPEC, executor=local_executor)


def test_active_shifts_of_a_study_engage_without_clash(local):
    t = local.table.to_pydict()
    assert t["engaged"] == [True] * 4 and t["failed"] == [False] * 4
    assert all(c == 0 for c in t["clash_events"])
    s = summary(local)["active"]
    assert s["samples"] == 4 and s["engaged"] == 4 and s["clashes"] == 0


def test_the_table_does_not_depend_on_chunking_or_executor(local):
    # Every simulation is independent of its batch, so chunks of 1 on a Dask worker process give the same numbers.
    spec = StudySpec(samples=4, seed=7, strategies=("active",), chunk_size=1)
    run, close, _ = dask_executor(None)
    try:
        remote = run_study(P, spec, executor=run, executor_name="dask")
    finally:
        close()
    a, b = local.table.to_pydict(), remote.table.to_pydict()
    for col in ("sample", "peak_axial_force_n", "shift_time_s", "shift_energy_j", "tips_delta_theta_rad"):
        assert a[col] == b[col], col


def test_a_failing_chunk_is_recorded_and_the_others_finish():
    bad = params_mod.dumps(P).replace("tooth_count = 24", "tooth_count = 1")

    def executor(tasks):
        return [run_chunk(bad, *task[1:]) if k == 0 else run_chunk(*task) for k, task in enumerate(tasks)]

    spec = StudySpec(samples=2, seed=1, strategies=("active",), chunk_size=1)
    t = run_study(P, spec, executor=executor).table.to_pydict()
    assert t["failed"] == [True, False]
    assert t["failure_reason"][0].startswith("chunk error: ParameterError") and "teeth.tooth_count" in \
        t["failure_reason"][0]
    assert t["failure_reason"][1] is None and t["engaged"][1] is True


@pytest.mark.parametrize(("kw", "word"), [({"samples": 0}, "samples"), ({"chunk_size": 0}, "chunk_size"),
                                          ({"strategies": ("foo",)}, "strategy"),
                                          ({"output_speed_range_rad_per_s": (0.0, 10.0)}, "output_speed_range"),
                                          ({"road_load_range_n_m": (5.0, 1.0)}, "road_load_range")])
def test_bad_specs_are_rejected(kw, word):
    with pytest.raises(ParameterError, match=word):
        StudySpec(**kw)


def test_study_command_writes_parquet_and_json(tmp_path, capsys):
    rc = main(["study", "--samples", "2", "--strategy", "active", "--chunk-size", "2", "--out", str(tmp_path),
               "--json"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    assert out["active"]["samples"] == 2 and out["active"]["engaged"] == 2
    table = pq.read_table(tmp_path / "study.parquet")
    assert table.num_rows == 2 and b"nsamt_mj.spec" in table.schema.metadata
