"""Monte Carlo studies: reproducible from the seed, the same on any executor, chunking and after an interruption,
failures recorded as rows, bad specs refused before anything runs. Tiny studies: every shift costs ~1 s of CPU."""

import functools
import io
import json
import time

import numpy as np
import pyarrow.parquet as pq
import pytest

from nsamt_mj import geometry, shift
from nsamt_mj import params as params_mod
from nsamt_mj.cli import main
from nsamt_mj.errors import ParameterError
from nsamt_mj.params import Params
from nsamt_mj.study import (
    Distribution,
    Progress,
    SchedulerUnreachableError,
    StudyInterrupted,
    StudySpec,
    dask_executor,
    load_spec,
    local_executor,
    plan_study,
    run_chunk,
    run_study,
    study_job,
    summary,
)

P = Params()
SPEC = StudySpec(samples=3, seed=7, strategies=("active",), chunk_size=2)


def _inputs(plan):
    rows = {}
    for c in plan.chunks:
        for k, v in c.rows.items():
            rows.setdefault(k, []).extend(v)
    return {k: np.asarray(v) for k, v in rows.items()}


def test_samples_are_reproducible_and_within_their_ranges():
    a, b = _inputs(plan_study(P, SPEC)), _inputs(plan_study(P, SPEC))
    for k in a:
        np.testing.assert_array_equal(a[k], b[k])
    pitch = geometry.pitch_rad(P.teeth)
    assert np.all(np.abs(a["initial_angle_rad"]) <= pitch / 2)
    lo, hi = SPEC.output_speed_range_rad_per_s
    assert np.all((a["output_speed_rad_per_s"] >= lo) & (a["output_speed_rad_per_s"] <= hi))
    other = _inputs(plan_study(P, StudySpec(samples=3, seed=8)))
    assert not np.array_equal(other["initial_angle_rad"], a["initial_angle_rad"])


def test_distributions_and_grids_expand_as_documented():
    spec = StudySpec(samples=2, seed=0, strategies=("conventional",), chunk_size=8, parameters={
        "teeth.tooth_count": Distribution("grid", (18, 24)),
        "contact.friction_coefficient": Distribution("list", (0.05, 0.1, 0.2)),
        "shift_actuator.resistance_ohm": Distribution("normal", (P.shift_actuator.resistance_ohm, 0.0)),
        "sensors.resolver_latency_s": Distribution("fixed", (0.0,))},
        inputs={"road_load_n_m": Distribution("fixed", (10.0,))})
    plan = plan_study(P, spec)
    rows = _inputs(plan)
    assert rows["teeth.tooth_count"].tolist() == [18, 18, 24, 24]  # each grid point gets every sample
    assert rows["contact.friction_coefficient"].tolist() == [0.05, 0.1, 0.2, 0.05]
    assert np.all(rows["road_load_n_m"] == 10.0)
    # the default angle is uniform over each sample's own pitch
    assert np.all(np.abs(rows["initial_angle_rad"][:2]) <= np.pi / 18)
    assert plan.models == 4 and len(plan.chunks) == 4  # (tooth count, friction) pairs are all different
    again = StudySpec.from_dict(json.loads(json.dumps(spec.to_dict())))
    assert again == spec


@pytest.fixture(scope="module")
def full(tmp_path_factory):
    return run_study(P, SPEC, out_dir=tmp_path_factory.mktemp("full"))


def test_active_shifts_of_a_study_engage_without_clash(full):
    t = full.table.to_pydict()
    assert t["engaged"] == [True] * 3 and t["failed"] == [False] * 3
    assert all(c == 0 for c in t["clash_events"])
    dt = P.simulation.timestep_s
    assert all(0.2 / dt < n < 1.0 / dt for n in t["physics_steps"])  # a shift takes a few hundred ms
    s = summary(full)["active"]
    assert s["samples"] == 3 and s["engaged"] == 3 and s["clashes"] == 0 and s["failed"] == 0
    median = s["shift_time_s"]["median"]
    assert median == pytest.approx(float(np.median(t["shift_time_s"])))
    stored = pq.read_table(full.out_dir / "study.parquet")
    assert stored.equals(full.table)
    meta = stored.schema.metadata
    assert json.loads(meta[b"nsamt_mj.spec"])["seed"] == 7
    assert params_mod.from_dict(__import__("tomllib").loads(meta[b"nsamt_mj.params"].decode())) == P
    assert meta[b"nsamt_mj.code_version"]
    assert sorted(p.name for p in (full.out_dir / "chunks").iterdir()) == ["active-00000.parquet",
                                                                           "active-00001.parquet"]


def test_resume_after_an_interruption_gives_the_same_table(full, tmp_path):
    def killed_after_the_first_chunk(chunks):
        for i, chunk in enumerate(chunks):
            if i == 1:
                raise KeyboardInterrupt
            yield i, run_chunk(chunk)

    with pytest.raises(StudyInterrupted, match=r"interrupted after 1 of 2 chunks.*--resume") as info:
        run_study(P, SPEC, executor=killed_after_the_first_chunk, out_dir=tmp_path)
    assert info.value.by_user
    assert [p.name for p in (tmp_path / "chunks").iterdir()] == ["active-00000.parquet"]
    assert not (tmp_path / "study.parquet").exists()
    resumed = run_study(P, SPEC, out_dir=tmp_path, resume=True)
    assert resumed.chunks_run == 1
    assert resumed.table.equals(full.table)  # bit for bit
    with pytest.raises(ParameterError, match="another spec"):
        run_study(P, StudySpec(samples=3, seed=8, strategies=("active",), chunk_size=2), out_dir=tmp_path,
                  resume=True)


def test_an_executor_error_stops_the_study_with_its_reason(tmp_path):
    def broken(chunks):
        raise RuntimeError("worker lost")
        yield

    with pytest.raises(StudyInterrupted, match="stopped by RuntimeError: worker lost after 0 of 2") as info:
        run_study(P, SPEC, executor=broken, out_dir=tmp_path)
    assert not info.value.by_user


def test_the_table_does_not_depend_on_the_executor(full):
    # The same chunks on a Dask worker process give the same table, bit for bit, as locally.
    run, close, _ = dask_executor(None)
    try:
        remote = run_study(P, SPEC, executor=run, executor_name="dask")
    finally:
        close()
    assert remote.chunks == 2
    assert remote.table.equals(full.table)


def test_an_unreachable_scheduler_is_a_named_error_after_a_short_timeout():
    t0 = time.perf_counter()
    with pytest.raises(SchedulerUnreachableError, match=r"tcp://127\.0\.0\.1:1"):
        dask_executor("tcp://127.0.0.1:1", timeout_s=1.0)
    assert time.perf_counter() - t0 < 8.0


class _Diverging(shift.ShiftSequencer):
    """Simulation 1 gets a NaN shift voltage from 30 ms on (MuJoCo reports it; the others run on)."""

    def step(self, meas):
        cmd = super().step(meas)
        if self.nsim > 1 and meas.time_s[1] > 0.03:
            cmd.shift_voltage_v = np.array(cmd.shift_voltage_v, float)
            cmd.shift_voltage_v[1] = np.nan
        return cmd


def test_a_failing_chunk_and_a_diverging_simulation_are_recorded_and_the_others_finish(monkeypatch, tmp_path):
    monkeypatch.setattr(shift, "ShiftSequencer", _Diverging)
    bad = params_mod.dumps(P).replace("tooth_count = 24", "tooth_count = 1")

    def executor(chunks):
        for i, chunk in enumerate(chunks):
            if i == 1:
                chunk = type(chunk)(chunk.chunk_id, bad, chunk.strategy, chunk.direction, chunk.rows)
            yield i, run_chunk(chunk)

    result, summ = study_job(P, SPEC, out_dir=tmp_path, executor=executor, progress="off", figures_on=False)
    t = result.table.to_pydict()
    assert t["failed"] == [False, True, True]
    assert t["engaged"][0] is True and t["failure_reason"][0] is None
    assert "MuJoCo" in t["failure_reason"][1]
    assert t["failure_reason"][2].startswith("chunk error: ParameterError") and "teeth.tooth_count" in \
        t["failure_reason"][2]
    assert summ["totals"]["failed"] == 2 and summ["totals"]["failed_chunks"] == 1
    assert summ["active"]["failure_reasons"]["chunk error"] == 1
    assert json.loads((tmp_path / "study_summary.json").read_text())["totals"]["failed"] == 2


def test_a_geometry_sweep_builds_one_model_per_geometry(monkeypatch, tmp_path):
    built = []
    compile_model = shift.compile_model

    def counting(params):
        built.append(params.teeth.tooth_count)
        return compile_model(params)

    monkeypatch.setattr(shift, "compile_model", counting)
    spec = StudySpec(samples=1, seed=3, strategies=("conventional",), chunk_size=8,
                     parameters={"teeth.tooth_count": Distribution("grid", (20, 24))})
    in_process = functools.partial(local_executor, workers=1)  # the count is kept in this process
    result, summ = study_job(P, spec, out_dir=tmp_path, executor=in_process, progress="off")
    assert sorted(built) == [20, 24]
    assert result.table["teeth.tooth_count"].to_pylist() == [20, 24]
    assert summ["totals"]["models"] == 2
    names = {p.rsplit("/", 1)[-1] for p in summ["figures"]}
    assert {"study_peak_axial_force.png", "study_shiftability_map.png", "study_time_cdfs.png",
            "study_clash_vs_teeth_tooth_count.png", "study_clash_vs_backlash_rad.png"} <= names
    backlash = result.table["backlash_rad"].to_pylist()
    assert backlash[0] > backlash[1] > 0  # fewer teeth of the same width: more backlash


def _never_run(*args, **kwargs):
    raise AssertionError("a refused spec must not simulate")


@pytest.mark.parametrize(("text", "word"), [
    ('[parameters]\n"teeth.no_such_field" = 1.0\n', "teeth.no_such_field"),
    ('[parameters]\n"gears.tooth_count" = 1.0\n', "no group 'gears'"),
    ('[inputs]\nwheel_speed = 1.0\n', "unknown input 'wheel_speed'"),
    ('[parameters]\n"contact.friction_coefficient" = {dist = "beta", a = 1}\n', "unknown distribution 'beta'"),
    ('[parameters]\n"contact.friction_coefficient" = {dist = "uniform", low = 0.1}\n', "missing: high"),
    ('[parameters]\n"teeth.tooth_count" = {dist = "grid", values = [24, 1]}\n', "teeth.tooth_count"),
    ('[parameters]\n"teeth.tooth_count" = {dist = "normal", mean = 24, std = 1}\n', "teeth.tooth_count"),
    ("samples = 4\ncolour = 'red'\n", "unknown key"),
    ("seed = -1\n", "seed"),
])
def test_a_bad_spec_is_refused_before_anything_runs(tmp_path, monkeypatch, text, word):
    monkeypatch.setattr("nsamt_mj.study.run_shift", _never_run)
    f = tmp_path / "spec.toml"
    f.write_text(text)
    with pytest.raises(ParameterError, match=word):
        run_study(P, load_spec(f), out_dir=tmp_path / "out")
    assert not (tmp_path / "out" / "chunks").exists() or not any((tmp_path / "out" / "chunks").iterdir())


@pytest.mark.parametrize(("kw", "word"), [({"samples": 0}, "samples"), ({"chunk_size": 0}, "chunk_size"),
                                          ({"seed": -1}, "seed"), ({"strategies": ("foo",)}, "strategy"),
                                          ({"output_speed_range_rad_per_s": (0.0, 10.0)}, "output_speed_range"),
                                          ({"road_load_range_n_m": (5.0, 1.0)}, "road_load_range")])
def test_bad_specs_are_rejected(kw, word):
    with pytest.raises(ParameterError, match=word):
        StudySpec(**kw)


def test_progress_lines_say_shifts_per_second_and_eta():
    out = io.StringIO()
    bar = Progress(10, mode="lines", stream=out, period_s=0.0)
    bar.update(4)
    bar.update(6)
    bar.close()
    lines = out.getvalue().splitlines()
    assert lines[0].startswith("study: 4/10 shifts (40 %)") and "shifts/s" in lines[0] and "ETA" in lines[0]
    assert lines[-1].startswith("study: 10/10")


def test_study_command_refuses_a_bad_spec_and_reports_ctrl_c(tmp_path, capsys, monkeypatch):
    spec = tmp_path / "spec.toml"
    spec.write_text('[parameters]\n"teeth.no_such_field" = 1.0\n')
    assert main(["study", "--spec", str(spec), "--out", str(tmp_path / "a")]) == 2
    assert "teeth.no_such_field" in capsys.readouterr().err
    assert main(["study", "--resume", str(tmp_path / "nothing"), "--progress", "off"]) == 2
    assert "not a study folder" in capsys.readouterr().err

    def interrupted(chunk):
        raise KeyboardInterrupt

    monkeypatch.setattr("nsamt_mj.study.run_chunk", interrupted)
    assert main(["study", "--samples", "1", "--strategy", "active", "--out", str(tmp_path / "b"),
                 "--progress", "off"]) == 130
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "interrupted after 0 of 1 chunks" in err[0] and "--resume" in err[0]


def test_study_command_writes_parquet_and_json(tmp_path, capsys):
    rc = main(["study", "--samples", "2", "--strategy", "active", "--chunk-size", "2", "--out", str(tmp_path),
               "--json"])
    assert rc == 0
    out = json.loads(capsys.readouterr().out)
    assert out["active"]["samples"] == 2 and out["active"]["engaged"] == 2
    table = pq.read_table(tmp_path / "study.parquet")
    assert table.num_rows == 2 and b"nsamt_mj.spec" in table.schema.metadata
