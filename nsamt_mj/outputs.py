"""Output folders and files of the commands: checked before anything is simulated, written atomically.

A file is written to a temporary file beside it and renamed over the target (``os.replace``), so an interrupted
command (Ctrl-C) leaves either the complete old file, the complete new one, or none — never half of one.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import uuid
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from nsamt_mj.errors import ParameterError


def _reason(exc: OSError) -> str:
    return exc.strerror or type(exc).__name__


def check_out_dir(path: Path | str, *, option: str = "--out") -> Path:
    """Create the output folder ``path`` (and its parents) if needed and check that files can be written there.

    Raises:
      ParameterError: ``path`` is an existing file, cannot be created or is not writable; the message names
        ``option``.
    """
    path = Path(path)
    if path.exists() and not path.is_dir():
        raise ParameterError(f"{option} {path} is an existing file; valid: a folder (existing or to be created)")
    try:
        path.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ParameterError(f"{option} {path}: cannot create the folder ({_reason(exc)})") from None
    if not os.access(path, os.W_OK | os.X_OK):
        raise ParameterError(f"{option} {path}: the folder is not writable")
    return path


def check_out_file(path: Path | str, *, option: str) -> Path:
    """Check that the file ``path`` can be written: its folder exists and is writable, ``path`` is not a folder.

    Raises:
      ParameterError: naming ``option`` and what is wrong.
    """
    path = Path(path)
    if path.is_dir():
        raise ParameterError(f"{option} {path} is a folder; valid: a file name, e.g. {path / 'recording.rrd'}")
    folder = path.parent
    if not folder.exists():
        raise ParameterError(f"{option} {path}: the folder {folder} does not exist")
    if not folder.is_dir():
        raise ParameterError(f"{option} {path}: {folder} is not a folder")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise ParameterError(f"{option} {path}: the folder {folder} is not writable")
    return path


def write_atomic(path: Path | str, data: bytes | str) -> Path:
    """Write ``data`` (text is UTF-8) to ``path`` through a temporary file in the same folder; returns ``path``."""
    path = Path(path)
    payload = data.encode() if isinstance(data, str) else data
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex[:12]}.tmp")
    try:
        with open(tmp, "xb") as f:  # created with the usual permissions (umask), unlike mkstemp's 0600
            f.write(payload)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


@contextmanager
def staging_dir(out_dir: Path | str) -> Iterator[Path]:
    """A temporary folder inside ``out_dir`` for writers that take a folder (figures, meshes); on success every
    file in it is moved into ``out_dir`` with ``os.replace``, on an exception (or Ctrl-C) it is removed."""
    out_dir = Path(out_dir)
    tmp = Path(tempfile.mkdtemp(dir=out_dir, prefix=".staging-"))
    try:
        yield tmp
        for src in sorted(tmp.rglob("*")):
            if src.is_file():
                dest = out_dir / src.relative_to(tmp)
                dest.parent.mkdir(parents=True, exist_ok=True)
                os.replace(src, dest)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
