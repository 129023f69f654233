"""Command line (``nsamt_mj.cli.main``): config dump, bad configs, model export, the shift and track jobs' JSON, and a
shift's Rerun recording read back against the job's metrics."""

from __future__ import annotations

import json
import math
import tomllib
from collections import defaultdict

import mujoco
import numpy as np
import pyarrow as pa
import pytest
import rerun as rr

from nsamt_mj import params as params_mod
from nsamt_mj.cli import DEFAULT_INITIAL_ANGLE_DEG, main
from nsamt_mj.controllers.sequencer import ShiftSequencer
from nsamt_mj.model import MODEL_XML, compile_model
from nsamt_mj.params import Params
from nsamt_mj.shift import run_shift

P = Params()
SHIFT_KEYS = {"shift_time_s", "engagement_time_s", "peak_axial_force_n", "peak_circumferential_torque_n_m",
              "clash_events", "engaged", "tracking_rms_mm"}
TRACK_KEYS = {"rms_error_mm", "max_error_mm", "settling_time_ms", "max_abs_voltage_v"}


def _run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out = capsys.readouterr()
    return code, out.out, out.err


def test_config_dump_is_the_default_toml(capsys):
    code, out, _ = _run(capsys, "config", "dump")
    assert code == 0
    assert out == params_mod.dumps(Params())
    assert tomllib.loads(out) == tomllib.loads(params_mod.dumps(Params()))
    assert params_mod.from_dict(tomllib.loads(out)) == Params()  # the dump round-trips


def test_config_dump_applies_a_partial_config(capsys, tmp_path):
    path = tmp_path / "ok.toml"
    path.write_text("[teeth]\ntooth_count = 18\n")
    code, out, _ = _run(capsys, "config", "dump", "--config", str(path))
    assert code == 0
    assert params_mod.from_dict(tomllib.loads(out)) == Params().replace(teeth={"tooth_count": 18})


@pytest.mark.parametrize(("text", "named"), [
    ("[teeth]\ntooth_cnt = 18\n", "teeth.tooth_cnt"),
    ("[gearbox]\nratio = 2\n", "'gearbox'"),
    ("[teeth]\ntooth_count = 1\n", "teeth.tooth_count"),
])
def test_bad_config_exits_2_naming_the_key(capsys, tmp_path, text, named):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    code, out, err = _run(capsys, "config", "dump", "--config", str(path))
    assert code == 2
    assert out == ""
    assert err.startswith("nsamt-mj: error:")
    assert named in err


def test_model_writes_a_loadable_mjcf(capsys, tmp_path):
    code, out, _ = _run(capsys, "model", "--out", str(tmp_path))
    assert code == 0
    path = tmp_path / MODEL_XML
    assert str(path) in out
    loaded = mujoco.MjModel.from_xml_path(str(path))
    compiled = compile_model(P)
    for field in ("nq", "nv", "nu", "na", "ngeom", "neq", "nsensordata"):
        assert getattr(loaded, field) == getattr(compiled, field), field
    np.testing.assert_array_equal(loaded.eq_data, compiled.eq_data)


def test_shift_json(capsys, tmp_path):
    code, out, _ = _run(capsys, "shift", "--json", "--headless", "--no-figures", "--strategy", "active",
                        "--out", str(tmp_path))
    assert code == 0
    result = json.loads(out)
    assert set(result) == {"active"}
    active = result["active"]
    assert SHIFT_KEYS <= set(active)
    assert active["engaged"] is True and active["clash_events"] == 0
    assert 0 < active["shift_time_s"] <= 0.350
    assert 0 < active["engagement_time_s"] < active["shift_time_s"]
    assert active["tracking_rms_mm"] <= 0.05
    written = json.loads((tmp_path / "shift_up_metrics.json").read_text())
    for key in SHIFT_KEYS:
        assert written["active"][key] == active[key], key
    assert not list(tmp_path.glob("*.png")) and not list(tmp_path.glob("*.rrd"))


def test_track_json(capsys, tmp_path):
    code, out, _ = _run(capsys, "track", "--json", "--headless", "--no-figures", "--out", str(tmp_path))
    assert code == 0
    result = json.loads(out)
    assert set(result) == {"backstepping", "pid", "eso_disturbance_correlation"}
    for law in ("backstepping", "pid"):
        assert TRACK_KEYS <= set(result[law]), law
        assert result[law]["max_abs_voltage_v"] <= P.shift_actuator.supply_voltage_v
        assert result[law]["max_error_mm"] >= result[law]["rms_error_mm"]
    assert result["backstepping"]["rms_error_mm"] <= 0.05
    assert result["pid"]["rms_error_mm"] >= 5 * result["backstepping"]["rms_error_mm"]
    assert result["eso_disturbance_correlation"] >= 0.9
    assert json.loads((tmp_path / "tracking_metrics.json").read_text())["backstepping"] == result["backstepping"]


def _temporal(path) -> dict[str, pa.Table]:
    """Temporal data of a .rrd per entity, one table sorted by step."""
    batches = defaultdict(list)
    for chunk in rr.chunk.RrdReader(path).store().stream():
        if not chunk.is_static:
            batches[chunk.entity_path].append(pa.Table.from_batches([chunk.to_record_batch()]))
    return {e: pa.concat_tables(b).sort_by("step") for e, b in batches.items()}


def _scalars(table: pa.Table, width: int) -> np.ndarray:
    return (table.column("Scalars:scalars").combine_chunks().flatten().to_numpy(zero_copy_only=False)
            .reshape(len(table), width))


def test_shift_recording_matches_the_metrics(capsys, tmp_path):
    saved = tmp_path / "x.rrd"
    code, out, _ = _run(capsys, "shift", "--json", "--save", str(saved), "--no-figures",
                        "--strategy", "active", "--out", str(tmp_path))
    assert code == 0
    active = json.loads(out)["active"]
    assert saved.exists() and not (tmp_path / "shift_up.rrd").exists()

    # The same shift in-process (deterministic): the JSON is its summary, and it gives the physics step count.
    run = run_shift(P, "active", [math.radians(DEFAULT_INITIAL_ANGLE_DEG)], trace_sim=None)
    summary = run.metrics.summary(0)
    for key in SHIFT_KEYS | {"peak_loaded_axial_force_n"}:
        assert active[key] == summary[key], key

    tables = _temporal(saved)
    axial = tables["/plots/contact/axial_force_n"]
    assert len(axial) == run.run.steps
    np.testing.assert_array_equal(axial.column("step").to_numpy(), np.arange(1, run.run.steps + 1))
    ring2 = _scalars(axial, 2)[:, 1]
    # Every step is logged, so the file's whole-run maximum is the metrics' whole-run peak (the loaded one, which
    # includes the flanks' friction under torque); the engagement-window peak is the maximum over the steps with
    # the sleeve between neutral and the engaged position, which the file has too.
    assert ring2.max() > 100.0, "flank friction under load must show for this to mean much"
    assert ring2.max() == active["peak_loaded_axial_force_n"]
    sleeve = _scalars(tables["/plots/actuator/sleeve_position_m"], 2)[:, 0]
    window = (sleeve >= 0.0) & (sleeve < ShiftSequencer(P, 1).xi_engaged)
    assert window.any()
    assert max(float(ring2[window].max()), 0.0) == active["peak_axial_force_n"]
