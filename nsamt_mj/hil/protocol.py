"""The bench link: fixed-layout UDP packets between the plant and the controller process, on 127.0.0.1 only.

Every packet starts with the same header (little endian, 32 bytes)::

    magic "NSHL" | version u8 | kind u8 | flags u16 | seq u32 | sent_ns i64 (CLOCK_REALTIME) | sim_time_s f64

followed by a payload whose layout depends only on the kind:

- HELLO (controller → plant, repeated until answered): job fingerprint u64.
- START (plant → controller): job fingerprint u64, first tick in ns from now i64, tick period ns i64, ticks u32.
- MEAS (plant → controller, one per plant tick, ``seq`` = tick): the float64 sensor values of :data:`MEAS_FIELDS`
  (the model's exact sensors, for a loop without sensor models).
- READINGS (plant → controller, one per plant tick, ``seq`` = tick): what the sensor models deliver to a TCU
  (:class:`~nsamt_mj.interfaces.Readings`): the float64 values of :data:`READING_FIELDS`, the
  number of tone-wheel edge slots u8, and :data:`MAX_EDGES` slots of each of :data:`EDGE_FIELDS` (NaN beyond).
- CMD (controller → plant, one per controller step, ``seq`` = the measurement answered): the two commands of
  :data:`CONTROL_FIELDS`, a u32 mask of the signals present and the float64 values of :data:`SIGNALS`.
- STOP (either way): a reason code u8 (:class:`StopReason`).

The receive time of every packet is the kernel's (``SO_TIMESTAMPNS``, CLOCK_REALTIME, the clock of ``sent_ns``),
so one-way latencies do not depend on when a side drains its socket.
"""

from __future__ import annotations

import dataclasses
import enum
import hashlib
import operator
import select
import socket
import struct
import sys
import time
from dataclasses import dataclass

import numpy as np

from nsamt_mj.errors import NsamtError
from nsamt_mj.interfaces import Measurements, Readings

MAGIC = b"NSHL"
VERSION = 2
HOST = "127.0.0.1"
DEFAULT_PLANT_PORT = 47810
DEFAULT_CONTROLLER_PORT = 47811

_HEADER = struct.Struct("<4sBBHIqd")

MEAS_FIELDS = tuple(f.name for f in dataclasses.fields(Measurements) if f.name != "time_s")
"""The sensor values of a MEAS packet, in order: the fields of :class:`~nsamt_mj.interfaces.Measurements` (the
time is the header's ``sim_time_s``)."""
READING_FIELDS = ("motor_angle_rad", "motor_speed_rad_per_s", "motor_time_s", "drive_torque_n_m",
                  "drive_torque_time_s", "shift_shaft_angle_rad", "shift_shaft_time_s", "shift_motor_current_a")
"""The per-simulation values of a READINGS packet (the time is the header's ``sim_time_s``; an absent current is
NaN)."""
EDGE_FIELDS = ("output_angle_rad", "output_speed_rad_per_s", "output_time_s")
"""The tone-wheel edge columns of a READINGS packet, :data:`MAX_EDGES` slots each."""
MAX_EDGES = 16
"""Tone-wheel edges a READINGS packet carries: the default wheel (60 teeth) at the shift's 100 rad/s passes about
one per 1 ms tick; more in one tick are dropped and counted (``edges_dropped``)."""
CONTROL_FIELDS = ("shift_voltage_v", "drive_torque_demand_n_m")
"""The actuator commands of a CMD packet (the road load and the interference are the plant's own)."""
SIGNALS = ("sleeve_reference_m", "sleeve_reference_velocity_m_per_s", "sleeve_reference_acceleration_m_per_s2",
           "sleeve_reference_jerk_m_per_s3", "tracking_active", "eso_disturbance_rad_per_s3",
           "eso_shaft_speed_rad_per_s", "shift_voltage_command_v", "phase", "delta_omega_rad_per_s",
           "delta_theta_rad", "planned_arrival_s", "drive_torque_demand_n_m", "disturbance_force_n",
           "disturbance_rad_per_s3")
"""The logged controller signals a CMD packet can carry (a fixed list, so the layout is fixed)."""

_HELLO = struct.Struct("<Q")
_START = struct.Struct("<QqqI")
_MEAS = struct.Struct(f"<{len(MEAS_FIELDS)}d")
_READINGS = struct.Struct(f"<{len(READING_FIELDS)}dB{len(EDGE_FIELDS) * MAX_EDGES}d")
_READINGS_HEAD = struct.Struct(f"<{len(READING_FIELDS)}dB")
_F8 = np.dtype("<f8")
_NAN = float("nan")
_scalar_readings = operator.attrgetter(*READING_FIELDS[:-1])
"""The (nsim,) values of :data:`READING_FIELDS` but the last (the current, which may be absent)."""
_edge_columns = operator.attrgetter(*EDGE_FIELDS)
_EDGE_PADS = [struct.pack(f"<{MAX_EDGES - k}d", *[float("nan")] * (MAX_EDGES - k)) for k in range(MAX_EDGES + 1)]
"""By the number of edges kept: the NaN slots after them in one column."""
_CMD = struct.Struct(f"<{len(CONTROL_FIELDS)}dI{len(SIGNALS)}d")
_STOP = struct.Struct("<B")

FLAG_DONE = 1
"""CMD flag: the controller has finished (its ``done`` mask is set)."""

SO_TIMESTAMPNS = getattr(socket, "SO_TIMESTAMPNS", 35)  # Linux's value; Python does not export it


class Kind(enum.IntEnum):
    HELLO = 1
    START = 2
    MEAS = 3
    CMD = 4
    STOP = 5
    READINGS = 6


class StopReason(enum.IntEnum):
    FINISHED = 0
    INTERRUPTED = 1
    ERROR = 2


class HilError(NsamtError):
    """A bench-link failure a user must see (missing peer, lost peer, mismatched job, port in use)."""


@dataclass
class Packet:
    kind: Kind
    flags: int
    seq: int
    sent_ns: int
    """sender's CLOCK_REALTIME at sending [ns]."""
    sim_time_s: float
    payload: tuple
    recv_ns: int
    """kernel receive time, CLOCK_REALTIME [ns]."""


def job_fingerprint(text: str) -> int:
    """A u64 of the job description both sides must agree on (job, strategy, parameters, rate)."""
    return int.from_bytes(hashlib.blake2b(text.encode(), digest_size=8).digest(), "little")


_BODY = {Kind.HELLO: _HELLO, Kind.START: _START, Kind.MEAS: _MEAS, Kind.CMD: _CMD, Kind.STOP: _STOP,
         Kind.READINGS: _READINGS}
_ANCILLARY_BYTES = socket.CMSG_SPACE(16)
"""Room for the receive time stamp (a struct timespec)."""
_TIMESPEC = struct.Struct("qq")
_SIGNAL_INDEX = {name: i for i, name in enumerate(SIGNALS)}
_KINDS = {int(k): k for k in Kind}
"""The kinds by their code."""
_RECV_BYTES = _HEADER.size + max(b.size for b in _BODY.values())


def encode(kind: Kind, seq: int, sim_time_s: float, payload: tuple | bytes, flags: int = 0,
           sent_ns: int | None = None) -> bytes:
    """A packet of ``payload`` (the body's values, or the body already packed: :func:`readings_body`)."""
    sent_ns = time.time_ns() if sent_ns is None else sent_ns
    body = payload if isinstance(payload, bytes) else _BODY[kind].pack(*payload)
    return _HEADER.pack(MAGIC, VERSION, kind, flags, seq, sent_ns, sim_time_s) + body


def decode(data: bytes, recv_ns: int) -> Packet | None:
    """The packet, or None for anything that is not a well-formed packet of this version (ignored, counted)."""
    if len(data) < _HEADER.size:
        return None
    magic, version, kind, flags, seq, sent_ns, sim_t = _HEADER.unpack_from(data)
    known = _KINDS.get(kind)
    if magic != MAGIC or version != VERSION or known is None:
        return None
    body = _BODY[known]
    if len(data) != _HEADER.size + body.size:
        return None
    return Packet(known, flags, seq, sent_ns, sim_t, body.unpack_from(data, _HEADER.size), recv_ns)


def pack_signals(signals: dict[str, np.ndarray]) -> tuple[int, list[float]]:
    """(mask, values) of the :data:`SIGNALS` of simulation 0 (absent ones NaN, bit clear)."""
    mask, values = 0, [_NAN] * len(SIGNALS)
    for name, v in signals.items():
        i = _SIGNAL_INDEX.get(name)
        if i is not None:
            mask |= 1 << i
            values[i] = float((v if type(v) is np.ndarray else np.asarray(v)).flat[0])
    return mask, values


def unpack_signals(mask: int, values: tuple[float, ...]) -> dict[str, np.ndarray]:
    return {name: np.array([values[i]]) for i, name in enumerate(SIGNALS) if mask >> i & 1}


def readings_body(readings: Readings) -> tuple[bytes, int]:
    """(body, edges dropped) of a READINGS packet: the packed payload of simulation 0's readings (its scalars, the
    edges kept, then each edge column's :data:`MAX_EDGES` slots NaN-padded) byte for byte (tested), each edge
    column's kept slots as their little-endian float64 bytes followed by the packed NaN after them (the plant sends
    one every tick)."""
    angle, speed, times = _edge_columns(readings)
    kept = times.shape[1]
    dropped = 0
    if kept > MAX_EDGES:
        dropped = int(np.count_nonzero(~np.isnan(times[0, MAX_EDGES:])))
        kept = MAX_EDGES
        angle, speed, times = angle[:, :kept], speed[:, :kept], times[:, :kept]
    if times.dtype != _F8 or angle.dtype != _F8 or speed.dtype != _F8:
        angle, speed, times = (a.astype(_F8) for a in (angle, speed, times))
    current = readings.shift_motor_current_a
    pad = _EDGE_PADS[kept]
    head = _READINGS_HEAD.pack(*[v.item(0) for v in _scalar_readings(readings)],
                               _NAN if current is None else current.item(0), kept)
    return b"".join((head, angle[0].tobytes(), pad, speed[0].tobytes(), pad, times[0].tobytes(), pad)), dropped


def unpack_readings(time_s: float, payload: tuple) -> Readings:
    """The :class:`~nsamt_mj.interfaces.Readings` (a batch of one) of a READINGS packet's payload: each scalar a
    (1,) view of one array of them, each edge column a (1, width) view of one array of the edges."""
    n = len(READING_FIELDS)
    scalars = np.array(payload[:n])
    width = payload[n]
    edges = np.array(payload[n + 1:]).reshape(len(EDGE_FIELDS), 1, MAX_EDGES)[:, :, :width]
    return Readings(time_s, scalars[0:1], scalars[1:2], scalars[2:3], scalars[3:4], scalars[4:5], edges[0], edges[1],
                    edges[2], scalars[5:6], scalars[6:7], scalars[7:8])


def merged_readings(time_s: float, payloads: list[tuple]) -> Readings:
    """The readings of several READINGS packets delivered at once (oldest first: the late ones, then the newest):
    the newest values, and every packet's tone-wheel edges, in order (a TCU captures each edge once)."""
    if len(payloads) == 1:
        return unpack_readings(time_s, payloads[0])
    parts = [unpack_readings(time_s, p) for p in payloads]
    newest = parts[-1]
    times = np.concatenate([r.output_time_s[0] for r in parts])
    keep = ~np.isnan(times)
    if not keep.any():
        keep[0] = True
    edges = {n: np.concatenate([getattr(r, n)[0] for r in parts])[keep][None, :] for n in EDGE_FIELDS}
    return dataclasses.replace(newest, **edges)


def stale_readings(last: Readings, time_s: float) -> Readings:
    """What a TCU has at ``time_s`` when the tick's readings did not arrive: the last values with the times they
    describe, and no new tone-wheel edge (an edge is delivered once)."""
    none = np.full((1, 1), np.nan)
    return Readings(time_s, last.motor_angle_rad, last.motor_speed_rad_per_s, last.motor_time_s, last.drive_torque_n_m,
                    last.drive_torque_time_s, none, none.copy(), none.copy(), last.shift_shaft_angle_rad,
                    last.shift_shaft_time_s, last.shift_motor_current_a)


class Link:
    """One side's UDP socket on 127.0.0.1: bound to ``port``, sending to ``peer_port``.

    Args:
      port: own port (0: any free one, see :attr:`port`).
      peer_port: the other side's port.
    """

    def __init__(self, port: int, peer_port: int) -> None:
        self.sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        try:
            self.sock.bind((HOST, port))
        except OSError as exc:
            self.sock.close()
            raise HilError(f"cannot bind UDP {HOST}:{port} ({exc.strerror}); is another `nsamt-mj hil` running? "
                           f"choose other ports with --plant-port/--controller-port") from None
        if sys.platform.startswith("linux"):
            self.sock.setsockopt(socket.SOL_SOCKET, SO_TIMESTAMPNS, 1)
        self.sock.setblocking(False)
        self._ready = select.poll() if hasattr(select, "poll") else None
        if self._ready is not None:
            self._ready.register(self.sock, select.POLLIN)
        self.port = self.sock.getsockname()[1]
        self.peer = (HOST, peer_port)
        self.malformed = 0
        self.send_errors = 0

    def send(self, kind: Kind, seq: int, sim_time_s: float, payload: tuple | bytes, flags: int = 0) -> int:
        """Send one packet (:func:`encode`); returns its ``sent_ns`` stamp."""
        sent_ns = time.time_ns()
        try:
            self.sock.sendto(encode(kind, seq, sim_time_s, payload, flags, sent_ns), self.peer)
        except OSError:
            # Nobody listening yet (ICMP port unreachable on loopback) or a full buffer: a lost packet, counted.
            self.send_errors += 1
        return sent_ns

    def poll(self) -> list[Packet]:
        """All packets waiting now, oldest first (non-blocking). After each packet the socket is asked whether
        another is waiting (a poll without timeout), which is cheaper than the failing receive that would say no."""
        out = []
        recvmsg, ready = self.sock.recvmsg, None if self._ready is None else self._ready.poll
        while True:
            try:
                data, anc, _, _ = recvmsg(_RECV_BYTES, _ANCILLARY_BYTES)
            except (BlockingIOError, InterruptedError):
                return out
            except ConnectionRefusedError:
                continue  # the ICMP of an earlier send to a closed port: not a packet
            recv_ns = None
            for level, typ, d in anc:
                if level == socket.SOL_SOCKET and typ == SO_TIMESTAMPNS and len(d) >= 16:
                    s, ns = _TIMESPEC.unpack_from(d)
                    recv_ns = s * 1_000_000_000 + ns
            pkt = decode(data, time.time_ns() if recv_ns is None else recv_ns)
            if pkt is None:
                self.malformed += 1
            else:
                out.append(pkt)
            if ready is not None and not ready(0):
                return out

    def wait(self, timeout_s: float) -> list[Packet]:
        """Packets arriving within ``timeout_s`` (returns as soon as there are any)."""
        got = self.poll()
        if got:
            return got
        select.select([self.sock], [], [], max(timeout_s, 0.0))
        return self.poll()

    def close(self) -> None:
        self.sock.close()
