"""Where a command's recordings go: Rerun's own command-line flags (``rr.script_add_args``) and the sink behind them.

The flags, as every Rerun script has them (plus ``--spawn``):

- no flag: save to the command's default file (``out/shift/shift_up.rrd`` for ``nsamt-mj shift``);
- ``--save PATH``: save to exactly ``PATH`` (its folder must exist);
- ``--stdout``: write the .rrd stream to standard output, to pipe into a viewer: ``nsamt-mj shift --stdout | rerun -``
  (the command's own text goes to standard error);
- ``--connect`` (``--url URL``, which implies it): stream to a running viewer, default
  ``rerun+http://127.0.0.1:9876/proxy``; refused after :data:`CONNECT_TIMEOUT_S` if none listens there;
- ``--serve``: host a gRPC server and a web viewer on it in this process, until Ctrl-C;
- ``--spawn``: start a native viewer (needs a display) and stream to it;
- ``--headless``: no viewer and no file, as ``rr.script_setup`` does with it alone: nothing is recorded.

A command that records several runs (both strategies, both laws) makes one recording per run, all with the same
application id and distinct recording ids, into the same sink: one file (or one viewer) holds them side by side.
"""

from __future__ import annotations

import argparse
import contextlib
import enum
import socket
import sys
import threading
import uuid
from pathlib import Path
from urllib.parse import quote, urlsplit

import rerun as rr

from nsamt_mj.errors import NsamtError, ParameterError
from nsamt_mj.outputs import check_out_file, write_atomic
from nsamt_mj.rerun.scene import default_blueprint

APPLICATION_ID = "nsamt_mj"
"""The application id of every recording of this project (the viewer groups recordings by it)."""

DEFAULT_URL = "rerun+http://127.0.0.1:9876/proxy"
"""The viewer ``--connect`` streams to without ``--url`` (Rerun's default)."""

CONNECT_TIMEOUT_S = 3.0
"""How long ``--connect`` waits for a viewer to accept the connection before the command is refused [s]."""

MAX_RECORDINGS_PER_STREAM = 2
"""Recordings one file or ``--stdout`` stream can hold (Rerun's memory sink joins two streams into one)."""

_URL_SCHEMES = {"rerun": 9876, "rerun+http": 9876, "rerun+https": 443}


class Sink(enum.Enum):
    """Where the recordings go."""

    SAVE = "save"
    STDOUT = "stdout"
    CONNECT = "connect"
    SERVE = "serve"
    SPAWN = "spawn"
    OFF = "off"


class _Helped:
    """Forwards ``rr.script_add_args``' ``add_argument`` calls to an argument group with this project's help text:
    the flags stay exactly Rerun's, the help says what they do here."""

    def __init__(self, group: argparse._ArgumentGroup, helps: dict[str, str]) -> None:
        self.group, self.helps = group, helps

    def add_argument(self, *names: str, **kwargs):
        dest = kwargs.get("dest") or names[0].lstrip("-").replace("-", "_")
        if dest in self.helps:
            kwargs["help"] = self.helps[dest]
        if dest == "save":
            kwargs["metavar"] = "PATH"
        elif dest == "url":
            kwargs["metavar"] = "URL"
        return self.group.add_argument(*names, **kwargs)


def add_rerun_args(parser: argparse.ArgumentParser, *, default_save: str | None) -> None:
    """Add Rerun's flags (``rr.script_add_args``) and ``--spawn`` to ``parser``.

    Args:
      parser: the command's parser.
      default_save: the file saved without a flag, as the help shows it (e.g. ``"<--out>/shift_<up|down>.rrd"``);
        None: nothing is recorded without a flag.
    """
    group = parser.add_argument_group(
        "Rerun recording", "one recording per run (strategy or law), all in one file or viewer; without a flag: "
        + (f"saved to {default_save}" if default_save else "none"))
    rr.script_add_args(_Helped(group, {
        "headless": "record nothing (no viewer, no file)",
        "connect": f"stream to a running viewer (start one with `rerun`); refused after {CONNECT_TIMEOUT_S:g} s "
                   "if none listens",
        "serve": "host a gRPC server and a web viewer on it, serving until Ctrl-C",
        "url": f"the viewer for --connect (implies it; default {DEFAULT_URL})",
        "save": "save the recordings to exactly this .rrd file (its folder must exist)"
                + (f"; default {default_save}" if default_save else ""),
        "stdout": "write the .rrd stream to standard output, for `… --stdout | rerun -` (text goes to stderr)",
    }))
    group.add_argument("--spawn", action="store_true", help="start a native viewer (needs a display) and stream to it")


def sink_of(args: argparse.Namespace, *, has_default: bool) -> Sink:
    """The sink the flags choose; without one, :attr:`Sink.SAVE` if the command has a default file.

    Raises:
      ParameterError: more than one sink was chosen.
    """
    chosen = [(flag, sink) for flag, sink, on in (
        ("--save", Sink.SAVE, getattr(args, "save", None) is not None),
        ("--stdout", Sink.STDOUT, getattr(args, "stdout", False)),
        ("--connect", Sink.CONNECT, getattr(args, "connect", False) or getattr(args, "url", None) is not None),
        ("--serve", Sink.SERVE, getattr(args, "serve", False)),
        ("--spawn", Sink.SPAWN, getattr(args, "spawn", False))) if on]
    if len(chosen) > 1:
        raise ParameterError(f"Rerun: {' and '.join(f for f, _ in chosen)} both chosen; valid: one of "
                             "--save, --stdout, --connect, --serve, --spawn, --headless")
    if chosen:
        return chosen[0][1]
    if getattr(args, "headless", False) or not has_default:
        return Sink.OFF
    return Sink.SAVE


def _probe_viewer(url: str, timeout_s: float) -> None:
    """Refuse, before anything is simulated, a URL without a viewer listening (Rerun itself would retry, log and
    drop the data only when the recording ends)."""
    parts = urlsplit(url)
    if parts.scheme not in _URL_SCHEMES or not parts.hostname:
        raise ParameterError(f"--url {url!r} is not a Rerun URL; valid: rerun+http://HOST:PORT/proxy "
                             f"(schemes {', '.join(_URL_SCHEMES)})")
    try:
        port = parts.port or _URL_SCHEMES[parts.scheme]
    except ValueError:
        raise ParameterError(f"--url {url!r} has an invalid port") from None
    try:
        socket.create_connection((parts.hostname, port), timeout=timeout_s).close()
    except OSError as exc:
        reason = "timed out" if isinstance(exc, TimeoutError) else (exc.strerror or type(exc).__name__)
        raise NsamtError(f"--connect: no Rerun viewer at {url} ({reason} after at most {timeout_s:g} s); start "
                         "one with `rerun`, or save to a file with --save PATH") from None


class Recordings:
    """The recordings of one command, all to one sink: checked on construction (before anything is simulated), one
    stream per :meth:`start`, finished by :meth:`finish` (files and ``--stdout`` are written only then, whole).

    Args:
      args: parsed flags of :func:`add_rerun_args` (missing flags count as not given).
      default_save: the file saved when no flag chooses a sink (None: nothing is recorded without a flag); its
        folder is created by the command (``--out``), a ``--save`` folder must exist.
      application_id: shared by all recordings.
      connect_timeout_s: how long ``--connect`` waits for the viewer.

    Raises:
      ParameterError: the flags contradict each other or the file cannot be written.
      NsamtError: ``--connect`` and no viewer accepts the connection.
    """

    def __init__(self, args: argparse.Namespace, *, default_save: Path | None = None,
                 application_id: str = APPLICATION_ID, connect_timeout_s: float = CONNECT_TIMEOUT_S) -> None:
        self.sink = sink_of(args, has_default=default_save is not None)
        self.application_id = application_id
        save = getattr(args, "save", None)
        self.path: Path | None = None
        if self.sink is Sink.SAVE:
            self.path = Path(save) if save is not None else Path(default_save)
            if save is not None:
                check_out_file(self.path, option="--save")
            elif self.path.is_dir():
                raise ParameterError(f"the Rerun file {self.path} is a folder; give --save PATH")
        if self.sink is Sink.STDOUT and sys.stdout.isatty():
            raise ParameterError("--stdout writes binary .rrd data and standard output is a terminal; pipe it into a "
                                 "viewer (… --stdout | rerun -) or save it with --save PATH")
        self.url = getattr(args, "url", None) or DEFAULT_URL
        if self.sink is Sink.CONNECT:
            _probe_viewer(self.url, connect_timeout_s)
        self._streams: list[rr.RecordingStream] = []
        self._memory: list = []
        self._served: str | None = None
        self._stdout = sys.stdout  # the real one: a command may send its text to stderr meanwhile
        self.saved: list[Path] = []
        """Files written by :meth:`finish`."""

    @classmethod
    def to_file(cls, path: Path | str, *, application_id: str = APPLICATION_ID) -> Recordings:
        """Recordings saved to ``path`` (for scripts and tests)."""
        return cls(argparse.Namespace(save=str(path)), application_id=application_id)

    @property
    def enabled(self) -> bool:
        return self.sink is not Sink.OFF

    def text_out(self) -> contextlib.AbstractContextManager:
        """Where the command's own text goes while it records: standard error with ``--stdout`` (the .rrd stream
        owns standard output), else unchanged."""
        if self.sink is Sink.STDOUT:
            return contextlib.redirect_stdout(sys.stderr)
        return contextlib.nullcontext()

    def start(self, name: str) -> rr.RecordingStream | None:
        """A new recording named ``name`` (its own stream and recording id, with the default blueprint) in the
        sink, or None when nothing is recorded."""
        if self.sink is Sink.OFF:
            return None
        if self.sink in (Sink.SAVE, Sink.STDOUT) and len(self._memory) >= MAX_RECORDINGS_PER_STREAM:
            raise ParameterError(f"one Rerun file holds at most {MAX_RECORDINGS_PER_STREAM} recordings")
        rec = rr.RecordingStream(self.application_id, recording_id=uuid.uuid4())
        blueprint = default_blueprint()
        if self.sink in (Sink.SAVE, Sink.STDOUT):
            self._memory.append(rec.memory_recording())
            rec.send_blueprint(blueprint, make_active=False, make_default=True)
        elif self.sink is Sink.CONNECT:
            rec.connect_grpc(self.url, default_blueprint=blueprint)
        elif self.sink is Sink.SERVE:
            if self._served is None:  # the server lives in the first stream; the others stream to it
                self._served = rec.serve_grpc(default_blueprint=blueprint)
                rr.serve_web_viewer(open_browser=False, connect_to=self._served)
                print(f"rerun: web viewer at http://localhost:9090/?url={quote(self._served, safe='')} "
                      f"(gRPC server {self._served})", file=sys.stderr)
            else:
                rec.connect_grpc(self._served, default_blueprint=blueprint)
        else:
            rec.spawn(default_blueprint=blueprint)
        rec.send_recording_name(name)
        self._streams.append(rec)
        return rec

    def finish(self) -> list[Path]:
        """Flush every stream and write the file (or standard output) with all recordings; returns the files
        written. With ``--serve`` the server keeps running until :meth:`wait`."""
        try:
            for rec in self._streams:
                rec.flush(timeout_sec=CONNECT_TIMEOUT_S if self.sink is Sink.CONNECT else 1e38)
        except RuntimeError as exc:
            raise NsamtError(f"Rerun: recording not delivered to {self.url}: {exc}") from None
        if self._memory:
            rest = self._memory[1] if len(self._memory) > 1 else None
            data = self._memory[0].storage.concat_as_bytes(rest.storage if rest is not None else None)
            if self.sink is Sink.SAVE:
                self.saved.append(write_atomic(self.path, data))
            else:
                self._stdout.flush()
                self._stdout.buffer.write(data)
                self._stdout.buffer.flush()
            self._memory = []
        if self.sink is not Sink.SERVE:
            self.close()
        return self.saved

    def wait(self) -> None:
        """With ``--serve``: keep serving until Ctrl-C (the server lives in this process), then close."""
        if self.sink is not Sink.SERVE or not self._streams:
            return
        print("rerun: serving; press Ctrl-C to stop", file=sys.stderr)
        try:
            threading.Event().wait()
        except KeyboardInterrupt:
            pass
        self.close()

    def close(self) -> None:
        """Close every stream without writing what is not yet written (after an error or Ctrl-C)."""
        for rec in self._streams:
            rec.disconnect()
        self._streams, self._memory = [], []
