"""Command line (``nsamt_mj.cli.main``): config dump, bad configs, model export, the shift and track jobs' JSON, and a
shift's Rerun recording read back against the job's metrics."""

from __future__ import annotations

import importlib.metadata
import json
import math
import re
import signal
import subprocess
import sys
import time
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
from nsamt_mj.errors import ParameterError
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
    assert active["torque_recovered"] is True
    # Numbers as numbers, in the order the phases start; every quantity's key ends in its unit.
    starts = list(active["phase_start_ms"].values())
    assert all(isinstance(t, float) for t in starts) and starts == sorted(starts)
    assert not [k for k in active if k.endswith(("_nm", "_ms_str"))]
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
    assert result["eso_disturbance_correlation"] >= 0.75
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


# --------------------------------------------------------------------------------------------------- shell errors
# Every way a user can get the command line wrong: one line on stderr naming what is wrong, a named exit status,
# never a traceback. Each case fails before anything is simulated (fast), except the two that are about results.

def _files(t):
    """The inputs the cases point at, made in the test's temporary folder ``t``."""
    (t / "folder").mkdir()
    (t / "regular").write_text("not a folder\n")
    (t / "binary.toml").write_bytes(b"\x89PNG\r\n\x1a\n\x00\xff\xfe")
    (t / "nul.toml").write_bytes(b"[teeth]\x00\n")
    (t / "two_teeth.toml").write_text("[teeth]\ntooth_count = 2\n")  # 171° of backlash: teeth that never catch
    (t / "light_sleeve.toml").write_text("[sleeve]\nmass_kg = 1e-9\n")


CASES = [
    # (id, argv with {t} for the temporary folder, exit status, stream, text the line must contain)
    ("config is a folder", "config dump --config {t}/folder", 2, "err", "is a folder; valid: a TOML file"),
    ("config is binary", "config dump --config {t}/binary.toml", 2, "err", "is not UTF-8 text"),
    ("config has a NUL", "config dump --config {t}/nul.toml", 2, "err", "is not valid TOML"),
    ("config missing", "config dump --config {t}/none.toml", 2, "err", "does not exist"),
    ("out is a file", "shift --out {t}/regular", 2, "err", "--out {t}/regular is an existing file"),
    ("out in /proc", "shift --out /proc/x", 2, "err", "--out /proc/x: cannot create the folder"),
    ("out in /sys", "track --out /sys/x", 2, "err", "--out /sys/x: cannot create the folder"),
    ("model out is a file", "model --out {t}/regular", 2, "err", "is an existing file"),
    ("study out is a file", "study --out {t}/regular", 2, "err", "is an existing file"),
    ("save in a missing folder", "shift --out {t}/o --save {t}/no/x.rrd", 2, "err",
     "--save {t}/no/x.rrd: the folder {t}/no does not exist"),
    ("save is a folder", "track --out {t}/o --save {t}/folder", 2, "err", "--save {t}/folder is a folder"),
    ("two Rerun sinks", "shift --out {t}/o --save {t}/x.rrd --stdout", 2, "err", "--save and --stdout both chosen"),
    ("connect without a viewer", "shift --out {t}/o --url rerun+http://127.0.0.1:1/proxy", 2, "err",
     "no Rerun viewer at rerun+http://127.0.0.1:1/proxy"),
    ("negative seed", "study --seed -1", 2, "err", "argument --seed: -1 is out of range; valid: an integer ≥ 0"),
    ("zero samples", "study --samples 0", 2, "err", "argument --samples: 0 is out of range"),
    ("unreachable scheduler", "study --out {t}/o --executor dask --scheduler tcp://127.0.0.1:1", 2, "err",
     "no Dask scheduler answered at tcp://127.0.0.1:1 within 3 s"),
    ("unknown check", "validate --only no_such_check", 2, "err",
     "no such check; valid: impact, chamfer, clash_sweep, actuator, timestep, round_trip, warnings, flanks"),
    ("unknown choice", "shift --strategy fast", 2, "err", "argument --strategy: invalid choice: 'fast'"),
    ("no command", "", 2, "err", "the following arguments are required: COMMAND"),
    ("angle not a number", "shift --initial-angle-deg nan", 2, "err", "'nan' is not finite"),
    ("sleeve too light to resolve", "config dump --config {t}/light_sleeve.toml", 2, "err",
     "cannot be resolved"),
    ("teeth that carry nothing", "shift --strategy conventional --no-figures --headless --out {t}/o "
     "--config {t}/two_teeth.toml", 1, "out", "torque not recovered: the target ring's teeth carry 0.0 N·m"),
]


@pytest.mark.parametrize(("argv", "status", "stream", "text"), [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_shell_errors(capsys, tmp_path, monkeypatch, argv, status, stream, text):
    _files(tmp_path)
    args = argv.format(t=tmp_path).split()
    if status == 2:  # a refused command line is refused before anything is simulated
        def no_simulation(*args, **kwargs):
            raise AssertionError("simulated before refusing the command line")

        monkeypatch.setattr("nsamt_mj.sim.ClosedLoop.run", no_simulation)
    try:
        code = main(args)
    except SystemExit as exc:  # argparse: usage errors exit from parse_args
        code = exc.code
    out, err = capsys.readouterr()
    assert code == status, (out, err)
    assert text.format(t=tmp_path) in (err if stream == "err" else out), (out, err)
    assert "Traceback" not in out + err
    if status == 2:
        assert err.count("\n") == 1 and err.startswith("nsamt-mj"), err  # one line
        assert out == ""
    if status == 2:
        assert not (tmp_path / "o").exists() or not any((tmp_path / "o").iterdir()), "refused before writing"


def test_the_light_sleeve_hint_is_a_valid_value(tmp_path):
    """The tiny-mass hint no longer proposes a timestep below the timestep's own floor: it names the mass the
    stiffness can be resolved with, and that mass is accepted."""
    with pytest.raises(ParameterError) as info:
        Params().replace(sleeve={"mass_kg": 1e-9})
    message = str(info.value)
    floor = params_mod.SimulationParams.__dataclass_fields__["timestep_s"].metadata["lo"]
    m_min = float(re.search(r"sleeve\.mass_kg ≥ ([0-9.e+-]+) kg", message).group(1))
    assert f"{floor:g} s" in message
    Params().replace(sleeve={"mass_kg": m_min * 1.01})  # the proposed value is valid
    with pytest.raises(ParameterError):
        Params().replace(sleeve={"mass_kg": m_min * 0.9})


def test_an_unexpected_error_is_one_line_with_a_hint(capsys, monkeypatch):
    def boom(args):
        raise RuntimeError("something\nbroke")

    monkeypatch.setattr("nsamt_mj.cli.cmd_config", boom)
    assert main(["config", "dump"]) == 3
    err = capsys.readouterr().err
    assert err == ("nsamt-mj: internal error: RuntimeError: something broke (a bug: please report it; --debug or "
                   "NSAMT_MJ_DEBUG=1 shows the traceback)\n")
    assert main(["--debug", "config", "dump"]) == 3
    assert "Traceback" in capsys.readouterr().err
    monkeypatch.setenv("NSAMT_MJ_DEBUG", "1")
    assert main(["config", "dump"]) == 3
    assert "Traceback" in capsys.readouterr().err


def test_help_version_and_defaults(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--help"])
    assert info.value.code == 0
    top = capsys.readouterr().out
    assert "examples:" in top and "nsamt-mj shift --stdout | rerun -" in top and "exit status:" in top
    with pytest.raises(SystemExit):
        main(["--version"])
    assert capsys.readouterr().out.strip() == f"nsamt-mj {importlib.metadata.version('nsamt_mj')}"
    for command, defaults in (("shift", ["(default: both)", "(default: 5.0)", "(default: out/shift)",
                                         "--headless", "--connect", "--serve", "--url URL", "--save PATH",
                                         "--stdout", "saved to <--out>/shift_<up|down>.rrd"]),
                              ("track", ["(default: out/track)", "--save PATH", "<--out>/track.rrd"]),
                              ("study", ["default 64", "default 0", "(default: out/study)", "(default: local)",
                                         "default 60 160", "refused after 3 s"]),
                              ("validate", ["(default: all)"]), ("model", ["(default: assets)"])):
        with pytest.raises(SystemExit):
            main([command, "--help"])
        text = " ".join(capsys.readouterr().out.split())
        for d in defaults:
            assert d in text, (command, d)
        if command in ("study", "validate", "model"):
            assert "--save" not in text and "--headless" not in text, command  # no Rerun flags where nothing records


# --------------------------------------------------------------------------------------------------- subprocesses


def _nsamt(args: list[str], cwd, **kw) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "nsamt_mj.cli", *args], cwd=cwd, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE,
                            # a test runner may ignore SIGINT; the command must see it as a terminal would send it
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL), **kw)


def test_exit_status_through_the_entry_point(tmp_path):
    proc = _nsamt(["validate", "--only", "no_such_check"], tmp_path)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 2 and out == b""
    assert err.decode().startswith("nsamt-mj: error: --only no_such_check: no such check; valid: impact")


def test_ctrl_c_is_one_line_exit_130_and_nothing_half_written(tmp_path):
    out_dir = tmp_path / "out"
    proc = _nsamt(["shift", "--out", str(out_dir)], tmp_path)
    deadline = time.monotonic() + 60
    while not out_dir.exists() and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.05)  # the folder exists once the inputs are checked, just before the simulation starts
    time.sleep(0.5)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err.decode()
    assert err.decode() == "nsamt-mj: interrupted\n"
    assert sorted(p.name for p in out_dir.iterdir()) == [], "interrupted mid-simulation: nothing written"


def test_stdout_pipes_the_recordings(tmp_path):
    proc = _nsamt(["shift", "--stdout", "--strategy", "active", "--no-figures", "--out", str(tmp_path)], tmp_path)
    out, err = proc.communicate(timeout=120)
    assert proc.returncode == 0, err.decode()
    assert "shift time (command → torque recovered)" in err.decode()  # the table went to stderr
    path = tmp_path / "piped.rrd"
    path.write_bytes(out)
    (store,) = rr.chunk.RrdReader(path).recordings()
    assert store.application_id == "nsamt_mj"
    assert [p.name for p in tmp_path.glob("*.rrd")] == ["piped.rrd"], "no file besides the piped stream"


def test_shift_sensors_flag_sets_what_the_tcu_reads(capsys, tmp_path):
    """``--sensors ideal`` runs the TCU on the exact state (and says so in the params.toml the run wrote); a value
    outside the choices is refused before anything runs."""
    code, out, _ = _run(capsys, "shift", "--json", "--headless", "--no-figures", "--strategy", "active",
                        "--sensors", "ideal", "--out", str(tmp_path))
    assert code == 0
    written = tomllib.loads((tmp_path / "params.toml").read_text())
    assert written["sensors"]["mode"] == "ideal"
    ideal = json.loads(out)["active"]
    code, out, _ = _run(capsys, "shift", "--json", "--headless", "--no-figures", "--strategy", "active",
                        "--out", str(tmp_path / "realistic"))
    assert code == 0
    realistic = json.loads(out)["active"]
    assert ideal["clash_events"] == 0 and realistic["clash_events"] == 0
    # The same plant, another TCU input: the shift differs.
    assert ideal["tips_delta_omega_rad_per_s"] != realistic["tips_delta_omega_rad_per_s"]
    with pytest.raises(SystemExit) as exc:
        main(["shift", "--sensors", "perfect"])
    assert exc.value.code == 2
    assert "--sensors" in capsys.readouterr().err
