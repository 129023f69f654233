"""Rerun recording: what is written to the .rrd, read back, equals what the simulation computed.

One short closed-loop run (a constant shift voltage pushing the sleeve out of gear 1 into ring 2, tooth facing
tooth, so the tips clash) is recorded to a file and read back with ``rr.chunk.RrdReader``; a
:class:`~nsamt_mj.sim.TraceRecorder` on the same run is the reference.
"""

from __future__ import annotations

import argparse
import contextlib
import enum
import os
import signal
import socket
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path

import mujoco
import numpy as np
import pyarrow as pa
import pytest
import rerun as rr

import nsamt_mj.rerun as rl
from nsamt_mj import geometry
from nsamt_mj.errors import NsamtError, ParameterError
from nsamt_mj.interfaces import Commands, RunResult
from nsamt_mj.model import JOINTS, compile_model
from nsamt_mj.params import Params
from nsamt_mj.rerun import sinks
from nsamt_mj.sim import ClosedLoop, Trace, TraceRecorder
from nsamt_mj.state import make_state

P = Params()
DURATION_S = 0.045  # the sleeve leaves gear 1 at 0.15 m/s and meets ring 2's tips after ~30 ms
CLASH_AFTER_S = 0.02


class Phase(enum.IntEnum):
    PUSH = 0
    CLASH_EXPECTED = 1


class ConstantPush:
    """Constant shift voltage (nsim,) [V], no drive torque; signals: a phase that changes once and a reference."""

    def __init__(self, voltage_v: np.ndarray) -> None:
        self.voltage_v = np.asarray(voltage_v, float)
        self.done = np.zeros(len(self.voltage_v), bool)

    def step(self, meas) -> Commands:
        n = len(self.voltage_v)
        phase = Phase.CLASH_EXPECTED if meas.time_s[0] >= CLASH_AFTER_S else Phase.PUSH
        ratio, pitch = P.driveline.gear2_ratio, geometry.pitch_rad(P.teeth)
        delta_omega = meas.output_speed_rad_per_s - meas.motor_speed_rad_per_s / ratio
        delta_theta = meas.output_angle_rad - meas.motor_angle_rad / ratio
        return Commands(shift_voltage_v=self.voltage_v.copy(), drive_torque_demand_n_m=np.zeros(n),
                        signals={"phase": np.full(n, int(phase)),
                                 "sleeve_reference_m": np.full(n, 1e-3 * meas.time_s[0]),
                                 "delta_omega_rad_per_s": delta_omega,
                                 "delta_theta_rad": (delta_theta + pitch / 2) % pitch - pitch / 2})


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return compile_model(P)


def _initial(model: mujoco.MjModel, speeds_m_per_s: list[float]):
    layout = geometry.axial_layout(P.teeth)
    return make_state(model, P, sleeve_position_m=-layout.engaged_m, output_speed_rad_per_s=0.0,
                      motor_speed_rad_per_s=0.0, relative_angle_ring2_rad=geometry.pitch_rad(P.teeth) / 2,
                      sleeve_speed_m_per_s=np.asarray(speeds_m_per_s))


def _record(model, tmp_path: Path, speeds: list[float], volts: list[float], sim: int, name: str
            ) -> tuple[Path, RunResult, Trace, Trace]:
    """Run once with a RerunObserver on ``sim`` saving to a file; return (file, result, trace of sim, trace of 0)."""
    path = tmp_path / f"{name}.rrd"
    recordings = rl.Recordings.to_file(path, application_id="nsamt_mj_test")
    rec = recordings.start(name)
    loop = ClosedLoop(model, P, len(speeds))
    # Small blocks: several flushes and a partial one at close, so step numbers and phases must carry across blocks.
    obs = rl.RerunObserver(loop, sim, recording=rec, flush_every_ticks=7, phase_names=Phase)
    ref, ref0 = TraceRecorder(loop, sim), TraceRecorder(loop, 0)
    result = loop.run(ConstantPush(np.asarray(volts)), _initial(model, speeds), DURATION_S, [obs, ref, ref0])
    obs.close()
    assert recordings.finish() == [path]
    return path, result, ref.trace(), ref0.trace()


@pytest.fixture(scope="module")
def single(model, tmp_path_factory):
    return _record(model, tmp_path_factory.mktemp("rrd"), [0.15], [12.0], 0, "single")


def _read(path: Path) -> tuple[dict[str, pa.Table], dict[str, list[pa.RecordBatch]]]:
    """Temporal data per entity as one table sorted by step, and the static record batches per entity."""
    temporal, static = defaultdict(list), defaultdict(list)
    for chunk in rr.chunk.RrdReader(path).store().stream():
        (static if chunk.is_static else temporal)[chunk.entity_path].append(chunk.to_record_batch())
    tables = {entity: pa.concat_tables([pa.Table.from_batches([b]) for b in batches]).sort_by("step")
              for entity, batches in temporal.items()}
    return tables, static


def _lists(table: pa.Table, column: str, width: int) -> np.ndarray:
    """A list column with ``width`` values per row as (rows, width)."""
    return table.column(column).combine_chunks().flatten().to_numpy(zero_copy_only=False).reshape(len(table), width)


def _vectors(column: pa.Array | pa.ChunkedArray) -> np.ndarray:
    """All fixed-size vectors of a list-of-vectors column, rows concatenated, as float64 (m, width)."""
    lists = column.combine_chunks() if isinstance(column, pa.ChunkedArray) else column
    vectors = lists.flatten()
    return vectors.flatten().to_numpy(zero_copy_only=False).astype(float).reshape(len(vectors), -1)


def test_logged_poses_are_mujocos(single, model):
    """Every body's logged transform is the pose MuJoCo recorded in the rollout (xpos, xquat), at every step."""
    path, _, trace, _ = single
    tables, _ = _read(path)
    for body in rl.BODIES:
        b = model.body(body).id
        table = tables[f"/world/{body}"]
        quat = _vectors(table.column("Transform3D:quaternion"))[:, [3, 0, 1, 2]]
        np.testing.assert_allclose(quat, trace["body_quaternion_wxyz"][:, b], atol=1e-7)  # float32 in the file
        if "Transform3D:translation" in table.column_names:
            np.testing.assert_allclose(_vectors(table.column("Transform3D:translation")),
                                       trace["body_position_m"][:, b], atol=1e-9)
        else:
            assert not np.any(trace["body_position_m"][:, b]), body


def test_entities_and_one_row_per_physics_step(single):
    path, result, trace, _ = single
    tables, static = _read(path)
    assert {f"/{e}" for e in rl.PER_STEP_ENTITIES} <= set(tables)
    for body in ("sleeve", "ring1", "ring2"):
        assert f"/world/{body}/teeth" in static
    for entity in ("/world", "/world/output_shaft/visual/0", "/world/drive_motor/visual/0",
                   "/world/shift_shaft/visual/0", "/notes/units"):
        assert entity in static
    assert result.steps == trace.nstep > 0
    for entity in rl.PER_STEP_ENTITIES:
        table = tables[f"/{entity}"]
        assert len(table) == result.steps, entity
        np.testing.assert_array_equal(table.column("step").to_numpy(), np.arange(1, result.steps + 1))
    nanos = tables["/world/sleeve"].column("sim_time").cast(pa.int64()).to_numpy()
    np.testing.assert_array_equal(nanos, np.rint(trace["time_s"] * 1e9).astype(np.int64))
    assert rr.chunk.RrdReader(path).blueprints(), "the default blueprint goes with the file"


def test_logged_contact_forces_equal_the_trace(single):
    path, _, trace, _ = single
    tables, _ = _read(path)
    axial = _lists(tables["/plots/contact/axial_force_n"], "Scalars:scalars", 2)
    assert trace["axial_force_ring2_n"].max() > 100.0, "the run must clash on ring 2 for this test to mean much"
    assert axial[:, 1].max() == trace["axial_force_ring2_n"].max()
    np.testing.assert_array_equal(axial[:, 0], trace["axial_force_ring1_n"])
    np.testing.assert_array_equal(axial[:, 1], trace["axial_force_ring2_n"])
    torque = _lists(tables["/plots/contact/circumferential_torque_n_m"], "Scalars:scalars", 2)
    np.testing.assert_array_equal(torque[:, 1], trace["circumferential_torque_ring2_n_m"])

    # Contact points and arrows: exactly the found slots, the arrows the force at the fixed scale.
    table = tables["/world/contacts/ring2"]
    found = trace["contact_found_ring2"]
    lengths = table.column("Points3D:positions").combine_chunks().value_lengths().to_numpy()
    np.testing.assert_array_equal(lengths, found.sum(axis=1))
    origins = _vectors(table.column("Arrows3D:origins"))
    vectors = _vectors(table.column("Arrows3D:vectors"))
    np.testing.assert_allclose(origins, trace["contact_pos_ring2_m"][found], rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(vectors, trace["contact_force_ring2_n"][found] * rl.ARROW_SCALE_M_PER_N,
                               rtol=1e-6, atol=1e-9)


def test_logged_signals_and_phase_changes(single):
    path, _, trace, _ = single
    tables, _ = _read(path)
    position = _lists(tables["/plots/actuator/sleeve_position_m"], "Scalars:scalars", 2)
    np.testing.assert_array_equal(position[:, 0], trace["sleeve_position_m"])
    np.testing.assert_array_equal(position[:, 1], trace["signal/sleeve_reference_m"])
    error = _lists(tables["/plots/actuator/tracking_error_m"], "Scalars:scalars", 2)
    np.testing.assert_array_equal(error[:, 0], trace["sleeve_travel_sensor_m"] - trace["signal/sleeve_reference_m"])
    np.testing.assert_array_equal(error[:, 1], trace["sleeve_position_m"] - trace["signal/sleeve_reference_m"])
    drive = _lists(tables["/plots/sync/drive_torque_n_m"], "Scalars:scalars", 2)
    np.testing.assert_array_equal(drive[:, 1], trace["drive_torque_n_m"])
    delta_theta = _lists(tables["/plots/sync/delta_theta_rad"], "Scalars:scalars", 1)[:, 0]
    np.testing.assert_array_equal(delta_theta, trace["signal/delta_theta_rad"])

    phases = tables["/log/phase"]
    assert phases.column("TextLog:text").to_pylist() == [["PUSH (0)"], ["CLASH_EXPECTED (1)"]]
    first_clash_step = int(np.argmax(trace["signal/phase"] == 1)) + 1
    assert phases.column("step").to_pylist() == [1, first_clash_step]


def test_logged_vehicle_acceleration_and_jerk_equal_the_trace(single):
    """Sent in blocks of 7 ticks, the low-pass filter's state carries across them: the same as one trace."""
    path, _, trace, _ = single
    tables, _ = _read(path)
    acc = _lists(tables["/plots/vehicle/acceleration_m_per_s2"], "Scalars:scalars", 2)
    np.testing.assert_array_equal(acc[:, 0], trace["vehicle_acceleration_m_per_s2"])
    np.testing.assert_array_equal(acc[:, 1], trace["vehicle_acceleration_filtered_m_per_s2"])
    jerk = _lists(tables["/plots/vehicle/jerk_m_per_s3"], "Scalars:scalars", 1)[:, 0]
    np.testing.assert_array_equal(jerk, trace["vehicle_jerk_m_per_s3"])
    assert np.abs(jerk).max() > 0.0
    torque = _lists(tables["/plots/vehicle/half_shaft_torque_n_m"], "Scalars:scalars", 1)[:, 0]
    np.testing.assert_array_equal(torque, trace["half_shaft_torque_n_m"])


def test_logged_poses_place_the_meshes_where_mujoco_collides(single, model):
    """Static tooth vertices moved by the logged per-step pose = MuJoCo's geom vertices in the world."""
    path, result, trace, _ = single
    tables, static = _read(path)
    k = result.steps - 1  # the last step, sleeve pressed on ring 2
    data = mujoco.MjData(model)
    for j in JOINTS:  # the poses are those of the state the step starts from: the one after step k − 1
        unit = "m" if j == "sleeve" else "rad"
        data.qpos[model.joint(j).qposadr[0]] = trace[f"{j}_position_{unit}"][k - 1]
    mujoco.mj_kinematics(model, data)
    for body in ("sleeve", "ring2"):
        table = tables[f"/world/{body}"]
        quat_xyzw = _vectors(table.column("Transform3D:quaternion"))[k]
        translated = "Transform3D:translation" in table.column_names
        assert translated == (body == "sleeve")  # the rings turn in place: rotation only
        pos = _vectors(table.column("Transform3D:translation"))[k] if translated else np.zeros(3)
        rot = np.zeros(9)
        mujoco.mju_quat2Mat(rot, quat_xyzw[[3, 0, 1, 2]])
        local = _vectors(static[f"/world/{body}/teeth"][0].column("Mesh3D:vertex_positions"))
        logged_world = pos + local @ rot.reshape(3, 3).T
        expected = []
        for g in range(model.ngeom):
            if model.geom_bodyid[g] != model.body(body).id or model.geom_type[g] != mujoco.mjtGeom.mjGEOM_MESH:
                continue
            mesh = model.geom_dataid[g]
            verts = model.mesh_vert[model.mesh_vertadr[mesh]:model.mesh_vertadr[mesh] + model.mesh_vertnum[mesh]]
            faces = model.mesh_face[model.mesh_faceadr[mesh]:model.mesh_faceadr[mesh] + model.mesh_facenum[mesh]]
            world = data.geom_xpos[g] + verts @ data.geom_xmat[g].reshape(3, 3).T
            expected.append(world[faces].reshape(-1, 3))
        np.testing.assert_allclose(logged_world, np.concatenate(expected), atol=2e-7)  # float32 in the file


def test_records_the_chosen_simulation_of_a_batch(model, tmp_path):
    path, result, trace1, trace0 = _record(model, tmp_path, [0.1, 0.15, 0.2], [12.0, 10.0, 8.0], 1, "batch")
    tables, _ = _read(path)
    position = _lists(tables["/plots/actuator/sleeve_position_m"], "Scalars:scalars", 2)[:, 0]
    assert len(position) == result.steps
    np.testing.assert_array_equal(position, trace1["sleeve_position_m"])
    assert not np.array_equal(position, trace0["sleeve_position_m"])
    axial = _lists(tables["/plots/contact/axial_force_n"], "Scalars:scalars", 2)[:, 1]
    assert axial.max() == trace1["axial_force_ring2_n"].max()


@pytest.mark.parametrize("sim", [3, -1, 1.0, True])
def test_bad_simulation_index(model, sim):
    loop = ClosedLoop(model, P, 3)
    rec = rr.RecordingStream("nsamt_mj_test")  # buffered sink: nothing leaves the process
    with pytest.raises(ParameterError, match=r"sim = .* valid range \[0, 2\]"):
        rl.RerunObserver(loop, sim, recording=rec)


def test_log_trace_sends_the_same_columns(single, model, tmp_path):
    path, result, trace, _ = single
    out = tmp_path / "trace.rrd"
    recordings = rl.Recordings.to_file(out, application_id="nsamt_mj_test")
    rec = recordings.start("from a trace")
    assert rl.log_trace(trace, model=model, recording=rec, phase_names={0: "push", 1: "clash"},
                        block_steps=1000) == result.steps
    recordings.finish()
    got, _ = _read(out)
    observed, _ = _read(path)
    for entity in rl.PER_STEP_ENTITIES:
        assert len(got[f"/{entity}"]) == result.steps, entity
    for entity in ("/plots/contact/axial_force_n", "/world/sleeve", "/world/contacts/ring2"):
        for column in got[entity].column_names:
            if column != "rerun.controls.RowId":
                assert got[entity].column(column).equals(observed[entity].column(column)), (entity, column)
    assert got["/log/phase"].column("TextLog:text").to_pylist() == [["push (0)"], ["clash (1)"]]

    # A controller without a reference or a Δω signal: those series (and the tracking error) are left out.
    absent = {"signal/sleeve_reference_m", "signal/delta_omega_rad_per_s"}
    partial = Trace({k: v for k, v in trace.columns.items() if k not in absent})
    out = tmp_path / "partial.rrd"
    recordings = rl.Recordings.to_file(out, application_id="nsamt_mj_test")
    rl.log_trace(partial, model=model, recording=recordings.start("partial trace"))
    recordings.finish()
    got, static = _read(out)
    assert "/plots/sync/delta_omega_rad_per_s" not in got and "/plots/actuator/tracking_error_m" not in got
    assert _lists(got["/plots/actuator/sleeve_position_m"], "Scalars:scalars", 1)[:, 0].max() == (
        trace["sleeve_position_m"].max())
    names = static["/plots/actuator/sleeve_position_m"][0].column("SeriesLines:names").to_pylist()
    assert names == [["x_slv"]]
    with pytest.raises(ParameterError, match="block_steps = 0"):
        rl.log_trace(trace, model=model, recording=rr.RecordingStream("nsamt_mj_test"), block_steps=0)


def _parse(argv: list[str]) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    rl.add_rerun_args(parser, default_save="<out>/x.rrd")
    return parser.parse_args(argv)


@pytest.mark.parametrize(("argv", "sink"), [
    ([], rl.Sink.SAVE), (["--headless"], rl.Sink.OFF), (["--save", "a.rrd"], rl.Sink.SAVE),
    (["--headless", "--save", "a.rrd"], rl.Sink.SAVE), (["--stdout"], rl.Sink.STDOUT),
    (["--connect"], rl.Sink.CONNECT), (["--url", "rerun+http://h:1/proxy"], rl.Sink.CONNECT),
    (["--serve"], rl.Sink.SERVE), (["--spawn"], rl.Sink.SPAWN),
])
def test_rerun_flags_choose_the_sink(argv, sink):
    """Rerun's own flags (rr.script_add_args) plus --spawn; no flag saves the command's default file."""
    assert sinks.sink_of(_parse(argv), has_default=True) is sink
    assert sinks.sink_of(_parse([]), has_default=False) is rl.Sink.OFF
    with pytest.raises(ParameterError, match="--save and --stdout both chosen"):
        sinks.sink_of(_parse(["--save", "a.rrd", "--stdout"]), has_default=True)


def test_one_file_holds_one_recording_per_run(model, tmp_path):
    """Two runs saved to one file: two recordings of the same application, distinct ids, each with its data."""
    path = tmp_path / "both.rrd"
    recordings = rl.Recordings(_parse(["--save", str(path)]))
    sent = []
    for name, speed in (("first", 0.1), ("second", 0.2)):
        loop = ClosedLoop(model, P, 1)
        obs = rl.RerunObserver(loop, 0, recording=recordings.start(name), phase_names=Phase)
        ref = TraceRecorder(loop, 0)
        loop.run(ConstantPush(np.array([12.0])), _initial(model, [speed]), 0.005, [obs, ref])
        obs.close()
        sent.append(ref.trace()["sleeve_position_m"])
    assert not path.exists(), "the file is written whole, at the end"
    assert recordings.finish() == [path]
    reader = rr.chunk.RrdReader(path)
    stores = reader.recordings()
    assert [s.application_id for s in stores] == [rl.APPLICATION_ID] * 2
    assert len({s.recording_id for s in stores}) == 2
    got = []
    for store in stores:
        batches = [c.to_record_batch() for c in reader.store(store=store).stream()
                   if c.entity_path == "/plots/actuator/sleeve_position_m" and not c.is_static]
        table = pa.Table.from_batches(batches).sort_by("step")
        got.append(_lists(table, "Scalars:scalars", 2)[:, 0])
    assert sorted(g[-1] for g in got) == sorted(s[-1] for s in sent)
    assert len(reader.blueprints()) == 2
    assert not list(tmp_path.glob(".*")), "no temporary file left behind"


def test_bad_save_paths_and_missing_viewer(tmp_path):
    with pytest.raises(ParameterError, match="does not exist"):
        rl.Recordings(_parse(["--save", str(tmp_path / "no" / "x.rrd")]))
    with pytest.raises(ParameterError, match="is a folder"):
        rl.Recordings(_parse(["--save", str(tmp_path)]))
    with pytest.raises(ParameterError, match="not a Rerun URL"):
        rl.Recordings(_parse(["--url", "http://h:1/"]))
    with pytest.raises(NsamtError, match=r"no Rerun viewer at rerun\+http://127.0.0.1:1/proxy"):
        rl.Recordings(_parse(["--url", "rerun+http://127.0.0.1:1/proxy"]), connect_timeout_s=0.5)
    assert rl.Recordings(_parse(["--headless"]), default_save=tmp_path / "x.rrd").start("off") is None


def test_connect_streams_to_a_running_server(tmp_path):
    """--url/--connect against a real Rerun gRPC server (`rerun --serve-grpc`, no display needed)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    # Its own process group: the `rerun` entry point starts the viewer binary as a child, which must end with it.
    server = subprocess.Popen([str(Path(sys.executable).with_name("rerun")), "--serve-grpc", "--port", str(port)],
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    try:
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            with contextlib.suppress(OSError), socket.create_connection(("127.0.0.1", port), timeout=0.2):
                break
            time.sleep(0.1)
        recordings = rl.Recordings(_parse(["--url", f"rerun+http://127.0.0.1:{port}/proxy"]))
        assert recordings.sink is rl.Sink.CONNECT
        rec = recordings.start("connected")
        rec.log("plots/x", rr.Scalars([1.0]), strict=True)
        assert recordings.finish() == []  # delivered (flush within the timeout), no file
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.killpg(server.pid, signal.SIGTERM)
        server.wait(timeout=10)
